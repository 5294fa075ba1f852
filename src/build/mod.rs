//! From a block description to a placed blocking and its mesh: choose the
//! template's internal numbers, build the boundary curves, instantiate the
//! template, solve for the block vertices, check validity, fill. No spans
//! here; the evaluator turns `BuildError` into diagnostics.

mod place;
pub mod solid;
mod spec;
pub mod variant_eval;

pub use place::{check_valid, curves, place, score, Placed};
pub use spec::{BlockSpec, BuildError, Internal, Objective, Refinement};

use crate::blocking::{Blocking, Curve, VertexId};
use crate::divisions::{self, Bounds};
use crate::mesh::{self, Mesh};
use crate::quality::{self, Quality};
use crate::template::{self, Orientation, TemplateDef};
use glam::DVec2;

#[derive(Debug, Clone)]
pub struct Built {
    pub template: &'static TemplateDef,
    pub orientation: Orientation,
    /// Full internal vector, template labelling.
    pub internal: Vec<u32>,
    /// Block edge order.
    pub external: Vec<u32>,
    pub blocking: Blocking,
    pub positions: Vec<DVec2>,
    pub min_block_angle: f64,
    /// Absent in check mode.
    pub mesh: Option<Mesh>,
    pub quality: Option<Quality>,
    /// Number of feasible variants considered when internal numbers were chosen.
    pub variants_considered: Option<usize>,
    /// With `exact`: the largest node distance between the explicit and
    /// the exact fine-level mesh, relative to the mean edge length, and
    /// the CG iterations it took.
    pub exact: Option<(f64, usize)>,
}

impl Built {
    pub fn singular(&self) -> Vec<(VertexId, u32, DVec2)> {
        self.blocking
            .singular_valences()
            .into_iter()
            .map(|(v, valence)| (v, valence, self.positions[v.0 as usize]))
            .collect()
    }
    pub fn elements(&self) -> u64 {
        self.blocking.elements()
    }
}

/// Resolves template, internal numbers and orientation, then places and
/// (unless `check_only`) fills the mesh.
pub fn build(spec: &BlockSpec, check_only: bool) -> Result<Built, BuildError> {
    build_on(spec, None, check_only)
}

/// As `build`, on boundary curves made elsewhere (a network shares them
/// between blocks) instead of the block's own edge meshes.
pub fn build_on(
    spec: &BlockSpec,
    given: Option<&[Curve]>,
    check_only: bool,
) -> Result<Built, BuildError> {
    let make_curves = |ext: &[u32]| -> Result<Vec<Curve>, BuildError> {
        match given {
            Some(c) => Ok(c.to_vec()),
            None => curves(spec, ext),
        }
    };
    let (def, internal_choice, orient) = match &spec.refinement {
        Some(r) => (r.template, r.internal.clone(), r.orientation),
        // a polygon block is split by midpoint subdivision
        None if spec.corners.len() != 4 => (
            template::midpoint(spec.corners.len()),
            Internal::Choose {
                objective: Objective::MaxMinAngle,
                min: 1,
            },
            Orientation::new(0, false, spec.corners.len()),
        ),
        None => {
            let ext = spec.divisions.clone().ok_or(BuildError::NoDivisions)?;
            if ext[0] != ext[2] || ext[1] != ext[3] {
                return Err(BuildError::PlainMismatch { external: ext });
            }
            (
                &template::REGULAR,
                Internal::Given(vec![ext[0], ext[1]]),
                Orientation::default(),
            )
        }
    };
    let mut considered = None;
    let (n, ext, placed) = match internal_choice {
        Internal::Given(n) => {
            let ext = orient.to_block(&def.external_numbers(&n));
            if let Some(given) = spec.divisions.clone() {
                if given != ext {
                    return Err(BuildError::Mismatch {
                        given,
                        from_internal: ext,
                    });
                }
            }
            // the element cap, before the edge meshes are allocated
            crate::blocking::check_size(def.elements(&n)).map_err(BuildError::Topology)?;
            let curves = make_curves(&ext)?;
            let placed = place(def, &n, orient, &curves)?;
            (n, ext, placed)
        }
        Internal::Choose { objective, min } => {
            let ext = spec.divisions.clone().ok_or(BuildError::NoDivisions)?;
            let curves = make_curves(&ext)?;
            // the allocation-free evaluator for the paper's measure
            let (best, count) = variant_eval::choose(def, orient, &ext, &curves, objective, min)?;
            considered = Some(count);
            crate::blocking::check_size(def.elements(&best)).map_err(BuildError::Topology)?;
            let placed = place(def, &best, orient, &curves)?;
            (best, ext, placed)
        }
    };
    let exact_wanted = spec.refinement.as_ref().is_some_and(|r| r.exact);
    let mut placed = placed;
    let mut exact = None;
    let (mesh, quality) = if check_only {
        (None, None)
    } else {
        let mut mesh =
            mesh::fill(&placed.blocking, &placed.positions).map_err(BuildError::Topology)?;
        if exact_wanted {
            let (m, r) =
                crate::exact::exact_mesh(&mesh).map_err(|e| BuildError::Exact(e.to_string()))?;
            exact = Some((r.relative_deviation(), r.iterations));
            mesh = m;
            // block vertices are the first nodes of the mesh
            let nv = placed.positions.len();
            placed.positions.copy_from_slice(&mesh.nodes[..nv]);
        }
        let (q, inverted) =
            quality::quality_and_inverted(&placed.blocking, &placed.positions, &mesh);
        if inverted > 0 {
            check_elements(&placed.blocking, &mesh)?;
        }
        (Some(mesh), Some(q))
    };
    let min_block_angle = quality::min_block_angle(&placed.blocking, &placed.positions);
    Ok(Built {
        template: def,
        orientation: orient,
        internal: n,
        external: ext,
        blocking: placed.blocking,
        positions: placed.positions,
        min_block_angle,
        mesh,
        quality,
        variants_considered: considered,
        exact,
    })
}

/// Evaluates every feasible variant and returns the best. Ties (scores
/// within 1e-9) go to the variant that comes first in enumeration order
/// (lexicographically smallest internal vector).
pub fn choose(
    def: &TemplateDef,
    orient: Orientation,
    ext: &[u32],
    curves: &[Curve],
    objective: Objective,
    min: u32,
) -> Result<(Vec<u32>, usize), BuildError> {
    let mut best: Option<(f64, Vec<u32>)> = None;
    let mut count = 0usize;
    let mut last_err = None;
    divisions::enumerate(def, &orient.from_block(ext), Bounds { min }, &mut |n| {
        count += 1;
        match place(def, n, orient, curves) {
            Ok(placed) => {
                let s = score(def, n, &placed, objective);
                if best.as_ref().is_none_or(|(b, _)| s > *b + 1e-9) {
                    best = Some((s, n.to_vec()));
                }
            }
            Err(e) => last_err = Some(e),
        }
        true
    });
    match best {
        Some((_, n)) => Ok((n, count)),
        None if count == 0 => Err(BuildError::Infeasible {
            external: ext.to_vec(),
        }),
        None => Err(last_err.unwrap_or(BuildError::Infeasible {
            external: ext.to_vec(),
        })),
    }
}

/// One member of a template's family for fixed external numbers.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Variant {
    /// Full internal vector, template labelling.
    pub internal: Vec<u32>,
    /// None when the variant cannot be placed (inverted sub-block, …).
    pub min_block_angle_deg: Option<f64>,
    pub min_element_angle_deg: Option<f64>,
    pub max_element_angle_deg: Option<f64>,
    pub elements: u64,
    /// n_transition / n_regular (paper §7).
    pub size_ratio: f64,
}

#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Family {
    pub block: String,
    pub template: String,
    pub orientation: String,
    pub external: Vec<u32>,
    pub n_regular: u64,
    pub params: Vec<String>,
    pub variants: Vec<Variant>,
    /// Index of the best variant by the paper's measure (max min block angle).
    pub best: Option<usize>,
    pub worst: Option<usize>,
}

/// Evaluates every feasible variant (no mesh is made).
pub fn family(
    spec: &BlockSpec,
    def: &'static TemplateDef,
    orient: Orientation,
    min: u32,
) -> Result<Family, BuildError> {
    let ext = spec.divisions.clone().ok_or(BuildError::NoDivisions)?;
    let curves = curves(spec, &ext)?;
    let n_regular = n_regular(&ext);
    let mut variants = Vec::new();
    // the allocation-free evaluator; the generic placement where it declines
    let mut ev = variant_eval::VariantEvaluator::new(def, orient, &curves);
    divisions::enumerate(def, &orient.from_block(&ext), Bounds { min }, &mut |n| {
        let elements = def.elements(n);
        let (a, lo, hi) = match ev.evaluate(n) {
            variant_eval::Outcome::Scored(a) => {
                let (lo, hi) = ev.element_angle_range(n);
                (Some(a), Some(lo), Some(hi))
            }
            variant_eval::Outcome::Invalid => (None, None, None),
            variant_eval::Outcome::Generic => match place(def, n, orient, &curves) {
                Ok(p) => {
                    let (lo, hi) = quality::element_angle_range_bilinear(&p.blocking, &p.positions);
                    (
                        Some(quality::min_block_angle(&p.blocking, &p.positions)),
                        Some(lo),
                        Some(hi),
                    )
                }
                Err(_) => (None, None, None),
            },
        };
        variants.push(Variant {
            internal: n.to_vec(),
            min_block_angle_deg: a,
            min_element_angle_deg: lo,
            max_element_angle_deg: hi,
            elements,
            size_ratio: elements as f64 / n_regular.max(1) as f64,
        });
        true
    });
    if variants.is_empty() {
        return Err(BuildError::Infeasible { external: ext });
    }
    let mut best: Option<usize> = None;
    let mut worst: Option<usize> = None;
    for (i, v) in variants.iter().enumerate() {
        let Some(a) = v.min_block_angle_deg else {
            continue;
        };
        if best
            .is_none_or(|b| a > variants[b].min_block_angle_deg.unwrap_or(f64::NEG_INFINITY) + 1e-9)
        {
            best = Some(i);
        }
        if worst.is_none_or(|w| a < variants[w].min_block_angle_deg.unwrap_or(f64::INFINITY) - 1e-9)
        {
            worst = Some(i);
        }
    }
    Ok(Family {
        block: spec.name.clone(),
        template: def.name.to_string(),
        orientation: orient.to_string(),
        external: ext,
        n_regular,
        params: def.params.iter().map(|s| s.to_string()).collect(),
        variants,
        best,
        worst,
    })
}

/// Elements of a regular mesh with the same maximum density (paper §7):
/// max(N0, N2) · max(N1, N3) for quads; for other polygons the product of
/// the two largest edge numbers.
pub fn n_regular(ext: &[u32]) -> u64 {
    if ext.len() == 4 {
        ext[0].max(ext[2]) as u64 * ext[1].max(ext[3]) as u64
    } else {
        let mut v: Vec<u64> = ext.iter().map(|&x| x as u64).collect();
        v.sort_unstable_by(|a, b| b.cmp(a));
        v.first().copied().unwrap_or(0) * v.get(1).copied().unwrap_or(0)
    }
}

/// A mesh with inverted elements is an error, never written.
pub fn check_elements(blocking: &Blocking, mesh: &Mesh) -> Result<(), BuildError> {
    let (count, blocks) = quality::inverted_cells(mesh);
    if count == 0 {
        return Ok(());
    }
    Err(BuildError::InvertedElements {
        count,
        sub_blocks: blocks
            .iter()
            .map(|&b| blocking.sub_blocks[b as usize].name.clone())
            .collect(),
    })
}
