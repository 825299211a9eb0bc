// Run by .ci/run when node is there: every shipped example is detected as an
// asmc program and assembler sources are not; the TextMate grammar is valid
// JSON and highlights every keyword of docs/language.md, section 10.
//   node editors/vscode/test/detect.js
const fs = require("fs");
const path = require("path");
const { isAsmcProgram } = require("../extension.js");
const root = path.join(__dirname, "..", "..", "..");
let failed = 0;
const check = (what, ok) => {
  console.log((ok ? "ok    " : "WRONG ") + what);
  if (!ok) failed++;
};
const examples = path.join(root, "examples");
for (const f of fs.readdirSync(examples).filter((f) => f.endsWith(".asm"))) {
  check(`examples/${f} is an asmc program`, isAsmcProgram(fs.readFileSync(path.join(examples, f), "utf8")));
}
const assembler = {
  "x86 NASM": "section .text\nglobal _start\n_start:\n    mov eax, 1\n",
  "x86 with ; comments": "; the entry\n\tmov ax, bx\n",
  "AArch64 GAS with // comments": "// start\n.text\n.global main\nmain:\n    ret\n",
  "MASM": "TITLE hello\n.model small\n.code\n",
};
for (const [name, text] of Object.entries(assembler)) {
  check(`${name} is not`, !isAsmcProgram(text));
}
const grammar = JSON.parse(fs.readFileSync(path.join(__dirname, "..", "syntaxes", "asmc.tmLanguage.json"), "utf8"));
const docs = fs.readFileSync(path.join(root, "docs", "language.md"), "utf8");
const section = docs.slice(docs.indexOf("## 10. Keywords"));
const keywords = section.split("```text")[1].split("```")[0].split(/\s+/).filter(Boolean);
const re = new RegExp(grammar.repository.keyword.match);
const missing = keywords.filter((k) => !new RegExp(`^(?:${grammar.repository.keyword.match})$`).test(k));
check(`the grammar highlights all ${keywords.length} keywords`, missing.length === 0 && re.test("place"));
process.exit(failed ? 1 : 0);
