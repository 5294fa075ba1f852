//! What every script must satisfy beyond its snapshot: every `scripts/*.blk`
//! runs without a diagnostic, no block has an inverted element and every
//! JSON file it writes is valid JSON; every
//! `scripts/errors/**/*.blk` fails with coded, spanned diagnostics that have
//! a help line, and leaves no file behind. What each script produces (values,
//! printed output, rendered diagnostics, written files) is snapshotted once,
//! in its `.blk.snap` beside it, which `tests/blk_test.rs` checks through
//! `blk test scripts/` (update: `blk test --update scripts/`).

mod common;

use blkmesh::diag;
use blkmesh::eval::{Options, Session};
use std::path::{Path, PathBuf};

fn scripts(dir: &str, recursive: bool) -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
    let found: Vec<PathBuf> = common::files_under(&root)
        .into_iter()
        .filter(|p| p.extension().is_some_and(|e| e == "blk"))
        .filter(|p| recursive || p.parent() == Some(root.as_path()))
        .collect();
    assert!(!found.is_empty(), "no scripts in {}", root.display());
    found
}

#[test]
fn example_scripts_run_clean() {
    for path in scripts("scripts", false) {
        let source = std::fs::read_to_string(&path).expect("script");
        let stem = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("x")
            .to_string();
        let (mut session, out) = common::session_with(
            &format!("scripts-{stem}"),
            Options {
                source_dir: path.parent().expect("folder").to_path_buf(),
                ..Options::default()
            },
        );
        let diags = session.run_source(&source);
        let rendered = diag::render(&diags, &stem, &source, false);
        assert!(diags.is_empty(), "{} failed:\n{rendered}", path.display());
        // no inverted element in any block of any example
        for (name, built) in session.built_blocks() {
            // a block that gets its divisions only from a network's chords,
            // or that only holds the divisions of a `variants` family, is
            // never meshed on its own
            let b = match built {
                Ok(b) => b,
                Err(d)
                    if d.iter().all(|x| {
                        x.code == "blk::no-divisions" || x.code == "blk::divisions-mismatch"
                    }) =>
                {
                    continue
                }
                Err(d) => panic!("{}: block {name}: {d:?}", path.display()),
            };
            let q = b.quality.expect("quality");
            assert!(
                q.min_scaled_jacobian > 0.0,
                "{}: block {name} has an inverted element",
                path.display()
            );
        }
        // every JSON file written is valid JSON
        for f in common::files_under(out.path()) {
            if f.extension().is_some_and(|e| e == "json") {
                let text = std::fs::read_to_string(&f).expect("json");
                let parsed: Result<serde_json::Value, _> = serde_json::from_str(&text);
                assert!(
                    parsed.is_ok(),
                    "{}: {} is not valid JSON",
                    path.display(),
                    f.display()
                );
            }
        }
    }
}

#[test]
fn error_scripts_fail_with_coded_diagnostics() {
    for path in scripts("scripts/errors", true) {
        let source = std::fs::read_to_string(&path).expect("script");
        let name = format!(
            "{}/{}",
            path.parent()
                .and_then(|p| p.file_name())
                .and_then(|s| s.to_str())
                .unwrap_or(""),
            path.file_name().and_then(|s| s.to_str()).unwrap_or("")
        );
        let out_tmp = common::scratch(&format!("scripts-{}", name.replace('/', "-")));
        let out = out_tmp.path();
        // on a stack as deep as the CLI's (the hostile fixtures recurse)
        let (src, dir) = (source.clone(), out.to_path_buf());
        let diags = std::thread::Builder::new()
            .stack_size(1 << 30)
            .spawn(move || {
                let mut session = Session::new(Options {
                    out_dir: dir,
                    ..Options::default()
                });
                session.run_source(&src)
            })
            .expect("thread")
            .join()
            .expect("no panic");
        assert!(!diags.is_empty(), "{name} should fail");
        for d in &diags {
            assert!(
                d.code.starts_with("blk::"),
                "{name}: diagnostic without code"
            );
            assert!(
                d.primary_span().is_some(),
                "{name}: diagnostic without span: {}",
                d.message
            );
            assert!(
                d.help.is_some(),
                "{name}: diagnostic without help: {}",
                d.message
            );
        }
        // no output file may be left behind by a failing write
        let leftovers: Vec<_> = std::fs::read_dir(out)
            .into_iter()
            .flatten()
            .flatten()
            .collect();
        assert!(leftovers.is_empty(), "{name} left files behind");
        // rendering never fails
        let _ = diag::render(&diags, &name, &source, false);
    }
}
