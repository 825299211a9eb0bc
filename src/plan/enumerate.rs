//! Every feasible sequence, streamed in lexicographic order of the taught
//! index (the order of the thesis' Appendix A: sequence 1 is the taught
//! order), in memory linear in the number of parts.

use super::count::{TooWide, completions};
use super::poset::{Bits, Poset, Wide, masks, successors};
use num_bigint::BigUint;

/// A depth-first walk of the feasible assembly tree, smallest index first.
///
/// At each depth it keeps the set of parts available there (all their
/// predecessors placed) and the subset not tried yet; placing a part updates
/// availability through its successors only, so most steps cost O(1).
pub struct Extensions<B: Bits> {
    masks: Vec<B>,
    succs: Vec<Vec<usize>>,
    placed: B,
    order: Vec<usize>,
    /// `avail[d]`: the parts available after `order[..d]`.
    avail: Vec<B>,
    /// `untried[d]`: the parts of `avail[d]` not tried at depth `d` yet.
    untried: Vec<B>,
    /// The sequence in `order` has not been returned yet.
    pending: bool,
    done: bool,
}

impl<B: Bits> Extensions<B> {
    fn start(poset: &Poset) -> Extensions<B> {
        let n = poset.len();
        let masks: Vec<B> = masks(poset);
        let empty = B::empty(n);
        let mut first = B::empty(n);
        for (x, m) in masks.iter().enumerate() {
            if m.is_subset(&empty) {
                first.insert(x);
            }
        }
        let mut avail = vec![B::empty(n); n + 1];
        let mut untried = vec![B::empty(n); n + 1];
        avail[0] = first.clone();
        untried[0] = first;
        Extensions {
            masks,
            succs: successors(poset),
            placed: empty,
            order: Vec::with_capacity(n),
            avail,
            untried,
            pending: false,
            done: false,
        }
    }

    /// All sequences, from the first.
    pub fn new(poset: &Poset) -> Extensions<B> {
        let mut walk = Extensions::<B>::start(poset);
        walk.descend();
        walk
    }

    /// The sequences from the `skip`-th (0-based) on, reached without walking
    /// the ones before: whole subtrees are jumped by counting their leaves.
    /// Nothing is counted when nothing is skipped, and counting stops as soon
    /// as the rest of the skip is zero (the first leaf below is the one).
    pub fn starting_at(poset: &Poset, skip: &BigUint) -> Result<Extensions<B>, TooWide> {
        let mut walk = Extensions::<B>::start(poset);
        let mut left = skip.clone();
        while left != BigUint::ZERO {
            let depth = walk.order.len();
            let Some(x) = walk.untried[depth].lowest() else {
                // `skip` is beyond the last sequence.
                walk.done = true;
                return Ok(walk);
            };
            walk.untried[depth].remove(x);
            walk.placed.insert(x);
            let below = completions(poset, |y| walk.placed.contains(y))?;
            walk.placed.remove(x);
            if left < below {
                walk.place(x);
            } else {
                left -= below;
            }
        }
        walk.descend();
        Ok(walk)
    }

    /// Append `x` (available, already removed from the untried set).
    fn place(&mut self, x: usize) {
        let depth = self.order.len();
        self.order.push(x);
        self.placed.insert(x);
        let mut next = self.avail[depth].clone();
        next.remove(x);
        for &y in &self.succs[x] {
            if !self.placed.contains(y) && self.masks[y].is_subset(&self.placed) {
                next.insert(y);
            }
        }
        self.untried[depth + 1] = next.clone();
        self.avail[depth + 1] = next;
    }

    /// Extend the current prefix with the smallest choices until it is full,
    /// backtracking where nothing is left to try.
    fn descend(&mut self) {
        let n = self.masks.len();
        loop {
            let depth = self.order.len();
            if depth == n {
                self.pending = true;
                return;
            }
            match self.untried[depth].lowest() {
                Some(x) => {
                    self.untried[depth].remove(x);
                    self.place(x);
                }
                None => {
                    let Some(x) = self.order.pop() else {
                        self.done = true;
                        return;
                    };
                    self.placed.remove(x);
                }
            }
        }
    }

    /// The next sequence, as taught indices; `None` after the last.
    pub fn next_sequence(&mut self) -> Option<&[usize]> {
        if self.done {
            return None;
        }
        if !self.pending {
            // Leave the sequence returned last, then find the next leaf.
            let Some(x) = self.order.pop() else {
                // The empty order has one sequence, the empty one, returned.
                self.done = true;
                return None;
            };
            self.placed.remove(x);
            self.descend();
            if self.done {
                return None;
            }
        }
        self.pending = false;
        Some(&self.order)
    }

    /// How many sequences remain, walking them (the counted-only path).
    pub fn count_remaining(&mut self) -> u64 {
        let mut n = 0;
        while self.next_sequence().is_some() {
            n += 1;
        }
        n
    }
}

/// A walk over the sequences of any number of parts: bit sets of 128 bits
/// where they suffice, of any width beyond.
pub enum Walker {
    Narrow(Extensions<u128>),
    Wide(Extensions<Wide>),
}

impl Walker {
    /// The sequences from the `skip`-th (0-based) on.
    pub fn starting_at(poset: &Poset, skip: &BigUint) -> Result<Walker, TooWide> {
        Ok(if poset.len() <= 128 {
            Walker::Narrow(Extensions::starting_at(poset, skip)?)
        } else {
            Walker::Wide(Extensions::starting_at(poset, skip)?)
        })
    }

    pub fn next_sequence(&mut self) -> Option<&[usize]> {
        match self {
            Walker::Narrow(w) => w.next_sequence(),
            Walker::Wide(w) => w.next_sequence(),
        }
    }
}

/// The 0-based position of `order` in the lexicographic list of sequences:
/// how many sequences come before it (each smaller choice at each step
/// contributes the number of its completions). `Ok(None)` if it is not one.
pub fn rank(poset: &Poset, order: &[usize]) -> Result<Option<BigUint>, TooWide> {
    if !poset.is_linear_extension(order) {
        return Ok(None);
    }
    let mut placed = vec![false; poset.len()];
    let mut before = BigUint::ZERO;
    for &x in order {
        for y in 0..x {
            if !placed[y] && poset.preds[y].iter().all(|&p| placed[p]) {
                before += completions(poset, |z| z == y || placed[z])?;
            }
        }
        placed[x] = true;
    }
    Ok(Some(before))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all(poset: &Poset) -> Vec<Vec<usize>> {
        let mut walk = Extensions::<u128>::new(poset);
        let mut out = Vec::new();
        while let Some(s) = walk.next_sequence() {
            out.push(s.to_vec());
        }
        out
    }

    #[test]
    fn sample4_has_five_sequences_in_lexicographic_order() {
        // P1 → P3, P2 → P3, P2 → P4 (0-based).
        let poset = Poset::new(4, &[(0, 2), (1, 2), (1, 3)]);
        assert_eq!(
            all(&poset),
            vec![
                vec![0, 1, 2, 3],
                vec![0, 1, 3, 2],
                vec![1, 0, 2, 3],
                vec![1, 0, 3, 2],
                vec![1, 3, 0, 2],
            ]
        );
    }

    #[test]
    fn starting_at_skips_exactly() {
        let poset = Poset::new(4, &[(0, 2), (1, 2), (1, 3)]);
        let every = all(&poset);
        for k in 0..6u32 {
            let mut walk = Extensions::<u128>::starting_at(&poset, &BigUint::from(k)).unwrap();
            let rest: Vec<Vec<usize>> =
                std::iter::from_fn(|| walk.next_sequence().map(<[usize]>::to_vec)).collect();
            assert_eq!(rest, every[(k as usize).min(5)..].to_vec(), "skip {k}");
        }
    }

    #[test]
    fn rank_inverts_the_enumeration() {
        let poset = Poset::new(4, &[(0, 2), (1, 2), (1, 3)]);
        for (k, s) in all(&poset).iter().enumerate() {
            assert_eq!(rank(&poset, s), Ok(Some(BigUint::from(k))));
        }
        assert_eq!(rank(&poset, &[2, 0, 1, 3]), Ok(None));
    }

    #[test]
    fn the_empty_order_has_one_empty_sequence() {
        assert_eq!(all(&Poset::new(0, &[])), vec![Vec::<usize>::new()]);
    }
}
