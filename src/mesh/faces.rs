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
//! A sub-block face on the boundary is given a host face topologically:
//! boundary faces that meet across a blocking edge which is not on a host
//! edge lie on the same host face, so they form one group, and the host
//! edges that the group's corners are pinned to leave exactly one face that
//! contains them all (a corner on a host edge lies on that edge's two
//! faces). Only where that leaves a choice (mirrored patterns, whose curves
//! are per part, on axis-aligned boxes) does the outward normal decide.

use crate::blocking::hex::{face_key, HexBlocking};
use crate::blocking::VertexId;
use crate::mesh::hex::FaceTag;
use crate::mesh::hex::HexMesh;
use crate::mesh::hex::OUTWARD_FACES;
use glam::DVec3;
use std::collections::BTreeMap;

/// The index into [`OUTWARD_FACES`] of the same side of a cell as host face
/// k: a cell's x-min side is `OUTWARD_FACES[5]`, and so on.
pub const HOST_TO_OUTWARD: [usize; 6] = [5, 3, 2, 4, 0, 1];

/// Corners of host face k (VTK face order), cyclic with an outward normal:
/// the cell face of [`OUTWARD_FACES`] on the same side.
pub fn host_face(k: usize) -> [usize; 4] {
    OUTWARD_FACES[HOST_TO_OUTWARD[k]]
}

fn normal(p: [DVec3; 4]) -> DVec3 {
    (p[2] - p[0]).cross(p[3] - p[1])
}

/// Host faces that contain both ends of host edge `e` (VTK edge order).
fn faces_of_edge(e: usize) -> Vec<usize> {
    let (a, b) = crate::blocking::hex::HEX_EDGES[e];
    (0..6)
        .filter(|&f| host_face(f).contains(&a) && host_face(f).contains(&b))
        .collect()
}

/// A boundary sub-block face: hex, side (host-face numbering), corners
/// (the cell face of [`OUTWARD_FACES`] on that side).
type BoundaryFace = (usize, usize, [VertexId; 4]);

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
    let mut tags = Vec::new();
    for (h, side, f) in boundary_host_faces(blocking, positions, host, host_edges) {
        tag_side(&mesh.grids[h], side, f as u32, &mut tags);
    }
    tags
}

/// The key of side `side` (host-face numbering) of `hex`.
pub fn side_key(hex: &crate::blocking::hex::Hex, side: usize) -> crate::blocking::hex::FaceKey {
    face_key(OUTWARD_FACES[HOST_TO_OUTWARD[side]].map(|i| hex.corners[i]))
}

/// Adds the boundary faces of one host block that lie on host faces with a
/// surface (`surfaces`, VTK face order) to `out`: the block's `blocking` at
/// `positions` inside `host` (see [`host_face_tags`]), its hexes at
/// `first_hex` onwards in `target` (the blocking that is filled: the same
/// one, or a network's merged blocking).
#[allow(clippy::too_many_arguments)]
pub fn add_projected_faces(
    blocking: &HexBlocking,
    positions: &[DVec3],
    host: &[DVec3; 8],
    host_edges: bool,
    surfaces: &[Option<crate::surface::Surface>; 6],
    target: &HexBlocking,
    first_hex: usize,
    out: &mut crate::mesh::hex::ProjectedFaces,
) {
    if surfaces.iter().all(Option::is_none) {
        return;
    }
    for (h, side, f) in boundary_host_faces(blocking, positions, host, host_edges) {
        if let Some(s) = &surfaces[f] {
            out.add(side_key(&target.hexes[first_hex + h], side), s);
        }
    }
}

/// Every boundary sub-block face of `blocking` at `positions` as (hex, side
/// in host-face numbering, the host face 0..5 it lies on); see
/// [`host_face_tags`].
pub fn boundary_host_faces(
    blocking: &HexBlocking,
    positions: &[DVec3],
    host: &[DVec3; 8],
    host_edges: bool,
) -> Vec<(usize, usize, usize)> {
    let host_normals: Vec<DVec3> = (0..6)
        .map(|f| normal(host_face(f).map(|i| host[i])).normalize_or_zero())
        .collect();
    let bfaces = boundary_faces(blocking);
    // with host edges, the topological candidates of each face; without,
    // every host face (the normal decides)
    let candidates: Vec<Vec<usize>> = if host_edges {
        topological_candidates(blocking, &bfaces)
    } else {
        vec![(0..6).collect(); bfaces.len()]
    };
    let mut out = Vec::with_capacity(bfaces.len());
    for (&(h, side, corners), candidates) in bfaces.iter().zip(&candidates) {
        let n = outward_normal(&blocking.hexes[h].corners, corners, positions);
        let best = candidates
            .iter()
            .copied()
            .max_by(|&a, &b| {
                n.dot(host_normals[a])
                    .total_cmp(&n.dot(host_normals[b]))
                    .then(b.cmp(&a))
            })
            .unwrap_or(0);
        out.push((h, side, best));
    }
    out
}

/// The sub-block faces used by one hex only, hex by hex, side by side.
fn boundary_faces(blocking: &HexBlocking) -> Vec<BoundaryFace> {
    let faces = blocking.faces();
    let mut out = Vec::new();
    for (h, hex) in blocking.hexes.iter().enumerate() {
        for side in 0..6 {
            let local = OUTWARD_FACES[HOST_TO_OUTWARD[side]];
            let corners = local.map(|i| hex.corners[i]);
            if faces.get(&face_key(corners)).map(Vec::len) == Some(1) {
                out.push((h, side, corners));
            }
        }
    }
    out
}

/// The host faces each boundary face can lie on, from the host edges its
/// corners are pinned to.
///
/// Boundary faces that meet across a blocking edge off the host edges lie
/// on one host face: join them, and narrow each group by all the corners
/// of all its faces (a group touches the host edges around its face). A
/// group left with one face gives it to all its faces; otherwise each face
/// is narrowed by its own corners.
fn topological_candidates(blocking: &HexBlocking, bfaces: &[BoundaryFace]) -> Vec<Vec<usize>> {
    let roots = groups(blocking, bfaces);
    let on_faces = |v: VertexId| on_host_faces(blocking, v);
    let mut group_candidates: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
    for (&r, (_, _, c)) in roots.iter().zip(bfaces) {
        let cand = group_candidates
            .entry(r)
            .or_insert_with(|| (0..6).collect());
        for &v in c {
            narrow(cand, &on_faces(v));
        }
    }
    roots
        .iter()
        .zip(bfaces)
        .map(|(r, (_, _, corners))| match group_candidates.get(r) {
            Some(g) if g.len() == 1 => g.clone(),
            _ => {
                let mut candidates: Vec<usize> = (0..6).collect();
                for &v in corners {
                    narrow(&mut candidates, &on_faces(v));
                }
                candidates
            }
        })
        .collect()
}

/// The group (union-find root) of each boundary face: faces sharing a
/// blocking edge that is not on a host edge are joined.
fn groups(blocking: &HexBlocking, bfaces: &[BoundaryFace]) -> Vec<usize> {
    let mut group = crate::union_find::UnionFind::new(bfaces.len());
    let mut by_edge: BTreeMap<(u32, u32), usize> = BTreeMap::new();
    for (i, (_, _, c)) in bfaces.iter().enumerate() {
        for k in 0..4 {
            let (a, b) = (c[k], c[(k + 1) % 4]);
            let on_host = blocking
                .shared_curve(a, b)
                .is_some_and(|(curve, _, _)| curve < 12);
            if on_host {
                continue;
            }
            let key = (a.0.min(b.0), a.0.max(b.0));
            if let Some(&j) = by_edge.get(&key) {
                group.union(i, j);
            } else {
                by_edge.insert(key, i);
            }
        }
    }
    group.roots()
}

/// Host faces vertex `v` lies on (every face of every host edge it is on).
fn on_host_faces(blocking: &HexBlocking, v: VertexId) -> Vec<usize> {
    blocking.vertices[v.0 as usize]
        .on_curves
        .iter()
        .filter(|&&(c, _)| (c as usize) < 12)
        .flat_map(|&(c, _)| faces_of_edge(c as usize))
        .collect()
}

/// Keeps the candidates in `on`, unless that leaves none (or `on` is empty).
fn narrow(candidates: &mut Vec<usize>, on: &[usize]) {
    if on.is_empty() {
        return;
    }
    let narrowed: Vec<usize> = candidates
        .iter()
        .copied()
        .filter(|f| on.contains(f))
        .collect();
    if !narrowed.is_empty() {
        *candidates = narrowed;
    }
}

/// The unit normal of a sub-block face, oriented away from the sub-block's
/// centre whatever its handedness.
fn outward_normal(hex: &[VertexId; 8], corners: [VertexId; 4], positions: &[DVec3]) -> DVec3 {
    let fp = corners.map(|v| positions[v.0 as usize]);
    let n = normal(fp).normalize_or_zero();
    let centre = hex.iter().map(|v| positions[v.0 as usize]).sum::<DVec3>() / 8.0;
    if n.dot(fp.iter().sum::<DVec3>() / 4.0 - centre) < 0.0 {
        -n
    } else {
        n
    }
}

/// Tags every fine face of one sub-block side (host-face numbering).
pub fn tag_side(grid: &crate::mesh::hex::HexGrid, side: usize, tag: u32, out: &mut Vec<FaceTag>) {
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
    use crate::build::solid::{box_corners, build_block3, HexBlock, HexRefinement};
    use crate::template::hex::Pair3d;

    fn block(pattern: u32, n: &[u32]) -> HexBlock {
        HexBlock {
            corners: box_corners(DVec3::ZERO, DVec3::ONE).expect("box"),
            divisions: None,
            refinement: Some(HexRefinement::Given(
                Pair3d::from_numbers(n).expect("numbers"),
            )),
            pattern,
            edges: Default::default(),
            face_names: std::array::from_fn(|k| Some(format!("f{k}"))),
            face_surfaces: Default::default(),
            built: None,
        }
    }

    /// Every boundary face gets the host face its centre lies on.
    #[test]
    fn faces_land_on_their_host_face() {
        for (pattern, n) in [(1, [4, 3, 3, 3, 4, 3, 4]), (8, [3, 2, 2, 2, 3, 2, 3])] {
            let s = build_block3("H", &block(pattern, &n), true).expect("builds");
            let m = s.mesh.as_ref().expect("a mesh");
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

    /// Arcs bend faces but do not change which face a sub-block lies on:
    /// two strongly bulging arcs (a near half circle on the y-min face)
    /// leave every host face with the same number of faces as the straight
    /// box.
    #[test]
    fn arcs_keep_the_face_counts() {
        let n = [4, 3, 3, 3, 4, 3, 4];
        let count = |b: &HexBlock| {
            let s = build_block3("K", b, true).expect("builds");
            let mut c = [0usize; 6];
            for t in &s.mesh.as_ref().expect("a mesh").face_tags {
                c[t.tag as usize] += 1;
            }
            c
        };
        let mut b = block(1, &n);
        b.corners = box_corners(DVec3::ZERO, DVec3::splat(2.0)).expect("box");
        let straight = count(&b);
        for (e, through) in [
            (0, DVec3::new(1.0, -0.9, 0.0)),
            (4, DVec3::new(1.0, -0.9, 2.0)),
        ] {
            b.edges[e] = Some(crate::edge_mesh::EdgeMesh {
                shape: crate::edge_mesh::Shape::Arc3 { through },
                ..Default::default()
            });
        }
        assert_eq!(count(&b), straight);
    }
}
