//! The intersection matrix IM and the precedence constraint matrix CM, by the
//! thesis' Algorithm 5.2.
//!
//! Rows and columns are the table (0) and the parts in the taught order
//! (1…n). Cells of the upper triangle are visited in order of the distance of
//! their two parts in the taught order (the diagonals of the matrix): a pair
//! (j, g) is implicitly constrained (CM = 2, IM = −1) when some k between
//! them has CM(j, k) ≥ 2 and CM(k, g) ≥ 2; only otherwise is the geometric
//! check made (IM = 0 or 1, CM = 3·IM). −9 marks cells that never apply.

/// A cell that never applies (the diagonal and the lower triangle).
pub const NEVER: i8 = -9;
/// An IM cell deduced rather than checked.
pub const DEDUCED: i8 = -1;
/// A CM cell of a direct precedence constraint.
pub const DIRECT: i8 = 3;
/// A CM cell of an implicit precedence constraint.
pub const IMPLICIT: i8 = 2;

/// IM and CM over the table and `n` parts.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Matrices {
    pub im: Vec<Vec<i8>>,
    pub cm: Vec<Vec<i8>>,
    /// How many IM cells were computed by a geometric check.
    pub geometric_checks: usize,
}

impl Matrices {
    /// Run Algorithm 5.2. `intersects(i, j)` is the geometric check of parts
    /// `i < j` (0-based taught indices); `table_row_deduced` says whether the
    /// table's IM row reads −1 (its relations deduced) or −9 (never applies).
    pub fn deduce(
        n: usize,
        table_row_deduced: bool,
        mut intersects: impl FnMut(usize, usize) -> bool,
    ) -> Matrices {
        let size = n + 1;
        let mut im = vec![vec![NEVER; size]; size];
        let mut cm = vec![vec![NEVER; size]; size];
        let mut geometric_checks = 0;
        // The cells of a row depend on the cells to their left and on the rows
        // below, so the rows are filled from the last up, each from left to
        // right: the same cells as by diagonals, in O(n²) steps instead of
        // O(n³). `reach[j]`: the parts g > j with CM(j, g) ≥ 2, as bits (its
        // transitive closure); `implied`: the parts some k already in
        // `reach[j]` reaches, i.e. those with a k between j and them.
        let words = size.div_ceil(64);
        let mut reach = vec![vec![0u64; words]; size];
        let has = |bits: &[u64], x: usize| bits[x / 64] >> (x % 64) & 1 == 1;
        for j in (1..=n).rev() {
            let mut row = vec![0u64; words];
            let mut implied = vec![0u64; words];
            for g in j + 1..=n {
                if has(&implied, g) {
                    cm[j][g] = IMPLICIT;
                    im[j][g] = DEDUCED;
                } else {
                    geometric_checks += 1;
                    let hit = intersects(j - 1, g - 1);
                    im[j][g] = i8::from(hit);
                    cm[j][g] = DIRECT * i8::from(hit);
                    if !hit {
                        continue;
                    }
                    for (w, r) in implied.iter_mut().zip(&reach[g]) {
                        *w |= r;
                    }
                }
                row[g / 64] |= 1 << (g % 64);
            }
            reach[j] = row;
        }
        // The table row: a part no earlier part constrains rests on the table
        // directly (3); one that some part precedes reaches it through them (2).
        for g in 1..=n {
            cm[0][g] = if (1..g).any(|j| cm[j][g] >= IMPLICIT) {
                IMPLICIT
            } else {
                DIRECT
            };
            if table_row_deduced {
                im[0][g] = DEDUCED;
            }
        }
        Matrices {
            im,
            cm,
            geometric_checks,
        }
    }

    /// The number of parts.
    pub fn parts(&self) -> usize {
        self.cm.len() - 1
    }

    /// The direct constraints `(before, after)` over 0 = table, 1…n = parts.
    pub fn direct_constraints(&self) -> Vec<(usize, usize)> {
        let size = self.cm.len();
        (0..size)
            .flat_map(|i| (0..size).map(move |j| (i, j)))
            .filter(|&(i, j)| self.cm[i][j] == DIRECT)
            .collect()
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
    }

    #[test]
    fn disjoint_parts_need_every_check() {
        let m = Matrices::deduce(7, true, |_, _| false);
        assert_eq!(m.geometric_checks, 21);
        assert!(m.cm[0][1..].iter().all(|&c| c == DIRECT));
    }
}
