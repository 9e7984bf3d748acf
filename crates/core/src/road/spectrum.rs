//! PSD estimates of sampled profiles: the periodogram and Welch's averaged, windowed
//! periodogram. One-sided densities over wavenumber (cycles/m), m³.

use rustfft::FftPlanner;
use rustfft::num_complex::Complex;

/// A PSD estimate.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// Wavenumbers of the bins, cycles/m (the zero bin is left out).
    pub wavenumber: Vec<f64>,
    /// One-sided density at each bin, m³.
    pub density: Vec<f64>,
}

/// Averages the one-sided periodograms of `segments` (each as long as `window`), for bins
/// k = 1 … ⌈n/2⌉ − 1: the zero bin and the Nyquist bin carry no roughness worth showing.
fn one_sided(segments: &[&[f64]], window: &[f64], dx: f64) -> Spectrum {
    let n = window.len();
    let bins = n.div_ceil(2).saturating_sub(1);
    let power: f64 = window.iter().map(|w| w * w).sum();
    let fft = FftPlanner::new().plan_fft_forward(n);
    let mut density = vec![0.0; bins];
    for segment in segments {
        let mean = segment.iter().sum::<f64>() / n as f64;
        let mut buffer: Vec<Complex<f64>> = segment
            .iter()
            .zip(window)
            .map(|(z, w)| Complex::new((z - mean) * w, 0.0))
            .collect();
        fft.process(&mut buffer);
        for (k, d) in density.iter_mut().enumerate() {
            // Both halves of the two-sided spectrum.
            *d += 2.0 * buffer[k + 1].norm_sqr() * dx / power;
        }
    }
    let count = segments.len().max(1) as f64;
    let spacing = 1.0 / (n as f64 * dx);
    Spectrum {
        wavenumber: (1..=bins).map(|k| k as f64 * spacing).collect(),
        density: density.into_iter().map(|d| d / count).collect(),
    }
}

/// Periodogram of `z` sampled every `dx` metres (rectangular window, mean removed).
/// For a road sampled over exactly one period it returns A_i²/2 divided by the bin width at
/// each harmonic's bin.
pub fn periodogram(z: &[f64], dx: f64) -> Spectrum {
    one_sided(&[z], &vec![1.0; z.len()], dx)
}

/// Welch estimate: Hann-windowed segments of `segment` samples with 50 % overlap, averaged.
/// `segment` is clamped to the record length.
pub fn welch(z: &[f64], dx: f64, segment: usize) -> Spectrum {
    let n = segment.min(z.len());
    let window: Vec<f64> = (0..n)
        .map(|i| 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / n as f64).cos())
        .collect();
    let step = (n / 2).max(1);
    let count = if n == 0 { 0 } else { (z.len() - n) / step + 1 };
    let segments: Vec<&[f64]> = (0..count).map(|s| &z[s * step..s * step + n]).collect();
    one_sided(&segments, &window, dx)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::psd::RoadPsd;
    use crate::road::synthesis::HarmonicRoad;

    #[test]
    fn periodogram_of_one_period_returns_the_band_averaged_psd() {
        let psd = RoadPsd::Gillespie {
            roughness_magnitude: 3.8e-6,
            cutoff_wavenumber: 0.164,
        };
        let length = 200.0;
        let road = HarmonicRoad::synthesize(psd, length, 400, 9, 0.0);
        let samples = 4096;
        let dx = length / f64::from(samples);
        let z: Vec<f64> = (0..samples)
            .map(|k| road.elevation(f64::from(k) * dx))
            .collect();
        let s = periodogram(&z, dx);
        let bin = 1.0 / length;
        for i in 0..400 {
            assert!((s.wavenumber[i] - road.wavenumbers[i]).abs() < 1e-12);
            let band_average = psd.band_integral(
                road.wavenumbers[i] - bin / 2.0,
                road.wavenumbers[i] + bin / 2.0,
            ) / bin;
            assert!(
                (s.density[i] - band_average).abs() < 1e-9 * band_average,
                "bin {i}"
            );
        }
        // Above the bins carrying harmonics the estimate is empty.
        assert!(s.density[500] < 1e-20);
        // Away from the lowest wavenumbers the band average is the PSD itself.
        for i in [49, 99, 399] {
            let ratio = s.density[i] / psd.density(road.wavenumbers[i]);
            assert!((ratio - 1.0).abs() < 0.01, "bin {i}: {ratio}");
        }
    }

    #[test]
    fn welch_follows_the_psd_of_a_long_random_road() {
        let psd = RoadPsd::Iso8608 {
            class: crate::params::IsoClass::C,
        };
        let length = 2000.0;
        let road = HarmonicRoad::synthesize(psd, length, 4000, 21, 0.0);
        let dx = 0.1;
        let z: Vec<f64> = (0..20_000)
            .map(|k| road.elevation(f64::from(k) * dx))
            .collect();
        let s = welch(&z, dx, 1024);
        // Average over octave-wide groups: Welch with 38 segments scatters a few percent.
        for centre in [0.1, 0.2, 0.4, 0.8] {
            let (lo, hi) = (centre / 2f64.sqrt(), centre * 2f64.sqrt());
            let bins: Vec<usize> = (0..s.wavenumber.len())
                .filter(|&i| (lo..hi).contains(&s.wavenumber[i]))
                .collect();
            let estimate: f64 = bins.iter().map(|&i| s.density[i]).sum::<f64>() / bins.len() as f64;
            let model: f64 = bins
                .iter()
                .map(|&i| psd.density(s.wavenumber[i]))
                .sum::<f64>()
                / bins.len() as f64;
            let ratio = estimate / model;
            assert!((ratio - 1.0).abs() < 0.15, "octave at {centre}: {ratio}");
        }
    }
}
