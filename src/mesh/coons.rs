//! Coons patches (transfinite interpolation of four sides) with arc-length
//! parameters: the fill of every 2D sub-block and of every hex face, for
//! 2D and 3D points alike (docs/design.md §5).

use glam::{DVec2, DVec3};
use std::ops::{Add, Mul, Sub};

/// A point of the plane or of space: what a Coons patch interpolates.
pub trait Point: Copy + Add<Output = Self> + Sub<Output = Self> + Mul<f64, Output = Self> {
    /// The Euclidean length of the point as a vector.
    fn norm(self) -> f64;
    /// glam's `lerp` (the straight edges of the fill use exactly it).
    fn lerp(self, rhs: Self, s: f64) -> Self;
}

impl Point for DVec2 {
    fn norm(self) -> f64 {
        self.length()
    }
    fn lerp(self, rhs: Self, s: f64) -> Self {
        DVec2::lerp(self, rhs, s)
    }
}

impl Point for DVec3 {
    fn norm(self) -> f64 {
        self.length()
    }
    fn lerp(self, rhs: Self, s: f64) -> Self {
        DVec3::lerp(self, rhs, s)
    }
}

/// Running sums of segment lengths, scaled to [0, 1] (the arc-length
/// parameters of a side).
pub fn normalized_cumulative(segments: impl ExactSizeIterator<Item = f64>) -> Vec<f64> {
    let mut out = Vec::with_capacity(segments.len() + 1);
    let mut acc = 0.0;
    out.push(0.0);
    for l in segments {
        acc += l;
        out.push(acc);
    }
    if acc > 0.0 {
        for x in &mut out {
            *x /= acc;
        }
    }
    out
}

/// Cumulative chord length along a polyline, scaled to [0, 1].
pub fn normalized_lengths<P: Point>(pts: &[P]) -> Vec<f64> {
    normalized_cumulative(pts.windows(2).map(|w| (w[1] - w[0]).norm()))
}

/// Coons patch of four sides (bottom, top along i; left, right along j, all
/// with i and j increasing), parameters by arc length along each side: the
/// point at grid node (i, j) lies where s = s0 + (s1 − s0) t meets
/// t = t0 + (t1 − t0) s. The four parameter tables are made once per patch.
pub struct Coons<'a, P> {
    bottom: &'a [P],
    top: &'a [P],
    left: &'a [P],
    right: &'a [P],
    sb: Vec<f64>,
    st: Vec<f64>,
    tl: Vec<f64>,
    tr: Vec<f64>,
}

impl<'a, P: Point> Coons<'a, P> {
    pub fn new(bottom: &'a [P], top: &'a [P], left: &'a [P], right: &'a [P]) -> Self {
        Coons {
            bottom,
            top,
            left,
            right,
            sb: normalized_lengths(bottom),
            st: normalized_lengths(top),
            tl: normalized_lengths(left),
            tr: normalized_lengths(right),
        }
    }

    /// The patch point at grid node (i, j).
    pub fn at(&self, i: usize, j: usize) -> P {
        let (bottom, top, left, right) = (self.bottom, self.top, self.left, self.right);
        let w = bottom.len();
        let (s0, s1, t0, t1) = (self.sb[i], self.st[i], self.tl[j], self.tr[j]);
        let den = 1.0 - (s1 - s0) * (t1 - t0);
        let s = (s0 + t0 * (s1 - s0)) / den;
        let t = (t0 + s0 * (t1 - t0)) / den;
        let (p00, p10, p11, p01) = (bottom[0], bottom[w - 1], top[w - 1], top[0]);
        // the same sums in the same order as ever (IEEE products commute,
        // sums do not), so written meshes keep their bytes
        bottom[i] * (1.0 - t) + top[i] * t + left[j] * (1.0 - s) + right[j] * s
            - (p00 * ((1.0 - s) * (1.0 - t))
                + p10 * (s * (1.0 - t))
                + p11 * (s * t)
                + p01 * ((1.0 - s) * t))
    }
}
