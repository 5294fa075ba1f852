//! A 2D template swept through a hex block: `refine H with pair(n = [...],
//! along = z)`. The template is laid out on the block's two faces normal to
//! the sweep axis (the *caps*) and joined straight through, so the block is
//! the 2D refinement extruded between two arbitrary faces — what a
//! one-cell-thick OpenFOAM case (pitzDaily) or a duct refined across its
//! section needs inside a 3D network (docs/networks.md, "2D templates in 3D
//! blocks").
//!
//! Work is done in a *frame*: the block's corners relabelled so that the
//! sweep axis is the frame's third axis (a cyclic turn of the axes, so the
//! frame is right-handed as the block is). Frame edges 0..3 are the bottom
//! cap's edges in the 2D block's edge order, 4..7 the top cap's, 8..11 the
//! edges across. The blocking keeps the block's own curves 0..11 (host
//! edges in VTK order, as every 3D blocking does) and adds one curve across
//! for every template vertex that is not a block corner, so the layers
//! across follow the block's own distribution there.

use super::{err, LangError};
use crate::blocking::hex::{Hex, HexBlocking, HexCurve, HexVertex, CORNER_STU, HEX_EDGES};
use crate::blocking::{Blocking, Curve, CurveId};
use crate::build::Objective;
use crate::codes;
use crate::template::{instantiate, Orientation, TemplateDef};
use glam::{DVec2, DVec3};

/// A 2D template swept along one local axis of a hex block.
#[derive(Debug, Clone, PartialEq)]
pub struct SweptTemplate {
    /// The 2D template (`crate::template::find`).
    pub template: &'static str,
    /// Its full internal vector, or `None`: chosen for the caps' numbers
    /// by `objective` (`pair(choose = …)`).
    pub n: Option<Vec<u32>>,
    pub objective: Objective,
    /// The smallest internal number `choose` considers.
    pub min: u32,
    pub orientation: Orientation,
    /// The block's local axis it is swept along (0, 1, 2 = corner 0 → 1,
    /// 0 → 3, 0 → 4).
    pub axis: usize,
    /// Divisions across (along the axis), if given (`layers = k`).
    pub layers: Option<u32>,
}

impl SweptTemplate {
    pub fn def(&self) -> &'static TemplateDef {
        match self.template {
            "midpoint" => crate::template::midpoint(4),
            name => crate::template::find(name).unwrap_or(&crate::template::REGULAR),
        }
    }

    /// Block corner of each frame corner.
    pub fn frame(&self) -> [usize; 8] {
        std::array::from_fn(|c| {
            let f = CORNER_STU[c];
            let stu: [u32; 3] = std::array::from_fn(|d| f[(d + 2 - self.axis) % 3]);
            CORNER_STU.iter().position(|x| *x == stu).unwrap_or(c)
        })
    }

    /// Block edge of each frame edge, and whether the block's edge runs the
    /// frame edge's way.
    pub fn frame_edges(&self) -> [(usize, bool); 12] {
        let f = self.frame();
        std::array::from_fn(|e| {
            let (a, b) = HEX_EDGES[e];
            let (a, b) = (f[a], f[b]);
            HEX_EDGES
                .iter()
                .enumerate()
                .find_map(|(k, &(x, y))| {
                    ((x, y) == (a, b))
                        .then_some((k, true))
                        .or(((x, y) == (b, a)).then_some((k, false)))
                })
                .unwrap_or((e, true))
        })
    }

    /// The 2D template's external numbers in the 2D block's edge order,
    /// when its internal numbers are given.
    pub fn cap_numbers(&self) -> Option<Vec<u32>> {
        let def = self.def();
        let n = self.n.as_ref()?;
        Some(self.orientation.to_block(&def.external_numbers(n)))
    }

    /// The numbers the template fixes, block edge order: both caps' edges
    /// (given internal numbers), and the edges across when `layers` is
    /// given.
    pub fn external(&self) -> [Option<u32>; 12] {
        let cap = self.cap_numbers();
        let mut out = [None; 12];
        for (e, &(k, _)) in self.frame_edges().iter().enumerate() {
            out[k] = match e {
                0..=3 => cap.as_ref().and_then(|c| c.get(e).copied()),
                4..=7 => cap.as_ref().and_then(|c| c.get(e - 4).copied()),
                _ => self.layers,
            };
        }
        out
    }

    /// Block edges that carry one number: each cap edge with its copy on
    /// the other cap, and the four edges across.
    pub fn sheets(&self) -> Vec<Vec<usize>> {
        let fe = self.frame_edges();
        let mut out: Vec<Vec<usize>> = (0..4).map(|e| vec![fe[e].0, fe[e + 4].0]).collect();
        out.push((8..12).map(|e| fe[e].0).collect());
        out
    }

    /// The two cap faces, host-face numbering (x-min, x-max, …, z-max).
    pub fn caps(&self) -> [usize; 2] {
        [2 * self.axis, 2 * self.axis + 1]
    }

    /// `pair(n = […]) along z`-style text of the refinement.
    pub fn describe(&self) -> String {
        format!(
            "{} swept along {}",
            self.template,
            ["x", "y", "z"][self.axis % 3]
        )
    }

    /// Hexes of the swept blocking with internal numbers `n` and `layers`
    /// divisions across.
    pub fn elements(&self, n: &[u32], layers: u32) -> u64 {
        self.def().elements(n).saturating_mul(u64::from(layers))
    }
}

/// The internal numbers for cap numbers `cap` (2D block edge order) by
/// `t.objective`, judged on the bottom cap projected onto its plane: its
/// edges' nodes (`curves`, the 12 host edges) seen along the cap's normal.
/// A curved cap is judged by its projection; the mesh is built on the cap
/// itself. Returns the numbers and how many variants were considered.
pub fn choose(
    t: &SweptTemplate,
    cap: &[u32],
    curves: &[HexCurve],
) -> Result<(Vec<u32>, usize), LangError> {
    let fe = t.frame_edges();
    let side = |e: usize| -> Vec<DVec3> {
        let (k, forward) = fe[e];
        let mut nodes = curves[k].nodes.clone();
        if !forward {
            nodes.reverse();
        }
        nodes
    };
    // frame corner c starts frame edge c
    let p: Vec<DVec3> = (0..4)
        .map(|c| side(c).first().copied().unwrap_or_default())
        .collect();
    let normal = (p[2] - p[0]).cross(p[3] - p[1]).normalize_or_zero();
    let e1 = (p[1] - p[0]).reject_from(normal).normalize_or_zero();
    let e2 = normal.cross(e1);
    let flat = |x: DVec3| DVec2::new((x - p[0]).dot(e1), (x - p[0]).dot(e2));
    let square: Vec<Curve> = (0..4)
        .map(|k| Curve {
            name: format!("E{k}"),
            nodes: side(k).into_iter().map(flat).collect(),
            interior: false,
            named: false,
        })
        .collect();
    crate::build::variant_eval::choose(t.def(), t.orientation, cap, &square, t.objective, t.min)
        .map_err(|e| {
            let def = t.def();
            let rules: Vec<String> = (0..def.sides).map(|k| def.external_formula(k)).collect();
            let why = match e {
                crate::build::BuildError::Infeasible { .. } => "no internal numbers give them".to_string(),
                other => format!("{other:?}"),
            };
            err(
                codes::INFEASIBLE,
                format!(
                    "{} cannot meet the cap divisions {cap:?} ({}, template edge k from the block's corner {}): {why}",
                    t.template,
                    rules.join(", "),
                    t.orientation.corner
                ),
                match crate::divisions::nearest_feasible(
                    def,
                    t.orientation,
                    cap,
                    crate::divisions::Bounds { min: t.min },
                    6,
                ) {
                    Some((dist, near)) => format!(
                        "nearest feasible cap divisions (total change {dist}): {}; or give {}(n = [...])",
                        near.iter().take(4).map(|n| format!("{n:?}")).collect::<Vec<_>>().join(" or "),
                        t.template
                    ),
                    None => format!(
                        "give the caps divisions that fit these sums (every n ≥ {}), or give {}(n = [...])",
                        t.min, t.template
                    ),
                },
            )
        })
}

/// The swept blocking on host `corners` with node parameters `params` of
/// the 12 host edges (VTK order, the edge's own direction) and `curves`
/// their nodes; the cap vertices are solved as the 2D template would solve
/// them on each cap (the 3D solve's face stage is the 2D energy), then every
/// template vertex gets a curve across.
pub fn blocking(
    t: &SweptTemplate,
    n: &[u32],
    params: &[Vec<f64>; 12],
    curves: Vec<HexCurve>,
) -> Result<HexBlocking, LangError> {
    let def = t.def();
    let fe = t.frame_edges();
    let layers = params[fe[8].0].len().saturating_sub(1) as u32;
    // the 2D template on the unit square, each side with its host edge's
    // parameters (the frame's way): vertex pins and (s, t) of every vertex
    let unit = [
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 0.0),
        DVec2::new(1.0, 1.0),
        DVec2::new(0.0, 1.0),
    ];
    let frame_params = |e: usize| -> Vec<f64> {
        let (k, forward) = fe[e];
        if forward {
            params[k].clone()
        } else {
            params[k].iter().rev().map(|p| 1.0 - p).collect()
        }
    };
    let square: Vec<Curve> = (0..4)
        .map(|k| Curve {
            name: format!("E{k}"),
            nodes: frame_params(k)
                .iter()
                .map(|&p| unit[k].lerp(unit[(k + 1) % 4], p))
                .collect(),
            interior: false,
            named: false,
        })
        .collect();
    let b2: Blocking = instantiate(def, n, t.orientation, &square).map_err(|e| {
        err(
            codes::DIVISIONS_MISMATCH,
            format!(
                "the swept template {} does not fit the block: {e:?}",
                def.name
            ),
            "give the template internal numbers that match the block's divisions",
        )
    })?;
    for k in 4..8 {
        if frame_params(k).len() != frame_params(k - 4).len() {
            return Err(err(
                codes::DIVISIONS_MISMATCH,
                format!(
                    "a swept template needs the same divisions on both caps: edges {} and {} differ",
                    fe[k - 4].0,
                    fe[k].0
                ),
                "give the two caps' parallel edges equal numbers",
            ));
        }
    }
    let uv = crate::solve::solve_positions(&b2).unwrap_or_else(|_| {
        // the weights across only; a singular 2D solve is reported by the
        // 3D solve of the caps
        vec![DVec2::splat(0.5); b2.vertices.len()]
    });
    let nv = b2.vertices.len();
    let mut vertices = Vec::with_capacity(2 * nv);
    for (level, tag) in [(0usize, "bottom"), (1, "top")] {
        for v in &b2.vertices {
            let on_curves = v
                .on_curves
                .iter()
                .map(|&(CurveId(c), i)| {
                    let (k, forward) = fe[c as usize + 4 * level];
                    let last = params[k].len() as u32 - 1;
                    (k as u32, if forward { i } else { last - i })
                })
                .collect();
            vertices.push(HexVertex {
                name: format!("{}_{tag}", v.name),
                on_curves,
            });
        }
    }
    let hexes: Vec<Hex> = b2
        .sub_blocks
        .iter()
        .map(|sb| crate::mesh::extrude::prism(sb, nv as u32, layers))
        .collect();
    let mut bl = HexBlocking {
        vertices,
        hexes,
        curves,
        surfaces: Vec::new(),
    };
    // the caps: the 3D solve's face stage (the 2D energy on each cap)
    let pos = crate::solve::hex::solve_positions(&bl).map_err(|e| {
        err(
            codes::SINGULAR_SYSTEM,
            format!("the block-vertex solve failed: {e:?}"),
            "check the block's divisions",
        )
    })?;
    // a curve across through every template vertex off the block corners:
    // the four edges across blended by the vertex's (s, t), so that its
    // layers are the block's layers there
    let across: [Vec<DVec3>; 4] = std::array::from_fn(|i| {
        let (k, forward) = fe[8 + i];
        let mut nodes = bl.curves[k].nodes.clone();
        if !forward {
            nodes.reverse();
        }
        nodes
    });
    let across_params: [Vec<f64>; 4] = std::array::from_fn(|i| frame_params(8 + i));
    // a template vertex at a block corner is on a host edge across already
    let corner_of = |v: usize| -> bool {
        b2.vertices[v]
            .on_curves
            .iter()
            .any(|&(CurveId(c), i)| i == 0 || i + 1 == square[c as usize].nodes.len() as u32)
    };
    for v in 0..nv {
        if corner_of(v) {
            // a block corner: its copies are the ends of a host edge across
            let Some(c) = b2.vertices[v]
                .on_curves
                .iter()
                .find_map(|&(CurveId(c), i)| {
                    let last = square[c as usize].nodes.len() as u32 - 1;
                    match i {
                        0 => Some(c as usize),
                        i if i == last => Some((c as usize + 1) % 4),
                        _ => None,
                    }
                })
            else {
                continue;
            };
            let (k, forward) = fe[8 + c];
            let last = params[k].len() as u32 - 1;
            let (lo, hi) = if forward { (0, last) } else { (last, 0) };
            bl.vertices[v].on_curves.push((k as u32, lo));
            bl.vertices[v + nv].on_curves.push((k as u32, hi));
            continue;
        }
        let (s, r) = (uv[v].x.clamp(0.0, 1.0), uv[v].y.clamp(0.0, 1.0));
        let w = [(1.0 - s) * (1.0 - r), s * (1.0 - r), s * r, (1.0 - s) * r];
        let (bottom, top) = (pos[v], pos[v + nv]);
        let shift =
            |k: usize| -> DVec3 { (0..4).map(|e| w[e] * (across[e][k] - across[e][0])).sum() };
        let gap = top - bottom - shift(layers as usize);
        let mut nodes: Vec<DVec3> = (0..=layers as usize)
            .map(|k| {
                let lambda: f64 = (0..4).map(|e| w[e] * across_params[e][k]).sum();
                bottom + shift(k) + lambda * gap
            })
            .collect();
        // the ends exactly where the caps put them
        nodes[0] = bottom;
        nodes[layers as usize] = top;
        let c = bl.curves.len() as u32;
        bl.curves.push(HexCurve {
            name: format!("{}_across", b2.vertices[v].name),
            nodes,
        });
        bl.vertices[v].on_curves.push((c, 0));
        bl.vertices[v + nv].on_curves.push((c, layers));
    }
    Ok(bl)
}
