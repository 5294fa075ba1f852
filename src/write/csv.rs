//! CSV node table (`.csv`): header `id,x,y,block_vertex`, one row per node
//! in mesh order; `id` is 0-based (the node index used by every other
//! writer, minus one where those are 1-based), coordinates in shortest
//! round-trip form, `block_vertex` the valence at block vertices, else 0.

use super::vtk::block_vertex_valence;
use super::Output;
use std::io::{self, Write};

pub fn write_nodes(w: &mut dyn Write, out: &Output) -> io::Result<()> {
    writeln!(w, "id,x,y,block_vertex")?;
    for ((i, p), v) in out
        .mesh
        .nodes
        .iter()
        .enumerate()
        .zip(block_vertex_valence(out))
    {
        writeln!(w, "{i},{:?},{:?},{v}", p.x, p.y)?;
    }
    Ok(())
}

/// Node table of a hex mesh: `id,x,y,z,block_vertex` (1 at block vertices).
pub fn write_nodes_hex(w: &mut dyn Write, out: &super::HexOutput) -> io::Result<()> {
    writeln!(w, "id,x,y,z,block_vertex")?;
    let nv = out.mesh.block_vertex_count;
    for (i, p) in out.mesh.nodes.iter().enumerate() {
        writeln!(w, "{i},{:?},{:?},{:?},{}", p.x, p.y, p.z, (i < nv) as i32)?;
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
