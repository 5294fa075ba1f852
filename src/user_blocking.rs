//! Arbitrary 2D blockings given directly: block vertices and quad
//! sub-blocks of any valence. Vertices on the blocking's boundary stay
//! where they are given (or the ones the user lists as fixed); every other
//! vertex is placed by the one global symmetric solve of docs/design.md §4.2 —
//! the paper's "arbitrary block networks: all that is required is the
//! number of block vertices connected to a given vertex".

use crate::blocking::{BlockVertex, Blocking, Curve, CurveId, SubBlock, TopologyError, VertexId};
use crate::build;
use crate::mesh::{self, Mesh};
use crate::quality::{self, Quality};
use crate::solve::{self, SolveError};
use glam::DVec2;
use std::collections::BTreeMap;

#[derive(Debug, Clone, PartialEq)]
pub struct UserBlocking {
    /// Initial positions; fixed vertices keep theirs.
    pub vertices: Vec<DVec2>,
    /// Counter-clockwise vertex indices of every sub-block.
    pub quads: Vec<[usize; 4]>,
    /// Divisions (along corner 0→1, along 0→3) of every sub-block.
    pub dims: Vec<[u32; 2]>,
    /// Vertices that keep their position; None: the boundary vertices.
    pub fixed: Option<Vec<usize>>,
}

#[derive(Debug, Clone, PartialEq)]
pub enum UserBlockingError {
    BadIndex {
        quad: usize,
        index: usize,
    },
    RepeatedCorner {
        quad: usize,
    },
    ZeroDims {
        quad: usize,
    },
    /// Sub-block not counter-clockwise at the given positions.
    Clockwise {
        quad: usize,
    },
    /// One edge with two division numbers: (quad, side) pairs and values.
    EdgeDivisions {
        a: (usize, usize, u32),
        b: (usize, usize, u32),
    },
    /// More than two sub-blocks on an edge, or two on the same side.
    NonManifold {
        quads: Vec<usize>,
    },
    Unused {
        vertex: usize,
    },
    Singular,
    /// Sub-blocks inverted or non-convex after the solve.
    Inverted {
        quads: Vec<usize>,
    },
    Topology(TopologyError),
}

#[derive(Debug, Clone)]
pub struct PlacedBlocking {
    pub blocking: Blocking,
    pub positions: Vec<DVec2>,
    pub mesh: Option<Mesh>,
    pub quality: Option<Quality>,
    pub min_block_angle: f64,
    /// Free (solved) vertices.
    pub free: usize,
}

/// A sub-block side on an edge: (sub-block, side, divisions, runs from the
/// lower vertex id to the higher).
type EdgeUse = (usize, usize, u32, bool);

pub fn build_user(u: &UserBlocking, check_only: bool) -> Result<PlacedBlocking, UserBlockingError> {
    // the element cap before any curve or node is made
    let elements = u
        .dims
        .iter()
        .take(u.quads.len())
        .map(|d| u64::from(d[0]) * u64::from(d[1]))
        .fold(0u64, u64::saturating_add);
    crate::blocking::check_size(elements).map_err(UserBlockingError::Topology)?;
    let edges = edge_uses(u)?;
    let (boundary, boundary_edges) = boundary_of(&edges, u.vertices.len())?;
    let fixed: Vec<bool> = match &u.fixed {
        Some(f) => {
            let mut v = vec![false; u.vertices.len()];
            for &i in f {
                if i < v.len() {
                    v[i] = true;
                }
            }
            v
        }
        None => boundary,
    };
    let blocking = blocking_of(u, &boundary_edges, &fixed);
    blocking.edges().map_err(UserBlockingError::Topology)?;
    place(blocking, check_only)
}

/// Checks every quad (indices, distinct corners, dims, counter-clockwise)
/// and collects the sub-block sides on each edge (key: the vertex pair,
/// lower first); every vertex must be used.
fn edge_uses(
    u: &UserBlocking,
) -> Result<BTreeMap<(usize, usize), Vec<EdgeUse>>, UserBlockingError> {
    let nv = u.vertices.len();
    let mut edges: BTreeMap<(usize, usize), Vec<EdgeUse>> = BTreeMap::new();
    let mut used = vec![false; nv];
    for (q, c) in u.quads.iter().enumerate() {
        for &i in c {
            if i >= nv {
                return Err(UserBlockingError::BadIndex { quad: q, index: i });
            }
            used[i] = true;
        }
        for a in 0..4 {
            for b in a + 1..4 {
                if c[a] == c[b] {
                    return Err(UserBlockingError::RepeatedCorner { quad: q });
                }
            }
        }
        let d = u.dims.get(q).copied().unwrap_or([0, 0]);
        if d[0] == 0 || d[1] == 0 {
            return Err(UserBlockingError::ZeroDims { quad: q });
        }
        let p = c.map(|i| u.vertices[i]);
        let area = 0.5 * (0..4).map(|k| p[k].perp_dot(p[(k + 1) % 4])).sum::<f64>();
        if area <= 0.0 {
            return Err(UserBlockingError::Clockwise { quad: q });
        }
        for k in 0..4 {
            let (a, b) = (c[k], c[(k + 1) % 4]);
            edges
                .entry((a.min(b), a.max(b)))
                .or_default()
                .push((q, k, d[k % 2], a < b));
        }
    }
    if let Some(v) = used.iter().position(|&x| !x) {
        return Err(UserBlockingError::Unused { vertex: v });
    }
    Ok(edges)
}

/// The boundary vertices and the boundary edges (one sub-block side each);
/// every edge is used by at most two sides, from opposite directions and
/// with the same divisions.
fn boundary_of(
    edges: &BTreeMap<(usize, usize), Vec<EdgeUse>>,
    nv: usize,
) -> Result<(Vec<bool>, Vec<EdgeUse>), UserBlockingError> {
    let mut boundary = vec![false; nv];
    let mut boundary_edges = Vec::new();
    for (&(a, b), list) in edges {
        if list.len() > 2 || (list.len() == 2 && list[0].3 == list[1].3) {
            return Err(UserBlockingError::NonManifold {
                quads: list.iter().map(|x| x.0).collect(),
            });
        }
        if list.len() == 2 && list[0].2 != list[1].2 {
            return Err(UserBlockingError::EdgeDivisions {
                a: (list[0].0, list[0].1, list[0].2),
                b: (list[1].0, list[1].1, list[1].2),
            });
        }
        if list.len() == 1 {
            boundary[a] = true;
            boundary[b] = true;
            boundary_edges.push(list[0]);
        }
    }
    Ok((boundary, boundary_edges))
}

/// The blocking: boundary edges become curves (straight, uniform) in the
/// direction their sub-block runs them; only fixed vertices are pinned,
/// fixed interior vertices (user-listed) by a one-node curve.
fn blocking_of(u: &UserBlocking, boundary_edges: &[EdgeUse], fixed: &[bool]) -> Blocking {
    let nv = u.vertices.len();
    let mut vertices: Vec<BlockVertex> = (0..nv)
        .map(|i| BlockVertex {
            name: format!("v{i}"),
            on_curves: vec![],
        })
        .collect();
    let mut curves = Vec::new();
    for &(q, k, n, _) in boundary_edges {
        let (s, t) = (u.quads[q][k], u.quads[q][(k + 1) % 4]);
        let (ps, pt) = (u.vertices[s], u.vertices[t]);
        let id = CurveId(curves.len() as u32);
        curves.push(Curve {
            name: format!("q{q}.side{k}"),
            nodes: (0..=n).map(|i| ps.lerp(pt, i as f64 / n as f64)).collect(),
            interior: false,
            named: false,
        });
        if fixed[s] && fixed[t] {
            vertices[s].on_curves.push((id, 0));
            vertices[t].on_curves.push((id, n));
        }
    }
    for v in &mut vertices {
        v.on_curves.sort();
    }
    for i in 0..nv {
        if fixed[i] && vertices[i].on_curves.is_empty() {
            let id = CurveId(curves.len() as u32);
            curves.push(Curve {
                name: format!("pin{i}"),
                nodes: vec![u.vertices[i]],
                interior: true,
                named: false,
            });
            vertices[i].on_curves.push((id, 0));
        }
    }
    let sub_blocks: Vec<SubBlock> = u
        .quads
        .iter()
        .enumerate()
        .map(|(q, c)| SubBlock {
            name: format!("q{q}"),
            corners: c.map(|i| VertexId(i as u32)),
            dims: u.dims[q],
        })
        .collect();
    Blocking {
        vertices,
        sub_blocks,
        curves,
    }
}

/// The one global solve, validity, and (unless `check_only`) the mesh and
/// its quality.
fn place(blocking: Blocking, check_only: bool) -> Result<PlacedBlocking, UserBlockingError> {
    let positions = solve::solve_positions(&blocking).map_err(|e| match e {
        SolveError::Singular { .. } => UserBlockingError::Singular,
    })?;
    let free = blocking
        .vertices
        .iter()
        .filter(|v| !v.is_boundary())
        .count();
    match build::check_valid(&blocking, &positions) {
        Ok(()) => {}
        Err(build::BuildError::Inverted { sub_blocks }) => {
            return Err(UserBlockingError::Inverted {
                quads: sub_blocks
                    .iter()
                    .filter_map(|(n, _)| n.strip_prefix('q').and_then(|x| x.parse().ok()))
                    .collect(),
            })
        }
        Err(_) => return Err(UserBlockingError::Inverted { quads: vec![] }),
    }
    let min_block_angle = quality::min_block_angle(&blocking, &positions);
    let (mesh, q) = if check_only {
        (None, None)
    } else {
        let m = mesh::fill(&blocking, &positions).map_err(UserBlockingError::Topology)?;
        let (q, inverted) = quality::quality_and_inverted(&blocking, &positions, &m);
        if inverted > 0 {
            let (_, blocks) = quality::inverted_cells(&m);
            return Err(UserBlockingError::Inverted {
                quads: blocks.iter().map(|&b| b as usize).collect(),
            });
        }
        (Some(m), Some(q))
    };
    Ok(PlacedBlocking {
        blocking,
        positions,
        mesh,
        quality: q,
        min_block_angle,
        free,
    })
}
