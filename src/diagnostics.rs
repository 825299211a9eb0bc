//! Diagnostics of every phase, rendered for people (miette) or for tools (JSON).
//!
//! Phases return their own error types, which carry labels only; the source is
//! attached here, once, when a diagnostic is shown.

use miette::{Diagnostic, GraphicalReportHandler, GraphicalTheme, NamedSource, Severity};
use serde::Serialize;
use std::fmt;

/// A diagnostic of any phase.
pub type BoxedDiagnostic = Box<dyn Diagnostic + Send + Sync + 'static>;

/// A source file: the name it is shown by and its text.
#[derive(Clone, Debug)]
pub struct SourceFile {
    pub name: String,
    pub text: String,
}

impl SourceFile {
    pub fn new(name: impl Into<String>, text: impl Into<String>) -> SourceFile {
        SourceFile {
            name: name.into(),
            text: text.into(),
        }
    }

    /// 1-based line and column (in characters) of a byte offset.
    pub fn line_column(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let before = &self.text[..floor_char_boundary(&self.text, offset)];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = before[line_start..].chars().count() + 1;
        (line, column)
    }
}

fn floor_char_boundary(s: &str, mut i: usize) -> usize {
    while !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// Box a phase's errors.
pub fn boxed<E: Diagnostic + Send + Sync + 'static>(errors: Vec<E>) -> Vec<BoxedDiagnostic> {
    errors
        .into_iter()
        .map(|e| Box::new(e) as BoxedDiagnostic)
        .collect()
}

/// Whether any diagnostic is an error (not a warning or advice).
pub fn has_errors(diagnostics: &[BoxedDiagnostic]) -> bool {
    diagnostics.iter().any(|d| is_error(d.as_ref()))
}

fn is_error(d: &dyn Diagnostic) -> bool {
    matches!(d.severity(), None | Some(Severity::Error))
}

/// How human-readable diagnostics are drawn.
#[derive(Clone, Copy, Debug)]
pub struct Style {
    pub color: bool,
    pub width: usize,
}

impl Default for Style {
    fn default() -> Style {
        Style {
            color: false,
            width: 100,
        }
    }
}

/// At most this many diagnostics are drawn; the rest are counted.
pub const RENDER_LIMIT: usize = 100;

/// A diagnostic whose snippet would show a line longer than this (in
/// characters) is drawn without one (the caret would be lost anyway): it gives
/// its line and column instead. Other diagnostics of the same file keep theirs.
const SNIPPET_LINE_LIMIT: usize = 2_000;

/// Render diagnostics against their source, one after another.
pub fn render(file: &SourceFile, diagnostics: &[BoxedDiagnostic], style: Style) -> String {
    let lines = Lines::new(&file.text);
    let mut out: String = diagnostics
        .iter()
        .take(RENDER_LIMIT)
        .map(|d| {
            if lines.snippet_fits(d.as_ref()) {
                graphical(file, std::slice::from_ref(d), style)
            } else {
                plain(file, d.as_ref())
            }
        })
        .collect();
    if diagnostics.len() > RENDER_LIMIT {
        out.push_str(&format!(
            "… and {} more\n",
            diagnostics.len() - RENDER_LIMIT
        ));
    }
    out
}

/// The lines of a source, to tell which a snippet would show.
struct Lines<'s> {
    text: &'s str,
    /// The byte offset where each line starts.
    starts: Vec<usize>,
}

impl<'s> Lines<'s> {
    fn new(text: &'s str) -> Lines<'s> {
        let starts = std::iter::once(0)
            .chain(text.match_indices('\n').map(|(i, _)| i + 1))
            .collect();
        Lines { text, starts }
    }

    /// The index of the line holding byte `offset`.
    fn line_of(&self, offset: usize) -> usize {
        self.starts
            .partition_point(|&s| s <= offset)
            .saturating_sub(1)
    }

    /// The characters of line `i`, without its line break.
    fn chars(&self, i: usize) -> usize {
        let start = self.starts[i];
        let end = self.starts.get(i + 1).map_or(self.text.len(), |&e| e - 1);
        self.text
            .get(start..end)
            .map_or(0, |l| l.trim_end_matches('\r').chars().count())
    }

    /// Whether every line the snippet shows — each label's lines and one line
    /// of context either side — is at most [`SNIPPET_LINE_LIMIT`] characters.
    fn snippet_fits(&self, d: &dyn Diagnostic) -> bool {
        let last = self.starts.len() - 1;
        d.labels().into_iter().flatten().all(|l| {
            let first = self.line_of(l.offset()).saturating_sub(1);
            let end = self.line_of(l.offset() + l.len().saturating_sub(1));
            (first..=(end + 1).min(last)).all(|i| self.chars(i) <= SNIPPET_LINE_LIMIT)
        })
    }
}

/// One diagnostic without a snippet: code, message, place, labels, help.
fn plain(file: &SourceFile, d: &dyn Diagnostic) -> String {
    let mut out = String::new();
    if let Some(code) = d.code() {
        out.push_str(&format!("{code}\n"));
    }
    out.push_str(&format!("  × {d}\n"));
    for l in d.labels().into_iter().flatten() {
        let (line, column) = file.line_column(l.offset());
        out.push_str(&format!("  at {}:{line}:{column}", file.name));
        if let Some(text) = l.label() {
            out.push_str(&format!(": {text}"));
        }
        out.push('\n');
    }
    if let Some(help) = d.help() {
        out.push_str(&format!("  help: {help}\n"));
    }
    out.push('\n');
    out
}

fn graphical(file: &SourceFile, diagnostics: &[BoxedDiagnostic], style: Style) -> String {
    let theme = if style.color {
        GraphicalTheme::unicode()
    } else {
        GraphicalTheme::unicode_nocolor()
    };
    let handler = GraphicalReportHandler::new_themed(theme)
        .with_width(style.width)
        .with_links(false);
    let source = NamedSource::new(&file.name, file.text.clone());
    let mut out = String::new();
    for d in diagnostics {
        let located = Located {
            inner: d.as_ref(),
            source: &source,
        };
        if handler.render_report(&mut out, &located).is_err() {
            out.push_str(&format!("{d}\n"));
        }
    }
    out
}

/// The one-line summary after a list of diagnostics: `2 errors, 1 warning in cell.asm`.
pub fn summary(file: &SourceFile, diagnostics: &[BoxedDiagnostic]) -> String {
    let errors = diagnostics.iter().filter(|d| is_error(d.as_ref())).count();
    let warnings = diagnostics.len() - errors;
    let mut parts = Vec::new();
    if errors > 0 {
        parts.push(plural(errors, "error"));
    }
    if warnings > 0 {
        parts.push(plural(warnings, "warning"));
    }
    format!("{} in {}", parts.join(", "), file.name)
}

/// `1 error`, `2 errors`.
pub fn plural(n: usize, word: &str) -> String {
    if n == 1 {
        format!("1 {word}")
    } else {
        format!("{n} {word}s")
    }
}

/// A diagnostic as JSON, for editors and scripts.
#[derive(Debug, Serialize)]
pub struct JsonDiagnostic {
    pub code: Option<String>,
    pub severity: &'static str,
    pub message: String,
    pub file: String,
    /// Byte offsets `[start, end)` of the primary label.
    pub span: Option<[usize; 2]>,
    pub line: Option<usize>,
    pub column: Option<usize>,
    pub help: Option<String>,
    pub labels: Vec<JsonLabel>,
}

#[derive(Debug, Serialize)]
pub struct JsonLabel {
    pub span: [usize; 2],
    pub line: usize,
    pub column: usize,
    pub message: Option<String>,
}

/// Convert diagnostics to their JSON form.
pub fn to_json(file: &SourceFile, diagnostics: &[BoxedDiagnostic]) -> Vec<JsonDiagnostic> {
    diagnostics
        .iter()
        .map(|d| {
            let labels: Vec<JsonLabel> = d
                .labels()
                .into_iter()
                .flatten()
                .map(|l| {
                    let (line, column) = file.line_column(l.offset());
                    JsonLabel {
                        span: [l.offset(), l.offset() + l.len()],
                        line,
                        column,
                        message: l.label().map(str::to_string),
                    }
                })
                .collect();
            let primary = labels.first();
            JsonDiagnostic {
                code: d.code().map(|c| c.to_string()),
                severity: match d.severity() {
                    Some(Severity::Warning) => "warning",
                    Some(Severity::Advice) => "advice",
                    _ => "error",
                },
                message: d.to_string(),
                file: file.name.clone(),
                span: primary.map(|l| l.span),
                line: primary.map(|l| l.line),
                column: primary.map(|l| l.column),
                help: d.help().map(|h| h.to_string()),
                labels,
            }
        })
        .collect()
}

/// A diagnostic shown against a source it does not carry itself.
struct Located<'a> {
    inner: &'a dyn Diagnostic,
    source: &'a NamedSource<String>,
}

impl fmt::Debug for Located<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self.inner, f)
    }
}

impl fmt::Display for Located<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self.inner, f)
    }
}

impl std::error::Error for Located<'_> {}

impl Diagnostic for Located<'_> {
    fn code<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        self.inner.code()
    }

    fn severity(&self) -> Option<Severity> {
        self.inner.severity()
    }

    fn help<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        self.inner.help()
    }

    fn source_code(&self) -> Option<&dyn miette::SourceCode> {
        Some(self.source)
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = miette::LabeledSpan> + '_>> {
        self.inner.labels()
    }

    fn related<'a>(&'a self) -> Option<Box<dyn Iterator<Item = &'a dyn Diagnostic> + 'a>> {
        self.inner.related()
    }
}
