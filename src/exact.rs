//! Exact fine-level solution (docs/design.md §4.4, §4.6).
//!
//! Iso-parametric smoothing of a fine all-quad mesh has as fixed point the
//! minimiser of E_fine = Σ_cells |D_c|², D_c = x0 − x1 + x2 − x3, with the
//! boundary nodes fixed. Each cell adds s sᵀ (s = (1, −1, 1, −1)) to the rows
//! of its free corners; pinned corners go to the right-hand side. The sparse
//! symmetric positive definite system (one matrix, x and y solved
//! separately) is solved by preconditioned conjugate gradients started from
//! the explicit mesh.
//!
//! At the solution the residual at node i is count_i · (x_i − t_i), with t_i
//! the smoothing target, so the stopping test "‖D⁻¹ r‖_∞ ≤ tol · h" is
//! exactly "the largest smoothing move is below tol × mean edge length".
//!
//! Everything is sequential and in a fixed order (no hashing, no threads),
//! so results are bit-for-bit reproducible.

use crate::mesh::Mesh;
use crate::smoothing;
use glam::DVec2;

const SIGN: [f64; 4] = [1.0, -1.0, 1.0, -1.0];

/// Preconditioner for the conjugate-gradient solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Preconditioner {
    /// Diagonal scaling (the diagonal is the incident-cell count).
    Jacobi,
    /// Symmetric Gauss–Seidel (SSOR with ω = 1).
    Ssor,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExactOptions {
    /// Stop when the largest smoothing move is ≤ `tol` × mean edge length
    /// (or at the round-off floor of the coordinates, whichever is larger).
    pub tol: f64,
    /// Upper bound on CG iterations per coordinate.
    pub max_iterations: usize,
    pub preconditioner: Preconditioner,
}

impl Default for ExactOptions {
    fn default() -> Self {
        ExactOptions {
            tol: 1e-13,
            max_iterations: 100_000,
            preconditioner: Preconditioner::Ssor,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct ExactResult {
    /// Exact node positions (boundary nodes unchanged).
    pub nodes: Vec<DVec2>,
    /// CG iterations: the larger of the x and y solves.
    pub iterations: usize,
    /// max over nodes |exact − explicit|.
    pub max_deviation: f64,
    /// Mean edge length of the explicit mesh (report
    /// `max_deviation / mean_edge_length` as `exact_deviation`).
    pub mean_edge_length: f64,
}

impl ExactResult {
    /// `max_deviation / mean_edge_length` (0 for an empty mesh).
    pub fn relative_deviation(&self) -> f64 {
        if self.mean_edge_length > 0.0 {
            self.max_deviation / self.mean_edge_length
        } else {
            0.0
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum ExactError {
    /// A cell refers to a node that does not exist.
    BadCell { cell: usize, node: u32 },
    /// An interior (non-boundary) node lies in no cell: the system is
    /// singular there.
    UnusedNode { node: u32 },
    /// A non-finite coordinate in the input or during the solve.
    NonFinite,
    /// The matrix turned out singular or indefinite (p·Ap ≤ 0).
    Breakdown { iterations: usize },
    /// CG did not reach the tolerance within the iteration bound.
    NoConvergence {
        iterations: usize,
        /// Largest smoothing move relative to the mean edge length.
        relative_move: f64,
    },
}

impl std::fmt::Display for ExactError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ExactError::BadCell { cell, node } => {
                write!(f, "cell {cell} refers to node {node}, which does not exist")
            }
            ExactError::UnusedNode { node } => write!(
                f,
                "interior node {node} is in no cell, so the fine system is singular"
            ),
            ExactError::NonFinite => write!(f, "non-finite coordinates in the fine solve"),
            ExactError::Breakdown { iterations } => write!(
                f,
                "the fine system is singular (conjugate gradients broke down after {iterations} iterations)"
            ),
            ExactError::NoConvergence {
                iterations,
                relative_move,
            } => write!(
                f,
                "the fine solve did not converge in {iterations} iterations (largest smoothing move {relative_move:e} × mean edge length)"
            ),
        }
    }
}

impl std::error::Error for ExactError {}

/// The fine system restricted to the free nodes, in CSR form.
struct Csr {
    /// Row start offsets (len = n + 1).
    start: Vec<usize>,
    col: Vec<u32>,
    val: Vec<f64>,
    /// Index of the diagonal entry of each row in `col`/`val`.
    diag: Vec<usize>,
}

impl Csr {
    fn n(&self) -> usize {
        self.diag.len()
    }

    fn mul(&self, x: &[f64], y: &mut [f64]) {
        for (i, yi) in y.iter_mut().enumerate() {
            let mut s = 0.0;
            for k in self.start[i]..self.start[i + 1] {
                s += self.val[k] * x[self.col[k] as usize];
            }
            *yi = s;
        }
    }

    /// z = M⁻¹ r for the chosen preconditioner.
    fn precondition(&self, p: Preconditioner, r: &[f64], z: &mut [f64]) {
        match p {
            Preconditioner::Jacobi => {
                for i in 0..self.n() {
                    z[i] = r[i] / self.val[self.diag[i]];
                }
            }
            Preconditioner::Ssor => {
                // M = (D + L) D⁻¹ (D + U): forward then backward sweep
                let n = self.n();
                for i in 0..n {
                    let mut s = r[i];
                    for k in self.start[i]..self.diag[i] {
                        s -= self.val[k] * z[self.col[k] as usize];
                    }
                    z[i] = s / self.val[self.diag[i]];
                }
                for i in (0..n).rev() {
                    let mut s = 0.0;
                    for k in self.diag[i] + 1..self.start[i + 1] {
                        s += self.val[k] * z[self.col[k] as usize];
                    }
                    z[i] -= s / self.val[self.diag[i]];
                }
            }
        }
    }
}

/// The assembled fine problem.
struct System {
    a: Csr,
    /// Node id of each unknown.
    free: Vec<u32>,
    /// Right-hand sides (x, y).
    b: [Vec<f64>; 2],
}

fn assemble(mesh: &Mesh, origin: DVec2) -> Result<System, ExactError> {
    let nn = mesh.nodes.len();
    for (ci, c) in mesh.cells.iter().enumerate() {
        for &v in c {
            if v as usize >= nn {
                return Err(ExactError::BadCell { cell: ci, node: v });
            }
        }
    }
    let boundary = mesh.boundary_flags();
    let mut count = vec![0u32; nn];
    for c in &mesh.cells {
        for &v in c {
            count[v as usize] += 1;
        }
    }
    let mut unknown = vec![u32::MAX; nn];
    let mut free = Vec::new();
    for i in 0..nn {
        if !boundary[i] {
            if count[i] == 0 {
                return Err(ExactError::UnusedNode { node: i as u32 });
            }
            unknown[i] = free.len() as u32;
            free.push(i as u32);
        }
    }
    let n = free.len();
    // triplets per row, in cell order; then sorted and merged per row
    let mut rows: Vec<Vec<(u32, f64)>> = vec![Vec::new(); n];
    let mut b = [vec![0.0; n], vec![0.0; n]];
    for c in &mesh.cells {
        let mut known = DVec2::ZERO;
        for (j, &v) in c.iter().enumerate() {
            if unknown[v as usize] == u32::MAX {
                known += SIGN[j] * (mesh.nodes[v as usize] - origin);
            }
        }
        for (i, &vi) in c.iter().enumerate() {
            let ui = unknown[vi as usize];
            if ui == u32::MAX {
                continue;
            }
            for (j, &vj) in c.iter().enumerate() {
                let uj = unknown[vj as usize];
                if uj != u32::MAX {
                    rows[ui as usize].push((uj, SIGN[i] * SIGN[j]));
                }
            }
            b[0][ui as usize] -= SIGN[i] * known.x;
            b[1][ui as usize] -= SIGN[i] * known.y;
        }
    }
    let mut start = Vec::with_capacity(n + 1);
    let mut col = Vec::new();
    let mut val = Vec::new();
    let mut diag = Vec::with_capacity(n);
    start.push(0);
    for (i, row) in rows.iter_mut().enumerate() {
        row.sort_by_key(|e| e.0);
        let mut d = usize::MAX;
        for &(j, v) in row.iter() {
            if col.len() > start[i] && col[col.len() - 1] == j {
                let last = val.len() - 1;
                val[last] += v;
            } else {
                if j as usize == i {
                    d = col.len();
                }
                col.push(j);
                val.push(v);
            }
        }
        // every free node is in a cell, so its diagonal exists
        diag.push(d);
        start.push(col.len());
    }
    Ok(System {
        a: Csr {
            start,
            col,
            val,
            diag,
        },
        free,
        b,
    })
}

/// Preconditioned CG on A x = b from the given start; stops when
/// max |r_i / a_ii| ≤ threshold. Returns the iteration count.
fn pcg(
    a: &Csr,
    b: &[f64],
    x: &mut [f64],
    p_kind: Preconditioner,
    threshold: f64,
    max_iterations: usize,
) -> Result<usize, ExactError> {
    let n = a.n();
    let mut r = vec![0.0; n];
    let mut z = vec![0.0; n];
    let mut p = vec![0.0; n];
    let mut q = vec![0.0; n];
    a.mul(x, &mut r);
    for i in 0..n {
        r[i] = b[i] - r[i];
    }
    let scaled_max = |r: &[f64]| -> f64 {
        (0..n)
            .map(|i| (r[i] / a.val[a.diag[i]]).abs())
            .fold(0.0, f64::max)
    };
    let mut worst = scaled_max(&r);
    if !worst.is_finite() {
        return Err(ExactError::NonFinite);
    }
    if worst <= threshold {
        return Ok(0);
    }
    a.precondition(p_kind, &r, &mut z);
    p.copy_from_slice(&z);
    let mut rz: f64 = r.iter().zip(&z).map(|(a, b)| a * b).sum();
    for it in 1..=max_iterations {
        a.mul(&p, &mut q);
        let pq: f64 = p.iter().zip(&q).map(|(a, b)| a * b).sum();
        if pq <= 0.0 || !pq.is_finite() {
            return Err(ExactError::Breakdown { iterations: it });
        }
        let alpha = rz / pq;
        for i in 0..n {
            x[i] += alpha * p[i];
            r[i] -= alpha * q[i];
        }
        worst = scaled_max(&r);
        if !worst.is_finite() {
            return Err(ExactError::NonFinite);
        }
        if worst <= threshold {
            return Ok(it);
        }
        a.precondition(p_kind, &r, &mut z);
        let rz_new: f64 = r.iter().zip(&z).map(|(a, b)| a * b).sum();
        let beta = rz_new / rz;
        rz = rz_new;
        for i in 0..n {
            p[i] = z[i] + beta * p[i];
        }
    }
    Err(ExactError::NoConvergence {
        iterations: max_iterations,
        relative_move: f64::NAN,
    })
}

/// The exact fine-level solution with default options (SSOR-PCG,
/// tolerance 1e-13 × mean edge length).
pub fn exact_solution(mesh: &Mesh) -> Result<ExactResult, ExactError> {
    exact_solution_with(mesh, &ExactOptions::default())
}

/// The exact fine-level solution, started from the explicit mesh.
pub fn exact_solution_with(mesh: &Mesh, opts: &ExactOptions) -> Result<ExactResult, ExactError> {
    if mesh.nodes.iter().any(|p| !p.is_finite()) {
        return Err(ExactError::NonFinite);
    }
    let h = mesh.mean_edge_length();
    // solve in coordinates relative to the bounding-box centre (round-off)
    let (lo, hi) = mesh.nodes.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let origin = if mesh.nodes.is_empty() {
        DVec2::ZERO
    } else {
        0.5 * (lo + hi)
    };
    let extent = if mesh.nodes.is_empty() {
        0.0
    } else {
        0.5 * (hi - lo).max_element()
    };
    let sys = assemble(mesh, origin)?;
    // the residual cannot be computed below a few ulps of the coordinates
    let threshold = (opts.tol * h).max(64.0 * f64::EPSILON * extent);
    let mut nodes = mesh.nodes.clone();
    let mut iterations = 0;
    for (d, b) in sys.b.iter().enumerate() {
        let mut x: Vec<f64> = sys
            .free
            .iter()
            .map(|&v| (mesh.nodes[v as usize] - origin)[d])
            .collect();
        let it = match pcg(
            &sys.a,
            b,
            &mut x,
            opts.preconditioner,
            threshold,
            opts.max_iterations,
        ) {
            Err(ExactError::NoConvergence { iterations, .. }) => {
                for (k, &v) in sys.free.iter().enumerate() {
                    nodes[v as usize][d] = x[k] + origin[d];
                }
                let m = smoothing::smoothing_targets(&nodes, &mesh.cells, &mesh.boundary_flags())
                    .iter()
                    .zip(&nodes)
                    .filter_map(|(t, p)| t.map(|t| (t - *p).length()))
                    .fold(0.0, f64::max);
                return Err(ExactError::NoConvergence {
                    iterations,
                    relative_move: if h > 0.0 { m / h } else { m },
                });
            }
            r => r?,
        };
        iterations = iterations.max(it);
        for (k, &v) in sys.free.iter().enumerate() {
            nodes[v as usize][d] = x[k] + origin[d];
        }
    }
    let max_deviation = nodes
        .iter()
        .zip(&mesh.nodes)
        .map(|(a, b)| (*a - *b).length())
        .fold(0.0, f64::max);
    Ok(ExactResult {
        nodes,
        iterations,
        max_deviation,
        mean_edge_length: h,
    })
}

/// A copy of `mesh` with the exact node positions, and the solve report.
pub fn exact_mesh(mesh: &Mesh) -> Result<(Mesh, ExactResult), ExactError> {
    let r = exact_solution(mesh)?;
    let mut out = mesh.clone();
    out.nodes.clone_from(&r.nodes);
    Ok((out, r))
}
