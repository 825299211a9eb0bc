//! Broad phase: candidate pairs from bounding boxes by sort and sweep, so that
//! exact tests run only where boxes overlap.

use super::region::Rect;

/// Every pair `(i, j)`, `i < j`, whose rectangles overlap (interiors meet),
/// sorted. Sweeps along x: O(n log n + k) for k candidate pairs.
pub fn overlapping_pairs(rects: &[Rect]) -> Vec<(usize, usize)> {
    let mut order: Vec<usize> = (0..rects.len()).collect();
    order.sort_by(|&a, &b| rects[a].min[0].total_cmp(&rects[b].min[0]).then(a.cmp(&b)));
    let mut active: Vec<usize> = Vec::new();
    let mut pairs = Vec::new();
    for &i in &order {
        let r = &rects[i];
        active.retain(|&j| rects[j].max[0] > r.min[0]);
        for &j in &active {
            if rects[j].overlaps(r) {
                pairs.push((i.min(j), i.max(j)));
            }
        }
        active.push(i);
    }
    pairs.sort_unstable();
    pairs
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Rect {
        Rect {
            min: [x0, y0],
            max: [x1, y1],
        }
    }

    #[test]
    fn finds_exactly_the_overlapping_pairs() {
        let rects = [
            rect(0.0, 0.0, 1.0, 1.0),
            rect(1.0, 0.0, 2.0, 1.0), // touches 0: not a pair
            rect(0.5, 0.5, 1.5, 1.5), // overlaps 0 and 1
            rect(5.0, 5.0, 6.0, 6.0),
        ];
        assert_eq!(overlapping_pairs(&rects), vec![(0, 2), (1, 2)]);
    }
}
