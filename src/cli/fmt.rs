//! `asmc fmt`: the canonical form, printed, checked or written back; with
//! `--check` or `--write`, of any number of files and directories.

use super::args::Format;
use super::console::{read, report, to_stdout, unwritten};
use std::path::Path;
use std::process::ExitCode;

pub(super) fn fmt(paths: &[String], check: bool, write: bool) -> ExitCode {
    if !check && !write {
        return match paths {
            [one] => print(one),
            _ => {
                say!("error: printing takes one file; give `--check` or `--write` for several");
                ExitCode::from(2)
            }
        };
    }
    let files = match super::check::expand(paths, false) {
        Ok(files) => files,
        Err(message) => {
            say!("error: {message}");
            return ExitCode::from(2);
        }
    };
    let (mut unformatted, mut broken) = (0usize, 0usize);
    for path in &files {
        match one(path, check) {
            Ok(true) => {}
            Ok(false) => unformatted += 1,
            Err(()) => broken += 1,
        }
    }
    if files.len() > 1 {
        let verb = if check {
            "not in canonical form"
        } else {
            "rewritten"
        };
        say!(
            "{}: {unformatted} {verb}{}",
            crate::diagnostics::plural(files.len(), "file"),
            if broken > 0 {
                format!(", {broken} not formatted (errors)")
            } else {
                String::new()
            }
        );
    }
    if broken > 0 || (check && unformatted > 0) {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}

/// Check or rewrite one file: whether it was already canonical; `Err` when it
/// cannot be (reported).
fn one(path: &str, check: bool) -> Result<bool, ()> {
    let file = read(path, Format::Human).map_err(|_| ())?;
    let formatted = match crate::format(&file) {
        Ok(text) => text,
        Err(diags) => {
            report(&file, &diags, Format::Human);
            return Err(());
        }
    };
    if formatted == file.text {
        return Ok(true);
    }
    if check {
        say!(
            "{} is not in canonical form; run `asmc fmt --write {path}`",
            file.name
        );
        return Ok(false);
    }
    if path == "-" {
        say!("error: `--write` needs a file, not standard input");
        return Err(());
    }
    match crate::io::rewrite_source(Path::new(path), &file.text, &formatted) {
        Ok(()) => Ok(false),
        Err(e) => {
            unwritten(e);
            Err(())
        }
    }
}

/// The canonical form of one file on standard output.
fn print(path: &str) -> ExitCode {
    let file = match read(path, Format::Human) {
        Ok(file) => file,
        Err(code) => return code,
    };
    let formatted = match crate::format(&file) {
        Ok(text) => text,
        Err(diags) => return report(&file, &diags, Format::Human),
    };
    match to_stdout(|w| w.write_all(formatted.as_bytes())) {
        Ok(()) => ExitCode::SUCCESS,
        Err(code) => code,
    }
}
