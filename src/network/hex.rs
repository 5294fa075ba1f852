//! 3D networks: hex blocks (`box`/`hex`, plain or `pair3d`) that share
//! whole faces by coincident corners, in any orientation of each other's
//! local axes, made into one conformal hex mesh.
//!
//! Division numbers travel along *sheets*: the four parallel edges of a
//! plain hex carry one number, the three edges of a `pair3d` direction that
//! do not pass through its corner 0 carry one number, and an edge shared by
//! several blocks links them all. The sheets are a union-find of block
//! edges (slot = 12 · block + edge, VTK edge order) with every link kept, so
//! two different numbers on one sheet are explained edge by edge. A sheet
//! without a number gets one from `size = h` (the mean length of its
//! edges, arcs measured along the arc, over h, rounded), or is reported.
//!
//! Every shared edge is one curve, meshed once (by the block that gives it
//! an edge mesh) and handed to each block in its own direction; block
//! corners stay where they are written (blockMesh's semantics). Each block
//! is built on its curves, the blockings are merged (corners and vertices on
//! shared edges identified), and the merged blocking is filled once, so a
//! face shared by two blocks is meshed once. No spans here: errors name
//! blocks by index, edges and faces in VTK order, and the evaluator adds
//! names and spans.

use crate::blocking::hex::{Hex, HexBlocking, HexCurve, HexSurface, HexVertex, HEX_EDGES};
use crate::blocking::VertexId;
use crate::build::solid::{self, HexBlock, HexRefinement, LangError, Solid};
use crate::edge_mesh::{Distribution, EdgeMesh, Shape};
use crate::mesh::hex::HexMesh;
use crate::union_find::UnionFind;
use glam::DVec3;
use std::collections::{BTreeMap, VecDeque};

mod assign;
mod surfaces;

pub use assign::SheetWants;

/// Edge `edge` (VTK order) of block `block` (network order).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub struct HexEdgeRef {
    pub block: usize,
    pub edge: usize,
}

/// Where a corner of one block touches another block without being one of
/// its corners.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Contact {
    /// Inside edge k (VTK order) of the other block.
    Edge(usize),
    /// Inside face k (0..5 = x-min, x-max, y-min, y-max, z-min, z-max).
    Face(usize),
}

#[derive(Debug, Clone, PartialEq)]
pub enum HexNetworkError {
    /// A block cannot be built on its sheets' numbers.
    Block {
        block: usize,
        error: LangError,
    },
    /// A mirrored `pair3d` pattern of 2 or 4 parts (singularities on outer
    /// faces).
    Pattern {
        block: usize,
    },
    /// An 8-part pattern on a graded or curved edge.
    PatternEdges {
        block: usize,
        edge: usize,
    },
    /// Two corners are very close but not equal.
    Gap {
        a: (usize, usize),
        b: (usize, usize),
        distance: f64,
    },
    /// A corner of `block` lies inside an edge or face of `other`.
    TJunction {
        block: usize,
        corner: usize,
        other: usize,
        on: Contact,
    },
    /// Two blocks overlap (a face shared from the same side, or one block's
    /// corner inside the other).
    Overlap {
        a: usize,
        b: usize,
    },
    /// More than two blocks at one face.
    CrowdedFace {
        blocks: Vec<usize>,
    },
    /// A `pair3d` face at corner 0 (its singularity pair) shared with
    /// another block: no grid of nodes meets it.
    SplitFace {
        block: usize,
        face: usize,
        other: usize,
        other_face: usize,
    },
    /// A shared face whose sub-block faces do not lie on one grid.
    UnmatchedFace {
        block: usize,
        face: usize,
    },
    /// Two numbers on one sheet: the chain from one to the other.
    SheetConflict {
        chain: Vec<HexEdgeRef>,
        first: (HexEdgeRef, u32),
        second: (HexEdgeRef, u32),
    },
    /// A sheet that no given number and no size reaches.
    Unresolved {
        edges: Vec<HexEdgeRef>,
    },
    /// No division numbers meet the templates, given numbers and bounds
    /// together: a conflict set (minimal when proven so).
    Infeasible {
        templates: Vec<usize>,
        fixed: Vec<(HexEdgeRef, u32)>,
        /// Edge, lower (true) or upper bound, value.
        bounds: Vec<(HexEdgeRef, bool, u32)>,
        minimal: bool,
    },
    /// The interval assignment hit its search limit.
    AssignmentTooLarge,
    /// `size = h` asks more than 10^7 divisions of an edge.
    SizeTooSmall {
        edge: HexEdgeRef,
        want: f64,
    },
    /// Two blocks give one shared edge different edge meshes.
    EdgeMeshConflict {
        a: HexEdgeRef,
        b: HexEdgeRef,
    },
    /// An edge mesh that does not fit its edge.
    EdgeMesh {
        edge: HexEdgeRef,
        message: String,
    },
    /// A boundary name on a face the network makes interior.
    NamedInterior {
        block: usize,
        face: usize,
        other: usize,
    },
    /// A face projected onto a surface that the network makes interior.
    ProjectedInterior {
        block: usize,
        face: usize,
        other: usize,
    },
    /// `fill = "blockmesh"` interpolates faces from their edges: it cannot
    /// keep a projected face on its surface.
    ProjectedBlockmeshFill {
        block: usize,
        face: usize,
    },
    /// The merged blocking failed a check of the fill (a bug if it happens).
    Topology(String),
    TooLarge {
        elements: u64,
    },
    Inverted {
        hexes: usize,
        of: usize,
        min: f64,
    },
}

/// A 3D network built (and, unless check-only, meshed).
#[derive(Debug, Clone)]
pub struct HexNetwork {
    /// Each block as built on its sheets (no mesh).
    pub blocks: Vec<Solid>,
    /// The 12 external numbers of every block.
    pub external: Vec<[u32; 12]>,
    /// How many sheets the network has.
    pub sheets: usize,
    /// Faces shared by two blocks: (block, face, other block, its face).
    pub shared_faces: Vec<(usize, usize, usize, usize)>,
    pub blocking: HexBlocking,
    pub positions: Vec<DVec3>,
    pub mesh: Option<HexMesh>,
    /// The mesh's smallest scaled Jacobian and inverted count (none: the
    /// build refuses them); the face measures are left to whoever asks.
    pub jacobian: Option<(f64, usize)>,
}

/// What to build a 3D network with, besides its blocks.
#[derive(Debug, Clone, Copy, Default)]
pub struct HexNetworkOptions<'a> {
    /// A uniform element size: every edge wants its length over it (when
    /// `wants` has no targets of its own).
    pub size: Option<f64>,
    /// Wanted counts and bounds of the block edges (interval assignment).
    pub wants: SheetWants<'a>,
    /// Fill the fine mesh (false under `blk check`).
    pub mesh: bool,
    /// Blocks that touch without sharing a whole face (an overset mesh in
    /// its background, the two sides of a sliding interface) stay apart,
    /// as blockMesh leaves them: no T-junction or overlap check.
    pub apart: bool,
    /// How structured blocks are filled from their edges.
    pub fill: HexFill,
}

pub use crate::mesh::blockmesh_fill::HexFill;

/// The host faces in VTK face order (x-min, x-max, y-min, y-max, z-min,
/// z-max), corners cyclic.
fn host_face(k: usize) -> [usize; 4] {
    crate::mesh::faces::host_face(k)
}

/// Edges of a `pair3d` block that carry one number per direction: the three
/// that do not pass through corner 0.
const PAIR3D_SHEETS: [[usize; 3]; 3] = [[2, 4, 6], [1, 5, 7], [9, 10, 11]];
/// Edges of a plain block that carry one number per direction.
const PLAIN_SHEETS: [[usize; 4]; 3] = [[0, 2, 4, 6], [1, 3, 5, 7], [8, 9, 10, 11]];

/// Builds the network of `blocks` (name, block).
pub fn build(
    blocks: &[(&str, &HexBlock)],
    options: &HexNetworkOptions,
) -> Result<HexNetwork, HexNetworkError> {
    for (b, (_, blk)) in blocks.iter().enumerate() {
        if blk.pattern != 1 && blk.pattern != 8 {
            return Err(HexNetworkError::Pattern { block: b });
        }
    }
    let mut topo = Topology::of(blocks, options.apart)?;
    // which faces are shared, and whether a template may share them, before
    // any number: a singular face met by a neighbour is the deeper problem
    let shared_faces = topo.shared_faces(blocks)?;
    // a uniform size is a target on every edge
    let uniform: Option<Vec<[f64; 12]>> = match (options.wants.targets, options.size) {
        (None, Some(h)) => Some(
            blocks
                .iter()
                .map(|(_, b)| std::array::from_fn(|e| edge_length(b, e) / h))
                .collect(),
        ),
        _ => None,
    };
    if let Some(t) = &uniform {
        // a size so small that a count leaves the representable numbers
        for (b, row) in t.iter().enumerate() {
            if let Some(e) = (0..12).find(|&e| !(row[e].is_finite() && row[e] <= 1e7)) {
                return Err(HexNetworkError::SizeTooSmall {
                    edge: HexEdgeRef { block: b, edge: e },
                    want: row[e],
                });
            }
        }
    }
    let wants = SheetWants {
        targets: options.wants.targets.or(uniform.as_deref()),
        limits: options.wants.limits,
    };
    let (external, sheets) = sheet_numbers(blocks, &topo, &wants)?;
    topo.sheets = sheets;
    let curves = shared_curves(blocks, &topo, &external)?;
    let mut built = Vec::with_capacity(blocks.len());
    for (b, (name, blk)) in blocks.iter().enumerate() {
        let mut on_sheets = (*blk).clone();
        on_sheets.built = None;
        if blk.pattern == 1 {
            on_sheets.divisions = Some(external[b]);
            for e in 0..12 {
                let (g, forward) = topo.edge_of(b, e);
                on_sheets.edges[e] = Some(curves[g].in_direction(forward));
            }
        } else {
            // the 8-part pattern is built from one part's numbers on straight
            // uniform edges; its outer edges carry twice the part's
            for e in 0..12 {
                let c = &curves[topo.edge_of(b, e).0];
                let n = c.params.len() - 1;
                let uniform = c
                    .params
                    .iter()
                    .enumerate()
                    .all(|(i, t)| (t - i as f64 / n as f64).abs() <= 1e-12);
                if c.shape != Shape::Line || !uniform {
                    return Err(HexNetworkError::PatternEdges { block: b, edge: e });
                }
            }
        }
        let s = solid::build_block3(name, &on_sheets, false)
            .map_err(|error| HexNetworkError::Block { block: b, error })?;
        built.push(s);
    }
    let surfaces =
        surfaces::pin_shared_faces(blocks, &topo, &curves, &external, &shared_faces, &mut built)?;
    let merged = merge(blocks, &built, &topo, &curves, &surfaces);
    let (mesh, jacobian) = if options.mesh {
        let refill = (options.fill == HexFill::BlockMesh).then_some((&topo, &curves[..]));
        let (mesh, jacobian) = mesh_of(blocks, &built, &merged, &shared_faces, refill)?;
        (Some(mesh), Some(jacobian))
    } else {
        merged
            .blocking
            .edges()
            .map_err(|e| HexNetworkError::Topology(e.to_string()))?;
        merged
            .blocking
            .check_faces()
            .map_err(|e| HexNetworkError::Topology(e.to_string()))?;
        (None, None)
    };
    Ok(HexNetwork {
        blocks: built,
        external,
        sheets: topo.sheets,
        shared_faces,
        blocking: merged.blocking,
        positions: merged.positions,
        mesh,
        jacobian,
    })
}

/// Corners identified across blocks, and every global edge with its uses.
struct Topology {
    /// Global corner id of each block corner.
    corner: Vec<[usize; 8]>,
    points: Vec<DVec3>,
    /// Global edge of each block edge, and whether the block runs along it
    /// from its smaller corner id to the larger.
    edges: Vec<[(usize, bool); 12]>,
    /// The global edges, as (smaller, larger) corner ids.
    edge_ends: Vec<(usize, usize)>,
    /// Filled in by [`sheet_numbers`].
    sheets: usize,
}

impl Topology {
    fn of(blocks: &[(&str, &HexBlock)], apart: bool) -> Result<Topology, HexNetworkError> {
        let (tol, near) = tolerances(blocks);
        let mut points: Vec<DVec3> = Vec::new();
        let mut owner: Vec<(usize, usize)> = Vec::new();
        let mut grid: BTreeMap<[i64; 3], Vec<usize>> = BTreeMap::new();
        let cell = near.max(tol) * 2.0;
        let key = |p: DVec3| [p.x, p.y, p.z].map(|c| (c / cell).floor().clamp(-1e15, 1e15) as i64);
        let mut corner = Vec::with_capacity(blocks.len());
        for (b, (_, blk)) in blocks.iter().enumerate() {
            let mut ids = [0usize; 8];
            for (k, p) in blk.corners.iter().enumerate() {
                let kc = key(*p);
                let mut found = None;
                for dx in -1..=1 {
                    for dy in -1..=1 {
                        for dz in -1..=1 {
                            let c = [kc[0] + dx, kc[1] + dy, kc[2] + dz];
                            for &i in grid.get(&c).map(Vec::as_slice).unwrap_or(&[]) {
                                let d = (points[i] - *p).length();
                                if d <= tol {
                                    found = Some(found.map_or(i, |f: usize| f.min(i)));
                                } else if d < near {
                                    return Err(HexNetworkError::Gap {
                                        a: owner[i],
                                        b: (b, k),
                                        distance: d,
                                    });
                                }
                            }
                        }
                    }
                }
                ids[k] = match found {
                    Some(i) => i,
                    None => {
                        points.push(*p);
                        owner.push((b, k));
                        grid.entry(kc).or_default().push(points.len() - 1);
                        points.len() - 1
                    }
                };
            }
            corner.push(ids);
        }
        if apart {
            (corner, points) = split_by_face_groups(corner, &points);
        } else {
            check_contacts(blocks, &corner, &points, tol)?;
        }
        let mut edge_index: BTreeMap<(usize, usize), usize> = BTreeMap::new();
        let mut edge_ends = Vec::new();
        let mut edges = Vec::with_capacity(blocks.len());
        for ids in &corner {
            let mut of = [(0usize, true); 12];
            for (e, &(a, b)) in HEX_EDGES.iter().enumerate() {
                let (ga, gb) = (ids[a], ids[b]);
                let k = (ga.min(gb), ga.max(gb));
                let next = edge_index.len();
                let g = *edge_index.entry(k).or_insert_with(|| {
                    edge_ends.push(k);
                    next
                });
                of[e] = (g, ga < gb);
            }
            edges.push(of);
        }
        Ok(Topology {
            corner,
            points,
            edges,
            edge_ends,
            sheets: 0,
        })
    }

    fn edge_of(&self, block: usize, edge: usize) -> (usize, bool) {
        self.edges[block][edge]
    }

    /// Faces shared by two blocks, checked: from opposite sides, at most two
    /// blocks per face, and both faces single (not split by a template).
    fn shared_faces(
        &self,
        blocks: &[(&str, &HexBlock)],
    ) -> Result<Vec<(usize, usize, usize, usize)>, HexNetworkError> {
        let mut by_key: BTreeMap<[usize; 4], Vec<(usize, usize)>> = BTreeMap::new();
        for (b, ids) in self.corner.iter().enumerate() {
            for f in 0..6 {
                let mut k = host_face(f).map(|c| ids[c]);
                k.sort_unstable();
                by_key.entry(k).or_default().push((b, f));
            }
        }
        let mut shared = Vec::new();
        for uses in by_key.values() {
            match uses.as_slice() {
                [_] => {}
                [(a, fa), (b, fb)] => {
                    let (a, fa, b, fb) = (*a, *fa, *b, *fb);
                    let centre = |blk: &HexBlock| blk.corners.iter().copied().sum::<DVec3>() / 8.0;
                    let face = host_face(fa).map(|c| blocks[a].1.corners[c]);
                    let n = (face[2] - face[0]).cross(face[3] - face[1]);
                    let side = |p: DVec3| n.dot(p - face[0]);
                    if side(centre(blocks[a].1)) * side(centre(blocks[b].1)) >= 0.0 {
                        return Err(HexNetworkError::Overlap { a, b });
                    }
                    for (x, fx, y, fy) in [(a, fa, b, fb), (b, fb, a, fa)] {
                        // a pair3d face at corner 0 carries the 2D pair
                        // (a singularity pair), which no grid can meet
                        let split = match &blocks[x].1.refinement {
                            // the caps carry the 2D template's blocking
                            Some(HexRefinement::Swept(t)) => t.caps().contains(&fx),
                            Some(_) => blocks[x].1.pattern == 1 && fx % 2 == 0,
                            None => false,
                        };
                        if split {
                            return Err(HexNetworkError::SplitFace {
                                block: x,
                                face: fx,
                                other: y,
                                other_face: fy,
                            });
                        }
                    }
                    shared.push((a, fa, b, fb));
                }
                more => {
                    return Err(HexNetworkError::CrowdedFace {
                        blocks: more.iter().map(|u| u.0).collect(),
                    })
                }
            }
        }
        shared.sort_unstable();
        Ok(shared)
    }
}

/// `apart`: blocks joined by whole shared faces form groups, and a corner
/// is one vertex only within a group — blocks of two groups that touch at a
/// corner or along an edge stay apart, as blockMesh keeps them. The ids
/// are renumbered in order of first use (the same ids for one group).
fn split_by_face_groups(
    corner: Vec<[usize; 8]>,
    points: &[DVec3],
) -> (Vec<[usize; 8]>, Vec<DVec3>) {
    let mut groups = UnionFind::new(corner.len());
    let mut by_face: BTreeMap<[usize; 4], usize> = BTreeMap::new();
    for (b, ids) in corner.iter().enumerate() {
        for f in 0..6 {
            let mut k = host_face(f).map(|c| ids[c]);
            k.sort_unstable();
            match by_face.get(&k) {
                Some(&other) => groups.union(b, other),
                None => {
                    by_face.insert(k, b);
                }
            }
        }
    }
    let root = groups.roots();
    let mut id_of: BTreeMap<(usize, usize), usize> = BTreeMap::new();
    let mut new_points = Vec::new();
    let corner = corner
        .iter()
        .enumerate()
        .map(|(b, ids)| {
            ids.map(|id| {
                *id_of.entry((id, root[b])).or_insert_with(|| {
                    new_points.push(points[id]);
                    new_points.len() - 1
                })
            })
        })
        .collect();
    (corner, new_points)
}

/// Identity tolerance (1e-9 of the network's size) and the gap distance
/// (1e-3 of its shortest block edge).
fn tolerances(blocks: &[(&str, &HexBlock)]) -> (f64, f64) {
    let mut lo = DVec3::splat(f64::INFINITY);
    let mut hi = DVec3::splat(f64::NEG_INFINITY);
    let mut shortest = f64::INFINITY;
    for (_, b) in blocks {
        for p in &b.corners {
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
        for &(a, e) in &HEX_EDGES {
            shortest = shortest.min((b.corners[a] - b.corners[e]).length());
        }
    }
    let scale = (hi - lo).length().max(f64::MIN_POSITIVE);
    let tol = 1e-9 * scale;
    (tol, (1e-3 * shortest).max(2.0 * tol))
}

/// T-junctions and overlaps: a corner of one block inside an edge, a face
/// or the body of another.
fn check_contacts(
    blocks: &[(&str, &HexBlock)],
    corner: &[[usize; 8]],
    points: &[DVec3],
    tol: f64,
) -> Result<(), HexNetworkError> {
    let boxes: Vec<(DVec3, DVec3)> = blocks
        .iter()
        .map(|(_, b)| {
            let lo = b
                .corners
                .iter()
                .fold(DVec3::splat(f64::INFINITY), |m, p| m.min(*p));
            let hi = b
                .corners
                .iter()
                .fold(DVec3::splat(f64::NEG_INFINITY), |m, p| m.max(*p));
            (lo - DVec3::splat(tol), hi + DVec3::splat(tol))
        })
        .collect();
    // blocks by the lower x of their box, so each corner meets few boxes
    let mut order: Vec<usize> = (0..blocks.len()).collect();
    order.sort_by(|&a, &b| boxes[a].0.x.total_cmp(&boxes[b].0.x).then(a.cmp(&b)));
    let lows: Vec<f64> = order.iter().map(|&b| boxes[b].0.x).collect();
    for (g, p) in points.iter().enumerate() {
        let end = lows.partition_point(|&x| x <= p.x);
        for &o in &order[..end] {
            let (lo, hi) = boxes[o];
            if p.cmplt(lo).any() || p.cmpgt(hi).any() || corner[o].contains(&g) {
                continue;
            }
            let c = &blocks[o].1.corners;
            let Some((b, k)) = first_use(corner, g) else {
                continue;
            };
            for (e, &(a, z)) in HEX_EDGES.iter().enumerate() {
                if on_segment(*p, c[a], c[z], tol) {
                    return Err(HexNetworkError::TJunction {
                        block: b,
                        corner: k,
                        other: o,
                        on: Contact::Edge(e),
                    });
                }
            }
            for f in 0..6 {
                let q = host_face(f).map(|i| c[i]);
                if on_quad(*p, q, tol) {
                    return Err(HexNetworkError::TJunction {
                        block: b,
                        corner: k,
                        other: o,
                        on: Contact::Face(f),
                    });
                }
            }
            if inside_hex(*p, c, tol) {
                return Err(HexNetworkError::Overlap { a: b, b: o });
            }
        }
    }
    Ok(())
}

fn first_use(corner: &[[usize; 8]], g: usize) -> Option<(usize, usize)> {
    corner
        .iter()
        .enumerate()
        .find_map(|(b, ids)| ids.iter().position(|&i| i == g).map(|k| (b, k)))
}

/// `p` strictly inside the segment a–b, within `tol` of it.
fn on_segment(p: DVec3, a: DVec3, b: DVec3, tol: f64) -> bool {
    let d = b - a;
    let len2 = d.length_squared();
    if len2 <= 0.0 {
        return false;
    }
    let t = (p - a).dot(d) / len2;
    let len = len2.sqrt();
    t * len > tol && (1.0 - t) * len > tol && (p - (a + d * t)).length() <= tol
}

/// `p` inside the quad q (as its two triangles), within `tol` of its plane,
/// and not on its edges.
fn on_quad(p: DVec3, q: [DVec3; 4], tol: f64) -> bool {
    let in_triangle = |a: DVec3, b: DVec3, c: DVec3| {
        let n = (b - a).cross(c - a);
        let area2 = n.length();
        if area2 <= 0.0 {
            return false;
        }
        let nn = n / area2;
        if nn.dot(p - a).abs() > tol {
            return false;
        }
        let w = [
            (b - a).cross(p - a),
            (c - b).cross(p - b),
            (a - c).cross(p - c),
        ];
        w.iter().all(|x| x.dot(nn) >= -tol * area2.sqrt())
    };
    let on_edge = (0..4).any(|i| {
        let (a, b) = (q[i], q[(i + 1) % 4]);
        let d = b - a;
        let t = ((p - a).dot(d) / d.length_squared().max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
        (p - (a + d * t)).length() <= tol
    });
    !on_edge && (in_triangle(q[0], q[1], q[2]) || in_triangle(q[0], q[2], q[3]))
}

/// `p` inside the straight hex `c` (behind all six faces by more than `tol`).
fn inside_hex(p: DVec3, c: &[DVec3; 8], tol: f64) -> bool {
    let centre = c.iter().copied().sum::<DVec3>() / 8.0;
    (0..6).all(|f| {
        let q = host_face(f).map(|i| c[i]);
        let mut n = (q[2] - q[0]).cross(q[3] - q[1]);
        let m = (q[0] + q[1] + q[2] + q[3]) / 4.0;
        if n.dot(centre - m) > 0.0 {
            n = -n;
        }
        let n = n.normalize_or_zero();
        n.dot(p - m) < -tol
    })
}

/// The division numbers of every block's 12 edges, from its sheets.
fn sheet_numbers(
    blocks: &[(&str, &HexBlock)],
    topo: &Topology,
    wants: &SheetWants,
) -> Result<(Vec<[u32; 12]>, usize), HexNetworkError> {
    let slots = 12 * blocks.len();
    let mut classes = UnionFind::new(slots);
    let mut adjacency: Vec<Vec<usize>> = vec![Vec::new(); slots];
    let mut link = |a: usize, b: usize, classes: &mut UnionFind| {
        if a != b {
            classes.union(a, b);
            adjacency[a].push(b);
            adjacency[b].push(a);
        }
    };
    // block edges along one global edge
    let mut users: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
    for b in 0..blocks.len() {
        for e in 0..12 {
            users
                .entry(topo.edge_of(b, e).0)
                .or_default()
                .push(12 * b + e);
        }
    }
    for slots in users.values() {
        for w in slots.windows(2) {
            link(w[0], w[1], &mut classes);
        }
    }
    for (b, (_, blk)) in blocks.iter().enumerate() {
        let dirs: Vec<Vec<usize>> = match &blk.refinement {
            Some(HexRefinement::Swept(t)) => t.sheets(),
            _ if blk.refinement.is_none() || blk.pattern == 8 => {
                PLAIN_SHEETS.iter().map(|d| d.to_vec()).collect()
            }
            _ => PAIR3D_SHEETS.iter().map(|d| d.to_vec()).collect(),
        };
        for dir in dirs {
            for w in dir.windows(2) {
                link(12 * b + w[0], 12 * b + w[1], &mut classes);
            }
        }
    }
    let sheet = classes.roots();
    let given: Vec<Option<u32>> = blocks
        .iter()
        .flat_map(|(_, blk)| {
            if let Some(HexRefinement::Swept(t)) = &blk.refinement {
                // the template's numbers on its caps; across, `layers` or
                // the block's own divisions
                let fixed = t.external();
                let own = blk.divisions;
                return (0..12)
                    .map(|e| fixed[e].or(own.map(|d| d[e])))
                    .collect::<Vec<_>>();
            }
            let n: Option<[u32; 12]> = match &blk.refinement {
                Some(HexRefinement::Given(p)) => Some(p.external()),
                _ => blk.divisions,
            };
            // the 8-part pattern: one part's numbers, twice along every
            // outer edge (the part's edges away from corner 0)
            let n = match (n, blk.pattern) {
                (Some(n), 8) => Some(std::array::from_fn(|e| {
                    2 * n[PAIR3D_SHEETS[crate::blocking::hex::edge_axis(e)][0]]
                })),
                (n, _) => n,
            };
            (0..12).map(|e| n.map(|n| n[e])).collect()
        })
        .collect();
    // the first given number of every sheet, and conflicts with the chain
    let mut number: BTreeMap<usize, (usize, u32)> = BTreeMap::new();
    for s in 0..slots {
        let Some(n) = given[s] else { continue };
        match number.get(&sheet[s]) {
            None => {
                number.insert(sheet[s], (s, n));
            }
            Some(&(first, m)) if m != n => {
                let chain = path(&adjacency, first, s)
                    .into_iter()
                    .map(slot_ref)
                    .collect();
                return Err(HexNetworkError::SheetConflict {
                    chain,
                    first: (slot_ref(first), m),
                    second: (slot_ref(s), n),
                });
            }
            Some(_) => {}
        }
    }
    // sheets without a number: the interval assignment
    let mut members: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
    for (s, &root) in sheet.iter().enumerate() {
        members.entry(root).or_default().push(s);
    }
    assign::assign(blocks, &sheet, &members, &mut number, wants)?;
    let mut out = vec![[0u32; 12]; blocks.len()];
    for s in 0..slots {
        out[s / 12][s % 12] = number[&sheet[s]].1;
    }
    Ok((out, members.len()))
}

fn slot_ref(s: usize) -> HexEdgeRef {
    HexEdgeRef {
        block: s / 12,
        edge: s % 12,
    }
}

/// The length of edge `e` of a block: its arc's, or its chord's.
fn edge_length(b: &HexBlock, e: usize) -> f64 {
    let (a, z) = HEX_EDGES[e];
    match b.edges[e].as_ref().map(|m| &m.shape) {
        Some(shape) if *shape != Shape::Line => solid::edge_curve(&b.corners, e, shape)
            .map(|c| c.length())
            .unwrap_or_else(|_| (b.corners[a] - b.corners[z]).length()),
        _ => (b.corners[a] - b.corners[z]).length(),
    }
}

/// The shortest chain of links from slot `a` to slot `b`.
fn path(adjacency: &[Vec<usize>], a: usize, b: usize) -> Vec<usize> {
    let mut prev = vec![usize::MAX; adjacency.len()];
    prev[a] = a;
    let mut queue = VecDeque::from([a]);
    while let Some(x) = queue.pop_front() {
        if x == b {
            break;
        }
        for &y in &adjacency[x] {
            if prev[y] == usize::MAX {
                prev[y] = x;
                queue.push_back(y);
            }
        }
    }
    let mut out = vec![b];
    let mut x = b;
    while x != a && prev[x] != usize::MAX {
        x = prev[x];
        out.push(x);
    }
    out.reverse();
    out
}

/// One global edge's curve: its shape and node parameters from its smaller
/// corner id to the larger, and its nodes.
struct SharedCurve {
    name: String,
    shape: Shape,
    params: Vec<f64>,
    nodes: Vec<DVec3>,
}

impl SharedCurve {
    /// The edge mesh a block running along this curve forwards (or
    /// backwards) gives itself: the shape and the explicit parameters.
    fn in_direction(&self, forward: bool) -> EdgeMesh {
        EdgeMesh {
            shape: self.shape.clone(),
            distribution: Distribution::Explicit(oriented(&self.params, forward)),
        }
    }
}

fn oriented(params: &[f64], forward: bool) -> Vec<f64> {
    if forward {
        params.to_vec()
    } else {
        params.iter().rev().map(|t| 1.0 - t).collect()
    }
}

/// Every global edge meshed once: by the first block that gives it an edge
/// mesh (others must agree), else straight and uniform.
fn shared_curves(
    blocks: &[(&str, &HexBlock)],
    topo: &Topology,
    external: &[[u32; 12]],
) -> Result<Vec<SharedCurve>, HexNetworkError> {
    let mut given: Vec<Option<(HexEdgeRef, Shape, Vec<f64>)>> = vec![None; topo.edge_ends.len()];
    let mut first_user: Vec<Option<HexEdgeRef>> = vec![None; topo.edge_ends.len()];
    for (b, (_, blk)) in blocks.iter().enumerate() {
        for (e, mesh) in blk.edges.iter().enumerate() {
            let (g, forward) = topo.edge_of(b, e);
            let at = HexEdgeRef { block: b, edge: e };
            first_user[g].get_or_insert(at);
            let Some(m) = mesh else { continue };
            let params = m
                .parameters(external[b][e], edge_length(blk, e))
                .map_err(|err| HexNetworkError::EdgeMesh {
                    edge: at,
                    message: err.to_string(),
                })?;
            let params = oriented(&params, forward);
            let shape = if forward {
                m.shape.clone()
            } else {
                m.shape.reversed()
            };
            match &given[g] {
                None => given[g] = Some((at, shape, params)),
                Some((first, first_shape, p)) => {
                    let same_shape = first_shape.same_curve(&shape, 1e-9);
                    let same_params = p.len() == params.len()
                        && p.iter().zip(&params).all(|(x, y)| (x - y).abs() <= 1e-12);
                    if !same_shape || !same_params {
                        return Err(HexNetworkError::EdgeMeshConflict { a: *first, b: at });
                    }
                }
            }
        }
    }
    let mut out = Vec::with_capacity(given.len());
    for (g, &(lo, hi)) in topo.edge_ends.iter().enumerate() {
        let user = first_user[g].unwrap_or(HexEdgeRef { block: 0, edge: 0 });
        let name = format!("{}[{}]", blocks[user.block].0, user.edge);
        let (a, b) = (topo.points[lo], topo.points[hi]);
        let (shape, params) = match given[g].take() {
            Some((_, shape, params)) => (shape, params),
            None => {
                let n = external[user.block][user.edge];
                (Shape::Line, crate::blocking::hex::uniform_params(n))
            }
        };
        let nodes = match &shape {
            Shape::Line => params.iter().map(|&t| a.lerp(b, t)).collect(),
            shape => {
                let curve = shape.curve(a, b).map_err(|err| HexNetworkError::EdgeMesh {
                    edge: user,
                    message: err.to_string(),
                })?;
                params.iter().map(|&t| curve.at(t)).collect()
            }
        };
        out.push(SharedCurve {
            name,
            shape,
            params,
            nodes,
        });
    }
    Ok(out)
}

/// Where a block vertex lies on its host block: a host corner, a node of a
/// host edge's shared curve (global edge, canonical index), or neither.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum HostSpot {
    Corner(usize),
    Edge(usize, u32),
    Inside,
}

/// The host spot of vertex `v` of block `b` (built as `s`): from its curve
/// pins where curves 0..12 are the host edges; for a mirrored pattern,
/// whose curves are per part, from where a pinned vertex sits on the host.
fn host_spot(
    blk: &HexBlock,
    s: &Solid,
    b: usize,
    v: usize,
    topo: &Topology,
    curves: &[SharedCurve],
) -> HostSpot {
    let on = &s.blocking.vertices[v].on_curves;
    if blk.pattern == 1 {
        for &(c, i) in on {
            if c >= 12 {
                continue;
            }
            let (a, z) = HEX_EDGES[c as usize];
            let last = s.blocking.curves[c as usize].nodes.len() as u32 - 1;
            if i == 0 {
                return HostSpot::Corner(a);
            }
            if i == last {
                return HostSpot::Corner(z);
            }
        }
        return match on.iter().find(|&&(c, _)| c < 12) {
            Some(&(c, i)) => {
                let (g, forward) = topo.edge_of(b, c as usize);
                let last = curves[g].nodes.len() as u32 - 1;
                HostSpot::Edge(g, if forward { i } else { last - i })
            }
            None => HostSpot::Inside,
        };
    }
    if on.is_empty() {
        return HostSpot::Inside;
    }
    let p = s.positions[v];
    let size = (blk.corners[6] - blk.corners[0]).length();
    let tol = 1e-9 * size;
    if let Some(k) = blk.corners.iter().position(|c| (*c - p).length() <= tol) {
        return HostSpot::Corner(k);
    }
    for (e, &(a, z)) in HEX_EDGES.iter().enumerate() {
        if !on_segment(p, blk.corners[a], blk.corners[z], tol) {
            continue;
        }
        let (g, _) = topo.edge_of(b, e);
        if let Some(i) = curves[g]
            .nodes
            .iter()
            .position(|n| (*n - p).length() <= 1e3 * tol)
        {
            return HostSpot::Edge(g, i as u32);
        }
    }
    HostSpot::Inside
}

/// The blocks' blockings as one: corners and vertices on shared edges
/// identified, one curve per global edge.
struct Merged {
    blocking: HexBlocking,
    positions: Vec<DVec3>,
    /// First merged hex of each block.
    first_hex: Vec<usize>,
}

fn merge(
    blocks: &[(&str, &HexBlock)],
    built: &[Solid],
    topo: &Topology,
    curves: &[SharedCurve],
    surfaces: &[surfaces::SharedSurface],
) -> Merged {
    let mut vertices: Vec<HexVertex> = Vec::new();
    let mut positions: Vec<DVec3> = Vec::new();
    for (g, p) in topo.points.iter().enumerate() {
        let (b, k) = first_use(&topo.corner, g).unwrap_or((0, 0));
        vertices.push(HexVertex {
            name: format!("{}_C{k}", built[b].name),
            on_curves: Vec::new(),
        });
        positions.push(*p);
    }
    // a vertex on a global curve, by (curve, node index)
    let mut on_curve: BTreeMap<(usize, u32), usize> = BTreeMap::new();
    // a vertex inside a shared face, by (surface, i, j): both blocks' face
    // vertices at one grid node are one vertex, or the node would be doubled
    let mut on_surface: BTreeMap<(usize, u32, u32), usize> = BTreeMap::new();
    let mut surface_spot: BTreeMap<(usize, usize), (usize, u32, u32)> = BTreeMap::new();
    for (k, sf) in surfaces.iter().enumerate() {
        for (b, pins) in &sf.pins {
            for &(v, i, j) in pins {
                surface_spot.entry((*b, v.0 as usize)).or_insert((k, i, j));
            }
        }
    }
    let mut hexes = Vec::new();
    let mut first_hex = Vec::with_capacity(built.len());
    let mut maps = Vec::with_capacity(built.len());
    for (b, s) in built.iter().enumerate() {
        let mut map = Vec::with_capacity(s.blocking.vertices.len());
        for (v, hv) in s.blocking.vertices.iter().enumerate() {
            let id = match host_spot(blocks[b].1, s, b, v, topo, curves) {
                HostSpot::Corner(k) => topo.corner[b][k],
                HostSpot::Edge(g, at) => *on_curve.entry((g, at)).or_insert_with(|| {
                    vertices.push(HexVertex {
                        name: format!("{}_{}", s.name, hv.name),
                        on_curves: Vec::new(),
                    });
                    positions.push(curves[g].nodes[at as usize]);
                    vertices.len() - 1
                }),
                HostSpot::Inside => {
                    let mut fresh = || {
                        vertices.push(HexVertex {
                            name: format!("{}_{}", s.name, hv.name),
                            on_curves: Vec::new(),
                        });
                        positions.push(s.positions[v]);
                        vertices.len() - 1
                    };
                    match surface_spot.get(&(b, v)) {
                        Some(&spot) => *on_surface.entry(spot).or_insert_with(fresh),
                        None => fresh(),
                    }
                }
            };
            map.push(id);
        }
        first_hex.push(hexes.len());
        let single = s.blocking.hexes.len() == 1;
        for h in &s.blocking.hexes {
            hexes.push(Hex {
                name: if single {
                    s.name.clone()
                } else {
                    format!("{}_{}", s.name, h.name)
                },
                corners: h.corners.map(|c| VertexId(map[c.0 as usize] as u32)),
                dims: h.dims,
            });
        }
        maps.push(map);
    }
    // curve pins: corners at the ends, edge vertices at their index
    for (g, &(lo, hi)) in topo.edge_ends.iter().enumerate() {
        let last = curves[g].nodes.len() as u32 - 1;
        vertices[lo].on_curves.push((g as u32, 0));
        vertices[hi].on_curves.push((g as u32, last));
    }
    for (&(g, i), &v) in &on_curve {
        vertices[v].on_curves.push((g as u32, i));
    }
    let mut curves: Vec<HexCurve> = curves
        .iter()
        .map(|c| HexCurve {
            name: c.name.clone(),
            nodes: c.nodes.clone(),
        })
        .collect();
    // a block's own curves inside it (a swept template's curves across)
    // stay, so the fill puts the nodes of their edges on them — except on a
    // shared face, whose grid gives its lines to both blocks
    let on_surface: std::collections::BTreeSet<usize> = surfaces
        .iter()
        .flat_map(|sf| {
            sf.pins
                .iter()
                .flat_map(|(b, pins)| pins.iter().map(|&(v, _, _)| maps[*b][v.0 as usize]))
        })
        .collect();
    for (b, s) in built.iter().enumerate() {
        if blocks[b].1.pattern != 1 {
            continue;
        }
        for (c, curve) in s.blocking.curves.iter().enumerate().skip(12) {
            let ends: Vec<usize> = s
                .blocking
                .vertices
                .iter()
                .enumerate()
                .filter(|(_, hv)| hv.on_curves.iter().any(|&(k, _)| k as usize == c))
                .map(|(v, _)| maps[b][v])
                .collect();
            if !ends.is_empty() && ends.iter().all(|v| on_surface.contains(v)) {
                continue;
            }
            let g = curves.len() as u32;
            curves.push(HexCurve {
                name: format!("{}_{}", s.name, curve.name),
                nodes: curve.nodes.clone(),
            });
            for (v, hv) in s.blocking.vertices.iter().enumerate() {
                for &(k, i) in &hv.on_curves {
                    if k as usize == c {
                        vertices[maps[b][v]].on_curves.push((g, i));
                    }
                }
            }
        }
    }
    let surfaces = surfaces
        .iter()
        .map(|sf| {
            let mut pins: Vec<(VertexId, u32, u32)> = sf
                .pins
                .iter()
                .flat_map(|(b, local)| {
                    let map = &maps[*b];
                    local
                        .iter()
                        .map(move |&(v, i, j)| (VertexId(map[v.0 as usize] as u32), i, j))
                })
                .collect();
            pins.sort_unstable_by_key(|&(v, i, j)| (v.0, i, j));
            pins.dedup();
            HexSurface {
                p: sf.p,
                q: sf.q,
                nodes: sf.nodes.clone(),
                pins,
            }
        })
        .collect();
    Merged {
        blocking: HexBlocking {
            vertices,
            hexes,
            curves,
            surfaces,
        },
        positions,
        first_hex,
    }
}

/// Fills the merged blocking, labels the boundary faces by the blocks' face
/// names, and checks the cells.
fn mesh_of(
    blocks: &[(&str, &HexBlock)],
    built: &[Solid],
    merged: &Merged,
    shared: &[(usize, usize, usize, usize)],
    blockmesh: Option<(&Topology, &[SharedCurve])>,
) -> Result<(HexMesh, (f64, usize)), HexNetworkError> {
    let elements = merged.blocking.elements();
    if crate::blocking::check_size(elements).is_err() {
        return Err(HexNetworkError::TooLarge { elements });
    }
    let mut is_shared = vec![[None; 6]; blocks.len()];
    for &(a, fa, b, fb) in shared {
        is_shared[a][fa] = Some(b);
        is_shared[b][fb] = Some(a);
    }
    let mut projected = crate::mesh::hex::ProjectedFaces::default();
    for (b, (_, blk)) in blocks.iter().enumerate() {
        for (f, s) in blk.face_surfaces.iter().enumerate() {
            if s.is_some() && blockmesh.is_some() {
                return Err(HexNetworkError::ProjectedBlockmeshFill { block: b, face: f });
            }
            if let (Some(other), Some(_)) = (is_shared[b][f], s) {
                return Err(HexNetworkError::ProjectedInterior {
                    block: b,
                    face: f,
                    other,
                });
            }
        }
        crate::mesh::faces::add_projected_faces(
            &built[b].blocking,
            &built[b].positions,
            &blk.corners,
            blk.pattern == 1,
            &blk.face_surfaces,
            &merged.blocking,
            merged.first_hex[b],
            &mut projected,
        );
    }
    let mut mesh =
        crate::mesh::hex::fill_projected(&merged.blocking, &merged.positions, &projected).map_err(
            |e| match e {
                crate::blocking::hex::HexTopologyError::TooLarge { elements, .. } => {
                    HexNetworkError::TooLarge { elements }
                }
                e => HexNetworkError::Topology(e.to_string()),
            },
        )?;
    if let Some((topo, curves)) = blockmesh {
        blockmesh_refill(blocks, built, merged, &is_shared, topo, curves, &mut mesh);
    }
    let mut names: Vec<Option<String>> = Vec::new();
    let mut tag_of = |n: &Option<String>| -> u32 {
        match names.iter().position(|x| x == n) {
            Some(i) => i as u32,
            None => {
                names.push(n.clone());
                names.len() as u32 - 1
            }
        }
    };
    let mut tags = Vec::new();
    for (b, (_, blk)) in blocks.iter().enumerate() {
        for (f, name) in blk.face_names.iter().enumerate() {
            if let (Some(other), Some(_)) = (is_shared[b][f], name) {
                return Err(HexNetworkError::NamedInterior {
                    block: b,
                    face: f,
                    other,
                });
            }
        }
        let s = &built[b];
        let sides = crate::mesh::faces::boundary_host_faces(
            &s.blocking,
            &s.positions,
            &blk.corners,
            blk.pattern == 1,
        );
        for (h, side, f) in sides {
            if is_shared[b][f].is_some() {
                continue;
            }
            let tag = tag_of(&blk.face_names[f]);
            crate::mesh::faces::tag_side(
                &mesh.grids[merged.first_hex[b] + h],
                side,
                tag,
                &mut tags,
            );
        }
    }
    mesh.face_tags = tags;
    mesh.face_tag_names = names;
    let (min_sj, inverted) = crate::quality::hex::min_scaled_jacobian(&mesh);
    if inverted > 0 {
        return Err(HexNetworkError::Inverted {
            hexes: inverted,
            of: mesh.cells.len(),
            min: min_sj,
        });
    }
    Ok((mesh, (min_sj, inverted)))
}

/// Refills the structured blocks by blockMesh's interpolation from their
/// edges (the nodes and parameters of the shared curves): interior nodes,
/// and face nodes except on faces shared with a refined block (whose own
/// nodes were placed from the face as it was).
fn blockmesh_refill(
    blocks: &[(&str, &HexBlock)],
    built: &[Solid],
    merged: &Merged,
    is_shared: &[[Option<usize>; 6]],
    topo: &Topology,
    curves: &[SharedCurve],
    mesh: &mut HexMesh,
) {
    use crate::mesh::blockmesh_fill::{fill, BLOCKMESH_EDGES};
    let structured =
        |b: usize| blocks[b].1.refinement.is_none() && built[b].blocking.hexes.len() == 1;
    for (b, (_, blk)) in blocks.iter().enumerate() {
        if !structured(b) {
            continue;
        }
        let grid = &mesh.grids[merged.first_hex[b]];
        let dims = grid.dims.map(|d| d as usize);
        let mut points: [Vec<DVec3>; 12] = Default::default();
        let mut weights: [Vec<f64>; 12] = Default::default();
        for (e, &(a, z)) in BLOCKMESH_EDGES.iter().enumerate() {
            // the VTK edge between the same corners, and its direction
            let Some((k, forward)) = HEX_EDGES.iter().enumerate().find_map(|(k, &(p, q))| {
                if (p, q) == (a, z) {
                    Some((k, true))
                } else if (p, q) == (z, a) {
                    Some((k, false))
                } else {
                    None
                }
            }) else {
                return;
            };
            let (g, along) = topo.edge_of(b, k);
            let fwd = along == forward;
            weights[e] = oriented(&curves[g].params, fwd);
            points[e] = if fwd {
                curves[g].nodes.clone()
            } else {
                curves[g].nodes.iter().rev().copied().collect()
            };
        }
        let lens = [
            dims[0], dims[0], dims[0], dims[0], dims[1], dims[1], dims[1], dims[1],
        ];
        let ok = (0..12).all(|e| {
            let n = if e < 8 { lens[e] } else { dims[2] };
            points[e].len() == n + 1 && weights[e].len() == n + 1
        });
        if !ok {
            continue;
        }
        let pts = fill(&blk.corners, dims, &points, &weights);
        let ids = grid.nodes.clone();
        let [ni, nj, nk] = dims;
        let mut n = 0;
        for k in 0..=nk {
            for j in 0..=nj {
                for i in 0..=ni {
                    let on = [i == 0, i == ni, j == 0, j == nj, k == 0, k == nk];
                    let count = on.iter().filter(|x| **x).count();
                    let keep = count >= 2
                        || on.iter().enumerate().any(|(f, &o)| {
                            o && is_shared[b][f].is_some_and(|other| !structured(other))
                        });
                    if !keep {
                        mesh.nodes[ids[n] as usize] = pts[n];
                    }
                    n += 1;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn boxed(lo: [f64; 3], hi: [f64; 3], n: [u32; 3]) -> HexBlock {
        let c = solid::box_corners(DVec3::from(lo), DVec3::from(hi)).expect("box");
        HexBlock {
            corners: c,
            divisions: Some(solid::expand_divisions(&n).expect("divisions")),
            refinement: None,
            pattern: 1,
            edges: Default::default(),
            face_names: Default::default(),
            face_surfaces: Default::default(),
            built: None,
        }
    }

    fn run(blocks: &[HexBlock], size: Option<f64>) -> Result<HexNetwork, HexNetworkError> {
        let named: Vec<(String, &HexBlock)> = blocks
            .iter()
            .enumerate()
            .map(|(i, b)| (format!("B{i}"), b))
            .collect();
        let refs: Vec<(&str, &HexBlock)> = named.iter().map(|(n, b)| (n.as_str(), *b)).collect();
        build(
            &refs,
            &HexNetworkOptions {
                size,
                mesh: true,
                ..Default::default()
            },
        )
    }

    fn n3(n: [u32; 3]) -> Option<[u32; 12]> {
        Some(solid::expand_divisions(&n).expect("divisions"))
    }

    #[test]
    fn two_boxes_share_one_face_meshed_once() {
        let a = boxed([0.0; 3], [1.0; 3], [2, 3, 4]);
        let b = boxed([1.0, 0.0, 0.0], [2.0, 1.0, 1.0], [5, 3, 4]);
        let net = run(&[a, b], None).expect("network");
        let m = net.mesh.expect("mesh");
        assert_eq!(m.cells.len(), 2 * 3 * 4 + 5 * 3 * 4);
        // one grid of nodes: (2 + 5 + 1) × 4 × 5
        assert_eq!(m.nodes.len(), 8 * 4 * 5);
        assert_eq!(net.shared_faces, vec![(0, 1, 1, 0)]);
        assert_eq!(net.sheets, 4);
    }

    #[test]
    fn sheet_numbers_travel_and_conflicts_give_the_chain() {
        let a = boxed([0.0; 3], [1.0; 3], [2, 3, 4]);
        let mut b = boxed([1.0, 0.0, 0.0], [3.0, 1.0, 1.0], [1, 1, 1]);
        b.divisions = None;
        let mut c = boxed([3.0, 0.0, 0.0], [4.0, 1.0, 1.0], [1, 1, 1]);
        c.divisions = n3([7, 3, 4]);
        // b's x sheet gets 2 / 0.25 = 8 from the size, y and z from a and c
        let net = run(&[a.clone(), b.clone(), c.clone()], Some(0.25)).expect("network");
        assert_eq!(Some(net.external[1]), n3([8, 3, 4]));
        match run(&[a.clone(), b.clone(), c.clone()], None) {
            Err(HexNetworkError::Unresolved { edges }) => {
                assert!(edges.iter().all(|e| e.block == 1), "{edges:?}");
                assert_eq!(edges.len(), 4);
            }
            other => panic!("expected an unresolved sheet, got {other:?}"),
        }
        c.divisions = n3([7, 5, 4]);
        match run(&[a, b, c], Some(0.25)) {
            Err(HexNetworkError::SheetConflict {
                chain,
                first,
                second,
            }) => {
                assert_eq!(first.1, 3);
                assert_eq!(second.1, 5);
                assert_eq!(chain.first().map(|e| e.block), Some(0));
                assert_eq!(chain.last().map(|e| e.block), Some(2));
            }
            other => panic!("expected a sheet conflict, got {other:?}"),
        }
    }

    #[test]
    fn gaps_t_junctions_and_overlaps_are_found() {
        let a = boxed([0.0; 3], [1.0; 3], [2, 2, 2]);
        let gap = boxed([1.0 + 1e-5, 0.0, 0.0], [2.0, 1.0, 1.0], [2, 2, 2]);
        assert!(matches!(
            run(&[a.clone(), gap], None),
            Err(HexNetworkError::Gap { .. })
        ));
        let half = boxed([1.0, 0.0, 0.0], [2.0, 0.5, 1.0], [2, 2, 2]);
        assert!(matches!(
            run(&[a.clone(), half], None),
            Err(HexNetworkError::TJunction { .. })
        ));
        let inside = boxed([0.5, 0.5, 0.5], [1.5, 1.5, 1.5], [2, 2, 2]);
        assert!(matches!(
            run(&[a.clone(), inside], None),
            Err(HexNetworkError::Overlap { .. })
        ));
        let crowded = [a.clone(), a.clone()];
        assert!(matches!(
            run(&crowded, None),
            Err(HexNetworkError::Overlap { .. })
        ));
    }
}
