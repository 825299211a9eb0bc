//! `asmc lsp`: a Language Server Protocol server over standard input and
//! output (the `lsp-server` and `lsp-types` crates: a synchronous loop with
//! no async runtime, as the checker itself is synchronous and fast).
//!
//! - Diagnostics on open and on every change: the checker's (syntax,
//!   semantics, geometry: E00xx–E02xx) at once, then the planner's (E04xx)
//!   and the compiler's (E03xx) from a background thread once the text has
//!   settled for 150 ms, published with the first ones if the document has
//!   not changed since: typing never waits on them, and work on a text
//!   already changed is dropped.
//! - Formatting (the canonical printer), hover (a quantity in SI and in the
//!   file's units; a part's volume, footprint area, supports and the parts
//!   that must come before it), definition, references, rename, completion
//!   (keywords, declared names, units), the outline (document symbols) and
//!   semantic tokens.
//!
//! Documents are synchronised whole (`TextDocumentSyncKind::FULL`); a
//! document's path, taken from its `file:` URI, is where its includes and
//! meshes are found.

pub mod index;
pub mod tokens;

use crate::diagnostics::{self, BoxedDiagnostic, SourceFile};
use index::{Kind, Occurrence};
use lsp_server::{Connection, ErrorCode, Message, Notification, Request, Response};
use lsp_types::{
    CompletionItem, CompletionItemKind, CompletionOptions, CompletionParams, CompletionResponse,
    Diagnostic, DiagnosticRelatedInformation, DiagnosticSeverity, DidChangeTextDocumentParams,
    DidCloseTextDocumentParams, DidOpenTextDocumentParams, DocumentFormattingParams,
    DocumentSymbolParams, DocumentSymbolResponse, GotoDefinitionParams, GotoDefinitionResponse,
    Hover, HoverContents, HoverParams, HoverProviderCapability, Location, MarkupContent,
    MarkupKind, NumberOrString, OneOf, Position, PublishDiagnosticsParams, Range, ReferenceParams,
    RenameParams, SemanticTokens, SemanticTokensFullOptions, SemanticTokensOptions,
    SemanticTokensParams, SemanticTokensResult, SemanticTokensServerCapabilities,
    ServerCapabilities, SymbolInformation, SymbolKind, TextDocumentSyncCapability,
    TextDocumentSyncKind, TextEdit, Uri, WorkspaceEdit,
};
use std::collections::HashMap;
use std::process::ExitCode;
use std::sync::{Arc, Mutex};

/// Run the server until the client says `exit`.
pub fn run() -> ExitCode {
    let (connection, threads) = Connection::stdio();
    let capabilities = ServerCapabilities {
        text_document_sync: Some(TextDocumentSyncCapability::Kind(TextDocumentSyncKind::FULL)),
        hover_provider: Some(HoverProviderCapability::Simple(true)),
        definition_provider: Some(OneOf::Left(true)),
        references_provider: Some(OneOf::Left(true)),
        rename_provider: Some(OneOf::Left(true)),
        document_formatting_provider: Some(OneOf::Left(true)),
        document_symbol_provider: Some(OneOf::Left(true)),
        completion_provider: Some(CompletionOptions::default()),
        semantic_tokens_provider: Some(SemanticTokensServerCapabilities::SemanticTokensOptions(
            SemanticTokensOptions {
                legend: tokens::legend(),
                full: Some(SemanticTokensFullOptions::Bool(true)),
                ..SemanticTokensOptions::default()
            },
        )),
        ..ServerCapabilities::default()
    };
    let Ok(capabilities) = serde_json::to_value(capabilities) else {
        return ExitCode::FAILURE;
    };
    if connection.initialize(capabilities).is_err() {
        return ExitCode::FAILURE;
    }
    let mut server = Server {
        connection: &connection,
        docs: HashMap::new(),
        shared: Arc::new(Mutex::new(HashMap::new())),
    };
    let clean = server.serve();
    drop(connection);
    let joined = threads.join().is_ok();
    if clean && joined {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

/// An open document.
struct Doc {
    text: String,
    version: i32,
    /// Its names, from the last text that parsed.
    index: Vec<Occurrence>,
    /// What hover says of each part, from the last text that checked.
    parts: HashMap<String, PartFacts>,
    lines: Lines,
    /// The files it includes, and theirs, with their declarations.
    included: Vec<Included>,
}

/// A file a document includes: where its names are declared.
struct Included {
    uri: Uri,
    text: String,
    lines: Lines,
    index: Vec<Occurrence>,
}

/// The most files followed through includes, and the largest read.
const MAX_INCLUDED: usize = 64;
const MAX_INCLUDED_BYTES: u64 = 16 << 20;

/// The files `text` (at `path`) includes, and theirs, each once.
fn included(path: &str, text: &str) -> Vec<Included> {
    let mut out: Vec<Included> = Vec::new();
    let mut seen = std::collections::HashSet::new();
    let mut todo: Vec<(std::path::PathBuf, String)> =
        vec![(std::path::PathBuf::from(path), text.to_string())];
    while let Some((at, text)) = todo.pop() {
        let dir = at
            .parent()
            .map(std::path::Path::to_path_buf)
            .unwrap_or_default();
        for file in index::includes(&text) {
            let Ok(path) = std::fs::canonicalize(dir.join(&file)) else {
                continue;
            };
            if out.len() >= MAX_INCLUDED || !seen.insert(path.clone()) {
                continue;
            }
            let small = std::fs::metadata(&path)
                .is_ok_and(|m| m.is_file() && m.len() <= MAX_INCLUDED_BYTES);
            let Some(text) = small.then(|| std::fs::read_to_string(&path).ok()).flatten() else {
                continue;
            };
            let Ok(uri) = uri_of(&path) else { continue };
            out.push(Included {
                uri,
                lines: Lines::new(&text),
                index: index::index(&text).unwrap_or_default(),
                text: text.clone(),
            });
            todo.push((path, text));
        }
    }
    out
}

/// The `file:` URI of a path.
fn uri_of(path: &std::path::Path) -> Result<Uri, ()> {
    let mut s = String::from("file://");
    for b in path.display().to_string().bytes() {
        match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'/' | b'-' | b'_' | b'.' | b'~' => {
                s.push(b as char)
            }
            _ => s.push_str(&format!("%{b:02X}")),
        }
    }
    s.parse().map_err(|_| ())
}

/// What the checker knows of a part.
#[derive(Clone, Default)]
struct PartFacts {
    volume: f64,
    footprint: f64,
    supports: Vec<String>,
    prisms: bool,
}

/// What the background threads share, by URI: the latest version of each
/// document, and what the planner found for a version (each part's
/// predecessors).
type Shared = Arc<Mutex<HashMap<String, Background>>>;

#[derive(Default)]
struct Background {
    /// The document's latest version: work on an older one is dropped.
    latest: i32,
    /// The version `before` is of.
    version: i32,
    before: HashMap<String, Vec<String>>,
}

/// How long the background waits after a change before it plans and
/// compiles: a change typed within it makes the work moot (it is dropped).
const SETTLE: std::time::Duration = std::time::Duration::from_millis(150);

struct Server<'c> {
    connection: &'c Connection,
    docs: HashMap<String, Doc>,
    shared: Shared,
}

impl Server<'_> {
    /// The message loop; `false` if the connection broke.
    fn serve(&mut self) -> bool {
        while let Ok(message) = self.connection.receiver.recv() {
            match message {
                Message::Request(request) => {
                    match self.connection.handle_shutdown(&request) {
                        Ok(true) => return true,
                        Ok(false) => {}
                        Err(_) => return false,
                    }
                    // A bug in one answer is that answer's error, not the
                    // end of the session (the panic is reported on stderr).
                    let id = request.id.clone();
                    let answered = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                        self.request(request)
                    }));
                    let response = answered.unwrap_or_else(|_| {
                        Response::new_err(
                            id,
                            ErrorCode::InternalError as i32,
                            "internal error of asmc (E9999)".into(),
                        )
                    });
                    if self.connection.sender.send(response.into()).is_err() {
                        return false;
                    }
                }
                Message::Notification(n) => {
                    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                        self.notification(n)
                    }));
                }
                Message::Response(_) => {}
            }
        }
        false
    }

    fn notification(&mut self, n: Notification) {
        match n.method.as_str() {
            "textDocument/didOpen" => {
                if let Ok(p) = serde_json::from_value::<DidOpenTextDocumentParams>(n.params) {
                    let d = p.text_document;
                    self.update(d.uri, d.version, d.text);
                }
            }
            "textDocument/didChange" => {
                if let Ok(mut p) = serde_json::from_value::<DidChangeTextDocumentParams>(n.params)
                    && let Some(change) = p.content_changes.pop()
                {
                    self.update(p.text_document.uri, p.text_document.version, change.text);
                }
            }
            "textDocument/didClose" => {
                if let Ok(p) = serde_json::from_value::<DidCloseTextDocumentParams>(n.params) {
                    let key = p.text_document.uri.as_str().to_string();
                    self.docs.remove(&key);
                    if let Ok(mut shared) = self.shared.lock() {
                        shared.remove(&key);
                    }
                    self.publish(&p.text_document.uri, Vec::new(), None);
                }
            }
            _ => {}
        }
    }

    /// A new text: check it, publish what the checker says, and start the
    /// planner and the compiler on it in the background.
    fn update(&mut self, uri: Uri, version: i32, text: String) {
        let key = uri.as_str().to_string();
        let name = path_of(&uri);
        let file = SourceFile::new(name, text.clone());
        let checked = crate::check(&file);
        let lines = Lines::new(&text);
        let quick = to_lsp(&file, &uri, &lines, &checked.diagnostics);
        let old = self.docs.remove(&key);
        let included = included(&path_of(&uri), &text);
        let elsewhere: std::collections::HashSet<String> = included
            .iter()
            .flat_map(|f| {
                f.index
                    .iter()
                    .filter(|o| o.declares.is_some())
                    .map(|o| o.name.clone())
            })
            .collect();
        let index = index::index_with(&text, &elsewhere)
            .or_else(|| old.as_ref().map(|d| d.index.clone()))
            .unwrap_or_default();
        let parts = match (&checked.model, &checked.scene) {
            (Some(model), Some(scene)) => facts(model, scene),
            _ => old.map(|d| d.parts).unwrap_or_default(),
        };
        self.publish(&uri, quick.clone(), Some(version));
        if let Ok(mut shared) = self.shared.lock() {
            shared.entry(key.clone()).or_default().latest = version;
        }
        let clean = checked.model.is_some() && !diagnostics::has_errors(&checked.diagnostics);
        self.docs.insert(
            key.clone(),
            Doc {
                text,
                version,
                index,
                parts,
                lines: lines.clone(),
                included,
            },
        );
        if clean
            && checked
                .model
                .as_ref()
                .is_some_and(|m| !m.program.tasks.is_empty())
        {
            let (sender, shared) = (self.connection.sender.clone(), self.shared.clone());
            // The phases recurse over nested CSG: the stack of the main
            // thread's size (`src/main.rs`), not a thread's default 2 MiB.
            let _ = std::thread::Builder::new()
                .stack_size(512 << 20)
                .spawn(move || background(file, uri, version, lines, quick, sender, shared));
        }
    }

    fn publish(&self, uri: &Uri, diagnostics: Vec<Diagnostic>, version: Option<i32>) {
        publish(&self.connection.sender, uri, diagnostics, version);
    }

    fn request(&mut self, request: Request) -> Response {
        let id = request.id.clone();
        let result = match request.method.as_str() {
            "textDocument/hover" => self.params(request).map(|p: HoverParams| {
                json(self.hover(
                    &p.text_document_position_params.text_document.uri,
                    p.text_document_position_params.position,
                ))
            }),
            "textDocument/definition" => self.params(request).map(|p: GotoDefinitionParams| {
                let at = p.text_document_position_params;
                json(self.definition(&at.text_document.uri, at.position))
            }),
            "textDocument/references" => self.params(request).map(|p: ReferenceParams| {
                let at = p.text_document_position;
                json(self.references(
                    &at.text_document.uri,
                    at.position,
                    p.context.include_declaration,
                ))
            }),
            "textDocument/rename" => match self.params(request) {
                Ok(p) => {
                    let p: RenameParams = p;
                    let at = p.text_document_position;
                    self.rename(&at.text_document.uri, at.position, &p.new_name)
                        .map(json)
                        .map_err(|message| (ErrorCode::InvalidParams, message))
                }
                Err(e) => Err(e),
            },
            "textDocument/formatting" => self
                .params(request)
                .map(|p: DocumentFormattingParams| json(self.format(&p.text_document.uri))),
            "textDocument/completion" => self.params(request).map(|p: CompletionParams| {
                json(self.complete(&p.text_document_position.text_document.uri))
            }),
            "textDocument/semanticTokens/full" => self
                .params(request)
                .map(|p: SemanticTokensParams| json(self.semantic_tokens(&p.text_document.uri))),
            "textDocument/documentSymbol" => self
                .params(request)
                .map(|p: DocumentSymbolParams| json(self.symbols(&p.text_document.uri))),
            method => Err((
                ErrorCode::MethodNotFound,
                format!("`{method}` is not served"),
            )),
        };
        match result {
            Ok(value) => Response::new_ok(id, value),
            Err((code, message)) => Response::new_err(id, code as i32, message),
        }
    }

    fn params<P: serde::de::DeserializeOwned>(
        &self,
        request: Request,
    ) -> Result<P, (ErrorCode, String)> {
        serde_json::from_value(request.params)
            .map_err(|e| (ErrorCode::InvalidParams, e.to_string()))
    }

    fn doc(&self, uri: &Uri) -> Option<&Doc> {
        self.docs.get(uri.as_str())
    }

    /// The name under the cursor.
    fn occurrence(&self, uri: &Uri, position: Position) -> Option<(&Doc, &Occurrence)> {
        let doc = self.doc(uri)?;
        let offset = doc.lines.offset(&doc.text, position);
        Some((doc, index::at(&doc.index, offset)?))
    }

    fn hover(&self, uri: &Uri, position: Position) -> Option<Hover> {
        let doc = self.doc(uri)?;
        let offset = doc.lines.offset(&doc.text, position);
        let text = match index::at(&doc.index, offset) {
            Some(o) => self.describe(uri, doc, o)?,
            None => quantity_at(&doc.text, offset)?,
        };
        Some(Hover {
            contents: HoverContents::Markup(MarkupContent {
                kind: MarkupKind::Markdown,
                value: text,
            }),
            range: None,
        })
    }

    /// What hover says of a name.
    fn describe(&self, uri: &Uri, doc: &Doc, o: &Occurrence) -> Option<String> {
        let (_, text, _, decl) = declared(uri, doc, &o.name)?;
        let (kind, whole) = decl.declares?;
        let line = text[whole.0..whole.1].lines().next().unwrap_or("");
        let mut out = format!(
            "**{} `{}`**\n\n```asm\n{}\n```",
            kind.word(),
            o.name,
            line.trim()
        );
        if kind == Kind::Part
            && let Some(f) = doc.parts.get(&o.name)
        {
            out.push_str(&format!(
                "\n\nvolume {} mm³, footprint {} mm² ({})",
                crate::base::rounded(f.volume * 1e9, 3),
                crate::base::rounded(f.footprint * 1e6, 3),
                if f.prisms {
                    "exact prisms"
                } else {
                    "a parry3d body"
                }
            ));
            if !f.supports.is_empty() {
                out.push_str(&format!("; rests on {}", f.supports.join(", ")));
            }
            let before = self.shared.lock().ok().and_then(|shared| {
                shared
                    .get(uri.as_str())
                    .filter(|b| b.version == doc.version)
                    .map(|b| b.before.get(&o.name).cloned().unwrap_or_default())
            });
            match before {
                Some(b) if b.is_empty() => out.push_str("\n\nnothing must come before it"),
                Some(b) => out.push_str(&format!("\n\nafter {}", b.join(", "))),
                None => {}
            }
        }
        Some(out)
    }

    fn definition(&self, uri: &Uri, position: Position) -> Option<GotoDefinitionResponse> {
        let (doc, o) = self.occurrence(uri, position)?;
        let (at, text, lines, decl) = declared(uri, doc, &o.name)?;
        Some(GotoDefinitionResponse::Scalar(Location {
            uri: at.clone(),
            range: lines.range(text, decl.span),
        }))
    }

    fn references(
        &self,
        uri: &Uri,
        position: Position,
        declaration: bool,
    ) -> Option<Vec<Location>> {
        let (doc, o) = self.occurrence(uri, position)?;
        Some(
            doc.index
                .iter()
                .filter(|r| r.name == o.name && (declaration || r.declares.is_none()))
                .map(|r| Location {
                    uri: uri.clone(),
                    range: doc.lines.range(&doc.text, r.span),
                })
                .collect(),
        )
    }

    fn rename(
        &self,
        uri: &Uri,
        position: Position,
        new_name: &str,
    ) -> Result<Option<WorkspaceEdit>, String> {
        let Some((doc, o)) = self.occurrence(uri, position) else {
            return Ok(None);
        };
        let is_name = crate::syntax::grammar::is_name(new_name);
        if !is_name {
            return Err(format!(
                "`{new_name}` is not a name: a letter or `_`, then letters, digits and `_`, not a keyword"
            ));
        }
        if index::declaration(&doc.index, &o.name).is_none() {
            return Err(format!(
                "`{}` is declared in an included file: rename it there",
                o.name
            ));
        }
        if new_name != o.name && declared(uri, doc, new_name).is_some() {
            return Err(format!("`{new_name}` is already declared"));
        }
        let edits: Vec<TextEdit> = doc
            .index
            .iter()
            .filter(|r| r.name == o.name)
            .map(|r| TextEdit {
                range: doc.lines.range(&doc.text, r.span),
                new_text: new_name.to_string(),
            })
            .collect();
        Ok(Some(WorkspaceEdit {
            changes: Some(HashMap::from([(uri.clone(), edits)])),
            ..WorkspaceEdit::default()
        }))
    }

    fn format(&self, uri: &Uri) -> Option<Vec<TextEdit>> {
        let doc = self.doc(uri)?;
        let formatted = crate::format(&SourceFile::new(path_of(uri), doc.text.clone())).ok()?;
        if formatted == doc.text {
            return Some(Vec::new());
        }
        Some(vec![TextEdit {
            range: doc.lines.range(&doc.text, (0, doc.text.len())),
            new_text: formatted,
        }])
    }

    fn complete(&self, uri: &Uri) -> CompletionResponse {
        let mut items: Vec<CompletionItem> = crate::syntax::grammar::keywords()
            .into_iter()
            .map(|k| CompletionItem {
                label: k,
                kind: Some(CompletionItemKind::KEYWORD),
                ..CompletionItem::default()
            })
            .collect();
        items.extend(crate::syntax::ast::BaseUnit::ALL.map(|u| CompletionItem {
            label: u.symbol().to_string(),
            kind: Some(CompletionItemKind::UNIT),
            ..CompletionItem::default()
        }));
        if let Some(doc) = self.doc(uri) {
            let mut seen = std::collections::HashSet::new();
            let declarations = doc
                .index
                .iter()
                .chain(doc.included.iter().flat_map(|f| &f.index))
                .filter(|o| o.declares.is_some());
            for o in declarations {
                if seen.insert(o.name.clone())
                    && let Some((kind, _)) = o.declares
                {
                    items.push(CompletionItem {
                        label: o.name.clone(),
                        kind: Some(completion_kind(kind)),
                        detail: Some(kind.word().to_string()),
                        ..CompletionItem::default()
                    });
                }
            }
        }
        CompletionResponse::Array(items)
    }

    fn semantic_tokens(&self, uri: &Uri) -> Option<SemanticTokensResult> {
        let doc = self.doc(uri)?;
        let data = tokens::tokens(&doc.text, &doc.index)?;
        Some(SemanticTokensResult::Tokens(SemanticTokens {
            result_id: None,
            data,
        }))
    }

    #[allow(deprecated)] // `SymbolInformation::deprecated` must be written.
    fn symbols(&self, uri: &Uri) -> Option<DocumentSymbolResponse> {
        let doc = self.doc(uri)?;
        let mut seen = std::collections::HashSet::new();
        Some(DocumentSymbolResponse::Flat(
            doc.index
                .iter()
                .filter_map(|o| o.declares.map(|(kind, whole)| (o, kind, whole)))
                .filter(|(o, _, _)| seen.insert(o.name.clone()))
                .map(|(o, kind, whole)| SymbolInformation {
                    name: o.name.clone(),
                    kind: symbol_kind(kind),
                    tags: None,
                    deprecated: None,
                    location: Location {
                        uri: uri.clone(),
                        range: doc.lines.range(&doc.text, whole),
                    },
                    container_name: Some(kind.word().to_string()),
                })
                .collect(),
        ))
    }
}

/// Where `name` is declared: in the document, else in a file it includes
/// (its URI, text, lines and declaration).
fn declared<'d>(
    uri: &'d Uri,
    doc: &'d Doc,
    name: &str,
) -> Option<(&'d Uri, &'d str, &'d Lines, &'d Occurrence)> {
    if let Some(decl) = index::declaration(&doc.index, name) {
        return Some((uri, &doc.text, &doc.lines, decl));
    }
    doc.included.iter().find_map(|f| {
        index::declaration(&f.index, name).map(|decl| (&f.uri, f.text.as_str(), &f.lines, decl))
    })
}

fn json<T: serde::Serialize>(value: T) -> serde_json::Value {
    serde_json::to_value(value).unwrap_or(serde_json::Value::Null)
}

/// The planner and the compiler on a clean program, and what they say
/// published with the checker's diagnostics if the document is still at
/// `version`; each part's predecessors kept for hover.
fn background(
    file: SourceFile,
    uri: Uri,
    version: i32,
    lines: Lines,
    quick: Vec<Diagnostic>,
    sender: crossbeam_channel::Sender<Message>,
    shared: Shared,
) {
    let key = uri.as_str().to_string();
    let current = |shared: &Shared| {
        shared
            .lock()
            .is_ok_and(|s| s.get(&key).is_some_and(|b| b.latest == version))
    };
    std::thread::sleep(SETTLE);
    if !current(&shared) {
        return;
    }
    let mut before: HashMap<String, Vec<String>> = HashMap::new();
    let slow = match crate::planned(&file) {
        Ok((model, scene, plan, mut diags)) => {
            for (i, p) in model.parts.iter().enumerate() {
                // Every part before it, not only the direct ones.
                let mut seen = vec![false; model.parts.len()];
                let mut todo = plan.poset.preds[i].clone();
                while let Some(j) = todo.pop() {
                    if !std::mem::replace(&mut seen[j], true) {
                        todo.extend(&plan.poset.preds[j]);
                    }
                }
                let preds = (0..model.parts.len())
                    .filter(|&j| seen[j])
                    .map(|j| model.parts[j].name.clone())
                    .collect();
                before.insert(p.name.clone(), preds);
            }
            if let Err(errors) = crate::traj::lower(&model, &scene) {
                diags.extend(diagnostics::boxed(errors));
            }
            diags
        }
        Err(diags) => diags,
    };
    let Ok(mut shared) = shared.lock() else {
        return;
    };
    let Some(entry) = shared.get_mut(&key).filter(|b| b.latest == version) else {
        // Changed (or closed) meanwhile: what was found is of an old text.
        return;
    };
    let mut all = quick.clone();
    // The checker's diagnostics are already among those of planning.
    for d in to_lsp(&file, &uri, &lines, &slow) {
        if !all.contains(&d) {
            all.push(d);
        }
    }
    entry.version = version;
    entry.before = before;
    drop(shared);
    publish(&sender, &uri, all, Some(version));
}

fn publish(
    sender: &crossbeam_channel::Sender<Message>,
    uri: &Uri,
    diagnostics: Vec<Diagnostic>,
    version: Option<i32>,
) {
    let params = PublishDiagnosticsParams {
        uri: uri.clone(),
        diagnostics,
        version,
    };
    let _ = sender.send(Message::Notification(Notification::new(
        "textDocument/publishDiagnostics".into(),
        params,
    )));
}

/// The checker's diagnostics as the protocol's: those in an included file
/// are shown at the top of the document, naming the file.
fn to_lsp(
    file: &SourceFile,
    uri: &Uri,
    lines: &Lines,
    diags: &[BoxedDiagnostic],
) -> Vec<Diagnostic> {
    diagnostics::to_json(file, diags)
        .into_iter()
        .map(|d| {
            let here = d.file == file.name;
            let range = match d.span {
                Some(span) if here => lines.range(&file.text, (span[0], span[1])),
                _ => Range::default(),
            };
            let mut message = if here {
                d.message
            } else {
                format!("{}: {}", d.file, d.message)
            };
            if let Some(help) = &d.help {
                message.push_str(&format!("\nhelp: {help}"));
            }
            let related = d
                .labels
                .iter()
                .filter(|_| here)
                .filter_map(|l| {
                    Some(DiagnosticRelatedInformation {
                        location: Location {
                            uri: uri.clone(),
                            range: lines.range(&file.text, (l.span[0], l.span[1])),
                        },
                        message: l.message.clone()?,
                    })
                })
                .collect::<Vec<_>>();
            Diagnostic {
                range,
                severity: Some(match d.severity {
                    "warning" => DiagnosticSeverity::WARNING,
                    "advice" => DiagnosticSeverity::HINT,
                    _ => DiagnosticSeverity::ERROR,
                }),
                code: d.code.map(NumberOrString::String),
                source: Some("asmc".into()),
                message,
                related_information: (!related.is_empty()).then_some(related),
                ..Diagnostic::default()
            }
        })
        .collect()
}

/// What hover and the background need of each part.
fn facts(model: &crate::sema::Model, scene: &crate::geom::Scene) -> HashMap<String, PartFacts> {
    model
        .parts
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let form = &scene.parts[i];
            let supports = model
                .program
                .tasks
                .get(i)
                .map(|t| {
                    t.placement
                        .supports
                        .iter()
                        .map(|s| match s {
                            crate::sema::model::Support::Table => model.table.name.clone(),
                            crate::sema::model::Support::Part(q) => model.parts[q.0].name.clone(),
                        })
                        .collect()
                })
                .unwrap_or_default();
            let facts = PartFacts {
                volume: form.volume(),
                footprint: scene.footprints[i].area(),
                supports,
                prisms: form.stack().is_some(),
            };
            (p.name.clone(), facts)
        })
        .collect()
}

/// A quantity written with its unit under the cursor, `12.5 mm`, in SI.
fn quantity_at(text: &str, offset: usize) -> Option<String> {
    use crate::syntax::grammar::{AsmParser, Rule};
    use pest::Parser;
    let mut found = None;
    // The file's own units (`units mm deg`), by dimension.
    let mut units: Vec<String> = Vec::new();
    let mut stack: Vec<pest::iterators::Pair<'_, Rule>> =
        AsmParser::parse(Rule::file, text).ok()?.collect();
    while let Some(pair) = stack.pop() {
        if pair.as_rule() == Rule::units_decl {
            units.extend(
                (pair.clone().into_inner())
                    .filter(|u| u.as_rule() == Rule::unit)
                    .map(|u| u.as_str().to_string()),
            );
        }
        let span = pair.as_span();
        if span.start() > offset || offset > span.end() {
            continue;
        }
        if pair.as_rule() == Rule::literal {
            found = Some(pair.clone());
        }
        stack.extend(pair.into_inner());
    }
    let mut parts = found?.into_inner();
    let number: f64 = parts.next()?.as_str().parse().ok()?;
    let unit = parts.next()?.as_str().to_string();
    let (base, rate) = unit.split_once('/').unwrap_or((unit.as_str(), ""));
    // The language's own units and factors (`sema::units`).
    let scale = |u: &str| {
        let b = crate::syntax::ast::BaseUnit::from_symbol(u)?;
        let dimension = crate::sema::units::Dimension::of(b);
        Some((crate::sema::units::factor(b), dimension.si_symbol()))
    };
    let (factor, si) = scale(base)?;
    let per = if rate.is_empty() {
        String::new()
    } else {
        format!("/{rate}")
    };
    let value = number * factor;
    let mut out = format!(
        "`{} {unit}` = {} {si}{per}",
        crate::base::rounded(number, 6),
        crate::base::rounded(value, 6)
    );
    // In the file's unit of the same dimension, where it is another.
    if let Some((own, own_factor)) = units
        .iter()
        .filter_map(|u| scale(u).map(|(f, s)| (u, f, s)))
        .find(|(u, _, s)| *s == si && u.as_str() != base)
        .map(|(u, f, _)| (u, f))
    {
        out.push_str(&format!(
            " = {} {own}{per} (the file's unit)",
            crate::base::rounded(value / own_factor, 6)
        ));
    }
    Some(out)
}

fn completion_kind(kind: Kind) -> CompletionItemKind {
    match kind {
        Kind::Constant => CompletionItemKind::CONSTANT,
        Kind::Frame => CompletionItemKind::VARIABLE,
        Kind::Solid | Kind::Part => CompletionItemKind::CLASS,
        Kind::Workcell | Kind::Program => CompletionItemKind::MODULE,
        Kind::Table | Kind::Robot | Kind::Gripper => CompletionItemKind::STRUCT,
        Kind::Joint => CompletionItemKind::FIELD,
        Kind::Task => CompletionItemKind::FUNCTION,
    }
}

fn symbol_kind(kind: Kind) -> SymbolKind {
    match kind {
        Kind::Constant => SymbolKind::CONSTANT,
        Kind::Frame => SymbolKind::VARIABLE,
        Kind::Solid | Kind::Part => SymbolKind::CLASS,
        Kind::Workcell => SymbolKind::MODULE,
        Kind::Program => SymbolKind::NAMESPACE,
        Kind::Table | Kind::Robot | Kind::Gripper => SymbolKind::OBJECT,
        Kind::Joint => SymbolKind::FIELD,
        Kind::Task => SymbolKind::FUNCTION,
    }
}

/// The path of a `file:` URI (percent escapes decoded), else the URI itself.
fn path_of(uri: &Uri) -> String {
    let s = uri.as_str();
    let Some(rest) = s.strip_prefix("file://") else {
        return s.to_string();
    };
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%'
            && let Some(hex) = rest.get(i + 1..i + 3)
            && let Ok(b) = u8::from_str_radix(hex, 16)
        {
            out.push(b);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Where the lines of a text start, for the protocol's positions (lines and
/// UTF-16 code units).
#[derive(Clone)]
struct Lines {
    starts: Vec<usize>,
}

impl Lines {
    fn new(text: &str) -> Lines {
        let mut starts = vec![0];
        starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        Lines { starts }
    }

    fn position(&self, text: &str, offset: usize) -> Position {
        let offset = offset.min(text.len());
        let line = self.starts.partition_point(|&s| s <= offset) - 1;
        let start = self.starts[line];
        let character = text
            .get(start..offset)
            .map_or(0, |s| s.encode_utf16().count());
        Position::new(line as u32, character as u32)
    }

    fn range(&self, text: &str, span: (usize, usize)) -> Range {
        Range::new(self.position(text, span.0), self.position(text, span.1))
    }

    fn offset(&self, text: &str, p: Position) -> usize {
        let Some(&start) = self.starts.get(p.line as usize) else {
            return text.len();
        };
        let end = self
            .starts
            .get(p.line as usize + 1)
            .copied()
            .unwrap_or(text.len());
        let mut units = 0u32;
        for (i, c) in text[start..end].char_indices() {
            if units >= p.character {
                return start + i;
            }
            units += c.len_utf16() as u32;
        }
        end.min(text.len())
    }
}
