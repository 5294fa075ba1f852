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
        out[k] = corner_angle(q[(k + 1) % 4] - p, q[(k + 3) % 4] - p);
    }
    out
}

/// sin of the smallest turn a corner may make from straight (about
/// 6e-8°): a corner closer to 180° than this, on either side, is straight,
/// whatever the round-off of the solve made of it — so a template whose zero
/// divisions leave a sub-block corner at exactly 180° is refused in every
/// orientation, not only in those where rounding tips it past 180°.
pub const STRAIGHT_SIN: f64 = 1e-9;

/// Whether the corner between the edge vectors `next` and `prev` is
/// reflex, or straight within [`STRAIGHT_SIN`].
#[inline]
pub fn straight_or_reflex(next: DVec2, prev: DVec2) -> bool {
    let cross = next.perp_dot(prev);
    if cross <= 0.0 {
        return cross < 0.0 || next.dot(prev) < 0.0 || next == DVec2::ZERO || prev == DVec2::ZERO;
    }
    // cross > 0: nearly straight only if the sides point opposite ways
    // (lengths, not their squares: a 1e-90 block's squared products underflow)
    next.dot(prev) < 0.0 && cross <= STRAIGHT_SIN * next.length() * prev.length()
}

/// The interior angle (degrees) between the edge vectors `next` and `prev`
/// leaving one corner.
#[inline]
fn corner_angle(next: DVec2, prev: DVec2) -> f64 {
    let ang = next.perp_dot(prev).atan2(next.dot(prev)).to_degrees();
    if ang < 0.0 {
        ang + 360.0
    } else {
        ang
    }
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

/// What one pass over the elements measures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementQuality {
    pub min_angle_deg: f64,
    pub max_angle_deg: f64,
    pub min_scaled_jacobian: f64,
    /// Cells with a corner that is not strictly convex (see
    /// [`inverted_cells`], which also names their sub-blocks).
    pub inverted: usize,
}

/// Element angle range, min scaled Jacobian and the inversion count, in one
/// pass. Per cell: four edge vectors and their lengths (four square roots);
/// per corner: cross and dot products. The angle extremes are found by
/// comparing cosines (`dot / (|next| |prev|)`, monotonic in the angle on
/// convex corners) and converted with `atan2` only at the end, for the two
/// winning corners; a corner that is not convex gets its exact angle at
/// once (only an inverted mesh has any).
pub fn element_quality(mesh: &Mesh) -> ElementQuality {
    let nodes = &mesh.nodes;
    // cos extremes over convex corners, with the (cross, dot) of each
    let (mut max_cos, mut max_cos_at) = (f64::NEG_INFINITY, (0.0, 0.0));
    let (mut min_cos, mut min_cos_at) = (f64::INFINITY, (0.0, 0.0));
    // exact angles of corners that are not convex
    let (mut lo_bad, mut hi_bad) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut sj = f64::INFINITY;
    let mut inverted = 0usize;
    for c in &mesh.cells {
        let q = c.map(|i| nodes[i as usize]);
        let e = [q[1] - q[0], q[2] - q[1], q[3] - q[2], q[0] - q[3]];
        let len = e.map(DVec2::length);
        let mut bad = false;
        for k in 0..4 {
            // corner k: next = e[k], prev = -e[k - 1]
            let (a, b) = (e[(k + 3) % 4], e[k]);
            let cross = a.perp_dot(b);
            let dot = -a.dot(b);
            let l = len[k] * len[(k + 3) % 4];
            let j = if l > 0.0 { cross / l } else { 0.0 };
            sj = sj.min(j);
            // (far from underflow: the cosine and the straightness test are exact enough)
            if cross > 1e-280 && l > 0.0 {
                let cos = dot / l;
                if cos > max_cos {
                    (max_cos, max_cos_at) = (cos, (cross, dot));
                }
                if cos < min_cos {
                    (min_cos, min_cos_at) = (cos, (cross, dot));
                }
                bad |= dot < 0.0 && cross <= STRAIGHT_SIN * l;
            } else {
                let ang = corner_angle(b, -a);
                lo_bad = lo_bad.min(ang);
                hi_bad = hi_bad.max(ang);
                bad |= cross <= 0.0 || straight_or_reflex(b, -a);
            }
        }
        inverted += usize::from(bad);
    }
    let deg = |(cross, dot): (f64, f64)| {
        let a = f64::atan2(cross, dot).to_degrees();
        if a < 0.0 {
            a + 360.0
        } else {
            a
        }
    };
    let mut lo = lo_bad;
    let mut hi = hi_bad;
    if max_cos > f64::NEG_INFINITY {
        lo = lo.min(deg(max_cos_at));
        hi = hi.max(deg(min_cos_at));
    }
    ElementQuality {
        min_angle_deg: lo,
        max_angle_deg: hi,
        min_scaled_jacobian: sj,
        inverted,
    }
}

/// `element_quality` as (min angle, max angle, min scaled Jacobian).
#[cfg(test)]
fn triple(mesh: &Mesh) -> (f64, f64, f64) {
    let e = element_quality(mesh);
    (e.min_angle_deg, e.max_angle_deg, e.min_scaled_jacobian)
}

/// The straightforward `element_quality` (reference for tests).
#[cfg(test)]
fn element_quality_naive(mesh: &Mesh) -> (f64, f64, f64) {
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
    quality_and_inverted(blocking, positions, mesh).0
}

/// [`quality`] and the number of inverted cells, from the same pass.
pub fn quality_and_inverted(
    blocking: &Blocking,
    positions: &[DVec2],
    mesh: &Mesh,
) -> (Quality, usize) {
    let e = element_quality(mesh);
    (
        Quality {
            min_block_angle_deg: min_block_angle(blocking, positions),
            min_element_angle_deg: e.min_angle_deg,
            max_element_angle_deg: e.max_angle_deg,
            min_scaled_jacobian: e.min_scaled_jacobian,
        },
        e.inverted,
    )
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
        let q = sb.corners.map(|c| positions[c.0 as usize]);
        let (lo, hi) = bilinear_angle_range(q, sb.dims[0], sb.dims[1]);
        min = min.min(lo);
        max = max.max(hi);
    }
    (min, max)
}

/// (min, max) element corner angle of the uniform a × b bilinear grid on the
/// straight-sided quad `q`, in O(1): the element edges along grid line
/// t = t_j are exactly Δs · x_s(t_j) and those along s = s_i exactly
/// Δt · x_t(s_i), where x_s(t) = (1 − t)(q1 − q0) + t(q2 − q3) and
/// x_t(s) = (1 − s)(q3 − q0) + s(q2 − q1) each move along a straight
/// segment. So every element corner angle is θ(i, j) = angle(x_s(t_j),
/// x_t(s_i)) (lower-left and upper-right corners) or 180° − θ(i, j) (the
/// other two), and θ is the difference of two directions, each monotonic in
/// one index: its extremes over a range of (i, j) lie at the ends of both
/// ranges. Sixteen angles per sub-block instead of four per element.
pub fn bilinear_angle_range(q: [DVec2; 4], a: u32, b: u32) -> (f64, f64) {
    let (fa, fb) = (f64::from(a.max(1)), f64::from(b.max(1)));
    let xs = |j: u32| {
        let t = f64::from(j) / fb;
        (1.0 - t) * (q[1] - q[0]) + t * (q[2] - q[3])
    };
    let xt = |i: u32| {
        let s = f64::from(i) / fa;
        (1.0 - s) * (q[3] - q[0]) + s * (q[2] - q[1])
    };
    let theta = |i: u32, j: u32| corner_angle(xs(j), xt(i));
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut take = |x: f64| {
        lo = lo.min(x);
        hi = hi.max(x);
    };
    let (a, b) = (a.max(1), b.max(1));
    // lower-left corners: i in 0..a, j in 0..b; upper-right: i in 1..=a,
    // j in 1..=b; lower-right (180 − θ): i in 1..=a, j in 0..b; upper-left
    // (180 − θ): i in 0..a, j in 1..=b — each range by its two ends
    for i in [0, a - 1] {
        for j in [0, b - 1] {
            take(theta(i, j));
        }
    }
    for i in [1, a] {
        for j in [1, b] {
            take(theta(i, j));
        }
    }
    for i in [1, a] {
        for j in [0, b - 1] {
            take(180.0 - theta(i, j));
        }
    }
    for i in [0, a - 1] {
        for j in [1, b] {
            take(180.0 - theta(i, j));
        }
    }
    (lo, hi)
}

/// The sharpest element corner of the bilinear fill — the corner of
/// [`bilinear_angle_range`]'s minimum — as its (cross, dot) pair, found by
/// comparing cotangents instead of taking an `atan2` per corner (a choice
/// over millions of variants wants only the minimum). None when some of the
/// sixteen corners is not strictly convex: there the angle wraps and only
/// the range itself is right.
pub fn bilinear_sharpest_corner(q: [DVec2; 4], a: u32, b: u32) -> Option<(f64, f64)> {
    match bilinear_sharpest_corner_below(q, a, b, f64::INFINITY) {
        Sharpest::Corner(cross, dot) => Some((cross, dot)),
        _ => None,
    }
}

/// What [`bilinear_sharpest_corner_below`] found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Sharpest {
    /// The sharpest corner's (cross, dot).
    Corner(f64, f64),
    /// Corner `k` of [`bilinear_corner`] is sharper than asked.
    Below(usize),
    /// Some corner is not strictly convex.
    NotConvex,
}

/// Corner `k` (0..16) of the corners whose angles bound every element
/// angle of the bilinear fill of `q` with a × b elements (see
/// [`bilinear_angle_range`]), as (cross, dot) of its two sides: the
/// sub-block's own four corners first, then the other ends of the four
/// families' ranges (θ(i, j), or 180° − θ(i, j) by a negated dot).
pub fn bilinear_corner(q: [DVec2; 4], a: u32, b: u32, k: usize) -> (f64, f64) {
    let (a, b) = (a.max(1), b.max(1));
    let (a1, b1) = (a - 1, b - 1);
    let (i, j, flip) = match k {
        0 => (0, 0, false),
        1 => (a, b, false),
        2 => (a, 0, true),
        3 => (0, b, true),
        4 => (0, b1, false),
        5 => (a1, 0, false),
        6 => (a1, b1, false),
        7 => (1, 1, false),
        8 => (1, b, false),
        9 => (a, 1, false),
        10 => (1, 0, true),
        11 => (1, b1, true),
        12 => (a, b1, true),
        13 => (0, 1, true),
        14 => (a1, 1, true),
        _ => (a1, b, true),
    };
    let t = f64::from(j) / f64::from(b);
    let s = f64::from(i) / f64::from(a);
    let u = (1.0 - t) * (q[1] - q[0]) + t * (q[2] - q[3]);
    let v = (1.0 - s) * (q[3] - q[0]) + s * (q[2] - q[1]);
    let dot = u.dot(v);
    (u.perp_dot(v), if flip { -dot } else { dot })
}

/// [`bilinear_sharpest_corner`] that gives up as soon as a corner's
/// cotangent is above `cot_max` (an angle below acot(cot_max)).
pub fn bilinear_sharpest_corner_below(q: [DVec2; 4], a: u32, b: u32, cot_max: f64) -> Sharpest {
    let mut best: Option<(f64, f64)> = None;
    let mut best_cot = f64::NEG_INFINITY;
    for k in 0..16 {
        let (cross, dot) = bilinear_corner(q, a, b, k);
        if cross.is_nan() || dot.is_nan() || cross <= 0.0 {
            return Sharpest::NotConvex;
        }
        let cot = dot / cross;
        if cot > cot_max {
            return Sharpest::Below(k);
        }
        if best.is_none() || cot > best_cot {
            best_cot = cot;
            best = Some((cross, dot));
        }
    }
    match best {
        Some((cross, dot)) => Sharpest::Corner(cross, dot),
        None => Sharpest::NotConvex,
    }
}

/// The straightforward element-by-element range (reference for tests).
#[cfg(test)]
fn bilinear_angle_range_naive(q: [DVec2; 4], a: u32, b: u32) -> (f64, f64) {
    let [p00, p10, p11, p01] = q;
    let at = |i: u32, j: u32| {
        let s = i as f64 / a as f64;
        let t = j as f64 / b as f64;
        (1.0 - s) * (1.0 - t) * p00 + s * (1.0 - t) * p10 + s * t * p11 + (1.0 - s) * t * p01
    };
    let (mut min, mut max) = (f64::INFINITY, f64::NEG_INFINITY);
    for j in 0..b {
        for i in 0..a {
            let e = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
            for ang in corner_angles(e) {
                min = min.min(ang);
                max = max.max(ang);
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
            next.perp_dot(prev) <= 0.0 || straight_or_reflex(next, prev)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::Mesh;

    fn mesh_of(nodes: Vec<DVec2>, cells: Vec<[u32; 4]>) -> Mesh {
        Mesh {
            nodes,
            cells,
            grids: Vec::new(),
            block_vertex_count: 0,
            valence: Vec::new(),
            boundary: Vec::new(),
        }
    }

    #[test]
    fn bilinear_angle_extremes_lie_at_the_ends_of_the_grid_lines() {
        let mut seed = 7u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let mut tested = 0;
        while tested < 400 {
            let q = [
                DVec2::new(0.0, 0.0) + 0.6 * DVec2::new(rnd(), rnd()),
                DVec2::new(2.0, 0.0) + 0.6 * DVec2::new(rnd(), rnd()),
                DVec2::new(2.0, 1.5) + 0.6 * DVec2::new(rnd(), rnd()),
                DVec2::new(0.0, 1.5) + 0.6 * DVec2::new(rnd(), rnd()),
            ];
            if corner_angles(q).iter().any(|&x| x >= 180.0) {
                continue;
            }
            let (a, b) = (1 + (tested % 9) * 2, 1 + (tested % 5) * 3);
            let (lo, hi) = bilinear_angle_range(q, a, b);
            let (lo0, hi0) = bilinear_angle_range_naive(q, a, b);
            assert!(
                (lo - lo0).abs() < 1e-9 && (hi - hi0).abs() < 1e-9,
                "{q:?} {a}x{b}: {lo} {hi} vs {lo0} {hi0}"
            );
            // the sharpest corner by cotangents is the range's minimum
            if let Some((cross, dot)) = bilinear_sharpest_corner(q, a, b) {
                let sharpest = cross.atan2(dot).to_degrees();
                assert!(
                    (sharpest - lo0).abs() < 1e-9,
                    "{q:?} {a}x{b}: {sharpest} vs {lo0}"
                );
            }
            tested += 1;
        }
    }

    #[test]
    fn element_quality_equals_the_naive_walk() {
        // a distorted grid with a few degenerate, inverted and re-entrant cells
        let (w, h) = (40u32, 30u32);
        let mut nodes = Vec::new();
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for j in 0..=h {
            for i in 0..=w {
                nodes.push(DVec2::new(i as f64 + 0.4 * rnd(), j as f64 + 0.4 * rnd()));
            }
        }
        let id = |i: u32, j: u32| j * (w + 1) + i;
        let mut cells = Vec::new();
        for j in 0..h {
            for i in 0..w {
                cells.push([id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        let m = mesh_of(nodes.clone(), cells.clone());
        assert_eq!(triple(&m), element_quality_naive(&m));
        assert_eq!(element_quality(&m).inverted, inverted_cells(&m).0);
        // a regular grid: every corner exactly 90 degrees
        let reg: Vec<DVec2> = (0..=h)
            .flat_map(|j| (0..=w).map(move |i| DVec2::new(i as f64, j as f64)))
            .collect();
        let m = mesh_of(reg, cells.clone());
        assert_eq!(triple(&m), element_quality_naive(&m));
        // degenerate: repeated node, inverted and bow-tie cells
        nodes[5] = nodes[6];
        nodes.swap(100, 101);
        nodes[200] += DVec2::new(3.0, 2.0);
        for scale in [1.0, 1e-150, 1e-300, 1e150] {
            let scaled: Vec<DVec2> = nodes.iter().map(|p| *p * scale).collect();
            let m = mesh_of(scaled, cells.clone());
            let (a, b) = (triple(&m), element_quality_naive(&m));
            assert_eq!(
                element_quality(&m).inverted,
                inverted_cells(&m).0,
                "{scale}"
            );
            assert_eq!(a.0.to_bits(), b.0.to_bits(), "{scale}");
            assert_eq!(a.1.to_bits(), b.1.to_bits(), "{scale}");
            assert_eq!(a.2.to_bits(), b.2.to_bits(), "{scale}");
        }
    }
}
