//! Numbers and points as the language shows them (`print`, messages,
//! snapshots): whole numbers without a fraction, others to nine decimals,
//! tiny and huge ones in scientific notation.

use glam::DVec2;

/// Formats a number: integers without a fraction, others to 9 decimals.
pub fn fmt_num(x: f64) -> String {
    if x.is_finite() && x.fract() == 0.0 && x.abs() < 1e15 {
        return format!("{}", x as i64);
    }
    // very small or very large: scientific, so that 1e-320 is not "0"
    if x.is_finite() && x != 0.0 && (x.abs() < 1e-6 || x.abs() >= 1e15) {
        // the shortest form that reads back as x (a subnormal 1e-320 is
        // 9.99988867e-321 to nine digits)
        let short = format!("{x:e}");
        if short.len() <= 16 {
            return short;
        }
        let s = format!("{x:.8e}");
        let (mantissa, exponent) = s.split_once('e').unwrap_or((&s, "0"));
        let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
        return format!("{mantissa}e{exponent}");
    }
    // nine significant digits below 0.001 too (a first-cell height of
    // 2.35287986e-5 is not 0.000023529)
    let decimals = if x.abs() < 1e-3 && x != 0.0 {
        (8 - x.abs().log10().floor() as i32).clamp(9, 15) as usize
    } else {
        9
    };
    let s = format!("{x:.decimals$}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}

pub fn fmt_point(p: DVec2) -> String {
    format!("({}, {})", fmt_num(p.x), fmt_num(p.y))
}

/// A count with thousands separators: `1,002,001`.
pub fn thousands(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::with_capacity(digits.len() + digits.len() / 3);
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// `1 block`, `30 blocks`: a count with its noun (`plural` for every
/// count but 1).
pub fn count(n: usize, singular: &str, plural: &str) -> String {
    format!("{n} {}", if n == 1 { singular } else { plural })
}

#[cfg(test)]
mod thousands_tests {
    #[test]
    fn groups_of_three() {
        assert_eq!(super::thousands(0), "0");
        assert_eq!(super::thousands(999), "999");
        assert_eq!(super::thousands(1000), "1,000");
        assert_eq!(super::thousands(1_002_001), "1,002,001");
    }
}
