//! Interval assignment (src/intervals.rs): optimality, infeasibility
//! explanations, determinism.

use blkmesh::intervals::{
    is_feasible, objective, solve, Conflict, Constraint, Problem, Relation, SolveError, Var,
};

fn eq(tag: usize, terms: &[(usize, i64)], rhs: i64) -> Constraint {
    Constraint {
        tag,
        terms: terms.to_vec(),
        relation: Relation::Eq,
        rhs,
    }
}

fn rel(tag: usize, terms: &[(usize, i64)], relation: Relation, rhs: i64) -> Constraint {
    Constraint {
        tag,
        terms: terms.to_vec(),
        relation,
        rhs,
    }
}

/// Chords N0..N3 are vars 0..3 (min 1), the template numbers n0..n5 are
/// vars 4..9 (min `nmin`); one tagged equality `N_k = Σ n_i` per side
/// (tags `tag0 + k`).
fn template(p: &mut Problem, chords: [usize; 4], external: &[&[usize]], nmin: i64, tag0: usize) {
    let base = p.vars.len();
    for i in 0..6 {
        p.vars.push(Var::new(format!("n{i}"), nmin));
    }
    for (k, side) in external.iter().enumerate() {
        let mut terms = vec![(chords[k], 1)];
        terms.extend(side.iter().map(|&i| (base + i, -1)));
        p.constraints.push(eq(tag0 + k, &terms, 0));
    }
}

const PAIR: &[&[usize]] = &[&[0, 2, 3, 4], &[1, 5], &[0, 4], &[1, 2, 3, 5]];
const PAIR_APART: &[&[usize]] = &[&[0, 1, 2, 3], &[5, 1, 4], &[3, 0], &[4, 2, 5]];

fn chords(goals: &[f64]) -> Problem {
    Problem {
        vars: goals
            .iter()
            .enumerate()
            .map(|(i, &g)| Var::new(format!("N{i}"), 1).goal(g))
            .collect(),
        constraints: vec![],
    }
}

/// Irreducibility by the definition: the conflict set alone is infeasible,
/// and dropping any member makes it feasible.
fn check_irreducible(p: &Problem, conflict: &[Conflict]) {
    let restrict = |drop: Option<Conflict>| -> Problem {
        let keep = |m: Conflict| conflict.contains(&m) && Some(m) != drop;
        let mut q = p.clone();
        for (i, v) in q.vars.iter_mut().enumerate() {
            if !keep(Conflict::Min(i)) {
                v.min = -1_000_000;
            }
            if !keep(Conflict::Max(i)) {
                v.max = None;
            }
            v.goal = None;
        }
        q.constraints.retain(|c| keep(Conflict::Constraint(c.tag)));
        q
    };
    assert!(
        matches!(solve(&restrict(None)), Err(SolveError::Infeasible { .. })),
        "conflict {conflict:?} alone is feasible"
    );
    for &m in conflict {
        let q = restrict(Some(m));
        assert!(
            solve(&q).is_ok(),
            "conflict {conflict:?} without {m:?} is still infeasible"
        );
    }
}

#[test]
fn single_chord_rounds_to_nearest() {
    let p = chords(&[10.4]);
    let s = solve(&p).unwrap();
    assert_eq!(s.values, vec![10]);
    assert!((s.objective - 0.4 / 10.4).abs() < 1e-12);
    let s = solve(&chords(&[10.6])).unwrap();
    assert_eq!(s.values, vec![11]);
}

#[test]
fn exact_tie_prefers_smaller_total() {
    let s = solve(&chords(&[10.5, 3.5])).unwrap();
    assert_eq!(s.values, vec![10, 3]);
}

#[test]
fn bounds_are_hard() {
    let mut p = chords(&[0.3, 50.0]);
    p.vars[1].max = Some(20);
    let s = solve(&p).unwrap();
    assert_eq!(s.values, vec![1, 20]);
}

/// Brute force over a box: the minimal deviation of feasible vectors.
fn brute_force(p: &Problem, hi: i64) -> f64 {
    let mut x: Vec<i64> = p.vars.iter().map(|v| v.min).collect();
    let mut best = f64::INFINITY;
    'outer: loop {
        if is_feasible(p, &x) {
            best = best.min(objective(p, &x));
        }
        for (xi, v) in x.iter_mut().zip(&p.vars) {
            if *xi < hi {
                *xi += 1;
                continue 'outer;
            }
            *xi = v.min;
        }
        break;
    }
    best
}

#[test]
fn pair_template_is_optimal() {
    let mut p = chords(&[12.3, 6.2, 7.4, 11.1]);
    template(&mut p, [0, 1, 2, 3], PAIR, 1, 0);
    let s = solve(&p).unwrap();
    assert!(is_feasible(&p, &s.values), "{:?}", s.values);
    let n = &s.values;
    assert_eq!(n[0] - n[2], n[3] - n[1]);
    // Brute force over the chords only: the chords are feasible iff
    // N0 − N2 = N3 − N1 = n2 + n3 with n2, n3 ≥ 1, N2 ≥ 2, N1 ≥ 2.
    let mut best = f64::INFINITY;
    let goals = [12.3, 6.2, 7.4, 11.1];
    for a in 1..30i64 {
        for b in 1..30i64 {
            for c in 1..30i64 {
                for d in 1..30i64 {
                    if a - c == d - b && a - c >= 2 && c >= 2 && b >= 2 {
                        let dev: f64 = [a, b, c, d]
                            .iter()
                            .zip(goals)
                            .map(|(&x, g)| (x as f64 - g).abs() / g)
                            .sum();
                        best = best.min(dev);
                    }
                }
            }
        }
    }
    assert!(
        (s.objective - best).abs() < 1e-9,
        "{} vs {best}",
        s.objective
    );
}

#[test]
fn small_problem_matches_brute_force() {
    // Three chords with a ≤ and a ≥ relation and a 2x coupling.
    let mut p = chords(&[4.4, 7.7, 2.6]);
    p.constraints
        .push(rel(0, &[(0, 1), (1, 1)], Relation::Le, 11));
    p.constraints
        .push(rel(1, &[(2, 2), (0, -1)], Relation::Ge, 1));
    p.constraints
        .push(rel(2, &[(1, 1), (2, -3)], Relation::Le, 0));
    let s = solve(&p).unwrap();
    assert!(is_feasible(&p, &s.values));
    let best = brute_force(&p, 15);
    assert!(
        (s.objective - best).abs() < 1e-9,
        "{:?} {} vs {best}",
        s.values,
        s.objective
    );
}

#[test]
fn le_and_ge_constraints() {
    let mut p = chords(&[10.0, 10.0]);
    // N0 + N1 ≤ 15, N0 ≥ N1 + 3
    p.constraints
        .push(rel(7, &[(0, 1), (1, 1)], Relation::Le, 15));
    p.constraints
        .push(rel(8, &[(0, 1), (1, -1)], Relation::Ge, 3));
    let s = solve(&p).unwrap();
    assert!(is_feasible(&p, &s.values));
    assert_eq!(s.values[0] + s.values[1], 15);
    assert!(s.values[0] - s.values[1] >= 3);
    assert!((s.objective - 0.5).abs() < 1e-9);
    // Contradicting pair.
    p.constraints.push(rel(9, &[(0, 1)], Relation::Le, 2));
    match solve(&p) {
        Err(SolveError::Infeasible { conflict, minimal }) => {
            assert!(minimal);
            check_irreducible(&p, &conflict);
            assert!(conflict.contains(&Conflict::Constraint(9)), "{conflict:?}");
        }
        r => panic!("{r:?}"),
    }
}

#[test]
fn fixed_values_contradicting_template() {
    let mut p = chords(&[12.0, 6.0, 7.0, 12.0]);
    template(&mut p, [0, 1, 2, 3], PAIR, 1, 0);
    // divisions fix every chord: N = [12, 6, 7, 12] (N0 − N2 = 5 ≠ 6 = N3 − N1)
    for (k, v) in [12, 6, 7, 12].into_iter().enumerate() {
        p.constraints.push(eq(100 + k, &[(k, 1)], v));
    }
    match solve(&p) {
        Err(SolveError::Infeasible { conflict, minimal }) => {
            assert!(minimal);
            check_irreducible(&p, &conflict);
            for tag in 0..4 {
                assert!(
                    conflict.contains(&Conflict::Constraint(tag)),
                    "{conflict:?}"
                );
            }
            for tag in 100..104 {
                assert!(
                    conflict.contains(&Conflict::Constraint(tag)),
                    "{conflict:?}"
                );
            }
        }
        r => panic!("{r:?}"),
    }
    // With N3 = 11 (N3 − N1 = 5 = N0 − N2) it is feasible.
    p.constraints[7].rhs = 11;
    let s = solve(&p).unwrap();
    assert!(is_feasible(&p, &s.values));
    assert_eq!(&s.values[..4], &[12, 6, 7, 11]);
}

#[test]
fn parity_infeasibility() {
    // pair_apart: N0 + N1 + N2 + N3 = 2 Σ n_i is even.
    let mut p = chords(&[9.0, 7.0, 4.0, 7.0]);
    template(&mut p, [0, 1, 2, 3], PAIR_APART, 0, 0);
    for (k, v) in [9, 7, 4, 7].into_iter().enumerate() {
        p.constraints.push(eq(10 + k, &[(k, 1)], v));
    }
    // The LP relaxation is feasible; only integers fail.
    match solve(&p) {
        Err(SolveError::Infeasible { conflict, minimal }) => {
            assert!(minimal);
            check_irreducible(&p, &conflict);
            for tag in [0, 1, 2, 3, 10, 11, 12, 13] {
                assert!(
                    conflict.contains(&Conflict::Constraint(tag)),
                    "{conflict:?}"
                );
            }
        }
        r => panic!("{r:?}"),
    }
    // Free chord N3 → it takes an even-sum value nearest 7.
    p.constraints.pop();
    let s = solve(&p).unwrap();
    assert!(is_feasible(&p, &s.values));
    assert_eq!(
        (s.values[0] + s.values[1] + s.values[2] + s.values[3]) % 2,
        0
    );
    assert!(s.values[3] == 6 || s.values[3] == 8);
}

#[test]
fn bound_conflict_names_min() {
    // N0 = n0 + n1 with n_i ≥ 1, but divisions fix N0 = 1.
    let mut p = chords(&[1.0]);
    p.vars.push(Var::new("n0", 1));
    p.vars.push(Var::new("n1", 1));
    p.constraints.push(eq(0, &[(0, 1), (1, -1), (2, -1)], 0));
    p.constraints.push(eq(1, &[(0, 1)], 1));
    match solve(&p) {
        Err(SolveError::Infeasible { conflict, .. }) => {
            check_irreducible(&p, &conflict);
            assert_eq!(
                conflict,
                vec![
                    Conflict::Constraint(0),
                    Conflict::Constraint(1),
                    Conflict::Min(1),
                    Conflict::Min(2)
                ]
            );
        }
        r => panic!("{r:?}"),
    }
}

fn network(ntemplates: usize, nchords: usize) -> Problem {
    // Chords with goals; each template ties four chords chosen by a fixed
    // pseudo-random walk. Most combinations are feasible.
    let mut p = Problem::default();
    for i in 0..nchords {
        p.vars
            .push(Var::new(format!("N{i}"), 1).goal(8.0 + (i * 37 % 23) as f64 * 0.37));
    }
    let mut seed = 12345u64;
    let mut next = |m: usize| {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 33) as usize % m
    };
    for t in 0..ntemplates {
        let c = [next(nchords), next(nchords), next(nchords), next(nchords)];
        if c[0] == c[2]
            || c[1] == c[3]
            || c.iter().collect::<std::collections::BTreeSet<_>>().len() < 4
        {
            continue;
        }
        template(&mut p, c, PAIR, 0, 4 * t);
    }
    p
}

#[test]
fn deterministic_and_order_independent() {
    let p = network(12, 30);
    let a = solve(&p);
    let b = solve(&p);
    assert_eq!(a, b);
    let mut q = p.clone();
    q.constraints.reverse();
    let c = solve(&q);
    match (&a, &c) {
        (Ok(a), Ok(c)) => assert_eq!(a.values, c.values),
        (Err(a), Err(c)) => assert_eq!(a, c),
        _ => panic!("{a:?} vs {c:?}"),
    }
    if let Ok(s) = &a {
        assert!(is_feasible(&p, &s.values));
    }
}

/// ~200 chords, 500 pair templates × 6 internal numbers (min 0).
/// `cargo test --release --test intervals -- --ignored --nocapture`
#[test]
#[ignore]
fn timing_network_500_templates() {
    let p = network(500, 200);
    let t = std::time::Instant::now();
    let r = solve(&p);
    let dt = t.elapsed();
    match &r {
        Ok(s) => {
            assert!(is_feasible(&p, &s.values));
            println!(
                "vars {} rows {}: objective {:.4}, {} nodes, {:?}",
                p.vars.len(),
                p.constraints.len(),
                s.objective,
                s.nodes_explored,
                dt
            );
        }
        Err(e) => println!("{e:?} in {dt:?}"),
    }
}

#[test]
fn tie_break_option_keeps_optimum_and_lowers_total() {
    use blkmesh::intervals::{solve_with, Options};
    let mut p = chords(&[12.5, 6.5, 7.5, 11.5]);
    template(&mut p, [0, 1, 2, 3], PAIR, 1, 0);
    let a = solve(&p).unwrap();
    let opts = Options {
        tie_break: true,
        ..Options::default()
    };
    let b = solve_with(&p, &opts).unwrap();
    assert!(is_feasible(&p, &b.values));
    assert!((a.objective - b.objective).abs() < 1e-7);
    let sum = |v: &[i64]| v.iter().sum::<i64>();
    assert!(
        sum(&b.values) <= sum(&a.values),
        "{:?} {:?}",
        a.values,
        b.values
    );
    // Brute force over the box: no optimal vector has a smaller total.
    let best = brute_force_total(&p, b.objective, 14);
    assert_eq!(sum(&b.values), best);
}

/// Smallest Σ x over feasible vectors with deviation ≤ dev + 1e-7 (box
/// search on the chords; the template numbers follow greedily).
fn brute_force_total(p: &Problem, dev: f64, hi: i64) -> i64 {
    let mut best = i64::MAX;
    for a in 1..=hi {
        for b in 1..=hi {
            for c in 1..=hi {
                for d in 1..=hi {
                    let n = [a, b, c, d];
                    let goal_dev: f64 = (0..4)
                        .map(|k| {
                            (n[k] as f64 - p.vars[k].goal.unwrap()).abs() / p.vars[k].goal.unwrap()
                        })
                        .sum();
                    if goal_dev > dev + 1e-7 || a - c != d - b {
                        continue;
                    }
                    // PAIR: n2 + n3 = a − c, n0 + n4 = c, n1 + n5 = b, all ≥ 1.
                    if a - c >= 2 && c >= 2 && b >= 2 {
                        best = best.min(a + b + c + d + (a - c) + c + b);
                    }
                }
            }
        }
    }
    best
}

/// The same network made infeasible by fixing the four chords of one
/// template inconsistently; measures the deletion filter.
/// `cargo test --release --test intervals -- --ignored --nocapture`
#[test]
#[ignore]
fn timing_network_conflict() {
    use blkmesh::intervals::{solve_with, Options};
    let mut p = network(500, 200);
    let t = std::time::Instant::now();
    let opts = Options {
        tie_break: true,
        ..Options::default()
    };
    let s = solve_with(&p, &opts).unwrap();
    println!(
        "with tie_break: {} nodes, {:?}",
        s.nodes_explored,
        t.elapsed()
    );
    // The first template's chords: from its first equality N0 − Σ n = 0.
    let c: Vec<usize> = (0..4).map(|k| p.constraints[k].terms[0].0).collect();
    for (k, v) in [12, 6, 7, 12].into_iter().enumerate() {
        p.constraints.push(eq(1_000_000 + k, &[(c[k], 1)], v));
    }
    let t = std::time::Instant::now();
    let r = solve(&p);
    println!("deletion filter {:?}", t.elapsed());
    match r {
        Err(SolveError::Infeasible { conflict, minimal }) => {
            // Any irreducible set is correct; the one found depends on the
            // deletion order and may run through many templates.
            assert!(minimal);
            assert!(conflict
                .iter()
                .any(|m| matches!(m, Conflict::Constraint(t) if *t >= 1_000_000)));
            println!("conflict size {}", conflict.len());
        }
        r => panic!("{r:?}"),
    }
}

mod random_networks {
    //! Random small interval problems shaped like networks: chords with
    //! fractional goals, chord equalities (shared edges), `pair` rows
    //! (N0 − N2 = N3 − N1 through internal numbers) and `pair_apart`
    //! parities (a sum equal to twice an integer), with bounds. The solver's
    //! optimum equals brute-force enumeration over the box, and it reports
    //! infeasible exactly when enumeration finds nothing.
    use super::*;
    use proptest::prelude::*;

    const HI: i64 = 9;

    fn problem() -> impl Strategy<Value = Problem> {
        // goals below the lower bound 1 and above the upper bound 9 too:
        // their deviation is modelled by rows, the others by pieces of x
        let goals = prop::collection::vec(0.3f64..9.7, 3..=5);
        (
            goals,
            prop::collection::vec((0u8..4, 0usize..5, 0usize..5, 0usize..5, 0usize..5), 1..=3),
        )
            .prop_map(|(goals, rows)| {
                let n = goals.len();
                let mut p = Problem::default();
                for (k, g) in goals.iter().enumerate() {
                    p.vars.push(Var::new(format!("N{k}"), 1).goal(*g).max(HI));
                }
                for (tag, (kind, a, b, c, d)) in rows.into_iter().enumerate() {
                    let (a, b, c, d) = (a % n, b % n, c % n, d % n);
                    match kind {
                        // a shared edge: one number
                        0 if a != b => p.constraints.push(eq(tag, &[(a, 1), (b, -1)], 0)),
                        // pair: N_a − N_c = N_d − N_b = t with t ≥ 1
                        1 => {
                            let t = p.vars.len();
                            p.vars.push(Var::new(format!("t{tag}"), 1).max(2 * HI));
                            p.constraints.push(eq(tag, &[(a, 1), (c, -1), (t, -1)], 0));
                            p.constraints.push(eq(tag, &[(d, 1), (b, -1), (t, -1)], 0));
                        }
                        // pair_apart parity: N_a + N_b + N_c = 2 h
                        2 => {
                            let h = p.vars.len();
                            p.vars.push(Var::new(format!("h{tag}"), 0).max(2 * HI));
                            p.constraints
                                .push(eq(tag, &[(a, 1), (b, 1), (c, 1), (h, -2)], 0));
                        }
                        // a bound relation between chords
                        _ => p
                            .constraints
                            .push(rel(tag, &[(a, 1), (d, -2)], Relation::Le, 1)),
                    }
                }
                p
            })
    }

    /// The best deviation over the chords' box; auxiliary variables follow
    /// from the chords (t by difference, h by halving), so enumerating the
    /// chords suffices.
    fn best_over_chords(p: &Problem) -> Option<f64> {
        let chords: Vec<usize> = (0..p.vars.len())
            .filter(|&i| p.vars[i].goal.is_some())
            .collect();
        let mut x: Vec<i64> = vec![1; chords.len()];
        let mut best: Option<f64> = None;
        'outer: loop {
            let mut full = vec![0i64; p.vars.len()];
            for (k, &i) in chords.iter().enumerate() {
                full[i] = x[k];
            }
            if complete(p, &mut full) && is_feasible(p, &full) {
                let o = objective(p, &full);
                best = Some(best.map_or(o, |b: f64| b.min(o)));
            }
            for xi in x.iter_mut() {
                if *xi < HI {
                    *xi += 1;
                    continue 'outer;
                }
                *xi = 1;
            }
            return best;
        }
    }

    /// Sets each auxiliary variable from its first equality (the chords are
    /// set); false if it has no integer value.
    fn complete(p: &Problem, full: &mut [i64]) -> bool {
        for i in 0..p.vars.len() {
            if p.vars[i].goal.is_some() {
                continue;
            }
            let Some(c) = p
                .constraints
                .iter()
                .find(|c| c.terms.iter().any(|t| t.0 == i))
            else {
                continue;
            };
            let a = c.terms.iter().find(|t| t.0 == i).map_or(1, |t| t.1);
            let rest: i64 = c
                .terms
                .iter()
                .filter(|t| t.0 != i)
                .map(|t| t.1 * full[t.0])
                .sum();
            if (c.rhs - rest) % a != 0 {
                return false;
            }
            full[i] = (c.rhs - rest) / a;
        }
        true
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]
        #[test]
        fn optimum_equals_brute_force(p in problem()) {
            let brute = best_over_chords(&p);
            match (solve(&p), brute) {
                (Ok(s), Some(best)) => {
                    prop_assert!(is_feasible(&p, &s.values), "{:?}", s.values);
                    prop_assert!((s.objective - best).abs() < 1e-9, "{} vs {best}: {:?}", s.objective, s.values);
                }
                (Err(SolveError::Infeasible { .. }), None) => {}
                (r, b) => prop_assert!(false, "solver {r:?}, brute force {b:?}"),
            }
        }
    }
}

/// With a gap the search stops early but stays within it of the optimum,
/// and says how close it is.
#[test]
fn gap_bounds_the_distance_to_the_optimum() {
    use blkmesh::intervals::{solve_with, Options};
    let mut p = chords(&[12.3, 6.2, 7.4, 11.1, 9.6, 5.5]);
    template(&mut p, [0, 1, 2, 3], PAIR, 1, 0);
    p.constraints.push(eq(10, &[(4, 1), (5, 1), (0, -1)], 0));
    let exact = solve(&p).unwrap();
    assert_eq!(exact.gap, 0.0);
    for gap in [0.01, 0.1, 0.5] {
        let s = solve_with(
            &p,
            &Options {
                gap,
                ..Options::default()
            },
        )
        .unwrap();
        assert!(is_feasible(&p, &s.values));
        assert!(s.gap <= gap + 1e-12, "{} > {gap}", s.gap);
        // the proven bound holds for the true optimum
        assert!(exact.objective >= s.objective * (1.0 - s.gap) - 1e-9);
        assert!(s.objective <= exact.objective / (1.0 - gap) + 1e-9);
        assert!(s.nodes_explored <= exact.nodes_explored);
    }
}
