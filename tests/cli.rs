//! The CLI and the REPL driven as a user would.

mod common;

use common::blk;
use std::io::Write;
use std::process::Stdio;
use tempfile::TempDir;

fn tmp(name: &str) -> TempDir {
    common::scratch(&format!("cli-{name}"))
}

#[test]
fn exit_codes() {
    let d_tmp = tmp("codes");
    let d = d_tmp.path();
    let ok = d.join("ok.blk");
    std::fs::write(
        &ok,
        "block B = quad((0,0),(1,0),(1,1),(0,1)) divisions [2, 2, 2, 2]\nwrite B \"b.vtk\"\n",
    )
    .unwrap();
    let bad = d.join("bad.blk");
    std::fs::write(&bad, "block B = quad((0,0),(1,0),(1,1))\n").unwrap();
    let run = |args: &[&str]| blk().args(args).output().unwrap();
    let o = run(&["run", ok.to_str().unwrap(), "--out", d.to_str().unwrap()]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(d.join("b.vtk").exists());
    let o = run(&["run", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("blk::arity"));
    assert_eq!(run(&["frobnicate"]).status.code(), Some(2));
    assert_eq!(run(&["run"]).status.code(), Some(2));
    assert_eq!(
        run(&["run", d.join("missing.blk").to_str().unwrap()])
            .status
            .code(),
        Some(2)
    );
    let o = run(&["--version"]);
    assert_eq!(o.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&o.stdout).contains(env!("CARGO_PKG_VERSION")));
    let o = run(&["--help"]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("demo"));
    // check: no files, exit 0 / 1
    let d2_tmp = tmp("check");
    let d2 = d2_tmp.path();
    let o = blk()
        .current_dir(d2)
        .args(["check", ok.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0));
    assert!(
        std::fs::read_dir(d2).unwrap().next().is_none(),
        "check wrote files"
    );
    assert_eq!(
        run(&["check", bad.to_str().unwrap()]).status.code(),
        Some(1)
    );
}

#[test]
fn demo_writes_its_files() {
    let d_tmp = tmp("demo");
    let d = d_tmp.path();
    let o = blk()
        .args(["demo", "--out", d.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("external N = [12, 6, 7, 11]"));
    for f in ["fig08.vtk", "fig08.json", "distorted.vtk", "distorted.json"] {
        assert!(d.join(f).exists(), "{f} missing");
    }
}

/// Runs the piped REPL: stdout, then stderr (diagnostics), in one text;
/// exit 0, or 1 when an input failed.
fn repl(input: &str) -> String {
    let (out, err, _) = repl_streams(input);
    format!("{out}{err}")
}

fn repl_streams(input: &str) -> (String, String, i32) {
    let out = tmp("repl");
    let mut child = blk()
        .args(["repl", "--out", out.path().to_str().unwrap()])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    let o = child.wait_with_output().unwrap();
    let code = o.status.code().unwrap_or(-1);
    assert!(code == 0 || code == 1, "exit {code}");
    (
        String::from_utf8_lossy(&o.stdout).to_string(),
        String::from_utf8_lossy(&o.stderr).to_string(),
        code,
    )
}

#[test]
fn repl_prints_values_recovers_from_errors_and_continues_lines() {
    let (stdout, _, code) = repl_streams(
        "let a = 2 * 3\n\
         let a = nope\n\
         a\n",
    );
    // diagnostics on stderr, so stdout is the values: a kept its value
    assert_eq!(
        stdout.lines().collect::<Vec<_>>(),
        ["a = 6", "6"],
        "{stdout}"
    );
    assert_eq!(code, 1, "a failed input fails the piped session");
    let out = repl(
        "let a = 2 * 3\n\
         block B = quad((0, 0), (1, 0),\n  (1, 1), (0, 1))\n\
         refine B with pair(n = [4, 3, 1, 4, 3, 3])\n\
         refine B with pair(n = [4, 3])\n\
         B.N\n\
         B.elements + a\n\
         let a = nope\n\
         a\n\
         :help\n\
         :reset\n\
         a\n\
         :quit\n\
         print 99\n",
    );
    assert!(out.contains("a = 6"), "{out}");
    // the failed refine left the earlier refinement in place
    assert!(out.contains("[12, 6, 7, 11]"), "{out}");
    assert!(out.contains("blk::arity"), "{out}");
    assert!(out.contains("83"), "{out}");
    // the failed `let a = nope` did not clobber a
    assert!(out.contains("unknown name `nope`"), "{out}");
    assert!(out.contains(":load FILE"), "{out}");
    assert!(out.contains("session reset"), "{out}");
    assert!(
        out.contains("unknown name `a`"),
        "after :reset a is gone: {out}"
    );
    assert!(!out.contains("99"), ":quit stops reading: {out}");
}

#[test]
fn repl_load_and_completion() {
    let d_tmp = tmp("load");
    let d = d_tmp.path();
    let f = d.join("s.blk");
    std::fs::write(
        &f,
        "block C = quad((0,0),(2,0),(2,1),(0,1)) divisions [3, 2, 3, 2]\n",
    )
    .unwrap();
    let out = repl(&format!(":load {}\nC.elements\n", f.display()));
    assert!(out.contains("loaded"), "{out}");
    assert!(out.contains("\n6\n"), "{out}");
    let c = blkmesh::repl::completions("ref", &[]);
    assert!(c.contains(&"refine".to_string()));
    let c = blkmesh::repl::completions("Bl", &["Block1".to_string()]);
    assert_eq!(c, vec!["Block1".to_string()]);
    assert!(blkmesh::repl::needs_more("block B = quad((0,0),"));
    assert!(!blkmesh::repl::needs_more("print \"(\" # ("));
}

/// A full disk behind `>` is an I/O failure (exit 2, a message), never a
/// panic (exit 101).
#[test]
fn stdout_failures_exit_2() {
    if !std::path::Path::new("/dev/full").exists() {
        return;
    }
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/scripts/fig08.blk");
    let d_tmp = tmp("full");
    let d = d_tmp.path();
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let o = blk()
        .args(["run", script, "--out", d.to_str().unwrap()])
        .stdout(full)
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(String::from_utf8_lossy(&o.stderr).contains("cannot write to standard output"));
    // a closed pipe: quiet, exit 2
    let mut child = blk()
        .args(["check", script, "--format", "json"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    assert!(
        matches!(o.status.code(), Some(0) | Some(2)),
        "{:?}",
        o.status
    );
    assert!(!String::from_utf8_lossy(&o.stderr).contains("panicked"));
}

/// Sources are read up to 16 MiB: `/dev/zero` is refused at once.
#[test]
fn endless_sources_are_refused() {
    if !std::path::Path::new("/dev/zero").exists() {
        return;
    }
    let o = blk().args(["check", "/dev/zero"]).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("16 MiB"));
    // the option moves the limit: a 2 MiB script is refused under 1 MiB
    // and read under 3
    let dir_tmp = tmp("source-limit");
    let dir = dir_tmp.path();
    std::fs::create_dir_all(dir).unwrap();
    let f = dir.join("big.blk");
    let mut text = "# padding\n".repeat(200_000);
    text.push_str("let a = 1\n");
    std::fs::write(&f, &text).unwrap();
    let o = blk()
        .args(["check", "--max-source-mib", "1"])
        .arg(&f)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("1 MiB"));
    let o = blk()
        .args(["check", "--max-source-mib", "3"])
        .arg(&f)
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// Invalid UTF-8 on the REPL's stdin is reported with its line number and
/// the session goes on.
#[test]
fn repl_skips_lines_that_are_not_utf8() {
    let mut child = blk()
        .args(["repl"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(b"let a = 1\nlet b = \xff\xfe\na + 1\n")
        .unwrap();
    let o = child.wait_with_output().unwrap();
    let out = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{out}");
    assert!(out.contains("input line 2 is not valid UTF-8"), "{out}");
    assert!(out.trim_end().ends_with('2'), "{out}");
}

/// `--out` naming a file is an I/O failure: exit 2 before the script runs.
#[test]
fn out_that_is_a_file_exits_2() {
    let d_tmp = tmp("outfile");
    let d = d_tmp.path();
    let f = d.join("plain");
    std::fs::write(&f, "x").unwrap();
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/scripts/fig08.blk");
    let o = blk()
        .args(["run", script, "--out", f.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("is not a directory"));
    assert_eq!(std::fs::read_to_string(&f).unwrap(), "x");
}

#[test]
fn repl_labels_point_into_earlier_inputs_and_loaded_files() {
    let dir_tmp = tmp("repl-labels");
    let dir = dir_tmp.path();
    std::fs::create_dir_all(dir).unwrap();
    let f = dir.join("lib.blk");
    std::fs::write(
        &f,
        "# a block from a file\nblock L = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [4, 4, 4, 4]\n",
    )
    .unwrap();
    let out = repl(&format!(
        "block B = quad((0,0),(1,0),(1,1),(0,1)) divisions [4,4,4,4]\nlet x = 1\nrefine B with pair(n = [4, 3, 1, 4, 3, 3])\n:load {}\nrefine L with pair(n = [4, 3, 1, 4, 3, 3])\n",
        f.display()
    ));
    assert!(!out.contains("Failed to read"), "{out}");
    // the divisions of B are in the first input, the refinement in the third
    assert!(out.contains("[<input 1>:1:51]"), "{out}");
    assert!(out.contains("[<input 3>:1:15]"), "{out}");
    assert!(out.contains("block divisions given here"), "{out}");
    // L's divisions are on line 2 of the loaded file, shown with its name
    assert!(out.contains(&format!("[{}:2:", f.display())), "{out}");
    assert!(out.contains("[<input 5>:1:15]"), "{out}");
}

#[test]
fn large_svg_pictures_draw_the_blocking_unless_full() {
    let dir_tmp = tmp("svg-large");
    let dir = dir_tmp.path();
    std::fs::create_dir_all(dir).unwrap();
    let src = "block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [150, 150, 150, 150]\nwrite B \"big.svg\"\nwrite B \"all.svg\" full\nblock S = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [100, 100, 100, 100]\nwrite S \"small.svg\"\n";
    let mut s = blkmesh::eval::Session::new(blkmesh::eval::Options {
        out_dir: dir.to_path_buf(),
        ..Default::default()
    });
    let d = s.run_source(src);
    assert!(d.is_empty(), "{d:?}");
    let lines = |f: &str| {
        let t = std::fs::read_to_string(dir.join(f)).unwrap();
        (
            // the mesh layer's path: one `M … L …` segment per cell side
            t.find("<g id=\"mesh\"").map_or(0, |at| {
                t[at..at + t[at..].find("</g>").unwrap()]
                    .matches('M')
                    .count()
            }),
            t.contains("element lines not drawn"),
        )
    };
    // 22,500 elements: over the limit of 20,000
    assert_eq!(lines("big.svg"), (0, true));
    // every cell side once: 2 · 150 · 151
    assert_eq!(lines("all.svg"), (2 * 150 * 151, false));
    assert_eq!(lines("small.svg"), (2 * 100 * 101, false));
    // `full` is for pictures only
    let d = s.run_source("write B \"b.vtk\" full\n");
    assert_eq!(d.len(), 1);
    assert_eq!(d[0].code, "blk::format");
}
