//! Road roughness PSDs over wavenumber ν (cycles/m), one-sided, in m³ (m² per cycle/m).

use crate::params::IsoClass;

/// ISO 8608 reference wavenumber n_0, cycles/m.
pub const ISO_REFERENCE_WAVENUMBER: f64 = 0.1;
/// ISO 8608 band over which the class PSD is defined, cycles/m.
pub const ISO_BAND: (f64, f64) = (0.011, 2.83);

/// A roughness spectrum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RoadPsd {
    /// Gillespie (1992): G(ν) = G_0·(1 + (ν_0/ν)²)/(2πν)².
    Gillespie {
        /// Roughness magnitude G_0.
        roughness_magnitude: f64,
        /// Cutoff wavenumber ν_0, cycles/m.
        cutoff_wavenumber: f64,
    },
    /// ISO 8608: G_d(n) = G_d(n_0)·(n/n_0)^(−2) inside [`ISO_BAND`], zero outside.
    Iso8608 {
        /// The road class.
        class: IsoClass,
    },
}

impl RoadPsd {
    /// The spectral density at wavenumber `nu` (cycles/m), m³.
    pub fn density(&self, nu: f64) -> f64 {
        match *self {
            RoadPsd::Gillespie {
                roughness_magnitude: g0,
                cutoff_wavenumber: nu0,
            } => {
                let r = nu0 / nu;
                g0 * (1.0 + r * r) / (std::f64::consts::TAU * nu).powi(2)
            }
            RoadPsd::Iso8608 { class } => {
                if (ISO_BAND.0..=ISO_BAND.1).contains(&nu) {
                    let r = ISO_REFERENCE_WAVENUMBER / nu;
                    class.mean_psd_at_reference() * r * r
                } else {
                    0.0
                }
            }
        }
    }

    /// The wavenumbers where the density may be non-zero.
    pub fn support(&self) -> (f64, f64) {
        match self {
            RoadPsd::Gillespie { .. } => (0.0, f64::INFINITY),
            RoadPsd::Iso8608 { .. } => ISO_BAND,
        }
    }

    /// ∫ G(ν) dν from `a` to `b` (cycles/m), exact; the variance the band contributes, m².
    pub fn band_integral(&self, a: f64, b: f64) -> f64 {
        let (lo, hi) = self.support();
        let (a, b) = (a.max(lo), b.min(hi));
        if !(b > a) || a <= 0.0 {
            return 0.0;
        }
        // Differences of reciprocals are written as products so that narrow bands do not
        // lose their digits to cancellation.
        let inverse_difference = (b - a) / (a * b);
        match *self {
            RoadPsd::Gillespie {
                roughness_magnitude: g0,
                cutoff_wavenumber: nu0,
            } => {
                let cube_difference = (b - a) * (a * a + a * b + b * b) / (a * b).powi(3);
                g0 / (std::f64::consts::TAU).powi(2)
                    * (inverse_difference + nu0 * nu0 * cube_difference / 3.0)
            }
            RoadPsd::Iso8608 { class } => {
                class.mean_psd_at_reference()
                    * ISO_REFERENCE_WAVENUMBER
                    * ISO_REFERENCE_WAVENUMBER
                    * inverse_difference
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Composite Simpson on a log-spaced grid: an independent check of the closed forms.
    fn simpson_log(psd: &RoadPsd, a: f64, b: f64) -> f64 {
        let n = 20_000;
        let (la, lb) = (a.ln(), b.ln());
        let h = (lb - la) / f64::from(n);
        let f = |s: f64| {
            let nu = s.exp();
            psd.density(nu) * nu
        };
        let mut sum = f(la) + f(lb);
        for i in 1..n {
            let w = if i % 2 == 1 { 4.0 } else { 2.0 };
            sum += w * f(la + h * f64::from(i));
        }
        sum * h / 3.0
    }

    #[test]
    fn closed_form_band_integrals_match_quadrature() {
        let gillespie = RoadPsd::Gillespie {
            roughness_magnitude: 3.8e-6,
            cutoff_wavenumber: 0.164,
        };
        for (a, b) in [(0.005, 0.505), (0.01, 0.011), (0.3, 2.0), (1e-3, 5e-3)] {
            let exact = gillespie.band_integral(a, b);
            let numeric = simpson_log(&gillespie, a, b);
            assert!(
                (exact - numeric).abs() < 1e-9 * exact,
                "{a}..{b}: {exact} {numeric}"
            );
        }
        let iso = RoadPsd::Iso8608 { class: IsoClass::C };
        let exact = iso.band_integral(0.0, 10.0);
        let variance = 256e-6 * 0.01 * (1.0 / 0.011 - 1.0 / 2.83);
        assert!((exact - variance).abs() < 1e-12 * variance);
        let numeric = simpson_log(&iso, 0.011, 2.83);
        assert!((exact - numeric).abs() < 1e-9 * exact);
    }

    #[test]
    fn gillespie_defaults_lie_in_iso_class_b_at_the_reference_wavenumber() {
        let g = RoadPsd::Gillespie {
            roughness_magnitude: 3.8e-6,
            cutoff_wavenumber: 0.164,
        }
        .density(0.1);
        // Class B spans mean/2 … mean·2 around 64e-6 m³.
        assert!(g > 32e-6 && g < 128e-6, "{g}");
    }

    #[test]
    fn iso_density_is_the_class_mean_at_n0_and_falls_with_n_squared() {
        let iso = RoadPsd::Iso8608 { class: IsoClass::B };
        assert!((iso.density(0.1) - 64e-6).abs() < 1e-18);
        assert!((iso.density(1.0) - 64e-8).abs() < 1e-18);
        assert_eq!(iso.density(3.0), 0.0);
    }
}
