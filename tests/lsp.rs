//! `asmc lsp` driven as an editor drives it: JSON-RPC over the server's
//! standard input and output (`Content-Length` framing), through initialize,
//! didOpen, a change that introduces an error and one that removes it,
//! hover, definition, references, rename, formatting, completion, the
//! outline, shutdown and exit.

use serde_json::{Value, json};
use std::io::{BufRead, BufReader, Read, Write};
use std::path::Path;
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};

struct Client {
    child: Child,
    input: ChildStdin,
    output: BufReader<ChildStdout>,
    next: i64,
}

impl Client {
    fn start() -> Client {
        let mut child = Command::new(env!("CARGO_BIN_EXE_asmc"))
            .arg("lsp")
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("asmc lsp starts");
        let input = child.stdin.take().expect("stdin");
        let output = BufReader::new(child.stdout.take().expect("stdout"));
        Client {
            child,
            input,
            output,
            next: 1,
        }
    }

    fn send(&mut self, message: Value) {
        let body = message.to_string();
        write!(self.input, "Content-Length: {}\r\n\r\n{body}", body.len()).expect("sent");
        self.input.flush().expect("flushed");
    }

    fn receive(&mut self) -> Value {
        let mut length = 0usize;
        loop {
            let mut line = String::new();
            assert!(
                self.output.read_line(&mut line).expect("a header") > 0,
                "the server closed"
            );
            let line = line.trim_end();
            if line.is_empty() {
                break;
            }
            if let Some(n) = line.strip_prefix("Content-Length: ") {
                length = n.parse().expect("a length");
            }
        }
        let mut body = vec![0u8; length];
        self.output.read_exact(&mut body).expect("a body");
        serde_json::from_slice(&body).expect("JSON")
    }

    /// A request's result; notifications that come first are skipped.
    fn request(&mut self, method: &str, params: Value) -> Value {
        let id = self.next;
        self.next += 1;
        self.send(json!({"jsonrpc": "2.0", "id": id, "method": method, "params": params}));
        loop {
            let m = self.receive();
            if m["id"] == json!(id) {
                assert!(m.get("error").is_none(), "{method}: {m}");
                return m["result"].clone();
            }
        }
    }

    fn notify(&mut self, method: &str, params: Value) {
        self.send(json!({"jsonrpc": "2.0", "method": method, "params": params}));
    }

    /// The next diagnostics published for version `version`, the last of
    /// that version when several come (the checker's, then the planner's).
    fn diagnostics(&mut self, version: i64, complete: bool) -> Vec<Value> {
        loop {
            let m = self.receive();
            if m["method"] == "textDocument/publishDiagnostics"
                && m["params"]["version"] == json!(version)
            {
                let d = m["params"]["diagnostics"]
                    .as_array()
                    .cloned()
                    .unwrap_or_default();
                // A clean check is followed by the background's answer.
                if !complete || !d.is_empty() {
                    return d;
                }
                let next = self.receive();
                if next["method"] == "textDocument/publishDiagnostics" {
                    return next["params"]["diagnostics"]
                        .as_array()
                        .cloned()
                        .unwrap_or_default();
                }
            }
        }
    }
}

fn codes(diagnostics: &[Value]) -> Vec<String> {
    diagnostics
        .iter()
        .map(|d| d["code"].as_str().unwrap_or("").to_string())
        .collect()
}

#[test]
fn an_editor_session() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/sample4.asm");
    let uri = format!("file://{}", path.display());
    let text = std::fs::read_to_string(&path).expect("sample4");
    let mut c = Client::start();
    let init = c.request(
        "initialize",
        json!({"processId": null, "rootUri": null, "capabilities": {}}),
    );
    assert_eq!(init["capabilities"]["hoverProvider"], json!(true));
    assert_eq!(init["capabilities"]["textDocumentSync"], json!(1));
    c.notify("initialized", json!({}));

    c.notify(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": uri, "languageId": "asmc", "version": 1, "text": text}}),
    );
    // Clean: nothing from the checker, nothing from the planner and compiler.
    assert_eq!(codes(&c.diagnostics(1, true)), Vec::<String>::new());

    // `pick P9`: an undefined name, at its line, with a suggestion.
    let broken = text.replacen("pick P4", "pick P9", 1);
    c.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": uri, "version": 2}, "contentChanges": [{"text": broken}]}),
    );
    let d = c.diagnostics(2, false);
    assert!(codes(&d).contains(&"asmc::E0101".to_string()), "{d:?}");
    let line = broken[..broken.find("pick P9").expect("the error")]
        .matches('\n')
        .count();
    let at = d
        .iter()
        .find(|d| d["code"] == "asmc::E0101")
        .expect("E0103");
    assert_eq!(at["range"]["start"]["line"], json!(line));
    assert!(at["message"].as_str().unwrap_or("").contains("P9"), "{at}");

    // Mended: clean again.
    c.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": uri, "version": 3}, "contentChanges": [{"text": text}]}),
    );
    assert_eq!(codes(&c.diagnostics(3, true)), Vec::<String>::new());

    // Hover on P3 where it is placed: a part, its volume, its supports, and
    // what must come before it (the planner's answer).
    let place = text.find("place P3").expect("place P3") + "place ".len();
    let (pl, pc) = position(&text, place);
    let hover = c.request(
        "textDocument/hover",
        json!({"textDocument": {"uri": uri}, "position": {"line": pl, "character": pc}}),
    );
    let value = hover["contents"]["value"]
        .as_str()
        .unwrap_or("")
        .to_string();
    assert!(value.contains("part `P3`"), "{value}");
    // 120 × 40 × 10 less a hole of r 5 (the 48-gon within 0.01 mm).
    assert!(value.contains("volume 47"), "{value}");
    assert!(value.contains("rests on P1, P2"), "{value}");
    assert!(value.contains("after P1, P2"), "{value}");

    // Definition of P3 from its use: the `part P3` line.
    let def = c.request(
        "textDocument/definition",
        json!({"textDocument": {"uri": uri}, "position": {"line": pl, "character": pc}}),
    );
    let decl_line = text[..text.find("part P3").expect("part P3")]
        .matches('\n')
        .count();
    assert_eq!(def["range"]["start"]["line"], json!(decl_line));

    // References of P3: its declaration, its stock, its pick, move and place.
    let refs = c.request(
        "textDocument/references",
        json!({"textDocument": {"uri": uri}, "position": {"line": pl, "character": pc},
               "context": {"includeDeclaration": true}}),
    );
    // (The comments that name P3 are not references.)
    let expected = 5;
    assert_eq!(refs.as_array().map(Vec::len), Some(expected), "{refs}");

    // Rename P3 to Bar: an edit at each reference; a keyword is refused.
    let edit = c.request(
        "textDocument/rename",
        json!({"textDocument": {"uri": uri}, "position": {"line": pl, "character": pc}, "newName": "Bar"}),
    );
    assert_eq!(
        edit["changes"][&uri].as_array().map(Vec::len),
        Some(expected)
    );
    c.send(json!({"jsonrpc": "2.0", "id": 99, "method": "textDocument/rename",
        "params": {"textDocument": {"uri": uri}, "position": {"line": pl, "character": pc}, "newName": "box"}}));
    let refused = loop {
        let m = c.receive();
        if m["id"] == json!(99) {
            break m;
        }
    };
    assert!(
        refused["error"]["message"]
            .as_str()
            .unwrap_or("")
            .contains("not a name"),
        "{refused}"
    );

    // Formatting a messy text: one edit, the canonical form.
    let messy = text.replacen(
        "part P1 = box(40, 40, 20)",
        "part   P1=box( 40,40 , 20 )",
        1,
    );
    c.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": uri, "version": 4}, "contentChanges": [{"text": messy}]}),
    );
    let edits = c.request(
        "textDocument/formatting",
        json!({"textDocument": {"uri": uri}, "options": {"tabSize": 2, "insertSpaces": true}}),
    );
    let formatted = edits[0]["newText"].as_str().unwrap_or("");
    assert!(
        formatted.contains("part P1 = box(40, 40, 20)"),
        "{formatted}"
    );

    // Completion: keywords, the file's names, units.
    let items = c.request(
        "textDocument/completion",
        json!({"textDocument": {"uri": uri}, "position": {"line": 0, "character": 0}}),
    );
    let labels: Vec<&str> = items
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(|i| i["label"].as_str())
        .collect();
    for want in ["place", "mesh", "P4", "Sample", "mm"] {
        assert!(labels.contains(&want), "{want} in {labels:?}");
    }

    // The outline: the parts, the workcell, the program and its tasks.
    let symbols = c.request(
        "textDocument/documentSymbol",
        json!({"textDocument": {"uri": uri}}),
    );
    let names: Vec<&str> = symbols
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(|s| s["name"].as_str())
        .collect();
    assert_eq!(
        names,
        [
            "P1", "P2", "P3", "P4", "Cell", "Table", "Arm", "theta1", "a2", "d3", "roll", "Grip",
            "Sample", "AT1", "AT2", "AT3", "AT4"
        ]
    );

    // A program that includes its cell: a name the cell declares goes to
    // the cell's file; a quantity's hover gives it in SI.
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/sample4-parametric.asm");
    let uri2 = format!("file://{}", path.display());
    let text2 = std::fs::read_to_string(&path).expect("sample4-parametric");
    c.notify(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": uri2, "languageId": "asmc", "version": 1, "text": text2}}),
    );
    assert_eq!(codes(&c.diagnostics(1, false)), Vec::<String>::new());
    let table = text2.find("on Table").expect("a place on the table") + "on ".len();
    let (tl, tc) = position(&text2, table);
    let def = c.request(
        "textDocument/definition",
        json!({"textDocument": {"uri": uri2}, "position": {"line": tl, "character": tc}}),
    );
    assert!(
        def["uri"]
            .as_str()
            .unwrap_or("")
            .ends_with("examples/cells/thesis.asm"),
        "{def}"
    );
    let cell = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/cells/thesis.asm"),
    )
    .expect("the cell");
    let table_line = cell[..cell.find("table Table").expect("table")]
        .matches('\n')
        .count();
    assert_eq!(def["range"]["start"]["line"], json!(table_line));
    let carry = text2.find("80 mm").expect("carry");
    let (cl, cc) = position(&text2, carry);
    let hover = c.request(
        "textDocument/hover",
        json!({"textDocument": {"uri": uri2}, "position": {"line": cl, "character": cc}}),
    );
    assert_eq!(hover["contents"]["value"], "`80 mm` = 0.08 m");

    // Semantic tokens: the first line of sample4 is a comment, and on the
    // `part P1` line the keyword, then P1 as a type (legend index 4).
    let legend = &init["capabilities"]["semanticTokensProvider"]["legend"]["tokenTypes"];
    assert_eq!(legend[0], "keyword");
    assert_eq!(legend[4], "type");
    let tokens = c.request(
        "textDocument/semanticTokens/full",
        json!({"textDocument": {"uri": uri}}),
    );
    let data: Vec<u64> = tokens["data"]
        .as_array()
        .expect("data")
        .iter()
        .filter_map(Value::as_u64)
        .collect();
    let first = text
        .lines()
        .next()
        .expect("a first line")
        .encode_utf16()
        .count() as u64;
    assert_eq!(data[..5], [0, 0, first, 1, 0], "the first line, a comment");
    let mut line = 0;
    let mut decoded = Vec::new();
    for t in data.chunks(5) {
        line += t[0];
        decoded.push((line, t[2], t[3]));
    }
    let part_line = text[..text.find("part P1").expect("part P1")]
        .matches('\n')
        .count() as u64;
    let on_it: Vec<(u64, u64)> = decoded
        .iter()
        .filter(|t| t.0 == part_line)
        .map(|t| (t.1, t.2))
        .take(2)
        .collect();
    assert_eq!(on_it, [(4, 0), (2, 4)], "`part` a keyword, `P1` a type");

    let _ = c.request("shutdown", Value::Null);
    c.notify("exit", Value::Null);
    let status = c.child.wait().expect("exits");
    assert!(status.success(), "{status}");
}

/// The protocol's position (line, UTF-16 column) of a byte offset.
fn position(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset];
    let line = before.matches('\n').count();
    let start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, before[start..].encode_utf16().count())
}
