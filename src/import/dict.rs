//! OpenFOAM dictionaries as blockMesh reads them: a tokenizer (`//` and
//! `/* */` comments, words, numbers, strings, brackets) and a parser into a
//! tree of entries with spans, expanding `$var` / `${var}`, `#include
//! "file"` (relative, inside the case), `#calc "…"` and `#eval{ … }` /
//! `#eval "…"` (arithmetic only: docs/import.md) as it goes.
//!
//! Every value keeps where it came from (`Loc`: a file of [`Files`] and a
//! byte span in it), so that the translation can point at the dict line.

use crate::codes;
use crate::diag::{Diagnostic, Span};
use std::path::{Component, Path, PathBuf};

/// Where a value was read: a file (index into [`Files`]) and a span in it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Loc {
    pub file: usize,
    pub span: Span,
}

/// A value of a dictionary entry.
#[derive(Debug, Clone, PartialEq)]
pub enum Kind {
    Num(f64),
    Word(String),
    Str(String),
    /// `( … )` or `[ … ]`
    List(Vec<Node>),
    /// `{ … }`
    Dict(Vec<Entry>),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    pub kind: Kind,
    pub loc: Loc,
}

/// `key value… ;` or `key { … }` (then `value` is one `Kind::Dict` node).
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    pub key: String,
    pub key_loc: Loc,
    pub value: Vec<Node>,
}

/// The files read: the dict itself (index 0) and every included file, with
/// the location of the `#include` that brought each in.
#[derive(Debug, Default)]
pub struct Files {
    pub files: Vec<SourceFile>,
}

#[derive(Debug)]
pub struct SourceFile {
    pub path: PathBuf,
    pub text: String,
    pub included_at: Option<Loc>,
}

impl Files {
    /// The span in the dict itself (file 0) that `loc` comes from: its own
    /// span, or that of the `#include` that (transitively) brought it in,
    /// with a note naming the included file and line.
    pub fn root_span(&self, loc: Loc) -> (Span, Option<String>) {
        if loc.file == 0 || loc.file >= self.files.len() {
            return (loc.span, None);
        }
        let f = &self.files[loc.file];
        let line = line_of(&f.text, loc.span.start);
        let note = format!("in {} line {line}", f.path.display());
        let mut at = f.included_at.unwrap_or_default();
        while at.file != 0 && at.file < self.files.len() {
            at = self.files[at.file].included_at.unwrap_or_default();
        }
        (at.span, Some(note))
    }

    /// The 1-based line of `loc` in the dict itself (an included value:
    /// the line of its `#include`).
    pub fn root_line(&self, loc: Loc) -> usize {
        let (span, _) = self.root_span(loc);
        self.files
            .first()
            .map_or(1, |f| line_of(&f.text, span.start))
    }

    /// A diagnostic label at `loc` (mapped into the dict itself).
    pub fn label(&self, d: Diagnostic, loc: Loc, text: &str) -> Diagnostic {
        let (span, note) = self.root_span(loc);
        match note {
            Some(n) => d.label(span, format!("{text} ({n})")),
            None => d.label(span, text),
        }
    }
}

pub fn line_of(text: &str, byte: usize) -> usize {
    let end = byte.min(text.len());
    text.as_bytes()[..end]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

// ---------------------------------------------------------------- tokens

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Num(f64),
    Word(String),
    Str(String),
    /// `$name` or `${name}`
    Var(String),
    /// `#include`, `#eval`, …
    Directive(String),
    Open(char),
    Close(char),
    Semi,
}

#[derive(Debug, Clone)]
struct Token {
    tok: Tok,
    span: Span,
}

fn is_delim(c: char) -> bool {
    c.is_whitespace() || matches!(c, '(' | ')' | '{' | '}' | '[' | ']' | ';' | '"')
}

fn syntax_error(file: usize, span: Span, msg: impl Into<String>, label: &str) -> TokErr {
    Box::new((
        Loc { file, span },
        Diagnostic::error(codes::IMPORT_SYNTAX, msg),
        label.to_string(),
    ))
}

/// Where, what and the label: boxed, as errors are rare and the Ok path
/// should stay small.
type TokErr = Box<(Loc, Diagnostic, String)>;

fn tokenize(text: &str, file: usize) -> Result<Vec<Token>, TokErr> {
    let bytes = text.as_bytes();
    let mut out = vec![];
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i] as char;
        if c.is_ascii_whitespace() {
            i += 1;
            continue;
        }
        if text[i..].starts_with("//") {
            while i < bytes.len() && bytes[i] != b'\n' {
                i += 1;
            }
            continue;
        }
        if text[i..].starts_with("/*") {
            match text[i + 2..].find("*/") {
                Some(k) => i += 2 + k + 2,
                None => {
                    return Err(syntax_error(
                        file,
                        Span::new(i, i + 2),
                        "unterminated comment",
                        "this `/*` is never closed",
                    ))
                }
            }
            continue;
        }
        let start = i;
        match c {
            '(' | '{' | '[' => {
                out.push(Token {
                    tok: Tok::Open(c),
                    span: Span::new(i, i + 1),
                });
                i += 1;
            }
            ')' | '}' | ']' => {
                out.push(Token {
                    tok: Tok::Close(c),
                    span: Span::new(i, i + 1),
                });
                i += 1;
            }
            ';' => {
                out.push(Token {
                    tok: Tok::Semi,
                    span: Span::new(i, i + 1),
                });
                i += 1;
            }
            '"' => {
                let mut s = String::new();
                i += 1;
                let mut closed = false;
                while i < bytes.len() {
                    let ch = text[i..].chars().next().unwrap_or('"');
                    if ch == '\\' && i + 1 < bytes.len() {
                        let next = text[i + 1..].chars().next().unwrap_or(' ');
                        s.push(next);
                        i += 1 + next.len_utf8();
                        continue;
                    }
                    i += ch.len_utf8();
                    if ch == '"' {
                        closed = true;
                        break;
                    }
                    s.push(ch);
                }
                if !closed {
                    return Err(syntax_error(
                        file,
                        Span::new(start, start + 1),
                        "unterminated string",
                        "this `\"` is never closed",
                    ));
                }
                out.push(Token {
                    tok: Tok::Str(s),
                    span: Span::new(start, i),
                });
            }
            '$' if text[i + 1..].starts_with('{') => match text[i + 2..].find('}') {
                Some(k) => {
                    let name = text[i + 2..i + 2 + k].to_string();
                    i += 2 + k + 1;
                    out.push(Token {
                        tok: Tok::Var(name),
                        span: Span::new(start, i),
                    });
                }
                None => {
                    return Err(syntax_error(
                        file,
                        Span::new(i, i + 2),
                        "unterminated `${`",
                        "no closing `}`",
                    ))
                }
            },
            _ => {
                while i < bytes.len() {
                    let ch = text[i..].chars().next().unwrap_or(' ');
                    if is_delim(ch) {
                        break;
                    }
                    i += ch.len_utf8();
                }
                let word = &text[start..i];
                let span = Span::new(start, i);
                let tok = if let Some(v) = word.strip_prefix('$') {
                    Tok::Var(v.to_string())
                } else if word.starts_with('#') {
                    Tok::Directive(word.to_string())
                } else if let Some(x) = parse_number(word) {
                    Tok::Num(x)
                } else {
                    Tok::Word(word.to_string())
                };
                out.push(Token { tok, span });
            }
        }
    }
    Ok(out)
}

/// A number as OpenFOAM writes one (no `inf`/`nan` words: those stay words).
fn parse_number(w: &str) -> Option<f64> {
    let first = w.chars().next()?;
    if !(first.is_ascii_digit() || matches!(first, '-' | '+' | '.')) {
        return None;
    }
    if !w
        .chars()
        .all(|c| c.is_ascii_digit() || matches!(c, '-' | '+' | '.' | 'e' | 'E'))
    {
        return None;
    }
    w.parse::<f64>().ok().filter(|x| x.is_finite())
}

// ---------------------------------------------------------------- parser

/// How deep includes and brackets may nest.
const MAX_INCLUDE_DEPTH: usize = 16;
const MAX_NESTING: usize = 200;

/// Reads `path`'s text (already read as `text`) into its top-level entries,
/// with every included file in `files`.
pub fn parse(text: &str, path: &Path) -> (Files, Result<Vec<Entry>, Vec<Diagnostic>>) {
    let mut p = Parser {
        files: Files::default(),
        case_dir: case_dir(path),
        scopes: vec![],
    };
    p.files.files.push(SourceFile {
        path: path.to_path_buf(),
        text: text.to_string(),
        included_at: None,
    });
    let result = p.parse_file(0, 0).map_err(|e| {
        let (loc, d, label) = *e;
        let d = p.files.label(d, loc, &label);
        vec![d]
    });
    (p.files, result)
}

/// The case directory of `system/blockMeshDict`: the dict's folder's
/// parent when that folder is `system`, else the dict's own folder.
fn case_dir(path: &Path) -> PathBuf {
    let dir = path.parent().unwrap_or(Path::new(""));
    if dir.file_name().is_some_and(|n| n == "system") {
        dir.parent().unwrap_or(Path::new("")).to_path_buf()
    } else {
        dir.to_path_buf()
    }
}

struct Parser {
    files: Files,
    case_dir: PathBuf,
    /// The entries read so far, innermost dictionary last (for `$var`).
    scopes: Vec<Vec<Entry>>,
}

type PResult<T> = Result<T, TokErr>;

struct Cursor {
    toks: Vec<Token>,
    pos: usize,
    file: usize,
    /// the end of the file (for "expected … at the end" spans)
    end: usize,
}

impl Cursor {
    fn peek(&self) -> Option<&Token> {
        self.toks.get(self.pos)
    }
    fn next(&mut self) -> Option<Token> {
        let t = self.toks.get(self.pos).cloned();
        self.pos += 1;
        t
    }
    fn loc(&self, span: Span) -> Loc {
        Loc {
            file: self.file,
            span,
        }
    }
    fn end_loc(&self) -> Loc {
        self.loc(Span::new(self.end, self.end))
    }
}

fn closing(open: char) -> char {
    match open {
        '(' => ')',
        '[' => ']',
        _ => '}',
    }
}

impl Parser {
    fn parse_file(&mut self, file: usize, depth: usize) -> PResult<Vec<Entry>> {
        let text = self.files.files[file].text.clone();
        let toks = tokenize(&text, file)?;
        let mut cur = Cursor {
            toks,
            pos: 0,
            file,
            end: text.len(),
        };
        self.scopes.push(vec![]);
        let r = self.entries(&mut cur, None, depth, 0);
        let scope = self.scopes.pop().unwrap_or_default();
        r.map(|()| scope)
    }

    /// Entries until `}` (when `close` is given) or the end of the file;
    /// they go into the innermost scope.
    fn entries(
        &mut self,
        cur: &mut Cursor,
        close: Option<Span>,
        depth: usize,
        nest: usize,
    ) -> PResult<()> {
        if nest > MAX_NESTING {
            let span = cur.peek().map_or(Span::default(), |t| t.span);
            return Err(syntax_error(
                cur.file,
                span,
                "dictionary nested too deeply",
                "here",
            ));
        }
        loop {
            let Some(t) = cur.next() else {
                if let Some(open) = close {
                    return Err(syntax_error(
                        cur.file,
                        open,
                        "`{` is never closed",
                        "this dictionary has no `}`",
                    ));
                }
                return Ok(());
            };
            match t.tok {
                Tok::Close('}') if close.is_some() => return Ok(()),
                Tok::Semi => continue,
                Tok::Directive(d) => self.directive(cur, &d, t.span, depth)?,
                Tok::Word(key) | Tok::Str(key) => {
                    let key_loc = cur.loc(t.span);
                    let value = if matches!(cur.peek().map(|t| &t.tok), Some(Tok::Open('{'))) {
                        let open = cur.next().map_or(t.span, |t| t.span);
                        self.scopes.push(vec![]);
                        let r = self.entries(cur, Some(open), depth, nest + 1);
                        let sub = self.scopes.pop().unwrap_or_default();
                        r?;
                        vec![Node {
                            kind: Kind::Dict(sub),
                            loc: cur.loc(open),
                        }]
                    } else {
                        self.values(cur, None, depth, nest + 1)?
                    };
                    if let Some(scope) = self.scopes.last_mut() {
                        // a later entry of the same key replaces the earlier
                        scope.retain(|e| e.key != key);
                        scope.push(Entry {
                            key,
                            key_loc,
                            value,
                        });
                    }
                }
                Tok::Var(name) => {
                    // `$dict;` merges a dictionary's entries here
                    let loc = cur.loc(t.span);
                    let nodes = self.lookup(&name, loc)?;
                    match nodes.as_slice() {
                        [Node {
                            kind: Kind::Dict(entries),
                            ..
                        }] => {
                            if let Some(scope) = self.scopes.last_mut() {
                                for e in entries {
                                    scope.retain(|x| x.key != e.key);
                                    scope.push(e.clone());
                                }
                            }
                        }
                        _ => {
                            return Err(syntax_error(
                                cur.file,
                                t.span,
                                format!("`${name}` stands where an entry should be, but it is not a dictionary"),
                                "expected `key value;`",
                            ))
                        }
                    }
                }
                _ => {
                    return Err(syntax_error(
                        cur.file,
                        t.span,
                        "expected an entry (`key value;` or `key { … }`)",
                        "unexpected here",
                    ))
                }
            }
        }
    }

    /// The values of a primitive entry up to its `;` (when `close` is none)
    /// or the items of a list up to its closing bracket.
    fn values(
        &mut self,
        cur: &mut Cursor,
        close: Option<(char, Span)>,
        depth: usize,
        nest: usize,
    ) -> PResult<Vec<Node>> {
        if nest > MAX_NESTING {
            let span = cur.peek().map_or(Span::default(), |t| t.span);
            return Err(syntax_error(
                cur.file,
                span,
                "list nested too deeply",
                "here",
            ));
        }
        let mut out = vec![];
        loop {
            let Some(t) = cur.next() else {
                return Err(match close {
                    Some((c, open)) => syntax_error(
                        cur.file,
                        open,
                        format!("`{c}` is never closed"),
                        "this list has no closing bracket",
                    ),
                    None => {
                        let end = cur.end_loc();
                        syntax_error(
                            end.file,
                            end.span,
                            "expected `;` at the end of the entry",
                            "the file ends here",
                        )
                    }
                });
            };
            let loc = cur.loc(t.span);
            match t.tok {
                Tok::Semi if close.is_none() => return Ok(out),
                Tok::Semi => {
                    return Err(syntax_error(
                        cur.file,
                        t.span,
                        "`;` inside a list",
                        "lists hold values, not entries",
                    ))
                }
                Tok::Close(c) => match close {
                    Some((open, _)) if closing(open) == c => return Ok(out),
                    _ => {
                        return Err(syntax_error(
                            cur.file,
                            t.span,
                            format!("unexpected `{c}`"),
                            "nothing to close here",
                        ))
                    }
                },
                Tok::Open('{') => {
                    self.scopes.push(vec![]);
                    let r = self.entries(cur, Some(t.span), depth, nest + 1);
                    let sub = self.scopes.pop().unwrap_or_default();
                    r?;
                    out.push(Node {
                        kind: Kind::Dict(sub),
                        loc,
                    });
                }
                Tok::Open(c) => {
                    let items = self.values(cur, Some((c, t.span)), depth, nest + 1)?;
                    let end = cur
                        .toks
                        .get(cur.pos.saturating_sub(1))
                        .map_or(t.span.end, |t| t.span.end);
                    out.push(Node {
                        kind: Kind::List(items),
                        loc: cur.loc(Span::new(t.span.start, end)),
                    });
                }
                Tok::Num(x) => out.push(Node {
                    kind: Kind::Num(x),
                    loc,
                }),
                Tok::Word(w) => out.push(Node {
                    kind: Kind::Word(w),
                    loc,
                }),
                Tok::Str(s) => out.push(Node {
                    kind: Kind::Str(s),
                    loc,
                }),
                Tok::Var(name) => {
                    // the variable's tokens, but pointing at the `$name`
                    for mut n in self.lookup(&name, loc)? {
                        relocate(&mut n, loc);
                        out.push(n);
                    }
                }
                Tok::Directive(d) => match d.as_str() {
                    "#calc" | "#eval" => {
                        let (text, span) = self.expression_text(cur, &d, t.span)?;
                        let x = self.evaluate(&text, cur.loc(span))?;
                        out.push(Node {
                            kind: Kind::Num(x),
                            loc: cur.loc(span),
                        });
                    }
                    _ => return Err(self.unsupported_directive(cur, &d, t.span)),
                },
            }
        }
    }

    /// `#include "file"` and friends at entry level.
    fn directive(&mut self, cur: &mut Cursor, d: &str, span: Span, depth: usize) -> PResult<()> {
        match d {
            "#include" | "#sinclude" | "#includeIfPresent" => {
                let Some(Token {
                    tok: Tok::Str(name),
                    span: name_span,
                }) = cur.next()
                else {
                    return Err(syntax_error(
                        cur.file,
                        span,
                        format!("`{d}` needs a file name in quotes"),
                        "no \"file\" after this",
                    ));
                };
                let whole = Span::new(span.start, name_span.end);
                let loc = cur.loc(whole);
                let optional = d != "#include";
                let Some(path) = self.include_path(cur.file, &name, loc)? else {
                    return Ok(());
                };
                let text = match std::fs::read_to_string(&path) {
                    Ok(t) => t,
                    Err(_) if optional => return Ok(()),
                    Err(e) => {
                        return Err(Box::new((
                            loc,
                            Diagnostic::error(
                                codes::IMPORT_INCLUDE,
                                format!("cannot read included file {}: {e}", path.display()),
                            )
                            .help("the path is relative to the including file's folder"),
                            "included here".into(),
                        )))
                    }
                };
                if depth >= MAX_INCLUDE_DEPTH {
                    return Err(Box::new((
                        loc,
                        Diagnostic::error(
                            codes::IMPORT_INCLUDE,
                            format!("includes nested deeper than {MAX_INCLUDE_DEPTH}"),
                        )
                        .help("a file that includes itself never ends"),
                        "included here".into(),
                    )));
                }
                let file = self.files.files.len();
                self.files.files.push(SourceFile {
                    path,
                    text,
                    included_at: Some(loc),
                });
                let entries = self.parse_file(file, depth + 1)?;
                if let Some(scope) = self.scopes.last_mut() {
                    for e in entries {
                        scope.retain(|x| x.key != e.key);
                        scope.push(e);
                    }
                }
                Ok(())
            }
            "#inputMode" => {
                // a mode word (merge/overwrite/default): entries replace
                // earlier ones either way here
                cur.next();
                Ok(())
            }
            _ => Err(self.unsupported_directive(cur, d, span)),
        }
    }

    fn unsupported_directive(&self, cur: &Cursor, d: &str, span: Span) -> TokErr {
        let help = match d {
            "#codeStream" => {
                "blk does not compile C++: write the values the code computes into the dict"
            }
            "#includeEtc" | "#includeFunc" => "copy the entries you need into the dict",
            _ => "blk import reads #include, #calc and #eval (arithmetic); write the value itself",
        };
        Box::new((
            cur.loc(span),
            Diagnostic::error(
                codes::IMPORT_UNSUPPORTED,
                format!("the directive `{d}` is not supported by blk import"),
            )
            .help(help),
            "unsupported directive".into(),
        ))
    }

    /// The file an `#include "name"` means: relative to the including
    /// file, inside the case directory (see docs/import.md).
    fn include_path(&self, from: usize, name: &str, loc: Loc) -> PResult<Option<PathBuf>> {
        let refuse = |msg: String, help: &str| {
            Err(Box::new((
                loc,
                Diagnostic::error(codes::IMPORT_INCLUDE, msg).help(help.to_string()),
                "included here".to_string(),
            )))
        };
        if name.contains('$') || name.starts_with('<') || name.starts_with('~') {
            return refuse(
                format!("`#include \"{name}\"` uses a variable or a special folder"),
                "blk import includes only plain relative paths; copy the entries into the dict",
            );
        }
        let rel = Path::new(name);
        if rel.is_absolute() {
            return refuse(
                format!("`#include \"{name}\"` is an absolute path"),
                "blk import reads only files of the case, by relative paths, so that importing a dict cannot read files elsewhere on the machine",
            );
        }
        let base = self.files.files[from]
            .path
            .parent()
            .unwrap_or(Path::new(""))
            .to_path_buf();
        let joined = normalize(&base.join(rel));
        let case = normalize(&self.case_dir);
        let inside = match (&joined, &case) {
            (Some(j), Some(c)) => j.starts_with(c),
            _ => false,
        };
        if !inside {
            return refuse(
                format!("`#include \"{name}\"` leaves the case directory"),
                "blk import reads only files inside the case (the folder holding system/); copy the file into the case",
            );
        }
        Ok(joined)
    }

    /// The value of `$name`: the innermost entry of that key, searched
    /// outwards through the enclosing dictionaries. `$a.b` looks into a
    /// sub-dictionary; `$:a.b` starts at the top.
    fn lookup(&self, name: &str, loc: Loc) -> PResult<Vec<Node>> {
        let (top, path) = match name.strip_prefix(':') {
            Some(rest) => (true, rest),
            None => (false, name),
        };
        let mut parts = path.split('.');
        let first = parts.next().unwrap_or("");
        let scopes: Vec<&Vec<Entry>> = if top {
            self.scopes.iter().take(1).collect()
        } else {
            self.scopes.iter().rev().collect()
        };
        let mut found = scopes
            .iter()
            .find_map(|s| s.iter().rev().find(|e| e.key == first))
            .map(|e| e.value.clone());
        for part in parts {
            found = match found.as_deref() {
                Some(
                    [Node {
                        kind: Kind::Dict(entries),
                        ..
                    }],
                ) => entries
                    .iter()
                    .rev()
                    .find(|e| e.key == part)
                    .map(|e| e.value.clone()),
                _ => None,
            };
        }
        found.ok_or_else(|| {
            Box::new((
                loc,
                Diagnostic::error(codes::IMPORT_ENTRY, format!("unknown variable `${name}`")),
                "not defined before this use".into(),
            ))
        })
    }

    /// The text of `#calc "…"`, `#eval "…"` or `#eval{ … }` and its span.
    fn expression_text(&self, cur: &mut Cursor, d: &str, span: Span) -> PResult<(String, Span)> {
        let text = &self.files.files[cur.file].text;
        match cur.next() {
            Some(Token {
                tok: Tok::Str(s),
                span: s_span,
            }) => Ok((s, Span::new(span.start, s_span.end))),
            Some(Token {
                tok: Tok::Open('{'),
                span: open,
            }) => {
                // the raw text up to the matching `}`
                let mut level = 1;
                while let Some(t) = cur.next() {
                    match t.tok {
                        Tok::Open('{') => level += 1,
                        Tok::Close('}') => {
                            level -= 1;
                            if level == 0 {
                                let body = text[open.end..t.span.start].to_string();
                                return Ok((body, Span::new(span.start, t.span.end)));
                            }
                        }
                        _ => {}
                    }
                }
                Err(syntax_error(
                    cur.file,
                    open,
                    format!("`{d}{{` is never closed"),
                    "no `}`",
                ))
            }
            _ => Err(syntax_error(
                cur.file,
                span,
                format!("`{d}` needs an expression in quotes or braces"),
                "no expression after this",
            )),
        }
    }

    fn evaluate(&self, text: &str, loc: Loc) -> PResult<f64> {
        let vars = |name: &str| -> Result<f64, String> {
            let nodes = self
                .lookup(name, loc)
                .map_err(|_| format!("unknown variable `${name}`"))?;
            match nodes.as_slice() {
                [Node {
                    kind: Kind::Num(x), ..
                }] => Ok(*x),
                _ => Err(format!("`${name}` is not a single number")),
            }
        };
        super::expr::eval(text, &vars).map_err(|msg| {
            Box::new((
                loc,
                Diagnostic::error(codes::IMPORT_EVAL, format!("cannot evaluate `{}`: {msg}", text.trim()))
                    .help("blk import evaluates + - * / with parentheses, numbers, $variables, pi and pow/sqrt/sin/cos/tan/exp/log/abs/min/max/degToRad/radToDeg"),
                "this expression".into(),
            ))
        })
    }
}

/// Points a copied value (from a `$var`) at the place it was used.
fn relocate(n: &mut Node, loc: Loc) {
    n.loc = loc;
    match &mut n.kind {
        Kind::List(items) => items.iter_mut().for_each(|m| relocate(m, loc)),
        Kind::Dict(entries) => entries.iter_mut().for_each(|e| {
            e.key_loc = loc;
            e.value.iter_mut().for_each(|m| relocate(m, loc));
        }),
        _ => {}
    }
}

/// `a/b/../c` → `a/c` without touching the file system; `None` when `..`
/// climbs above the start of a relative path.
fn normalize(p: &Path) -> Option<PathBuf> {
    let mut out: Vec<Component> = vec![];
    for c in p.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => match out.last() {
                Some(Component::Normal(_)) => {
                    out.pop();
                }
                Some(Component::RootDir) => {}
                _ => return None,
            },
            other => out.push(other),
        }
    }
    Some(out.iter().collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entries(text: &str) -> Vec<Entry> {
        let (_, r) = parse(text, Path::new("case/system/blockMeshDict"));
        r.expect("parses")
    }

    #[test]
    fn comments_lists_dicts_and_variables() {
        let e = entries(
            "/* c */ a 2; // x\n b ($a (1 -2.5e1)); c { d $a; } e $c.d; f #eval{ 2*$a + 1 }; g #calc \"$a/4\";",
        );
        let keys: Vec<&str> = e.iter().map(|e| e.key.as_str()).collect();
        assert_eq!(keys, ["a", "b", "c", "e", "f", "g"]);
        let Kind::List(b) = &e[1].value[0].kind else {
            panic!("b is a list")
        };
        assert_eq!(b[0].kind, Kind::Num(2.0));
        let Kind::List(inner) = &b[1].kind else {
            panic!("inner list")
        };
        assert_eq!(inner[1].kind, Kind::Num(-25.0));
        assert_eq!(e[3].value[0].kind, Kind::Num(2.0));
        assert_eq!(e[4].value[0].kind, Kind::Num(5.0));
        assert_eq!(e[5].value[0].kind, Kind::Num(0.5));
    }

    #[test]
    fn errors_are_diagnostics() {
        for bad in [
            "a (1 2;",
            "a 1",
            "/* x",
            "a $nope;",
            "#include \"/etc/passwd\"",
            "#include \"../../x\"",
            "a #eval{ 1/ };",
            "a #codeStream { };",
            "}",
        ] {
            let (_, r) = parse(bad, Path::new("case/system/blockMeshDict"));
            assert!(r.is_err(), "{bad:?} should fail");
        }
    }

    #[test]
    fn later_entries_replace_earlier_ones() {
        let e = entries("a 1; a 2; b $a;");
        assert_eq!(e.len(), 2);
        assert_eq!(e[1].value[0].kind, Kind::Num(2.0));
    }
}
