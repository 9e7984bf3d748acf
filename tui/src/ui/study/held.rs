//! What the Study screen holds of a run: the designs that arrived, in chunks that an
//! export shares without a copy, and the Pareto front of comfort against road holding,
//! kept up to date as designs arrive, so that a redraw reads both and builds no list of
//! every design.

use std::sync::Arc;

use halfcar_core::sweep::DesignResult;

/// The designs that arrived, in design order: one chunk per batch the worker handed over.
/// A clone shares the chunks.
#[derive(Debug, Clone, Default)]
pub struct Designs {
    chunks: Vec<Arc<[DesignResult]>>,
    /// The index of each chunk's first design.
    starts: Vec<usize>,
    len: usize,
}

impl Designs {
    /// Appends a batch (the designs that follow the last one held).
    pub fn extend(&mut self, batch: Vec<DesignResult>) {
        if batch.is_empty() {
            return;
        }
        self.starts.push(self.len);
        self.len += batch.len();
        self.chunks.push(batch.into());
    }

    /// Number of designs held.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether none arrived yet.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Design `index`, once it arrived.
    pub fn get(&self, index: usize) -> Option<&DesignResult> {
        if index >= self.len {
            return None;
        }
        let chunk = self.starts.partition_point(|start| *start <= index) - 1;
        self.chunks[chunk].get(index - self.starts[chunk])
    }

    /// Every design held, in order.
    pub fn iter(&self) -> impl Iterator<Item = &DesignResult> {
        self.chunks.iter().flat_map(|chunk| chunk.iter())
    }

    /// The designs held, chunk by chunk, in order.
    pub fn slices(&self) -> impl Iterator<Item = &[DesignResult]> {
        self.chunks.iter().map(|chunk| &chunk[..])
    }
}

impl<'a> IntoIterator for &'a Designs {
    type Item = &'a DesignResult;
    type IntoIter = Box<dyn Iterator<Item = &'a DesignResult> + 'a>;

    fn into_iter(self) -> Self::IntoIter {
        Box::new(self.iter())
    }
}

/// The designs no other design beats on both of two metrics (smaller is better), kept as
/// designs arrive: the same designs as the core's `non_dominated` over all of them (equal
/// points are all on the front), at the cost of the front's size per design.
#[derive(Debug, Clone, Default)]
pub struct ParetoFront {
    /// (first metric, second metric, design), sorted by the first metric, then the second:
    /// along it the second metric falls, except between equal points.
    points: Vec<(f64, f64, usize)>,
}

impl ParetoFront {
    /// Takes design `index` at `point` into account (a point that is not finite takes no
    /// part, as in `non_dominated`).
    pub fn insert(&mut self, index: usize, (x, y): (f64, f64)) {
        if !(x.is_finite() && y.is_finite()) {
            return;
        }
        // The smallest second metric among the points of first metric ≤ x is the last one's.
        let at_most = self.points.partition_point(|p| p.0 <= x);
        if let Some(&(px, py, _)) = at_most.checked_sub(1).map(|i| &self.points[i])
            && (py < y || (py == y && px < x))
        {
            return;
        }
        // The points it beats: from the first of first metric ≥ x while their second
        // metric is ≥ y, except those equal to it (which come first there).
        let from = self.points.partition_point(|p| p.0 < x);
        let beaten = self.points[from..].iter().take_while(|p| p.1 >= y).count();
        let equal = self.points[from..from + beaten]
            .iter()
            .take_while(|p| p.0 == x && p.1 == y)
            .count();
        self.points
            .splice(from + equal..from + beaten, [(x, y, index)]);
    }

    /// Whether design `index`, at `point`, is on the front.
    pub fn contains(&self, index: usize, (x, y): (f64, f64)) -> bool {
        let from = self.points.partition_point(|p| (p.0, p.1) < (x, y));
        self.points[from..]
            .iter()
            .take_while(|p| p.0 == x && p.1 == y)
            .any(|p| p.2 == index)
    }

    /// The front's points by their first metric.
    pub fn points(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.points.iter().map(|p| (p.0, p.1))
    }

    /// Number of designs on the front.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether no design is on the front yet.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use halfcar_core::sweep::non_dominated;

    /// The front kept design by design is the core's front of all of them, ties and
    /// points that are not finite included.
    #[test]
    fn the_front_kept_as_designs_arrive_is_the_front_of_all_of_them() {
        let mut state = 12_345_u64;
        let mut next = move || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 33) % 12
        };
        for _ in 0..200 {
            let points: Vec<Option<(f64, f64)>> = (0..40)
                .map(|_| match next() {
                    11 => None,
                    10 => Some((f64::NAN, 1.0)),
                    _ => Some((next() as f64, next() as f64)),
                })
                .collect();
            let mut front = ParetoFront::default();
            for (i, p) in points.iter().enumerate() {
                if let Some(p) = p {
                    front.insert(i, *p);
                }
            }
            let expected = non_dominated(&points);
            for (i, p) in points.iter().enumerate() {
                let on = p.is_some_and(|p| front.contains(i, p));
                assert_eq!(on, expected[i], "design {i} of {points:?}");
            }
            assert_eq!(front.len(), expected.iter().filter(|b| **b).count());
        }
    }

    #[test]
    fn designs_are_found_across_their_chunks() {
        let mut designs = Designs::default();
        assert!(designs.get(0).is_none() && designs.is_empty());
        let result = |index| DesignResult {
            index,
            values: Vec::new(),
            ride: Err(halfcar_core::analysis::AnalysisError::Options(
                "not analysed".into(),
            )),
        };
        designs.extend(vec![result(0), result(1)]);
        designs.extend(Vec::new());
        designs.extend(vec![result(2)]);
        assert_eq!(designs.len(), 3);
        for i in 0..3 {
            assert_eq!(designs.get(i).map(|d| d.index), Some(i));
        }
        assert!(designs.get(3).is_none());
        let order: Vec<usize> = designs.iter().map(|d| d.index).collect();
        assert_eq!(order, [0, 1, 2]);
    }
}
