//! Frequency response from the road (with the wheelbase delay) or from any one input to
//! every signal: H(jω) = C_y·(jωI − A)⁻¹·B·U + D_y·U with U = [1, e^(−jωτ), 0, 0, 0, 0]
//! for the road, or the unit vector of one input.
//!
//! Solved in second-order form, (K − ω²M + jωC)·Q = K_u·U, which is the same system with
//! half the unknowns. With an active controller the model is the closed loop, so this is
//! the closed loop's response.

#[cfg(test)]
use nalgebra::SMatrix;
use nalgebra::{Complex, SVector};

use crate::model::{DOF, HalfCarModel, INPUTS, InputKind, SIGNALS, STATES, Signal};

/// What drives the car.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Excitation {
    /// One road: the rear tyre sees the front's input one wheelbase later (per metre).
    Road {
        /// Wheelbase delay τ = (l_d + l_t)/V, s.
        delay: f64,
    },
    /// One input alone, the others zero (per metre of road, per N or per N·m).
    Single(InputKind),
}

impl Excitation {
    /// Front tyre input only (rear road flat).
    pub const FRONT_ROAD: Excitation = Excitation::Single(InputKind::FrontRoad);
    /// Rear tyre input only (front road flat).
    pub const REAR_ROAD: Excitation = Excitation::Single(InputKind::RearRoad);

    /// The input phasor U per unit of excitation at angular frequency ω.
    pub fn input(self, omega: f64) -> SVector<Complex<f64>, INPUTS> {
        let mut u = SVector::<Complex<f64>, INPUTS>::zeros();
        match self {
            Excitation::Road { delay } => {
                u[InputKind::FrontRoad.index()] = Complex::new(1.0, 0.0);
                u[InputKind::RearRoad.index()] = Complex::from_polar(1.0, -omega * delay);
            }
            Excitation::Single(input) => u[input.index()] = Complex::new(1.0, 0.0),
        }
        u
    }
}

/// The complex state phasor X (x = Re(X·e^(jωt))) per metre of road.
pub fn state_response(
    model: &HalfCarModel,
    excitation: Excitation,
    frequency_hz: f64,
) -> SVector<Complex<f64>, STATES> {
    let omega = std::f64::consts::TAU * frequency_hz;
    let u = excitation.input(omega);
    let jw = Complex::new(0.0, omega);
    let dynamic: [[Complex<f64>; DOF]; DOF] = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            Complex::new(
                model.stiffness[(i, j)] - model.mass[(i, j)] * (omega * omega),
                model.damping[(i, j)] * omega,
            )
        })
    });
    // Only the inputs that are not zero contribute (the road's two, or the one input).
    let force: [Complex<f64>; DOF] = std::array::from_fn(|i| {
        u.iter()
            .enumerate()
            .filter(|(_, uj)| **uj != Complex::new(0.0, 0.0))
            .map(|(j, uj)| uj * model.input_forces[(i, j)])
            .sum()
    });
    let q = solve_dof(dynamic, force).map_or_else(
        || SVector::from_element(Complex::new(f64::NAN, f64::NAN)),
        SVector::from,
    );
    let mut x = SVector::<Complex<f64>, STATES>::zeros();
    x.fixed_rows_mut::<DOF>(0).copy_from(&q);
    x.fixed_rows_mut::<DOF>(DOF).copy_from(&(q * jw));
    x
}

/// Solves A·q = b for the 4×4 dynamic stiffness by Gaussian elimination with partial
/// pivoting; `None` when A is singular. Written out because a spectral integral solves it
/// about a thousand times, and nalgebra's general LU took a third of that time.
fn solve_dof(
    mut a: [[Complex<f64>; DOF]; DOF],
    mut b: [Complex<f64>; DOF],
) -> Option<[Complex<f64>; DOF]> {
    for k in 0..DOF {
        let pivot = (k..DOF)
            .max_by(|&i, &j| a[i][k].norm_sqr().total_cmp(&a[j][k].norm_sqr()))
            .expect("a row at or below the diagonal");
        if a[pivot][k] == Complex::new(0.0, 0.0) {
            return None;
        }
        a.swap(k, pivot);
        b.swap(k, pivot);
        let (upper, lower) = a.split_at_mut(k + 1);
        let row_k = &upper[k];
        for (offset, row) in lower.iter_mut().enumerate() {
            let factor = row[k] / row_k[k];
            for (x, above) in row[k + 1..].iter_mut().zip(&row_k[k + 1..]) {
                *x -= factor * above;
            }
            b[k + 1 + offset] -= factor * b[k];
        }
    }
    let mut q = [Complex::new(0.0, 0.0); DOF];
    for k in (0..DOF).rev() {
        let mut sum = b[k];
        for (x, qj) in a[k][k + 1..].iter().zip(&q[k + 1..]) {
            sum -= x * qj;
        }
        q[k] = sum / a[k][k];
    }
    Some(q)
}

/// The complex response of every signal (rows in [`Signal::ALL`] order) per metre of road.
pub fn response_at(
    model: &HalfCarModel,
    excitation: Excitation,
    frequency_hz: f64,
) -> SVector<Complex<f64>, SIGNALS> {
    let x = state_response(model, excitation, frequency_hz);
    let u = excitation.input(std::f64::consts::TAU * frequency_hz);
    // Real matrices times complex vectors, as two real products each: a quarter of the
    // multiplications of promoting C and D to complex. Column by column over the
    // matrices' contiguous storage (column-major), which the compiler vectorises; only
    // the inputs that are not zero (two of six for a road) add feedthrough.
    let mut re = [0.0; SIGNALS];
    let mut im = [0.0; SIGNALS];
    let mut add = |column: &[f64], v: Complex<f64>| {
        for ((r, i), c) in re.iter_mut().zip(im.iter_mut()).zip(column) {
            *r += c * v.re;
            *i += c * v.im;
        }
    };
    for (column, v) in model.c.as_slice().chunks_exact(SIGNALS).zip(x.iter()) {
        add(column, *v);
    }
    for (column, v) in model.d.as_slice().chunks_exact(SIGNALS).zip(u.iter()) {
        if *v != Complex::new(0.0, 0.0) {
            add(column, *v);
        }
    }
    SVector::from_fn(|i, _| Complex::new(re[i], im[i]))
}

/// Most points a frequency grid may have.
pub const MAX_GRID_POINTS: usize = 1_000_000;

/// `points` frequencies spaced evenly in log10 from `fmin` to `fmax` (both included), Hz.
/// Needs 0 < fmin < fmax, both finite, and 1 to [`MAX_GRID_POINTS`] points.
pub fn log_grid(fmin: f64, fmax: f64, points: usize) -> Result<Vec<f64>, String> {
    if !(fmin.is_finite() && fmin > 0.0) {
        return Err(format!(
            "lowest frequency {fmin} Hz: must be a finite number greater than 0"
        ));
    }
    if !(fmax.is_finite() && fmax > fmin) {
        return Err(format!(
            "highest frequency {fmax} Hz: must be finite and greater than the lowest, {fmin} Hz"
        ));
    }
    if !(1..=MAX_GRID_POINTS).contains(&points) {
        return Err(format!(
            "{points} frequencies: must be from 1 to {MAX_GRID_POINTS}"
        ));
    }
    if points == 1 {
        return Ok(vec![fmin]);
    }
    let (a, b) = (fmin.log10(), fmax.log10());
    Ok((0..points)
        .map(|i| 10f64.powf(a + (b - a) * i as f64 / (points - 1) as f64))
        .collect())
}

/// Magnitude and unwrapped phase of one signal over a frequency grid.
#[derive(Debug, Clone, PartialEq)]
pub struct SignalResponse {
    /// The signal.
    pub signal: Signal,
    /// |H|, signal unit per metre of road.
    pub magnitude: Vec<f64>,
    /// ∠H, degrees, unwrapped along the grid (no jumps larger than 180°).
    pub phase_deg: Vec<f64>,
    /// H itself.
    pub complex: Vec<Complex<f64>>,
}

/// The frequency response of every signal on a grid.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyResponse {
    /// The grid, Hz.
    pub frequency_hz: Vec<f64>,
    /// One entry per signal, in [`Signal::ALL`] order.
    pub responses: Vec<SignalResponse>,
}

impl FrequencyResponse {
    /// Computes the response of every signal at each frequency of `grid`.
    pub fn compute(model: &HalfCarModel, excitation: Excitation, grid: &[f64]) -> Self {
        let values: Vec<SVector<Complex<f64>, SIGNALS>> = grid
            .iter()
            .map(|&f| response_at(model, excitation, f))
            .collect();
        let responses = Signal::ALL
            .iter()
            .map(|&signal| {
                let complex: Vec<Complex<f64>> = values.iter().map(|v| v[signal.index()]).collect();
                SignalResponse {
                    signal,
                    magnitude: complex.iter().map(|h| h.norm()).collect(),
                    phase_deg: unwrap_degrees(complex.iter().map(|h| h.arg().to_degrees())),
                    complex,
                }
            })
            .collect();
        Self {
            frequency_hz: grid.to_vec(),
            responses,
        }
    }

    /// The response of one signal.
    pub fn signal(&self, signal: Signal) -> &SignalResponse {
        &self.responses[signal.index()]
    }
}

/// Removes the 360° jumps of a wrapped phase sequence.
pub fn unwrap_degrees(wrapped: impl IntoIterator<Item = f64>) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    let mut offset = 0.0;
    let mut previous: Option<f64> = None;
    for p in wrapped {
        if let Some(prev) = previous {
            let jump = p - prev;
            if jump > 180.0 {
                offset -= 360.0 * ((jump + 180.0) / 360.0).floor();
            } else if jump < -180.0 {
                offset += 360.0 * ((-jump + 180.0) / 360.0).floor();
            }
        }
        previous = Some(p);
        out.push(p + offset);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_dof_solve_equals_a_general_lu() {
        // The dynamic stiffness of the defaults from 0.01 to 100 Hz, and a matrix that
        // needs row exchanges.
        let model = HalfCarModel::passive(&Vehicle::default());
        let mut cases: Vec<SMatrix<Complex<f64>, DOF, DOF>> = [0.01, 0.9, 1.1, 9.1, 100.0]
            .iter()
            .map(|f| {
                let omega = std::f64::consts::TAU * f;
                (model.stiffness - model.mass * (omega * omega))
                    .zip_map(&model.damping, |k, c| Complex::new(k, c * omega))
            })
            .collect();
        cases.push(SMatrix::from_fn(|i, j| {
            Complex::new(((i * 3 + j * 5) % 7) as f64 - 3.0, (i + j) as f64 * 0.25)
        }));
        let b = SVector::<Complex<f64>, DOF>::from_fn(|i, _| Complex::new(1.0 + i as f64, -0.5));
        for a in cases {
            let expected = a.lu().solve(&b).unwrap();
            let rows: [[Complex<f64>; DOF]; DOF] =
                std::array::from_fn(|i| std::array::from_fn(|j| a[(i, j)]));
            let got = SVector::from(solve_dof(rows, b.into()).unwrap());
            assert!(
                (got - expected).norm() <= 1e-12 * expected.norm(),
                "{got} vs {expected}"
            );
            assert!((a * got - b).norm() <= 1e-12 * b.norm() * a.norm());
        }
        let singular = [[Complex::new(1.0, 0.0); DOF]; DOF];
        assert!(solve_dof(singular, [Complex::new(1.0, 0.0); DOF]).is_none());
    }
    use crate::params::Vehicle;
    use std::f64::consts::TAU;

    fn rel(a: Complex<f64>, b: Complex<f64>) -> f64 {
        (a - b).norm() / b.norm().max(1e-300)
    }

    /// Independent path: the first-order formula C(jωI − A)⁻¹B·U + D·U with an 8×8 solve.
    #[test]
    fn second_order_solution_equals_the_state_space_formula() {
        let v = Vehicle {
            front_damping: 900.0,
            ..Vehicle::default()
        };
        let model = HalfCarModel::passive(&v);
        let delay = v.wheelbase() / 17.0;
        for f in [0.05, 0.9, 1.3, 4.0, 9.1, 23.0] {
            let w = TAU * f;
            let u = Excitation::Road { delay }.input(w);
            let lhs = SMatrix::<Complex<f64>, STATES, STATES>::identity() * Complex::new(0.0, w)
                - model.a.map(Complex::from);
            let x = lhs.lu().solve(&(model.b.map(Complex::from) * u)).unwrap();
            let expected = model.c.map(Complex::from) * x + model.d.map(Complex::from) * u;
            let got = response_at(&model, Excitation::Road { delay }, f);
            for s in Signal::ALL {
                let i = s.index();
                assert!(rel(got[i], expected[i]) < 1e-9, "{} at {f} Hz", s.key());
            }
        }
    }

    /// Closed-form quarter-car transfer function, valid for the half car when
    /// J_v = m_v·l_d·l_t: body at the front attachment point per front road input.
    #[test]
    fn decoupled_front_matches_the_closed_form_quarter_car() {
        let mut v = Vehicle {
            front_damping: 1300.0,
            ..Vehicle::default()
        };
        v.pitch_inertia = v.body_mass * v.front_distance * v.rear_distance;
        let model = HalfCarModel::passive(&v);
        let ms = v.body_mass * v.rear_distance / v.wheelbase();
        let (mu, ks, kt, c) = (
            v.front_unsprung_mass,
            v.front_spring_stiffness,
            v.front_tire_stiffness,
            v.front_damping,
        );
        for f in [0.2, 1.0, 1.7, 6.0, 9.0, 15.0] {
            let w = TAU * f;
            let jw = Complex::new(0.0, w);
            let s_term = Complex::new(ks, 0.0) + jw * c;
            let den = (Complex::new(ks + kt - mu * w * w, 0.0) + jw * c)
                * (Complex::new(ks - ms * w * w, 0.0) + jw * c)
                - s_term * s_term;
            let body = kt * s_term / den;
            let wheel = kt * (Complex::new(ks - ms * w * w, 0.0) + jw * c) / den;
            let h = response_at(&model, Excitation::FRONT_ROAD, f);
            let front_point =
                h[Signal::BodyBounce.index()] + h[Signal::BodyPitch.index()] * v.front_distance;
            assert!(rel(front_point, body) < 1e-9, "body at {f} Hz");
            assert!(rel(h[Signal::FrontWheelDisplacement.index()], wheel) < 1e-9);
            // The rear corner does not move at all.
            let rear_point =
                h[Signal::BodyBounce.index()] - h[Signal::BodyPitch.index()] * v.rear_distance;
            assert!(rear_point.norm() < 1e-12 * body.norm());
        }
    }

    /// docs/model.md §7: invariant points of the quarter car, whatever c and k_s.
    #[test]
    fn quarter_car_invariant_points_hold_for_any_damping_and_spring() {
        for (c, ks) in [
            (0.0, 30_000.0),
            (700.0, 30_000.0),
            (2500.0, 18_000.0),
            (9000.0, 45_000.0),
        ] {
            let mut v = Vehicle {
                front_damping: c,
                front_spring_stiffness: ks,
                ..Vehicle::default()
            };
            v.pitch_inertia = v.body_mass * v.front_distance * v.rear_distance;
            let model = HalfCarModel::passive(&v);
            let ms = v.body_mass * v.rear_distance / v.wheelbase();
            let (mu, kt) = (v.front_unsprung_mass, v.front_tire_stiffness);

            let f1 = (kt / mu).sqrt() / TAU;
            let h = response_at(&model, Excitation::FRONT_ROAD, f1);
            let acc = h[Signal::BodyBounceAcceleration.index()]
                + h[Signal::BodyPitchAcceleration.index()] * v.front_distance;
            assert!(
                (acc.norm() - kt / ms).abs() < 1e-9 * kt / ms,
                "c={c}: {}",
                acc.norm()
            );

            let f2 = (kt / (ms + mu)).sqrt() / TAU;
            let h = response_at(&model, Excitation::FRONT_ROAD, f2);
            let travel = h[Signal::FrontSuspensionTravel.index()].norm();
            assert!((travel - (1.0 + mu / ms)).abs() < 1e-9, "c={c}: {travel}");
        }
    }

    #[test]
    fn quasi_static_limits() {
        let model = HalfCarModel::passive(&Vehicle::default());
        let h = response_at(&model, Excitation::Road { delay: 0.0 }, 1e-6);
        // A slowly rising road lifts everything by the same amount and tilts nothing.
        assert!((h[Signal::BodyBounce.index()].norm() - 1.0).abs() < 1e-9);
        assert!(h[Signal::BodyPitch.index()].norm() < 1e-9);
        assert!(h[Signal::FrontTireForce.index()].norm() < 1e-3);
    }

    #[test]
    fn wheelbase_filtering_nulls_bounce_input_and_pitch_input() {
        let v = Vehicle::default();
        let speed = 20.0;
        let delay = v.wheelbase() / speed;
        let u = Excitation::Road { delay };
        // Bounce input (front + rear)/2 vanishes at f = V/(2·wheelbase).
        let f = speed / (2.0 * v.wheelbase());
        let input = u.input(TAU * f);
        assert!((input[0] + input[1]).norm() < 1e-12);
        // Pitch input (front − rear) vanishes at f = V/wheelbase.
        let input = u.input(TAU * speed / v.wheelbase());
        assert!((input[0] - input[1]).norm() < 1e-12);
    }

    /// The same independent 8×8 formula for every force input, passive and closed loop.
    #[test]
    fn force_responses_equal_the_state_space_formula() {
        use crate::control::{Control, ControlLaw};
        let v = Vehicle::default();
        for control in [
            Control::passive(),
            Control {
                law: ControlLaw::Hybrid,
                ..Control::default()
            },
        ] {
            let model = HalfCarModel::new(&v, &control);
            for input in InputKind::ALL {
                for f in [0.3, 1.1, 8.7, 20.0] {
                    let w = TAU * f;
                    let u = Excitation::Single(input).input(w);
                    let lhs = SMatrix::<Complex<f64>, STATES, STATES>::identity()
                        * Complex::new(0.0, w)
                        - model.a.map(Complex::from);
                    let x = lhs.lu().solve(&(model.b.map(Complex::from) * u)).unwrap();
                    let expected = model.c.map(Complex::from) * x + model.d.map(Complex::from) * u;
                    let got = response_at(&model, Excitation::Single(input), f);
                    for s in Signal::ALL {
                        let i = s.index();
                        let scale = expected.norm();
                        assert!(
                            (got[i] - expected[i]).norm() <= 1e-9 * scale,
                            "{} per {} at {f} Hz",
                            s.key(),
                            input.key()
                        );
                    }
                }
            }
        }
    }

    /// docs/model.md §8: in the quarter-car limit the body acceleration per newton of F_ad
    /// vanishes at ω = √(k_d/m_d), whatever the control law. A strut force is internal, so
    /// the sum of the two equations is m_s·z̈_s = −m_u·z̈_u − k_t·z_u, and at that frequency
    /// the right side is zero.
    #[test]
    fn actuator_force_has_the_invariant_point_for_every_law() {
        use crate::control::{Control, ControlLaw};
        let mut v = Vehicle {
            front_damping: 800.0,
            ..Vehicle::default()
        };
        v.pitch_inertia = v.body_mass * v.front_distance * v.rear_distance;
        let f = (v.front_tire_stiffness / v.front_unsprung_mass).sqrt() / TAU;
        for law in ControlLaw::ALL {
            let control = Control {
                law,
                ..Control::default()
            };
            let model = HalfCarModel::new(&v, &control);
            let h = response_at(&model, Excitation::Single(InputKind::FrontActuatorForce), f);
            let acc = h[Signal::BodyBounceAcceleration.index()]
                + h[Signal::BodyPitchAcceleration.index()] * v.front_distance;
            // Away from the point the same response is of order 1/m_s per newton.
            let off = response_at(
                &model,
                Excitation::Single(InputKind::FrontActuatorForce),
                f * 0.7,
            );
            let acc_off = off[Signal::BodyBounceAcceleration.index()]
                + off[Signal::BodyPitchAcceleration.index()] * v.front_distance;
            assert!(acc.norm() < 1e-9 * acc_off.norm(), "{law}: {}", acc.norm());
        }
    }

    #[test]
    fn unwrapping_removes_jumps() {
        let unwrapped = unwrap_degrees([170.0, -170.0, -10.0, 175.0, -175.0]);
        assert_eq!(unwrapped, vec![170.0, 190.0, 350.0, 175.0, 185.0]);
        let grid = log_grid(0.1, 100.0, 4).unwrap();
        assert!(
            log_grid(0.0, 1.0, 4)
                .unwrap_err()
                .contains("greater than 0")
        );
        assert!(
            log_grid(2.0, 1.0, 4)
                .unwrap_err()
                .contains("greater than the lowest")
        );
        assert!(log_grid(1.0, 2.0, 0).unwrap_err().contains("from 1 to"));
        assert!((grid[1] - 1.0).abs() < 1e-12 && (grid[3] - 100.0).abs() < 1e-12);
    }
}
