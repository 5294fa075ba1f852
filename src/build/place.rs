//! Placing a template in a block: the boundary curves for given external
//! numbers, the block-vertex solve, validity, and a placement's score.

use super::spec::{BlockSpec, BuildError, Objective};
use crate::blocking::{Blocking, Curve};
use crate::quality::{self, corner_angles};
use crate::solve;
use crate::template::{self, Orientation, TemplateDef};
use glam::DVec2;

/// Boundary curves of the host block for block-order external numbers.
pub fn curves(spec: &BlockSpec, ext: &[u32]) -> Result<Vec<Curve>, BuildError> {
    let k = spec.corners.len();
    let mut out: Vec<Curve> = Vec::with_capacity(k);
    for (k, &n) in ext.iter().enumerate() {
        let a = spec.corners[k];
        let b = spec.corners[(k + 1) % spec.corners.len()];
        let nodes = spec.edges[k]
            .nodes(a, b, n)
            .map_err(|error| BuildError::EdgeMesh { edge: k, error })?;
        out.push(Curve {
            name: spec.edge_names[k].clone(),
            nodes,
            interior: false,
            named: spec.edge_named.get(k).copied().unwrap_or(false),
        });
    }
    Ok(out)
}

/// A placed blocking: instantiated and solved, validity checked.
pub struct Placed {
    pub blocking: Blocking,
    pub positions: Vec<DVec2>,
}

pub fn place(
    def: &TemplateDef,
    n: &[u32],
    orient: Orientation,
    curves: &[Curve],
) -> Result<Placed, BuildError> {
    let blocking =
        template::instantiate(def, n, orient, curves).map_err(BuildError::Instantiate)?;
    blocking.edges().map_err(BuildError::Topology)?;
    let positions = solve::solve_positions(&blocking).map_err(BuildError::Solve)?;
    check_valid(&blocking, &positions)?;
    Ok(Placed {
        blocking,
        positions,
    })
}

/// Inverted or degenerate sub-blocks, and zero-length edges, are errors.
pub fn check_valid(blocking: &Blocking, positions: &[DVec2]) -> Result<(), BuildError> {
    let scale = positions.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let diag = (scale.1 - scale.0).length().max(f64::MIN_POSITIVE);
    let mut short = Vec::new();
    if let Ok(edges) = blocking.edges() {
        for (a, b) in edges.keys() {
            if (positions[a.0 as usize] - positions[b.0 as usize]).length() <= 1e-9 * diag {
                short.push((
                    blocking.vertex(*a).name.clone(),
                    blocking.vertex(*b).name.clone(),
                ));
            }
        }
    }
    if !short.is_empty() {
        return Err(BuildError::ZeroLength { edges: short });
    }
    let mut bad = Vec::new();
    for sb in &blocking.sub_blocks {
        let q = sb.corners.map(|c| positions[c.0 as usize]);
        let angles = corner_angles(q);
        let area = 0.5 * (0..4).map(|k| q[k].perp_dot(q[(k + 1) % 4])).sum::<f64>();
        let worst = angles.iter().cloned().fold(0.0, f64::max);
        let straight = (0..4)
            .any(|k| quality::straight_or_reflex(q[(k + 1) % 4] - q[k], q[(k + 3) % 4] - q[k]));
        if area <= 0.0 || straight {
            bad.push((sb.name.clone(), worst));
        }
    }
    if !bad.is_empty() {
        return Err(BuildError::Inverted { sub_blocks: bad });
    }
    Ok(())
}

/// Score of one variant (higher is better) without making its mesh.
pub fn score(def: &TemplateDef, n: &[u32], placed: &Placed, objective: Objective) -> f64 {
    match objective {
        Objective::MaxMinAngle => quality::min_block_angle(&placed.blocking, &placed.positions),
        Objective::MaxMinElementAngle => {
            quality::min_element_angle_bilinear(&placed.blocking, &placed.positions)
        }
        Objective::MinElements => -(def.elements(n) as f64),
    }
}
