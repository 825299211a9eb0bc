//! Every feasible sequence, streamed in lexicographic order of the taught
//! index (the order of the thesis' Appendix A: sequence 1 is the taught
//! order), in memory linear in the number of parts.

use super::count::{TooWide, completions, completions_exceed};
use super::poset::{Bits, Poset, Wide, successors};
use num_bigint::BigUint;

/// A depth-first walk of the feasible assembly tree, smallest index first.
///
/// It keeps one set of the parts available after the current prefix (all
/// their predecessors placed) and, per depth, the parts that placing its part
/// made available: the choices at a depth are tried in increasing order, so
/// those not tried yet are the available ones after the one tried last, and
/// backing up restores the set. Placing a part updates availability through
/// its successors only (a count of predecessors not placed per part), so most
/// steps cost O(1) and the memory is linear in the parts (10⁵ parts are 10⁵
/// bits a set, not one set a depth).
pub struct Extensions<B: Bits> {
    succs: Vec<Vec<usize>>,
    /// Per part, how many of its predecessors are not placed.
    missing: Vec<usize>,
    placed: B,
    /// The parts available after `order`.
    avail: B,
    order: Vec<usize>,
    /// The parts each depth's part made available, from `opened_at[d]` on.
    opened: Vec<usize>,
    opened_at: Vec<usize>,
    /// The sequence in `order` has not been returned yet.
    pending: bool,
    done: bool,
}

impl<B: Bits> Extensions<B> {
    fn start(poset: &Poset) -> Extensions<B> {
        let n = poset.len();
        let missing: Vec<usize> = poset.preds.iter().map(Vec::len).collect();
        let mut avail = B::empty(n);
        for (x, &m) in missing.iter().enumerate() {
            if m == 0 {
                avail.insert(x);
            }
        }
        Extensions {
            succs: successors(poset),
            missing,
            placed: B::empty(n),
            avail,
            order: Vec::with_capacity(n),
            opened: Vec::new(),
            opened_at: Vec::with_capacity(n),
            pending: false,
            done: false,
        }
    }

    /// All sequences, from the first.
    pub fn new(poset: &Poset) -> Extensions<B> {
        let mut walk = Extensions::<B>::start(poset);
        walk.descend(None);
        walk
    }

    /// The sequences from the `skip`-th (0-based) on, reached without walking
    /// the ones before: whole subtrees are jumped by counting their leaves.
    /// Nothing is counted when nothing is skipped, and counting stops as soon
    /// as the rest of the skip is zero (the first leaf below is the one).
    pub fn starting_at(poset: &Poset, skip: &BigUint) -> Result<Extensions<B>, TooWide> {
        let mut walk = Extensions::<B>::start(poset);
        let mut left = skip.clone();
        // The choice tried last at the current depth.
        let mut tried = None;
        while left != BigUint::ZERO {
            let Some(x) = walk.next_choice(tried) else {
                // `skip` is beyond the last sequence.
                walk.done = true;
                return Ok(walk);
            };
            tried = Some(x);
            walk.placed.insert(x);
            // Surely more below than left to skip: no need to count them.
            let more = completions_exceed(poset, |y| walk.placed.contains(y), &left);
            let below = match more {
                true => None,
                false => Some(completions(poset, |y| walk.placed.contains(y))?),
            };
            walk.placed.remove(x);
            match below {
                Some(below) if left >= below => left -= below,
                _ => {
                    walk.place(x);
                    tried = None;
                }
            }
        }
        walk.descend(tried);
        Ok(walk)
    }

    /// The smallest available part after `tried` (from the first if `None`).
    fn next_choice(&self, tried: Option<usize>) -> Option<usize> {
        match tried {
            None => self.avail.lowest(),
            Some(x) => self.avail.next_after(x),
        }
    }

    /// Append `x` (available).
    fn place(&mut self, x: usize) {
        self.order.push(x);
        self.placed.insert(x);
        self.avail.remove(x);
        self.opened_at.push(self.opened.len());
        for &y in &self.succs[x] {
            self.missing[y] -= 1;
            if self.missing[y] == 0 {
                self.avail.insert(y);
                self.opened.push(y);
            }
        }
    }

    /// Take the last part off the prefix, restoring what was available before it.
    fn unplace(&mut self) -> Option<usize> {
        let x = self.order.pop()?;
        let from = self.opened_at.pop().unwrap_or(0);
        for y in self.opened.drain(from..) {
            self.avail.remove(y);
        }
        for &y in &self.succs[x] {
            self.missing[y] += 1;
        }
        self.placed.remove(x);
        self.avail.insert(x);
        Some(x)
    }

    /// Extend the current prefix with the smallest choices until it is full,
    /// backtracking where nothing is left to try; `tried` is the choice tried
    /// last at the current depth.
    fn descend(&mut self, mut tried: Option<usize>) {
        let n = self.missing.len();
        loop {
            if self.order.len() == n {
                self.pending = true;
                return;
            }
            match self.next_choice(tried) {
                Some(x) => {
                    self.place(x);
                    tried = None;
                }
                None => {
                    let Some(x) = self.unplace() else {
                        self.done = true;
                        return;
                    };
                    tried = Some(x);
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
            let Some(x) = self.unplace() else {
                // The empty order has one sequence, the empty one, returned.
                self.done = true;
                return None;
            };
            self.descend(Some(x));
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
