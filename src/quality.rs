//! Quality measures: corner angles of sub-blocks and elements, scaled
//! Jacobian. The paper's measure (`min_block_angle_deg`) is the smallest
//! corner angle of all sub-blocks that have a singular vertex as a corner.

use crate::blocking::Blocking;
use crate::mesh::Mesh;
use glam::DVec2;
use serde::Serialize;

/// Interior angle (degrees, in (0, 360)) at each corner of a
/// counter-clockwise quad; > 180 means a re-entrant (or inverted) corner.
pub fn corner_angles(q: [DVec2; 4]) -> [f64; 4] {
    let mut out = [0.0; 4];
    for k in 0..4 {
        let p = q[k];
        let next = q[(k + 1) % 4] - p;
        let prev = q[(k + 3) % 4] - p;
        let ang = next.perp_dot(prev).atan2(next.dot(prev)).to_degrees();
        out[k] = if ang < 0.0 { ang + 360.0 } else { ang };
    }
    out
}

/// Minimum over corners of sin(angle) — the scaled Jacobian of a quad.
pub fn scaled_jacobian(q: [DVec2; 4]) -> f64 {
    let mut m = f64::INFINITY;
    for k in 0..4 {
        let p = q[k];
        let next = q[(k + 1) % 4] - p;
        let prev = q[(k + 3) % 4] - p;
        let l = next.length() * prev.length();
        let j = if l > 0.0 {
            next.perp_dot(prev) / l
        } else {
            0.0
        };
        m = m.min(j);
    }
    m
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Quality {
    /// Paper's measure; 90 when there is no singular vertex (by convention
    /// the min corner angle over all sub-blocks is then reported instead).
    pub min_block_angle_deg: f64,
    pub min_element_angle_deg: f64,
    pub max_element_angle_deg: f64,
    pub min_scaled_jacobian: f64,
}

/// Smallest corner angle of the sub-blocks touching a singular vertex (all
/// sub-blocks when there is none).
pub fn min_block_angle(blocking: &Blocking, positions: &[DVec2]) -> f64 {
    let singular = blocking.singular_vertices();
    let mut min = f64::INFINITY;
    for sb in &blocking.sub_blocks {
        if !singular.is_empty() && !sb.corners.iter().any(|c| singular.contains(c)) {
            continue;
        }
        let q = sb.corners.map(|c| positions[c.0 as usize]);
        for a in corner_angles(q) {
            min = min.min(a);
        }
    }
    min
}

/// Element angle range and min scaled Jacobian over a mesh.
pub fn element_quality(mesh: &Mesh) -> (f64, f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    let mut sj = f64::INFINITY;
    for c in &mesh.cells {
        let q = c.map(|i| mesh.nodes[i as usize]);
        for a in corner_angles(q) {
            lo = lo.min(a);
            hi = hi.max(a);
        }
        sj = sj.min(scaled_jacobian(q));
    }
    (lo, hi, sj)
}

pub fn quality(blocking: &Blocking, positions: &[DVec2], mesh: &Mesh) -> Quality {
    let (lo, hi, sj) = element_quality(mesh);
    Quality {
        min_block_angle_deg: min_block_angle(blocking, positions),
        min_element_angle_deg: lo,
        max_element_angle_deg: hi,
        min_scaled_jacobian: sj,
    }
}

/// Minimum element corner angle of the bilinear fill of every sub-block,
/// computed from the sub-block corners alone (no mesh is made): the
/// elements of a bilinear patch are evaluated on its grid.
pub fn min_element_angle_bilinear(blocking: &Blocking, positions: &[DVec2]) -> f64 {
    element_angle_range_bilinear(blocking, positions).0
}

/// (min, max) element corner angle of the bilinear fill of every sub-block.
pub fn element_angle_range_bilinear(blocking: &Blocking, positions: &[DVec2]) -> (f64, f64) {
    let mut min = f64::INFINITY;
    let mut max = f64::NEG_INFINITY;
    for sb in &blocking.sub_blocks {
        let [p00, p10, p11, p01] = sb.corners.map(|c| positions[c.0 as usize]);
        let (a, b) = (sb.dims[0], sb.dims[1]);
        let at = |i: u32, j: u32| {
            let s = i as f64 / a as f64;
            let t = j as f64 / b as f64;
            (1.0 - s) * (1.0 - t) * p00 + s * (1.0 - t) * p10 + s * t * p11 + (1.0 - s) * t * p01
        };
        for j in 0..b {
            for i in 0..a {
                let q = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
                for ang in corner_angles(q) {
                    min = min.min(ang);
                    max = max.max(ang);
                }
            }
        }
    }
    (min, max)
}

/// Cells with a corner whose signed angle is not strictly convex (zero or
/// negative cross product): their count and the sub-blocks they lie in.
pub fn inverted_cells(mesh: &Mesh) -> (usize, Vec<u32>) {
    let sb = mesh.cell_sub_block();
    let mut count = 0;
    let mut blocks: Vec<u32> = Vec::new();
    for (i, c) in mesh.cells.iter().enumerate() {
        let q = c.map(|k| mesh.nodes[k as usize]);
        let bad = (0..4).any(|k| {
            let next = q[(k + 1) % 4] - q[k];
            let prev = q[(k + 3) % 4] - q[k];
            next.perp_dot(prev) <= 0.0
        });
        if bad {
            count += 1;
            if !blocks.contains(&sb[i]) {
                blocks.push(sb[i]);
            }
        }
    }
    blocks.sort_unstable();
    (count, blocks)
}
