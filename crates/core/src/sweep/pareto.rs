//! Pareto marks of a design study: which designs no other design beats in both of two
//! metrics to be minimised.
//!
//! Design q dominates design p when q is no worse in both metrics and better in one. The
//! non-dominated designs form the front; two designs with equal metrics do not dominate
//! each other, so both stay on it. A design without the two numbers (an error row, a
//! metric that is not defined or not finite) is never on the front and dominates nothing.

/// For each design, whether it is on the Pareto front of minimising both coordinates.
/// `None` (or a coordinate that is not finite) marks a design that takes no part.
///
/// O(n log n): sorted by the first metric, a design is dominated exactly when a design of
/// smaller first metric has a second metric no larger, or one of equal first metric has a
/// smaller second metric.
pub fn non_dominated(points: &[Option<(f64, f64)>]) -> Vec<bool> {
    let mut front = vec![false; points.len()];
    let mut order: Vec<(usize, f64, f64)> = points
        .iter()
        .enumerate()
        .filter_map(|(i, p)| {
            p.filter(|(x, y)| x.is_finite() && y.is_finite())
                .map(|(x, y)| (i, x, y))
        })
        .collect();
    order.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.2.total_cmp(&b.2)));
    // Smallest second metric among the designs of strictly smaller first metric.
    let mut best_before = f64::INFINITY;
    let mut start = 0;
    while start < order.len() {
        let x = order[start].1;
        let end = start + order[start..].iter().take_while(|p| p.1 == x).count();
        // Within a run of equal first metric, sorted by the second: only the smallest
        // second metric can survive, and it does unless an earlier design matches it.
        let lowest = order[start].2;
        if lowest < best_before {
            for p in order[start..end].iter().take_while(|p| p.2 == lowest) {
                front[p.0] = true;
            }
        }
        best_before = best_before.min(lowest);
        start = end;
    }
    front
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The definition, O(n²).
    fn brute_force(points: &[Option<(f64, f64)>]) -> Vec<bool> {
        let valid = |p: &Option<(f64, f64)>| p.filter(|(x, y)| x.is_finite() && y.is_finite());
        points
            .iter()
            .map(|p| {
                let Some((x, y)) = valid(p) else { return false };
                !points
                    .iter()
                    .filter_map(valid)
                    .any(|(qx, qy)| qx <= x && qy <= y && (qx < x || qy < y))
            })
            .collect()
    }

    #[test]
    fn equals_the_definition_on_random_points_with_ties_and_gaps() {
        // A small linear congruential generator: the test needs no random crate. Values on
        // a coarse grid make many ties in either coordinate.
        let mut state: u64 = 0x2545_F491_4F6C_DD1D;
        let mut next = move || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1);
            (state >> 33) as u32
        };
        for n in [0, 1, 2, 5, 40, 300] {
            for _ in 0..20 {
                let points: Vec<Option<(f64, f64)>> = (0..n)
                    .map(|_| match next() % 12 {
                        0 => None,
                        1 => Some((f64::NAN, 1.0)),
                        2 => Some((1.0, f64::INFINITY)),
                        _ => Some((f64::from(next() % 15), f64::from(next() % 15))),
                    })
                    .collect();
                assert_eq!(non_dominated(&points), brute_force(&points), "{points:?}");
            }
        }
    }

    #[test]
    fn a_trade_off_line_is_all_front_and_a_point_behind_it_is_not() {
        let points = [
            Some((1.0, 4.0)),
            Some((2.0, 2.0)),
            Some((4.0, 1.0)),
            Some((3.0, 3.0)),
            Some((2.0, 2.0)),
            None,
        ];
        assert_eq!(
            non_dominated(&points),
            [true, true, true, false, true, false]
        );
    }
}
