//! The fine mesh: nodes and quad cells, filled sub-block by sub-block.
//!
//! Global node numbering is topological and deterministic: block vertices
//! first (in blocking order), then the interior nodes of each blocking edge
//! (in edge-key order), then each sub-block's interior nodes (row-major).
//! Shared edges are meshed once, so the mesh is conformal by construction.
//! Sub-block interiors are Coons patches (transfinite interpolation) from
//! their four edge meshes; edges along a boundary curve take that curve's
//! nodes, interior edges are straight and uniform (the explicit method).

use super::lines::{edge_lines, CurveIds, Frame, Lines, OnCurve};
use crate::blocking::{Blocking, SubBlock, TopologyError, VertexId};
use glam::DVec2;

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

/// Fills every sub-block of `blocking` placed at `positions`.
pub fn fill(blocking: &Blocking, positions: &[DVec2]) -> Result<Mesh, TopologyError> {
    crate::blocking::check_size(blocking.elements())?;
    let edges = blocking.edges()?;
    blocking.check_curve_spans()?;
    let mut nodes: Vec<DVec2> = positions.to_vec();
    let mut curve_ids = curve_node_ids(blocking, &mut nodes);
    let on_curve = |a, b| {
        let (c, ia, ib) = blocking.shared_curve(a, b)?;
        Some(OnCurve {
            curve: c.0 as usize,
            nodes: &blocking.curves[c.0 as usize].nodes[..],
            ia,
            ib,
        })
    };
    let lines = edge_lines(&edges, positions, on_curve, &mut curve_ids, &mut nodes);
    let (cells, grids) = fill_sub_blocks(blocking, &lines, &mut nodes);
    Ok(Mesh {
        nodes,
        cells,
        grids,
        block_vertex_count: blocking.vertices.len(),
        valence: blocking.valences(),
        boundary: boundary_runs(blocking, &curve_ids),
    })
}

/// Numbers every boundary-curve node up front, curve by curve (block
/// vertices keep theirs), so curve nodes come before edge interiors.
fn curve_node_ids(blocking: &Blocking, nodes: &mut Vec<DVec2>) -> CurveIds {
    let pins = blocking.vertices.iter().enumerate().flat_map(|(v, bv)| {
        bv.on_curves
            .iter()
            .map(move |&(c, i)| (c.0 as usize, i as usize, v as u32))
    });
    let mut ids = CurveIds::new(blocking.curves.iter().map(|c| c.nodes.len()), pins);
    for (c, curve) in blocking.curves.iter().enumerate() {
        for (i, &p) in curve.nodes.iter().enumerate() {
            ids.id(c, i, p, nodes);
        }
    }
    ids
}

/// The node ids along each outer curve, as boundary runs.
fn boundary_runs(blocking: &Blocking, curve_ids: &CurveIds) -> Vec<BoundaryEdge> {
    blocking
        .curves
        .iter()
        .zip(&curve_ids.0)
        .filter(|(c, _)| !c.interior)
        .map(|(c, ids)| BoundaryEdge {
            name: c.name.clone(),
            named: c.named,
            nodes: ids.clone(),
        })
        .collect()
}

/// Interior nodes and cells of every sub-block, appended to `nodes`.
///
/// Sub-block interiors are independent: their node ids and cell ranges are
/// fixed up front, then they are filled in parallel (rayon) into disjoint
/// slices, so the result does not depend on the thread count.
fn fill_sub_blocks(
    blocking: &Blocking,
    lines: &Lines<DVec2>,
    nodes: &mut Vec<DVec2>,
) -> (Vec<[u32; 4]>, Vec<SubBlockGrid>) {
    let interior = |sb: &SubBlock| (sb.dims[0] as usize - 1) * (sb.dims[1] as usize - 1);
    let cell_count = |sb: &SubBlock| sb.dims[0] as usize * sb.dims[1] as usize;
    let base = nodes.len();
    let mut node_off = Vec::with_capacity(blocking.sub_blocks.len());
    let mut cell_off = Vec::with_capacity(blocking.sub_blocks.len());
    let (mut nn, mut nc) = (0usize, 0usize);
    for sb in &blocking.sub_blocks {
        node_off.push(nn);
        cell_off.push(nc);
        nn += interior(sb);
        nc += cell_count(sb);
    }
    nodes.resize(base + nn, DVec2::ZERO);
    let mut cells = vec![[0u32; 4]; nc];
    let node_slices = split_by(&mut nodes[base..], &blocking.sub_blocks, interior);
    let cell_slices = split_by(&mut cells[..], &blocking.sub_blocks, cell_count);
    use rayon::prelude::*;
    let grids: Vec<SubBlockGrid> = blocking
        .sub_blocks
        .par_iter()
        .zip(node_slices.into_par_iter())
        .zip(cell_slices.into_par_iter())
        .enumerate()
        .map(|(s, ((sb, out_nodes), out_cells))| {
            let first_node = (base + node_off[s]) as u32;
            fill_sub_block(sb, lines, first_node, out_nodes, out_cells, cell_off[s])
        })
        .collect();
    (cells, grids)
}

/// `all` cut into consecutive slices of `len(sb)` items, one per sub-block.
fn split_by<'a, T>(
    mut all: &'a mut [T],
    sub_blocks: &[SubBlock],
    len: impl Fn(&SubBlock) -> usize,
) -> Vec<&'a mut [T]> {
    let mut out = Vec::with_capacity(sub_blocks.len());
    for sb in sub_blocks {
        let (head, tail) = all.split_at_mut(len(sb));
        out.push(head);
        all = tail;
    }
    out
}

/// Fills one sub-block: its interior nodes (ids from `first_node`) into
/// `out_nodes`, its cells into `out_cells`.
fn fill_sub_block(
    sb: &SubBlock,
    lines: &Lines<DVec2>,
    first_node: u32,
    out_nodes: &mut [DVec2],
    out_cells: &mut [[u32; 4]],
    first_cell: usize,
) -> SubBlockGrid {
    let frame = Frame::new(lines, sb.corners);
    let (w, h) = frame.size();
    let mut ids = frame.ids();
    let patch = frame.patch();
    let mut next = 0usize;
    for j in 1..h - 1 {
        for i in 1..w - 1 {
            ids[j * w + i] = first_node + next as u32;
            out_nodes[next] = patch.at(i, j);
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
