//! The tree-sitter grammar of blk scripts: [`LANGUAGE`] for a
//! `tree_sitter::Parser` and the highlight query editors use.

use tree_sitter_language::LanguageFn;

extern "C" {
    fn tree_sitter_blk() -> *const ();
}

/// The blk language for tree-sitter.
pub const LANGUAGE: LanguageFn = unsafe { LanguageFn::from_raw(tree_sitter_blk) };

/// `queries/highlights.scm`.
pub const HIGHLIGHTS_QUERY: &str = include_str!("../../queries/highlights.scm");
