//! The fine hex mesh of a hex blocking.
//!
//! Node numbering is topological and deterministic: block vertices first,
//! then the interior nodes of each blocking edge (edge-key order), of each
//! blocking face (face-key order, in the face's canonical frame: origin at
//! its smallest vertex, first axis towards the smaller of its two
//! neighbours), then each hex's interior nodes (k, j, i order). Shared edges
//! and faces are meshed once, so the mesh is conformal by construction.
//! Edges along a boundary curve take the curve's nodes, other edges are
//! straight and uniform; faces are Coons patches of their four edges (the
//! 2D fill, arc-length parameters) and hex interiors trilinearly blended
//! transfinite interpolation of their six faces.

use crate::blocking::hex::HEX_FACES;
use crate::blocking::hex::{face_key, FaceKey, HexBlocking, HexTopologyError};
use crate::blocking::{edge_key, EdgeKey, VertexId};
use glam::DVec3;
use std::collections::BTreeMap;

/// A labelled boundary face of a hex mesh: cell, local face (index into
/// [`OUTWARD_FACES`]) and a tag (index into
/// `HexMesh::face_tag_names`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FaceTag {
    pub cell: u32,
    pub face: u8,
    pub tag: u32,
}

/// Local faces of a VTK-ordered hex, each ordered so that its normal (right
/// hand) points out of the cell: z−, z+, then the four sides over the
/// bottom edges 0→1, 1→2, 2→3, 3→0 (a 2D quad's side k is face 2 + k).
pub const OUTWARD_FACES: [[usize; 4]; 6] = [
    [0, 3, 2, 1],
    [4, 5, 6, 7],
    [0, 1, 5, 4],
    [1, 2, 6, 5],
    [2, 3, 7, 6],
    [3, 0, 4, 7],
];

#[derive(Debug, Clone, PartialEq, Default)]
pub struct HexMesh {
    pub nodes: Vec<DVec3>,
    /// VTK hex order.
    pub cells: Vec<[u32; 8]>,
    /// Sub-block (hex of the blocking, or extruded quad sub-block) of each cell.
    pub cell_block: Vec<u32>,
    pub block_names: Vec<String>,
    /// Nodes 0..block_vertex_count are the block vertices.
    pub block_vertex_count: usize,
    /// Whether each node lies on the outer boundary.
    pub boundary: Vec<bool>,
    /// The structured grid of each sub-block.
    pub grids: Vec<HexGrid>,
    /// Boundary faces with a name (the rest go to the default patch).
    pub face_tags: Vec<FaceTag>,
    /// The name of each face tag; `None` = the default patch.
    pub face_tag_names: Vec<Option<String>>,
}

/// Node ids of one sub-block, (k, j, i) order with i fastest; its cells are
/// `first_cell..first_cell + a·b·c` in the same order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct HexGrid {
    pub name: String,
    pub dims: [u32; 3],
    pub nodes: Vec<u32>,
    pub first_cell: usize,
}

impl HexGrid {
    pub fn node(&self, i: u32, j: u32, k: u32) -> u32 {
        let [a, b, _] = self.dims;
        self.nodes[((k * (b + 1) + j) * (a + 1) + i) as usize]
    }
}

impl HexMesh {
    pub fn mean_edge_length(&self) -> f64 {
        let mut sum = 0.0;
        for c in &self.cells {
            for &(a, b) in &crate::blocking::hex::HEX_EDGES {
                sum += (self.nodes[c[a] as usize] - self.nodes[c[b] as usize]).length();
            }
        }
        sum / (12 * self.cells.len()).max(1) as f64
    }
}

struct Line {
    pos: Vec<DVec3>,
    ids: Vec<u32>,
}

/// A face grid in its canonical frame: (p+1) × (q+1), row-major in i.
struct FaceGrid {
    corners: [VertexId; 4],
    p: u32,
    pos: Vec<DVec3>,
    ids: Vec<u32>,
}

/// Canonical cyclic order of a face: smallest vertex first, then its
/// smaller neighbour.
fn canonical(c: [VertexId; 4]) -> ([VertexId; 4], usize, bool) {
    let r = (0..4).min_by_key(|&i| c[i]).unwrap_or(0);
    let fwd = c[(r + 1) % 4] < c[(r + 3) % 4];
    let out = if fwd {
        [c[r], c[(r + 1) % 4], c[(r + 2) % 4], c[(r + 3) % 4]]
    } else {
        [c[r], c[(r + 3) % 4], c[(r + 2) % 4], c[(r + 1) % 4]]
    };
    (out, r, fwd)
}

/// Maps local face grid index (i, j) (dims m × n, corner 0 at (0,0),
/// corner 1 at (m,0), corner 3 at (0,n)) to canonical (I, J).
fn local_to_canonical(r: usize, fwd: bool, m: u32, n: u32) -> impl Fn(u32, u32) -> (u32, u32) {
    let lpos = [
        (0i64, 0i64),
        (m as i64, 0),
        (m as i64, n as i64),
        (0, n as i64),
    ];
    let o = lpos[r];
    let (c1, c3) = if fwd {
        (lpos[(r + 1) % 4], lpos[(r + 3) % 4])
    } else {
        (lpos[(r + 3) % 4], lpos[(r + 1) % 4])
    };
    let unit = |p: (i64, i64)| ((p.0 - o.0).signum(), (p.1 - o.1).signum());
    let (ei, ej) = (unit(c1), unit(c3));
    move |i, j| {
        let (x, y) = (i as i64 - o.0, j as i64 - o.1);
        ((x * ei.0 + y * ei.1) as u32, (x * ej.0 + y * ej.1) as u32)
    }
}

/// Canonical dims (p, q) of a face with local dims (m, n).
fn canonical_dims(r: usize, fwd: bool, m: u32, n: u32) -> (u32, u32) {
    let along_first = r.is_multiple_of(2) == fwd;
    if along_first {
        (m, n)
    } else {
        (n, m)
    }
}

/// Fills every hex of `blocking` placed at `positions`.
pub fn fill(blocking: &HexBlocking, positions: &[DVec3]) -> Result<HexMesh, HexTopologyError> {
    let elements = blocking.elements();
    if crate::blocking::check_size(elements).is_err() {
        return Err(HexTopologyError::TooLarge {
            elements,
            cap: crate::blocking::max_elements(),
        });
    }
    let edges = blocking.edges()?;
    blocking.check_curve_spans()?;
    blocking.check_faces()?;
    let nv = blocking.vertices.len();
    let mut nodes: Vec<DVec3> = positions.to_vec();
    // curve nodes get one id each, shared by all edges along the curve
    let mut curve_ids: Vec<Vec<u32>> = blocking
        .curves
        .iter()
        .map(|c| vec![u32::MAX; c.nodes.len()])
        .collect();
    for (v, bv) in blocking.vertices.iter().enumerate() {
        for &(c, i) in &bv.on_curves {
            curve_ids[c as usize][i as usize] = v as u32;
        }
    }
    let mut lines: BTreeMap<EdgeKey, Line> = BTreeMap::new();
    for (&(a, b), &n) in &edges {
        if let Some((c, ia, ib)) = blocking.shared_curve(a, b) {
            let curve = &blocking.curves[c as usize].nodes;
            let (lo, hi) = (ia.min(ib) as usize, ia.max(ib) as usize);
            let mut pos = curve[lo..=hi].to_vec();
            let mut ids = Vec::with_capacity(pos.len());
            for k in lo..=hi {
                let id = &mut curve_ids[c as usize][k];
                if *id == u32::MAX {
                    *id = nodes.len() as u32;
                    nodes.push(curve[k]);
                }
                ids.push(*id);
            }
            if ia > ib {
                pos.reverse();
                ids.reverse();
            }
            lines.insert((a, b), Line { pos, ids });
            continue;
        }
        let (pa, pb) = (positions[a.0 as usize], positions[b.0 as usize]);
        let pos: Vec<DVec3> = (0..=n).map(|i| pa.lerp(pb, i as f64 / n as f64)).collect();
        let mut ids = Vec::with_capacity(pos.len());
        ids.push(a.0);
        for p in &pos[1..pos.len() - 1] {
            ids.push(nodes.len() as u32);
            nodes.push(*p);
        }
        ids.push(b.0);
        lines.insert((a, b), Line { pos, ids });
    }
    let side = |u: VertexId, v: VertexId| -> (Vec<DVec3>, Vec<u32>) {
        let e = &lines[&edge_key(u, v)];
        if u <= v {
            (e.pos.clone(), e.ids.clone())
        } else {
            (
                e.pos.iter().rev().copied().collect(),
                e.ids.iter().rev().copied().collect(),
            )
        }
    };
    // faces, canonical frames
    let mut faces: BTreeMap<FaceKey, FaceGrid> = BTreeMap::new();
    let mut boundary_faces: Vec<FaceKey> = Vec::new();
    for (key, users) in blocking.faces() {
        let (h, f) = users[0];
        let hex = &blocking.hexes[h];
        let face = &HEX_FACES[f];
        let local = face.0.map(|i| hex.corners[i]);
        let (m, n) = (hex.dims[face.3[0]], hex.dims[face.3[1]]);
        if users.len() == 2 {
            let (h2, f2) = users[1];
            let face2 = &HEX_FACES[f2];
            let hex2 = &blocking.hexes[h2];
            let (c1, r1, fw1) = canonical(local);
            let (_, r2, fw2) = canonical(face2.0.map(|i| hex2.corners[i]));
            let d1 = canonical_dims(r1, fw1, m, n);
            let d2 = canonical_dims(r2, fw2, hex2.dims[face2.3[0]], hex2.dims[face2.3[1]]);
            if d1 != d2 || c1 != canonical(face2.0.map(|i| hex2.corners[i])).0 {
                return Err(HexTopologyError::Face { face: key });
            }
        } else {
            boundary_faces.push(key);
        }
        let (c, r, fwd) = canonical(local);
        let (p, q) = canonical_dims(r, fwd, m, n);
        let (bottom_p, bottom) = side(c[0], c[1]);
        let (right_p, right) = side(c[1], c[2]);
        let (top_p, top) = side(c[3], c[2]);
        let (left_p, left) = side(c[0], c[3]);
        let (w, hgt) = (p as usize + 1, q as usize + 1);
        let mut pos = vec![DVec3::ZERO; w * hgt];
        let mut ids = vec![0u32; w * hgt];
        for i in 0..w {
            pos[i] = bottom_p[i];
            ids[i] = bottom[i];
            pos[(hgt - 1) * w + i] = top_p[i];
            ids[(hgt - 1) * w + i] = top[i];
        }
        for j in 0..hgt {
            pos[j * w] = left_p[j];
            ids[j * w] = left[j];
            pos[j * w + w - 1] = right_p[j];
            ids[j * w + w - 1] = right[j];
        }
        let patch = super::coons::Coons::new(&bottom_p, &top_p, &left_p, &right_p);
        for j in 1..hgt - 1 {
            for i in 1..w - 1 {
                let x = patch.at(i, j);
                pos[j * w + i] = x;
                ids[j * w + i] = nodes.len() as u32;
                nodes.push(x);
            }
        }
        faces.insert(
            key,
            FaceGrid {
                corners: c,
                p,
                pos,
                ids,
            },
        );
    }
    let mut boundary = vec![false; nodes.len()];
    for key in &boundary_faces {
        for &id in &faces[key].ids {
            boundary[id as usize] = true;
        }
    }
    // hexes
    let mut cells = Vec::with_capacity(blocking.elements() as usize);
    let mut cell_block = Vec::with_capacity(blocking.elements() as usize);
    let mut grids = Vec::with_capacity(blocking.hexes.len());
    for (hidx, hex) in blocking.hexes.iter().enumerate() {
        let [a, b, c] = hex.dims;
        let (wa, wb, wc) = (a as usize + 1, b as usize + 1, c as usize + 1);
        let at = |i: usize, j: usize, k: usize| (k * wb + j) * wa + i;
        let mut pos = vec![DVec3::ZERO; wa * wb * wc];
        let mut ids = vec![u32::MAX; wa * wb * wc];
        for face in HEX_FACES.iter() {
            let local = face.0.map(|i| hex.corners[i]);
            let fg = &faces[&face_key(local)];
            let (m, n) = (hex.dims[face.3[0]], hex.dims[face.3[1]]);
            let (_, r, fwd) = canonical(local);
            debug_assert_eq!(canonical(local).0, fg.corners);
            let map = local_to_canonical(r, fwd, m, n);
            let fw = fg.p as usize + 1;
            for jj in 0..=n {
                for ii in 0..=m {
                    let (ci, cj) = map(ii, jj);
                    let src = cj as usize * fw + ci as usize;
                    let mut ijk = [0usize; 3];
                    ijk[face.1] = if face.2 == 0 {
                        0
                    } else {
                        hex.dims[face.1] as usize
                    };
                    ijk[face.3[0]] = ii as usize;
                    ijk[face.3[1]] = jj as usize;
                    let dst = at(ijk[0], ijk[1], ijk[2]);
                    pos[dst] = fg.pos[src];
                    ids[dst] = fg.ids[src];
                }
            }
        }
        let (fa, fb, fc) = (a as f64, b as f64, c as f64);
        let (ia, ib, ic) = (a as usize, b as usize, c as usize);
        for k in 1..ic {
            for j in 1..ib {
                for i in 1..ia {
                    let (s, t, u) = (i as f64 / fa, j as f64 / fb, k as f64 / fc);
                    let p = |i, j, k| pos[at(i, j, k)];
                    let faces_term = (1.0 - s) * p(0, j, k)
                        + s * p(ia, j, k)
                        + (1.0 - t) * p(i, 0, k)
                        + t * p(i, ib, k)
                        + (1.0 - u) * p(i, j, 0)
                        + u * p(i, j, ic);
                    let mut edges_term = DVec3::ZERO;
                    for (wj, jj) in [(1.0 - t, 0), (t, ib)] {
                        for (wk, kk) in [(1.0 - u, 0), (u, ic)] {
                            edges_term += wj * wk * p(i, jj, kk);
                        }
                    }
                    for (wi, ii) in [(1.0 - s, 0), (s, ia)] {
                        for (wk, kk) in [(1.0 - u, 0), (u, ic)] {
                            edges_term += wi * wk * p(ii, j, kk);
                        }
                        for (wj, jj) in [(1.0 - t, 0), (t, ib)] {
                            edges_term += wi * wj * p(ii, jj, k);
                        }
                    }
                    let mut corners_term = DVec3::ZERO;
                    for (wi, ii) in [(1.0 - s, 0), (s, ia)] {
                        for (wj, jj) in [(1.0 - t, 0), (t, ib)] {
                            for (wk, kk) in [(1.0 - u, 0), (u, ic)] {
                                corners_term += wi * wj * wk * p(ii, jj, kk);
                            }
                        }
                    }
                    let x = faces_term - edges_term + corners_term;
                    let d = at(i, j, k);
                    pos[d] = x;
                    ids[d] = nodes.len() as u32;
                    nodes.push(x);
                    boundary.push(false);
                }
            }
        }
        let first_cell = cells.len();
        for k in 0..ic {
            for j in 0..ib {
                for i in 0..ia {
                    cells.push([
                        ids[at(i, j, k)],
                        ids[at(i + 1, j, k)],
                        ids[at(i + 1, j + 1, k)],
                        ids[at(i, j + 1, k)],
                        ids[at(i, j, k + 1)],
                        ids[at(i + 1, j, k + 1)],
                        ids[at(i + 1, j + 1, k + 1)],
                        ids[at(i, j + 1, k + 1)],
                    ]);
                    cell_block.push(hidx as u32);
                }
            }
        }
        grids.push(HexGrid {
            name: hex.name.clone(),
            dims: hex.dims,
            nodes: ids,
            first_cell,
        });
    }
    boundary.resize(nodes.len(), false);
    Ok(HexMesh {
        nodes,
        cells,
        cell_block,
        block_names: blocking.hexes.iter().map(|h| h.name.clone()).collect(),
        block_vertex_count: nv,
        boundary,
        grids,
        face_tags: Vec::new(),
        face_tag_names: Vec::new(),
    })
}

/// Fine node positions along the blocking edge a → b with `n` divisions, as
/// the fill places them (the boundary curve's nodes, else straight uniform).
pub fn edge_points(
    blocking: &HexBlocking,
    positions: &[DVec3],
    a: VertexId,
    b: VertexId,
    n: u32,
) -> Vec<DVec3> {
    if let Some((c, ia, ib)) = blocking.shared_curve(a, b) {
        let curve = &blocking.curves[c as usize].nodes;
        let (lo, hi) = (ia.min(ib) as usize, ia.max(ib) as usize);
        let mut p = curve[lo..=hi].to_vec();
        if ia > ib {
            p.reverse();
        }
        return p;
    }
    let (pa, pb) = (positions[a.0 as usize], positions[b.0 as usize]);
    (0..=n)
        .map(|i| pa.lerp(pb, i as f64 / n.max(1) as f64))
        .collect()
}
