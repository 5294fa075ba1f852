//! The six faces of a host hex block (`box`/`hex`), and which of them each
//! boundary face of its fine mesh lies on, so that `face H[k] named "…"`
//! reaches every fine face of every sub-block (pair3d and its patterns
//! included).
//!
//! Face numbering is VTK's (and blockMesh's):
//!
//! ```text
//!        7 ─────── 6          face 0: x-min (s = 0)  corners 0 4 7 3
//!       /|        /|          face 1: x-max (s = 1)  corners 1 2 6 5
//!      4 ─────── 5 |          face 2: y-min (t = 0)  corners 0 1 5 4
//!      | 3 ──────|─ 2         face 3: y-max (t = 1)  corners 3 7 6 2
//!      |/        |/           face 4: z-min (u = 0)  corners 0 3 2 1
//!      0 ─────── 1            face 5: z-max (u = 1)  corners 4 5 6 7
//! ```
//!
//! A sub-block face on the boundary is given a host face in two steps: the
//! host edges its corners are pinned to leave only the faces that contain
//! all of them (a corner on a host edge lies on that edge's two faces), and
//! among those the one whose outward normal is closest to the sub-block
//! face's wins. Arcs bend faces, but never past the neighbouring face's
//! normal, so the choice is exact for the blocks the language makes.

use super::blocking::HexBlocking;
use super::mesh::HexMesh;
use crate::boundary::FaceTag;
use crate::write::polymesh::OUTWARD_FACES;
use glam::DVec3;

/// Corners of host face k (VTK order), cyclic with an outward normal.
pub const HOST_FACES: [[usize; 4]; 6] = [
    [0, 4, 7, 3],
    [1, 2, 6, 5],
    [0, 1, 5, 4],
    [3, 7, 6, 2],
    [0, 3, 2, 1],
    [4, 5, 6, 7],
];

/// The index into [`OUTWARD_FACES`] of the same side of a cell as host face
/// k: a cell's x-min side is `OUTWARD_FACES[5]`, and so on.
pub const HOST_TO_OUTWARD: [usize; 6] = [5, 3, 2, 4, 0, 1];

fn normal(p: [DVec3; 4]) -> DVec3 {
    (p[2] - p[0]).cross(p[3] - p[1])
}

/// Host faces that contain both ends of host edge `e` (VTK edge order).
fn faces_of_edge(e: usize) -> Vec<usize> {
    let (a, b) = super::HEX_EDGES[e];
    (0..6)
        .filter(|&f| HOST_FACES[f].contains(&a) && HOST_FACES[f].contains(&b))
        .collect()
}

/// Face tags (tag = host face 0..5) of every boundary face of `mesh`, a
/// fill of `blocking` at `positions` inside the host hex `host`.
/// `host_edges`: whether curve index e < 12 of the blocking is host edge e
/// (true for single blocks, false for mirrored patterns, whose curves are
/// per part).
pub fn host_face_tags(
    blocking: &HexBlocking,
    positions: &[DVec3],
    mesh: &HexMesh,
    host: &[DVec3; 8],
    host_edges: bool,
) -> Vec<FaceTag> {
    let host_normals: Vec<DVec3> = HOST_FACES
        .iter()
        .map(|f| normal(f.map(|i| host[i])).normalize_or_zero())
        .collect();
    let faces = blocking.faces();
    let mut tags = Vec::new();
    for (h, hex) in blocking.hexes.iter().enumerate() {
        let grid = &mesh.grids[h];
        for side in 0..6 {
            let local = OUTWARD_FACES[HOST_TO_OUTWARD[side]];
            let corners = local.map(|i| hex.corners[i]);
            let key = super::blocking::face_key(corners);
            if faces.get(&key).map(Vec::len) != Some(1) {
                continue;
            }
            let mut candidates: Vec<usize> = (0..6).collect();
            if host_edges {
                // a vertex lies on every face of every host edge it is on
                for v in corners {
                    let on: Vec<usize> = blocking.vertices[v.0 as usize]
                        .on_curves
                        .iter()
                        .filter(|&&(c, _)| (c as usize) < 12)
                        .flat_map(|&(c, _)| faces_of_edge(c as usize))
                        .collect();
                    if on.is_empty() {
                        continue;
                    }
                    let narrowed: Vec<usize> = candidates
                        .iter()
                        .copied()
                        .filter(|f| on.contains(f))
                        .collect();
                    if !narrowed.is_empty() {
                        candidates = narrowed;
                    }
                }
            }
            // oriented away from the sub-block's centre, whatever its handedness
            let fp = corners.map(|v| positions[v.0 as usize]);
            let mut n = normal(fp).normalize_or_zero();
            let centre = hex
                .corners
                .iter()
                .map(|v| positions[v.0 as usize])
                .sum::<DVec3>()
                / 8.0;
            if n.dot(fp.iter().sum::<DVec3>() / 4.0 - centre) < 0.0 {
                n = -n;
            }
            let best = candidates
                .iter()
                .copied()
                .max_by(|&a, &b| {
                    n.dot(host_normals[a])
                        .total_cmp(&n.dot(host_normals[b]))
                        .then(b.cmp(&a))
                })
                .unwrap_or(0);
            tag_side(grid, side, best as u32, &mut tags);
        }
    }
    tags
}

/// Tags every fine face of one sub-block side (host-face numbering).
fn tag_side(grid: &super::mesh::HexGrid, side: usize, tag: u32, out: &mut Vec<FaceTag>) {
    let [a, b, _] = grid.dims;
    let dims = grid.dims;
    let face = HOST_TO_OUTWARD[side] as u8;
    let axis = side / 2;
    let fixed = if side % 2 == 1 { dims[axis] - 1 } else { 0 };
    let (p, q) = match axis {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    };
    for y in 0..dims[q] {
        for x in 0..dims[p] {
            let mut idx = [0u32; 3];
            idx[axis] = fixed;
            idx[p] = x;
            idx[q] = y;
            let cell = grid.first_cell as u32 + (idx[2] * b + idx[1]) * a + idx[0];
            out.push(FaceTag { cell, face, tag });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hex::lang::{box_corners, build_block3, Block3, Refine3};
    use crate::hex::template3d::Pair3d;

    fn block(pattern: u32, n: &[u32]) -> Block3 {
        Block3 {
            corners: box_corners(DVec3::ZERO, DVec3::ONE).expect("box"),
            divisions: None,
            refinement: Some(Refine3::Given(Pair3d::from_numbers(n).expect("numbers"))),
            pattern,
            edges: Default::default(),
            face_names: std::array::from_fn(|k| Some(format!("f{k}"))),
            built: None,
        }
    }

    /// Every boundary face gets the host face its centre lies on.
    #[test]
    fn faces_land_on_their_host_face() {
        for (pattern, n) in [(1, [4, 3, 3, 3, 4, 3, 4]), (8, [3, 2, 2, 2, 3, 2, 3])] {
            let s = build_block3("H", &block(pattern, &n)).expect("builds");
            let m = &s.mesh;
            let mut count = [0usize; 6];
            for t in &m.face_tags {
                let c = &m.cells[t.cell as usize];
                let centre = OUTWARD_FACES[t.face as usize]
                    .iter()
                    .map(|&j| m.nodes[c[j] as usize])
                    .sum::<DVec3>()
                    / 4.0;
                let axis = t.tag as usize / 2;
                let want = if t.tag % 2 == 1 { 1.0 } else { 0.0 };
                let lo = s
                    .positions
                    .iter()
                    .fold(f64::INFINITY, |a, p| a.min(p[axis]));
                let hi = s
                    .positions
                    .iter()
                    .fold(f64::NEG_INFINITY, |a, p| a.max(p[axis]));
                let x = (centre[axis] - lo) / (hi - lo);
                assert!(
                    (x - want).abs() < 1e-12,
                    "pattern {pattern}: face of tag {} at {centre:?}",
                    t.tag
                );
                count[t.tag as usize] += 1;
            }
            assert!(count.iter().all(|&c| c > 0), "{count:?}");
        }
    }
}
