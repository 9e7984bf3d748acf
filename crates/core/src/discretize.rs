//! Exact discretisation of ẋ = A·x + B·u for an input that is linear within each step
//! (first-order hold): x_{k+1} = Φ·x_k + Γ_hold·u_k + Γ_ramp·(u_{k+1} − u_k).
//!
//! One matrix exponential of the augmented matrix [[A·h, B·h, 0], [0, 0, I], [0, 0, 0]]
//! gives all three blocks: its third block row is the input slope, its second the input.

use crate::format::short_number;
use nalgebra::{DMatrix, SMatrix};

/// The discrete-time matrices of one step of length `step`.
#[derive(Debug, Clone, PartialEq)]
pub struct FirstOrderHold<const N: usize, const M: usize> {
    /// Step length h, s (or m, for models integrated over distance).
    pub step: f64,
    /// Φ = exp(A·h).
    pub phi: SMatrix<f64, N, N>,
    /// ∫₀ʰ exp(A·s) ds · B: response to an input held at u_k.
    pub gamma_hold: SMatrix<f64, N, M>,
    /// ∫₀ʰ exp(A·(h−s))·(s/h) ds · B: response to the input's rise over the step.
    pub gamma_ramp: SMatrix<f64, N, M>,
}

/// Largest ‖A·h‖ (the largest absolute row sum) a step is discretised for. The matrix
/// exponential scales A·h down by 2^s with s ≈ log2 ‖A·h‖ and squares s times; each
/// squaring multiplies the rounding error, so at 1e8 (27 squarings) the step is still
/// good to about 1e-8, and far above it the model is no car any more (a tyre of 1e150 N/m)
/// and the exponential only overflows or spends its time on NaN.
pub const MAX_STEP_NORM: f64 = 1e8;

/// Why a step cannot be discretised.
#[derive(Debug, Clone, PartialEq)]
pub struct StepError(pub String);

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for StepError {}

/// The row of A·h with the largest absolute sum, and that sum (NaN if any entry is NaN):
/// the stiffest equation of the model at step `step`.
pub fn stiffest_row<const N: usize>(a: &SMatrix<f64, N, N>, step: f64) -> (usize, f64) {
    (0..N)
        .map(|i| (i, (0..N).map(|j| (a[(i, j)] * step).abs()).sum::<f64>()))
        .fold((0, 0.0_f64), |best, (i, n)| {
            if best.1.is_nan() || !(n <= best.1) {
                (i, n)
            } else {
                best
            }
        })
}

impl<const N: usize, const M: usize> FirstOrderHold<N, M> {
    /// Discretises (A, B) for steps of `step`, which must be finite and > 0.
    pub fn new(
        a: &SMatrix<f64, N, N>,
        b: &SMatrix<f64, N, M>,
        step: f64,
    ) -> Result<Self, StepError> {
        if !(step.is_finite() && step > 0.0) {
            return Err(StepError(format!(
                "the step size must be a finite number greater than 0, not {}",
                short_number(step)
            )));
        }
        // The stiffest row of A·h: checked before the exponential, which would overflow or
        // run on values no step can use.
        let (row, norm) = stiffest_row(a, step);
        if !(norm <= MAX_STEP_NORM) {
            return Err(StepError(format!(
                "the step size {} s is too large for the stiffest mode: row {row} of \
                 A·h has norm {norm:.3e} (at most {MAX_STEP_NORM:e}; its time scale is \
                 {:.3e} s)",
                short_number(step),
                step / norm
            )));
        }
        let size = N + 2 * M;
        let mut augmented = DMatrix::<f64>::zeros(size, size);
        augmented.view_mut((0, 0), (N, N)).copy_from(&(a * step));
        augmented.view_mut((0, N), (N, M)).copy_from(&(b * step));
        for i in 0..M {
            augmented[(N + i, N + M + i)] = 1.0;
        }
        // nalgebra's exp squares s times, s from log2 of the norm: an infinite norm would
        // make s = u64::MAX. Finite entries bound s by about 1030.
        if augmented.iter().any(|v| !v.is_finite()) {
            return Err(StepError(format!(
                "the step size {} is too large for this model: A·h or B·h is not finite",
                short_number(step)
            )));
        }
        let exponential = augmented.exp();
        if exponential.iter().any(|v| !v.is_finite()) {
            return Err(StepError(format!(
                "the step size {} is too large: exp(A·h) overflows",
                short_number(step)
            )));
        }
        Ok(Self {
            step,
            phi: exponential.fixed_view::<N, N>(0, 0).into_owned(),
            gamma_hold: exponential.fixed_view::<N, M>(0, N).into_owned(),
            gamma_ramp: exponential.fixed_view::<N, M>(0, N + M).into_owned(),
        })
    }

    /// One step from `x` with the input going linearly from `u` to `u_next`.
    #[inline]
    pub fn advance(
        &self,
        x: &nalgebra::SVector<f64, N>,
        u: &nalgebra::SVector<f64, M>,
        u_next: &nalgebra::SVector<f64, M>,
    ) -> nalgebra::SVector<f64, N> {
        self.phi * x + self.gamma_hold * u + self.gamma_ramp * (u_next - u)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, SVector, Vector2};

    /// Issue 10 (every iterative step capped): a non-finite A·h is refused before the
    /// exponential, whose squaring count comes from log2 of the norm.
    #[test]
    fn a_non_finite_step_matrix_is_refused_before_the_exponential() {
        let (send, receive) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let a = Matrix2::new(0.0, 1.0, -1e308, -1e308);
            let b = SMatrix::<f64, 2, 1>::new(0.0, 1e308);
            let _ = send.send(FirstOrderHold::new(&a, &b, 10.0).map(|_| ()));
        });
        let result = receive
            .recv_timeout(std::time::Duration::from_secs(10))
            .expect("FirstOrderHold::new returned within 10 s");
        // The norm bound on A·h refuses it first; B·h alone can still be non-finite.
        let message = result.unwrap_err().to_string();
        assert!(message.contains("too large"), "{message}");
        let a = Matrix2::new(0.0, 1.0, -1.0, -1.0);
        let b = SMatrix::<f64, 2, 1>::new(0.0, f64::INFINITY);
        let message = FirstOrderHold::new(&a, &b, 0.1).unwrap_err().to_string();
        assert!(message.contains("not finite"), "{message}");
    }

    /// A damped oscillator whose response to a ramp is known in closed form.
    #[test]
    fn oscillator_ramp_response_is_exact() {
        let (w, z) = (3.0f64, 0.1f64);
        let a = Matrix2::new(0.0, 1.0, -w * w, -2.0 * z * w);
        let b = SMatrix::<f64, 2, 1>::new(0.0, w * w);
        let h = 0.37;
        let d = FirstOrderHold::new(&a, &b, h).unwrap();
        // x(0) = 0, u(t) = t/h: the particular solution of x'' + 2ζωx' + ω²x = ω²·t/h is
        // x_p = (t − 2ζ/ω)/h; the homogeneous part cancels x_p(0) and x_p'(0).
        let wd = w * (1.0 - z * z).sqrt();
        let (x0, v0) = (2.0 * z / w / h, -1.0 / h);
        let decay = (-z * w * h).exp();
        let c1 = x0;
        let c2 = (v0 + z * w * x0) / wd;
        let homogeneous = decay * (c1 * (wd * h).cos() + c2 * (wd * h).sin());
        let exact = (h - 2.0 * z / w) / h + homogeneous;
        let x1 = d.advance(
            &Vector2::zeros(),
            &SVector::from([0.0]),
            &SVector::from([1.0]),
        );
        assert!((x1[0] - exact).abs() < 1e-13, "{} vs {exact}", x1[0]);
    }

    #[test]
    fn two_half_steps_equal_one_step_for_linear_inputs() {
        let a = Matrix2::new(0.0, 1.0, -40.0, -0.8);
        let b = SMatrix::<f64, 2, 1>::new(0.0, 40.0);
        let full = FirstOrderHold::new(&a, &b, 0.2).unwrap();
        let half = FirstOrderHold::new(&a, &b, 0.1).unwrap();
        let x = Vector2::new(0.01, -0.3);
        let (u0, u2) = (SVector::from([0.5]), SVector::from([-0.1]));
        let u1 = (u0 + u2) / 2.0;
        let one = full.advance(&x, &u0, &u2);
        let two = half.advance(&half.advance(&x, &u0, &u1), &u1, &u2);
        assert!((one - two).norm() < 1e-14);
        assert!((full.phi - half.phi * half.phi).norm() < 1e-14);
    }

    /// A mode far too stiff for the step is refused before the exponential, quickly, with
    /// the step size and the stiff row named.
    #[test]
    fn a_step_too_coarse_for_the_stiffest_mode_is_refused_at_once() {
        let b = SMatrix::<f64, 2, 1>::new(0.0, 1.0);
        for k in [1e150, 1e300, f64::MAX, f64::INFINITY, f64::NAN] {
            let a = Matrix2::new(0.0, 1.0, -k, -1.0);
            let start = std::time::Instant::now();
            let err = FirstOrderHold::new(&a, &b, 1e-3).unwrap_err();
            assert!(start.elapsed().as_secs_f64() < 0.1);
            assert!(
                err.0.contains("step size 0.001") && err.0.contains("row 1"),
                "{err}"
            );
        }
        let a = Matrix2::new(0.0, 1.0, -1e10, -1.0);
        assert!(FirstOrderHold::new(&a, &b, 1e-3).is_ok());
    }

    #[test]
    fn bad_steps_are_refused() {
        let a = Matrix2::new(0.0, 1.0, -1.0, 0.0);
        let b = SMatrix::<f64, 2, 1>::new(0.0, 1.0);
        for h in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let err = FirstOrderHold::new(&a, &b, h).unwrap_err();
            assert!(err.0.contains("greater than 0"), "{err}");
        }
    }
}
