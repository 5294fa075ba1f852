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
