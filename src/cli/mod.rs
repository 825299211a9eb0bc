//! The command line's layer over the library: each command takes its parsed
//! options, calls the phases and shows what they give — on standard output
//! what was asked for, on standard error the diagnostics and summaries — and
//! returns the exit status. It is the only module that prints; `src/main.rs`
//! parses the arguments and runs [`run`] on a thread with a large stack.

/// A line on standard error. A closed or full standard error is no reason to
/// fail (or to panic, as `eprintln!` would): the line is dropped.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($arg)*);
    }};
}

mod args;
mod check;
mod compile;
mod console;
mod fmt;
mod plan;
mod render;
mod resequence;
mod sop;

pub use args::{Cli, Command, Deny, Dot, Emit, Format, Rule};
use plan::PlanOutput;
use resequence::Reseq;
use std::process::ExitCode;

/// Run a command; its exit status.
pub fn run(cli: Cli) -> ExitCode {
    console::set_command(name(&cli.command), cli.deny == Some(Deny::Warnings));
    match cli.command {
        Command::Check { files, format } => check::check(&files, format),
        Command::Lsp => crate::lsp::run(),
        Command::Completions { shell } => generated(|out| {
            let mut cli = <Cli as clap::CommandFactory>::command();
            clap_complete::generate(shell, &mut cli, "asmc", out);
            Ok(())
        }),
        Command::Man => generated(|out| {
            clap_mangen::Man::new(<Cli as clap::CommandFactory>::command()).render(out)
        }),
        Command::Fmt {
            files,
            check,
            write,
        } => fmt::fmt(&files, check, write),
        Command::Render {
            file,
            output,
            format,
        } => render::render(&file, &output, format),
        Command::Sop { file, best } => sop::sop(&file, best),
        Command::Resequence {
            file,
            output,
            count,
            limit,
            skip,
            all,
            best,
            order,
            format,
        } => resequence::resequence(
            &file,
            output.as_deref(),
            format,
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
            emit: Emit::Steps,
            format,
            ..
        } => compile::steps(&file, output.as_deref(), format),
        Command::Compile {
            file,
            output,
            rate,
            derivatives,
            format,
            ..
        } => compile::compile(&file, output.as_deref(), rate, derivatives, format),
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
        } => plan::plan(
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

/// The command's name, as the JSON envelope gives it.
fn name(command: &Command) -> &'static str {
    match command {
        Command::Check { .. } => "check",
        Command::Plan { .. } => "plan",
        Command::Compile { .. } => "compile",
        Command::Resequence { .. } => "resequence",
        Command::Sop { .. } => "sop",
        Command::Render { .. } => "render",
        Command::Lsp => "lsp",
        Command::Completions { .. } => "completions",
        Command::Man => "man",
        Command::Fmt { .. } => "fmt",
    }
}

/// Text generated from the command line's own definition, on standard output.
fn generated(write: impl FnOnce(&mut dyn std::io::Write) -> std::io::Result<()>) -> ExitCode {
    match console::to_stdout(write) {
        Ok(()) => ExitCode::SUCCESS,
        Err(code) => code,
    }
}

/// Report a panic as an internal error (asmc::E9999) instead of a backtrace.
pub fn report_panics() {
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
}
