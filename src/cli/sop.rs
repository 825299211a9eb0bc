//! `asmc sop`: a TSPLIB sequential ordering problem solved exactly by the
//! optimiser `resequence --best` uses — the proof of the optimiser on
//! public instances with published optima.

use super::args::Format;
use super::console::{read, to_stdout};
use crate::plan::best::{Limits, SopCosts, best};
use crate::plan::sop::Sop;
use std::process::ExitCode;

pub(super) fn sop(path: &str, k: u32) -> ExitCode {
    let file = match read(path, Format::Human) {
        Ok(file) => file,
        Err(code) => return code,
    };
    let sop = match Sop::parse(&file.text) {
        Ok(sop) => sop,
        Err(e) => {
            say!(
                "error: {} is not a TSPLIB sequential ordering problem: {}",
                file.name,
                e.0
            );
            say!(
                "  help: a file with `DIMENSION: n` and an n × n `EDGE_WEIGHT_SECTION` (−1 for “after”)"
            );
            return ExitCode::FAILURE;
        }
    };
    let n = sop.poset.len();
    let started = std::time::Instant::now();
    let limits = Limits {
        threads: crate::reseq::workers(),
        ..Limits::default()
    };
    let found = match best(&sop.poset, &SopCosts::new(&sop), k as usize, &limits) {
        Ok(found) => found,
        Err(t) => {
            say!(
                "error: the states of {} would take {} MB at {} nodes done, more than the {} MB allowed",
                file.name,
                t.bytes >> 20,
                t.level,
                t.limit >> 20
            );
            return ExitCode::FAILURE;
        }
    };
    let took = started.elapsed().as_secs_f64();
    if found.sequences.is_empty() {
        say!("error: {} has no feasible order", file.name);
        return ExitCode::FAILURE;
    }
    let written = to_stdout(|w| {
        for (cost, order) in &found.sequences {
            // TSPLIB numbers the nodes from 1.
            let nodes: Vec<String> = order.iter().map(|x| (x + 1).to_string()).collect();
            writeln!(w, "{cost}  {}", nodes.join(" "))?;
        }
        Ok(())
    });
    say!(
        "{}: {} nodes; the {} cheapest orders, exact ({} states swept, {:.2} s)",
        if sop.name.is_empty() {
            &file.name
        } else {
            &sop.name
        },
        n,
        found.sequences.len(),
        found.stats.states,
        took
    );
    match written {
        Ok(()) => ExitCode::SUCCESS,
        Err(code) => code,
    }
}
