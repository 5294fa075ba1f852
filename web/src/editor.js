// The editor of `blk serve`: CodeMirror 6 with blk highlighting (keywords
// and builtins come from the server, which takes them from the language's
// own tables) and diagnostics shown as lint marks. Bundled by
// `npm run build` into dist/editor.js as the global `BlkEditor`.
import { EditorState } from "@codemirror/state";
import {
  EditorView, keymap, lineNumbers, highlightActiveLine, drawSelection,
} from "@codemirror/view";
import { defaultKeymap, history, historyKeymap } from "@codemirror/commands";
import {
  StreamLanguage, syntaxHighlighting, defaultHighlightStyle, bracketMatching,
} from "@codemirror/language";
import { linter, lintGutter, setDiagnostics } from "@codemirror/lint";

/// A stream tokenizer for blk: `#` comments, strings, numbers, keywords,
/// builtin calls, names.
function blkLanguage(keywords, builtins) {
  const kw = new Set(keywords);
  const fns = new Set(builtins);
  return StreamLanguage.define({
    name: "blk",
    token(stream) {
      if (stream.eatSpace()) return null;
      if (stream.match("#")) { stream.skipToEnd(); return "comment"; }
      if (stream.match(/^"[^"\n]*"?/)) return "string";
      if (stream.match(/^(\d+(\.(?!\.)\d*)?|\.\d+)([eE][+-]?\d+)?/)) return "number";
      const word = stream.match(/^[A-Za-z_][A-Za-z0-9_]*/);
      if (word) {
        const w = word[0];
        if (kw.has(w)) return "keyword";
        if (fns.has(w) && stream.peek() === "(") return "atom";
        return "variableName";
      }
      if (stream.match(/^(\.\.=?|==|!=|<=|>=|[-+*\/=<>])/)) return "operator";
      stream.next();
      return null;
    },
    languageData: { commentTokens: { line: "#" } },
  });
}

export function create(parent, doc, options) {
  const { keywords = [], builtins = [], onChange = () => {}, onSave = () => {} } = options || {};
  const view = new EditorView({
    parent,
    state: EditorState.create({
      doc,
      extensions: [
        lineNumbers(), history(), drawSelection(), highlightActiveLine(), bracketMatching(),
        blkLanguage(keywords, builtins),
        syntaxHighlighting(defaultHighlightStyle),
        lintGutter(),
        // diagnostics are pushed from the server; the linter itself adds none
        linter(() => [], { delay: 1e9 }),
        keymap.of([
          { key: "Mod-s", preventDefault: true, run: (v) => { onSave(v.state.doc.toString()); return true; } },
          ...defaultKeymap, ...historyKeymap,
        ]),
        EditorView.updateListener.of((u) => {
          if (u.docChanged && !u.transactions.some((t) => t.annotation(external))) {
            onChange(u.state.doc.toString());
          }
        }),
        EditorView.theme({ "&": { height: "100%" }, ".cm-scroller": { fontFamily: "monospace" } }),
      ],
    }),
  });
  return {
    view,
    text: () => view.state.doc.toString(),
    /// Replaces the text (a save on disk by another editor) without
    /// counting as an edit.
    setText(text) {
      if (text === view.state.doc.toString()) return;
      view.dispatch({
        changes: { from: 0, to: view.state.doc.length, insert: text },
        annotations: external.of(true),
      });
    },
    /// [{from, to, severity, message}] in UTF-16 offsets.
    setDiagnostics(list) {
      const len = view.state.doc.length;
      const clamp = (x) => Math.max(0, Math.min(len, x));
      view.dispatch(setDiagnostics(view.state, list.map((d) => ({
        from: clamp(d.from), to: Math.max(clamp(d.from), clamp(d.to)),
        severity: d.severity === "warning" ? "warning" : "error",
        message: d.message, source: d.code,
      }))));
    },
  };
}

import { Annotation } from "@codemirror/state";
const external = Annotation.define();
