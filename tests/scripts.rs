//! Snapshot tests of the example scripts: every `scripts/*.blk` runs, and
//! its stdout and JSON summaries are snapshots; every
//! `scripts/errors/**/*.blk` fails with coded, spanned diagnostics whose
//! rendering (no colour, fixed width) is a snapshot.

use blkmesh::diag;
use blkmesh::eval::{Options, Session};
use std::path::{Path, PathBuf};

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("blk-scripts-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("scratch dir");
    d
}

/// Floats rounded to 9 significant decimals, so snapshots do not depend on
/// the last bits of libm.
fn round_json(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Number(n) if n.is_f64() => {
            let x = n.as_f64().unwrap_or(0.0);
            let r = format!("{x:.9}").parse::<f64>().unwrap_or(x);
            *v = serde_json::json!(if r == 0.0 { 0.0 } else { r });
        }
        serde_json::Value::Array(a) => a.iter_mut().for_each(round_json),
        serde_json::Value::Object(o) => o.values_mut().for_each(round_json),
        _ => {}
    }
}

fn json_files(dir: &Path, base: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            json_files(&p, base, out);
        } else if p.extension().is_some_and(|e| e == "json") {
            out.push(p.strip_prefix(base).unwrap_or(&p).to_path_buf());
        }
    }
}

#[test]
fn example_scripts() {
    insta::glob!("../scripts", "*.blk", |path| {
        let source = std::fs::read_to_string(path).expect("script");
        let stem = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("x")
            .to_string();
        let out = scratch(&stem);
        let mut session = Session::new(Options {
            out_dir: out.clone(),
            ..Options::default()
        });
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
        let mut snap = String::new();
        snap.push_str("--- stdout\n");
        snap.push_str(&session.take_output());
        let mut files = vec![];
        json_files(&out, &out, &mut files);
        for f in files {
            let text = std::fs::read_to_string(out.join(&f)).expect("json");
            let mut v: serde_json::Value = serde_json::from_str(&text).expect("valid JSON");
            round_json(&mut v);
            snap.push_str(&format!("--- {}\n", f.display()));
            snap.push_str(&serde_json::to_string_pretty(&v).expect("json"));
            snap.push('\n');
        }
        insta::assert_snapshot!(snap);
        let _ = std::fs::remove_dir_all(&out);
    });
}

#[test]
fn error_scripts() {
    insta::glob!("../scripts/errors", "**/*.blk", |path| {
        let source = std::fs::read_to_string(path).expect("script");
        let name = format!(
            "{}/{}",
            path.parent()
                .and_then(|p| p.file_name())
                .and_then(|s| s.to_str())
                .unwrap_or(""),
            path.file_name().and_then(|s| s.to_str()).unwrap_or("")
        );
        let out = scratch(&name.replace('/', "-"));
        // on a stack as deep as the CLI's (the hostile fixtures recurse)
        let (src, dir) = (source.clone(), out.clone());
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
        let leftovers: Vec<_> = std::fs::read_dir(&out)
            .into_iter()
            .flatten()
            .flatten()
            .collect();
        assert!(leftovers.is_empty(), "{name} left files behind");
        insta::assert_snapshot!(diag::render(&diags, &name, &source, false));
        let _ = std::fs::remove_dir_all(&out);
    });
}
