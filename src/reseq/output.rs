//! What `asmc resequence` writes: each program under its file name, as it is
//! compiled, then `index.txt` — one line per program (its sequence, order and
//! cycle time) and one per sequence the robot cannot do.

use super::program::{Failure, Program, Reprogrammer};
use super::run::{Choice, Outcome, Stopped, compile_all};
use crate::io::{OutputDir, WriteError};
use crate::plan::Plan;
use crate::sema::Model;
use num_bigint::BigUint;

/// The parts' volumes in the taught order, cubic metres (0 for a solid that
/// cannot be built): what the larger-first rule orders by.
/// A number of programs as a message says it: in full up to 40 digits,
/// beyond as its leading digits and its size (10 000 free parts have a
/// 35 660-digit number of sequences: `2.846e35659 (35660 digits)`).
pub fn amount(n: &BigUint) -> String {
    let digits = n.to_string();
    if digits.len() <= ProgramNames::MOST_DIGITS {
        return digits;
    }
    format!(
        "{}.{}e{} ({} digits)",
        &digits[..1],
        &digits[1..4],
        digits.len() - 1,
        digits.len()
    )
}

pub fn volumes(model: &Model) -> Vec<f64> {
    model
        .parts
        .iter()
        .map(|p| crate::geom::build::form(&p.solid).map_or(0.0, |f| f.volume()))
        .collect()
}

/// How many programs to compile at once: one per core.
pub fn workers() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// The file names of the programs: `seq-` and the SeqNo, zero-padded to the
/// digits of the number of sequences (at least four), while that is at most
/// 40 digits; beyond, `prog-` and the place of the program in this run (a
/// SeqNo of hundreds of digits makes no file name). The header and the index
/// always carry the full SeqNo.
pub struct ProgramNames {
    by_number: bool,
    width: usize,
}

impl ProgramNames {
    pub const MOST_DIGITS: usize = 40;

    /// The names for a run of `count` programs out of `total` feasible
    /// sequences (`None`: too many to count).
    pub fn new(total: Option<&BigUint>, count: u64) -> ProgramNames {
        let digits = total.map_or(usize::MAX, |t| t.to_string().len());
        ProgramNames {
            by_number: digits <= Self::MOST_DIGITS,
            width: if digits <= Self::MOST_DIGITS {
                digits.max(4)
            } else {
                count.to_string().len().max(4)
            },
        }
    }

    /// The name of program `number`, the `place`-th (0-based) of this run.
    pub fn name(&self, number: &BigUint, place: usize) -> String {
        let width = self.width;
        if self.by_number {
            format!("seq-{number:0>width$}.asm")
        } else {
            format!("prog-{:0>width$}.asm", place + 1)
        }
    }
}

impl Program {
    /// The program's sequence as its header states it, `SeqNo : 1 Table => …`
    /// (the line of the thesis' Appendix A).
    pub fn sequence_line(&self) -> &str {
        let first = self.text.lines().next().unwrap_or("");
        first.trim_start_matches("// ")
    }
}

/// `index.txt`, built as the programs come.
pub struct Index {
    programs: String,
    failed: String,
}

impl Index {
    /// An index headed by how the programs were chosen, if it says.
    pub fn new(method: Option<&str>) -> Index {
        Index {
            programs: method.map_or(String::new(), |m| format!("# {m}\n")),
            failed: String::new(),
        }
    }

    /// A program written: its sequence line and cycle time.
    pub fn program(&mut self, program: &Program) {
        self.programs.push_str(&format!(
            "{}   {:.3} s\n",
            program.sequence_line(),
            program.cycle
        ));
    }

    /// A sequence feasible by the precedences but not for this robot, and why
    /// (the first diagnostic).
    pub fn failure(&mut self, plan: &Plan, number: &BigUint, order: &[usize], failure: &Failure) {
        let why = failure
            .diagnostics
            .first()
            .map_or(String::new(), |d| d.to_string());
        self.failed.push_str(&format!(
            "SeqNo : {number} {}   not compiled: {why}\n",
            plan.sequence_text(order)
        ));
    }

    /// The text: the programs in the order written, then the failures.
    pub fn text(&self) -> String {
        format!("{}{}", self.programs, self.failed)
    }
}

/// Compile the chosen programs on `threads` workers and add each to `out` as
/// it comes, in SeqNo order (the fastest last with `--best`), then
/// `index.txt`; `failed` is shown each sequence the robot cannot do. Returns
/// how many programs were written and how many sequences could not be
/// compiled; `out` is left to commit.
pub fn write_programs(
    reprogrammer: &Reprogrammer,
    plan: &Plan,
    choice: Choice,
    threads: usize,
    progress: &(dyn Fn(usize) + Sync),
    out: &mut OutputDir,
    mut failed: impl FnMut(&Outcome, &Failure),
) -> Result<(usize, usize), Stopped<WriteError>> {
    let names = ProgramNames::new(plan.sequence_count(), choice.count);
    let mut failures = 0usize;
    let mut index = Index::new(choice.method.as_deref());
    let mut written = 0usize;
    compile_all(reprogrammer, choice, threads, progress, |outcome| {
        match &outcome.result {
            Ok(p) => {
                index.program(p);
                out.add(&names.name(&outcome.number, written), p.text.as_bytes())?;
                written += 1;
            }
            Err(failure) => {
                failures += 1;
                failed(&outcome, failure);
                index.failure(plan, &outcome.number, &outcome.order, failure);
            }
        }
        Ok(())
    })?;
    out.add("index.txt", index.text().as_bytes())
        .map_err(Stopped::Taking)?;
    Ok((written, failures))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn amounts_beyond_forty_digits_are_abbreviated() {
        assert_eq!(amount(&BigUint::from(840u32)), "840");
        let forty = BigUint::from(10u32).pow(39);
        assert_eq!(amount(&forty), forty.to_string());
        let big = BigUint::from(28_462u32) * BigUint::from(10u32).pow(35_655);
        assert_eq!(amount(&big), "2.846e35659 (35660 digits)");
    }

    #[test]
    fn names_pad_to_the_digits_of_the_total_and_number_by_place_beyond_forty() {
        let names = ProgramNames::new(Some(&BigUint::from(840u32)), 30);
        assert_eq!(names.name(&BigUint::from(7u32), 6), "seq-0007.asm");
        let names = ProgramNames::new(Some(&BigUint::from(123_456u32)), 3);
        assert_eq!(names.name(&BigUint::from(40_318u32), 0), "seq-040318.asm");
        let huge = BigUint::from(10u32).pow(45);
        let names = ProgramNames::new(Some(&huge), 3);
        assert_eq!(names.name(&(&huge - 1u32), 2), "prog-0003.asm");
        let names = ProgramNames::new(None, 12_345);
        assert_eq!(names.name(&huge, 0), "prog-00001.asm");
    }
}
