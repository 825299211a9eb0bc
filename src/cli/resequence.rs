//! `asmc resequence`: the chosen programs written into a directory, whole or not at all.

use super::args::{Format, Rule};
use super::console::{Envelope, load, report, style, to_stdout, unwritten_in};
use crate::diagnostics;
use crate::reseq::{self, Refused, Selection, Stopped};
use num_bigint::BigUint;
use std::io::{IsTerminal, Write};
use std::path::Path;
use std::process::ExitCode;

/// What `asmc resequence` writes.
pub(super) struct Reseq {
    pub count: bool,
    pub limit: Option<u64>,
    pub skip: String,
    pub all: bool,
    pub best: Option<u32>,
    pub order: Option<Rule>,
}

pub(super) fn resequence(
    path: &str,
    output: Option<&Path>,
    format: Format,
    options: Reseq,
) -> ExitCode {
    let (file, (model, scene, plan), warnings) = match load(path, format, |f| {
        crate::planned(f).map(|(m, s, p, w)| ((m, s, p), w))
    }) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let total = plan
        .sequence_count()
        .map_or("uncounted".to_string(), crate::reseq::amount);
    if options.count {
        let Some(count) = plan.sequence_count() else {
            say!("error: the feasible programs are too many to count (see the warning above)");
            return ExitCode::FAILURE;
        };
        return match to_stdout(|w| writeln!(w, "{count}")) {
            Ok(()) => ExitCode::SUCCESS,
            Err(code) => code,
        };
    }
    let Some(dir) = output else {
        say!("error: `-o DIR` is needed to write programs");
        return ExitCode::from(2);
    };
    let mut ast = match crate::syntax::parse(&file.text) {
        Ok(ast) => ast,
        Err(e) => return report(&file, &diagnostics::boxed(e), format),
    };
    // The programs include what the taught one does, from where they are written.
    let from = Path::new(&file.name).parent().unwrap_or(Path::new(""));
    crate::include::rebase(&mut ast, from, Path::new(dir));
    let Ok(skip) = options.skip.parse::<BigUint>() else {
        say!("error: `--skip {}` is not a whole number", options.skip);
        return ExitCode::from(2);
    };
    let selection = Selection {
        limit: options.limit,
        skip,
        all: options.all,
        best: options.best,
        larger_first: options.order == Some(Rule::LargerFirst),
    };
    // The directory is claimed (locked, and checked to be replaceable) before
    // any work; the programs go into it as they come.
    let mut out = match crate::io::OutputDir::create(dir, "resequence") {
        Ok(out) => out,
        Err(e) => return unwritten_in(format, e),
    };
    let interactive = std::io::stderr().is_terminal() && format == Format::Human;
    // The sequences the robot cannot do, for the envelope.
    let undone = std::sync::Mutex::new(Vec::new());
    let reprogrammer = reseq::Reprogrammer::new(&ast, &plan, &model, &scene).in_dir(Path::new(dir));
    let searching = bar(interactive, None);
    if let Some(k) = options.best {
        searching.set_message(format!("finding the {k} fastest of {total} programs"));
        searching.enable_steady_tick(std::time::Duration::from_millis(120));
    }
    let chosen = reseq::choose(&reprogrammer, &selection);
    searching.finish_and_clear();
    let choice = match chosen {
        Ok(choice) => choice,
        Err(refused) => return refuse(refused),
    };
    let method = choice.method.clone();
    // Check, compile and time every chosen program, on every core.
    let compiling = bar(interactive, Some(choice.count));
    let progress = |n: usize| compiling.set_position(n as u64);
    let threads = reseq::workers();
    let run = reseq::write_programs(
        &reprogrammer,
        &plan,
        choice,
        threads,
        &progress,
        &mut out,
        |o, f| {
            // Feasible by the precedences, but not for this robot: reported, skipped.
            let mut source = f.source.clone();
            source.name = format!("sequence {}", o.number);
            if format == Format::Json {
                if let Ok(mut undone) = undone.lock() {
                    undone.extend(diagnostics::to_json(&source, &f.diagnostics));
                }
                return;
            }
            let drawn = diagnostics::render(&source, &f.diagnostics, style());
            let _ = std::io::stderr().write_all(drawn.as_bytes());
        },
    );
    compiling.finish_and_clear();
    let (written, failures) = match run {
        Ok(counts) => counts,
        // A worker that panicked has been reported by the hook; nothing is written.
        Err(Stopped::Panicked) => return ExitCode::from(101),
        Err(Stopped::Taking(e)) => return unwritten_in(format, e),
    };
    if let Err(e) = out.commit() {
        return unwritten_in(format, e);
    }
    if format == Format::Json {
        let mut all = diagnostics::to_json(&file, &warnings);
        all.extend(undone.into_inner().unwrap_or_default());
        let result = serde_json::json!({
            "output": dir.display().to_string(),
            "written": written,
            "feasible": total,
            "undone": failures,
            "method": method,
        });
        if let Err(code) = Envelope::new(failures == 0, all)
            .with("resequence", result)
            .print()
        {
            return code;
        }
        return if failures > 0 {
            ExitCode::from(PARTIAL)
        } else {
            ExitCode::SUCCESS
        };
    }
    say!(
        "{}: {written} of {total} feasible programs written to {}{}",
        file.name,
        dir.display(),
        method.map_or(String::new(), |m| format!(" ({m})"))
    );
    if failures > 0 {
        say!(
            "error: {failures} of the chosen sequences cannot be done by this robot (listed in index.txt); the others are written"
        );
        return ExitCode::from(PARTIAL);
    }
    ExitCode::SUCCESS
}

/// The exit status of a run that wrote some programs, not all it chose: the
/// sequences the robot cannot do are listed in `index.txt`. Distinct from 1
/// (nothing written) so that a script can tell a partial result.
pub(super) const PARTIAL: u8 = 3;

/// A progress bar of `count` programs (a spinner without), on standard
/// error when it is a terminal; nothing otherwise.
fn bar(interactive: bool, count: Option<u64>) -> indicatif::ProgressBar {
    if !interactive {
        return indicatif::ProgressBar::hidden();
    }
    match count {
        Some(n) => {
            let bar = indicatif::ProgressBar::new(n);
            if let Ok(style) = indicatif::ProgressStyle::with_template(
                "  {bar:40} {pos}/{len} programs checked and compiled ({eta} left)",
            ) {
                bar.set_style(style);
            }
            bar
        }
        None => indicatif::ProgressBar::new_spinner(),
    }
}

/// Say why no program is written.
fn refuse(refused: Refused) -> ExitCode {
    match refused {
        Refused::TooMany { total, remaining } => {
            match (total, remaining) {
                (Some(total), Some(remaining)) => say!(
                    "error: the assembly has {} feasible programs; writing {} files would not end soon",
                    crate::reseq::amount(&total),
                    crate::reseq::amount(&remaining)
                ),
                _ => say!(
                    "error: the assembly has too many feasible programs to count; writing them all would not end soon"
                ),
            }
            say!(
                "  help: choose a window with `--limit N` (and `--skip K`), `--best K`, or pass `--all`"
            );
        }
        Refused::TooWide(parts) => say!(
            "error: a piece of {parts} parts is too wide to count, so `--skip` cannot jump to its sequences"
        ),
        Refused::TooLarge(too_many) => {
            match too_many {
                reseq::TooMany::Memory(t) => say!(
                    "error: the assembly states of `--best` would take {} MB at {} parts placed, more than the {} MB allowed",
                    t.bytes >> 20,
                    t.level,
                    t.limit >> 20
                ),
                reseq::TooMany::Downsets(downsets) => say!(
                    "error: `--best` searches every set of parts placed; this program has {}, more than {}",
                    downsets.map_or("too many to count".into(), |d| crate::reseq::amount(&d)),
                    reseq::MAX_DOWNSETS
                ),
                reseq::TooMany::Lowerings(most) => say!(
                    "error: `--best` would lower more than {most} task motions over the assembly states of this program"
                ),
            }
            say!(
                "  help: choose a window with `--limit N` (and `--skip K`) and compare its cycle times in index.txt"
            );
        }
    }
    ExitCode::FAILURE
}
