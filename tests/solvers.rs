//! Real solvers on what blk writes: every network, extruded and 3D result of
//! the example scripts goes out as an OpenFOAM polyMesh (blk's own) and as a
//! blockMeshDict (through blockMesh); checkMesh must see one region, blk's
//! point and cell counts, the named patches with blk's face counts and no
//! error. laplacianFoam solves a manufactured problem on the channel through
//! both routes and through `.msh` → gmshToFoam, and scikit-fem converges at
//! second order on a `.msh` pair-refinement family with Dirichlet conditions
//! applied by name.
//!
//! Needs `scripts/ci/install-deps.sh` (OpenFOAM, meshio, gmsh, scikit-fem);
//! `BLK_SKIP_READERS=1` skips loudly.

use serde_json::Value;
mod common;

use std::path::{Path, PathBuf};
use std::process::Command;
use tempfile::TempDir;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn skip() -> bool {
    if std::env::var("BLK_SKIP_READERS").as_deref() == Ok("1") {
        eprintln!("!!! BLK_SKIP_READERS=1: SKIPPING the OpenFOAM / scikit-fem solver tests !!!");
        return true;
    }
    false
}

fn scratch(name: &str) -> TempDir {
    common::scratch(&format!("solvers-{name}"))
}

fn foam(cmd: &str, case: &Path) -> Value {
    common::py("foam_case.py", &[cmd, case.to_str().expect("utf-8 path")])
}

/// The names a script gives networks and 3D blocks (`let X = network(…)`,
/// `block H = box(…)`, `… = extrude(…)`), read off its lines.
fn volume_values(source: &str) -> Vec<(String, bool)> {
    let mut out = Vec::new();
    for line in source.lines() {
        let t = line.split('#').next().unwrap_or_default().trim();
        let Some(rest) = t.strip_prefix("let ").or_else(|| t.strip_prefix("block ")) else {
            continue;
        };
        let Some((name, value)) = rest.split_once('=') else {
            continue;
        };
        let value = value.trim_start();
        let three_d = ["box(", "hex(", "extrude("]
            .iter()
            .any(|f| value.starts_with(f));
        // a box or hex without numbers of its own is meshed only in a network
        let name = name.trim();
        let meshable = value.contains("divisions")
            || source.contains(&format!("refine {name} with"))
            || value.starts_with("extrude(");
        if (three_d && meshable) || value.starts_with("network(") {
            out.push((name.to_string(), three_d));
        }
    }
    out
}

/// Checks one written polyMesh against blk's summary.
fn check_case(label: &str, report: &Value, summary: &Value, three_d: bool) {
    assert_eq!(report["regions"], 1, "{label}: not one region: {report}");
    assert_eq!(report["mesh_ok"], true, "{label}: checkMesh: {report}");
    assert_eq!(report["failed_checks"], 0, "{label}: {report}");
    // no two points at one place (a crack that one region and Mesh OK hide)
    assert_eq!(report["coincident_points"], 0, "{label}: {report}");
    assert_eq!(
        report["errors"].as_array().map(Vec::len),
        Some(0),
        "{label}: {report}"
    );
    assert_eq!(report["cells"], summary["elements"], "{label}: cells");
    let nodes = summary["nodes"].as_u64().expect("nodes");
    let want_points = if three_d { nodes } else { 2 * nodes };
    assert_eq!(
        report["points"].as_u64(),
        Some(want_points),
        "{label}: points"
    );
    // the patches are exactly the boundary names, with blk's face counts
    let patches = report["patches"].as_object().expect("patches");
    let mut want: Vec<(String, u64)> = summary["boundary"]
        .as_array()
        .expect("boundary")
        .iter()
        .map(|b| {
            let n = if three_d { &b["faces"] } else { &b["edges"] };
            (
                b["name"].as_str().expect("name").to_string(),
                n.as_u64().expect("count"),
            )
        })
        .collect();
    if !three_d {
        want.push((
            "frontAndBack".into(),
            2 * summary["elements"].as_u64().unwrap_or(0),
        ));
    }
    let mut got: Vec<(String, u64)> = patches
        .iter()
        .map(|(k, v)| (k.clone(), v["faces"].as_u64().unwrap_or(0)))
        .collect();
    want.sort();
    got.sort();
    assert_eq!(got, want, "{label}: patches");
}

/// Every network, extruded and 3D value of the example scripts (and the
/// issue's two-block T-junction) through polyMesh and blockMeshDict.
#[test]
fn every_volume_result_is_one_connected_labelled_mesh() {
    if skip() {
        return;
    }
    let dir_tmp = scratch("all");
    let dir = dir_tmp.path();
    // the scripts' point files, where the copied scripts look for them
    std::fs::create_dir_all(dir.join("data")).expect("mkdir");
    for e in std::fs::read_dir(Path::new(ROOT).join("scripts/data")).expect("data") {
        let e = e.expect("entry");
        std::fs::copy(e.path(), dir.join("data").join(e.file_name())).expect("copy");
    }
    // and the modules they use
    std::fs::create_dir_all(dir.join("lib")).expect("mkdir");
    for e in std::fs::read_dir(Path::new(ROOT).join("scripts/lib")).expect("lib") {
        let e = e.expect("entry");
        std::fs::copy(e.path(), dir.join("lib").join(e.file_name())).expect("copy");
    }
    let mut cases: Vec<(String, String)> = Vec::new();
    let entries = std::fs::read_dir(Path::new(ROOT).join("scripts")).expect("scripts");
    let mut paths: Vec<PathBuf> = entries
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "blk"))
        .collect();
    paths.sort();
    for p in paths {
        let src = std::fs::read_to_string(&p).expect("read script");
        if !volume_values(&src).is_empty() {
            let stem = p.file_stem().expect("stem").to_string_lossy().into_owned();
            cases.push((stem, src));
        }
    }
    cases.push((
        "tjunction".into(),
        "block A = quad((0, 0), (1, 0), (1, 0.5), (0, 0.5)) divisions [8, 2, 8, 2]\n\
         block B = quad((0, 0.5), (1, 0.5), (1, 1.5), (0, 1.5)) divisions [8, 4, 4, 4]\n\
         refine B with pair_apart(n = [2, 2, 2, 2, 1, 1])\n\
         edge A[0] named \"wall\" type wall\nedge B[2] named \"top\"\n\
         let W = network(A, B)\n\
         let E = extrude(network(A, B), layers = 3, height = 0.4, ratio = 1.5)\n\
         block K = box((0, 0, 0), (2, 2, 2))\n\
         refine K with pair3d(n = [3, 2, 2, 2, 3, 2, 3], pattern = 4)\n\
         face K[5] named \"lid\" type wall\nface K[0] named \"side\" type symmetryPlane\n"
            .into(),
    ));
    // OpenFOAM's 1D form (four empty faces per cell) and an overset patch
    cases.push((
        "row1d".into(),
        "block R = box((0, 0, 0), (10, 1, 1)) divisions [10, 1, 1]\n\
         face R[2] named \"sides\" type empty\nface R[3] named \"sides\"\n\
         face R[4] named \"sides\"\nface R[5] named \"sides\"\n\
         face R[1] named \"chimera\" type overset\n"
            .into(),
    ));
    let mut checked = 0;
    for (case, src) in &cases {
        let values = volume_values(src);
        let mut full = src.clone();
        for (v, _) in &values {
            full.push_str(&format!(
                "\nwrite {v} \"{case}_{v}.json\"\nwrite {v} \"{case}_{v}_pm/constant/polyMesh\" binary\nwrite {v} \"{case}_{v}_bm/system/blockMeshDict\"\n"
            ));
        }
        common::run_in(dir, case, &full);
        for (v, three_d) in &values {
            let summary: Value = serde_json::from_slice(
                &std::fs::read(dir.join(format!("{case}_{v}.json"))).expect("summary"),
            )
            .expect("json");
            // a network of 3D blocks reads like a 2D one; its summary counts faces
            let three_d = &(*three_d || summary["boundary"][0].get("faces").is_some());
            let pm = dir.join(format!("{case}_{v}_pm"));
            let bm = dir.join(format!("{case}_{v}_bm"));
            check_case(
                &format!("{case} {v} polyMesh"),
                &foam("check", &pm),
                &summary,
                *three_d,
            );
            let r = foam("blockmesh", &bm);
            check_case(&format!("{case} {v} blockMeshDict"), &r, &summary, *three_d);
            let cmp = common::py(
                "foam_case.py",
                &[
                    "compare",
                    pm.to_str().unwrap_or(""),
                    bm.to_str().unwrap_or(""),
                ],
            );
            // blockMesh fills sub-block interiors itself: equal to blk's
            // nodes where the sides are straight and uniform, close elsewhere
            let dev = cmp["max_dev"].as_f64().unwrap_or(f64::INFINITY);
            assert!(dev < 2e-2, "{case} {v}: blockMesh points off by {dev}");
            eprintln!(
                "{case} {v}: {} cells, one region; blockMesh vs blk points: max {dev:.1e} (relative), {} of {} within 1e-9",
                summary["elements"], cmp["matched_1e-9"], cmp["points_b"]
            );
            checked += 1;
        }
    }
    // channel, sized, counts, replica, fig15, fig16, bend3d (two) and the three above
    assert!(checked >= 11, "only {checked} volume results found");
}

/// Straight, uniform sub-blocks: blockMesh reproduces blk's nodes exactly.
#[test]
fn block_mesh_points_equal_blk_nodes_on_straight_uniform_networks() {
    if skip() {
        return;
    }
    let dir_tmp = scratch("exact");
    let dir = dir_tmp.path();
    common::run_in(
        dir,
        "tj",
        "block A = quad((0, 0), (1, 0), (1, 0.5), (0, 0.5)) divisions [8, 2, 8, 2]\n\
         block B = quad((0, 0.5), (1, 0.5), (1, 1.5), (0, 1.5)) divisions [8, 4, 4, 4]\n\
         refine B with pair_apart(n = [2, 2, 2, 2, 1, 1])\n\
         let W = network(A, B)\n\
         write W \"pm/constant/polyMesh\"\nwrite W \"bm/system/blockMeshDict\"\n\
         block H = box((0, 0, 0), (1, 1, 1))\nrefine H with pair3d(n = [4, 3, 3, 3, 4, 3, 4])\n\
         write H \"hpm/constant/polyMesh\"\nwrite H \"hbm/system/blockMeshDict\"\n",
    );
    for (a, b, points) in [("pm", "bm", 106), ("hpm", "hbm", 0)] {
        let r = foam("blockmesh", &dir.join(b));
        assert_eq!(r["regions"], 1, "{b}: {r}");
        let cmp = common::py(
            "foam_case.py",
            &[
                "compare",
                dir.join(a).to_str().unwrap_or(""),
                dir.join(b).to_str().unwrap_or(""),
            ],
        );
        assert_eq!(cmp["points_a"], cmp["points_b"], "{cmp}");
        if points > 0 {
            assert_eq!(
                cmp["points_b"], points,
                "the issue's T-junction: 53 × 2 nodes"
            );
        }
        assert_eq!(cmp["matched_1e-9"], cmp["points_b"], "{b}: {cmp}");
    }
}

/// T = 1 on the wall, 0 on the top: the exact solution is linear in y, so
/// a connected mesh gets it to discretisation error (the disconnected
/// blockMeshDict of old gave 0.48).
#[test]
fn laplacian_foam_on_the_channel_through_every_route() {
    if skip() {
        return;
    }
    let dir_tmp = scratch("laplace");
    let dir = dir_tmp.path();
    let src =
        std::fs::read_to_string(Path::new(ROOT).join("scripts/channel.blk")).expect("channel");
    let extra = "\nlet E = extrude(channel, layers = 1, height = 0.3, back = \"frontAndBack\", front = \"frontAndBack\")\n\
                 write E \"channel3d.msh\"\n";
    common::run_in(dir, "channel", &(src + extra));
    let args = [
        "--hot", "wall", "--cold", "top", "--axis", "y", "--lo", "0", "--hi", "3",
    ];
    let mut errors = Vec::new();
    for case in ["case", "case_bm"] {
        let c = dir.join(case);
        if case == "case_bm" {
            let r = foam("blockmesh", &c);
            assert_eq!(r["regions"], 1, "{r}");
        }
        let mut a = vec!["laplace", c.to_str().unwrap_or("")];
        a.extend_from_slice(&args);
        let r = common::py("foam_case.py", &a);
        assert_eq!(r["converged"], true, "{case}: {r}");
        let e = r["max_error"].as_f64().unwrap_or(f64::INFINITY);
        assert!(e < 5e-3, "{case}: max error {e} ({r})");
        errors.push(e);
    }
    // .msh -> gmshToFoam: the named groups become the patches
    let gm = dir.join("gmsh_case");
    std::fs::create_dir_all(gm.join("system")).expect("case dir");
    std::fs::write(
        gm.join("system/controlDict"),
        "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n\
         application laplacianFoam;\nstartTime 0;\nendTime 1;\ndeltaT 1;\nwriteInterval 1;\n",
    )
    .expect("controlDict");
    let out = Command::new("bash")
        .arg("-c")
        .arg(". scripts/ci/openfoam-env.sh; gmshToFoam -case \"$1\" \"$2\" > \"$1/log.gmshToFoam\" 2>&1 || { cat \"$1/log.gmshToFoam\"; exit 1; }")
        .arg("bash")
        .arg(&gm)
        .arg(dir.join("channel3d.msh"))
        .current_dir(ROOT)
        .output()
        .expect("gmshToFoam");
    assert!(
        out.status.success(),
        "gmshToFoam failed:\n{}",
        String::from_utf8_lossy(&out.stdout)
    );
    let r = foam("check", &gm);
    assert_eq!(r["regions"], 1, "{r}");
    let patches = r["patches"].as_object().expect("patches");
    for name in ["wall", "top", "inlet", "outlet", "frontAndBack"] {
        assert!(patches.contains_key(name), "gmshToFoam lost {name}: {r}");
    }
    let mut a = vec!["laplace", gm.to_str().unwrap_or("")];
    a.extend_from_slice(&args);
    let r = common::py("foam_case.py", &a);
    let e = r["max_error"].as_f64().unwrap_or(f64::INFINITY);
    assert!(e < 5e-3, "gmshToFoam: max error {e} ({r})");
    errors.push(e);
    eprintln!(
        "channel laplacianFoam max error: polyMesh {:.2e}, blockMeshDict {:.2e}, gmshToFoam {:.2e}",
        errors[0], errors[1], errors[2]
    );
}

/// scikit-fem on k × [4, 3, 1, 4, 3, 3] (k = 1, 2, 4, 8) with u = exact on
/// the boundary group "wall" (all four edges, applied by name): L2 error
/// falls at second order.
#[test]
fn scikit_fem_converges_at_second_order_on_a_pair_family() {
    if skip() {
        return;
    }
    let dir_tmp = scratch("fem");
    let dir = dir_tmp.path();
    let mut files = Vec::new();
    let mut src = String::new();
    for k in [1, 2, 4, 8] {
        let n: Vec<String> = [4, 3, 1, 4, 3, 3]
            .iter()
            .map(|x| (x * k).to_string())
            .collect();
        src.push_str(&format!(
            "block B{k} = quad((0, 0), (1, 0), (1, 1), (0, 1))\nrefine B{k} with pair(n = [{}])\n",
            n.join(", ")
        ));
        for e in 0..4 {
            src.push_str(&format!("edge B{k}[{e}] named \"wall\"\n"));
        }
        src.push_str(&format!("write B{k} \"pair{k}.msh\"\n"));
        files.push(dir.join(format!("pair{k}.msh")));
    }
    common::run_in(dir, "family", &src);
    let mut args = vec!["--dirichlet", "wall"];
    args.extend(files.iter().map(|f| f.to_str().unwrap_or("")));
    let r = common::py("fem_convergence.py", &args);
    let rates: Vec<f64> = r["rates"]
        .as_array()
        .expect("rates")
        .iter()
        .filter_map(Value::as_f64)
        .collect();
    assert_eq!(rates.len(), 3, "{r}");
    assert!(
        rates.iter().all(|&x| x > 1.8 && x < 2.3),
        "L2 rates {rates:?}"
    );
    eprintln!("scikit-fem L2 rates on the pair family: {rates:?}");
}

/// A periodic channel: inlet and outlet as one cyclic pair (a template in
/// between, so the faces are matched across different blocks), through
/// both routes; laplacianFoam still finds the linear profile.
#[test]
fn cyclic_pair_through_polymesh_and_block_mesh_dict() {
    if skip() {
        return;
    }
    let dir_tmp = scratch("cyclic");
    let dir = dir_tmp.path();
    common::run_in(
        dir,
        "cyclic",
        "block A = quad((0, 0), (2, 0), (2, 1), (0, 1)) divisions [8, 4, 8, 4]\n\
         block B = quad((2, 0), (4, 0), (4, 1), (2, 1)) divisions [8, 4, 4, 4]\n\
         refine B with pair_apart(n = [2, 2, 2, 2, 1, 1])\n\
         edge A[3] named \"inlet\" type cyclic(\"outlet\")\nedge B[1] named \"outlet\"\n\
         edge A[0] named \"wall\" type wall\nedge B[0] named \"wall\"\n\
         edge A[2] named \"top\"\nedge B[2] named \"top\"\n\
         let W = network(A, B)\n\
         write W \"pm/constant/polyMesh\" binary\nwrite W \"bm/system/blockMeshDict\"\n",
    );
    for case in ["pm", "bm"] {
        let c = dir.join(case);
        let r = foam(if case == "bm" { "blockmesh" } else { "check" }, &c);
        assert_eq!(r["regions"], 1, "{case}: {r}");
        assert_eq!(r["mesh_ok"], true, "{case}: {r}");
        assert_eq!(r["patches"]["inlet"]["type"], "cyclic", "{case}: {r}");
        assert_eq!(r["patches"]["outlet"]["faces"], 4, "{case}: {r}");
        let l = common::py(
            "foam_case.py",
            &[
                "laplace",
                c.to_str().unwrap_or(""),
                "--hot",
                "wall",
                "--cold",
                "top",
                "--axis",
                "y",
                "--lo",
                "0",
                "--hi",
                "1",
            ],
        );
        let e = l["max_error"].as_f64().unwrap_or(f64::INFINITY);
        assert!(e < 1e-2, "{case}: cyclic channel error {e}: {l}");
    }
}

/// A 3D network of four blocks, three of them with their local axes turned
/// (one a cyclic turn, two a half turn about z), the right-hand pair graded
/// along x (edges running both ways, shared gradings given once): T = 1 at x = 0 and 0 at x = 2 is linear in x,
/// so laplacianFoam gets it to round-off on the one connected mesh, through
/// blk's polyMesh and through blockMesh.
#[test]
fn laplacian_foam_on_a_3d_network_of_turned_blocks() {
    if skip() {
        return;
    }
    let dir_tmp = scratch("network3d");
    let dir = dir_tmp.path();
    common::run_in(
        dir,
        "net",
        "block BL = box((0, 0, 0), (1, 1, 1)) divisions [4, 3, 2]\n\
         block TL = hex((0, 0, 1), (0, 0, 2), (1, 0, 2), (1, 0, 1), (0, 1, 1), (0, 1, 2), (1, 1, 2), (1, 1, 1))\n\
         block BR = hex((2, 1, 0), (1, 1, 0), (1, 0, 0), (2, 0, 0), (2, 1, 1), (1, 1, 1), (1, 0, 1), (2, 0, 1)) divisions [5, 3, 2]\n\
         block TR = hex((2, 1, 1), (1, 1, 1), (1, 0, 1), (2, 0, 1), (2, 1, 2), (1, 1, 2), (1, 0, 2), (2, 0, 2))\n\
         edge BR[0] = graded(2)\nedge BR[2] = graded(0.5)\nedge BR[4] = graded(2)\nedge BR[6] = graded(0.5)\n\
         edge TR[4] = graded(2)\nedge TR[6] = graded(0.5)\n\
         face BL[0] named \"hot\"\nface TL[2] named \"hot\"\n\
         face BR[0] named \"cold\"\nface TR[0] named \"cold\"\n\
         let W = network(BL, TL, BR, TR, size = 0.25)\n\
         write W \"pm/constant/polyMesh\"\nwrite W \"bm/system/blockMeshDict\"\nwrite W \"w.json\"\n",
    );
    let summary: Value =
        serde_json::from_slice(&std::fs::read(dir.join("w.json")).expect("summary")).expect("json");
    let r = foam("blockmesh", &dir.join("bm"));
    check_case("network3d blockMeshDict", &r, &summary, true);
    let mut errors = Vec::new();
    for case in ["pm", "bm"] {
        let c = dir.join(case);
        check_case(
            &format!("network3d {case}"),
            &foam("check", &c),
            &summary,
            true,
        );
        let r = common::py(
            "foam_case.py",
            &[
                "laplace",
                c.to_str().unwrap_or(""),
                "--hot",
                "hot",
                "--cold",
                "cold",
                "--axis",
                "x",
                "--lo",
                "0",
                "--hi",
                "2",
            ],
        );
        assert_eq!(r["converged"], true, "{case}: {r}");
        let e = r["max_error"].as_f64().unwrap_or(f64::INFINITY);
        assert!(e < 1e-6, "{case}: max error {e} ({r})");
        errors.push(e);
    }
    eprintln!(
        "3D network laplacianFoam max error: polyMesh {:.1e}, blockMeshDict {:.1e}",
        errors[0], errors[1]
    );
}
