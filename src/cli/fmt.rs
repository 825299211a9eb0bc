//! `asmc fmt`: the canonical form, printed, checked or written back.

use super::args::Format;
use super::console::{read, report, to_stdout, unwritten};
use std::path::Path;
use std::process::ExitCode;

pub(super) fn fmt(path: &str, check: bool, write: bool) -> ExitCode {
    let file = match read(path, Format::Human) {
        Ok(file) => file,
        Err(code) => return code,
    };
    let formatted = match crate::format(&file) {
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
            && let Err(e) = crate::io::rewrite_source(Path::new(path), &file.text, &formatted)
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
