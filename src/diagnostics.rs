//! Diagnostics of every phase, rendered for people (miette) or for tools (JSON).
//!
//! Phases return their own error types, which carry labels only; the source is
//! attached here, once, when a diagnostic is shown.

use miette::{Diagnostic, GraphicalReportHandler, GraphicalTheme, NamedSource, Severity};
use serde::Serialize;
use std::fmt;

/// A diagnostic of any phase.
pub type BoxedDiagnostic = Box<dyn Diagnostic + Send + Sync + 'static>;

/// A source file: the name it is shown by and its text — and, once it has
/// been read ([`crate::include::expand`]), the files it includes, so that a
/// diagnostic is shown in the file it points into.
#[derive(Clone, Debug)]
pub struct SourceFile {
    pub name: String,
    pub text: String,
    /// Shared by the file's clones, which have its text and so its includes.
    included: std::sync::Arc<std::sync::OnceLock<Vec<Included>>>,
}

/// A file read through an `include`: its text starts at offset `base` of the
/// program's sources (after the including file's text and the files included
/// before it), so that one span tells the file and the place in it.
#[derive(Clone, Debug)]
pub struct Included {
    pub base: usize,
    pub file: SourceFile,
}

impl SourceFile {
    pub fn new(name: impl Into<String>, text: impl Into<String>) -> SourceFile {
        SourceFile {
            name: name.into(),
            text: text.into(),
            included: Default::default(),
        }
    }

    /// The files this one includes, directly or not, in the order read.
    pub fn included(&self) -> &[Included] {
        self.included.get().map_or(&[], Vec::as_slice)
    }

    /// Record the files this one includes (once: later calls are ignored, as
    /// the same text includes the same files).
    pub(crate) fn set_included(&self, included: Vec<Included>) {
        let _ = self.included.set(included);
    }

    /// The file holding offset `offset` of the program's sources, and where
    /// that file's text starts.
    pub fn locate(&self, offset: usize) -> (&SourceFile, usize) {
        self.included()
            .iter()
            .rev()
            .find(|i| offset >= i.base)
            .map_or((self, 0), |i| (&i.file, i.base))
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

pub(crate) fn is_error(d: &dyn Diagnostic) -> bool {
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
///
/// Each diagnostic is shown in the file its first label points into (the
/// file itself or one it includes), with the labels that point there.
pub fn render(file: &SourceFile, diagnostics: &[BoxedDiagnostic], style: Style) -> String {
    // The lines of each file shown, by where its text starts.
    let mut lines: Vec<(usize, Lines<'_>)> = Vec::new();
    let mut out: String = diagnostics
        .iter()
        .take(RENDER_LIMIT)
        .map(|d| {
            let (source, base) = file.locate(primary_offset(d.as_ref()));
            let located = Located::new(d.as_ref(), source, base);
            let at = match lines.iter().position(|(b, _)| *b == base) {
                Some(at) => at,
                None => {
                    lines.push((base, Lines::new(&source.text)));
                    lines.len() - 1
                }
            };
            if lines[at].1.snippet_fits(&located) {
                graphical(source, &located, style)
            } else {
                plain(source, &located)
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

/// Where a diagnostic's first label points, in the program's sources.
fn primary_offset(d: &dyn Diagnostic) -> usize {
    d.labels()
        .into_iter()
        .flatten()
        .next()
        .map_or(0, |l| l.offset())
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

fn graphical(file: &SourceFile, located: &Located<'_>, style: Style) -> String {
    let theme = if style.color {
        GraphicalTheme::unicode()
    } else {
        GraphicalTheme::unicode_nocolor()
    };
    let handler = GraphicalReportHandler::new_themed(theme)
        .with_width(style.width)
        .with_links(false);
    let source = NamedSource::new(&file.name, file.text.clone());
    let located = Located {
        source: Some(&source),
        ..*located
    };
    let mut out = String::new();
    if handler.render_report(&mut out, &located).is_err() {
        out.push_str(&format!("{}\n", located.inner));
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

/// Convert diagnostics to their JSON form: each in the file its first label
/// points into, its spans byte offsets into that file.
pub fn to_json(file: &SourceFile, diagnostics: &[BoxedDiagnostic]) -> Vec<JsonDiagnostic> {
    diagnostics
        .iter()
        .map(|d| {
            let (file, base) = file.locate(primary_offset(d.as_ref()));
            let located = Located::new(d.as_ref(), file, base);
            let d = &located;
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

/// A diagnostic shown against a source it does not carry itself: one file of
/// the program's sources, starting at `base`, with the labels that point into
/// it, as offsets into it.
#[derive(Clone, Copy)]
struct Located<'a> {
    inner: &'a dyn Diagnostic,
    source: Option<&'a NamedSource<String>>,
    base: usize,
    len: usize,
}

impl<'a> Located<'a> {
    fn new(inner: &'a dyn Diagnostic, file: &SourceFile, base: usize) -> Located<'a> {
        Located {
            inner,
            source: None,
            base,
            len: file.text.len(),
        }
    }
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
        self.source.map(|s| s as &dyn miette::SourceCode)
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = miette::LabeledSpan> + '_>> {
        let (base, len) = (self.base, self.len);
        let labels = self.inner.labels()?.filter_map(move |l| {
            let offset = l.offset().checked_sub(base).filter(|o| *o <= len)?;
            Some(miette::LabeledSpan::new_with_span(
                l.label().map(str::to_string),
                (offset, l.len()),
            ))
        });
        Some(Box::new(labels))
    }

    fn related<'a>(&'a self) -> Option<Box<dyn Iterator<Item = &'a dyn Diagnostic> + 'a>> {
        self.inner.related()
    }
}
