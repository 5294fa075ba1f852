//! Size-driven refinement (`network … transitions`).

use crate::build::{BlockSpec, Internal, Objective, Refinement};
use crate::template::{Orientation, PAIR_APART};

/// Size-driven refinement: every plain quad block whose wanted element
/// counts on opposite edges differ by more than `ratio` becomes a
/// `pair_apart` transition (choose = max_min_angle) with its dense edge at
/// the template's edge 0, so the division numbers on its two sides are
/// decoupled and the interval assignment can follow the size field.
/// Returns the blocks changed.
pub fn auto_transitions(specs: &mut [BlockSpec], targets: &[Vec<f64>], ratio: f64) -> Vec<usize> {
    let mut changed = Vec::new();
    for (b, s) in specs.iter_mut().enumerate() {
        if s.refinement.is_some() || s.corners.len() != 4 || s.divisions.is_some() {
            continue;
        }
        let Some(t) = targets.get(b).filter(|t| t.len() == 4) else {
            continue;
        };
        let r02 = t[0].max(t[2]) / t[0].min(t[2]).max(1e-300);
        let r13 = t[1].max(t[3]) / t[1].min(t[3]).max(1e-300);
        if r02.max(r13) <= ratio {
            continue;
        }
        // the dense edge goes to the template's edge 0
        let corner = if r02 >= r13 {
            if t[0] >= t[2] {
                0
            } else {
                2
            }
        } else if t[1] >= t[3] {
            1
        } else {
            3
        };
        s.refinement = Some(Refinement {
            template: &PAIR_APART,
            internal: Internal::Choose {
                objective: Objective::MaxMinAngle,
                min: 1,
            },
            orientation: Orientation::new(corner, false, 4),
            exact: false,
        });
        changed.push(b);
    }
    changed
}
