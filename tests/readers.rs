//! Third-party readers: every format blk writes is read back by meshio, the
//! gmsh API, our own Plot3D reader and OpenFOAM's blockMesh/checkMesh (see
//! tests/py/check_readers.py). Missing tools are a failure with a pointer to
//! scripts/ci/install-deps.sh, unless BLK_SKIP_READERS=1.

mod common;

use std::path::Path;
use std::process::Command;
use tempfile::TempDir;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn python() -> String {
    std::env::var("PYTHON").unwrap_or_else(|_| "python3".to_string())
}

/// Whether to run; panics when the tools are missing and no skip was asked for.
fn readers_available() -> bool {
    if std::env::var("BLK_SKIP_READERS").as_deref() == Ok("1") {
        eprintln!(
            "\n!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!\n\
             !!! BLK_SKIP_READERS=1: SKIPPING the third-party reader tests      !!!\n\
             !!! (meshio, gmsh, blockMesh). Output formats are NOT verified.    !!!\n\
             !!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!\n"
        );
        return false;
    }
    let py = Command::new(python())
        .args(["-c", "import meshio, gmsh, numpy"])
        .output();
    match py {
        Ok(o) if o.status.success() => {}
        Ok(o) => panic!(
            "{} cannot import meshio/gmsh/numpy ({}). Run `bash scripts/ci/install-deps.sh` \
             (or set BLK_SKIP_READERS=1 to skip these tests)",
            python(),
            String::from_utf8_lossy(&o.stderr).trim()
        ),
        Err(e) => panic!(
            "cannot run {}: {e}. Run `bash scripts/ci/install-deps.sh` \
             (or set BLK_SKIP_READERS=1 to skip these tests)",
            python()
        ),
    }
    let foam = Command::new("bash")
        .arg("-c")
        .arg(". scripts/ci/openfoam-env.sh; [ \"$OPENFOAM_ENV_OK\" = 1 ]")
        .current_dir(ROOT)
        .status();
    if !matches!(foam, Ok(s) if s.success()) {
        panic!(
            "blockMesh/checkMesh not runnable. Run `bash scripts/ci/install-deps.sh` \
             (or set BLK_SKIP_READERS=1 to skip these tests)"
        );
    }
    true
}

fn scratch(name: &str) -> TempDir {
    common::scratch(&format!("readers-{name}"))
}

const SUFFIXES: &[(&str, &str)] = &[
    ("csv", ""),
    ("json", ""),
    ("vtk", ""),
    ("bin.vtk", "binary"),
    ("vtu", ""),
    ("ascii.vtu", "ascii"),
    ("msh", ""),
    ("bin.msh", "binary"),
    ("inp", ""),
    ("xyz", ""),
    ("bin.xyz", "binary"),
    ("svg", ""),
];

/// Runs blk on `block` (which defines block B) writing every format as
/// `NAME.*` plus `NAME/system/blockMeshDict` into `dir`.
fn write_all(dir: &Path, name: &str, block: &str) {
    let mut src = String::from(block);
    for (suffix, mode) in SUFFIXES {
        src.push_str(&format!("write B \"{name}.{suffix}\" {mode}\n"));
    }
    src.push_str(&format!("write B \"{name}/system/blockMeshDict\"\n"));
    common::run_in(dir, name, &src);
}

const CONTROL: &str =
    "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n\
startTime 0;\nendTime 1;\ndeltaT 1;\nwriteInterval 1;\nwritePrecision 17;\n";
const SCHEMES: &str =
    "FoamFile { version 2.0; format ascii; class dictionary; object fvSchemes; }\n\
divSchemes {}\ngradSchemes {}\nlaplacianSchemes {}\n";
const SOLUTION: &str =
    "FoamFile { version 2.0; format ascii; class dictionary; object fvSolution; }\n";

/// blockMesh + checkMesh on the case; returns checkMesh's "cells:" count.
fn run_foam(case: &Path) -> u64 {
    let sys = case.join("system");
    std::fs::write(sys.join("controlDict"), CONTROL).expect("controlDict");
    std::fs::write(sys.join("fvSchemes"), SCHEMES).expect("fvSchemes");
    std::fs::write(sys.join("fvSolution"), SOLUTION).expect("fvSolution");
    let out = Command::new("bash")
        .arg("-c")
        .arg(
            ". scripts/ci/openfoam-env.sh; blockMesh -case \"$1\" > \"$1/blockMesh.log\" 2>&1 \
             || { cat \"$1/blockMesh.log\"; exit 1; }; checkMesh -case \"$1\" -constant",
        )
        .arg("bash")
        .arg(case)
        .current_dir(ROOT)
        .output()
        .expect("run bash");
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(out.status.success(), "blockMesh/checkMesh failed:\n{text}");
    assert!(
        text.lines().any(|l| l.trim_end() == "Mesh OK."),
        "checkMesh did not say \"Mesh OK.\":\n{text}"
    );
    assert!(
        text.contains("Number of regions: 1 (OK)."),
        "checkMesh: not one region:\n{text}"
    );
    text.lines()
        .find_map(|l| l.trim().strip_prefix("cells:"))
        .and_then(|s| s.trim().parse().ok())
        .unwrap_or_else(|| panic!("no cell count in checkMesh output:\n{text}"))
}

fn check(name: &str, block: &str, foam_exact: bool) {
    if !readers_available() {
        return;
    }
    let dir_tmp = scratch(name);
    let dir = dir_tmp.path();
    write_all(dir, name, block);
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join(format!("{name}.json"))).expect("json"))
            .expect("parse json");
    let cells = run_foam(&dir.join(name));
    assert_eq!(
        Some(cells),
        summary["elements"].as_u64(),
        "checkMesh cell count"
    );
    let mut cmd = Command::new(python());
    cmd.arg(Path::new(ROOT).join("tests/py/check_readers.py"))
        .arg(dir)
        .arg(name)
        .arg("--foam")
        .arg(dir.join(name));
    if foam_exact {
        cmd.arg("--foam-exact");
    }
    let out = cmd.output().expect("run python");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "reader check failed for {name}:\n{}{}",
        stdout,
        String::from_utf8_lossy(&out.stderr)
    );
    eprintln!("{name}: {}", stdout.trim());
    // byte-identical output when written again
    let again_tmp = scratch(&format!("{name}-again"));
    let again = again_tmp.path();
    write_all(again, name, block);
    for (suffix, _) in SUFFIXES
        .iter()
        .chain([("xyz.json", ""), ("bin.xyz.json", "")].iter())
    {
        let f = format!("{name}.{suffix}");
        assert_eq!(
            std::fs::read(dir.join(&f)).expect("first"),
            std::fs::read(again.join(&f)).expect("second"),
            "{f} differs between two runs"
        );
    }
    let bmd = format!("{name}/system/blockMeshDict");
    assert_eq!(
        std::fs::read(dir.join(&bmd)).expect("first"),
        std::fs::read(again.join(&bmd)).expect("second"),
        "blockMeshDict differs between two runs"
    );
}

#[test]
fn plain_block() {
    check(
        "plain",
        "block B = quad((0, 0), (2, 0), (2.5, 1.5), (0.2, 1)) divisions [5, 3, 5, 3]\n",
        true,
    );
}

#[test]
fn pair_template() {
    check(
        "pair",
        "block B = quad((0,0),(1,0),(1,1),(0,1))\nrefine B with pair(n = [4, 3, 1, 4, 3, 3])\n",
        true,
    );
}

#[test]
fn distorted_graded_arc() {
    check(
        "distorted",
        "block B = quad((0, 0), (2, 0.2), (1.8, 1.6), (0.1, 1.1)) divisions [12, 6, 7, 11]\n\
         edge B[0] = graded(2)\nedge B[2] = arc((1.0, 1.55))\n\
         refine B with pair(choose = max_min_angle)\n",
        false,
    );
}

#[test]
fn unknown_extension_lists_supported_formats() {
    let dir_tmp = scratch("unknown");
    let dir = dir_tmp.path();
    let script = dir.join("u.blk");
    std::fs::write(
        &script,
        "block B = quad((0,0),(1,0),(1,1),(0,1)) divisions [2, 2, 2, 2]\nwrite B \"x.stl\"\n",
    )
    .expect("script");
    let out = common::blk()
        .arg("run")
        .arg(&script)
        .arg("--out")
        .arg(dir)
        .output()
        .expect("run blk");
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    for ext in [
        ".vtk",
        ".vtu",
        ".msh",
        ".inp",
        ".xyz",
        "blockMeshDict",
        ".svg",
        ".csv",
    ] {
        assert!(err.contains(ext), "diagnostic does not list {ext}:\n{err}");
    }
    assert!(!dir.join("x.stl").exists());
}
