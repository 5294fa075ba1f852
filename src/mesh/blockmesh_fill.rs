//! blockMesh's interpolation of a structured hex block from its 12 edges
//! (`network(…, fill = "blockmesh")`, docs/import.md): the fill an imported
//! dict needs for blockMesh's points where the block's edges are curved
//! differently or its parallel edges graded differently, cases in which
//! blk's transfinite fill (faces by Coons, then the interior) gives another
//! valid mesh.
//!
//! Every node (i, j, k) is a weighted mean over the 12 edges: for each
//! direction, the four parallel edges' points at the node's index, weighted
//! by how near the node is to each edge as measured by the *other* edges'
//! node parameters; the straight chord points give the base and the curved
//! edges' deviations from their chords are added with the same weights.
//! On a block face the weights of the edges off the face vanish, so a face
//! shared by two blocks gets the same points from either.

use glam::DVec3;

/// The fill of a 3D network's structured (unrefined) blocks.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum HexFill {
    /// Faces by Coons patches, then the interior transfinitely.
    #[default]
    Transfinite,
    /// blockMesh's edge-weighted interpolation ([`fill`]).
    BlockMesh,
}

/// blockMesh's edge numbering: x edges 0-1, 3-2, 7-6, 4-5; y edges 0-3,
/// 1-2, 5-6, 4-7; z edges 0-4, 1-5, 2-6, 3-7 (corners in blockMesh's =
/// VTK's hex order), each run from its first corner.
pub const BLOCKMESH_EDGES: [(usize, usize); 12] = [
    (0, 1),
    (3, 2),
    (7, 6),
    (4, 5),
    (0, 3),
    (1, 2),
    (5, 6),
    (4, 7),
    (0, 4),
    (1, 5),
    (2, 6),
    (3, 7),
];

/// The nodes of a block with `dims` cells from its corners and, per
/// blockMesh edge, its nodes and their parameters (fractions 0..1 of the
/// edge's parameter, the grading's λ). Nodes in (k, j, i) order, i fastest.
pub fn fill(
    corners: &[DVec3; 8],
    dims: [usize; 3],
    points: &[Vec<DVec3>; 12],
    weights: &[Vec<f64>; 12],
) -> Vec<DVec3> {
    use rayon::prelude::*;
    let [ni, nj, nk] = dims;
    let plane = (ni + 1) * (nj + 1);
    let mut out = vec![DVec3::ZERO; plane * (nk + 1)];
    let c = corners;
    // the k-planes on the worker threads: every point on its own, so the
    // same bits in any order
    out.par_chunks_mut(plane)
        .enumerate()
        .for_each(|(k, layer)| {
            let mut at_point = 0;
            for j in 0..=nj {
                for i in 0..=ni {
                    let w = |e: usize| weights[e][[i, i, i, i, j, j, j, j, k, k, k, k][e]];
                    let at = |e: usize| points[e][[i, i, i, i, j, j, j, j, k, k, k, k][e]];
                    let (w0, w1, w2, w3) = (w(0), w(1), w(2), w(3));
                    let (w4, w5, w6, w7) = (w(4), w(5), w(6), w(7));
                    let (w8, w9, w10, w11) = (w(8), w(9), w(10), w(11));
                    let norm = |a: [f64; 4]| {
                        let s = a[0] + a[1] + a[2] + a[3];
                        a.map(|x| x / s)
                    };
                    let wx = norm([
                        (1.0 - w0) * (1.0 - w4) * (1.0 - w8) + w0 * (1.0 - w5) * (1.0 - w9),
                        (1.0 - w1) * w4 * (1.0 - w11) + w1 * w5 * (1.0 - w10),
                        (1.0 - w2) * w7 * w11 + w2 * w6 * w10,
                        (1.0 - w3) * (1.0 - w7) * w8 + w3 * (1.0 - w6) * w9,
                    ]);
                    let wy = norm([
                        (1.0 - w4) * (1.0 - w0) * (1.0 - w8) + w4 * (1.0 - w1) * (1.0 - w11),
                        (1.0 - w5) * w0 * (1.0 - w9) + w5 * w1 * (1.0 - w10),
                        (1.0 - w6) * w3 * w9 + w6 * w2 * w10,
                        (1.0 - w7) * (1.0 - w3) * w8 + w7 * (1.0 - w2) * w11,
                    ]);
                    let wz = norm([
                        (1.0 - w8) * (1.0 - w0) * (1.0 - w4) + w8 * (1.0 - w3) * (1.0 - w7),
                        (1.0 - w9) * w0 * (1.0 - w5) + w9 * w3 * (1.0 - w6),
                        (1.0 - w10) * w1 * w5 + w10 * w2 * w6,
                        (1.0 - w11) * (1.0 - w1) * w4 + w11 * (1.0 - w2) * w7,
                    ]);
                    let weight = [
                        wx[0], wx[1], wx[2], wx[3], wy[0], wy[1], wy[2], wy[3], wz[0], wz[1],
                        wz[2], wz[3],
                    ];
                    let mut base = DVec3::ZERO;
                    let mut correction = DVec3::ZERO;
                    for (e, &(a, b)) in BLOCKMESH_EDGES.iter().enumerate() {
                        let chord = c[a] + (c[b] - c[a]) * w(e);
                        base += weight[e] * chord;
                        correction += weight[e] * (at(e) - chord);
                    }
                    layer[at_point] = base / 3.0 + correction;
                    at_point += 1;
                }
            }
        });
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A straight block with graded parallel edges alike is the tensor
    /// grid of its edge parameters.
    #[test]
    fn a_straight_block_is_its_tensor_grid() {
        let c = [
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(2.0, 1.0, 0.0),
            DVec3::new(0.0, 1.0, 0.0),
            DVec3::new(0.0, 0.0, 3.0),
            DVec3::new(2.0, 0.0, 3.0),
            DVec3::new(2.0, 1.0, 3.0),
            DVec3::new(0.0, 1.0, 3.0),
        ];
        let tx = vec![0.0, 0.1, 0.4, 1.0];
        let ty = vec![0.0, 0.5, 1.0];
        let tz = vec![0.0, 0.3, 0.6, 0.8, 1.0];
        let mut w: [Vec<f64>; 12] = Default::default();
        let mut p: [Vec<DVec3>; 12] = Default::default();
        for (e, &(a, b)) in BLOCKMESH_EDGES.iter().enumerate() {
            w[e] = [&tx, &ty, &tz][e / 4].clone();
            p[e] = w[e].iter().map(|&t| c[a].lerp(c[b], t)).collect();
        }
        let pts = fill(&c, [3, 2, 4], &p, &w);
        let mut n = 0;
        for z in &tz {
            for y in &ty {
                for x in &tx {
                    let want = DVec3::new(2.0 * x, *y, 3.0 * z);
                    assert!((pts[n] - want).length() < 1e-14, "{n}");
                    n += 1;
                }
            }
        }
    }
}
