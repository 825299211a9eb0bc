// The VS Code client of `asmc lsp`. `.asm` is also the extension of assembler
// sources, so a `.asm` file is taken as an asmc program only when its text is
// one: its first meaningful line is an asmc declaration (`units mm deg`,
// `include "…"`, `part P = …`, `solid`, `const`, `frame`, `workcell`,
// `program`), checked on open; every other `.asm` file keeps its language.
// Loaded outside VS Code (by test/detect.js) only the detection is used.
let vscode, LanguageClient;
try {
  vscode = require("vscode");
  ({ LanguageClient } = require("vscode-languageclient/node"));
} catch (_) {
  vscode = undefined;
}

const DECLARATION = /^\s*(units\s+(mm|cm|m|deg|rad|s|ms)\b|include\s+"|(part|solid)\s+[A-Za-z_]\w*\s*=|const\s+[A-Za-z_]\w*\s*=|frame\s+[A-Za-z_]\w*\s+at\b|workcell\s+[A-Za-z_]\w*\s*\{|program\s+[A-Za-z_]\w*\s+on\b)/;

/** Whether a document's text is an asmc program: comments and blank lines
 * skipped, the first other line is a declaration. */
function isAsmcProgram(text) {
  for (const line of text.split(/\r?\n/, 200)) {
    const t = line.trim();
    if (t === "" || t.startsWith("//")) continue;
    return DECLARATION.test(line);
  }
  return false;
}

function claim(document) {
  const config = vscode.workspace.getConfiguration("asmc");
  if (!config.get("claimAsmFiles", true)) return;
  if (document.languageId === "asmc" || !document.fileName.endsWith(".asm")) return;
  if (isAsmcProgram(document.getText())) {
    vscode.languages.setTextDocumentLanguage(document, "asmc");
  }
}

let client;

function activate(context) {
  vscode.workspace.textDocuments.forEach(claim);
  context.subscriptions.push(vscode.workspace.onDidOpenTextDocument(claim));
  const command = vscode.workspace.getConfiguration("asmc").get("path", "asmc");
  client = new LanguageClient(
    "asmc",
    "asmc",
    { command, args: ["lsp"] },
    { documentSelector: [{ scheme: "file", language: "asmc" }, { scheme: "untitled", language: "asmc" }] }
  );
  client.start();
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate, isAsmcProgram };
