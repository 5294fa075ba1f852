//! The global block-vertex solve of a large user blocking (`blocking(...)`):
//! a k × k grid of blocks on a skewed square, every interior vertex free,
//! numbered row by row or in a scattered (shuffled) order as a blocking
//! converted from another tool may be. The sparse Cholesky eliminates the
//! free vertices in vertex order (`Natural`) or in approximate minimum
//! degree order (`Amd`, what `solve_positions` uses); both run here side by
//! side on the same blocking. Run: `cargo bench --bench blocking` (see
//! bench/README.md for numbers).

use blkmesh::solve::{solve_positions_ordered, stationarity_residual, SparseOrdering};
use blkmesh::user_blocking::{build_user, UserBlocking};
use blkmesh::DVec2;
use std::time::{Duration, Instant};

/// k × k blocks, vertex numbers permuted by a fixed pseudo-random shuffle
/// when `shuffled`.
fn grid(k: usize, shuffled: bool) -> UserBlocking {
    let n = (k + 1) * (k + 1);
    let mut number: Vec<usize> = (0..n).collect();
    if shuffled {
        let mut seed = 12345u64;
        for i in (1..n).rev() {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            number.swap(i, (seed >> 33) as usize % (i + 1));
        }
    }
    let mut vertices = vec![DVec2::ZERO; n];
    for j in 0..=k {
        for i in 0..=k {
            let (x, y) = (i as f64 / k as f64, j as f64 / k as f64);
            let interior = i > 0 && j > 0 && i < k && j < k;
            let wob = if interior {
                0.2 / k as f64 * ((7 * i + 3 * j) as f64).sin()
            } else {
                0.0
            };
            vertices[number[j * (k + 1) + i]] =
                DVec2::new(x + 0.3 * y + wob, y + 0.1 * x * x + wob);
        }
    }
    let id = |i: usize, j: usize| number[j * (k + 1) + i];
    let mut quads = vec![];
    for j in 0..k {
        for i in 0..k {
            quads.push([id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    let q = quads.len();
    UserBlocking {
        vertices,
        quads,
        dims: vec![[2, 2]; q],
        fixed: None,
    }
}

/// Median of `runs` solves (at least one; fewer when one takes long).
fn time(runs: usize, mut f: impl FnMut() -> Vec<DVec2>) -> (Duration, Vec<DVec2>) {
    let mut times = vec![];
    let mut out = vec![];
    for _ in 0..runs {
        let t = Instant::now();
        out = f();
        times.push(t.elapsed());
        if times.iter().sum::<Duration>() > Duration::from_secs(5) {
            break;
        }
    }
    times.sort();
    (times[times.len() / 2], out)
}

fn main() {
    println!("| blocks | free vertices | numbering | natural order | AMD order | speed-up | max difference | stationarity residual natural / AMD |");
    println!("|---|---|---|---|---|---|---|---|");
    for (k, shuffled) in [
        (60, false),
        (60, true),
        (120, false),
        (120, true),
        (200, false),
        (200, true),
        (300, false),
    ] {
        let placed = build_user(&grid(k, shuffled), true).expect("a valid blocking");
        let b = &placed.blocking;
        let solve = |o| solve_positions_ordered(b, o).expect("solve");
        // the natural order on a scattered numbering is nearly dense:
        // measured only where it takes seconds, not hours
        let natural = (!shuffled || k <= 60).then(|| time(3, || solve(SparseOrdering::Natural)));
        let (t_amd, amd) = time(5, || solve(SparseOrdering::Amd));
        let residual = |x: &[DVec2]| format!("{:.1e}", stationarity_residual(b, x));
        let (t_nat, diff, r_nat) = match &natural {
            Some((t, x)) => (
                format!("{:.3} s", t.as_secs_f64()),
                x.iter()
                    .zip(&amd)
                    .map(|(a, b)| (*a - *b).length())
                    .fold(0.0, f64::max),
                residual(x),
            ),
            None => ("(not run)".into(), f64::NAN, "–".into()),
        };
        let speedup = natural
            .as_ref()
            .map(|(t, _)| format!("{:.1}×", t.as_secs_f64() / t_amd.as_secs_f64()))
            .unwrap_or_default();
        println!(
            "| {k} × {k} | {} | {} | {t_nat} | {:.3} s | {speedup} | {diff:.1e} | {r_nat} / {} |",
            placed.free,
            if shuffled { "shuffled" } else { "row by row" },
            t_amd.as_secs_f64(),
            residual(&amd)
        );
    }
}
