//! What the fuzz targets share: the CLI's deep stack, the budgets that keep
//! one input fast, and a session run in check or run mode.

use blkmesh::eval::{Options, Session};
use std::path::PathBuf;
use std::sync::Once;

/// The stack `blk` parses and evaluates on (src/main.rs): deep but legal
/// inputs (10,000 nested brackets) recurse that far.
const STACK: usize = 1 << 30;

/// Runs `f(source)` on a thread with the CLI's stack; a panic there aborts
/// the process (libFuzzer's panic hook), which is the finding.
pub fn on_big_stack(source: &str, f: impl FnOnce(&str) + Send) {
    std::thread::scope(|scope| {
        let handle = std::thread::Builder::new()
            .stack_size(STACK)
            .spawn_scoped(scope, || f(source))
            .expect("a thread");
        if let Err(panic) = handle.join() {
            std::panic::resume_unwind(panic);
        }
    });
}

/// Element cap for fuzzing: meshes stay small so that one input runs in
/// milliseconds (the cap itself is part of what is exercised).
pub const FUZZ_MAX_ELEMENTS: u64 = 20_000;

/// Whether an input is inside the evaluation budget: no number literal of
/// four or more digits and no exponent, so that division numbers, layer
/// counts and variant families stay small (the parser target takes
/// everything; large inputs are the resource tests' business).
pub fn within_budget(source: &str) -> bool {
    let b = source.as_bytes();
    let mut run = 0;
    for (i, &c) in b.iter().enumerate() {
        if c.is_ascii_digit() {
            run += 1;
            if run > 3 {
                return false;
            }
            if matches!(b.get(i + 1), Some(b'e' | b'E')) {
                return false;
            }
        } else {
            run = 0;
        }
    }
    // products and powers of small numbers are large numbers
    !source.contains('*') && source.len() <= 64 * 1024
}

fn setup() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| blkmesh::blocking::set_max_elements(FUZZ_MAX_ELEMENTS));
}

/// A scratch output directory per process, emptied after every input.
fn out_dir() -> PathBuf {
    std::env::temp_dir().join(format!("blk-fuzz-{}", std::process::id()))
}

/// Parses and evaluates `source` (`check_only`: as `blk check`, else as
/// `blk run` writing into a scratch directory); every diagnostic must carry
/// a code, a span and a help line, and rendering them must not fail.
pub fn evaluate(source: &str, check_only: bool) {
    if !within_budget(source) {
        return;
    }
    setup();
    let out = out_dir();
    on_big_stack(source, |s| {
        let mut session = Session::new(Options {
            out_dir: out.clone(),
            check_only,
            ..Options::default()
        });
        let diags = session.run_source(s);
        for d in &diags {
            assert!(
                d.code.starts_with("blk::"),
                "a diagnostic without code: {}",
                d.message
            );
            assert!(d.help.is_some(), "{}: no help line: {}", d.code, d.message);
        }
        let _ = blkmesh::diag::render(&diags, "fuzz.blk", s, false);
        let _ = session.take_output();
    });
    if !check_only {
        let _ = std::fs::remove_dir_all(&out);
    }
}
