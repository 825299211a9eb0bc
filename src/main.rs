//! `asmc`, the command line: a thin layer over the library. The arguments are
//! parsed here; each command's work is in `asmc::cli`, which calls the phases
//! and prints what they give.

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = asmc::cli::Cli::parse();
    // The phases recurse over nested CSG and long operator chains: a large
    // stack, and a panic turned into a report instead of a backtrace.
    asmc::cli::report_panics();
    let worker = std::thread::Builder::new()
        .stack_size(512 << 20)
        .spawn(move || asmc::cli::run(cli));
    match worker.map(|w| w.join()) {
        Ok(Ok(code)) => code,
        _ => ExitCode::from(101),
    }
}
