//! The whole-run path against the FMU path, in one run: `halfcar_core::simulation::simulate`
//! over 200,000 steps of 1 ms (every signal of every sample stored, timed as
//! `halfcar simulate --timing` times it: the call, setup included) against a master that
//! does 200,000 fmi2DoStep of 1 ms through the C ABI, each followed by one fmi2GetReal of
//! all 20 outputs (timed over the steps: the instance is made before). Both on the default
//! car and random road, both one exact step and every signal per step. The rounds of the
//! two alternate, so that a change of load touches both; each prints its best and its
//! median round, and the last line the ratio of the bests.
//!
//! `cargo bench -p halfcar-fmu --bench whole_run`

use std::ffi::CString;
use std::hint::black_box;
use std::time::Instant;

use fmi2_export::types::{fmi2Component, fmi2Status};
use fmi2_host::Host;
use halfcar_core::Parameters;
use halfcar_core::road::Road;
use halfcar_core::simulation::{InitialState, simulate};
use halfcar_fmu as fmu;

const STEPS: usize = 200_000;
const H: f64 = 1e-3;
const ROUNDS: usize = 9;

/// A co-simulation instance of the default car, initialized at time 0.
fn instance(host: &Host) -> fmi2Component {
    let name = CString::new("whole-run").unwrap();
    let guid = CString::new(fmu::guid()).unwrap();
    let callbacks = host.callbacks();
    // SAFETY: valid strings and callbacks that outlive the instance (the host does).
    unsafe {
        let instance = fmu::fmi2Instantiate(
            name.as_ptr(),
            1,
            guid.as_ptr(),
            std::ptr::null(),
            &raw const callbacks,
            0,
            0,
        );
        assert!(!instance.is_null());
        assert_eq!(
            fmu::fmi2SetupExperiment(instance, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            fmu::fmi2EnterInitializationMode(instance),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            fmu::fmi2ExitInitializationMode(instance),
            fmi2Status::fmi2OK
        );
        instance
    }
}

/// Seconds per step of the FMU path: fmi2DoStep at t = k·h, then every output read.
fn fmu_path(host: &Host) -> f64 {
    let outputs: Vec<u32> = fmu::variables::output_signals()
        .map(|s| {
            fmu::variables::Variable::Signal(s)
                .value_reference()
                .expect("an output")
        })
        .collect();
    let mut values = vec![0.0; outputs.len()];
    let instance = instance(host);
    let start = Instant::now();
    for k in 0..STEPS {
        // SAFETY: a live instance, arrays of the lengths passed.
        unsafe {
            let status = fmu::fmi2DoStep(instance, k as f64 * H, H, 1);
            let read = fmu::fmi2GetReal(
                instance,
                outputs.as_ptr(),
                outputs.len(),
                values.as_mut_ptr(),
            );
            black_box((status, read));
        }
        black_box(&values);
    }
    let elapsed = start.elapsed().as_secs_f64();
    assert!(values.iter().all(|v| v.is_finite()));
    // SAFETY: the instance is live and not used after.
    unsafe { fmu::fmi2FreeInstance(instance) };
    elapsed / STEPS as f64
}

/// Seconds per step of the whole-run path, as `halfcar simulate --timing` measures it (the
/// CLI's default start on a random road: the steady state). The response is dropped after
/// the clock stops, as the CLI drops it after writing it.
fn whole_run(p: &Parameters, road: &Road) -> f64 {
    let start = Instant::now();
    let response = simulate(
        p,
        road,
        H,
        STEPS as f64 * H,
        InitialState::SteadyState,
        None,
    )
    .unwrap();
    let elapsed = start.elapsed().as_secs_f64();
    assert_eq!(response.values.len(), STEPS + 1);
    drop(black_box(response));
    elapsed / STEPS as f64
}

fn best_and_median(mut times: Vec<f64>) -> (f64, f64) {
    times.sort_by(f64::total_cmp);
    (times[0] * 1e9, times[times.len() / 2] * 1e9)
}

fn main() {
    // `cargo test --benches` runs this with `--test`: one short round is enough there.
    let rounds = if std::env::args().any(|a| a == "--bench") {
        ROUNDS
    } else {
        1
    };
    let host = Host::new();
    let p = Parameters::default();
    let road = Road::from_parameters(&p.road, None).unwrap();
    let (mut fmu_times, mut run_times) = (Vec::new(), Vec::new());
    for _ in 0..rounds {
        fmu_times.push(fmu_path(&host));
        run_times.push(whole_run(&p, &road));
    }
    let (fmu_best, fmu_median) = best_and_median(fmu_times);
    let (run_best, run_median) = best_and_median(run_times);
    println!(
        "{STEPS} steps of 1 ms, {rounds} rounds each: FMU doStep + fmi2GetReal of all 20 \
         outputs {fmu_best:.1} ns/step (median {fmu_median:.1}); simulate {run_best:.1} ns/step \
         (median {run_median:.1}); whole run / FMU path {:.2} x (medians {:.2} x)",
        run_best / fmu_best,
        run_median / fmu_median
    );
}
