//! Arbitrary blockings: the global block-vertex solve (dense and sparse)
//! gives meshes that are fixed points of iso-parametric smoothing.

use blkmesh::smoothing::max_smoothing_move;
use blkmesh::user_blocking::{build_user, UserBlocking, UserBlockingError};
use blkmesh::DVec2;

/// An n × n grid of blocks on a square with a wavy interior guess.
fn grid(n: usize, dims: [u32; 2]) -> UserBlocking {
    let mut vertices = vec![];
    for j in 0..=n {
        for i in 0..=n {
            let (x, y) = (i as f64 / n as f64, j as f64 / n as f64);
            let interior = i > 0 && j > 0 && i < n && j < n;
            let wob = if interior {
                0.2 / n as f64 * ((7 * i + 3 * j) as f64).sin()
            } else {
                0.0
            };
            // a skewed outer boundary so the answer is not the guess
            vertices.push(DVec2::new(x + 0.3 * y + wob, y + 0.1 * x * x + wob));
        }
    }
    let id = |i: usize, j: usize| j * (n + 1) + i;
    let mut quads = vec![];
    for j in 0..n {
        for i in 0..n {
            quads.push([id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    let q = quads.len();
    UserBlocking {
        vertices,
        quads,
        dims: vec![dims; q],
        fixed: None,
    }
}

#[test]
fn dense_and_sparse_solves_give_smoothing_fixed_points() {
    for n in [3, 12] {
        // 4 and 121 interior vertices: the dense and the sparse path
        let p = build_user(&grid(n, [3, 2]), false).unwrap();
        assert_eq!(p.free, (n - 1) * (n - 1));
        let m = p.mesh.as_ref().unwrap();
        let r = max_smoothing_move(m) / m.mean_edge_length();
        assert!(r < 1e-11, "n = {n}: moves {r:e}");
        assert!(blkmesh::solve::stationarity_residual(&p.blocking, &p.positions) < 1e-11);
    }
}

#[test]
fn the_sparse_solve_gives_the_same_positions_in_any_elimination_order() {
    use blkmesh::solve::{solve_positions_ordered, stationarity_residual, SparseOrdering};
    // 361 free vertices: the sparse path
    let p = build_user(&grid(20, [3, 2]), true).unwrap();
    assert!(p.free > blkmesh::solve::DENSE_LIMIT);
    let natural = solve_positions_ordered(&p.blocking, SparseOrdering::Natural).unwrap();
    let amd = solve_positions_ordered(&p.blocking, SparseOrdering::Amd).unwrap();
    let diff = natural
        .iter()
        .zip(&amd)
        .map(|(a, b)| (*a - *b).length())
        .fold(0.0, f64::max);
    assert!(diff < 1e-12, "orders differ by {diff:e}");
    assert!(stationarity_residual(&p.blocking, &natural) < 1e-11);
    assert!(stationarity_residual(&p.blocking, &amd) < 1e-11);
    // what build_user placed is the AMD solve
    assert_eq!(p.positions, amd);
}

#[test]
fn a_curved_boundary_is_not_a_fixed_point_of_the_guess() {
    // the check can fail: skip the solve by fixing every vertex
    let mut g = grid(3, [3, 2]);
    g.fixed = Some((0..g.vertices.len()).collect());
    let p = build_user(&g, false).unwrap();
    let m = p.mesh.as_ref().unwrap();
    assert!(max_smoothing_move(m) / m.mean_edge_length() > 1e-3);
}

#[test]
fn inconsistent_input_is_reported() {
    let mut g = grid(2, [3, 2]);
    g.dims[1] = [4, 2];
    match build_user(&g, true) {
        Err(UserBlockingError::EdgeDivisions { a, b }) => assert_ne!(a.2, b.2),
        other => panic!("{other:?}"),
    }
    let mut g = grid(2, [3, 2]);
    g.quads[0] = [g.quads[0][0], g.quads[0][3], g.quads[0][2], g.quads[0][1]];
    assert!(matches!(
        build_user(&g, true),
        Err(UserBlockingError::Clockwise { quad: 0 })
    ));
    let mut g = grid(2, [3, 2]);
    g.quads[0][0] = 99;
    assert!(matches!(
        build_user(&g, true),
        Err(UserBlockingError::BadIndex { quad: 0, index: 99 })
    ));
}
