//! 3D core: the hex energy solve, the fill, and exactness (every interior
//! node of a straight, uniformly divided hex blocking is a fixed point of
//! 3D iso-parametric smoothing to 1e-12 × mean edge length).

use blkmesh::blocking::hex::structured;
use blkmesh::mesh::hex::fill;
use blkmesh::quality::hex::{max_smoothing_move, min_scaled_jacobian};
use blkmesh::solve::hex::solve_positions;
use blkmesh::solve::hex::stationarity_residual;
use glam::DVec3;

fn skewed() -> [DVec3; 8] {
    [
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(2.0, 0.1, -0.1),
        DVec3::new(2.2, 1.5, 0.2),
        DVec3::new(-0.1, 1.2, 0.0),
        DVec3::new(0.1, -0.2, 1.0),
        DVec3::new(1.9, 0.0, 1.3),
        DVec3::new(2.1, 1.4, 1.1),
        DVec3::new(0.2, 1.1, 0.9),
    ]
}

#[test]
fn single_box_fill_is_a_fixed_point() {
    let b = structured(skewed(), [&[5], &[4], &[3]], None);
    let pos = solve_positions(&b).unwrap();
    let m = fill(&b, &pos).unwrap();
    assert_eq!(m.cells.len(), 60);
    assert_eq!(m.nodes.len(), 6 * 5 * 4);
    let mv = max_smoothing_move(&m);
    assert!(mv < 1e-12 * m.mean_edge_length(), "move {mv}");
    assert!(min_scaled_jacobian(&m).1 == 0);
}

#[test]
fn two_by_two_by_two_solve_is_exact_and_needed() {
    let b = structured(skewed(), [&[2, 5], &[3, 1], &[4, 2]], None);
    let mut pos = solve_positions(&b).unwrap();
    assert!(stationarity_residual(&b, &pos) < 1e-12);
    let m = fill(&b, &pos).unwrap();
    assert_eq!(m.cells.len(), 7 * 4 * 6);
    assert_eq!(m.nodes.len(), 8 * 5 * 7);
    let h = m.mean_edge_length();
    let mv = max_smoothing_move(&m);
    println!("2x2x2 skewed: max smoothing move {mv:e}, mean edge {h}");
    assert!(mv < 1e-12 * h, "move {mv}");
    // perturb the free centre vertex: no longer a fixed point
    let c = b.vertex_id("v1_1_1").unwrap();
    pos[c.0 as usize] += DVec3::new(0.05, -0.03, 0.02);
    let m2 = fill(&b, &pos).unwrap();
    assert!(max_smoothing_move(&m2) > 1e-4);
}

#[test]
fn conformal_numbering_has_no_duplicate_nodes() {
    let b = structured(skewed(), [&[2, 3], &[1, 2], &[2, 2]], None);
    let pos = solve_positions(&b).unwrap();
    let m = fill(&b, &pos).unwrap();
    let h = m.mean_edge_length();
    let mut pts: Vec<_> = m
        .nodes
        .iter()
        .map(|p| {
            (
                (p.x / h * 1e6).round() as i64,
                (p.y / h * 1e6).round() as i64,
                (p.z / h * 1e6).round() as i64,
            )
        })
        .collect();
    let n = pts.len();
    pts.sort();
    pts.dedup();
    assert_eq!(pts.len(), n, "coincident nodes");
    // every node used
    let mut used = vec![false; n];
    for c in &m.cells {
        for &i in c {
            used[i as usize] = true;
        }
    }
    assert!(used.iter().all(|&u| u));
}

#[test]
fn extruded_pair_is_a_fixed_point_and_matches_the_extruded_blocking() {
    use blkmesh::build::{build, BlockSpec, Internal, Refinement};
    use blkmesh::mesh::extrude::{extrude_blocking, extrude_mesh, layer_levels};
    use blkmesh::template::{Orientation, PAIR};
    use glam::DVec2;
    let spec = BlockSpec {
        name: "B".into(),
        corners: vec![
            DVec2::ZERO,
            DVec2::new(1.0, 0.0),
            DVec2::new(1.1, 1.0),
            DVec2::new(0.0, 0.9),
        ],
        edges: vec![Default::default(); 4],
        edge_names: vec![String::new(); 4],
        edge_named: vec![false; 4],
        divisions: None,
        refinement: Some(Refinement {
            template: &PAIR,
            internal: Internal::Given(vec![4, 3, 1, 4, 3, 3]),
            orientation: Orientation::new(0, false, 4),
            exact: false,
        }),
    };
    let built = build(&spec, false).unwrap();
    let m2 = built.mesh.as_ref().unwrap();
    let z = layer_levels(0.0, 0.5, 4, 2.0);
    let m3 = extrude_mesh(m2, &z, [None, None]);
    assert_eq!(m3.cells.len(), 77 * 4);
    assert_eq!(m3.nodes.len(), m2.nodes.len() * 5);
    let mv = max_smoothing_move(&m3);
    println!("extruded pair: smoothing move {mv:e}");
    assert!(mv < 1e-12 * m3.mean_edge_length());
    assert_eq!(min_scaled_jacobian(&m3).1, 0);
    // the extruded blocking, filled, gives the same node set
    let hb = extrude_blocking(&built.blocking, &built.positions, &z);
    let pos = solve_positions(&hb).unwrap();
    let m3b = fill(&hb, &pos).unwrap();
    assert_eq!(m3b.cells.len(), m3.cells.len());
    let key = |p: &DVec3| {
        [
            (p.x * 1e9).round() as i64,
            (p.y * 1e9).round() as i64,
            (p.z * 1e9).round() as i64,
        ]
    };
    let mut a: Vec<_> = m3.nodes.iter().map(key).collect();
    let mut b: Vec<_> = m3b.nodes.iter().map(key).collect();
    a.sort();
    b.sort();
    assert_eq!(a, b);
}
