//! 3D blocks for the language: `box`/`hex` blocks with 12 (or 3) external
//! divisions, `refine H with pair3d(n = [...] | choose = ...)`, extrusion of
//! 2D results, their summaries and members. Span-free: the evaluator turns
//! a [`LangError`] into a diagnostic at the right place.

use crate::blocking::hex::structured;
use crate::blocking::hex::HexBlocking;
use crate::build::Built;
use crate::codes;
use crate::mesh::hex::{fill, HexMesh};
use crate::quality::hex::{quality, scaled_jacobian, HexQuality};
use crate::solve::hex::solve_positions;
use crate::template::hex::{Pair3d, Pair3dError};
use glam::DVec3;
use std::rc::Rc;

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
    /// src/hex/faces.rs); `None`: the default patch.
    pub face_names: [Option<String>; 6],
    pub built: Option<Rc<Solid>>,
}

/// Node parameters of the 12 host edges for external numbers `n`.
fn edge_params(b: &HexBlock, n: &[u32; 12]) -> Result<[Vec<f64>; 12], LangError> {
    let mut out: [Vec<f64>; 12] = Default::default();
    for (k, p) in out.iter_mut().enumerate() {
        *p = match &b.edges[k] {
            Some(m) => m.parameters(n[k]).map_err(|e| {
                err(
                    codes::EDGE_MESH,
                    format!("edge {k}: {e}"),
                    "give the edge mesh as many nodes as the edge has divisions + 1",
                )
            })?,
            None => crate::blocking::hex::uniform_params(n[k]),
        };
    }
    Ok(out)
}

/// The arc of host edge `k` of a block with `corners` through `through`.
pub fn edge_arc(
    corners: &[DVec3; 8],
    k: usize,
    through: DVec3,
) -> Result<crate::edge_mesh::arc3::Arc3, LangError> {
    let (a, b) = crate::blocking::hex::HEX_EDGES[k];
    crate::edge_mesh::arc3::Arc3::through(corners[a], through, corners[b]).ok_or_else(|| {
        err(codes::EDGE_MESH,
            format!(
                "edge {k}: the arc's through-point {} is on the straight line from corner {a} to corner {b}",
                fmt3(through)
            ),
            "move the through-point off the edge (or use line / graded(r) for a straight edge)",
        )
    })
}

/// Puts the nodes of arc host edges on their circles: curve `k` of the
/// blocking is host edge `k`, its nodes at the edge mesh's parameters
/// (angle fractions). Block vertices on the edge are pinned to these nodes,
/// so they sit at the arc node with their cumulative index.
fn apply_arcs(b: &HexBlock, host: &[DVec3; 8], bl: &mut HexBlocking) -> Result<(), LangError> {
    let arcs: Vec<(usize, DVec3)> = b
        .edges
        .iter()
        .enumerate()
        .filter_map(|(k, m)| match m.as_ref().map(|m| &m.shape) {
            Some(crate::edge_mesh::Shape::Arc3 { through }) => Some((k, *through)),
            _ => None,
        })
        .collect();
    if arcs.is_empty() {
        return Ok(());
    }
    if b.pattern != 1 {
        return Err(err(
            codes::ARGUMENT,
            format!("pattern = {} cannot be combined with arc edges", b.pattern),
            "use pattern = 1 (the default) on a block with arc edges",
        ));
    }
    for (k, through) in arcs {
        let arc = edge_arc(host, k, through)?;
        let (a, e) = crate::blocking::hex::HEX_EDGES[k];
        let c = &mut bl.curves[k];
        let len = (host[e] - host[a]).length();
        for p in &mut c.nodes {
            // the straight node's parameter along the chord
            let t = ((*p - host[a]).dot(host[e] - host[a]) / (len * len)).clamp(0.0, 1.0);
            *p = arc.at(t);
        }
    }
    Ok(())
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
    /// The fine mesh and its quality; `None` under `blk check`, which never
    /// builds a mesh (counts come from the blocking).
    pub mesh: Option<HexMesh>,
    pub quality: Option<HexQuality>,
    /// Feasible variants considered by `choose`.
    pub variants: Option<usize>,
    /// What an extrusion built without its mesh sweeps, so that a member
    /// only the mesh can answer rebuilds exactly this solid.
    pub extrusion: Option<Rc<Extrusion>>,
}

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

impl Solid {
    /// Hexes, from the blocking (equal to the mesh's cell count).
    pub fn elements(&self) -> u64 {
        self.blocking.elements()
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

fn pair3d_error(e: Pair3dError) -> LangError {
    match e {
        Pair3dError::Infeasible { reason, nearest } => err(codes::INFEASIBLE,
            format!("pair3d cannot meet these divisions: {reason}"),
            format!("the nearest feasible divisions are {nearest:?} (three parallel edges t + s, the edge through corner 0 one more by the cut sum c ≥ 2)"),
        ),
        other => err(codes::DIVISION, other.to_string(), "n = [t_x, t_y, t_z, s_x, s_y, s_z, c]: all ≥ 1, c ≥ 2"),
    }
}

fn block_level_min_jacobian(b: &HexBlocking, pos: &[DVec3]) -> f64 {
    b.hexes
        .iter()
        .map(|h| scaled_jacobian(&h.corners.map(|v| pos[v.0 as usize])))
        .fold(f64::INFINITY, f64::min)
}

#[allow(clippy::too_many_arguments)]
fn finish(
    name: &str,
    template: &str,
    external: Vec<u32>,
    internal: Vec<u32>,
    blocking: HexBlocking,
    variants: Option<usize>,
    want_mesh: bool,
) -> Result<Solid, LangError> {
    finish_near(
        name, template, external, internal, blocking, variants, None, want_mesh,
    )
}

fn too_large(elements: u64) -> LangError {
    err(codes::TOO_LARGE,
        format!(
            "the mesh would have {elements} hexes, more than the limit of {}",
            crate::blocking::max_elements()
        ),
        format!("use smaller division numbers, or run with --max-elements {elements} if the machine has the memory (about 100 bytes per hex)"),
    )
}

#[allow(clippy::too_many_arguments)]
fn finish_near(
    name: &str,
    template: &str,
    external: Vec<u32>,
    internal: Vec<u32>,
    blocking: HexBlocking,
    variants: Option<usize>,
    reference: Option<&[DVec3]>,
    want_mesh: bool,
) -> Result<Solid, LangError> {
    let elements = blocking.elements();
    if crate::blocking::check_size(elements).is_err() {
        return Err(too_large(elements));
    }
    let positions = crate::solve::hex::solve_positions_near(&blocking, reference).map_err(|e| {
        err(
            codes::SINGULAR_SYSTEM,
            format!("the block-vertex solve failed: {e:?}"),
            "check the block's divisions",
        )
    })?;
    let inconsistent = |e: crate::blocking::hex::HexTopologyError| match e {
        crate::blocking::hex::HexTopologyError::TooLarge { elements, .. } => too_large(elements),
        e => err(
            codes::TOPOLOGY,
            format!("the blocking is inconsistent: {e}"),
            "this is a bug in the template data",
        ),
    };
    let (mesh, quality) = if want_mesh {
        let mesh = fill(&blocking, &positions).map_err(inconsistent)?;
        let quality = quality(&mesh);
        if quality.inverted > 0 {
            return Err(err(codes::INVERTED_ELEMENTS,
                format!("{} of {} hexes are inverted (minimum scaled Jacobian {:.3}); nothing is written", quality.inverted, mesh.cells.len(), quality.min_scaled_jacobian),
                "move the block corners apart or choose other internal numbers (choose = max_min_jacobian)",
            ));
        }
        (Some(mesh), Some(quality))
    } else {
        // the checks `fill` makes, without the mesh
        blocking.edges().map_err(inconsistent)?;
        blocking.check_faces().map_err(inconsistent)?;
        (None, None)
    };
    Ok(Solid {
        name: name.to_string(),
        template: template.to_string(),
        external,
        internal,
        blocking,
        positions,
        mesh,
        quality,
        variants,
        extrusion: None,
    })
}

/// Builds a 3D block and labels its boundary faces by host face (the names
/// given with `face H[k] named …`; unnamed faces go to the default patch).
/// Without `want_mesh` (`blk check`) only the blocking and its vertices.
pub fn build_block3(name: &str, b: &HexBlock, want_mesh: bool) -> Result<Solid, LangError> {
    let mut s = build_block3_mesh(name, b, want_mesh)?;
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

fn build_block3_mesh(name: &str, b: &HexBlock, want_mesh: bool) -> Result<Solid, LangError> {
    match &b.refinement {
        None => {
            let Some(n) = b.divisions else {
                return Err(err(
                    codes::NO_DIVISIONS,
                    format!("block {name} has no divisions"),
                    "add `divisions [nx, ny, nz]` or refine it with pair3d(n = [...])",
                ));
            };
            for (axis, edges) in [
                ("x", [0, 2, 4, 6]),
                ("y", [1, 3, 5, 7]),
                ("z", [8, 9, 10, 11]),
            ] {
                let v = edges.map(|e| n[e]);
                if v.iter().any(|&x| x != v[0]) {
                    return Err(err(codes::DIVISIONS_MISMATCH,
                        format!("a structured block needs equal divisions on its four {axis} edges {edges:?}, found {v:?}"),
                        "refine it with pair3d(choose = max_min_jacobian) to meet different divisions",
                    ));
                }
            }
            if n.contains(&0) {
                return Err(err(
                    codes::DIVISION,
                    "a block edge has 0 divisions",
                    "give every edge at least 1 division",
                ));
            }
            let params = edge_params(b, &n)?;
            let mut bl = structured(b.corners, [&[n[0]], &[n[1]], &[n[8]]], Some(&params));
            apply_arcs(b, &b.corners, &mut bl)?;
            finish(
                name,
                "regular",
                n.to_vec(),
                vec![n[0], n[1], n[8]],
                bl,
                None,
                want_mesh,
            )
        }
        Some(HexRefinement::Given(p)) => {
            if let Some(n) = b.divisions {
                if n != p.external() {
                    return Err(err(codes::DIVISIONS_MISMATCH,
                        format!("pair3d n = {:?} gives divisions {:?}, but the block has {:?}", p.radial(), p.external(), n),
                        "leave out `divisions`, or use pair3d(choose = …) to pick the internal numbers",
                    ));
                }
            }
            let mut internal = p.radial();
            internal.extend_from_slice(&p.cut);
            place(name, b, p, internal, None, want_mesh)
        }
        Some(HexRefinement::Choose(obj)) => {
            let Some(n) = b.divisions else {
                return Err(err(
                    codes::NO_DIVISIONS,
                    format!("pair3d(choose = …) needs the divisions of block {name}"),
                    "add `divisions [N0, …, N11]` to the block",
                ));
            };
            let fam = Pair3d::family(&n).map_err(pair3d_error)?;
            let host = part_corners(b)?;
            let params = edge_params(b, &n)?;
            let mut best: Option<(f64, Pair3d)> = None;
            for p in &fam {
                let score = match obj {
                    HexObjective::MinElements => {
                        -(p.blocking(host, Some(&params)).elements() as f64)
                    }
                    HexObjective::MaxMinJacobian => {
                        let mut bl = p.blocking(host, Some(&params));
                        apply_arcs(b, &host, &mut bl)?;
                        match solve_positions(&bl) {
                            Ok(pos) => block_level_min_jacobian(&bl, &pos),
                            Err(_) => f64::NEG_INFINITY,
                        }
                    }
                };
                if best.as_ref().is_none_or(|(s, _)| score > s + 1e-9) {
                    best = Some((score, *p));
                }
            }
            let Some((_, p)) = best else {
                return Err(err(
                    codes::INFEASIBLE,
                    "pair3d has no feasible internal numbers for these divisions",
                    "change the divisions",
                ));
            };
            let mut internal = p.radial();
            internal.extend_from_slice(&p.cut);
            place(name, b, &p, internal, Some(fam.len()), want_mesh)
        }
    }
}

/// Corners of the part that carries corner 0 of the template.
fn part_corners(b: &HexBlock) -> Result<[DVec3; 8], LangError> {
    if b.pattern == 1 {
        return Ok(b.corners);
    }
    let (lo, hi) = (b.corners[0], b.corners[6]);
    let is_box = box_corners(lo, hi).map(|c| c == b.corners).unwrap_or(false);
    if !is_box {
        return Err(err(
            codes::ARGUMENT,
            format!(
                "pattern = {} needs an axis-aligned block from box(...)",
                b.pattern
            ),
            "define the block with box((x0, y0, z0), (x1, y1, z1))",
        ));
    }
    let mid = (lo + hi) / 2.0;
    let mut plo = lo;
    for d in 0..mirrored_axes(b.pattern) {
        plo[d] = mid[d];
    }
    box_corners(plo, hi)
}

fn mirrored_axes(pattern: u32) -> usize {
    match pattern {
        2 => 1,
        4 => 2,
        8 => 3,
        _ => 0,
    }
}

/// Builds `pair3d` numbers `p` on the block (or its pattern of parts).
fn place(
    name: &str,
    b: &HexBlock,
    p: &Pair3d,
    internal: Vec<u32>,
    variants: Option<usize>,
    want_mesh: bool,
) -> Result<Solid, LangError> {
    // the element cap, before the edge meshes (all parts of a pattern)
    let elements = p.elements().saturating_mul(u64::from(b.pattern.max(1)));
    if crate::blocking::check_size(elements).is_err() {
        return Err(too_large(elements));
    }
    let host = part_corners(b)?;
    let params = edge_params(b, &p.external())?;
    let mut bl = p.blocking(host, Some(&params));
    apply_arcs(b, &host, &mut bl)?;
    if b.pattern == 1 {
        return finish(
            name,
            "pair3d",
            p.external().to_vec(),
            internal,
            bl,
            variants,
            want_mesh,
        );
    }
    let mut pos = solve_positions(&bl).map_err(|e| {
        err(
            codes::SINGULAR_SYSTEM,
            format!("the block-vertex solve failed: {e:?}"),
            "check the block's divisions",
        )
    })?;
    let mut union = bl;
    let tol = 1e-12 * (b.corners[6] - b.corners[0]).length();
    for (d, &plane) in host[0]
        .to_array()
        .iter()
        .enumerate()
        .take(mirrored_axes(b.pattern))
    {
        let (u, r) = crate::template::patterns::mirror_union(&union, &pos, d, plane, tol);
        pos = crate::solve::hex::solve_positions_near(&u, Some(&r)).map_err(|e| {
            err(
                codes::SINGULAR_SYSTEM,
                format!("the block-vertex solve failed: {e:?}"),
                "check the block's divisions",
            )
        })?;
        union = u;
    }
    finish_near(
        name,
        &format!("pair3d, pattern {}", b.pattern),
        p.external().to_vec(),
        internal,
        union,
        variants,
        Some(&pos),
        want_mesh,
    )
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
    let (mesh, quality) = match sweep.mesh {
        Some(m2) if want_mesh => {
            let mesh = crate::mesh::extrude::extrude_mesh(m2, &z, caps.map(Some));
            let quality = quality(&mesh);
            if quality.inverted > 0 {
                return Err(err(
                    codes::INVERTED_ELEMENTS,
                    format!("{} extruded hexes are inverted", quality.inverted),
                    "check the 2D block",
                ));
            }
            (Some(mesh), Some(quality))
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
        quality,
        variants: None,
        extrusion: None,
    })
}

fn fmt3(p: DVec3) -> String {
    format!(
        "({}, {}, {})",
        crate::fmt::fmt_num(p.x),
        crate::fmt::fmt_num(p.y),
        crate::fmt::fmt_num(p.z)
    )
}

pub fn describe(s: &Solid) -> String {
    let mut out = format!(
        "block {} ({}): {} sub-blocks, {} hexes, {} nodes\n",
        s.name,
        s.template,
        s.blocking.hexes.len(),
        s.elements(),
        s.nodes().map_or("?".to_string(), |n| n.to_string())
    );
    out += &format!("  external N = {:?}\n", s.external);
    if s.template.starts_with("pair3d") && s.internal.len() == 9 {
        if s.template != "pair3d" {
            out += "  (divisions and numbers of one part)\n";
        }
        out += &format!(
            "  radial n = {:?} [t_x, t_y, t_z, s_x, s_y, s_z, c], cut split c_t = {}, c_c = {}\n",
            &s.internal[..7],
            s.internal[7],
            s.internal[8]
        );
    } else if !s.internal.is_empty() {
        out += &format!("  internal n = {:?}\n", s.internal);
    }
    if let Some(v) = s.variants {
        out += &format!("  chosen among {v} feasible variants\n");
    }
    let boundary = s.blocking.boundary_vertices();
    let interior: Vec<String> = s
        .blocking
        .vertices
        .iter()
        .enumerate()
        .filter(|(i, _)| !boundary[*i])
        .map(|(i, v)| format!("{} {}", v.name, fmt3(s.positions[i])))
        .collect();
    if interior.len() > 8 {
        out += &format!(
            "  interior block vertices ({}): {}, …\n",
            interior.len(),
            interior[..6].join(", ")
        );
    } else if !interior.is_empty() {
        out += &format!("  interior block vertices: {}\n", interior.join(", "));
    }
    if let Some(q) = &s.quality {
        out += &format!(
            "  quality: min scaled Jacobian {:.4}, max non-orthogonality {:.2}°, max skewness {:.3}",
            q.min_scaled_jacobian, q.max_non_orthogonality, q.max_skewness
        );
    }
    out.trim_end().to_string()
}

/// A member value: a number, a list of numbers, or a 3D point.
pub enum Member {
    Num(f64),
    List(Vec<f64>),
    Point(DVec3),
}

pub const MEMBERS: &[&str] = &[
    "elements",
    "nodes",
    "sub_blocks",
    "N",
    "n",
    "min_scaled_jacobian",
    "max_non_orthogonality",
    "max_skewness",
];

/// Members only the fine mesh can answer.
pub fn needs_mesh(field: &str) -> bool {
    matches!(
        field,
        "nodes" | "min_scaled_jacobian" | "max_non_orthogonality" | "max_skewness"
    )
}

/// A member of `s`; `None` for an unknown name, or for a quality member of a
/// solid built without its mesh (see [`needs_mesh`]).
pub fn member(s: &Solid, field: &str) -> Option<Member> {
    let q = s.quality.as_ref();
    Some(match field {
        "elements" => Member::Num(s.elements() as f64),
        "nodes" => Member::Num(s.nodes()? as f64),
        "sub_blocks" => Member::Num(s.blocking.hexes.len() as f64),
        "N" => Member::List(s.external.iter().map(|&x| x as f64).collect()),
        "n" => Member::List(s.internal.iter().map(|&x| x as f64).collect()),
        "min_scaled_jacobian" => Member::Num(q?.min_scaled_jacobian),
        "max_non_orthogonality" => Member::Num(q?.max_non_orthogonality),
        "max_skewness" => Member::Num(q?.max_skewness),
        f if f.starts_with('N') && f[1..].parse::<usize>().is_ok() => {
            let k: usize = f[1..].parse().ok()?;
            Member::Num(*s.external.get(k)? as f64)
        }
        f => {
            let v = s.blocking.vertex_id(f)?;
            Member::Point(*s.positions.get(v.0 as usize)?)
        }
    })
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
