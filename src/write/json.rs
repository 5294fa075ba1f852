//! The JSON summary (pinned form, see README): divisions, counts, block
//! vertices, singular vertices, quality.

use super::Output;
use serde_json::{json, Value};
use std::io::{self, Write};

pub fn summary(out: &Output) -> Value {
    let b = out.built;
    let val = b.blocking.valences();
    let vertices: Vec<Value> = b
        .blocking
        .vertices
        .iter()
        .enumerate()
        .map(|(i, v)| {
            json!({
                "name": v.name,
                "pos": [b.positions[i].x, b.positions[i].y],
                "valence": val[i],
                "boundary": v.is_boundary(),
            })
        })
        .collect();
    let singular: Vec<Value> = b
        .singular()
        .iter()
        .map(|(v, valence, p)| json!({"name": b.blocking.vertex(*v).name, "valence": valence, "pos": [p.x, p.y]}))
        .collect();
    let sub_blocks: Vec<Value> = b
        .blocking
        .sub_blocks
        .iter()
        .map(|s| {
            json!({
                "name": s.name,
                "corners": s.corners.iter().map(|c| b.blocking.vertex(*c).name.clone()).collect::<Vec<_>>(),
                "dims": s.dims,
            })
        })
        .collect();
    let q = b.quality;
    let e = &b.external;
    json!({
        "name": out.spec.name,
        "template": b.template.name,
        "orientation": {"corner": b.orientation.corner, "mirror": b.orientation.mirror},
        "external": e,
        "internal": b.internal,
        "elements": b.elements(),
        "nodes": out.mesh.nodes.len(),
        "n_regular": crate::build::n_regular(e),
        "block_vertices": vertices,
        "singular": singular,
        "sub_blocks": sub_blocks,
        "quality": {
            "min_block_angle_deg": q.map(|q| q.min_block_angle_deg),
            "min_element_angle_deg": q.map(|q| q.min_element_angle_deg),
            "max_element_angle_deg": q.map(|q| q.max_element_angle_deg),
            "min_scaled_jacobian": q.map(|q| q.min_scaled_jacobian),
        },
        "edges": out.spec.edge_names,
        "boundary": boundary_2d(out),
        "exact_deviation": b.exact.map(|e| e.0),
    })
}

/// Each boundary name once: its type and how many boundary edges and nodes
/// carry it (the groups every mesh format writes).
fn boundary_2d(out: &Output) -> Vec<Value> {
    let p = out.patches();
    p.patches()
        .iter()
        .zip(p.edges_of(out.mesh))
        .map(|(patch, edges)| {
            let mut nodes: Vec<u32> = edges.iter().flatten().copied().collect();
            nodes.sort_unstable();
            nodes.dedup();
            json!({"name": patch.name, "type": patch.kind.word(), "edges": edges.len(), "nodes": nodes.len()})
        })
        .collect()
}

pub fn write_summary(w: &mut dyn Write, out: &Output) -> io::Result<()> {
    let v = summary(out);
    serde_json::to_writer_pretty(&mut *w, &v).map_err(io::Error::other)?;
    writeln!(w)
}

/// Summary of a hex result: `{"name", "template", "external" (12),
/// "internal", "elements", "nodes", "sub_blocks", "block_vertices":
/// [{"name", "pos": [x, y, z]}], "boundary": [{"name", "type", "faces"}],
/// "quality": {"min_scaled_jacobian",
/// "max_non_orthogonality_deg", "max_skewness", "inverted"}}`.
pub fn summary_hex(out: &super::HexOutput) -> Value {
    let q = crate::hex::quality::quality(out.mesh);
    let vertices: Vec<Value> = out
        .blocking
        .vertices
        .iter()
        .zip(out.positions)
        .map(|(v, p)| json!({"name": v.name, "pos": [p.x, p.y, p.z]}))
        .collect();
    json!({
        "name": out.name,
        "template": out.template,
        "external": out.external,
        "internal": out.internal,
        "elements": out.mesh.cells.len(),
        "nodes": out.mesh.nodes.len(),
        "sub_blocks": out.mesh.grids.len(),
        "block_vertices": vertices,
        "boundary": boundary_3d(out),
        "quality": {
            "min_scaled_jacobian": q.min_scaled_jacobian,
            "max_non_orthogonality_deg": q.max_non_orthogonality,
            "max_skewness": q.max_skewness,
            "inverted": q.inverted,
        }
    })
}

/// Each boundary name once with its type and face count.
fn boundary_3d(out: &super::HexOutput) -> Vec<Value> {
    let Ok(pm) = super::polymesh::boundary_of_hexes(out) else {
        return Vec::new();
    };
    pm.patches
        .iter()
        .zip(&pm.ranges)
        .map(|(p, r)| json!({"name": p.name, "type": p.kind.word(), "faces": r.1}))
        .collect()
}

pub fn write_summary_hex(w: &mut dyn Write, out: &super::HexOutput) -> io::Result<()> {
    let s = serde_json::to_string_pretty(&summary_hex(out)).map_err(io::Error::other)?;
    writeln!(w, "{s}")
}
