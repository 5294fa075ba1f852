//! Exact fine-level mode (docs/design.md §4.5, §4.6): for straight uniform
//! blocks the explicit mesh already is the fine fixed point; for graded or
//! curved blocks it is not, and the exact solution is.

use blkmesh::build::{build, BlockSpec, Internal, Refinement};
use blkmesh::edge_mesh::{Distribution, EdgeMesh, Shape};
use blkmesh::exact::{
    exact_mesh, exact_solution, exact_solution_with, ExactOptions, Preconditioner,
};
use blkmesh::mesh::Mesh;
use blkmesh::smoothing::max_smoothing_move;
use blkmesh::template::{Orientation, PAIR};
use blkmesh::DVec2;

const CORNERS: [DVec2; 4] = [
    DVec2::new(0.0, 0.0),
    DVec2::new(2.0, 0.2),
    DVec2::new(1.8, 1.6),
    DVec2::new(0.1, 1.1),
];

fn pair_mesh(edges: [EdgeMesh; 4]) -> Mesh {
    let spec = BlockSpec {
        name: "B".into(),
        corners: CORNERS.to_vec(),
        edges: edges.to_vec(),
        edge_names: vec!["e0".into(), "e1".into(), "e2".into(), "e3".into()],
        edge_named: vec![false; 4],
        divisions: None,
        refinement: Some(Refinement {
            template: &PAIR,
            internal: Internal::Given(vec![4, 3, 1, 4, 3, 3]),
            orientation: Orientation::default(),
            exact: false,
        }),
    };
    build(&spec, false)
        .expect("build")
        .mesh
        .expect("mesh in full mode")
}

fn fig17_mesh() -> Mesh {
    pair_mesh([
        EdgeMesh {
            shape: Shape::Line,
            distribution: Distribution::Geometric { ratio: 2.0 },
        },
        EdgeMesh::default(),
        EdgeMesh {
            shape: Shape::Arc {
                through: DVec2::new(1.0, 1.55),
            },
            distribution: Distribution::Uniform,
        },
        EdgeMesh::default(),
    ])
}

#[test]
fn straight_uniform_pair_is_already_exact() {
    let mesh = pair_mesh(Default::default());
    let r = exact_solution(&mesh).expect("exact");
    let rel = r.relative_deviation();
    println!("straight: iterations {} deviation {rel:e}", r.iterations);
    assert!(rel < 1e-12, "deviation {rel:e}");
}

#[test]
fn graded_arc_block_exact_is_a_fixed_point() {
    let mesh = fig17_mesh();
    let h = mesh.mean_edge_length();
    let explicit_move = max_smoothing_move(&mesh) / h;
    let (exact, r) = exact_mesh(&mesh).expect("exact");
    let exact_move = max_smoothing_move(&exact) / h;
    println!(
        "fig17: iterations {} exact_deviation {:e} explicit move {explicit_move:e} exact move {exact_move:e}",
        r.iterations,
        r.relative_deviation()
    );
    assert!(r.max_deviation > 0.0);
    assert!(explicit_move > 1e-6, "{explicit_move:e}");
    assert!(exact_move < 1e-10, "{exact_move:e}");
    // boundary untouched, topology unchanged
    let b = mesh.boundary_flags();
    for (i, p) in mesh.nodes.iter().enumerate() {
        if b[i] {
            assert_eq!(*p, exact.nodes[i]);
        }
    }
    assert_eq!(exact.cells, mesh.cells);
}

#[test]
fn preconditioners_agree_and_are_deterministic() {
    let mesh = fig17_mesh();
    let mut results = Vec::new();
    for p in [Preconditioner::Jacobi, Preconditioner::Ssor] {
        let r = exact_solution_with(
            &mesh,
            &ExactOptions {
                preconditioner: p,
                ..ExactOptions::default()
            },
        )
        .expect("exact");
        println!("{p:?}: {} iterations", r.iterations);
        results.push(r);
    }
    for (a, b) in results[0].nodes.iter().zip(&results[1].nodes) {
        assert!((*a - *b).length() < 1e-11 * results[0].mean_edge_length);
    }
    let again = exact_solution(&mesh).expect("exact");
    assert_eq!(again, results[1]);
}

#[test]
fn interior_node_in_no_cell_is_an_error() {
    let mut mesh = pair_mesh(Default::default());
    mesh.nodes.push(DVec2::new(0.5, 0.5));
    assert!(matches!(
        exact_solution(&mesh),
        Err(blkmesh::exact::ExactError::UnusedNode { .. })
    ));
}

#[test]
fn straight_uniform_pair_recovered_from_perturbed_start() {
    let mesh = pair_mesh(Default::default());
    let h = mesh.mean_edge_length();
    let b = mesh.boundary_flags();
    let mut start = mesh.clone();
    for (i, p) in start.nodes.iter_mut().enumerate() {
        if !b[i] {
            let k = i as f64;
            *p += 0.2 * h * DVec2::new((1.7 * k).sin(), (2.3 * k).cos());
        }
    }
    let r = exact_solution(&start).expect("exact");
    assert!(r.iterations > 0);
    for (a, e) in r.nodes.iter().zip(&mesh.nodes) {
        assert!(
            (*a - *e).length() < 1e-10 * h,
            "{:e}",
            (*a - *e).length() / h
        );
    }
}

/// A property found while wiring `exact`: writing any fine mesh as the
/// bilinear fill of its block vertices plus a correction that vanishes at
/// them, the cross term of the energy telescopes to zero in every
/// sub-block, so the fine energy splits into E_block(vertices) + E(correction).
/// Hence the exact solution keeps the explicit block-vertex positions even
/// on curved and graded blocks; only the other fine nodes move.
#[test]
fn exact_solution_keeps_the_explicit_block_vertices() {
    let mut s = blkmesh::eval::Session::new(blkmesh::eval::Options::default());
    let d = s.run_source(
        "block E = quad((0, 0), (2, 0.2), (1.8, 1.6), (0.1, 1.1))\n\
         edge E[0] = graded(1.5)\nedge E[1] = arc((2.05, 0.9))\nedge E[2] = arc((1.0, 1.55))\n\
         refine E with pair(n = [4, 3, 1, 4, 3, 3]) exact\n\
         block X = quad((0, 0), (2, 0.2), (1.8, 1.6), (0.1, 1.1))\n\
         edge X[0] = graded(1.5)\nedge X[1] = arc((2.05, 0.9))\nedge X[2] = arc((1.0, 1.55))\n\
         refine X with pair(n = [4, 3, 1, 4, 3, 3])",
    );
    assert!(d.is_empty(), "{d:?}");
    let e = s.built("E").unwrap();
    let x = s.built("X").unwrap();
    let (me, mx) = (e.mesh.as_ref().unwrap(), x.mesh.as_ref().unwrap());
    let (dev, _) = e.exact.unwrap();
    assert!(dev > 0.05, "the fine nodes do move: {dev}");
    let nv = e.blocking.vertices.len();
    let scale = mx.mean_edge_length();
    for i in 0..nv {
        let d = (me.nodes[i] - mx.nodes[i]).length();
        assert!(d < 1e-10 * scale, "block vertex {i} moved by {d:e}");
    }
    let moved = (nv..mx.nodes.len())
        .filter(|&i| (me.nodes[i] - mx.nodes[i]).length() > 1e-6 * scale)
        .count();
    assert!(moved > 10, "only {moved} fine nodes moved");
}
