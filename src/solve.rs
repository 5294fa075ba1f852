//! The block-vertex solve (DESIGN.md §2.2).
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
use nalgebra::{DMatrix, DVector};

const SIGN: [f64; 4] = [1.0, -1.0, 1.0, -1.0];

#[derive(Debug, Clone, PartialEq)]
pub enum SolveError {
    /// The normal matrix is singular: some interior vertices are not tied to
    /// the boundary by any sub-block with non-zero weight.
    Singular { free: Vec<VertexId> },
}

/// Positions of all block vertices: pinned ones from the curves, free ones
/// from the energy minimum.
pub fn solve_positions(blocking: &Blocking) -> Result<Vec<DVec2>, SolveError> {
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
    let mut a = DMatrix::<f64>::zeros(nf, nf);
    let mut rhs = DVector::<f64>::zeros(2 * nf);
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
                    a[(ui, uj)] += w * SIGN[i] * SIGN[j];
                }
            }
            rhs[2 * ui] -= w * SIGN[i] * known.x;
            rhs[2 * ui + 1] -= w * SIGN[i] * known.y;
        }
    }
    let chol = a
        .clone()
        .cholesky()
        .ok_or(SolveError::Singular { free: free.clone() })?;
    // Cholesky succeeds on nearly singular matrices; guard the pivot ratio.
    let l = chol.l();
    let diag: Vec<f64> = (0..nf).map(|i| l[(i, i)]).collect();
    let dmax = diag.iter().cloned().fold(0.0, f64::max);
    let dmin = diag.iter().cloned().fold(f64::INFINITY, f64::min);
    if dmin.is_nan() || dmin <= 1e-7 * dmax {
        return Err(SolveError::Singular { free });
    }
    let mut bx = DVector::<f64>::zeros(nf);
    let mut by = DVector::<f64>::zeros(nf);
    for i in 0..nf {
        bx[i] = rhs[2 * i];
        by[i] = rhs[2 * i + 1];
    }
    let x = chol.solve(&bx);
    let y = chol.solve(&by);
    for (k, v) in free.iter().enumerate() {
        pos[v.0 as usize] = DVec2::new(x[k], y[k]);
    }
    Ok(pos)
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
