//! `blk lsp` through its JSON-RPC on standard input and output, as an
//! editor drives it: open a script with three mistakes, read the published
//! diagnostics, hover, go to a definition, complete, apply each quick fix
//! and see its diagnostic go, format, shut down.

mod common;

use serde_json::{json, Value};
use std::io::{BufRead, BufReader, Read, Write};
use std::process::{Child, ChildStdin, ChildStdout, Stdio};

struct Client {
    child: Child,
    input: ChildStdin,
    output: BufReader<ChildStdout>,
    next_id: i64,
    /// Notifications read while waiting for a response.
    notifications: Vec<Value>,
}

impl Client {
    fn start() -> Client {
        let mut child = common::blk()
            .arg("lsp")
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .expect("blk lsp");
        let input = child.stdin.take().expect("stdin");
        let output = BufReader::new(child.stdout.take().expect("stdout"));
        Client {
            child,
            input,
            output,
            next_id: 1,
            notifications: vec![],
        }
    }

    fn send(&mut self, msg: Value) {
        let body = msg.to_string();
        write!(self.input, "Content-Length: {}\r\n\r\n{body}", body.len()).expect("send");
        self.input.flush().expect("flush");
    }

    fn read(&mut self) -> Value {
        let mut length = None;
        loop {
            let mut line = String::new();
            let n = self.output.read_line(&mut line).expect("header");
            assert!(n > 0, "the server closed its output");
            let line = line.trim_end();
            if line.is_empty() {
                break;
            }
            if let Some(v) = line.strip_prefix("Content-Length: ") {
                length = Some(v.parse::<usize>().expect("length"));
            }
        }
        let mut body = vec![0; length.expect("a Content-Length header")];
        self.output.read_exact(&mut body).expect("body");
        serde_json::from_slice(&body).expect("json")
    }

    fn request(&mut self, method: &str, params: Value) -> Value {
        let id = self.next_id;
        self.next_id += 1;
        self.send(json!({"jsonrpc": "2.0", "id": id, "method": method, "params": params}));
        loop {
            let msg = self.read();
            if msg["id"] == json!(id) {
                assert!(msg.get("error").is_none(), "{method}: {msg}");
                return msg["result"].clone();
            }
            self.notifications.push(msg);
        }
    }

    fn notify(&mut self, method: &str, params: Value) {
        self.send(json!({"jsonrpc": "2.0", "method": method, "params": params}));
    }

    /// The next diagnostics published for `uri`.
    fn diagnostics(&mut self, uri: &str) -> Vec<Value> {
        loop {
            let msg = if self.notifications.is_empty() {
                self.read()
            } else {
                self.notifications.remove(0)
            };
            if msg["method"] == "textDocument/publishDiagnostics" && msg["params"]["uri"] == uri {
                return msg["params"]["diagnostics"]
                    .as_array()
                    .expect("diagnostics")
                    .clone();
            }
        }
    }
}

const SCRIPT: &str = "block A = quad((0, 0), (2, 0), (2, 1), (0, 1)) divisions [4, 4, 4, 4]
refine A with pair(choose = max_min_angle)
block B = quad((3, 0), (5, 0), (5, 1), (3, 1)) divisions [6, 4, 4, 6]
refine B with pair(choose = max_min_angle)
blok C = quad((0, 0), (1, 0), (1, 1), (0, 1))
print B.elemnts
";

fn at(line: u32, character: u32) -> Value {
    json!({"line": line, "character": character})
}

/// Applies the text edits of a workspace edit for `uri` (LSP positions;
/// the script is ASCII, so a character is a byte).
fn apply(text: &str, edits: &[Value]) -> String {
    let offset = |p: &Value| -> usize {
        let line = p["line"].as_u64().expect("line") as usize;
        let ch = p["character"].as_u64().expect("character") as usize;
        text.split_inclusive('\n')
            .take(line)
            .map(str::len)
            .sum::<usize>()
            + ch
    };
    let mut spans: Vec<(usize, usize, &str)> = edits
        .iter()
        .map(|e| {
            (
                offset(&e["range"]["start"]),
                offset(&e["range"]["end"]),
                e["newText"].as_str().expect("newText"),
            )
        })
        .collect();
    spans.sort_by_key(|s| std::cmp::Reverse(s.0));
    let mut out = text.to_string();
    for (s, e, t) in spans {
        out.replace_range(s..e, t);
    }
    out
}

#[test]
fn an_editor_session_over_json_rpc() {
    let dir = common::scratch("lsp");
    let path = dir.path().join("case.blk");
    std::fs::write(&path, SCRIPT).expect("script");
    let uri = format!("file://{}", path.display());
    let mut c = Client::start();
    let init = c.request(
        "initialize",
        json!({"processId": null, "rootUri": null, "capabilities": {}}),
    );
    let caps = &init["capabilities"];
    for cap in [
        "hoverProvider",
        "definitionProvider",
        "completionProvider",
        "codeActionProvider",
        "documentFormattingProvider",
    ] {
        assert!(!caps[cap].is_null(), "{cap}: {init}");
    }
    c.notify("initialized", json!({}));
    c.notify(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": uri, "languageId": "blk", "version": 1, "text": SCRIPT}}),
    );
    let diags = c.diagnostics(&uri);
    let codes: Vec<&str> = diags
        .iter()
        .map(|d| d["code"].as_str().expect("code"))
        .collect();
    assert_eq!(
        codes,
        ["blk::infeasible", "blk::parse", "blk::member"],
        "{diags:#?}"
    );
    // the spans: `pair(choose = max_min_angle)` on line 2, `blok`, `elemnts`
    assert_eq!(diags[0]["range"]["start"], at(1, 14));
    assert_eq!(
        diags[1]["range"],
        json!({"start": at(4, 0), "end": at(4, 4)})
    );
    assert_eq!(
        diags[2]["range"],
        json!({"start": at(5, 8), "end": at(5, 15)})
    );
    assert!(diags[0]["message"]
        .as_str()
        .expect("message")
        .contains("help: "));
    assert_eq!(diags[0]["severity"], 1);
    // the divisions the infeasibility is about, as related information
    assert_eq!(
        diags[0]["relatedInformation"][0]["location"]["range"],
        json!({"start": at(0, 57), "end": at(0, 69)})
    );

    // hover: a builtin, a template (its numbers), a keyword, a block's print
    let hover = |c: &mut Client, line, ch| -> String {
        let h = c.request(
            "textDocument/hover",
            json!({"textDocument": {"uri": uri}, "position": at(line, ch)}),
        );
        h["contents"]["value"]
            .as_str()
            .unwrap_or_default()
            .to_string()
    };
    assert!(hover(&mut c, 0, 11).contains("quad(c0, c1, c2, c3)"));
    let pair = hover(&mut c, 1, 16);
    assert!(pair.contains("n = [") && pair.contains("N0 = "), "{pair}");
    assert!(hover(&mut c, 3, 2).contains("refines a block"));
    let b = hover(&mut c, 5, 6);
    assert!(b.contains("block B") && b.contains("elements"), "{b}");

    // definition of B (used on line 6) is its block statement
    let def = c.request(
        "textDocument/definition",
        json!({"textDocument": {"uri": uri}, "position": at(5, 6)}),
    );
    assert_eq!(def["uri"], uri);
    assert_eq!(def["range"], json!({"start": at(2, 6), "end": at(2, 7)}));

    // completion: members after `.`, builtins and names elsewhere
    let labels = |items: &Value| -> Vec<String> {
        items
            .as_array()
            .expect("items")
            .iter()
            .map(|i| i["label"].as_str().expect("label").to_string())
            .collect()
    };
    let members = c.request(
        "textDocument/completion",
        json!({"textDocument": {"uri": uri}, "position": at(5, 10)}),
    );
    assert_eq!(labels(&members), ["elements"], "{members}");
    let changed = format!("{SCRIPT}let g = gr\n");
    c.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": uri, "version": 2}, "contentChanges": [{"text": changed}]}),
    );
    let _ = c.diagnostics(&uri);
    let all = c.request(
        "textDocument/completion",
        json!({"textDocument": {"uri": uri}, "position": at(6, 10)}),
    );
    assert!(labels(&all).contains(&"graded".to_string()), "{all}");
    c.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": uri, "version": 3}, "contentChanges": [{"text": SCRIPT}]}),
    );
    let _ = c.diagnostics(&uri);

    // every quick fix: applied, its diagnostic goes and no new one comes
    let mut text = SCRIPT.to_string();
    for (version, (line, ch, code)) in (4..).zip([
        (1, 16, "blk::infeasible"),
        (4, 1, "blk::parse"),
        (5, 10, "blk::member"),
    ]) {
        let actions = c.request(
            "textDocument/codeAction",
            json!({
                "textDocument": {"uri": uri},
                "range": {"start": at(line, ch), "end": at(line, ch)},
                "context": {"diagnostics": []},
            }),
        );
        let first = &actions[0];
        assert_eq!(first["kind"], "quickfix");
        assert_eq!(first["isPreferred"], true);
        assert_eq!(first["diagnostics"][0]["code"], code, "{actions:#}");
        let edits = first["edit"]["changes"][&uri].as_array().expect("edits");
        let before = text.clone();
        text = apply(&text, edits);
        assert_ne!(before, text);
        c.notify(
            "textDocument/didChange",
            json!({"textDocument": {"uri": uri, "version": version}, "contentChanges": [{"text": text}]}),
        );
        let left = c.diagnostics(&uri);
        assert!(
            left.iter().all(|d| d["code"] != code),
            "{code} after its fix:\n{text}\n{left:#?}"
        );
    }
    assert!(text.contains("divisions [4, 2, 2, 4]"), "{text}");
    assert!(
        text.contains("block C =") && text.contains("B.elements"),
        "{text}"
    );
    assert!(c.diagnostics_now_empty(&uri, &text));

    // formatting: `blk fmt`'s layout as one edit
    let messy = "let  a=1\nblock D = quad((0,0), (1,0), (1,1), (0,1)) divisions [2,2,2,2]\n";
    c.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": uri, "version": 99}, "contentChanges": [{"text": messy}]}),
    );
    let _ = c.diagnostics(&uri);
    let edits = c.request(
        "textDocument/formatting",
        json!({"textDocument": {"uri": uri}, "options": {"tabSize": 4, "insertSpaces": true}}),
    );
    let formatted = apply(messy, edits.as_array().expect("edits"));
    assert_eq!(
        formatted,
        blkmesh::syntax::format_source(messy).expect("formats")
    );
    assert!(formatted.starts_with("let a = 1\n"), "{formatted}");

    let shutdown = c.request("shutdown", Value::Null);
    assert!(shutdown.is_null());
    c.notify("exit", Value::Null);
    let status = c.child.wait().expect("exit");
    assert!(status.success(), "{status}");
}

impl Client {
    /// Checks the text once more (a save) and whether nothing is left.
    fn diagnostics_now_empty(&mut self, uri: &str, text: &str) -> bool {
        self.notify(
            "textDocument/didSave",
            json!({"textDocument": {"uri": uri}}),
        );
        let left = self.diagnostics(uri);
        assert!(left.is_empty(), "{text}\n{left:#?}");
        true
    }
}

/// A request for a document that was never opened gets an empty answer,
/// and an unknown method an error, not a crash.
#[test]
fn unknown_documents_and_methods_get_answers() {
    let mut c = Client::start();
    c.request(
        "initialize",
        json!({"processId": null, "rootUri": null, "capabilities": {}}),
    );
    c.notify("initialized", json!({}));
    let h = c.request(
        "textDocument/hover",
        json!({"textDocument": {"uri": "file:///nowhere.blk"}, "position": at(0, 0)}),
    );
    assert!(h.is_null());
    c.send(json!({"jsonrpc": "2.0", "id": 77, "method": "workspace/unheardOf", "params": {}}));
    let reply = loop {
        let m = c.read();
        if m["id"] == 77 {
            break m;
        }
    };
    assert_eq!(reply["error"]["code"], -32601, "{reply}");
    c.request("shutdown", Value::Null);
    c.notify("exit", Value::Null);
    assert!(c.child.wait().expect("exit").success());
}

/// `blk check --format json` carries the same fixes: the nearest feasible
/// divisions of the infeasible block (each of them feasible: the script
/// with it checks clean there), the misspelt keyword's and member's words.
#[test]
fn check_json_lists_the_fixes() {
    let dir = common::scratch("lsp-json");
    let path = dir.path().join("case.blk");
    std::fs::write(&path, SCRIPT).expect("script");
    let out = common::blk()
        .args(["check", "--format", "json"])
        .arg(&path)
        .output()
        .expect("blk");
    let report: Value = serde_json::from_slice(&out.stdout).expect("json");
    let diags = report["diagnostics"].as_array().expect("diagnostics");
    let fixes = |k: usize| -> Vec<(String, usize, usize)> {
        diags[k]["fixes"]
            .as_array()
            .expect("fixes")
            .iter()
            .map(|f| {
                (
                    f["replacement"].as_str().expect("replacement").to_string(),
                    f["byte_start"].as_u64().expect("start") as usize,
                    f["byte_end"].as_u64().expect("end") as usize,
                )
            })
            .collect()
    };
    let divisions = fixes(0);
    assert_eq!(divisions.len(), 4, "{divisions:?}");
    for (replacement, s, e) in &divisions {
        assert_eq!(&SCRIPT[*s..*e], "[4, 4, 4, 4]");
        let mut fixed = SCRIPT.to_string();
        fixed.replace_range(s..e, replacement);
        let p = dir.path().join("fixed.blk");
        std::fs::write(&p, &fixed).expect("fixed");
        let o = common::blk()
            .args(["check", "--format", "json"])
            .arg(&p)
            .output()
            .expect("blk");
        let r: Value = serde_json::from_slice(&o.stdout).expect("json");
        assert!(
            r["diagnostics"]
                .as_array()
                .expect("diagnostics")
                .iter()
                .all(|d| d["code"] != "blk::infeasible"),
            "{replacement}: {r:#}"
        );
    }
    let word = |k: usize| {
        let f = &fixes(k)[0];
        (f.0.clone(), SCRIPT[f.1..f.2].to_string())
    };
    assert_eq!(word(1), ("block".to_string(), "blok".to_string()));
    assert_eq!(word(2), ("elements".to_string(), "elemnts".to_string()));
}
