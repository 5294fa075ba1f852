//! Which corners are one point, which block edges are one edge, and the
//! checks that the blocks fit together: no gap, no T-junction, no overlap,
//! each edge shared by at most two blocks from opposite sides.

use super::{EdgeRef, NetworkError};
use crate::build::BlockSpec;
use crate::edge_mesh::{EdgeMesh, Shape};
use glam::DVec2;
use std::collections::BTreeMap;

/// Edge key (lower point id, higher) → the block edges on it, with whether
/// the block runs it from the higher id to the lower.
pub(super) type EdgeMap = BTreeMap<(usize, usize), Vec<(EdgeRef, bool)>>;

/// Corner identification and edge sharing.
pub(super) struct Topology {
    /// Global point id of every block corner.
    pub(super) corner_ids: Vec<Vec<usize>>,
    pub(super) edges: EdgeMap,
}

impl Topology {
    /// The edges two blocks share (first block's edge, second block's), in
    /// edge-key order.
    pub(super) fn shared(&self) -> Vec<(EdgeRef, EdgeRef)> {
        self.edges
            .values()
            .filter(|list| list.len() == 2)
            .map(|list| (list[0].0, list[1].0))
            .collect()
    }
}

/// The network's topology, or the first way its blocks do not fit.
pub(super) fn topology(specs: &[BlockSpec]) -> Result<Topology, NetworkError> {
    let (tol, near) = tolerances(specs);
    let mut grid = CornerGrid::new(near);
    let mut corner_ids = Vec::with_capacity(specs.len());
    for (b, s) in specs.iter().enumerate() {
        let mut ids = Vec::with_capacity(s.corners.len());
        for (k, &p) in s.corners.iter().enumerate() {
            ids.push(grid.identify(p, (b, k), tol)?);
        }
        corner_ids.push(ids);
    }
    let edges = share_edges(&corner_ids)?;
    check_t_junctions(specs, &grid.points, &corner_ids, &edges, tol)?;
    check_overlaps(specs, tol)?;
    Ok(Topology { corner_ids, edges })
}

/// The smallest box holding `points`.
fn bounds<'a>(points: impl IntoIterator<Item = &'a DVec2>) -> (DVec2, DVec2) {
    points.into_iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    )
}

/// (distance at which two corners are one point, distance below which two
/// distinct corners are reported as a gap).
fn tolerances(specs: &[BlockSpec]) -> (f64, f64) {
    let (lo, hi) = bounds(specs.iter().flat_map(|s| s.corners.iter()));
    let scale = (hi - lo).length().max(1e-300);
    let tol = 1e-9 * scale;
    let min_edge = specs
        .iter()
        .flat_map(|s| {
            let k = s.corners.len();
            (0..k).map(move |i| (s.corners[(i + 1) % k] - s.corners[i]).length())
        })
        .fold(f64::INFINITY, f64::min);
    let near = (1e-3 * min_edge).max(2.0 * tol);
    (tol, near)
}

/// The distinct corner points so far, bucketed in cells of the gap
/// distance so that a lookup only visits the 3 × 3 cells around a point.
struct CornerGrid {
    cell: f64,
    buckets: BTreeMap<(i64, i64), Vec<usize>>,
    points: Vec<DVec2>,
    /// The first (block, corner) at each point, for gap diagnostics.
    owner: Vec<(usize, usize)>,
}

impl CornerGrid {
    fn new(cell: f64) -> Self {
        CornerGrid {
            cell,
            buckets: BTreeMap::new(),
            points: Vec::new(),
            owner: Vec::new(),
        }
    }

    fn key(&self, p: DVec2) -> (i64, i64) {
        (
            (p.x / self.cell).floor() as i64,
            (p.y / self.cell).floor() as i64,
        )
    }

    /// The point id of corner `at` = (block, corner) at `p`: an existing
    /// point within `tol`, else a new one; a point nearer than the gap
    /// distance but farther than `tol` is a gap.
    fn identify(&mut self, p: DVec2, at: (usize, usize), tol: f64) -> Result<usize, NetworkError> {
        let near = self.cell;
        let (cx, cy) = self.key(p);
        let mut found = None;
        for dx in -1..=1 {
            for dy in -1..=1 {
                let Some(ids) = self.buckets.get(&(cx + dx, cy + dy)) else {
                    continue;
                };
                for &id in ids {
                    let d = (self.points[id] - p).length();
                    if d <= tol {
                        found = Some(id);
                    } else if d < near && found.is_none() {
                        return Err(NetworkError::Gap {
                            a: self.owner[id],
                            b: at,
                            distance: d,
                        });
                    }
                }
            }
        }
        if let Some(id) = found {
            return Ok(id);
        }
        let id = self.points.len();
        self.points.push(p);
        self.owner.push(at);
        self.buckets.entry((cx, cy)).or_default().push(id);
        Ok(id)
    }
}

/// Block edges by the pair of points they join; at most two blocks, from
/// opposite sides, on one edge.
fn share_edges(corner_ids: &[Vec<usize>]) -> Result<EdgeMap, NetworkError> {
    let mut edges = EdgeMap::new();
    for (b, ids) in corner_ids.iter().enumerate() {
        let k = ids.len();
        for e in 0..k {
            let (a, c) = (ids[e], ids[(e + 1) % k]);
            edges
                .entry((a.min(c), a.max(c)))
                .or_default()
                .push((EdgeRef { block: b, edge: e }, a > c));
        }
    }
    for list in edges.values() {
        let bad = list.len() > 2 || (list.len() == 2 && list[0].1 == list[1].1);
        if bad {
            return Err(NetworkError::BadSharing {
                edges: list.iter().map(|(e, _)| *e).collect(),
            });
        }
    }
    Ok(edges)
}

/// T-junctions: a corner strictly inside a straight unshared edge.
fn check_t_junctions(
    specs: &[BlockSpec],
    points: &[DVec2],
    corner_ids: &[Vec<usize>],
    edges: &EdgeMap,
    tol: f64,
) -> Result<(), NetworkError> {
    for (&(a, c), list) in edges {
        let [(er, _)] = list[..] else { continue };
        let mesh = &specs[er.block].edges[er.edge];
        // the test is against the straight segment: curved edges are not checked
        if *mesh != EdgeMesh::default() && !matches!(mesh.shape, Shape::Line) {
            continue;
        }
        let (pa, pc) = (points[a], points[c]);
        let d = pc - pa;
        let len2 = d.length_squared();
        for (b, ids) in corner_ids.iter().enumerate() {
            if b == er.block {
                continue;
            }
            for (k, &id) in ids.iter().enumerate() {
                if id == a || id == c {
                    continue;
                }
                let q = points[id] - pa;
                let t = q.dot(d) / len2;
                if t > 1e-9 && t < 1.0 - 1e-9 && d.perp_dot(q).abs() / len2.sqrt() <= tol {
                    return Err(NetworkError::TJunction {
                        edge: er,
                        block: b,
                        corner: k,
                    });
                }
            }
        }
    }
    Ok(())
}

/// Overlaps: a corner strictly inside another (convex) block. Blocks are
/// swept in order of their boxes' left sides, so only pairs whose boxes
/// meet are tested.
fn check_overlaps(specs: &[BlockSpec], tol: f64) -> Result<(), NetworkError> {
    let bbox: Vec<(DVec2, DVec2)> = specs.iter().map(|s| bounds(&s.corners)).collect();
    let mut order: Vec<usize> = (0..specs.len()).collect();
    order.sort_by(|&i, &j| bbox[i].0.x.total_cmp(&bbox[j].0.x).then(i.cmp(&j)));
    for (oi, &i) in order.iter().enumerate() {
        for &j in &order[oi + 1..] {
            if bbox[j].0.x >= bbox[i].1.x - tol {
                break;
            }
            if bbox[j].0.y >= bbox[i].1.y - tol || bbox[i].0.y >= bbox[j].1.y - tol {
                continue;
            }
            if overlaps(&specs[i].corners, &specs[j].corners, tol)
                || overlaps(&specs[j].corners, &specs[i].corners, tol)
            {
                return Err(NetworkError::Overlap {
                    a: i.min(j),
                    b: i.max(j),
                });
            }
        }
    }
    Ok(())
}

/// Whether a corner (or the centroid) of `b` lies strictly inside convex `a`.
fn overlaps(a: &[DVec2], b: &[DVec2], tol: f64) -> bool {
    let inside = |p: DVec2| {
        let k = a.len();
        (0..k).all(|i| {
            let e = a[(i + 1) % k] - a[i];
            e.perp_dot(p - a[i]) > tol * e.length()
        })
    };
    let centroid = b.iter().copied().sum::<DVec2>() / b.len() as f64;
    b.iter().any(|&p| inside(p)) || inside(centroid)
}
