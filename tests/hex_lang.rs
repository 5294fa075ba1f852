//! The 3D language forms end to end: scripts → written hex files. The
//! exactness check reads the written ASCII VTK back (no internal data):
//! boundary nodes are those on hex faces used once, and every other node
//! must be a fixed point of 3D iso-parametric smoothing to 1e-12 × mean
//! edge length.

mod common;

use blkmesh::eval::Session;
use glam::DVec3;
use std::collections::HashMap;
use tempfile::TempDir;

fn session(tag: &str) -> (Session, TempDir) {
    common::session(&format!("hex-lang-{tag}"))
}

fn read_vtk(path: &std::path::Path) -> (Vec<DVec3>, Vec<[usize; 8]>) {
    let (pts, cells) = common::read_vtk_hexes(path);
    (pts, cells.iter().map(|c| c.map(|x| x as usize)).collect())
}

/// Largest 3D smoothing move over interior nodes, relative to the mean edge.
fn smoothing_move(pts: &[DVec3], cells: &[[usize; 8]]) -> f64 {
    const S: [f64; 8] = [1.0, -1.0, 1.0, -1.0, -1.0, 1.0, -1.0, 1.0];
    const FACES: [[usize; 4]; 6] = [
        [0, 1, 2, 3],
        [4, 5, 6, 7],
        [0, 1, 5, 4],
        [3, 2, 6, 7],
        [0, 3, 7, 4],
        [1, 2, 6, 5],
    ];
    let mut faces: HashMap<[usize; 4], u32> = HashMap::new();
    for c in cells {
        for f in FACES {
            let mut k = f.map(|i| c[i]);
            k.sort_unstable();
            *faces.entry(k).or_default() += 1;
        }
    }
    let mut boundary = vec![false; pts.len()];
    for (k, n) in &faces {
        if *n == 1 {
            for &i in k {
                boundary[i] = true;
            }
        }
    }
    let mut sum = vec![DVec3::ZERO; pts.len()];
    let mut cnt = vec![0.0; pts.len()];
    let mut edge = 0.0;
    for c in cells {
        // prediction of corner i from the other seven: the stu coefficient vanishes
        let d: DVec3 = (0..8).map(|j| S[j] * pts[c[j]]).sum();
        for i in 0..8 {
            sum[c[i]] += pts[c[i]] - S[i] * d;
            cnt[c[i]] += 1.0;
        }
        edge += (pts[c[1]] - pts[c[0]]).length()
            + (pts[c[3]] - pts[c[0]]).length()
            + (pts[c[4]] - pts[c[0]]).length();
    }
    let h = edge / (3 * cells.len()) as f64;
    (0..pts.len())
        .filter(|&i| !boundary[i] && cnt[i] > 0.0)
        .map(|i| (sum[i] / cnt[i] - pts[i]).length())
        .fold(0.0, f64::max)
        / h
}

#[test]
fn written_hex_meshes_are_fixed_points_of_3d_smoothing() {
    let (mut s, dir) = session("exact");
    let d = s.run_source(
        "block H = box((0, 0, 0), (2, 1, 1.5))\n\
         refine H with pair3d(n = [2, 3, 4, 5, 6, 7, 3])\n\
         write H \"h.vtk\"\n\
         block S = hex((0, 0, 0), (2, 0.1, -0.1), (2.2, 1.5, 0.2), (-0.1, 1.2, 0), (0.1, -0.2, 1), (1.9, 0, 1.3), (2.1, 1.4, 1.1), (0.2, 1.1, 0.9)) divisions [5, 4, 3]\n\
         write S \"s.vtk\"\n\
         block K = box((0, 0, 0), (2, 2, 2))\n\
         refine K with pair3d(n = [3, 2, 2, 2, 3, 2, 3], pattern = 8)\n\
         write K \"k.vtk\"\n\
         block B = quad((0, 0), (1, 0), (1, 1), (0, 1))\n\
         refine B with pair(n = [4, 3, 1, 4, 3, 3])\n\
         let E = extrude(B, layers = 3, height = 0.5, ratio = 2)\n\
         write E \"e.vtk\"\n",
    );
    assert!(d.is_empty(), "{d:?}");
    for (f, cells) in [
        ("h.vtk", 771),
        ("s.vtk", 60),
        ("k.vtk", 1184),
        ("e.vtk", 231),
    ] {
        let (p, c) = read_vtk(&dir.path().join(f));
        assert_eq!(c.len(), cells, "{f}");
        let mv = smoothing_move(&p, &c);
        println!(
            "{f}: {} hexes, {} nodes, max 3D smoothing move / mean edge = {mv:e}",
            c.len(),
            p.len()
        );
        assert!(mv < 1e-12, "{f}: {mv}");
    }
}

#[test]
fn members_and_print() {
    let (mut s, _dir) = session("members");
    let d = s.run_source(
        "block H = box((0, 0, 0), (1, 1, 1))\n\
         refine H with pair3d(n = [4, 3, 3, 3, 4, 3, 4])\n\
         print H.N\n print H.N8\n print H.elements\n print H.sub_blocks\n print H.bt.z\n\
         constrain H.N0 == H.N2 + 4\n\
         constrain H.min_scaled_jacobian > 0.4\n\
         let p = (1, 2, 3)\n print p.z\n",
    );
    assert!(d.is_empty(), "{d:?}");
    let out = s.take_output();
    assert!(
        out.contains("[11, 7, 7, 11, 7, 7, 7, 7, 10, 6, 6, 6]"),
        "{out}"
    );
    assert!(out.contains("\n10\n426\n14\n"), "{out}");
    assert!(out.trim_end().ends_with('3'), "{out}");
}

#[test]
fn choose_meets_the_divisions() {
    let (mut s, _dir) = session("choose");
    let d = s.run_source(
        "block G = box((0, 0, 0), (1, 1, 1)) divisions [11, 7, 7, 11, 7, 7, 7, 7, 10, 6, 6, 6]\n\
         refine G with pair3d(choose = max_min_jacobian)\n\
         print G.N\n print G.n\n",
    );
    assert!(d.is_empty(), "{d:?}");
    let out = s.take_output();
    assert!(
        out.starts_with("[11, 7, 7, 11, 7, 7, 7, 7, 10, 6, 6, 6]\n"),
        "{out}"
    );
}

fn errors(src: &str) -> String {
    let (mut s, _dir) = session("err");
    let d = s.run_source(src);
    assert!(!d.is_empty(), "expected a diagnostic for {src}");
    d.iter()
        .map(|x| format!("{x:?}"))
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn user_errors_are_diagnostics() {
    let e = errors("block G = box((0, 0, 0), (1, 1, 1)) divisions [11, 7, 7, 11, 7, 7, 7, 7, 11, 6, 6, 6]\nrefine G with pair3d(choose = max_min_jacobian)\n");
    assert!(
        e.contains("cut sum") && e.contains("nearest feasible"),
        "{e}"
    );
    let e = errors("block G = box((0, 0, 0), (1, 1, 1))\nrefine G with pair3d(n = [1, 2, 3])\n");
    assert!(e.contains("7 radial numbers"), "{e}");
    let e = errors(
        "block G = box((0, 0, 0), (1, 1, 1))\nrefine G with pair3d(n = [1, 1, 1, 1, 1, 1, 1])\n",
    );
    assert!(e.contains("too small"), "{e}");
    let e = errors("block G = box((0, 0, 0), (1, 1, 1)) divisions [3, 4]\n");
    assert!(e.contains("3 divisions"), "{e}");
    let e = errors("block G = box((0, 0, 0), (1, 0, 1))\n");
    assert!(e.contains("volume"), "{e}");
    let e = errors("block G = hex((0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1), (0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)) divisions [2, 2, 2]\n");
    assert!(e.contains("inverted"), "{e}");
    let e = errors("block G = box((0, 0, 0), (1, 1, 1)) divisions [2, 2, 2]\nrefine G with pair3d(choose = best)\n");
    assert!(e.contains("objective"), "{e}");
    let e = errors("block G = box((0, 0, 0), (1, 1, 1)) divisions [11, 7, 7, 11, 7, 7, 7, 7, 10, 6, 6, 6]\nwrite G \"g.vtu\"\n");
    assert!(e.contains("equal divisions"), "{e}");
}

#[test]
fn graded_edges_are_meshed_and_not_a_fixed_point() {
    let (mut s, dir) = session("graded");
    let d = s.run_source(
        "block H = box((0, 0, 0), (1, 1, 1))\n\
         edge H[0] = graded(3)\n\
         edge H[8] = nodes([0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 1])\n\
         refine H with pair3d(n = [4, 3, 3, 3, 4, 3, 4])\n\
         constrain H.min_scaled_jacobian > 0\n\
         write H \"g.vtk\"\n",
    );
    assert!(d.is_empty(), "{d:?}");
    let (p, c) = read_vtk(&dir.path().join("g.vtk"));
    // the explicit z nodes of edge 8 (x = y = 0) are in the mesh
    for z in [0.05, 0.1, 0.2] {
        assert!(
            p.iter()
                .any(|q| q.x.abs() < 1e-14 && q.y.abs() < 1e-14 && (q.z - z).abs() < 1e-14),
            "z = {z}"
        );
    }
    let mv = smoothing_move(&p, &c);
    println!("graded pair3d: smoothing move / mean edge = {mv:e}");
    assert!(mv > 1e-6);
    let e = errors(
        "block H = box((0, 0, 0), (1, 1, 1)) divisions [2, 2, 2]\nedge H[0] = arc((0.5, 0.2))\n",
    );
    // 3D arcs take a 3D through-point (tests/hex_arcs.rs)
    assert!(e.contains("3D points"), "{e}");
}

#[test]
fn networks_extrude() {
    let (mut s, dir) = session("network");
    let mut src =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scripts/channel.blk"))
            .unwrap();
    src = src
        .lines()
        .filter(|l| !l.starts_with("write") && !l.starts_with("print"))
        .collect::<Vec<_>>()
        .join("\n");
    src.push_str("\nlet E = extrude(network(W0, W1, W2, W3, T0, T1, T2, T3, F0, F1, F2, F3), layers = 3, height = 0.6)\nprint E.elements\nwrite E \"e.vtk\"\n");
    let d = s.run_source(&src);
    assert!(d.is_empty(), "{d:?}");
    let (p, c) = read_vtk(&dir.path().join("e.vtk"));
    let out = s.take_output();
    assert_eq!(
        // the printed count (the line before `wrote e.vtk …`)
        out.lines()
            .find_map(|l| l.trim().parse::<usize>().ok())
            .unwrap(),
        c.len()
    );
    assert!(smoothing_move(&p, &c) < 1e-12);
    println!(
        "extruded channel network: {} hexes, {} nodes",
        c.len(),
        p.len()
    );
}

#[test]
fn repl_echoes_3d_blocks() {
    use std::io::Write;
    use std::process::Stdio;
    let dir = common::scratch("hex-lang-repl");
    let mut child = common::blk()
        .args(["repl", "--out", dir.path().to_str().unwrap()])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(b"block H = box((0,0,0),(1,1,1))\nrefine H with pair3d(n = [2,2,2,2,2,2,2])\nH\nH.N0\nlet p = (1, 2, 3)\n")
        .unwrap();
    let out = child.wait_with_output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        text.contains("block H (pair3d): 14 sub-blocks, 88 hexes"),
        "{text}"
    );
    assert!(text.contains("\n6\n"), "{text}");
    assert!(text.contains("p = (1, 2, 3)"), "{text}");
}
