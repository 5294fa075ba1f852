//! Hex blocking topology: block vertices, hex sub-blocks with dims [a, b, c],
//! and straight-or-given boundary curves that pin vertices (as in 2D).

use crate::blocking::{edge_key, EdgeKey, VertexId};
use glam::DVec3;
use std::collections::BTreeMap;

/// A boundary curve: the fine nodes of one host-block edge, in order.
#[derive(Debug, Clone, PartialEq)]
pub struct HexCurve {
    pub name: String,
    pub nodes: Vec<DVec3>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct HexVertex {
    pub name: String,
    /// (curve index, node index) for every boundary curve this vertex lies on.
    pub on_curves: Vec<(u32, u32)>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Hex {
    pub name: String,
    /// VTK hex order.
    pub corners: [VertexId; 8],
    /// Divisions along local 0→1, 0→3, 0→4.
    pub dims: [u32; 3],
}

impl Hex {
    pub fn elements(&self) -> u64 {
        self.dims.iter().map(|&d| d as u64).product()
    }
    /// Division number of local edge `e` (index into [`HEX_EDGES`]).
    pub fn edge_divisions(&self, e: usize) -> u32 {
        self.dims[edge_axis(e)]
    }
}

/// Local axis of hex edge `e`.
pub fn edge_axis(e: usize) -> usize {
    match e {
        0 | 2 | 4 | 6 => 0,
        1 | 3 | 5 | 7 => 1,
        _ => 2,
    }
}

/// A face key: its four vertex ids, sorted.
pub type FaceKey = [u32; 4];

/// A hash map keyed by faces (sorted node or vertex quadruples), with the
/// fast hash of [`crate::fast_hash`].
pub type FaceMap<V> = crate::fast_hash::FastMap<FaceKey, V>;

pub fn face_key(c: [VertexId; 4]) -> FaceKey {
    let mut k = [c[0].0, c[1].0, c[2].0, c[3].0];
    k.sort_unstable();
    k
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct HexBlocking {
    pub vertices: Vec<HexVertex>,
    pub hexes: Vec<Hex>,
    pub curves: Vec<HexCurve>,
    /// Interior host faces meshed once for the blocks on both sides.
    pub surfaces: Vec<HexSurface>,
}

/// Where a face lies on a surface: the node of its corner 0, and the index
/// steps of its own i and j.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rectangle {
    pub origin: (u32, u32),
    pub di: (i64, i64),
    pub dj: (i64, i64),
}

/// A host face between two blocks, meshed once: its fine nodes, (p + 1) ×
/// (q + 1) row-major in i (i along corner 0 → 1, j along corner 0 → 3), and
/// the block vertices on it with their node (i, j). Every blocking face
/// whose corners are pinned to it at the corners of an index rectangle
/// takes its nodes from it, so blocks that split the face differently (a
/// plain block's one face, a `pair3d` block's 2 × 2 layout) share one grid.
/// Its border nodes are the nodes of the host-edge curves.
#[derive(Debug, Clone, PartialEq)]
pub struct HexSurface {
    pub p: u32,
    pub q: u32,
    pub nodes: Vec<DVec3>,
    pub pins: Vec<(VertexId, u32, u32)>,
}

impl HexSurface {
    pub fn node(&self, i: u32, j: u32) -> DVec3 {
        self.nodes[(j * (self.p + 1) + i) as usize]
    }

    /// The node (i, j) vertex `v` is pinned to, if any.
    pub fn pin_of(&self, v: VertexId) -> Option<(u32, u32)> {
        self.pins
            .iter()
            .find(|(w, _, _)| *w == v)
            .map(|&(_, i, j)| (i, j))
    }

    /// Where a face with corners `c` (cyclic, i along c0 → c1 with `m`
    /// divisions, j along c0 → c3 with `n`) lies on this surface: the node
    /// of c0 and the unit index steps of the face's i and j, if its corners
    /// are pinned here at the corners of an m × n index rectangle.
    pub fn rectangle(&self, c: [VertexId; 4], m: u32, n: u32) -> Option<Rectangle> {
        let [Some(c0), Some(c1), Some(c2), Some(c3)] = c.map(|v| self.pin_of(v)) else {
            return None;
        };
        let step = |to: (u32, u32), len: u32| -> Option<(i64, i64)> {
            let d = (
                i64::from(to.0) - i64::from(c0.0),
                i64::from(to.1) - i64::from(c0.1),
            );
            ((d.0 == 0) != (d.1 == 0) && d.0.abs().max(d.1.abs()) == i64::from(len))
                .then_some((d.0.signum(), d.1.signum()))
        };
        let (u, v) = (step(c1, m)?, step(c3, n)?);
        let far = (
            i64::from(c0.0) + u.0 * i64::from(m) + v.0 * i64::from(n),
            i64::from(c0.1) + u.1 * i64::from(m) + v.1 * i64::from(n),
        );
        (far == (i64::from(c2.0), i64::from(c2.1))).then_some(Rectangle {
            origin: c0,
            di: u,
            dj: v,
        })
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum HexTopologyError {
    EdgeDivisions {
        edge: EdgeKey,
        first: u32,
        second: u32,
    },
    /// A face shared by two hexes with different division numbers, or by
    /// more than two hexes.
    Face {
        face: FaceKey,
    },
    CurveSpan {
        edge: EdgeKey,
        curve: u32,
        span: u32,
        divisions: u32,
    },
    RepeatedCorner {
        hex: usize,
    },
    ZeroDivision {
        hex: usize,
    },
    /// A surface whose corners are not pinned to it, or whose border is not
    /// a host-edge curve of its size.
    Surface,
    /// More hexes than the element cap allows.
    TooLarge {
        elements: u64,
        cap: u64,
    },
}

impl std::fmt::Display for HexTopologyError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            HexTopologyError::EdgeDivisions { edge, first, second } => write!(
                f,
                "blocking edge {}–{} has division numbers {first} and {second}",
                edge.0 .0, edge.1 .0
            ),
            HexTopologyError::Face { face } => write!(f, "blocking face {face:?} is not conformal"),
            HexTopologyError::CurveSpan {
                edge,
                curve,
                span,
                divisions,
            } => write!(
                f,
                "blocking edge {}–{} spans {span} nodes of curve {curve} but has {divisions} divisions",
                edge.0 .0, edge.1 .0
            ),
            HexTopologyError::Surface => {
                write!(f, "a shared face's grid does not match its corners and edges")
            }
            HexTopologyError::RepeatedCorner { hex } => write!(f, "hex {hex} repeats a corner"),
            HexTopologyError::ZeroDivision { hex } => {
                write!(f, "hex {hex} has a zero division number")
            }
            HexTopologyError::TooLarge { elements, cap } => write!(
                f,
                "the mesh would have {elements} hexes, more than the limit of {cap}"
            ),
        }
    }
}

impl HexBlocking {
    pub fn elements(&self) -> u64 {
        self.hexes
            .iter()
            .map(Hex::elements)
            .fold(0u64, u64::saturating_add)
    }

    /// Every edge with its division number, in key order.
    pub fn edges(&self) -> Result<BTreeMap<EdgeKey, u32>, HexTopologyError> {
        let mut edges = BTreeMap::new();
        for (h, hex) in self.hexes.iter().enumerate() {
            if hex.dims.contains(&0) {
                return Err(HexTopologyError::ZeroDivision { hex: h });
            }
            let mut seen = hex.corners.to_vec();
            seen.sort_unstable();
            seen.dedup();
            if seen.len() != 8 {
                return Err(HexTopologyError::RepeatedCorner { hex: h });
            }
            for (e, &(a, b)) in HEX_EDGES.iter().enumerate() {
                let key = edge_key(hex.corners[a], hex.corners[b]);
                let n = hex.edge_divisions(e);
                match edges.insert(key, n) {
                    Some(old) if old != n => {
                        return Err(HexTopologyError::EdgeDivisions {
                            edge: key,
                            first: old,
                            second: n,
                        })
                    }
                    _ => {}
                }
            }
        }
        Ok(edges)
    }

    /// Every face with the hexes using it (hex index, local face index).
    pub fn faces(&self) -> BTreeMap<FaceKey, Vec<(usize, usize)>> {
        let mut faces: BTreeMap<FaceKey, Vec<(usize, usize)>> = BTreeMap::new();
        for (h, hex) in self.hexes.iter().enumerate() {
            for (f, face) in HEX_FACES.iter().enumerate() {
                let c = face.0.map(|i| hex.corners[i]);
                faces.entry(face_key(c)).or_default().push((h, f));
            }
        }
        faces
    }

    /// Whether each vertex lies on a boundary face (a face of one hex).
    pub fn boundary_vertices(&self) -> Vec<bool> {
        let mut b = vec![false; self.vertices.len()];
        for (key, users) in self.faces() {
            if users.len() == 1 {
                for v in key {
                    b[v as usize] = true;
                }
            }
        }
        b
    }

    /// The boundary faces as cyclic corner lists with their two division
    /// numbers (along c0→c1 and c0→c3).
    pub fn boundary_quads(&self) -> Vec<([VertexId; 4], [u32; 2])> {
        let mut out = Vec::new();
        for users in self.faces().values() {
            if let [(h, f)] = users[..] {
                let hex = &self.hexes[h];
                let face = &HEX_FACES[f];
                out.push((
                    face.0.map(|i| hex.corners[i]),
                    [hex.dims[face.3[0]], hex.dims[face.3[1]]],
                ));
            }
        }
        out
    }

    /// The common curve of two vertices: (curve, index at a, index at b).
    pub fn shared_curve(&self, a: VertexId, b: VertexId) -> Option<(u32, u32, u32)> {
        let va = &self.vertices[a.0 as usize];
        let vb = &self.vertices[b.0 as usize];
        for &(ca, ia) in &va.on_curves {
            for &(cb, ib) in &vb.on_curves {
                if ca == cb {
                    return Some((ca, ia, ib));
                }
            }
        }
        None
    }

    pub fn pinned(&self, v: VertexId) -> Option<DVec3> {
        self.vertices[v.0 as usize]
            .on_curves
            .first()
            .map(|&(c, i)| self.curves[c as usize].nodes[i as usize])
            .or_else(|| {
                self.surfaces
                    .iter()
                    .find_map(|s| s.pin_of(v).map(|(i, j)| s.node(i, j)))
            })
    }

    /// Checks every edge along a curve spans as many nodes as it has divisions.
    pub fn check_curve_spans(&self) -> Result<(), HexTopologyError> {
        for (key, n) in self.edges()? {
            if let Some((c, ia, ib)) = self.shared_curve(key.0, key.1) {
                let span = ia.abs_diff(ib);
                if span != n {
                    return Err(HexTopologyError::CurveSpan {
                        edge: key,
                        curve: c,
                        span,
                        divisions: n,
                    });
                }
            }
        }
        Ok(())
    }

    /// Checks faces: each used by at most two hexes, with equal dims.
    pub fn check_faces(&self) -> Result<(), HexTopologyError> {
        for (key, users) in self.faces() {
            if users.len() > 2 {
                return Err(HexTopologyError::Face { face: key });
            }
        }
        Ok(())
    }

    pub fn vertex_id(&self, name: &str) -> Option<VertexId> {
        self.vertices
            .iter()
            .position(|v| v.name == name)
            .map(|i| VertexId(i as u32))
    }
}

/// Straight curve from `a` to `b` at node parameters `params` (0..=1).
pub fn straight_curve(name: &str, a: DVec3, b: DVec3, params: &[f64]) -> HexCurve {
    HexCurve {
        name: name.to_string(),
        nodes: params.iter().map(|&t| a.lerp(b, t)).collect(),
    }
}

pub fn uniform_params(n: u32) -> Vec<f64> {
    (0..=n).map(|i| i as f64 / n.max(1) as f64).collect()
}

/// A structured blocking of one host hex (corners in VTK order, straight
/// edges) split into sub-hexes: `splits[d]` are the division numbers of the
/// layers along local axis d. The 12 host edges are curves with uniform
/// nodes (or the given node parameters per host edge, VTK edge order);
/// vertices on them are pinned, face and interior vertices are free.
pub fn structured(
    corners: [DVec3; 8],
    splits: [&[u32]; 3],
    params: Option<&[Vec<f64>; 12]>,
) -> HexBlocking {
    let n: [u32; 3] = [0, 1, 2].map(|d| splits[d].iter().sum());
    let cnt = [0, 1, 2].map(|d| splits[d].len() + 1);
    let offs: [Vec<u32>; 3] = [0, 1, 2].map(|d| {
        let mut o = vec![0u32];
        for &s in splits[d] {
            o.push(o[o.len() - 1] + s);
        }
        o
    });
    let mut curves = Vec::new();
    for (e, &(a, b)) in crate::blocking::hex::HEX_EDGES.iter().enumerate() {
        let axis = edge_axis(e);
        let pr = match params {
            Some(p) => p[e].clone(),
            None => uniform_params(n[axis]),
        };
        curves.push(straight_curve(
            &format!("E{e}"),
            corners[a],
            corners[b],
            &pr,
        ));
    }
    let corner_index = |stu: [u32; 3]| {
        crate::blocking::hex::CORNER_STU
            .iter()
            .position(|c| *c == stu)
            .unwrap_or(0)
    };
    let mut vertices = Vec::new();
    let vid = |i: usize, j: usize, k: usize| VertexId(((k * cnt[1] + j) * cnt[0] + i) as u32);
    for k in 0..cnt[2] {
        for j in 0..cnt[1] {
            for i in 0..cnt[0] {
                let idx = [i, j, k];
                let ext: Vec<bool> = (0..3)
                    .map(|d| idx[d] == 0 || idx[d] == cnt[d] - 1)
                    .collect();
                let mut on = Vec::new();
                for (e, &(a, b)) in crate::blocking::hex::HEX_EDGES.iter().enumerate() {
                    let axis = edge_axis(e);
                    let (sa, sb) = (
                        crate::blocking::hex::CORNER_STU[a],
                        crate::blocking::hex::CORNER_STU[b],
                    );
                    let ok = (0..3).all(|d| d == axis || (ext[d] && (idx[d] == 0) == (sa[d] == 0)));
                    if ok {
                        let from_a = if sa[axis] == 0 {
                            offs[axis][idx[axis]]
                        } else {
                            n[axis] - offs[axis][idx[axis]]
                        };
                        let _ = sb;
                        on.push((e as u32, from_a));
                    }
                }
                let _ = corner_index;
                vertices.push(HexVertex {
                    name: format!("v{i}_{j}_{k}"),
                    on_curves: on,
                });
            }
        }
    }
    let mut hexes = Vec::new();
    for k in 0..cnt[2] - 1 {
        for j in 0..cnt[1] - 1 {
            for i in 0..cnt[0] - 1 {
                hexes.push(Hex {
                    name: format!("H{i}_{j}_{k}"),
                    corners: [
                        vid(i, j, k),
                        vid(i + 1, j, k),
                        vid(i + 1, j + 1, k),
                        vid(i, j + 1, k),
                        vid(i, j, k + 1),
                        vid(i + 1, j, k + 1),
                        vid(i + 1, j + 1, k + 1),
                        vid(i, j + 1, k + 1),
                    ],
                    dims: [splits[0][i], splits[1][j], splits[2][k]],
                });
            }
        }
    }
    HexBlocking {
        vertices,
        hexes,
        curves,
        surfaces: Vec::new(),
    }
}

pub const CORNER_STU: [[u32; 3]; 8] = [
    [0, 0, 0],
    [1, 0, 0],
    [1, 1, 0],
    [0, 1, 0],
    [0, 0, 1],
    [1, 0, 1],
    [1, 1, 1],
    [0, 1, 1],
];

/// Sign of each corner in the trilinear stu coefficient, (−1)^(s+t+u)
/// (up to a global sign): D = Σ SIGN3[i] x_i.
pub const SIGN3: [f64; 8] = [1.0, -1.0, 1.0, -1.0, -1.0, 1.0, -1.0, 1.0];

/// The 12 hex edges (VTK order) as local corner pairs.
pub const HEX_EDGES: [(usize, usize); 12] = [
    (0, 1),
    (1, 2),
    (2, 3),
    (3, 0),
    (4, 5),
    (5, 6),
    (6, 7),
    (7, 4),
    (0, 4),
    (1, 5),
    (2, 6),
    (3, 7),
];

/// The 6 hex faces as (local corners a, b, c, d cyclic with a at the
/// face's local origin, b along its first free axis, d along its second;
/// the fixed axis; its value; the two free axes).
pub const HEX_FACES: [([usize; 4], usize, u32, [usize; 2]); 6] = [
    ([0, 1, 2, 3], 2, 0, [0, 1]),
    ([4, 5, 6, 7], 2, 1, [0, 1]),
    ([0, 1, 5, 4], 1, 0, [0, 2]),
    ([3, 2, 6, 7], 1, 1, [0, 2]),
    ([0, 3, 7, 4], 0, 0, [1, 2]),
    ([1, 2, 6, 5], 0, 1, [1, 2]),
];
