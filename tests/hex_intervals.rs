//! The interval assignment of 3D networks: sheets get their numbers from
//! size goals, the edges' bounds and the templates that choose their
//! internal numbers (a swept 2D template, `pair3d`), checked against
//! brute-force enumeration and through the language; and `apart`, which
//! keeps touching blocks apart instead of refusing the T-junction.

use blkmesh::build::solid::{HexBlock, HexObjective, HexRefinement, SweptTemplate};
use blkmesh::build::Objective;
use blkmesh::divisions::{feasible, Bounds};
use blkmesh::network::hex::{build, HexNetwork, HexNetworkError, HexNetworkOptions, SheetWants};
use blkmesh::network::EdgeLimit;
use blkmesh::template::Orientation;
mod common;

use common::hex_box as bx;

fn swept_choose(b: &mut HexBlock, template: &'static str, corner: u8) {
    b.refinement = Some(HexRefinement::Swept(SweptTemplate {
        template,
        n: None,
        objective: Objective::MaxMinAngle,
        min: 1,
        orientation: Orientation::new(corner, false, 4),
        axis: 2,
        layers: None,
    }));
}

fn net(
    blocks: &[(&str, &HexBlock)],
    size: Option<f64>,
    limits: Option<&[[EdgeLimit; 12]]>,
) -> Result<HexNetwork, HexNetworkError> {
    build(
        blocks,
        &HexNetworkOptions {
            size,
            wants: SheetWants {
                targets: None,
                limits,
            },
            mesh: true,
            apart: false,
            fill: Default::default(),
        },
    )
}

/// The network of `blocks` with `apart = true`, meshed.
fn apart(blocks: &[(&str, &HexBlock)]) -> HexNetwork {
    build(
        blocks,
        &HexNetworkOptions {
            apart: true,
            mesh: true,
            ..Default::default()
        },
    )
    .expect("apart")
}

/// `Σ |N − goal| / goal` over the sheets, one goal per sheet (the mean of
/// its edges' lengths over h — here every edge of a sheet has one length).
fn objective(pairs: &[(u32, f64)]) -> f64 {
    pairs
        .iter()
        .map(|&(n, g)| (f64::from(n) - g).abs() / g)
        .sum()
}

#[test]
fn a_swept_choice_gets_numbers_it_can_meet_and_the_best_ones() {
    // W (wall row, plain) under T (pair_apart swept along z, choosing) under
    // F (core, plain); only the z-layers are given. The free sheets: W's x
    // (= T's bottom), T's top (= F's x), T's two sides, W's and F's y.
    let (h1, h2, h3) = (0.3, 1.4, 3.0);
    let w = bx([0.0, 0.0, 0.0], [2.0, h1, 1.0], None);
    let mut t = bx([0.0, h1, 0.0], [2.0, h2, 1.0], None);
    swept_choose(&mut t, "pair_apart", 0);
    let f = bx([0.0, h2, 0.0], [2.0, h3, 1.0], Some([1, 1, 3]));
    let mut f = f;
    f.divisions = None;
    let mut limits = vec![[EdgeLimit::default(); 12]; 3];
    limits[0][8].count = Some(3.0); // W's z
    limits[0][8].min = Some(3);
    limits[0][8].max = Some(3);
    for h in [0.1, 0.13, 0.17, 0.25] {
        let blocks = [("W", &w), ("T", &t), ("F", &f)];
        let n = net(&blocks, Some(h), Some(&limits)).expect("network");
        let e = &n.external;
        let cap = [e[1][0], e[1][1], e[1][2], e[1][3]];
        assert!(
            feasible(&blkmesh::template::PAIR_APART, &cap, Bounds { min: 1 }),
            "h = {h}: T's caps {cap:?} are not pair_apart's"
        );
        // brute force over the four free cap numbers and W's, F's y
        let g_x = 2.0 / h;
        let g_side = (h2 - h1) / h;
        let (g_wy, g_fy) = (h1 / h, (h3 - h2) / h);
        let got = objective(&[
            (cap[0], g_x),
            (cap[2], g_x),
            (cap[1], g_side),
            (cap[3], g_side),
            (e[0][1], g_wy),
            (e[2][1], g_fy),
        ]);
        let mut best = f64::INFINITY;
        let span = |g: f64| (1..=(3.0 * g).ceil() as u32 + 2).collect::<Vec<u32>>();
        for &n0 in &span(g_x) {
            for &n2 in &span(g_x) {
                for &n1 in &span(g_side) {
                    for &n3 in &span(g_side) {
                        // pair_apart keeps its sides equal and changes N0 by
                        // an even number: a cheap filter before the exact test
                        if n1 != n3 || n0 < n2 + 2 || (n0 - n2) % 2 != 0 {
                            continue;
                        }
                        if !feasible(
                            &blkmesh::template::PAIR_APART,
                            &[n0, n1, n2, n3],
                            Bounds { min: 1 },
                        ) {
                            continue;
                        }
                        let o = objective(&[(n0, g_x), (n2, g_x), (n1, g_side), (n3, g_side)]);
                        best = best.min(o);
                    }
                }
            }
        }
        // W's and F's y are free: their best is the rounded goal
        best += objective(&[
            (g_wy.round().max(1.0) as u32, g_wy),
            (g_fy.round().max(1.0) as u32, g_fy),
        ]);
        assert!(
            got <= best * 1.01 + 1e-12,
            "h = {h}: assignment {got} (caps {cap:?}), brute force {best}"
        );
        assert_eq!(e[0][8], 3);
        assert_eq!(
            n.mesh.as_ref().map(|m| m.cells.len() as u64),
            Some(n.blocking.elements())
        );
    }
}

#[test]
fn a_pair3d_choice_in_a_network_gets_its_cut_sum() {
    // B (pair3d choosing, corner 0 at the origin: its faces at corner 0 on
    // the boundary) with A beyond its x-max face, sized
    let mut b = bx([0.0; 3], [1.0; 3], None);
    b.refinement = Some(HexRefinement::Choose(HexObjective::MaxMinJacobian));
    let a = bx([1.0, 0.0, 0.0], [2.0, 1.0, 1.0], None);
    let blocks = [("B", &b), ("A", &a)];
    let n = net(&blocks, Some(0.2), None).expect("network");
    let e = n.external[0];
    let c: Vec<i64> = [(0, 2), (3, 1), (8, 9)]
        .iter()
        .map(|&(o, away)| i64::from(e[o]) - i64::from(e[away]))
        .collect();
    assert!(
        c[0] >= 2 && c.iter().all(|&x| x == c[0]),
        "cut sums {c:?} of {e:?}"
    );
    // A's face against B is B's x-max face: A's y and z are B's away numbers
    assert_eq!(n.external[1][1], e[1]);
    assert_eq!(n.external[1][8], e[9]);
}

#[test]
fn bounds_and_counts_steer_the_sheets_and_conflicts_name_them() {
    let a = bx([0.0; 3], [1.0; 3], None);
    let b = bx([1.0, 0.0, 0.0], [2.0, 1.0, 1.0], None);
    let blocks = [("A", &a), ("B", &b)];
    let mut limits = vec![[EdgeLimit::default(); 12]; 2];
    limits[1][1].min = Some(9); // B's y edge: at least 9 (A's y too: one sheet)
                                // A's x edge 0 wants 7: a count is the goal of its edge, the sheet's
                                // goal the mean over its four edges (7, 4, 4, 4 → 4.75)
    limits[0][0].count = Some(7.0);
    let n = net(&blocks, Some(0.25), Some(&limits)).expect("network");
    assert_eq!(n.external[0][1], 9);
    assert_eq!(n.external[0][3], 9);
    assert_eq!(n.external[0][0], 5);
    assert_eq!(n.external[1][0], 4);
    assert_eq!(n.external[0][8], 4);
    // a lower bound above an upper one on the same sheet
    limits[0][3].max = Some(5);
    match net(&blocks, Some(0.25), Some(&limits)) {
        Err(HexNetworkError::Infeasible { bounds, .. }) => {
            assert_eq!(bounds.len(), 2, "{bounds:?}");
        }
        other => panic!(
            "expected an infeasible assignment, got {:?}",
            other.map(|n| n.external)
        ),
    }
}

#[test]
fn the_language_gives_3d_networks_size_fields_bounds_and_choices() {
    let dir = common::scratch("hex-intervals");
    let src = "block W = box((0, 0, 0), (2, 0.3, 1))\n\
               block T = box((0, 0.3, 0), (2, 1.4, 1))\n\
               refine T with pair_apart(choose = max_min_angle, along = z)\n\
               block F = box((0, 1.4, 0), (2, 3, 1))\n\
               edge W[8] <= 4\n\
               edge F[1] <= 5\n\
               let D = network(W, T, F, size = field(0.1 + 0.05 * y))\n\
               print D.N\n";
    let path = dir.path().join("d.blk");
    std::fs::write(&path, src).expect("script");
    let out = common::blk().arg("run").arg(&path).output().expect("blk");
    assert!(out.status.success(), "{}", common::stderr(&out));
    let text = common::stdout(&out);
    let n: Vec<u32> = text
        .trim()
        .trim_start_matches('[')
        .trim_end_matches(']')
        .split(',')
        .map(|x| x.trim().parse().expect("number"))
        .collect();
    assert_eq!(n.len(), 36, "{text}");
    let (w, t, f) = (&n[0..12], &n[12..24], &n[24..36]);
    // W's z sheet is every z edge of the network (they share faces)
    assert!(w[8] == 4 && t[8] == 4 && f[11] == 4, "W's z bound: {text}");
    assert!(f[1] <= 5, "F's y bound: {text}");
    // the field is finer at the wall: W's x (its goal 2 / 0.1075) above F's
    assert!(w[0] > f[0], "{text}");
    assert!(feasible(
        &blkmesh::template::PAIR_APART,
        &[t[0], t[1], t[2], t[3]],
        Bounds { min: 1 }
    ));
    // bounds the template cannot meet (pair_apart changes N0 against N2)
    // are a coded diagnostic with the conflicting set
    let bad = src.replace(
        "edge F[1] <= 5\n",
        "edge F[1] <= 5\nedge T[0] >= 10\nedge T[0] <= 10\nedge T[2] >= 10\nedge T[2] <= 10\n",
    );
    std::fs::write(&path, bad).expect("script");
    let out = common::blk().arg("run").arg(&path).output().expect("blk");
    assert!(!out.status.success());
    let err = common::stderr(&out);
    assert!(err.contains("blk::interval-infeasible"), "{err}");
    assert!(err.contains("pair_apart swept"), "{err}");
    assert!(err.contains("template of T"), "{err}");
    assert!(
        err.contains("T[0] >= 10") || err.contains("T[0] <= 10"),
        "{err}"
    );
}

#[test]
fn apart_keeps_touching_blocks_apart_instead_of_refusing_them() {
    // B sits on A's top face, smaller than it: a T-junction
    let a = bx([0.0; 3], [4.0, 4.0, 1.0], Some([4, 4, 1]));
    let b = bx([1.0, 1.0, 1.0], [2.0, 2.0, 2.0], Some([3, 3, 3]));
    let blocks = [("A", &a), ("B", &b)];
    match net(&blocks, None, None) {
        Err(HexNetworkError::TJunction { .. }) => {}
        other => panic!("expected a T-junction, got {:?}", other.map(|n| n.external)),
    }
    let n = apart(&blocks);
    let m = n.mesh.as_ref().expect("mesh");
    // two separate meshes: every node of one, then the other's
    assert_eq!(m.cells.len(), 16 + 27);
    assert_eq!(m.nodes.len(), 5 * 5 * 2 + 4 * 4 * 4);
}

#[test]
fn the_review_cases_are_diagnostics_or_right_meshes() {
    let plain = "block A = box((0, 0, 0), (1, 1, 1)) divisions [4, 4, 4]\n";
    for (case, source, code, words) in [
        (
            "entries that would break the boundary file",
            format!("{plain}face A[0] named \"inlet\" type mappedPatch(\"sampleMode nearestCell; offset (0 0 0)) /*\")\n"),
            "blk::patch-type",
            "comments",
        ),
        (
            "an entry blk writes itself",
            format!("{plain}face A[1] named \"outlet\" type mappedPatch(\"sampleMode nearestCell; startFace 0\")\n"),
            "blk::patch-type",
            "written by blk itself",
        ),
        (
            "unbalanced parentheses",
            format!("{plain}face A[1] named \"outlet\" type mappedPatch(\"sampleMode nearestCell; offset (0 0 0\")\n"),
            "blk::patch-type",
            "do not balance",
        ),
        (
            "layers beyond the limit",
            "block H = box((0, 0, 0), (1, 1, 1))\nrefine H with pair(n = [4, 3, 1, 4, 3, 2], layers = 4000000000)\n".to_string(),
            "blk::argument",
            "from 1 to 10^7",
        ),
        (
            "a choosing swept block in a network without a number across",
            "block B = box((0, 0, 0), (1, 1, 1))\nrefine B with pair(choose = max_min_angle, along = z)\nprint network(B)\n".to_string(),
            "blk::unresolved-divisions",
            "",
        ),
        (
            "layers against the block's divisions while choosing",
            "block B = box((0, 0, 0), (1, 1, 1)) divisions [12, 5, 7, 10, 12, 5, 7, 10, 8, 8, 8, 8]\nrefine B with pair(choose = max_min_angle, along = z, layers = 3)\nprint B\n".to_string(),
            "blk::divisions-mismatch",
            "8",
        ),
        (
            "a numeric size too small",
            format!("{plain}print network(A, size = 0.0000000001)\n"),
            "blk::size-field",
            "10^7",
        ),
    ] {
        let (ok, err) = common::run_script("review", &source);
        assert!(!ok, "{case}: the script ran:\n{err}");
        assert!(err.contains(code), "{case}: expected {code}:\n{err}");
        assert!(err.contains(words), "{case}: expected «{words}»:\n{err}");
        assert!(!err.contains("panicked"), "{case}: {err}");
    }
    // apart: blocks touching along an edge stay apart (no sheet between
    // them), and their nodes are not shared
    let a = bx([0.0; 3], [1.0; 3], Some([4, 4, 4]));
    let c = bx([1.0, 1.0, 0.0], [2.0, 2.0, 1.0], Some([3, 3, 3]));
    let blocks = [("A", &a), ("C", &c)];
    let n = apart(&blocks);
    let m = n.mesh.as_ref().expect("mesh");
    assert_eq!(m.nodes.len(), 125 + 64);
    // a limit given before a block is defined again is gone with it
    let (ok, err) = common::run_script(
        "review-limits",
        "block A = box((0, 0, 0), (1, 1, 1))\nedge A[0] >= 50\nblock A = box((0, 0, 0), (1, 1, 1))\nlet W = network(A, size = 0.1)\nconstrain W.N[0] == 10\n",
    );
    assert!(ok, "{err}");
}

#[test]
fn random_swept_choices_match_brute_force() {
    // W | T | F stacked in y, T choosing a 2D template swept along z in a
    // random orientation; random lengths and size. Every sheet's goal is
    // its length over h; the assignment's deviation must be within the 1%
    // gap of the best feasible one found by enumerating T's cap numbers
    // (the other sheets are free: their best is the rounded goal).
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut rnd = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state % 1_000_000) as f64 / 1e6
    };
    for case in 0..10 {
        let template: &'static str = if case % 2 == 0 { "pair" } else { "pair_apart" };
        let def = blkmesh::template::find(template).expect("template");
        let corner = (case / 2 % 4) as u8;
        let (lx, hw, ht, hf, depth) = (
            0.6 + 1.4 * rnd(),
            0.2 + 0.5 * rnd(),
            0.4 + 0.8 * rnd(),
            0.3 + 0.9 * rnd(),
            0.2 + 0.4 * rnd(),
        );
        let h = 0.15 + 0.1 * rnd();
        let w = bx([0.0, 0.0, 0.0], [lx, hw, depth], None);
        let mut t = bx([0.0, hw, 0.0], [lx, hw + ht, depth], None);
        swept_choose(&mut t, template, corner);
        let f = bx([0.0, hw + ht, 0.0], [lx, hw + ht + hf, depth], None);
        let blocks = [("W", &w), ("T", &t), ("F", &f)];
        let n = net(&blocks, Some(h), None).expect("network");
        let e = &n.external;
        let cap = [e[1][0], e[1][1], e[1][2], e[1][3]];
        let o = Orientation::new(corner, false, 4);
        assert!(
            feasible(def, &o.from_block(&cap), Bounds { min: 1 }),
            "case {case}: caps {cap:?} not feasible for {template} corner {corner}"
        );
        let (gx, gt) = (lx / h, ht / h);
        let free = objective(&[
            ((hw / h).round().max(1.0) as u32, hw / h),
            ((hf / h).round().max(1.0) as u32, hf / h),
            ((depth / h).round().max(1.0) as u32, depth / h),
        ]);
        let got = objective(&[
            (cap[0], gx),
            (cap[2], gx),
            (cap[1], gt),
            (cap[3], gt),
            (e[0][1], hw / h),
            (e[2][1], hf / h),
            (e[0][8], depth / h),
        ]);
        let range = |g: f64| 1..=(2.5 * g).ceil() as u32 + 3;
        let mut best = f64::INFINITY;
        for n0 in range(gx) {
            for n2 in range(gx) {
                for n1 in range(gt) {
                    for n3 in range(gt) {
                        let o0 = objective(&[(n0, gx), (n2, gx), (n1, gt), (n3, gt)]);
                        if o0 >= best {
                            continue;
                        }
                        if feasible(def, &o.from_block(&[n0, n1, n2, n3]), Bounds { min: 1 }) {
                            best = o0;
                        }
                    }
                }
            }
        }
        let best = best + free;
        assert!(
            got <= best * 1.01 + 1e-12,
            "case {case} ({template}, corner {corner}): assignment {got} (caps {cap:?}), brute force {best}"
        );
    }
}
