//! The fine mesh: nodes and quad cells, filled sub-block by sub-block.
//!
//! Global node numbering is topological and deterministic: block vertices
//! first (in blocking order), then the interior nodes of each blocking edge
//! (in edge-key order), then each sub-block's interior nodes (row-major).
//! Shared edges are meshed once, so the mesh is conformal by construction.
//! Sub-block interiors are Coons patches (transfinite interpolation) from
//! their four edge meshes; edges along a boundary curve take that curve's
//! nodes, interior edges are straight and uniform (the explicit method).

use crate::blocking::{edge_key, Blocking, EdgeKey, TopologyError, VertexId};
use glam::DVec2;
use std::collections::BTreeMap;

/// The structured grid of one sub-block: node ids, row-major with `i`
/// along corner 0→1 (dims[0]+1 nodes) and `j` along 0→3.
#[derive(Debug, Clone, PartialEq)]
pub struct SubBlockGrid {
    pub name: String,
    pub dims: [u32; 2],
    pub corners: [VertexId; 4],
    pub nodes: Vec<u32>,
    /// First cell of this sub-block in `Mesh::cells` (cells are contiguous).
    pub first_cell: usize,
}

impl SubBlockGrid {
    pub fn node(&self, i: u32, j: u32) -> u32 {
        self.nodes[(j * (self.dims[0] + 1) + i) as usize]
    }
}

/// A named run of boundary nodes (one host-block edge).
#[derive(Debug, Clone, PartialEq)]
pub struct BoundaryEdge {
    pub name: String,
    /// Named by the user; unnamed runs belong to the default patch.
    pub named: bool,
    pub nodes: Vec<u32>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    pub nodes: Vec<DVec2>,
    /// Counter-clockwise quads.
    pub cells: Vec<[u32; 4]>,
    pub grids: Vec<SubBlockGrid>,
    /// Node id of each block vertex (block vertex i is node i).
    pub block_vertex_count: usize,
    /// Number of blocking edges at each block vertex.
    pub valence: Vec<u32>,
    pub boundary: Vec<BoundaryEdge>,
}

impl Mesh {
    pub fn cell_sub_block(&self) -> Vec<u32> {
        let mut out = vec![0u32; self.cells.len()];
        for (g, grid) in self.grids.iter().enumerate() {
            let n = (grid.dims[0] * grid.dims[1]) as usize;
            out[grid.first_cell..grid.first_cell + n].fill(g as u32);
        }
        out
    }

    /// Whether node `i` lies on the outer boundary.
    pub fn boundary_flags(&self) -> Vec<bool> {
        let mut b = vec![false; self.nodes.len()];
        for e in &self.boundary {
            for &n in &e.nodes {
                b[n as usize] = true;
            }
        }
        b
    }

    pub fn mean_edge_length(&self) -> f64 {
        let mut sum = 0.0;
        for c in &self.cells {
            for k in 0..4 {
                sum += (self.nodes[c[k] as usize] - self.nodes[c[(k + 1) % 4] as usize]).length();
            }
        }
        sum / (4 * self.cells.len()).max(1) as f64
    }
}

/// Nodes of one blocking edge, from its lower-id vertex to its higher.
struct EdgeNodes {
    positions: Vec<DVec2>,
    ids: Vec<u32>,
}

/// Fills every sub-block of `blocking` placed at `positions`.
pub fn fill(blocking: &Blocking, positions: &[DVec2]) -> Result<Mesh, TopologyError> {
    crate::blocking::check_size(blocking.elements())?;
    let edges = blocking.edges()?;
    blocking.check_curve_spans()?;
    let nv = blocking.vertices.len();
    let mut nodes: Vec<DVec2> = positions.to_vec();
    // every boundary-curve node gets one id, shared by all edges along the
    // curve (so blocks meeting on a curve with different block vertices on
    // either side still share its nodes)
    let mut curve_ids: Vec<Vec<u32>> = blocking
        .curves
        .iter()
        .map(|c| vec![u32::MAX; c.nodes.len()])
        .collect();
    for (v, bv) in blocking.vertices.iter().enumerate() {
        for &(c, i) in &bv.on_curves {
            curve_ids[c.0 as usize][i as usize] = v as u32;
        }
    }
    for (c, ids) in curve_ids.iter_mut().enumerate() {
        for (i, id) in ids.iter_mut().enumerate() {
            if *id == u32::MAX {
                *id = nodes.len() as u32;
                nodes.push(blocking.curves[c].nodes[i]);
            }
        }
    }
    let mut edge_nodes: BTreeMap<EdgeKey, EdgeNodes> = BTreeMap::new();
    for (&(a, b), &n) in &edges {
        let pa = positions[a.0 as usize];
        let pb = positions[b.0 as usize];
        if let Some((c, ia, ib)) = blocking.shared_curve(a, b) {
            let curve = &blocking.curves[c.0 as usize].nodes;
            let ids_c = &curve_ids[c.0 as usize];
            let (lo, hi) = (ia.min(ib) as usize, ia.max(ib) as usize);
            let mut pts = curve[lo..=hi].to_vec();
            let mut ids = ids_c[lo..=hi].to_vec();
            if ia > ib {
                pts.reverse();
                ids.reverse();
            }
            edge_nodes.insert(
                (a, b),
                EdgeNodes {
                    positions: pts,
                    ids,
                },
            );
            continue;
        }
        let pts: Vec<DVec2> = (0..=n).map(|i| pa.lerp(pb, i as f64 / n as f64)).collect();
        let mut ids = Vec::with_capacity(pts.len());
        ids.push(a.0);
        for p in &pts[1..pts.len() - 1] {
            ids.push(nodes.len() as u32);
            nodes.push(*p);
        }
        ids.push(b.0);
        edge_nodes.insert(
            (a, b),
            EdgeNodes {
                positions: pts,
                ids,
            },
        );
    }
    // side k of a sub-block, oriented from corner k to corner k+1
    let side = |u: VertexId, v: VertexId| -> (Vec<DVec2>, Vec<u32>) {
        let e = &edge_nodes[&edge_key(u, v)];
        if u <= v {
            (e.positions.clone(), e.ids.clone())
        } else {
            (
                e.positions.iter().rev().copied().collect(),
                e.ids.iter().rev().copied().collect(),
            )
        }
    };
    // Sub-block interiors are independent: their node ids and cell ranges
    // are fixed up front, then they are filled in parallel (rayon) into
    // disjoint slices, so the result does not depend on the thread count.
    let base = nodes.len();
    let mut node_off = Vec::with_capacity(blocking.sub_blocks.len());
    let mut cell_off = Vec::with_capacity(blocking.sub_blocks.len());
    let (mut nn, mut nc) = (0usize, 0usize);
    for sb in &blocking.sub_blocks {
        node_off.push(nn);
        cell_off.push(nc);
        nn += (sb.dims[0] as usize - 1) * (sb.dims[1] as usize - 1);
        nc += sb.dims[0] as usize * sb.dims[1] as usize;
    }
    nodes.resize(base + nn, DVec2::ZERO);
    let mut cells = vec![[0u32; 4]; nc];
    let mut node_slices: Vec<&mut [DVec2]> = Vec::with_capacity(node_off.len());
    let mut rest = &mut nodes[base..];
    for sb in &blocking.sub_blocks {
        let (head, tail) = rest.split_at_mut((sb.dims[0] as usize - 1) * (sb.dims[1] as usize - 1));
        node_slices.push(head);
        rest = tail;
    }
    let mut cell_slices: Vec<&mut [[u32; 4]]> = Vec::with_capacity(cell_off.len());
    let mut rest = &mut cells[..];
    for sb in &blocking.sub_blocks {
        let (head, tail) = rest.split_at_mut(sb.dims[0] as usize * sb.dims[1] as usize);
        cell_slices.push(head);
        rest = tail;
    }
    use rayon::prelude::*;
    let grids: Vec<SubBlockGrid> = blocking
        .sub_blocks
        .par_iter()
        .zip(node_slices.into_par_iter())
        .zip(cell_slices.into_par_iter())
        .enumerate()
        .map(|(s, ((sb, out_nodes), out_cells))| {
            fill_sub_block(
                sb,
                &side,
                (base + node_off[s]) as u32,
                out_nodes,
                out_cells,
                cell_off[s],
            )
        })
        .collect();
    // boundary runs: the node ids along each outer curve
    let boundary = blocking
        .curves
        .iter()
        .zip(&curve_ids)
        .filter(|(c, _)| !c.interior)
        .map(|(c, ids)| BoundaryEdge {
            name: c.name.clone(),
            named: c.named,
            nodes: ids.clone(),
        })
        .collect();
    Ok(Mesh {
        nodes,
        cells,
        grids,
        block_vertex_count: nv,
        valence: blocking.valences(),
        boundary,
    })
}

/// Fills one sub-block: its interior nodes (ids from `first_node`) into
/// `out_nodes`, its cells into `out_cells`.
fn fill_sub_block(
    sb: &crate::blocking::SubBlock,
    side: &(dyn Fn(VertexId, VertexId) -> (Vec<DVec2>, Vec<u32>) + Sync),
    first_node: u32,
    out_nodes: &mut [DVec2],
    out_cells: &mut [[u32; 4]],
    first_cell: usize,
) -> SubBlockGrid {
    let [a, b] = sb.dims;
    let (bottom_p, bottom) = side(sb.corners[0], sb.corners[1]);
    let (right_p, right) = side(sb.corners[1], sb.corners[2]);
    let (top_rev_p, top_rev) = side(sb.corners[2], sb.corners[3]);
    let (left_rev_p, left_rev) = side(sb.corners[3], sb.corners[0]);
    // top and left, oriented with i and j increasing
    let top_p: Vec<DVec2> = top_rev_p.into_iter().rev().collect();
    let top: Vec<u32> = top_rev.into_iter().rev().collect();
    let left_p: Vec<DVec2> = left_rev_p.into_iter().rev().collect();
    let left: Vec<u32> = left_rev.into_iter().rev().collect();
    let (w, h) = (a as usize + 1, b as usize + 1);
    let mut ids = vec![0u32; w * h];
    for i in 0..w {
        ids[i] = bottom[i];
        ids[(h - 1) * w + i] = top[i];
    }
    for j in 0..h {
        ids[j * w] = left[j];
        ids[j * w + w - 1] = right[j];
    }
    let patch = super::coons::Coons::new(&bottom_p, &top_p, &left_p, &right_p);
    let mut next = 0usize;
    for j in 1..h - 1 {
        for i in 1..w - 1 {
            let x = patch.at(i, j);
            ids[j * w + i] = first_node + next as u32;
            out_nodes[next] = x;
            next += 1;
        }
    }
    let mut k = 0;
    for j in 0..h - 1 {
        for i in 0..w - 1 {
            out_cells[k] = [
                ids[j * w + i],
                ids[j * w + i + 1],
                ids[(j + 1) * w + i + 1],
                ids[(j + 1) * w + i],
            ];
            k += 1;
        }
    }
    SubBlockGrid {
        name: sb.name.clone(),
        dims: sb.dims,
        corners: sb.corners,
        nodes: ids,
        first_cell,
    }
}
