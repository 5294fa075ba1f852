//! Distributions given by cell sizes at the ends of an edge (docs/curves.md,
//! "Grading"): `first = h` alone is geometric (every cell `q` times the one
//! before, `q` solved so the cells fill the edge); `first` and `last`
//! together use Vinokur's two-sided tanh stretching, corrected by Newton so
//! that the first and last *cells* (not only the end slopes) have the
//! requested sizes.

/// Why an edge of some length cannot have the requested end sizes.
#[derive(Debug, Clone, PartialEq)]
pub enum SizingError {
    /// A size that is not a positive number.
    NotPositive(f64),
    /// The requested end cells do not fit on the edge.
    TooLarge { sizes: f64, length: f64, cells: u32 },
    /// Both end sizes cannot be met with this many cells.
    Unreachable { cells: u32 },
    /// The cells grow faster than `max_ratio` allows: `needs` cells would do.
    TooFewCells {
        cells: u32,
        max_ratio: f64,
        growth: f64,
        needs: Option<u32>,
    },
}

impl std::fmt::Display for SizingError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SizingError::NotPositive(h) => write!(f, "a cell size must be positive, found {h}"),
            SizingError::TooLarge {
                sizes,
                length,
                cells,
            } => write!(
                f,
                "the requested end cells ({sizes}) do not fit on an edge of length {length} with {cells} cells"
            ),
            SizingError::Unreachable { cells } => write!(
                f,
                "the first and last sizes cannot both be met with {cells} cells"
            ),
            SizingError::TooFewCells {
                cells,
                max_ratio,
                growth,
                needs,
            } => {
                write!(
                    f,
                    "with {cells} cells neighbouring cells differ by {growth:.4}×, more than max_ratio = {max_ratio}"
                )?;
                match needs {
                    Some(m) => write!(f, "; it takes at least {m} cells"),
                    None => write!(f, "; no count up to 10^6 cells meets it"),
                }
            }
        }
    }
}

/// Node parameters (fractions of `length`) of `n` cells with the given end
/// sizes (lengths), and the growth bound checked.
pub fn sized(
    n: u32,
    length: f64,
    first: Option<f64>,
    last: Option<f64>,
    max_ratio: Option<f64>,
) -> Result<Vec<f64>, SizingError> {
    let frac = |h: f64| h / length;
    let t = match (first, last) {
        (Some(h0), Some(h1)) => both(n, frac(h0), frac(h1)),
        (Some(h0), None) => self::first(n, frac(h0)),
        (None, Some(h1)) => {
            self::first(n, frac(h1)).map(|t| t.iter().rev().map(|x| 1.0 - x).collect())
        }
        (None, None) => Ok((0..=n).map(|i| i as f64 / n.max(1) as f64).collect()),
    }
    .map_err(|e| match e {
        SizingError::TooLarge { sizes, cells, .. } => SizingError::TooLarge {
            sizes: sizes * length,
            length,
            cells,
        },
        e => e,
    })?;
    if let Some(q) = max_ratio {
        let g = growth(&t);
        if g > q * (1.0 + 1e-9) {
            return Err(SizingError::TooFewCells {
                cells: n,
                max_ratio: q,
                growth: g,
                needs: min_cells(length, first, last, q),
            });
        }
    }
    Ok(t)
}

/// The largest ratio of neighbouring cells (the larger over the smaller).
pub fn growth(t: &[f64]) -> f64 {
    let h: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    h.windows(2)
        .map(|w| (w[1] / w[0]).max(w[0] / w[1]))
        .fold(1.0, f64::max)
}

/// The fewest cells whose end sizes are met with neighbouring cells within
/// `max_ratio` of each other (none up to 10^6). More cells only slow the
/// growth, so the count is found by doubling and bisection.
pub fn min_cells(
    length: f64,
    first: Option<f64>,
    last: Option<f64>,
    max_ratio: f64,
) -> Option<u32> {
    // one cell meets no size but the edge's own length
    let ok = |n: u32| {
        n >= 2
            && sized(n, length, first, last, None)
                .is_ok_and(|t| growth(&t) <= max_ratio * (1.0 + 1e-9))
    };
    let mut hi = 2u32;
    while !ok(hi) {
        if hi >= 1 << 20 {
            return None;
        }
        hi *= 2;
    }
    let mut lo = hi / 2; // fails (1 always does)
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        if ok(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some(hi)
}

/// Node parameters of `n` cells growing geometrically from a first cell of
/// `d0` (a fraction of the edge's length).
pub fn first(n: u32, d0: f64) -> Result<Vec<f64>, SizingError> {
    if !(d0.is_finite() && d0 > 0.0) {
        return Err(SizingError::NotPositive(d0));
    }
    let nn = n as usize;
    if n <= 1 {
        return Ok((0..=nn).map(|i| i as f64).collect());
    }
    if d0 >= 1.0 {
        return Err(SizingError::TooLarge {
            sizes: d0,
            length: 1.0,
            cells: n,
        });
    }
    let q = expansion_for(n, 1.0 / d0);
    let mut t = Vec::with_capacity(nn + 1);
    let mut acc = 0.0;
    let mut h = d0;
    t.push(0.0);
    for i in 0..nn {
        acc += h;
        h *= q;
        t.push(if i + 1 == nn { 1.0 } else { acc });
    }
    // the sum of the cells is 1 up to the solve's round-off: scale it away
    let total = acc;
    for x in &mut t[1..nn] {
        *x /= total;
    }
    Ok(t)
}

/// The cell-to-cell factor q with 1 + q + … + q^(n−1) = r (r > 1).
pub fn expansion_for(n: u32, r: f64) -> f64 {
    let sum = |q: f64| {
        if (q - 1.0).abs() < 1e-14 {
            n as f64
        } else {
            (q.powi(n as i32) - 1.0) / (q - 1.0)
        }
    };
    // the sum grows with q: bisect ln q between bounds that bracket r
    let (mut lo, mut hi) = (-60.0f64, (r.ln() / (n as f64 - 1.0)).max(0.0) + 1e-9);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if sum(mid.exp()) < r {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    (0.5 * (lo + hi)).exp()
}

/// Node parameters of `n` cells with a first cell of `d0` and a last cell
/// of `d1` (fractions of the edge's length).
pub fn both(n: u32, d0: f64, d1: f64) -> Result<Vec<f64>, SizingError> {
    for d in [d0, d1] {
        if !(d.is_finite() && d > 0.0) {
            return Err(SizingError::NotPositive(d));
        }
    }
    let nn = n as usize;
    if n <= 1 {
        return Ok((0..=nn).map(|i| i as f64).collect());
    }
    if d0 + d1 >= 1.0 + 1e-12 || (n == 2 && (d0 + d1 - 1.0).abs() > 1e-9) {
        return Err(if d0 + d1 >= 1.0 {
            SizingError::TooLarge {
                sizes: d0 + d1,
                length: 1.0,
                cells: n,
            }
        } else {
            SizingError::Unreachable { cells: n }
        });
    }
    if n == 2 {
        return Ok(vec![0.0, d0, 1.0]);
    }
    let xi = |i: usize| i as f64 / n as f64;
    let residual = |s0: f64, s1: f64| {
        let a = vinokur(xi(1), s0, s1);
        let b = 1.0 - vinokur(xi(nn - 1), s0, s1);
        ((a / d0).ln(), (b / d1).ln())
    };
    // Newton on the end slopes (in logs) so that the end cells come out right
    let (mut l0, mut l1) = ((d0 * n as f64).ln(), (d1 * n as f64).ln());
    let mut converged = false;
    for _ in 0..60 {
        let (f0, f1) = residual(l0.exp(), l1.exp());
        if !(f0.is_finite() && f1.is_finite()) {
            break;
        }
        if f0.abs().max(f1.abs()) < 1e-13 {
            converged = true;
            break;
        }
        let e = 1e-7;
        let (a0, a1) = residual((l0 + e).exp(), l1.exp());
        let (b0, b1) = residual(l0.exp(), (l1 + e).exp());
        let (j00, j10, j01, j11) = ((a0 - f0) / e, (a1 - f1) / e, (b0 - f0) / e, (b1 - f1) / e);
        let det = j00 * j11 - j01 * j10;
        if det.abs() < 1e-300 {
            break;
        }
        let mut d_0 = (f0 * j11 - f1 * j01) / det;
        let mut d_1 = (j00 * f1 - j10 * f0) / det;
        // damp long steps: the map is steep where the slopes are extreme
        let step = d_0.abs().max(d_1.abs());
        if step > 2.0 {
            d_0 *= 2.0 / step;
            d_1 *= 2.0 / step;
        }
        l0 -= d_0;
        l1 -= d_1;
    }
    if !converged {
        return Err(SizingError::Unreachable { cells: n });
    }
    let (s0, s1) = (l0.exp(), l1.exp());
    let mut t: Vec<f64> = (0..=nn).map(|i| vinokur(xi(i), s0, s1)).collect();
    t[0] = 0.0;
    t[nn] = 1.0;
    if !t.windows(2).all(|w| w[1] > w[0]) {
        return Err(SizingError::Unreachable { cells: n });
    }
    Ok(t)
}

/// Vinokur's two-sided stretching: s(0) = 0, s(1) = 1, ds/dξ = `s0` at 0
/// and `s1` at 1. A symmetric tanh (or tan, when the slopes' geometric mean
/// exceeds 1) stretching u with u'(0) = u'(1) = √(s0 s1), then
/// s = u / (A + (1 − A) u) with A = √(s1 / s0) to make the ends unequal.
fn vinokur(xi: f64, s0: f64, s1: f64) -> f64 {
    let a = (s1 / s0).sqrt();
    let b = (s0 * s1).sqrt();
    let u = if (b - 1.0).abs() < 1e-12 {
        xi
    } else if b < 1.0 {
        // sinh(δ)/δ = 1/b
        let d = solve_increasing(|d| d.sinh() / d, 1.0 / b);
        0.5 * (1.0 + (d * (xi - 0.5)).tanh() / (0.5 * d).tanh())
    } else {
        // sin(δ)/δ = 1/b, δ in (0, π)
        let d = solve_decreasing_sinc(1.0 / b);
        0.5 * (1.0 + (d * (xi - 0.5)).tan() / (0.5 * d).tan())
    };
    u / (a + (1.0 - a) * u)
}

/// δ > 0 with f(δ) = y for an increasing f with f(0+) = 1 < y.
fn solve_increasing(f: impl Fn(f64) -> f64, y: f64) -> f64 {
    let mut hi = 1.0;
    while f(hi) < y && hi < 700.0 {
        hi *= 2.0;
    }
    let mut lo = 0.0;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= 0.0 || f(mid) < y {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// δ in (0, π) with sin(δ)/δ = y, 0 < y < 1.
fn solve_decreasing_sinc(y: f64) -> f64 {
    let (mut lo, mut hi) = (0.0f64, std::f64::consts::PI);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid.sin() / mid > y {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_cell_and_the_growth_are_as_asked() {
        let t = first(20, 0.01).unwrap();
        assert!((t[1] - 0.01).abs() < 1e-14);
        let q = (t[2] - t[1]) / t[1];
        for w in t.windows(3) {
            assert!(((w[2] - w[1]) / (w[1] - w[0]) - q).abs() < 1e-9);
        }
        assert_eq!(t[20], 1.0);
        // a first cell larger than uniform gives shrinking cells
        let t = first(4, 0.4).unwrap();
        assert!((t[1] - 0.4).abs() < 1e-14 && t[4] == 1.0);
        assert!(first(5, 1.2).is_err());
    }

    #[test]
    fn both_end_cells_are_met() {
        for (n, d0, d1) in [
            (30, 0.001, 0.001),
            (30, 0.001, 0.1),
            (12, 0.2, 0.02),
            (50, 1e-5, 0.05),
            (10, 0.1, 0.1),
            (10, 0.12, 0.11),
        ] {
            let t = both(n, d0, d1).unwrap();
            let m = n as usize;
            assert!(
                (t[1] - d0).abs() < 1e-11 * d0.max(1e-3),
                "{n} {d0} {d1}: {}",
                t[1]
            );
            assert!(
                ((1.0 - t[m - 1]) - d1).abs() < 1e-11 * d1.max(1e-3),
                "{n} {d0} {d1}"
            );
            assert!(t.windows(2).all(|w| w[1] > w[0]));
        }
        assert!(both(10, 0.6, 0.5).is_err());
    }
}
