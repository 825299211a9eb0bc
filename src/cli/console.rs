//! What every command shares: reading the source, showing diagnostics, and
//! writing to standard output and standard error the way a command line should
//! (a reader that stops early ends the command quietly with status 141; a full
//! disk is reported; a closed standard error is no failure).

use super::args::Format;
use crate::diagnostics::{self, BoxedDiagnostic, JsonDiagnostic, SourceFile, Style};
use std::io::{IsTerminal, Write};
use std::process::ExitCode;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, Ordering};

/// The version of the JSON envelope (docs/json.md).
pub(crate) const JSON_VERSION: u32 = 1;

/// The command being run, as the JSON envelope names it.
static COMMAND: OnceLock<&'static str> = OnceLock::new();

/// Whether warnings fail the command (`--deny warnings`).
static DENY_WARNINGS: AtomicBool = AtomicBool::new(false);

/// Set once, before the command runs.
pub(crate) fn set_command(name: &'static str, deny_warnings: bool) {
    let _ = COMMAND.set(name);
    DENY_WARNINGS.store(deny_warnings, Ordering::Relaxed);
}

fn command() -> &'static str {
    COMMAND.get().copied().unwrap_or("asmc")
}

/// Whether these diagnostics fail the command: an error, or a warning under
/// `--deny warnings`.
pub(crate) fn failing(diags: &[BoxedDiagnostic]) -> bool {
    diagnostics::has_errors(diags) || (DENY_WARNINGS.load(Ordering::Relaxed) && !diags.is_empty())
}

/// What every command prints with `--format json`: `{"version", "command",
/// "ok", "diagnostics"}` and, when there is one, the command's own result
/// under `key` (streamed: a plan's matrices may be large).
#[derive(serde::Serialize)]
pub(crate) struct Envelope<'a, T: serde::Serialize> {
    pub version: u32,
    pub command: &'a str,
    pub ok: bool,
    pub diagnostics: Vec<JsonDiagnostic>,
    #[serde(flatten)]
    pub result: std::collections::BTreeMap<&'a str, T>,
}

impl<'a, T: serde::Serialize> Envelope<'a, T> {
    pub(crate) fn new(ok: bool, diagnostics: Vec<JsonDiagnostic>) -> Envelope<'a, T> {
        Envelope {
            version: JSON_VERSION,
            command: command(),
            ok,
            diagnostics,
            result: std::collections::BTreeMap::new(),
        }
    }

    pub(crate) fn with(mut self, key: &'a str, value: T) -> Envelope<'a, T> {
        self.result.insert(key, value);
        self
    }

    /// Printed on standard output, pretty.
    pub(crate) fn print(&self) -> Result<(), ExitCode> {
        to_stdout(|w| {
            serde_json::to_writer_pretty(&mut *w, self)?;
            writeln!(w)
        })
    }
}

pub(crate) fn style() -> Style {
    let color = std::io::stderr().is_terminal() && std::env::var_os("NO_COLOR").is_none();
    Style {
        color,
        ..Style::default()
    }
}

/// The exit status of a command whose reader stopped early (`| head`): that
/// of a process ended by SIGPIPE, as the shell reports it; nothing is printed.
pub(crate) const BROKEN_PIPE: u8 = 141;

/// Write to standard output through a buffer. A reader that stops early ends
/// the command quietly; any other failure (a full disk) is reported.
pub(crate) fn to_stdout(
    write: impl FnOnce(&mut dyn std::io::Write) -> std::io::Result<()>,
) -> Result<(), ExitCode> {
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    write(&mut out)
        .and_then(|()| std::io::Write::flush(&mut out))
        .map_err(|e| output_failed("standard output", &e))
}

/// The exit code for an output that could not be written, reported.
pub(crate) fn output_failed(what: &str, e: &std::io::Error) -> ExitCode {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        return ExitCode::from(BROKEN_PIPE);
    }
    unwritten(crate::io::WriteError::Unwritable {
        path: what.to_string(),
        reason: e.to_string(),
    })
}

/// Read the source, or report why it cannot be read.
pub(crate) fn read(path: &str, format: Format) -> Result<SourceFile, ExitCode> {
    crate::io::read_source(path).map_err(|(file, err)| report(&file, &[Box::new(err)], format))
}

/// Read the source and run a phase on it; its errors are shown and end the
/// command (as do its warnings under `--deny warnings`). Its warnings are
/// shown (for people) and returned (for the JSON envelope).
pub(crate) fn load<T>(
    path: &str,
    format: Format,
    phase: impl FnOnce(&SourceFile) -> Result<(T, Vec<BoxedDiagnostic>), Vec<BoxedDiagnostic>>,
) -> Result<(SourceFile, T, Vec<BoxedDiagnostic>), ExitCode> {
    let file = read(path, format)?;
    match phase(&file) {
        Ok((value, warnings)) if !failing(&warnings) => {
            if format == Format::Human && !warnings.is_empty() {
                report(&file, &warnings, Format::Human);
            }
            Ok((file, value, warnings))
        }
        Ok((_, diags)) | Err(diags) => Err(report(&file, &diags, format)),
    }
}

/// Show diagnostics and return the exit code they call for.
pub(crate) fn report(file: &SourceFile, diags: &[BoxedDiagnostic], format: Format) -> ExitCode {
    match format {
        Format::Json => {
            let envelope: Envelope<'_, ()> =
                Envelope::new(!failing(diags), diagnostics::to_json(file, diags));
            if let Err(code) = envelope.print() {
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
    if failing(diags) {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}

/// [`unwritten`], in the command's format: the JSON envelope for tools.
pub(crate) fn unwritten_in(format: Format, e: crate::io::WriteError) -> ExitCode {
    match format {
        Format::Human => unwritten(e),
        Format::Json => {
            let none = SourceFile::new("", "");
            report(&none, &[Box::new(e)], Format::Json);
            ExitCode::FAILURE
        }
    }
}

/// Show why an output was not written, as a diagnostic without a source, and fail.
pub(crate) fn unwritten(e: crate::io::WriteError) -> ExitCode {
    let none = SourceFile::new("", "");
    let _ =
        std::io::stderr().write_all(diagnostics::render(&none, &[Box::new(e)], style()).as_bytes());
    ExitCode::FAILURE
}
