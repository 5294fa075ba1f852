//! Edge meshes: the node distribution along one block edge.
//!
//! An edge mesh is a curve shape (straight or a circular arc) and a
//! distribution of parameters in [0, 1] (uniform, geometric, explicit).
//! Block vertices on an edge sit at the node with the cumulative division
//! index, so grading carries over to the blocking "automatically".

pub mod arc3;
pub mod curve;
pub mod sections;
pub mod sizing;

use glam::{DVec2, DVec3};

pub use curve::{EdgeCurve, PathError, PathKind};

/// How the nodes are distributed along the parameter of the curve.
#[derive(Debug, Clone, PartialEq)]
pub enum Distribution {
    Uniform,
    /// Geometric grading: last cell length / first cell length = `ratio`.
    Geometric {
        ratio: f64,
    },
    /// Explicit node parameters, 0 = start, 1 = end, strictly increasing.
    Explicit(Vec<f64>),
    /// Every cell `factor` times the one before (cell-to-cell expansion).
    Expansion {
        factor: f64,
    },
    /// Cell sizes at the ends, in the units of the coordinates: `first`
    /// alone is geometric, `last` alone the same from the other end, both
    /// together a two-sided stretching ([`sizing`]).
    Sized {
        first: Option<f64>,
        last: Option<f64>,
        /// The largest ratio of neighbouring cells allowed: too few cells
        /// is an error, and a network assigns at least
        /// [`sizing::min_cells`] to the edge.
        max_ratio: Option<f64>,
    },
    /// blockMesh's multi-section grading (normalised, [`sections`]).
    Sections(Vec<sections::Section>),
}

/// The geometric shape of the edge between its two end corners.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    Line,
    /// Circular arc from start to end through the given point.
    Arc {
        through: DVec2,
    },
    /// Circular arc of a 3D block edge through a 3D point (see
    /// [`crate::edge_mesh::arc3::Arc3`]); 2D blocks reject it.
    Arc3 {
        through: glam::DVec3,
    },
    /// A circular arc about a centre (`arc(centre = …)`): the shorter way
    /// round, or the way of the signed sweep `angle` (degrees; positive is
    /// counter-clockwise in 2D).
    ArcCentre {
        centre: DVec3,
        angle: Option<f64>,
        planar: bool,
    },
    /// A curve through (or controlled by) points between the corners
    /// (docs/curves.md); `planar` when given as 2D points.
    Path {
        kind: PathKind,
        points: Vec<DVec3>,
        planar: bool,
    },
    /// The straight edge projected onto a surface (`project(S)`): each
    /// point of the chord goes to its nearest surface point
    /// ([`crate::surface`]); corners off the surface by a little are kept,
    /// the difference fading along the edge.
    Projected(crate::surface::Surface),
}

impl Shape {
    /// The curve of this shape from corner `a` to corner `b`, sampled by
    /// arc-length fraction.
    pub fn curve(&self, a: DVec3, b: DVec3) -> Result<EdgeCurve, EdgeMeshError> {
        match self {
            Shape::Line => Ok(EdgeCurve::line(a, b)),
            Shape::Arc { through } => arc3::Arc3::through(a, through.extend(0.0), b)
                .map(EdgeCurve::arc)
                .ok_or(EdgeMeshError::CollinearArc),
            Shape::Arc3 { through } => arc3::Arc3::through(a, *through, b)
                .map(EdgeCurve::arc)
                .ok_or(EdgeMeshError::CollinearArc),
            Shape::ArcCentre {
                centre,
                angle,
                planar,
            } => {
                let through = centre_arc_point(a, b, *centre, *angle, *planar)?;
                arc3::Arc3::through(a, through, b)
                    .map(EdgeCurve::arc)
                    .ok_or(EdgeMeshError::CollinearArc)
            }
            Shape::Path {
                kind,
                points,
                planar,
            } => {
                let all = curve::through_corners(a, points, b).map_err(EdgeMeshError::Path)?;
                EdgeCurve::path(*kind, all, *planar).map_err(EdgeMeshError::Path)
            }
            Shape::Projected(surface) => EdgeCurve::projected(a, b, surface),
        }
    }

    /// Whether the shape was given in 3D coordinates (a 2D block refuses it).
    pub fn is_3d(&self) -> bool {
        matches!(
            self,
            Shape::Arc3 { .. }
                | Shape::Path { planar: false, .. }
                | Shape::ArcCentre { planar: false, .. }
        ) || matches!(self, Shape::Projected(s) if !s.is_planar())
    }

    /// Whether the shape was given in 2D coordinates (a 3D block refuses it).
    pub fn is_2d(&self) -> bool {
        matches!(
            self,
            Shape::Arc { .. }
                | Shape::Path { planar: true, .. }
                | Shape::ArcCentre { planar: true, .. }
        ) || matches!(self, Shape::Projected(s) if s.is_planar())
    }

    /// The shape of the same edge walked from its other end.
    pub fn reversed(&self) -> Shape {
        match self {
            Shape::Path {
                kind,
                points,
                planar,
            } => Shape::Path {
                kind: *kind,
                points: points.iter().rev().copied().collect(),
                planar: *planar,
            },
            s => s.clone(),
        }
    }

    /// The same curve given from the other end (a point list reversed).
    pub fn same_curve(&self, other: &Shape, tol: f64) -> bool {
        let close = |x: &[DVec3], y: &mut dyn Iterator<Item = DVec3>| {
            x.iter().zip(y).all(|(p, q)| (*p - q).length() <= tol)
        };
        match (self, other) {
            (Shape::Arc3 { through: x }, Shape::Arc3 { through: y }) => {
                (*x - *y).length() <= tol * (1.0 + x.length())
            }
            (
                Shape::Path {
                    kind: k1,
                    points: p1,
                    ..
                },
                Shape::Path {
                    kind: k2,
                    points: p2,
                    ..
                },
            ) => {
                k1 == k2
                    && p1.len() == p2.len()
                    && (close(p1, &mut p2.iter().copied())
                        || close(p1, &mut p2.iter().rev().copied()))
            }
            (a, b) => a == b,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct EdgeMesh {
    pub shape: Shape,
    pub distribution: Distribution,
}

impl Default for EdgeMesh {
    fn default() -> Self {
        EdgeMesh {
            shape: Shape::Line,
            distribution: Distribution::Uniform,
        }
    }
}

/// Why an edge mesh cannot be built for a given division number.
#[derive(Debug, Clone, PartialEq)]
pub enum EdgeMeshError {
    /// Explicit node list has the wrong count for the edge's division number.
    NodeCount { expected: usize, got: usize },
    /// Explicit nodes must start at 0, end at 1 and increase strictly.
    NotIncreasing,
    /// Ratio must be positive and finite.
    BadRatio(f64),
    /// Arc through a point collinear with its ends (or coincident with one).
    CollinearArc,
    /// End cell sizes that the edge cannot have.
    Sizing(sizing::SizingError),
    /// A 3D arc (through (x, y, z)) on a 2D block edge.
    Arc3In2D,
    /// A point list that makes no curve between the corners.
    Path(PathError),
    /// An arc's centre that does not make an arc between the corners.
    Centre(String),
    /// A corner of a projected edge too far from the surface (corner 0 or
    /// 1 of the edge, its distance, the edge's length).
    OffSurface {
        corner: usize,
        distance: f64,
        length: f64,
    },
    /// A projected edge whose chord passes through the centre or axis of
    /// its surface: no nearest point there.
    Projection(crate::surface::ProjectionError),
}

impl std::fmt::Display for EdgeMeshError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EdgeMeshError::NodeCount { expected, got } => write!(
                f,
                "the explicit node list has {got} parameters but the edge has {} divisions, which needs {expected}",
                expected - 1
            ),
            EdgeMeshError::NotIncreasing => write!(
                f,
                "explicit node parameters must start at 0, end at 1 and increase strictly"
            ),
            EdgeMeshError::BadRatio(r) => write!(f, "grading ratio {r} must be positive and finite"),
            EdgeMeshError::CollinearArc => write!(
                f,
                "the arc's through-point is on the straight line between the edge's corners"
            ),
            EdgeMeshError::Arc3In2D => write!(
                f,
                "a 2D block edge needs a 2D through-point (x, y), not a 3D one"
            ),
            EdgeMeshError::Path(e) => e.fmt(f),
            EdgeMeshError::Sizing(e) => e.fmt(f),
            EdgeMeshError::Centre(m) => f.write_str(m),
            EdgeMeshError::OffSurface {
                corner,
                distance,
                length,
            } => write!(
                f,
                "the edge's {} corner is {} from the surface it is projected onto (more than 0.1% of the edge's length {})",
                if *corner == 0 { "first" } else { "second" },
                crate::fmt::fmt_num(*distance),
                crate::fmt::fmt_num(*length)
            ),
            EdgeMeshError::Projection(e) => write!(f, "the edge cannot be projected: {e}"),
        }
    }
}

impl EdgeMesh {
    /// Node parameters t_0 = 0 < … < t_n = 1 (fractions of the edge's
    /// length) for `n` divisions on an edge of length `length`.
    pub fn parameters(&self, n: u32, length: f64) -> Result<Vec<f64>, EdgeMeshError> {
        let cells = n;
        let n = n as usize;
        match &self.distribution {
            Distribution::Expansion { factor } => {
                if !(factor.is_finite() && *factor > 0.0) {
                    return Err(EdgeMeshError::BadRatio(*factor));
                }
                let ratio = factor.powi(n.max(1) as i32 - 1);
                EdgeMesh {
                    shape: Shape::Line,
                    distribution: Distribution::Geometric { ratio },
                }
                .parameters(cells, length)
            }
            Distribution::Sized {
                first,
                last,
                max_ratio,
            } => sizing::sized(cells, length, *first, *last, *max_ratio)
                .map_err(EdgeMeshError::Sizing),
            Distribution::Sections(s) => Ok(sections::parameters(s, n)),
            Distribution::Uniform => Ok((0..=n).map(|i| i as f64 / n.max(1) as f64).collect()),
            Distribution::Geometric { ratio } => {
                if !(ratio.is_finite() && *ratio > 0.0) {
                    return Err(EdgeMeshError::BadRatio(*ratio));
                }
                if n <= 1 || (*ratio - 1.0).abs() < 1e-15 {
                    return Ok((0..=n).map(|i| i as f64 / n.max(1) as f64).collect());
                }
                // cell i has length h q^i with q^(n-1) = ratio.
                let q = ratio.powf(1.0 / (n as f64 - 1.0));
                let total: f64 = (0..n).map(|i| q.powi(i as i32)).sum();
                let mut t = Vec::with_capacity(n + 1);
                let mut acc = 0.0;
                t.push(0.0);
                for i in 0..n {
                    acc += q.powi(i as i32);
                    t.push(if i + 1 == n { 1.0 } else { acc / total });
                }
                Ok(t)
            }
            Distribution::Explicit(ts) => {
                if ts.len() != n + 1 {
                    return Err(EdgeMeshError::NodeCount {
                        expected: n + 1,
                        got: ts.len(),
                    });
                }
                let ok = ts.first() == Some(&0.0)
                    && ts.last() == Some(&1.0)
                    && ts.windows(2).all(|w| w[1] > w[0]);
                if !ok {
                    return Err(EdgeMeshError::NotIncreasing);
                }
                Ok(ts.clone())
            }
        }
    }

    /// Node positions for `n` divisions from `a` to `b`.
    pub fn nodes(&self, a: DVec2, b: DVec2, n: u32) -> Result<Vec<DVec2>, EdgeMeshError> {
        match &self.shape {
            Shape::Line => {
                let ts = self.parameters(n, (b - a).length())?;
                Ok(ts.iter().map(|&t| a.lerp(b, t)).collect())
            }
            Shape::Arc { through } => {
                let arc = Arc::through(a, *through, b).ok_or(EdgeMeshError::CollinearArc)?;
                let ts = self.parameters(n, arc.radius * arc.sweep.abs())?;
                Ok(ts.iter().map(|&t| arc.at(t)).collect())
            }
            s if s.is_3d() => Err(EdgeMeshError::Arc3In2D),
            shape => {
                let c = shape.curve(a.extend(0.0), b.extend(0.0))?;
                let ts = self.parameters(n, c.length())?;
                Ok(ts.iter().map(|&t| c.at(t).truncate()).collect())
            }
        }
    }

    /// Node positions for `n` divisions along the 3D edge from `a` to `b`.
    pub fn nodes3(&self, a: DVec3, b: DVec3, n: u32) -> Result<Vec<DVec3>, EdgeMeshError> {
        let c = self.shape.curve(a, b)?;
        let ts = self.parameters(n, c.length())?;
        Ok(ts.iter().map(|&t| c.at(t)).collect())
    }

    /// Whether this edge mesh is a straight line with uniform spacing.
    pub fn is_straight_uniform(&self) -> bool {
        self.shape == Shape::Line && self.distribution == Distribution::Uniform
    }
}

/// What an edge's nodes achieved: the measure `print B[k]` and the JSON
/// summary report for a graded edge.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct CellSizes {
    pub divisions: usize,
    /// Along the nodes (the chords between consecutive nodes).
    pub length: f64,
    pub first: f64,
    pub last: f64,
    /// The largest ratio of neighbouring cells, the larger over the smaller.
    pub max_expansion: f64,
}

impl CellSizes {
    pub fn of(nodes: &[DVec3]) -> CellSizes {
        let h: Vec<f64> = nodes.windows(2).map(|w| (w[1] - w[0]).length()).collect();
        let max_expansion = h
            .windows(2)
            .map(|w| (w[1] / w[0]).max(w[0] / w[1]))
            .fold(1.0, f64::max);
        CellSizes {
            divisions: h.len(),
            length: h.iter().sum(),
            first: h.first().copied().unwrap_or(0.0),
            last: h.last().copied().unwrap_or(0.0),
            max_expansion,
        }
    }
}

/// A point halfway along the arc about `centre` from `a` to `b`.
fn centre_arc_point(
    a: DVec3,
    b: DVec3,
    centre: DVec3,
    angle: Option<f64>,
    planar: bool,
) -> Result<DVec3, EdgeMeshError> {
    let (ra, rb) = ((a - centre).length(), (b - centre).length());
    if (ra - rb).abs() > 1e-6 * ra.max(rb) || ra <= 0.0 {
        return Err(EdgeMeshError::Centre(format!(
            "the corners are {ra:.6} and {rb:.6} from the centre: an arc about it needs them equally far"
        )));
    }
    let tau = std::f64::consts::TAU;
    let tol = 1e-6;
    if planar {
        let ang = |p: DVec3| (p.y - centre.y).atan2(p.x - centre.x);
        let ccw = (ang(b) - ang(a)).rem_euclid(tau);
        let sweep = match angle {
            Some(deg) => {
                let th = deg.to_radians();
                let want = if th >= 0.0 { ccw } else { ccw - tau };
                if (th - want).abs() > tol {
                    return Err(EdgeMeshError::Centre(format!(
                        "a sweep of {deg}° about the centre does not join the corners ({:.6}° counter-clockwise, {:.6}° clockwise do)",
                        ccw.to_degrees(),
                        (ccw - tau).to_degrees()
                    )));
                }
                want
            }
            None if (ccw - std::f64::consts::PI).abs() <= tol => {
                return Err(EdgeMeshError::Centre(
                    "the corners are opposite each other about the centre: say which way with angle = 180 or angle = -180".into(),
                ))
            }
            None if ccw < std::f64::consts::PI => ccw,
            None => ccw - tau,
        };
        let th = ang(a) + 0.5 * sweep;
        return Ok(centre + ra * DVec3::new(th.cos(), th.sin(), 0.0));
    }
    let (u, v) = (a - centre, b - centre);
    let short = u.angle_between(v);
    let mid = (0.5 * (a + b) - centre).normalize_or_zero();
    if u.cross(v).length() <= 1e-9 * ra * ra || mid == DVec3::ZERO {
        return Err(EdgeMeshError::Centre(
            "the corners and the centre are on one line, which fixes no plane: give a point on the arc, arc((x, y, z))".into(),
        ));
    }
    match angle {
        None => Ok(centre + ra * mid),
        Some(deg) => {
            let th = deg.to_radians().abs();
            if (th - short).abs() <= tol {
                Ok(centre + ra * mid)
            } else if (th - (tau - short)).abs() <= tol {
                Ok(centre - ra * mid)
            } else {
                Err(EdgeMeshError::Centre(format!(
                    "a sweep of {deg}° about the centre does not join the corners ({:.6}° or {:.6}° do)",
                    short.to_degrees(),
                    (tau - short).to_degrees()
                )))
            }
        }
    }
}

/// A circular arc parametrised by angle fraction.
#[derive(Debug, Clone, Copy)]
pub struct Arc {
    pub centre: DVec2,
    pub radius: f64,
    pub start_angle: f64,
    /// Signed sweep from start to end (through the given middle point).
    pub sweep: f64,
}

impl Arc {
    pub fn through(a: DVec2, m: DVec2, b: DVec2) -> Option<Arc> {
        // circumcentre of a, m, b
        let d = 2.0 * ((a.x - b.x) * (m.y - b.y) - (m.x - b.x) * (a.y - b.y));
        let scale = (a - b).length().max((m - b).length()).max(1e-300);
        if d.abs() <= 1e-12 * scale * scale {
            return None;
        }
        let a2 = a.length_squared() - b.length_squared();
        let m2 = m.length_squared() - b.length_squared();
        let cx = (a2 * (m.y - b.y) - m2 * (a.y - b.y)) / d;
        let cy = ((a.x - b.x) * m2 - (m.x - b.x) * a2) / d;
        let centre = DVec2::new(cx, cy);
        let ang = |p: DVec2| (p.y - centre.y).atan2(p.x - centre.x);
        let (sa, sm, sb) = (ang(a), ang(m), ang(b));
        let tau = std::f64::consts::TAU;
        let norm = |x: f64| x.rem_euclid(tau);
        // counter-clockwise sweep a→b; if m is not on it, go clockwise.
        let ccw = norm(sb - sa);
        let sweep = if norm(sm - sa) < ccw { ccw } else { ccw - tau };
        Some(Arc {
            centre,
            radius: (a - centre).length(),
            start_angle: sa,
            sweep,
        })
    }

    pub fn at(&self, t: f64) -> DVec2 {
        let th = self.start_angle + self.sweep * t;
        self.centre + self.radius * DVec2::new(th.cos(), th.sin())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn geometric_ratio_is_last_over_first() {
        let e = EdgeMesh {
            shape: Shape::Line,
            distribution: Distribution::Geometric { ratio: 4.0 },
        };
        let t = e.parameters(5, 1.0).unwrap();
        let first = t[1] - t[0];
        let last = t[5] - t[4];
        assert!((last / first - 4.0).abs() < 1e-12);
        assert_eq!(t[0], 0.0);
        assert_eq!(t[5], 1.0);
    }

    #[test]
    fn arc_passes_through_its_point_and_ends() {
        let a = DVec2::new(1.0, 0.0);
        let b = DVec2::new(-1.0, 0.0);
        let m = DVec2::new(0.0, -1.0);
        let arc = Arc::through(a, m, b).unwrap();
        assert!((arc.at(0.0) - a).length() < 1e-12);
        assert!((arc.at(1.0) - b).length() < 1e-12);
        assert!((arc.at(0.5) - m).length() < 1e-12);
        assert!(Arc::through(a, DVec2::ZERO, b).is_none());
    }
}
