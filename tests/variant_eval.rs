//! The fast variant evaluator agrees with the generic path
//! (build::place + quality::min_block_angle) on every variant.

use blkmesh::build::{self, BlockSpec, Objective};
use blkmesh::divisions::{all_variants, Bounds};
use blkmesh::edge_mesh::{Distribution, EdgeMesh, Shape};
use blkmesh::quality;
use blkmesh::template::{Orientation, TemplateDef, PAIR, PAIR_APART};
use blkmesh::variant_eval::{self, Outcome, VariantEvaluator};
use blkmesh::DVec2;

fn spec(curved: bool) -> BlockSpec {
    let mut edges: Vec<EdgeMesh> = vec![EdgeMesh::default(); 4];
    if curved {
        edges[0].distribution = Distribution::Geometric { ratio: 2.0 };
        edges[2].shape = Shape::Arc {
            through: DVec2::new(1.0, 1.55),
        };
    }
    BlockSpec {
        name: "B".into(),
        corners: vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.2),
            DVec2::new(1.8, 1.6),
            DVec2::new(0.1, 1.1),
        ],
        edges,
        edge_names: vec!["e0".into(), "e1".into(), "e2".into(), "e3".into()],
        edge_named: vec![false; 4],
        divisions: None,
        refinement: None,
    }
}

fn compare(def: &TemplateDef, ext_block: Vec<u32>, orient: Orientation, curved: bool, min: u32) {
    let (scored, _) = compare_spec(&spec(curved), def, ext_block, orient, curved, min);
    assert!(scored > 0);
}

fn compare_spec(
    spec: &BlockSpec,
    def: &TemplateDef,
    ext_block: Vec<u32>,
    orient: Orientation,
    curved: bool,
    min: u32,
) -> (usize, usize) {
    let curves = build::curves(spec, &ext_block).expect("curves");
    let mut ev = VariantEvaluator::new(def, orient, &curves);
    let variants = all_variants(def, &orient.from_block(&ext_block), Bounds { min });
    assert!(!variants.is_empty());
    let (mut scored, mut invalid, mut generic) = (0, 0, 0);
    for n in &variants {
        let fast = ev.evaluate(n);
        let slow = build::place(def, n, orient, &curves);
        match (fast, slow) {
            (Outcome::Scored(s), Ok(p)) => {
                scored += 1;
                let g = quality::min_block_angle(&p.blocking, &p.positions);
                assert!(
                    (s - g).abs() <= 1e-12 * g.abs().max(1.0),
                    "{n:?}: {s} vs {g}"
                );
                assert_eq!(ev.positions().len(), p.positions.len());
                for (a, b) in ev.positions().iter().zip(&p.positions) {
                    assert!((*a - *b).length() < 1e-12, "{n:?}: {a} vs {b}");
                }
            }
            (Outcome::Invalid, Err(_)) => invalid += 1,
            (Outcome::Generic, _) => generic += 1,
            (f, s) => panic!("{n:?}: fast {f:?}, generic ok = {}", s.is_ok()),
        }
    }
    println!(
        "{} {ext_block:?} {orient:?} curved={curved}: {scored} scored, {invalid} invalid, {generic} generic",
        def.name
    );
    for objective in [
        Objective::MaxMinAngle,
        Objective::MinElements,
        Objective::MaxMinElementAngle,
    ] {
        let fast = variant_eval::choose_uncached(def, orient, &ext_block, &curves, objective, min);
        let slow = build::choose(def, orient, &ext_block, &curves, objective, min);
        assert_eq!(fast, slow, "{objective:?}");
    }
    (scored, invalid)
}

#[test]
fn pair_all_variants_all_orientations() {
    for orient in Orientation::all(4) {
        for curved in [false, true] {
            // N in template order [14, 6, 7, 13]
            let ext = orient.to_block(&[14, 6, 7, 13]);
            compare(&PAIR, ext, orient, curved, 1);
        }
    }
}

#[test]
fn a_family_of_many_chunks_and_rounds_chooses_as_the_generic_path() {
    // 6069 variants in 18 chunks (the first number the search branches on
    // takes 18 values), so the later of the two rounds prunes by the
    // first's best: the choice of every objective is still the generic
    // path's, in every orientation
    for orient in [Orientation::default(), Orientation::new(2, true, 4)] {
        let ext = orient.to_block(&[40, 18, 22, 36]);
        compare(&PAIR, ext, orient, true, 1);
    }
}

#[test]
fn zero_divisions_fall_back() {
    compare(&PAIR, vec![14, 6, 7, 13], Orientation::default(), true, 0);
}

#[test]
fn pair_apart_variants() {
    for orient in [Orientation::default(), Orientation::new(1, true, 4)] {
        let ext = orient.to_block(&[12, 8, 7, 11]);
        compare(&PAIR_APART, ext, orient, true, 1);
    }
}

#[test]
fn invalid_variants_are_classified_like_generic() {
    // a strongly distorted block: many variants invert a sub-block
    let (mut scored, mut invalid) = (0, 0);
    for c2 in [0.8, 1.5, 1.8, 2.1, 2.5] {
        let mut s = spec(false);
        s.corners = vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(4.0, 0.0),
            DVec2::new(c2, c2),
            DVec2::new(0.0, 4.0),
        ];
        for orient in Orientation::all(4) {
            let ext = orient.to_block(&[14, 6, 7, 13]);
            let (s, i) = compare_spec(&s, &PAIR, ext, orient, false, 1);
            scored += s;
            invalid += i;
        }
    }
    println!("distorted: {scored} scored, {invalid} invalid");
    assert!(invalid > 0 && scored > 0);
}

/// `choose` remembers a choice by its template, placement, divisions,
/// objective and boundary nodes: asked again it answers the same; other
/// boundary nodes (a curved edge) are a choice of their own.
#[test]
fn remembered_choices_equal_fresh_ones() {
    let orient = Orientation::default();
    let ext = vec![14, 6, 7, 13];
    for objective in [
        Objective::MaxMinAngle,
        Objective::MinElements,
        Objective::MaxMinElementAngle,
    ] {
        for curved in [false, true] {
            let curves = build::curves(&spec(curved), &ext).expect("curves");
            let fresh = variant_eval::choose_uncached(&PAIR, orient, &ext, &curves, objective, 1);
            let first = variant_eval::choose(&PAIR, orient, &ext, &curves, objective, 1);
            let again = variant_eval::choose(&PAIR, orient, &ext, &curves, objective, 1);
            assert_eq!(fresh, first, "{objective:?} curved={curved}");
            assert_eq!(first, again, "{objective:?} curved={curved}");
        }
        let straight = build::curves(&spec(false), &ext).expect("curves");
        let curved = build::curves(&spec(true), &ext).expect("curves");
        assert_eq!(
            variant_eval::choose(&PAIR, orient, &ext, &curved, objective, 1),
            variant_eval::choose_uncached(&PAIR, orient, &ext, &curved, objective, 1),
        );
        assert_eq!(
            variant_eval::choose(&PAIR, orient, &ext, &straight, objective, 1),
            variant_eval::choose_uncached(&PAIR, orient, &ext, &straight, objective, 1),
        );
    }
}
