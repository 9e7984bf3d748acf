//! The road-sample grid t_k = t_0 + k·h: where a time is on it, and how close to a knot
//! counts as on it.

use crate::format::short_number;

/// The road-sample interval h a co-simulation takes unless told otherwise, s (the `--dt`
/// of `halfcar simulate`).
pub const DEFAULT_SAMPLE_INTERVAL: f64 = 1e-3;
/// The longest road-sample interval, s: a tenth of a second already passes over the wheel
/// hop at 9 Hz, and a longer one would sample the road too coarsely to mean anything.
pub const MAX_SAMPLE_INTERVAL: f64 = 0.1;

/// Checks a road-sample interval h: finite, positive, at most [`MAX_SAMPLE_INTERVAL`];
/// `name` is what the caller calls it, for the message.
pub fn check_sample_interval(name: &str, interval: f64) -> Result<f64, String> {
    if interval.is_finite() && interval > 0.0 && interval <= MAX_SAMPLE_INTERVAL {
        Ok(interval)
    } else {
        Err(format!(
            "invalid value {} for `{name}`: must be a finite number greater than 0 and at \
             most {MAX_SAMPLE_INTERVAL} s",
            short_number(interval)
        ))
    }
}

/// Intervals from the start that the grid counts exactly in f64: 2^52.
const COUNTED_INTERVALS: f64 = 4_503_599_627_370_496.0;

/// Checks that a stepper can stand at `time` on the grid from `start_time` by `interval`:
/// the knots are counted in f64, so a time more than 2^52 intervals away could never be
/// stepped from (with a start of -4e274 s and the time at 0.01 s, a step would loop for
/// ever).
pub fn check_resumable(start_time: f64, time: f64, interval: f64) -> Result<(), String> {
    let intervals = (time - start_time) / interval;
    if intervals.abs() < COUNTED_INTERVALS {
        Ok(())
    } else {
        Err(format!(
            "the time {time:e} s is more than 2^52 sample intervals of {interval} s from the \
             start time {start_time:e} s"
        ))
    }
}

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

#[cfg(test)]
mod rules {
    use super::*;

    #[test]
    fn the_sample_interval_rule_takes_what_it_says() {
        assert_eq!(check_sample_interval("h", 0.1), Ok(0.1));
        for bad in [0.0, -1e-3, 0.100_000_1, f64::NAN, f64::INFINITY] {
            let message = check_sample_interval("h", bad).unwrap_err();
            assert!(message.contains("at most 0.1 s"), "{message}");
        }
        assert_eq!(COUNTED_INTERVALS, 2f64.powi(52));
        assert!(check_resumable(0.0, 1e3, 1e-3).is_ok());
        assert!(check_resumable(-4e274, 0.01, 0.01).is_err());
        assert!(check_resumable(0.0, f64::NAN, 0.01).is_err());
    }
}
