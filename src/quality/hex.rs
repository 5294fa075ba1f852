//! Hex quality (minimum scaled Jacobian, OpenFOAM-style non-orthogonality
//! and skewness) and fine-level 3D iso-parametric smoothing, the exactness
//! check of docs/design.md §8.7: each interior node moves to the mean over its
//! incident hexes of the trilinear prediction from the other seven corners
//! (the position that makes the hex's stu coefficient vanish).

use crate::blocking::hex::SIGN3;
use crate::mesh::hex::HexMesh;
use glam::DVec3;

/// The three edge neighbours of each corner, ordered so that their triple
/// product is positive for a valid (right-handed) hex.
const CORNER_NEIGHBOURS: [[usize; 3]; 8] = [
    [1, 3, 4],
    [2, 0, 5],
    [3, 1, 6],
    [0, 2, 7],
    [7, 5, 0],
    [4, 6, 1],
    [5, 7, 2],
    [6, 4, 3],
];

/// For each corner and each of its `CORNER_NEIGHBOURS`: the hex edge
/// (index into `HEX_EDGES`) and whether it leaves the corner (+) or
/// arrives at it (−), so the twelve edge vectors and lengths are computed
/// once per hex instead of twice.
const CORNER_EDGES: [[(usize, bool); 3]; 8] = {
    let mut out = [[(0, true); 3]; 8];
    let mut i = 0;
    while i < 8 {
        let mut k = 0;
        while k < 3 {
            let nb = CORNER_NEIGHBOURS[i][k];
            let mut e = 0;
            while e < 12 {
                let (a, b) = crate::blocking::hex::HEX_EDGES[e];
                if a == i && b == nb {
                    out[i][k] = (e, true);
                } else if b == i && a == nb {
                    out[i][k] = (e, false);
                }
                e += 1;
            }
            k += 1;
        }
        i += 1;
    }
    out
};

/// Minimum over the 8 corners of the normalised corner Jacobian
/// det[e1 e2 e3] / (|e1||e2||e3|); 1 for a box, ≤ 0 for an inverted corner.
pub fn scaled_jacobian(x: &[DVec3; 8]) -> f64 {
    let edge = crate::blocking::hex::HEX_EDGES.map(|(a, b)| x[b] - x[a]);
    let len = edge.map(DVec3::length);
    // (negating an edge is exact: the same bits as x[nb] - x[i])
    let along = |(e, out): (usize, bool)| if out { edge[e] } else { -edge[e] };
    let mut min = f64::INFINITY;
    for ce in &CORNER_EDGES {
        let (e1, e2, e3) = (along(ce[0]), along(ce[1]), along(ce[2]));
        let l = len[ce[0].0] * len[ce[1].0] * len[ce[2].0];
        let j = if l > 0.0 {
            e1.cross(e2).dot(e3) / l
        } else {
            0.0
        };
        min = min.min(j);
    }
    min
}

pub fn corners(mesh: &HexMesh, c: &[u32; 8]) -> [DVec3; 8] {
    c.map(|i| mesh.nodes[i as usize])
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HexQuality {
    pub min_scaled_jacobian: f64,
    /// Largest angle (degrees) between the cell-centre join and the face
    /// normal over internal faces.
    pub max_non_orthogonality: f64,
    /// Largest |face centre − intersection of the centre join with the
    /// face| / |centre join| over internal faces.
    pub max_skewness: f64,
    /// Number of hexes with a non-positive scaled Jacobian.
    pub inverted: usize,
}

pub fn min_scaled_jacobian(mesh: &HexMesh) -> (f64, usize) {
    use rayon::prelude::*;
    // min and count do not depend on the order: chunks in parallel
    mesh.cells
        .par_chunks(QUALITY_CHUNK)
        .map(|chunk| {
            let mut min = f64::INFINITY;
            let mut bad = 0;
            for c in chunk {
                let j = scaled_jacobian(&corners(mesh, c));
                if j <= 0.0 {
                    bad += 1;
                }
                min = min.min(j);
            }
            (min, bad)
        })
        .reduce(|| (f64::INFINITY, 0), |a, b| (a.0.min(b.0), a.1 + b.1))
}

/// Cells per parallel task of the quality pass.
const QUALITY_CHUNK: usize = 1 << 14;

/// Faces of a VTK hex with outward orientation.
pub const OUTWARD_FACES: [[usize; 4]; 6] = [
    [0, 3, 2, 1],
    [4, 5, 6, 7],
    [0, 1, 5, 4],
    [3, 7, 6, 2],
    [0, 4, 7, 3],
    [1, 2, 6, 5],
];

/// The running extremes of the face measures: the smallest cosine between
/// a face normal and the line of its two cell centres (NaN, from a
/// degenerate face, counts as the worst, −1), and the largest skewness.
#[derive(Clone, Copy)]
struct FaceExtremes {
    min_cos: f64,
    max_skew: f64,
}

impl FaceExtremes {
    const NONE: FaceExtremes = FaceExtremes {
        min_cos: 1.0,
        max_skew: 0.0,
    };

    /// Face f of cell `own` (outward, `oc` its centre) shared with `other`.
    fn add(&mut self, mesh: &HexMesh, own: usize, oc: DVec3, f: usize, other: usize) {
        let c = &mesh.cells[own];
        let q = OUTWARD_FACES[f].map(|k| mesh.nodes[c[k] as usize]);
        let fc = (q[0] + q[1] + q[2] + q[3]) / 4.0;
        let s = 0.5 * (q[2] - q[0]).cross(q[3] - q[1]);
        let d = centre(mesh, &mesh.cells[other]) - oc;
        let cos = (d.dot(s) / (d.length() * s.length())).clamp(-1.0, 1.0);
        self.min_cos = if cos.is_nan() {
            -1.0
        } else {
            self.min_cos.min(cos)
        };
        let denom = d.dot(s);
        if denom.abs() > 0.0 {
            let t = (fc - oc).dot(s) / denom;
            let ip = oc + t * d;
            self.max_skew = self.max_skew.max((fc - ip).length() / d.length());
        }
    }

    fn join(self, o: FaceExtremes) -> FaceExtremes {
        FaceExtremes {
            min_cos: self.min_cos.min(o.min_cos),
            max_skew: self.max_skew.max(o.max_skew),
        }
    }
}

fn centre(mesh: &HexMesh, c: &[u32; 8]) -> DVec3 {
    c.iter().map(|&i| mesh.nodes[i as usize]).sum::<DVec3>() / 8.0
}

pub fn quality(mesh: &HexMesh) -> HexQuality {
    let (min_scaled_jacobian, inverted) = min_scaled_jacobian(mesh);
    let (max_non_orthogonality, max_skewness) = face_quality(mesh);
    HexQuality {
        min_scaled_jacobian,
        max_non_orthogonality,
        max_skewness,
        inverted,
    }
}

/// The largest non-orthogonality (degrees) and skewness over the internal
/// faces — the costly part of [`quality`] (every face and both its cells),
/// which a build needs only when something asks for them.
pub fn face_quality(mesh: &HexMesh) -> (f64, f64) {
    use rayon::prelude::*;
    // the largest non-orthogonality is the acos of the smallest cosine:
    // one acos at the end instead of one per face
    let mut ext = FaceExtremes::NONE;
    // inside each sub-block grid the neighbours are structural (grids in
    // parallel: min and max do not depend on the order); faces on sub-block
    // boundaries are matched through a (small) map
    let mut seen: crate::blocking::hex::FaceMap<usize> = Default::default();
    let covered: usize = mesh
        .grids
        .iter()
        .map(|g| g.dims.iter().map(|&d| d as usize).product::<usize>())
        .sum();
    if covered != mesh.cells.len() {
        seen.reserve(mesh.cells.len() * 3);
    }
    let mut match_face = |ext: &mut FaceExtremes, ci: usize, f: usize| {
        let cell = &mesh.cells[ci];
        let mut key = OUTWARD_FACES[f].map(|q| cell[q]);
        key.sort_unstable();
        if let Some(other) = seen.remove(&key) {
            ext.add(mesh, ci, centre(mesh, cell), f, other);
        } else {
            seen.insert(key, ci);
        }
    };
    if covered != mesh.cells.len() {
        for ci in 0..mesh.cells.len() {
            for f in 0..6 {
                match_face(&mut ext, ci, f);
            }
        }
    } else {
        let inside = mesh
            .grids
            .par_iter()
            .map(|g| {
                let mut ext = FaceExtremes::NONE;
                let [a, b, c] = g.dims.map(|d| d as usize);
                let at = |i: usize, j: usize, k: usize| g.first_cell + (k * b + j) * a + i;
                for k in 0..c {
                    for j in 0..b {
                        for i in 0..a {
                            let ci = at(i, j, k);
                            let oc = centre(mesh, &mesh.cells[ci]);
                            // +s face (5), +t face (3), +u face (1)
                            if i + 1 < a {
                                ext.add(mesh, ci, oc, 5, at(i + 1, j, k));
                            }
                            if j + 1 < b {
                                ext.add(mesh, ci, oc, 3, at(i, j + 1, k));
                            }
                            if k + 1 < c {
                                ext.add(mesh, ci, oc, 1, at(i, j, k + 1));
                            }
                        }
                    }
                }
                ext
            })
            .reduce(|| FaceExtremes::NONE, FaceExtremes::join);
        ext = ext.join(inside);
        // the grids' outer faces, in grid order: +s, +t, +u, −s, −t, −u
        for g in &mesh.grids {
            let [a, b, c] = g.dims.map(|d| d as usize);
            for ([i, j, k], ci) in g.cells() {
                // (face, on this side, its axis and end)
                let outer = [
                    (5, i + 1 == a, 0, true),
                    (3, j + 1 == b, 1, true),
                    (1, k + 1 == c, 2, true),
                    (4, i == 0, 0, false),
                    (2, j == 0, 1, false),
                    (0, k == 0, 2, false),
                ];
                for (f, on, axis, high) in outer {
                    // a side on the outer boundary has no neighbour
                    if on && !g.outer_side(axis, high) {
                        match_face(&mut ext, ci, f);
                    }
                }
            }
        }
    }
    (ext.min_cos.acos().to_degrees(), ext.max_skew)
}

/// The 3D smoothing target of every interior node.
pub fn smoothing_targets(
    nodes: &[DVec3],
    cells: &[[u32; 8]],
    boundary: &[bool],
) -> Vec<Option<DVec3>> {
    let mut sum = vec![DVec3::ZERO; nodes.len()];
    let mut count = vec![0u32; nodes.len()];
    for c in cells {
        let d: DVec3 = (0..8).map(|j| SIGN3[j] * nodes[c[j] as usize]).sum();
        for i in 0..8 {
            let v = c[i] as usize;
            // x_i such that the stu coefficient vanishes
            sum[v] += nodes[v] - SIGN3[i] * d;
            count[v] += 1;
        }
    }
    (0..nodes.len())
        .map(|i| (!boundary[i] && count[i] > 0).then(|| sum[i] / count[i] as f64))
        .collect()
}

/// Largest move of an interior node under one 3D smoothing sweep.
pub fn max_smoothing_move(mesh: &HexMesh) -> f64 {
    smoothing_targets(&mesh.nodes, &mesh.cells, &mesh.boundary)
        .iter()
        .enumerate()
        .filter_map(|(i, t)| t.map(|t| (t - mesh.nodes[i]).length()))
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod jacobian_tests {
    use super::*;

    /// The corner Jacobians from the three neighbour differences directly.
    fn scaled_jacobian_naive(x: &[DVec3; 8]) -> f64 {
        let mut min = f64::INFINITY;
        for (i, nb) in CORNER_NEIGHBOURS.iter().enumerate() {
            let (e1, e2, e3) = (x[nb[0]] - x[i], x[nb[1]] - x[i], x[nb[2]] - x[i]);
            let l = e1.length() * e2.length() * e3.length();
            let j = if l > 0.0 {
                e1.cross(e2).dot(e3) / l
            } else {
                0.0
            };
            min = min.min(j);
        }
        min
    }

    #[test]
    fn shared_edges_give_the_same_bits() {
        let mut seed = 99u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for _ in 0..2000 {
            let x = crate::blocking::hex::CORNER_STU.map(|c| {
                DVec3::new(c[0] as f64, c[1] as f64, c[2] as f64)
                    + 0.6 * DVec3::new(rnd(), rnd(), rnd())
            });
            assert_eq!(
                scaled_jacobian(&x).to_bits(),
                scaled_jacobian_naive(&x).to_bits()
            );
        }
    }
}
