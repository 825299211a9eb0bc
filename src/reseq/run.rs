//! Which sequences `asmc resequence` writes, and their programs compiled on
//! all cores and handed over in order as they are ready: the sequences are
//! streamed from the walk, never collected, so that memory does not grow with
//! their number.

use super::program::{Failure, Program, Reprogrammer, larger_first};
use crate::plan::count::TooWide;
use crate::plan::enumerate::{Walker, rank};
use num_bigint::BigUint;
use std::collections::BTreeMap;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// More programs than this are written only with `--limit` or `--all`.
pub const PROGRAM_GUARD: u64 = 10_000;

/// Which programs to write.
#[derive(Clone, Debug, Default)]
pub struct Selection {
    /// At most this many, in sequence order.
    pub limit: Option<u64>,
    /// Start after the first `skip` sequences.
    pub skip: BigUint,
    /// However many there are.
    pub all: bool,
    /// The `best` fastest, by cycle time.
    pub best: Option<u32>,
    /// The one program of the thesis' rule (§6.2.4): larger parts first.
    pub larger_first: bool,
}

/// Why a run is not started.
#[derive(Clone, Debug, PartialEq)]
pub enum Refused {
    /// More programs than [`PROGRAM_GUARD`] and no window: `total` feasible,
    /// `remaining` of them after the skip.
    /// (`None`: too many to count.)
    TooMany {
        total: Option<BigUint>,
        remaining: Option<BigUint>,
    },
    /// The order is too wide to count (its largest piece has this many
    /// parts), so the sequences before the skip cannot be jumped.
    TooWide(usize),
    /// The assembly states of an exact `--best` are too many to search.
    TooLarge(super::best::TooMany),
}

/// The sequences chosen, produced one at a time as `(SeqNo, order)`.
pub struct Choice {
    source: Source,
    /// How the programs were chosen, for the index (`None` for a window).
    pub method: Option<String>,
    /// How many sequences are chosen (at most).
    pub count: u64,
}

enum Source {
    One(Option<(BigUint, Vec<usize>)>),
    /// Chosen beforehand, in the order to write them.
    List(std::vec::IntoIter<(BigUint, Vec<usize>)>),
    Walk {
        walk: Box<Walker>,
        number: BigUint,
        left: u64,
    },
}

impl Choice {
    fn next(&mut self) -> Option<(BigUint, Vec<usize>)> {
        match &mut self.source {
            Source::One(one) => one.take(),
            Source::List(list) => list.next(),
            Source::Walk { walk, number, left } => {
                if *left == 0 {
                    return None;
                }
                let order = walk.next_sequence()?.to_vec();
                *left -= 1;
                let this = number.clone();
                *number += 1u32;
                Some((this, order))
            }
        }
    }
}

/// Choose the sequences to write, every guard checked before any work.
/// `--best` is found here, exactly, by [`super::fastest`].
pub fn choose(reprogrammer: &Reprogrammer, selection: &Selection) -> Result<Choice, Refused> {
    let plan = reprogrammer.plan();
    if selection.larger_first {
        let order = larger_first(plan, &super::volumes(reprogrammer.model()));
        let number = seq_no(plan, &order)?;
        return Ok(Choice {
            count: 1,
            source: Source::One(Some((number, order))),
            method: Some("larger parts first (by volume), ties by the taught order".into()),
        });
    }
    if let Some(k) = selection.best {
        let fastest = super::fastest(reprogrammer, k as usize).map_err(Refused::TooLarge)?;
        let mut chosen = Vec::with_capacity(fastest.len());
        for (_, order) in fastest {
            let number = seq_no(plan, &order)?;
            chosen.push((number, order));
        }
        let total = plan
            .sequence_count()
            .map_or("uncounted".to_string(), super::amount);
        return Ok(Choice {
            count: chosen.len() as u64,
            source: Source::List(chosen.into_iter()),
            method: Some(format!(
                "exact: the {k} fastest of all {total} feasible programs, by dynamic programming over the assembly states (cycle times to the microsecond, ties by SeqNo)"
            )),
        });
    }
    // `None`: too many to count, more than any guard.
    let remaining = plan.sequences_after(&selection.skip);
    let guard = BigUint::from(PROGRAM_GUARD);
    let beyond_guard = remaining.as_ref().is_none_or(|r| r > &guard);
    if selection.limit.is_none() && !selection.all && beyond_guard {
        return Err(Refused::TooMany {
            total: plan.sequence_count().cloned(),
            remaining,
        });
    }
    let limit = selection.limit.unwrap_or(u64::MAX);
    let count = remaining.map_or(BigUint::from(limit), |r| r.min(BigUint::from(limit)));
    let count = u64::try_from(&count).unwrap_or(u64::MAX);
    let source = if count == 0 {
        Source::One(None)
    } else {
        let walk = Walker::starting_at(&plan.poset, &selection.skip)
            .map_err(|TooWide(parts)| Refused::TooWide(parts))?;
        Source::Walk {
            walk: Box::new(walk),
            number: &selection.skip + 1u32,
            left: count,
        }
    };
    Ok(Choice {
        source,
        method: None,
        count,
    })
}

/// The SeqNo of a feasible `order` (its rank + 1).
fn seq_no(plan: &crate::plan::Plan, order: &[usize]) -> Result<BigUint, Refused> {
    match rank(&plan.poset, order) {
        Ok(r) => Ok(r.map_or(BigUint::ZERO, |r| r + 1u32)),
        Err(TooWide(parts)) => Err(Refused::TooWide(parts)),
    }
}

/// One chosen sequence and its program, or why the robot cannot do it.
pub struct Outcome {
    pub number: BigUint,
    pub order: Vec<usize>,
    pub result: Result<Program, Failure>,
}

/// Why a run stopped before its end.
#[derive(Debug)]
pub enum Stopped<E> {
    /// The receiver of the outcomes failed (a write): its error.
    Taking(E),
    /// A worker panicked (reported by the panic hook); the outcomes handed
    /// over so far are not the whole run.
    Panicked,
}

/// Compile the chosen programs on `threads` workers and hand each outcome to
/// `take`, in the order chosen (SeqNo order, or fastest first). `progress` is
/// told how many programs are compiled so far. At most a few outcomes per
/// worker are held at once.
pub fn compile_all<E>(
    reprogrammer: &Reprogrammer,
    mut choice: Choice,
    threads: usize,
    progress: &(dyn Fn(usize) + Sync),
    mut take: impl FnMut(Outcome) -> Result<(), E>,
) -> Result<(), Stopped<E>> {
    let threads = threads.max(1);
    let source = Mutex::new((0u64, std::iter::from_fn(move || choice.next())));
    let stop = AtomicBool::new(false);
    let panicked = AtomicBool::new(false);
    let done = AtomicUsize::new(0);
    let (sender, receiver) = std::sync::mpsc::sync_channel::<(u64, Outcome)>(threads * 4);
    let mut failed = None;
    std::thread::scope(|scope| {
        for _ in 0..threads {
            let sender = sender.clone();
            let (source, stop, panicked, done) = (&source, &stop, &panicked, &done);
            scope.spawn(move || {
                while !stop.load(Ordering::Relaxed) {
                    let next = {
                        let mut guard = source.lock().unwrap_or_else(|p| p.into_inner());
                        let index = guard.0;
                        guard.1.next().map(|chosen| {
                            guard.0 += 1;
                            (index, chosen)
                        })
                    };
                    let Some((index, (number, order))) = next else {
                        break;
                    };
                    let compiled = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                        reprogrammer.program(&order, &number.to_string())
                    }));
                    let Ok(result) = compiled else {
                        panicked.store(true, Ordering::Relaxed);
                        stop.store(true, Ordering::Relaxed);
                        break;
                    };
                    progress(done.fetch_add(1, Ordering::Relaxed) + 1);
                    let outcome = Outcome {
                        number,
                        order,
                        result,
                    };
                    if sender.send((index, outcome)).is_err() {
                        break;
                    }
                }
            });
        }
        drop(sender);
        // Put the outcomes back in order; after a failure, only drain.
        let mut pending: BTreeMap<u64, Outcome> = BTreeMap::new();
        let mut next = 0u64;
        for (index, outcome) in receiver {
            if failed.is_some() || panicked.load(Ordering::Relaxed) {
                continue;
            }
            pending.insert(index, outcome);
            while let Some(outcome) = pending.remove(&next) {
                next += 1;
                if let Err(e) = take(outcome) {
                    failed = Some(e);
                    stop.store(true, Ordering::Relaxed);
                    break;
                }
            }
        }
    });
    if let Some(e) = failed {
        return Err(Stopped::Taking(e));
    }
    if panicked.load(Ordering::Relaxed) {
        return Err(Stopped::Panicked);
    }
    Ok(())
}
