//! Building a 3D block: structured (equal divisions per direction) or
//! `pair3d` with given or chosen internal numbers, arc edges, and the
//! mirrored 2/4/8 patterns.

use super::{box_corners, err, fmt3, HexBlock, HexObjective, HexRefinement, LangError, Solid};
use crate::blocking::hex::structured;
use crate::blocking::hex::HexBlocking;
use crate::codes;
use crate::mesh::hex::fill_projected;
use crate::quality::hex::{min_scaled_jacobian, scaled_jacobian};
use crate::solve::hex::solve_positions;
use crate::template::hex::{Pair3d, Pair3dError};
use glam::DVec3;

/// Node parameters of the 12 host edges for external numbers `n`.
fn edge_params(b: &HexBlock, n: &[u32; 12]) -> Result<[Vec<f64>; 12], LangError> {
    let mut out: [Vec<f64>; 12] = Default::default();
    for (k, p) in out.iter_mut().enumerate() {
        *p = match &b.edges[k] {
            Some(m) => m
                .parameters(n[k], edge_curve(&b.corners, k, &m.shape)?.length())
                .map_err(|e| {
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

/// The curve of host edge `k` of a block with `corners` in shape `shape`.
pub fn edge_curve(
    corners: &[DVec3; 8],
    k: usize,
    shape: &crate::edge_mesh::Shape,
) -> Result<crate::edge_mesh::EdgeCurve, LangError> {
    let (a, b) = crate::blocking::hex::HEX_EDGES[k];
    shape.curve(corners[a], corners[b]).map_err(|e| match (e, shape) {
        (crate::edge_mesh::EdgeMeshError::CollinearArc, crate::edge_mesh::Shape::Arc3 { through }) => err(
            codes::EDGE_MESH,
            format!(
                "edge {k}: the arc's through-point {} is on the straight line from corner {a} to corner {b}",
                fmt3(*through)
            ),
            "move the through-point off the edge (or use line / graded(r) for a straight edge)",
        ),
        (
            e @ (crate::edge_mesh::EdgeMeshError::OffSurface { .. }
            | crate::edge_mesh::EdgeMeshError::Projection(_)),
            _,
        ) => err(
            codes::PROJECTION,
            format!("edge {k} (corner {a} to corner {b}): {e}"),
            "put the edge's corners on the surface (project(p, S) gives the nearest point), and keep its chord off a sphere's centre or a cylinder's axis",
        ),
        (e, _) => err(
            codes::EDGE_MESH,
            format!("edge {k} (corner {a} to corner {b}): {e}"),
            "give the points between the edge's corners, in order, each different from the one before",
        ),
    })
}

/// Puts the nodes of curved host edges on their curves: curve `k` of the
/// blocking is host edge `k`, its nodes at the edge mesh's parameters
/// (arc-length fractions). Block vertices on the edge are pinned to these
/// nodes, so they sit at the curve node with their cumulative index.
fn apply_curves(b: &HexBlock, host: &[DVec3; 8], bl: &mut HexBlocking) -> Result<(), LangError> {
    let curved: Vec<(usize, &crate::edge_mesh::Shape)> = b
        .edges
        .iter()
        .enumerate()
        .filter_map(|(k, m)| match m.as_ref().map(|m| &m.shape) {
            Some(crate::edge_mesh::Shape::Line) | None => None,
            Some(shape) => Some((k, shape)),
        })
        .collect();
    if curved.is_empty() {
        return Ok(());
    }
    if b.pattern != 1 {
        return Err(err(
            codes::ARGUMENT,
            format!(
                "pattern = {} cannot be combined with curved edges",
                b.pattern
            ),
            "use pattern = 1 (the default) on a block with curved edges",
        ));
    }
    for (k, shape) in curved {
        let curve = edge_curve(host, k, shape)?;
        let (a, e) = crate::blocking::hex::HEX_EDGES[k];
        let c = &mut bl.curves[k];
        let len = (host[e] - host[a]).length();
        for p in &mut c.nodes {
            // the straight node's parameter along the chord
            let t = ((*p - host[a]).dot(host[e] - host[a]) / (len * len)).clamp(0.0, 1.0);
            *p = curve.at(t);
        }
    }
    Ok(())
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

/// What a solid is called and numbered by, besides its blocking.
struct Labels<'a> {
    name: &'a str,
    template: String,
    external: Vec<u32>,
    internal: Vec<u32>,
    /// Feasible variants considered by `choose`.
    variants: Option<usize>,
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

fn solve_failed(e: impl std::fmt::Debug) -> LangError {
    err(
        codes::SINGULAR_SYSTEM,
        format!("the block-vertex solve failed: {e:?}"),
        "check the block's divisions",
    )
}

/// Solves the block vertices (nearest `reference` where the energy is
/// singular) and, with `want_mesh`, fills and checks the mesh.
fn finish(
    b: &HexBlock,
    labels: Labels,
    blocking: HexBlocking,
    reference: Option<&[DVec3]>,
    want_mesh: bool,
) -> Result<Solid, LangError> {
    let elements = blocking.elements();
    if crate::blocking::check_size(elements).is_err() {
        return Err(too_large(elements));
    }
    let positions =
        crate::solve::hex::solve_positions_near(&blocking, reference).map_err(solve_failed)?;
    let inconsistent = |e: crate::blocking::hex::HexTopologyError| match e {
        crate::blocking::hex::HexTopologyError::TooLarge { elements, .. } => too_large(elements),
        e => err(
            codes::TOPOLOGY,
            format!("the blocking is inconsistent: {e}"),
            "this is a bug in the template data",
        ),
    };
    let (mesh, jacobian) = if want_mesh {
        let mut projected = crate::mesh::hex::ProjectedFaces::default();
        crate::mesh::faces::add_projected_faces(
            &blocking,
            &positions,
            &b.corners,
            b.pattern == 1,
            &b.face_surfaces,
            &blocking,
            0,
            &mut projected,
        );
        let mesh = fill_projected(&blocking, &positions, &projected).map_err(inconsistent)?;
        let (min_sj, inverted) = min_scaled_jacobian(&mesh);
        if inverted > 0 {
            return Err(err(codes::INVERTED_ELEMENTS,
                format!("{} of {} hexes are inverted (minimum scaled Jacobian {:.3}); nothing is written", inverted, mesh.cells.len(), min_sj),
                "move the block corners apart or choose other internal numbers (choose = max_min_jacobian)",
            ));
        }
        (Some(mesh), Some((min_sj, inverted)))
    } else {
        // the checks `fill` makes, without the mesh
        blocking.edges().map_err(inconsistent)?;
        blocking.check_faces().map_err(inconsistent)?;
        (None, None)
    };
    Ok(Solid {
        name: labels.name.to_string(),
        template: labels.template,
        external: labels.external,
        internal: labels.internal,
        blocking,
        positions,
        mesh,
        jacobian,
        faces: Default::default(),
        variants: labels.variants,
        extrusion: None,
        network: None,
        parts: Vec::new(),
    })
}

/// Builds block `b` as its refinement says, without face names.
pub(super) fn build(name: &str, b: &HexBlock, want_mesh: bool) -> Result<Solid, LangError> {
    match &b.refinement {
        None => structured_block(name, b, want_mesh),
        Some(HexRefinement::Given(p)) => {
            if let Some(n) = b.divisions {
                if n != p.external() {
                    return Err(err(codes::DIVISIONS_MISMATCH,
                        format!("pair3d n = {:?} gives divisions {:?}, but the block has {:?}", p.radial(), p.external(), n),
                        "leave out `divisions`, or use pair3d(choose = …) to pick the internal numbers",
                    ));
                }
            }
            place(name, b, p, None, want_mesh)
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
            let p = choose(b, &n, &fam, *obj)?;
            place(name, b, &p, Some(fam.len()), want_mesh)
        }
        Some(HexRefinement::Swept(t)) => swept_block(name, b, t, want_mesh),
    }
}

/// A 2D template swept through the block: its numbers on both caps, the
/// block's (or `layers`) across.
fn swept_block(
    name: &str,
    b: &HexBlock,
    t: &super::SweptTemplate,
    want_mesh: bool,
) -> Result<Solid, LangError> {
    if b.pattern != 1 {
        return Err(err(
            codes::ARGUMENT,
            "a swept 2D template cannot be combined with a pattern",
            "use pattern only with pair3d",
        ));
    }
    let fixed = t.external();
    let sheets = t.sheets();
    let across_edges = sheets[4].clone();
    if let Some(d) = b.divisions {
        // the template's cap numbers and `layers`, against the block's
        for (e, f) in fixed.iter().enumerate() {
            if let Some(x) = f {
                if d[e] != *x {
                    let fix = match t.cap_numbers() {
                        Some(cap) if !across_edges.contains(&e) => format!("leave out `divisions`, or give the template numbers whose cap edges are {cap:?}"),
                        _ => format!("leave out `divisions` or `layers`, or make them agree (edges {across_edges:?} across)"),
                    };
                    return Err(err(
                        codes::DIVISIONS_MISMATCH,
                        format!(
                            "{} gives edge {e} {x} divisions, but the block has {}",
                            t.describe(),
                            d[e]
                        ),
                        fix,
                    ));
                }
            }
        }
        for edges in &sheets {
            let v: Vec<u32> = edges.iter().map(|&e| d[e]).collect();
            if v.iter().any(|&x| x != v[0]) {
                return Err(err(codes::DIVISIONS_MISMATCH,
                    format!("a swept template needs equal divisions on the edges {edges:?} (one cap edge and its copy, or the four edges across), found {v:?}"),
                    "give parallel edges of the two caps, and the four edges across, one number each",
                ));
            }
        }
    }
    let Some(layers) = t.layers.or_else(|| b.divisions.map(|d| d[across_edges[0]])) else {
        return Err(err(
            codes::NO_DIVISIONS,
            format!("block {name} has no divisions across the swept template"),
            format!("add `layers = k` to the template call, or give the block divisions (edges {across_edges:?} across)"),
        ));
    };
    if layers == 0 {
        return Err(err(
            codes::DIVISION,
            "a swept template needs at least 1 layer",
            "give layers ≥ 1",
        ));
    }
    // the caps' numbers: the template's, or the block's to choose for
    let cap = match (t.cap_numbers(), b.divisions) {
        (Some(c), _) => c,
        (None, Some(d)) => (0..4).map(|e| d[sheets[e][0]]).collect(),
        (None, None) => {
            return Err(err(
                codes::NO_DIVISIONS,
                format!("{}(choose = …) needs the divisions of block {name}'s caps", t.template),
                format!("give the block divisions, put it in a network whose neighbours give them, or give {}(n = [...])", t.template),
            ))
        }
    };
    if let Some(n) = &t.n {
        // the element cap before the edge meshes are allocated
        let elements = t.elements(n, layers);
        if crate::blocking::check_size(elements).is_err() {
            return Err(too_large(elements));
        }
    }
    let n12: [u32; 12] = std::array::from_fn(|e| {
        (0..5)
            .find(|&k| sheets[k].contains(&e))
            .map_or(layers, |k| if k < 4 { cap[k] } else { layers })
    });
    let params = edge_params(b, &n12)?;
    let mut host = HexBlocking {
        curves: crate::blocking::hex::HEX_EDGES
            .iter()
            .enumerate()
            .map(|(e, &(a, z))| {
                crate::blocking::hex::straight_curve(
                    &format!("E{e}"),
                    b.corners[a],
                    b.corners[z],
                    &params[e],
                )
            })
            .collect(),
        ..HexBlocking::default()
    };
    apply_curves(b, &b.corners, &mut host)?;
    let (n, variants) = match &t.n {
        Some(n) => (n.clone(), None),
        None => {
            let (n, count) = super::swept::choose(t, &cap, &host.curves)?;
            (n, Some(count))
        }
    };
    let elements = t.elements(&n, layers);
    if crate::blocking::check_size(elements).is_err() {
        return Err(too_large(elements));
    }
    let bl = super::swept::blocking(t, &n, &params, host.curves)?;
    let mut internal = n;
    internal.push(layers);
    let labels = Labels {
        name,
        template: t.describe(),
        external: n12.to_vec(),
        internal,
        variants,
    };
    finish(b, labels, bl, None, want_mesh)
}

/// An unrefined block: one hex, equal divisions on the four edges of each
/// direction.
fn structured_block(name: &str, b: &HexBlock, want_mesh: bool) -> Result<Solid, LangError> {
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
    apply_curves(b, &b.corners, &mut bl)?;
    let labels = Labels {
        name,
        template: "regular".to_string(),
        external: n.to_vec(),
        internal: vec![n[0], n[1], n[8]],
        variants: None,
    };
    finish(b, labels, bl, None, want_mesh)
}

/// The best of the feasible internal numbers `fam` for divisions `n` by
/// `obj` (the first of equal scores, up to 1e-9).
fn choose(
    b: &HexBlock,
    n: &[u32; 12],
    fam: &[Pair3d],
    obj: HexObjective,
) -> Result<Pair3d, LangError> {
    let host = part_corners(b)?;
    let params = edge_params(b, n)?;
    let mut best: Option<(f64, Pair3d)> = None;
    for p in fam {
        let score = match obj {
            HexObjective::MinElements => -(p.blocking(host, Some(&params)).elements() as f64),
            HexObjective::MaxMinJacobian => {
                let mut bl = p.blocking(host, Some(&params));
                apply_curves(b, &host, &mut bl)?;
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
    match best {
        Some((_, p)) => Ok(p),
        None => Err(err(
            codes::INFEASIBLE,
            "pair3d has no feasible internal numbers for these divisions",
            "change the divisions",
        )),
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
    apply_curves(b, &host, &mut bl)?;
    let mut internal = p.radial();
    internal.extend_from_slice(&p.cut);
    let mut labels = Labels {
        name,
        template: "pair3d".to_string(),
        external: p.external().to_vec(),
        internal,
        variants,
    };
    if b.pattern == 1 {
        return finish(b, labels, bl, None, want_mesh);
    }
    // mirror the part across each split plane in turn, re-solving the
    // union near the mirrored positions
    let mut pos = solve_positions(&bl).map_err(solve_failed)?;
    let mut union = bl;
    let tol = 1e-12 * (b.corners[6] - b.corners[0]).length();
    for (d, &plane) in host[0]
        .to_array()
        .iter()
        .enumerate()
        .take(mirrored_axes(b.pattern))
    {
        let (u, r) = crate::template::patterns::mirror_union(&union, &pos, d, plane, tol);
        pos = crate::solve::hex::solve_positions_near(&u, Some(&r)).map_err(solve_failed)?;
        union = u;
    }
    labels.template = format!("pair3d, pattern {}", b.pattern);
    finish(b, labels, union, Some(&pos), want_mesh)
}
