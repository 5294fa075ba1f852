//! A template's relations between external numbers, in words, with the values where they fail.

use super::*;

/// The paper's relations for a template, with the values where they fail.
pub fn relation_failures(def: &TemplateDef, t: &[i64]) -> Vec<String> {
    let mut out = vec![];
    if def.name == "midpoint" {
        midpoint_relations(t, &mut out);
        return out;
    }
    if t.len() != 4 {
        return out;
    }
    match def.name {
        "pair" | "refine3" | "refine2" | "quadtree" => pair_relations(def, t, &mut out),
        "pair_apart" => pair_apart_relations(t, &mut out),
        _ => {}
    }
    out
}

/// `midpoint(k)`: N_r = n_(r-1) + n_(r+1), so the edge sums count every
/// radial twice (parity), and for k = 4m the alternating sums vanish.
fn midpoint_relations(t: &[i64], out: &mut Vec<String>) {
    // N_r = n_(r-1) + n_(r+1): the edge sums count every radial twice
    let k = t.len();
    if k % 2 == 1 {
        let sum: i64 = t.iter().sum();
        if sum % 2 != 0 {
            out.push(format!(
                "the sum of all external numbers must be even, but it is {sum}"
            ));
        }
    } else {
        let even: i64 = t.iter().step_by(2).sum();
        let odd: i64 = t.iter().skip(1).step_by(2).sum();
        if even % 2 != 0 {
            out.push(format!(
                "N0 + N2 + … (every other edge) must be even, but it is {even}"
            ));
        }
        if odd % 2 != 0 {
            out.push(format!(
                "N1 + N3 + … (every other edge) must be even, but it is {odd}"
            ));
        }
        // k = 4m: the alternating sums telescope to zero
        // (N0 − N2 + N4 − … = (n_(k−1) + n1) − (n1 + n3) + … = 0)
        if k.is_multiple_of(4) {
            for start in [0, 1] {
                let alt: i64 = t
                    .iter()
                    .skip(start)
                    .step_by(2)
                    .enumerate()
                    .map(|(i, &x)| if i % 2 == 0 { x } else { -x })
                    .sum();
                if alt != 0 {
                    let names: Vec<String> = (start..k)
                        .step_by(2)
                        .enumerate()
                        .map(|(i, r)| {
                            format!(
                                "{}N{r}",
                                if i == 0 {
                                    ""
                                } else if i % 2 == 0 {
                                    " + "
                                } else {
                                    " − "
                                }
                            )
                        })
                        .collect();
                    out.push(format!(
                        "{} must be 0 for a {k}-sided block, but it is {alt}",
                        names.concat()
                    ));
                }
            }
        }
    }
}

/// `pair` and the templates built like it (fixed entries as values).
fn pair_relations(def: &TemplateDef, t: &[i64], out: &mut Vec<String>) {
    let (a, b, c, d) = (t[0], t[1], t[2], t[3]);
    if a - c != d - b {
        out.push(format!(
            "N0 − N2 must equal N3 − N1, but N0 − N2 = {a} − {c} = {} and N3 − N1 = {d} − {b} = {}",
            a - c,
            d - b
        ));
    }
    let fixed = |i: usize| def.fixed.iter().any(|(j, _)| *j == i);
    let fixed_value = |i: usize| {
        def.fixed
            .iter()
            .find(|(j, _)| *j == i)
            .map_or(0, |(_, v)| i64::from(*v))
    };
    // a sum of two fixed numbers is a value, not a bound
    for (what, value, terms) in [
        ("N0 − N2 = n2 + n3", a - c, [2, 3]),
        ("N1 = n1 + n5", b, [1, 5]),
        ("N2 = n0 + n4", c, [0, 4]),
    ] {
        if terms.iter().all(|&i| fixed(i)) {
            let want = fixed_value(terms[0]) + fixed_value(terms[1]);
            if value != want {
                out.push(format!(
                    "{what} is {want} in {}, but it is {value}",
                    def.name
                ));
            }
        }
    }
    let need_gap = (!fixed(2) as i64) + (!fixed(3) as i64);
    if a - c < need_gap {
        out.push(format!(
            "N0 − N2 = n2 + n3 must be at least {need_gap}, but it is {}",
            a - c
        ));
    }
    let need1 = (!fixed(1) as i64) + (!fixed(5) as i64);
    if b < need1 {
        out.push(format!(
            "N1 = n1 + n5 must be at least {need1}, but it is {b}"
        ));
    }
    let need2 = (!fixed(0) as i64) + (!fixed(4) as i64);
    if c < need2 {
        out.push(format!(
            "N2 = n0 + n4 must be at least {need2}, but it is {c}"
        ));
    }
}

/// `pair_apart`: n1, n2 and n4 + n5 as half-sums of the external numbers.
fn pair_apart_relations(t: &[i64], out: &mut Vec<String>) {
    let (a, b, c, d) = (t[0], t[1], t[2], t[3]);
    let sum = a + b + c + d;
    if sum % 2 != 0 {
        out.push(format!("N0 + N1 + N2 + N3 must be even, but it is {sum}"));
    }
    let n2 = a - b - c + d;
    let n1 = a + b - c - d;
    let n45 = -a + b + c + d;
    if n2 < 2 {
        out.push(format!(
            "n2 = (N0 − N1 − N2 + N3)/2 must be ≥ 1, but N0 − N1 − N2 + N3 = {n2}"
        ));
    }
    if n1 < 2 {
        out.push(format!(
            "n1 = (N0 + N1 − N2 − N3)/2 must be ≥ 1, but N0 + N1 − N2 − N3 = {n1}"
        ));
    }
    if n45 < 4 {
        out.push(format!(
            "n4 + n5 = (−N0 + N1 + N2 + N3)/2 must be ≥ 2, but −N0 + N1 + N2 + N3 = {n45}"
        ));
    }
    if c < 2 {
        out.push(format!("N2 = n0 + n3 must be at least 2, but it is {c}"));
    }
}
