//! Internal division numbers: enumeration of every feasible internal vector
//! of a template for given external numbers, and the nearest feasible
//! external numbers when there is none.
//!
//! The external relations are sums of internal numbers (N_k = Σ n_i). The
//! search assigns internal numbers in order and propagates: an edge with one
//! unassigned number forces it, and two edges whose unassigned sets are
//! equal must have equal remainders. For the paper's templates this makes
//! an infeasible case cost O(N²) steps at most, a feasible one O(#variants).

use crate::template::{Orientation, TemplateDef};

/// What the user asked of one block edge's division number: a soft target
/// count and hard bounds (`edge B[k] count n / >= n / <= n`), for the
/// interval assignment of 2D and 3D networks.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EdgeLimit {
    pub count: Option<f64>,
    pub min: Option<u32>,
    pub max: Option<u32>,
}

/// Lower bound for every free internal number (1 for "all ≥ 1"; 0 also
/// admits the zero-division variants).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Bounds {
    pub min: u32,
}

/// Calls `visit` with every feasible full internal vector (template
/// labelling) for the template-order external numbers `ext`. `visit`
/// returns false to stop early.
pub fn enumerate(
    def: &TemplateDef,
    ext: &[u32],
    bounds: Bounds,
    visit: &mut dyn FnMut(&[u32]) -> bool,
) {
    let np = def.params.len();
    let mut n = vec![0u32; np];
    let mut set = vec![false; np];
    for &(i, v) in def.fixed {
        n[i] = v;
        set[i] = true;
    }
    let edges: Vec<Vec<usize>> = def.external.iter().map(|t| t.to_vec()).collect();
    let mut go = true;
    dfs(&edges, ext, bounds.min, &mut n, &mut set, visit, &mut go);
}

fn dfs(
    edges: &[Vec<usize>],
    ext: &[u32],
    min: u32,
    n: &mut Vec<u32>,
    set: &mut Vec<bool>,
    visit: &mut dyn FnMut(&[u32]) -> bool,
    go: &mut bool,
) {
    if !*go {
        return;
    }
    // propagate forced values; remember what we set to undo it
    let mut forced: Vec<usize> = Vec::new();
    let ok = loop {
        let mut changed = false;
        let mut bad = false;
        let ne = edges.len();
        let mut rem: Vec<i64> = vec![0; ne];
        let mut unassigned: Vec<Vec<usize>> = vec![Vec::new(); ne];
        for (k, e) in edges.iter().enumerate() {
            let assigned: i64 = e.iter().filter(|&&i| set[i]).map(|&i| n[i] as i64).sum();
            rem[k] = ext[k] as i64 - assigned;
            unassigned[k] = e.iter().copied().filter(|&i| !set[i]).collect();
            let need = unassigned[k].len() as i64 * min as i64;
            if rem[k] < need {
                bad = true;
            }
        }
        if bad {
            break false;
        }
        for a in 0..ne {
            for b in a + 1..ne {
                if !unassigned[a].is_empty() && unassigned[a] == unassigned[b] && rem[a] != rem[b] {
                    bad = true;
                }
            }
            if unassigned[a].is_empty() && rem[a] != 0 {
                bad = true;
            }
        }
        if bad {
            break false;
        }
        for k in 0..ne {
            if unassigned[k].len() == 1 {
                let i = unassigned[k][0];
                if !set[i] {
                    n[i] = rem[k] as u32;
                    set[i] = true;
                    forced.push(i);
                    changed = true;
                }
            }
        }
        if !changed {
            break true;
        }
    };
    if ok {
        match (0..n.len()).find(|&i| !set[i]) {
            None => {
                if !visit(n) {
                    *go = false;
                }
            }
            Some(i) => {
                let upper = edges
                    .iter()
                    .enumerate()
                    .filter(|(_, e)| e.contains(&i))
                    .map(|(k, e)| {
                        let assigned: i64 =
                            e.iter().filter(|&&j| set[j]).map(|&j| n[j] as i64).sum();
                        let others = e.iter().filter(|&&j| !set[j] && j != i).count() as i64;
                        ext[k] as i64 - assigned - others * min as i64
                    })
                    .min()
                    .unwrap_or(min as i64);
                let mut v = min as i64;
                while v <= upper && *go {
                    n[i] = v as u32;
                    set[i] = true;
                    dfs(edges, ext, min, n, set, visit, go);
                    set[i] = false;
                    v += 1;
                }
            }
        }
    }
    for i in forced {
        set[i] = false;
    }
}

/// Whether some internal vector fits.
pub fn feasible(def: &TemplateDef, ext: &[u32], bounds: Bounds) -> bool {
    let mut found = false;
    enumerate(def, ext, bounds, &mut |_| {
        found = true;
        false
    });
    found
}

/// All feasible vectors (template labelling).
pub fn all_variants(def: &TemplateDef, ext: &[u32], bounds: Bounds) -> Vec<Vec<u32>> {
    let mut out = Vec::new();
    enumerate(def, ext, bounds, &mut |n| {
        out.push(n.to_vec());
        true
    });
    out
}

/// The feasible block-order external numbers nearest to `block_ext` (in
/// total absolute change), for one template and orientation; all at the
/// smallest distance found, up to `max_change`.
pub fn nearest_feasible(
    def: &TemplateDef,
    orient: Orientation,
    block_ext: &[u32],
    bounds: Bounds,
    max_change: u32,
) -> Option<(u32, Vec<Vec<u32>>)> {
    if block_ext.len() != 4 {
        return None;
    }
    for dist in 1..=max_change as i64 {
        let mut found = Vec::new();
        let r = dist;
        for d0 in -r..=r {
            for d1 in -(r - d0.abs())..=(r - d0.abs()) {
                let rest = r - d0.abs() - d1.abs();
                for d2 in -rest..=rest {
                    let left = rest - d2.abs();
                    let d3s: Vec<i64> = if left == 0 {
                        vec![0]
                    } else {
                        vec![-left, left]
                    };
                    for d3 in d3s {
                        let cand = [
                            block_ext[0] as i64 + d0,
                            block_ext[1] as i64 + d1,
                            block_ext[2] as i64 + d2,
                            block_ext[3] as i64 + d3,
                        ];
                        if cand.iter().any(|&c| c < 1) {
                            continue;
                        }
                        let cand: Vec<u32> = cand.iter().map(|&c| c as u32).collect();
                        if feasible(def, &orient.from_block(&cand), bounds) {
                            found.push(cand);
                        }
                    }
                }
            }
        }
        if !found.is_empty() {
            found.sort();
            found.dedup();
            return Some((dist as u32, found));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::template::{PAIR, PAIR_APART};

    #[test]
    fn pair_family_for_paper_numbers() {
        // N = [12, 6, 7, 11]: n0 in 1..=6, n1 in 1..=5, n2 in 1..=4
        let v = all_variants(&PAIR, &[12, 6, 7, 11], Bounds { min: 1 });
        assert_eq!(v.len(), 6 * 5 * 4);
        assert!(v.contains(&vec![4, 3, 1, 4, 3, 3]));
        for n in &v {
            assert_eq!(PAIR.external_numbers(n), [12, 6, 7, 11]);
        }
    }

    #[test]
    fn pair_infeasible_when_differences_disagree() {
        assert!(!feasible(&PAIR, &[12, 6, 7, 12], Bounds { min: 1 }));
        let (d, near) = nearest_feasible(
            &PAIR,
            Orientation::default(),
            &[12, 6, 7, 12],
            Bounds { min: 1 },
            4,
        )
        .unwrap();
        assert_eq!(d, 1);
        assert!(near.contains(&vec![12, 6, 7, 11]));
        assert!(near.contains(&vec![13, 6, 7, 12]));
    }

    #[test]
    fn pair_apart_parity() {
        assert!(!feasible(&PAIR_APART, &[12, 8, 7, 10], Bounds { min: 1 }));
        assert!(feasible(&PAIR_APART, &[12, 8, 7, 11], Bounds { min: 1 }));
    }
}
