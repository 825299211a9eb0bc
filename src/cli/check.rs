//! `asmc check`: the diagnostics of files, a one-line summary of each clean
//! one, and, for several, a count of them all at the end.

use super::args::Format;
use super::console::{Envelope, failing, read, report};
use crate::diagnostics;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

pub(super) fn check(paths: &[String], format: Format) -> ExitCode {
    let files = match expand(paths, true) {
        Ok(files) => files,
        Err(message) => {
            say!("error: {message}");
            return ExitCode::from(2);
        }
    };
    if let ([one], Format::Human) = (&files[..], format) {
        return check_one(one, format);
    }
    let mut all = Vec::new();
    let mut summaries = Vec::new();
    let (mut errors, mut warnings, mut failed) = (0usize, 0usize, 0usize);
    for path in &files {
        let (file, diags, model) = match crate::io::read_source(path) {
            Ok(file) => {
                let checked = crate::check(&file);
                (file, checked.diagnostics, checked.model)
            }
            Err((file, e)) => (
                file,
                vec![Box::new(e) as diagnostics::BoxedDiagnostic],
                None,
            ),
        };
        let e = diags
            .iter()
            .filter(|d| diagnostics::is_error(d.as_ref()))
            .count();
        errors += e;
        warnings += diags.len() - e;
        let bad = failing(&diags);
        failed += usize::from(bad);
        match format {
            Format::Human => {
                report(&file, &diags, Format::Human);
                if !bad {
                    say!("{}", ok_line(&file.name, model.as_ref()));
                }
            }
            Format::Json => {
                all.extend(diagnostics::to_json(&file, &diags));
                summaries.push(serde_json::json!({
                    "file": file.name, "ok": !bad, "errors": e, "warnings": diags.len() - e,
                }));
            }
        }
    }
    match format {
        Format::Human => say!(
            "{} checked: {} passed, {} failed ({}, {})",
            diagnostics::plural(files.len(), "file"),
            files.len() - failed,
            failed,
            diagnostics::plural(errors, "error"),
            diagnostics::plural(warnings, "warning")
        ),
        Format::Json => {
            let envelope = Envelope::new(failed == 0, all).with("files", summaries);
            if let Err(code) = envelope.print() {
                return code;
            }
        }
    }
    if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

/// One file, as `asmc check FILE` has always printed it.
fn check_one(path: &str, format: Format) -> ExitCode {
    let file = match read(path, format) {
        Ok(file) => file,
        Err(code) => return code,
    };
    let checked = crate::check(&file);
    let code = report(&file, &checked.diagnostics, format);
    if format == Format::Human && !failing(&checked.diagnostics) {
        say!("{}", ok_line(&file.name, checked.model.as_ref()));
    }
    code
}

fn ok_line(name: &str, model: Option<&crate::sema::Model>) -> String {
    match model {
        Some(m) => format!(
            "{name}: ok ({}, {}, robot {} with {})",
            diagnostics::plural(m.parts.len(), "part"),
            diagnostics::plural(m.program.tasks.len(), "task"),
            m.robot.name,
            diagnostics::plural(m.robot.joints.len(), "joint")
        ),
        None => format!("{name}: ok (no program)"),
    }
}

/// The files named: a file as it is (`-` is standard input), a directory as
/// every `.asm` file below it, sorted, hidden directories and `target/`
/// left out (at most [`MAX_FILES`], and [`MAX_DEPTH`] levels down); with
/// `skip_included`, so are the files another of them includes (a shared cell
/// is checked in the programs that include it, not alone).
pub(super) fn expand(paths: &[String], skip_included: bool) -> Result<Vec<String>, String> {
    let mut out = Vec::new();
    for p in paths {
        let path = Path::new(p);
        if p != "-" && path.is_dir() {
            let mut found = Vec::new();
            walk(path, 0, &mut found)?;
            if found.is_empty() {
                return Err(format!("`{p}` has no `.asm` file"));
            }
            found.sort();
            let included = if skip_included {
                included_by(&found)
            } else {
                Default::default()
            };
            out.extend(
                found
                    .into_iter()
                    .filter(|f| std::fs::canonicalize(f).map_or(true, |c| !included.contains(&c)))
                    .map(|f| f.display().to_string()),
            );
        } else {
            out.push(p.clone());
        }
        if out.len() > MAX_FILES {
            return Err(format!("more than {MAX_FILES} files"));
        }
    }
    Ok(out)
}

/// The files that the `include`s of `files` name, canonical.
fn included_by(files: &[PathBuf]) -> std::collections::HashSet<PathBuf> {
    let mut out = std::collections::HashSet::new();
    for f in files {
        let Ok(text) = std::fs::read_to_string(f) else {
            continue;
        };
        let Ok(ast) = crate::syntax::parse(&text) else {
            continue;
        };
        let dir = f.parent().unwrap_or(Path::new(""));
        for item in &ast.items {
            if let crate::syntax::ast::Item::Include(i) = item
                && let Ok(path) = std::fs::canonicalize(dir.join(&i.path.value))
            {
                out.insert(path);
            }
        }
    }
    out
}

/// The most files one command takes.
const MAX_FILES: usize = 100_000;
/// The deepest directory walked.
const MAX_DEPTH: usize = 64;

fn walk(dir: &Path, depth: usize, out: &mut Vec<PathBuf>) -> Result<(), String> {
    if depth > MAX_DEPTH {
        return Err(format!(
            "`{}` is more than {MAX_DEPTH} directories deep",
            dir.display()
        ));
    }
    let entries =
        std::fs::read_dir(dir).map_err(|e| format!("cannot read `{}`: {e}", dir.display()))?;
    for entry in entries.flatten() {
        let path = entry.path();
        let name = entry.file_name();
        let name = name.to_string_lossy();
        // Not followed: a link may loop.
        let Ok(kind) = entry.file_type() else {
            continue;
        };
        if kind.is_dir() {
            if !name.starts_with('.') && name != "target" {
                walk(&path, depth + 1, out)?;
            }
        } else if kind.is_file() && name.ends_with(".asm") {
            out.push(path);
        }
        if out.len() > MAX_FILES {
            return Err(format!("more than {MAX_FILES} files"));
        }
    }
    Ok(())
}
