//! Helpers shared by the integration tests: the `blk` binary, scratch
//! folders, sessions writing into one, the files below a folder, and an
//! independent reader of the ASCII VTK we write, and the runner of the
//! Python reader scripts. Each test binary uses a part of them.

#![allow(dead_code)]

use blkmesh::eval::{Options, Session};
use blkmesh::DVec2;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use tempfile::TempDir;

/// The `blk` binary built for these tests.
pub fn blk() -> Command {
    Command::new(env!("CARGO_BIN_EXE_blk"))
}

/// Its standard output, lossily decoded.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Its standard error, lossily decoded.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Its exit code (-1 when killed by a signal).
pub fn code(o: &Output) -> i32 {
    o.status.code().unwrap_or(-1)
}

/// A fresh, empty folder `blk-TAG-XXXXXX` below cargo's per-target temporary
/// folder, removed with everything in it when dropped. Keep the value
/// alive (bind it to a named variable, not `_`) while the folder is used.
pub fn scratch(tag: &str) -> TempDir {
    tempfile::Builder::new()
        .prefix(&format!("blk-{tag}-"))
        .tempdir_in(env!("CARGO_TARGET_TMPDIR"))
        .expect("create scratch dir")
}

/// A session writing into a fresh scratch folder (returned with it).
pub fn session(tag: &str) -> (Session, TempDir) {
    session_with(tag, Options::default())
}

/// A session with `options` except the output folder: a fresh scratch
/// folder (returned with it).
pub fn session_with(tag: &str, options: Options) -> (Session, TempDir) {
    let dir = scratch(tag);
    let s = Session::new(Options {
        out_dir: dir.path().to_path_buf(),
        ..options
    });
    (s, dir)
}

/// Every file below `dir` (recursively, links not followed), depth first,
/// each folder's entries in name order; panics on an unreadable folder.
pub fn files_under(dir: &Path) -> Vec<PathBuf> {
    walkdir::WalkDir::new(dir)
        .sort_by_file_name()
        .into_iter()
        .map(|e| e.unwrap_or_else(|e| panic!("cannot read below {}: {e}", dir.display())))
        .filter(|e| e.file_type().is_file())
        .map(walkdir::DirEntry::into_path)
        .collect()
}

/// The points (x, y, z) and cells of an ASCII legacy VTK file we wrote,
/// each cell with `nodes` nodes (an independent reader: it knows only the
/// file format).
fn read_vtk_cells(path: &Path, nodes: usize) -> (Vec<[f64; 3]>, Vec<Vec<u32>>) {
    let text = std::fs::read_to_string(path).expect("vtk file");
    let mut lines = text.lines();
    let (mut points, mut cells) = (vec![], vec![]);
    let numbers = |l: Option<&str>| -> Vec<f64> {
        l.expect("truncated VTK file")
            .split_whitespace()
            .map(|x| x.parse().expect("a number"))
            .collect()
    };
    while let Some(l) = lines.next() {
        if let Some(n) = l.strip_prefix("POINTS ") {
            let n: usize = n.split_whitespace().next().unwrap().parse().unwrap();
            for _ in 0..n {
                let v = numbers(lines.next());
                points.push([v[0], v[1], v[2]]);
            }
        } else if let Some(n) = l.strip_prefix("CELLS ") {
            let n: usize = n.split_whitespace().next().unwrap().parse().unwrap();
            for _ in 0..n {
                let v = numbers(lines.next());
                assert_eq!(v[0], nodes as f64, "not a cell of {nodes} nodes");
                cells.push(v[1..=nodes].iter().map(|&x| x as u32).collect());
            }
        }
    }
    (points, cells)
}

/// Nodes and quads of the ASCII legacy VTK of a 2D mesh.
pub fn read_vtk(path: &Path) -> (Vec<DVec2>, Vec<[u32; 4]>) {
    let (points, cells) = read_vtk_cells(path, 4);
    (
        points.iter().map(|p| DVec2::new(p[0], p[1])).collect(),
        cells.iter().map(|c| [c[0], c[1], c[2], c[3]]).collect(),
    )
}

/// Points and hexes of the ASCII legacy VTK of a 3D mesh.
pub fn read_vtk_hexes(path: &Path) -> (Vec<glam::DVec3>, Vec<[u32; 8]>) {
    let (points, cells) = read_vtk_cells(path, 8);
    (
        points.iter().map(|p| glam::DVec3::from_array(*p)).collect(),
        cells
            .iter()
            .map(|c| std::array::from_fn(|k| c[k]))
            .collect(),
    )
}

/// A generated section of a document (`begin` … `end` markers) equals
/// `text`; with the environment variable `update` set, it is rewritten
/// instead.
pub fn check_generated(path: &Path, begin: &str, end: &str, text: &str, update: &str) {
    let doc = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let (Some(a), Some(b)) = (doc.find(begin), doc.find(end)) else {
        panic!("{} lacks the markers {begin} … {end}", path.display());
    };
    let want = format!("{begin}\n{text}{end}");
    if doc[a..b + end.len()] == want {
        return;
    }
    if std::env::var_os(update).is_some() {
        let new = format!("{}{want}{}", &doc[..a], &doc[b + end.len()..]);
        std::fs::write(path, new).expect("write the generated section");
        return;
    }
    panic!(
        "{} is out of date: run `{update}=1 cargo test` to regenerate it",
        path.display()
    );
}

/// The Python the reader tests run (`PYTHON`, else `python3`).
pub fn python() -> String {
    std::env::var("PYTHON").unwrap_or_else(|_| "python3".to_string())
}

/// Runs `tests/py/SCRIPT args…` from the repository root and parses the
/// last line it prints as JSON; a failing script fails the test with its
/// output.
pub fn py(script: &str, args: &[&str]) -> serde_json::Value {
    let root = env!("CARGO_MANIFEST_DIR");
    let out = Command::new(python())
        .arg(Path::new(root).join("tests/py").join(script))
        .args(args)
        .current_dir(root)
        .output()
        .expect("run python");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{script} {args:?} failed:\n{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let line = stdout.lines().last().unwrap_or_default();
    serde_json::from_str(line).unwrap_or_else(|e| panic!("{script}: {e}: {stdout}"))
}

/// `blk run SCRIPT --out DIR`, which must succeed; its standard output.
pub fn run_file(script: &Path, dir: &Path) -> String {
    let out = blk()
        .arg("run")
        .arg(script)
        .arg("--out")
        .arg(dir)
        .output()
        .expect("run blk");
    assert!(
        out.status.success(),
        "blk failed on {}:\n{}",
        script.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Writes `source` to `DIR/NAME.blk` and runs it into `dir` (see
/// [`run_file`]).
pub fn run_in(dir: &Path, name: &str, source: &str) -> String {
    let script = dir.join(format!("{name}.blk"));
    std::fs::write(&script, source).expect("script");
    run_file(&script, dir)
}

/// Runs `source` as a script with `blk run` in a scratch folder: whether it
/// succeeded, and its stderr.
pub fn run_script(tag: &str, source: &str) -> (bool, String) {
    let (_dir, ok, err) = run_script_kept(tag, source);
    (ok, err)
}

/// [`run_script`], keeping the folder (and what the script wrote there).
pub fn run_script_kept(tag: &str, source: &str) -> (TempDir, bool, String) {
    let dir = scratch(tag);
    let path = dir.path().join("case.blk");
    std::fs::write(&path, source).expect("script");
    let out = blk()
        .arg("run")
        .arg(&path)
        .arg("--out")
        .arg(dir.path())
        .output()
        .expect("blk");
    let ok = out.status.success();
    (dir, ok, flowed(&stderr(&out)))
}

/// A diagnostic's text with the lines miette wrapped at its fixed width
/// joined again: where a message breaks depends on the length of the paths
/// in it, so tests that look for words in it must not see the breaks.
pub fn flowed(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for line in text.lines() {
        let t = line.trim_start();
        match t.strip_prefix('│') {
            // a continuation line: only the gutter before the bar
            Some(rest) if !out.is_empty() && line.len() > t.len() => {
                out.pop();
                out.push(' ');
                out.push_str(rest.trim_start());
            }
            _ => out.push_str(line),
        }
        out.push('\n');
    }
    out
}

/// An axis-aligned hex block from `lo` to `hi`, with `[nx, ny, nz]` or no
/// divisions.
pub fn hex_box(lo: [f64; 3], hi: [f64; 3], n: Option<[u32; 3]>) -> blkmesh::build::solid::HexBlock {
    use blkmesh::build::solid::{box_corners, expand_divisions, HexBlock};
    HexBlock {
        corners: box_corners(glam::DVec3::from(lo), glam::DVec3::from(hi)).expect("box"),
        divisions: n.map(|n| expand_divisions(&n).expect("divisions")),
        refinement: None,
        pattern: 1,
        edges: Default::default(),
        face_names: Default::default(),
        face_surfaces: Default::default(),
        built: None,
    }
}

/// Whether meshio and gmsh's Python API can be used; panics when they are
/// missing, unless BLK_SKIP_READERS=1 asks to skip (said loudly).
pub fn third_party_readers() -> bool {
    if std::env::var("BLK_SKIP_READERS").as_deref() == Ok("1") {
        eprintln!("!!! BLK_SKIP_READERS=1: SKIPPING a test that needs meshio and gmsh !!!");
        return false;
    }
    let ok = Command::new(python())
        .args(["-c", "import meshio, gmsh, numpy"])
        .status()
        .is_ok_and(|s| s.success());
    assert!(
        ok,
        "{} cannot import meshio/gmsh/numpy: run `bash scripts/ci/install-deps.sh` \
         (or set BLK_SKIP_READERS=1 to skip)",
        python()
    );
    true
}
