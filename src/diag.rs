//! Diagnostics: one `Diagnostic` type (code, message, labelled spans, help)
//! collected as a vector, and a `Report` that carries the source text and
//! renders through miette. Solver code never sees spans; the evaluator
//! attaches them at the call site.

use miette::{
    GraphicalReportHandler, GraphicalTheme, LabeledSpan, MietteError, MietteSpanContents,
    SourceCode, SourceSpan, SpanContents,
};
use serde::Serialize;
use std::fmt;

/// Byte range in the source text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash, PartialOrd, Ord, Serialize)]
pub struct Span {
    pub start: usize,
    pub end: usize,
}

impl Span {
    pub fn new(start: usize, end: usize) -> Span {
        Span { start, end }
    }
    pub fn join(self, other: Span) -> Span {
        Span::new(self.start.min(other.start), self.end.max(other.end))
    }
    pub fn len(&self) -> usize {
        self.end - self.start
    }
    pub fn is_empty(&self) -> bool {
        self.end == self.start
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    Error,
    Warning,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Label {
    pub span: Span,
    pub text: String,
}

/// A proposed edit that resolves a diagnostic: `span` of the source
/// replaced by `replacement` (an editor's quick fix, `blk lsp`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fix {
    pub title: String,
    pub span: Span,
    pub replacement: String,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Diagnostic {
    pub severity: Severity,
    /// Stable code, e.g. `blk::parse`.
    pub code: &'static str,
    pub message: String,
    pub labels: Vec<Label>,
    pub help: Option<String>,
    /// Edits that would resolve it, the likeliest first (the help line
    /// says the same in words).
    pub fixes: Vec<Fix>,
}

impl Diagnostic {
    pub fn error(code: &'static str, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: Severity::Error,
            code,
            message: message.into(),
            labels: vec![],
            help: None,
            fixes: vec![],
        }
    }
    pub fn warning(code: &'static str, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: Severity::Warning,
            ..Diagnostic::error(code, message)
        }
    }
    pub fn label(mut self, span: Span, text: impl Into<String>) -> Diagnostic {
        self.labels.push(Label {
            span,
            text: text.into(),
        });
        self
    }
    pub fn help(mut self, help: impl Into<String>) -> Diagnostic {
        self.help = Some(help.into());
        self
    }
    /// Proposes replacing `span` by `replacement`.
    pub fn fix(
        mut self,
        span: Span,
        replacement: impl Into<String>,
        title: impl Into<String>,
    ) -> Diagnostic {
        self.fixes.push(Fix {
            title: title.into(),
            span,
            replacement: replacement.into(),
        });
        self
    }
    /// Proposes the word `word` for the misspelt one at `span`.
    pub fn fix_word(self, span: Span, word: impl AsRef<str>) -> Diagnostic {
        let word = word.as_ref();
        self.fix(span, word, format!("change to `{word}`"))
    }
    /// The first labelled span (the primary location).
    pub fn primary_span(&self) -> Option<Span> {
        self.labels.first().map(|l| l.span)
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Diagnostic {}

impl miette::Diagnostic for Diagnostic {
    fn code<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        Some(Box::new(self.code))
    }
    fn severity(&self) -> Option<miette::Severity> {
        Some(match self.severity {
            Severity::Error => miette::Severity::Error,
            Severity::Warning => miette::Severity::Warning,
        })
    }
    fn help<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        self.help
            .as_ref()
            .map(|h| Box::new(h.as_str()) as Box<dyn fmt::Display>)
    }
    fn labels(&self) -> Option<Box<dyn Iterator<Item = LabeledSpan> + '_>> {
        if self.labels.is_empty() {
            return None;
        }
        Some(Box::new(self.labels.iter().map(|l| {
            LabeledSpan::new_with_span(
                if l.text.is_empty() {
                    None
                } else {
                    Some(l.text.clone())
                },
                SourceSpan::new(l.span.start.into(), l.span.len()),
            )
        })))
    }
}

/// The text spans point into: one file, or the pieces of a session (the
/// script, each `use`d module, every REPL input and `:load`ed file, one
/// after another in one offset space, so that a label into an earlier
/// piece still finds its text). Each piece is shown under its own name with
/// its own line numbers. Pieces are shared (`Arc`) in a persistent vector:
/// cloning the sources — a session's, before each REPL input — copies no
/// text.
#[derive(Debug, Clone, Default)]
pub struct Sources {
    pieces: imbl::Vector<Piece>,
    /// The offset the next piece starts at.
    end: usize,
}

#[derive(Debug, Clone)]
struct Piece {
    name: std::sync::Arc<str>,
    text: std::sync::Arc<str>,
    start: usize,
}

impl Sources {
    /// One file.
    pub fn single(name: &str, text: &str) -> Sources {
        let mut s = Sources::default();
        s.push(name, text);
        s
    }

    /// Appends a piece; returns the offset its spans start at. A piece
    /// ends with a newline, so the next one starts on a line of its own.
    pub fn push(&mut self, name: &str, text: &str) -> usize {
        let base = self.end;
        let mut text = text.to_string();
        if !text.ends_with('\n') {
            text.push('\n');
        }
        self.end += text.len();
        self.pieces.push_back(Piece {
            name: name.into(),
            text: text.into(),
            start: base,
        });
        base
    }

    /// How many pieces there are.
    pub fn pieces(&self) -> usize {
        self.pieces.len()
    }

    /// The source text under a span (within one piece).
    pub fn text(&self, span: Span) -> Option<&str> {
        let (_, text, start) = self.piece(span.start)?;
        text.get(span.start - start..span.end.checked_sub(start)?)
    }

    /// The name and text of the piece that starts at `base`.
    pub fn piece_at(&self, base: usize) -> Option<(&str, &str)> {
        let i = self.pieces.binary_search_by_key(&base, |p| p.start).ok()?;
        let p = &self.pieces[i];
        Some((&p.name, &p.text))
    }

    /// Name, text and first byte of the piece holding `offset` (a span at
    /// the very end belongs to the last piece).
    fn piece(&self, offset: usize) -> Option<(&str, &str, usize)> {
        let i = match self.pieces.binary_search_by_key(&offset, |p| p.start) {
            Ok(i) => i,
            Err(i) => i.checked_sub(1)?,
        };
        let p = &self.pieces[i];
        Some((&p.name, &p.text, p.start))
    }

    /// Name, line and column of a byte offset, within its piece.
    pub fn locate(&self, offset: usize) -> (&str, usize, usize) {
        match self.piece(offset) {
            Some((name, text, start)) => {
                let (line, col) = line_col(text, offset - start);
                (name, line, col)
            }
            None => ("<unknown>", 1, 1),
        }
    }
}

impl SourceCode for Sources {
    fn read_span<'a>(
        &'a self,
        span: &SourceSpan,
        context_lines_before: usize,
        context_lines_after: usize,
    ) -> Result<Box<dyn SpanContents<'a> + 'a>, MietteError> {
        let (name, text, start) = self.piece(span.offset()).ok_or(MietteError::OutOfBounds)?;
        // a span that runs into the next piece cannot be shown as one
        if span.offset() + span.len() > start + text.len() {
            return Err(MietteError::OutOfBounds);
        }
        let local = SourceSpan::new((span.offset() - start).into(), span.len());
        let c = text.read_span(&local, context_lines_before, context_lines_after)?;
        Ok(Box::new(MietteSpanContents::new_named(
            name.to_string(),
            c.data(),
            SourceSpan::new((c.span().offset() + start).into(), c.span().len()),
            c.line(),
            c.column(),
            c.line_count(),
        )))
    }
}

/// A diagnostic bound to its sources, renderable by miette.
struct WithSource<'a> {
    diag: &'a Diagnostic,
    /// Shared by every diagnostic of one render (no copy per diagnostic).
    sources: &'a Sources,
}

impl fmt::Debug for WithSource<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.diag.fmt(f)
    }
}
impl fmt::Display for WithSource<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.diag.fmt(f)
    }
}
impl std::error::Error for WithSource<'_> {}
impl miette::Diagnostic for WithSource<'_> {
    fn code<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        miette::Diagnostic::code(self.diag)
    }
    fn severity(&self) -> Option<miette::Severity> {
        miette::Diagnostic::severity(self.diag)
    }
    fn help<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        miette::Diagnostic::help(self.diag)
    }
    fn labels(&self) -> Option<Box<dyn Iterator<Item = LabeledSpan> + '_>> {
        miette::Diagnostic::labels(self.diag)
    }
    fn source_code(&self) -> Option<&dyn miette::SourceCode> {
        Some(self.sources)
    }
}

/// Renders diagnostics against their source. `color` for terminals;
/// without it the output is plain and fixed-width (used by snapshots).
pub fn render(diags: &[Diagnostic], file_name: &str, source: &str, color: bool) -> String {
    render_sources(diags, &Sources::single(file_name, source), color)
}

/// As [`render`], against the pieces of a session.
pub fn render_sources(diags: &[Diagnostic], sources: &Sources, color: bool) -> String {
    let theme = if color {
        GraphicalTheme::unicode()
    } else {
        GraphicalTheme::unicode_nocolor()
    };
    let handler = GraphicalReportHandler::new_themed(theme)
        .with_width(100)
        .with_links(false);
    let mut out = String::new();
    for d in diags.iter().take(MAX_SHOWN) {
        // miette cannot draw a label past column 65,535: such diagnostics
        // are written without the source snippet
        let far = d
            .labels
            .iter()
            .any(|l| sources.locate(l.span.start).2 > 60_000);
        let ws = WithSource { diag: d, sources };
        if far || handler.render_report(&mut out, &ws).is_err() {
            out.push_str(&plain(d, sources));
        }
    }
    if diags.len() > MAX_SHOWN {
        out.push_str(&format!(
            "… and {} more diagnostics (the first {MAX_SHOWN} are shown)\n",
            diags.len() - MAX_SHOWN
        ));
    }
    out
}

/// At most this many diagnostics are rendered; the rest are counted.
pub const MAX_SHOWN: usize = 100;

/// A diagnostic as plain lines: code, message, each label with its line
/// and column, the help.
fn plain(d: &Diagnostic, sources: &Sources) -> String {
    let mut s = format!("{}\n  × {}\n", d.code, d.message);
    for l in &d.labels {
        let (name, line, col) = sources.locate(l.span.start);
        s.push_str(&format!("  at {name}:{line}:{col}: {}\n", l.text));
    }
    if let Some(h) = &d.help {
        s.push_str(&format!("  help: {h}\n"));
    }
    s
}

/// 1-based line and column of a byte offset: the line is the number of
/// newlines before the offset plus one, the column the number of characters
/// since the last newline plus one. Offsets past the end are clamped to the
/// end; offsets inside a multi-byte character count as that character.
pub fn line_col(source: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(source.len());
    while !source.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &source[..offset];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map(|i| i + 1).unwrap_or(0);
    let col = before[line_start..].chars().count() + 1;
    (line, col)
}

/// "Did you mean …?" by edit distance (Levenshtein, over characters); a
/// name of several `_`-words also matches a longer one that has each of its
/// words nearly (`min_angel` → `min_block_angle`).
pub fn did_you_mean<'a>(
    name: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<String> {
    let mut best: Option<(usize, &str)> = None;
    let mut by_words: Option<(usize, &str)> = None;
    for c in candidates {
        // a swapped pair of letters is one edit (`nmaed` → `named`)
        let d = strsim::osa_distance(name, c);
        let limit = (name.len().max(c.len()) / 3).max(1);
        if d <= limit && best.is_none_or(|(bd, bc)| d < bd || (d == bd && c < bc)) {
            best = Some((d, c));
        }
        if let Some(extra) = words_within(name, c) {
            if by_words.is_none_or(|(be, bc)| extra < be || (extra == be && c < bc)) {
                by_words = Some((extra, c));
            }
        }
    }
    best.or(by_words).map(|(_, c)| c.to_string())
}

/// When every `_`-word of `name` (two or more) is within one edit of a
/// word of `candidate`, in order: how many words `candidate` has more.
fn words_within(name: &str, candidate: &str) -> Option<usize> {
    let words: Vec<&str> = name.split('_').filter(|w| !w.is_empty()).collect();
    if words.len() < 2 {
        return None;
    }
    let theirs: Vec<&str> = candidate.split('_').collect();
    let mut at = 0;
    for w in &words {
        let k = theirs[at..]
            .iter()
            .position(|t| strsim::osa_distance(w, t) <= usize::from(w.len() > 3))?;
        at += k + 1;
    }
    Some(theirs.len() - words.len())
}

#[cfg(test)]
mod tests {
    use super::line_col;

    #[test]
    fn did_you_mean_by_edits_and_by_words() {
        let members = ["min_block_angle", "min_element_angle", "elements", "nodes"];
        let m = |n: &str| super::did_you_mean(n, members.iter().copied());
        assert_eq!(m("min_angel").as_deref(), Some("min_block_angle"));
        assert_eq!(m("min_elem_angle").as_deref(), Some("min_element_angle"));
        assert_eq!(m("elemnts").as_deref(), Some("elements"));
        assert_eq!(m("max_size"), None);
    }

    #[test]
    fn line_col_first_line() {
        assert_eq!(line_col("abc", 0), (1, 1));
        assert_eq!(line_col("abc", 2), (1, 3));
        assert_eq!(line_col("abc", 3), (1, 4));
    }

    #[test]
    fn line_col_after_newlines() {
        let s = "ab\ncd\n\nxyz";
        assert_eq!(line_col(s, 2), (1, 3)); // the newline itself
        assert_eq!(line_col(s, 3), (2, 1));
        assert_eq!(line_col(s, 4), (2, 2));
        assert_eq!(line_col(s, 6), (3, 1));
        assert_eq!(line_col(s, 7), (4, 1));
        assert_eq!(line_col(s, 9), (4, 3));
    }

    #[test]
    fn line_col_counts_chars_not_bytes() {
        let s = "x\n\u{e9}\u{e9}z"; // two 2-byte characters
        assert_eq!(line_col(s, 2), (2, 1));
        assert_eq!(line_col(s, 4), (2, 2));
        assert_eq!(line_col(s, 6), (2, 3));
        // inside a character: that character
        assert_eq!(line_col(s, 3), (2, 1));
    }

    #[test]
    fn line_col_clamps_past_end() {
        assert_eq!(line_col("a\nb", 100), (2, 2));
        assert_eq!(line_col("", 5), (1, 1));
    }
}
