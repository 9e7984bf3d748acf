//! The road-sample grid t_k = t_0 + k·h: where a time is on it, and how close to a knot
//! counts as on it.

/// The knots t_k = `start_time` + k·`interval`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Grid {
    /// t_0, s.
    pub(super) start_time: f64,
    /// h, s.
    pub(super) interval: f64,
}

/// How close to a knot, in sample intervals, counts as on it: a billionth of an interval,
/// or a few ulps of the position far out in time.
fn knot_tolerance(position: f64) -> f64 {
    1e-9_f64.max(8.0 * f64::EPSILON * position.abs())
}

/// The rounding of a time near `start_time`, in sample intervals: with a start far from 0
/// the time t = t_0 + k·h carries ulps of t_0 that the position alone does not show (with
/// t_0 = 1e7 s and h = 1 ms, 1.9e-6 of an interval, so that a knot would never be
/// recognised and a partial step would loop for ever). 0 for t_0 = 0.
pub(super) fn start_tolerance(start_time: f64, interval: f64) -> f64 {
    8.0 * f64::EPSILON * start_time.abs() / interval
}

impl Grid {
    /// The time of knot k.
    #[inline]
    pub(super) fn time_of(&self, k: i64) -> f64 {
        self.start_time + k as f64 * self.interval
    }

    /// How close to a knot counts as on it at `position` (in sample intervals):
    /// [`knot_tolerance`], widened by the rounding of the start time.
    pub(super) fn tolerance(&self, position: f64) -> f64 {
        knot_tolerance(position).max(start_tolerance(self.start_time, self.interval))
    }

    /// Where time `t` is on the grid: the index k with t_k ≤ t < t_k+1, the fraction of the
    /// interval past t_k, and whether t is on t_k (within [`Grid::tolerance`]).
    pub(super) fn position(&self, t: f64) -> (i64, f64, bool) {
        let s = (t - self.start_time) / self.interval;
        let nearest = s.round();
        if (s - nearest).abs() <= self.tolerance(s) {
            (nearest as i64, 0.0, true)
        } else {
            let k = s.floor();
            (k as i64, s - k, false)
        }
    }
}
