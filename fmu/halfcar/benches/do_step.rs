//! One 1 ms fmi2DoStep through the C ABI (the exported `extern "C"` functions), on the
//! default random road, with outputs read as a master would: the first sixteen, and all
//! twenty. Every ratio to read is between two lines of the same run.

use std::ffi::{CString, c_char, c_void};
use std::hint::black_box;

use criterion::{Criterion, criterion_group};
use fmi2_export::types::{fmi2CallbackFunctions, fmi2Component, fmi2Status};
use halfcar_fmu as fmu;

/// A silent logger. Rust cannot define a C-variadic function on stable, so this one takes
/// the five fixed arguments only; on x86-64 (System V) a variadic call passes those exactly
/// as a plain call does, which is also how Python's ctypes loggers (fmpy's) work.
unsafe extern "C" fn logger(
    _env: *mut c_void,
    _name: *const c_char,
    _status: fmi2Status,
    _category: *const c_char,
    _message: *const c_char,
) {
}

type VariadicLogger =
    unsafe extern "C" fn(*mut c_void, *const c_char, fmi2Status, *const c_char, *const c_char, ...);
type PlainLogger =
    unsafe extern "C" fn(*mut c_void, *const c_char, fmi2Status, *const c_char, *const c_char);

unsafe extern "C" fn allocate(n: usize, size: usize) -> *mut c_void {
    unsafe { fmi2_export::libc::calloc(n, size) }
}

unsafe extern "C" fn free(p: *mut c_void) {
    unsafe { fmi2_export::libc::free(p) }
}

/// A co-simulation instance of the default car, initialized at time 0.
fn instance(callbacks: &fmi2CallbackFunctions) -> fmi2Component {
    let name = CString::new("bench").unwrap();
    let guid = CString::new(fmu::guid()).unwrap();
    unsafe {
        let instance = fmu::fmi2Instantiate(
            name.as_ptr(),
            1,
            guid.as_ptr(),
            std::ptr::null(),
            callbacks,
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

fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        // SAFETY: see `logger`.
        logger: Some(unsafe {
            std::mem::transmute::<PlainLogger, VariadicLogger>(logger as PlainLogger)
        }),
        allocateMemory: Some(allocate),
        freeMemory: Some(free),
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

/// Every output of HalfCar.fmu (the first sixteen signals and the four controller signals),
/// in value-reference order.
fn output_value_references() -> Vec<u32> {
    fmu::variables::output_signals()
        .map(|s| {
            fmu::variables::Variable::Signal(s)
                .value_reference()
                .expect("an output")
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let callbacks = callbacks();
    let h = 1e-3;
    let vrs: Vec<u32> = (1..=16).collect();
    let mut values = [0.0; 16];
    unsafe {
        // A master that computes its time as t = k·h.
        let multiplying = instance(&callbacks);
        let mut step = 0u64;
        c.bench_function("fmi2DoStep 1 ms (default road), t = k·h", |b| {
            b.iter(|| {
                let status = fmu::fmi2DoStep(multiplying, step as f64 * h, h, 1);
                step += 1;
                black_box(status)
            });
        });
        // A master that adds up its time: off the grid by rounding after a few steps.
        let adding = instance(&callbacks);
        let mut time = 0.0;
        c.bench_function("fmi2DoStep 1 ms (default road), t += h", |b| {
            b.iter(|| {
                let status = fmu::fmi2DoStep(adding, time, h, 1);
                time += h;
                black_box(status)
            });
        });
        assert_eq!(fmu::fmi2DoStep(adding, time, h, 1), fmi2Status::fmi2OK);
        c.bench_function(
            "fmi2DoStep 1 ms + fmi2GetReal of the 16 outputs, t = k·h",
            |b| {
                b.iter(|| {
                    let status = fmu::fmi2DoStep(multiplying, step as f64 * h, h, 1);
                    step += 1;
                    fmu::fmi2GetReal(multiplying, vrs.as_ptr(), vrs.len(), values.as_mut_ptr());
                    black_box((status, values[0]))
                });
            },
        );
        // Every output: the sixteen above and the four controller signals (27–30).
        let outputs = output_value_references();
        let mut all = vec![0.0; outputs.len()];
        c.bench_function(
            "fmi2DoStep 1 ms + fmi2GetReal of all 20 outputs, t = k·h",
            |b| {
                b.iter(|| {
                    let status = fmu::fmi2DoStep(multiplying, step as f64 * h, h, 1);
                    step += 1;
                    fmu::fmi2GetReal(
                        multiplying,
                        outputs.as_ptr(),
                        outputs.len(),
                        all.as_mut_ptr(),
                    );
                    black_box((status, all[0]))
                });
            },
        );
        assert_eq!(
            fmu::fmi2DoStep(multiplying, step as f64 * h, h, 1),
            fmi2Status::fmi2OK
        );
        assert!(all.iter().all(|v| v.is_finite()));
        fmu::fmi2FreeInstance(multiplying);
        fmu::fmi2FreeInstance(adding);
    }
}

/// Instruction counts instead of times: with `HALFCAR_COUNT=scenario:n` the binary runs n
/// iterations of one scenario and exits, for `valgrind --tool=callgrind`, whose counts do
/// not depend on the load of the machine. Two runs with different n give the cost of one
/// iteration without the setup.
fn count(spec: &str) {
    let (scenario, n) = spec.split_once(':').expect("HALFCAR_COUNT=scenario:n");
    let n: u64 = n.parse().expect("a count of iterations");
    let callbacks = callbacks();
    let h = 1e-3;
    let outputs = output_value_references();
    let mut values = vec![0.0; outputs.len()];
    unsafe {
        let c = instance(&callbacks);
        for step in 0..n {
            let status = fmu::fmi2DoStep(c, step as f64 * h, h, 1);
            if scenario == "get" {
                fmu::fmi2GetReal(c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr());
            }
            black_box((status, &values));
        }
        fmu::fmi2FreeInstance(c);
    }
}

criterion_group!(benches, bench);

fn main() {
    if let Ok(spec) = std::env::var("HALFCAR_COUNT") {
        count(&spec);
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
