//! Abaqus input (`.inp`, ASCII): `*NODE` (2D coordinates), `*ELEMENT,
//! TYPE=CPS4` (counter-clockwise quads, one `*ELEMENT` block per sub-block
//! with `ELSET=<sub-block>`), then for each block edge `*NSET` (its nodes in
//! boundary order) and `*ELSET` (the elements with a side on it), and for
//! each sub-block `*NSET` (its nodes, ascending). Ids are 1-based.

use super::Output;
use std::collections::BTreeMap;
use std::io::{self, Write};

/// Writes ids 16 per line, comma separated.
fn id_lines(w: &mut dyn Write, ids: impl Iterator<Item = u64>) -> io::Result<()> {
    let mut k = 0;
    for id in ids {
        if k > 0 {
            w.write_all(if k % 16 == 0 { b",\n" } else { b", " })?;
        }
        write!(w, "{id}")?;
        k += 1;
    }
    if k > 0 {
        writeln!(w)?;
    }
    Ok(())
}

/// Set names: Abaqus names may not contain commas, quotes or spaces.
fn set_name(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

pub fn write_inp(w: &mut dyn Write, out: &Output) -> io::Result<()> {
    let m = out.mesh;
    writeln!(w, "*HEADING")?;
    writeln!(w, "blkmesh block {}", set_name(&out.spec.name))?;
    writeln!(w, "*NODE")?;
    for (i, p) in m.nodes.iter().enumerate() {
        writeln!(w, "{}, {:?}, {:?}", i + 1, p.x, p.y)?;
    }
    for grid in &m.grids {
        writeln!(w, "*ELEMENT, TYPE=CPS4, ELSET={}", set_name(&grid.name))?;
        let n = (grid.dims[0] * grid.dims[1]) as usize;
        for c in grid.first_cell..grid.first_cell + n {
            let q = m.cells[c];
            writeln!(
                w,
                "{}, {}, {}, {}, {}",
                c + 1,
                q[0] + 1,
                q[1] + 1,
                q[2] + 1,
                q[3] + 1
            )?;
        }
    }
    // directed cell sides -> cell, to find the elements along each edge
    let mut side_cell: BTreeMap<(u32, u32), usize> = BTreeMap::new();
    for (c, q) in m.cells.iter().enumerate() {
        for k in 0..4 {
            let (a, b) = (q[k], q[(k + 1) % 4]);
            side_cell.insert((a.min(b), a.max(b)), c);
        }
    }
    for e in &m.boundary {
        let name = set_name(&e.name);
        writeln!(w, "*NSET, NSET={name}")?;
        id_lines(w, e.nodes.iter().map(|&n| n as u64 + 1))?;
        writeln!(w, "*ELSET, ELSET={name}")?;
        let cells = e.nodes.windows(2).filter_map(|s| {
            side_cell
                .get(&(s[0].min(s[1]), s[0].max(s[1])))
                .map(|&c| c as u64 + 1)
        });
        id_lines(w, cells)?;
    }
    for grid in &m.grids {
        writeln!(w, "*NSET, NSET={}", set_name(&grid.name))?;
        let mut ids: Vec<u32> = grid.nodes.clone();
        ids.sort_unstable();
        ids.dedup();
        id_lines(w, ids.iter().map(|&n| n as u64 + 1))?;
    }
    Ok(())
}

/// Abaqus input for hexes: `*NODE` (x, y, z), `*ELEMENT, TYPE=C3D8` per
/// sub-block with `ELSET=<sub-block>` (node order as Abaqus wants: bottom
/// face counter-clockwise seen from the top, then the top face), and an
/// `*NSET` of the boundary nodes.
pub fn write_inp_hex(w: &mut dyn Write, out: &super::HexOutput) -> io::Result<()> {
    let m = out.mesh;
    writeln!(w, "*HEADING")?;
    writeln!(w, "blkmesh block {}", set_name(out.name))?;
    writeln!(w, "*NODE")?;
    for (i, p) in m.nodes.iter().enumerate() {
        writeln!(w, "{}, {:?}, {:?}, {:?}", i + 1, p.x, p.y, p.z)?;
    }
    for grid in &m.grids {
        writeln!(w, "*ELEMENT, TYPE=C3D8, ELSET={}", set_name(&grid.name))?;
        let n = grid.dims.iter().map(|&d| d as usize).product::<usize>();
        for c in grid.first_cell..grid.first_cell + n {
            let q = m.cells[c];
            write!(w, "{}", c + 1)?;
            for &i in &q {
                write!(w, ", {}", i + 1)?;
            }
            writeln!(w)?;
        }
    }
    writeln!(w, "*NSET, NSET=boundary")?;
    id_lines(
        w,
        (0..m.nodes.len())
            .filter(|&i| m.boundary[i])
            .map(|i| i as u64 + 1),
    )?;
    Ok(())
}
