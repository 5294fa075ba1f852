//! `blk import`: blockMeshDicts → `.blk` scripts, checked against blockMesh
//! itself. For tutorial dicts (Debian's `openfoam-examples`, installed by
//! scripts/ci/install-deps.sh) and the cases under `tests/data/import/cases/`:
//! blockMesh on the original; `blk import` → `blk run`; then the same
//! points (foam_case.py `compare`, relative to the extent), cells, patch
//! names, types and face counts, and checkMesh's one region.
//! The refused features are fixtures under `tests/data/import/errors/`:
//! each `NAME.blockMeshDict` with its rendered diagnostics in
//! `NAME.blockMeshDict.snap` (`BLK_UPDATE_SNAPSHOTS=1` rewrites them).
//! `BLK_SKIP_READERS=1` skips the OpenFOAM tests loudly.

mod common;

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const TUTORIALS: &str = "/usr/share/doc/openfoam-examples/examples";

fn skip() -> bool {
    if std::env::var("BLK_SKIP_READERS").as_deref() == Ok("1") {
        eprintln!("!!! BLK_SKIP_READERS=1: SKIPPING the blockMesh comparisons of blk import !!!");
        return true;
    }
    false
}

fn foam(cmd: &str, args: &[&Path]) -> Value {
    let args: Vec<&str> = args
        .iter()
        .map(|p| p.to_str().expect("utf-8 path"))
        .collect();
    common::py("foam_case.py", &[&[cmd][..], &args].concat())
}

/// Copies a case's `system/` (decompressing Debian's `.gz` files) into
/// `dest/system`, with writePrecision 17 so that blockMesh's points are
/// written exactly.
fn copy_system(src: &Path, dest: &Path) {
    let sys = dest.join("system");
    std::fs::create_dir_all(&sys).expect("mkdir");
    for e in std::fs::read_dir(src).expect("read system").flatten() {
        let p = e.path();
        if !p.is_file() {
            continue;
        }
        let name = e.file_name().to_string_lossy().to_string();
        if let Some(stem) = name.strip_suffix(".gz") {
            let out = Command::new("gzip")
                .arg("-dc")
                .arg(&p)
                .output()
                .expect("gzip");
            std::fs::write(sys.join(stem), out.stdout).expect("write");
        } else {
            std::fs::copy(&p, sys.join(&name)).expect("copy");
        }
    }
    let cd = sys.join("controlDict");
    let text = std::fs::read_to_string(&cd).unwrap_or_default();
    let mut lines: Vec<String> = text
        .lines()
        .filter(|l| !l.trim_start().starts_with("writePrecision"))
        .map(String::from)
        .collect();
    if lines.is_empty() {
        lines.push(
            "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }".into(),
        );
        lines.push("deltaT 1; endTime 1; writeFormat ascii;".into());
    }
    lines.push("writePrecision 17;".into());
    std::fs::write(&cd, lines.join("\n") + "\n").expect("controlDict");
}

struct Compared {
    max_dev: f64,
    cells: u64,
    warnings: String,
}

/// blockMesh on `case`, blk import + run into `case/blk`, and the checks.
fn import_and_compare(label: &str, case: &Path) -> Compared {
    let script = case.join("imported.blk");
    let out = common::blk()
        .arg("import")
        .arg(case.join("system/blockMeshDict"))
        .arg("-o")
        .arg(&script)
        .output()
        .expect("blk import");
    let warnings = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(
        out.status.success(),
        "{label}: blk import failed:\n{warnings}"
    );
    let blk_case = case.join("blk");
    std::fs::create_dir_all(blk_case.join("system")).expect("mkdir");
    // the whole system/ (a controlDict may include its neighbours)
    for e in std::fs::read_dir(case.join("system"))
        .expect("system")
        .flatten()
    {
        if e.path().is_file() {
            std::fs::copy(e.path(), blk_case.join("system").join(e.file_name())).expect("copy");
        }
    }
    let run = common::blk()
        .arg("run")
        .arg(&script)
        .arg("--out")
        .arg(&blk_case)
        .output()
        .expect("blk run");
    assert!(
        run.status.success(),
        "{label}: blk run of the imported script failed:\n{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let bm = foam("blockmesh", &[case]);
    let ours = foam("check", &[&blk_case]);
    let cmp = foam("compare", &[case, &blk_case]);
    // one region, or blockMesh's count (an overset mesh and its background)
    assert_eq!(ours["regions"], bm["regions"], "{label}: {ours}\n{bm}");
    // none, or as many as blockMesh's (separate meshes may touch at nodes)
    assert_eq!(
        ours["coincident_points"], bm["coincident_points"],
        "{label}: {ours}\n{bm}"
    );
    assert_eq!(bm["cells"], ours["cells"], "{label}: cells");
    assert_eq!(cmp["points_a"], cmp["points_b"], "{label}: {cmp}");
    // blockMesh writes the patches a dict lists even when empty; blk writes
    // no empty group
    let nonempty = |v: &Value| -> Vec<(String, String, u64)> {
        let mut p: Vec<(String, String, u64)> = v["patches"]
            .as_object()
            .map(|m| {
                m.iter()
                    .filter(|(_, p)| p["faces"].as_u64().unwrap_or(0) > 0)
                    .map(|(k, p)| {
                        (
                            k.clone(),
                            p["type"].as_str().unwrap_or("").to_string(),
                            p["faces"].as_u64().unwrap_or(0),
                        )
                    })
                    .collect()
            })
            .unwrap_or_default();
        p.sort();
        p
    };
    assert_eq!(nonempty(&bm), nonempty(&ours), "{label}: patches");
    Compared {
        max_dev: cmp["max_dev"].as_f64().unwrap_or(f64::INFINITY),
        cells: ours["cells"].as_u64().unwrap_or(0),
        warnings,
    }
}

/// Tutorials (relative to the examples folder) whose points blk matches:
/// a representative subset of the corpus bench/import_corpus.py runs
/// (docs/import.md has the whole table).
const MATCHING_TUTORIALS: &[&str] = &[
    // one block, scale
    "incompressible/icoFoam/cavity/cavity",
    // three blocks around a clipped corner
    "incompressible/icoFoam/cavity/cavityClipped",
    // 13 blocks, scale, $variables holding multi-section gradings
    "incompressible/simpleFoam/pitzDaily",
    // arcs (a bend), several blocks
    "compressible/rhoSimpleFoam/squareBend",
    // 51 blocks, multi-section gradings (Debian's .gz)
    "combustion/PDRFoam/flamePropagationWithObstacles",
    // 24 blocks
    "heatTransfer/chtMultiRegionFoam/reverseBurner",
    // 20 blocks and 32 arcs around a cylinder
    "incompressible/nonNewtonianIcoFoam/offsetCylinder",
    // 17 blocks, arcs, multi-section gradings
    "incompressible/simpleFoam/simpleCar",
    // 13 blocks around a prism
    "compressible/sonicFoam/RAS/prism",
    // 12 blocks, $variables and #calc (a combustor annulus)
    "combustion/XiDyMFoam/annularCombustorTurbine",
    // 11 blocks
    "lagrangian/MPPICFoam/injectionChannel",
    // 10 blocks, arcs
    "finiteArea/liquidFilmFoam/cylinder",
    // 7 blocks, a throttle
    "multiphase/cavitatingFoam/RAS/throttle",
    // arcs around a wire
    "electromagnetics/electrostaticFoam/chargedWire",
    // arcs around a hole, a quarter plate
    "stressAnalysis/solidDisplacementFoam/plateHole",
    // an ellipse by arcs
    "incompressible/pimpleFoam/RAS/ellipsekkLOmega",
    // four blocks, a listed empty `defaultFaces` of type wall takes the rest
    "incompressible/pimpleFoam/RAS/TJunction",
    // five blocks, gradings
    "multiphase/interFoam/laminar/damBreak/damBreak",
    // three blocks, a contraction
    "incompressible/pimpleFoam/laminar/planarContraction",
    // 1D: `empty` on four sides of every cell
    "compressible/rhoCentralFoam/shockTube",
    // the boundary list without its `;` (blockMesh reads the list)
    "discreteMethods/dsmcFoam/freeSpaceStream",
    // $variables
    "multiphase/interIsoFoam/discInConstantFlow",
    // two blocks, a wedge-shaped domain (not a wedge patch)
    "compressible/rhoCentralFoam/wedge15Ma5",
    // an arc, $variables
    "mesh/refineMesh/refineFieldDirs",
    // cyclic patches
    "multiphase/interIsoFoam/discInConstantFlowCyclicBCs",
    // an overset rotor inside its background: two regions, kept apart
    "incompressible/overPimpleDyMFoam/simpleRotor",
    // a mappedPatch inlet with its sampling entries
    "multiphase/reactingTwoPhaseEulerFoam/RAS/wallBoiling1D",
    // a listed patch called `walls` of type symmetry
    "multiphase/interPhaseChangeFoam/cavitatingBullet",
    // an arc whose point lies beyond its end: blockMesh's short arc
    "combustion/XiDyMFoam/oscillatingCylinder",
    // parallel edges graded differently: blockMesh's interpolation
    "incompressible/simpleFoam/backwardFacingStep2D",
];

#[test]
fn tutorials_match_blockmesh() {
    if skip() {
        return;
    }
    assert!(
        Path::new(TUTORIALS).is_dir(),
        "{TUTORIALS} missing: install openfoam-examples (scripts/ci/install-deps.sh) or set BLK_SKIP_READERS=1"
    );
    for t in MATCHING_TUTORIALS {
        let dir = common::scratch("import-tutorial");
        copy_system(&Path::new(TUTORIALS).join(t).join("system"), dir.path());
        let c = import_and_compare(t, dir.path());
        eprintln!("{t}: {} cells, max deviation {:e}", c.cells, c.max_dev);
        assert!(c.max_dev < 1e-9, "{t}: points differ by {}", c.max_dev);
        if t.ends_with("oscillatingCylinder") {
            assert!(
                c.warnings.contains("is not on the circle"),
                "{}",
                c.warnings
            );
        }
    }
}

fn own_case(name: &str) -> PathBuf {
    Path::new(ROOT).join("tests/data/import/cases").join(name)
}

#[test]
fn own_cases_match_blockmesh() {
    if skip() {
        return;
    }
    // arcs both ways, edgeGrading, multi-section rounding, #include,
    // $variables, #eval, convertToMeters, defaultPatch
    let dir = common::scratch("import-annulus");
    copy_system(&own_case("annulus/system"), dir.path());
    let c = import_and_compare("annulus", dir.path());
    eprintln!("annulus: {} cells, max deviation {:e}", c.cells, c.max_dev);
    assert!(c.max_dev < 1e-12, "annulus: points differ by {}", c.max_dev);
    assert!(c.warnings.is_empty(), "{}", c.warnings);

    // polyLine, spline and BSpline edges (both directions, graded, shared
    // between the blocks): blockMesh's curves and node placement
    let dir = common::scratch("import-curves");
    copy_system(&own_case("curves/system"), dir.path());
    let c = import_and_compare("curves", dir.path());
    eprintln!("curves: {} cells, max deviation {:e}", c.cells, c.max_dev);
    assert_eq!(c.cells, (9 + 7) * 5 * 3);
    assert!(c.max_dev < 1e-12, "curves: points differ by {}", c.max_dev);
    assert!(c.warnings.is_empty(), "{}", c.warnings);
    let script = std::fs::read_to_string(dir.path().join("imported.blk")).expect("script");
    for word in ["foam_spline([", "foam_bspline([", "polyline(["] {
        assert!(script.contains(word), "{word} in\n{script}");
    }

    // parallel edges graded differently: blockMesh's own interpolation
    // (`fill = "blockmesh"`) gives its points inside too
    let dir = common::scratch("import-annulus-edges");
    copy_system(&own_case("annulus/system"), dir.path());
    let dict = dir.path().join("system/blockMeshDict");
    let text = std::fs::read_to_string(&dict).expect("dict");
    let graded = text.replace("1.5 1.5 1.5 1.5", "1 1.5 1.5 1");
    assert_ne!(text, graded);
    std::fs::write(&dict, graded).expect("dict");
    let c = import_and_compare("annulus (unequal parallel edges)", dir.path());
    eprintln!(
        "annulus, unequal parallel gradings: max deviation {:e}",
        c.max_dev
    );
    assert!(c.max_dev < 1e-12, "points differ by {}", c.max_dev);
    assert!(c.warnings.is_empty(), "{}", c.warnings);
}

/// `#calc` (which v1912's blockMesh compiles as C++) gives the script the
/// plain numbers would.
#[test]
fn calc_and_old_patches_form() {
    let dir = common::scratch("import-calc");
    let run = |name: &str, text: &str| -> String {
        let p = dir.path().join(name);
        std::fs::write(&p, text).expect("write");
        let out = common::blk().arg("import").arg(&p).output().expect("blk");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let s = String::from_utf8_lossy(&out.stdout).to_string();
        s.lines()
            .skip(1)
            .map(|l| l.split("   # dict line").next().unwrap_or(l))
            .collect::<Vec<_>>()
            .join("\n")
    };
    let a = run(
        "a",
        "L 3; h #calc \"$L/3 + 2*(1 - 0.5)\"; n #calc \"2*$L\";\n\
         vertices ((0 0 0) ($L 0 0) ($L $h 0) (0 $h 0) (0 0 1) ($L 0 1) ($L $h 1) (0 $h 1));\n\
         blocks (hex (0 1 2 3 4 5 6 7) ($n 2 1) simpleGrading (#calc \"1/4\" 1 1));\n\
         patches ( wall bottom ((0 1 5 4)) patch top ((3 7 6 2)) );",
    );
    let b = run(
        "b",
        "vertices ((0 0 0) (3 0 0) (3 2 0) (0 2 0) (0 0 1) (3 0 1) (3 2 1) (0 2 1));\n\
         blocks (hex (0 1 2 3 4 5 6 7) (6 2 1) simpleGrading (0.25 1 1));\n\
         boundary ( bottom { type wall; faces ((0 1 5 4)); } top { type patch; faces ((3 7 6 2)); } );",
    );
    assert_eq!(a, b);
    assert!(a.contains("graded(0.25)") && a.contains("graded(4)"), "{a}");
}

#[test]
fn cli_writes_atomically_and_exits_like_run() {
    let dir = common::scratch("import-cli");
    let out_file = dir.path().join("case.blk");
    let dict = own_case("annulus/system/blockMeshDict");
    let st = common::blk()
        .arg("import")
        .arg(&dict)
        .arg("-o")
        .arg(&out_file)
        .output()
        .expect("blk");
    assert!(st.status.success());
    assert!(st.stdout.is_empty());
    let written = std::fs::read_to_string(&out_file).expect("written");
    let st = common::blk()
        .arg("import")
        .arg(&dict)
        .output()
        .expect("blk");
    assert_eq!(String::from_utf8_lossy(&st.stdout), written);
    // no temporary left beside it
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .expect("dir")
        .flatten()
        .map(|e| e.file_name())
        .collect();
    assert_eq!(names.len(), 1, "{names:?}");
    // the script it writes runs (blk check: no mesh)
    let st = common::blk()
        .arg("check")
        .arg(&out_file)
        .output()
        .expect("blk");
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    // a missing file is an I/O error (2); a bad dict an input error (1)
    let st = common::blk()
        .arg("import")
        .arg(dir.path().join("nope"))
        .output()
        .expect("blk");
    assert_eq!(st.status.code(), Some(2));
    let bad = Path::new(ROOT).join("tests/data/import/errors/syntax.blockMeshDict");
    let st = common::blk().arg("import").arg(&bad).output().expect("blk");
    assert_eq!(st.status.code(), Some(1));
    // an output below a file: 2
    let st = common::blk()
        .arg("import")
        .arg(&dict)
        .arg("-o")
        .arg(out_file.join("x.blk"))
        .output()
        .expect("blk");
    assert_eq!(st.status.code(), Some(2));
}

/// Every fixture under tests/data/import/errors/ fails with the diagnostics
/// of its snapshot.
#[test]
fn refused_features_are_diagnostics() {
    let dir = Path::new(ROOT).join("tests/data/import/errors");
    let update = std::env::var_os("BLK_UPDATE_SNAPSHOTS").is_some();
    let mut n = 0;
    let mut entries: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("errors dir")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "blockMeshDict"))
        .collect();
    entries.sort();
    for p in entries {
        let rel = p.strip_prefix(ROOT).expect("under root");
        let out = common::blk()
            .arg("import")
            .arg(rel)
            .current_dir(ROOT)
            .env("NO_COLOR", "1")
            .output()
            .expect("blk");
        assert_eq!(out.status.code(), Some(1), "{}", rel.display());
        let got = String::from_utf8_lossy(&out.stderr).to_string();
        let snap = p.with_extension("blockMeshDict.snap");
        if update {
            std::fs::write(&snap, &got).expect("write snapshot");
        } else {
            let want = std::fs::read_to_string(&snap).unwrap_or_else(|_| {
                panic!(
                    "{} has no snapshot: BLK_UPDATE_SNAPSHOTS=1 cargo test --test import",
                    rel.display()
                )
            });
            assert_eq!(got, want, "{}: diagnostics changed", rel.display());
        }
        n += 1;
    }
    assert!(n >= 10, "only {n} fixtures");
}

/// Tutorial `t` imported and compared with blockMesh in a scratch folder
/// (its `plain/` case), with the imported script, for a refinement on top.
fn import_tutorial(t: &str, tag: &str) -> (tempfile::TempDir, PathBuf, Compared, String) {
    let dir = common::scratch(tag);
    let plain = dir.path().join("plain");
    copy_system(&Path::new(TUTORIALS).join(t).join("system"), &plain);
    let c = import_and_compare(t, &plain);
    let script = std::fs::read_to_string(plain.join("imported.blk")).expect("script");
    (dir, plain, c, script)
}

/// The "refine an imported case": the TJunction tutorial (four
/// blocks, the inlet channel and two branches) imported, then one branch
/// refined near its outlet by pair3d with corner 0 on the boundary. The
/// rest of the mesh keeps every point, checkMesh sees one region, and
/// potentialFoam carries the inflow out through both outlets, split as on
/// the unrefined mesh (the T is symmetric; the refinement breaks the mesh's
/// symmetry only a little).
#[test]
fn an_imported_tutorial_refined_in_one_block_runs_potential_foam() {
    if skip() {
        return;
    }
    let t = "incompressible/pimpleFoam/RAS/TJunction";
    let (dir, plain, c, script) = import_tutorial(t, "import-refine");
    assert!(c.max_dev < 1e-9, "{t}: {}", c.max_dev);
    // B2, the branch towards outlet1 (y from -0.21 to -0.01): its numbers
    // come from pair3d, corner 0 at the outlet (faces x-min, y-min =
    // outlet1, z-min: all on the boundary)
    let b2 = "block B2 = hex(v6, v7, v4, v1, v16, v17, v14, v11) divisions [5, 50, 5]";
    assert!(script.contains(b2), "{script}");
    let refined_script = script
        .replace(b2, "block B2 = hex(v6, v7, v4, v1, v16, v17, v14, v11)")
        .replace(
            "let mesh = network(",
            "refine B2 with pair3d(n = [3, 3, 3, 2, 47, 2, 2])\nlet mesh = network(",
        );
    let refined = dir.path().join("refined");
    copy_system(&plain.join("system"), &refined);
    let path = refined.join("refined.blk");
    std::fs::write(&path, &refined_script).expect("script");
    common::run_file(&path, &refined);
    let blk_plain = plain.join("blk");
    let ours = foam("check", &[&refined]);
    assert_eq!(ours["regions"], 1, "{ours}");
    assert_eq!(ours["coincident_points"], 0, "{ours}");
    assert_eq!(ours["mesh_ok"], true, "{ours}");
    // pair3d's 14 sub-blocks hold 1304 cells where the plain block had
    // 5 × 50 × 5 = 1250; nothing else changes
    let base = foam("check", &[&blk_plain]);
    assert_eq!(
        ours["cells"].as_u64().unwrap_or(0),
        base["cells"].as_u64().unwrap_or(0) + 54,
        "{ours}\n{base}"
    );
    let cmp = py_compare(&refined, &blk_plain, &["--skip", "y", "-1", "-0.01"]);
    assert!(cmp["points_b"].as_u64().unwrap_or(0) > 3000, "{cmp}");
    assert_eq!(cmp["matched_1e-9"], cmp["points_b"], "{cmp}");
    let flow = |case: &Path| {
        foam_args(
            "potential",
            case,
            &["--inlet", "inlet", "--outlets", "outlet1,outlet2"],
        )
    };
    let (a, b) = (flow(&blk_plain), flow(&refined));
    for r in [&a, &b] {
        assert_eq!(r["converged"], true, "{r}");
        let imbalance = r["imbalance"].as_f64().unwrap_or(1.0);
        assert!(imbalance < 1e-9, "mass not conserved: {r}");
    }
    let share = |r: &Value| {
        r["outflow"]["outlet1"].as_f64().unwrap_or(0.0) / r["inflow"].as_f64().unwrap_or(1.0)
    };
    assert!((share(&a) - 0.5).abs() < 1e-9, "plain T not symmetric: {a}");
    assert!(
        (share(&b) - 0.5).abs() < 1e-2,
        "refined T: outlet1 takes {}",
        share(&b)
    );
    eprintln!(
        "TJunction refined in B2: {} cells (plain {}), points outside B2 unchanged ({:e}), potentialFoam outlet1 share {:.5} (plain {:.5}), imbalance {:.1e}",
        ours["cells"],
        base["cells"],
        cmp["max_dev"].as_f64().unwrap_or(f64::NAN),
        share(&b),
        share(&a),
        b["imbalance"].as_f64().unwrap_or(f64::NAN)
    );
}

fn foam_args(cmd: &str, case: &Path, extra: &[&str]) -> Value {
    let case = case.to_str().expect("utf-8 path");
    common::py("foam_case.py", &[&[cmd, case][..], extra].concat())
}

fn py_compare(a: &Path, b: &Path, extra: &[&str]) -> Value {
    let mut args: Vec<&str> = vec![b.to_str().unwrap_or("")];
    args.extend_from_slice(extra);
    foam_args("compare", a, &args)
}

/// The "refine an imported case" with a 2D template swept through
/// a block: pitzDaily (five blocks, one cell thick) imported, its inlet
/// channel B0 refined across the inlet by pair_apart swept along z (30 → 36
/// divisions on the inlet, the 30 that meet the next block kept). The rest
/// keeps every point, checkMesh sees one region, and simpleFoam with the
/// tutorial's own fields runs 50 iterations on it as on the unrefined mesh.
#[test]
fn pitz_daily_refined_by_a_swept_template_runs_simple_foam() {
    if skip() {
        return;
    }
    let t = "incompressible/simpleFoam/pitzDaily";
    let (dir, plain, c, script) = import_tutorial(t, "import-swept");
    assert_eq!(c.cells, 12225);
    let b0 = "block B0 = hex(v0, v3, v4, v1, v11, v14, v15, v12) divisions [18, 30, 1]";
    assert!(script.contains(b0), "{script}");
    // the inlet edges (VTK 3 and 7) get 36 divisions, graded as the
    // tutorial's other B0 edges towards the lower wall
    let mut refined_script = script.replace(
        b0,
        "block B0 = hex(v0, v3, v4, v1, v11, v14, v15, v12) divisions [18, 30, 18, 36, 18, 30, 18, 36, 1, 1, 1, 1]",
    );
    let mut kept = Vec::new();
    for line in refined_script.lines() {
        if line.starts_with("edge B0[3] =") || line.starts_with("edge B0[7] =") {
            continue;
        }
        kept.push(line.to_string());
    }
    refined_script = kept.join("\n").replace(
        "let mesh = network(",
        "edge B0[3] = graded(0.5)\nedge B0[7] = graded(0.5)\n\
         refine B0 with pair_apart(choose = max_min_angle, corner = 3, along = z)\n\
         let mesh = network(",
    );
    let refined = dir.path().join("refined");
    copy_system(&plain.join("system"), &refined);
    let path = refined.join("refined.blk");
    std::fs::write(&path, &refined_script).expect("script");
    common::run_file(&path, &refined);
    let blk_plain = plain.join("blk");
    let ours = foam("check", &[&refined]);
    assert_eq!(ours["regions"], 1, "{ours}");
    assert_eq!(ours["coincident_points"], 0, "{ours}");
    assert_eq!(ours["mesh_ok"], true, "{ours}");
    assert_eq!(ours["patches"]["inlet"]["faces"], 36, "{ours}");
    // 18 × 30 = 540 cells in B0 become pair_apart's 603
    assert_eq!(ours["cells"], 12225 - 540 + 603, "{ours}");
    // every point downstream of the inlet channel (x ≥ 0) is where it was
    let cmp = py_compare(&refined, &blk_plain, &["--skip", "x", "-1", "-0.000000001"]);
    assert!(cmp["points_b"].as_u64().unwrap_or(0) > 20000, "{cmp}");
    assert_eq!(cmp["matched_1e-9"], cmp["points_b"], "{cmp}");
    let tutorial = Path::new(TUTORIALS).join(t);
    let tut = tutorial.to_str().expect("utf-8 path");
    let run = |case: &Path| foam_args("simple", case, &["--tutorial", tut, "--steps", "50"]);
    let (a, b) = (run(&blk_plain), run(&refined));
    for r in [&a, &b] {
        assert_eq!(r["completed"], true, "{r}");
        assert_eq!(r["steps"], 50, "{r}");
        assert_eq!(r["bounded_last"], false, "{r}");
    }
    for field in ["Ux", "Uy", "p", "k", "epsilon"] {
        let (x, y) = (
            a["residuals"][field].as_f64().unwrap_or(f64::NAN),
            b["residuals"][field].as_f64().unwrap_or(f64::NAN),
        );
        assert!(
            y < 0.05 && y < 2.0 * x,
            "{field}: refined {y}, plain {x}\n{a}\n{b}"
        );
    }
    eprintln!(
        "pitzDaily with B0 swept pair_apart: {} cells (plain {}), points outside B0 unchanged ({:e}); simpleFoam after 50 steps: Ux {} / {}, p {} / {} (refined / plain)",
        ours["cells"],
        c.cells,
        cmp["max_dev"].as_f64().unwrap_or(f64::NAN),
        b["residuals"]["Ux"],
        a["residuals"]["Ux"],
        b["residuals"]["p"],
        a["residuals"]["p"]
    );
}
