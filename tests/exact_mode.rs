//! Exact fine-level mode (DESIGN.md §2.2, §2.6): for straight uniform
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
        corners: CORNERS,
        edges,
        edge_names: ["e0".into(), "e1".into(), "e2".into(), "e3".into()],
        divisions: None,
        refinement: Some(Refinement {
            template: &PAIR,
            internal: Internal::Given(vec![4, 3, 1, 4, 3, 3]),
            orientation: Orientation::default(),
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
