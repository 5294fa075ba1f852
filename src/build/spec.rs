//! What a block is (corners, edge meshes, divisions, refinement) and what
//! can go wrong building it: the types every part of `build` shares.

use crate::blocking::TopologyError;
use crate::edge_mesh::{EdgeMesh, EdgeMeshError};
use crate::solve::SolveError;
use crate::template::{InstantiateError, Orientation, TemplateDef};
use glam::DVec2;

/// What to optimise when internal numbers are chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Objective {
    /// The paper's measure: largest minimum sub-block corner angle at the
    /// singular vertices.
    MaxMinAngle,
    /// Largest minimum element corner angle.
    MaxMinElementAngle,
    /// Fewest elements.
    MinElements,
}

impl Objective {
    pub fn parse(s: &str) -> Option<Objective> {
        Some(match s {
            "max_min_angle" => Objective::MaxMinAngle,
            "max_min_element_angle" => Objective::MaxMinElementAngle,
            "min_elements" => Objective::MinElements,
            _ => return None,
        })
    }
    pub fn name(self) -> &'static str {
        match self {
            Objective::MaxMinAngle => "max_min_angle",
            Objective::MaxMinElementAngle => "max_min_element_angle",
            Objective::MinElements => "min_elements",
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum Internal {
    /// The full internal vector, template labelling.
    Given(Vec<u32>),
    Choose {
        objective: Objective,
        min: u32,
    },
}

#[derive(Debug, Clone, PartialEq)]
pub struct Refinement {
    pub template: &'static TemplateDef,
    pub internal: Internal,
    pub orientation: Orientation,
    /// Replace the explicit mesh by the exact fine-level solution
    /// (the fixed point of iso-parametric smoothing), `refine … exact`.
    pub exact: bool,
}

#[derive(Debug, Clone, PartialEq)]
pub struct BlockSpec {
    pub name: String,
    /// Corners counter-clockwise (4 for quads, k for polygons).
    pub corners: Vec<DVec2>,
    pub edges: Vec<EdgeMesh>,
    pub edge_names: Vec<String>,
    /// Which edges the user named (the others go to the default patch).
    pub edge_named: Vec<bool>,
    /// External division numbers, block edge order.
    pub divisions: Option<Vec<u32>>,
    pub refinement: Option<Refinement>,
}

impl BlockSpec {
    /// What each edge's nodes achieve for the external numbers (an edge
    /// whose mesh fails reports nothing; building reports the error).
    pub fn edge_cell_sizes(&self, external: &[u32]) -> Vec<crate::edge_mesh::CellSizes> {
        let k = self.corners.len();
        external
            .iter()
            .enumerate()
            .filter_map(|(e, &n)| {
                let nodes = self.edges[e]
                    .nodes(self.corners[e], self.corners[(e + 1) % k], n)
                    .ok()?;
                let nodes: Vec<glam::DVec3> = nodes.iter().map(|p| p.extend(0.0)).collect();
                Some(crate::edge_mesh::CellSizes::of(&nodes))
            })
            .collect()
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum BuildError {
    /// Neither `divisions` nor a template with internal numbers.
    NoDivisions,
    /// A plain block needs N0 = N2 and N1 = N3.
    PlainMismatch {
        external: Vec<u32>,
    },
    /// The given internal numbers give other external numbers than the
    /// block's divisions.
    Mismatch {
        given: Vec<u32>,
        from_internal: Vec<u32>,
    },
    /// No internal vector fits the block's divisions.
    Infeasible {
        external: Vec<u32>,
    },
    EdgeMesh {
        edge: usize,
        error: EdgeMeshError,
    },
    Instantiate(InstantiateError),
    Topology(TopologyError),
    Solve(SolveError),
    /// Sub-blocks that come out inverted or non-convex at the solved
    /// positions (name, smallest/largest corner angle).
    Inverted {
        sub_blocks: Vec<(String, f64)>,
    },
    /// Blocking edges of (near) zero length between distinct vertices.
    ZeroLength {
        edges: Vec<(String, String)>,
    },
    /// The exact fine-level solve failed.
    Exact(String),
    /// The fine mesh has inverted (or degenerate) elements: how many, and
    /// the sub-blocks they lie in.
    InvertedElements {
        count: usize,
        sub_blocks: Vec<String>,
    },
}
