//! Faces a template splits into sub-block faces, shared with another block:
//! one grid of nodes for both sides.
//!
//! A `pair3d` face away from corner 0 (x-max, y-max, z-max) is a 2 × 2
//! layout of sub-block faces around one face vertex. It can meet a plain
//! block's whole face, or another template's layout, if both take their
//! nodes from one grid: the Coons patch of the face's four shared curves
//! (what a plain block alone would give the face). Every block vertex on
//! the face is pinned to a node of that grid — its corners and host-edge
//! vertices where their curves put them, a face vertex at the row and
//! column of its neighbours on the border — and a template block is solved
//! again, once, with all of them pinned, so its interior follows.

use super::{host_spot, HexNetworkError, HostSpot, SharedCurve, Topology};
use crate::blocking::hex::{HexSurface, CORNER_STU, HEX_EDGES};
use crate::blocking::VertexId;
use crate::build::solid::{HexBlock, Solid};
use crate::mesh::coons::Coons;
use crate::mesh::faces::{boundary_host_faces, host_face, HOST_TO_OUTWARD};
use crate::mesh::hex::OUTWARD_FACES;
use glam::DVec3;
use std::collections::BTreeMap;

/// Block vertices pinned to grid nodes: (vertex, i, j).
pub(super) type Pins = Vec<(VertexId, u32, u32)>;

/// One shared face's grid, and each block's vertices pinned to it (block,
/// local vertex, i, j).
pub(super) struct SharedSurface {
    pub p: u32,
    pub q: u32,
    pub nodes: Vec<DVec3>,
    pub pins: Vec<(usize, Pins)>,
}

/// Makes a grid for every shared face that a template splits, pins both
/// blocks' vertices on it, and solves the template blocks again.
pub(super) fn pin_shared_faces(
    blocks: &[(&str, &HexBlock)],
    topo: &Topology,
    curves: &[SharedCurve],
    external: &[[u32; 12]],
    shared: &[(usize, usize, usize, usize)],
    built: &mut [Solid],
) -> Result<Vec<SharedSurface>, HexNetworkError> {
    let mut out = Vec::new();
    let mut pinned = vec![false; built.len()];
    for &(a, fa, b, fb) in shared {
        if built[a].blocking.hexes.len() == 1 && built[b].blocking.hexes.len() == 1 {
            continue; // two whole faces: the fill meshes the face once
        }
        let corners = host_face(fa).map(|c| topo.corner[a][c]);
        let local = host_face(fa);
        let p = external[a][local_edge(local[0], local[1])];
        let q = external[a][local_edge(local[0], local[3])];
        let side = |u: usize, v: usize| oriented_curve(topo, curves, corners[u], corners[v]);
        let (bottom, top, left, right) = (side(0, 1), side(3, 2), side(0, 3), side(1, 2));
        let patch = Coons::new(&bottom, &top, &left, &right);
        let w = p as usize + 1;
        let mut nodes = Vec::with_capacity(w * (q as usize + 1));
        for j in 0..=q as usize {
            for i in 0..w {
                let border = if j == 0 {
                    Some(bottom[i])
                } else if j == q as usize {
                    Some(top[i])
                } else if i == 0 {
                    Some(left[j])
                } else if i + 1 == w {
                    Some(right[j])
                } else {
                    None
                };
                nodes.push(border.unwrap_or_else(|| patch.at(i, j)));
            }
        }
        let mut surface = SharedSurface {
            p,
            q,
            nodes,
            pins: Vec::new(),
        };
        for (x, fx) in [(a, fa), (b, fb)] {
            let pins = pins_on_face(&built[x], blocks[x].1, x, fx, topo, curves, corners, p, q)?;
            let local_surface = HexSurface {
                p,
                q,
                nodes: surface.nodes.clone(),
                pins: pins.clone(),
            };
            built[x].blocking.surfaces.push(local_surface);
            pinned[x] = true;
            surface.pins.push((x, pins));
        }
        out.push(surface);
    }
    // each template block solved once, with all its shared faces pinned
    for (s, _) in built
        .iter_mut()
        .zip(&pinned)
        .filter(|(s, &p)| p && s.blocking.hexes.len() > 1)
    {
        s.positions = crate::solve::hex::solve_positions_near(&s.blocking, Some(&s.positions))
            .map_err(|e| HexNetworkError::Topology(format!("{e:?}")))?;
    }
    Ok(out)
}

/// The VTK edge between local corners `a` and `b`.
fn local_edge(a: usize, b: usize) -> usize {
    HEX_EDGES
        .iter()
        .position(|&(x, y)| (x, y) == (a, b) || (x, y) == (b, a))
        .unwrap_or(0)
}

/// The nodes of the shared curve from global corner `u` to `v`.
fn oriented_curve(topo: &Topology, curves: &[SharedCurve], u: usize, v: usize) -> Vec<DVec3> {
    let key = (u.min(v), u.max(v));
    let g = topo.edge_ends.iter().position(|e| *e == key).unwrap_or(0);
    let mut nodes = curves[g].nodes.clone();
    if u > v {
        nodes.reverse();
    }
    nodes
}

/// The grid node of every vertex of block `x` on its host face `f`, whose
/// corners are the surface's `corners` (global ids, (0, 0), (p, 0), (p, q),
/// (0, q)).
#[allow(clippy::too_many_arguments)]
fn pins_on_face(
    s: &Solid,
    blk: &HexBlock,
    x: usize,
    f: usize,
    topo: &Topology,
    curves: &[SharedCurve],
    corners: [usize; 4],
    p: u32,
    q: u32,
) -> Result<Pins, HexNetworkError> {
    let unmatched = || HexNetworkError::UnmatchedFace { block: x, face: f };
    // the sub-block faces on host face f: corners and dims
    let mut faces: Vec<([VertexId; 4], u32, u32)> = Vec::new();
    for (h, side, on) in
        boundary_host_faces(&s.blocking, &s.positions, &blk.corners, blk.pattern == 1)
    {
        if on != f {
            continue;
        }
        let hex = &s.blocking.hexes[h];
        let local = OUTWARD_FACES[HOST_TO_OUTWARD[side]];
        let dims = |a: usize, b: usize| {
            let axis = (0..3)
                .find(|&d| CORNER_STU[local[a]][d] != CORNER_STU[local[b]][d])
                .unwrap_or(0);
            hex.dims[axis]
        };
        faces.push((local.map(|i| hex.corners[i]), dims(0, 1), dims(0, 3)));
    }
    // the border sides of the grid: corners, start node and step
    let sides = [
        (corners[0], corners[1], (0, 0), (1, 0)),
        (corners[3], corners[2], (0, q), (1, 0)),
        (corners[0], corners[3], (0, 0), (0, 1)),
        (corners[1], corners[2], (p, 0), (0, 1)),
    ];
    // a vertex at a host corner or on a host edge that is a side of the grid
    let on_border = |v: VertexId| -> Option<(u32, u32)> {
        let (g, along_canonical) = match host_spot(blk, s, x, v.0 as usize, topo, curves) {
            HostSpot::Corner(k) => {
                let g = topo.corner[x][k];
                let c = corners.iter().position(|&c| c == g)?;
                return Some([(0, 0), (p, 0), (p, q), (0, q)][c]);
            }
            HostSpot::Edge(g, i) => (g, i),
            HostSpot::Inside => return None,
        };
        let last = curves[g].nodes.len() as u32 - 1;
        sides.iter().find_map(|&(ga, gb, start, step)| {
            let key = (ga.min(gb), ga.max(gb));
            (topo.edge_ends[g] == key).then(|| {
                let along = if ga < gb {
                    along_canonical
                } else {
                    last - along_canonical
                };
                (start.0 + step.0 * along, start.1 + step.1 * along)
            })
        })
    };
    let mut at: BTreeMap<VertexId, (i64, i64)> = BTreeMap::new();
    for (c, _, _) in &faces {
        for &v in c {
            if let Some((i, j)) = on_border(v) {
                at.insert(v, (i64::from(i), i64::from(j)));
            }
        }
    }
    walk_rectangles(&faces, &mut at).ok_or_else(unmatched)?;
    let mut out = Vec::with_capacity(at.len());
    for (c, _, _) in &faces {
        for &v in c {
            let &(i, j) = at.get(&v).ok_or_else(unmatched)?;
            let inside = (0..=i64::from(p)).contains(&i) && (0..=i64::from(q)).contains(&j);
            if !inside {
                return Err(unmatched());
            }
            if out.iter().all(|(w, _, _)| *w != v) {
                out.push((v, i as u32, j as u32));
            }
        }
    }
    let check = HexSurface {
        p,
        q,
        nodes: Vec::new(),
        pins: out.clone(),
    };
    for (c, m, n) in &faces {
        if check.rectangle(*c, *m, *n).is_none() {
            return Err(unmatched());
        }
    }
    Ok(out)
}

/// Grid nodes of the corners of every sub-block face from the known ones:
/// each face is an m × n index rectangle, and all faces of one host face
/// turn the same way (their outward normals agree), so two adjacent known
/// corners give the other two. The turn comes from a face with three known
/// corners (one at a host corner has them). `None` if some corner stays
/// unknown or two faces disagree.
fn walk_rectangles(
    faces: &[([VertexId; 4], u32, u32)],
    at: &mut BTreeMap<VertexId, (i64, i64)>,
) -> Option<()> {
    let len = |m: u32, n: u32, k: usize| i64::from(if k.is_multiple_of(2) { m } else { n });
    let mut turn = 0i64;
    for (c, m, n) in faces {
        for k in 0..4 {
            let (Some(a), Some(b), Some(d)) = (
                at.get(&c[k]),
                at.get(&c[(k + 1) % 4]),
                at.get(&c[(k + 3) % 4]),
            ) else {
                continue;
            };
            let (u, v) = ((b.0 - a.0, b.1 - a.1), (d.0 - a.0, d.1 - a.1));
            if len(*m, *n, k) > 0 {
                turn = (u.0 * v.1 - u.1 * v.0).signum();
            }
        }
        if turn != 0 {
            break;
        }
    }
    if turn == 0 {
        return None;
    }
    loop {
        let mut changed = false;
        for (c, m, n) in faces {
            for k in 0..4 {
                let (Some(&a), Some(&b)) = (at.get(&c[k]), at.get(&c[(k + 1) % 4])) else {
                    continue;
                };
                let l = len(*m, *n, k);
                let other = len(*m, *n, k + 1);
                let u = ((b.0 - a.0) / l.max(1), (b.1 - a.1) / l.max(1));
                let v = (-turn * u.1, turn * u.0);
                let d = (a.0 + v.0 * other, a.1 + v.1 * other);
                let e = (b.0 + v.0 * other, b.1 + v.1 * other);
                for (w, x) in [(c[(k + 3) % 4], d), (c[(k + 2) % 4], e)] {
                    match at.get(&w) {
                        Some(&y) if y != x => return None,
                        Some(_) => {}
                        None => {
                            at.insert(w, x);
                            changed = true;
                        }
                    }
                }
            }
        }
        if !changed {
            return Some(());
        }
    }
}
