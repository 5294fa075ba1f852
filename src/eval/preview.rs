//! The picture `blk serve` draws (docs/serve.md): a run in preview mode
//! builds every mesh but writes no file; each `write` of a 2D mesh is
//! recorded instead, and the last one (or, with no write, the last block
//! defined) is drawn as the SVG that `write X "x.svg"` would make.

use super::*;

/// What the page shows.
#[derive(Debug, Clone, Default)]
pub struct Preview {
    /// What is drawn (`network of 30 blocks`, `block B`), or why nothing is.
    pub shown: String,
    /// The picture, as `write … ".svg"` writes it.
    pub svg: Option<String>,
    pub nodes: usize,
    pub cells: usize,
    /// `quads` or `hexes`.
    pub cell_kind: &'static str,
    /// A 3D mesh's boundary, for the page's 3D view.
    pub solid: Option<Boundary3d>,
    /// The picture's elements, for hover and colouring.
    pub elements: Option<write::svg::PictureCells>,
}

/// A hex mesh's boundary as the 3D view draws it: the points it uses,
/// its faces by patch, and the sub-block edges as node runs (those with 3
/// or more than 4 sub-blocks around them apart: the singular edges).
#[derive(Debug, Clone, Default)]
pub struct Boundary3d {
    /// x, y, z of each point used.
    pub positions: Vec<f32>,
    /// (name, OpenFOAM type, 4 point indices per face).
    pub patches: Vec<(String, &'static str, Vec<u32>)>,
    pub edges: Vec<Vec<u32>>,
    pub singular: Vec<Vec<u32>>,
}

/// The 3D view's data of a hex mesh (its boundary faces as the writers
/// label them).
fn boundary_3d(
    mesh: &crate::mesh::hex::HexMesh,
    names: &crate::boundary::BoundaryNames,
) -> Option<Boundary3d> {
    let pm = write::polymesh::boundary_of_hexes(mesh, names).ok()?;
    let mut out = Boundary3d::default();
    let mut index: crate::fast_hash::FastMap<u32, u32> = Default::default();
    let mut id = |n: u32, out: &mut Boundary3d| -> u32 {
        *index.entry(n).or_insert_with(|| {
            let p = mesh.nodes[n as usize];
            out.positions.extend([p.x as f32, p.y as f32, p.z as f32]);
            (out.positions.len() / 3 - 1) as u32
        })
    };
    for (p, &(start, count)) in pm.ranges.iter().enumerate() {
        let mut quads = Vec::with_capacity(4 * count);
        for f in &pm.faces[start..start + count] {
            for &n in f {
                quads.push(id(n, &mut out));
            }
        }
        out.patches
            .push((pm.patches[p].name.clone(), pm.patches[p].kind.word(), quads));
    }
    // every sub-block edge once, with the number of sub-blocks around it
    let mut runs: std::collections::BTreeMap<(u32, u32), (Vec<u32>, usize)> = Default::default();
    for g in &mesh.grids {
        let [a, b, c] = g.dims;
        let mut edge = |run: Vec<u32>| {
            let (s, e) = (run[0], run[run.len() - 1]);
            runs.entry((s.min(e), s.max(e)))
                .or_insert_with(|| (run, 0))
                .1 += 1;
        };
        for (j, k) in [(0, 0), (b, 0), (0, c), (b, c)] {
            edge((0..=a).map(|i| g.node(i, j, k)).collect());
        }
        for (i, k) in [(0, 0), (a, 0), (0, c), (a, c)] {
            edge((0..=b).map(|j| g.node(i, j, k)).collect());
        }
        for (i, j) in [(0, 0), (a, 0), (0, b), (a, b)] {
            edge((0..=c).map(|k| g.node(i, j, k)).collect());
        }
    }
    for (_, (run, around)) in runs {
        let ids: Vec<u32> = run.iter().map(|&n| id(n, &mut out)).collect();
        if around == 3 || around > 4 {
            out.singular.push(ids);
        } else {
            out.edges.push(ids);
        }
    }
    Some(out)
}

impl Session {
    /// The variant families of the run (`variants B with …`), in block
    /// order: the page's clickable tables.
    pub fn families(&self) -> Vec<Rc<Family>> {
        self.block_order
            .iter()
            .filter_map(|b| self.blocks.get(name_key(b)))
            .filter_map(|st| st.variants.clone())
            .collect()
    }

    /// The picture of the run: the last 2D mesh written, else the last 2D
    /// block defined.
    pub fn preview(&mut self) -> Preview {
        let mut candidates: Vec<(Value, Span)> = self.previewed.iter().cloned().collect();
        if candidates.is_empty() {
            // the block defined last, 2D or 3D
            let last_2d = self
                .blocks
                .iter()
                .map(|(n, st)| (st.def_span.start, Value::Block(n.to_string())));
            let last_3d = self
                .hex_spans
                .iter()
                .filter(|(n, _)| self.hex_blocks.contains_key(&***n))
                .map(|(n, sp)| (sp.start, Value::HexBlock(n.to_string())));
            if let Some((_, v)) = last_2d.chain(last_3d).max_by_key(|(at, _)| *at) {
                candidates.push((v, Span::default()));
            }
        }
        let Some((v, span)) = candidates.pop() else {
            return Preview {
                shown: "nothing to draw yet: define a block".into(),
                ..Preview::default()
            };
        };
        match self.svg_of(&v, span) {
            Ok(p) => p,
            Err(_) => Preview {
                shown: format!("{} cannot be drawn: see the diagnostics", self.label_of(&v)),
                ..Preview::default()
            },
        }
    }

    fn label_of(&self, v: &Value) -> String {
        match v {
            Value::Block(b) => format!("block {b}"),
            Value::HexBlock(b) => format!("3D block {b}"),
            Value::Network(n) => format!(
                "network of {}",
                crate::fmt::count(n.len(), "block", "blocks")
            ),
            Value::UserBlocking(_) => "blocking".into(),
            other => other.type_name().to_string(),
        }
    }

    fn svg_of(&mut self, v: &Value, span: Span) -> R<Preview> {
        let boundary = self.boundary.clone();
        let label = self.label_of(v);
        let draw = |view: &write::MeshView| -> R<Preview> {
            let mut bytes = Vec::new();
            write::svg::write_svg(&mut bytes, view, false).map_err(|e| {
                Fail::from(Diagnostic::error(codes::WRITE, format!("cannot draw: {e}")))
            })?;
            Ok(Preview {
                shown: label.clone(),
                svg: Some(String::from_utf8_lossy(&bytes).into_owned()),
                nodes: view.point_count(),
                cells: view.cell_count(),
                cell_kind: "quads",
                solid: None,
                elements: write::svg::picture_cells(view),
            })
        };
        match v {
            Value::Block(name) => {
                let b = self.ensure_built(name, false)?;
                let spec = self.blocks[name_key(name)].spec.clone();
                let Some(mesh) = b.mesh.as_ref() else {
                    return Err(Fail::Poisoned);
                };
                draw(&write::MeshView::block(&spec, &b, mesh, &boundary))
            }
            Value::Network(names) => {
                let net = self.network(names, span, false)?;
                let Some(mesh) = net.mesh.as_ref() else {
                    return Err(Fail::Poisoned);
                };
                let name = names.join("+");
                let mut view =
                    write::MeshView::quads(&name, mesh, &net.blocking, &net.positions, &boundary);
                if let write::view::Cells::Quads(q) = &mut view.cells {
                    q.quality = net.quality;
                }
                draw(&view)
            }
            Value::UserBlocking(u) => {
                let placed = user_build(u, span, false)?;
                let Some(mesh) = placed.mesh.as_ref() else {
                    return Err(Fail::Poisoned);
                };
                let mut view = write::MeshView::quads(
                    "blocking",
                    mesh,
                    &placed.blocking,
                    &placed.positions,
                    &boundary,
                );
                if let write::view::Cells::Quads(q) = &mut view.cells {
                    q.quality = placed.quality;
                }
                draw(&view)
            }
            Value::HexBlock(_) | Value::Solid(_) => {
                let s = self.solid(v, span)?;
                let Some(mesh) = s.mesh.as_ref() else {
                    return Err(Fail::Poisoned);
                };
                Ok(Preview {
                    shown: label,
                    svg: None,
                    nodes: mesh.nodes.len(),
                    cells: mesh.cells.len(),
                    cell_kind: "hexes",
                    solid: boundary_3d(mesh, &boundary),
                    elements: None,
                })
            }
            _ => Err(Fail::Poisoned),
        }
    }
}
