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

/// The rectangles in a loose grid per size class, for the planner's row
/// queries: the rectangles that overlap rectangle `i`, in increasing index
/// order, with jumps over ranges of indices the caller skips
/// ([`RowCursor::next_at_least`]). Each rectangle sits in one cell, the one of
/// its lower corner, at the level whose cells are at least as wide as it; a
/// query visits the cells of each level its rectangle can meet, or the level's
/// nonempty cells where those are fewer. A stack of n parts in the same place
/// is one cell of n indices, and a row that skips the parts it already
/// precedes costs a binary search, not n box tests.
pub struct Grid {
    rects: Vec<Rect>,
    levels: Vec<Level>,
}

struct Level {
    /// The side of a cell; every rectangle of the level is at most this wide and high.
    side: f64,
    /// The nonempty cells, each its key and its indices in increasing order.
    cells: Vec<((i64, i64), Vec<u32>)>,
    index: std::collections::HashMap<(i64, i64), usize>,
}

impl Level {
    fn key(&self, point: [f64; 2]) -> (i64, i64) {
        // `as` saturates: coordinates beyond ±9·10¹⁸ cells share the edge cell.
        (
            (point[0] / self.side).floor() as i64,
            (point[1] / self.side).floor() as i64,
        )
    }
}

impl Grid {
    /// The grid of `rects`; empty rectangles (infinite or inverted bounds)
    /// overlap nothing and are left out.
    pub fn new(rects: &[Rect]) -> Grid {
        let extent = |r: &Rect| (r.max[0] - r.min[0]).max(r.max[1] - r.min[1]);
        let present = |r: &Rect| {
            r.min.iter().chain(&r.max).all(|v| v.is_finite())
                && r.max[0] >= r.min[0]
                && r.max[1] >= r.min[1]
        };
        let smallest = rects
            .iter()
            .filter(|r| present(r))
            .map(extent)
            .filter(|&e| e > 0.0)
            .fold(f64::INFINITY, f64::min);
        let smallest = if smallest.is_finite() { smallest } else { 1.0 };
        let mut levels: Vec<Level> = Vec::new();
        for (i, r) in rects.iter().enumerate() {
            if !present(r) {
                continue;
            }
            // The level: cells of the smallest extent doubled until r fits.
            let mut level = (extent(r) / smallest).log2().ceil().max(0.0) as usize;
            while smallest * 2f64.powi(level as i32) < extent(r) {
                level += 1;
            }
            while levels.len() <= level {
                levels.push(Level {
                    side: smallest * 2f64.powi(levels.len() as i32),
                    cells: Vec::new(),
                    index: std::collections::HashMap::new(),
                });
            }
            let l = &mut levels[level];
            let key = l.key(r.min);
            let slot = *l.index.entry(key).or_insert_with(|| {
                l.cells.push((key, Vec::new()));
                l.cells.len() - 1
            });
            l.cells[slot].1.push(i as u32);
        }
        levels.retain(|l| !l.cells.is_empty());
        Grid {
            rects: rects.to_vec(),
            levels,
        }
    }

    /// The rectangles after `i` that overlap rectangle `i`, as a cursor.
    pub fn row<'a>(&'a self, i: usize) -> RowCursor<'a> {
        let q = self.rects[i];
        let mut heap = std::collections::BinaryHeap::new();
        if q.min.iter().chain(&q.max).all(|v| v.is_finite()) {
            for l in &self.levels {
                // A rectangle of this level whose lower corner lies in cell c
                // reaches at most one side past it.
                let (x0, y0) = l.key([q.min[0] - l.side, q.min[1] - l.side]);
                let (x1, y1) = l.key(q.max);
                let span = (x1 - x0 + 1).saturating_mul(y1 - y0 + 1);
                let mut add = |ids: &'a [u32]| {
                    let from = ids.partition_point(|&g| g as usize <= i);
                    if let Some(&first) = ids.get(from) {
                        heap.push(std::cmp::Reverse((first, ids, from)));
                    }
                };
                if span <= l.cells.len() as i64 {
                    for x in x0..=x1 {
                        for y in y0..=y1 {
                            if let Some(&slot) = l.index.get(&(x, y)) {
                                add(&l.cells[slot].1);
                            }
                        }
                    }
                } else {
                    for ((x, y), ids) in &l.cells {
                        if (x0..=x1).contains(x) && (y0..=y1).contains(y) {
                            add(ids);
                        }
                    }
                }
            }
        }
        RowCursor {
            query: q,
            rects: &self.rects,
            heap,
        }
    }
}

/// The rectangles overlapping one rectangle, from the smallest index up.
pub struct RowCursor<'a> {
    query: Rect,
    rects: &'a [Rect],
    /// Per visited cell: its next index, its indices, the position of the next.
    heap: std::collections::BinaryHeap<std::cmp::Reverse<(u32, &'a [u32], usize)>>,
}

impl RowCursor<'_> {
    /// The smallest index at least `x` whose rectangle overlaps the query's.
    /// Calls must come with `x` not decreasing.
    pub fn next_at_least(&mut self, x: usize) -> Option<usize> {
        while let Some(std::cmp::Reverse((g, ids, at))) = self.heap.peek().copied() {
            let g = g as usize;
            if g >= x && self.rects[g].overlaps(&self.query) {
                return Some(g);
            }
            self.heap.pop();
            // Past the indices below x (a binary search), or past g.
            let next = if g < x {
                at + ids[at..].partition_point(|&h| (h as usize) < x)
            } else {
                at + 1
            };
            if let Some(&h) = ids.get(next) {
                self.heap.push(std::cmp::Reverse((h, ids, next)));
            }
        }
        None
    }
}

/// For every box, the boxes before it that meet it (closed: touching counts),
/// in increasing order; `None` boxes meet nothing. A loose grid in three
/// dimensions, a level per size class, as [`Grid`]: a column of n boxes is
/// O(n) work, not the n²/2 of testing every box below.
pub fn meeting_before(boxes: &[Option<([f64; 3], [f64; 3])>]) -> Vec<Vec<usize>> {
    type Key = [i64; 3];
    let extent =
        |(lo, hi): &([f64; 3], [f64; 3])| (0..3).map(|d| hi[d] - lo[d]).fold(0.0, f64::max);
    let present = |b: &&([f64; 3], [f64; 3])| {
        b.0.iter().chain(&b.1).all(|v| v.is_finite()) && (0..3).all(|d| b.1[d] >= b.0[d])
    };
    let smallest = boxes
        .iter()
        .flatten()
        .filter(present)
        .map(extent)
        .filter(|&e| e > 0.0)
        .fold(f64::INFINITY, f64::min);
    let smallest = if smallest.is_finite() { smallest } else { 1.0 };
    let key = |p: [f64; 3], side: f64| -> Key { p.map(|v| (v / side).floor() as i64) };
    // Per level: its side, its cells' keys and indices (in increasing order).
    type Level3 = (
        f64,
        Vec<(Key, Vec<usize>)>,
        std::collections::HashMap<Key, usize>,
    );
    let mut levels: Vec<Level3> = Vec::new();
    let mut out = vec![Vec::new(); boxes.len()];
    for (i, b) in boxes.iter().enumerate() {
        let Some(b) = b.as_ref().filter(present) else {
            continue;
        };
        let (lo, hi) = *b;
        // The boxes before i: at each level, the cells a box meeting b can start in.
        let mut found = Vec::new();
        for (side, cells, index) in &levels {
            let from = key(lo.map(|v| v - side), *side);
            let to = key(hi, *side);
            let span = (0..3).fold(1i64, |a, d| a.saturating_mul(to[d] - from[d] + 1));
            let meets = |j: usize| {
                boxes[j].is_some_and(|(l, h)| (0..3).all(|d| l[d] <= hi[d] && lo[d] <= h[d]))
            };
            let mut visit =
                |ids: &Vec<usize>| found.extend(ids.iter().copied().filter(|&j| meets(j)));
            if span <= cells.len() as i64 {
                for x in from[0]..=to[0] {
                    for y in from[1]..=to[1] {
                        for z in from[2]..=to[2] {
                            if let Some(&slot) = index.get(&[x, y, z]) {
                                visit(&cells[slot].1);
                            }
                        }
                    }
                }
            } else {
                for (k, ids) in cells {
                    if (0..3).all(|d| (from[d]..=to[d]).contains(&k[d])) {
                        visit(ids);
                    }
                }
            }
        }
        found.sort_unstable();
        out[i] = found;
        // Then b joins its level.
        let mut level = (extent(b) / smallest).log2().ceil().max(0.0) as usize;
        while smallest * 2f64.powi(level as i32) < extent(b) {
            level += 1;
        }
        while levels.len() <= level {
            let side = smallest * 2f64.powi(levels.len() as i32);
            levels.push((side, Vec::new(), std::collections::HashMap::new()));
        }
        let (side, cells, index) = &mut levels[level];
        let k = key(lo, *side);
        let slot = *index.entry(k).or_insert_with(|| {
            cells.push((k, Vec::new()));
            cells.len() - 1
        });
        cells[slot].1.push(i);
    }
    out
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

    #[test]
    fn the_grid_rows_give_the_overlapping_pairs_in_order() {
        // Small and large rectangles, a line inside the large one (its
        // interior overlaps, as for `Rect::overlaps`), a stack of three alike.
        let rects = [
            rect(0.0, 0.0, 1.0, 1.0),
            rect(1.0, 0.0, 2.0, 1.0),
            rect(0.5, 0.5, 1.5, 1.5),
            rect(-10.0, -10.0, 10.0, 10.0),
            rect(5.0, 5.0, 6.0, 6.0),
            rect(3.0, 3.0, 3.0, 4.0),
            rect(5.0, 5.0, 6.0, 6.0),
            rect(5.0, 5.0, 6.0, 6.0),
        ];
        let grid = Grid::new(&rects);
        let mut pairs = Vec::new();
        for i in 0..rects.len() {
            let mut row = grid.row(i);
            let mut x = i + 1;
            while let Some(g) = row.next_at_least(x) {
                pairs.push((i, g));
                x = g + 1;
            }
        }
        assert_eq!(pairs, overlapping_pairs(&rects));
        assert_eq!(pairs.len(), 12);
        // A jump skips what lies before it: row 3 from 6 on.
        let boxes: Vec<Option<([f64; 3], [f64; 3])>> = rects
            .iter()
            .map(|r| Some(([r.min[0], r.min[1], 0.0], [r.max[0], r.max[1], 1.0])))
            .collect();
        let before = meeting_before(&boxes);
        // Touching counts here: 0 and 1 meet, 5 lies in 3.
        assert_eq!(before[1], [0]);
        assert_eq!(before[5], [3]);
        assert_eq!(before[7], [3, 4, 6]);
        assert_eq!(grid.row(3).next_at_least(6), Some(6));
    }
}
