//! The JSON summary (pinned form, see README). 2D: divisions, counts,
//! block vertices, singular vertices, sub-blocks, quality, boundary names
//! with their edge and node counts. 3D: `{"name", "template", "external"
//! (12), "internal", "elements", "nodes", "sub_blocks", "block_vertices":
//! [{"name", "pos": [x, y, z]}], "boundary": [{"name", "type", "faces"}],
//! "quality": {"min_scaled_jacobian", "max_non_orthogonality_deg",
//! "max_skewness", "inverted"}}`.

use super::view::{Cells, Facets, Hexes, MeshView, Quads};
use serde_json::{json, Value};
use std::io::{self, Write};

pub fn summary(v: &MeshView) -> Value {
    match &v.cells {
        Cells::Quads(q) => summary_2d(v, q),
        Cells::Hexes(h) => summary_3d(v, h),
    }
}

fn summary_2d(v: &MeshView, q: &Quads) -> Value {
    let b = q.blocking;
    let val = b.valences();
    let vertices: Vec<Value> = b
        .vertices
        .iter()
        .enumerate()
        .map(|(i, x)| {
            json!({
                "name": x.name,
                "pos": [q.positions[i].x, q.positions[i].y],
                "valence": val[i],
                "boundary": x.is_boundary(),
            })
        })
        .collect();
    let singular: Vec<Value> = b
        .singular_valences()
        .into_iter()
        .map(|(s, valence)| {
            let p = q.positions[s.0 as usize];
            json!({"name": b.vertex(s).name, "valence": valence, "pos": [p.x, p.y]})
        })
        .collect();
    let sub_blocks: Vec<Value> = b
        .sub_blocks
        .iter()
        .map(|s| {
            json!({
                "name": s.name,
                "corners": s.corners.iter().map(|c| b.vertex(*c).name.clone()).collect::<Vec<_>>(),
                "dims": s.dims,
            })
        })
        .collect();
    let quality = q.quality;
    let e = v.external;
    json!({
        "name": v.name,
        "template": v.template,
        "orientation": {"corner": q.orientation.corner, "mirror": q.orientation.mirror},
        "external": e,
        "internal": v.internal,
        "elements": b.elements(),
        "nodes": q.mesh.nodes.len(),
        "n_regular": crate::build::n_regular(e),
        "block_vertices": vertices,
        "singular": singular,
        "sub_blocks": sub_blocks,
        "quality": {
            "min_block_angle_deg": quality.map(|q| q.min_block_angle_deg),
            "min_element_angle_deg": quality.map(|q| q.min_element_angle_deg),
            "max_element_angle_deg": quality.map(|q| q.max_element_angle_deg),
            "min_scaled_jacobian": quality.map(|q| q.min_scaled_jacobian),
        },
        "edges": q.edges,
        "grading": q.grading,
        "boundary": boundary(v.boundary().ok().as_ref(), true),
        "exact_deviation": q.exact,
    })
}

fn summary_3d(v: &MeshView, h: &Hexes) -> Value {
    let quality = crate::quality::hex::quality(h.mesh);
    let vertices: Vec<Value> = h
        .blocking
        .vertices
        .iter()
        .zip(h.positions)
        .map(|(x, p)| json!({"name": x.name, "pos": [p.x, p.y, p.z]}))
        .collect();
    json!({
        "name": v.name,
        "template": v.template,
        "external": v.external,
        "internal": v.internal,
        "elements": h.mesh.cells.len(),
        "nodes": h.mesh.nodes.len(),
        "sub_blocks": h.mesh.grids.len(),
        "block_vertices": vertices,
        "boundary": boundary(v.boundary().ok().as_ref(), false),
        "quality": {
            "min_scaled_jacobian": quality.min_scaled_jacobian,
            "max_non_orthogonality_deg": quality.max_non_orthogonality,
            "max_skewness": quality.max_skewness,
            "inverted": quality.inverted,
        }
    })
}

/// Each boundary name once: its type and how many boundary facets carry
/// it (2D: `edges`, and the number of its `nodes`; 3D: `faces`), the
/// groups every mesh format writes.
fn boundary(b: Option<&Facets>, two_d: bool) -> Vec<Value> {
    let Some(b) = b else {
        return Vec::new();
    };
    b.patches
        .iter()
        .enumerate()
        .map(|(p, patch)| {
            let facets: Vec<usize> = b.of_patch(p).collect();
            if !two_d {
                return json!({"name": patch.name, "type": patch.kind.word(), "faces": facets.len()});
            }
            let mut nodes: Vec<u32> = facets.iter().flat_map(|&f| b.facet(f)).copied().collect();
            nodes.sort_unstable();
            nodes.dedup();
            json!({"name": patch.name, "type": patch.kind.word(), "edges": facets.len(), "nodes": nodes.len()})
        })
        .collect()
}

pub fn write_summary(w: &mut dyn Write, v: &MeshView) -> io::Result<()> {
    serde_json::to_writer_pretty(&mut *w, &summary(v)).map_err(io::Error::other)?;
    writeln!(w)
}
