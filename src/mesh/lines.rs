//! What the 2D and 3D fills share: node ids along boundary curves, the
//! node line of every blocking edge, and the four-sided frame of a grid
//! (a 2D sub-block, a hex face). Both fills number nodes through these, so
//! the numbering rules live in one place.

use super::coons::{Coons, Point};
use crate::blocking::{edge_key, EdgeKey, VertexId};
use std::collections::BTreeMap;

/// Not numbered yet.
const UNSET: u32 = u32::MAX;

/// One id per boundary-curve node, shared by every edge along the curve
/// (so blocks meeting on a curve with different block vertices on either
/// side still share its nodes).
pub(super) struct CurveIds(pub Vec<Vec<u32>>);

impl CurveIds {
    /// Curves of `lens` nodes; `pins` (curve, node, vertex): a block vertex
    /// on a curve node is that node.
    pub fn new(
        lens: impl Iterator<Item = usize>,
        pins: impl Iterator<Item = (usize, usize, u32)>,
    ) -> CurveIds {
        let mut ids: Vec<Vec<u32>> = lens.map(|n| vec![UNSET; n]).collect();
        for (c, i, v) in pins {
            ids[c][i] = v;
        }
        CurveIds(ids)
    }

    /// The id of node `k` of curve `c` at `p`, numbered on first use.
    pub fn id<P>(&mut self, c: usize, k: usize, p: P, nodes: &mut Vec<P>) -> u32 {
        let id = &mut self.0[c][k];
        if *id == UNSET {
            *id = nodes.len() as u32;
            nodes.push(p);
        }
        *id
    }
}

/// The nodes of one blocking edge (positions and ids), from its lower-id
/// vertex to its higher.
pub(super) struct Line<P> {
    pub pos: Vec<P>,
    pub ids: Vec<u32>,
    /// Straight between block vertices, its interior nodes its own (not a
    /// curve's).
    pub straight: bool,
}

/// The nodes of `curve` from index `ia` to `ib` (either way round).
pub(super) fn curve_span<P: Copy>(curve: &[P], ia: u32, ib: u32) -> Vec<P> {
    let (lo, hi) = (ia.min(ib) as usize, ia.max(ib) as usize);
    let mut pos = curve[lo..=hi].to_vec();
    if ia > ib {
        pos.reverse();
    }
    pos
}

/// A boundary curve, a ↦ b by its node indices `ia`, `ib`.
pub(super) struct OnCurve<'a, P> {
    pub curve: usize,
    pub nodes: &'a [P],
    pub ia: u32,
    pub ib: u32,
}

/// The node line of every blocking edge (`edges`: key → divisions), in
/// edge-key order: along a boundary curve (`on_curve`) its nodes, numbered
/// on first use in curve order; otherwise straight and uniform between the
/// block vertices, its interior nodes numbered here.
pub(super) fn edge_lines<'a, P: Point + 'a>(
    edges: &BTreeMap<EdgeKey, u32>,
    positions: &[P],
    on_curve: impl Fn(VertexId, VertexId) -> Option<OnCurve<'a, P>>,
    curve_ids: &mut CurveIds,
    nodes: &mut Vec<P>,
) -> Lines<P> {
    let mut lines = BTreeMap::new();
    for (&(a, b), &n) in edges {
        let line = match on_curve(a, b) {
            Some(on) => {
                let (lo, hi) = (on.ia.min(on.ib) as usize, on.ia.max(on.ib) as usize);
                let mut ids: Vec<u32> = (lo..=hi)
                    .map(|k| curve_ids.id(on.curve, k, on.nodes[k], nodes))
                    .collect();
                if on.ia > on.ib {
                    ids.reverse();
                }
                Line {
                    pos: curve_span(on.nodes, on.ia, on.ib),
                    ids,
                    straight: false,
                }
            }
            None => straight(positions, a, b, n, nodes),
        };
        lines.insert((a, b), line);
    }
    Lines(lines)
}

/// A straight uniform edge a → b of `n` divisions; its interior nodes get
/// new ids.
fn straight<P: Point>(
    positions: &[P],
    a: VertexId,
    b: VertexId,
    n: u32,
    nodes: &mut Vec<P>,
) -> Line<P> {
    let (pa, pb) = (positions[a.0 as usize], positions[b.0 as usize]);
    let pos: Vec<P> = (0..=n).map(|i| pa.lerp(pb, i as f64 / n as f64)).collect();
    let mut ids = Vec::with_capacity(pos.len());
    ids.push(a.0);
    for p in &pos[1..pos.len() - 1] {
        ids.push(nodes.len() as u32);
        nodes.push(*p);
    }
    ids.push(b.0);
    Line {
        pos,
        ids,
        straight: true,
    }
}

/// The node lines of all blocking edges.
pub(super) struct Lines<P>(BTreeMap<EdgeKey, Line<P>>);

impl<P: Copy> Lines<P> {
    /// The line of edge u–v, oriented from u to v.
    pub fn side(&self, u: VertexId, v: VertexId) -> Line<P> {
        let e = &self.0[&edge_key(u, v)];
        if u <= v {
            Line {
                pos: e.pos.clone(),
                ids: e.ids.clone(),
                straight: e.straight,
            }
        } else {
            Line {
                pos: e.pos.iter().rev().copied().collect(),
                ids: e.ids.iter().rev().copied().collect(),
                straight: e.straight,
            }
        }
    }

    /// Maps the interior nodes of edge u–v by `f` (in the line and in
    /// `nodes`) if the edge is straight (its nodes its own).
    pub fn project_straight(
        &mut self,
        u: VertexId,
        v: VertexId,
        nodes: &mut [P],
        f: impl Fn(P) -> P,
    ) {
        let Some(e) = self.0.get_mut(&edge_key(u, v)) else {
            return;
        };
        if !e.straight {
            return;
        }
        let n = e.pos.len();
        for k in 1..n.saturating_sub(1) {
            let p = f(e.pos[k]);
            e.pos[k] = p;
            nodes[e.ids[k] as usize] = p;
        }
    }
}

/// The four sides of a grid with corners c0 c1 c2 c3 (i along c0→c1, j
/// along c0→c3), each oriented with i or j increasing.
pub(super) struct Frame<P> {
    pub bottom: Line<P>,
    pub right: Line<P>,
    pub top: Line<P>,
    pub left: Line<P>,
}

impl<P: Point> Frame<P> {
    pub fn new(lines: &Lines<P>, c: [VertexId; 4]) -> Frame<P> {
        Frame {
            bottom: lines.side(c[0], c[1]),
            right: lines.side(c[1], c[2]),
            top: lines.side(c[3], c[2]),
            left: lines.side(c[0], c[3]),
        }
    }

    /// Nodes along i and along j.
    pub fn size(&self) -> (usize, usize) {
        (self.bottom.ids.len(), self.left.ids.len())
    }

    /// Row-major `w × h` grid of `T` with the sides' values on its frame
    /// (rows first, then columns, which win at the corners) and `fill`
    /// inside.
    fn framed<T: Copy>(&self, of: impl Fn(&Line<P>) -> &[T], fill: T) -> Vec<T> {
        let (w, h) = self.size();
        let mut out = vec![fill; w * h];
        let (bottom, top) = (of(&self.bottom), of(&self.top));
        let (left, right) = (of(&self.left), of(&self.right));
        for i in 0..w {
            out[i] = bottom[i];
            out[(h - 1) * w + i] = top[i];
        }
        for j in 0..h {
            out[j * w] = left[j];
            out[j * w + w - 1] = right[j];
        }
        out
    }

    /// Node ids on the frame, 0 inside.
    pub fn ids(&self) -> Vec<u32> {
        self.framed(|l| &l.ids, 0)
    }

    /// Positions on the frame; inside, a placeholder the caller overwrites.
    pub fn positions(&self) -> Vec<P> {
        self.framed(|l| &l.pos, self.bottom.pos[0])
    }

    /// The Coons patch of the four sides.
    pub fn patch(&self) -> Coons<'_, P> {
        Coons::new(
            &self.bottom.pos,
            &self.top.pos,
            &self.left.pos,
            &self.right.pos,
        )
    }
}
