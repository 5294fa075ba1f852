//! Edge meshes: the node distribution along one block edge.
//!
//! An edge mesh is a curve shape (straight or a circular arc) and a
//! distribution of parameters in [0, 1] (uniform, geometric, explicit).
//! Block vertices on an edge sit at the node with the cumulative division
//! index, so grading carries over to the blocking "automatically".

pub mod arc3;

use glam::DVec2;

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
    /// A 3D arc (through (x, y, z)) on a 2D block edge.
    Arc3In2D,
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
        }
    }
}

impl EdgeMesh {
    /// Node parameters t_0 = 0 < … < t_n = 1 for `n` divisions.
    pub fn parameters(&self, n: u32) -> Result<Vec<f64>, EdgeMeshError> {
        let n = n as usize;
        match &self.distribution {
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
        let ts = self.parameters(n)?;
        match &self.shape {
            Shape::Line => Ok(ts.iter().map(|&t| a.lerp(b, t)).collect()),
            Shape::Arc { through } => {
                let arc = Arc::through(a, *through, b).ok_or(EdgeMeshError::CollinearArc)?;
                Ok(ts.iter().map(|&t| arc.at(t)).collect())
            }
            Shape::Arc3 { .. } => Err(EdgeMeshError::Arc3In2D),
        }
    }

    /// Whether this edge mesh is a straight line with uniform spacing.
    pub fn is_straight_uniform(&self) -> bool {
        self.shape == Shape::Line && self.distribution == Distribution::Uniform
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
        let t = e.parameters(5).unwrap();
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
