//! Multi-section grading (blockMesh's meaning), as node parameters in 0..1.
//!
//! A grading is a list of sections `(length fraction, cell fraction,
//! expansion ratio)`; a plain ratio r is the one section `(1 1 r)`. The
//! rule (OpenFOAM's `lineDivide`, docs/import.md): both fractions are
//! normalised to sum 1; section i gets `round(cellFraction_i · n)` cells
//! (rounded half up), and the section with the largest cell fraction (the
//! first of equals) takes up the difference so that the sections sum to n;
//! inside a section the cells grow geometrically with factor
//! `r^(1/(cells-1))` (uniform when r = 1), spanning its length fraction.
//! With fewer cells than sections the edge is uniform.

/// One section: length fraction, cell fraction, expansion ratio.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    pub length: f64,
    pub cells: f64,
    pub ratio: f64,
}

/// The sections normalised (fractions sum to 1).
pub fn normalise(sections: &[Section]) -> Vec<Section> {
    let sl: f64 = sections.iter().map(|s| s.length).sum();
    let sc: f64 = sections.iter().map(|s| s.cells).sum();
    sections
        .iter()
        .map(|s| Section {
            length: s.length / sl,
            cells: s.cells / sc,
            ratio: s.ratio,
        })
        .collect()
}

/// The same grading seen from the other end of the edge.
pub fn reversed(sections: &[Section]) -> Vec<Section> {
    sections
        .iter()
        .rev()
        .map(|s| Section {
            ratio: 1.0 / s.ratio,
            ..*s
        })
        .collect()
}

/// The n + 1 node parameters blockMesh puts on an edge of n cells graded
/// by `sections` (already normalised).
pub fn parameters(sections: &[Section], n: usize) -> Vec<f64> {
    let mut x = vec![0.0; n + 1];
    if n == 0 {
        return x;
    }
    x[n] = 1.0;
    if n < sections.len() || sections.is_empty() {
        for (i, xi) in x.iter_mut().enumerate().take(n).skip(1) {
            *xi = i as f64 / n as f64;
        }
        return x;
    }
    let mut counts: Vec<i64> = sections
        .iter()
        .map(|s| (s.cells * n as f64 + 0.5).floor() as i64)
        .collect();
    let mut largest = 0;
    for (i, s) in sections.iter().enumerate() {
        if s.cells > sections[largest].cells {
            largest = i;
        }
    }
    let sum: i64 = counts.iter().sum();
    counts[largest] += n as i64 - sum;
    let mut start = 0.0;
    let mut first = 1usize;
    for (s, &c) in sections.iter().zip(&counts) {
        if c <= 0 {
            continue;
        }
        let c = c as usize;
        let end = (first + c).min(n + 1);
        if s.ratio == 1.0 {
            for (k, xi) in x[first..end].iter_mut().enumerate() {
                *xi = start + s.length * (k + 1) as f64 / c as f64;
            }
        } else {
            let g = if c > 1 {
                s.ratio.powf(1.0 / (c - 1) as f64)
            } else {
                0.0
            };
            for (k, xi) in x[first..end].iter_mut().enumerate() {
                *xi = start + s.length * (1.0 - g.powi((k + 1) as i32)) / (1.0 - g.powi(c as i32));
            }
        }
        start = x[end - 1];
        first = end;
    }
    // the ends exactly (the sum of the sections may round off)
    x[0] = 0.0;
    x[n] = 1.0;
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sec(length: f64, cells: f64, ratio: f64) -> Section {
        Section {
            length,
            cells,
            ratio,
        }
    }

    #[test]
    fn one_ratio_is_geometric() {
        let x = parameters(&[sec(1.0, 1.0, 4.0)], 3);
        // cells 1, 2, 4 (ratio 4 over 2 steps): 1/7, 3/7, 1
        assert!((x[1] - 1.0 / 7.0).abs() < 1e-15);
        assert!((x[2] - 3.0 / 7.0).abs() < 1e-15);
        assert_eq!(x[3], 1.0);
        assert_eq!(
            parameters(&[sec(1.0, 1.0, 1.0)], 4),
            vec![0.0, 0.25, 0.5, 0.75, 1.0]
        );
    }

    #[test]
    fn sections_round_and_the_largest_takes_the_rest() {
        // the user guide's example: 20 %, 60 %, 20 % of the length with
        // 30 %, 40 %, 30 % of 10 cells: 3 + 4 + 3
        let s = normalise(&[sec(0.2, 0.3, 4.0), sec(0.6, 0.4, 1.0), sec(0.2, 0.3, 0.25)]);
        let x = parameters(&s, 10);
        assert_eq!(x.len(), 11);
        assert!((x[3] - 0.2).abs() < 1e-15);
        assert!((x[7] - 0.8).abs() < 1e-15);
        assert!((x[4] - 0.35).abs() < 1e-15);
        // 7 cells: 0.3·7 + 0.5 → 2, 2.8 + 0.5 → 3, 2: sums to 7 already
        let x = parameters(&s, 7);
        assert!((x[2] - 0.2).abs() < 1e-15 && (x[5] - 0.8).abs() < 1e-15);
        // 6 cells: 2 + 2 + 2 = 6 … 9 cells: 3 + 4 + 3 = 10 → middle 3
        let x = parameters(&s, 9);
        assert!((x[3] - 0.2).abs() < 1e-15 && (x[6] - 0.8).abs() < 1e-15);
        // fewer cells than sections: uniform
        assert_eq!(parameters(&s, 2), vec![0.0, 0.5, 1.0]);
    }

    #[test]
    fn reversal_mirrors_the_nodes() {
        let s = normalise(&[sec(2.0, 4.0, 1.0), sec(1.0, 3.0, 0.3)]);
        let a = parameters(&s, 12);
        let b = parameters(&reversed(&s), 12);
        for (x, y) in a.iter().zip(b.iter().rev()) {
            assert!((x - (1.0 - y)).abs() < 1e-14, "{x} {y}");
        }
    }
}
