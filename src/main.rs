//! `asmc`, the command line: a thin layer over the library.

use asmc::diagnostics::{self, BoxedDiagnostic, SourceFile, Style};
use clap::{Parser, Subcommand, ValueEnum};
use std::io::IsTerminal;
use std::path::Path;
use std::process::ExitCode;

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
        /// Draw the feasible assembly tree (cut after `--tree-nodes` nodes).
        #[arg(long)]
        tree: bool,
        /// The most nodes of the tree to draw.
        #[arg(long, value_name = "N", default_value_t = 500)]
        tree_nodes: usize,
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
        eprintln!("asmc::E9999\n\n  × internal error: {message}{location}");
        eprintln!(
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
            println!(
                "{}",
                serde_json::to_string_pretty(&json).unwrap_or_else(|_| "[]".into())
            );
        }
        Format::Human if !diags.is_empty() => {
            eprint!("{}", diagnostics::render(file, diags, style()));
            eprintln!("{}", diagnostics::summary(file, diags));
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
    eprint!("{}", diagnostics::render(&none, &[Box::new(e)], style()));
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
            Some(m) => eprintln!(
                "{}: ok ({}, {}, robot {} with {})",
                file.name,
                diagnostics::plural(m.parts.len(), "part"),
                diagnostics::plural(m.program.tasks.len(), "task"),
                m.robot.name,
                diagnostics::plural(m.robot.joints.len(), "joint")
            ),
            None => eprintln!("{}: ok (no program)", file.name),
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
        eprintln!(
            "{} is not in canonical form; run `asmc fmt --write {path}`",
            file.name
        );
        return ExitCode::FAILURE;
    }
    if write {
        if path == "-" {
            eprintln!("error: `--write` needs a file, not standard input");
            return ExitCode::FAILURE;
        }
        if formatted != file.text
            && let Err(e) = asmc::io::rewrite_source(Path::new(path), &file.text, &formatted)
        {
            return unwritten(e);
        }
        return ExitCode::SUCCESS;
    }
    print!("{formatted}");
    ExitCode::SUCCESS
}

/// What `asmc plan` prints besides the report.
struct PlanOutput {
    sequences: bool,
    limit: Option<u64>,
    skip: String,
    all: bool,
    tree: bool,
    tree_nodes: usize,
    dot: Option<Dot>,
}

/// More sequences than this are listed only with `--limit` or `--all`.
const SEQUENCE_GUARD: u64 = 1_000_000;

fn plan(path: &str, format: Format, out: PlanOutput) -> ExitCode {
    use asmc::plan::{enumerate::Walker, graph, report};
    use num_bigint::BigUint;
    use std::io::Write;

    let (_, (_, plan)) = match load(path, format, |f| asmc::plan(f).map(|(m, p, w)| ((m, p), w))) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let skip: BigUint = match out.skip.parse() {
        Ok(k) => k,
        Err(_) => {
            eprintln!("error: `--skip {}` is not a whole number", out.skip);
            return ExitCode::from(2);
        }
    };
    let stdout = std::io::stdout();
    let mut w = std::io::BufWriter::new(stdout.lock());
    let result = (|| -> std::io::Result<ExitCode> {
        if let Some(dot) = out.dot {
            let text = match dot {
                Dot::Graph => graph::constraint_graph_dot(&plan),
                Dot::Tree => graph::assembly_tree_dot(&plan, out.tree_nodes),
            };
            w.write_all(text.as_bytes())?;
            return Ok(ExitCode::SUCCESS);
        }
        if out.sequences {
            let total = &plan.counts.sequences;
            let remaining = if &skip < total {
                total - &skip
            } else {
                BigUint::ZERO
            };
            if out.limit.is_none() && !out.all && remaining > BigUint::from(SEQUENCE_GUARD) {
                eprintln!(
                    "error: the assembly has {total} feasible sequences; listing {remaining} of them would not end soon"
                );
                eprintln!(
                    "  help: choose a window with `--limit N` (and `--skip K`), or pass `--all`"
                );
                return Ok(ExitCode::FAILURE);
            }
            let mut walk = Walker::starting_at(&plan.poset, &skip);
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
            return Ok(ExitCode::SUCCESS);
        }
        match format {
            Format::Json => {
                let json = serde_json::to_string_pretty(&report::json(&plan)).unwrap_or_default();
                writeln!(w, "{json}")?;
            }
            Format::Human => {
                w.write_all(report::text(&plan).as_bytes())?;
                if out.tree {
                    writeln!(w)?;
                    w.write_all(graph::assembly_tree_text(&plan, out.tree_nodes).as_bytes())?;
                }
            }
        }
        Ok(ExitCode::SUCCESS)
    })();
    match result.and_then(|code| w.flush().map(|_| code)) {
        Ok(code) => code,
        // A reader that stops early (`| head`) is not an error.
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: cannot write the output: {e}");
            ExitCode::FAILURE
        }
    }
}

fn compile(path: &str, output: Option<&Path>, rate: f64, derivatives: bool) -> ExitCode {
    if !(rate.is_finite() && rate > 0.0 && rate <= 100_000.0) {
        eprintln!(
            "error: `--rate {rate}` must be a positive number of samples per second, at most 100000"
        );
        return ExitCode::from(2);
    }
    let json = match output.and_then(|o| o.extension()).and_then(|e| e.to_str()) {
        Some("json") => true,
        Some("csv") | None => false,
        Some(other) => {
            eprintln!("error: the output must end in `.csv` or `.json`, not `.{other}`");
            return ExitCode::from(2);
        }
    };
    let (_, trajectory) = match load(path, Format::Human, |f| {
        asmc::compile(f).map(|(_, t, w)| (t, w))
    }) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let samples = trajectory.sample(rate);
    let text = if json {
        let ros = asmc::emit::trajectory::ros(&trajectory, &samples);
        serde_json::to_string(&ros).unwrap_or_default() + "\n"
    } else {
        asmc::emit::trajectory::csv(&trajectory, &samples, derivatives)
    };
    match output {
        Some(out) => {
            if let Err(e) = asmc::io::write_atomic(out, text.as_bytes()) {
                return unwritten(e);
            }
        }
        None => print!("{text}"),
    }
    for (task, seconds) in trajectory.task_times() {
        eprintln!("{task:>12}  {seconds:8.3} s");
    }
    eprintln!(
        "{:>12}  {:8.3} s  ({} samples at {rate} Hz)",
        "cycle",
        trajectory.duration(),
        samples.len()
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

/// More programs than this are written only with `--limit` or `--all`.
const PROGRAM_GUARD: u64 = 10_000;

fn resequence(path: &str, output: Option<&Path>, options: Reseq) -> ExitCode {
    use asmc::plan::enumerate::{Walker, rank};
    use num_bigint::BigUint;

    let (file, (model, plan)) = match load(path, Format::Human, |f| {
        asmc::plan(f).map(|(m, p, w)| ((m, p), w))
    }) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let total = plan.counts.sequences.clone();
    if options.count {
        println!("{total}");
        return ExitCode::SUCCESS;
    }
    let Some(dir) = output else {
        eprintln!("error: `-o DIR` is needed to write programs");
        return ExitCode::from(2);
    };
    let ast = match asmc::syntax::parse(&file.text) {
        Ok(ast) => ast,
        Err(e) => return report(&file, &diagnostics::boxed(e), Format::Human),
    };
    let skip: BigUint = match options.skip.parse() {
        Ok(k) => k,
        Err(_) => {
            eprintln!("error: `--skip {}` is not a whole number", options.skip);
            return ExitCode::from(2);
        }
    };
    // The sequences to write: (SeqNo, order).
    let mut chosen: Vec<(BigUint, Vec<usize>)> = Vec::new();
    let mut method = String::new();
    if let Some(Rule::LargerFirst) = options.order {
        let volumes: Vec<f64> = model
            .parts
            .iter()
            .map(|p| asmc::geom::build::stack(&p.solid).map_or(0.0, |s| s.volume()))
            .collect();
        let order = asmc::reseq::larger_first(&plan, &volumes);
        let number = rank::<u128>(&plan.poset, &order).map_or(BigUint::ZERO, |r| r + 1u32);
        chosen.push((number, order));
        method = "larger parts first (by volume), ties by the taught order".into();
    } else {
        let remaining = if skip < total {
            &total - &skip
        } else {
            BigUint::ZERO
        };
        let exhaustive = options.best.is_some() && remaining <= BigUint::from(PROGRAM_GUARD);
        if options.best.is_none()
            && options.limit.is_none()
            && !options.all
            && remaining > BigUint::from(PROGRAM_GUARD)
        {
            eprintln!(
                "error: the assembly has {total} feasible programs; writing {remaining} files would not end soon"
            );
            eprintln!(
                "  help: choose a window with `--limit N` (and `--skip K`), `--best K`, or pass `--all`"
            );
            return ExitCode::FAILURE;
        }
        let limit = match (options.best, options.limit) {
            (Some(_), _) => PROGRAM_GUARD,
            (None, Some(l)) => l,
            (None, None) => u64::MAX,
        };
        let mut walk = Walker::starting_at(&plan.poset, &skip);
        let mut number = skip + 1u32;
        while (chosen.len() as u64) < limit {
            let Some(order) = walk.next_sequence() else {
                break;
            };
            chosen.push((number.clone(), order.to_vec()));
            number += 1u32;
        }
        if options.best.is_some() {
            method = if exhaustive {
                "exact: every feasible program compiled and timed".into()
            } else {
                format!(
                    "heuristic: the best of the first {PROGRAM_GUARD} programs in sequence order"
                )
            };
        }
    }
    // Check, compile and time every chosen program, two at a time per core.
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .max(1);
    let progress = std::io::stderr().is_terminal() && chosen.len() > 20;
    let done = std::sync::atomic::AtomicUsize::new(0);
    let how_many = chosen.len();
    let joined: Vec<std::thread::Result<Vec<_>>> = {
        let chunk = chosen.len().div_ceil(threads).max(1);
        std::thread::scope(|scope| {
            let handles: Vec<_> = chosen
                .chunks(chunk)
                .map(|part| {
                    let (ast, plan, done) = (&ast, &plan, &done);
                    scope.spawn(move || {
                        part.iter()
                            .map(|(number, order)| {
                                let r = asmc::reseq::program(ast, plan, order, &number.to_string());
                                let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                                if progress && n % 10 == 0 {
                                    eprint!("\r  {n} / {how_many} programs checked and compiled");
                                }
                                r
                            })
                            .collect::<Vec<_>>()
                    })
                })
                .collect();
            handles.into_iter().map(|h| h.join()).collect()
        })
    };
    if progress {
        eprintln!();
    }
    // A worker that panicked has been reported by the hook; nothing is written.
    let Ok(results) = joined.into_iter().collect::<Result<Vec<Vec<_>>, _>>() else {
        return ExitCode::from(101);
    };
    let mut programs = Vec::with_capacity(chosen.len());
    let mut failed: Vec<(BigUint, String)> = Vec::new();
    for ((number, order), result) in chosen.iter().zip(results.into_iter().flatten()) {
        match result {
            Ok(p) => programs.push((number.clone(), p)),
            Err(failure) => {
                // Feasible by the precedences, but not for this robot: reported, skipped.
                let source = SourceFile::new(format!("sequence {number}"), failure.text);
                eprint!(
                    "{}",
                    diagnostics::render(&source, &failure.diagnostics, style())
                );
                let why = failure
                    .diagnostics
                    .first()
                    .map_or(String::new(), |d| d.to_string());
                failed.push((
                    number.clone(),
                    format!(
                        "SeqNo : {number} {}   not compiled: {why}",
                        plan.sequence_text(order)
                    ),
                ));
            }
        }
    }
    if let Some(k) = options.best {
        programs.sort_by(|a, b| a.1.cycle.total_cmp(&b.1.cycle).then(a.0.cmp(&b.0)));
        programs.truncate(k as usize);
    }
    let width = total.to_string().len().max(4);
    let mut index = String::new();
    if !method.is_empty() {
        index.push_str(&format!("# {method}\n"));
    }
    let mut files: Vec<(String, String)> = Vec::new();
    for (number, p) in &programs {
        let name = format!("seq-{number:0>width$}.asm");
        let order_line = p
            .text
            .lines()
            .next()
            .unwrap_or("")
            .trim_start_matches("// ");
        index.push_str(&format!("{order_line}   {:.3} s\n", p.cycle));
        files.push((name, p.text.clone()));
    }
    for (_, line) in &failed {
        index.push_str(line);
        index.push('\n');
    }
    files.push(("index.txt".into(), index));
    // Replaces only a directory of earlier programs (its manifest says so).
    if let Err(e) = asmc::io::write_dir_atomic(dir, &files, "resequence") {
        return unwritten(e);
    }
    eprintln!(
        "{}: {} of {total} feasible programs written to {}{}",
        file.name,
        programs.len(),
        dir.display(),
        if method.is_empty() {
            String::new()
        } else {
            format!(" ({method})")
        }
    );
    ExitCode::SUCCESS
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
    eprintln!(
        "{}: {} written to {}",
        file.name,
        names.join(", "),
        dir.display()
    );
    ExitCode::SUCCESS
}
