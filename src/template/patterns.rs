//! Confining the refinement (paper §9, last paragraph): symmetric replicas
//! of a hex blocking across coordinate planes. One mirror (2 blocks) leaves
//! the singularities on two outer faces, two mirrors (4 blocks) on one, three
//! mirrors (8 blocks) on none. The union is one hex blocking (vertices on the
//! plane shared, curves in the plane shared), solved as a whole: its new
//! interior vertices (on the mirror plane) come from the hex energy, so the
//! union is again exact.

use crate::blocking::hex::{Hex, HexBlocking, HexCurve, HexVertex};
use crate::blocking::VertexId;
use glam::DVec3;

/// Name suffix of mirrored copies per axis.
const TAG: [&str; 3] = ["'x", "'y", "'z"];

/// The union of `b` (placed at `pos`) and its mirror image across the plane
/// x_axis = `plane`, with the reflected positions (a reference for
/// [`crate::solve::hex::solve_positions_near`]: the 4- and 8-block unions have
/// a direction the energy does not fix). Vertices within `tol` of the plane
/// are shared.
pub fn mirror_union(
    b: &HexBlocking,
    pos: &[DVec3],
    axis: usize,
    plane: f64,
    tol: f64,
) -> (HexBlocking, Vec<DVec3>) {
    let reflect = |p: DVec3| {
        let mut q = p;
        q[axis] = 2.0 * plane - p[axis];
        q
    };
    let nc = b.curves.len();
    let mut curves = b.curves.clone();
    // mirrored curve index of each curve (itself when it lies in the plane)
    let mut curve_map = Vec::with_capacity(nc);
    for c in &b.curves {
        if c.nodes.iter().all(|p| (p[axis] - plane).abs() <= tol) {
            curve_map.push(curve_map.len() as u32);
        } else {
            curve_map.push(curves.len() as u32);
            curves.push(HexCurve {
                name: format!("{}{}", c.name, TAG[axis]),
                nodes: c.nodes.iter().map(|&p| reflect(p)).collect(),
            });
        }
    }
    // keep self-mapped curves at their own index
    for (i, m) in curve_map.iter_mut().enumerate() {
        if (*m as usize) < nc {
            *m = i as u32;
        }
    }
    let mut vertices = b.vertices.clone();
    let mut refpos = pos.to_vec();
    let mut vmap = Vec::with_capacity(b.vertices.len());
    for (i, v) in b.vertices.iter().enumerate() {
        if (pos[i][axis] - plane).abs() <= tol {
            vmap.push(VertexId(i as u32));
        } else {
            vmap.push(VertexId(vertices.len() as u32));
            refpos.push(reflect(pos[i]));
            vertices.push(HexVertex {
                name: format!("{}{}", v.name, TAG[axis]),
                on_curves: v
                    .on_curves
                    .iter()
                    .map(|&(c, k)| (curve_map[c as usize], k))
                    .collect(),
            });
        }
    }
    let mut hexes = b.hexes.clone();
    for h in &b.hexes {
        let c = h.corners.map(|v| vmap[v.0 as usize]);
        hexes.push(Hex {
            name: format!("{}{}", h.name, TAG[axis]),
            // a reflection reverses orientation: swap along local s
            corners: [c[1], c[0], c[3], c[2], c[5], c[4], c[7], c[6]],
            dims: h.dims,
        });
    }
    let mut u = HexBlocking {
        vertices,
        hexes,
        curves,
        surfaces: Vec::new(),
    };
    // host edges that end up inside the union (e.g. the line x = y = 0 of
    // the 4-block pattern) no longer pin their vertices: those are unknowns
    // of the hex energy like every interior vertex
    let boundary = u.boundary_vertices();
    for (v, on) in u.vertices.iter_mut().zip(boundary) {
        if !on {
            v.on_curves.clear();
        }
    }
    (u, refpos)
}
