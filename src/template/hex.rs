//! The paper's genuine 3D template (Fig. 16), docs/design.md §8.2–§8.3: `pair3d`.
//!
//! Host block corners C0..C7 in VTK order; O = C0. A plane through
//! X ∈ C0C1, Y ∈ C0C3, Z ∈ C0C4 cuts the block into the tetrahedron
//! O X Y Z and the cube-with-a-chip-off (faces: the cut triangle XYZ,
//! pentagons P_z = X C1 C2 C3 Y, P_y = X C1 C5 C4 Z, P_x = Y C3 C7 C4 Z,
//! squares S_x = C1 C2 C6 C5, S_y = C3 C2 C6 C7, S_z = C4 C5 C6 C7). Both
//! are split by 3D midpoint subdivision (body centre – face centres – edge
//! midpoints; one hex per polyhedron vertex: 4 + 10 = 14 hexes). The hex at
//! vertex v with edges e1, e2, e3 has the division along e_i equal to the
//! radial number of the face at v that does not contain e_i.
//!
//! Radial numbers: the faces in the plane x_d = 0 (tetrahedron side face
//! and chip pentagon; conformity on the cut face ties them) carry t_d, the
//! squares x_d = 1 carry s_d, the cut face c_t (tetrahedron side) and c_c
//! (chip side). Only c = c_t + c_c reaches the boundary, so the 12 edges
//! depend on 7 numbers `n = [t_x, t_y, t_z, s_x, s_y, s_z, c]`
//! (c_t = ⌊c/2⌋ unless split explicitly, 8 numbers):
//!
//! ```text
//! each direction d: the three edges not through O have N = t_d + s_d,
//!                   the edge through O has N = t_d + s_d + c
//! ```
//!
//! (VTK edge order: x edges 0 (through O), 2, 4, 6; y edges 3 (through O),
//! 1, 5, 7; z edges 8 (through O), 9, 10, 11.)
//!
//! Block vertices (index counted from the x_d = 0 end of the host edge):
//! O-edge d: e0X_d at t_d, X_d at t_d + c_t, eX_d at t_d + c_t + c_c;
//! other edges of direction d: a midpoint at t_d. Faces: on each plane
//! x_d = 0 the 2D pair vertices xt_d (triangle centre), xp_d (pentagon
//! centre), m_d (cut-edge midpoint); on each x_d = 1 the centre s_d.
//! Interior: bt, bc (body centres), fc (cut-face centre). The face x_d = 0
//! is the 2D `pair` (docs/design.md §3.3) with n = [t_a, t_b, c_t, c_c, s_a, s_b]
//! in its axes (a, b) = (x, y), (x, z), (y, z) for d = z, y, x.

use crate::blocking::hex::{straight_curve, uniform_params, Hex, HexBlocking, HexVertex};
use crate::blocking::hex::{CORNER_STU, HEX_EDGES};
use crate::blocking::VertexId;
use glam::DVec3;
use std::collections::BTreeMap;

/// Internal numbers of `pair3d`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Pair3d {
    /// Radial numbers of the faces in the planes x = 0, y = 0, z = 0.
    pub t: [u32; 3],
    /// Radial numbers of the squares x = 1, y = 1, z = 1.
    pub s: [u32; 3],
    /// Radial numbers to the cut face: tetrahedron side, chip side.
    pub cut: [u32; 2],
}

/// O-edge (through C0) of each direction, VTK edge index.
pub const O_EDGE: [usize; 3] = [0, 3, 8];
/// The other three edges of each direction.
pub const OTHER_EDGES: [[usize; 3]; 3] = [[2, 4, 6], [1, 5, 7], [9, 10, 11]];

#[derive(Debug, Clone, PartialEq)]
pub enum Pair3dError {
    /// Wrong count of numbers in `n = [...]`.
    Count(usize),
    /// A number that must be ≥ 1 (≥ 2 for the cut sum) is too small.
    TooSmall { name: &'static str, value: u32 },
    /// The external numbers cannot be met; with the nearest feasible ones.
    Infeasible { reason: String, nearest: [u32; 12] },
}

impl std::fmt::Display for Pair3dError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Pair3dError::Count(n) => write!(f, "pair3d takes 7 radial numbers [t_x, t_y, t_z, s_x, s_y, s_z, c] (or 8 with the cut split [.., c_t, c_c]), got {n}"),
            Pair3dError::TooSmall { name, value } => write!(f, "pair3d number {name} = {value} is too small ({name} must be at least {})", if *name == "c" { 2 } else { 1 }),
            Pair3dError::Infeasible { reason, nearest } => write!(f, "{reason}; nearest feasible divisions: {nearest:?}"),
        }
    }
}

impl Pair3d {
    /// From `[t_x, t_y, t_z, s_x, s_y, s_z, c]` or `[…, c_t, c_c]`.
    pub fn from_numbers(n: &[u32]) -> Result<Pair3d, Pair3dError> {
        let names = ["t_x", "t_y", "t_z", "s_x", "s_y", "s_z"];
        let (cut, extra) = match n.len() {
            7 => {
                if n[6] < 2 {
                    return Err(Pair3dError::TooSmall {
                        name: "c",
                        value: n[6],
                    });
                }
                ([n[6] / 2, n[6] - n[6] / 2], None)
            }
            8 => ([n[6], n[7]], Some(["c_t", "c_c"])),
            k => return Err(Pair3dError::Count(k)),
        };
        for (i, name) in names.iter().enumerate() {
            if n[i] < 1 {
                return Err(Pair3dError::TooSmall { name, value: n[i] });
            }
        }
        if let Some(nm) = extra {
            for k in 0..2 {
                if cut[k] < 1 {
                    return Err(Pair3dError::TooSmall {
                        name: nm[k],
                        value: cut[k],
                    });
                }
            }
        }
        Ok(Pair3d {
            t: [n[0], n[1], n[2]],
            s: [n[3], n[4], n[5]],
            cut,
        })
    }

    pub fn radial(&self) -> Vec<u32> {
        vec![
            self.t[0],
            self.t[1],
            self.t[2],
            self.s[0],
            self.s[1],
            self.s[2],
            self.cut[0] + self.cut[1],
        ]
    }

    pub fn c(&self) -> u32 {
        self.cut[0] + self.cut[1]
    }

    /// The 12 external divisions, VTK edge order.
    pub fn external(&self) -> [u32; 12] {
        let mut n = [0u32; 12];
        for d in 0..3 {
            let nd = self.t[d] + self.s[d];
            n[O_EDGE[d]] = nd + self.c();
            for &e in &OTHER_EDGES[d] {
                n[e] = nd;
            }
        }
        n
    }

    /// Every internal vector (t_d ≥ 1, s_d ≥ 1, c_t, c_c ≥ 1) meeting `ext`.
    pub fn family(ext: &[u32; 12]) -> Result<Vec<Pair3d>, Pair3dError> {
        let mut nd = [0u32; 3];
        let mut cs = [0i64; 3];
        let axis = ["x", "y", "z"];
        for d in 0..3 {
            let o = OTHER_EDGES[d].map(|e| ext[e]);
            if o[0] != o[1] || o[1] != o[2] {
                return Err(Pair3dError::Infeasible {
                    reason: format!("the three {} edges not through C0 (edges {:?}) must have equal divisions, got {:?}", axis[d], OTHER_EDGES[d], o),
                    nearest: nearest(ext),
                });
            }
            nd[d] = o[0];
            cs[d] = ext[O_EDGE[d]] as i64 - o[0] as i64;
        }
        if cs[0] != cs[1] || cs[1] != cs[2] {
            return Err(Pair3dError::Infeasible {
                reason: format!("each edge through C0 must exceed its parallel edges by the same cut sum c; the excesses are x {}, y {}, z {}", cs[0], cs[1], cs[2]),
                nearest: nearest(ext),
            });
        }
        if cs[0] < 2 {
            return Err(Pair3dError::Infeasible {
                reason: format!(
                    "the edges through C0 must exceed their parallel edges by c ≥ 2, got {}",
                    cs[0]
                ),
                nearest: nearest(ext),
            });
        }
        if let Some(d) = (0..3).find(|&d| nd[d] < 2) {
            return Err(Pair3dError::Infeasible {
                reason: format!(
                    "the {} edges need at least 2 divisions (t + s, both ≥ 1), got {}",
                    axis[d], nd[d]
                ),
                nearest: nearest(ext),
            });
        }
        let c = cs[0] as u32;
        let mut out = Vec::new();
        for tx in 1..nd[0] {
            for ty in 1..nd[1] {
                for tz in 1..nd[2] {
                    for ct in 1..c {
                        out.push(Pair3d {
                            t: [tx, ty, tz],
                            s: [nd[0] - tx, nd[1] - ty, nd[2] - tz],
                            cut: [ct, c - ct],
                        });
                    }
                }
            }
        }
        Ok(out)
    }

    /// Hexes of the fine mesh, without the edge meshes (the element cap is
    /// checked before up to 12 × 10^7 edge nodes are allocated): the
    /// blocking on a unit cube with two-node edges, whose sub-block
    /// dimensions are those of the real one.
    pub fn elements(&self) -> u64 {
        let skeleton: [Vec<f64>; 12] = std::array::from_fn(|_| vec![0.0, 1.0]);
        let unit = CORNER_STU.map(|c| DVec3::new(c[0] as f64, c[1] as f64, c[2] as f64));
        self.blocking(unit, Some(&skeleton)).elements()
    }

    /// The 14-hex blocking on the host hex `corners` (VTK order, straight
    /// edges) with node parameters per host edge (uniform if None).
    pub fn blocking(&self, corners: [DVec3; 8], params: Option<&[Vec<f64>; 12]>) -> HexBlocking {
        let ext = self.external();
        let curves = HEX_EDGES
            .iter()
            .enumerate()
            .map(|(e, &(a, b))| {
                let pr = match params {
                    Some(p) => p[e].clone(),
                    None => uniform_params(ext[e]),
                };
                straight_curve(&format!("E{e}"), corners[a], corners[b], &pr)
            })
            .collect();
        let verts = self.vertex_table();
        let index: BTreeMap<&str, usize> = verts
            .iter()
            .enumerate()
            .map(|(i, v)| (v.0.as_str(), i))
            .collect();
        let mut hexes = Vec::new();
        for (poly, body, tag) in self.polyhedra() {
            polyhedron_hexes(&poly, body, tag, &index, &mut hexes);
        }
        let vertices = verts
            .iter()
            .map(|(name, on)| HexVertex {
                name: name.clone(),
                on_curves: on.iter().map(|&(e, k)| curve_index(&ext, e, k)).collect(),
            })
            .collect();
        HexBlocking {
            vertices,
            hexes,
            curves,
            surfaces: Vec::new(),
        }
    }

    /// The block vertices in order: name and [(host edge, node index from
    /// the edge's x_d = 0 end)].
    fn vertex_table(&self) -> Vec<(String, Vec<(usize, u32)>)> {
        let ext = self.external();
        let mut verts: Vec<(String, Vec<(usize, u32)>)> = Vec::new();
        for (c, stu) in CORNER_STU.iter().enumerate() {
            let mut on = Vec::new();
            for (e, &(a, b)) in HEX_EDGES.iter().enumerate() {
                if a == c || b == c {
                    let d = dir_of(e);
                    on.push((e, if stu[d] == 0 { 0 } else { ext[e] }));
                }
            }
            verts.push((format!("C{c}"), on));
        }
        let end_corner = [1usize, 3, 4];
        for d in 0..3 {
            let e = O_EDGE[d];
            let x = CUT_NAMES[d];
            verts.push((format!("e0{x}"), vec![(e, self.t[d])]));
            verts.push((x.to_string(), vec![(e, self.t[d] + self.cut[0])]));
            verts.push((
                format!("e{x}{}", end_corner[d]),
                vec![(e, self.t[d] + self.c())],
            ));
            for &e in &OTHER_EDGES[d] {
                let (a, b) = HEX_EDGES[e];
                verts.push((format!("e{}{}", a.min(b), a.max(b)), vec![(e, self.t[d])]));
            }
        }
        for name in [
            "xt_x", "xt_y", "xt_z", "xp_x", "xp_y", "xp_z", "m_x", "m_y", "m_z", "s_x", "s_y",
            "s_z", "bt", "bc", "fc",
        ] {
            verts.push((name.to_string(), vec![]));
        }
        verts
    }

    /// The tetrahedron and the chip: their faces with centre and radial
    /// number, body centre and the name tag of their hexes.
    fn polyhedra(&self) -> [(Vec<PolyFace>, &'static str, &'static str); 2] {
        let [tx, ty, tz] = self.t;
        let [sx, sy, sz] = self.s;
        let [ct, cc] = self.cut;
        let tet: Vec<PolyFace> = vec![
            (vec!["X", "Y", "Z"], "fc", ct),
            (vec!["C0", "X", "Y"], "xt_z", tz),
            (vec!["C0", "X", "Z"], "xt_y", ty),
            (vec!["C0", "Y", "Z"], "xt_x", tx),
        ];
        let chip: Vec<PolyFace> = vec![
            (vec!["X", "Y", "Z"], "fc", cc),
            (vec!["X", "C1", "C2", "C3", "Y"], "xp_z", tz),
            (vec!["X", "C1", "C5", "C4", "Z"], "xp_y", ty),
            (vec!["Y", "C3", "C7", "C4", "Z"], "xp_x", tx),
            (vec!["C1", "C2", "C6", "C5"], "s_x", sx),
            (vec!["C3", "C2", "C6", "C7"], "s_y", sy),
            (vec!["C4", "C5", "C6", "C7"], "s_z", sz),
        ];
        [(tet, "bt", "T"), (chip, "bc", "K")]
    }
}

/// A face of a polyhedron: its vertices (cyclic), its centre vertex and
/// its radial number.
type PolyFace = (Vec<&'static str>, &'static str, u32);

/// Names of the cut points on the O-edges.
const CUT_NAMES: [&str; 3] = ["X", "Y", "Z"];

/// Direction of VTK edge `e` in the host frame.
fn dir_of(e: usize) -> usize {
    let (a, b) = HEX_EDGES[e];
    (0..3)
        .find(|&d| CORNER_STU[a][d] != CORNER_STU[b][d])
        .unwrap_or(crate::blocking::hex::edge_axis(e))
}

/// (curve, the curve's own node index) of node `k` counted from the x_d = 0
/// end of host edge `e`.
fn curve_index(ext: &[u32; 12], e: usize, k: u32) -> (u32, u32) {
    let d = dir_of(e);
    let a = HEX_EDGES[e].0;
    let k = if CORNER_STU[a][d] == 0 { k } else { ext[e] - k };
    (e as u32, k)
}

/// Nominal position of a polyhedron vertex (unit cube, cut points at 1/2),
/// for orientation.
fn nominal(n: &str) -> DVec3 {
    match n {
        "X" => DVec3::new(0.5, 0.0, 0.0),
        "Y" => DVec3::new(0.0, 0.5, 0.0),
        "Z" => DVec3::new(0.0, 0.0, 0.5),
        _ => {
            let c: usize = n[1..].parse().unwrap_or(0);
            let s = CORNER_STU[c];
            DVec3::new(s[0] as f64, s[1] as f64, s[2] as f64)
        }
    }
}

/// The block vertex at the midpoint of polyhedron edge a–b.
fn mid(a: &str, b: &str) -> String {
    let (a, b) = if a <= b { (a, b) } else { (b, a) };
    match (a, b) {
        ("C0", x) if CUT_NAMES.contains(&x) => format!("e0{x}"),
        ("C1", "X") => "eX1".into(),
        ("C3", "Y") => "eY3".into(),
        ("C4", "Z") => "eZ4".into(),
        ("X", "Y") => "m_z".into(),
        ("X", "Z") => "m_y".into(),
        ("Y", "Z") => "m_x".into(),
        _ => {
            let (i, j): (usize, usize) = (a[1..].parse().unwrap_or(0), b[1..].parse().unwrap_or(0));
            format!("e{}{}", i.min(j), i.max(j))
        }
    }
}

/// The hexes of one polyhedron (3D midpoint subdivision): one per vertex,
/// in vertex-table order.
fn polyhedron_hexes(
    poly: &[PolyFace],
    body: &str,
    tag: &str,
    index: &BTreeMap<&str, usize>,
    hexes: &mut Vec<Hex>,
) {
    let mut pv: Vec<&str> = poly.iter().flat_map(|f| f.0.iter().copied()).collect();
    pv.sort_unstable();
    pv.dedup();
    // deterministic: polyhedron vertices in vertex-table order
    pv.sort_by_key(|n| index[*n]);
    for v in pv {
        hexes.push(vertex_hex(poly, v, body, tag, index));
    }
}

/// The hex at polyhedron vertex `v`: corner 0 at v, its three edges to the
/// edge midpoints (right-handed), the face centres between them and the
/// body centre opposite; the division along each edge is the radial number
/// of the face at v that does not contain it.
fn vertex_hex(
    poly: &[PolyFace],
    v: &str,
    body: &str,
    tag: &str,
    index: &BTreeMap<&str, usize>,
) -> Hex {
    let at_v: Vec<&PolyFace> = poly.iter().filter(|f| f.0.contains(&v)).collect();
    let mut nbrs: Vec<&str> = Vec::new();
    for f in &at_v {
        let k = f.0.len();
        let i = f.0.iter().position(|x| *x == v).unwrap_or(0);
        for w in [f.0[(i + 1) % k], f.0[(i + k - 1) % k]] {
            if !nbrs.contains(&w) {
                nbrs.push(w);
            }
        }
    }
    let (pv0, p1, p2, p3) = (
        nominal(v),
        nominal(nbrs[0]),
        nominal(nbrs[1]),
        nominal(nbrs[2]),
    );
    if (p1 - pv0).cross(p2 - pv0).dot(p3 - pv0) < 0.0 {
        nbrs.swap(0, 1);
    }
    let face_with = |a: &str, b: &str| -> &PolyFace {
        at_v.iter()
            .find(|f| f.0.contains(&a) && f.0.contains(&b))
            .copied()
            .unwrap_or(at_v[0])
    };
    let (w1, w2, w3) = (nbrs[0], nbrs[1], nbrs[2]);
    let (f12, f13, f23) = (face_with(w1, w2), face_with(w1, w3), face_with(w2, w3));
    let id = |n: &str| VertexId(index[n] as u32);
    Hex {
        name: format!("{tag}_{v}"),
        corners: [
            id(v),
            id(&mid(v, w1)),
            id(f12.1),
            id(&mid(v, w2)),
            id(&mid(v, w3)),
            id(f13.1),
            id(body),
            id(f23.1),
        ],
        dims: [f23.2, f13.2, f12.2],
    }
}

/// The nearest feasible external numbers (means per direction, c ≥ 2).
pub fn nearest(ext: &[u32; 12]) -> [u32; 12] {
    let mut nd = [0u32; 3];
    let mut c = 0.0;
    for d in 0..3 {
        let m = OTHER_EDGES[d].iter().map(|&e| ext[e] as f64).sum::<f64>() / 3.0;
        nd[d] = (m.round() as u32).max(2);
        c += (ext[O_EDGE[d]] as f64 - nd[d] as f64) / 3.0;
    }
    let c = (c.round().max(2.0)) as u32;
    let mut out = [0u32; 12];
    for d in 0..3 {
        out[O_EDGE[d]] = nd[d] + c;
        for &e in &OTHER_EDGES[d] {
            out[e] = nd[d];
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn elements_without_edge_meshes_match_the_blocking() {
        for n in [
            [4, 3, 3, 3, 4, 3, 4],
            [1, 1, 1, 1, 1, 1, 2],
            [2, 5, 1, 3, 2, 7, 5],
        ] {
            let p = Pair3d::from_numbers(&n).expect("valid numbers");
            let unit = CORNER_STU.map(|c| DVec3::new(c[0] as f64, c[1] as f64, c[2] as f64));
            assert_eq!(p.elements(), p.blocking(unit, None).elements(), "{n:?}");
        }
    }
}
