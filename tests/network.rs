//! Networks of blocks: one conformal mesh, chords carrying division
//! numbers, templates that change only their own block.

mod common;

use blkmesh::eval::Session;
use std::collections::HashMap;
use tempfile::TempDir;

/// Nodes and quads read back from the legacy VTK we write.
fn read_vtk(path: &std::path::Path) -> (Vec<(f64, f64)>, Vec<[usize; 4]>) {
    let (n, c) = common::read_vtk(path);
    (
        n.iter().map(|p| (p.x, p.y)).collect(),
        c.iter().map(|q| q.map(|x| x as usize)).collect(),
    )
}

/// Conformal: every edge in one or two cells, no duplicate node positions,
/// every cell counter-clockwise; returns the number of boundary edges.
fn check_conformal(nodes: &[(f64, f64)], cells: &[[usize; 4]]) -> usize {
    let mut count: HashMap<(usize, usize), u32> = HashMap::new();
    for c in cells {
        let area: f64 = (0..4)
            .map(|k| {
                let (a, b) = (nodes[c[k]], nodes[c[(k + 1) % 4]]);
                a.0 * b.1 - a.1 * b.0
            })
            .sum();
        assert!(area > 0.0, "cell {c:?} is not counter-clockwise");
        for k in 0..4 {
            let (a, b) = (c[k].min(c[(k + 1) % 4]), c[k].max(c[(k + 1) % 4]));
            *count.entry((a, b)).or_default() += 1;
        }
    }
    assert!(
        count.values().all(|&n| n <= 2),
        "an edge in more than two cells"
    );
    let mut keys: Vec<(i64, i64)> = nodes
        .iter()
        .map(|p| ((p.0 * 1e9).round() as i64, (p.1 * 1e9).round() as i64))
        .collect();
    keys.sort();
    let n = keys.len();
    keys.dedup();
    assert_eq!(n, keys.len(), "duplicate nodes: the blocks are not joined");
    count.values().filter(|&&n| n == 1).count()
}

fn run(script: &str) -> (Session, TempDir, Vec<blkmesh::diag::Diagnostic>) {
    let (mut s, dir) = common::session("net");
    let d = s.run_source(script);
    (s, dir, d)
}

#[test]
fn channel_is_one_conformal_mesh_with_local_refinement() {
    let src = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scripts/channel.blk"))
        .unwrap();
    let (mut s, dir, d) = run(&src);
    assert!(d.is_empty(), "{d:?}");
    let vtu = dir.path().join("channel.vtk");
    let d = s.run_source("write channel \"channel.vtk\"");
    assert!(d.is_empty(), "{d:?}");
    let (nodes, cells) = read_vtk(&vtu);
    let boundary_edges = check_conformal(&nodes, &cells);
    // outer boundary: 4 columns × (16 wall + 8 top) + 2 sides × (4 + 8 + 5)
    assert_eq!(boundary_edges, 4 * (16 + 8) + 2 * (4 + 8 + 5));
    // blocks outside the templates keep their division numbers
    let order = [
        "W0", "W1", "W2", "W3", "T0", "T1", "T2", "T3", "F0", "F1", "F2", "F3",
    ];
    for (b, n) in [
        ("W1", [16, 4, 16, 4]),
        ("W3", [16, 4, 16, 4]),
        ("F1", [8, 5, 8, 5]),
        ("F3", [8, 5, 8, 5]),
    ] {
        let i = order.iter().position(|x| *x == b).unwrap();
        let d = s.run_source(&format!("constrain channel.N[{i}] == {n:?}"));
        assert!(d.is_empty(), "{b}: {d:?}");
    }
}

#[test]
fn shared_edges_are_meshed_once_and_match_both_sides() {
    let (_, dir, d) = run(
        "block A = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [4, 11, 4, 11]\n\
         block B = quad((1, 0), (2, 0), (2, 1), (1, 1))\n\
         edge B[0] = graded(2)\n\
         block C = quad((2, 0), (3, 0), (3, 1.2), (2, 1)) divisions [12, 6, 7, 11]\n\
         refine C with pair(choose = max_min_angle)\n\
         block D = quad((1, 1), (2, 1), (2, 2), (1, 2)) divisions [5, 4, 5, 4]\n\
         let W = network(A, B, C, D)\n\
         write W \"w.vtk\"\nwrite W \"w.json\"",
    );
    assert!(d.is_empty(), "{d:?}");
    let (nodes, cells) = read_vtk(&dir.path().join("w.vtk"));
    check_conformal(&nodes, &cells);
    assert_eq!(cells.len(), 44 + 55 + 62 + 20);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("w.json")).unwrap()).unwrap();
    assert_eq!(json["template"], "network");
    assert_eq!(json["singular"].as_array().unwrap().len(), 2);
}

#[test]
fn a_shared_edge_given_alike_from_both_sides_is_one_mesh() {
    let pair = |b3: &str| {
        let (_, dir, d) = run(&format!(
            "block A = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [4, 6, 4, 6]\n\
             block B = quad((1, 0), (2, 0), (2, 1), (1, 1)) divisions [4, 6, 4, 6]\n\
             edge A[1] = spline([(1.1, 0.5)], first = 0.05)\n\
             {b3}\n\
             let W = network(A, B)\n\
             write W \"w.vtk\""
        ));
        (
            d,
            dir.path()
                .join("w.vtk")
                .exists()
                .then(|| read_vtk(&dir.path().join("w.vtk"))),
        )
    };
    // B walks the edge from (1, 1) to (1, 0): the same curve and sizes
    let (d, both) = pair("edge B[3] = spline([(1.1, 0.5)], last = 0.05)");
    assert!(d.is_empty(), "{d:?}");
    let (d, one) = pair("");
    assert!(d.is_empty(), "{d:?}");
    assert_eq!(both, one);
    // a different grading from the other side is the conflict
    let (d, none) = pair("edge B[3] = spline([(1.1, 0.5)], first = 0.05)");
    assert!(none.is_none());
    assert!(
        d.iter().any(|x| x.code == "blk::network-edge-mesh"),
        "{d:?}"
    );
}

#[test]
fn plain_networks_are_smoothing_fixed_points() {
    // a parallelogram grid: every block vertex is already where the
    // energy wants it, so the whole network is a fixed point
    let (mut s, _, d) = run(
        "block A = quad((0, 0), (1, 0.2), (1.3, 1.2), (0.3, 1)) divisions [4, 3, 4, 3]\n\
         block B = quad((1, 0.2), (2, 0.4), (2.3, 1.4), (1.3, 1.2)) divisions [4, 3, 4, 3]\n\
         block C = quad((0.3, 1), (1.3, 1.2), (1.6, 2.2), (0.6, 2)) divisions [4, 3, 4, 3]\n\
         block D = quad((1.3, 1.2), (2.3, 1.4), (2.6, 2.4), (1.6, 2.2)) divisions [4, 3, 4, 3]\n\
         let W = network(A, B, C, D)",
    );
    assert!(d.is_empty(), "{d:?}");
    let dir = common::scratch("net");
    s.options.out_dir = dir.path().to_path_buf();
    assert!(s.run_source("write W \"w.vtk\"").is_empty());
    let (nodes, cells) = read_vtk(&dir.path().join("w.vtk"));
    check_conformal(&nodes, &cells);
    // iso-parametric smoothing moves nothing (interior nodes only)
    let pts: Vec<blkmesh::DVec2> = nodes
        .iter()
        .map(|p| blkmesh::DVec2::new(p.0, p.1))
        .collect();
    let cells32: Vec<[u32; 4]> = cells.iter().map(|c| c.map(|x| x as u32)).collect();
    let mut count: HashMap<(u32, u32), u32> = HashMap::new();
    for c in &cells32 {
        for k in 0..4 {
            *count
                .entry((c[k].min(c[(k + 1) % 4]), c[k].max(c[(k + 1) % 4])))
                .or_default() += 1;
        }
    }
    let mut boundary = vec![false; pts.len()];
    for ((a, b), n) in count {
        if n == 1 {
            boundary[a as usize] = true;
            boundary[b as usize] = true;
        }
    }
    let t = blkmesh::smoothing::smoothing_targets(&pts, &cells32, &boundary);
    let moved = t
        .iter()
        .zip(&pts)
        .filter_map(|(t, p)| t.map(|t| (t - *p).length()))
        .fold(0.0, f64::max);
    assert!(moved < 1e-12, "moved {moved:e}");
}

#[test]
fn network_diagnostics_name_blocks_and_edges() {
    let cases = [
        (
            "chord_conflict",
            "blk::chord-conflict",
            vec!["A[1]", "C[1]", "B[3]"],
        ),
        ("unresolved", "blk::unresolved-divisions", vec!["B[0]"]),
        (
            "t_junction",
            "blk::non-matching-edge",
            vec!["block A", "block B"],
        ),
        ("overlap", "blk::overlap", vec!["A and B"]),
        ("gap", "blk::gap", vec!["of A", "of B"]),
    ];
    for (file, code, words) in cases {
        let src = std::fs::read_to_string(format!(
            "{}/scripts/errors/networks/{file}.blk",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap();
        let (_, _, d) = run(&src);
        assert_eq!(d.len(), 1, "{file}: {d:?}");
        assert_eq!(d[0].code, code, "{file}");
        for w in words {
            assert!(
                d[0].message.contains(w),
                "{file}: {:?} lacks {w}",
                d[0].message
            );
        }
        // every block involved is labelled
        assert!(d[0].labels.len() >= 2, "{file}: {:?}", d[0].labels);
    }
}

/// The same conformity check by a third-party reader: meshio reads the
/// channel's mesh; every interior edge is in exactly two quads, no two nodes
/// coincide. Needs `scripts/ci/install-deps.sh` (BLK_SKIP_READERS=1 skips).
#[test]
fn channel_is_conformal_as_read_by_meshio() {
    if std::env::var_os("BLK_SKIP_READERS").is_some() {
        eprintln!("!!! BLK_SKIP_READERS set: meshio conformity check SKIPPED");
        return;
    }
    let src = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scripts/channel.blk"))
        .unwrap();
    let (_, dir, d) = run(&src);
    assert!(d.is_empty(), "{d:?}");
    let script = r#"
import sys, collections
import meshio, numpy as np
m = meshio.read(sys.argv[1])
quads = np.concatenate([c.data for c in m.cells if c.type == "quad"])
count = collections.Counter()
for q in quads:
    for k in range(4):
        a, b = int(q[k]), int(q[(k + 1) % 4])
        count[(min(a, b), max(a, b))] += 1
assert max(count.values()) <= 2, "an edge in more than two cells"
boundary = sum(1 for v in count.values() if v == 1)
pts = np.round(m.points[:, :2] * 1e9).astype(np.int64)
assert len({tuple(p) for p in pts}) == len(pts), "duplicate nodes"
print(len(m.points), len(quads), boundary)
"#;
    let out = std::process::Command::new("python3")
        .arg("-c")
        .arg(script)
        .arg(dir.path().join("channel.vtu"))
        .output()
        .expect("python3 (run scripts/ci/install-deps.sh)");
    assert!(
        out.status.success(),
        "meshio check failed (run `bash scripts/ci/install-deps.sh`): {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Vec<usize> = String::from_utf8_lossy(&out.stdout)
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(v[2], 4 * (16 + 8) + 2 * (4 + 8 + 5), "boundary edges");
}

/// A size-driven grid of `nx × ny` blocks (rows 0.5, 1, 1.5 high, as in
/// scripts/sized.blk) with automatic transitions.
fn sized_grid(nx: usize, ny: usize) -> String {
    let mut s = String::from("let h = field(0.04 + 0.12 * y)\n");
    let mut y = vec![0.0];
    for j in 0..ny {
        y.push(y[j] + [0.5, 1.0, 1.5][j % 3]);
    }
    let mut names = vec![];
    for j in 0..ny {
        for i in 0..nx {
            let (x0, x1, y0, y1) = (i as f64, i as f64 + 1.0, y[j], y[j + 1]);
            s.push_str(&format!(
                "block B{i}_{j} = quad(({x0}, {y0}), ({x1}, {y0}), ({x1}, {y1}), ({x0}, {y1}))\n"
            ));
            names.push(format!("B{i}_{j}"));
        }
    }
    s.push_str(&format!(
        "let W = network({}, size = h, transitions = 1.6)\nlet e = W.elements\nwrite W \"w.vtk\"\n",
        names.join(", ")
    ));
    s
}

/// Size-driven networks with transitions are assigned (they used to run
/// out of search nodes after a minute) and the mesh is conformal.
#[test]
fn size_driven_grids_with_transitions_are_assigned() {
    for (nx, ny) in [(8, 3), (20, 20)] {
        let (s, dir, diags) = run(&sized_grid(nx, ny));
        assert!(diags.is_empty(), "{nx}x{ny}: {diags:?}");
        assert!(s.bound_number("e").unwrap_or(0.0) > 0.0);
        let (nodes, cells) = read_vtk(&dir.path().join("w.vtk"));
        check_conformal(&nodes, &cells);
    }
}
