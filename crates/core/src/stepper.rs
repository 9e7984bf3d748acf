//! The one incremental time stepper: `simulate`, the terminal UI and the FMUs all advance
//! the car through it, so that they agree by construction.
//!
//! The road is sampled at t_k = t_0 + k·h (h: the road-sample interval, the `--dt` of
//! `halfcar simulate`, `road.sampleInterval` of the FMU), front tyre at
//! x = start + V·(t − t_0), rear one wheelbase behind, and joined linearly between samples
//! (first-order hold). Every other input is a straight line from the time it was last set
//! with the slope given with it (zero if none). The linear model is then stepped exactly,
//! across every knot of the grid inside a step, so the result does not depend on how a
//! caller chops time into steps.
//!
//! A semi-active damper's force is computed from the state at each knot t_k and held until
//! t_k+1 (what a co-simulation master does with a controller FMU stepping at h).

use crate::control::Control;
use crate::discretize::{FirstOrderHold, MAX_STEP_NORM, StepError, stiffest_row};
use crate::format::short_number;
use crate::model::{
    ForceInput, HalfCarModel, INPUTS, Input, InputKind, ROAD_INPUTS, RoadInput, SIGNALS, STATES,
    State, StateMatrix,
};
use crate::params::{Parameters, RoadSource};
use crate::road::Road;

/// Most road samples one call of [`Stepper::advance_to`] may cross: a longer advance is
/// refused at once rather than computed for minutes.
pub const MAX_SAMPLES_PER_ADVANCE: f64 = 1.0e7;
/// Most work one call of [`Stepper::advance_to`] or [`Stepper::advance_step`] may start, in
/// harmonic evaluations (road samples computed × harmonics summed per sample, each about
/// 2.5 ns on one core, so about one second). A random road whose period the sample grid
/// does not divide costs this per sample: with 100,000 harmonics a call may cross about
/// 4,000 samples (4 s at 1 ms); a longer one is refused at once with the reason rather than
/// run for minutes. A road kept as a table costs nothing per sample.
pub const MAX_WORK_PER_ADVANCE: f64 = 4e8;
/// Harmonic evaluations one chunk of road samples may take (about 0.1 s), so that filling
/// a chunk stays a small part of [`MAX_WORK_PER_ADVANCE`].
const CHUNK_WORK: usize = 40_000_000;
/// How many step lengths of partial segments are kept discretised.
const PARTIAL_CACHE: usize = 8;
/// Longest road period kept as a table of samples (16 bytes each: 16 MiB at most).
const MAX_PERIOD_TABLE: usize = 1 << 20;
/// Samples of a random road computed at once when no period table fits.
const CHUNK: usize = 4096;

/// One column of a matrix product written as a sum of columns, aligned to 32 bytes: each
/// load of a vector of two or four lanes is then aligned, which lets the compiler fold it
/// into the multiplication instead of a separate unaligned load.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(32))]
struct Lanes<const N: usize>([f64; N]);

/// y = Σ_j z_j·column_j, the product of a matrix held by columns with a vector: N
/// independent lanes, each summed in the order of the columns from zero. Written once;
/// [`columns_times`] runs it with the widest vectors the processor has.
// Always inlined: only a body inlined into [`sum_of_columns_avx`] is compiled for AVX.
#[allow(clippy::inline_always)]
#[inline(always)]
fn sum_of_columns<const N: usize, const J: usize>(
    columns: &[Lanes<N>; J],
    z: &[f64; J],
) -> [f64; N] {
    let mut y = [0.0; N];
    for (column, zj) in columns.iter().zip(z) {
        for (yi, c) in y.iter_mut().zip(&column.0) {
            *yi += c * zj;
        }
    }
    y
}

/// [`sum_of_columns`] compiled for AVX: four lanes per instruction instead of SSE2's two.
/// Without FMA each lane is still one rounded multiplication and one rounded addition in
/// the same order, so the result is the same bit for bit.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
fn sum_of_columns_avx<const N: usize, const J: usize>(
    columns: &[Lanes<N>; J],
    z: &[f64; J],
) -> [f64; N] {
    sum_of_columns(columns, z)
}

/// [`sum_of_columns`] on the widest vectors available: AVX where the processor has it
/// (found once, then a load of a cached flag), the baseline otherwise.
#[inline]
fn columns_times<const N: usize, const J: usize>(
    columns: &[Lanes<N>; J],
    z: &[f64; J],
) -> [f64; N] {
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx") {
        // SAFETY: the processor has AVX, checked just above.
        return unsafe { sum_of_columns_avx(columns, z) };
    }
    sum_of_columns(columns, z)
}

/// Every signal of x, the road and y, the lanes of the output product, at its place: the
/// states, the computed signals ([`COMPUTED_SIGNALS`]) and the road elevations, + 0.0 so
/// that a road at −0 reads +0, as it did when these rows of the identity were part of the
/// product (a sum from +0).
// Always inlined: stored from the registers the product leaves them in.
#[allow(clippy::inline_always)]
#[inline(always)]
fn place_signals(
    x: &[f64; STATES],
    road: &[f64; ROAD_INPUTS],
    y: &[f64; OUTPUT_LANES],
    out: &mut [f64; SIGNALS],
) {
    out[..STATES].copy_from_slice(x);
    for (v, i) in y.iter().zip(COMPUTED_SIGNALS) {
        out[i] = *v;
    }
    out[ROAD_SIGNAL] = road[0] + 0.0;
    out[ROAD_SIGNAL + 1] = road[1] + 0.0;
}

/// [`output_product`] on AVX: the three vectors of four lanes written explicitly (left to
/// itself the compiler splits the product by the runs it is stored to, into four vectors),
/// each lane the same multiplications and additions in the same order as
/// [`sum_of_columns`], so the same bits. Every signal is stored in whole vectors of four
/// but the last two, so that a copy of the block right after (the FMI layer's) loads each
/// vector from one store: a load that spans several smaller stores cannot take its value
/// from them and waits until they reach the cache. The finiteness is summed from the
/// registers.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
fn output_product_avx(
    columns: &[Lanes<OUTPUT_LANES>; STATES + ROAD_INPUTS],
    x: &[f64; STATES],
    road: &[f64; ROAD_INPUTS],
    out: &mut [f64; SIGNALS],
) -> bool {
    use std::arch::x86_64::{
        __m256d, _mm_add_pd, _mm_cvtsd_f64, _mm_loadu_pd, _mm_mul_pd, _mm_setzero_pd,
        _mm_storeu_pd, _mm_unpackhi_pd, _mm256_add_pd, _mm256_castpd256_pd128,
        _mm256_extractf128_pd, _mm256_insertf128_pd, _mm256_loadu_pd, _mm256_mul_pd,
        _mm256_set1_pd, _mm256_setzero_pd, _mm256_storeu_pd,
    };
    let mut y: [__m256d; OUTPUT_LANES / 4] = [_mm256_setzero_pd(); OUTPUT_LANES / 4];
    // z = [x, road], read where they are.
    for (column, zj) in columns.iter().zip(x.iter().chain(road)) {
        let b = _mm256_set1_pd(*zj);
        for (yk, c) in y.iter_mut().zip(column.0.as_chunks::<4>().0) {
            // SAFETY: four values of the column.
            let c = unsafe { _mm256_loadu_pd(c.as_ptr()) };
            *yk = _mm256_add_pd(*yk, _mm256_mul_pd(c, b));
        }
    }
    // SAFETY: four values of x each, the two of the road.
    let (x_low, x_high, road) = unsafe {
        (
            _mm256_loadu_pd(x[..4].as_ptr()),
            _mm256_loadu_pd(x[4..].as_ptr()),
            _mm_add_pd(_mm_loadu_pd(road.as_ptr()), _mm_setzero_pd()),
        )
    };
    // Lanes 0–3 and 4–7 are runs of four signals; lanes 8–9 are the two signals before
    // the road elevations, stored with them; lanes 10–11 the last two.
    let [i0, i1, i2, i3] = [0, 4, 8, 10].map(|lane| COMPUTED_SIGNALS[lane]);
    let before_road = _mm256_insertf128_pd::<1>(y[2], road);
    // SAFETY: every store writes four or two values inside `out` (ranges checked by the
    // slicing), at the places the values stand for (`COMPUTED_SIGNALS` runs as used here,
    // which `the_computed_signals_are_placed_in_runs` checks).
    unsafe {
        _mm256_storeu_pd(out[..4].as_mut_ptr(), x_low);
        _mm256_storeu_pd(out[4..STATES].as_mut_ptr(), x_high);
        _mm256_storeu_pd(out[i0..i0 + 4].as_mut_ptr(), y[0]);
        _mm256_storeu_pd(out[i1..i1 + 4].as_mut_ptr(), y[1]);
        _mm256_storeu_pd(out[i2..i2 + 4].as_mut_ptr(), before_road);
        _mm_storeu_pd(
            out[i3..i3 + 2].as_mut_ptr(),
            _mm256_extractf128_pd::<1>(y[2]),
        );
    }
    // v·0 is ±0 for a finite v and NaN otherwise: one sum over z (the states and the road,
    // the other signals) and the lanes.
    let zero = _mm256_setzero_pd();
    let sum = [y[0], y[1], y[2], x_low, x_high]
        .iter()
        .fold(zero, |sum, v| _mm256_add_pd(sum, _mm256_mul_pd(*v, zero)));
    let pair = _mm_add_pd(_mm256_castpd256_pd128(sum), _mm256_extractf128_pd::<1>(sum));
    let pair = _mm_add_pd(pair, _mm_mul_pd(road, _mm_setzero_pd()));
    let high = _mm_unpackhi_pd(pair, pair);
    !(_mm_cvtsd_f64(pair) + _mm_cvtsd_f64(high)).is_nan()
}

/// Every signal of z = [x, road] written to `out` in [`crate::Signal::ALL`] order, the
/// product on the widest vectors available (as [`columns_times`]), and whether all are
/// finite.
#[inline]
fn output_product(
    columns: &[Lanes<OUTPUT_LANES>; STATES + ROAD_INPUTS],
    x: &[f64; STATES],
    road: &[f64; ROAD_INPUTS],
    out: &mut [f64; SIGNALS],
) -> bool {
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx") {
        // SAFETY: the processor has AVX, checked just above.
        return unsafe { output_product_avx(columns, x, road, out) };
    }
    let z = std::array::from_fn(|j| if j < STATES { x[j] } else { road[j - STATES] });
    let y = sum_of_columns(columns, &z);
    place_signals(x, road, &y, out);
    all_finite(&z) && all_finite(&y)
}

/// The exact discrete step of one length, split by input kind so that the passive car
/// with no force input pays nothing for the force columns.
#[derive(Debug, Clone, PartialEq)]
pub struct Discretization {
    /// Step length h, s.
    pub step: f64,
    /// Φ = exp(A·h).
    pub phi: StateMatrix,
    /// The columns of [Φ | Γ_hold(road) | Γ_ramp(road)], each contiguous: the step is then a
    /// sum of independent lanes (as the outputs are, see [`Stepper`]).
    road_columns: [Lanes<STATES>; STATES + 2 * ROAD_INPUTS],
    force_hold: nalgebra::SMatrix<f64, STATES, 4>,
    force_ramp: nalgebra::SMatrix<f64, STATES, 4>,
}

impl Discretization {
    /// The step of length `step` of `model` (first-order hold on every input).
    pub fn new(model: &HalfCarModel, step: f64) -> Result<Self, StepError> {
        let (row, norm) = stiffest_row(&model.a, step);
        if !(norm <= MAX_STEP_NORM) {
            return Err(StepError(format!(
                "the step size {} s is too large for the stiffest mode, the equation of \
                 `{}` (row {row} of A): ‖A·h‖ = {norm:.3e}, at most {MAX_STEP_NORM:e} \
                 (a time scale of {:.3e} s); the parameters are far outside a car's range, \
                 or the step must be shorter",
                short_number(step),
                crate::Signal::ALL[row].key(),
                step / norm
            )));
        }
        let hold = FirstOrderHold::<STATES, INPUTS>::new(&model.a, &model.b, step)?;
        Ok(Self {
            step,
            phi: hold.phi,
            road_columns: std::array::from_fn(|j| {
                Lanes(std::array::from_fn(|i| match j {
                    _ if j < STATES => hold.phi[(i, j)],
                    _ if j < STATES + ROAD_INPUTS => hold.gamma_hold[(i, j - STATES)],
                    _ => hold.gamma_ramp[(i, j - STATES - ROAD_INPUTS)],
                }))
            }),
            force_hold: hold.gamma_hold.fixed_columns::<4>(ROAD_INPUTS).into_owned(),
            force_ramp: hold.gamma_ramp.fixed_columns::<4>(ROAD_INPUTS).into_owned(),
        })
    }

    /// One step from `x` with the road going linearly from `road` to `road_next`, and the
    /// forces from `force` to `force_next` (`None`: zero throughout).
    // Always inlined: a call passes the state and both samples through memory and copies
    // the new state back, a third of the cost of the product around it.
    #[allow(clippy::inline_always)]
    #[inline(always)]
    pub fn advance(
        &self,
        x: &State,
        road: &RoadInput,
        road_next: &RoadInput,
        forces: Option<(&ForceInput, &ForceInput)>,
    ) -> State {
        let rise = road_next - road;
        let z = [
            x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], road[0], road[1], rise[0], rise[1],
        ];
        let mut next = State::from(columns_times(&self.road_columns, &z));
        if let Some((f, f_next)) = forces {
            next += self.force_hold * f + self.force_ramp * (f_next - f);
        }
        next
    }
}

/// A straight line in time: `value` at `since`, rising at `slope` per second.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Line {
    /// Value at `since`.
    pub value: f64,
    /// Time the value was set, s.
    pub since: f64,
    /// Slope, per second.
    pub slope: f64,
}

impl Line {
    /// The value at time `t`.
    #[inline]
    pub fn at(&self, t: f64) -> f64 {
        self.value + self.slope * (t - self.since)
    }
}

/// Where the road samples come from.
#[derive(Debug, Clone)]
enum RoadSamples {
    /// The road inputs are [`Line`]s set from outside (`road.source = external`).
    External,
    /// One period of the road on the grid: sample k is entry k mod M.
    Table(Vec<RoadInput>),
    /// Samples computed a chunk at a time (random roads whose period the grid does not
    /// divide, and every other road).
    Chunked {
        road: Road,
        start: i64,
        chunk: Vec<RoadInput>,
    },
}

/// The car on its road, advancing in time.
#[derive(Debug, Clone)]
pub struct Stepper {
    model: HalfCarModel,
    control: Control,
    speed: f64,
    wheelbase: f64,
    road_start: f64,
    interval: f64,
    start_time: f64,
    full: Discretization,
    partial: Vec<Discretization>,
    samples: RoadSamples,
    time: f64,
    x: State,
    /// Inputs set from outside (road inputs only count with the external source).
    lines: [Line; INPUTS],
    /// The semi-active force of the interval that starts at knot k: (k, [front, rear]).
    held: Option<(i64, [f64; 2])>,
    /// Column j of [C_y | D_y(road)] as one contiguous array: y = Σ_j z_j·column_j with
    /// z = [x, road] is a sum of independent lanes, which the compiler vectorises (a dot
    /// product per row is a chain of dependent additions, and nalgebra's generic 22×8
    /// product is not inlined). The first STATES signals are the states themselves (rows
    /// of the identity, no feedthrough) and the two road elevations are the road inputs,
    /// so only the other [`OUTPUT_LANES`] rows are computed: whole vectors of four, with no
    /// padding. The force columns apart, used only when a force acts.
    output_columns: [Lanes<OUTPUT_LANES>; STATES + ROAD_INPUTS],
    output_force: nalgebra::SMatrix<f64, SIGNALS, 4>,
    /// The outputs at the current time and state, once computed (a master reads them one
    /// value reference at a time); valid while `outputs_valid`, cleared by every change.
    outputs: [f64; SIGNALS],
    outputs_valid: bool,
    /// Whether every one of `outputs` is finite, found when they are computed (once per
    /// state, not at every read of them).
    outputs_finite: bool,
    /// The knot k the current time is on (t = t_k), when it is known without a division,
    /// and the road there (internal sources): the step from it and the outputs at it need
    /// that sample, which the step to it computed.
    knot: Option<(i64, RoadInput)>,
    /// The two road samples looked up last, (k, value): a step from knot k to k+1 needs
    /// sample k again, which the previous step looked up as its k+1.
    recent: [(i64, RoadInput); 2],
    /// The last entry of a road table looked up, (k, k mod M): the next sample's entry is
    /// the one after it, without the division of k mod M.
    cursor: (i64, usize),
    /// Whether a force acts: a semi-active damper, or a force input that is not zero (kept
    /// with the inputs, as every step and every output read asks).
    forces_active: bool,
}

/// The first of the two road elevations among the signals (front, then rear): the road
/// inputs themselves, copied rather than computed.
const ROAD_SIGNAL: usize = crate::Signal::FrontRoadElevation as usize;
/// The signals the output product computes: those after the states but the road
/// elevations (12: three vectors of four).
const OUTPUT_LANES: usize = SIGNALS - STATES - ROAD_INPUTS;
/// The signal each lane of the output product computes: two runs of four (the first
/// signals after the states, the first after the road elevations), then the two left
/// before the road elevations and the two left at the end, so that every vector of four
/// lanes is stored in at most two pieces.
const COMPUTED_SIGNALS: [usize; OUTPUT_LANES] = {
    let mut lanes = [0; OUTPUT_LANES];
    let after_road = ROAD_SIGNAL + ROAD_INPUTS;
    let mut i = 0;
    while i < 4 {
        lanes[i] = STATES + i;
        lanes[4 + i] = after_road + i;
        i += 1;
    }
    let mut i = 0;
    while i < 2 {
        lanes[8 + i] = STATES + 4 + i;
        lanes[10 + i] = after_road + 4 + i;
        i += 1;
    }
    lanes
};

/// Whether the two road elevations are the road inputs: rows of C_y zero, of D_y the
/// rows of the identity on the road columns.
fn road_signals_are_the_road_inputs(model: &HalfCarModel) -> bool {
    (0..ROAD_INPUTS).all(|i| {
        (0..STATES).all(|j| model.c[(ROAD_SIGNAL + i, j)] == 0.0)
            && (0..INPUTS).all(|j| model.d[(ROAD_SIGNAL + i, j)] == if i == j { 1.0 } else { 0.0 })
    })
}

/// Whether signal i < STATES is state i itself: row i of C_y is e_i, of D_y zero.
fn states_are_the_first_signals(model: &HalfCarModel) -> bool {
    (0..STATES).all(|i| {
        (0..STATES).all(|j| model.c[(i, j)] == if i == j { 1.0 } else { 0.0 })
            && (0..INPUTS).all(|j| model.d[(i, j)] == 0.0)
    })
}

/// How close to a knot, in sample intervals, counts as on it: a billionth of an interval,
/// or a few ulps of the position far out in time.
fn knot_tolerance(position: f64) -> f64 {
    1e-9_f64.max(8.0 * f64::EPSILON * position.abs())
}

/// The rounding of a time near `start_time`, in sample intervals: with a start far from 0
/// the time t = t_0 + k·h carries ulps of t_0 that the position alone does not show (with
/// t_0 = 1e7 s and h = 1 ms, 1.9e-6 of an interval, so that a knot was never recognised
/// and a partial step would loop for ever). 0 for t_0 = 0.
fn start_tolerance(start_time: f64, interval: f64) -> f64 {
    8.0 * f64::EPSILON * start_time.abs() / interval
}

/// Whether every value is finite: v·0 is ±0 for a finite v and NaN otherwise, and NaN
/// survives a sum, so one sum of independent lanes (which the compiler vectorises) answers
/// without a branch per value.
#[inline]
fn all_finite(values: &[f64]) -> bool {
    let (pairs, rest) = values.as_chunks::<2>();
    let mut lanes = [0.0; 2];
    for pair in pairs {
        for (lane, v) in lanes.iter_mut().zip(pair) {
            *lane += v * 0.0;
        }
    }
    let tail: f64 = rest.iter().map(|v| v * 0.0).sum();
    !(lanes[0] + lanes[1] + tail).is_nan()
}

impl Stepper {
    /// A stepper for `params` over `road` (built by the caller, so that a profile can be
    /// loaded), sampled every `interval` seconds from `start_time`, at rest. The model is
    /// the closed loop of an active controller, or the plant of a semi-active one.
    pub fn new(
        params: &Parameters,
        road: Road,
        interval: f64,
        start_time: f64,
    ) -> Result<Self, StepError> {
        let model = HalfCarModel::new(&params.vehicle, &params.control);
        let full = Discretization::new(&model, interval)?;
        if !start_time.is_finite() {
            return Err(StepError(format!(
                "the start time must be a finite number of seconds, not {}",
                short_number(start_time)
            )));
        }
        // The knots t_0 + k·h are rounded to the ulps of t_0: beyond a thousandth of an
        // interval the grid is not a grid any more.
        if start_tolerance(start_time, interval) > 1e-3 {
            return Err(StepError(format!(
                "the start time {} s is too far from 0 for road samples every {} s: its \
                 rounding is more than a thousandth of a sample interval",
                short_number(start_time),
                short_number(interval)
            )));
        }
        if let Road::Harmonic(h) = &road {
            // Σ|A_i| bounds the elevation: if it overflows, so may every sample.
            let bound: f64 = h.amplitudes.iter().map(|a| a.abs()).sum();
            if !bound.is_finite() {
                return Err(StepError(format!(
                    "the random road is not finite (the sum of its {} harmonic amplitudes is \
                     {bound}): road.G0, road.nu0, road.length and road.harmonics give a road \
                     outside the range of numbers",
                    h.amplitudes.len()
                )));
            }
        }
        let speed = params.road.speed;
        let wheelbase = params.vehicle.wheelbase();
        let road_start = road.start();
        let samples = if params.road.source == RoadSource::External {
            RoadSamples::External
        } else {
            match &road {
                Road::Harmonic(h) => h
                    .periodic_pairs(speed * interval, wheelbase, MAX_PERIOD_TABLE)
                    .map(RoadSamples::Table),
                _ => None,
            }
            .unwrap_or(RoadSamples::Chunked {
                road,
                start: 0,
                chunk: Vec::new(),
            })
        };
        debug_assert!(states_are_the_first_signals(&model));
        debug_assert!(road_signals_are_the_road_inputs(&model));
        let output_columns = std::array::from_fn(|j| {
            Lanes(std::array::from_fn(|lane| {
                let i = COMPUTED_SIGNALS[lane];
                if j < STATES {
                    model.c[(i, j)]
                } else {
                    model.d[(i, j - STATES)]
                }
            }))
        });
        let output_force = model.d.fixed_columns::<4>(ROAD_INPUTS).into_owned();
        Ok(Self {
            output_columns,
            output_force,
            outputs: [0.0; SIGNALS],
            outputs_valid: false,
            outputs_finite: true,
            knot: None,
            recent: [(i64::MIN, RoadInput::zeros()); 2],
            cursor: (0, 0),
            forces_active: params.control.is_semi_active(),
            model,
            control: params.control,
            speed,
            wheelbase,
            road_start,
            interval,
            start_time,
            full,
            partial: Vec::new(),
            samples,
            time: start_time,
            x: State::zeros(),
            lines: [Line {
                since: start_time,
                ..Line::default()
            }; INPUTS],
            held: None,
        })
        .map(|mut stepper: Self| {
            let road = stepper.sample(0);
            stepper.knot = Some((0, road));
            stepper
        })
    }

    /// The model stepped (closed loop when active).
    pub fn model(&self) -> &HalfCarModel {
        &self.model
    }

    /// The road-sample interval h, s.
    pub fn interval(&self) -> f64 {
        self.interval
    }

    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Current state x = [q, q̇].
    pub fn state(&self) -> &State {
        &self.x
    }

    /// Replaces the state (a start value, a steady state, or model exchange).
    pub fn set_state(&mut self, x: State) {
        self.x = x;
        self.held = None;
        self.outputs_valid = false;
    }

    /// Model exchange: moves the clock to `time` without stepping the state.
    pub fn set_time(&mut self, time: f64) {
        self.time = time;
        self.knot = None;
        self.held = None;
        self.outputs_valid = false;
    }

    /// The line an input follows now.
    pub fn input_line(&self, input: InputKind) -> Line {
        self.lines[input.index()]
    }

    /// Sets an input to `value` now, rising at `slope` per second from here on.
    pub fn set_input(&mut self, input: InputKind, value: f64, slope: f64) {
        self.restore_input_line(
            input,
            Line {
                value,
                since: self.time,
                slope,
            },
        );
    }

    /// Puts back a line as [`Stepper::input_line`] gave it (a restored saved state).
    pub fn restore_input_line(&mut self, input: InputKind, line: Line) {
        self.outputs_valid = false;
        self.lines[input.index()] = line;
        self.forces_active = self.control.is_semi_active()
            || self.lines[ROAD_INPUTS..]
                .iter()
                .any(|l| l.value != 0.0 || l.slope != 0.0);
    }

    /// The semi-active force held over the interval now, if one was computed: (k, [front,
    /// rear]) for the interval from knot k.
    pub fn held_forces_now(&self) -> Option<(i64, [f64; 2])> {
        self.held
    }

    /// Puts back what [`Stepper::held_forces_now`] gave (a restored saved state).
    pub fn restore_held_forces(&mut self, held: (i64, [f64; 2])) {
        self.outputs_valid = false;
        self.held = Some(held);
    }

    /// Whether the road comes from the road inputs (`road.source = external`).
    pub fn external_road(&self) -> bool {
        matches!(self.samples, RoadSamples::External)
    }

    /// Where time `t` is on the road-sample grid: the index k with t_k ≤ t < t_k+1, the
    /// fraction of the interval past t_k, and whether t is on t_k (within rounding).
    /// [`knot_tolerance`], widened by the rounding of the start time.
    fn knot_tolerance(&self, position: f64) -> f64 {
        knot_tolerance(position).max(start_tolerance(self.start_time, self.interval))
    }

    fn grid_position(&self, t: f64) -> (i64, f64, bool) {
        let s = (t - self.start_time) / self.interval;
        let nearest = s.round();
        if (s - nearest).abs() <= self.knot_tolerance(s) {
            (nearest as i64, 0.0, true)
        } else {
            let k = s.floor();
            (k as i64, s - k, false)
        }
    }

    /// Harmonics summed for each road sample computed (0 for a table or the external road,
    /// 1 for a road that is not a sum of harmonics).
    fn harmonics_per_sample(&self) -> usize {
        match &self.samples {
            RoadSamples::External | RoadSamples::Table(_) => 0,
            RoadSamples::Chunked {
                road: Road::Harmonic(h),
                ..
            } => h.amplitudes.len().max(1),
            RoadSamples::Chunked { .. } => 1,
        }
    }

    /// The knot k of the interval the current time is in: the knot counter when the time
    /// is on a knot, else from the grid.
    fn knot_now(&self) -> i64 {
        self.knot
            .map_or_else(|| self.grid_position(self.time).0, |(k, _)| k)
    }

    /// Road under the tyres at knot k (internal sources).
    #[inline]
    fn sample(&mut self, k: i64) -> RoadInput {
        // The next knot of a road table, as every step asks: the entry after the last one
        // looked up, wrapping, without the division of k mod M.
        if let RoadSamples::Table(table) = &self.samples {
            let (last, entry) = self.cursor;
            if k == last + 1 {
                let next = if entry + 1 == table.len() {
                    0
                } else {
                    entry + 1
                };
                self.cursor = (k, next);
                return table[next];
            }
        }
        self.sample_elsewhere(k)
    }

    /// [`Stepper::sample`] of any other knot.
    #[inline(never)]
    fn sample_elsewhere(&mut self, k: i64) -> RoadInput {
        if let RoadSamples::Table(table) = &self.samples {
            // A table entry costs less than the search of `recent`.
            let (last, entry) = self.cursor;
            let entry = if k == last {
                entry
            } else {
                let m = i64::try_from(table.len()).expect("a table length fits i64");
                usize::try_from(k.rem_euclid(m)).expect("non-negative")
            };
            self.cursor = (k, entry);
            return table[entry];
        }
        if let Some((_, u)) = self.recent.iter().find(|(j, _)| *j == k) {
            return *u;
        }
        let u = self.look_up(k);
        let older = usize::from(self.recent[1].0 < self.recent[0].0);
        self.recent[older] = (k, u);
        u
    }

    /// Samples computed at once for a chunked road: [`CHUNK`], fewer for a road of many
    /// harmonics (at least 16).
    fn chunk_len(&self) -> usize {
        (CHUNK_WORK / self.harmonics_per_sample().max(1)).clamp(16, CHUNK)
    }

    fn look_up(&mut self, k: i64) -> RoadInput {
        let dx = self.speed * self.interval;
        let n = self.chunk_len();
        match &mut self.samples {
            RoadSamples::External => RoadInput::zeros(),
            RoadSamples::Table(_) => unreachable!("a table is read by `sample`"),
            RoadSamples::Chunked { road, start, chunk } => {
                let offset = k - *start;
                if offset < 0 || offset >= i64::try_from(chunk.len()).expect("a chunk fits i64") {
                    *start = k;
                    let x0 = self.road_start + dx * k as f64;
                    *chunk = match road {
                        Road::Harmonic(h) => h.sample_pair(x0, dx, n, self.wheelbase),
                        other => (0..n)
                            .map(|i| {
                                let x = x0 + dx * i as f64;
                                RoadInput::from([
                                    other.elevation(x),
                                    other.elevation(x - self.wheelbase),
                                ])
                            })
                            .collect(),
                    };
                }
                chunk[usize::try_from(k - *start).expect("in the chunk")]
            }
        }
    }

    /// Road under the tyres at time `t`.
    #[inline]
    fn road_at(&mut self, t: f64) -> RoadInput {
        // At the knot the time is on, the sample the step to it looked up.
        if let Some((_, road)) = self.knot
            && t == self.time
            && !self.external_road()
        {
            return road;
        }
        self.road_elsewhere(t)
    }

    /// [`Stepper::road_at`] off the current knot, or from the road inputs.
    #[inline(never)]
    fn road_elsewhere(&mut self, t: f64) -> RoadInput {
        if self.external_road() {
            return RoadInput::from([self.lines[0].at(t), self.lines[1].at(t)]);
        }
        let (k, fraction, on_knot) = self.grid_position(t);
        let u0 = self.sample(k);
        if on_knot {
            return u0;
        }
        let u1 = self.sample(k + 1);
        u0 + (u1 - u0) * fraction
    }

    /// The force inputs set from outside at time `t`.
    fn external_forces(&self, t: f64) -> ForceInput {
        ForceInput::from_fn(|j, _| self.lines[ROAD_INPUTS + j].at(t))
    }

    /// The semi-active strut forces for the interval starting at knot `k`, computed from
    /// the state now on first use and kept for the rest of the interval.
    fn held_forces(&mut self, k: i64) -> [f64; 2] {
        match self.held {
            Some((j, f)) if j == k => f,
            _ => {
                let f = self.model.semi_active_forces(&self.control, &self.x);
                self.held = Some((k, f));
                f
            }
        }
    }

    /// Every input at the current time: road, external forces, and (semi-active) the
    /// damper force held over the current interval.
    pub fn input_now(&mut self) -> Input {
        let t = self.time;
        let road = self.road_at(t);
        let mut forces = self.external_forces(t);
        if self.control.is_semi_active() {
            let k = self.knot_now();
            let [front, rear] = self.held_forces(k);
            forces[0] += front;
            forces[1] += rear;
        }
        let mut u = Input::zeros();
        u.fixed_rows_mut::<ROAD_INPUTS>(0).copy_from(&road);
        u.fixed_rows_mut::<4>(ROAD_INPUTS).copy_from(&forces);
        u
    }

    /// Every signal now, in [`crate::Signal::ALL`] order (computed once per time and state).
    #[inline]
    pub fn outputs(&mut self) -> &[f64; SIGNALS] {
        if !self.outputs_valid {
            self.compute_outputs();
        }
        &self.outputs
    }

    /// [`Stepper::outputs`] when every one is finite, `None` when one is not (a state or
    /// input so large that a product overflowed). Whether they are is found once per state,
    /// with them, so a caller that may hand out only finite values (the FMI layer) need not
    /// check each one at every read.
    #[inline]
    pub fn finite_outputs(&mut self) -> Option<&[f64; SIGNALS]> {
        if !self.outputs_valid {
            self.compute_outputs();
        }
        self.outputs_finite.then_some(&self.outputs)
    }

    /// Fills [`Stepper::outputs`] for the current time and state. Inlined into the read:
    /// without a force it is the road at the knot and the product; with one, a call.
    #[inline]
    fn compute_outputs(&mut self) {
        if self.forces_act() {
            self.compute_outputs_with_forces();
        } else {
            let road = self.road_at(self.time);
            self.compute_outputs_of(road);
        }
        self.outputs_valid = true;
    }

    /// [`Stepper::compute_outputs`] when a force acts: its feedthrough added.
    #[inline(never)]
    fn compute_outputs_with_forces(&mut self) {
        let u = self.input_now();
        self.compute_outputs_of(u.fixed_rows::<ROAD_INPUTS>(0).into_owned());
        let forces = u.fixed_rows::<4>(ROAD_INPUTS).into_owned();
        for (y, extra) in self
            .outputs
            .iter_mut()
            .zip((self.output_force * forces).iter())
        {
            *y += extra;
        }
        self.outputs_finite = all_finite(&self.outputs);
    }

    /// The outputs of the state and `road`, without a force.
    #[inline]
    fn compute_outputs_of(&mut self, road: RoadInput) {
        let x: &[f64; STATES] = self.x.as_slice().try_into().expect("STATES values");
        let road = [road[0], road[1]];
        self.outputs_finite = output_product(&self.output_columns, x, &road, &mut self.outputs);
    }

    /// ẋ now. Reading it changes nothing: a semi-active force is the one held over the
    /// current interval. In model exchange every new state or time ([`Stepper::set_state`],
    /// [`Stepper::set_time`]) drops the held force, so there it follows the state.
    pub fn derivatives(&mut self) -> State {
        let u = self.input_now();
        self.model.a * self.x + self.model.b * u
    }

    /// du/dt going forward from now: the road's slope over the current interval (or the
    /// road inputs' slopes) and the force inputs' slopes.
    pub fn input_slope_now(&mut self) -> Input {
        let mut slope = Input::from_fn(|j, _| self.lines[j].slope);
        if !self.external_road() {
            let k = self.knot_now();
            let road = (self.sample(k + 1) - self.sample(k)) / self.interval;
            slope.fixed_rows_mut::<ROAD_INPUTS>(0).copy_from(&road);
        }
        slope
    }

    /// The step of `length`: the full interval, or a partial one from the cache (built
    /// and kept on first use).
    fn discretization(&mut self, length: f64) -> Result<&Discretization, StepError> {
        if length == self.interval {
            return Ok(&self.full);
        }
        let found = self.partial.iter().position(|d| d.step == length);
        let i = if let Some(i) = found {
            i
        } else {
            let d = Discretization::new(&self.model, length)?;
            if self.partial.len() == PARTIAL_CACHE {
                self.partial.remove(0);
            }
            self.partial.push(d);
            self.partial.len() - 1
        };
        Ok(&self.partial[i])
    }

    /// Whether any force acts (external force inputs or a semi-active damper).
    #[inline]
    fn forces_act(&self) -> bool {
        self.forces_active
    }

    /// Advances from the current time to `end`, exactly for the inputs described in the
    /// module doc. On error nothing changes.
    pub fn advance_to(&mut self, end: f64) -> Result<(), StepError> {
        if !end.is_finite() {
            return Err(StepError(format!(
                "cannot advance to {} s: the time must be finite",
                short_number(end)
            )));
        }
        if end <= self.time {
            return Ok(());
        }
        let saved = (self.x, self.held, self.knot);
        let mut result = if self.external_road() && !self.control.is_semi_active() {
            self.knot = None;
            self.advance_in_one(end)
        } else {
            self.advance_over_grid(end)
        };
        if result.is_ok() && !all_finite(self.x.as_slice()) {
            result = Err(Self::not_finite(end));
        }
        match result {
            Ok(()) => {
                self.time = end;
                self.outputs_valid = false;
                Ok(())
            }
            Err(e) => {
                (self.x, self.held, self.knot) = saved;
                Err(e)
            }
        }
    }

    /// Advances by `step` from the current time, which the caller knows as `current` (a
    /// co-simulation master's communication point, equal to [`Stepper::time`] to rounding):
    /// the time is then `current + step`.
    ///
    /// From a knot, a step of a whole number n of sample intervals (to rounding: 4 ulps of
    /// n) crosses exactly the next n intervals, whatever rounding the clock carries. A
    /// master that adds up its time (t += h) drifts off the grid t_0 + k·h by rounding
    /// (1.7e-5 of an interval after 10^6 steps of 1 ms), which [`Stepper::advance_to`]
    /// would take for a partial step; here it takes the fixed-step path and gives the
    /// state of a master that computes t = t_0 + k·h, bit for bit.
    #[inline]
    pub fn advance_step(&mut self, current: f64, step: f64) -> Result<(), StepError> {
        let end = current + step;
        // The step of every fixed-step master: one interval from a knot on the road's own
        // samples. It is the loop below for n = 1, computed into a local state that is kept
        // only if finite, so that nothing is saved and put back.
        if step == self.interval
            && end.is_finite()
            && let Some((k, road)) = self.knot
            && !self.external_road()
        {
            let held = self.held;
            let (next, road_next) = self.next_interval(k, road);
            if !all_finite(next.as_slice()) {
                self.held = held;
                return Err(Self::not_finite(end));
            }
            self.x = next;
            self.knot = Some((k + 1, road_next));
            self.time = end;
            self.outputs_valid = false;
            return Ok(());
        }
        self.advance_steps(current, step)
    }

    /// [`Stepper::advance_step`] for every other step: several intervals, off the grid, or
    /// with the road inputs set from outside.
    #[inline(never)]
    fn advance_steps(&mut self, current: f64, step: f64) -> Result<(), StepError> {
        let end = current + step;
        // The usual step is one sample interval exactly: no division, no rounding (a call
        // of libm without SSE4.1).
        let one = step == self.interval;
        let intervals = if one {
            1.0
        } else {
            (step / self.interval).round()
        };
        let whole = one
            || (step.is_finite()
                && intervals >= 1.0
                && (step / self.interval - intervals).abs() <= 4.0 * f64::EPSILON * intervals);
        let Some((k, _)) = self
            .knot
            .filter(|_| whole && end.is_finite() && !self.external_road())
        else {
            return self.advance_to(end);
        };
        if !one {
            // One interval computes two samples and at most one chunk, far inside the
            // budget (`chunk_len` × harmonics is at most CHUNK_WORK, or 16 samples of
            // 100,000 harmonics); longer steps are checked.
            self.check_work(end, intervals + 1.0)?;
        }
        let saved = (self.x, self.held, self.knot, self.time);
        let n = intervals as i64;
        for j in 0..n {
            if j > 0 {
                self.time = self.start_time + (k + j) as f64 * self.interval;
            }
            self.advance_one_interval(k + j);
        }
        if !all_finite(self.x.as_slice()) {
            (self.x, self.held, self.knot, self.time) = saved;
            return Err(Self::not_finite(end));
        }
        self.time = end;
        self.outputs_valid = false;
        Ok(())
    }

    fn not_finite(end: f64) -> StepError {
        StepError(format!(
            "the state is no longer finite at {} s: the parameters or the inputs drive \
             the model out of the range where it is meaningful",
            short_number(end)
        ))
    }

    /// Refuses an advance to `end` over `samples` road samples when it is more work than
    /// one call may start.
    fn check_work(&self, end: f64, samples: f64) -> Result<(), StepError> {
        let interval = self.interval;
        if samples > MAX_SAMPLES_PER_ADVANCE {
            return Err(StepError(format!(
                "advancing to {} s crosses {} road samples of {} s; one advance may cross \
                 at most {MAX_SAMPLES_PER_ADVANCE:e} (take shorter steps or a longer sample \
                 interval)",
                short_number(end),
                short_number(samples),
                short_number(interval)
            )));
        }
        let harmonics = self.harmonics_per_sample();
        // The samples crossed, and at most one chunk filled beyond them.
        let samples = if harmonics > 0 {
            samples + self.chunk_len() as f64
        } else {
            samples
        };
        if samples * harmonics as f64 > MAX_WORK_PER_ADVANCE {
            return Err(StepError(format!(
                "advancing from {} s to {} s computes {} road samples of {harmonics} \
                 harmonics each ({:.2e} harmonic evaluations); one advance may start at most \
                 {MAX_WORK_PER_ADVANCE:e} (take steps of at most {:.3} s, fewer \
                 road.harmonics, or a speed and road.sampleInterval whose sample spacing \
                 divides road.length, which makes the road a table)",
                short_number(self.time),
                short_number(end),
                short_number(samples),
                samples * harmonics as f64,
                MAX_WORK_PER_ADVANCE / harmonics as f64 * interval
            )));
        }
        Ok(())
    }

    /// Every input is a straight line over the whole advance: one exact step.
    fn advance_in_one(&mut self, end: f64) -> Result<(), StepError> {
        let road = self.road_at(self.time);
        let road_end = self.road_at(end);
        let forces = self.external_forces(self.time);
        let forces_end = self.external_forces(end);
        let act = self.forces_act();
        let x = self.x;
        self.x = self.discretization(end - self.time)?.advance(
            &x,
            &road,
            &road_end,
            act.then_some((&forces, &forces_end)),
        );
        Ok(())
    }

    /// From knot k exactly to knot k+1: the step every fixed-step run takes, without the
    /// search of [`Stepper::advance_over_grid`].
    fn advance_one_interval(&mut self, k: i64) {
        let road = match self.knot {
            _ if self.external_road() => RoadInput::zeros(), // read from the road inputs
            Some((j, road)) if j == k => road,
            _ => self.sample(k),
        };
        let (x, road_next) = self.next_interval(k, road);
        self.x = x;
        self.knot = Some((k + 1, road_next));
    }

    /// The state at knot k+1 from the current one at knot k, whose road sample is `road`
    /// (internal sources; unused with the road inputs), and the road at k+1. Changes only the caches of road samples and
    /// the semi-active force held from knot k.
    #[inline]
    fn next_interval(&mut self, k: i64, road: RoadInput) -> (State, RoadInput) {
        let (road, road_next) = if self.external_road() {
            let t_next = self.start_time + (k + 1) as f64 * self.interval;
            (self.road_at(self.time), self.road_at(t_next))
        } else {
            (road, self.sample(k + 1))
        };
        let next = if self.forces_act() {
            let t_next = self.start_time + (k + 1) as f64 * self.interval;
            let mut forces = self.external_forces(self.time);
            let mut forces_next = self.external_forces(t_next);
            if self.control.is_semi_active() {
                let [front, rear] = self.held_forces(k);
                for f in [&mut forces, &mut forces_next] {
                    f[0] += front;
                    f[1] += rear;
                }
            }
            self.full
                .advance(&self.x, &road, &road_next, Some((&forces, &forces_next)))
        } else {
            self.full.advance(&self.x, &road, &road_next, None)
        };
        (next, road_next)
    }

    fn advance_over_grid(&mut self, end: f64) -> Result<(), StepError> {
        let interval = self.interval;
        let end_position = (end - self.start_time) / interval;
        if let Some((k, _)) = self.knot
            && (end_position - (k + 1) as f64).abs() <= self.knot_tolerance(end_position)
        {
            self.advance_one_interval(k);
            return Ok(());
        }
        let samples = ((end - self.time) / interval).ceil() + 1.0;
        self.check_work(end, samples)?;
        let semi_active = self.control.is_semi_active();
        let act = self.forces_act();
        let mut t = self.time;
        loop {
            let (k, fraction, on_knot) = self.grid_position(t);
            let here = k as f64 + fraction;
            if end_position - here <= self.knot_tolerance(end_position) {
                self.knot = if on_knot {
                    Some((k, self.sample(k)))
                } else {
                    None
                };
                break;
            }
            let reaches_next = end_position >= (k + 1) as f64 - self.knot_tolerance(end_position);
            let t_next = if reaches_next {
                self.start_time + (k + 1) as f64 * interval
            } else {
                end
            };
            // Every pass must move on; one that cannot is refused, never repeated.
            if t_next <= t {
                return Err(StepError(format!(
                    "cannot advance from {} s to {} s: the time does not move on by the \
                     sample interval of {} s at this size",
                    short_number(t),
                    short_number(end),
                    short_number(interval)
                )));
            }
            let (road, road_next) = if self.external_road() {
                (self.road_at(t), self.road_at(t_next))
            } else {
                let u0 = self.sample(k);
                let u1 = self.sample(k + 1);
                let start = if on_knot {
                    u0
                } else {
                    u0 + (u1 - u0) * fraction
                };
                let stop = if reaches_next {
                    u1
                } else {
                    u0 + (u1 - u0) * (end_position - k as f64)
                };
                (start, stop)
            };
            let (mut forces, mut forces_next) = if act {
                (self.external_forces(t), self.external_forces(t_next))
            } else {
                (ForceInput::zeros(), ForceInput::zeros())
            };
            if semi_active {
                let [front, rear] = self.held_forces(k);
                for f in [&mut forces, &mut forces_next] {
                    f[0] += front;
                    f[1] += rear;
                }
            }
            let length = if on_knot && reaches_next {
                interval
            } else {
                let stop_fraction = if reaches_next {
                    1.0
                } else {
                    end_position - k as f64
                };
                (stop_fraction - fraction) * interval
            };
            let x = self.x;
            self.x = self.discretization(length)?.advance(
                &x,
                &road,
                &road_next,
                act.then_some((&forces, &forces_next)),
            );
            t = t_next;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::ControlLaw;
    use crate::model::Signal;

    fn stepper(params: &Parameters) -> Stepper {
        let road = Road::from_parameters(&params.road, None).unwrap();
        Stepper::new(params, road, 1e-3, 0.0).unwrap()
    }

    fn semi_active() -> Parameters {
        let mut p = Parameters::default();
        p.control.law = ControlLaw::Skyhook;
        p.control.semi_active = true;
        p
    }

    /// Steps of any length, on or off the grid, give the state of steps along the grid:
    /// the road is defined by its samples, a held force by the knot it was computed at.
    #[test]
    fn how_time_is_chopped_does_not_change_the_result() {
        for params in [Parameters::default(), semi_active()] {
            let mut on_grid = stepper(&params);
            let mut chopped = stepper(&params);
            for s in [&mut on_grid, &mut chopped] {
                s.set_input(InputKind::BodyPitchMoment, 40.0, -25.0);
            }
            for k in 1..=1500 {
                on_grid.advance_to(f64::from(k) * 1e-3).unwrap();
            }
            // 0.37 ms, 1.9 ms, 0.05 ms, … : never a whole number of samples.
            let lengths: [f64; 5] = [3.7e-4, 1.9e-3, 5e-5, 7.77e-4, 2.3e-3];
            let mut t = 0.0_f64;
            let mut i = 0;
            while t < 1.5 - 1e-12 {
                t = (t + lengths[i % lengths.len()]).min(1.5);
                chopped.advance_to(t).unwrap();
                i += 1;
            }
            let scale = on_grid.state().norm();
            assert!(
                (on_grid.state() - chopped.state()).norm() <= 1e-11 * scale,
                "semi-active {}: {} vs {}",
                params.control.semi_active,
                on_grid.state(),
                chopped.state()
            );
        }
    }

    #[test]
    fn outputs_follow_every_change_of_input_state_and_time() {
        let mut s = stepper(&Parameters::default());
        let force = Signal::FrontActuatorForce.index();
        assert_eq!(s.outputs()[force], 0.0);
        s.set_input(InputKind::FrontActuatorForce, 120.0, 0.0);
        assert_eq!(s.outputs()[force], 120.0);
        let before = s.outputs()[Signal::BodyBounceAcceleration.index()];
        s.advance_to(0.01).unwrap();
        assert_ne!(s.outputs()[Signal::BodyBounceAcceleration.index()], before);
        let mut x = *s.state();
        x[0] += 0.01;
        s.set_state(x);
        assert_eq!(s.outputs()[Signal::BodyBounce.index()], x[0]);
    }

    /// The outputs are lent as finite only when every one is: after a state that makes a
    /// product overflow they are not, and after a finite one again they are.
    #[test]
    fn finite_outputs_are_the_outputs_when_every_one_is_finite() {
        let mut s = stepper(&Parameters::default());
        s.advance_step(0.0, 1e-3).unwrap();
        let outputs = *s.outputs();
        assert_eq!(s.finite_outputs(), Some(&outputs));
        // Finite states whose accelerations overflow.
        s.set_state(State::from_element(1e308));
        assert!(s.outputs().iter().any(|v| !v.is_finite()));
        assert_eq!(s.finite_outputs(), None);
        s.set_state(State::from_element(1e-3));
        let outputs = *s.outputs();
        assert!(outputs.iter().all(|v| v.is_finite()));
        assert_eq!(s.finite_outputs(), Some(&outputs));
    }

    /// The output product computes every signal after the states but the road elevations,
    /// each once, in runs of four and two as its vector stores assume.
    #[test]
    fn the_computed_signals_are_placed_in_runs() {
        let mut expected: Vec<usize> = (STATES..SIGNALS)
            .filter(|i| !(ROAD_SIGNAL..ROAD_SIGNAL + ROAD_INPUTS).contains(i))
            .collect();
        let mut lanes = COMPUTED_SIGNALS.to_vec();
        lanes.sort_unstable();
        expected.sort_unstable();
        assert_eq!(lanes, expected);
        for (first, len) in [(0, 4), (4, 4), (8, 2), (10, 2)] {
            for k in 1..len {
                assert_eq!(COMPUTED_SIGNALS[first + k], COMPUTED_SIGNALS[first] + k);
            }
        }
        // The AVX product stores lanes 8–9 and the road elevations as one vector.
        assert_eq!(COMPUTED_SIGNALS[9] + 1, ROAD_SIGNAL);
        assert_eq!(ROAD_SIGNAL, crate::Signal::FrontRoadElevation.index());
        assert_eq!(ROAD_SIGNAL + 1, crate::Signal::RearRoadElevation.index());
    }

    /// The outputs skip the product for the first STATES signals, which are the states, and
    /// for the road elevations, which are the road inputs.
    #[test]
    fn the_first_signals_are_the_states_in_every_mode() {
        let mut active = Parameters::default();
        active.control.law = ControlLaw::Skyhook;
        for params in [Parameters::default(), semi_active(), active] {
            let s = stepper(&params);
            assert!(states_are_the_first_signals(s.model()));
            assert!(road_signals_are_the_road_inputs(s.model()));
        }
    }

    /// The products run on AVX where the processor has it: the same multiplications and
    /// additions in the same order as the baseline code, so the same bits, on numbers of
    /// every magnitude and sign (and through the stepper: `simulate` gives the same CSV).
    #[test]
    fn the_vector_product_equals_the_plain_one_bit_for_bit() {
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            // xorshift64*: spread over magnitudes 1e-6…1e6, both signs.
            state ^= state >> 12;
            state ^= state << 25;
            state ^= state >> 27;
            let r = state.wrapping_mul(0x2545_f491_4f6c_dd1d);
            let unit = (r >> 11) as f64 / (1u64 << 53) as f64;
            let sign = if r & 1 == 0 { 1.0 } else { -1.0 };
            sign * 10f64.powf(12.0 * unit - 6.0)
        };
        for _ in 0..200 {
            let columns: [Lanes<OUTPUT_LANES>; 10] =
                std::array::from_fn(|_| Lanes(std::array::from_fn(|_| next())));
            let z: [f64; 10] = std::array::from_fn(|_| next());
            let plain = sum_of_columns(&columns, &z);
            let fast = columns_times(&columns, &z);
            assert_eq!(plain.map(f64::to_bits), fast.map(f64::to_bits));
            // The outputs' product, placed among the signals with x and the road.
            let (x, road) = z.split_first_chunk::<STATES>().unwrap();
            let road: &[f64; ROAD_INPUTS] = road.try_into().unwrap();
            let mut plain_placed = [0.0; SIGNALS];
            place_signals(x, road, &plain, &mut plain_placed);
            let mut placed = [0.0; SIGNALS];
            let finite = output_product(&columns, x, road, &mut placed);
            assert_eq!(placed.map(f64::to_bits), plain_placed.map(f64::to_bits));
            assert!(finite);
            // One value that is not finite, in z or in a product lane, is found.
            for bad in [f64::INFINITY, f64::NAN] {
                for i in 0..STATES {
                    let mut x = *x;
                    x[i] = bad;
                    assert!(
                        !output_product(&columns, &x, road, &mut placed),
                        "x[{i}] = {bad}"
                    );
                }
                for i in 0..ROAD_INPUTS {
                    let mut road = *road;
                    road[i] = bad;
                    assert!(
                        !output_product(&columns, x, &road, &mut placed),
                        "road[{i}] = {bad}"
                    );
                }
            }
            let mut huge = columns;
            huge[0].0[5] = f64::MAX;
            let mut x = *x;
            x[0] = f64::MAX;
            assert!(
                !output_product(&huge, &x, road, &mut placed),
                "a lane overflows"
            );
        }
    }

    /// The one-interval path of `advance_step` (what every fixed-step master takes) gives
    /// the state and outputs of `advance_to` along the grid, bit for bit, in every mode:
    /// passive, semi-active, with a force input and with the road inputs.
    #[test]
    fn a_step_of_one_interval_is_the_step_along_the_grid() {
        let mut external = Parameters::default();
        external.road.source = RoadSource::External;
        for (case, params) in [
            ("passive", Parameters::default()),
            ("semi-active", semi_active()),
            ("force input", Parameters::default()),
            ("external road", external),
        ] {
            let mut by_step = stepper(&params);
            let mut by_time = stepper(&params);
            for s in [&mut by_step, &mut by_time] {
                if case == "force input" {
                    s.set_input(InputKind::FrontActuatorForce, 250.0, -40.0);
                }
                if case == "external road" {
                    s.set_input(InputKind::FrontRoad, 0.01, 0.2);
                }
            }
            for k in 1..=400 {
                // The same end time for both (k·h itself may differ from it by an ulp, and
                // a force input is a line in time).
                let current = f64::from(k - 1) * 1e-3;
                by_step.advance_step(current, 1e-3).unwrap();
                by_time.advance_to(current + 1e-3).unwrap();
                let bits = |s: &mut Stepper| s.outputs().map(f64::to_bits);
                assert_eq!(bits(&mut by_step), bits(&mut by_time), "{case}, step {k}");
            }
        }
    }

    /// A one-interval step that overflows is refused like any other: state, time, held
    /// force and outputs as before.
    #[test]
    fn a_step_of_one_interval_that_blows_up_changes_nothing() {
        for params in [Parameters::default(), semi_active()] {
            let mut s = stepper(&params);
            s.advance_step(0.0, 1e-3).unwrap();
            s.set_state(State::from_element(1e308));
            let outputs = *s.outputs();
            let (time, held) = (s.time(), s.held_forces_now());
            let error = s.advance_step(1e-3, 1e-3).unwrap_err();
            assert!(error.0.contains("no longer finite"), "{error}");
            assert_eq!(*s.state(), State::from_element(1e308));
            assert_eq!(s.time(), time);
            // Bits: a held force computed from that state is not finite either.
            let bits = |h: Option<(i64, [f64; 2])>| h.map(|(k, f)| (k, f.map(f64::to_bits)));
            assert_eq!(bits(s.held_forces_now()), bits(held));
            assert_eq!(s.outputs().map(f64::to_bits), outputs.map(f64::to_bits));
        }
    }

    #[test]
    fn a_step_that_blows_up_is_refused_and_changes_nothing() {
        let mut s = stepper(&Parameters::default());
        s.advance_to(0.1).unwrap();
        // Finite, but Φ·x overflows.
        s.set_state(State::from_element(1e308));
        let before = *s.state();
        let error = s.advance_to(0.2).unwrap_err();
        assert!(error.0.contains("no longer finite"), "{error}");
        assert_eq!(*s.state(), before);
        assert_eq!(s.time(), 0.1);
        assert!(s.advance_to(f64::NAN).is_err());
    }
}
