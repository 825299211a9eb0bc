//! `asmc`, the command line: a thin layer over the library.

use asmc::diagnostics::{self, BoxedDiagnostic, SourceFile, Style};
use clap::{Parser, Subcommand, ValueEnum};
use std::io::{IsTerminal, Write};
use std::path::Path;
use std::process::ExitCode;

/// A line on standard error. A closed or full standard error is no reason to
/// fail (or to panic, as `eprintln!` would): the line is dropped.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($arg)*);
    }};
}

/// A compiler for robotic assembly programs.
///
/// A `.asm` file declares parts (CSG solids), a workcell (table, robot arm,
/// gripper, stock poses) and a program of assembly tasks refined into
/// elementary robot operations. `asmc` checks it and prints it canonically.
#[derive(Parser)]
#[command(name = "asmc", version, about, long_about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Check a program and report every problem found.
    ///
    /// Exits 0 when the file is clean, 1 when it has errors.
    Check {
        /// The `.asm` file, or `-` for standard input.
        file: String,
        /// How to print diagnostics.
        #[arg(long, value_enum, default_value_t = Format::Human)]
        format: Format,
    },
    /// Plan the assembly: precedence matrices, constraint graph, feasible sequences.
    ///
    /// Prints the intersection matrix IM and the precedence constraint matrix
    /// CM in the thesis' layout, the constraint graph's edges, the number of
    /// geometric checks and the exact number of feasible sequences.
    Plan {
        /// The `.asm` file, or `-` for standard input.
        file: String,
        /// How to print the plan.
        #[arg(long, value_enum, default_value_t = Format::Human)]
        format: Format,
        /// List the feasible sequences, `SeqNo : N Table => …`, in the order of
        /// the thesis' Appendix A (sequence 1 is the taught order).
        #[arg(long)]
        sequences: bool,
        /// With `--sequences`: print at most N.
        #[arg(long, value_name = "N", requires = "sequences")]
        limit: Option<u64>,
        /// With `--sequences`: start after the first K (no walk over them).
        #[arg(long, value_name = "K", requires = "sequences", default_value = "0")]
        skip: String,
        /// With `--sequences`: print them all, however many.
        #[arg(long, requires = "sequences", conflicts_with = "limit")]
        all: bool,
        /// Show the cells of IM and CM however many parts there are (by
        /// default only up to 40 parts; above, their size).
        #[arg(long)]
        matrices: bool,
        /// Draw the feasible assembly tree (cut after `--tree-nodes` nodes).
        #[arg(long)]
        tree: bool,
        /// The most nodes of the tree to draw (at most 100 000).
        #[arg(long, value_name = "N", default_value_t = 500, value_parser = clap::value_parser!(u32).range(1..=100_000))]
        tree_nodes: u32,
        /// Print a Graphviz DOT graph instead: the constraint graph or the assembly tree.
        #[arg(long, value_enum)]
        dot: Option<Dot>,
    },
    /// Compile a program to joint trajectories.
    ///
    /// Lowers every operation to Cartesian waypoints, solves the inverse
    /// kinematics, times each segment rest to rest (all joints synchronized,
    /// time-optimal under their limits) and samples the motion at `--rate`.
    /// Writes CSV or ROS `trajectory_msgs/JointTrajectory` JSON, by the output's
    /// extension; prints the cycle time of each task on standard error.
    Compile {
        /// The `.asm` file, or `-` for standard input.
        file: String,
        /// The output file: `.csv` or `.json` (written atomically).
        #[arg(short, long, value_name = "FILE")]
        output: Option<std::path::PathBuf>,
        /// The sampling rate, in samples per second.
        #[arg(long, value_name = "HZ", default_value_t = 100.0)]
        rate: f64,
        /// Add each joint's velocity and acceleration to the CSV.
        #[arg(long)]
        derivatives: bool,
    },
    /// Write every feasible alternative program, re-ordered, in the same language.
    ///
    /// One complete program per feasible sequence, in the order of the
    /// thesis' Appendix A (sequence 1 is the taught order), each checked and
    /// compiled, headed by its sequence number, its order and its cycle time;
    /// plus `index.txt`. The directory is written whole or not at all.
    Resequence {
        /// The taught `.asm` program, or `-` for standard input.
        file: String,
        /// The directory to write (replaced as a whole when complete).
        #[arg(short, long, value_name = "DIR", required_unless_present = "count")]
        output: Option<std::path::PathBuf>,
        /// Print only the exact number of feasible programs.
        #[arg(long)]
        count: bool,
        /// Write at most N programs.
        #[arg(long, value_name = "N")]
        limit: Option<u64>,
        /// Start after the first K sequences.
        #[arg(long, value_name = "K", default_value = "0")]
        skip: String,
        /// Write them all, however many.
        #[arg(long, conflicts_with = "limit")]
        all: bool,
        /// Write the K programs with the least cycle time.
        #[arg(long, value_name = "K", value_parser = clap::value_parser!(u32).range(1..), conflicts_with_all = ["order", "limit", "skip", "all"])]
        best: Option<u32>,
        /// Write the one program a rule chooses: `larger-first` (thesis §6.2.4).
        #[arg(long, value_enum, conflicts_with_all = ["limit", "skip", "all"])]
        order: Option<Rule>,
    },
    /// Draw pictures of a program into a directory.
    ///
    /// Writes the constraint graph (`cg.dot`, `cg.svg`), the feasible assembly
    /// tree (`tree.dot`, `tree.svg`), the workcell seen from above with the
    /// overlapping footprints (`topview.svg`) and each joint's motion against
    /// time (`joints.svg`). The directory is written whole or not at all.
    Render {
        /// The `.asm` file, or `-` for standard input.
        file: String,
        /// The directory to write (replaced as a whole when complete).
        #[arg(short, long, value_name = "DIR")]
        output: std::path::PathBuf,
    },
    /// Print a program in canonical form.
    ///
    /// Without options, prints the canonical form on standard output.
    Fmt {
        /// The `.asm` file, or `-` for standard input.
        file: String,
        /// Exit 1 if the file is not in canonical form; print nothing else.
        #[arg(long, conflicts_with = "write")]
        check: bool,
        /// Rewrite the file in place (atomically).
        #[arg(long)]
        write: bool,
    },
}

#[derive(Clone, Copy, PartialEq, ValueEnum)]
enum Rule {
    /// Larger parts first (by volume), ties by the taught order.
    LargerFirst,
}

#[derive(Clone, Copy, PartialEq, ValueEnum)]
enum Dot {
    /// The constraint graph CG.
    Graph,
    /// The feasible assembly tree.
    Tree,
}

#[derive(Clone, Copy, PartialEq, ValueEnum)]
enum Format {
    /// Diagnostics drawn against the source, for people.
    Human,
    /// JSON on standard output, for tools: the diagnostics (`check`), the plan (`plan`).
    Json,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    // The phases recurse over nested CSG and long operator chains: a large
    // stack, and a panic turned into a report instead of a backtrace.
    std::panic::set_hook(Box::new(|info| {
        let location = info
            .location()
            .map_or(String::new(), |l| format!(" at {}:{}", l.file(), l.line()));
        let message = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown cause".into());
        say!("asmc::E9999\n\n  × internal error: {message}{location}");
        say!(
            "  help: this is a bug in asmc, not in your program; please report it with the file that caused it"
        );
    }));
    let worker = std::thread::Builder::new()
        .stack_size(512 << 20)
        .spawn(move || run(cli.command));
    match worker.map(|w| w.join()) {
        Ok(Ok(code)) => code,
        _ => ExitCode::from(101),
    }
}

fn run(command: Command) -> ExitCode {
    match command {
        Command::Check { file, format } => check(&file, format),
        Command::Fmt { file, check, write } => fmt(&file, check, write),
        Command::Render { file, output } => render(&file, &output),
        Command::Resequence {
            file,
            output,
            count,
            limit,
            skip,
            all,
            best,
            order,
        } => resequence(
            &file,
            output.as_deref(),
            Reseq {
                count,
                limit,
                skip,
                all,
                best,
                order,
            },
        ),
        Command::Compile {
            file,
            output,
            rate,
            derivatives,
        } => compile(&file, output.as_deref(), rate, derivatives),
        Command::Plan {
            file,
            format,
            sequences,
            limit,
            skip,
            all,
            matrices,
            tree,
            tree_nodes,
            dot,
        } => plan(
            &file,
            format,
            PlanOutput {
                sequences,
                limit,
                skip,
                all,
                matrices,
                tree,
                tree_nodes,
                dot,
            },
        ),
    }
}

fn style() -> Style {
    let color = std::io::stderr().is_terminal() && std::env::var_os("NO_COLOR").is_none();
    Style {
        color,
        ..Style::default()
    }
}

/// The exit status of a command whose reader stopped early (`| head`): that
/// of a process ended by SIGPIPE, as the shell reports it; nothing is printed.
const BROKEN_PIPE: u8 = 141;

/// Write to standard output through a buffer. A reader that stops early ends
/// the command quietly; any other failure (a full disk) is reported.
fn to_stdout(
    write: impl FnOnce(&mut dyn std::io::Write) -> std::io::Result<()>,
) -> Result<(), ExitCode> {
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    write(&mut out)
        .and_then(|()| std::io::Write::flush(&mut out))
        .map_err(|e| output_failed("standard output", &e))
}

/// The exit code for an output that could not be written, reported.
fn output_failed(what: &str, e: &std::io::Error) -> ExitCode {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        return ExitCode::from(BROKEN_PIPE);
    }
    unwritten(asmc::io::WriteError::Unwritable {
        path: what.to_string(),
        reason: e.to_string(),
    })
}

/// Read the source, or report why it cannot be read.
fn read(path: &str, format: Format) -> Result<SourceFile, ExitCode> {
    asmc::io::read_source(path).map_err(|(file, err)| report(&file, &[Box::new(err)], format))
}

/// Read the source and run a phase on it; its errors are shown and end the
/// command, its warnings are shown and it goes on.
fn load<T>(
    path: &str,
    format: Format,
    phase: impl FnOnce(&SourceFile) -> Result<(T, Vec<BoxedDiagnostic>), Vec<BoxedDiagnostic>>,
) -> Result<(SourceFile, T), ExitCode> {
    let file = read(path, format)?;
    match phase(&file) {
        Ok((value, warnings)) => {
            if !warnings.is_empty() {
                report(&file, &warnings, Format::Human);
            }
            Ok((file, value))
        }
        Err(diags) => Err(report(&file, &diags, format)),
    }
}

/// Show diagnostics and return the exit code they call for.
fn report(file: &SourceFile, diags: &[BoxedDiagnostic], format: Format) -> ExitCode {
    match format {
        Format::Json => {
            let json = diagnostics::to_json(file, diags);
            let text = serde_json::to_string_pretty(&json).unwrap_or_else(|_| "[]".into());
            if let Err(code) = to_stdout(|w| writeln!(w, "{text}")) {
                return code;
            }
        }
        Format::Human if !diags.is_empty() => {
            let _ = std::io::Write::write_all(
                &mut std::io::stderr(),
                diagnostics::render(file, diags, style()).as_bytes(),
            );
            say!("{}", diagnostics::summary(file, diags));
        }
        Format::Human => {}
    }
    if diagnostics::has_errors(diags) {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}

/// Show why an output was not written, as a diagnostic without a source, and fail.
fn unwritten(e: asmc::io::WriteError) -> ExitCode {
    let none = SourceFile::new("", "");
    let _ =
        std::io::stderr().write_all(diagnostics::render(&none, &[Box::new(e)], style()).as_bytes());
    ExitCode::FAILURE
}

fn check(path: &str, format: Format) -> ExitCode {
    let file = match read(path, format) {
        Ok(file) => file,
        Err(code) => return code,
    };
    let checked = asmc::check(&file);
    let (model, diags) = (checked.model, checked.diagnostics);
    let code = report(&file, &diags, format);
    if format == Format::Human && !diagnostics::has_errors(&diags) {
        match model {
            Some(m) => say!(
                "{}: ok ({}, {}, robot {} with {})",
                file.name,
                diagnostics::plural(m.parts.len(), "part"),
                diagnostics::plural(m.program.tasks.len(), "task"),
                m.robot.name,
                diagnostics::plural(m.robot.joints.len(), "joint")
            ),
            None => say!("{}: ok (no program)", file.name),
        }
    }
    code
}

fn fmt(path: &str, check: bool, write: bool) -> ExitCode {
    let file = match read(path, Format::Human) {
        Ok(file) => file,
        Err(code) => return code,
    };
    let formatted = match asmc::format(&file) {
        Ok(text) => text,
        Err(diags) => return report(&file, &diags, Format::Human),
    };
    if check {
        if formatted == file.text {
            return ExitCode::SUCCESS;
        }
        say!(
            "{} is not in canonical form; run `asmc fmt --write {path}`",
            file.name
        );
        return ExitCode::FAILURE;
    }
    if write {
        if path == "-" {
            say!("error: `--write` needs a file, not standard input");
            return ExitCode::FAILURE;
        }
        if formatted != file.text
            && let Err(e) = asmc::io::rewrite_source(Path::new(path), &file.text, &formatted)
        {
            return unwritten(e);
        }
        return ExitCode::SUCCESS;
    }
    match to_stdout(|w| w.write_all(formatted.as_bytes())) {
        Ok(()) => ExitCode::SUCCESS,
        Err(code) => code,
    }
}

/// What `asmc plan` prints besides the report.
struct PlanOutput {
    sequences: bool,
    limit: Option<u64>,
    skip: String,
    all: bool,
    matrices: bool,
    tree: bool,
    tree_nodes: u32,
    dot: Option<Dot>,
}

/// More sequences than this are listed only with `--limit` or `--all`.
const SEQUENCE_GUARD: u64 = 1_000_000;

fn plan(path: &str, format: Format, out: PlanOutput) -> ExitCode {
    use asmc::plan::{enumerate::Walker, graph, report};
    use num_bigint::BigUint;

    let (_, (_, plan)) = match load(path, format, |f| asmc::plan(f).map(|(m, p, w)| ((m, p), w))) {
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
            let mut number = skip + 1u32;
            let mut printed = 0u64;
            while out.limit.is_none_or(|l| printed < l) {
                let Some(order) = walk.next_sequence() else {
                    break;
                };
                writeln!(
                    w,
                    "{}",
                    report::sequence_line(&plan, &number.to_string(), order)
                )?;
                number += 1u32;
                printed += 1;
            }
            return Ok(());
        }
        match format {
            Format::Json => {
                // Streamed: `--matrices` on 10⁵ parts is 10¹⁰ cells.
                serde_json::to_writer_pretty(&mut *w, &report::json(&plan, out.matrices))?;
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

fn compile(path: &str, output: Option<&Path>, rate: f64, derivatives: bool) -> ExitCode {
    if !(rate.is_finite() && rate > 0.0 && rate <= 100_000.0) {
        say!(
            "error: `--rate {rate}` must be a positive number of samples per second, at most 100000"
        );
        return ExitCode::from(2);
    }
    let json = match output.and_then(|o| o.extension()).and_then(|e| e.to_str()) {
        Some("json") => true,
        Some("csv") | None => false,
        Some(other) => {
            say!("error: the output must end in `.csv` or `.json`, not `.{other}`");
            return ExitCode::from(2);
        }
    };
    let (file, (model, trajectory)) = match load(path, Format::Human, |f| {
        asmc::compile(f).map(|(m, t, w)| ((m, t), w))
    }) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    // The samples are bounded before any is computed, then streamed.
    let count = match trajectory.samples_within_limit(rate, model.program.head) {
        Ok(count) => count,
        Err(e) => return report(&file, &diagnostics::boxed(vec![*e]), Format::Human),
    };
    let write = |w: &mut dyn Write| {
        let samples = trajectory.samples(rate);
        if json {
            asmc::emit::trajectory::write_ros(w, &trajectory, samples)
        } else {
            asmc::emit::trajectory::write_csv(w, &trajectory, samples, derivatives)
        }
    };
    match output {
        Some(out) => {
            if let Err(e) = asmc::io::write_atomic_with(out, write) {
                return unwritten(e);
            }
        }
        None => {
            if let Err(code) = to_stdout(write) {
                return code;
            }
        }
    }
    for (task, seconds) in trajectory.task_times() {
        say!("{task:>12}  {seconds:8.3} s");
    }
    say!(
        "{:>12}  {:8.3} s  ({count} samples at {rate} Hz)",
        "cycle",
        trajectory.duration(),
    );
    ExitCode::SUCCESS
}

/// What `asmc resequence` writes.
struct Reseq {
    count: bool,
    limit: Option<u64>,
    skip: String,
    all: bool,
    best: Option<u32>,
    order: Option<Rule>,
}

fn resequence(path: &str, output: Option<&Path>, options: Reseq) -> ExitCode {
    use asmc::reseq::{Refused, Selection, Stopped};
    use num_bigint::BigUint;

    let (file, (model, plan)) = match load(path, Format::Human, |f| {
        asmc::plan(f).map(|(m, p, w)| ((m, p), w))
    }) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let total = plan
        .sequence_count()
        .map_or("uncounted".to_string(), |c| c.to_string());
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
    let ast = match asmc::syntax::parse(&file.text) {
        Ok(ast) => ast,
        Err(e) => return report(&file, &diagnostics::boxed(e), Format::Human),
    };
    let Ok(skip) = options.skip.parse::<BigUint>() else {
        say!("error: `--skip {}` is not a whole number", options.skip);
        return ExitCode::from(2);
    };
    let volumes: Vec<f64> = model
        .parts
        .iter()
        .map(|p| asmc::geom::build::stack(&p.solid).map_or(0.0, |s| s.volume()))
        .collect();
    let selection = Selection {
        limit: options.limit,
        skip,
        all: options.all,
        best: options.best,
        larger_first: options.order == Some(Rule::LargerFirst),
    };
    let choice = match asmc::reseq::choose(&plan, &volumes, &selection) {
        Ok(choice) => choice,
        Err(Refused::TooMany { total, remaining }) => {
            match (total, remaining) {
                (Some(total), Some(remaining)) => say!(
                    "error: the assembly has {total} feasible programs; writing {remaining} files would not end soon"
                ),
                _ => say!(
                    "error: the assembly has too many feasible programs to count; writing them all would not end soon"
                ),
            }
            say!(
                "  help: choose a window with `--limit N` (and `--skip K`), `--best K`, or pass `--all`"
            );
            return ExitCode::FAILURE;
        }
        Err(Refused::TooWide(parts)) => {
            say!(
                "error: a piece of {parts} parts is too wide to count, so `--skip` cannot jump to its sequences"
            );
            return ExitCode::FAILURE;
        }
    };
    let method = choice.method.clone();
    let names = ProgramNames::new(plan.sequence_count(), choice.count);
    // Check, compile and time every chosen program, on every core.
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let interactive = std::io::stderr().is_terminal();
    let progress = |n: usize| {
        if interactive && n.is_multiple_of(10) {
            let _ = write!(std::io::stderr(), "\r  {n} programs checked and compiled");
        }
    };
    // The directory is claimed (locked, and checked to be replaceable) before
    // any work; the programs go into it as they come.
    let mut out = match asmc::io::OutputDir::create(dir, "resequence") {
        Ok(out) => out,
        Err(e) => return unwritten(e),
    };
    let mut written = 0usize;
    let mut index = method
        .as_ref()
        .map_or(String::new(), |m| format!("# {m}\n"));
    let mut failed = String::new();
    let run = asmc::reseq::compile_all(&ast, &plan, choice, threads, &progress, |outcome| {
        let number = &outcome.number;
        match outcome.result {
            Ok(p) => {
                let order_line = p.text.lines().next().unwrap_or("");
                let order_line = order_line.trim_start_matches("// ");
                index.push_str(&format!("{order_line}   {:.3} s\n", p.cycle));
                out.add(&names.name(number, written), p.text.as_bytes())?;
                written += 1;
            }
            Err(failure) => {
                // Feasible by the precedences, but not for this robot: reported, skipped.
                let source = SourceFile::new(format!("sequence {number}"), failure.text);
                let _ = std::io::stderr().write_all(
                    diagnostics::render(&source, &failure.diagnostics, style()).as_bytes(),
                );
                let why = failure
                    .diagnostics
                    .first()
                    .map_or(String::new(), |d| d.to_string());
                failed.push_str(&format!(
                    "SeqNo : {number} {}   not compiled: {why}\n",
                    plan.sequence_text(&outcome.order)
                ));
            }
        }
        Ok(())
    });
    if interactive {
        say!();
    }
    match run {
        Ok(()) => {}
        // A worker that panicked has been reported by the hook; nothing is written.
        Err(Stopped::Panicked) => return ExitCode::from(101),
        Err(Stopped::Taking(e)) => return unwritten(e),
    }
    index.push_str(&failed);
    if let Err(e) = out
        .add("index.txt", index.as_bytes())
        .and_then(|()| out.commit())
    {
        return unwritten(e);
    }
    say!(
        "{}: {written} of {total} feasible programs written to {}{}",
        file.name,
        dir.display(),
        method.map_or(String::new(), |m| format!(" ({m})"))
    );
    ExitCode::SUCCESS
}

/// The file names of the programs: `seq-` and the SeqNo, zero-padded to the
/// digits of the number of sequences (at least four), while that is at most
/// 40 digits; beyond, `prog-` and the place of the program in this run (a
/// SeqNo of hundreds of digits makes no file name). The header and the index
/// always carry the full SeqNo.
struct ProgramNames {
    by_number: bool,
    width: usize,
}

impl ProgramNames {
    const MOST_DIGITS: usize = 40;

    fn new(total: Option<&num_bigint::BigUint>, count: u64) -> ProgramNames {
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
    fn name(&self, number: &num_bigint::BigUint, place: usize) -> String {
        let width = self.width;
        if self.by_number {
            format!("seq-{number:0>width$}.asm")
        } else {
            format!("prog-{:0>width$}.asm", place + 1)
        }
    }
}

fn render(path: &str, dir: &Path) -> ExitCode {
    let (file, compiled) = match load(path, Format::Human, asmc::plan_and_compile) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let asmc::Compiled {
        model,
        scene,
        plan,
        trajectory,
    } = compiled;
    let mut files: Vec<(String, Vec<u8>)> =
        asmc::emit::render::render(&model, &plan, &trajectory, &scene)
            .into_iter()
            .map(|(name, text)| (name, text.into_bytes()))
            .collect();
    files.push((
        "scene.glb".into(),
        asmc::emit::gltf::glb(&model, &scene, &trajectory, 25.0),
    ));
    // Replaces only a directory of earlier pictures (its manifest says so).
    if let Err(e) = asmc::io::write_dir_atomic(dir, &files, "render") {
        return unwritten(e);
    }
    let names: Vec<&str> = files.iter().map(|(name, _)| name.as_str()).collect();
    say!(
        "{}: {} written to {}",
        file.name,
        names.join(", "),
        dir.display()
    );
    ExitCode::SUCCESS
}
