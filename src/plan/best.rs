//! The cheapest feasible sequences, exactly: dynamic programming over the
//! lattice of downsets, keeping the `k` best prefixes of every state.
//!
//! A state is a downset (the elements done) with a [`Costs::Tag`] (what the
//! next step's cost depends on besides the set: the element done last, where
//! the arm is). When costs add up step by step and depend only on the state,
//! the `k` cheapest completions of a state extend its `k` cheapest prefixes,
//! so keeping those per state is exact. Ties go to the lexicographically
//! smaller sequence: two prefixes of one state have the same length, so their
//! order decides the order of their completions; each prefix carries its
//! rank in its level (a sort per level by parent rank, then element), which
//! makes that comparison exact and O(1).
//!
//! The lattice is swept level by level (all downsets of one size at a time),
//! keeping two levels of states and, for the way back, one packed
//! back-pointer per prefix kept. A beam search (the same sweep, keeping the
//! most promising states of each level) first finds `k` good sequences; the
//! `k`-th of their costs is an upper bound, and the exact sweep drops a
//! prefix only when its cost plus [`Costs::bound`] exceeds it strictly, so
//! every sequence at least as cheap as the `k`-th best survives, ties
//! included. A beam that never had to drop a state was the exact sweep,
//! and its answer stands.
//!
//! The oracle is asked about each distinct (downset, tag, next) at most
//! once over a whole call: every state is expanded once per sweep, and the
//! answers the beam got are kept and handed to the exact sweep.
//!
//! Memory is bounded by [`Limits::memory`] (3 GiB by default): the sizes of
//! the two levels, the back-pointers and the beam's answers are estimated
//! before each table grows, and a sweep that would pass the limit stops with
//! [`TooLarge`]. On the TSPLIB instance ESC25 (27 nodes, 3 538 946
//! downsets), the best order takes about 8 s and 240 MB on one core of a
//! shared 2-core machine: the bound of [`SopCosts`] and a beam of 1 024
//! leave 2.3 million of its states to sweep.

use super::poset::{Bits, Poset, Wide, masks};
use super::sop::Sop;
use std::collections::HashMap;
use std::hash::{BuildHasher, Hash};
use std::mem::size_of;

type Map<K, V> = HashMap<K, V, foldhash::fast::FixedState>;

/// What a sequence costs, step by step. The exact sweep asks from
/// [`Limits::threads`] threads at once (the beam from one), so an oracle
/// that memoises does it behind a lock.
pub trait Costs: Sync {
    /// What the cost of the next step depends on besides the set of elements
    /// done (for an SOP: the element done last; for a robot: the task done
    /// last and where it left the arm). States with equal (downset, tag)
    /// merge. Only `size_of::<Tag>()` counts towards [`Limits::memory`].
    type Tag: Clone + Eq + Hash + Send + Sync;

    /// The state before anything is done.
    fn start(&self) -> Self::Tag;

    /// The cost of doing `next` after the elements of `done` (a downset), from
    /// the state `tag`, and the state it leaves; `None` if it cannot be done
    /// there. Asked at most once for each (`done`, `tag`, `next`).
    fn step<B: Bits>(&self, done: &B, tag: &Self::Tag, next: usize) -> Option<(u64, Self::Tag)>;

    /// The cost of finishing from `tag` once everything is done (a robot's
    /// return home; 0 for an SOP); `None` if it cannot finish.
    fn finish(&self, tag: &Self::Tag) -> Option<u64>;

    /// A lower bound on the cost still to come from (`done`, `tag`), the
    /// finish included; it must never exceed the true cost of any completion
    /// (0, the default, is always safe). Asked once for each state each
    /// sweep reaches (the beam's and the exact one).
    fn bound<B: Bits>(&self, done: &B, tag: &Self::Tag) -> u64 {
        let _ = (done, tag);
        0
    }
}

/// How much [`best`] may hold, and how hard it looks for an upper bound.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// The most bytes the states, back-pointers and kept oracle answers may
    /// take (by size estimate, checked before each table grows). Each state
    /// holds room for `k` prefixes (16 bytes each), so the states that fit
    /// shrink as `k` grows.
    pub memory: usize,
    /// The states per level the beam keeps for its upper bound (0: no beam,
    /// no pruning).
    pub beam: usize,
    /// The threads the exact sweep runs on: each builds the states whose
    /// downsets hash to it, within its share of `memory`.
    pub threads: usize,
}

impl Default for Limits {
    /// 3 GiB, so a whole run stays under 4 GB; a beam of 1 024 states; one
    /// thread. A second thread reads the whole level again to build its
    /// half of the next: on ESC25 on a loaded 2-core machine two threads
    /// took 11 s against one's 8 s, so they pay only on idle cores.
    fn default() -> Limits {
        Limits {
            memory: 3 << 30,
            beam: 1024,
            threads: 1,
        }
    }
}

/// The states would take more than [`Limits::memory`]: refused at `level`
/// (elements done) before allocating.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TooLarge {
    pub bytes: usize,
    pub limit: usize,
    pub level: usize,
}

/// What a run took.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// States with a prefix kept, over all levels of the exact sweep.
    pub states: u64,
    /// The most states of one level.
    pub peak_states: usize,
    /// Calls of [`Costs::step`], beam included.
    pub steps: u64,
    /// The beam's upper bound on the `k`-th best cost, if it found `k`.
    pub upper: Option<u64>,
    /// The largest memory estimate reached, in bytes.
    pub peak_bytes: usize,
}

/// The `k` cheapest sequences, cheapest first, with what finding them took.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Best {
    /// (cost, sequence), sorted by cost, then lexicographically; fewer than
    /// `k` if there are fewer feasible sequences.
    pub sequences: Vec<(u64, Vec<usize>)>,
    pub stats: Stats,
}

/// The `k` cheapest linear extensions of `poset` under `costs`, exactly,
/// ties broken by the lexicographic order of the sequence.
///
/// ```ignore
/// let sop = Sop::parse(&text)?;
/// let costs = SopCosts::new(&sop);
/// let found = best(&sop.poset, &costs, 3, &Limits::default())?;
/// let (cost, order) = &found.sequences[0];
/// ```
pub fn best<C: Costs>(
    poset: &Poset,
    costs: &C,
    k: usize,
    limits: &Limits,
) -> Result<Best, TooLarge> {
    let n = poset.len();
    if n <= 128 {
        Sweep::<u128, C>::new(poset, costs, k, limits, 0).run()
    } else {
        // A boxed slice of words, and the allocator's header.
        Sweep::<Wide, C>::new(poset, costs, k, limits, n.div_ceil(64) * 8 + 16).run()
    }
}

/// A prefix: its cost and, once its level is ranked, its lexicographic rank
/// (before that, `parent rank × n + last element`, which sorts the same way).
#[derive(Clone, Copy, Debug)]
struct Entry {
    cost: u64,
    key: u64,
}

const NO_ENTRY: Entry = Entry { cost: 0, key: 0 };

/// A state of a level: its tag, its bound, and `len` prefixes, best first,
/// in `slots[at * k..]` of its shard, the first costing `first`.
struct State<T> {
    tag: T,
    bound: u64,
    first: u64,
    len: u32,
    at: u32,
}

/// The states of one level whose downsets hash to one thread, grouped by
/// downset in the order they were reached (which keeps related states close).
struct Shard<B, T> {
    index: Map<B, u32>,
    sets: Vec<(B, Vec<State<T>>)>,
    slots: Vec<Entry>,
    states: usize,
}

impl<B, T> Shard<B, T> {
    fn new() -> Shard<B, T> {
        Shard {
            index: Map::default(),
            sets: Vec::new(),
            slots: Vec::new(),
            states: 0,
        }
    }

    fn states(&self) -> impl Iterator<Item = &State<T>> {
        self.sets.iter().flat_map(|(_, states)| states)
    }
}

/// The oracle's answers the beam got at one downset, as (tag, next,
/// answer), in increasing order of `next`.
type Record<T> = Vec<(T, u32, Option<(u64, T)>)>;

/// What one thread made of the next level.
struct Part<B, T> {
    shard: Shard<B, T>,
    steps: u64,
    records: Vec<(B, Record<T>)>,
    bytes: usize,
}

struct Sweep<'a, B: Bits, C: Costs> {
    n: usize,
    k: usize,
    masks: Vec<B>,
    costs: &'a C,
    limits: Limits,
    /// The beam's answers by downset, handed to the exact sweep.
    memo: Map<B, Record<C::Tag>>,
    memo_len: usize,
    /// Per level `1..=n`, the key of each prefix by rank.
    trail: Vec<Vec<u64>>,
    trail_bytes: usize,
    /// Whether the beam dropped a state.
    narrowed: bool,
    /// The heap bytes of one `B`.
    heap: usize,
    stats: Stats,
}

impl<'a, B: Bits + Send + Sync, C: Costs> Sweep<'a, B, C> {
    fn new(poset: &Poset, costs: &'a C, k: usize, limits: &Limits, heap: usize) -> Self {
        Sweep {
            n: poset.len(),
            k,
            masks: masks(poset),
            costs,
            limits: *limits,
            memo: Map::default(),
            memo_len: 0,
            trail: Vec::new(),
            trail_bytes: 0,
            narrowed: false,
            heap,
            stats: Stats::default(),
        }
    }

    fn run(mut self) -> Result<Best, TooLarge> {
        if self.k == 0 {
            return Ok(Best {
                sequences: Vec::new(),
                stats: self.stats,
            });
        }
        let mut upper = None;
        if self.limits.beam > 0 {
            self.narrowed = false;
            let found = self.sweep(None, Some(self.limits.beam))?;
            if found.len() == self.k {
                upper = found.last().map(|f| f.0);
            }
            if !self.narrowed {
                // The beam dropped no state: it was the exact sweep.
                self.stats.upper = upper;
                return Ok(Best {
                    sequences: found,
                    stats: self.stats,
                });
            }
        }
        self.stats.upper = upper;
        self.stats.states = 0;
        self.stats.peak_states = 0;
        let sequences = self.sweep(upper, None)?;
        Ok(Best {
            sequences,
            stats: self.stats,
        })
    }

    /// Bytes a shard takes.
    fn shard_bytes(&self, shard: &Shard<B, C::Tag>) -> usize {
        let index = (size_of::<(B, u32)>() + 1) * 8 / 7 + 1;
        let set = size_of::<(B, Vec<State<C::Tag>>)>() + 2 * self.heap + 16;
        shard.index.capacity() * index
            + shard.sets.capacity() * set
            + shard.states * 2 * size_of::<State<C::Tag>>()
            + shard.slots.capacity() * size_of::<Entry>()
    }

    /// Bytes held besides the level being built: the trail and the record.
    fn kept_bytes(&self) -> usize {
        let record = size_of::<(C::Tag, u32, Option<(u64, C::Tag)>)>();
        let set = size_of::<(B, Record<C::Tag>)>() + self.heap + 16;
        self.trail_bytes + self.memo_len * record + self.memo.capacity() * set
    }

    /// Fail at `level` if `bytes` pass the limit.
    fn check(&mut self, bytes: usize, level: usize) -> Result<(), TooLarge> {
        self.stats.peak_bytes = self.stats.peak_bytes.max(bytes);
        if bytes > self.limits.memory {
            return Err(TooLarge {
                bytes,
                limit: self.limits.memory,
                level,
            });
        }
        Ok(())
    }

    /// One sweep over the lattice: exact (pruned by `upper`) or a beam of
    /// `beam` states a level, which records the oracle's answers.
    fn sweep(
        &mut self,
        upper: Option<u64>,
        beam: Option<usize>,
    ) -> Result<Vec<(u64, Vec<usize>)>, TooLarge> {
        let k = self.k;
        self.trail.clear();
        self.trail_bytes = 0;
        let (empty, tag) = (B::empty(self.n), self.costs.start());
        let bound = self.costs.bound(&empty, &tag);
        let mut root = Shard::new();
        root.slots.resize(k, NO_ENTRY);
        root.index.insert(empty.clone(), 0);
        root.sets.push((
            empty,
            vec![State {
                tag,
                bound,
                first: 0,
                len: 1,
                at: 0,
            }],
        ));
        root.states = 1;
        let mut current = vec![root];
        let threads = match beam {
            Some(_) => 1,
            None => self.limits.threads.max(1),
        };
        for level in 0..self.n {
            let held: usize = current.iter().map(|s| self.shard_bytes(s)).sum();
            let budget = self.limits.memory.saturating_sub(held + self.kept_bytes()) / threads;
            let this = &*self;
            let parts: Vec<Result<Part<B, C::Tag>, usize>> = if threads == 1 {
                vec![this.expand(&current, 0, 1, upper, beam.is_some(), budget)]
            } else {
                std::thread::scope(|scope| {
                    let workers: Vec<_> = (0..threads)
                        .map(|me| {
                            let current = &current;
                            scope.spawn(move || {
                                this.expand(current, me, threads, upper, false, budget)
                            })
                        })
                        .collect();
                    workers
                        .into_iter()
                        .map(|w| w.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
                        .collect()
                })
            };
            let mut next = Vec::with_capacity(threads);
            let mut bytes = held + self.kept_bytes();
            for part in parts {
                match part {
                    Ok(part) => {
                        self.stats.steps += part.steps;
                        bytes += part.bytes;
                        for (done, record) in part.records {
                            self.memo_len += record.len();
                            self.memo.insert(done, record);
                        }
                        next.push(part.shard);
                    }
                    Err(shard_bytes) => {
                        let bytes = held + self.kept_bytes() + shard_bytes.saturating_mul(threads);
                        return Err(TooLarge {
                            bytes,
                            limit: self.limits.memory,
                            level,
                        });
                    }
                }
            }
            self.check(bytes, level)?;
            if let Some(width) = beam {
                self.narrowed |= keep_best_states(&mut next, k, width);
            }
            drop(current);
            self.rank(&mut next, level + 1)?;
            current = next;
        }
        Ok(self.finish(&current))
    }

    /// The part of the next level whose downsets hash to thread `me` of
    /// `threads`; the error is the bytes that would pass the `budget`.
    fn expand(
        &self,
        current: &[Shard<B, C::Tag>],
        me: usize,
        threads: usize,
        upper: Option<u64>,
        recording: bool,
        budget: usize,
    ) -> Result<Part<B, C::Tag>, usize> {
        let (n, k) = (self.n, self.k);
        let hasher = foldhash::fast::FixedState::with_seed(0x5eed);
        let mut next = Shard::new();
        let mut steps = 0;
        let mut records = Vec::new();
        let mut recorded = 0;
        let mut ready = Vec::with_capacity(n);
        let mut live: Vec<&State<C::Tag>> = Vec::new();
        let record_bytes = size_of::<(C::Tag, u32, Option<(u64, C::Tag)>)>();
        for shard in current {
            let slots = &shard.slots;
            for (done, states) in &shard.sets {
                let alive = |s: &&State<C::Tag>| {
                    s.len > 0 && upper.is_none_or(|u| s.first.saturating_add(s.bound) <= u)
                };
                live.clear();
                live.extend(states.iter().filter(alive));
                if live.is_empty() {
                    continue;
                }
                ready.clear();
                ready
                    .extend((0..n).filter(|&x| !done.contains(x) && self.masks[x].is_subset(done)));
                let old = if recording { None } else { self.memo.get(done) };
                let mut record = Vec::new();
                for &x in &ready {
                    let mut child = done.clone();
                    child.insert(x);
                    if threads > 1 && hasher.hash_one(&child) as usize % threads != me {
                        continue;
                    }
                    let answers = old.map_or(&[][..], |old| {
                        let from = old.partition_point(|r| r.1 < x as u32);
                        let to = old.partition_point(|r| r.1 <= x as u32);
                        &old[from..to]
                    });
                    let mut child_id = None;
                    // The state the last step reached: the next one often
                    // reaches it too (always, for an SOP).
                    let mut reached: Option<usize> = None;
                    for &s in &live {
                        let answer = match answers.iter().find(|r| r.0 == s.tag) {
                            Some(r) => r.2.clone(),
                            None => {
                                steps += 1;
                                let answer = self.costs.step(done, &s.tag, x);
                                if recording {
                                    record.push((s.tag.clone(), x as u32, answer.clone()));
                                }
                                answer
                            }
                        };
                        let Some((cost, after)) = answer else {
                            continue;
                        };
                        let c = match child_id {
                            Some(c) => c,
                            None => {
                                let c = match next.index.get(&child) {
                                    Some(&c) => c as usize,
                                    None => {
                                        next.index.insert(child.clone(), next.sets.len() as u32);
                                        next.sets.push((child.clone(), Vec::new()));
                                        next.sets.len() - 1
                                    }
                                };
                                child_id = Some(c);
                                c
                            }
                        };
                        let list = &next.sets[c].1;
                        let t = match reached
                            .filter(|&t| list[t].tag == after)
                            .or_else(|| list.iter().position(|t| t.tag == after))
                        {
                            Some(t) => t,
                            None => {
                                if next.slots.len() + k > next.slots.capacity() {
                                    // Everything may double at once.
                                    let bytes =
                                        2 * self.shard_bytes(&next) + recorded * record_bytes;
                                    if bytes > budget {
                                        return Err(bytes);
                                    }
                                    next.slots.reserve(next.slots.len().max(1024 * k));
                                }
                                let bound = self.costs.bound(&child, &after);
                                let at = next.states as u32;
                                next.states += 1;
                                next.slots.resize(next.states * k, NO_ENTRY);
                                let list = &mut next.sets[c].1;
                                list.push(State {
                                    tag: after,
                                    bound,
                                    first: u64::MAX,
                                    len: 0,
                                    at,
                                });
                                list.len() - 1
                            }
                        };
                        reached = Some(t);
                        let target = &mut next.sets[c].1[t];
                        let at = target.at as usize * k;
                        let kept = &mut next.slots[at..at + k];
                        for p in &slots[s.at as usize * k..s.at as usize * k + s.len as usize] {
                            let entry = Entry {
                                cost: p.cost.saturating_add(cost),
                                key: p.key * n as u64 + x as u64,
                            };
                            if upper.is_some_and(|u| entry.cost.saturating_add(target.bound) > u)
                                || !insert(kept, &mut target.len, entry)
                            {
                                // The rest cost as much or more and come later.
                                break;
                            }
                        }
                        target.first = kept[0].cost;
                    }
                }
                if !record.is_empty() {
                    recorded += record.len();
                    records.push((done.clone(), record));
                }
            }
        }
        let bytes = self.shard_bytes(&next) + recorded * record_bytes;
        Ok(Part {
            shard: next,
            steps,
            records,
            bytes,
        })
    }

    /// Replace each kept prefix's key by its rank, recording the keys.
    fn rank(&mut self, level: &mut [Shard<B, C::Tag>], depth: usize) -> Result<(), TooLarge> {
        let k = self.k;
        let live = level
            .iter()
            .flat_map(Shard::states)
            .filter(|s| s.len > 0)
            .count();
        let entries: usize = level
            .iter()
            .flat_map(Shard::states)
            .map(|s| s.len as usize)
            .sum();
        let held: usize = level.iter().map(|s| self.shard_bytes(s)).sum();
        self.check(held + self.kept_bytes() + entries * (16 + 8), depth)?;
        let mut order: Vec<(u64, u32, u32)> = Vec::with_capacity(entries);
        for (i, shard) in level.iter().enumerate() {
            for s in shard.states() {
                for slot in s.at as usize * k..s.at as usize * k + s.len as usize {
                    order.push((shard.slots[slot].key, i as u32, slot as u32));
                }
            }
        }
        order.sort_unstable_by_key(|&(key, _, _)| key);
        let mut keys = Vec::with_capacity(entries);
        for (rank, &(key, shard, slot)) in order.iter().enumerate() {
            keys.push(key);
            level[shard as usize].slots[slot as usize].key = rank as u64;
        }
        self.trail_bytes += keys.len() * 8;
        self.trail.push(keys);
        self.stats.states += live as u64;
        self.stats.peak_states = self.stats.peak_states.max(live);
        Ok(())
    }

    /// The `k` best complete sequences of the last level, written out.
    fn finish(&self, last: &[Shard<B, C::Tag>]) -> Vec<(u64, Vec<usize>)> {
        let k = self.k;
        let mut done: Vec<(u64, u64)> = Vec::new();
        for shard in last {
            for s in shard.states() {
                let Some(home) = self.costs.finish(&s.tag) else {
                    continue;
                };
                for p in &shard.slots[s.at as usize * k..s.at as usize * k + s.len as usize] {
                    done.push((p.cost.saturating_add(home), p.key));
                }
            }
        }
        done.sort_unstable();
        done.truncate(k);
        let n = self.n as u64;
        done.into_iter()
            .map(|(cost, rank)| {
                let mut order = Vec::with_capacity(self.n);
                let mut r = rank;
                for keys in self.trail.iter().rev() {
                    let key = keys[r as usize];
                    order.push((key % n) as usize);
                    r = key / n;
                }
                order.reverse();
                (cost, order)
            })
            .collect()
    }
}

/// Put `entry` among the `len` best of `kept` (sorted by cost, then key);
/// false if it does not make it.
fn insert(kept: &mut [Entry], len: &mut u32, entry: Entry) -> bool {
    let l = *len as usize;
    let at = kept[..l].partition_point(|e| (e.cost, e.key) < (entry.cost, entry.key));
    if at == kept.len() {
        return false;
    }
    let end = l.min(kept.len() - 1);
    kept.copy_within(at..end, at + 1);
    kept[at] = entry;
    *len = (end + 1) as u32;
    true
}

/// Empty all but the `width` states with the least cost plus bound;
/// whether any was.
fn keep_best_states<B, T>(level: &mut [Shard<B, T>], k: usize, width: usize) -> bool {
    let mut live: Vec<((u64, u64), &mut State<T>)> = Vec::new();
    for shard in level {
        let slots = &shard.slots;
        for s in shard
            .sets
            .iter_mut()
            .flat_map(|(_, states)| states.iter_mut())
        {
            if s.len > 0 {
                let e = slots[s.at as usize * k];
                live.push(((e.cost.saturating_add(s.bound), e.key), s));
            }
        }
    }
    if live.len() <= width {
        return false;
    }
    live.select_nth_unstable_by_key(width, |(score, _)| *score);
    for (_, s) in &mut live[width..] {
        s.len = 0;
    }
    true
}

/// A sequential ordering problem as step costs: the tag is the node done
/// last (`usize::MAX` before any); node 0 must come first and node `n − 1`
/// last, and a −1 in the matrix marks a precedence, never a cost.
pub struct SopCosts<'a> {
    sop: &'a Sop,
    /// The cheapest edge into each node from a node other than the start
    /// that may precede it: once node 0 is done, every node still to do is
    /// entered from the node done last or from another node still to do.
    cheapest_in: Vec<u64>,
}

impl<'a> SopCosts<'a> {
    pub fn new(sop: &'a Sop) -> SopCosts<'a> {
        let n = sop.cost.len();
        let after = descendants(&sop.poset);
        let cheapest_in = (0..n)
            .map(|j| {
                (0..n)
                    .filter(|&i| i != j && i != 0 && j != 0 && i != n - 1 && !after[j][i])
                    .filter_map(|i| u64::try_from(sop.cost[i][j]).ok())
                    .min()
                    .unwrap_or(0)
            })
            .collect();
        SopCosts { sop, cheapest_in }
    }
}

/// `after[x][y]`: `y` must come after `x`.
fn descendants(poset: &Poset) -> Vec<Vec<bool>> {
    let succs = super::poset::successors(poset);
    (0..poset.len())
        .map(|x| {
            let mut seen = vec![false; poset.len()];
            let mut stack = vec![x];
            while let Some(y) = stack.pop() {
                for &z in &succs[y] {
                    if !seen[z] {
                        seen[z] = true;
                        stack.push(z);
                    }
                }
            }
            seen
        })
        .collect()
}

impl Costs for SopCosts<'_> {
    type Tag = usize;

    fn start(&self) -> usize {
        usize::MAX
    }

    fn step<B: Bits>(&self, done: &B, last: &usize, next: usize) -> Option<(u64, usize)> {
        let n = self.sop.cost.len();
        if *last == usize::MAX {
            return (next == 0).then_some((0, 0));
        }
        if next == n - 1 && (0..n - 1).any(|x| !done.contains(x)) {
            return None;
        }
        let cost = u64::try_from(self.sop.cost[*last][next]).ok()?;
        Some((cost, next))
    }

    fn finish(&self, _: &usize) -> Option<u64> {
        Some(0)
    }

    /// Each node still to do is entered at its cheapest, except the next
    /// one, entered from the node done last.
    fn bound<B: Bits>(&self, done: &B, last: &usize) -> u64 {
        let Some(from) = self.sop.cost.get(*last) else {
            return 0;
        };
        let (mut sum, mut saving) = (0, 0);
        for (j, &cheapest) in self.cheapest_in.iter().enumerate() {
            if !done.contains(j) {
                sum += cheapest;
                if let Ok(c) = u64::try_from(from[j]) {
                    saving = saving.max(cheapest.saturating_sub(c));
                }
            }
        }
        sum - saving
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Costs from a small table: ties are common, some steps and some
    /// finishes are impossible, and the tag also carries a parity of the
    /// elements done (so equal `last` with different parities do not merge).
    struct Toy {
        seed: u64,
        n: usize,
    }

    impl Toy {
        fn hash(&self, a: usize, b: usize) -> u64 {
            let mut x = self.seed ^ (a as u64 * 0x9e37_79b9) ^ (b as u64 * 0x85eb_ca6b);
            x ^= x >> 13;
            x = x.wrapping_mul(0xc2b2_ae35);
            x ^ x >> 16
        }
    }

    impl Costs for Toy {
        type Tag = (usize, bool);

        fn start(&self) -> (usize, bool) {
            (self.n, false)
        }

        fn step<B: Bits>(
            &self,
            done: &B,
            tag: &(usize, bool),
            next: usize,
        ) -> Option<(u64, (usize, bool))> {
            let h = self.hash(tag.0 * 2 + tag.1 as usize, next);
            if h.is_multiple_of(7) {
                return None;
            }
            let parity = tag.1 ^ (done.contains(0) && next % 2 == 1);
            Some((h % 3, (next, parity)))
        }

        fn finish(&self, tag: &(usize, bool)) -> Option<u64> {
            let h = self.hash(tag.0, 99);
            (!h.is_multiple_of(5)).then_some(h % 4 + tag.1 as u64)
        }
    }

    fn extensions(poset: &Poset, prefix: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
        if prefix.len() == poset.len() {
            out.push(prefix.clone());
            return;
        }
        for x in 0..poset.len() {
            if !prefix.contains(&x) && poset.preds[x].iter().all(|p| prefix.contains(p)) {
                prefix.push(x);
                extensions(poset, prefix, out);
                prefix.pop();
            }
        }
    }

    /// Every sequence with its cost, sorted by (cost, sequence).
    fn brute<C: Costs>(poset: &Poset, costs: &C) -> Vec<(u64, Vec<usize>)> {
        let mut all = Vec::new();
        extensions(poset, &mut Vec::new(), &mut all);
        let mut priced: Vec<(u64, Vec<usize>)> = all
            .into_iter()
            .filter_map(|order| {
                let (mut done, mut tag, mut total) = (0u128, costs.start(), 0);
                for &x in &order {
                    let (c, t) = costs.step(&done, &tag, x)?;
                    total += c;
                    tag = t;
                    done.insert(x);
                }
                Some((total + costs.finish(&tag)?, order))
            })
            .collect();
        priced.sort();
        priced
    }

    fn posets() -> Vec<Poset> {
        vec![
            Poset::new(0, &[]),
            Poset::new(1, &[]),
            Poset::new(4, &[]),
            Poset::new(5, &[(0, 2), (1, 2)]),
            Poset::new(6, &[(0, 3), (1, 4), (2, 5)]),
            Poset::new(7, &[(0, 1), (0, 2), (3, 4)]),
            Poset::new(7, &[(0, 6), (1, 6), (2, 6)]),
        ]
    }

    #[test]
    fn k_best_match_brute_force_with_ties_infeasible_steps_and_finish() {
        let mut compared = 0;
        for poset in posets() {
            for seed in 0..6 {
                let costs = Toy {
                    seed,
                    n: poset.len(),
                };
                let all = brute(&poset, &costs);
                for k in [1, 3, 10] {
                    for (beam, threads) in [(0, 1), (1, 2), (4, 3), (256, 2)] {
                        let limits = Limits {
                            memory: 1 << 30,
                            beam,
                            threads,
                        };
                        let found = best(&poset, &costs, k, &limits).unwrap();
                        let expected: Vec<_> = all.iter().take(k).cloned().collect();
                        assert_eq!(found.sequences, expected, "{poset:?} seed {seed} k {k}");
                        compared += 1;
                    }
                }
            }
        }
        assert_eq!(compared, 7 * 6 * 3 * 4);
    }

    #[test]
    fn ties_go_to_the_lexicographically_first_sequence() {
        struct Free;
        impl Costs for Free {
            type Tag = ();
            fn start(&self) {}
            fn step<B: Bits>(&self, _: &B, _: &(), _: usize) -> Option<(u64, ())> {
                Some((1, ()))
            }
            fn finish(&self, _: &()) -> Option<u64> {
                Some(0)
            }
        }
        let found = best(&Poset::new(3, &[]), &Free, 4, &Limits::default()).unwrap();
        assert_eq!(
            found.sequences,
            vec![
                (3, vec![0, 1, 2]),
                (3, vec![0, 2, 1]),
                (3, vec![1, 0, 2]),
                (3, vec![1, 2, 0])
            ]
        );
    }

    #[test]
    fn each_step_is_asked_once() {
        use std::collections::HashSet;
        use std::sync::Mutex;
        type Asked = Mutex<HashSet<(u128, (usize, bool), usize)>>;
        struct Counting(Toy, Asked);
        impl Costs for Counting {
            type Tag = (usize, bool);
            fn start(&self) -> (usize, bool) {
                self.0.start()
            }
            fn step<B: Bits>(
                &self,
                done: &B,
                tag: &(usize, bool),
                next: usize,
            ) -> Option<(u64, (usize, bool))> {
                let bits = (0..128)
                    .filter(|&i| done.contains(i))
                    .fold(0u128, |m, i| m | 1 << i);
                let fresh = self.1.lock().unwrap().insert((bits, *tag, next));
                assert!(fresh, "asked twice");
                self.0.step(done, tag, next)
            }
            fn finish(&self, tag: &(usize, bool)) -> Option<u64> {
                self.0.finish(tag)
            }
        }
        let poset = Poset::new(7, &[(0, 1), (0, 2), (3, 4)]);
        for (beam, threads) in [(0, 1), (2, 1), (2, 2), (1024, 1)] {
            let costs = Counting(Toy { seed: 3, n: 7 }, Mutex::default());
            let limits = Limits {
                beam,
                threads,
                ..Limits::default()
            };
            let found = best(&poset, &costs, 3, &limits).unwrap();
            assert_eq!(found.stats.steps, costs.1.lock().unwrap().len() as u64);
            assert_eq!(found.sequences, brute(&poset, &Toy { seed: 3, n: 7 })[..3]);
        }
    }

    #[test]
    fn more_than_128_elements_use_wide_sets() {
        // A chain of 128 elements and two free ones: every sequence is the
        // chain with the two inserted, which a double loop lists.
        let chain: Vec<(usize, usize)> = (1..128).map(|i| (i - 1, i)).collect();
        let poset = Poset::new(130, &chain);
        /// [`Toy`]'s costs, every step possible (a 130-step sequence would
        /// almost never be).
        struct Dense(Toy);
        impl Costs for Dense {
            type Tag = (usize, bool);
            fn start(&self) -> (usize, bool) {
                self.0.start()
            }
            fn step<B: Bits>(
                &self,
                d: &B,
                t: &(usize, bool),
                x: usize,
            ) -> Option<(u64, (usize, bool))> {
                let h = self.0.hash(t.0, x);
                let parity = t.1 ^ (d.contains(129) && x % 2 == 1);
                Some((h % 3, (x, parity)))
            }
            fn finish(&self, tag: &(usize, bool)) -> Option<u64> {
                self.0.finish(tag)
            }
        }
        let costs = Dense(Toy { seed: 5, n: 130 });
        let mut all = Vec::new();
        for p in 0..=128 {
            for q in p..=128 {
                for (a, b) in [(128, 129), (129, 128)] {
                    let mut order: Vec<usize> = (0..128).collect();
                    order.insert(q, b);
                    order.insert(p, a);
                    all.push(order);
                }
            }
        }
        all.sort();
        all.dedup();
        assert_eq!(all.len(), 130 * 129);
        let mut priced: Vec<(u64, Vec<usize>)> = all
            .into_iter()
            .filter_map(|order| {
                let (mut done, mut tag, mut total) = (Wide::empty(130), costs.start(), 0);
                for &x in &order {
                    let (c, t) = costs.step(&done, &tag, x)?;
                    total += c;
                    tag = t;
                    done.insert(x);
                }
                Some((total + costs.finish(&tag)?, order))
            })
            .collect();
        priced.sort();
        let found = best(&poset, &costs, 10, &Limits::default()).unwrap();
        assert_eq!(found.sequences, priced[..10]);
    }

    #[test]
    fn refuses_past_the_memory_limit() {
        let poset = Poset::new(12, &[]);
        let limits = Limits {
            memory: 1 << 16,
            beam: 0,
            ..Limits::default()
        };
        let err = best(&poset, &Toy { seed: 1, n: 12 }, 1, &limits).unwrap_err();
        assert_eq!(err.limit, 1 << 16);
        assert!(err.bytes > err.limit, "{err:?}");
    }
}
