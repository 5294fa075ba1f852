//! The block-vertex solve (docs/design.md §4.2).
//!
//! Block-vertex positions minimise E = Σ_q w_q |D_q|², D_q = x0 − x1 + x2 − x3,
//! w_q = 1/(a_q b_q), with boundary vertices pinned to their edge-mesh nodes.
//! Each quad adds w_q s sᵀ (s = (1, −1, 1, −1)) to the normal matrix, so the
//! system is symmetric; one solve places every interior block vertex of any
//! blocking at once. For straight, uniformly divided edges the bilinear fill
//! of these sub-blocks is the fixed point of fine-level iso-parametric
//! smoothing.

use crate::blocking::{Blocking, VertexId};
use glam::DVec2;
use nalgebra::DMatrix;

const SIGN: [f64; 4] = [1.0, -1.0, 1.0, -1.0];

#[derive(Debug, Clone, PartialEq)]
pub enum SolveError {
    /// The normal matrix is singular: some interior vertices are not tied to
    /// the boundary by any sub-block with non-zero weight.
    Singular { free: Vec<VertexId> },
}

/// The order in which the sparse Cholesky (more than [`DENSE_LIMIT`]
/// unknowns) eliminates the free vertices.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SparseOrdering {
    /// Free vertices in vertex order (as numbered by the caller; a user
    /// blocking in a scattered order fills the factor almost completely).
    Natural,
    /// Approximate minimum degree (the `amd` crate, a port of SuiteSparse's
    /// AMD): little fill in any vertex numbering.
    Amd,
}

/// Positions of all block vertices: pinned ones from the curves, free ones
/// from the energy minimum.
pub fn solve_positions(blocking: &Blocking) -> Result<Vec<DVec2>, SolveError> {
    solve_positions_ordered(blocking, SparseOrdering::Amd)
}

/// [`solve_positions`] with the given elimination order of a sparse solve
/// (benchmarks compare them; up to [`DENSE_LIMIT`] unknowns it is unused).
pub fn solve_positions_ordered(
    blocking: &Blocking,
    ordering: SparseOrdering,
) -> Result<Vec<DVec2>, SolveError> {
    let nv = blocking.vertices.len();
    let mut pos = vec![DVec2::ZERO; nv];
    // unknown index of each free vertex
    let mut unknown = vec![usize::MAX; nv];
    let mut free = Vec::new();
    for (i, p) in pos.iter_mut().enumerate() {
        match blocking.pinned(VertexId(i as u32)) {
            Some(x) => *p = x,
            None => {
                unknown[i] = free.len();
                free.push(VertexId(i as u32));
            }
        }
    }
    if free.is_empty() {
        return Ok(pos);
    }
    let nf = free.len();
    // assemble: each quad adds w s sᵀ over its free corners
    let mut entries: Vec<(usize, usize, f64)> = Vec::new();
    let mut rhs = vec![DVec2::ZERO; nf];
    for sb in &blocking.sub_blocks {
        let dims = sb.dims[0] as f64 * sb.dims[1] as f64;
        if dims == 0.0 {
            continue;
        }
        let w = 1.0 / dims;
        let mut known = DVec2::ZERO; // Σ over pinned corners of s_j x_j
        for (j, c) in sb.corners.iter().enumerate() {
            if unknown[c.0 as usize] == usize::MAX {
                known += SIGN[j] * pos[c.0 as usize];
            }
        }
        for (i, ci) in sb.corners.iter().enumerate() {
            let ui = unknown[ci.0 as usize];
            if ui == usize::MAX {
                continue;
            }
            for (j, cj) in sb.corners.iter().enumerate() {
                let uj = unknown[cj.0 as usize];
                if uj != usize::MAX {
                    entries.push((ui, uj, w * SIGN[i] * SIGN[j]));
                }
            }
            rhs[ui] -= w * SIGN[i] * known;
        }
    }
    let solution = if nf <= DENSE_LIMIT {
        solve_dense(nf, &entries, &rhs)
    } else {
        solve_sparse(nf, &entries, &rhs, ordering)
    }
    .ok_or(SolveError::Singular { free: free.clone() })?;
    for (k, v) in free.iter().enumerate() {
        pos[v.0 as usize] = solution[k];
    }
    Ok(pos)
}

/// Up to this many unknowns a dense Cholesky is fastest.
pub const DENSE_LIMIT: usize = 64;

fn solve_dense(nf: usize, entries: &[(usize, usize, f64)], rhs: &[DVec2]) -> Option<Vec<DVec2>> {
    let mut a = DMatrix::<f64>::zeros(nf, nf);
    for &(i, j, v) in entries {
        a[(i, j)] += v;
    }
    let chol = a.cholesky()?;
    // Cholesky succeeds on nearly singular matrices; guard the pivot ratio.
    let l = chol.l();
    let diag: Vec<f64> = (0..nf).map(|i| l[(i, i)]).collect();
    let dmax = diag.iter().cloned().fold(0.0, f64::max);
    let dmin = diag.iter().cloned().fold(f64::INFINITY, f64::min);
    if dmin.is_nan() || dmin <= 1e-7 * dmax {
        return None;
    }
    Some(to_points(&chol.solve(&rhs_matrix(rhs))))
}

/// Elimination order of the symmetric matrix with the pattern of `entries`:
/// `order[k]` is the unknown eliminated k-th. Natural order where AMD
/// refuses the pattern or does not return a permutation.
fn elimination_order(
    nf: usize,
    entries: &[(usize, usize, f64)],
    ordering: SparseOrdering,
) -> Vec<usize> {
    let natural: Vec<usize> = (0..nf).collect();
    if ordering == SparseOrdering::Natural {
        return natural;
    }
    // the pattern in compressed columns, rows sorted, duplicates merged
    let mut pattern: Vec<(usize, usize)> = entries.iter().map(|&(i, j, _)| (j, i)).collect();
    pattern.sort_unstable();
    pattern.dedup();
    let mut col_start = vec![0usize; nf + 1];
    for &(j, _) in &pattern {
        col_start[j + 1] += 1;
    }
    for j in 0..nf {
        col_start[j + 1] += col_start[j];
    }
    let rows: Vec<usize> = pattern.iter().map(|&(_, i)| i).collect();
    let Ok((order, _, _)) = amd::order(nf, &col_start, &rows, &amd::Control::default()) else {
        return natural;
    };
    let mut seen = vec![false; nf];
    let is_permutation = order.len() == nf
        && order
            .iter()
            .all(|&i| i < nf && !std::mem::replace(&mut seen[i], true));
    if is_permutation {
        order
    } else {
        natural
    }
}

/// Sparse Cholesky for large blockings (networks of thousands of blocks,
/// user blockings with many free vertices), of the matrix permuted into
/// `ordering`'s elimination order.
fn solve_sparse(
    nf: usize,
    entries: &[(usize, usize, f64)],
    rhs: &[DVec2],
    ordering: SparseOrdering,
) -> Option<Vec<DVec2>> {
    use nalgebra_sparse::{factorization::CscCholesky, CooMatrix, CscMatrix};
    let order = elimination_order(nf, entries, ordering);
    // position of each unknown in the elimination order
    let mut at = vec![0usize; nf];
    for (k, &i) in order.iter().enumerate() {
        at[i] = k;
    }
    let mut coo = CooMatrix::new(nf, nf);
    for &(i, j, v) in entries {
        coo.push(at[i], at[j], v);
    }
    let csc = CscMatrix::from(&coo);
    let chol = CscCholesky::factor(&csc).ok()?;
    let l = chol.l();
    let mut dmin = f64::INFINITY;
    let mut dmax: f64 = 0.0;
    for (j, col) in (0..nf).map(|j| (j, l.col(j))) {
        let d = col
            .row_indices()
            .iter()
            .zip(col.values())
            .find(|(r, _)| **r == j)
            .map(|(_, v)| *v)
            .unwrap_or(0.0);
        dmin = dmin.min(d);
        dmax = dmax.max(d);
    }
    if dmin.is_nan() || dmin <= 1e-7 * dmax {
        return None;
    }
    let permuted: Vec<DVec2> = order.iter().map(|&i| rhs[i]).collect();
    let x = to_points(&chol.solve(&rhs_matrix(&permuted)));
    Some(at.iter().map(|&k| x[k]).collect())
}

/// Residual of the stationarity condition at each free vertex (for tests):
/// Σ_q w_q s_i D_q, which is zero at the minimum.
pub fn stationarity_residual(blocking: &Blocking, pos: &[DVec2]) -> f64 {
    let nv = blocking.vertices.len();
    let mut g = vec![DVec2::ZERO; nv];
    for sb in &blocking.sub_blocks {
        let w = 1.0 / (sb.dims[0] as f64 * sb.dims[1] as f64);
        let d: DVec2 = (0..4)
            .map(|j| SIGN[j] * pos[sb.corners[j].0 as usize])
            .sum();
        for (i, c) in sb.corners.iter().enumerate() {
            g[c.0 as usize] += w * SIGN[i] * d;
        }
    }
    (0..nv)
        .filter(|&i| !blocking.vertices[i].is_boundary())
        .map(|i| g[i].length())
        .fold(0.0, f64::max)
}

/// The right-hand sides as an n × 2 matrix (x and y columns).
fn rhs_matrix(rhs: &[DVec2]) -> DMatrix<f64> {
    let mut b = DMatrix::<f64>::zeros(rhs.len(), 2);
    for (i, r) in rhs.iter().enumerate() {
        b[(i, 0)] = r.x;
        b[(i, 1)] = r.y;
    }
    b
}

fn to_points(x: &DMatrix<f64>) -> Vec<DVec2> {
    (0..x.nrows())
        .map(|i| DVec2::new(x[(i, 0)], x[(i, 1)]))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn amd_order_is_a_permutation_even_with_an_empty_column() {
        // a chain of 70 unknowns, unknown 5 in no sub-block (no entries)
        let mut entries = vec![];
        for i in (0..70).filter(|&i| i != 5) {
            entries.push((i, i, 2.0));
            if i + 1 < 70 && i + 1 != 5 {
                entries.push((i, i + 1, -1.0));
                entries.push((i + 1, i, -1.0));
            }
        }
        let mut order = elimination_order(70, &entries, SparseOrdering::Amd);
        order.sort_unstable();
        assert_eq!(order, (0..70).collect::<Vec<_>>());
        // and the solve reports the singular matrix instead of panicking
        let rhs = vec![DVec2::ONE; 70];
        assert!(solve_sparse(70, &entries, &rhs, SparseOrdering::Amd).is_none());
    }
}
