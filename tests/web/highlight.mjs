// The TextMate grammar of editors/vscode against the language's own
// grammar, run by tests/editors.rs:
//   node tests/web/highlight.mjs GRAMMAR TOKENS.json
// TOKENS.json: [{file, text, tokens: [[start, end, kind], …]}] from
// `blkmesh::syntax::tokens` (UTF-16 offsets). Every token of the pest
// grammar must get the matching TextMate scope, no text outside comments
// and blanks may be left unscoped, and no comment may hide a token.
import fs from "node:fs";
import { createRequire } from "node:module";
const require = createRequire(import.meta.url);
const web = new URL("../../web/node_modules/", import.meta.url).pathname;
const vsctm = require(web + "vscode-textmate/release/main.js");
const oniguruma = require(web + "vscode-oniguruma/release/main.js");

const [grammarPath, tokensPath] = process.argv.slice(2);
await oniguruma.loadWASM(fs.readFileSync(web + "vscode-oniguruma/release/onig.wasm").buffer);
const registry = new vsctm.Registry({
  onigLib: Promise.resolve({
    createOnigScanner: (p) => new oniguruma.OnigScanner(p),
    createOnigString: (s) => new oniguruma.OnigString(s),
  }),
  loadGrammar: async () => vsctm.parseRawGrammar(fs.readFileSync(grammarPath, "utf8"), grammarPath),
});
const grammar = await registry.loadGrammar("source.blk");
const want = {
  keyword: "keyword.", number: "constant.numeric", string: "string.quoted",
  function: "entity.name.function", member: "variable.other.member", name: "variable.other.blk",
};
const problems = [];
let checked = 0, files = 0;
for (const { file, text, tokens } of JSON.parse(fs.readFileSync(tokensPath, "utf8"))) {
  files++;
  // the scopes of every UTF-16 unit
  const scopes = new Array(text.length).fill(null);
  let state = vsctm.INITIAL, offset = 0;
  for (const line of text.split("\n")) {
    const r = grammar.tokenizeLine(line, state);
    for (const t of r.tokens) {
      for (let i = t.startIndex; i < t.endIndex; i++) scopes[offset + i] = t.scopes;
    }
    state = r.ruleStack;
    offset += line.length + 1;
  }
  const scopeAt = (i) => (scopes[i] || []).slice(1).join(" ");
  for (const [start, end, kind] of tokens) {
    for (let i = start; i < end; i++) {
      const s = scopeAt(i);
      if (!s.includes(want[kind])) {
        problems.push(`${file}: ${kind} ${JSON.stringify(text.slice(start, end))} at ${start} is scoped "${s}"`);
        break;
      }
    }
    checked++;
  }
  // nothing but blanks is left unscoped
  for (let i = 0; i < text.length; i++) {
    if (!/\s/.test(text[i]) && scopeAt(i) === "") {
      problems.push(`${file}: ${JSON.stringify(text[i])} at ${i} has no scope`);
      break;
    }
  }
}
console.log(JSON.stringify({ files, checked, problems: problems.slice(0, 50), count: problems.length }));
process.exit(problems.length ? 1 : 0);
