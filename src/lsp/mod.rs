//! `blk lsp`: a language server on standard input and output (JSON-RPC,
//! the Language Server Protocol), for any editor with an LSP client.
//!
//! Every open script is checked as `blk check` checks it (no mesh, no
//! file) after each change, and its diagnostics are published with their
//! codes, spans, labels and help. On top: hover (a keyword's, builtin's,
//! template's or objective's summary from the one tables in
//! `crate::names` and `eval::BUILTINS`; a bound name's `print` text),
//! go to definition (the statement that binds a name), completion
//! (keywords, builtins, templates, objectives, the script's names, members
//! after `.`), code actions (the fixes a diagnostic proposes: a misspelt
//! word, the nearest feasible divisions) and whole-document formatting
//! (`blk fmt`). See docs/editors.md.

mod text;

use crate::diag::{Diagnostic, Severity};
use crate::eval::{Options, Session};
use lsp_server::{Connection, ErrorCode, Message, Notification, Request, RequestId, Response};
use serde_json::{json, Value as Json};
use std::collections::BTreeMap;
use std::path::PathBuf;
use text::{byte_at, position_at, word_at, Word};

/// Runs the server on standard input and output until the client asks it
/// to exit.
pub fn run() -> Result<(), Box<dyn std::error::Error + Send + Sync>> {
    let (connection, io) = Connection::stdio();
    let capabilities = json!({
        "positionEncoding": "utf-16",
        "textDocumentSync": {"openClose": true, "change": 1, "save": {"includeText": false}},
        "hoverProvider": true,
        "definitionProvider": true,
        "completionProvider": {"triggerCharacters": ["."]},
        "codeActionProvider": {"codeActionKinds": ["quickfix"]},
        "documentFormattingProvider": true,
    });
    let (id, _params) = connection.initialize_start()?;
    connection.initialize_finish(
        id,
        json!({
            "capabilities": capabilities,
            "serverInfo": {"name": "blk", "version": env!("CARGO_PKG_VERSION")},
        }),
    )?;
    let mut server = Server::default();
    for msg in &connection.receiver {
        match msg {
            Message::Request(req) => {
                if connection.handle_shutdown(&req)? {
                    break;
                }
                let resp = server.request(req);
                connection.sender.send(Message::Response(resp))?;
            }
            Message::Notification(n) => {
                for out in server.notification(n) {
                    connection.sender.send(Message::Notification(out))?;
                }
            }
            Message::Response(_) => {}
        }
    }
    drop(connection);
    io.join()?;
    Ok(())
}

/// An open script and what its last check found.
struct Document {
    text: String,
    diagnostics: Vec<Diagnostic>,
    /// The session after the check (names for completion, values for
    /// hover).
    session: Session,
}

#[derive(Default)]
struct Server {
    documents: BTreeMap<String, Document>,
}

impl Server {
    fn notification(&mut self, n: Notification) -> Vec<Notification> {
        let uri = n.params["textDocument"]["uri"]
            .as_str()
            .unwrap_or_default()
            .to_string();
        match n.method.as_str() {
            "textDocument/didOpen" => {
                let text = n.params["textDocument"]["text"]
                    .as_str()
                    .unwrap_or_default();
                vec![self.check(&uri, text.to_string())]
            }
            "textDocument/didChange" => {
                // full sync: the last change holds the whole text
                let Some(text) = n.params["contentChanges"]
                    .as_array()
                    .and_then(|c| c.last())
                    .and_then(|c| c["text"].as_str())
                else {
                    return vec![];
                };
                vec![self.check(&uri, text.to_string())]
            }
            "textDocument/didSave" => {
                // files the script reads may have changed: check again
                match self.documents.get(&uri).map(|d| d.text.clone()) {
                    Some(text) => vec![self.check(&uri, text)],
                    None => vec![],
                }
            }
            "textDocument/didClose" => {
                self.documents.remove(&uri);
                vec![publish(&uri, vec![])]
            }
            _ => vec![],
        }
    }

    /// Checks a script's new text and gives its diagnostics to publish.
    fn check(&mut self, uri: &str, text: String) -> Notification {
        let path = text::file_path(uri);
        let dir = path
            .as_ref()
            .and_then(|p| p.parent())
            .map_or_else(|| PathBuf::from("."), |d| d.to_path_buf());
        let mut session = Session::new(Options {
            out_dir: std::env::temp_dir(),
            check_only: true,
            source_dir: dir.clone(),
            project_dir: dir,
            script_file: path.clone(),
            module_names_with_project_dir: false,
            ..Options::default()
        });
        let name = path.as_ref().and_then(|p| p.file_name()).map_or_else(
            || "script.blk".to_string(),
            |n| n.to_string_lossy().into_owned(),
        );
        let diagnostics = session.run_named(&name, &text);
        let published = diagnostics
            .iter()
            .map(|d| lsp_diagnostic(d, uri, &text))
            .collect();
        self.documents.insert(
            uri.to_string(),
            Document {
                text,
                diagnostics,
                session,
            },
        );
        publish(uri, published)
    }

    fn request(&mut self, req: Request) -> Response {
        let uri = req.params["textDocument"]["uri"]
            .as_str()
            .unwrap_or_default()
            .to_string();
        let Some(doc) = self.documents.get(&uri) else {
            return match req.method.as_str() {
                "textDocument/hover" | "textDocument/definition" => {
                    Response::new_ok(req.id, Json::Null)
                }
                "textDocument/completion"
                | "textDocument/codeAction"
                | "textDocument/formatting" => Response::new_ok(req.id, json!([])),
                _ => unknown(req.id, &req.method),
            };
        };
        let at = || byte_at(&doc.text, &req.params["position"]);
        let result = match req.method.as_str() {
            "textDocument/hover" => hover(doc, at()),
            "textDocument/definition" => definition(doc, &uri, at()),
            "textDocument/completion" => completion(doc, at()),
            "textDocument/codeAction" => code_actions(doc, &uri, &req.params),
            "textDocument/formatting" => formatting(doc),
            _ => return unknown(req.id, &req.method),
        };
        Response::new_ok(req.id, result)
    }
}

fn unknown(id: RequestId, method: &str) -> Response {
    Response::new_err(
        id,
        ErrorCode::MethodNotFound as i32,
        format!("blk lsp does not answer {method}"),
    )
}

fn publish(uri: &str, diagnostics: Vec<Json>) -> Notification {
    Notification::new(
        "textDocument/publishDiagnostics".to_string(),
        json!({"uri": uri, "diagnostics": diagnostics}),
    )
}

/// The range of a span of the document (a span in a module is shown at
/// the document's start, its message naming the module).
fn range(text: &str, start: usize, end: usize) -> Json {
    if end > text.len() {
        return json!({"start": {"line": 0, "character": 0}, "end": {"line": 0, "character": 0}});
    }
    json!({"start": position_at(text, start), "end": position_at(text, end.max(start))})
}

fn lsp_diagnostic(d: &Diagnostic, uri: &str, text: &str) -> Json {
    let span = d.primary_span().unwrap_or_default();
    let mut message = d.message.clone();
    if let Some(h) = &d.help {
        message.push_str("\nhelp: ");
        message.push_str(h);
    }
    let related: Vec<Json> = d
        .labels
        .iter()
        .skip(1)
        .filter(|l| l.span.end <= text.len() && !l.text.is_empty())
        .map(|l| {
            json!({
                "location": {"uri": uri, "range": range(text, l.span.start, l.span.end)},
                "message": l.text,
            })
        })
        .collect();
    let mut out = json!({
        "range": range(text, span.start, span.end),
        "severity": match d.severity { Severity::Error => 1, Severity::Warning => 2 },
        "code": d.code,
        "source": "blk",
        "message": message,
    });
    if !related.is_empty() {
        out["relatedInformation"] = Json::Array(related);
    }
    out
}

fn markdown(value: String) -> Json {
    json!({"contents": {"kind": "markdown", "value": value}})
}

fn hover(doc: &Document, at: usize) -> Json {
    let Some(w) = word_at(&doc.text, at) else {
        return Json::Null;
    };
    let text = &doc.text[w.start..w.end];
    let found = match w {
        Word { member: true, .. } => member_doc(text),
        Word { call: true, .. } => builtin_doc(text)
            .or_else(|| template_doc(text))
            .or_else(|| name_doc(doc, text)),
        _ => keyword_doc(text)
            .or_else(|| name_doc(doc, text))
            .or_else(|| template_doc(text))
            .or_else(|| objective_doc(text))
            .or_else(|| builtin_doc(text)),
    };
    match found {
        Some(v) => {
            let mut h = markdown(v);
            h["range"] = range(&doc.text, w.start, w.end);
            h
        }
        None => Json::Null,
    }
}

fn keyword_doc(word: &str) -> Option<String> {
    let k = crate::names::KEYWORDS.iter().find(|k| k.word == word)?;
    Some(format!("**{}** (keyword)\n\n{}", k.word, k.summary))
}

fn builtin_doc(word: &str) -> Option<String> {
    let b = crate::eval::BUILTINS.iter().find(|b| b.name == word)?;
    Some(format!("```blk\n{}\n```\n{}", b.form, b.summary))
}

fn template_doc(word: &str) -> Option<String> {
    let t = crate::names::TEMPLATES.iter().find(|t| t.name == word)?;
    let def = crate::template::TEMPLATES.iter().find(|d| d.name == word);
    // the meaning and position of each entry of n, and what each side gets
    let numbers = def.map_or(String::new(), |d| {
        let sides: Vec<String> = d
            .external
            .iter()
            .enumerate()
            .map(|(k, terms)| {
                let sum: Vec<&str> = terms.iter().map(|&i| d.params[i]).collect();
                format!("N{k} = {}", sum.join(" + "))
            })
            .collect();
        format!(
            "\n\n{} sides; `n = [{}]`; {}",
            d.sides,
            d.params.join(", "),
            sides.join(", ")
        )
    });
    Some(format!(
        "**{}** (template)\n\n{}{numbers}",
        t.name, t.summary
    ))
}

fn objective_doc(word: &str) -> Option<String> {
    let o = crate::names::OBJECTIVES.iter().find(|o| o.name == word)?;
    Some(format!(
        "**{}** (`choose` objective)\n\n{}",
        o.name, o.summary
    ))
}

fn member_doc(word: &str) -> Option<String> {
    let two = crate::eval::BLOCK_MEMBERS.contains(&word);
    let three = crate::build::solid::MEMBERS.contains(&word);
    (two || three).then(|| {
        let of = match (two, three) {
            (true, true) => "a 2D or 3D block",
            (true, false) => "a 2D block",
            _ => "a 3D block",
        };
        format!("**.{word}**: a member of {of}")
    })
}

/// What `print NAME` prints for a bound name, built on a copy of the
/// checked session (the mesh only for this).
fn name_doc(doc: &Document, word: &str) -> Option<String> {
    if !doc.session.names().iter().any(|n| n == word) {
        return None;
    }
    let mut s = doc.session.clone();
    s.options.check_only = false;
    s.options.preview = true;
    let diags = s.run_named("hover", &format!("print {word}\n"));
    let printed = s.take_output();
    if !diags.is_empty() || printed.trim().is_empty() {
        return Some(format!("**{word}**"));
    }
    Some(format!("```\n{}\n```", printed.trim_end()))
}

/// Where each name is first bound: `let`, `block`, `fn`, `param`, a `for`
/// variable (inside loops and function bodies too).
fn definitions(text: &str) -> BTreeMap<String, (usize, usize)> {
    use crate::syntax::{FnBody, StmtKind};
    fn walk(stmts: &[crate::syntax::Stmt], out: &mut BTreeMap<String, (usize, usize)>) {
        for st in stmts {
            let mut bind = |name: &crate::syntax::Ident| {
                out.entry(name.name.clone())
                    .or_insert((name.span.start, name.span.end));
            };
            match &st.kind {
                StmtKind::Let { name, .. } | StmtKind::Param { name, .. } => bind(name),
                StmtKind::Block { target, .. } => bind(&target.name),
                StmtKind::For { var, body, .. } => {
                    bind(var);
                    walk(body, out);
                }
                StmtKind::Fn(def) => {
                    bind(&def.name);
                    if let FnBody::Stmts(body) = &def.body {
                        walk(body, out);
                    }
                }
                _ => {}
            }
        }
    }
    let (program, _) = crate::syntax::parse_program(text);
    let mut out = BTreeMap::new();
    walk(&program.stmts, &mut out);
    out
}

fn definition(doc: &Document, uri: &str, at: usize) -> Json {
    let Some(w) = word_at(&doc.text, at).filter(|w| !w.member) else {
        return Json::Null;
    };
    match definitions(&doc.text).get(&doc.text[w.start..w.end]) {
        Some(&(s, e)) => json!({"uri": uri, "range": range(&doc.text, s, e)}),
        None => Json::Null,
    }
}

/// LSP completion item kinds.
const KIND_FUNCTION: u32 = 3;
const KIND_FIELD: u32 = 5;
const KIND_VARIABLE: u32 = 6;
const KIND_CLASS: u32 = 7;
const KIND_VALUE: u32 = 12;
const KIND_KEYWORD: u32 = 14;

fn completion(doc: &Document, at: usize) -> Json {
    let before = &doc.text[..at.min(doc.text.len())];
    let stem = before
        .rfind(|c: char| !(c.is_alphanumeric() || c == '_'))
        .map_or(before, |i| &before[i + 1..]);
    let after_dot = before[..before.len() - stem.len()].ends_with('.');
    let mut items: Vec<Json> = Vec::new();
    let mut add = |label: &str, kind: u32, detail: &str| {
        if label.starts_with(stem) {
            items.push(json!({"label": label, "kind": kind, "detail": detail}));
        }
    };
    if after_dot {
        for m in crate::eval::BLOCK_MEMBERS {
            add(m, KIND_FIELD, "member of a 2D block");
        }
        for m in crate::build::solid::MEMBERS {
            if !crate::eval::BLOCK_MEMBERS.contains(m) {
                add(m, KIND_FIELD, "member of a 3D block");
            }
        }
        return json!(items);
    }
    let after_with = before[..before.len() - stem.len()]
        .trim_end()
        .ends_with("with");
    for t in crate::names::TEMPLATES {
        add(t.name, KIND_CLASS, t.summary);
    }
    if !after_with {
        for k in crate::names::KEYWORDS {
            add(k.word, KIND_KEYWORD, k.summary);
        }
        for b in crate::eval::BUILTINS {
            add(b.name, KIND_FUNCTION, b.form);
        }
        for o in crate::names::OBJECTIVES {
            add(o.name, KIND_VALUE, o.summary);
        }
        let mut names: Vec<String> = doc.session.names();
        names.extend(definitions(&doc.text).into_keys());
        names.sort();
        names.dedup();
        for n in &names {
            if crate::eval::BUILTINS.iter().all(|b| b.name != n) && n != stem {
                add(n, KIND_VARIABLE, "defined in the script");
            }
        }
    }
    json!(items)
}

/// The fixes of the diagnostics that meet the asked range, as quick fixes.
fn code_actions(doc: &Document, uri: &str, params: &Json) -> Json {
    let from = byte_at(&doc.text, &params["range"]["start"]);
    let to = byte_at(&doc.text, &params["range"]["end"]);
    let mut actions = Vec::new();
    for d in &doc.diagnostics {
        let Some(span) = d.primary_span() else {
            continue;
        };
        let touches = d
            .labels
            .iter()
            .any(|l| l.span.start <= to && from <= l.span.end)
            || (span.start <= to && from <= span.end);
        if !touches {
            continue;
        }
        for (k, fix) in d.fixes.iter().enumerate() {
            if fix.span.end > doc.text.len() {
                continue;
            }
            let edit = json!({
                "range": range(&doc.text, fix.span.start, fix.span.end),
                "newText": fix.replacement,
            });
            actions.push(json!({
                "title": fix.title,
                "kind": "quickfix",
                "isPreferred": k == 0,
                "diagnostics": [lsp_diagnostic(d, uri, &doc.text)],
                "edit": {"changes": {uri: [edit]}},
            }));
        }
    }
    json!(actions)
}

/// `blk fmt` of the whole document (nothing when it does not parse).
fn formatting(doc: &Document) -> Json {
    match crate::syntax::format_source(&doc.text) {
        Ok(formatted) if formatted != doc.text => json!([{
            "range": range(&doc.text, 0, doc.text.len()),
            "newText": formatted,
        }]),
        _ => json!([]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn definitions_reach_into_loops_and_functions() {
        let d = definitions(
            "let a = 1\nfor i in 0..2 {\n  block W[i] = quad((i, 0), (i + 1, 0), (i + 1, 1), (i, 1))\n}\nfn f(x) {\n  let y = x\n}\n",
        );
        assert_eq!(d["a"], (4, 5));
        assert!(d.contains_key("i") && d.contains_key("W"));
        assert!(d.contains_key("f") && d.contains_key("y"));
    }

    #[test]
    fn every_keyword_and_template_has_a_hover() {
        for k in crate::names::KEYWORDS {
            assert!(
                keyword_doc(k.word).is_some_and(|d| d.len() > 12),
                "{}",
                k.word
            );
        }
        for t in crate::names::TEMPLATES {
            assert!(template_doc(t.name).is_some(), "{}", t.name);
        }
    }
}
