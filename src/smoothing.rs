//! Fine-level iso-parametric smoothing: each interior node moves to the
//! mean over its incident cells of the parallelogram completion
//! m1 + m2 − c from the cell's other three corners. Used to check the
//! exactness property of docs/design.md §4.5 on written meshes.

use crate::mesh::Mesh;
use glam::DVec2;

/// The smoothing target of every interior node (None on the boundary or
/// for unused nodes).
pub fn smoothing_targets(
    nodes: &[DVec2],
    cells: &[[u32; 4]],
    boundary: &[bool],
) -> Vec<Option<DVec2>> {
    let mut sum = vec![DVec2::ZERO; nodes.len()];
    let mut count = vec![0u32; nodes.len()];
    for c in cells {
        for k in 0..4 {
            let v = c[k] as usize;
            let m1 = nodes[c[(k + 1) % 4] as usize];
            let m2 = nodes[c[(k + 3) % 4] as usize];
            let opp = nodes[c[(k + 2) % 4] as usize];
            sum[v] += m1 + m2 - opp;
            count[v] += 1;
        }
    }
    (0..nodes.len())
        .map(|i| {
            if boundary[i] || count[i] == 0 {
                None
            } else {
                Some(sum[i] / count[i] as f64)
            }
        })
        .collect()
}

/// Largest distance an interior node would move under one smoothing sweep.
pub fn max_smoothing_move(mesh: &Mesh) -> f64 {
    let b = mesh.boundary_flags();
    smoothing_targets(&mesh.nodes, &mesh.cells, &b)
        .iter()
        .zip(&mesh.nodes)
        .filter_map(|(t, p)| t.map(|t| (t - *p).length()))
        .fold(0.0, f64::max)
}
