//! Circular arcs on 3D block edges: the circumcircle of (start, through,
//! end) in their plane, parametrised by angle fraction (the 3D counterpart
//! of [`crate::edge_mesh::Arc`]).

use glam::DVec3;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arc3 {
    pub start: DVec3,
    pub end: DVec3,
    pub centre: DVec3,
    pub radius: f64,
    /// Orthonormal frame of the arc's plane: `e1` towards the start.
    pub e1: DVec3,
    pub e2: DVec3,
    /// Signed sweep (radians) from start to end, passing the through-point.
    pub sweep: f64,
}

impl Arc3 {
    /// The arc from `a` to `b` through `m`; `None` when the three points are
    /// collinear (or two coincide).
    pub fn through(a: DVec3, m: DVec3, b: DVec3) -> Option<Arc3> {
        let u = m - a;
        let v = b - a;
        let w = u.cross(v);
        let scale = u.length().max(v.length()).max((b - m).length());
        if scale.is_nan() || scale <= 0.0 || w.length() <= 1e-12 * scale * scale {
            return None;
        }
        let centre = a
            + (u.length_squared() * v - v.length_squared() * u).cross(w)
                / (2.0 * w.length_squared());
        let radius = (a - centre).length();
        let e1 = (a - centre) / radius;
        let e2 = w.normalize().cross(e1);
        let ang = |p: DVec3| {
            let d = p - centre;
            d.dot(e2).atan2(d.dot(e1))
        };
        let tau = std::f64::consts::TAU;
        let (sm, sb) = (ang(m).rem_euclid(tau), ang(b).rem_euclid(tau));
        let sweep = if sm < sb { sb } else { sb - tau };
        Some(Arc3 {
            start: a,
            end: b,
            centre,
            radius,
            e1,
            e2,
            sweep,
        })
    }

    /// The point at angle fraction `t` (exactly the ends at 0 and 1).
    pub fn at(&self, t: f64) -> DVec3 {
        if t <= 0.0 {
            return self.start;
        }
        if t >= 1.0 {
            return self.end;
        }
        let th = self.sweep * t;
        self.centre + self.radius * (th.cos() * self.e1 + th.sin() * self.e2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passes_through_its_point_and_ends() {
        let a = DVec3::new(1.0, 0.0, 2.0);
        let b = DVec3::new(-1.0, 0.0, 2.0);
        for m in [DVec3::new(0.0, -1.0, 2.0), DVec3::new(0.0, 0.6, 2.8)] {
            let arc = Arc3::through(a, m, b).unwrap();
            assert!((arc.at(0.0) - a).length() < 1e-12);
            assert!((arc.at(1.0) - b).length() < 1e-12);
            let rm = (m - arc.centre).length();
            assert!((rm - arc.radius).abs() < 1e-12);
            // m is on the swept part: some t gives it
            let hit = (0..=1000).any(|i| (arc.at(i as f64 / 1000.0) - m).length() < 1e-2);
            assert!(hit, "{m}");
        }
        let arc = Arc3::through(a, DVec3::new(0.0, -1.0, 2.0), b).unwrap();
        assert!((arc.at(0.5) - DVec3::new(0.0, -1.0, 2.0)).length() < 1e-12);
        assert!(Arc3::through(a, DVec3::new(0.0, 0.0, 2.0), b).is_none());
    }
}
