//! Curved block edges through point lists: polylines, C2 splines, B-splines
//! and blockMesh's Catmull-Rom splines (docs/curves.md), and the arc-length
//! parametrisation every curve shape is sampled by.
//!
//! A curve runs from the edge's start corner `a` through the given points to
//! its end corner `b`. Nodes are placed by *arc length*: the edge's
//! distribution gives fractions of the curve's length, measured by
//! Gauss–Legendre quadrature of the curve's speed and inverted by a
//! safeguarded Newton iteration, so a uniform edge has equal arc lengths
//! (not equal parameter steps) between its nodes, and every node is a point
//! of the curve (evaluated there, not interpolated).

use glam::DVec3;

use super::arc3::Arc3;
use super::EdgeMeshError;
use crate::surface::{ProjectionError, Surface};

/// Which curve a point list describes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PathKind {
    /// Straight segments through the points (`polyline`).
    Polyline,
    /// The C2 cubic interpolating spline through the points, centripetal
    /// knots, natural ends (`spline`).
    Spline,
    /// The clamped uniform cubic B-spline with the points as control points
    /// (`bspline`): through the corners, near (not through) the others.
    BSpline,
    /// blockMesh's `spline` edge (`foam_spline`): the uniform Catmull-Rom
    /// spline through the points, its nodes placed by blockMesh's parameter
    /// (below), so that an imported dict keeps blockMesh's points.
    FoamSpline,
    /// blockMesh's `BSpline` edge (`foam_bspline`): the uniform cubic
    /// B-spline of the points with mirrored end points (through the corners
    /// only), placed by blockMesh's parameter.
    FoamBSpline,
}

impl PathKind {
    /// Whether nodes go by blockMesh's parameter instead of arc length: the
    /// fraction λ picks the segment of the point list whose cumulative chord
    /// fraction holds it, and the same fraction of that segment's parameter.
    pub fn by_chord_parameter(self) -> bool {
        matches!(self, PathKind::FoamSpline | PathKind::FoamBSpline)
    }
}

impl PathKind {
    pub fn word(self) -> &'static str {
        match self {
            PathKind::Polyline => "polyline",
            PathKind::Spline => "spline",
            PathKind::BSpline => "bspline",
            PathKind::FoamSpline => "foam_spline",
            PathKind::FoamBSpline => "foam_bspline",
        }
    }
}

/// Why a point list does not make a curve between two corners.
#[derive(Debug, Clone, PartialEq)]
pub enum PathError {
    /// No point between the corners.
    NoPoints,
    /// Two consecutive points (corners included) coincide.
    Repeated { index: usize },
    /// The curve crosses itself (2D): the parts starting at these points
    /// (the start corner is point 0).
    SelfIntersecting { first: usize, second: usize },
    /// A point is not finite.
    NotFinite { index: usize },
}

impl std::fmt::Display for PathError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PathError::NoPoints => write!(f, "the curve has no points between the edge's corners"),
            PathError::Repeated { index } => write!(
                f,
                "point {index} of the curve coincides with the one before it (the corners count as the first and last points)"
            ),
            PathError::SelfIntersecting { first, second } => write!(
                f,
                "the curve crosses itself: its part from point {first} to {} meets its part from point {second} to {} (the start corner is point 0)",
                first + 1,
                second + 1
            ),
            PathError::NotFinite { index } => write!(f, "point {index} of the curve is not finite"),
        }
    }
}

/// The full point list of a curve from `a` to `b`: the corners and the given
/// points between them. A given list may include the corners (they are
/// dropped) and may run from `b` to `a` (it is turned round): a point file
/// holding a whole airfoil surface works on an edge either way.
pub fn through_corners(a: DVec3, given: &[DVec3], b: DVec3) -> Result<Vec<DVec3>, PathError> {
    let scale = (b - a)
        .length()
        .max(given.iter().map(|p| (*p - a).length()).fold(0.0, f64::max));
    let tol = 1e-9 * scale.max(f64::MIN_POSITIVE);
    let near = |p: DVec3, q: DVec3| (p - q).length() <= tol;
    if let Some(i) = given.iter().position(|p| !p.is_finite()) {
        return Err(PathError::NotFinite { index: i });
    }
    let mut pts: Vec<DVec3> = given.to_vec();
    let reversed = match (pts.first(), pts.last()) {
        (Some(&f), Some(&l)) => (near(f, b) || near(l, a)) && !(near(f, a) || near(l, b)),
        _ => false,
    };
    if reversed {
        pts.reverse();
    }
    if pts.first().is_some_and(|&p| near(p, a)) {
        pts.remove(0);
    }
    if pts.last().is_some_and(|&p| near(p, b)) {
        pts.pop();
    }
    if pts.is_empty() {
        return Err(PathError::NoPoints);
    }
    let mut all = Vec::with_capacity(pts.len() + 2);
    all.push(a);
    all.extend(pts);
    all.push(b);
    if let Some(i) = all.windows(2).position(|w| near(w[0], w[1])) {
        return Err(PathError::Repeated { index: i + 1 });
    }
    Ok(all)
}

/// A curve between two corners, sampled by arc-length fraction.
#[derive(Debug, Clone)]
pub struct EdgeCurve {
    geom: Geom,
    table: LengthTable,
    /// blockMesh's placement: the normalised cumulative chord lengths of
    /// the point list (see [`PathKind::by_chord_parameter`]).
    chord: Option<Vec<f64>>,
    /// The corners, returned exactly at fractions 0 and 1.
    ends: (DVec3, DVec3),
    /// A polyline of projected chord samples whose points are projected
    /// again (edges on triangulated surfaces, see [`EdgeCurve::projected`]).
    onto: Option<Surface>,
}

#[derive(Debug, Clone)]
enum Geom {
    Line(DVec3, DVec3),
    Arc(Arc3),
    /// Points and their cumulative chord lengths.
    Polyline(Vec<DVec3>, Vec<f64>),
    /// Points, knots and second derivatives at the knots.
    Spline {
        points: Vec<DVec3>,
        knots: Vec<f64>,
        second: Vec<DVec3>,
    },
    /// Control points, knot vector, degree.
    BSpline {
        control: Vec<DVec3>,
        knots: Vec<f64>,
        degree: usize,
    },
    /// Points with one mirrored point at each end (2 P_0 − P_1 and
    /// 2 P_n − P_{n−1}); segment i runs from point i + 1 to point i + 2 of
    /// this list, over parameter [i, i + 1].
    CatmullRom(Vec<DVec3>),
    /// The uniform cubic B-spline of the same mirrored list: segment i
    /// blends points i .. i + 3, through the corners only.
    UniformBSpline(Vec<DVec3>),
    /// The chord a → b projected onto `surface`, over parameter [0, pieces]
    /// (chord fraction t / pieces); `da`, `db`: the corners' offsets from
    /// the surface, blended linearly so that the curve ends at the corners.
    Projected {
        a: DVec3,
        b: DVec3,
        da: DVec3,
        db: DVec3,
        surface: Surface,
        pieces: usize,
    },
}

/// Parameter step of the central differences of projected curves without
/// an exact derivative (truncation ~h², round-off ~1e-16 / h: both near
/// 1e-10).
const PROJECTED_STEP: f64 = 1e-5;

/// Chord samples of an edge projected onto triangles.
const PROJECTED_SAMPLES: usize = 2048;

impl EdgeCurve {
    pub fn line(a: DVec3, b: DVec3) -> EdgeCurve {
        EdgeCurve {
            table: LengthTable::exact(vec![0.0, 1.0], vec![0.0, (b - a).length()]),
            geom: Geom::Line(a, b),
            chord: None,
            ends: (a, b),
            onto: None,
        }
    }

    pub fn arc(arc: Arc3) -> EdgeCurve {
        EdgeCurve {
            table: LengthTable::exact(vec![0.0, 1.0], vec![0.0, arc.radius * arc.sweep.abs()]),
            ends: (arc.start, arc.end),
            geom: Geom::Arc(arc),
            chord: None,
            onto: None,
        }
    }

    /// The curve of `kind` through (or, for a B-spline, controlled by) the
    /// full point list `pts` (corners included, see [`through_corners`]).
    /// `planar` curves (2D blocks) are also checked for crossing themselves.
    pub fn path(kind: PathKind, pts: Vec<DVec3>, planar: bool) -> Result<EdgeCurve, PathError> {
        let ends = (pts[0], pts[pts.len() - 1]);
        let chord = kind.by_chord_parameter().then(|| {
            let mut c = vec![0.0];
            for w in pts.windows(2) {
                c.push(c[c.len() - 1] + (w[1] - w[0]).length());
            }
            let total = c[c.len() - 1];
            let last = c.len() - 1;
            for x in &mut c[1..last] {
                *x /= total;
            }
            c[last] = 1.0;
            c
        });
        let mirrored = |pts: &[DVec3]| {
            let n = pts.len();
            let mut all = Vec::with_capacity(n + 2);
            all.push(2.0 * pts[0] - pts[1]);
            all.extend_from_slice(pts);
            all.push(2.0 * pts[n - 1] - pts[n - 2]);
            all
        };
        let geom = match kind {
            PathKind::Polyline => {
                let mut cum = vec![0.0];
                for w in pts.windows(2) {
                    cum.push(cum[cum.len() - 1] + (w[1] - w[0]).length());
                }
                Geom::Polyline(pts, cum)
            }
            PathKind::Spline => spline(pts),
            PathKind::BSpline => bspline(pts),
            PathKind::FoamSpline => Geom::CatmullRom(mirrored(&pts)),
            PathKind::FoamBSpline => Geom::UniformBSpline(mirrored(&pts)),
        };
        let table = match &geom {
            Geom::Polyline(_, cum) => {
                let ts = (0..cum.len()).map(|i| i as f64).collect();
                LengthTable::exact(ts, cum.clone())
            }
            g => LengthTable::measured(g),
        };
        let curve = EdgeCurve {
            geom,
            table,
            chord,
            ends,
            onto: None,
        };
        if planar {
            curve.check_crossing()?;
        }
        Ok(curve)
    }

    /// The straight edge from `a` to `b` projected onto `surface`: corners
    /// off the surface by more than 0.1% of the edge's length, and chords
    /// through a centre or an axis, are errors.
    pub fn projected(a: DVec3, b: DVec3, surface: &Surface) -> Result<EdgeCurve, EdgeMeshError> {
        let length = (b - a).length();
        let closest = match surface {
            Surface::Sphere { centre, .. } => Some(segment_distance(a - *centre, b - *centre)),
            Surface::Cylinder { point, axis, .. } => Some(segment_distance(
                crate::surface::radial(*point, *axis, a),
                crate::surface::radial(*point, *axis, b),
            )),
            _ => None,
        };
        if let Some((d, at)) = closest {
            if d <= 1e-9 * surface.scale() {
                return Err(EdgeMeshError::Projection(ProjectionError::Ambiguous(
                    a.lerp(b, at),
                )));
            }
        }
        let mut offset = [DVec3::ZERO; 2];
        for (k, p) in [a, b].into_iter().enumerate() {
            let q = surface.project(p).map_err(EdgeMeshError::Projection)?;
            let distance = (p - q).length();
            if distance > 1e-3 * length {
                return Err(EdgeMeshError::OffSurface {
                    corner: k,
                    distance,
                    length,
                });
            }
            offset[k] = p - q;
        }
        if let Surface::Triangles(_) = surface {
            // The nearest point on facets jumps where the chord crosses
            // the plane bisecting two facets (from inside a convex part):
            // a polyline through dense projected samples bridges the jumps
            // with short segments, nodes go by its exact arc length, and
            // each node is projected again.
            let n = PROJECTED_SAMPLES;
            let pts: Vec<DVec3> = (0..=n)
                .map(|i| {
                    let s = i as f64 / n as f64;
                    let p = a.lerp(b, s);
                    surface.project(p).unwrap_or(p) + offset[0].lerp(offset[1], s)
                })
                .collect();
            let mut curve =
                EdgeCurve::path(PathKind::Polyline, pts, false).map_err(EdgeMeshError::Path)?;
            curve.ends = (a, b);
            curve.onto = Some(surface.clone());
            return Ok(curve);
        }
        let geom = Geom::Projected {
            a,
            b,
            da: offset[0],
            db: offset[1],
            surface: surface.clone(),
            pieces: 1,
        };
        Ok(EdgeCurve {
            table: LengthTable::measured(&geom),
            geom,
            chord: None,
            ends: (a, b),
            onto: None,
        })
    }

    /// The length of the curve.
    pub fn length(&self) -> f64 {
        self.table.total()
    }

    /// The point at arc-length fraction `u` (exactly the corners at 0, 1).
    pub fn at(&self, u: f64) -> DVec3 {
        if u <= 0.0 {
            return self.ends.0;
        }
        if u >= 1.0 {
            return self.ends.1;
        }
        if let Some(chord) = &self.chord {
            // blockMesh's rule: the segment whose chord fraction holds u (a
            // u on a knot ends the earlier segment), linear inside it
            let k = chord.partition_point(|&c| c < u).clamp(1, chord.len() - 1) - 1;
            let local = (u - chord[k]) / (chord[k + 1] - chord[k]);
            return self.geom.eval_local(k, local);
        }
        let p = match &self.geom {
            Geom::Line(a, b) => a.lerp(*b, u),
            Geom::Arc(arc) => arc.at(u),
            g => g.eval(self.table.parameter(g, u * self.table.total())),
        };
        match &self.onto {
            Some(s) => s.project(p).unwrap_or(p),
            None => p,
        }
    }

    /// A 2D curve must not cross itself: the sampled curve's segments are
    /// tested pairwise (adjacent ones excepted).
    fn check_crossing(&self) -> Result<(), PathError> {
        let (lo, hi) = self.geom.domain();
        let spans = (hi - lo).round().max(1.0) as usize;
        let per = (2048 / spans).clamp(1, 16);
        let n = spans * per;
        let pts: Vec<(f64, f64)> = (0..=n)
            .map(|i| {
                let p = self.geom.eval(lo + (hi - lo) * i as f64 / n as f64);
                (p.x, p.y)
            })
            .collect();
        if let Some((i, j)) = first_crossing(&pts) {
            let at = |k: usize| (lo + (hi - lo) * k as f64 / n as f64) as usize;
            return Err(PathError::SelfIntersecting {
                first: at(i),
                second: at(j),
            });
        }
        Ok(())
    }
}

/// The first pair of segments (i < j, in that order) of a polyline in the
/// plane that cross each other (touching and neighbours do not count; nor
/// the first and the last of a closed one).
fn first_crossing(pts: &[(f64, f64)]) -> Option<(usize, usize)> {
    let n = pts.len() - 1;
    let cross = |a: (f64, f64), b: (f64, f64), c: (f64, f64)| {
        (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
    };
    // a sweep along the longer side of the bounding box: only segments
    // whose extents overlap along it are compared (an airfoil's 2,048
    // segments: a few thousand pairs instead of two million)
    let (lo_x, hi_x, lo_y, hi_y) = pts.iter().fold(
        (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ),
        |b, p| (b.0.min(p.0), b.1.max(p.0), b.2.min(p.1), b.3.max(p.1)),
    );
    let along = |p: (f64, f64)| if hi_x - lo_x >= hi_y - lo_y { p.0 } else { p.1 };
    let extent = |i: usize| {
        let (a, b) = (along(pts[i]), along(pts[i + 1]));
        (a.min(b), a.max(b))
    };
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| extent(a).0.total_cmp(&extent(b).0).then(a.cmp(&b)));
    // the first crossing pair in (i, j) order, as a scan of all pairs
    // would find it: the message names the same parameters
    let mut first: Option<(usize, usize)> = None;
    for (k, &a) in order.iter().enumerate() {
        let end = extent(a).1;
        for &b in &order[k + 1..] {
            if extent(b).0 > end {
                break;
            }
            let (i, j) = (a.min(b), a.max(b));
            if j < i + 2 || (i == 0 && j == n - 1 && pts[0] == pts[n]) {
                continue;
            }
            let (p, q, r, s) = (pts[i], pts[i + 1], pts[j], pts[j + 1]);
            let d1 = cross(p, q, r);
            let d2 = cross(p, q, s);
            let d3 = cross(r, s, p);
            let d4 = cross(r, s, q);
            if d1 * d2 < 0.0 && d3 * d4 < 0.0 && first.is_none_or(|f| (i, j) < f) {
                first = Some((i, j));
            }
        }
    }
    first
}

impl Geom {
    /// Parameter range: [0, 1] for lines and arcs, [0, segments] otherwise.
    fn domain(&self) -> (f64, f64) {
        match self {
            Geom::Line(..) | Geom::Arc(_) => (0.0, 1.0),
            Geom::Polyline(p, _) => (0.0, (p.len() - 1) as f64),
            Geom::Spline { points, .. } => (0.0, (points.len() - 1) as f64),
            Geom::BSpline {
                control, degree, ..
            } => (0.0, (control.len() - degree) as f64),
            Geom::CatmullRom(p) | Geom::UniformBSpline(p) => (0.0, (p.len() - 3) as f64),
            Geom::Projected { pieces, .. } => (0.0, *pieces as f64),
        }
    }

    /// The segment holding parameter `t` and the local parameter in it.
    fn segment(&self, t: f64) -> (usize, f64) {
        let (_, hi) = self.domain();
        let last = hi as usize - 1;
        let i = (t.max(0.0).floor() as usize).min(last);
        (i, t - i as f64)
    }

    /// The point at local parameter `s` in [0, 1] of segment `k`.
    fn eval_local(&self, k: usize, s: f64) -> DVec3 {
        match self {
            Geom::CatmullRom(p) => catmull_rom(p[k], p[k + 1], p[k + 2], p[k + 3], s),
            Geom::UniformBSpline(p) => uniform_bspline(p[k], p[k + 1], p[k + 2], p[k + 3], s),
            g => g.eval(k as f64 + s),
        }
    }

    fn eval(&self, t: f64) -> DVec3 {
        match self {
            Geom::Line(a, b) => a.lerp(*b, t),
            Geom::Arc(arc) => arc.at(t),
            Geom::Polyline(p, _) => {
                let (i, s) = self.segment(t);
                if s <= 0.0 {
                    p[i]
                } else if s >= 1.0 {
                    p[i + 1]
                } else {
                    p[i].lerp(p[i + 1], s)
                }
            }
            Geom::Spline {
                points,
                knots,
                second,
            } => {
                let (i, s) = self.segment(t);
                let h = knots[i + 1] - knots[i];
                let x = s * h;
                let (p0, p1, m0, m1) = (points[i], points[i + 1], second[i], second[i + 1]);
                let slope = (p1 - p0) / h - h * (2.0 * m0 + m1) / 6.0;
                p0 + x * (slope + x * (m0 / 2.0 + x * (m1 - m0) / (6.0 * h)))
            }
            Geom::BSpline {
                control,
                knots,
                degree,
            } => de_boor(control, knots, *degree, t),
            Geom::CatmullRom(_) | Geom::UniformBSpline(_) => {
                let (i, s) = self.segment(t);
                self.eval_local(i, s)
            }
            Geom::Projected {
                a,
                b,
                da,
                db,
                surface,
                pieces,
            } => {
                let s = (t / *pieces as f64).clamp(0.0, 1.0);
                let on_chord = a.lerp(*b, s);
                // checked where it is made: the chord keeps off the centre
                let q = surface.project(on_chord).unwrap_or(on_chord);
                q + da.lerp(*db, s)
            }
        }
    }

    /// |dC/dt|.
    fn speed(&self, t: f64) -> f64 {
        match self {
            Geom::Spline {
                points,
                knots,
                second,
            } => {
                let (i, s) = self.segment(t);
                let h = knots[i + 1] - knots[i];
                let x = s * h;
                let (p0, p1, m0, m1) = (points[i], points[i + 1], second[i], second[i + 1]);
                let slope = (p1 - p0) / h - h * (2.0 * m0 + m1) / 6.0;
                (h * (slope + x * (m0 + x * (m1 - m0) / (2.0 * h)))).length()
            }
            Geom::BSpline {
                control,
                knots,
                degree,
            } => {
                let p = *degree;
                let d: Vec<DVec3> = (0..control.len() - 1)
                    .map(|i| {
                        let w = knots[i + p + 1] - knots[i + 1];
                        if w > 0.0 {
                            p as f64 * (control[i + 1] - control[i]) / w
                        } else {
                            DVec3::ZERO
                        }
                    })
                    .collect();
                if p == 1 {
                    let (i, _) = self.segment(t);
                    return d[i].length();
                }
                de_boor(&d, &knots[1..knots.len() - 1], p - 1, t).length()
            }
            Geom::CatmullRom(p) => {
                let (i, s) = self.segment(t);
                catmull_rom_derivative(p[i], p[i + 1], p[i + 2], p[i + 3], s).length()
            }
            Geom::UniformBSpline(p) => {
                let (i, s) = self.segment(t);
                uniform_bspline_derivative(p[i], p[i + 1], p[i + 2], p[i + 3], s).length()
            }
            Geom::Line(a, b) => (*b - *a).length(),
            Geom::Arc(arc) => arc.radius * arc.sweep.abs(),
            Geom::Projected {
                a,
                b,
                da,
                db,
                surface,
                pieces,
            } => {
                let hi = *pieces as f64;
                let s = (t / hi).clamp(0.0, 1.0);
                if let Some(d) = surface.project_derivative(a.lerp(*b, s), *b - *a) {
                    return (d + (*db - *da)).length() / hi;
                }
                let (t0, t1) = ((t - PROJECTED_STEP).max(0.0), (t + PROJECTED_STEP).min(hi));
                (self.eval(t1) - self.eval(t0)).length() / (t1 - t0)
            }
            Geom::Polyline(p, _) => {
                let (i, _) = self.segment(t);
                (p[i + 1] - p[i]).length()
            }
        }
    }

    /// ∫ speed over [t0, t1] (8-point Gauss–Legendre; the interval lies in
    /// one segment, where the curve is a polynomial).
    fn length_between(&self, t0: f64, t1: f64) -> f64 {
        let half = 0.5 * (t1 - t0);
        let mid = 0.5 * (t1 + t0);
        GAUSS
            .iter()
            .map(|&(x, w)| w * (self.speed(mid - half * x) + self.speed(mid + half * x)))
            .sum::<f64>()
            * half
    }
}

/// The distance from the origin to the segment p → q, and the segment
/// fraction where it is smallest.
fn segment_distance(p: DVec3, q: DVec3) -> (f64, f64) {
    let d = q - p;
    let len2 = d.length_squared();
    let s = if len2 > 0.0 {
        (-p.dot(d) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((p + s * d).length(), s)
}

/// 8-point Gauss–Legendre nodes (±x) and weights on [-1, 1].
const GAUSS: [(f64, f64); 4] = [
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
];

/// Pieces per segment of the length table: the quadrature error on a
/// piece falls as the 16th power of its width.
const PIECES: usize = 8;

/// Cumulative arc length at parameters `ts` (piece boundaries).
#[derive(Debug, Clone)]
struct LengthTable {
    ts: Vec<f64>,
    cum: Vec<f64>,
    /// Whether the length grows linearly in the parameter between entries.
    linear: bool,
}

impl LengthTable {
    fn exact(ts: Vec<f64>, cum: Vec<f64>) -> LengthTable {
        LengthTable {
            ts,
            cum,
            linear: true,
        }
    }

    fn measured(g: &Geom) -> LengthTable {
        let (lo, hi) = g.domain();
        let n = (hi - lo).round() as usize * PIECES;
        let ts: Vec<f64> = (0..=n)
            .map(|i| lo + (hi - lo) * i as f64 / n as f64)
            .collect();
        let mut cum = Vec::with_capacity(n + 1);
        cum.push(0.0);
        for w in ts.windows(2) {
            cum.push(cum[cum.len() - 1] + g.length_between(w[0], w[1]));
        }
        LengthTable {
            ts,
            cum,
            linear: false,
        }
    }

    fn total(&self) -> f64 {
        self.cum[self.cum.len() - 1]
    }

    /// The parameter at arc length `s` (0 < s < total).
    fn parameter(&self, g: &Geom, s: f64) -> f64 {
        let k = self
            .cum
            .partition_point(|&c| c <= s)
            .clamp(1, self.cum.len() - 1)
            - 1;
        let (t0, t1) = (self.ts[k], self.ts[k + 1]);
        let (c0, c1) = (self.cum[k], self.cum[k + 1]);
        let guess = if c1 > c0 {
            t0 + (t1 - t0) * (s - c0) / (c1 - c0)
        } else {
            t0
        };
        if self.linear {
            return guess;
        }
        // Newton on L(t0, t) = s - c0, kept inside the bracket [lo, hi].
        let (mut lo, mut hi, mut t) = (t0, t1, guess);
        let tol = 1e-15 * self.total().max(f64::MIN_POSITIVE);
        for _ in 0..60 {
            let f = g.length_between(t0, t) - (s - c0);
            if f.abs() <= tol {
                break;
            }
            if f > 0.0 {
                hi = t;
            } else {
                lo = t;
            }
            let v = g.speed(t);
            let next = t - f / v;
            t = if v > 0.0 && next > lo && next < hi {
                next
            } else {
                0.5 * (lo + hi)
            };
            if hi - lo <= 1e-16 * (1.0 + hi.abs()) {
                break;
            }
        }
        t
    }
}

/// The C2 cubic interpolating spline through `pts` with centripetal knots
/// (t_{i+1} − t_i = |P_{i+1} − P_i|^½), which neither overshoots into
/// cusps nor loops where the spacing of the points changes, and not-a-knot
/// ends (the first two and the last two segments are one cubic each), so
/// that the ends are as accurate as the middle (docs/curves.md). Three
/// points give the parabola through them.
fn spline(pts: Vec<DVec3>) -> Geom {
    let n = pts.len();
    let mut knots = vec![0.0];
    for w in pts.windows(2) {
        knots.push(knots[knots.len() - 1] + (w[1] - w[0]).length().sqrt());
    }
    let h: Vec<f64> = knots.windows(2).map(|w| w[1] - w[0]).collect();
    let rhs_at = |i: usize| 6.0 * ((pts[i + 1] - pts[i]) / h[i] - (pts[i] - pts[i - 1]) / h[i - 1]);
    let mut second = vec![DVec3::ZERO; n];
    if n == 3 {
        let m = rhs_at(1) / (3.0 * (h[0] + h[1]));
        second = vec![m; 3];
    } else if n > 3 {
        // unknowns M_1 … M_{n-2}; M_0 and M_{n-1} eliminated by not-a-knot
        let m = n - 2;
        let (mut lower, mut diag, mut upper) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
        let mut rhs = vec![DVec3::ZERO; m];
        for k in 0..m {
            let i = k + 1;
            lower[k] = h[i - 1];
            diag[k] = 2.0 * (h[i - 1] + h[i]);
            upper[k] = h[i];
            rhs[k] = rhs_at(i);
        }
        let (h0, h1) = (h[0], h[1]);
        diag[0] += h0 * (1.0 + h0 / h1);
        upper[0] -= h0 * h0 / h1;
        let (ha, hb) = (h[n - 3], h[n - 2]);
        diag[m - 1] += hb * (1.0 + hb / ha);
        lower[m - 1] -= hb * hb / ha;
        for k in 1..m {
            let w = lower[k] / diag[k - 1];
            diag[k] -= w * upper[k - 1];
            rhs[k] = rhs[k] - w * rhs[k - 1];
        }
        second[m] = rhs[m - 1] / diag[m - 1];
        for k in (0..m - 1).rev() {
            second[k + 1] = (rhs[k] - upper[k] * second[k + 2]) / diag[k];
        }
        second[0] = (1.0 + h0 / h1) * second[1] - (h0 / h1) * second[2];
        second[n - 1] = (1.0 + hb / ha) * second[n - 2] - (hb / ha) * second[n - 3];
    }
    Geom::Spline {
        points: pts,
        knots,
        second,
    }
}

/// The clamped uniform B-spline of degree min(3, points − 1) with `pts` as
/// control points, parametrised over [0, spans].
fn bspline(pts: Vec<DVec3>) -> Geom {
    let degree = 3.min(pts.len() - 1);
    let spans = pts.len() - degree;
    let mut knots = vec![0.0; degree + 1];
    knots.extend((1..spans).map(|i| i as f64));
    knots.extend(std::iter::repeat_n(spans as f64, degree + 1));
    Geom::BSpline {
        control: pts,
        knots,
        degree,
    }
}

/// The point of a B-spline at `t` (de Boor's algorithm).
fn de_boor(control: &[DVec3], knots: &[f64], p: usize, t: f64) -> DVec3 {
    let n = control.len();
    // the span k with knots[k] <= t < knots[k + 1], p <= k < n
    let mut k = p;
    while k + 1 < n && knots[k + 1] <= t {
        k += 1;
    }
    let mut d: Vec<DVec3> = (0..=p).map(|j| control[j + k - p]).collect();
    for r in 1..=p {
        for j in (r..=p).rev() {
            let i = j + k - p;
            let den = knots[i + p + 1 - r] - knots[i];
            let alpha = if den > 0.0 { (t - knots[i]) / den } else { 0.0 };
            d[j] = d[j - 1].lerp(d[j], alpha);
        }
    }
    d[p]
}

/// The uniform Catmull-Rom segment from p1 to p2 at local parameter s
/// (tension ½; through p1 at 0 and p2 at 1).
fn catmull_rom(p0: DVec3, p1: DVec3, p2: DVec3, p3: DVec3, s: f64) -> DVec3 {
    if s <= 0.0 {
        return p1;
    }
    if s >= 1.0 {
        return p2;
    }
    0.5 * (2.0 * p1
        + s * ((p2 - p0)
            + s * ((2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) + s * (3.0 * p1 - p0 - 3.0 * p2 + p3))))
}

fn catmull_rom_derivative(p0: DVec3, p1: DVec3, p2: DVec3, p3: DVec3, s: f64) -> DVec3 {
    0.5 * ((p2 - p0)
        + 2.0 * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * s
        + 3.0 * (3.0 * p1 - p0 - 3.0 * p2 + p3) * s * s)
}

/// The uniform cubic B-spline segment of p0 .. p3 at local parameter s:
/// (p0 + 4 p1 + p2) / 6 at 0, (p1 + 4 p2 + p3) / 6 at 1.
fn uniform_bspline(p0: DVec3, p1: DVec3, p2: DVec3, p3: DVec3, s: f64) -> DVec3 {
    (1.0 / 6.0)
        * ((p0 + 4.0 * p1 + p2)
            + s * ((3.0 * p2 - 3.0 * p0)
                + s * ((3.0 * p0 - 6.0 * p1 + 3.0 * p2) + s * (3.0 * p1 - p0 - 3.0 * p2 + p3))))
}

fn uniform_bspline_derivative(p0: DVec3, p1: DVec3, p2: DVec3, p3: DVec3, s: f64) -> DVec3 {
    (1.0 / 6.0)
        * ((3.0 * p2 - 3.0 * p0)
            + 2.0 * s * (3.0 * p0 - 6.0 * p1 + 3.0 * p2)
            + 3.0 * s * s * (3.0 * p1 - p0 - 3.0 * p2 + p3))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn circle_points(k: usize) -> Vec<DVec3> {
        (0..=k)
            .map(|i| {
                let th = std::f64::consts::FRAC_PI_2 * i as f64 / k as f64;
                DVec3::new(th.cos(), th.sin(), 0.0)
            })
            .collect()
    }

    /// Arc length between two parameters by brute force (many chords).
    fn chords(c: &EdgeCurve, u0: f64, u1: f64) -> f64 {
        let m = 20_000;
        let (lo, hi) = c.geom.domain();
        let t0 = c.table.parameter(&c.geom, u0 * c.length()).max(lo);
        let t1 = if u1 >= 1.0 {
            hi
        } else {
            c.table.parameter(&c.geom, u1 * c.length())
        };
        (0..m)
            .map(|i| {
                let a = t0 + (t1 - t0) * i as f64 / m as f64;
                let b = t0 + (t1 - t0) * (i + 1) as f64 / m as f64;
                (c.geom.eval(b) - c.geom.eval(a)).length()
            })
            .sum()
    }

    #[test]
    fn splines_pass_through_their_points_and_ends() {
        let pts = circle_points(6);
        for kind in [PathKind::Spline, PathKind::FoamSpline, PathKind::Polyline] {
            let c = EdgeCurve::path(kind, pts.clone(), true).unwrap();
            for (i, p) in pts.iter().enumerate() {
                assert!(
                    (c.geom.eval(i as f64) - *p).length() < 1e-14,
                    "{kind:?} {i}"
                );
            }
            assert_eq!(c.at(0.0), pts[0]);
            assert_eq!(c.at(1.0), pts[6]);
        }
        let b = EdgeCurve::path(PathKind::BSpline, pts.clone(), true).unwrap();
        assert!((b.at(0.0) - pts[0]).length() < 1e-15);
        assert!((b.at(1.0) - pts[6]).length() < 1e-15);
    }

    #[test]
    fn uniform_fractions_have_equal_arc_lengths() {
        let pts = vec![
            DVec3::ZERO,
            DVec3::new(0.1, 0.4, 0.0),
            DVec3::new(0.9, 0.5, 0.2),
            DVec3::new(1.0, 0.0, 0.0),
        ];
        for kind in [PathKind::Spline, PathKind::BSpline, PathKind::FoamSpline] {
            let c = EdgeCurve::path(kind, pts.clone(), false).unwrap();
            let total = chords(&c, 0.0, 1.0);
            assert!((total - c.length()).abs() < 1e-8 * total, "{kind:?}");
            for i in 0..4 {
                let part = chords(&c, i as f64 / 4.0, (i + 1) as f64 / 4.0);
                assert!((part - total / 4.0).abs() < 1e-8 * total, "{kind:?} {i}");
            }
        }
    }

    #[test]
    fn a_spline_through_circle_points_stays_near_the_circle() {
        let c = EdgeCurve::path(PathKind::Spline, circle_points(32), true).unwrap();
        for i in 0..=100 {
            let r = c.at(i as f64 / 100.0).length();
            assert!((r - 1.0).abs() < 1e-5, "{i} {r}");
        }
        assert!((c.length() - std::f64::consts::FRAC_PI_2).abs() < 1e-6);
    }

    #[test]
    fn bad_point_lists_are_refused() {
        let a = DVec3::ZERO;
        let b = DVec3::X;
        assert_eq!(through_corners(a, &[], b), Err(PathError::NoPoints));
        assert_eq!(through_corners(a, &[a, b], b), Err(PathError::NoPoints));
        let m = DVec3::new(0.5, 0.2, 0.0);
        // the corners in the list are dropped, a reversed list turned round
        assert_eq!(through_corners(a, &[b, m, a], b).unwrap(), vec![a, m, b]);
        assert_eq!(
            through_corners(a, &[m, m], b),
            Err(PathError::Repeated { index: 2 })
        );
        let loopy = vec![
            a,
            DVec3::new(2.0, 1.0, 0.0),
            DVec3::new(2.0, -1.0, 0.0),
            DVec3::new(-1.0, 0.5, 0.0),
            b,
        ];
        assert!(matches!(
            EdgeCurve::path(PathKind::Polyline, loopy, true),
            Err(PathError::SelfIntersecting { .. })
        ));
    }

    /// The sweep finds the crossing a scan of every pair of segments finds
    /// first, or none when it finds none: random polylines of 3–40 points,
    /// closed ones among them.
    #[test]
    fn crossing_sweep_equals_every_pair() {
        let cross = |a: (f64, f64), b: (f64, f64), c: (f64, f64)| {
            (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
        };
        let every_pair = |pts: &[(f64, f64)]| {
            let n = pts.len() - 1;
            for i in 0..n {
                for j in i + 2..n {
                    if i == 0 && j == n - 1 && pts[0] == pts[n] {
                        continue;
                    }
                    let (p, q, r, s) = (pts[i], pts[i + 1], pts[j], pts[j + 1]);
                    if cross(p, q, r) * cross(p, q, s) < 0.0
                        && cross(r, s, p) * cross(r, s, q) < 0.0
                    {
                        return Some((i, j));
                    }
                }
            }
            None
        };
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut crossing, mut plain) = (0, 0);
        for case in 0..400 {
            let n = 3 + case % 38;
            // a walk to the right with some steps back: crossings or not
            let mut x = 0.0;
            let mut pts: Vec<DVec3> = (0..n)
                .map(|_| {
                    x += next() - if case % 3 == 0 { 0.1 } else { 0.45 };
                    DVec3::new(x, next() * 2.0 - 1.0, 0.0)
                })
                .collect();
            if case % 5 == 0 {
                pts.push(pts[0]);
            }
            let flat: Vec<(f64, f64)> = pts.iter().map(|p| (p.x, p.y)).collect();
            let expected = every_pair(&flat);
            assert_eq!(first_crossing(&flat), expected, "{flat:?}");
            if expected.is_some() {
                crossing += 1;
            } else {
                plain += 1;
            }
            // and through a curve: an error exactly when some pair crosses
            let checked = EdgeCurve::path(PathKind::Polyline, pts, true);
            assert_eq!(
                matches!(checked, Err(PathError::SelfIntersecting { .. })),
                expected.is_some()
            );
        }
        assert!(
            crossing > 100 && plain > 50,
            "{crossing} crossing, {plain} not"
        );
    }
}
