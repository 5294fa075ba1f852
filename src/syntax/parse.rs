//! Lowering of pest pairs to the AST, and parse errors in words.

use super::ast::*;
use crate::codes;
use crate::diag::{Diagnostic, Span};
use pest::iterators::Pair;
use pest::Parser;

#[derive(pest_derive::Parser)]
#[grammar = "../grammar/blk.pest"]
struct BlkParser;

/// The deepest nesting of `(` and `[` a program may have: deeper input is
/// one `blk::too-deep` diagnostic before parsing (parsing and evaluation
/// recurse once per level).
pub const MAX_DEPTH: usize = 10_000;

/// The largest source blk reads (scripts, `:load`): 16 MiB.
pub const MAX_SOURCE_BYTES: u64 = 16 << 20;

static SOURCE_LIMIT: std::sync::atomic::AtomicU64 =
    std::sync::atomic::AtomicU64::new(MAX_SOURCE_BYTES);

/// The largest source [`read_source`] reads (default [`MAX_SOURCE_BYTES`];
/// the CLI's `--max-source-mib N` changes it).
pub fn max_source_bytes() -> u64 {
    SOURCE_LIMIT.load(std::sync::atomic::Ordering::Relaxed)
}

pub fn set_max_source_bytes(n: u64) {
    SOURCE_LIMIT.store(n, std::sync::atomic::Ordering::Relaxed);
}

/// Reads a source file of at most [`max_source_bytes`] (so `/dev/zero` is
/// refused instead of read until memory runs out).
pub fn read_source(path: &std::path::Path) -> std::io::Result<String> {
    use std::io::Read;
    let limit = max_source_bytes();
    let mut text = String::new();
    std::fs::File::open(path)?
        .take(limit.saturating_add(1))
        .read_to_string(&mut text)?;
    if text.len() as u64 > limit {
        return Err(std::io::Error::other(format!(
            "larger than the {} MiB a script may have (--max-source-mib N lifts it)",
            limit >> 20
        )));
    }
    Ok(text)
}

/// The first place where brackets nest deeper than [`MAX_DEPTH`]
/// (strings and comments skipped).
fn too_deep(source: &str) -> Option<usize> {
    let mut depth = 0usize;
    for (i, c) in code_chars(source) {
        match c {
            '(' | '[' | '{' => {
                depth += 1;
                if depth > MAX_DEPTH {
                    return Some(i);
                }
            }
            ')' | ']' | '}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    None
}

/// The characters of `source` outside strings and comments (a string or a
/// comment ends at the end of its line), with their byte offsets.
fn code_chars(source: &str) -> impl Iterator<Item = (usize, char)> + '_ {
    let (mut in_str, mut in_comment) = (false, false);
    source.char_indices().filter(move |&(_, c)| match c {
        '\n' => {
            in_comment = false;
            in_str = false;
            false
        }
        _ if in_comment => false,
        '"' => {
            in_str = !in_str;
            false
        }
        _ if in_str => false,
        '#' => {
            in_comment = true;
            false
        }
        _ => true,
    })
}

/// Parses a whole program; returns the statements that parsed and a
/// diagnostic for each statement that did not.
pub fn parse_program(source: &str) -> (Program, Vec<Diagnostic>) {
    parse_program_at(source, 0)
}

/// As [`parse_program`] for a source that starts at byte `base` of a
/// longer text (a REPL session): every span is an offset into that text.
pub fn parse_program_at(source: &str, base: usize) -> (Program, Vec<Diagnostic>) {
    if let Some(at) = too_deep(source) {
        let at = base + at;
        let d = Diagnostic::error(
            codes::TOO_DEEP,
            format!("brackets nest more than {MAX_DEPTH} levels deep"),
        )
        .label(Span::new(at, at + 1), "too deep")
        .help("split the expression with `let` bindings");
        return (Program::default(), vec![d]);
    }
    let mut stmts = Vec::new();
    let mut diags = Vec::new();
    let mut failed = Vec::new();
    let mut pos = 0;
    // where the last statement that parsed began (a misspelt continuation
    // word after it poisons the name it binds)
    let mut last_start: Option<usize> = None;
    while pos <= source.len() {
        let rest = &source[pos..];
        if let Some(t) = keyword_typo(source, pos) {
            let span = Span::new(base + t.start, base + t.end);
            let word = &source[t.start..t.end];
            diags.push(
                Diagnostic::error(codes::PARSE, format!("unknown word `{word}`"))
                    .label(span, format!("did you mean `{}`?", t.keyword))
                    .fix_word(span, t.keyword)
                    .help(format!(
                        "did you mean `{}`? ({})",
                        t.keyword,
                        if t.continuation {
                            "it goes on the statement before it"
                        } else {
                            "statements begin with let, block, edge, face, boundary, refine, variants, constrain, print, write, for, fn, param, use or scale"
                        }
                    )),
            );
            let name = if t.continuation {
                last_start.and_then(|s| target_name(&source[s..]))
            } else {
                target_name(&format!("{}{}", t.keyword, &source[t.end..]))
            };
            if let Some(name) = name {
                failed.push((base + t.start, name));
            }
            match next_statement_start(source, t.end) {
                Some(p) => pos = p,
                None => break,
            }
            continue;
        }
        match BlkParser::parse(Rule::next_stmt, rest) {
            Ok(mut pairs) => {
                let Some(pair) = pairs.next() else { break };
                if pair.as_rule() == Rule::end_of_input {
                    break;
                }
                let end = pair.as_span().end();
                last_start = Some(pos + pair.as_span().start());
                stmts.push(lower_stmt(pair, base + pos));
                pos += end;
            }
            Err(e) => {
                let at = match e.location {
                    pest::error::InputLocation::Pos(p) => p,
                    pest::error::InputLocation::Span((s, _)) => s,
                };
                diags.push(parse_error(&e, rest, at, base + pos));
                if let Some(name) = target_name(rest) {
                    failed.push((base + pos, name));
                }
                let err_at = pos + at;
                // a loop or function body is skipped as a whole: its
                // statements are not statements of the script
                if let Some(end) = braced_statement_end(source, pos) {
                    if end > err_at {
                        pos = end;
                        continue;
                    }
                }
                if at > 0 && starts_statement_line(source, err_at) {
                    pos = err_at;
                    continue;
                }
                match next_statement_start(source, err_at) {
                    Some(p) => pos = p,
                    None => break,
                }
            }
        }
    }
    (Program { stmts, failed }, diags)
}

/// What a piece of a script is, as the grammar sees it (for editors'
/// highlighting, checked against the grammar by `tests/editors.rs`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TokenKind {
    Keyword,
    Number,
    String,
    /// The name of a called function.
    Function,
    /// A member after `.`.
    Member,
    Name,
}

/// The tokens of every statement that parses, in order: (byte start, byte
/// end, kind). Comments and blanks are not tokens; a statement that does
/// not parse ends the list.
pub fn tokens(source: &str) -> Vec<(usize, usize, TokenKind)> {
    let mut out = vec![];
    let mut pos = 0;
    while pos <= source.len() {
        let Ok(mut pairs) = BlkParser::parse(Rule::next_stmt, &source[pos..]) else {
            break;
        };
        let Some(pair) = pairs.next() else { break };
        if pair.as_rule() == Rule::end_of_input {
            break;
        }
        let end = pair.as_span().end();
        for p in pair.into_inner().flatten() {
            let kind = match p.as_rule() {
                Rule::number => TokenKind::Number,
                Rule::string => TokenKind::String,
                Rule::member_name => TokenKind::Member,
                Rule::callee => TokenKind::Function,
                Rule::ident => TokenKind::Name,
                Rule::write_mode
                | Rule::kw_let
                | Rule::kw_block
                | Rule::kw_edge
                | Rule::kw_face
                | Rule::kw_boundary
                | Rule::kw_default
                | Rule::kw_type
                | Rule::kw_refine
                | Rule::kw_with
                | Rule::kw_constrain
                | Rule::kw_print
                | Rule::kw_write
                | Rule::kw_divisions
                | Rule::kw_exact
                | Rule::kw_named
                | Rule::kw_count
                | Rule::kw_variants
                | Rule::kw_for
                | Rule::kw_in
                | Rule::kw_fn
                | Rule::kw_param
                | Rule::kw_use
                | Rule::kw_scale => TokenKind::Keyword,
                _ => continue,
            };
            let sp = p.as_span();
            out.push((pos + sp.start(), pos + sp.end(), kind));
        }
        pos += end;
    }
    // a callee and its name are one token, a function (the callee comes
    // first: a stable sort keeps it)
    out.sort_by_key(|t| (t.0, t.1));
    out.dedup_by(|later, first| later.0 == first.0 && later.1 == first.1);
    // a name right before `(` names a function too: `fn f(…)`, and the
    // patch type `cyclic("…")`
    for t in &mut out {
        if t.2 == TokenKind::Name && source[t.1..].starts_with('(') {
            t.2 = TokenKind::Function;
        }
    }
    out
}

/// One expression on its own (a `--set name=value` value), its spans from
/// `base` on.
pub fn parse_expr_at(source: &str, base: usize) -> Result<Expr, Diagnostic> {
    match BlkParser::parse(Rule::expr_only, source) {
        Ok(mut pairs) => {
            let pair = pairs.next().expect("expr_only");
            let e = pair.into_inner().next().expect("expression");
            Ok(lower_expr(e, base))
        }
        Err(e) => {
            let at = match e.location {
                pest::error::InputLocation::Pos(p) => p,
                pest::error::InputLocation::Span((s, _)) => s,
            };
            Err(parse_error(&e, source, at, base))
        }
    }
}

/// A misspelt keyword where a statement begins (see [`keyword_typo`]).
struct KeywordTypo {
    start: usize,
    end: usize,
    keyword: &'static str,
    /// A word that continues the statement before it on its line
    /// (`divisions`, `named`, `with`, …), not one that begins a statement.
    continuation: bool,
}

/// The statement at `pos` begins with a word close to a keyword and is
/// followed, on its line, by a value or a name — two values side by side,
/// which no expression is: `prnt B`, `blok C = …` at the start of a line
/// (close to a statement keyword), or `divisons [4, 4, 4, 4]` left after a
/// statement that ended on the same line (close to a continuation word).
fn keyword_typo(source: &str, pos: usize) -> Option<KeywordTypo> {
    // skip blanks, line breaks and comments
    let mut p = pos;
    loop {
        let rest = &source[p..];
        let trimmed = rest.trim_start();
        p += rest.len() - trimmed.len();
        if trimmed.starts_with('#') {
            p += trimmed.find('\n').unwrap_or(trimmed.len());
        } else {
            break;
        }
    }
    let rest = &source[p..];
    if !rest.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_') {
        return None;
    }
    let len = rest
        .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .unwrap_or(rest.len());
    let word = &rest[..len];
    if crate::names::is_keyword(word) {
        return None;
    }
    let after = rest[len..].trim_start_matches([' ', '\t']);
    let juxtaposed =
        after.starts_with(|c: char| c.is_ascii_alphanumeric() || c == '_' || c == '"' || c == '[');
    if !juxtaposed {
        return None;
    }
    let line_start = source[..p].rfind('\n').map(|i| i + 1).unwrap_or(0);
    let at_line_start = source[line_start..p].chars().all(|c| c == ' ' || c == '\t');
    let keyword = if at_line_start {
        // `[` after a name is an index, not a second value
        if after.starts_with('[') {
            return None;
        }
        crate::diag::did_you_mean(word, crate::names::statement_keywords())?
    } else {
        crate::diag::did_you_mean(
            word,
            crate::names::KEYWORDS
                .iter()
                .filter(|k| !k.starts_statement)
                .map(|k| k.word),
        )?
    };
    let keyword = crate::names::KEYWORDS
        .iter()
        .find(|k| k.word == keyword)?
        .word;
    Some(KeywordTypo {
        start: p,
        end: p + len,
        keyword,
        continuation: !at_line_start,
    })
}

/// The name a statement binds or changes: `let x`, `block B`, `refine B`,
/// `edge B[..]`, `variants B`.
fn target_name(stmt: &str) -> Option<String> {
    let mut words = skip_blank(stmt)
        .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .filter(|w| !w.is_empty());
    let kw = words.next()?;
    if !crate::names::KEYWORDS
        .iter()
        .any(|k| k.binds_name && k.word == kw)
    {
        return None;
    }
    words.next().map(|w| w.to_string())
}

/// For a `for` or `fn` statement at `pos`: the byte after the `}` that
/// closes its body (strings and comments skipped), if it is closed.
fn braced_statement_end(source: &str, pos: usize) -> Option<usize> {
    let rest = &source[pos..];
    let start = pos + (rest.len() - skip_blank(rest).len());
    let word: String = source[start..]
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
        .collect();
    if word != "for" && word != "fn" {
        return None;
    }
    let mut depth = 0usize;
    for (i, c) in code_chars(&source[start..]) {
        match c {
            '{' => depth += 1,
            '}' if depth > 0 => {
                depth -= 1;
                if depth == 0 {
                    return Some(start + i + 1);
                }
            }
            _ => {}
        }
    }
    None
}

/// `s` without its leading blanks and comments.
fn skip_blank(mut s: &str) -> &str {
    loop {
        let t = s.trim_start_matches([' ', '\t', '\r', '\n', ';']);
        if let Some(c) = t.strip_prefix('#') {
            s = c.find('\n').map_or("", |i| &c[i..]);
        } else {
            return t;
        }
    }
}

/// Whether `at` is a statement keyword with only blanks before it on its line.
fn starts_statement_line(source: &str, at: usize) -> bool {
    let line_start = source[..at].rfind('\n').map(|i| i + 1).unwrap_or(0);
    if !source[line_start..at]
        .chars()
        .all(|c| c == ' ' || c == '\t')
    {
        return false;
    }
    let word: String = source[at..]
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
        .collect();
    crate::names::statement_keywords().any(|k| k == word)
}

/// The start of the first line after `from` that begins with a statement
/// keyword, or with a misspelt one (error recovery).
fn next_statement_start(source: &str, from: usize) -> Option<usize> {
    let mut line_start = source[from..].find('\n').map(|i| from + i + 1)?;
    loop {
        let line = &source[line_start..];
        let trimmed = line.trim_start_matches([' ', '\t']);
        let indent = line.len() - trimmed.len();
        let word: String = trimmed
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        if crate::names::statement_keywords().any(|k| k == word)
            || keyword_typo(source, line_start + indent).is_some_and(|t| !t.continuation)
        {
            return Some(line_start + indent);
        }
        line_start += line.find('\n')? + 1;
    }
}

fn describe(rule: Rule) -> Option<&'static str> {
    Some(match rule {
        Rule::expr | Rule::sum | Rule::product | Rule::unary | Rule::postfix | Rule::primary => {
            "an expression"
        }
        Rule::ident | Rule::callee => "a name",
        Rule::number => "a number",
        Rule::string => "a file name in quotes, like \"mesh.vtk\"",
        Rule::call => "a call like quad(...)",
        Rule::tuple => "a point like (0, 1)",
        Rule::list => "a list like [1, 2, 3]",
        Rule::cmp_op => "a comparison (==, <=, >=)",
        Rule::kw_with => "`with`",
        Rule::divisions | Rule::kw_divisions => "`divisions`",
        Rule::exact | Rule::kw_exact => "`exact`",
        Rule::edge_name | Rule::kw_named => "`named`",
        Rule::patch_type | Rule::kw_type => {
            "`type wall` (or patch, symmetry, symmetryPlane, empty, wedge, overset, cyclic(\"partner\"))"
        }
        Rule::kw_default => "`default`",
        Rule::edge_limit | Rule::kw_count | Rule::limit_op => "`count n`, `>= n` or `<= n`",
        Rule::write_mode => "`ascii` or `binary`",
        Rule::write_option => "`partitions = n` or a picture option such as `width = 1600`",
        Rule::end_of_input => "the end of the script",
        Rule::kw_in => "`in`",
        Rule::range | Rule::range_op => "a range like 0..n",
        Rule::body => "`{`",
        Rule::rbrace => "`}`",
        Rule::fn_value => "`= expression` or `{ statements }`",
        Rule::block_target | Rule::target_index => "a block name like B or W[i]",
        Rule::let_stmt
        | Rule::block_stmt
        | Rule::edge_stmt
        | Rule::face_stmt
        | Rule::boundary_stmt
        | Rule::refine_stmt
        | Rule::variants_stmt
        | Rule::constrain_stmt
        | Rule::print_stmt
        | Rule::write_stmt
        | Rule::for_stmt
        | Rule::fn_stmt
        | Rule::param_stmt
        | Rule::use_stmt
        | Rule::scale_stmt
        | Rule::expr_stmt => "a statement (let, block, edge, refine, constrain, print, write, for, fn)",
        Rule::add_op | Rule::mul_op => "an operator",
        Rule::arg | Rule::named_arg => "an argument",
        Rule::member => "`.name`",
        Rule::comma => "`,`",
        Rule::rparen => "`)`",
        Rule::rbracket => "`]`",
        Rule::index => "`[index]`",
        _ => return None,
    })
}

fn parse_error(e: &pest::error::Error<Rule>, rest: &str, at: usize, offset: usize) -> Diagnostic {
    let found = found_text(rest, at);
    let mut expected: Vec<&str> = Vec::new();
    if let pest::error::ErrorVariant::ParsingError { positives, .. } = &e.variant {
        for r in positives {
            if let Some(d) = describe(*r) {
                if !expected.contains(&d) {
                    expected.push(d);
                }
            }
        }
    }
    // after a complete expression an operator is always possible; name it
    // only when nothing more specific is expected
    if expected.len() > 1 {
        expected.retain(|d| !matches!(*d, "an operator" | "`.name`" | "`[index]`"));
    }
    let want = match expected.len() {
        0 => "something else".to_string(),
        1 => expected[0].to_string(),
        _ => {
            let (last, init) = expected.split_last().unwrap_or((&"", &[]));
            format!("{} or {}", init.join(", "), last)
        }
    };
    let len = found.1.max(1);
    let span = Span::new(
        offset + at,
        offset + at + len.min(rest.len().saturating_sub(at)),
    );
    let mut d = Diagnostic::error(codes::PARSE, format!("expected {want}, found {}", found.0))
        .label(span, format!("expected {want} here"));
    // a misspelt keyword where one was expected: name it
    let word = found.0.trim_matches('`');
    let keywords = expected
        .iter()
        .filter_map(|e| e.strip_prefix('`').and_then(|e| e.split('`').next()))
        .filter(|k| crate::names::is_keyword(k));
    if let Some(k) = crate::diag::did_you_mean(word, keywords).filter(|_| !word.is_empty()) {
        return d.help(format!("did you mean `{k}`?")).fix_word(span, k);
    }
    d = d.help(match expected.first().copied() {
        Some("a point like (0, 1)") => "points are written (x, y)".to_string(),
        Some("`with`") => "write `refine B with pair(n = [...])`".to_string(),
        Some(s) if s.starts_with("a file name") => {
            "write `write B \"out.vtk\"`; the format follows from the extension".to_string()
        }
        _ => "check the statement against the language tour in README.md".to_string(),
    });
    d
}

/// A short description of what is at `at`, and its length in bytes.
fn found_text(rest: &str, at: usize) -> (String, usize) {
    let tail = &rest[at.min(rest.len())..];
    let Some(c) = tail.chars().next() else {
        return ("the end of the script".to_string(), 0);
    };
    if c == '\n' || c == '\r' {
        return ("the end of the line".to_string(), 1);
    }
    if c.is_ascii_alphanumeric() || c == '_' || c == '.' {
        let word: String = tail
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_' || *c == '.')
            .collect();
        let n = word.len();
        return (format!("`{word}`"), n);
    }
    (format!("`{c}`"), c.len_utf8())
}

fn span(p: &Pair<Rule>, offset: usize) -> Span {
    let s = p.as_span();
    Span::new(offset + s.start(), offset + s.end())
}

fn ident(p: Pair<Rule>, offset: usize) -> Ident {
    Ident {
        name: p.as_str().to_string(),
        span: span(&p, offset),
    }
}

fn lower_stmt(p: Pair<Rule>, off: usize) -> Stmt {
    let sp = span(&p, off);
    let rule = p.as_rule();
    let mut it = p.into_inner();
    let kind = match rule {
        Rule::let_stmt => {
            it.next(); // keyword
            let name = ident(it.next().expect("let name"), off);
            let value = lower_expr(it.next().expect("let value"), off);
            StmtKind::Let { name, value }
        }
        Rule::block_stmt => {
            it.next();
            let target = lower_block_target(it.next().expect("block name"), off);
            let value = lower_expr(it.next().expect("block value"), off);
            let divisions = it
                .next()
                .map(|d| lower_expr(d.into_inner().nth(1).expect("divisions expr"), off));
            StmtKind::Block {
                target,
                value,
                divisions,
            }
        }
        Rule::edge_stmt => lower_edge_stmt(it, off),
        Rule::face_stmt => {
            it.next();
            let target = lower_postfix(it.next().expect("face target"), off);
            let mut value = None;
            let (mut label, mut patch_type) = (None, None);
            for p in it {
                match p.as_rule() {
                    Rule::face_value => {
                        let e = p.into_inner().next().expect("face value");
                        value = Some(lower_expr(e, off));
                    }
                    _ => {
                        let (l, t) = lower_edge_name(p, off);
                        label = Some(l);
                        patch_type = t;
                    }
                }
            }
            StmtKind::Face {
                target,
                value,
                label,
                patch_type,
            }
        }
        Rule::boundary_stmt => lower_boundary_stmt(it, off),
        Rule::refine_stmt => {
            it.next();
            let block = lower_block_target(it.next().expect("refine block"), off);
            it.next(); // with
            let template = lower_call(it.next().expect("refine call"), off);
            let exact = it.next().is_some();
            StmtKind::Refine {
                block,
                template,
                exact,
            }
        }
        Rule::variants_stmt => {
            it.next();
            let block = lower_block_target(it.next().expect("variants block"), off);
            it.next();
            let template = lower_call(it.next().expect("variants call"), off);
            StmtKind::Variants { block, template }
        }
        Rule::constrain_stmt => lower_constrain_stmt(it, off),
        Rule::print_stmt => {
            it.next();
            StmtKind::Print {
                value: lower_expr(it.next().expect("print value"), off),
            }
        }
        Rule::write_stmt => {
            it.next();
            let value = lower_expr(it.next().expect("write value"), off);
            let path = lower_str(it.next().expect("write path"), off);
            let mut mode = None;
            let mut options = Vec::new();
            for p in it {
                match p.as_rule() {
                    Rule::write_mode => mode = Some(ident(p, off)),
                    _ => {
                        let mut kv = p.into_inner();
                        let name = ident(kv.next().expect("option name"), off);
                        let v = lower_expr(kv.next().expect("option value"), off);
                        options.push((name, v));
                    }
                }
            }
            StmtKind::Write {
                value,
                path,
                mode,
                options,
            }
        }
        Rule::for_stmt => {
            it.next(); // for
            let var = ident(it.next().expect("loop variable"), off);
            it.next(); // in
            let src = it.next().expect("loop source");
            let source = if src.as_rule() == Rule::range {
                let mut jt = src.into_inner();
                let from = lower_expr(jt.next().expect("range start"), off);
                let inclusive = jt.next().expect("range op").as_str() == "..=";
                let to = lower_expr(jt.next().expect("range end"), off);
                ForSource::Range {
                    from,
                    to,
                    inclusive,
                }
            } else {
                ForSource::Each(lower_expr(src, off))
            };
            let body = lower_body(it.next().expect("loop body"), off);
            StmtKind::For { var, source, body }
        }
        Rule::fn_stmt => {
            it.next(); // fn
            let name = ident(it.next().expect("function name"), off);
            let mut params = vec![];
            let mut body = None;
            for q in it {
                match q.as_rule() {
                    Rule::ident => params.push(ident(q, off)),
                    Rule::fn_value => {
                        let e = q.into_inner().next().expect("function value");
                        body = Some(FnBody::Expr(lower_expr(e, off)));
                    }
                    Rule::body => body = Some(FnBody::Stmts(lower_body(q, off))),
                    _ => {}
                }
            }
            StmtKind::Fn(std::rc::Rc::new(FnDef {
                name,
                params,
                body: body.expect("function body"),
                span: sp,
            }))
        }
        Rule::param_stmt => {
            it.next();
            let name = ident(it.next().expect("param name"), off);
            let value = lower_expr(it.next().expect("param value"), off);
            StmtKind::Param { name, value }
        }
        Rule::use_stmt => {
            it.next();
            StmtKind::Use {
                path: lower_str(it.next().expect("use path"), off),
            }
        }
        Rule::scale_stmt => {
            it.next();
            StmtKind::Scale {
                value: lower_expr(it.next().expect("scale value"), off),
            }
        }
        _ => StmtKind::Expr(lower_expr(it.next().expect("expr"), off)),
    };
    Stmt { kind, span: sp }
}

/// The statements of a `{ … }` body.
fn lower_body(p: Pair<Rule>, off: usize) -> Vec<Stmt> {
    p.into_inner()
        .filter(|q| q.as_rule() != Rule::rbrace)
        .map(|q| lower_stmt(q, off))
        .collect()
}

/// `B`, `W[i]`, `W[i][j]`.
fn lower_block_target(p: Pair<Rule>, off: usize) -> BlockTarget {
    let sp = span(&p, off);
    let mut it = p.into_inner();
    let name = ident(it.next().expect("block name"), off);
    let indices = it
        .map(|q| lower_expr(q.into_inner().next().expect("index"), off))
        .collect();
    BlockTarget {
        name,
        indices,
        span: sp,
    }
}

/// `edge B[k] [= mesh] [named "…" [type …]] [count n] [>= n] [<= n]`.
fn lower_edge_stmt(mut it: pest::iterators::Pairs<Rule>, off: usize) -> StmtKind {
    it.next();
    let target = lower_postfix(it.next().expect("edge target"), off);
    let mut value = None;
    let mut label = None;
    let mut patch_type = None;
    let mut limits = Vec::new();
    for q in it {
        match q.as_rule() {
            Rule::expr => value = Some(lower_expr(q, off)),
            Rule::edge_name => {
                let (l, t) = lower_edge_name(q, off);
                label = Some(l);
                patch_type = t;
            }
            Rule::edge_limit => {
                let sp = span(&q, off);
                let mut jt = q.into_inner();
                let head = jt.next().expect("limit kind");
                let kind = match head.as_str() {
                    ">=" => LimitKind::AtLeast,
                    "<=" => LimitKind::AtMost,
                    _ => LimitKind::Count,
                };
                let value = lower_expr(jt.next().expect("limit value"), off);
                limits.push(EdgeLimitExpr {
                    kind,
                    value,
                    span: sp,
                });
            }
            _ => {}
        }
    }
    StmtKind::Edge {
        target,
        value,
        label,
        patch_type,
        limits,
    }
}

/// `boundary [default] "name" [type …]`.
fn lower_boundary_stmt(mut it: pest::iterators::Pairs<Rule>, off: usize) -> StmtKind {
    it.next();
    let mut default = false;
    let mut name = None;
    let mut patch_type = None;
    for q in it {
        match q.as_rule() {
            Rule::kw_default => default = true,
            Rule::string => name = Some(lower_str(q, off)),
            Rule::patch_type => patch_type = Some(lower_patch_type(q, off)),
            _ => {}
        }
    }
    StmtKind::Boundary {
        default,
        name: name.expect("boundary name"),
        patch_type,
    }
}

/// `constrain a op b`.
fn lower_constrain_stmt(mut it: pest::iterators::Pairs<Rule>, off: usize) -> StmtKind {
    it.next();
    let lhs = lower_expr(it.next().expect("lhs"), off);
    let op_pair = it.next().expect("cmp");
    let op_span = span(&op_pair, off);
    let op = match op_pair.as_str() {
        "==" => CmpOp::Eq,
        "!=" => CmpOp::Ne,
        "<=" => CmpOp::Le,
        ">=" => CmpOp::Ge,
        "<" => CmpOp::Lt,
        _ => CmpOp::Gt,
    };
    let rhs = lower_expr(it.next().expect("rhs"), off);
    StmtKind::Constrain {
        lhs,
        op,
        op_span,
        rhs,
    }
}

/// `named "…" [type …]`.
fn lower_edge_name(p: Pair<Rule>, off: usize) -> (StrLit, Option<PatchTypeExpr>) {
    let mut it = p.into_inner();
    it.next(); // named
    let label = lower_str(it.next().expect("name string"), off);
    (label, it.next().map(|t| lower_patch_type(t, off)))
}

fn lower_patch_type(p: Pair<Rule>, off: usize) -> PatchTypeExpr {
    let sp = span(&p, off);
    let mut it = p.into_inner();
    it.next(); // type
    let word = ident(it.next().expect("type word"), off);
    let partner = it.next().map(|s| lower_str(s, off));
    PatchTypeExpr {
        word,
        partner,
        span: sp,
    }
}

fn lower_str(p: Pair<Rule>, off: usize) -> StrLit {
    let sp = span(&p, off);
    let body = p.into_inner().next().map(|b| b.as_str()).unwrap_or("");
    StrLit {
        value: body.to_string(),
        span: sp,
    }
}

fn lower_call(p: Pair<Rule>, off: usize) -> Call {
    let sp = span(&p, off);
    let mut it = p.into_inner();
    let callee = it.next().expect("callee");
    let func = ident(callee.into_inner().next().expect("callee ident"), off);
    let args = it
        .filter(|a| a.as_rule() == Rule::arg)
        .map(|a| {
            let inner = a.into_inner().next().expect("arg");
            match inner.as_rule() {
                Rule::named_arg => {
                    let mut jt = inner.into_inner();
                    let name = ident(jt.next().expect("arg name"), off);
                    let value = lower_expr(jt.next().expect("arg value"), off);
                    Arg {
                        name: Some(name),
                        value,
                    }
                }
                _ => Arg {
                    name: None,
                    value: lower_expr(inner, off),
                },
            }
        })
        .collect();
    Call {
        func,
        args,
        span: sp,
    }
}

fn lower_expr(p: Pair<Rule>, off: usize) -> Expr {
    match p.as_rule() {
        Rule::expr => lower_expr(p.into_inner().next().expect("expr"), off),
        Rule::sum | Rule::product => {
            let mut it = p.into_inner();
            let mut lhs = lower_expr(it.next().expect("operand"), off);
            while let Some(op) = it.next() {
                let rhs = lower_expr(it.next().expect("operand"), off);
                let op = match op.as_str() {
                    "+" => BinOp::Add,
                    "-" => BinOp::Sub,
                    "*" => BinOp::Mul,
                    _ => BinOp::Div,
                };
                let sp = lhs.span.join(rhs.span);
                lhs = Expr {
                    kind: ExprKind::Binary(op, Box::new(lhs), Box::new(rhs)),
                    span: sp,
                };
            }
            lhs
        }
        Rule::unary => {
            let sp = span(&p, off);
            let mut negs = 0;
            let mut inner = None;
            for q in p.into_inner() {
                if q.as_rule() == Rule::neg {
                    negs += 1;
                } else {
                    inner = Some(lower_postfix(q, off));
                }
            }
            let mut e = inner.expect("unary operand");
            for _ in 0..negs {
                e = Expr {
                    kind: ExprKind::Neg(Box::new(e)),
                    span: sp,
                };
            }
            e
        }
        Rule::postfix => lower_postfix(p, off),
        _ => lower_primary(p, off),
    }
}

fn lower_postfix(p: Pair<Rule>, off: usize) -> Expr {
    let mut it = p.into_inner();
    let mut e = lower_primary(it.next().expect("primary"), off);
    for q in it {
        let qs = span(&q, off);
        let sp = e.span.join(qs);
        e = match q.as_rule() {
            Rule::member => {
                let name = ident(q.into_inner().next().expect("member"), off);
                Expr {
                    kind: ExprKind::Member(Box::new(e), name),
                    span: sp,
                }
            }
            _ => {
                let idx = lower_expr(q.into_inner().next().expect("index"), off);
                Expr {
                    kind: ExprKind::Index(Box::new(e), Box::new(idx)),
                    span: sp,
                }
            }
        };
    }
    e
}

fn lower_primary(p: Pair<Rule>, off: usize) -> Expr {
    let p = if p.as_rule() == Rule::primary {
        p.into_inner().next().expect("primary inner")
    } else {
        p
    };
    let sp = span(&p, off);
    let kind = match p.as_rule() {
        Rule::number => ExprKind::Number(p.as_str().parse().unwrap_or(f64::NAN)),
        Rule::string => ExprKind::Str(lower_str(p, off).value),
        Rule::ident => ExprKind::Name(p.as_str().to_string()),
        Rule::call => ExprKind::Call(lower_call(p, off)),
        Rule::tuple => {
            let commas = p
                .clone()
                .into_inner()
                .filter(|q| q.as_rule() == Rule::comma)
                .count();
            let mut items = exprs(p, off);
            if items.len() == 1 && commas == 0 {
                return items.remove(0);
            }
            ExprKind::Tuple(items)
        }
        Rule::list => ExprKind::List(exprs(p, off)),
        _ => ExprKind::Name(p.as_str().to_string()),
    };
    Expr { kind, span: sp }
}

fn exprs(p: Pair<Rule>, off: usize) -> Vec<Expr> {
    p.into_inner()
        .filter(|q| q.as_rule() == Rule::expr)
        .map(|q| lower_expr(q, off))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Parentheses nest in linear time: 500 levels used to take 2^500
    /// steps. A thread with a generous deadline turns a regression into a
    /// failure instead of a hang.
    #[test]
    fn deep_parentheses_parse() {
        let depth = 500;
        let src = format!(
            "let a = {}1{}\nlet p = ({}1, 2{})\n",
            "(".repeat(depth),
            ")".repeat(depth),
            "(".repeat(depth),
            ")".repeat(depth)
        );
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::Builder::new()
            .stack_size(64 << 20)
            .spawn(move || {
                let (prog, diags) = parse_program(&src);
                let _ = tx.send((prog.stmts.len(), diags.len()));
            })
            .expect("thread");
        let (stmts, diags) = rx
            .recv_timeout(std::time::Duration::from_secs(30))
            .expect("parsing 500 nested parentheses did not finish in 30 s");
        assert_eq!((stmts, diags), (2, 0));
    }

    #[test]
    fn a_single_parenthesised_expression_is_not_a_tuple() {
        let (prog, diags) = parse_program("let a = (1)\nlet b = (1, 2)\nlet c = (1,)\n");
        assert!(diags.is_empty());
        let kinds: Vec<bool> = prog
            .stmts
            .iter()
            .map(|s| match &s.kind {
                StmtKind::Let { value, .. } => matches!(value.kind, ExprKind::Tuple(_)),
                _ => false,
            })
            .collect();
        assert_eq!(kinds, [false, true, true]);
    }
}
