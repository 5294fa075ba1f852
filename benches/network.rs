//! A network of 100 × 100 blocks with 500 inserted transition templates
//! (five full rows of pair_apart, alternately 16→8 and 8→16): time to
//! resolve the chords and place every block, to solve all block vertices of
//! the merged blocking at once, and to fill the fine mesh. Run:
//! `cargo bench --bench network` (see bench/README.md for numbers).

use blkmesh::build::{BlockSpec, Internal, Objective, Refinement};
use blkmesh::edge_mesh::EdgeMesh;
use blkmesh::network::{self, NetworkOptions};
use blkmesh::template::{Orientation, PAIR_APART};
use blkmesh::{mesh, solve, DVec2};
use std::time::Instant;

fn specs(n: usize) -> Vec<BlockSpec> {
    let template_rows = [20usize, 40, 60, 80, 95];
    let mut out = Vec::with_capacity(n * n);
    for j in 0..n {
        for i in 0..n {
            let (x, y) = (i as f64, j as f64);
            let corners = vec![
                DVec2::new(x, y),
                DVec2::new(x + 1.0, y),
                DVec2::new(x + 1.0, y + 1.0),
                DVec2::new(x, y + 1.0),
            ];
            let t = template_rows.iter().position(|&r| r == j);
            let (divisions, refinement) = match t {
                // 16 below, 8 above (even), or 8 below, 16 above (odd)
                Some(k) => {
                    let up = k % 2 == 1;
                    let orientation = if up {
                        Orientation::new(2, false, 4)
                    } else {
                        Orientation::default()
                    };
                    let d = if up {
                        vec![8, 8, 16, 8]
                    } else {
                        vec![16, 8, 8, 8]
                    };
                    (
                        Some(d),
                        Some(Refinement {
                            template: &PAIR_APART,
                            internal: Internal::Choose {
                                objective: Objective::MaxMinAngle,
                                min: 1,
                            },
                            orientation,
                            exact: false,
                        }),
                    )
                }
                // one block per row and column chord carries the numbers
                None if i == 0 || j == 0 => {
                    let below = template_rows.iter().filter(|&&r| r < j).count();
                    let nx = if below % 2 == 1 { 8 } else { 16 };
                    (Some(vec![nx, 8, nx, 8]), None)
                }
                None => (None, None),
            };
            out.push(BlockSpec {
                name: format!("B{i}_{j}"),
                corners,
                edges: vec![EdgeMesh::default(); 4],
                edge_names: (0..4).map(|k| format!("edge{k}")).collect(),
                edge_named: vec![false; 4],
                divisions,
                refinement,
            });
        }
    }
    out
}

fn main() {
    let n = 100;
    let specs = specs(n);
    let t0 = Instant::now();
    let net = network::build(
        &specs,
        &NetworkOptions {
            mesh: false,
            ..Default::default()
        },
    )
    .expect("network");
    let t_place = t0.elapsed();
    let free = net
        .blocking
        .vertices
        .iter()
        .filter(|v| !v.is_boundary())
        .count();
    // median of 5 solves each, alternating: AMD order (what
    // `solve_positions` does) and vertex order (no fill-reducing order)
    let median = |mut v: Vec<std::time::Duration>| {
        v.sort();
        v[v.len() / 2]
    };
    let (mut amd, mut nat) = (vec![], vec![]);
    let mut positions = vec![];
    let mut natural = vec![];
    for _ in 0..5 {
        let t = Instant::now();
        positions = solve::solve_positions(&net.blocking).expect("solve");
        amd.push(t.elapsed());
        let t = Instant::now();
        natural = solve::solve_positions_ordered(&net.blocking, solve::SparseOrdering::Natural)
            .expect("solve");
        nat.push(t.elapsed());
    }
    let (t_solve, t_natural) = (median(amd), median(nat));
    let order_dev = positions
        .iter()
        .zip(&natural)
        .map(|(a, b)| (*a - *b).length())
        .fold(0.0, f64::max);
    let dev = positions
        .iter()
        .zip(&net.positions)
        .map(|(a, b)| (*a - *b).length())
        .fold(0.0, f64::max);
    let t2 = Instant::now();
    let m = mesh::fill(&net.blocking, &net.positions).expect("fill");
    let t_fill = t2.elapsed();
    println!("network {n}×{n} blocks, 500 pair_apart templates");
    println!(
        "  block vertices {}, free {free}, sub-blocks {}, elements {}, nodes {}",
        net.blocking.vertices.len(),
        net.blocking.sub_blocks.len(),
        m.cells.len(),
        m.nodes.len()
    );
    println!(
        "  chords + per-block placement (incl. choose): {:.3} s",
        t_place.as_secs_f64()
    );
    println!(
        "  one global block-vertex solve of the merged blocking: {:.3} s (max difference to per-block placement {dev:.1e})",
        t_solve.as_secs_f64()
    );
    println!(
        "  the same solve in vertex order instead of AMD order: {:.3} s (max difference {order_dev:.1e})",
        t_natural.as_secs_f64()
    );
    println!("  fine mesh fill: {:.3} s", t_fill.as_secs_f64());
}
