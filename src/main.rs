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
enum Format {
    /// Diagnostics drawn against the source, for people.
    Human,
    /// One JSON array of diagnostics on standard output, for tools.
    Json,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Check { file, format } => check(&file, format),
        Command::Fmt { file, check, write } => fmt(&file, check, write),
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

fn check(path: &str, format: Format) -> ExitCode {
    let file = match read(path, format) {
        Ok(file) => file,
        Err(code) => return code,
    };
    let (model, diags) = asmc::check(&file);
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
            && let Err(e) = asmc::io::write_atomic(Path::new(path), formatted.as_bytes())
        {
            eprintln!("error: cannot write `{path}`: {e}");
            return ExitCode::FAILURE;
        }
        return ExitCode::SUCCESS;
    }
    print!("{formatted}");
    ExitCode::SUCCESS
}
