//! `blk fmt`: the layout of a script made regular without touching what it
//! says. Only blanks change: trailing blanks go, runs of blank lines become
//! one, a line's indentation follows its `{ … }` depth (two spaces a level;
//! lines inside an open `(` or `[` keep theirs), and inside a line one
//! space follows a comma and surrounds `=`, `==`, `!=`, `<=`, `>=`. Never
//! touched: the blanks before `(`, `[` and `.` (they decide what is a
//! call), line breaks inside a statement, strings, comments and the blanks
//! before a comment. The result is checked to parse to the same tokens.

use super::parse::{parse_program, tokens};

/// Why a script is not formatted.
#[derive(Debug, Clone, PartialEq)]
pub enum FormatError {
    /// The script has parse errors: it is formatted only once it parses.
    DoesNotParse(usize),
    /// The layout would change a token (a bug of the formatter: the
    /// script is left as it is).
    Changed,
}

impl std::fmt::Display for FormatError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FormatError::DoesNotParse(n) => write!(
                f,
                "the script has {n} parse error{}; `blk check` shows them",
                if *n == 1 { "" } else { "s" }
            ),
            FormatError::Changed => write!(
                f,
                "formatting would change the script's tokens; left as it is"
            ),
        }
    }
}

/// The script laid out regularly (see the module's text).
pub fn format_source(source: &str) -> Result<String, FormatError> {
    let (_, diags) = parse_program(source);
    if !diags.is_empty() {
        return Err(FormatError::DoesNotParse(diags.len()));
    }
    let out = layout(source);
    let text = |s: &str| -> Vec<(String, super::parse::TokenKind)> {
        tokens(s)
            .into_iter()
            .map(|(a, b, k)| (s[a..b].to_string(), k))
            .collect()
    };
    let (_, after) = parse_program(&out);
    if !after.is_empty() || text(source) != text(&out) || significant(source) != significant(&out) {
        return Err(FormatError::Changed);
    }
    Ok(out)
}

/// Everything but blanks, in order (what the layout may not change).
fn significant(s: &str) -> String {
    s.chars()
        .filter(|c| !c.is_whitespace() && *c != ';')
        .collect()
}

fn layout(source: &str) -> String {
    let mut out = String::with_capacity(source.len());
    let mut braces = 0usize;
    // ( and [ open at the end of the previous line
    let mut brackets = 0i64;
    let mut blank_run = 0;
    for raw in source.lines() {
        let line = raw.trim_end();
        if line.trim().is_empty() {
            blank_run += 1;
            continue;
        }
        if blank_run > 0 && !out.is_empty() {
            out.push('\n');
        }
        blank_run = 0;
        let body = line.trim_start();
        let (opens, closes_first) = depth_change(body);
        if brackets > 0 {
            // a continuation line inside ( or [: its indentation is the author's
            out.push_str(line);
        } else {
            let level = if body.starts_with('}') {
                braces.saturating_sub(closes_first)
            } else {
                braces
            };
            out.push_str(&"  ".repeat(level));
            out.push_str(&respace(body));
        }
        out.push('\n');
        braces = (braces as i64 + opens.0).max(0) as usize;
        brackets = (brackets + opens.1).max(0);
    }
    out
}

/// The change of `{}` depth and of `()`/`[]` depth over a line (strings and
/// comments skipped), and how many `}` it starts with.
fn depth_change(line: &str) -> ((i64, i64), usize) {
    let (mut braces, mut brackets, mut in_str) = (0i64, 0i64, false);
    for c in line.chars() {
        match c {
            '"' => in_str = !in_str,
            _ if in_str => {}
            '#' => break,
            '{' => braces += 1,
            '}' => braces -= 1,
            '(' | '[' => brackets += 1,
            ')' | ']' => brackets -= 1,
            _ => {}
        }
    }
    let leading = line
        .chars()
        .take_while(|&c| c == '}' || c == ' ')
        .filter(|&c| c == '}')
        .count();
    ((braces, brackets), leading)
}

/// One line's blanks between tokens (strings and the comment kept as they
/// are, and the blanks before the comment).
fn respace(line: &str) -> String {
    let (code, comment) = split_comment(line);
    let chars: Vec<char> = code.chars().collect();
    let mut out = String::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c == '"' {
            // a string, whole
            out.push(c);
            i += 1;
            while i < chars.len() {
                out.push(chars[i]);
                i += 1;
                if chars[i - 1] == '"' {
                    break;
                }
            }
            continue;
        }
        if c == ' ' || c == '\t' {
            let start = i;
            while i < chars.len() && (chars[i] == ' ' || chars[i] == '\t') {
                i += 1;
            }
            let next = chars.get(i).copied();
            // the blanks before ( [ . , and at the end stay as written
            match next {
                Some('(' | '[' | '.') => out.extend(&chars[start..i]),
                Some(',') | None => {}
                _ => out.push(' '),
            }
            continue;
        }
        if c == ',' {
            out.push(',');
            i += 1;
            while i < chars.len() && (chars[i] == ' ' || chars[i] == '\t') {
                i += 1;
            }
            // `, (0, 1)` is a tuple after a comma: a blank there is safe
            if i < chars.len() && !matches!(chars[i], ')' | ']' | '.') {
                out.push(' ');
            }
            continue;
        }
        // `=` and two-character comparisons get one blank on each side
        let two: String = chars[i..(i + 2).min(chars.len())].iter().collect();
        let op = if ["==", "!=", "<=", ">="].contains(&two.as_str()) {
            Some(two.clone())
        } else if c == '=' && !(i > 0 && chars[i - 1] == '.') {
            Some("=".to_string())
        } else {
            None
        };
        if let Some(op) = op {
            while out.ends_with(' ') {
                out.pop();
            }
            if !out.is_empty() {
                out.push(' ');
            }
            out.push_str(&op);
            i += op.chars().count();
            while i < chars.len() && (chars[i] == ' ' || chars[i] == '\t') {
                i += 1;
            }
            // `x = (…)`, `n = [4, 4]`: a blank after `=` never makes a call
            if i < chars.len() {
                out.push(' ');
            }
            continue;
        }
        out.push(c);
        i += 1;
    }
    match comment {
        Some((gap, text)) => {
            let code = out.trim_end();
            if code.is_empty() {
                text.to_string()
            } else {
                format!("{code}{gap}{text}")
            }
        }
        None => out.trim_end().to_string(),
    }
}

/// The code of a line and its comment with the blanks before it.
fn split_comment(line: &str) -> (&str, Option<(&str, &str)>) {
    let mut in_str = false;
    for (i, c) in line.char_indices() {
        match c {
            '"' => in_str = !in_str,
            '#' if !in_str => {
                let code = &line[..i];
                let trimmed = code.trim_end();
                return (trimmed, Some((&code[trimmed.len()..], &line[i..])));
            }
            _ => {}
        }
    }
    (line, None)
}

#[cfg(test)]
mod tests {
    use super::format_source;

    #[test]
    fn blanks_become_regular_and_meaning_stays() {
        let src = "let a=1   # one\n\n\n\nblock B = quad((0,0),(1,0) , (1,1),(0,1))  divisions [4,4,4,4]\nfor i in 0..2 {\nprint i+a\n   }\n";
        let out = format_source(src).expect("formats");
        assert_eq!(
            out,
            "let a = 1   # one\n\nblock B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [4, 4, 4, 4]\nfor i in 0..2 {\n  print i+a\n}\n"
        );
        assert_eq!(format_source(&out).expect("again"), out);
    }

    #[test]
    fn a_script_that_does_not_parse_is_not_formatted() {
        assert!(format_source("let = 1\n").is_err());
    }
}
