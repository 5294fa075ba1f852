//! Surfaces that edges and block faces are projected onto (docs/curves.md,
//! "Projection"): analytic ones given in the script — a circle or a line in
//! 2D; a plane, a sphere or an infinite cylinder in 3D — and triangulated
//! surfaces read from STL files (`stl.rs`), queried through a bounding-volume
//! hierarchy. A projection is the nearest point on the surface; the stages
//! that use it (edge curves, the 3D fill) never see which kind it is.

mod stl;

use glam::DVec3;
use std::sync::Arc;

pub use stl::{read_capped, Capped, StlError, TriSurface};

/// A surface to project onto. `planar` surfaces are the 2D ones (given by
/// 2D points: a circle, a line), for 2D blocks.
#[derive(Debug, Clone)]
pub enum Surface {
    /// The plane through `point` with unit normal `normal` (in 2D: the line
    /// through `point` normal to `normal`).
    Plane {
        point: DVec3,
        normal: DVec3,
        planar: bool,
    },
    Sphere {
        centre: DVec3,
        radius: f64,
    },
    /// The infinite cylinder of `radius` about the line through `point`
    /// along the unit `axis` (in 2D, with the axis along z: a circle).
    Cylinder {
        point: DVec3,
        axis: DVec3,
        radius: f64,
        planar: bool,
    },
    /// Triangles from a file.
    Triangles(Arc<TriSurface>),
}

impl Surface {
    /// The surface with every coordinate multiplied by `k > 0` (a `scale`
    /// at write time). Triangles keep their file's coordinates: no writer
    /// puts them into a file.
    pub fn scaled(&self, k: f64) -> Surface {
        match self {
            Surface::Plane {
                point,
                normal,
                planar,
            } => Surface::Plane {
                point: *point * k,
                normal: *normal,
                planar: *planar,
            },
            Surface::Sphere { centre, radius } => Surface::Sphere {
                centre: *centre * k,
                radius: radius * k,
            },
            Surface::Cylinder {
                point,
                axis,
                radius,
                planar,
            } => Surface::Cylinder {
                point: *point * k,
                axis: *axis,
                radius: radius * k,
                planar: *planar,
            },
            Surface::Triangles(t) => Surface::Triangles(t.clone()),
        }
    }
}

/// Why a point has no nearest point on a surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ProjectionError {
    /// The point is on the axis of a cylinder or at the centre of a sphere
    /// (every surface point is equally near).
    Ambiguous(DVec3),
}

impl std::fmt::Display for ProjectionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ProjectionError::Ambiguous(p) => write!(
                f,
                "the point ({}, {}, {}) is at the centre (or on the axis) of the surface, where every surface point is equally near",
                crate::fmt::fmt_num(p.x),
                crate::fmt::fmt_num(p.y),
                crate::fmt::fmt_num(p.z)
            ),
        }
    }
}

impl Surface {
    /// The nearest point of the surface to `p`.
    pub fn project(&self, p: DVec3) -> Result<DVec3, ProjectionError> {
        match self {
            Surface::Plane { point, normal, .. } => Ok(p - (p - *point).dot(*normal) * *normal),
            Surface::Sphere { centre, radius } => {
                let d = p - *centre;
                let len = d.length();
                if len <= 1e-12 * radius {
                    return Err(ProjectionError::Ambiguous(p));
                }
                Ok(*centre + d * (*radius / len))
            }
            Surface::Cylinder {
                point,
                axis,
                radius,
                ..
            } => {
                let radial = radial(*point, *axis, p);
                let len = radial.length();
                if len <= 1e-12 * radius {
                    return Err(ProjectionError::Ambiguous(p));
                }
                Ok(p - radial + radial * (*radius / len))
            }
            Surface::Triangles(t) => Ok(t.nearest(p)),
        }
    }

    /// The derivative of [`Surface::project`] at `p` in the direction `dp`
    /// (analytic surfaces; `None` for triangles, which bend at facet edges).
    pub fn project_derivative(&self, p: DVec3, dp: DVec3) -> Option<DVec3> {
        // d(v/|v|) = (dv − (v̂·dv) v̂) / |v|
        let unit_derivative = |v: DVec3, dv: DVec3| {
            let len = v.length();
            let u = v / len;
            (dv - u.dot(dv) * u) / len
        };
        match self {
            Surface::Plane { normal, .. } => Some(dp - dp.dot(*normal) * *normal),
            Surface::Sphere { centre, radius } => Some(*radius * unit_derivative(p - *centre, dp)),
            Surface::Cylinder {
                point,
                axis,
                radius,
                ..
            } => {
                let along = dp.dot(*axis) * *axis;
                Some(along + *radius * unit_derivative(radial(*point, *axis, p), dp - along))
            }
            Surface::Triangles(_) => None,
        }
    }

    /// The distance from `p` to the surface.
    pub fn distance(&self, p: DVec3) -> f64 {
        match self {
            Surface::Plane { point, normal, .. } => (p - *point).dot(*normal).abs(),
            Surface::Sphere { centre, radius } => ((p - *centre).length() - radius).abs(),
            Surface::Cylinder {
                point,
                axis,
                radius,
                ..
            } => (radial(*point, *axis, p).length() - radius).abs(),
            Surface::Triangles(t) => (t.nearest(p) - p).length(),
        }
    }

    /// A length that says how big the surface is (for tolerances).
    pub fn scale(&self) -> f64 {
        match self {
            Surface::Plane { .. } => 1.0,
            Surface::Sphere { radius, .. } | Surface::Cylinder { radius, .. } => *radius,
            Surface::Triangles(t) => t.diameter(),
        }
    }

    /// Whether the surface was given in 2D coordinates.
    pub fn is_planar(&self) -> bool {
        matches!(
            self,
            Surface::Plane { planar: true, .. } | Surface::Cylinder { planar: true, .. }
        )
    }

    /// What the language calls it.
    pub fn word(&self) -> &'static str {
        match self {
            Surface::Plane { planar: true, .. } => "line",
            Surface::Plane { .. } => "plane",
            Surface::Sphere { .. } => "sphere",
            Surface::Cylinder { planar: true, .. } => "circle",
            Surface::Cylinder { .. } => "cylinder",
            Surface::Triangles(_) => "surface",
        }
    }
}

/// The part of `p − point` normal to the unit `axis`: from the axis to `p`.
pub fn radial(point: DVec3, axis: DVec3, p: DVec3) -> DVec3 {
    let d = p - point;
    d - d.dot(axis) * axis
}

impl PartialEq for Surface {
    fn eq(&self, other: &Surface) -> bool {
        use Surface::*;
        match (self, other) {
            (
                Plane {
                    point: a,
                    normal: n,
                    planar: p,
                },
                Plane {
                    point: b,
                    normal: m,
                    planar: q,
                },
            ) => a == b && n == m && p == q,
            (
                Sphere {
                    centre: a,
                    radius: r,
                },
                Sphere {
                    centre: b,
                    radius: s,
                },
            ) => a == b && r == s,
            (
                Cylinder {
                    point: a,
                    axis: x,
                    radius: r,
                    planar: p,
                },
                Cylinder {
                    point: b,
                    axis: y,
                    radius: s,
                    planar: q,
                },
            ) => a == b && x == y && r == s && p == q,
            (Triangles(a), Triangles(b)) => Arc::ptr_eq(a, b) || a.same(b),
            _ => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn analytic_projections_land_on_their_surfaces() {
        let cyl = Surface::Cylinder {
            point: DVec3::new(1.0, 2.0, 3.0),
            axis: DVec3::new(1.0, 1.0, 0.0).normalize(),
            radius: 0.7,
            planar: false,
        };
        let sph = Surface::Sphere {
            centre: DVec3::new(-1.0, 0.5, 2.0),
            radius: 2.5,
        };
        let pl = Surface::Plane {
            point: DVec3::new(0.0, 0.0, 1.0),
            normal: DVec3::new(0.0, 0.6, 0.8),
            planar: false,
        };
        for s in [&cyl, &sph, &pl] {
            for i in 0..50 {
                let t = i as f64 * 0.37;
                let p = DVec3::new(t.sin() * 3.0, (1.3 * t).cos() * 2.0, t * 0.1 - 1.0);
                let q = s.project(p).expect("projects");
                assert!(s.distance(q) < 1e-14, "{} {}", s.word(), s.distance(q));
                // the nearest point: moving along the surface gets no nearer
                assert!((q - p).length() <= s.distance(p) + 1e-12);
            }
        }
        let on_axis = DVec3::new(1.0, 2.0, 3.0) + 2.0 * DVec3::new(1.0, 1.0, 0.0).normalize();
        assert!(cyl.project(on_axis).is_err());
    }
}
