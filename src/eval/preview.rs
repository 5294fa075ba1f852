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
    /// `quads` (or `hexes` for a 3D mesh, not drawn yet).
    pub cell_kind: &'static str,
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
            if let Some(b) = self.block_order.last() {
                let v = if self.hex_blocks.contains_key(name_key(b)) {
                    Value::HexBlock(b.clone())
                } else {
                    Value::Block(b.clone())
                };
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
                Ok(Preview {
                    shown: format!("{label}: the page draws 2D meshes; 3D is counted only"),
                    svg: None,
                    nodes: s.mesh.as_ref().map_or(0, |m| m.nodes.len()),
                    cells: s.mesh.as_ref().map_or(0, |m| m.cells.len()),
                    cell_kind: "hexes",
                })
            }
            _ => Err(Fail::Poisoned),
        }
    }
}
