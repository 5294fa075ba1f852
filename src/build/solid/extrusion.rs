//! `extrude`: a 2D block's or network's blocking (and mesh) swept along z.

use super::{err, LangError, Solid};
use crate::build::Built;
use crate::codes;
use crate::quality::hex::min_scaled_jacobian;
use glam::DVec3;

/// The 2D source of an extrusion, as it was when `extrude` was called.
#[derive(Debug, Clone, PartialEq)]
pub enum Extruded {
    Block(Box<crate::build::BlockSpec>),
    /// The network's blocks with their assigned division numbers.
    Network(Vec<crate::build::BlockSpec>),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Extrusion {
    pub of: Extruded,
    pub layers: u32,
    pub height: f64,
    pub ratio: f64,
    pub caps: [String; 2],
}

/// What an extrusion sweeps: a 2D block's or network's blocking, vertex
/// positions and (unless under `blk check`) its mesh.
pub struct Sweep<'a> {
    pub template: String,
    pub blocking: &'a crate::blocking::Blocking,
    pub positions: &'a [glam::DVec2],
    pub mesh: Option<&'a crate::mesh::Mesh>,
    pub external: Vec<u32>,
    pub internal: Vec<u32>,
}

impl<'a> Sweep<'a> {
    /// `extrude(B, …)` of a built 2D block.
    pub fn block(built: &'a Built) -> Sweep<'a> {
        Sweep {
            template: format!("extrude({})", built.template.name),
            blocking: &built.blocking,
            positions: &built.positions,
            mesh: built.mesh.as_ref(),
            external: built.external.clone(),
            internal: built.internal.clone(),
        }
    }
}

/// The element cap for `layers` layers of `cells` quads.
pub fn extrusion_cap(cells: u64, layers: u32) -> Result<(), LangError> {
    let hexes = cells.saturating_mul(u64::from(layers));
    if crate::blocking::check_size(hexes).is_err() {
        return Err(err(codes::TOO_LARGE,
            format!(
                "the extrusion would have {hexes} hexes, more than the limit of {}",
                crate::blocking::max_elements()
            ),
            format!("use fewer layers, or run with --max-elements {hexes} if the machine has the memory"),
        ));
    }
    Ok(())
}

/// `extrude(…, layers, height, ratio)`: the 2D blocking (and mesh) swept
/// along z from z = 0. Without `want_mesh` only the blocking is swept.
pub fn extrude(
    name: &str,
    sweep: Sweep,
    layers: u32,
    height: f64,
    ratio: f64,
    caps: [&str; 2],
    want_mesh: bool,
) -> Result<Solid, LangError> {
    if layers == 0 || !height.is_finite() || height <= 0.0 || !ratio.is_finite() || ratio <= 0.0 {
        return Err(err(codes::ARGUMENT,
            format!("extrude needs layers ≥ 1, height > 0 and ratio > 0 (got {layers}, {height}, {ratio})"),
            "e.g. extrude(B, layers = 4, height = 1.0, ratio = 1.0)",
        ));
    }
    // the element cap, before the layers are allocated
    extrusion_cap(sweep.blocking.elements(), layers)?;
    let z = crate::mesh::extrude::layer_levels(0.0, height, layers, ratio);
    let hb = crate::mesh::extrude::extrude_blocking(sweep.blocking, sweep.positions, &z);
    let (z0, z1) = (z[0], z[z.len() - 1]);
    let positions: Vec<DVec3> = [z0, z1]
        .iter()
        .flat_map(|&zk| {
            sweep
                .positions
                .iter()
                .map(move |p| DVec3::new(p.x, p.y, zk))
        })
        .collect();
    let (mesh, jacobian) = match sweep.mesh {
        Some(m2) if want_mesh => {
            let mesh = crate::mesh::extrude::extrude_mesh(m2, &z, caps.map(Some));
            let (min_sj, inverted) = min_scaled_jacobian(&mesh);
            if inverted > 0 {
                return Err(err(
                    codes::INVERTED_ELEMENTS,
                    format!("{inverted} extruded hexes are inverted"),
                    "check the 2D block",
                ));
            }
            (Some(mesh), Some((min_sj, inverted)))
        }
        None if want_mesh => {
            return Err(err(
                codes::TOPOLOGY,
                "the 2D mesh is missing",
                "build the 2D block first",
            ))
        }
        _ => (None, None),
    };
    let mut external = sweep.external;
    external.push(layers);
    Ok(Solid {
        name: name.to_string(),
        template: sweep.template,
        external,
        internal: sweep.internal,
        blocking: hb,
        positions,
        mesh,
        jacobian,
        faces: Default::default(),
        variants: None,
        extrusion: None,
        network: None,
        parts: Vec::new(),
    })
}
