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
/// Largest number of block sides (external numbers).
pub const MAX_SIDES: usize = 8;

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
    /// The corners (0..4) with a free vertex, with its unknown index, and
    /// the pinned corners, in corner order (the assembly's loops without a
    /// test per corner).
    free: [(u8, u8); 4],
    nfree: u8,
    pinned: [u8; 4],
    npinned: u8,
}

/// Per template + orientation + curves precomputation and the reused
/// workspace. Borrows the curves; cheap to create.
pub struct VariantEvaluator<'a> {
    def: &'a TemplateDef,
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
    /// How each pinned vertex finds its node (worked out once: the
    /// orientation's index arithmetic is per template, not per variant).
    pins: [Pin; MAX_VERTICES],
    /// Block edge of each template edge.
    block_edge: [u8; MAX_SIDES],
    /// The (sub-block, bilinear corner) that ruled out the last variant in
    /// [`Self::min_element_angle`].
    killer: Option<(usize, usize)>,
    /// The (sub-block, corner) of the last scored variant's block angle,
    /// and the one that last ruled a variant out by it.
    sharpest: (usize, usize),
    block_killer: Option<(usize, usize)>,
}

/// Where a pinned template vertex lies: a block corner (the same node for
/// every variant) or a node of block edge `edge` at the sum of `terms`,
/// counted from the edge's end when `rev`; `start` and `end` are the nodes
/// `Blocking::pinned` takes at the edge's two ends (the first of the sorted
/// curve memberships), None where a curve lacks them.
#[derive(Debug, Clone, Copy)]
enum Pin {
    Free,
    Corner(Option<DVec2>),
    Edge {
        edge: u8,
        rev: bool,
        terms: &'static [usize],
        start: Option<DVec2>,
        end: Option<DVec2>,
    },
}

impl<'a> VariantEvaluator<'a> {
    pub fn new(def: &'a TemplateDef, orient: Orientation, curves: &'a [Curve]) -> Self {
        let nv = def.vertices.len();
        let nsb = def.sub_blocks.len();
        let mut ev = VariantEvaluator {
            def,
            curves,
            supported: false,
            nv,
            unknown: [u8::MAX; MAX_VERTICES],
            nf: 0,
            sbs: [Sb {
                corners: [0; 4],
                dims: [0; 2],
                touches_singular: false,
                free: [(0, 0); 4],
                nfree: 0,
                pinned: [0; 4],
                npinned: 0,
            }; MAX_SUB_BLOCKS],
            nsb,
            edges: [(0, 0); 4 * MAX_SUB_BLOCKS],
            nedges: 0,
            positions: [DVec2::ZERO; MAX_VERTICES],
            pins: [Pin::Free; MAX_VERTICES],
            block_edge: [0; MAX_SIDES],
            killer: None,
            sharpest: (0, 0),
            block_killer: None,
        };
        if nv > MAX_VERTICES || nsb > MAX_SUB_BLOCKS || def.external.len() > MAX_SIDES {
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
                ..ev.sbs[s]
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
        for sb in &mut ev.sbs[..nsb] {
            for (j, &c) in sb.corners.iter().enumerate() {
                let u = ev.unknown[c as usize];
                if u == u8::MAX {
                    sb.pinned[sb.npinned as usize] = j as u8;
                    sb.npinned += 1;
                } else {
                    sb.free[sb.nfree as usize] = (j as u8, u);
                    sb.nfree += 1;
                }
            }
        }
        let k = def.external.len();
        for e in 0..k {
            ev.block_edge[e] = orient.block_edge(e as u8).0;
        }
        let node = |curve: usize, last: bool| {
            let c = curves.get(curve)?;
            c.nodes
                .get(if last { c.divisions() as usize } else { 0 })
                .copied()
        };
        // the node at the start of block edge `be` as Blocking::pinned picks it
        let start = |be: usize| {
            let prev = (be + k - 1) % k;
            if be < prev {
                node(be, false)
            } else {
                node(prev, true)
            }
        };
        let end = |be: usize| {
            let next = (be + 1) % k;
            if next < be {
                node(next, false)
            } else {
                node(be, true)
            }
        };
        for (i, (_, place)) in def.vertices.iter().enumerate() {
            ev.pins[i] = match *place {
                Place::Interior => Pin::Free,
                Place::Corner(c) => Pin::Corner(start(orient.block_corner(c) as usize)),
                Place::Edge(e, terms) => {
                    let (be, rev) = orient.block_edge(e);
                    Pin::Edge {
                        edge: be,
                        rev,
                        terms,
                        start: start(be as usize),
                        end: end(be as usize),
                    }
                }
            };
        }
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

    /// The smallest element corner angle of the bilinear fill of every
    /// sub-block at the last `Scored` evaluation of `n` (the minimum of
    /// [`Self::element_angle_range`], with one `atan2` instead of sixteen
    /// per sub-block) — or None as soon as some element corner is sharper
    /// than `below` degrees, whose cotangent `cot_max` is (such a variant
    /// cannot win a choice whose best so far is above it).
    pub fn min_element_angle(&mut self, n: &[u32], below: f64, cot_max: f64) -> Option<f64> {
        let corners = |sb: &Sb| sb.corners.map(|c| self.positions[c as usize]);
        let dims = |sb: &Sb| (n[sb.dims[0] as usize], n[sb.dims[1] as usize]);
        let mut best: Option<(f64, f64)> = None;
        let mut best_cot = f64::NEG_INFINITY;
        for (s, sb) in self.sbs[..self.nsb].iter().enumerate() {
            let (a, b) = dims(sb);
            let (cross, dot) =
                match quality::bilinear_sharpest_corner_below(corners(sb), a, b, cot_max) {
                    quality::Sharpest::Corner(cross, dot) => (cross, dot),
                    quality::Sharpest::Below(k) => {
                        self.killer = Some((s, k));
                        return None;
                    }
                    quality::Sharpest::NotConvex => {
                        let lo = self.element_angle_range(n).0;
                        return (lo >= below || below.is_nan()).then_some(lo);
                    }
                };
            let cot = dot / cross;
            if best.is_none() || cot > best_cot {
                best_cot = cot;
                best = Some((cross, dot));
            }
        }
        Some(match best {
            Some((cross, dot)) => f64::atan2(cross, dot).to_degrees(),
            None => f64::INFINITY,
        })
    }

    /// Block-vertex positions of the last `Scored`/`Invalid` evaluation, in
    /// template vertex order (the generic path's order when no vertices
    /// merge).
    pub fn positions(&self) -> &[DVec2] {
        &self.positions[..self.nv]
    }

    /// Pinned node of a boundary template vertex, chosen as
    /// `Blocking::pinned` does (first of its sorted curve memberships).
    fn pin(&self, pin: Pin, n: &[u32]) -> Option<DVec2> {
        match pin {
            Pin::Free => None,
            Pin::Corner(p) => p,
            Pin::Edge {
                edge,
                rev,
                terms,
                start,
                end,
            } => {
                let curve = self.curves.get(edge as usize)?;
                let count = curve.divisions();
                let t = terms.iter().try_fold(0u32, |t, &i| t.checked_add(n[i]))?;
                let idx = if rev { count.checked_sub(t)? } else { t };
                if idx == 0 {
                    start
                } else if idx == count {
                    end
                } else {
                    curve.nodes.get(idx as usize).copied()
                }
            }
        }
    }

    /// Evaluates one full internal vector (template labelling).
    pub fn evaluate(&mut self, n: &[u32]) -> Outcome {
        match self.place(n) {
            Ok(()) => self.check_and_score(),
            Err(outcome) => outcome,
        }
    }

    /// Solves the block-vertex positions of `n` (the first half of
    /// [`Self::evaluate`]); Err with the outcome when it cannot.
    #[allow(clippy::needless_range_loop)] // dense triangular index loops
    fn place(&mut self, n: &[u32]) -> Result<(), Outcome> {
        let def = self.def;
        if !self.supported || n.len() != def.params.len() || n.contains(&0) {
            return Err(Outcome::Generic);
        }
        // block-order external numbers, without a heap vector
        let sides = def.external.len();
        let mut ext = [0u32; MAX_SIDES];
        for (e, terms) in def.external.iter().enumerate() {
            let t = terms.iter().try_fold(0u32, |t, &i| t.checked_add(n[i]));
            match t {
                Some(t) => ext[self.block_edge[e] as usize] = t,
                None => return Err(Outcome::Generic),
            }
        }
        let ext = &ext[..sides];
        for (k, &e) in ext.iter().enumerate() {
            if self.curves.get(k).map(Curve::divisions) != Some(e) {
                return Err(Outcome::Generic);
            }
        }
        for i in 0..self.nv {
            if self.unknown[i] == u8::MAX {
                match self.pin(self.pins[i], n) {
                    Some(p) => self.positions[i] = p,
                    None => return Err(Outcome::Generic),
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
            for &j in &sb.pinned[..sb.npinned as usize] {
                known += SIGN[j as usize] * self.positions[sb.corners[j as usize] as usize];
            }
            let free = &sb.free[..sb.nfree as usize];
            for &(i, ui) in free {
                for &(j, uj) in free {
                    a[ui as usize][uj as usize] += w * SIGN[i as usize] * SIGN[j as usize];
                }
                rhs[ui as usize] -= w * SIGN[i as usize] * known;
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
                return Err(Outcome::Invalid);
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
            return Err(Outcome::Invalid);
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
        Ok(())
    }

    /// Whether the corner that ruled out an earlier variant is sharper
    /// than `cot_max` (as a cotangent) at the positions just placed: the
    /// block angle's corner for `max_min_angle`, the element corner for
    /// `max_min_element_angle`. Neighbouring variants are alike, so one
    /// corner rules out most of a run of them without a validity check or
    /// a full score.
    fn ruled_out(&self, objective: Objective, n: &[u32], cot_max: f64) -> bool {
        let sharper = |(cross, dot): (f64, f64)| cross > 0.0 && dot / cross > cot_max;
        match objective {
            Objective::MaxMinAngle => self.block_killer.is_some_and(|(s, k)| {
                let q = self.sbs[s].corners.map(|c| self.positions[c as usize]);
                let (next, prev) = (q[(k + 1) % 4] - q[k], q[(k + 3) % 4] - q[k]);
                sharper((next.perp_dot(prev), next.dot(prev)))
            }),
            Objective::MaxMinElementAngle => self.killer.is_some_and(|(s, k)| {
                let sb = &self.sbs[s];
                let q = sb.corners.map(|c| self.positions[c as usize]);
                let (a, b) = (n[sb.dims[0] as usize], n[sb.dims[1] as usize]);
                sharper(quality::bilinear_corner(q, a, b, k))
            }),
            Objective::MinElements => false,
        }
    }

    /// `build::check_valid` and `quality::min_block_angle` on the solved
    /// positions; remembers the sharpest corner that counts.
    fn check_and_score(&mut self) -> Outcome {
        let pos = &self.positions[..self.nv];
        let (lo, hi) = pos.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(*p), hi.max(*p)),
        );
        let diag = (hi - lo).length().max(f64::MIN_POSITIVE);
        let short = 1e-9 * diag;
        // squared lengths where the squares are normal numbers (a 1e-90
        // block's would underflow): the same test without a root per edge
        let squares = short > 1e-150 && diag < 1e150;
        let short2 = short * short;
        for &(a, b) in &self.edges[..self.nedges] {
            let d = pos[a as usize] - pos[b as usize];
            let too_short = if squares {
                d.length_squared() <= short2
            } else {
                d.length() <= short
            };
            if too_short {
                return Outcome::Invalid;
            }
        }
        // the smallest angle of the sub-blocks that count has the largest
        // cot = dot / cross (every corner is convex here); one atan2 for it
        let mut best_cot = f64::NEG_INFINITY;
        let mut best = (0.0, 0.0);
        let mut any = false;
        let mut sharpest = (0, 0);
        for (s, sb) in self.sbs[..self.nsb].iter().enumerate() {
            let q = sb.corners.map(|c| pos[c as usize]);
            let area = 0.5 * (0..4).map(|k| q[k].perp_dot(q[(k + 1) % 4])).sum::<f64>();
            if area.is_nan() || area <= 0.0 {
                return Outcome::Invalid;
            }
            for k in 0..4 {
                let next = q[(k + 1) % 4] - q[k];
                let prev = q[(k + 3) % 4] - q[k];
                let (cross, dot) = (next.perp_dot(prev), next.dot(prev));
                // a reflex or straight corner: what check_valid rejects
                // (`quality::straight_or_reflex`), with the nearly-straight
                // test of an obtuse corner on squares where they are normal
                // numbers (no root per corner)
                let bad = if cross > 0.0 && dot < 0.0 {
                    let (a, b) = (next.length_squared(), prev.length_squared());
                    if a > 1e-150 && b > 1e-150 && a < 1e150 && b < 1e150 {
                        cross * cross
                            <= crate::quality::STRAIGHT_SIN * crate::quality::STRAIGHT_SIN * a * b
                    } else {
                        crate::quality::straight_or_reflex(next, prev)
                    }
                } else {
                    cross <= 0.0 && crate::quality::straight_or_reflex(next, prev)
                };
                if bad {
                    return Outcome::Invalid;
                }
                if sb.touches_singular {
                    let cot = if cross > 0.0 {
                        dot / cross
                    } else {
                        f64::INFINITY
                    };
                    if !any || cot > best_cot {
                        best_cot = cot;
                        best = (cross, dot);
                        any = true;
                        sharpest = (s, k);
                    }
                }
            }
        }
        self.sharpest = sharpest;
        if !any {
            return Outcome::Scored(f64::INFINITY);
        }
        let ang = f64::atan2(best.0, best.1).to_degrees();
        Outcome::Scored(if ang < 0.0 { ang + 360.0 } else { ang })
    }
}

/// The cotangent of an angle in (0°, 180°); +∞ (nothing is sharper) for
/// any other angle or NaN.
fn cot_of_degrees(angle: f64) -> f64 {
    if angle > 0.0 && angle < 180.0 {
        1.0 / angle.to_radians().tan()
    } else {
        f64::INFINITY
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

/// Choices made in this process: a block is built when it is refined,
/// again inside every network it joins and again when it is written, and
/// `blk serve` runs the script again on every key (each request on its own
/// thread); the choice is the costly part and the same every time.
static CHOICES: std::sync::LazyLock<std::sync::Mutex<Choices>> =
    std::sync::LazyLock::new(Default::default);

/// The remembered choices: the internal numbers and the variant count.
type Choices = std::collections::HashMap<ChoiceKey, (Vec<u32>, usize)>;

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
    let remembered = |key: &ChoiceKey| CHOICES.lock().ok().and_then(|m| m.get(key).cloned());
    if let Some(hit) = remembered(&key) {
        return Ok(hit);
    }
    // computed without the lock held: two threads may both compute one
    // choice; they find the same
    let result = choose_uncached(def, orient, ext, curves, objective, min)?;
    if let Ok(mut m) = CHOICES.lock() {
        if m.len() >= MAX_CHOICES {
            m.clear();
        }
        m.insert(key, result.clone());
    }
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
    let np = def.params.len();
    let make = |floor: Option<f64>| Chunk {
        ev: VariantEvaluator::new(def, orient, curves),
        best_n: vec![0u32; np],
        best: None,
        floor,
        below: (None, f64::INFINITY),
        count: 0,
        last_err: None,
        last_invalid: None,
    };
    let visit = |c: &mut Chunk<'_>, n: &[u32]| c.visit(def, orient, curves, objective, n);
    let template_ext = orient.from_block(ext);
    let chunks = divisions::Chunks::new(def, &template_ext, Bounds { min });
    // The chunks go in rounds of a fixed size: a round prunes by the best
    // of the rounds before it (the same on every machine, whatever the
    // threads did), so a late chunk does not start from nothing.
    const ROUND: usize = 16;
    let mut all = make(None);
    let mut start = 0;
    while start < chunks.len() {
        let end = (start + ROUND).min(chunks.len());
        let floor = all.best;
        // merged in enumeration order with the rule each chunk used
        for c in chunks.run(start..end, &|| make(floor), &visit) {
            all.count += c.count;
            if let Some(s) = c.best {
                if all.best.is_none_or(|b| s > b + 1e-9) {
                    all.best = Some(s);
                    all.best_n = c.best_n;
                }
            }
            if c.last_err.is_some() || c.last_invalid.is_some() {
                all.last_err = c.last_err;
                all.last_invalid = c.last_invalid;
            }
        }
        start = end;
    }
    if all.best.is_some() {
        return Ok((all.best_n, all.count));
    }
    if all.count == 0 {
        return Err(BuildError::Infeasible {
            external: ext.to_vec(),
        });
    }
    if let Some(n) = all.last_invalid {
        build::place(def, &n, orient, curves)?;
    }
    Err(all.last_err.unwrap_or(BuildError::Infeasible {
        external: ext.to_vec(),
    }))
}

/// The search state of one chunk of the variant space: its evaluator, its
/// best variant so far and the last failure (the precise error is only
/// needed when nothing is valid).
struct Chunk<'a> {
    ev: VariantEvaluator<'a>,
    best_n: Vec<u32>,
    best: Option<f64>,
    /// The best of the chunks before this one's round: a variant that
    /// cannot beat it is not worth placing (it prunes, never records).
    floor: Option<f64>,
    /// The last pruning bound (degrees) and its cotangent.
    below: (Option<f64>, f64),
    count: usize,
    last_err: Option<BuildError>,
    last_invalid: Option<Vec<u32>>,
}

impl Chunk<'_> {
    fn visit(
        &mut self,
        def: &TemplateDef,
        orient: Orientation,
        curves: &[Curve],
        objective: Objective,
        n: &[u32],
    ) {
        self.count += 1;
        let best = self.best;
        let bound = match (best, self.floor) {
            (Some(b), Some(f)) => Some(b.max(f)),
            (b, f) => b.or(f),
        };
        // the element count is known without placing: a variant that
        // cannot beat the best is not placed at all
        if objective == Objective::MinElements {
            let s = -(def.elements(n) as f64);
            if bound.is_some_and(|b| s <= b + 1e-9) {
                return;
            }
        }
        // a margin far above rounding: a variant ruled out is below the
        // best by more than any tie
        let below = bound.map(|b| b - 1e-6);
        // the cotangent of the bound, worked out when the bound changes
        if below != self.below.0 {
            self.below = (below, below.map_or(f64::INFINITY, cot_of_degrees));
        }
        let cot_max = self.below.1;
        let outcome = match self.ev.place(n) {
            Ok(()) if self.ev.ruled_out(objective, n, cot_max) => return,
            Ok(()) => self.ev.check_and_score(),
            Err(outcome) => outcome,
        };
        let s = match outcome {
            Outcome::Scored(angle) => match objective {
                Objective::MaxMinAngle => {
                    if below.is_some_and(|b| angle < b) {
                        self.ev.block_killer = Some(self.ev.sharpest);
                    }
                    Some(angle)
                }
                Objective::MaxMinElementAngle => {
                    self.ev
                        .min_element_angle(n, below.unwrap_or(f64::NAN), cot_max)
                }
                Objective::MinElements => Some(-(def.elements(n) as f64)),
            },
            Outcome::Invalid => {
                match &mut self.last_invalid {
                    Some(v) => v.copy_from_slice(n),
                    None => self.last_invalid = Some(n.to_vec()),
                }
                self.last_err = None;
                None
            }
            Outcome::Generic => match build::place(def, n, orient, curves) {
                Ok(placed) => Some(build::score(def, n, &placed, objective)),
                Err(e) => {
                    self.last_err = Some(e);
                    self.last_invalid = None;
                    None
                }
            },
        };
        if let Some(s) = s {
            if best.is_none_or(|b| s > b + 1e-9) {
                self.best = Some(s);
                self.best_n.copy_from_slice(n);
            }
        }
    }
}
