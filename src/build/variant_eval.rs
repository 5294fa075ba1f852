//! Fast evaluation of internal-division variants (the inner loop of
//! `build::choose` for the paper's objective `max_min_angle`).
//!
//! The generic path instantiates a `Blocking` (strings, BTreeMaps), solves
//! with a heap `DMatrix` and checks validity — every variant allocates. Here
//! everything that depends only on the template and orientation (vertex
//! indexing, which vertices are free, sub-block corners, singular vertices)
//! is computed once in [`VariantEvaluator::new`]; per variant only the
//! pinned positions are looked up on the boundary curves, a ≤ 8 × 8 dense
//! system is filled in a reused workspace and solved by Cholesky, validity
//! is checked and `min_block_angle` computed — no heap allocation.
//!
//! Variants with a zero division number merge vertices and change the
//! topology; they are reported as [`Outcome::Generic`] and the caller uses
//! `build::place` for them ([`choose_max_min_angle`] does).
//!
//! The results equal the generic path's up to round-off (positions to
//! ~1e-15 relative; the same valid/invalid classification and scores).

use super::place::{self as build};
use super::spec::{BuildError, Objective};
use crate::blocking::Curve;
use crate::divisions::{self, Bounds};
use crate::quality;
use crate::template::{Orientation, Place, TemplateDef};
use glam::DVec2;

/// Largest number of template vertices / free vertices / sub-blocks.
pub const MAX_VERTICES: usize = 24;
pub const MAX_FREE: usize = 8;
pub const MAX_SUB_BLOCKS: usize = 16;

const SIGN: [f64; 4] = [1.0, -1.0, 1.0, -1.0];

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// Valid variant with its `min_block_angle` (degrees).
    Scored(f64),
    /// `build::place` would reject this variant (singular solve, inverted
    /// sub-block or zero-length edge); call it for the precise error.
    Invalid,
    /// Not handled by the fast path (zero division numbers, or a template
    /// too large for the fixed workspace): use `build::place`.
    Generic,
}

#[derive(Debug, Clone, Copy)]
struct Sb {
    /// Template vertex index of each corner, counter-clockwise in the block.
    corners: [u8; 4],
    /// Internal-number indices of the two dims.
    dims: [u8; 2],
    touches_singular: bool,
}

/// Per template + orientation + curves precomputation and the reused
/// workspace. Borrows the curves; cheap to create.
pub struct VariantEvaluator<'a> {
    def: &'a TemplateDef,
    orient: Orientation,
    curves: &'a [Curve],
    supported: bool,
    nv: usize,
    /// Unknown index of each vertex (u8::MAX when pinned).
    unknown: [u8; MAX_VERTICES],
    nf: usize,
    sbs: [Sb; MAX_SUB_BLOCKS],
    nsb: usize,
    /// Unique undirected sub-block sides (for the zero-length check).
    edges: [(u8, u8); 4 * MAX_SUB_BLOCKS],
    nedges: usize,
    positions: [DVec2; MAX_VERTICES],
}

impl<'a> VariantEvaluator<'a> {
    pub fn new(def: &'a TemplateDef, orient: Orientation, curves: &'a [Curve]) -> Self {
        let nv = def.vertices.len();
        let nsb = def.sub_blocks.len();
        let mut ev = VariantEvaluator {
            def,
            orient,
            curves,
            supported: false,
            nv,
            unknown: [u8::MAX; MAX_VERTICES],
            nf: 0,
            sbs: [Sb {
                corners: [0; 4],
                dims: [0; 2],
                touches_singular: false,
            }; MAX_SUB_BLOCKS],
            nsb,
            edges: [(0, 0); 4 * MAX_SUB_BLOCKS],
            nedges: 0,
            positions: [DVec2::ZERO; MAX_VERTICES],
        };
        if nv > MAX_VERTICES || nsb > MAX_SUB_BLOCKS {
            return ev;
        }
        let index = |name: &str| def.vertices.iter().position(|(n, _)| *n == name);
        for (s, sd) in def.sub_blocks.iter().enumerate() {
            let mut c = [0u8; 4];
            for (ck, name) in c.iter_mut().zip(sd.corners) {
                match index(name) {
                    Some(i) => *ck = i as u8,
                    None => return ev,
                }
            }
            let mut dims = [sd.dims[0] as u8, sd.dims[1] as u8];
            if orient.mirror {
                c = [c[0], c[3], c[2], c[1]];
                dims = [dims[1], dims[0]];
            }
            ev.sbs[s] = Sb {
                corners: c,
                dims,
                touches_singular: false,
            };
            for k in 0..4 {
                let (a, b) = (c[k].min(c[(k + 1) % 4]), c[k].max(c[(k + 1) % 4]));
                if !ev.edges[..ev.nedges].contains(&(a, b)) {
                    ev.edges[ev.nedges] = (a, b);
                    ev.nedges += 1;
                }
            }
        }
        let mut nf = 0;
        for (i, (_, place)) in def.vertices.iter().enumerate() {
            if matches!(place, Place::Interior) {
                if nf == MAX_FREE {
                    return ev;
                }
                ev.unknown[i] = nf as u8;
                nf += 1;
            }
        }
        ev.nf = nf;
        // singular vertices: interior with valence ≠ 4 (topology is fixed
        // while every division number is ≥ 1)
        let mut valence = [0u32; MAX_VERTICES];
        for &(a, b) in &ev.edges[..ev.nedges] {
            valence[a as usize] += 1;
            valence[b as usize] += 1;
        }
        let singular = |v: u8| ev.unknown[v as usize] != u8::MAX && valence[v as usize] != 4;
        let any_singular = (0..nv).any(|v| singular(v as u8));
        for s in 0..nsb {
            let c = ev.sbs[s].corners;
            ev.sbs[s].touches_singular = !any_singular || c.iter().any(|&v| singular(v));
        }
        ev.supported = true;
        ev
    }

    /// Whether some sub-block corner at the last evaluated positions has a
    /// cosine above `cos_max` (an angle below its acos). The corner element
    /// of a bilinear fill has the sub-block's corner angle, so such a
    /// variant's smallest element angle is below that angle too.
    pub fn some_corner_sharper(&self, cos_max: f64) -> bool {
        self.sbs[..self.nsb].iter().any(|sb| {
            let q = sb.corners.map(|c| self.positions[c as usize]);
            (0..4).any(|k| {
                let (next, prev) = (q[(k + 1) % 4] - q[k], q[(k + 3) % 4] - q[k]);
                next.dot(prev) > cos_max * next.length() * prev.length()
            })
        })
    }

    /// (min, max) element corner angle of the bilinear fill of every
    /// sub-block at the positions of the last `Scored` evaluation of `n`.
    pub fn element_angle_range(&self, n: &[u32]) -> (f64, f64) {
        let mut min = f64::INFINITY;
        let mut max = f64::NEG_INFINITY;
        for sb in &self.sbs[..self.nsb] {
            let q = sb.corners.map(|c| self.positions[c as usize]);
            let (lo, hi) =
                quality::bilinear_angle_range(q, n[sb.dims[0] as usize], n[sb.dims[1] as usize]);
            min = min.min(lo);
            max = max.max(hi);
        }
        (min, max)
    }

    /// Block-vertex positions of the last `Scored`/`Invalid` evaluation, in
    /// template vertex order (the generic path's order when no vertices
    /// merge).
    pub fn positions(&self) -> &[DVec2] {
        &self.positions[..self.nv]
    }

    /// Pinned node of a boundary template vertex, chosen as
    /// `Blocking::pinned` does (first of its sorted curve memberships).
    fn pin(&self, place: &Place, n: &[u32], ext: &[u32]) -> Option<DVec2> {
        let k = ext.len();
        let (curve, idx) = match *place {
            Place::Corner(c) => {
                let bc = self.orient.block_corner(c) as usize;
                let prev = (bc + k - 1) % k;
                if bc < prev {
                    (bc, 0)
                } else {
                    (prev, ext[prev])
                }
            }
            Place::Edge(e, terms) => {
                let (be, rev) = self.orient.block_edge(e);
                let be = be as usize;
                let t: u32 = terms.iter().map(|&i| n[i]).sum();
                let idx = if rev { ext[be].checked_sub(t)? } else { t };
                if idx == 0 {
                    let prev = (be + k - 1) % k;
                    if be < prev {
                        (be, 0)
                    } else {
                        (prev, ext[prev])
                    }
                } else if idx == ext[be] {
                    let next = (be + 1) % k;
                    if next < be {
                        (next, 0)
                    } else {
                        (be, idx)
                    }
                } else {
                    (be, idx)
                }
            }
            Place::Interior => return None,
        };
        self.curves[curve].nodes.get(idx as usize).copied()
    }

    /// Evaluates one full internal vector (template labelling).
    #[allow(clippy::needless_range_loop)] // dense triangular index loops
    pub fn evaluate(&mut self, n: &[u32]) -> Outcome {
        let def = self.def;
        if !self.supported || n.len() != def.params.len() || n.contains(&0) {
            return Outcome::Generic;
        }
        let ext = self.orient.to_block(&def.external_numbers(n));
        for (k, &e) in ext.iter().enumerate() {
            if self.curves[k].divisions() != e {
                return Outcome::Generic;
            }
        }
        for (i, (_, place)) in def.vertices.iter().enumerate() {
            if self.unknown[i] == u8::MAX {
                match self.pin(place, n, &ext) {
                    Some(p) => self.positions[i] = p,
                    None => return Outcome::Generic,
                }
            }
        }
        // assemble the normal matrix and right-hand side
        let nf = self.nf;
        let mut a = [[0.0f64; MAX_FREE]; MAX_FREE];
        let mut rhs = [DVec2::ZERO; MAX_FREE];
        for sb in &self.sbs[..self.nsb] {
            let w = 1.0 / (n[sb.dims[0] as usize] as f64 * n[sb.dims[1] as usize] as f64);
            let mut known = DVec2::ZERO;
            for (j, &c) in sb.corners.iter().enumerate() {
                if self.unknown[c as usize] == u8::MAX {
                    known += SIGN[j] * self.positions[c as usize];
                }
            }
            for (i, &ci) in sb.corners.iter().enumerate() {
                let ui = self.unknown[ci as usize];
                if ui == u8::MAX {
                    continue;
                }
                for (j, &cj) in sb.corners.iter().enumerate() {
                    let uj = self.unknown[cj as usize];
                    if uj != u8::MAX {
                        a[ui as usize][uj as usize] += w * SIGN[i] * SIGN[j];
                    }
                }
                rhs[ui as usize] -= w * SIGN[i] * known;
            }
        }
        // Cholesky A = L Lᵀ in place (lower triangle)
        let (mut dmin, mut dmax) = (f64::INFINITY, 0.0f64);
        for j in 0..nf {
            let mut d = a[j][j];
            for k in 0..j {
                d -= a[j][k] * a[j][k];
            }
            if d.is_nan() || d <= 0.0 {
                return Outcome::Invalid;
            }
            let d = d.sqrt();
            a[j][j] = d;
            dmin = dmin.min(d);
            dmax = dmax.max(d);
            for i in j + 1..nf {
                let mut s = a[i][j];
                for k in 0..j {
                    s -= a[i][k] * a[j][k];
                }
                a[i][j] = s / d;
            }
        }
        // same near-singularity guard as solve::solve_positions
        if nf > 0 && dmin <= 1e-7 * dmax {
            return Outcome::Invalid;
        }
        let mut y = [DVec2::ZERO; MAX_FREE];
        for i in 0..nf {
            let mut s = rhs[i];
            for k in 0..i {
                s -= a[i][k] * y[k];
            }
            y[i] = s / a[i][i];
        }
        for i in (0..nf).rev() {
            let mut s = y[i];
            for k in i + 1..nf {
                s -= a[k][i] * y[k];
            }
            y[i] = s / a[i][i];
        }
        for v in 0..self.nv {
            let u = self.unknown[v];
            if u != u8::MAX {
                self.positions[v] = y[u as usize];
            }
        }
        self.check_and_score()
    }

    /// `build::check_valid` and `quality::min_block_angle` on the solved
    /// positions.
    fn check_and_score(&self) -> Outcome {
        let pos = &self.positions[..self.nv];
        let (lo, hi) = pos.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(*p), hi.max(*p)),
        );
        let diag = (hi - lo).length().max(f64::MIN_POSITIVE);
        let short = 1e-9 * diag;
        for &(a, b) in &self.edges[..self.nedges] {
            if (pos[a as usize] - pos[b as usize]).length() <= short {
                return Outcome::Invalid;
            }
        }
        let mut min = f64::INFINITY;
        for sb in &self.sbs[..self.nsb] {
            let q = sb.corners.map(|c| pos[c as usize]);
            let area = 0.5 * (0..4).map(|k| q[k].perp_dot(q[(k + 1) % 4])).sum::<f64>();
            if area.is_nan() || area <= 0.0 {
                return Outcome::Invalid;
            }
            // a reflex or straight corner (what check_valid rejects, the
            // same predicate); otherwise the smallest angle has the largest
            // cot = dot / cross
            let mut best_cot = f64::NEG_INFINITY;
            let mut best = (0.0, 0.0);
            for k in 0..4 {
                let next = q[(k + 1) % 4] - q[k];
                let prev = q[(k + 3) % 4] - q[k];
                let (cross, dot) = (next.perp_dot(prev), next.dot(prev));
                if crate::quality::straight_or_reflex(next, prev) {
                    return Outcome::Invalid;
                }
                if sb.touches_singular {
                    let cot = if cross > 0.0 {
                        dot / cross
                    } else {
                        f64::INFINITY
                    };
                    if cot > best_cot {
                        best_cot = cot;
                        best = (cross, dot);
                    }
                }
            }
            if sb.touches_singular {
                let ang = f64::atan2(best.0, best.1).to_degrees();
                min = min.min(if ang < 0.0 { ang + 360.0 } else { ang });
            }
        }
        Outcome::Scored(min)
    }
}

/// One variant through the fast path (see [`VariantEvaluator::evaluate`]).
pub fn evaluate_variant(ev: &mut VariantEvaluator<'_>, n: &[u32]) -> Outcome {
    ev.evaluate(n)
}

/// What a choice depends on: the template, its placement, the block's
/// divisions, the objective and bound, and the boundary nodes (by a 128-bit
/// hash of their coordinates' bits).
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
struct ChoiceKey {
    template: &'static str,
    sides: usize,
    orient: Orientation,
    ext: Vec<u32>,
    objective: Objective,
    min: u32,
    curves: (u64, u64),
}

fn curves_hash(curves: &[Curve]) -> (u64, u64) {
    use std::hash::{Hash, Hasher};
    // two independent SipHash streams (different leading keys)
    let mut a = std::collections::hash_map::DefaultHasher::new();
    let mut b = std::collections::hash_map::DefaultHasher::new();
    0x9e37_79b9_7f4a_7c15u64.hash(&mut b);
    for c in curves {
        c.nodes.len().hash(&mut a);
        c.nodes.len().hash(&mut b);
        for p in &c.nodes {
            let bits = [p.x.to_bits(), p.y.to_bits()];
            bits.hash(&mut a);
            bits.hash(&mut b);
        }
    }
    (a.finish(), b.finish())
}

thread_local! {
    /// Choices made in this thread: a block is built when it is refined,
    /// again inside every network it joins and again when it is written,
    /// and the choice is the costly part; it is the same every time.
    static CHOICES: std::cell::RefCell<std::collections::HashMap<ChoiceKey, (Vec<u32>, usize)>> =
        std::cell::RefCell::new(std::collections::HashMap::new());
}

/// Bound on remembered choices (the memo is cleared when it is reached).
const MAX_CHOICES: usize = 4096;

/// The internal numbers `objective` picks (see [`choose_uncached`]),
/// computed once per template, placement, divisions, objective and
/// boundary nodes, and remembered for the next build of the same block.
pub fn choose(
    def: &TemplateDef,
    orient: Orientation,
    ext: &[u32],
    curves: &[Curve],
    objective: Objective,
    min: u32,
) -> Result<(Vec<u32>, usize), BuildError> {
    let key = ChoiceKey {
        template: def.name,
        sides: def.sides,
        orient,
        ext: ext.to_vec(),
        objective,
        min,
        curves: curves_hash(curves),
    };
    if let Some(hit) = CHOICES.with(|m| m.borrow().get(&key).cloned()) {
        return Ok(hit);
    }
    let result = choose_uncached(def, orient, ext, curves, objective, min)?;
    CHOICES.with(|m| {
        let mut m = m.borrow_mut();
        if m.len() >= MAX_CHOICES {
            m.clear();
        }
        m.insert(key, result.clone());
    });
    Ok(result)
}

/// `build::choose` on the allocation-free path, for every objective: the
/// same best variant (ties within 1e-9 to the first in enumeration order),
/// count and errors. `max_min_element_angle` takes the bilinear element
/// angles in O(1) per sub-block (`quality::bilinear_angle_range`);
/// `min_elements` places only the variants whose element count can win.
pub fn choose_uncached(
    def: &TemplateDef,
    orient: Orientation,
    ext: &[u32],
    curves: &[Curve],
    objective: Objective,
    min: u32,
) -> Result<(Vec<u32>, usize), BuildError> {
    let mut ev = VariantEvaluator::new(def, orient, curves);
    let np = def.params.len();
    let mut best_n = vec![0u32; np];
    let mut best: Option<f64> = None;
    let mut count = 0usize;
    let mut last_err: Option<BuildError> = None;
    let mut last_invalid: Option<Vec<u32>> = None;
    divisions::enumerate(def, &orient.from_block(ext), Bounds { min }, &mut |n| {
        count += 1;
        // the element count is known without placing: a variant that
        // cannot beat the best is not placed at all
        if objective == Objective::MinElements {
            let s = -(def.elements(n) as f64);
            if best.is_some_and(|b| s <= b + 1e-9) {
                return true;
            }
        }
        let s = match ev.evaluate(n) {
            Outcome::Scored(angle) => match objective {
                Objective::MaxMinAngle => Some(angle),
                // a sub-block corner sharper than the best so far (by a
                // margin far above rounding) bounds this variant below it
                Objective::MaxMinElementAngle
                    if best
                        .is_some_and(|b| ev.some_corner_sharper((b - 1e-6).to_radians().cos())) =>
                {
                    None
                }
                Objective::MaxMinElementAngle => Some(ev.element_angle_range(n).0),
                Objective::MinElements => Some(-(def.elements(n) as f64)),
            },
            Outcome::Invalid => {
                // the precise error is only needed if nothing is valid
                match &mut last_invalid {
                    Some(v) => v.copy_from_slice(n),
                    None => last_invalid = Some(n.to_vec()),
                }
                last_err = None;
                None
            }
            Outcome::Generic => match build::place(def, n, orient, curves) {
                Ok(placed) => Some(build::score(def, n, &placed, objective)),
                Err(e) => {
                    last_err = Some(e);
                    last_invalid = None;
                    None
                }
            },
        };
        if let Some(s) = s {
            if best.is_none_or(|b| s > b + 1e-9) {
                best = Some(s);
                best_n.copy_from_slice(n);
            }
        }
        true
    });
    if best.is_some() {
        return Ok((best_n, count));
    }
    if count == 0 {
        return Err(BuildError::Infeasible {
            external: ext.to_vec(),
        });
    }
    if let Some(n) = last_invalid {
        build::place(def, &n, orient, curves)?;
    }
    Err(last_err.unwrap_or(BuildError::Infeasible {
        external: ext.to_vec(),
    }))
}
