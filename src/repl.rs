//! The REPL: one session, cloned before each input and restored when the
//! input fails; multi-line input while brackets are open; completion of
//! keywords and bound names; history in ~/.blk_history. With piped stdin
//! it reads lines plainly (no prompt editing) so it can be scripted.

use crate::diag;
use crate::eval::{Options, Session, BUILTINS};
use crate::names;
use crate::syntax;
use rustyline::completion::{Completer, Pair};
use rustyline::error::ReadlineError;
use rustyline::highlight::Highlighter;
use rustyline::hint::Hinter;
use rustyline::validate::{ValidationContext, ValidationResult, Validator};
use rustyline::{Context, Editor, Helper};
use std::cell::RefCell;
use std::io::{BufRead, IsTerminal, Write};
use std::rc::Rc;

const HELP: &str = "\
blk REPL — statements are evaluated as you enter them.
  block B = quad((0,0), (1,0), (1,1), (0,1))     define a block
  refine B with pair(n = [4, 3, 1, 4, 3, 3])     apply a template
  print B   /   B.N   /   B.elements            inspect
  write B \"b.vtk\"                               write a file
commands:
  :help          this text
  :load FILE     run a script file into the session
  :reset         forget everything
  :quit          leave (also Ctrl-D)";

/// Whether brackets are still open (ignoring strings and comments).
pub fn needs_more(input: &str) -> bool {
    let mut depth: i64 = 0;
    let mut in_str = false;
    let mut in_comment = false;
    for c in input.chars() {
        if in_comment {
            if c == '\n' {
                in_comment = false;
            }
            continue;
        }
        if in_str {
            if c == '"' || c == '\n' {
                in_str = false;
            }
            continue;
        }
        match c {
            '#' => in_comment = true,
            '"' => in_str = true,
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth -= 1,
            _ => {}
        }
    }
    depth > 0
}

struct BlkHelper {
    names: Rc<RefCell<Vec<String>>>,
}

impl Completer for BlkHelper {
    type Candidate = Pair;
    fn complete(
        &self,
        line: &str,
        pos: usize,
        _ctx: &Context<'_>,
    ) -> rustyline::Result<(usize, Vec<Pair>)> {
        let start = line[..pos]
            .rfind(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == ':'))
            .map(|i| i + 1)
            .unwrap_or(0);
        let word = &line[start..pos];
        if word.is_empty() {
            return Ok((start, vec![]));
        }
        let mut cands: Vec<String> = completions(word, &self.names.borrow());
        cands.dedup();
        Ok((
            start,
            cands
                .into_iter()
                .map(|c| Pair {
                    display: c.clone(),
                    replacement: c,
                })
                .collect(),
        ))
    }
}

/// Completion candidates for a word prefix.
pub fn completions(word: &str, names: &[String]) -> Vec<String> {
    let commands = [":help", ":load", ":reset", ":quit"];
    let mut out: Vec<String> = names::KEYWORDS
        .iter()
        .map(|k| k.word)
        .chain(commands)
        .chain(crate::boundary::PatchKind::WORDS.iter().copied())
        .chain(BUILTINS.iter().map(|b| b.name))
        .chain(names::TEMPLATES.iter().map(|t| t.name))
        .chain(names::OBJECTIVES.iter().map(|o| o.name))
        .map(str::to_string)
        .chain(names.iter().cloned())
        .filter(|c| c.starts_with(word))
        .collect();
    out.sort();
    out.dedup();
    out
}

impl Hinter for BlkHelper {
    type Hint = String;
}
impl Highlighter for BlkHelper {}
impl Validator for BlkHelper {
    fn validate(&self, ctx: &mut ValidationContext) -> rustyline::Result<ValidationResult> {
        if needs_more(ctx.input()) {
            Ok(ValidationResult::Incomplete)
        } else {
            Ok(ValidationResult::Valid(None))
        }
    }
}
impl Helper for BlkHelper {}

/// Evaluates one REPL input against the session; on failure the session
/// is restored. The input joins the session's sources (and stays there
/// when the session is restored), so later diagnostics can point back
/// into it. Returns (output, rendered diagnostics, whether it failed).
pub fn eval_input(session: &mut Session, input: &str, color: bool) -> (String, String, bool) {
    let saved = session.clone();
    let name = format!("<input {}>", session.sources.pieces() + 1);
    let base = session.sources.push(&name, input);
    let (program, mut diags) = syntax::parse_program_at(input, base);
    if diags.is_empty() {
        for stmt in &program.stmts {
            let d = session.run_stmt(stmt, true);
            if !d.is_empty() {
                diags = d;
                break;
            }
        }
    }
    let out = session.take_output();
    let failed = diags.iter().any(|d| d.severity == diag::Severity::Error);
    if failed {
        restore(session, saved);
    }
    if diags.is_empty() {
        return (out, String::new(), false);
    }
    (
        out,
        diag::render_sources(&diags, &session.sources, color),
        failed,
    )
}

/// Puts back the session as it was, keeping the sources read since.
fn restore(session: &mut Session, saved: Session) {
    let sources = std::mem::take(&mut session.sources);
    *session = saved;
    session.sources = sources;
}

enum Action {
    Continue,
    Quit,
}

fn command(
    session: &mut Session,
    line: &str,
    color: bool,
    out: &mut dyn Write,
) -> std::io::Result<Action> {
    let mut parts = line.trim().splitn(2, char::is_whitespace);
    let cmd = parts.next().unwrap_or("");
    let arg = parts.next().unwrap_or("").trim();
    match cmd {
        ":quit" | ":q" | ":exit" => return Ok(Action::Quit),
        ":help" | ":h" => writeln!(out, "{HELP}")?,
        ":reset" => {
            *session = Session::new(session.options.clone());
            writeln!(out, "session reset")?;
        }
        ":load" => match crate::syntax::read_source(std::path::Path::new(arg)) {
            Ok(src) => {
                let saved = session.clone();
                let base = session.sources.push(arg, &src);
                let diags = session.run_source_at(&src, base);
                write!(out, "{}", session.take_output())?;
                if diags.iter().any(|d| d.severity == diag::Severity::Error) {
                    restore(session, saved);
                    write!(
                        out,
                        "{}",
                        diag::render_sources(&diags, &session.sources, color)
                    )?;
                    writeln!(out, "{arg}: not loaded (the session is unchanged)")?;
                } else {
                    writeln!(out, "loaded {arg}")?;
                }
            }
            Err(e) => writeln!(out, "cannot read {arg:?}: {e}")?,
        },
        _ => writeln!(out, "unknown command {cmd}; try :help")?,
    }
    Ok(Action::Continue)
}

/// Runs the REPL; `Ok(false)` when piped input had a statement that
/// failed (the exit code is then 1, as for `blk run`).
pub fn run(options: Options) -> Result<bool, Box<dyn std::error::Error>> {
    let mut session = Session::new(options);
    if !std::io::stdin().is_terminal() {
        return run_piped(&mut session);
    }
    let names = Rc::new(RefCell::new(Vec::new()));
    let mut ed: Editor<BlkHelper, rustyline::history::DefaultHistory> = Editor::new()?;
    ed.set_helper(Some(BlkHelper {
        names: names.clone(),
    }));
    let history =
        std::env::var_os("HOME").map(|h| std::path::PathBuf::from(h).join(".blk_history"));
    if let Some(h) = &history {
        let _ = ed.load_history(h);
    }
    println!(
        "blk {} — :help for help, :quit to leave",
        env!("CARGO_PKG_VERSION")
    );
    let color = std::env::var_os("NO_COLOR").is_none();
    loop {
        match ed.readline("blk> ") {
            Ok(line) => {
                if line.trim().is_empty() {
                    continue;
                }
                let _ = ed.add_history_entry(line.as_str());
                if line.trim_start().starts_with(':') {
                    let mut so = std::io::stdout();
                    if let Action::Quit = command(&mut session, &line, color, &mut so)? {
                        break;
                    }
                } else {
                    let (out, err, _) = eval_input(&mut session, &line, color);
                    std::io::stdout().write_all(out.as_bytes())?;
                    std::io::stderr().write_all(err.as_bytes())?;
                }
                *names.borrow_mut() = session.names();
            }
            Err(ReadlineError::Interrupted) => continue,
            Err(ReadlineError::Eof) => break,
            Err(e) => return Err(e.into()),
        }
    }
    if let Some(h) = &history {
        let _ = ed.save_history(h);
    }
    Ok(true)
}

/// Piped stdin: accumulate lines until brackets close, evaluate, print
/// (values on stdout, diagnostics on stderr, as `blk run`). `Ok(false)`
/// when an input failed.
fn run_piped(session: &mut Session) -> Result<bool, Box<dyn std::error::Error>> {
    let mut ok = true;
    let stdin = std::io::stdin();
    let mut so = std::io::stdout();
    let mut pending = String::new();
    let mut input = stdin.lock();
    let mut raw = Vec::new();
    let mut number = 0usize;
    loop {
        raw.clear();
        if input.read_until(b'\n', &mut raw)? == 0 {
            break;
        }
        number += 1;
        // a line that is not UTF-8 is reported and skipped; the session goes on
        let line = match std::str::from_utf8(&raw) {
            Ok(l) => l.trim_end_matches(['\n', '\r']).to_string(),
            Err(e) => {
                writeln!(
                    so,
                    "blk: input line {number} is not valid UTF-8 (byte {}); skipped",
                    e.valid_up_to() + 1
                )?;
                continue;
            }
        };
        if pending.is_empty() && line.trim_start().starts_with(':') {
            if let Action::Quit = command(session, &line, false, &mut so)? {
                return Ok(ok);
            }
            continue;
        }
        pending.push_str(&line);
        pending.push('\n');
        if needs_more(&pending) {
            continue;
        }
        if pending.trim().is_empty() {
            pending.clear();
            continue;
        }
        ok &= piped_input(session, &pending)?;
        pending.clear();
    }
    if !pending.trim().is_empty() {
        ok &= piped_input(session, &pending)?;
    }
    Ok(ok)
}

/// One piped input: its output on stdout, its diagnostics on stderr (a
/// closed stdout ends the session with an error instead of a panic);
/// whether it succeeded.
fn piped_input(session: &mut Session, input: &str) -> std::io::Result<bool> {
    let (out, err, failed) = eval_input(session, input, false);
    let mut so = std::io::stdout();
    so.write_all(out.as_bytes())?;
    so.flush()?;
    let mut se = std::io::stderr();
    se.write_all(err.as_bytes())?;
    se.flush()?;
    Ok(!failed)
}
