//! `asmc resequence --best K`, exactly: the K fastest programs of all the
//! feasible ones, by dynamic programming over the assembly states
//! ([`crate::plan::best`]). A state is the set of parts placed and where the
//! task done last left the arm; the cost of a task is the time of its motion
//! lowered from that state ([`Reprogrammer::run`], remembered), so that a
//! program's cost is exactly the cycle time its own compile gives.

use super::program::{End, Reprogrammer, rank};
use crate::plan::best::{self, Costs, Limits, TooLarge};
use crate::plan::poset::Bits;
use crate::traj::lower::Cell;

/// The most task motions `--best` lowers (each a millisecond or a few): the
/// pendulum needs 389, worst7's seven free parts 1 358; a search that needs
/// more is stopped rather than left to run for many minutes.
pub const MAX_LOWERINGS: usize = 20_000;

/// The most downsets (sets of parts placed) `--best` searches, each with a
/// state per place the arm can be left: more are refused before the
/// search (a wall of 50 bricks has 232 576; 100 000 lowerings of it took
/// 7 minutes).
pub const MAX_DOWNSETS: u32 = 10_000;

/// Why `--best` is not found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum TooMany {
    /// The states would not fit in memory.
    Memory(TooLarge),
    /// More than [`MAX_LOWERINGS`] task motions would be lowered.
    Lowerings(usize),
    /// The order has more than [`MAX_DOWNSETS`] downsets (or too many to count).
    Downsets(Option<num_bigint::BigUint>),
}

/// Task times as the optimiser's costs, in picoseconds; past the budget of
/// lowerings every step is refused (the search then ends at once, and its
/// answer is not used).
struct Times<'r, 'a> {
    r: &'r Reprogrammer<'a>,
    over: std::sync::atomic::AtomicBool,
}

impl Times<'_, '_> {
    fn over(&self) -> bool {
        use std::sync::atomic::Ordering;
        if self.r.lowerings() > MAX_LOWERINGS {
            self.over.store(true, Ordering::Relaxed);
        }
        self.over.load(Ordering::Relaxed)
    }
}

impl Costs for Times<'_, '_> {
    type Tag = End;

    fn start(&self) -> End {
        End::of(&Cell::start(self.r.model()))
    }

    fn step<B: Bits>(&self, done: &B, tag: &End, next: usize) -> Option<(u64, End)> {
        if self.over() {
            return None;
        }
        let cell = tag.cell(self.r.model(), |t| done.contains(t));
        let run = self.r.run(Some(next), &cell)?;
        Some((run.picos, End::of(&run.end)))
    }

    fn finish(&self, tag: &End) -> Option<u64> {
        if self.over() {
            return None;
        }
        let cell = tag.cell(self.r.model(), |_| true);
        self.r.run(None, &cell).map(|run| run.picos)
    }
}

/// The `k` fastest feasible orders (cost in picoseconds, order), by
/// [`rank`] (the cycle time to the microsecond), ties by SeqNo (the
/// lexicographic order). Orders the same to the microsecond are ranked by
/// SeqNo, so the optimiser is asked for more until the orders beyond the
/// `k`-th are slower to the microsecond (or there are no more).
pub fn fastest(r: &Reprogrammer, k: usize) -> Result<Vec<(u64, Vec<usize>)>, TooMany> {
    let downsets = r.plan().counts.as_ref().map(|c| c.downsets.clone());
    if downsets
        .as_ref()
        .is_none_or(|d| *d > num_bigint::BigUint::from(MAX_DOWNSETS))
    {
        return Err(TooMany::Downsets(downsets));
    }
    // No beam: with no lower bound of the time still to come its upper
    // bound prunes nothing, and it runs on one thread, where the exact
    // sweep lowers the tasks of a level on every core.
    let limits = Limits {
        threads: super::workers(),
        beam: 0,
        ..Limits::default()
    };
    let times = Times {
        r,
        over: Default::default(),
    };
    let mut asked = k + 16;
    loop {
        let found = best::best(&r.plan().poset, &times, asked, &limits);
        if times.over() {
            return Err(TooMany::Lowerings(MAX_LOWERINGS));
        }
        let mut found = found.map_err(TooMany::Memory)?.sequences;
        let exhausted = found.len() < asked;
        let beyond = found.last().map(|(c, _)| rank(*c));
        found.sort_by(|(a, s), (b, t)| rank(*a).cmp(&rank(*b)).then_with(|| s.cmp(t)));
        found.truncate(k);
        let kth = found.last().map(|(c, _)| rank(*c));
        if exhausted || beyond > kth {
            return Ok(found);
        }
        asked *= 2;
    }
}
