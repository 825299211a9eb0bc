//! `asmc plan`: the report, the feasible sequences, the tree or DOT.

use super::args::{Dot, Format};
use super::console::{Envelope, load, to_stdout};
use std::process::ExitCode;

/// What `asmc plan` prints besides the report.
pub(super) struct PlanOutput {
    pub sequences: bool,
    pub limit: Option<u64>,
    pub skip: String,
    pub all: bool,
    pub matrices: bool,
    pub tree: bool,
    pub tree_nodes: u32,
    pub dot: Option<Dot>,
}

/// More sequences than this are listed only with `--limit` or `--all`.
const SEQUENCE_GUARD: u64 = 1_000_000;

pub(super) fn plan(path: &str, format: Format, out: PlanOutput) -> ExitCode {
    use crate::plan::{enumerate::Walker, graph, report};
    use num_bigint::BigUint;

    let (file, (_, plan), warnings) = match load(path, format, |f| {
        crate::plan(f).map(|(m, p, w)| ((m, p), w))
    }) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let skip: BigUint = match out.skip.parse() {
        Ok(k) => k,
        Err(_) => {
            say!("error: `--skip {}` is not a whole number", out.skip);
            return ExitCode::from(2);
        }
    };
    let mut code = ExitCode::SUCCESS;
    let written = to_stdout(|w| {
        if let Some(dot) = out.dot {
            let text = match dot {
                Dot::Graph => graph::constraint_graph_dot(&plan),
                Dot::Tree => graph::assembly_tree_dot(&plan, out.tree_nodes as usize),
            };
            w.write_all(text.as_bytes())?;
            return Ok(());
        }
        if out.sequences {
            // `None`: too many to count.
            let remaining = plan.sequences_after(&skip);
            let beyond_guard = remaining
                .as_ref()
                .is_none_or(|r| r > &BigUint::from(SEQUENCE_GUARD));
            if out.limit.is_none() && !out.all && beyond_guard {
                match (plan.sequence_count(), &remaining) {
                    (Some(total), Some(remaining)) => say!(
                        "error: the assembly has {total} feasible sequences; listing {remaining} of them would not end soon"
                    ),
                    _ => say!(
                        "error: the assembly has too many feasible sequences to count; listing them all would not end soon"
                    ),
                }
                say!("  help: choose a window with `--limit N` (and `--skip K`), or pass `--all`");
                code = ExitCode::FAILURE;
                return Ok(());
            }
            if remaining == Some(BigUint::ZERO) {
                return Ok(());
            }
            let Ok(mut walk) = Walker::starting_at(&plan.poset, &skip) else {
                say!("error: the order is too wide to count, so `--skip` cannot jump");
                code = ExitCode::FAILURE;
                return Ok(());
            };
            let mut lines = report::SequenceLines::new(&plan, &(skip + 1u32));
            let mut printed = 0u64;
            while out.limit.is_none_or(|l| printed < l) {
                let Some(order) = walk.next_sequence() else {
                    break;
                };
                lines.write(w, order)?;
                printed += 1;
            }
            lines.flush(w)?;
            return Ok(());
        }
        match format {
            Format::Json => {
                // Streamed: `--matrices` on 10⁵ parts is 10¹⁰ cells.
                let diagnostics = crate::diagnostics::to_json(&file, &warnings);
                let envelope = Envelope::new(true, diagnostics)
                    .with("plan", report::json(&plan, out.matrices));
                serde_json::to_writer_pretty(&mut *w, &envelope)?;
                writeln!(w)?;
            }
            Format::Human => {
                report::write_text(w, &plan, out.matrices)?;
                if out.tree {
                    writeln!(w)?;
                    w.write_all(
                        graph::assembly_tree_text(&plan, out.tree_nodes as usize).as_bytes(),
                    )?;
                }
            }
        }
        Ok(())
    });
    match written {
        Ok(()) => code,
        Err(code) => code,
    }
}
