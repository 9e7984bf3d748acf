//! Speed of the core, measured (never asserted in tests). Figures to read:
//! - `step/*`: one simulation step, defaults, dt = 1 ms, 100 m at 20 m/s (5001 samples),
//!   road evaluation and all 22 outputs included; the throughput line gives steps/s.
//!   `step/state_update_only` is the in-run baseline: the bare Φ·x + Γ·u update.
//!   `simulate_semi_active` is the same run with a semi-active skyhook damper (the law
//!   evaluated every step); `simulate_with_force_input` with a constant actuator force.
//! - `analysis/whole_default`: modes + statics + 400-point FRF + 5 s simulation + metrics.
//! - `road/synthesis_1km_1cm_1000_harmonics`: synthesis and 100 001 samples.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use halfcar_core::frequency::{Excitation, FrequencyResponse, log_grid};
use halfcar_core::inputs::InputSeries;
use halfcar_core::metrics::{spectral_metrics, time_metrics};
use halfcar_core::model::{RoadInput, State};
use halfcar_core::modes::modes;
use halfcar_core::road::{HarmonicRoad, Road, RoadPsd};
use halfcar_core::simulation::{InitialState, simulate};
use halfcar_core::statics::StaticEquilibrium;
use halfcar_core::stepper::Discretization;
use halfcar_core::{Analysis, AnalysisOptions, ControlLaw, HalfCarModel, Parameters};

fn step(c: &mut Criterion) {
    let p = Parameters::default();
    let model = HalfCarModel::passive(&p.vehicle);
    let road = Road::from_parameters(&p.road, None).unwrap();
    let (speed, wheelbase, dt) = (p.road.speed, p.vehicle.wheelbase(), 1e-3);
    let duration = p.road.length / speed;
    let samples = (duration / dt).round() as u64 + 1;
    let mut group = c.benchmark_group("step");
    group.throughput(Throughput::Elements(samples));
    let run = |p: &Parameters, inputs: Option<&InputSeries>| {
        simulate(
            p,
            black_box(&road),
            dt,
            duration,
            InitialState::Rest,
            inputs,
        )
        .unwrap()
    };
    group.bench_function("simulate_default_road", |b| b.iter(|| run(&p, None)));
    let mut semi_active = p.clone();
    semi_active.control.law = ControlLaw::Skyhook;
    semi_active.control.semi_active = true;
    group.bench_function("simulate_semi_active", |b| {
        b.iter(|| run(&semi_active, None));
    });
    let force = InputSeries::from_csv_str("time,front.actuatorForce\n0,300\n10,300\n").unwrap();
    group.bench_function("simulate_with_force_input", |b| {
        b.iter(|| run(&p, Some(&force)));
    });
    group.bench_function("stepper_new", |b| {
        b.iter(|| {
            halfcar_core::stepper::Stepper::new(black_box(&p), road.clone(), dt, 0.0).unwrap()
        });
    });
    group.bench_function("discretize", |b| {
        b.iter(|| Discretization::new(black_box(&model), dt).unwrap());
    });
    let step = Discretization::new(&model, dt).unwrap();
    let inputs = road.tyre_inputs(speed, wheelbase, dt, samples as usize);
    group.bench_function("state_update_only", |b| {
        b.iter(|| {
            let mut x = State::zeros();
            for w in black_box(&inputs).windows(2) {
                x = step.advance(&x, &w[0], &w[1], None);
            }
            x
        });
    });
    group.bench_function("road_by_direct_cosines", |b| {
        b.iter(|| {
            (0..samples)
                .map(|k| {
                    let x = speed * dt * k as f64;
                    RoadInput::from([road.elevation(x), road.elevation(x - wheelbase)])
                })
                .fold(0.0, |acc, u| acc + u[0])
        });
    });
    group.finish();
}

fn analysis(c: &mut Criterion) {
    let p = Parameters::default();
    let options = AnalysisOptions::default();
    c.bench_function("analysis/whole_default", |b| {
        b.iter(|| Analysis::run(black_box(&p), None, &options).unwrap());
    });
    // Its parts, to see where the time goes.
    let model = HalfCarModel::passive(&p.vehicle);
    let statics = StaticEquilibrium::new(&p.vehicle);
    let wheelbase = p.vehicle.wheelbase();
    let excitation = Excitation::Road {
        delay: wheelbase / p.road.speed,
    };
    let grid = log_grid(0.1, 25.0, 400).unwrap();
    c.bench_function("analysis/modes", |b| b.iter(|| modes(black_box(&model))));
    c.bench_function("analysis/frf_400_points", |b| {
        b.iter(|| FrequencyResponse::compute(black_box(&model), excitation, &grid));
    });
    let Road::Harmonic(road) = Road::from_parameters(&p.road, None).unwrap() else {
        unreachable!("the default road is random")
    };
    let band = (road.band.0 * p.road.speed, road.band.1 * p.road.speed);
    c.bench_function("analysis/spectral_metrics", |b| {
        b.iter(|| {
            spectral_metrics(
                black_box(&model),
                &statics,
                &road.psd,
                p.road.speed,
                wheelbase,
                band,
            )
        });
    });
    let run = simulate(
        &p,
        &Road::Harmonic(road.clone()),
        1e-3,
        5.0,
        InitialState::SteadyState,
        None,
    )
    .unwrap();
    c.bench_function("analysis/time_metrics_5s", |b| {
        b.iter(|| time_metrics(black_box(&run), &statics));
    });
}

fn road(c: &mut Criterion) {
    let psd = RoadPsd::Gillespie {
        roughness_magnitude: 3.8e-6,
        cutoff_wavenumber: 0.164,
    };
    c.bench_function("road/synthesis_1km_1cm_1000_harmonics", |b| {
        b.iter(|| {
            let road = HarmonicRoad::synthesize(psd, 1000.0, 1000, black_box(1), 0.0);
            road.sample(0.0, 0.01, 100_001)
        });
    });
}

criterion_group!(benches, step, analysis, road);
criterion_main!(benches);
