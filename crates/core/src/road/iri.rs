//! International Roughness Index (ASTM E1926 / World Bank): the "golden car" quarter car at
//! 80 km/h over the profile, smoothed by a 250 mm moving average; IRI is the mean rectified
//! suspension velocity over speed, reported in m/km.

use nalgebra::{SMatrix, SVector};

use crate::discretize::FirstOrderHold;

/// Golden car, per unit sprung mass: tyre k_t/m_s, s⁻².
pub const TIRE_RATE: f64 = 653.0;
/// Golden car suspension k_s/m_s, s⁻².
pub const SPRING_RATE: f64 = 63.3;
/// Golden car damping c_s/m_s, s⁻¹.
pub const DAMPING_RATE: f64 = 6.0;
/// Golden car mass ratio m_u/m_s.
pub const MASS_RATIO: f64 = 0.15;
/// Simulated speed, m/s (80 km/h).
pub const SPEED: f64 = 80.0 / 3.6;
/// Moving-average base length, m.
pub const SMOOTHING_BASE: f64 = 0.25;
/// Length over which the initial slope is taken, m.
pub const INITIAL_SLOPE_LENGTH: f64 = 11.0;

/// The golden car's state matrices over x = [z_s, ż_s, z_u, ż_u], input the profile.
pub fn golden_car() -> (SMatrix<f64, 4, 4>, SMatrix<f64, 4, 1>) {
    let (kt, ks, c, mu) = (TIRE_RATE, SPRING_RATE, DAMPING_RATE, MASS_RATIO);
    #[rustfmt::skip]
    let a = SMatrix::<f64, 4, 4>::new(
        0.0, 1.0, 0.0, 0.0,
        -ks, -c, ks, c,
        0.0, 0.0, 0.0, 1.0,
        ks / mu, c / mu, -(ks + kt) / mu, -c / mu,
    );
    let b = SMatrix::<f64, 4, 1>::new(0.0, 0.0, 0.0, kt / mu);
    (a, b)
}

/// IRI of a profile sampled every `dx` metres, m/km. Needs at least two samples after
/// smoothing; returns `None` otherwise.
pub fn iri(elevations: &[f64], dx: f64) -> Option<f64> {
    let base = ((SMOOTHING_BASE / dx).round() as usize).max(1);
    if elevations.len() < base + 1 || !(dx > 0.0) {
        return None;
    }
    let smoothed: Vec<f64> = elevations
        .windows(base)
        .map(|w| w.iter().sum::<f64>() / base as f64)
        .collect();
    let (a, b) = golden_car();
    let step = FirstOrderHold::new(&a, &b, dx / SPEED).ok()?;
    let slope_index = ((INITIAL_SLOPE_LENGTH / dx).round() as usize).clamp(1, smoothed.len() - 1);
    let slope = (smoothed[slope_index] - smoothed[0]) / (slope_index as f64 * dx);
    let mut x = SVector::<f64, 4>::new(smoothed[0], slope * SPEED, smoothed[0], slope * SPEED);
    let mut sum = 0.0;
    for w in smoothed.windows(2) {
        x = step.advance(&x, &SVector::from([w[0]]), &SVector::from([w[1]]));
        sum += (x[1] - x[3]).abs();
    }
    let mean_rectified_velocity = sum / (smoothed.len() - 1) as f64;
    Some(mean_rectified_velocity / SPEED * 1000.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Complex;
    use std::f64::consts::{PI, TAU};

    fn sinusoid(amplitude: f64, wavelength: f64, length: f64, dx: f64) -> Vec<f64> {
        (0..=(length / dx) as usize)
            .map(|k| amplitude * (TAU * k as f64 * dx / wavelength).sin())
            .collect()
    }

    #[test]
    fn one_millimetre_sinusoid_of_15_78_m_gives_0_39() {
        let iri = iri(&sinusoid(0.001, 15.78, 2000.0, 0.05), 0.05).unwrap();
        assert!((iri - 0.39).abs() < 0.01, "{iri}");
    }

    /// Independent answer: in steady state |ż_s − ż_u| is a sinusoid of amplitude
    /// ω·|H_rel|·A', whose mean is (2/π) of that, so IRI = 4·A'·|H_rel|/λ, with H_rel from
    /// the closed-form quarter-car transfer function and A' the smoothed amplitude.
    #[test]
    fn long_sinusoid_matches_the_steady_state_formula() {
        let (amplitude, wavelength, dx) = (0.002, 9.0, 0.025);
        let measured = iri(&sinusoid(amplitude, wavelength, 3000.0, dx), dx).unwrap();
        let w = TAU * SPEED / wavelength;
        let jw = Complex::new(0.0, w);
        let (kt, ks, c, mu) = (TIRE_RATE, SPRING_RATE, DAMPING_RATE, MASS_RATIO);
        let spring = Complex::new(ks, 0.0) + jw * c;
        let den = (Complex::new(ks + kt, 0.0) - mu * w * w + jw * c)
            * (Complex::new(ks, 0.0) - w * w + jw * c)
            - spring * spring;
        let body = kt * spring / den;
        let wheel = kt * (Complex::new(ks, 0.0) - w * w + jw * c) / den;
        let k = (SMOOTHING_BASE / dx).round();
        let smoothing =
            ((PI * k * dx / wavelength).sin() / (k * (PI * dx / wavelength).sin())).abs();
        let expected = 4.0 * amplitude * smoothing * (body - wheel).norm() / wavelength * 1000.0;
        assert!(
            (measured - expected).abs() < 0.01 * expected,
            "{measured} vs {expected}"
        );
    }

    #[test]
    fn flat_and_sloped_roads_have_zero_roughness() {
        assert_eq!(iri(&[0.0; 500], 0.25), Some(0.0));
        let ramp: Vec<f64> = (0..4000).map(|k| 0.01 * f64::from(k) * 0.25).collect();
        assert!(iri(&ramp, 0.25).unwrap() < 1e-9);
        assert_eq!(iri(&[0.0], 0.25), None);
    }
}
