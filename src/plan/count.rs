//! Exact counting of feasible sequences (linear extensions) without
//! enumerating them: dynamic programming over the lattice of downsets, one
//! independent component at a time, combined by a multinomial.

use super::poset::{Poset, successors};
use num_bigint::BigUint;
use num_traits::One;
use std::collections::HashMap;
use std::collections::hash_map::Entry;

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
/// (their sequences interleave), and a component that is an ordinal sum
/// (a base plate, the pegs on it, a cover: each piece below every later one)
/// is counted piece by piece, the counts multiplying.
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

/// Sequences and downsets of a connected order: the ordinal sum of the
/// pieces between its split points (each piece below every later one), each
/// piece counted on its own. A cyclic order has no sequence; its downsets are
/// those of the parts that can be placed at all.
fn count_series(poset: &Poset, largest: &mut usize) -> Result<(BigUint, BigUint), TooWide> {
    let n = poset.len();
    if n <= 1 {
        return Ok((BigUint::one(), BigUint::from(n as u32 + 1)));
    }
    let mut order = topological_order(poset);
    if order.len() < n {
        order.sort_unstable();
        let (_, downsets) = count_order(&poset.restrict(&order), largest)?;
        return Ok((BigUint::ZERO, downsets));
    }
    let pieces = series_pieces(poset, &order);
    if pieces.len() == 1 {
        *largest = (*largest).max(n);
        return count_prime(poset).ok_or(TooWide(n));
    }
    let mut sequences = Vec::new();
    let mut downsets = BigUint::one();
    for mut piece in pieces {
        let (c, d) = if piece.len() == 1 {
            (BigUint::one(), BigUint::from(2u32))
        } else {
            piece.sort_unstable();
            count_order(&poset.restrict(&piece), largest)?
        };
        // An ordinal sum: each downset is whole pieces below and one piece's downset.
        sequences.push(c);
        downsets += d - 1u32;
    }
    Ok((product(sequences), downsets))
}

/// Kahn's order: every element after its predecessors.
fn topological_order(poset: &Poset) -> Vec<usize> {
    let succs = successors(poset);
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

/// The pieces of the order as an ordinal sum, lowest first, each in Kahn's
/// order (the whole order when it is no sum). In O(n + e), without the
/// closure (a tower of 10⁵ parts has 5·10⁹ pairs in it):
///
/// A sum of a lower part A and an upper part B is a prefix of Kahn's `order`
/// (the minimal elements of B wait for every maximal element of A), so number
/// the elements in that order, so that every constraint goes forward. The
/// order is an ordinal sum at k (each of the first k elements below each of
/// the others) exactly when every maximal element of the first k has a
/// constraint to every minimal element of the rest: a path between them
/// leaves the first k at once and enters the rest at its minimal end.
/// Element a is maximal among the first k for k in (a, first successor of a],
/// b minimal among the rest for k in (last predecessor of b, b], and a
/// constraint (a, b) joins both for k in (last predecessor of b, first
/// successor of a]: three counts per k by differences.
fn series_pieces(poset: &Poset, order: &[usize]) -> Vec<Vec<usize>> {
    let n = poset.len();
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
    let mut pieces = vec![Vec::new()];
    for (k, &x) in order.iter().enumerate() {
        mx += maximal[k];
        mn += minimal[k];
        jn += joined[k];
        if k > 0 && jn == mx * mn {
            pieces.push(Vec::new());
        }
        pieces.last_mut().expect("one piece at least").push(x);
    }
    pieces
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

/// Linear extensions and downsets of a connected order that is no ordinal
/// sum; `None` if its lattice is too wide to sweep.
///
/// Twins first: parts with the same predecessors and the same successors
/// (a row of pegs in one plate) are interchangeable, so the k of them are
/// placed in any of k! orders and the lattice needs only one: they are
/// swept as a chain. A downset of the order holds none of the twins, all of
/// them, or (when all below them is in and nothing above) any of the
/// 2^k − 2 other subsets; the chain has k − 1 such downsets instead, so the
/// sweep weighs the one holding just the first link by 2^k − 2 and the
/// others by 0 (see [`Chain`]).
fn count_prime(poset: &Poset) -> Option<(BigUint, BigUint)> {
    let (chained, twins) = chain_twins(poset);
    if surely_too_wide(&chained) {
        return None;
    }
    let numbered = Numbered::new(&chained, &twins);
    let (sequences, downsets) = sweep(&numbered)?;
    let orders = twins
        .iter()
        .flat_map(|twins| (2..=twins.len() as u64).map(BigUint::from));
    Some((product(orders.chain([sequences]).collect()), downsets))
}

/// The order with each class of twins (two or more parts with equal lists of
/// predecessors and of successors) made a chain, and those classes. In
/// O(n + e): the lists are compared by hashing; a successor of the class
/// then waits for the last link only, each later link for the one before.
fn chain_twins(poset: &Poset) -> (Poset, Vec<Vec<usize>>) {
    let succs = successors(poset);
    let mut classes: Map<(&[usize], &[usize]), Vec<usize>> = Map::default();
    for (x, preds) in poset.preds.iter().enumerate() {
        classes.entry((preds, &succs[x])).or_default().push(x);
    }
    let mut twins: Vec<Vec<usize>> = classes.into_values().filter(|c| c.len() > 1).collect();
    if twins.is_empty() {
        return (poset.clone(), twins);
    }
    twins.sort_unstable();
    let mut last: Vec<usize> = (0..poset.len()).collect();
    for class in &twins {
        for &x in class {
            last[x] = class[class.len() - 1];
        }
    }
    let mut preds: Vec<Vec<usize>> = poset
        .preds
        .iter()
        .map(|preds| {
            let mut p: Vec<usize> = preds.iter().map(|&p| last[p]).collect();
            p.sort_unstable();
            p.dedup();
            p
        })
        .collect();
    for class in &twins {
        for link in class.windows(2) {
            preds[link[1]] = vec![link[0]];
        }
    }
    (Poset { preds }, twins)
}

/// A chain of twins, by number: a downset holding its first link but not
/// its second (nor its last) stands for the 2^k − 2 subsets of the twins
/// that are neither none nor all; one holding more but not all of it, for none.
struct Chain {
    first: usize,
    second: usize,
    last: usize,
    weight: BigUint,
}

/// An order numbered in Kahn's order, the way the sweep walks it.
struct Numbered {
    /// Each element's predecessors by number, the highest first.
    preds: Vec<Vec<u32>>,
    /// Each element's successors by number.
    succs: Vec<Vec<u32>>,
    /// Chains of twins, by their first link.
    chains: Vec<Chain>,
}

impl Numbered {
    fn new(poset: &Poset, twins: &[Vec<usize>]) -> Numbered {
        let n = poset.len();
        let order = topological_order(poset);
        let mut label = vec![0; n];
        for (k, &x) in order.iter().enumerate() {
            label[x] = k;
        }
        let mut succs = vec![Vec::new(); n];
        let preds: Vec<Vec<u32>> = order
            .iter()
            .enumerate()
            .map(|(k, &x)| {
                let mut p: Vec<u32> = poset.preds[x].iter().map(|&p| label[p] as u32).collect();
                p.sort_unstable_by(|a, b| b.cmp(a));
                for &q in &p {
                    succs[q as usize].push(k as u32);
                }
                p
            })
            .collect();
        let mut chains: Vec<Chain> = twins
            .iter()
            .map(|class| Chain {
                first: label[class[0]],
                second: label[class[1]],
                last: label[class[class.len() - 1]],
                weight: (BigUint::one() << class.len()) - 2u32,
            })
            .collect();
        chains.sort_unstable_by_key(|c| c.first);
        Numbered {
            preds,
            succs,
            chains,
        }
    }

    fn len(&self) -> usize {
        self.preds.len()
    }

    /// The weight of downset `d` in the count of downsets (see [`Chain`]).
    fn weight<W: Words>(&self, d: &Window<W>) -> BigUint {
        let (_, hi) = d.bounds();
        let mut w = BigUint::one();
        for chain in &self.chains {
            if chain.first >= hi {
                break;
            }
            if !d.contains(chain.first) || d.contains(chain.last) {
                continue;
            }
            if d.contains(chain.second) {
                return BigUint::ZERO;
            }
            w *= &chain.weight;
        }
        w
    }
}

/// A set of numbers (a downset, or the parts that can be added to one):
/// every number below `64 · base` is in the downset, and `words` holds the
/// numbers from there on. In a thin order (a wall, a long assembly line) a
/// downset is everything up to a ragged edge, so a few words key it wherever
/// it is in a long order.
#[derive(Clone, PartialEq, Eq)]
struct Window<W> {
    base: u32,
    words: W,
}

/// The words folded by one multiply and rotate each and handed to the
/// hasher as one: the sweep hashes a key for every edge of the lattice.
impl<W: Words> std::hash::Hash for Window<W> {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        let mut h = u64::from(self.base);
        for &w in self.words.as_ref() {
            h = (h ^ w).wrapping_mul(0x9e37_79b9_7f4a_7c15).rotate_left(29);
        }
        state.write_u64(h);
    }
}

/// The words of a [`Window`]: a fixed number, or as many as the order needs
/// (which never overflow).
trait Words: Clone + Eq + AsRef<[u64]> + AsMut<[u64]> {
    /// The next size up, for a downset that does not fit.
    type Wider: Words;
    /// `words` padded with zeros to this size (at least `len` words when
    /// the size is not fixed); `None` if a word left out is not zero.
    fn from_slice(words: &[u64], len: usize) -> Option<Self>;
}

macro_rules! fixed_words {
    ($($n:literal => $wider:ty),*) => {$(
        impl Words for [u64; $n] {
            type Wider = $wider;
            fn from_slice(words: &[u64], _: usize) -> Option<Self> {
                let kept = words.len().min($n);
                if words[kept..].iter().any(|&w| w != 0) {
                    return None;
                }
                let mut out = [0; $n];
                out[..kept].copy_from_slice(&words[..kept]);
                Some(out)
            }
        }
    )*};
}

fixed_words!(2 => [u64; 4], 4 => [u64; 8], 8 => [u64; 16], 16 => Box<[u64]>);

impl Words for Box<[u64]> {
    type Wider = Box<[u64]>;
    fn from_slice(words: &[u64], len: usize) -> Option<Self> {
        let mut out = words.to_vec();
        out.resize(len.max(words.len()), 0);
        Some(out.into_boxed_slice())
    }
}

impl<W: Words> Window<W> {
    fn contains(&self, x: usize) -> bool {
        let word = x / 64;
        let base = self.base as usize;
        word < base
            || self
                .words
                .as_ref()
                .get(word - base)
                .is_some_and(|w| w >> (x % 64) & 1 == 1)
    }

    /// Add `x`; `false` if `x` lies beyond the window.
    fn insert(&mut self, x: usize) -> bool {
        let Some(word) = (x / 64)
            .checked_sub(self.base as usize)
            .and_then(|i| self.words.as_mut().get_mut(i))
        else {
            return false;
        };
        *word |= 1 << (x % 64);
        true
    }

    /// Move the window up by whole words while its lowest is full, so that
    /// each downset has one key.
    fn normalize(&mut self) {
        let words = self.words.as_mut();
        while words[0] == u64::MAX {
            words.rotate_left(1);
            words[words.len() - 1] = 0;
            self.base += 1;
        }
    }

    /// The same set seen from a window based at `base` (no lower).
    fn rebased(&self, base: u32) -> Window<W> {
        let mut out = self.clone();
        let shift = (base - self.base) as usize;
        if shift > 0 {
            let words = out.words.as_mut();
            for i in 0..words.len() {
                words[i] = words.get(i + shift).copied().unwrap_or(0);
            }
            out.base = base;
        }
        out
    }

    /// The lowest number not in the downset, and one past its highest.
    fn bounds(&self) -> (usize, usize) {
        let words = self.words.as_ref();
        let start = self.base as usize * 64;
        let lo = start + words[0].trailing_ones() as usize;
        let hi = words.iter().rposition(|&w| w != 0).map_or(start, |i| {
            start + i * 64 + 64 - words[i].leading_zeros() as usize
        });
        (lo, hi)
    }

    /// The numbers in the set, at or above `64 · base`.
    fn members(&self) -> impl Iterator<Item = usize> + '_ {
        let start = self.base as usize * 64;
        self.words
            .as_ref()
            .iter()
            .enumerate()
            .flat_map(move |(i, &w)| {
                let mut rest = w;
                std::iter::from_fn(move || {
                    (rest != 0).then(|| {
                        let bit = rest.trailing_zeros() as usize;
                        rest &= rest - 1;
                        start + i * 64 + bit
                    })
                })
            })
    }

    fn widen(&self, len: usize) -> Window<W::Wider> {
        Window {
            base: self.base,
            words: W::Wider::from_slice(self.words.as_ref(), len).expect("wider"),
        }
    }
}

enum Stop {
    /// A count did not fit its limbs.
    Overflow,
    TooWide,
    /// A downset did not fit the window.
    Span,
}

/// One level of the sweep, in the order its downsets were met: each
/// downset's index, the parts that can be added to it (kept so that it is
/// grown by those alone, not by testing every part), and the number of ways
/// to reach it, in `limbs` words from the lowest. The counts lie side by
/// side in one buffer, where big integers took an allocation each and a
/// third of the sweep, and the level is read in order, not in the map's.
struct Level<W> {
    index: Map<Window<W>, u32>,
    downsets: Vec<Window<W>>,
    next: Vec<Window<W>>,
    ways: Vec<u64>,
}

/// The sweep between two levels: the last whole level, its size, the width
/// of its counts, and the downsets met so far, each weighed as [`Chain`]
/// says when there are chains.
struct Sweep<W> {
    level: Level<W>,
    size: usize,
    limbs: usize,
    downsets: BigUint,
}

impl<W: Words> Sweep<W> {
    fn widen(self, len: usize) -> Sweep<W::Wider> {
        let Level {
            index,
            downsets,
            next,
            ways,
        } = self.level;
        Sweep {
            level: Level {
                index: index.into_iter().map(|(d, i)| (d.widen(len), i)).collect(),
                downsets: downsets.iter().map(|d| d.widen(len)).collect(),
                next: next.iter().map(|a| a.widen(len)).collect(),
                ways,
            },
            size: self.size,
            limbs: self.limbs,
            downsets: self.downsets,
        }
    }

    /// A quarter more limbs for each count (at least one): the counts of a
    /// large order grow through tens of limbs, and doubling wasted a third.
    fn bigger(&mut self) {
        let (narrow, wide) = (self.limbs, self.limbs + self.limbs.div_ceil(4));
        let mut ways = vec![0; self.level.ways.len() / narrow * wide];
        for (to, from) in ways.chunks_mut(wide).zip(self.level.ways.chunks(narrow)) {
            to[..narrow].copy_from_slice(from);
        }
        self.level.ways = ways;
        self.limbs = wide;
    }
}

/// `total += more`, limb by limb; `false` on a carry out of the top.
fn add_limbs(total: &mut [u64], more: &[u64]) -> bool {
    let mut carry = false;
    for (t, &m) in total.iter_mut().zip(more) {
        let (s, c1) = t.overflowing_add(m);
        let (s, c2) = s.overflowing_add(u64::from(carry));
        *t = s;
        carry = c1 | c2;
    }
    !carry
}

/// Sequences and downsets by the sweep. It starts with counts of two limbs
/// and a window of 128 numbers, and when a count overflows or a downset does
/// not fit, it goes on from the last whole level with a quarter more limbs or
/// a window twice as wide (up to 1024 numbers, then all of them): a level is
/// swept again only where it stopped.
fn sweep(numbered: &Numbered) -> Option<(BigUint, BigUint)> {
    let all = numbered.len().div_ceil(64).max(1);
    match first_level::<[u64; 2]>(numbered, 2) {
        Some(sweep) => run(numbered, sweep),
        None => run(numbered, first_level::<Box<[u64]>>(numbered, all)?),
    }
    .ok()
}

/// The level of the empty downset, in windows of `len` words if the minimal
/// parts fit in them.
fn first_level<W: Words>(numbered: &Numbered, len: usize) -> Option<Sweep<W>> {
    let n = numbered.len();
    let mut minimal = vec![0; n.div_ceil(64).max(1)];
    for x in (0..n).filter(|&x| numbered.preds[x].is_empty()) {
        minimal[x / 64] |= 1 << (x % 64);
    }
    let window = |words: &[u64]| W::from_slice(words, len).map(|words| Window { base: 0, words });
    let empty = window(&[])?;
    Some(Sweep {
        level: Level {
            index: Map::from_iter([(empty.clone(), 0)]),
            downsets: vec![empty],
            next: vec![window(&minimal)?],
            ways: vec![1, 0],
        },
        size: 0,
        limbs: 2,
        downsets: BigUint::one(),
    })
}

/// The sweep to its end from `sweep`, in wider windows when it must.
fn run<W: Words>(numbered: &Numbered, mut sweep: Sweep<W>) -> Result<(BigUint, BigUint), Stop> {
    loop {
        match levels(numbered, &mut sweep) {
            Ok(()) => break,
            Err(Stop::Overflow) => sweep.bigger(),
            Err(Stop::Span) => return run(numbered, sweep.widen(numbered.len().div_ceil(64))),
            Err(Stop::TooWide) => return Err(Stop::TooWide),
        }
    }
    let digits = (sweep.level.ways.iter())
        .take(sweep.limbs)
        .flat_map(|&w| [w as u32, (w >> 32) as u32]);
    Ok((BigUint::new(digits.collect()), sweep.downsets))
}

/// Sweep the lattice level by level (downsets of size k → size k + 1),
/// keeping two levels: the number of ways to reach each downset. A downset
/// grows by the parts that can be added to it, and those of the new one are
/// those less the part added, with its successors that wait for nothing else.
/// On a stop, `sweep` holds the last whole level.
fn levels<W: Words>(numbered: &Numbered, sweep: &mut Sweep<W>) -> Result<(), Stop> {
    let limbs = sweep.limbs;
    while sweep.size < numbered.len() {
        let level = &sweep.level;
        let mut next = Level {
            index: Map::default(),
            downsets: Vec::with_capacity(level.next.len()),
            next: Vec::with_capacity(level.next.len()),
            ways: Vec::with_capacity(level.ways.len()),
        };
        next.index.reserve(level.index.len());
        let mut weighed = BigUint::ZERO;
        for (i, d) in level.downsets.iter().enumerate() {
            let ways = &level.ways[i * limbs..(i + 1) * limbs];
            for x in level.next[i].members() {
                let mut e = d.clone();
                if !e.insert(x) {
                    return Err(Stop::Span);
                }
                e.normalize();
                let full = next.index.len() >= LEVEL_LIMIT;
                let new = next.index.len() as u32;
                match next.index.entry(e) {
                    Entry::Occupied(j) => {
                        let j = *j.get() as usize;
                        if !add_limbs(&mut next.ways[j * limbs..(j + 1) * limbs], ways) {
                            return Err(Stop::Overflow);
                        }
                    }
                    Entry::Vacant(_) if full => return Err(Stop::TooWide),
                    Entry::Vacant(slot) => {
                        let e = slot.key().clone();
                        slot.insert(new);
                        let mut more = level.next[i].rebased(e.base);
                        if let Some(w) = ((x / 64).checked_sub(e.base as usize))
                            .and_then(|k| more.words.as_mut().get_mut(k))
                        {
                            *w &= !(1 << (x % 64));
                        }
                        let floor = e.base as usize * 64;
                        for &s in &numbered.succs[x] {
                            let preds = &numbered.preds[s as usize];
                            let below = |&&p: &&u32| p as usize >= floor;
                            if preds
                                .iter()
                                .take_while(below)
                                .all(|&p| e.contains(p as usize))
                                && !more.insert(s as usize)
                            {
                                return Err(Stop::Span);
                            }
                        }
                        if !numbered.chains.is_empty() {
                            weighed += numbered.weight(&e);
                        }
                        next.downsets.push(e);
                        next.next.push(more);
                        next.ways.extend_from_slice(ways);
                    }
                }
            }
        }
        sweep.downsets += if numbered.chains.is_empty() {
            BigUint::from(next.index.len())
        } else {
            weighed
        };
        sweep.level = next;
        sweep.size += 1;
    }
    Ok(())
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

/// Whether the sequences that complete a downset are surely more than
/// `than`, by a lower bound that costs O(n + e): the elements not `placed`
/// taken layer by layer (by their height among themselves) in any order
/// within each layer are sequences, so there are at least the product of
/// the layers' factorials. `--skip` descends through the first choices of
/// a large order on this alone, counting exactly only near the end, where
/// what is left is small.
pub fn completions_exceed(poset: &Poset, placed: impl Fn(usize) -> bool, than: &BigUint) -> bool {
    let mut height = vec![0usize; poset.len()];
    let mut layers: Vec<u64> = Vec::new();
    for x in topological_order(poset) {
        if placed(x) {
            continue;
        }
        let h = poset.preds[x]
            .iter()
            .filter(|&&p| !placed(p))
            .map(|&p| height[p] + 1)
            .max()
            .unwrap_or(0);
        height[x] = h;
        if layers.len() <= h {
            layers.resize(h + 1, 0);
        }
        layers[h] += 1;
    }
    let mut bound = BigUint::one();
    for size in layers {
        for k in 2..=size {
            bound *= k;
            if &bound > than {
                return true;
            }
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layers_bound_the_completions_from_below() {
        // sample4 (P1, P2 < P3; P2 < P4): 5 sequences; layers {P1, P2}, {P3, P4}: 2!·2! = 4.
        let p = Poset::new(4, &[(0, 2), (1, 2), (1, 3)]);
        assert!(completions_exceed(&p, |_| false, &BigUint::from(3u32)));
        assert!(!completions_exceed(&p, |_| false, &BigUint::from(4u32)));
        // P2 placed: P1, P4 free and P3 after P1: 3 sequences; layers {P1, P4}, {P3}: 2.
        assert!(completions_exceed(&p, |x| x == 1, &BigUint::from(1u32)));
        assert!(!completions_exceed(&p, |x| x == 1, &BigUint::from(2u32)));
    }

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
            series_pieces(&p, &topological_order(&p)),
            vec![vec![3], vec![0], vec![1, 2]]
        );
        let c = count(&p).unwrap();
        assert_eq!(c.sequences, BigUint::from(2u32));
        assert_eq!(c.downsets, BigUint::from(6u32));
    }

    #[test]
    fn a_plate_and_a_disc_with_23_pegs_on_both_are_a_sum() {
        // {plate, disc} below 23 free pegs: 2 · 23! sequences; downsets
        // 1 + (4 − 1) + (2^23 − 1). The sweep had 2^23 downsets to visit (10 s).
        let constraints: Vec<_> = (2..25).flat_map(|p| [(0, p), (1, p)]).collect();
        let c = count(&Poset::new(25, &constraints)).unwrap();
        let factorial: BigUint = (1..=23u32).map(BigUint::from).product();
        assert_eq!(c.sequences, factorial * 2u32);
        assert_eq!(c.downsets, BigUint::from((1u32 << 23) + 3));
        assert_eq!(c.largest_component, 0);
    }

    #[test]
    fn twins_are_swept_as_a_chain() {
        // Part 2 on part 1 and on six twins (0, 4..=8), part 3 on part 1:
        // connected, no sum. Sequences: the seven below 2 in any order, then
        // 2, with 3 anywhere after 1: 6! · (8 + 7 + … + 2) = 25 200.
        // Downsets: any twins without 1 (64), any twins and 3 or not with 1
        // (128), and all of them with 2 (2): 194.
        let mut constraints = vec![(1, 2), (1, 3)];
        constraints.extend((4..9).chain([0]).map(|t| (t, 2)));
        let poset = Poset::new(9, &constraints);
        let c = count(&poset).unwrap();
        assert_eq!(c.sequences, BigUint::from(25_200u32));
        assert_eq!(c.downsets, BigUint::from(194u32));
        assert_eq!(c.largest_component, 9);
        assert_eq!((c.sequences, c.downsets), brute_force(&poset));
    }

    #[test]
    fn a_wall_of_100_bricks_counts_as_before() {
        // The figures of the counter before the windows (it tested every part
        // against every downset).
        let c = count(&wall(100)).unwrap();
        assert_eq!(c.sequences.to_string(), WALL_100);
        assert_eq!(c.downsets, BigUint::from(870_506u32));
    }

    const WALL_100: &str =
        "703389270063379247554143359187004803243665827264865274004927351875467789846400";

    #[test]
    fn a_downset_wider_than_1024_numbers_is_keyed_by_all() {
        // Two chains of 600, the first's bottom under the second's top. Kahn
        // numbers them in turn, so a downset with all of one chain and none
        // of the other spans 1 200 numbers. An interleaving of the chains is
        // a sequence unless it puts the whole second chain first; a downset
        // is a height in each chain, but all the second wants the first's bottom.
        let mut constraints: Vec<(usize, usize)> = (1..600).map(|i| (i - 1, i)).collect();
        constraints.extend((601..1200).map(|i| (i - 1, i)));
        constraints.push((0, 1199));
        let c = count(&Poset::new(1200, &constraints)).unwrap();
        assert_eq!(c.sequences, binomial(1200, 600) - 1u32);
        assert_eq!(c.downsets, BigUint::from(601u32 * 601 - 1));
    }

    #[test]
    fn a_cycle_has_no_sequence() {
        // 0 < 1 < 2 < 1, and 3 free: only 0 and 3 can be placed.
        let c = count(&Poset::new(4, &[(0, 1), (1, 2), (2, 1)])).unwrap();
        assert_eq!(c.sequences, BigUint::ZERO);
        assert_eq!(c.downsets, BigUint::from(4u32));
    }

    /// A brick wall, row by row: rows of 10 and 9 bricks in turn, row 0
    /// free; brick k of an odd row on bricks k and k + 1 below, of an even
    /// row on bricks k − 1 and k below where they exist.
    fn wall(bricks: usize) -> Poset {
        let mut constraints = Vec::new();
        let (mut start, mut below, mut row) = (0, 0, 0);
        while start < bricks {
            let width = if row % 2 == 0 { 10 } else { 9 };
            for k in 0..width.min(bricks - start) {
                let on = match row {
                    0 => vec![],
                    r if r % 2 == 1 => vec![k, k + 1],
                    _ => [k.wrapping_sub(1), k]
                        .into_iter()
                        .filter(|&j| j < 9)
                        .collect(),
                };
                constraints.extend(on.into_iter().map(|j| (below + j, start + k)));
            }
            (below, start, row) = (start, start + width, row + 1);
        }
        Poset::new(bricks, &constraints)
    }

    /// Sequences by enumerating them, downsets by testing every subset.
    fn brute_force(poset: &Poset) -> (BigUint, BigUint) {
        let n = poset.len();
        let masks: Vec<u32> = (poset.preds.iter())
            .map(|p| p.iter().fold(0, |m, &q| m | 1 << q))
            .collect();
        let is_downset = |s: u32| (0..n).all(|x| s >> x & 1 == 0 || masks[x] & !s == 0);
        let downsets = (0..1u32 << n).filter(|&s| is_downset(s)).count();
        fn extend(placed: u32, masks: &[u32]) -> u64 {
            if placed == (1 << masks.len()) - 1 {
                return 1;
            }
            (0..masks.len())
                .filter(|&x| placed >> x & 1 == 0 && masks[x] & !placed == 0)
                .map(|x| extend(placed | 1 << x, masks))
                .sum()
        }
        (BigUint::from(extend(0, &masks)), BigUint::from(downsets))
    }

    mod shapes {
        use super::*;
        use proptest::prelude::*;

        /// Any order on up to 9 parts: constraints forward in a shuffled numbering.
        fn any_order() -> impl Strategy<Value = Poset> {
            (1..=9usize)
                .prop_flat_map(|n| {
                    let pairs = n * (n - 1) / 2;
                    let numbering = Just((0..n).collect::<Vec<_>>()).prop_shuffle();
                    (Just(n), prop::collection::vec(0..4u8, pairs), numbering)
                })
                .prop_map(|(n, dice, numbering)| {
                    let pairs = (0..n).flat_map(|a| (a + 1..n).map(move |b| (a, b)));
                    let constraints: Vec<_> = (pairs.zip(dice))
                        .filter(|&(_, d)| d == 0)
                        .map(|((a, b), _)| (numbering[a], numbering[b]))
                        .collect();
                    Poset::new(n, &constraints)
                })
        }

        /// Side by side: no constraint between them.
        fn parallel(a: &Poset, b: &Poset) -> Poset {
            let shift = a.len();
            let mut preds = a.preds.clone();
            preds.extend(
                b.preds
                    .iter()
                    .map(|p| p.iter().map(|&q| q + shift).collect()),
            );
            Poset { preds }
        }

        /// `a` below `b`, said by constraints from its maximal parts to the
        /// minimal parts of `b` only.
        fn series(a: &Poset, b: &Poset) -> Poset {
            let shift = a.len();
            let succs = successors(a);
            let tops: Vec<usize> = (0..a.len()).filter(|&x| succs[x].is_empty()).collect();
            let mut out = parallel(a, b);
            for x in shift..out.len() {
                if out.preds[x].is_empty() {
                    out.preds[x] = tops.clone();
                }
            }
            out
        }

        /// Part `x` of `a` with `k` twins more.
        fn twins(a: &Poset, x: usize, k: usize) -> Poset {
            let x = x % a.len();
            let n = a.len();
            let mut preds = a.preds.clone();
            for copy in n..n + k {
                preds.push(a.preds[x].clone());
                for p in &mut preds[..n] {
                    if p.contains(&x) {
                        p.push(copy);
                    }
                }
            }
            Poset { preds }
        }

        /// Orders made of sums, side-by-side unions and twins of small ones,
        /// renumbered at random.
        fn built_order() -> impl Strategy<Value = Poset> {
            let leaf = (1..=3usize).prop_flat_map(|n| {
                let pairs = n * (n - 1) / 2;
                prop::collection::vec(any::<bool>(), pairs).prop_map(move |bits| {
                    let pairs = (0..n).flat_map(|a| (a + 1..n).map(move |b| (a, b)));
                    let c: Vec<_> = pairs.zip(bits).filter(|p| p.1).map(|p| p.0).collect();
                    Poset::new(n, &c)
                })
            });
            let tree = leaf.prop_recursive(4, 12, 2, |inner| {
                prop_oneof![
                    (inner.clone(), inner.clone()).prop_map(|(a, b)| parallel(&a, &b)),
                    (inner.clone(), inner.clone()).prop_map(|(a, b)| series(&a, &b)),
                    (inner, 0..9usize, 1..4usize).prop_map(|(a, x, k)| twins(&a, x, k)),
                ]
            });
            tree.prop_filter("nine parts at most", |p| p.len() <= 9)
                .prop_flat_map(|p| {
                    let numbering = Just((0..p.len()).collect::<Vec<_>>()).prop_shuffle();
                    (Just(p), numbering)
                })
                .prop_map(|(p, numbering)| {
                    let mut preds = vec![Vec::new(); p.len()];
                    for (x, ps) in p.preds.iter().enumerate() {
                        preds[numbering[x]] = ps.iter().map(|&q| numbering[q]).collect();
                    }
                    for ps in &mut preds {
                        ps.sort_unstable();
                        ps.dedup();
                    }
                    Poset { preds }
                })
        }

        proptest! {
            #![proptest_config(ProptestConfig::with_cases(512))]

            #[test]
            fn any_order_counts_as_enumerated(poset in any_order()) {
                let c = count(&poset).unwrap();
                prop_assert_eq!((c.sequences, c.downsets), brute_force(&poset));
            }

            #[test]
            fn orders_with_twins_count_as_enumerated(
                (poset, x, k) in (any_order(), 0..9usize, 1..4usize)
            ) {
                let poset = twins(&poset, x, k);
                prop_assume!(poset.len() <= 10);
                let c = count(&poset).unwrap();
                prop_assert_eq!((c.sequences, c.downsets), brute_force(&poset));
            }

            #[test]
            fn built_orders_count_as_enumerated(poset in built_order()) {
                let c = count(&poset).unwrap();
                prop_assert_eq!((c.sequences, c.downsets), brute_force(&poset));
            }
        }
    }
}
