//! Variant evaluations per second (one variant = instantiate + block-vertex
//! solve + min_block_angle), generic path vs `variant_eval` fast path, and
//! the naive alternative (fill the fine mesh and solve it to the smoothing
//! fixed point). Single thread, std::time::Instant. Run:
//! `cargo bench --bench variants`.

use blkmesh::blocking::Curve;
use blkmesh::build::{self, BlockSpec};
use blkmesh::divisions::{enumerate, Bounds};
use blkmesh::edge_mesh::{Distribution, EdgeMesh, Shape};
use blkmesh::exact::{exact_solution_with, ExactOptions};
use blkmesh::template::{Orientation, PAIR};
use blkmesh::variant_eval::{Outcome, VariantEvaluator};
use blkmesh::{mesh, quality, DVec2};
use std::hint::black_box;
use std::time::{Duration, Instant};

fn curves(ext: [u32; 4]) -> Vec<Curve> {
    let mut edges: Vec<EdgeMesh> = vec![EdgeMesh::default(); 4];
    edges[0].distribution = Distribution::Geometric { ratio: 2.0 };
    edges[2].shape = Shape::Arc {
        through: DVec2::new(1.0, 1.55),
    };
    let spec = BlockSpec {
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
    };
    build::curves(&spec, &ext).expect("curves")
}

fn variants(ext: [u32; 4], limit: usize) -> Vec<Vec<u32>> {
    let mut out = Vec::new();
    enumerate(&PAIR, &ext, Bounds { min: 1 }, &mut |n| {
        out.push(n.to_vec());
        out.len() < limit
    });
    out
}

/// Runs `f` over all variants, repeating until `min_time`; evaluations/s.
fn rate(vs: &[Vec<u32>], min_time: Duration, mut f: impl FnMut(&[u32]) -> f64) -> f64 {
    let start = Instant::now();
    let mut count = 0usize;
    let mut acc = 0.0;
    loop {
        for n in vs {
            acc += f(n);
        }
        count += vs.len();
        if start.elapsed() >= min_time {
            break;
        }
    }
    black_box(acc);
    count as f64 / start.elapsed().as_secs_f64()
}

fn generic(c: &[Curve]) -> impl FnMut(&[u32]) -> f64 + '_ {
    move |n| match build::place(&PAIR, n, Orientation::default(), c) {
        Ok(p) => quality::min_block_angle(&p.blocking, &p.positions),
        Err(_) => 0.0,
    }
}

/// Naive: fill the fine mesh and solve it to the smoothing fixed point.
fn naive(c: &[Curve], n: &[u32], max_iterations: usize) -> (f64, usize, bool) {
    let t = Instant::now();
    let mut it = 0;
    let mut converged = false;
    if let Ok(p) = build::place(&PAIR, n, Orientation::default(), c) {
        if let Ok(m) = mesh::fill(&p.blocking, &p.positions) {
            let opts = ExactOptions {
                tol: 1e-10,
                max_iterations,
                ..ExactOptions::default()
            };
            match exact_solution_with(&m, &opts) {
                Ok(r) => {
                    it = r.iterations;
                    converged = true;
                    black_box(r.nodes);
                }
                Err(_) => it = max_iterations,
            }
        }
    }
    (t.elapsed().as_secs_f64(), it, converged)
}

fn main() {
    let min_time = Duration::from_secs(2);
    for (ext, limit, naive_count, naive_max_it) in [
        ([14, 6, 7, 13], usize::MAX, 5, 100_000),
        ([400, 200, 250, 350], 200_000, 1, 300),
    ] {
        let c = curves(ext);
        let vs = variants(ext, limit);
        println!(
            "N = {ext:?}: {} variants (curved fig17-like edges)",
            vs.len()
        );
        let g = rate(&vs, min_time, generic(&c));
        let mut ev = VariantEvaluator::new(&PAIR, Orientation::default(), &c);
        let f = rate(&vs, min_time, |n| match ev.evaluate(n) {
            Outcome::Scored(s) => s,
            _ => 0.0,
        });
        println!("  generic  place + min_block_angle : {g:>12.0} variants/s");
        println!(
            "  fast     variant_eval            : {f:>12.0} variants/s  ({:.1}x generic)",
            f / g
        );
        let step = (vs.len() / naive_count).max(1);
        let mut total = 0.0;
        let mut runs = 0;
        let mut all_converged = true;
        for n in vs.iter().step_by(step).take(naive_count) {
            let (t, it, ok) = naive(&c, n, naive_max_it);
            println!(
                "  naive    {n:?}: fill + fine solve {t:.4} s, {it} CG iterations{}",
                if ok {
                    ""
                } else {
                    " (NOT converged: lower bound)"
                }
            );
            all_converged &= ok;
            total += t;
            runs += 1;
        }
        let naive_rate = runs as f64 / total;
        println!(
            "  naive    fill + fine solve       : {naive_rate:>12.3} variants/s{}; fast/naive = {:.0}x, generic/naive = {:.0}x",
            if all_converged { "" } else { " (upper bound)" },
            f / naive_rate,
            g / naive_rate
        );
    }
}
