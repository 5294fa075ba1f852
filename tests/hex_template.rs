//! The paper's 3D template (Fig. 16, docs/design.md §8.2–§8.3): edge divisions,
//! 14 hexes, exactness in 3D, conformity, validity, and the three pair
//! faces equal to the 2D `pair` meshes.

use blkmesh::build::{build, BlockSpec, Internal, Refinement};
use blkmesh::mesh::hex::{fill, HexMesh};
use blkmesh::quality::hex::{max_smoothing_move, min_scaled_jacobian, quality};
use blkmesh::solve::hex::solve_positions;
use blkmesh::solve::hex::stationarity_residual;
use blkmesh::template::hex::{Pair3d, Pair3dError};
use blkmesh::template::{Orientation, PAIR};
use glam::{DVec2, DVec3};

fn unit() -> [DVec3; 8] {
    blkmesh::blocking::hex::CORNER_STU.map(|c| DVec3::new(c[0] as f64, c[1] as f64, c[2] as f64))
}

fn box3(l: [f64; 3]) -> [DVec3; 8] {
    unit().map(|p| p * DVec3::from(l))
}

fn make(
    n: &[u32],
    corners: [DVec3; 8],
) -> (blkmesh::blocking::hex::HexBlocking, Vec<DVec3>, HexMesh) {
    let p = Pair3d::from_numbers(n).unwrap();
    let b = p.blocking(corners, None);
    let pos = solve_positions(&b).unwrap();
    let m = fill(&b, &pos).unwrap();
    (b, pos, m)
}

#[test]
fn edge_divisions_follow_design_2_5() {
    let p = Pair3d::from_numbers(&[2, 3, 4, 5, 6, 7, 3]).unwrap();
    let n = p.external();
    // x: edges 0 (through O), 2, 4, 6; y: 3, 1, 5, 7; z: 8, 9, 10, 11
    assert_eq!(n, [10, 9, 7, 12, 7, 9, 7, 9, 14, 11, 11, 11]);
    // the hex dims (from midpoint subdivision) span exactly the curve
    // indices of docs/design.md §8.3 (fill checks every edge along every host edge)
    let b = p.blocking(unit(), None);
    assert_eq!(b.hexes.len(), 14);
    assert_eq!(b.vertices.len(), 41);
    b.check_curve_spans().unwrap();
    b.check_faces().unwrap();
    for (e, c) in b.curves.iter().enumerate() {
        assert_eq!(c.nodes.len() as u32 - 1, n[e]);
    }
    // family: every member reproduces N; the given one is in it
    let fam = Pair3d::family(&n).unwrap();
    assert_eq!(fam.len(), 6 * 8 * 10 * 2);
    assert!(fam.contains(&p));
    assert!(fam.iter().all(|q| q.external() == n));
}

#[test]
fn infeasible_divisions_are_explained() {
    let mut n = Pair3d::from_numbers(&[2, 3, 4, 5, 6, 7, 3])
        .unwrap()
        .external();
    n[8] += 1;
    match Pair3d::family(&n) {
        Err(Pair3dError::Infeasible { reason, nearest }) => {
            assert!(reason.contains("excesses"), "{reason}");
            assert!(Pair3d::family(&nearest).is_ok());
        }
        other => panic!("{other:?}"),
    }
    n[4] += 1;
    assert!(matches!(
        Pair3d::family(&n),
        Err(Pair3dError::Infeasible { .. })
    ));
    assert!(matches!(
        Pair3d::from_numbers(&[1, 1, 1]),
        Err(Pair3dError::Count(3))
    ));
}

#[test]
fn pair3d_is_exact_valid_and_conformal() {
    for (n, c) in [
        (vec![4, 3, 3, 3, 4, 3, 4], box3([1.0, 1.0, 1.0])),
        (vec![2, 3, 4, 5, 6, 7, 3], box3([2.0, 1.0, 1.5])),
        (vec![3, 3, 3, 2, 2, 2, 2, 5], unit()),
    ] {
        let (b, pos, m) = make(&n, c);
        assert!(stationarity_residual(&b, &pos) < 1e-12);
        let p = Pair3d::from_numbers(&n).unwrap();
        let els: u64 = b.hexes.iter().map(|h| h.elements()).sum();
        assert_eq!(m.cells.len() as u64, els);
        let h = m.mean_edge_length();
        let mv = max_smoothing_move(&m);
        println!(
            "pair3d n={n:?} N={:?}: {} hexes, {} nodes, smoothing move {mv:e} (mean edge {h:.4})",
            p.external(),
            m.cells.len(),
            m.nodes.len()
        );
        assert!(mv < 1e-12 * h, "move {mv}");
        let (sj, bad) = min_scaled_jacobian(&m);
        assert_eq!(bad, 0, "inverted hexes");
        assert!(sj > 0.0);
        let q = quality(&m);
        println!(
            "  min scaled Jacobian {sj:.4}, max non-orthogonality {:.2}°, max skewness {:.3}",
            q.max_non_orthogonality, q.max_skewness
        );
        // conformal: every internal fine face shared by exactly two cells,
        // boundary faces exactly on the box surface
        let mut faces = std::collections::HashMap::new();
        for cell in &m.cells {
            for f in blkmesh::quality::hex::OUTWARD_FACES {
                let mut k = f.map(|i| cell[i]);
                k.sort_unstable();
                *faces.entry(k).or_insert(0) += 1;
            }
        }
        let lmax = c[6];
        for (k, cnt) in faces {
            assert!(cnt <= 2);
            if cnt == 1 {
                let on_surface = (0..3).any(|d| {
                    k.iter().all(|&i| m.nodes[i as usize][d].abs() < 1e-12)
                        || k.iter()
                            .all(|&i| (m.nodes[i as usize][d] - lmax[d]).abs() < 1e-12)
                });
                assert!(on_surface, "hanging face {k:?}");
            }
        }
    }
}

fn pair2d(n: [u32; 6], w: f64, h: f64) -> Vec<DVec2> {
    let spec = BlockSpec {
        name: "F".into(),
        corners: vec![
            DVec2::ZERO,
            DVec2::new(w, 0.0),
            DVec2::new(w, h),
            DVec2::new(0.0, h),
        ],
        edges: vec![Default::default(); 4],
        edge_names: vec![String::new(); 4],
        edge_named: vec![false; 4],
        divisions: None,
        refinement: Some(Refinement {
            template: &PAIR,
            internal: Internal::Given(n.to_vec()),
            orientation: Orientation::new(0, false, 4),
            exact: false,
        }),
    };
    build(&spec, false).unwrap().mesh.unwrap().nodes
}

fn sorted(mut v: Vec<[i64; 2]>) -> Vec<[i64; 2]> {
    v.sort();
    v
}

#[test]
fn pair_faces_equal_the_2d_template() {
    let l = [2.0, 1.0, 1.5];
    let p = Pair3d::from_numbers(&[2, 3, 4, 5, 6, 7, 2, 3]).unwrap();
    let (_, _, m) = make(&[2, 3, 4, 5, 6, 7, 2, 3], box3(l));
    let key = |a: f64, b: f64| [(a * 1e9).round() as i64, (b * 1e9).round() as i64];
    // face d = 0 with its axes (a, b)
    for (d, a, b) in [(2usize, 0usize, 1usize), (1, 0, 2), (0, 1, 2)] {
        let n2 = [p.t[a], p.t[b], p.cut[0], p.cut[1], p.s[a], p.s[b]];
        let face2 = pair2d(n2, l[a], l[b]);
        let face3: Vec<[i64; 2]> = m
            .nodes
            .iter()
            .filter(|x| x[d].abs() < 1e-13)
            .map(|x| key(x[a], x[b]))
            .collect();
        let f2: Vec<[i64; 2]> = face2.iter().map(|x| key(x.x, x.y)).collect();
        assert_eq!(sorted(face3), sorted(f2), "face {d}");
        // exact comparison to 1e-12
        let mut a3: Vec<DVec2> = m
            .nodes
            .iter()
            .filter(|x| x[d].abs() < 1e-13)
            .map(|x| DVec2::new(x[a], x[b]))
            .collect();
        let mut a2 = face2.clone();
        let ord = |u: &DVec2, v: &DVec2| key(u.x, u.y).cmp(&key(v.x, v.y));
        a3.sort_by(ord);
        a2.sort_by(ord);
        let dmax = a3
            .iter()
            .zip(&a2)
            .map(|(u, v)| (*u - *v).length())
            .fold(0.0, f64::max);
        println!(
            "pair face {d}: {} nodes, max distance to the 2D pair mesh {dmax:e}",
            a3.len()
        );
        assert!(dmax < 1e-12);
    }
}

/// Face-interior boundary vertices whose boundary valence is not 4.
fn singular_on_boundary(b: &blkmesh::blocking::hex::HexBlocking) -> usize {
    let quads = b.boundary_quads();
    let mut count = vec![0u32; b.vertices.len()];
    for (c, _) in &quads {
        for v in c {
            count[v.0 as usize] += 1;
        }
    }
    (0..b.vertices.len())
        .filter(|&i| b.vertices[i].on_curves.is_empty() && count[i] > 0 && count[i] != 4)
        .count()
}

#[test]
fn symmetric_patterns_confine_the_refinement() {
    use blkmesh::template::patterns::mirror_union;
    let p = Pair3d::from_numbers(&[3, 2, 2, 2, 3, 2, 3]).unwrap();
    let mut b = p.blocking(unit(), None);
    let mut pos = solve_positions(&b).unwrap();
    let mut expect = vec![6usize];
    assert_eq!(singular_on_boundary(&b), 6);
    for (axis, singular) in [(0usize, 8usize), (1, 8), (2, 0)] {
        let (u, r) = mirror_union(&b, &pos, axis, 0.0, 1e-12);
        b = u;
        pos = blkmesh::solve::hex::solve_positions_near(&b, Some(&r)).unwrap();
        let m = fill(&b, &pos).unwrap();
        let mv = max_smoothing_move(&m);
        let (sj, bad) = min_scaled_jacobian(&m);
        println!(
            "{} blocks: {} hexes, {} boundary singular points, smoothing move {mv:e}, min scaled Jacobian {sj:.4}",
            b.hexes.len() / 14,
            m.cells.len(),
            singular_on_boundary(&b)
        );
        assert_eq!(bad, 0);
        assert!(mv < 1e-12 * m.mean_edge_length());
        assert_eq!(singular_on_boundary(&b), singular);
        expect.push(singular);
    }
}
