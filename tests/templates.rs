//! The 2D templates of the paper: pair_apart, zero-division variants,
//! orientations, and the choice of internal numbers — checked on the
//! meshes they make (exactness, conformity, singularities, validity).

mod common;

use blkmesh::eval::{Options, Session};
use blkmesh::smoothing::max_smoothing_move;
use proptest::prelude::*;
use std::collections::HashMap;

fn session() -> Session {
    Session::new(Options {
        out_dir: std::env::temp_dir(),
        check_only: false,
        ..Options::default()
    })
}

fn built(script: &str) -> std::rc::Rc<blkmesh::build::Built> {
    let mut s = session();
    let d = s.run_source(script);
    assert!(d.is_empty(), "{script}\n{d:?}");
    s.built("B").unwrap_or_else(|d| panic!("{d:?}"))
}

/// Every cell edge is shared by at most two cells, boundary edges lie on
/// the boundary runs, and no node is unused.
fn assert_conformal(b: &blkmesh::build::Built) {
    let m = b.mesh.as_ref().unwrap();
    let mut count: HashMap<(u32, u32), u32> = HashMap::new();
    for c in &m.cells {
        for k in 0..4 {
            let (a, bb) = (c[k].min(c[(k + 1) % 4]), c[k].max(c[(k + 1) % 4]));
            *count.entry((a, bb)).or_default() += 1;
        }
    }
    let flags = m.boundary_flags();
    for (&(a, bb), &n) in &count {
        assert!(n <= 2, "edge {a}-{bb} in {n} cells");
        if n == 1 {
            assert!(
                flags[a as usize] && flags[bb as usize],
                "free edge {a}-{bb} is not on the boundary"
            );
        }
    }
    let mut used = vec![false; m.nodes.len()];
    for c in &m.cells {
        for &i in c {
            used[i as usize] = true;
        }
    }
    assert!(used.iter().all(|&u| u), "unused nodes");
    // no duplicate node positions
    let mut pos: Vec<(i64, i64)> = m
        .nodes
        .iter()
        .map(|p| ((p.x * 1e10).round() as i64, (p.y * 1e10).round() as i64))
        .collect();
    pos.sort();
    let before = pos.len();
    pos.dedup();
    assert_eq!(before, pos.len(), "duplicate nodes");
}

fn relative_move(b: &blkmesh::build::Built) -> f64 {
    let m = b.mesh.as_ref().unwrap();
    max_smoothing_move(m) / m.mean_edge_length()
}

const SHAPES: &[&str] = &[
    "quad((0, 0), (1, 0), (1, 1), (0, 1))",
    "quad((0, 0), (2, 0.2), (1.8, 1.6), (0.1, 1.1))",
];

#[test]
fn exactness_of_every_template_and_orientation() {
    let cases = [
        "pair_apart(n = [2, 3, 1, 4, 2, 1])",
        "pair_apart(n = [2, 2, 2, 2, 1, 2])",
        "pair_apart(n = [3, 1, 2, 2, 0, 2])",
        "pair(n = [3, 3, 1, 2, 0, 3])",
        "refine3(n = [3, 3, 1, 2])",
        "refine2(n = [3, 3, 3])",
        "quadtree(n = [2, 3, 4, 3])",
    ];
    for shape in SHAPES {
        for t in cases {
            for corner in 0..4 {
                for mirror in ["false", "true"] {
                    let t = t.replace(')', &format!(", corner = {corner}, mirror = {mirror})"));
                    let b = built(&format!("block B = {shape}\nrefine B with {t}"));
                    assert_conformal(&b);
                    let r = relative_move(&b);
                    assert!(r < 1e-12, "{shape} {t}: moves {r:e}");
                    let q = b.quality.unwrap();
                    assert!(q.min_scaled_jacobian > 0.0, "{t}: inverted element");
                }
            }
        }
    }
}

#[test]
fn midpoint_subdivision_of_polygons() {
    for (shape, n) in [
        ("polygon((0, 0), (2, 0), (0.8, 1.6))", "[2, 3, 4]"),
        (
            "polygon((0, 0), (2, 0), (2.6, 1.2), (1, 2.2), (-0.5, 1.1))",
            "[2, 3, 2, 3, 2]",
        ),
        (
            "polygon((0, 0), (2, 0), (3, 1.5), (2, 3), (0, 3), (-1, 1.5))",
            "[1, 2, 3, 1, 2, 3]",
        ),
        (
            "quad((0, 0), (2, 0.2), (1.8, 1.6), (0.1, 1.1))",
            "[2, 3, 4, 5]",
        ),
    ] {
        let b = built(&format!(
            "block B = {shape}\nrefine B with midpoint(n = {n})"
        ));
        assert_conformal(&b);
        let k = b.external.len();
        assert_eq!(b.blocking.sub_blocks.len(), k);
        // N_r = n_(r-1) + n_(r+1)
        for r in 0..k {
            assert_eq!(
                b.external[r],
                b.internal[(r + k - 1) % k] + b.internal[(r + 1) % k],
                "{shape}"
            );
        }
        let r = relative_move(&b);
        assert!(r < 1e-12, "{shape}: moves {r:e}");
        let sing: Vec<u32> = b.singular().iter().map(|s| s.1).collect();
        if k == 4 {
            assert!(sing.is_empty());
        } else {
            assert_eq!(sing, vec![k as u32]);
        }
        // the centre satisfies Li's eqn. (7) (the block-vertex energy minimum)
        assert!(blkmesh::solve::stationarity_residual(&b.blocking, &b.positions) < 1e-12);
    }
}

#[test]
fn pair_apart_relations_and_counts() {
    let b = built("block B = quad((0, 0), (1, 0), (1, 1), (0, 1))\nrefine B with pair_apart(n = [2, 3, 1, 4, 2, 1])");
    let [n0, n1, n2, n3, n4, n5] = [2u64, 3, 1, 4, 2, 1];
    assert_eq!(b.external, vec![10, 6, 6, 4]);
    assert_eq!(
        b.external.iter().map(|&x| x as u64).collect::<Vec<_>>(),
        [n0 + n1 + n2 + n3, n5 + n1 + n4, n3 + n0, n4 + n2 + n5]
    );
    // nine sub-blocks: M, T1, T2, F1, P1..P4, F2
    let expected =
        n2 * n1 + n1 * n5 + n5 * n2 + n5 * n3 + n1 * n3 + n3 * n4 + n4 * n0 + n0 * n2 + n0 * n5;
    assert_eq!(b.elements(), expected);
    assert_eq!(b.blocking.sub_blocks.len(), 9);
    let interior = b
        .blocking
        .vertices
        .iter()
        .filter(|v| !v.is_boundary())
        .count();
    assert_eq!(interior, 4);
    let sing: Vec<u32> = b.singular().iter().map(|s| s.1).collect();
    assert_eq!(sing, vec![3, 5]);
}

#[test]
fn zero_divisions_collapse_to_schneiders_templates() {
    // Fig. 18: n4 = 0, then n5 = 0 (3-refinement), then n2 = 0 (2-refinement)
    let a = built(
        "block B = quad((0,0),(1,0),(1,1),(0,1))\nrefine B with pair(n = [3, 3, 1, 2, 0, 3])",
    );
    assert_eq!(a.blocking.sub_blocks.len(), 6);
    let r3 =
        built("block B = quad((0,0),(1,0),(1,1),(0,1))\nrefine B with refine3(n = [3, 3, 1, 2])");
    assert_eq!(r3.blocking.sub_blocks.len(), 5);
    let r2 = built("block B = quad((0,0),(1,0),(1,1),(0,1))\nrefine B with refine2(n = [3, 3, 3])");
    assert_eq!(r2.blocking.sub_blocks.len(), 3);
    assert_eq!(r2.external, vec![6, 3, 3, 6]);
    // Fig. 19: quadtree — four regular sub-blocks, no singularity
    let q =
        built("block B = quad((0,0),(1,0),(1,1),(0,1))\nrefine B with quadtree(n = [2, 3, 4, 3])");
    assert_eq!(q.blocking.sub_blocks.len(), 4);
    assert!(q.singular().is_empty());
    let val = q.blocking.valences();
    assert!(q
        .blocking
        .vertices
        .iter()
        .enumerate()
        .any(|(i, v)| !v.is_boundary() && val[i] == 4));
}

#[test]
fn choose_takes_the_best_of_the_whole_family() {
    let mut s = session();
    let d = s.run_source(
        "block B = quad((0, 0), (2, 0), (2, 1.1), (0, 1)) divisions [14, 6, 7, 13]\n\
         variants B with pair()\nrefine B with pair(choose = max_min_angle)",
    );
    assert!(d.is_empty(), "{d:?}");
    let fam = s.blocks["B"].variants.clone().unwrap();
    // all internal vectors with every number >= 1: n0 in 1..=6, n1 in 1..=5, n2 in 1..=6
    assert_eq!(fam.variants.len(), 6 * 5 * 6);
    let best = fam
        .variants
        .iter()
        .filter_map(|v| v.min_block_angle_deg)
        .fold(f64::NEG_INFINITY, f64::max);
    let b = s.built("B").unwrap();
    assert!((b.min_block_angle - best).abs() < 1e-9);
    assert_eq!(b.internal, fam.variants[fam.best.unwrap()].internal);
    // other objectives
    let mut s = session();
    let d = s.run_source(
        "block B = quad((0, 0), (2, 0), (2, 1.1), (0, 1)) divisions [14, 6, 7, 13]\n\
         refine B with pair(choose = min_elements)",
    );
    assert!(d.is_empty(), "{d:?}");
    let b = s.built("B").unwrap();
    let min_el = fam.variants.iter().map(|v| v.elements).min().unwrap();
    assert_eq!(b.elements(), min_el);
}

#[test]
fn auto_orientation_finds_the_transition_direction() {
    // N0 < N2: the unrotated pair cannot fit, corner = auto must
    let mut s = session();
    let d = s.run_source(
        "block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [7, 6, 12, 11]\n\
         refine B with pair(choose = max_min_angle, corner = auto, mirror = auto)",
    );
    assert!(d.is_empty(), "{d:?}");
    let b = s.built("B").unwrap();
    assert_eq!(b.external, vec![7, 6, 12, 11]);
    assert_ne!(b.orientation.corner, 0);
    // and the fixed orientation is a diagnostic naming the relation
    let mut s = session();
    let d = s.run_source(
        "block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [7, 6, 12, 11]\n\
         refine B with pair(choose = max_min_angle)",
    );
    assert_eq!(d.len(), 1);
    assert_eq!(d[0].code, "blk::infeasible");
    assert!(d[0].message.contains("N0 − N2"), "{}", d[0].message);
    assert!(
        d[0].help.as_ref().unwrap().contains("pair(corner = 3)"),
        "{:?}",
        d[0].help
    );
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, .. ProptestConfig::default() })]
    #[test]
    fn random_convex_quads_and_feasible_numbers(
        dx in proptest::collection::vec(-0.2f64..0.2, 8),
        n in proptest::collection::vec(1u32..6, 6),
        apart in proptest::bool::ANY,
    ) {
        let c = [(0.0 + dx[0], 0.0 + dx[1]), (1.0 + dx[2], 0.0 + dx[3]), (1.0 + dx[4], 1.0 + dx[5]), (0.0 + dx[6], 1.0 + dx[7])];
        let def = if apart { &blkmesh::template::PAIR_APART } else { &blkmesh::template::PAIR };
        let ext = def.external_numbers(&n);
        let script = format!(
            "block B = quad(({}, {}), ({}, {}), ({}, {}), ({}, {})) divisions [{}, {}, {}, {}]\nrefine B with {}(choose = max_min_angle)",
            c[0].0, c[0].1, c[1].0, c[1].1, c[2].0, c[2].1, c[3].0, c[3].1, ext[0], ext[1], ext[2], ext[3], def.name
        );
        let mut s = session();
        let d = s.run_source(&script);
        // a feasible N always yields a mesh or an honest diagnostic (all variants inverted)
        if d.is_empty() {
            let b = s.built("B").unwrap();
            assert_conformal(&b);
            let sing: Vec<u32> = b.singular().iter().map(|s| s.1).collect();
            prop_assert_eq!(sing, vec![3, 5]);
            prop_assert!(b.quality.unwrap().min_scaled_jacobian > 0.0);
            prop_assert_eq!(&b.external, &ext);
        } else {
            prop_assert!(d.iter().all(|x| x.code == "blk::inverted"), "{:?}", d);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 40, .. ProptestConfig::default() })]
    /// Zero divisions that leave a sub-block corner at exactly 180° (here
    /// pair n = [0, 1, 0, 1, 2, 3]) are refused in all eight orientations
    /// of any quad: one rule with a tolerance, not the sign of round-off.
    #[test]
    fn a_straight_sub_block_corner_is_refused_in_every_orientation(
        dx in proptest::collection::vec(-0.2f64..0.2, 8),
    ) {
        let c = [(0.0 + dx[0], 0.0 + dx[1]), (2.0 + dx[2], 0.0 + dx[3]), (2.0 + dx[4], 1.5 + dx[5]), (0.0 + dx[6], 1.7 + dx[7])];
        for corner in 0..4 {
            for mirror in [false, true] {
                let script = format!(
                    "block B = quad(({}, {}), ({}, {}), ({}, {}), ({}, {}))\nrefine B with pair(n = [0, 1, 0, 1, 2, 3], corner = {corner}, mirror = {mirror})\nlet q = B.min_scaled_jacobian\n",
                    c[0].0, c[0].1, c[1].0, c[1].1, c[2].0, c[2].1, c[3].0, c[3].1
                );
                let d = session().run_source(&script);
                let codes: Vec<&str> = d.iter().map(|d| d.code).collect();
                prop_assert_eq!(codes, vec!["blk::inverted"], "corner {} mirror {}", corner, mirror);
            }
        }
    }
}

/// A help line that proposes a statement proposes one that parses (it once
/// said `…, mirror)`, which the grammar does not accept).
#[test]
fn proposed_refinements_parse() {
    let sources = [
        "block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [12, 6, 7, 11]\nprint B\n",
        "block P = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [4, 4, 6, 4]\nprint P\n",
        "block Q = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [6, 4, 4, 6]\nrefine Q with pair(choose = max_min_angle)\n",
    ];
    let (mut proposals, mut mirrored) = (0, 0);
    for src in sources {
        for d in session().run_source(src) {
            let help = d.help.unwrap_or_default();
            for (i, piece) in help.split('`').enumerate() {
                if i % 2 == 1 && piece.starts_with("refine ") {
                    let first = src.lines().next().unwrap_or("");
                    let full = format!("{first}\n{piece}\n");
                    let (_, errors) = blkmesh::syntax::parse_program(&full);
                    assert!(errors.is_empty(), "`{piece}` does not parse: {errors:?}");
                    proposals += 1;
                    mirrored += usize::from(piece.contains("mirror"));
                }
            }
        }
    }
    assert!(
        proposals >= 3 && mirrored >= 1,
        "{proposals} proposals, {mirrored} mirrored"
    );
}

/// docs/templates.md: its table of external numbers is generated from the
/// template definitions, and its pictures are what `scripts/templates.blk`
/// writes (`BLK_UPDATE_DOCS=1 cargo test --test templates` rewrites both).
#[test]
fn the_templates_page_shows_what_the_templates_are() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut table = String::from("| template | external numbers | fixed |\n|---|---|---|\n");
    let mut defs: Vec<&blkmesh::template::TemplateDef> = blkmesh::template::TEMPLATES.to_vec();
    defs.push(blkmesh::template::midpoint(5));
    for t in defs {
        let sums: Vec<String> = t
            .external
            .iter()
            .enumerate()
            .map(|(k, ids)| {
                let terms: Vec<&str> = ids.iter().map(|&i| t.params[i]).collect();
                format!("N{k} = {}", terms.join(" + "))
            })
            .collect();
        let fixed: Vec<String> = t
            .fixed
            .iter()
            .map(|(i, v)| format!("{} = {v}", t.params[*i]))
            .collect();
        let name = if t.name == "midpoint" {
            "midpoint (k = 5)".to_string()
        } else {
            t.name.to_string()
        };
        table.push_str(&format!(
            "| `{name}` | {} | {} |\n",
            sums.join(", "),
            if fixed.is_empty() {
                "–".to_string()
            } else {
                fixed.join(", ")
            }
        ));
    }
    let page = root.join("docs/templates.md");
    common::check_generated(
        &page,
        "<!-- relations:begin (generated by tests/templates.rs) -->",
        "<!-- relations:end -->",
        &table,
        "BLK_UPDATE_DOCS",
    );
    // the pictures
    let out = common::scratch("templates-doc");
    common::run_file(&root.join("scripts/templates.blk"), out.path());
    let page_text = std::fs::read_to_string(&page).expect("page");
    let update = std::env::var_os("BLK_UPDATE_DOCS").is_some();
    let mut pictures = 0;
    for e in std::fs::read_dir(out.path().join("templates")).expect("pictures") {
        let p = e.expect("entry").path();
        let name = p.file_name().expect("name").to_string_lossy().into_owned();
        let made = std::fs::read(&p).expect("picture");
        let kept = root.join("docs/templates").join(&name);
        assert!(
            page_text.contains(&format!("(templates/{name})")),
            "{name} is not on the page"
        );
        if update {
            std::fs::write(&kept, &made).expect("update picture");
        } else {
            let old = std::fs::read(&kept).unwrap_or_default();
            assert!(
                old == made,
                "docs/templates/{name} is not what scripts/templates.blk draws (BLK_UPDATE_DOCS=1 cargo test --test templates)"
            );
        }
        // the labels name the internal numbers
        let text = String::from_utf8_lossy(&made);
        assert!(text.contains(">n0 = "), "{name}: no named numbers");
        pictures += 1;
    }
    assert_eq!(pictures, 6);
}
