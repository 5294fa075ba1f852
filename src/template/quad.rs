//! Templates as data: each is a list of block vertices (corner, on an edge
//! at a node index given as a sum of internal division numbers, or
//! interior) and quad sub-blocks whose dims are internal numbers. One
//! instantiation routine turns any template, orientation and internal
//! vector into a `Blocking` for the general solver; zero division numbers
//! merge vertices and drop sub-blocks there (docs/design.md §2.6).

use crate::blocking::{BlockVertex, Blocking, Curve, CurveId, SubBlock, VertexId};
use std::collections::BTreeMap;

/// Where a template vertex lies, in the template's own labelling.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Place {
    Corner(u8),
    /// On template edge `e`, at the node index Σ n[i] for i in the list.
    Edge(u8, &'static [usize]),
    Interior,
}

#[derive(Debug, Clone, Copy)]
pub struct SubBlockDef {
    pub name: &'static str,
    pub corners: [&'static str; 4],
    /// Internal numbers giving (|v0 v1|, |v0 v3|).
    pub dims: [usize; 2],
}

#[derive(Debug)]
pub struct TemplateDef {
    pub name: &'static str,
    pub summary: &'static str,
    /// Names of the internal numbers of the full layout.
    pub params: &'static [&'static str],
    /// Internal numbers fixed by this template (e.g. zeros of refine3).
    pub fixed: &'static [(usize, u32)],
    /// Number of block sides the template is laid out on.
    pub sides: usize,
    /// N_k = Σ n[i], template edge order (one entry per side).
    pub external: &'static [&'static [usize]],
    pub vertices: &'static [(&'static str, Place)],
    pub sub_blocks: &'static [SubBlockDef],
}

macro_rules! sb {
    ($name:literal, [$a:literal, $b:literal, $c:literal, $d:literal], [$x:expr, $y:expr]) => {
        SubBlockDef {
            name: $name,
            corners: [$a, $b, $c, $d],
            dims: [$x, $y],
        }
    };
}

/// A single structured block: n = [a, b], N = [a, b, a, b].
pub static REGULAR: TemplateDef = TemplateDef {
    name: "regular",
    summary: "one structured sub-block (no singularities)",
    params: &["n0", "n1"],
    fixed: &[],
    sides: 4,
    external: &[&[0], &[1], &[0], &[1]],
    vertices: &[
        ("C0", Place::Corner(0)),
        ("C1", Place::Corner(1)),
        ("C2", Place::Corner(2)),
        ("C3", Place::Corner(3)),
    ],
    sub_blocks: &[sb!("S", ["C0", "C1", "C2", "C3"], [0, 1])],
};

const PAIR_VERTICES: &[(&str, Place)] = &[
    ("C0", Place::Corner(0)),
    ("C1", Place::Corner(1)),
    ("C2", Place::Corner(2)),
    ("C3", Place::Corner(3)),
    ("b1", Place::Edge(0, &[0])),
    ("P", Place::Edge(0, &[0, 2])),
    ("p1", Place::Edge(0, &[0, 2, 3])),
    ("p2", Place::Edge(1, &[1])),
    ("p3", Place::Edge(2, &[4])),
    ("p4", Place::Edge(3, &[5])),
    ("Q", Place::Edge(3, &[5, 3])),
    ("b0", Place::Edge(3, &[5, 3, 2])),
    ("xt", Place::Interior),
    ("xp", Place::Interior),
    ("m", Place::Interior),
];

const PAIR_SUB_BLOCKS: &[SubBlockDef] = &[
    sb!("T0", ["xt", "b0", "C0", "b1"], [0, 1]),
    sb!("T1", ["xt", "b1", "P", "m"], [1, 2]),
    sb!("T2", ["xt", "m", "Q", "b0"], [2, 0]),
    sb!("P0", ["xp", "m", "P", "p1"], [3, 1]),
    sb!("P1", ["xp", "p1", "C1", "p2"], [1, 4]),
    sb!("P2", ["xp", "p2", "C2", "p3"], [4, 5]),
    sb!("P3", ["xp", "p3", "C3", "p4"], [5, 0]),
    sb!("P4", ["xp", "p4", "Q", "m"], [0, 3]),
];

const PAIR_EXTERNAL: &[&[usize]] = &[&[0, 2, 3, 4], &[1, 5], &[0, 4], &[1, 2, 3, 5]];
const SIX: &[&str] = &["n0", "n1", "n2", "n3", "n4", "n5"];

/// Paper Fig. 2: a 3-valent/5-valent pair, directly connected (docs/design.md §3.3).
pub static PAIR: TemplateDef = TemplateDef {
    name: "pair",
    summary: "singularity pair, directly connected (paper Fig. 2)",
    params: SIX,
    fixed: &[],
    sides: 4,
    external: PAIR_EXTERNAL,
    vertices: PAIR_VERTICES,
    sub_blocks: PAIR_SUB_BLOCKS,
};

/// Paper Fig. 14: a pair that is not directly connected (docs/design.md §3.4).
pub static PAIR_APART: TemplateDef = TemplateDef {
    name: "pair_apart",
    summary: "singularity pair, not directly connected (paper Fig. 14)",
    params: SIX,
    fixed: &[],
    sides: 4,
    external: &[&[0, 1, 2, 3], &[5, 1, 4], &[3, 0], &[4, 2, 5]],
    vertices: &[
        ("C0", Place::Corner(0)),
        ("C1", Place::Corner(1)),
        ("C2", Place::Corner(2)),
        ("C3", Place::Corner(3)),
        ("c1", Place::Edge(0, &[0])),
        ("mb", Place::Edge(0, &[0, 1])),
        ("c2", Place::Edge(0, &[0, 1, 2])),
        ("d1", Place::Edge(1, &[5])),
        ("e1", Place::Edge(1, &[5, 1])),
        ("e2", Place::Edge(2, &[3])),
        ("e3", Place::Edge(3, &[4])),
        ("d4", Place::Edge(3, &[4, 2])),
        ("xt", Place::Interior),
        ("xp", Place::Interior),
        ("u", Place::Interior),
        ("w", Place::Interior),
    ],
    sub_blocks: &[
        sb!("M", ["xt", "u", "xp", "w"], [2, 1]),
        sb!("T1", ["xt", "w", "c1", "mb"], [1, 5]),
        sb!("T2", ["xt", "mb", "c2", "u"], [5, 2]),
        sb!("F1", ["u", "c2", "C1", "d1"], [5, 3]),
        sb!("P1", ["xp", "u", "d1", "e1"], [1, 3]),
        sb!("P2", ["xp", "e1", "C2", "e2"], [3, 4]),
        sb!("P3", ["xp", "e2", "C3", "e3"], [4, 0]),
        sb!("P4", ["xp", "e3", "d4", "w"], [0, 2]),
        sb!("F2", ["w", "d4", "C0", "c1"], [0, 5]),
    ],
};

/// Paper Fig. 18 middle: `pair` with n4 = n5 = 0 (Schneiders' 3-refinement).
pub static REFINE3: TemplateDef = TemplateDef {
    name: "refine3",
    summary: "3-refinement: pair with n4 = n5 = 0 (paper Fig. 18)",
    params: SIX,
    fixed: &[(4, 0), (5, 0)],
    sides: 4,
    external: PAIR_EXTERNAL,
    vertices: PAIR_VERTICES,
    sub_blocks: PAIR_SUB_BLOCKS,
};

/// Paper Fig. 18 right: `pair` with n2 = n4 = n5 = 0 (2-refinement).
pub static REFINE2: TemplateDef = TemplateDef {
    name: "refine2",
    summary: "2-refinement: pair with n2 = n4 = n5 = 0 (paper Fig. 18)",
    params: SIX,
    fixed: &[(2, 0), (4, 0), (5, 0)],
    sides: 4,
    external: PAIR_EXTERNAL,
    vertices: PAIR_VERTICES,
    sub_blocks: PAIR_SUB_BLOCKS,
};

/// Paper Fig. 19: `pair` with n2 = n3 = 0 (structured quadtree split).
pub static QUADTREE: TemplateDef = TemplateDef {
    name: "quadtree",
    summary: "quadtree split: pair with n2 = n3 = 0 (paper Fig. 19)",
    params: SIX,
    fixed: &[(2, 0), (3, 0)],
    sides: 4,
    external: PAIR_EXTERNAL,
    vertices: PAIR_VERTICES,
    sub_blocks: PAIR_SUB_BLOCKS,
};

pub static TEMPLATES: &[&TemplateDef] = &[&PAIR, &PAIR_APART, &REFINE3, &REFINE2, &QUADTREE];

fn leak<T>(v: Vec<T>) -> &'static [T] {
    Box::leak(v.into_boxed_slice())
}

/// Li's midpoint subdivision of a convex k-sided block (paper §2): the
/// centre x joined to a point b_r on every edge r, one quad per corner.
/// Radial numbers n_r (x to b_r); edge r (corner r → r+1) has
/// N_r = n_(r−1) + n_(r+1), with b_r at node index n_(r−1). The quad at
/// corner r+1 is (x, b_r, C_(r+1), b_(r+1)) with dims (n_r, n_(r+1)) — the
/// paper's weight 1/(n_r n_(r+1)). Generated once per k and kept.
pub fn midpoint(k: usize) -> &'static TemplateDef {
    use std::collections::BTreeMap as Map;
    use std::sync::{Mutex, OnceLock};
    static CACHE: OnceLock<Mutex<Map<usize, &'static TemplateDef>>> = OnceLock::new();
    let cache = CACHE.get_or_init(|| Mutex::new(Map::new()));
    let mut guard = match cache.lock() {
        Ok(g) => g,
        Err(p) => p.into_inner(),
    };
    if let Some(d) = guard.get(&k) {
        return d;
    }
    let name = |s: String| -> &'static str { Box::leak(s.into_boxed_str()) };
    let params: Vec<&'static str> = (0..k).map(|r| name(format!("n{r}"))).collect();
    let external: Vec<&'static [usize]> = (0..k)
        .map(|r| leak(vec![(r + k - 1) % k, (r + 1) % k]))
        .collect();
    let mut vertices: Vec<(&'static str, Place)> = (0..k)
        .map(|r| (name(format!("C{r}")), Place::Corner(r as u8)))
        .collect();
    for r in 0..k {
        vertices.push((
            name(format!("b{r}")),
            Place::Edge(r as u8, leak(vec![(r + k - 1) % k])),
        ));
    }
    vertices.push(("x", Place::Interior));
    let sub_blocks: Vec<SubBlockDef> = (0..k)
        .map(|r| SubBlockDef {
            name: name(format!("Q{}", (r + 1) % k)),
            corners: [
                "x",
                vertices[k + r].0,
                vertices[(r + 1) % k].0,
                vertices[k + (r + 1) % k].0,
            ],
            dims: [r, (r + 1) % k],
        })
        .collect();
    let def: &'static TemplateDef = Box::leak(Box::new(TemplateDef {
        name: "midpoint",
        summary: "midpoint subdivision of a k-sided block (Li's method, paper §2)",
        params: leak(params),
        fixed: &[],
        sides: k,
        external: leak(external),
        vertices: leak(vertices),
        sub_blocks: leak(sub_blocks),
    }));
    guard.insert(k, def);
    def
}

pub fn find(name: &str) -> Option<&'static TemplateDef> {
    TEMPLATES.iter().copied().find(|t| t.name == name)
}

impl TemplateDef {
    /// Indices of the internal numbers the user gives (all but the fixed).
    pub fn free_params(&self) -> Vec<usize> {
        (0..self.params.len())
            .filter(|i| !self.fixed.iter().any(|(j, _)| j == i))
            .collect()
    }

    /// The full internal vector from the user's free values.
    pub fn expand(&self, free: &[u32]) -> Vec<u32> {
        let mut n = vec![0; self.params.len()];
        for (&i, &v) in self.free_params().iter().zip(free) {
            n[i] = v;
        }
        for &(i, v) in self.fixed {
            n[i] = v;
        }
        n
    }

    /// External numbers in the template's own edge order.
    pub fn external_numbers(&self, n: &[u32]) -> Vec<u32> {
        self.external
            .iter()
            .map(|terms| terms.iter().map(|&i| n[i]).sum())
            .collect()
    }

    /// Human form of the relation N_k = n_i + n_j …
    pub fn external_formula(&self, k: usize) -> String {
        let terms: Vec<&str> = self.external[k].iter().map(|&i| self.params[i]).collect();
        format!("N{k} = {}", terms.join(" + "))
    }

    pub fn elements(&self, n: &[u32]) -> u64 {
        self.sub_blocks
            .iter()
            .map(|s| n[s.dims[0]] as u64 * n[s.dims[1]] as u64)
            .sum()
    }
}

/// How a template is placed on its host block: the template's corner 0
/// goes to block corner `corner`; `mirror` reverses the winding.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Orientation {
    pub corner: u8,
    pub mirror: bool,
    /// Number of sides of the host block (4 for quads).
    pub sides: u8,
}

impl Default for Orientation {
    fn default() -> Self {
        Orientation {
            corner: 0,
            mirror: false,
            sides: 4,
        }
    }
}

impl Orientation {
    pub fn new(corner: u8, mirror: bool, sides: usize) -> Orientation {
        Orientation {
            corner,
            mirror,
            sides: sides as u8,
        }
    }

    /// Every orientation on a block with `sides` sides: unmirrored corners
    /// 0.. first, then mirrored.
    pub fn all(sides: usize) -> impl Iterator<Item = Orientation> {
        (0..2 * sides).map(move |i| Orientation::new((i % sides) as u8, i >= sides, sides))
    }

    /// Block corner of template corner `c`.
    pub fn block_corner(&self, c: u8) -> u8 {
        let k = self.sides;
        if self.mirror {
            (self.corner + k - c % k) % k
        } else {
            (self.corner + c) % k
        }
    }

    /// Block edge of template edge `e`, and whether it is traversed
    /// backwards.
    pub fn block_edge(&self, e: u8) -> (u8, bool) {
        let k = self.sides;
        if self.mirror {
            ((self.corner + 2 * k - e % k - 1) % k, true)
        } else {
            ((self.corner + e) % k, false)
        }
    }

    /// External numbers in block edge order from template-order ones.
    pub fn to_block(&self, template_external: &[u32]) -> Vec<u32> {
        let mut out = vec![0; template_external.len()];
        for (e, &n) in template_external.iter().enumerate() {
            out[self.block_edge(e as u8).0 as usize] = n;
        }
        out
    }

    /// Template-order external numbers from block-order ones.
    pub fn from_block(&self, block_external: &[u32]) -> Vec<u32> {
        (0..block_external.len())
            .map(|e| block_external[self.block_edge(e as u8).0 as usize])
            .collect()
    }
}

impl std::fmt::Display for Orientation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "corner = {}", self.corner)?;
        if self.mirror {
            write!(f, ", mirror = true")?;
        }
        Ok(())
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum InstantiateError {
    /// Zero division numbers would merge two vertices pinned at different
    /// boundary nodes.
    MergeConflict { a: String, b: String },
    /// A curve has the wrong number of divisions for the template.
    CurveDivisions {
        edge: usize,
        expected: u32,
        got: u32,
    },
    /// Every sub-block vanished.
    Empty,
}

/// Builds the blocking for `def` with full internal vector `n` on a host
/// block whose four boundary curves (block edge order) are given.
pub fn instantiate(
    def: &TemplateDef,
    n: &[u32],
    orient: Orientation,
    curves: &[Curve],
) -> Result<Blocking, InstantiateError> {
    let ext = orient.to_block(&def.external_numbers(n));
    for k in 0..def.sides {
        if curves[k].divisions() != ext[k] {
            return Err(InstantiateError::CurveDivisions {
                edge: k,
                expected: ext[k],
                got: curves[k].divisions(),
            });
        }
    }
    let inst = Instance {
        def,
        n,
        orient,
        index: def
            .vertices
            .iter()
            .enumerate()
            .map(|(i, (name, _))| (*name, i))
            .collect(),
        ext,
    };
    let (class_of, members) = inst.merged_classes();
    let vertices = inst.merged_vertices(&members, curves)?;
    let sub_blocks = inst.sub_blocks(&class_of);
    if sub_blocks.is_empty() {
        return Err(InstantiateError::Empty);
    }
    Ok(Blocking {
        vertices,
        sub_blocks,
        curves: curves.to_vec(),
    })
}

/// A template with its internal vector and orientation, being instantiated.
struct Instance<'a> {
    def: &'a TemplateDef,
    n: &'a [u32],
    orient: Orientation,
    /// External numbers, block edge order.
    ext: Vec<u32>,
    /// Template vertex index by name.
    index: BTreeMap<&'static str, usize>,
}

impl Instance<'_> {
    /// Template vertices joined by zero-division sides: the class of each
    /// (classes numbered by their first vertex, in template order) and the
    /// members of each class.
    fn merged_classes(&self) -> (Vec<usize>, Vec<Vec<usize>>) {
        let nv = self.def.vertices.len();
        let mut classes = crate::union_find::UnionFind::new(nv);
        for s in self.def.sub_blocks {
            for k in 0..4 {
                if self.n[s.dims[k % 2]] == 0 {
                    classes.union(self.index[s.corners[k]], self.index[s.corners[(k + 1) % 4]]);
                }
            }
        }
        let mut class_of = vec![usize::MAX; nv];
        let mut members: Vec<Vec<usize>> = Vec::new();
        for (i, r) in classes.roots().into_iter().enumerate() {
            if class_of[r] == usize::MAX {
                class_of[r] = members.len();
                members.push(vec![]);
            }
            class_of[i] = class_of[r];
            members[class_of[r]].push(i);
        }
        (class_of, members)
    }

    /// One block vertex per class: the members' names joined by `=`, pinned
    /// on every curve node any member is on. Members pinned at different
    /// boundary nodes cannot merge.
    fn merged_vertices(
        &self,
        members: &[Vec<usize>],
        curves: &[Curve],
    ) -> Result<Vec<BlockVertex>, InstantiateError> {
        let host_size = host_size(&curves[..self.def.sides]);
        let mut vertices = Vec::with_capacity(members.len());
        for ms in members {
            let names: Vec<&str> = ms.iter().map(|&i| self.def.vertices[i].0).collect();
            let mut vertex = BlockVertex {
                name: names.join("="),
                on_curves: vec![],
            };
            let mut first_pin: Option<(usize, glam::DVec2)> = None;
            for &i in ms {
                for (cid, idx) in self.on_curves(&self.def.vertices[i].1) {
                    let p = curves[cid.0 as usize].nodes[idx as usize];
                    match first_pin {
                        None => first_pin = Some((i, p)),
                        Some((j, q)) => {
                            let scale =
                                1e-9 * host_size + 64.0 * f64::EPSILON * q.abs().max_element();
                            if (p - q).length() > scale {
                                return Err(InstantiateError::MergeConflict {
                                    a: self.def.vertices[j].0.to_string(),
                                    b: self.def.vertices[i].0.to_string(),
                                });
                            }
                        }
                    }
                    if !vertex.on_curves.contains(&(cid, idx)) {
                        vertex.on_curves.push((cid, idx));
                    }
                }
            }
            vertex.on_curves.sort();
            vertices.push(vertex);
        }
        Ok(vertices)
    }

    /// Curve memberships of a template vertex, in block labelling.
    fn on_curves(&self, place: &Place) -> Vec<(CurveId, u32)> {
        let (orient, ext, sides) = (self.orient, &self.ext, self.def.sides);
        match *place {
            Place::Corner(c) => {
                let bc = orient.block_corner(c) as usize;
                let prev = (bc + sides - 1) % sides;
                vec![(CurveId(bc as u32), 0), (CurveId(prev as u32), ext[prev])]
            }
            Place::Edge(e, terms) => {
                let (be, rev) = orient.block_edge(e);
                let t: u32 = terms.iter().map(|&i| self.n[i]).sum();
                let idx = if rev { ext[be as usize] - t } else { t };
                let be = be as usize;
                // a vertex at an edge's end is also on the neighbouring edge
                if idx == 0 {
                    let prev = (be + sides - 1) % sides;
                    vec![(CurveId(be as u32), 0), (CurveId(prev as u32), ext[prev])]
                } else if idx == ext[be] {
                    let next = (be + 1) % sides;
                    vec![(CurveId(next as u32), 0), (CurveId(be as u32), idx)]
                } else {
                    vec![(CurveId(be as u32), idx)]
                }
            }
            Place::Interior => vec![],
        }
    }

    /// The sub-blocks left with both dims non-zero, corners on the merged
    /// vertices (kept counter-clockwise under a mirror).
    fn sub_blocks(&self, class_of: &[usize]) -> Vec<SubBlock> {
        let mut sub_blocks = Vec::new();
        for s in self.def.sub_blocks {
            let mut dims = [self.n[s.dims[0]], self.n[s.dims[1]]];
            if dims[0] == 0 || dims[1] == 0 {
                continue;
            }
            let mut corners = s.corners.map(|c| VertexId(class_of[self.index[c]] as u32));
            if self.orient.mirror {
                // reflection reverses the winding: keep corners counter-clockwise
                corners = [corners[0], corners[3], corners[2], corners[1]];
                dims = [dims[1], dims[0]];
            }
            sub_blocks.push(SubBlock {
                name: s.name.to_string(),
                corners,
                dims,
            });
        }
        sub_blocks
    }
}

/// The host block's size (largest distance between side starts), for
/// tolerances relative to it.
fn host_size(sides: &[Curve]) -> f64 {
    let ends: Vec<glam::DVec2> = sides
        .iter()
        .filter_map(|c| c.nodes.first().copied())
        .collect();
    ends.iter()
        .flat_map(|a| ends.iter().map(move |b| (a.x - b.x).hypot(a.y - b.y)))
        .fold(0.0, f64::max)
}

impl PartialEq for TemplateDef {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_fig8_external_numbers_and_elements() {
        let n = [4, 3, 1, 4, 3, 3];
        assert_eq!(PAIR.external_numbers(&n), [12, 6, 7, 11]);
        assert_eq!(PAIR.elements(&n), 77);
    }

    #[test]
    fn pair_apart_solution_formulas() {
        let n = [2, 3, 1, 4, 2, 1];
        let e: Vec<i64> = PAIR_APART
            .external_numbers(&n)
            .iter()
            .map(|&x| x as i64)
            .collect();
        let [n0, n1, n2, n3] = [e[0], e[1], e[2], e[3]];
        assert_eq!((n0 - n1 - n2 + n3) / 2, 1);
        assert_eq!((n0 + n1 - n2 - n3) / 2, 3);
        assert_eq!((-n0 + n1 + n2 + n3) / 2, 3);
    }

    #[test]
    fn orientations_map_edges_consistently() {
        for o in Orientation::all(4) {
            for e in 0..4u8 {
                let (be, rev) = o.block_edge(e);
                let a = o.block_corner(e);
                let b = o.block_corner(e + 1);
                if rev {
                    assert_eq!((be, (be + 1) % 4), (b % 4, a % 4));
                } else {
                    assert_eq!((be, (be + 1) % 4), (a % 4, b % 4));
                }
            }
            let x = [1, 2, 3, 4];
            assert_eq!(o.from_block(&o.to_block(&x)), x);
        }
    }
}
