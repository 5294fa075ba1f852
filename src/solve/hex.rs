//! The 3D block-vertex solve (docs/design.md §8.1).
//!
//! Stage 1, boundary faces: every boundary face of the hex blocking is a
//! quad of the 2D energy Σ w_q |D_q|², D_q = x0 − x1 + x2 − x3,
//! w_q = 1/(a b), assembled in R³ (each boundary face is its own 2D problem:
//! the free face vertices of different host faces never share a quad), with
//! the vertices on boundary curves pinned. Stage 2, the body: the hex energy
//! Σ w_h |D_h|², D_h = Σ SIGN3[i] x_i (the trilinear stu coefficient),
//! w_h = 1/(a b c), with every boundary vertex fixed. Each stage is one
//! symmetric solve (dense Cholesky; the blockings are small).

use crate::blocking::hex::HexBlocking;
use crate::blocking::hex::SIGN3;
use crate::blocking::VertexId;
use glam::DVec3;
use nalgebra::{DMatrix, DVector};

const SIGN2: [f64; 4] = [1.0, -1.0, 1.0, -1.0];

#[derive(Debug, Clone, PartialEq)]
pub enum HexSolveError {
    /// Some free vertices are not tied to fixed ones.
    Singular { free: Vec<VertexId> },
    /// A vertex on a boundary face is neither pinned nor solvable.
    Unpinned { vertex: VertexId },
}

/// One symmetric solve of Σ w |Σ_j s_j x_j|² over `cells`
/// (corner lists with signs and weights) for the vertices flagged `free`.
fn solve_stage(
    pos: &mut [DVec3],
    free_flag: &[bool],
    cells: &[(Vec<VertexId>, &[f64], f64)],
    reference: Option<&[DVec3]>,
) -> Result<(), HexSolveError> {
    let mut unknown = vec![usize::MAX; pos.len()];
    let mut free = Vec::new();
    for (i, &f) in free_flag.iter().enumerate() {
        if f {
            unknown[i] = free.len();
            free.push(VertexId(i as u32));
        }
    }
    if free.is_empty() {
        return Ok(());
    }
    let nf = free.len();
    let mut a = DMatrix::<f64>::zeros(nf, nf);
    let mut rhs = [
        DVector::<f64>::zeros(nf),
        DVector::<f64>::zeros(nf),
        DVector::<f64>::zeros(nf),
    ];
    for (corners, sign, w) in cells {
        let mut known = DVec3::ZERO;
        for (j, c) in corners.iter().enumerate() {
            if unknown[c.0 as usize] == usize::MAX {
                known += sign[j] * pos[c.0 as usize];
            }
        }
        for (i, ci) in corners.iter().enumerate() {
            let ui = unknown[ci.0 as usize];
            if ui == usize::MAX {
                continue;
            }
            for (j, cj) in corners.iter().enumerate() {
                let uj = unknown[cj.0 as usize];
                if uj != usize::MAX {
                    a[(ui, uj)] += w * sign[i] * sign[j];
                }
            }
            for (d, r) in rhs.iter_mut().enumerate() {
                r[ui] -= w * sign[i] * known[d];
            }
        }
    }
    let chol = a.clone().cholesky();
    let ok = chol.as_ref().is_some_and(|c| {
        let l = c.l();
        let diag: Vec<f64> = (0..nf).map(|i| l[(i, i)]).collect();
        let dmax = diag.iter().cloned().fold(0.0, f64::max);
        let dmin = diag.iter().cloned().fold(f64::INFINITY, f64::min);
        !dmin.is_nan() && dmin > 1e-7 * dmax
    });
    let Some(chol) = chol.filter(|_| ok) else {
        // A singular energy (e.g. the 4- and 8-block patterns, where the
        // cut faces around the shared line can slide together without
        // twisting any hex): every minimiser is exact; take the one closest
        // to the reference positions, x = x_ref + A⁺ (b − A x_ref).
        let Some(r) = reference else {
            return Err(HexSolveError::Singular { free });
        };
        let eig = a.clone().symmetric_eigen();
        let lmax = eig.eigenvalues.iter().cloned().fold(0.0, f64::max);
        for (d, rh) in rhs.iter().enumerate() {
            let mut x = DVector::<f64>::from_iterator(nf, free.iter().map(|v| r[v.0 as usize][d]));
            // three passes: the pseudo-inverse, then iterative refinement
            for _ in 0..3 {
                let res = rh - &a * &x;
                let proj = eig.eigenvectors.transpose() * res;
                let mut y = DVector::<f64>::zeros(nf);
                for k in 0..nf {
                    let l = eig.eigenvalues[k];
                    if l > 1e-10 * lmax {
                        y[k] = proj[k] / l;
                    }
                }
                x += &eig.eigenvectors * y;
            }
            for (k, v) in free.iter().enumerate() {
                pos[v.0 as usize][d] = x[k];
            }
        }
        return Ok(());
    };
    let sol: Vec<DVector<f64>> = rhs.iter().map(|r| chol.solve(r)).collect();
    for (k, v) in free.iter().enumerate() {
        pos[v.0 as usize] = DVec3::new(sol[0][k], sol[1][k], sol[2][k]);
    }
    Ok(())
}

/// Positions of all block vertices: pinned ones from the curves, boundary
/// face vertices from the face energy, interior ones from the hex energy.
pub fn solve_positions(blocking: &HexBlocking) -> Result<Vec<DVec3>, HexSolveError> {
    solve_positions_near(blocking, None)
}

/// As [`solve_positions`]; where the energy does not determine the free
/// vertices, the minimiser closest to `reference` is taken.
pub fn solve_positions_near(
    blocking: &HexBlocking,
    reference: Option<&[DVec3]>,
) -> Result<Vec<DVec3>, HexSolveError> {
    let nv = blocking.vertices.len();
    let boundary = blocking.boundary_vertices();
    let mut pos = vec![DVec3::ZERO; nv];
    let mut pinned = vec![false; nv];
    for (i, p) in pos.iter_mut().enumerate() {
        if let Some(x) = blocking.pinned(VertexId(i as u32)) {
            *p = x;
            pinned[i] = true;
        }
    }
    // stage 1: boundary faces
    let quads: Vec<(Vec<VertexId>, &[f64], f64)> = blocking
        .boundary_quads()
        .into_iter()
        .map(|(c, d)| (c.to_vec(), &SIGN2[..], 1.0 / (d[0] as f64 * d[1] as f64)))
        .collect();
    let free1: Vec<bool> = (0..nv).map(|i| boundary[i] && !pinned[i]).collect();
    solve_stage(&mut pos, &free1, &quads, reference)?;
    // stage 2: the body
    let hexes: Vec<(Vec<VertexId>, &[f64], f64)> = blocking
        .hexes
        .iter()
        .map(|h| (h.corners.to_vec(), &SIGN3[..], 1.0 / h.elements() as f64))
        .collect();
    let free2: Vec<bool> = (0..nv).map(|i| !boundary[i] && !pinned[i]).collect();
    solve_stage(&mut pos, &free2, &hexes, reference)?;
    Ok(pos)
}

/// Largest stationarity residual |Σ_h w_h s_i D_h| over interior vertices
/// (zero at the hex-energy minimum).
pub fn stationarity_residual(blocking: &HexBlocking, pos: &[DVec3]) -> f64 {
    let boundary = blocking.boundary_vertices();
    let mut g = vec![DVec3::ZERO; pos.len()];
    for h in &blocking.hexes {
        let w = 1.0 / h.elements() as f64;
        let d: DVec3 = (0..8)
            .map(|j| SIGN3[j] * pos[h.corners[j].0 as usize])
            .sum();
        for (i, c) in h.corners.iter().enumerate() {
            g[c.0 as usize] += w * SIGN3[i] * d;
        }
    }
    (0..pos.len())
        .filter(|&i| !boundary[i])
        .map(|i| g[i].length())
        .fold(0.0, f64::max)
}
