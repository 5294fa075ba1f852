//! The exactness property (docs/design.md §4.5): for straight-sided blocks with
//! uniform edges, every interior node of the mesh is a fixed point of
//! iso-parametric smoothing — checked on the mesh as written (VTK read back),
//! and shown to fail on a graded block (so the check can fail).

mod common;
use common::read_vtk;

/// Boundary nodes = nodes on an edge used by exactly one cell.
fn boundary(nodes: usize, cells: &[[u32; 4]]) -> Vec<bool> {
    let mut count = std::collections::HashMap::new();
    for c in cells {
        for k in 0..4 {
            let (a, b) = (c[k].min(c[(k + 1) % 4]), c[k].max(c[(k + 1) % 4]));
            *count.entry((a, b)).or_insert(0) += 1;
        }
    }
    let mut out = vec![false; nodes];
    for ((a, b), n) in count {
        assert!(n <= 2, "edge shared by {n} cells: not conformal");
        if n == 1 {
            out[a as usize] = true;
            out[b as usize] = true;
        }
    }
    out
}

/// Largest smoothing move relative to the mean edge length.
fn relative_smoothing_move(script: &str) -> f64 {
    let (mut s, dir) = common::session("exact");
    let diags = s.run_source(&format!("{script}\nwrite B \"b.vtk\"\n"));
    assert!(diags.is_empty(), "{diags:?}");
    let (nodes, cells) = read_vtk(&dir.path().join("b.vtk"));
    let b = boundary(nodes.len(), &cells);
    let targets = blkmesh::smoothing::smoothing_targets(&nodes, &cells, &b);
    let mut mean = 0.0;
    for c in &cells {
        for k in 0..4 {
            mean += (nodes[c[k] as usize] - nodes[c[(k + 1) % 4] as usize]).length();
        }
    }
    mean /= (4 * cells.len()) as f64;
    let moved = targets
        .iter()
        .zip(&nodes)
        .filter_map(|(t, p)| t.map(|t| (t - *p).length()))
        .fold(0.0, f64::max);
    moved / mean
}

const SHAPES: &[&str] = &[
    "quad((0, 0), (1, 0), (1, 1), (0, 1))",
    "quad((0, 0), (2, 0.2), (1.8, 1.6), (0.1, 1.1))",
    "quad((-1, -0.5), (3, 0), (2.5, 2), (-0.5, 1.5))",
];

const PAIRS: &[&str] = &[
    "[4, 3, 1, 4, 3, 3]",
    "[4, 3, 4, 1, 3, 3]",
    "[1, 1, 1, 1, 1, 1]",
    "[1, 1, 1, 1, 3, 3]",
    "[3, 4, 3, 4, 4, 4]",
    "[2, 5, 2, 3, 6, 1]",
];

#[test]
fn pair_meshes_are_smoothing_fixed_points() {
    for shape in SHAPES {
        for n in PAIRS {
            for corner in 0..4 {
                let script =
                    format!("block B = {shape}\nrefine B with pair(n = {n}, corner = {corner})");
                let r = relative_smoothing_move(&script);
                assert!(
                    r < 1e-12,
                    "{script}: smoothing moves a node by {r:e} × mean edge"
                );
            }
        }
    }
}

#[test]
fn plain_block_is_a_fixed_point() {
    let r = relative_smoothing_move(
        "block B = quad((0, 0), (2, 0.2), (1.8, 1.6), (0.1, 1.1)) divisions [7, 5, 7, 5]",
    );
    assert!(r < 1e-12, "{r:e}");
}

#[test]
fn graded_block_is_not_a_fixed_point() {
    let r = relative_smoothing_move(
        "block B = quad((0, 0), (1, 0), (1, 1), (0, 1))\nedge B[0] = graded(3)\nrefine B with pair(n = [4, 3, 1, 4, 3, 3])",
    );
    assert!(
        r > 1e-3,
        "a graded block should not be a fixed point, moved {r:e}"
    );
}
