//! Exact counting of feasible sequences (linear extensions) without
//! enumerating them: dynamic programming over the lattice of downsets, one
//! independent component at a time, combined by a multinomial.

use super::poset::{Bits, Poset, Wide, masks};
use num_bigint::BigUint;
use num_traits::One;
use std::collections::HashMap;

type Map<K, V> = HashMap<K, V, foldhash::fast::FixedState>;

/// The number of feasible sequences and the size of the downset lattice.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Counts {
    /// Linear extensions of the order.
    pub sequences: BigUint,
    /// Downsets of the order (the empty one included): the product over components.
    pub downsets: BigUint,
    /// The largest piece the lattice had to be swept for, in elements
    /// (0 when the order came apart into chains and free parts).
    pub largest_component: usize,
}

/// The most downsets of one size the counter keeps (about 1 GB of keys and
/// counts at worst): a lattice wider than this is refused, not started.
pub const LEVEL_LIMIT: usize = 20_000_000;

/// A component whose lattice is too wide to count: its number of elements.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TooWide(pub usize);

/// Count the linear extensions of `poset` exactly.
///
/// The order is taken apart first, so that the lattice is swept only for
/// the pieces that need it: independent components combine by a multinomial
/// (their sequences interleave), and a part that comes before or after every
/// other part of its component (a base plate, a cover) splits it into the
/// parts below and above it, whose counts multiply.
pub fn count(poset: &Poset) -> Result<Counts, TooWide> {
    let mut largest = 0;
    let (sequences, downsets) = count_order(poset, &mut largest)?;
    Ok(Counts {
        sequences,
        downsets,
        largest_component: largest,
    })
}

/// Sequences and downsets of any order: its components, interleaved.
fn count_order(poset: &Poset, largest: &mut usize) -> Result<(BigUint, BigUint), TooWide> {
    let mut sequences = Vec::new();
    let mut downsets = Vec::new();
    let mut placed = 0u64;
    for component in poset.components() {
        let (c, d) = count_series(&poset.restrict(&component), largest)?;
        let k = component.len() as u64;
        // Interleave this component's k elements among the `placed` before it.
        sequences.push(c * binomial(placed + k, k));
        downsets.push(d);
        placed += k;
    }
    Ok((product(sequences), product(downsets)))
}

/// The product of `factors`, multiplied in pairs of like size: 10⁵ free parts
/// are 100 000! (456 574 digits), which one small factor at a time took 6 s.
fn product(mut factors: Vec<BigUint>) -> BigUint {
    while factors.len() > 1 {
        let mut next = Vec::with_capacity(factors.len().div_ceil(2));
        let mut pairs = factors.into_iter();
        while let Some(a) = pairs.next() {
            next.push(match pairs.next() {
                Some(b) => a * b,
                None => a,
            });
        }
        factors = next;
    }
    factors.pop().unwrap_or_else(BigUint::one)
}

/// Sequences and downsets of a connected order, split at the elements
/// comparable with every other (an ordinal sum of the pieces between them).
fn count_series(poset: &Poset, largest: &mut usize) -> Result<(BigUint, BigUint), TooWide> {
    let n = poset.len();
    if n <= 1 {
        return Ok((BigUint::one(), BigUint::from(n as u32 + 1)));
    }
    let Some((cut, rank)) = cuts(poset) else {
        *largest = (*largest).max(n);
        return count_connected(poset).ok_or(TooWide(n));
    };
    // Each element's place in the sum: how many cut elements lie below it;
    // a cut element is a piece of its own, after the pieces below it.
    let mut pieces: std::collections::BTreeMap<(usize, bool), Vec<usize>> = Default::default();
    for (x, &is_cut) in cut.iter().enumerate() {
        pieces.entry((rank[x], is_cut)).or_default().push(x);
    }
    let mut sequences = BigUint::one();
    let mut downsets = BigUint::one();
    for ((_, is_cut), elements) in pieces {
        let (c, d) = if is_cut {
            (BigUint::one(), BigUint::from(2u32))
        } else {
            count_order(&poset.restrict(&elements), largest)?
        };
        // An ordinal sum: each downset is whole pieces below and one piece's downset.
        sequences *= c;
        downsets += d - 1u32;
    }
    Ok((sequences, downsets))
}

/// Kahn's order: every element after its predecessors.
fn topological_order(poset: &Poset) -> Vec<usize> {
    let succs = super::poset::successors(poset);
    let mut indegree: Vec<usize> = poset.preds.iter().map(Vec::len).collect();
    let mut order: Vec<usize> = (0..poset.len()).filter(|&x| indegree[x] == 0).collect();
    let mut i = 0;
    while i < order.len() {
        for &y in &succs[order[i]] {
            indegree[y] -= 1;
            if indegree[y] == 0 {
                order.push(y);
            }
        }
        i += 1;
    }
    order
}

/// The elements comparable with every other (the cuts of an ordinal sum),
/// and for each element how many cuts lie below it; `None` when there is no
/// cut. In O(n + e), without the closure (a tower of 10⁵ parts has 5·10⁹
/// pairs in it):
///
/// Number the elements in Kahn's order, so that every constraint goes
/// forward. The order is an ordinal sum at k (each of the first k elements
/// below each of the others) exactly when every maximal element of the first
/// k has a constraint to every minimal element of the rest: a path between
/// them leaves the first k at once and enters the rest at its minimal end.
/// Element a is maximal among the first k for k in (a, first successor of a],
/// b minimal among the rest for k in (last predecessor of b, b], and a
/// constraint (a, b) joins both for k in (last predecessor of b, first
/// successor of a]: three counts per k by differences. An element is a cut
/// when the order is a sum just before it and just after it.
fn cuts(poset: &Poset) -> Option<(Vec<bool>, Vec<usize>)> {
    let n = poset.len();
    let order = topological_order(poset);
    if order.len() < n {
        return None;
    }
    let mut label = vec![0; n];
    for (k, &x) in order.iter().enumerate() {
        label[x] = k;
    }
    // By label: the first successor (n if none), the last predecessor + 1 (0 if none).
    let mut first_succ = vec![n; n];
    let mut after_last_pred = vec![0; n];
    for (x, preds) in poset.preds.iter().enumerate() {
        for &p in preds {
            let (a, b) = (label[p], label[x]);
            first_succ[a] = first_succ[a].min(b);
            after_last_pred[b] = after_last_pred[b].max(a + 1);
        }
    }
    // Differences over k = 0..=n of: maximal elements of the first k, minimal
    // elements of the rest, constraints between them.
    let mut maximal = vec![0i64; n + 2];
    let mut minimal = vec![0i64; n + 2];
    let mut joined = vec![0i64; n + 2];
    // +1 on lo..=hi
    fn add(d: &mut [i64], lo: usize, hi: usize) {
        if lo <= hi {
            d[lo] += 1;
            d[hi + 1] -= 1;
        }
    }
    for a in 0..n {
        add(&mut maximal, a + 1, first_succ[a]);
        add(&mut minimal, after_last_pred[a], a);
    }
    for (x, preds) in poset.preds.iter().enumerate() {
        for &p in preds {
            let (a, b) = (label[p], label[x]);
            add(
                &mut joined,
                after_last_pred[b].max(a + 1),
                first_succ[a].min(b),
            );
        }
    }
    let (mut mx, mut mn, mut jn) = (0i64, 0i64, 0i64);
    let split: Vec<bool> = (0..=n)
        .map(|k| {
            mx += maximal[k];
            mn += minimal[k];
            jn += joined[k];
            jn == mx * mn
        })
        .collect();
    let cut_at: Vec<bool> = (0..n).map(|k| split[k] && split[k + 1]).collect();
    if !cut_at.iter().any(|&c| c) {
        return None;
    }
    // A cut numbered before x lies below it (it is comparable with x).
    let mut cuts_before = vec![0; n];
    let mut seen = 0;
    for k in 0..n {
        cuts_before[k] = seen;
        seen += usize::from(cut_at[k]);
    }
    Some((
        (0..n).map(|x| cut_at[label[x]]).collect(),
        (0..n).map(|x| cuts_before[label[x]]).collect(),
    ))
}

/// Whether the downset lattice surely has a level wider than [`LEVEL_LIMIT`]:
/// the parts of one height (the longest chain below them) are pairwise
/// incomparable, and an antichain A of w parts gives C(w, ⌊w/2⌋) downsets of
/// one size (all that lies below A, with half of A). Cheap, so a sweep that
/// cannot succeed is refused before it starts.
fn surely_too_wide(poset: &Poset) -> bool {
    let n = poset.len();
    let mut height = vec![0usize; n];
    for x in topological_order(poset) {
        height[x] = poset.preds[x]
            .iter()
            .map(|&p| height[p] + 1)
            .max()
            .unwrap_or(0);
    }
    let mut layers = vec![0u64; n];
    for h in height {
        layers[h] += 1;
    }
    let widest = layers.into_iter().max().unwrap_or(0);
    binomial(widest, widest / 2) > BigUint::from(LEVEL_LIMIT)
}

/// Linear extensions and downsets of one component; `None` if too wide.
fn count_connected(poset: &Poset) -> Option<(BigUint, BigUint)> {
    if surely_too_wide(poset) {
        return None;
    }
    let (c, d) = if poset.len() <= 128 {
        // Fixed-width counts while they fit; big integers when they do not.
        match levels::<u128, u128>(poset) {
            Ok((c, d)) => (BigUint::from(c), d),
            Err(Stop::Overflow) => levels::<u128, BigUint>(poset).ok()?,
            Err(Stop::TooWide) => return None,
        }
    } else {
        levels::<Wide, BigUint>(poset).ok()?
    };
    Some((c, BigUint::from(d)))
}

enum Stop {
    Overflow,
    TooWide,
}

/// A count that may overflow.
trait Count: Clone {
    fn unit() -> Self;
    fn add(&mut self, other: &Self) -> bool;
}

impl Count for u128 {
    fn unit() -> u128 {
        1
    }
    fn add(&mut self, other: &u128) -> bool {
        match self.checked_add(*other) {
            Some(v) => {
                *self = v;
                true
            }
            None => false,
        }
    }
}

impl Count for BigUint {
    fn unit() -> BigUint {
        One::one()
    }
    fn add(&mut self, other: &BigUint) -> bool {
        *self += other;
        true
    }
}

/// Sweep the lattice level by level (downsets of size k → size k + 1),
/// keeping two levels: the number of ways to reach each downset.
fn levels<B: Bits, C: Count>(poset: &Poset) -> Result<(C, u128), Stop> {
    let n = poset.len();
    let masks: Vec<B> = masks(poset);
    let mut level: Map<B, C> = Map::default();
    level.insert(B::empty(n), C::unit());
    let mut downsets: u128 = 1;
    for _ in 0..n {
        let mut next: Map<B, C> = Map::default();
        for (d, c) in &level {
            for (x, mask) in masks.iter().enumerate() {
                if d.contains(x) || !mask.is_subset(d) {
                    continue;
                }
                let mut e = d.clone();
                e.insert(x);
                let full = next.len() >= LEVEL_LIMIT;
                match next.get_mut(&e) {
                    Some(total) => {
                        if !total.add(c) {
                            return Err(Stop::Overflow);
                        }
                    }
                    None if full => return Err(Stop::TooWide),
                    None => {
                        next.insert(e, c.clone());
                    }
                }
            }
        }
        downsets += next.len() as u128;
        level = next;
    }
    let total = level.into_values().next().unwrap_or_else(C::unit);
    Ok((total, downsets))
}

/// `n choose k`.
pub fn binomial(n: u64, k: u64) -> BigUint {
    let k = k.min(n - k.min(n));
    let mut out = BigUint::one();
    for i in 0..k {
        out *= n - i;
        out /= i + 1;
    }
    out
}

/// The number of sequences that complete a downset: the linear extensions of
/// the elements not yet `placed`, counted by the splitting counter (so that
/// `--skip` and ranks cost what counting the order costs, whatever its size).
pub fn completions(poset: &Poset, placed: impl Fn(usize) -> bool) -> Result<BigUint, TooWide> {
    let rest: Vec<usize> = (0..poset.len()).filter(|&x| !placed(x)).collect();
    if rest.len() <= 1 {
        return Ok(BigUint::one());
    }
    let mut largest = 0;
    count_order(&poset.restrict(&rest), &mut largest).map(|(sequences, _)| sequences)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn binomials() {
        assert_eq!(binomial(9, 4), BigUint::from(126u32));
        assert_eq!(binomial(5, 0), BigUint::one());
        assert_eq!(binomial(0, 0), BigUint::one());
    }

    #[test]
    fn antichain_and_chain() {
        let antichain = count(&Poset::new(7, &[])).unwrap();
        assert_eq!(antichain.sequences, BigUint::from(5040u32));
        assert_eq!(antichain.downsets, BigUint::from(128u32));
        let chain = count(&Poset::new(
            7,
            &(0..6).map(|i| (i, i + 1)).collect::<Vec<_>>(),
        ))
        .unwrap();
        assert_eq!(chain.sequences, BigUint::one());
        assert_eq!(chain.downsets, BigUint::from(8u32));
    }

    #[test]
    fn a_base_and_a_cover_around_independent_parts() {
        // 0 under everything, 31 over everything, 30 free parts between:
        // 30! sequences; downsets 1 + 1 + (2^30 − 1) + 1.
        let mut constraints = Vec::new();
        for x in 1..=30 {
            constraints.push((0, x));
            constraints.push((x, 31));
        }
        let c = count(&Poset::new(32, &constraints)).unwrap();
        let factorial: BigUint = (1..=30u32).map(BigUint::from).product();
        assert_eq!(c.sequences, factorial);
        assert_eq!(c.downsets, BigUint::from((1u64 << 30) + 2));
        // Nothing was left for the lattice sweep.
        assert_eq!(c.largest_component, 0);
    }

    #[test]
    fn a_lattice_surely_too_wide_is_refused_before_the_sweep() {
        // 27 chains of three, each bottom under the next chain's middle: one
        // piece, no part comparable with all, 27 parts of height 0, so a level
        // of at least C(27, 13) = 20 058 300 downsets. The sweep took about
        // two minutes and 2.7 GB to find that out; now it is not started.
        let mut constraints = Vec::new();
        for c in 0..27 {
            let (bottom, middle, top) = (3 * c, 3 * c + 1, 3 * c + 2);
            constraints.push((bottom, middle));
            constraints.push((middle, top));
            if c + 1 < 27 {
                constraints.push((bottom, 3 * (c + 1) + 1));
            }
        }
        let poset = Poset::new(81, &constraints);
        assert_eq!(poset.components().len(), 1);
        assert_eq!(count(&poset), Err(TooWide(81)));
        // 13 such chains fit: C(13, 6) = 1 716 at the widest height.
        assert!(!surely_too_wide(&Poset::new(39, &constraints[..38])));
    }

    #[test]
    fn forty_independent_parts_count_forty_factorial() {
        let c = count(&Poset::new(40, &[])).unwrap();
        let factorial: BigUint = (1..=40u32).map(BigUint::from).product();
        assert_eq!(c.sequences, factorial);
    }

    #[test]
    fn a_tower_of_100_000_counts_one_without_its_closure() {
        // Each part on the one before: every part is a cut. The closure has
        // 5·10⁹ pairs (it was kept as lists, 80 GB); the cuts come from counts.
        let n = 100_000;
        let chain: Vec<(usize, usize)> = (1..n).map(|i| (i - 1, i)).collect();
        let c = count(&Poset::new(n, &chain)).unwrap();
        assert_eq!(c.sequences, BigUint::one());
        assert_eq!(c.downsets, BigUint::from(n as u32 + 1));
    }

    #[test]
    fn cuts_are_found_in_any_numbering() {
        // 3 < 0 < {1, 2} (1 and 2 free), numbered against the order: 3 and 0
        // are cuts, 1 and 2 are not; 2 sequences, downsets 1 + 1 + 1 + 3.
        let p = Poset::new(4, &[(3, 0), (0, 1), (0, 2)]);
        assert_eq!(
            cuts(&p),
            Some((vec![true, false, false, true], vec![1, 2, 2, 0]))
        );
        let c = count(&p).unwrap();
        assert_eq!(c.sequences, BigUint::from(2u32));
        assert_eq!(c.downsets, BigUint::from(6u32));
    }
}
