//! The editors' grammar (`editors/vscode`, a TextMate grammar for VS Code
//! and the many editors that read TextMate grammars) agrees with the
//! language: its keywords are the language's, and every script under
//! `scripts/` highlights as `grammar/blk.pest` parses it — each keyword,
//! number, string, called function, member and name of the pest parse gets
//! its scope, nothing is left unscoped (tests/web/highlight.mjs, with
//! vscode-textmate from web/'s npm packages).

mod common;

use std::path::Path;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn grammar() -> serde_json::Value {
    let text = std::fs::read_to_string(
        Path::new(ROOT).join("editors/vscode/syntaxes/blk.tmLanguage.json"),
    )
    .expect("grammar");
    serde_json::from_str(&text).expect("json")
}

#[test]
fn the_editor_grammar_has_the_language_keywords() {
    let g = grammar();
    let mut words = std::collections::BTreeSet::new();
    for p in g["repository"]["keyword"]["patterns"]
        .as_array()
        .expect("patterns")
    {
        let m = p["match"].as_str().expect("match");
        let inner = m.trim_start_matches("\\b(?:").trim_end_matches(")\\b");
        words.extend(inner.split('|').map(str::to_string));
    }
    let listed: std::collections::BTreeSet<String> = blkmesh::names::KEYWORDS
        .iter()
        .map(|k| k.word.to_string())
        .collect();
    assert_eq!(words, listed);
    // statement keywords get the statement scope
    let statements = g["repository"]["keyword"]["patterns"][0]["match"]
        .as_str()
        .expect("match");
    for k in blkmesh::names::statement_keywords() {
        assert!(
            statements.contains(&format!("|{k}|"))
                || statements.contains(&format!("(?:{k}|"))
                || statements.contains(&format!("|{k})")),
            "{k}"
        );
    }
}

#[test]
fn every_script_highlights_as_the_grammar_parses_it() {
    if std::env::var("BLK_SKIP_BROWSER").as_deref() == Ok("1") {
        eprintln!("!!! BLK_SKIP_BROWSER=1: SKIPPING the editor grammar check (needs web/'s npm packages) !!!");
        return;
    }
    let mut cases = vec![];
    for p in common::files_under(&Path::new(ROOT).join("scripts")) {
        if p.extension().is_none_or(|e| e != "blk") {
            continue;
        }
        let text = std::fs::read_to_string(&p).expect("script");
        // byte offsets → UTF-16 units, as JavaScript counts
        let mut units = Vec::with_capacity(text.len() + 1);
        let mut u = 0;
        for (i, c) in text.char_indices() {
            units.resize(i + 1, u);
            u += c.len_utf16();
        }
        units.resize(text.len() + 1, u);
        let tokens: Vec<serde_json::Value> = blkmesh::syntax::tokens(&text)
            .into_iter()
            .map(|(s, e, k)| serde_json::json!([units[s], units[e], k]))
            .collect();
        cases.push(serde_json::json!({
            "file": p.strip_prefix(ROOT).unwrap_or(&p).display().to_string(),
            "text": text,
            "tokens": tokens,
        }));
    }
    assert!(cases.len() > 100, "{} scripts", cases.len());
    let dir = common::scratch("editors");
    let tokens = dir.path().join("tokens.json");
    std::fs::write(&tokens, serde_json::Value::Array(cases).to_string()).expect("tokens");
    let o = std::process::Command::new("node")
        .arg(Path::new(ROOT).join("tests/web/highlight.mjs"))
        .arg(Path::new(ROOT).join("editors/vscode/syntaxes/blk.tmLanguage.json"))
        .arg(&tokens)
        .output()
        .expect("node (installed by scripts/ci/install-deps.sh)");
    let out = common::stdout(&o);
    assert!(
        o.status.success(),
        "the editor grammar disagrees with the language:\n{out}\n{}",
        common::stderr(&o)
    );
    let r: serde_json::Value = serde_json::from_str(out.trim()).expect("json");
    assert!(r["checked"].as_u64() > Some(5_000), "{r}");
}

/// A node's byte range → (the pattern that captured it, the capture name).
type Captures = std::collections::BTreeMap<(usize, usize), (usize, String)>;

/// The first capture of each node range by pattern order (as editors
/// resolve overlapping highlight patterns).
fn tree_sitter_highlights(
    parser: &mut tree_sitter::Parser,
    query: &tree_sitter::Query,
    text: &str,
) -> (bool, Captures) {
    use tree_sitter::StreamingIterator;
    let tree = parser.parse(text, None).expect("a tree");
    let mut cursor = tree_sitter::QueryCursor::new();
    let mut first = Captures::new();
    let mut matches = cursor.matches(query, tree.root_node(), text.as_bytes());
    while let Some(m) = matches.next() {
        for (index, name) in query.capture_names().iter().enumerate() {
            for node in m.nodes_for_capture_index(index as u32) {
                let range = (node.start_byte(), node.end_byte());
                let e = first
                    .entry(range)
                    .or_insert((m.pattern_index, name.to_string()));
                if m.pattern_index < e.0 {
                    *e = (m.pattern_index, name.to_string());
                }
            }
        }
    }
    (tree.root_node().has_error(), first)
}

#[test]
fn the_tree_sitter_grammar_parses_every_script_and_highlights_as_pest_does() {
    use blkmesh::syntax::TokenKind;
    let language = tree_sitter::Language::new(tree_sitter_blk::LANGUAGE);
    let mut parser = tree_sitter::Parser::new();
    parser.set_language(&language).expect("the grammar's ABI");
    let query = tree_sitter::Query::new(&language, tree_sitter_blk::HIGHLIGHTS_QUERY)
        .expect("the highlight query compiles");
    let (mut scripts, mut checked, mut rejected) = (0, 0, 0);
    for p in common::files_under(&Path::new(ROOT).join("scripts")) {
        if p.extension().is_none_or(|e| e != "blk") {
            continue;
        }
        if p.components().any(|c| c.as_os_str() == "hostile") {
            // limits (nesting depth, size), not syntax
            continue;
        }
        let text = std::fs::read_to_string(&p).expect("script");
        let (_, diags) = blkmesh::syntax::parse_program(&text);
        if !diags.is_empty() {
            // a fixture of a parse error: tree-sitter must see one too
            let (error, _) = tree_sitter_highlights(&mut parser, &query, &text);
            assert!(
                error,
                "{}: pest rejects it, tree-sitter does not",
                p.display()
            );
            rejected += 1;
            continue;
        }
        scripts += 1;
        let (error, captures) = tree_sitter_highlights(&mut parser, &query, &text);
        assert!(!error, "{}: an ERROR or MISSING node", p.display());
        for (s, e, kind) in blkmesh::syntax::tokens(&text) {
            let want: &[&str] = match kind {
                TokenKind::Keyword => &["keyword"],
                TokenKind::Number => &["number"],
                TokenKind::String => &["string"],
                TokenKind::Function => &["function"],
                TokenKind::Member => &["property"],
                TokenKind::Name => &["variable", "variable.parameter"],
            };
            let got = captures.get(&(s, e)).map(|c| c.1.as_str());
            assert!(
                got.is_some_and(|g| want.contains(&g)),
                "{}: `{}` at byte {s} is {kind:?} to pest, {got:?} to tree-sitter",
                p.display(),
                &text[s..e]
            );
            checked += 1;
        }
    }
    eprintln!("tree-sitter: {scripts} scripts, {checked} tokens agree, {rejected} parse-error fixtures rejected");
    assert!(
        scripts > 60 && checked > 5_000 && rejected > 5,
        "{scripts} scripts, {checked} tokens, {rejected} rejected"
    );
}
