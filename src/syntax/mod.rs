//! Syntax: the pest grammar (`grammar/blk.pest`) lowered to our own AST with
//! spans. Pest types never leave this module. Parsing goes statement by
//! statement so that one bad statement does not hide the errors after it.

pub mod ast;
mod format;
mod parse;

pub use ast::*;
pub use format::{format_source, FormatError};
pub use parse::{
    max_source_bytes, parse_expr_at, parse_program, parse_program_at, read_source,
    set_max_source_bytes, tokens, TokenKind, MAX_DEPTH, MAX_SOURCE_BYTES,
};
