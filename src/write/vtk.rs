//! Legacy VTK (`.vtk`), ASCII or binary (big-endian, as the format demands),
//! unstructured grid of quads or hexes, with cell data `sub_block` and
//! point data `block_vertex` (2D: the valence at block vertices, 3D: 1 at
//! block vertices; 0 elsewhere).

use super::view::{CellKind, MeshView};
use std::io::{self, Write};

/// Legacy VTK of quads (cell type 9) or hexes (cell type 12), cell data
/// `sub_block`, point data `block_vertex`.
pub fn write_legacy(w: &mut dyn Write, v: &MeshView, binary: bool) -> io::Result<()> {
    let np = v.point_count();
    writeln!(w, "# vtk DataFile Version 3.0")?;
    writeln!(w, "blkmesh block {}", v.name)?;
    writeln!(w, "{}", if binary { "BINARY" } else { "ASCII" })?;
    writeln!(w, "DATASET UNSTRUCTURED_GRID")?;
    writeln!(w, "POINTS {np} double")?;
    if binary {
        for p in v.points() {
            for x in [p.x, p.y, p.z] {
                w.write_all(&x.to_be_bytes())?;
            }
        }
        writeln!(w)?;
    } else {
        write_points_ascii(w, v)?;
    }
    let nc = v.cell_count();
    let k = v.nodes_per_cell();
    writeln!(w, "CELLS {} {}", nc, nc * (k + 1))?;
    if binary {
        for c in 0..nc {
            w.write_all(&(k as i32).to_be_bytes())?;
            for &i in v.cell(c) {
                w.write_all(&(i as i32).to_be_bytes())?;
            }
        }
        writeln!(w)?;
    } else {
        for c in 0..nc {
            write!(w, "{k}")?;
            for &i in v.cell(c) {
                write!(w, " {i}")?;
            }
            writeln!(w)?;
        }
    }
    writeln!(w, "CELL_TYPES {nc}")?;
    let ty = cell_type(v.kind());
    write_ints(w, (0..nc).map(|_| i32::from(ty)), binary)?;
    writeln!(w, "CELL_DATA {nc}")?;
    writeln!(w, "SCALARS sub_block int 1")?;
    writeln!(w, "LOOKUP_TABLE default")?;
    write_ints(w, v.cell_zones().map(|x| x as i32), binary)?;
    writeln!(w, "POINT_DATA {np}")?;
    writeln!(w, "SCALARS block_vertex int 1")?;
    writeln!(w, "LOOKUP_TABLE default")?;
    write_ints(w, v.block_vertex_values(), binary)?;
    Ok(())
}

/// VTK's cell type: 9 (quad) or 12 (hexahedron).
pub(crate) fn cell_type(kind: CellKind) -> u8 {
    match kind {
        CellKind::Quad => 9,
        CellKind::Hex => 12,
    }
}

/// ASCII points, one a line: `x y z` in shortest round-trip form; a 2D
/// mesh's z is written `0`.
pub(crate) fn write_points_ascii(w: &mut dyn Write, v: &MeshView) -> io::Result<()> {
    for n in 0..v.point_count() {
        match *v.coords(n) {
            [x, y] => writeln!(w, "{x:?} {y:?} 0")?,
            [x, y, z] => writeln!(w, "{x:?} {y:?} {z:?}")?,
            _ => {}
        }
    }
    Ok(())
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
