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
        let mut buf = Vec::with_capacity(m.nodes.len() * 24);
        for p in &m.nodes {
            buf.extend_from_slice(&p.x.to_be_bytes());
            buf.extend_from_slice(&p.y.to_be_bytes());
            buf.extend_from_slice(&0f64.to_be_bytes());
        }
        w.write_all(&buf)?;
        writeln!(w)?;
    } else {
        for p in &m.nodes {
            writeln!(w, "{:?} {:?} 0", p.x, p.y)?;
        }
    }
    let nc = m.cells.len();
    writeln!(w, "CELLS {} {}", nc, nc * 5)?;
    if binary {
        let mut buf = Vec::with_capacity(nc * 20);
        for c in &m.cells {
            buf.extend_from_slice(&4i32.to_be_bytes());
            for &i in c {
                buf.extend_from_slice(&(i as i32).to_be_bytes());
            }
        }
        w.write_all(&buf)?;
        writeln!(w)?;
    } else {
        for c in &m.cells {
            writeln!(w, "4 {} {} {} {}", c[0], c[1], c[2], c[3])?;
        }
    }
    writeln!(w, "CELL_TYPES {nc}")?;
    if binary {
        let buf: Vec<u8> = (0..nc).flat_map(|_| 9i32.to_be_bytes()).collect();
        w.write_all(&buf)?;
        writeln!(w)?;
    } else {
        for _ in 0..nc {
            writeln!(w, "9")?;
        }
    }
    writeln!(w, "CELL_DATA {nc}")?;
    writeln!(w, "SCALARS sub_block int 1")?;
    writeln!(w, "LOOKUP_TABLE default")?;
    let sb = m.cell_sub_block();
    write_ints(w, sb.iter().map(|&x| x as i32), binary)?;
    writeln!(w, "POINT_DATA {}", m.nodes.len())?;
    writeln!(w, "SCALARS block_vertex int 1")?;
    writeln!(w, "LOOKUP_TABLE default")?;
    let nv = m.block_vertex_count;
    let valence = (0..m.nodes.len()).map(|i| if i < nv { m.valence[i] as i32 } else { 0 });
    write_ints(w, valence, binary)?;
    Ok(())
}

fn write_ints(w: &mut dyn Write, xs: impl Iterator<Item = i32>, binary: bool) -> io::Result<()> {
    if binary {
        let buf: Vec<u8> = xs.flat_map(|x| x.to_be_bytes()).collect();
        w.write_all(&buf)?;
        writeln!(w)
    } else {
        for x in xs {
            writeln!(w, "{x}")?;
        }
        Ok(())
    }
}
