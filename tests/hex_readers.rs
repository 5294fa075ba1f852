//! Hex writers read back by third-party readers: meshio for VTK/VTU/MSH/INP
//! (tests/py/check_hex_readers.py), our Plot3D 3D reader there, and
//! OpenFOAM blockMesh + checkMesh ("Mesh OK.") on the pair3d blockMeshDict.
//! Skipped (loudly) with BLK_SKIP_READERS=1.

mod common;

use blkmesh::mesh::hex::fill;
use blkmesh::solve::hex::solve_positions;
use blkmesh::template::hex::Pair3d;
use blkmesh::write::{write_hex, Encoding, Format, HexOutput};
use glam::DVec3;
use std::path::Path;
use std::process::Command;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn skip() -> bool {
    if std::env::var("BLK_SKIP_READERS").as_deref() == Ok("1") {
        eprintln!("!!! BLK_SKIP_READERS=1: SKIPPING the hex reader tests !!!");
        return true;
    }
    false
}

fn write_case(dir: &Path, name: &str, corners: [DVec3; 8], n: &[u32]) {
    let p = Pair3d::from_numbers(n).unwrap();
    let b = p.blocking(corners, None);
    let pos = solve_positions(&b).unwrap();
    let mesh = fill(&b, &pos).unwrap();
    let ext = p.external();
    let internal = p.radial();
    let names = blkmesh::boundary::BoundaryNames::default();
    let out = HexOutput {
        name,
        template: "pair3d",
        external: &ext,
        internal: &internal,
        mesh: &mesh,
        blocking: &b,
        positions: &pos,
        names: &names,
    };
    for (suffix, enc) in [
        ("csv", Encoding::Default),
        ("json", Encoding::Default),
        ("vtk", Encoding::Default),
        ("bin.vtk", Encoding::Binary),
        ("vtu", Encoding::Default),
        ("ascii.vtu", Encoding::Ascii),
        ("msh", Encoding::Default),
        ("bin.msh", Encoding::Binary),
        ("inp", Encoding::Default),
        ("xyz", Encoding::Default),
        ("bin.xyz", Encoding::Binary),
    ] {
        let f = format!("{name}.{suffix}");
        let format = Format::from_path(&f).unwrap();
        write_hex(&dir.join(&f), format, enc, &out).unwrap();
    }
    let sys = dir.join(name).join("system");
    write_hex(
        &sys.join("blockMeshDict"),
        Format::Foam,
        Encoding::Default,
        &out,
    )
    .unwrap();
}

const CONTROL: &str =
    "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n\
startTime 0;\nendTime 1;\ndeltaT 1;\nwriteInterval 1;\nwritePrecision 17;\n";
const SCHEMES: &str =
    "FoamFile { version 2.0; format ascii; class dictionary; object fvSchemes; }\n\
divSchemes {}\ngradSchemes {}\nlaplacianSchemes {}\n";
const SOLUTION: &str =
    "FoamFile { version 2.0; format ascii; class dictionary; object fvSolution; }\n";

#[test]
fn pair3d_files_read_back() {
    if skip() {
        return;
    }
    let dir_tmp = common::scratch("hex-readers");
    let dir = dir_tmp.path();
    let corners = blkmesh::blocking::hex::CORNER_STU
        .map(|c| DVec3::new(2.0 * c[0] as f64, c[1] as f64, 1.5 * c[2] as f64));
    write_case(dir, "p3", corners, &[2, 3, 4, 5, 6, 7, 3]);
    let py = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    let out = Command::new(py)
        .arg(Path::new(ROOT).join("tests/py/check_hex_readers.py"))
        .arg(dir)
        .arg("p3")
        .output()
        .expect("python");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    println!("{}", String::from_utf8_lossy(&out.stdout));
    let case = dir.join("p3");
    let text = run_foam(&case, dir.join("p3.json").as_path());
    for l in text.lines() {
        let t = l.trim();
        if t.starts_with("Mesh non-orthogonality")
            || t.starts_with("Max skewness")
            || t.starts_with("cells:")
            || t == "Mesh OK."
            || t.starts_with("Min volume")
        {
            println!("checkMesh: {t}");
        }
    }
    // blockMesh's points equal ours (same node set)
    let pts = std::fs::read_to_string(case.join("constant/polyMesh/points")).unwrap();
    let ours: Vec<[i64; 3]> = {
        let csv = std::fs::read_to_string(dir.join("p3.csv")).unwrap();
        let mut v: Vec<[i64; 3]> = csv
            .lines()
            .skip(1)
            .map(|l| {
                let f: Vec<f64> = l
                    .split(',')
                    .skip(1)
                    .take(3)
                    .map(|x| x.parse().unwrap())
                    .collect();
                [0, 1, 2].map(|k| (f[k] * 1e8).round() as i64)
            })
            .collect();
        v.sort();
        v
    };
    let mut theirs: Vec<[i64; 3]> = pts
        .lines()
        .filter(|l| l.starts_with('(') && l.ends_with(')') && l.len() > 2)
        .map(|l| {
            let f: Vec<f64> = l[1..l.len() - 1]
                .split_whitespace()
                .map(|x| x.parse().unwrap())
                .collect();
            [0, 1, 2].map(|k| (f[k] * 1e8).round() as i64)
        })
        .collect();
    theirs.sort();
    assert_eq!(theirs.len(), ours.len(), "blockMesh point count");
    assert_eq!(theirs, ours, "blockMesh points differ from ours");
}

/// blockMesh + checkMesh on `case`; asserts "Mesh OK." and the cell count
/// of the JSON summary; returns checkMesh's output.
fn run_foam(case: &Path, summary: &Path) -> String {
    let sys = case.join("system");
    std::fs::write(sys.join("controlDict"), CONTROL).unwrap();
    std::fs::write(sys.join("fvSchemes"), SCHEMES).unwrap();
    std::fs::write(sys.join("fvSolution"), SOLUTION).unwrap();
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
        .expect("bash");
    let text =
        String::from_utf8_lossy(&out.stdout).to_string() + &String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "blockMesh/checkMesh failed:\n{text}");
    assert!(
        text.lines().any(|l| l.trim_end() == "Mesh OK."),
        "checkMesh:\n{text}"
    );
    let cells: u64 = text
        .lines()
        .find_map(|l| l.trim().strip_prefix("cells:"))
        .and_then(|s| s.trim().parse().ok())
        .unwrap_or(0);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(summary).unwrap()).unwrap();
    assert_eq!(cells, summary["elements"].as_u64().unwrap());
    text
}

#[test]
fn script_cases_read_back_and_pass_check_mesh() {
    if skip() {
        return;
    }
    let dir_tmp = common::scratch("hex-readers-scripts");
    let dir = dir_tmp.path();
    let cases = [
        ("fig16", "block H = box((0, 0, 0), (1, 1, 1))\nrefine H with pair3d(n = [4, 3, 3, 3, 4, 3, 4])\n"),
        ("pattern8", "block H = box((0, 0, 0), (2, 2, 2))\nrefine H with pair3d(n = [3, 2, 2, 2, 3, 2, 3], pattern = 8)\n"),
        ("graded", "block H = box((0, 0, 0), (1, 1, 1))\nedge H[0] = graded(3)\nrefine H with pair3d(n = [4, 3, 3, 3, 4, 3, 4])\n"),
        ("arc", "block H = box((0, 0, 0), (1, 1, 1))\nedge H[0] = arc((0.5, -0.3, 0))\nrefine H with pair3d(n = [4, 3, 3, 3, 4, 3, 4])\n"),
        ("extruded", "block B = quad((0, 0), (1, 0), (1.1, 1), (0, 0.9))\nrefine B with pair(n = [4, 3, 1, 4, 3, 3])\nblock H = extrude(B, layers = 5, height = 0.5, ratio = 2)\n"),
        // a plain block against a template's sub-blocks: partial interfaces
        ("extruded_network", "block A = quad((0, 0), (1, 0), (1, 0.5), (0, 0.5)) divisions [8, 2, 8, 2]\nblock B = quad((0, 0.5), (1, 0.5), (1, 1.5), (0, 1.5)) divisions [8, 4, 4, 4]\nrefine B with pair_apart(n = [2, 2, 2, 2, 1, 1])\nedge A[0] named \"wall\" type wall\nedge B[2] named \"top\"\nblock H = extrude(network(A, B), layers = 3, height = 0.4, ratio = 1.5, back = \"bottom\")\n"),
        ("named_faces", "block H = box((0, 0, 0), (1, 1, 1))\nrefine H with pair3d(n = [4, 3, 3, 3, 4, 3, 4])\nface H[0] named \"inlet\"\nface H[1] named \"outlet\"\nface H[4] named \"floor\" type wall\n"),
    ];
    for (name, src) in cases {
        let mut s = blkmesh::eval::Session::new(blkmesh::eval::Options {
            out_dir: dir.to_path_buf(),
            ..Default::default()
        });
        let mut script = src.to_string();
        for (suffix, mode) in [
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
        ] {
            script.push_str(&format!("write H \"{name}.{suffix}\" {mode}\n"));
        }
        script.push_str(&format!("write H \"{name}/system/blockMeshDict\"\n"));
        let d = s.run_source(&script);
        assert!(d.is_empty(), "{name}: {d:?}");
        let py = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
        let out = Command::new(py)
            .arg(Path::new(ROOT).join("tests/py/check_hex_readers.py"))
            .arg(dir)
            .arg(name)
            .output()
            .expect("python");
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = run_foam(&dir.join(name), &dir.join(format!("{name}.json")));
        let pick: Vec<&str> = text
            .lines()
            .map(str::trim)
            .filter(|t| {
                t.starts_with("cells:")
                    || t.starts_with("Mesh non-orthogonality")
                    || t.starts_with("Max skewness")
                    || *t == "Mesh OK."
            })
            .collect();
        println!("{name}: {}", pick.join(" | "));
    }
}
