//! `asmc check`: the diagnostics of a file, and a one-line summary when clean.

use super::args::Format;
use super::console::{read, report};
use crate::diagnostics;
use std::process::ExitCode;

pub(super) fn check(path: &str, format: Format) -> ExitCode {
    let file = match read(path, format) {
        Ok(file) => file,
        Err(code) => return code,
    };
    let checked = crate::check(&file);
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
