//! Precedence orders on parts, and the bit sets their downsets are keyed by.

use std::hash::Hash;

/// A partial order on `0..n` given by direct predecessors: `x` may be placed
/// once every element of `preds[x]` is (the relation need not be transitive).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Poset {
    pub preds: Vec<Vec<usize>>,
}

impl Poset {
    /// The order of `n` elements with the constraints `(before, after)`.
    pub fn new(n: usize, constraints: &[(usize, usize)]) -> Poset {
        let mut preds = vec![Vec::new(); n];
        for &(before, after) in constraints {
            preds[after].push(before);
        }
        for p in &mut preds {
            p.sort_unstable();
            p.dedup();
        }
        Poset { preds }
    }

    pub fn len(&self) -> usize {
        self.preds.len()
    }

    pub fn is_empty(&self) -> bool {
        self.preds.is_empty()
    }

    /// The connected components of the comparability graph, each sorted;
    /// components in order of their smallest element.
    pub fn components(&self) -> Vec<Vec<usize>> {
        let n = self.len();
        let mut parent: Vec<usize> = (0..n).collect();
        fn find(parent: &mut [usize], mut x: usize) -> usize {
            while parent[x] != x {
                parent[x] = parent[parent[x]];
                x = parent[x];
            }
            x
        }
        for (x, preds) in self.preds.iter().enumerate() {
            for &p in preds {
                let (a, b) = (find(&mut parent, x), find(&mut parent, p));
                parent[a.max(b)] = a.min(b);
            }
        }
        let mut groups: Vec<Vec<usize>> = Vec::new();
        let mut index = vec![usize::MAX; n];
        for x in 0..n {
            let root = find(&mut parent, x);
            if index[root] == usize::MAX {
                index[root] = groups.len();
                groups.push(Vec::new());
            }
            groups[index[root]].push(x);
        }
        groups
    }

    /// The order restricted to `elements` (sorted), renumbered `0..elements.len()`.
    pub fn restrict(&self, elements: &[usize]) -> Poset {
        let position = |x: usize| elements.binary_search(&x).ok();
        Poset {
            preds: elements
                .iter()
                .map(|&x| self.preds[x].iter().filter_map(|&p| position(p)).collect())
                .collect(),
        }
    }

    /// Whether `order` lists every element once, each after its predecessors.
    pub fn is_linear_extension(&self, order: &[usize]) -> bool {
        let mut seen = vec![false; self.len()];
        for &x in order {
            if x >= self.len() || seen[x] || self.preds[x].iter().any(|&p| !seen[p]) {
                return false;
            }
            seen[x] = true;
        }
        order.len() == self.len()
    }
}

/// A set of elements, as the key of a downset.
pub trait Bits: Clone + Eq + Hash {
    fn empty(n: usize) -> Self;
    fn insert(&mut self, i: usize);
    fn remove(&mut self, i: usize);
    fn contains(&self, i: usize) -> bool;
    /// Whether every element of `self` is in `other`.
    fn is_subset(&self, other: &Self) -> bool;
    /// The smallest element, if any.
    fn lowest(&self) -> Option<usize>;
    /// The smallest element greater than `x`, if any.
    fn next_after(&self, x: usize) -> Option<usize>;
}

impl Bits for u128 {
    fn empty(_: usize) -> u128 {
        0
    }
    fn insert(&mut self, i: usize) {
        *self |= 1 << i;
    }
    fn remove(&mut self, i: usize) {
        *self &= !(1 << i);
    }
    fn contains(&self, i: usize) -> bool {
        self >> i & 1 == 1
    }
    fn is_subset(&self, other: &u128) -> bool {
        self & !other == 0
    }
    fn lowest(&self) -> Option<usize> {
        (*self != 0).then(|| self.trailing_zeros() as usize)
    }
    fn next_after(&self, x: usize) -> Option<usize> {
        let above = if x >= 127 {
            0
        } else {
            self & (u128::MAX << (x + 1))
        };
        above.lowest()
    }
}

/// A set of any size.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Wide(Box<[u64]>);

impl Bits for Wide {
    fn empty(n: usize) -> Wide {
        Wide(vec![0; n.div_ceil(64)].into_boxed_slice())
    }
    fn insert(&mut self, i: usize) {
        self.0[i / 64] |= 1 << (i % 64);
    }
    fn remove(&mut self, i: usize) {
        self.0[i / 64] &= !(1 << (i % 64));
    }
    fn contains(&self, i: usize) -> bool {
        self.0[i / 64] >> (i % 64) & 1 == 1
    }
    fn is_subset(&self, other: &Wide) -> bool {
        self.0.iter().zip(other.0.iter()).all(|(a, b)| a & !b == 0)
    }
    fn lowest(&self) -> Option<usize> {
        self.0
            .iter()
            .enumerate()
            .find(|(_, w)| **w != 0)
            .map(|(i, w)| i * 64 + w.trailing_zeros() as usize)
    }
    fn next_after(&self, x: usize) -> Option<usize> {
        let x = x + 1;
        let first = x / 64;
        let head = self.0.get(first)? & (u64::MAX << (x % 64));
        std::iter::once(head)
            .chain(self.0[first + 1..].iter().copied())
            .enumerate()
            .find(|(_, w)| *w != 0)
            .map(|(i, w)| (first + i) * 64 + w.trailing_zeros() as usize)
    }
}

/// The direct successors of each element.
pub fn successors(poset: &Poset) -> Vec<Vec<usize>> {
    let mut succs = vec![Vec::new(); poset.len()];
    for (x, preds) in poset.preds.iter().enumerate() {
        for &p in preds {
            succs[p].push(x);
        }
    }
    succs
}

/// The predecessor set of each element, as bits.
pub fn masks<B: Bits>(poset: &Poset) -> Vec<B> {
    poset
        .preds
        .iter()
        .map(|preds| {
            let mut m = B::empty(poset.len());
            for &p in preds {
                m.insert(p);
            }
            m
        })
        .collect()
}
