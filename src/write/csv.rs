//! CSV node table (`.csv`): header `id,x,y,block_vertex` (3D:
//! `id,x,y,z,block_vertex`), one row per node
//! in mesh order; `id` is 0-based (the node index used by every other
//! writer, minus one where those are 1-based), coordinates in shortest
//! round-trip form, `block_vertex` the valence at block vertices (3D: 1),
//! else 0.

use super::view::MeshView;
use std::io::{self, Write};

/// The node table: `id,x,y,block_vertex` (2D: the valence at block
/// vertices) or `id,x,y,z,block_vertex` (3D: 1 at block vertices).
pub fn write_nodes(w: &mut dyn Write, v: &MeshView) -> io::Result<()> {
    let axes = ["x", "y", "z"];
    writeln!(w, "id,{},block_vertex", axes[..v.dim()].join(","))?;
    for (i, b) in v.block_vertex_values().enumerate() {
        write!(w, "{i}")?;
        for x in v.coords(i) {
            write!(w, ",{x:?}")?;
        }
        writeln!(w, ",{b}")?;
    }
    Ok(())
}

/// The boundary table `X.boundary.csv` beside `X.csv`: one row per boundary
/// edge (2D: `name,type,node0,node1`) or face (3D: `name,type,node0..node3`,
/// counter-clockwise seen from outside), node ids as in `X.csv`, names in
/// patch order.
pub fn write_boundary(w: &mut dyn Write, b: &super::vtu::BoundaryCells) -> io::Result<()> {
    let n = if b.cell_type == 3 { 2 } else { 4 };
    let cols: Vec<String> = (0..n).map(|k| format!("node{k}")).collect();
    writeln!(w, "name,type,{}", cols.join(","))?;
    for (cell, &p) in b.cells.iter().zip(&b.patch) {
        let ids: Vec<String> = cell
            .iter()
            .map(|&k| b.node_ids[k as usize].to_string())
            .collect();
        writeln!(
            w,
            "{},{},{}",
            b.names[p as usize],
            b.types[p as usize],
            ids.join(",")
        )?;
    }
    Ok(())
}
