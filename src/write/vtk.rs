//! Legacy VTK (`.vtk`), ASCII or binary (big-endian, as the format demands),
//! unstructured grid of quads, with cell data `sub_block` and point data
//! `block_vertex` (valence at block vertices, 0 elsewhere).

use super::Output;
use std::io::{self, Write};

pub fn write_legacy(w: &mut dyn Write, out: &Output, binary: bool) -> io::Result<()> {
    let m = out.mesh;
    writeln!(w, "# vtk DataFile Version 3.0")?;
    writeln!(w, "blkmesh block {}", out.spec.name)?;
    writeln!(w, "{}", if binary { "BINARY" } else { "ASCII" })?;
    writeln!(w, "DATASET UNSTRUCTURED_GRID")?;
    writeln!(w, "POINTS {} double", m.nodes.len())?;
    if binary {
        for p in &m.nodes {
            w.write_all(&p.x.to_be_bytes())?;
            w.write_all(&p.y.to_be_bytes())?;
            w.write_all(&0f64.to_be_bytes())?;
        }
        writeln!(w)?;
    } else {
        for p in &m.nodes {
            writeln!(w, "{:?} {:?} 0", p.x, p.y)?;
        }
    }
    let nc = m.cells.len();
    writeln!(w, "CELLS {} {}", nc, nc * 5)?;
    if binary {
        for c in &m.cells {
            w.write_all(&4i32.to_be_bytes())?;
            for &i in c {
                w.write_all(&(i as i32).to_be_bytes())?;
            }
        }
        writeln!(w)?;
    } else {
        for c in &m.cells {
            writeln!(w, "4 {} {} {} {}", c[0], c[1], c[2], c[3])?;
        }
    }
    writeln!(w, "CELL_TYPES {nc}")?;
    write_ints(w, (0..nc).map(|_| 9), binary)?;
    writeln!(w, "CELL_DATA {nc}")?;
    writeln!(w, "SCALARS sub_block int 1")?;
    writeln!(w, "LOOKUP_TABLE default")?;
    let sb = m.cell_sub_block();
    write_ints(w, sb.iter().map(|&x| x as i32), binary)?;
    writeln!(w, "POINT_DATA {}", m.nodes.len())?;
    writeln!(w, "SCALARS block_vertex int 1")?;
    writeln!(w, "LOOKUP_TABLE default")?;
    write_ints(w, block_vertex_valence(out), binary)?;
    Ok(())
}

/// Per node: the valence of a block vertex, 0 for every other node.
pub fn block_vertex_valence<'a>(out: &'a Output) -> impl Iterator<Item = i32> + 'a {
    let m = out.mesh;
    let nv = m.block_vertex_count;
    (0..m.nodes.len()).map(move |i| {
        if i < nv {
            m.valence.get(i).copied().unwrap_or(0) as i32
        } else {
            0
        }
    })
}

fn write_ints(w: &mut dyn Write, xs: impl Iterator<Item = i32>, binary: bool) -> io::Result<()> {
    if binary {
        for x in xs {
            w.write_all(&x.to_be_bytes())?;
        }
        writeln!(w)
    } else {
        for x in xs {
            writeln!(w, "{x}")?;
        }
        Ok(())
    }
}

/// Legacy VTK for hexes (cell type 12), cell data `sub_block`, point data
/// `block_vertex` (1 at block vertices).
pub fn write_legacy_hex(w: &mut dyn Write, out: &super::HexOutput, binary: bool) -> io::Result<()> {
    let m = out.mesh;
    writeln!(w, "# vtk DataFile Version 3.0")?;
    writeln!(w, "blkmesh block {}", out.name)?;
    writeln!(w, "{}", if binary { "BINARY" } else { "ASCII" })?;
    writeln!(w, "DATASET UNSTRUCTURED_GRID")?;
    writeln!(w, "POINTS {} double", m.nodes.len())?;
    if binary {
        for p in &m.nodes {
            for v in [p.x, p.y, p.z] {
                w.write_all(&v.to_be_bytes())?;
            }
        }
        writeln!(w)?;
    } else {
        for p in &m.nodes {
            writeln!(w, "{:?} {:?} {:?}", p.x, p.y, p.z)?;
        }
    }
    let nc = m.cells.len();
    writeln!(w, "CELLS {} {}", nc, nc * 9)?;
    if binary {
        for c in &m.cells {
            w.write_all(&8i32.to_be_bytes())?;
            for &i in c {
                w.write_all(&(i as i32).to_be_bytes())?;
            }
        }
        writeln!(w)?;
    } else {
        for c in &m.cells {
            writeln!(
                w,
                "8 {} {} {} {} {} {} {} {}",
                c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]
            )?;
        }
    }
    writeln!(w, "CELL_TYPES {nc}")?;
    write_ints(w, (0..nc).map(|_| 12), binary)?;
    writeln!(w, "CELL_DATA {nc}")?;
    writeln!(w, "SCALARS sub_block int 1")?;
    writeln!(w, "LOOKUP_TABLE default")?;
    write_ints(w, m.cell_block.iter().map(|&x| x as i32), binary)?;
    writeln!(w, "POINT_DATA {}", m.nodes.len())?;
    writeln!(w, "SCALARS block_vertex int 1")?;
    writeln!(w, "LOOKUP_TABLE default")?;
    let nv = m.block_vertex_count;
    write_ints(w, (0..m.nodes.len()).map(|i| (i < nv) as i32), binary)?;
    Ok(())
}

/// The boundary side file `X.boundary.vtk` (legacy, ASCII): the same
/// content as `X.boundary.vtu` — cell data `boundary` (patch index), point
/// data `node_id`, and a FIELD with one array per boundary name.
pub fn write_boundary_legacy(w: &mut dyn Write, b: &super::vtu::BoundaryCells) -> io::Result<()> {
    writeln!(w, "# vtk DataFile Version 3.0")?;
    writeln!(w, "blkmesh boundary: {}", b.names.join(" "))?;
    writeln!(w, "ASCII\nDATASET UNSTRUCTURED_GRID")?;
    writeln!(w, "FIELD FieldData {}", b.names.len())?;
    for (k, name) in b.names.iter().enumerate() {
        writeln!(w, "{} 1 1 int\n{k}", super::foam::word(name))?;
    }
    writeln!(w, "POINTS {} double", b.points.len())?;
    for p in &b.points {
        writeln!(w, "{:?} {:?} {:?}", p.x, p.y, p.z)?;
    }
    let size: usize = b.cells.iter().map(|c| c.len() + 1).sum();
    writeln!(w, "CELLS {} {size}", b.cells.len())?;
    for c in &b.cells {
        let s: Vec<String> = c.iter().map(u32::to_string).collect();
        writeln!(w, "{} {}", c.len(), s.join(" "))?;
    }
    writeln!(w, "CELL_TYPES {}", b.cells.len())?;
    for _ in &b.cells {
        writeln!(w, "{}", b.cell_type)?;
    }
    writeln!(
        w,
        "CELL_DATA {}\nSCALARS boundary int 1\nLOOKUP_TABLE default",
        b.cells.len()
    )?;
    for p in &b.patch {
        writeln!(w, "{p}")?;
    }
    writeln!(
        w,
        "POINT_DATA {}\nSCALARS node_id int 1\nLOOKUP_TABLE default",
        b.points.len()
    )?;
    for n in &b.node_ids {
        writeln!(w, "{n}")?;
    }
    Ok(())
}
