//! Positions as LSP counts them (line, UTF-16 unit in the line), the word
//! under a position, and `file:` URIs as paths.

use serde_json::{json, Value as Json};
use std::path::PathBuf;

/// The `{line, character}` of byte `at` (clamped to a character boundary).
pub fn position_at(text: &str, at: usize) -> Json {
    let mut at = at.min(text.len());
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    let before = &text[..at];
    let line = before.matches('\n').count();
    let start = before.rfind('\n').map_or(0, |i| i + 1);
    let character = before[start..].encode_utf16().count();
    json!({"line": line, "character": character})
}

/// The byte offset of an LSP position (past the line's end: its end; past
/// the last line: the text's end).
pub fn byte_at(text: &str, position: &Json) -> usize {
    let line = position["line"].as_u64().unwrap_or(0) as usize;
    let character = position["character"].as_u64().unwrap_or(0) as usize;
    let mut start = 0;
    for _ in 0..line {
        match text[start..].find('\n') {
            Some(i) => start += i + 1,
            None => return text.len(),
        }
    }
    let end = text[start..].find('\n').map_or(text.len(), |i| start + i);
    let mut units = 0;
    for (i, c) in text[start..end].char_indices() {
        if units >= character {
            return start + i;
        }
        units += c.len_utf16();
    }
    end
}

/// A name-like word of the text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Word {
    pub start: usize,
    pub end: usize,
    /// Right after a `.`: a member.
    pub member: bool,
    /// Right before a `(`: a call.
    pub call: bool,
}

fn is_word(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// The word the byte offset `at` is in (or just after).
pub fn word_at(text: &str, at: usize) -> Option<Word> {
    let at = at.min(text.len());
    if !text.is_char_boundary(at) {
        return None;
    }
    let start = text[..at]
        .char_indices()
        .rev()
        .take_while(|&(_, c)| is_word(c))
        .last()
        .map_or(at, |(i, _)| i);
    let end = text[at..]
        .char_indices()
        .find(|&(_, c)| !is_word(c))
        .map_or(text.len(), |(i, _)| at + i);
    if start == end || text[start..].starts_with(|c: char| c.is_ascii_digit()) {
        return None;
    }
    Some(Word {
        start,
        end,
        member: text[..start].ends_with('.'),
        call: text[end..].trim_start().starts_with('('),
    })
}

/// The path of a `file:` URI (percent escapes decoded).
pub fn file_path(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file://")?;
    // file:///path or file://localhost/path
    let rest = rest.strip_prefix("localhost").unwrap_or(rest);
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            if let (Some(h), Some(l)) = (hex(bytes[i + 1]), hex(bytes[i + 2])) {
                out.push((16 * h + l) as u8);
                i += 3;
                continue;
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    String::from_utf8(out).ok().map(PathBuf::from)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_count_utf16_units_and_round_trip() {
        let text = "let é = 1\nblock 😀B = x\n";
        for at in [0, 4, 6, 11, 17, 21, text.len()] {
            assert!(text.is_char_boundary(at));
            assert_eq!(byte_at(text, &position_at(text, at)), at, "{at}");
        }
        // `😀` is two units
        assert_eq!(position_at(text, 21), json!({"line": 1, "character": 8}));
        assert_eq!(byte_at(text, &json!({"line": 0, "character": 99})), 10);
        assert_eq!(
            byte_at(text, &json!({"line": 9, "character": 0})),
            text.len()
        );
    }

    #[test]
    fn words_know_members_and_calls() {
        let text = "print B.elements\nlet e = graded (2)\n";
        let w = word_at(text, 10).expect("member");
        assert_eq!(
            (&text[w.start..w.end], w.member, w.call),
            ("elements", true, false)
        );
        let w = word_at(text, 6).expect("name");
        assert_eq!((&text[w.start..w.end], w.member), ("B", false));
        let w = word_at(text, 28).expect("call");
        assert_eq!((&text[w.start..w.end], w.call), ("graded", true));
        let w = word_at(text, 5).expect("just after a word");
        assert_eq!(&text[w.start..w.end], "print");
        assert!(word_at("x = 12", 5).is_none());
    }

    #[test]
    fn file_uris_become_paths() {
        assert_eq!(
            file_path("file:///tmp/a%20b/c.blk"),
            Some(PathBuf::from("/tmp/a b/c.blk"))
        );
        assert_eq!(file_path("untitled:1"), None);
        assert_eq!(file_path("file:///x%2"), Some(PathBuf::from("/x%2")));
    }
}
