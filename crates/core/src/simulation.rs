//! Time response over the road by exact discretisation: the road is sampled at t_k = k·dt
//! and joined linearly (first-order hold), and the linear model is stepped exactly for that
//! input. The only approximation is the straight line between road samples.

use nalgebra::Complex;

use crate::discretize::{FirstOrderHold, StepError};
use crate::frequency::{Excitation, state_response};
use crate::model::{HalfCarModel, INPUTS, Input, SIGNALS, STATES, Signal, State};
use crate::road::Road;

/// The model's discrete step.
pub type Discretization = FirstOrderHold<STATES, INPUTS>;

impl HalfCarModel {
    /// The exact discrete step of length `dt` (first-order hold on the road).
    pub fn discretize(&self, dt: f64) -> Result<Discretization, StepError> {
        FirstOrderHold::new(&self.a, &self.b, dt)
    }
}

/// Where a simulation starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InitialState {
    /// At static equilibrium, at rest (x = 0).
    Rest,
    /// On the periodic steady state of a random road (analytic, from the frequency
    /// response of every harmonic), so no start-up transient hides the ride.
    SteadyState,
}

/// Why a simulation could not run.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationError(pub String);

impl std::fmt::Display for SimulationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SimulationError {}

impl From<StepError> for SimulationError {
    fn from(e: StepError) -> Self {
        SimulationError(e.0)
    }
}

/// Every signal at every sample time.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeResponse {
    /// Sample times t_k = k·dt, s.
    pub time: Vec<f64>,
    /// Signal values per sample, in [`Signal::ALL`] order.
    pub values: Vec<[f64; SIGNALS]>,
}

impl TimeResponse {
    /// The time series of one signal.
    pub fn column(&self, signal: Signal) -> Vec<f64> {
        self.values.iter().map(|v| v[signal.index()]).collect()
    }

    /// Root mean square of one signal over all samples.
    pub fn rms(&self, signal: Signal) -> f64 {
        let i = signal.index();
        (self.values.iter().map(|v| v[i] * v[i]).sum::<f64>() / self.values.len() as f64).sqrt()
    }
}

/// The steady state of `model` on a random road at t = 0 (zero for other roads).
pub fn steady_state(model: &HalfCarModel, road: &Road, speed: f64, wheelbase: f64) -> State {
    let Road::Harmonic(harmonic) = road else {
        return State::zeros();
    };
    let excitation = Excitation::Road {
        delay: wheelbase / speed,
    };
    let mut x = State::zeros();
    for ((nu, a), phi) in harmonic
        .wavenumbers
        .iter()
        .zip(&harmonic.amplitudes)
        .zip(&harmonic.phases)
    {
        if *a == 0.0 {
            continue;
        }
        let phasor = state_response(model, excitation, nu * speed) * Complex::from_polar(*a, *phi);
        x += phasor.map(|c| c.re);
    }
    x
}

/// Simulates `duration` seconds at step `dt` over `road` at `speed`, front axle at the
/// road's start at t = 0. Samples are taken at t_k = k·dt for k = 0 … ⌊duration/dt⌋.
pub fn simulate(
    model: &HalfCarModel,
    road: &Road,
    speed: f64,
    wheelbase: f64,
    dt: f64,
    duration: f64,
    initial: InitialState,
) -> Result<TimeResponse, SimulationError> {
    let step = model.discretize(dt)?;
    if !(duration.is_finite() && duration >= 0.0) {
        return Err(SimulationError(format!(
            "the duration must be a finite number of seconds ≥ 0, not {duration}"
        )));
    }
    let steps = (duration / dt * (1.0 + 1e-12)).floor();
    if steps > 5.0e7 {
        return Err(SimulationError(format!(
            "{steps} steps of {dt} s is more than the 50 million a run may take; \
             use a larger step or a shorter duration"
        )));
    }
    let samples = steps as usize + 1;
    let inputs = road.tyre_inputs(speed, wheelbase, dt, samples);
    let mut x = match initial {
        InitialState::Rest => State::zeros(),
        InitialState::SteadyState => {
            if !matches!(road, Road::Harmonic(_)) {
                return Err(SimulationError(
                    "a steady-state start needs a random road (road.source = gillespie or iso8608)"
                        .into(),
                ));
            }
            steady_state(model, road, speed, wheelbase)
        }
    };
    let mut time = Vec::with_capacity(samples);
    let mut values = Vec::with_capacity(samples);
    for k in 0..samples {
        let u: &Input = &inputs[k];
        if k > 0 {
            x = step.advance(&x, &inputs[k - 1], u);
        }
        time.push(dt * k as f64);
        let y = model.c * x + model.d * u;
        values.push(y.into());
    }
    Ok(TimeResponse { time, values })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frequency::response_at;
    use crate::params::{Parameters, RoadSource};
    use crate::road::psd::RoadPsd;
    use crate::road::synthesis::HarmonicRoad;

    fn default_case() -> (HalfCarModel, Road, f64, f64) {
        let p = Parameters::default();
        let model = HalfCarModel::new(&p.vehicle);
        let road = Road::from_parameters(&p.road, None).unwrap();
        (model, road, p.road.speed, p.vehicle.wheelbase())
    }

    /// MODEL.md §7: the steady state under a sum of sines is Σ A_i·|H_i|·cos(ω_i·t + φ_i + ∠H_i).
    /// The simulation starts from rest and runs 60 s so that the slow body modes (time
    /// constant ≈ 4 s) have decayed to below 1e-6 of their start.
    #[test]
    fn long_run_converges_to_the_frequency_response_steady_state() {
        let p = Parameters::default();
        let model = HalfCarModel::new(&p.vehicle);
        let psd = RoadPsd::Gillespie {
            roughness_magnitude: 3.8e-6,
            cutoff_wavenumber: 0.164,
        };
        let road = HarmonicRoad::synthesize(psd, 40.0, 12, 3);
        let (speed, wheelbase) = (p.road.speed, p.vehicle.wheelbase());
        let delay = wheelbase / speed;
        let dt = 2e-4;
        let response = simulate(
            &model,
            &Road::Harmonic(road.clone()),
            speed,
            wheelbase,
            dt,
            60.0,
            InitialState::Rest,
        )
        .unwrap();
        let analytic = |t: f64, s: Signal| -> f64 {
            road.wavenumbers
                .iter()
                .zip(&road.amplitudes)
                .zip(&road.phases)
                .map(|((nu, a), phi)| {
                    let f = nu * speed;
                    let h = response_at(&model, Excitation::Road { delay }, f)[s.index()];
                    a * h.norm() * (std::f64::consts::TAU * f * t + phi + h.arg()).cos()
                })
                .sum()
        };
        for s in [
            Signal::BodyBounce,
            Signal::BodyPitch,
            Signal::FrontWheelDisplacement,
            Signal::BodyBounceAcceleration,
            Signal::RearTireForce,
        ] {
            let column = response.column(s);
            let peak = column[250_000..].iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for k in (250_000..300_000).step_by(997) {
                let t = response.time[k];
                let expected = analytic(t, s);
                // Interpolation error of the hold: O((ω·dt)²) of the amplitude.
                assert!(
                    (column[k] - expected).abs() < 2e-4 * peak,
                    "{} at {t}: {} vs {expected}",
                    s.key(),
                    column[k]
                );
            }
        }
    }

    #[test]
    fn steady_state_start_has_no_transient() {
        let (model, road, speed, wheelbase) = default_case();
        let period = road.length() / speed;
        let r = simulate(
            &model,
            &road,
            speed,
            wheelbase,
            1e-3,
            2.0 * period,
            InitialState::SteadyState,
        )
        .unwrap();
        // The road repeats after one period, so must a steady response.
        let n = (period / 1e-3).round() as usize;
        let bounce = r.column(Signal::BodyBounce);
        let peak = bounce.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for k in (0..n).step_by(101) {
            assert!((bounce[k] - bounce[k + n]).abs() < 1e-4 * peak, "k={k}");
        }
    }

    #[test]
    fn halving_the_step_changes_a_smooth_response_by_the_interpolation_error() {
        let (model, road, speed, wheelbase) = default_case();
        let coarse = simulate(
            &model,
            &road,
            speed,
            wheelbase,
            2e-3,
            3.0,
            InitialState::Rest,
        )
        .unwrap();
        let fine = simulate(
            &model,
            &road,
            speed,
            wheelbase,
            1e-3,
            3.0,
            InitialState::Rest,
        )
        .unwrap();
        let finer = simulate(
            &model,
            &road,
            speed,
            wheelbase,
            5e-4,
            3.0,
            InitialState::Rest,
        )
        .unwrap();
        let bounce = |r: &TimeResponse, k: usize| r.values[k][Signal::BodyBounce.index()];
        let peak = fine
            .column(Signal::BodyBounce)
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        let (mut d1, mut d2) = (0.0f64, 0.0f64);
        for k in 0..=1500 {
            d1 = d1.max((bounce(&coarse, k) - bounce(&fine, 2 * k)).abs());
            d2 = d2.max((bounce(&fine, 2 * k) - bounce(&finer, 4 * k)).abs());
        }
        // Second-order convergence: each halving divides the change by about four.
        assert!(d1 < 1e-4 * peak, "{d1} vs peak {peak}");
        assert!(d2 < d1 / 3.0 && d2 > d1 / 5.0, "{d1} then {d2}");
    }

    #[test]
    fn identical_runs_give_identical_numbers() {
        let (model, road, speed, wheelbase) = default_case();
        let a = simulate(
            &model,
            &road,
            speed,
            wheelbase,
            1e-3,
            1.0,
            InitialState::Rest,
        )
        .unwrap();
        let b = simulate(
            &model,
            &road,
            speed,
            wheelbase,
            1e-3,
            1.0,
            InitialState::Rest,
        )
        .unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn a_step_leaves_the_car_lifted_by_the_step() {
        let mut p = Parameters::default();
        p.road.source = RoadSource::Step;
        let model = HalfCarModel::new(&p.vehicle);
        let road = Road::from_parameters(&p.road, None).unwrap();
        let r = simulate(
            &model,
            &road,
            10.0,
            p.vehicle.wheelbase(),
            1e-3,
            40.0,
            InitialState::Rest,
        )
        .unwrap();
        let last = r.values.last().unwrap();
        assert!((last[Signal::BodyBounce.index()] - p.road.event_height).abs() < 1e-6);
        assert!(last[Signal::BodyPitch.index()].abs() < 1e-6);
    }

    #[test]
    fn bad_steps_and_durations_are_refused() {
        let (model, road, speed, wheelbase) = default_case();
        for (dt, duration) in [
            (0.0, 1.0),
            (-1e-3, 1.0),
            (f64::NAN, 1.0),
            (1e-3, f64::INFINITY),
            (1e-3, -2.0),
            (1e-9, 1e3),
        ] {
            assert!(
                simulate(
                    &model,
                    &road,
                    speed,
                    wheelbase,
                    dt,
                    duration,
                    InitialState::Rest
                )
                .is_err(),
                "{dt} {duration}"
            );
        }
    }
}
