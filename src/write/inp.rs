//! Abaqus input (`.inp`, ASCII): `*NODE` (2D coordinates), `*ELEMENT,
//! TYPE=CPS4` (counter-clockwise quads, one `*ELEMENT` block per sub-block
//! with `ELSET=<sub-block>`), then for each boundary name (all block edges
//! that carry it; unnamed boundary in the default patch) one `*NSET` (its
//! nodes), one `*ELSET` (the elements with a side on it) and one element
//! `*SURFACE` (element, side `S1`…`S4` = corner 1→2 … 4→1), and for each
//! sub-block `*NSET` (its nodes, ascending). Ids are 1-based; sets list
//! ascending ids.

use super::Output;
use std::collections::HashMap;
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

/// Abaqus set names are case-insensitive and share one namespace with the
/// sub-block sets: a boundary name must differ from all of them in more
/// than case.
fn check_set_names<'a>(
    boundary: impl Iterator<Item = &'a str>,
    sub_blocks: impl Iterator<Item = &'a str>,
) -> io::Result<()> {
    let mut seen: std::collections::HashMap<String, String> = sub_blocks
        .map(|s| (set_name(s).to_ascii_uppercase(), format!("sub-block {s}")))
        .collect();
    for b in boundary {
        if let Some(other) = seen.insert(
            set_name(b).to_ascii_uppercase(),
            format!("boundary name {b}"),
        ) {
            return Err(io::Error::other(super::Unsupported(format!(
                "Abaqus set names ignore case: boundary name {b:?} clashes with {other}"
            ))));
        }
    }
    Ok(())
}

pub fn write_inp(w: &mut dyn Write, out: &Output) -> io::Result<()> {
    let m = out.mesh;
    let patches = out.patches();
    check_set_names(
        patches.patches().iter().map(|p| p.name.as_str()),
        m.grids.iter().map(|g| g.name.as_str()),
    )?;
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
    // cell sides -> (cell, side), to find the elements along each edge
    let mut side_cell: HashMap<(u32, u32), (usize, usize)> = HashMap::new();
    for (c, q) in m.cells.iter().enumerate() {
        for k in 0..4 {
            let (a, b) = (q[k], q[(k + 1) % 4]);
            side_cell.insert((a.min(b), a.max(b)), (c, k));
        }
    }
    for (name, edges) in patches
        .patches()
        .iter()
        .map(|p| set_name(&p.name))
        .zip(patches.edges_of(m))
    {
        let sides: Vec<(usize, usize)> = edges
            .iter()
            .filter_map(|s| side_cell.get(&(s[0].min(s[1]), s[0].max(s[1]))).copied())
            .collect();
        let nodes: Vec<u32> = edges.iter().flatten().copied().collect();
        let elements: Vec<usize> = sides.iter().map(|s| s.0).collect();
        write_sets(
            w,
            &name,
            &nodes,
            &elements,
            sides.iter().map(|&(c, k)| (c, k + 1)),
        )?;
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
/// face counter-clockwise seen from the top, then the top face), and per
/// boundary name an `*NSET`, `*ELSET` and `*SURFACE` (faces S1…S6).
pub fn write_inp_hex(w: &mut dyn Write, out: &super::HexOutput) -> io::Result<()> {
    let m = out.mesh;
    let pm = super::polymesh::boundary_of_hexes(out).map_err(io::Error::other)?;
    check_set_names(
        pm.patches.iter().map(|p| p.name.as_str()),
        m.grids.iter().map(|g| g.name.as_str()),
    )?;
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
    let first = pm.neighbour.len();
    for (p, &(start, n)) in pm.patches.iter().zip(&pm.ranges) {
        let faces = start..start + n;
        let nodes: Vec<u32> = pm.faces[faces.clone()].iter().flatten().copied().collect();
        let elements: Vec<usize> = pm.owner[faces.clone()]
            .iter()
            .map(|&c| c as usize)
            .collect();
        // C3D8 faces S1..S6 are OUTWARD_FACES 0..5 (bottom, top, then the
        // sides over edges 1-2, 2-3, 3-4, 4-1)
        let sides = faces.map(|f| {
            (
                pm.owner[f] as usize,
                pm.boundary_local[f - first] as usize + 1,
            )
        });
        write_sets(w, &set_name(&p.name), &nodes, &elements, sides)?;
    }
    Ok(())
}

/// One boundary name: `*NSET` (its nodes, ascending), `*ELSET` (elements
/// with a face on it, ascending) and an element-based `*SURFACE` (element,
/// face id `S1`…) on which loads and contact can be applied.
fn write_sets(
    w: &mut dyn Write,
    name: &str,
    nodes: &[u32],
    elements: &[usize],
    sides: impl Iterator<Item = (usize, usize)>,
) -> io::Result<()> {
    let mut nodes = nodes.to_vec();
    nodes.sort_unstable();
    nodes.dedup();
    let mut elements = elements.to_vec();
    elements.sort_unstable();
    elements.dedup();
    writeln!(w, "*NSET, NSET={name}")?;
    id_lines(w, nodes.iter().map(|&n| n as u64 + 1))?;
    writeln!(w, "*ELSET, ELSET={name}")?;
    id_lines(w, elements.iter().map(|&c| c as u64 + 1))?;
    writeln!(w, "*SURFACE, TYPE=ELEMENT, NAME={name}")?;
    for (c, s) in sides {
        writeln!(w, "{}, S{s}", c + 1)?;
    }
    Ok(())
}
