//! The intersection matrix IM and the precedence constraint matrix CM, by the
//! thesis' Algorithm 5.2.
//!
//! Rows and columns are the table (0) and the parts in the taught order
//! (1…n). Cells of the upper triangle are visited in order of the distance of
//! their two parts in the taught order (the diagonals of the matrix): a pair
//! (j, g) is implicitly constrained (CM = 2, IM = −1) when some k between
//! them has CM(j, k) ≥ 2 and CM(k, g) ≥ 2; only otherwise is the geometric
//! check made (IM = 0 or 1, CM = 3·IM). −9 marks cells that never apply.
//!
//! The matrices are not stored cell by cell: every cell follows from the
//! direct constraints (CM = 3) and their transitive closure (CM ≥ 2), kept per
//! row as sorted indices and as intervals of indices ([`Matrices::cm`],
//! [`Matrices::cm_row`]). A tower of n parts is n intervals, not n² cells.

/// A cell that never applies (the diagonal and the lower triangle).
pub const NEVER: i8 = -9;
/// An IM cell deduced rather than checked.
pub const DEDUCED: i8 = -1;
/// A CM cell of a direct precedence constraint.
pub const DIRECT: i8 = 3;
/// A CM cell of an implicit precedence constraint.
pub const IMPLICIT: i8 = 2;

/// The most entries (direct constraints and closure intervals) stored: about
/// 130 MB. Parts in the same place, taught interleaved (two towers taught a
/// part of each in turn), make a closure of n²/4 separate indices.
pub const STORE_LIMIT: usize = 1 << 24;

/// The closure outgrew [`STORE_LIMIT`] entries (at `rows` rows from the end).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TooLarge {
    pub entries: usize,
    pub rows: usize,
}

/// IM and CM over the table and `n` parts, by their direct constraints and
/// the closure.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Matrices {
    n: usize,
    /// Whether the table's IM row reads −1 (deduced) rather than −9.
    table_row_deduced: bool,
    /// The direct successors of every row, sorted: row j is
    /// `direct[direct_rows[j].0..direct_rows[j].1]`.
    direct: Vec<u32>,
    direct_rows: Vec<(usize, usize)>,
    /// The parts every row precedes (CM ≥ 2), as disjoint inclusive
    /// intervals in increasing order, indexed as `direct`.
    closure: Vec<[u32; 2]>,
    closure_rows: Vec<(usize, usize)>,
    /// Whether some part precedes part g (the table row's CM is then 2).
    constrained: Vec<bool>,
    /// How many IM cells were computed by a geometric check: the pairs not
    /// deduced, checked or (for pairs whose boxes do not overlap) counted.
    pub geometric_checks: usize,
}

impl Matrices {
    /// Run Algorithm 5.2 checking every pair not deduced. `intersects(i, j)`
    /// is the geometric check of parts `i < j` (0-based taught indices);
    /// `table_row_deduced` says whether the table's IM row reads −1 (its
    /// relations deduced) or −9 (never applies).
    pub fn deduce(
        n: usize,
        table_row_deduced: bool,
        intersects: impl FnMut(usize, usize) -> bool,
    ) -> Matrices {
        let every = |_: usize, from: usize| (from < n).then_some(from);
        match Matrices::deduce_among(n, table_row_deduced, every, intersects, usize::MAX) {
            Ok(m) => m,
            Err(_) => unreachable!("no store limit was set"),
        }
    }

    /// Algorithm 5.2 where only candidate pairs can intersect:
    /// `next_candidate(i, from)` is the smallest part g ≥ `from` (g > i) whose
    /// pair with `i` may intersect, asked for rows `i` from the last up and,
    /// within a row, with `from` increasing; `intersects` is asked only for
    /// candidates not deduced. A pair neither deduced nor a candidate counts
    /// as checked and missed, as the thesis would have checked it. Fails when
    /// more than `limit` entries would be stored.
    pub fn deduce_among(
        n: usize,
        table_row_deduced: bool,
        mut next_candidate: impl FnMut(usize, usize) -> Option<usize>,
        mut intersects: impl FnMut(usize, usize) -> bool,
        limit: usize,
    ) -> Result<Matrices, TooLarge> {
        let mut m = Matrices {
            n,
            table_row_deduced,
            direct: Vec::new(),
            direct_rows: vec![(0, 0); n + 1],
            closure: Vec::new(),
            closure_rows: vec![(0, 0); n + 1],
            constrained: vec![false; n + 1],
            geometric_checks: 0,
        };
        // The cells of a row depend on the cells to their left and on the rows
        // below, so the rows are filled from the last up, each from left to
        // right: the same cells as by diagonals. `implied`: the parts some k
        // already among the row's CM ≥ 2 cells precedes, i.e. those with a k
        // between the row's part and them; a run of them is jumped over.
        let mut implied = Scratch::new(n + 2);
        for j in (1..=n).rev() {
            let first = m.direct.len();
            let mut from = j + 1;
            while from <= n {
                let Some(g) = next_candidate(j - 1, from - 1).map(|c| c + 1) else {
                    break;
                };
                if implied.has(g) {
                    from = implied.next_clear(g);
                    continue;
                }
                if intersects(j - 1, g - 1) {
                    m.direct.push(g as u32);
                    m.constrained[g] = true;
                    let (a, b) = m.closure_rows[g];
                    for &[lo, hi] in &m.closure[a..b] {
                        implied.set_range(lo as usize, hi as usize);
                    }
                }
                from = g + 1;
            }
            let direct = m.direct.len() - first;
            for &d in &m.direct[first..] {
                implied.set_range(d as usize, d as usize);
            }
            let start = m.closure.len();
            let reached = implied.drain_into(&mut m.closure);
            m.direct_rows[j] = (first, m.direct.len());
            m.closure_rows[j] = (start, m.closure.len());
            // Every pair of the row not deduced is a check: the reached parts
            // other than the direct ones were deduced.
            m.geometric_checks += (n - j) - (reached - direct);
            let entries = m.direct.len() + m.closure.len();
            if entries > limit {
                return Err(TooLarge {
                    entries,
                    rows: n + 1 - j,
                });
            }
        }
        Ok(m)
    }

    /// The number of parts.
    pub fn parts(&self) -> usize {
        self.n
    }

    fn direct_row(&self, i: usize) -> &[u32] {
        let (a, b) = self.direct_rows[i];
        &self.direct[a..b]
    }

    fn closure_row(&self, i: usize) -> &[[u32; 2]] {
        let (a, b) = self.closure_rows[i];
        &self.closure[a..b]
    }

    /// CM(i, j), 0 the table.
    pub fn cm(&self, i: usize, j: usize) -> i8 {
        self.cell(i, j, false)
    }

    /// IM(i, j), 0 the table.
    pub fn im(&self, i: usize, j: usize) -> i8 {
        self.cell(i, j, true)
    }

    fn cell(&self, i: usize, j: usize, im: bool) -> i8 {
        if j == 0 || j > self.n || (i > 0 && j <= i) {
            return NEVER;
        }
        let precedes = || {
            let row = self.closure_row(i);
            let at = row.partition_point(|&[_, hi]| (hi as usize) < j);
            row.get(at).is_some_and(|&[lo, _]| lo as usize <= j)
        };
        match (i, im) {
            (0, true) if self.table_row_deduced => DEDUCED,
            (0, true) => NEVER,
            (0, false) if self.constrained[j] => IMPLICIT,
            (0, false) => DIRECT,
            _ if self.direct_row(i).binary_search(&(j as u32)).is_ok() => {
                if im {
                    1
                } else {
                    DIRECT
                }
            }
            _ if precedes() => {
                if im {
                    DEDUCED
                } else {
                    IMPLICIT
                }
            }
            _ => 0,
        }
    }

    /// The cells of CM's row `i`, from column 0, in O(n).
    pub fn cm_row(&self, i: usize) -> Row<'_> {
        Row::new(self, i, false)
    }

    /// The cells of IM's row `i`, from column 0, in O(n).
    pub fn im_row(&self, i: usize) -> Row<'_> {
        Row::new(self, i, true)
    }

    /// The direct constraints `(before, after)` over 0 = table, 1…n = parts,
    /// row by row.
    pub fn direct_constraints(&self) -> Vec<(usize, usize)> {
        let table = (1..=self.n)
            .filter(|&g| !self.constrained[g])
            .map(|g| (0, g));
        let parts =
            (1..=self.n).flat_map(|i| self.direct_row(i).iter().map(move |&g| (i, g as usize)));
        table.chain(parts).collect()
    }
}

/// One row of IM or CM, cell by cell.
pub struct Row<'a> {
    m: &'a Matrices,
    i: usize,
    im: bool,
    column: usize,
    direct: &'a [u32],
    closure: &'a [[u32; 2]],
}

impl<'a> Row<'a> {
    fn new(m: &'a Matrices, i: usize, im: bool) -> Row<'a> {
        let (direct, closure) = if i == 0 {
            (&[][..], &[][..])
        } else {
            (m.direct_row(i), m.closure_row(i))
        };
        Row {
            m,
            i,
            im,
            column: 0,
            direct,
            closure,
        }
    }
}

impl Iterator for Row<'_> {
    type Item = i8;

    fn next(&mut self) -> Option<i8> {
        let j = self.column;
        if j > self.m.n {
            return None;
        }
        self.column += 1;
        if self.i == 0 || j <= self.i {
            return Some(self.m.cell(self.i, j, self.im));
        }
        while self.direct.first().is_some_and(|&d| (d as usize) < j) {
            self.direct = &self.direct[1..];
        }
        while self
            .closure
            .first()
            .is_some_and(|&[_, hi]| (hi as usize) < j)
        {
            self.closure = &self.closure[1..];
        }
        let (direct, implicit) = if self.im {
            (1, DEDUCED)
        } else {
            (DIRECT, IMPLICIT)
        };
        Some(if self.direct.first() == Some(&(j as u32)) {
            direct
        } else if self
            .closure
            .first()
            .is_some_and(|&[lo, _]| lo as usize <= j)
        {
            implicit
        } else {
            0
        })
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = (self.m.n + 1).saturating_sub(self.column);
        (left, Some(left))
    }
}

impl ExactSizeIterator for Row<'_> {}

/// A set of indices as bits, cleared as it is read.
struct Scratch {
    words: Vec<u64>,
    /// The range of words that may hold bits.
    touched: Option<(usize, usize)>,
}

impl Scratch {
    fn new(bits: usize) -> Scratch {
        Scratch {
            words: vec![0; bits.div_ceil(64)],
            touched: None,
        }
    }

    fn has(&self, x: usize) -> bool {
        self.words[x / 64] >> (x % 64) & 1 == 1
    }

    /// Set `lo..=hi`.
    fn set_range(&mut self, lo: usize, hi: usize) {
        let (a, b) = (lo / 64, hi / 64);
        self.touched = Some(self.touched.map_or((a, b), |(x, y)| (x.min(a), y.max(b))));
        for w in a..=b {
            let from = if w == a { lo % 64 } else { 0 };
            let to = if w == b { hi % 64 } else { 63 };
            self.words[w] |= (u64::MAX >> (63 - to)) & (u64::MAX << from);
        }
    }

    /// The smallest index at least `x` not in the set (the set must leave one).
    fn next_clear(&self, x: usize) -> usize {
        let mut w = x / 64;
        let mut bits = !self.words[w] & (u64::MAX << (x % 64));
        while bits == 0 {
            w += 1;
            bits = !self.words[w];
        }
        w * 64 + bits.trailing_zeros() as usize
    }

    /// Append the set's runs to `out` as inclusive intervals, empty the set,
    /// and return how many indices it held.
    fn drain_into(&mut self, out: &mut Vec<[u32; 2]>) -> usize {
        let Some((a, b)) = self.touched.take() else {
            return 0;
        };
        let mut count = 0;
        let mut w = a;
        let mut bits = self.words[w];
        loop {
            while bits == 0 {
                w += 1;
                if w > b {
                    self.words[a..=b].fill(0);
                    return count;
                }
                bits = self.words[w];
            }
            let lo = w * 64 + bits.trailing_zeros() as usize;
            let hi = self.next_clear(lo) - 1;
            out.push([lo as u32, hi as u32]);
            count += hi + 1 - lo;
            // Resume after the run.
            w = (hi + 1) / 64;
            if w > b {
                self.words[a..=b].fill(0);
                return count;
            }
            bits = self.words[w] & (u64::MAX << ((hi + 1) % 64));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_chain_needs_one_check_per_neighbour() {
        // Seven parts, each on the one before: only neighbours are checked.
        let m = Matrices::deduce(7, false, |i, j| j == i + 1);
        assert_eq!(m.geometric_checks, 6);
        assert_eq!(m.direct_constraints().len(), 7);
        // The closure of the first part is one interval, 2..=7.
        assert_eq!(m.closure_row(1), &[[2, 7]]);
        assert_eq!(m.cm_row(1).collect::<Vec<_>>(), [-9, -9, 3, 2, 2, 2, 2, 2]);
    }

    #[test]
    fn disjoint_parts_need_every_check() {
        let m = Matrices::deduce(7, true, |_, _| false);
        assert_eq!(m.geometric_checks, 21);
        assert!(m.cm_row(0).skip(1).all(|c| c == DIRECT));
    }

    #[test]
    fn two_towers_taught_in_turn_store_a_quarter_of_the_pairs() {
        // Parts 2k and 2k + 2 (0-based) in one tower, odd ones in the other:
        // row 1 precedes 3, 5, 7, …, one interval each. 40 parts: rows of
        // 19, 19, 18, 18, …, 0, 0 intervals, 380, and 38 direct constraints.
        // Under a limit of 100 entries, the 20th row from the end passes it.
        let tower = |i: usize, j: usize| j == i + 2;
        let m = Matrices::deduce(40, false, tower);
        assert_eq!(m.closure.len(), 380);
        assert_eq!(m.direct.len(), 38);
        let capped = Matrices::deduce_among(40, false, |_, f| (f < 40).then_some(f), tower, 100);
        assert_eq!(
            capped.map(|_| ()),
            Err(TooLarge {
                entries: 108,
                rows: 20
            })
        );
    }
}
