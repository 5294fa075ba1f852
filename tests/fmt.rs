//! `blk fmt`: on every script of `scripts/` that parses, formatting is
//! idempotent and changes nothing the script says (the same printed
//! output and diagnostics under `blk check`); comments are kept.

mod common;

use blkmesh::eval::{Options, Session};
use std::path::Path;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// What a check-only run says: printed text and diagnostics (code and
/// message; spans move with the blanks).
fn says(source: &str, dir: &Path) -> (String, Vec<(String, String)>) {
    let mut s = Session::new(Options {
        check_only: true,
        source_dir: dir.to_path_buf(),
        project_dir: dir.to_path_buf(),
        ..Options::default()
    });
    let d = s.run_source(source);
    (
        s.take_output(),
        d.iter()
            .map(|d| (d.code.to_string(), d.message.clone()))
            .collect(),
    )
}

#[test]
fn formatting_every_script_is_idempotent_and_keeps_its_meaning() {
    // the hostile scripts nest deep: as `blk` does, run on a big stack
    std::thread::Builder::new()
        .stack_size(1 << 30)
        .spawn(every_script)
        .expect("thread")
        .join()
        .expect("every script");
}

fn every_script() {
    let (mut formatted, mut refused) = (0, 0);
    for p in common::files_under(&Path::new(ROOT).join("scripts")) {
        if p.extension().is_none_or(|e| e != "blk") {
            continue;
        }
        let src = std::fs::read_to_string(&p).expect("script");
        let out = match blkmesh::syntax::format_source(&src) {
            Ok(out) => out,
            Err(blkmesh::syntax::FormatError::DoesNotParse(_)) => {
                refused += 1;
                continue;
            }
            Err(e) => panic!("{}: {e}", p.display()),
        };
        assert_eq!(
            blkmesh::syntax::format_source(&out).as_ref(),
            Ok(&out),
            "{}: formatting twice changes it",
            p.display()
        );
        let comments = |s: &str| s.lines().filter(|l| l.contains('#')).count();
        assert_eq!(
            comments(&src),
            comments(&out),
            "{}: comments lost",
            p.display()
        );
        let dir = p.parent().expect("folder");
        assert_eq!(
            says(&src, dir),
            says(&out, dir),
            "{}: meaning changed",
            p.display()
        );
        formatted += 1;
    }
    assert!(formatted > 140, "{formatted} formatted, {refused} refused");
    assert!(
        refused >= 5,
        "the parse-error fixtures are refused: {refused}"
    );
}

#[test]
fn blk_fmt_formats_in_place_and_check_changes_nothing() {
    let dir = common::scratch("fmt");
    let f = dir.path().join("messy.blk");
    let messy = "let h=0.3    # wall height\n\n\n\nblock B = quad((0,0),(2,0),(2,h),(0,h)) divisions [4,2,4,2]\nfor i in 0..2 {\n      print i*h\n}\n";
    std::fs::write(&f, messy).expect("script");
    let o = common::blk()
        .args(["fmt", "--check"])
        .arg(&f)
        .output()
        .expect("blk");
    assert_eq!(common::code(&o), 1);
    assert!(common::stdout(&o).contains("not formatted"));
    assert_eq!(std::fs::read_to_string(&f).expect("same"), messy);
    let o = common::blk().arg("fmt").arg(&f).output().expect("blk");
    assert_eq!(common::code(&o), 0, "{}", common::stderr(&o));
    assert_eq!(
        std::fs::read_to_string(&f).expect("formatted"),
        "let h = 0.3    # wall height\n\nblock B = quad((0, 0), (2, 0), (2, h), (0, h)) divisions [4, 2, 4, 2]\nfor i in 0..2 {\n  print i*h\n}\n"
    );
    let o = common::blk()
        .args(["fmt", "--check"])
        .arg(&f)
        .output()
        .expect("blk");
    assert_eq!(common::code(&o), 0);
    // a script that does not parse is left alone
    std::fs::write(&f, "let = 1\n").expect("bad");
    let o = common::blk().arg("fmt").arg(&f).output().expect("blk");
    assert_eq!(common::code(&o), 1);
    assert_eq!(std::fs::read_to_string(&f).expect("bad"), "let = 1\n");
}
