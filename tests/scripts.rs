//! Snapshot tests of the example scripts: every `scripts/*.blk` runs, and
//! its stdout and JSON summaries are snapshots; every
//! `scripts/errors/**/*.blk` fails with coded, spanned diagnostics whose
//! rendering (no colour, fixed width) is a snapshot.

mod common;

use blkmesh::diag;
use blkmesh::eval::{Options, Session};

fn scratch(name: &str) -> tempfile::TempDir {
    common::scratch(&format!("scripts-{name}"))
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

#[test]
fn example_scripts() {
    insta::glob!("../scripts", "*.blk", |path| {
        let source = std::fs::read_to_string(path).expect("script");
        let stem = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("x")
            .to_string();
        let out_tmp = scratch(&stem);
        let out = out_tmp.path();
        let mut session = Session::new(Options {
            out_dir: out.to_path_buf(),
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
        let files = common::files_under(out)
            .into_iter()
            .filter(|p| p.extension().is_some_and(|e| e == "json"))
            .map(|p| p.strip_prefix(out).unwrap_or(&p).to_path_buf());
        for f in files {
            let text = std::fs::read_to_string(out.join(&f)).expect("json");
            let mut v: serde_json::Value = serde_json::from_str(&text).expect("valid JSON");
            round_json(&mut v);
            snap.push_str(&format!("--- {}\n", f.display()));
            snap.push_str(&serde_json::to_string_pretty(&v).expect("json"));
            snap.push('\n');
        }
        insta::assert_snapshot!(snap);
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
        let out_tmp = scratch(&name.replace('/', "-"));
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
        insta::assert_snapshot!(diag::render(&diags, &name, &source, false));
    });
}
