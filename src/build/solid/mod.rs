//! 3D blocks for the language: `box`/`hex` blocks with 12 (or 3) external
//! divisions, `refine H with pair3d(n = [...] | choose = ...)` or a swept
//! 2D template, extrusion of 2D results, their summaries and members. Span-free: the evaluator turns
//! a [`LangError`] into a diagnostic at the right place.
//!
//! Here: the block and result types, corners and divisions; `choose.rs`:
//! building a block (structured, or `pair3d` given or chosen, with arcs
//! and mirrored patterns); `swept.rs`: a 2D template swept through a
//! block (`refine H with pair(…, along = z)`); `extrusion.rs`: `extrude`;
//! `members.rs`: the summary and members of a result.

use crate::blocking::hex::HexBlocking;
use crate::codes;
use crate::mesh::hex::HexMesh;
use crate::quality::hex::{scaled_jacobian, HexQuality};
use crate::template::hex::Pair3d;
use glam::DVec3;
use std::rc::Rc;

mod choose;
mod extrusion;
mod members;
mod swept;

pub use choose::edge_curve;
pub use extrusion::{extrude, extrusion_cap, Extruded, Extrusion, Sweep};
pub use members::{describe, member, needs_mesh, Member, MEMBERS};
pub use swept::SweptTemplate;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HexObjective {
    /// Largest minimum scaled Jacobian of the 14 sub-blocks (default).
    MaxMinJacobian,
    MinElements,
}

impl HexObjective {
    pub fn parse(s: &str) -> Option<HexObjective> {
        match s {
            "max_min_jacobian" => Some(HexObjective::MaxMinJacobian),
            "min_elements" => Some(HexObjective::MinElements),
            _ => None,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum HexRefinement {
    Given(Pair3d),
    Choose(HexObjective),
    /// A 2D template swept through the block (`refine H with pair(…)`).
    Swept(SweptTemplate),
}

/// A 3D block as defined in a script (before or after `refine`).
#[derive(Debug, Clone)]
pub struct HexBlock {
    pub corners: [DVec3; 8],
    pub divisions: Option<[u32; 12]>,
    pub refinement: Option<HexRefinement>,
    /// 1, or the symmetric 2-, 4-, 8-block pattern (paper §9): the box is
    /// split at its mid-planes normal to x (2), x and y (4), x, y and z (8)
    /// and `pair3d` placed in each part, mirrored so that corner 0 of every
    /// part is at the split; divisions and `n` are those of one part.
    pub pattern: u32,
    /// Edge meshes of the 12 edges (VTK order): straight, or `Shape::Arc3`
    /// circular arcs (node parameters are angle fractions).
    pub edges: [Option<crate::edge_mesh::EdgeMesh>; 12],
    /// Names of the six faces (`face H[k] named …`, VTK face order, see
    /// src/mesh/faces.rs); `None`: the default patch.
    pub face_names: [Option<String>; 6],
    /// Surfaces the faces are projected onto (`face H[k] = project(S)`);
    /// their straight edges are projected too.
    pub face_surfaces: [Option<crate::surface::Surface>; 6],
    pub built: Option<Rc<Solid>>,
}

/// A built 3D result.
#[derive(Debug, Clone)]
pub struct Solid {
    pub name: String,
    pub template: String,
    pub external: Vec<u32>,
    pub internal: Vec<u32>,
    pub blocking: HexBlocking,
    pub positions: Vec<DVec3>,
    /// The fine mesh and its scaled-Jacobian extreme and inverted count
    /// (the build refuses inverted hexes); `None` under `blk check`, which
    /// never builds a mesh (counts come from the blocking).
    pub mesh: Option<HexMesh>,
    pub jacobian: Option<(f64, usize)>,
    /// The face measures of [`Solid::quality`], made the first time they
    /// are asked for (a write alone does not need them).
    pub faces: std::cell::OnceCell<(f64, f64)>,
    /// Feasible variants considered by `choose`.
    pub variants: Option<usize>,
    /// What an extrusion built without its mesh sweeps, so that a member
    /// only the mesh can answer rebuilds exactly this solid.
    pub extrusion: Option<Rc<Extrusion>>,
    /// What a 3D network built without its mesh joins, for the same reason.
    pub network: Option<Rc<HexNetworkSource>>,
    /// A network's blocks: name and 12 external numbers (empty otherwise).
    pub parts: Vec<(String, Vec<u32>)>,
}

/// The blocks of a 3D network (`network(H1, H2, …, size = h)`), as they were
/// when it was built.
#[derive(Debug, Clone)]
pub struct HexNetworkSource {
    pub blocks: Vec<(String, HexBlock)>,
    pub size: Option<f64>,
    /// Wanted counts of every block edge from a size field.
    pub targets: Option<Vec<[f64; 12]>>,
    /// `edge H[k] count n / >= n / <= n` of every block.
    pub limits: Vec<[crate::divisions::EdgeLimit; 12]>,
    /// `network(…, apart = true)`: touching blocks stay apart.
    pub apart: bool,
    /// `network(…, fill = "blockmesh")`.
    pub fill: crate::mesh::blockmesh_fill::HexFill,
}

impl Solid {
    /// Hexes, from the blocking (equal to the mesh's cell count).
    pub fn elements(&self) -> u64 {
        self.blocking.elements()
    }

    /// The mesh's quality (None without a mesh); its face measures are
    /// computed on the first call.
    pub fn quality(&self) -> Option<HexQuality> {
        let (mesh, (min_scaled_jacobian, inverted)) = (self.mesh.as_ref()?, self.jacobian?);
        let &(max_non_orthogonality, max_skewness) = self
            .faces
            .get_or_init(|| crate::quality::hex::face_quality(mesh));
        Some(HexQuality {
            min_scaled_jacobian,
            max_non_orthogonality,
            max_skewness,
            inverted,
        })
    }

    /// Nodes of the mesh (a blocking with hanging block vertices, as an
    /// extruded network has, cannot count them alone).
    pub fn nodes(&self) -> Option<u64> {
        self.mesh.as_ref().map(|m| m.nodes.len() as u64)
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct LangError {
    /// The diagnostic code (`crate::codes`), as for the same error in 2D.
    pub code: &'static str,
    pub message: String,
    pub help: String,
}

fn err(code: &'static str, message: impl Into<String>, help: impl Into<String>) -> LangError {
    LangError {
        code,
        message: message.into(),
        help: help.into(),
    }
}

/// `box(p0, p1)`: the axis-aligned box with opposite corners p0, p1.
pub fn box_corners(p0: DVec3, p1: DVec3) -> Result<[DVec3; 8], LangError> {
    let lo = p0.min(p1);
    let hi = p0.max(p1);
    if (hi - lo).min_element() <= 0.0 {
        return Err(err(
            codes::DEGENERATE_BLOCK,
            format!(
                "box corners ({}, {}, {}) and ({}, {}, {}) do not span a volume",
                p0.x, p0.y, p0.z, p1.x, p1.y, p1.z
            ),
            "give two opposite corners that differ in x, y and z",
        ));
    }
    Ok(crate::blocking::hex::CORNER_STU.map(|c| {
        DVec3::new(
            if c[0] == 0 { lo.x } else { hi.x },
            if c[1] == 0 { lo.y } else { hi.y },
            if c[2] == 0 { lo.z } else { hi.z },
        )
    }))
}

/// `hex(p0, …, p7)`: checks the corners make a right-handed, uninverted hex.
pub fn check_hex_corners(c: &[DVec3; 8]) -> Result<(), LangError> {
    let j = scaled_jacobian(c);
    if j <= 0.0 {
        return Err(err(codes::DEGENERATE_BLOCK,
            format!("the hex corners give an inverted or degenerate hex (minimum corner scaled Jacobian {j:.3})"),
            "list the bottom face counter-clockwise seen from above (from the top face's side), then the top face in the same order",
        ));
    }
    Ok(())
}

/// 12 external numbers from 3 (`[nx, ny, nz]`) or 12 (VTK edge order).
pub fn expand_divisions(n: &[u32]) -> Result<[u32; 12], LangError> {
    match n.len() {
        3 => {
            let [x, y, z] = [n[0], n[1], n[2]];
            Ok([x, y, x, y, x, y, x, y, z, z, z, z])
        }
        12 => {
            let mut out = [0u32; 12];
            out.copy_from_slice(n);
            Ok(out)
        }
        k => Err(err(
            codes::ARITY,
            format!("a 3D block takes 3 divisions [nx, ny, nz] or 12 (one per edge), found {k}"),
            "edges in VTK order: 0-1, 1-2, 2-3, 3-0, 4-5, 5-6, 6-7, 7-4, 0-4, 1-5, 2-6, 3-7",
        )),
    }
}

/// Builds a 3D block and labels its boundary faces by host face (the names
/// given with `face H[k] named …`; unnamed faces go to the default patch).
/// Without `want_mesh` (`blk check`) only the blocking and its vertices.
pub fn build_block3(name: &str, b: &HexBlock, want_mesh: bool) -> Result<Solid, LangError> {
    let mut s = choose::build(name, b, want_mesh)?;
    if let Some(mesh) = s.mesh.as_mut() {
        mesh.face_tags = crate::mesh::faces::host_face_tags(
            &s.blocking,
            &s.positions,
            mesh,
            &b.corners,
            b.pattern == 1,
        );
        mesh.face_tag_names = b.face_names.to_vec();
    }
    Ok(s)
}

fn fmt3(p: DVec3) -> String {
    format!(
        "({}, {}, {})",
        crate::fmt::fmt_num(p.x),
        crate::fmt::fmt_num(p.y),
        crate::fmt::fmt_num(p.z)
    )
}

impl PartialEq for Solid {
    /// Same name, divisions and block-vertex positions (meshes follow).
    fn eq(&self, o: &Solid) -> bool {
        self.name == o.name
            && self.template == o.template
            && self.external == o.external
            && self.internal == o.internal
            && self.positions == o.positions
    }
}
