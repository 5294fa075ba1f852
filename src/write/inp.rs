//! Abaqus input (`.inp`, ASCII): `*NODE` (2D or 3D coordinates),
//! `*ELEMENT, TYPE=CPS4` (counter-clockwise quads) or `TYPE=C3D8` (hexes,
//! node order as Abaqus wants: bottom face counter-clockwise seen from the
//! top, then the top face), one `*ELEMENT` block per sub-block with
//! `ELSET=<sub-block>`, then for each boundary name (all block edges or
//! faces that carry it; unnamed boundary in the default patch) one `*NSET`
//! (its nodes), one `*ELSET` (the elements with a side on it) and one
//! element `*SURFACE` (element, side `S1`…`S4` = corner 1→2 … 4→1 of a
//! quad, faces `S1`…`S6` of a hex), and in 2D for each sub-block `*NSET`
//! (its nodes, ascending). Ids are 1-based; sets list ascending ids.

use super::view::{CellKind, MeshView, NO_OWNER};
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

pub fn write_inp(w: &mut dyn Write, v: &MeshView) -> io::Result<()> {
    let b = v.boundary()?;
    check_set_names(
        b.patches.iter().map(|p| p.name.as_str()),
        v.zones().map(|z| z.name),
    )?;
    writeln!(w, "*HEADING")?;
    writeln!(w, "blkmesh block {}", set_name(v.name))?;
    writeln!(w, "*NODE")?;
    for i in 0..v.point_count() {
        write!(w, "{}", i + 1)?;
        for x in v.coords(i) {
            write!(w, ", {x:?}")?;
        }
        writeln!(w)?;
    }
    let ty = match v.kind() {
        CellKind::Quad => "CPS4",
        CellKind::Hex => "C3D8",
    };
    for zone in v.zones() {
        writeln!(w, "*ELEMENT, TYPE={ty}, ELSET={}", set_name(zone.name))?;
        for c in zone.cells() {
            write!(w, "{}", c + 1)?;
            for &i in v.cell(c) {
                write!(w, ", {}", i + 1)?;
            }
            writeln!(w)?;
        }
    }
    for (p, patch) in b.patches.iter().enumerate() {
        let facets: Vec<usize> = b.of_patch(p).collect();
        let nodes: Vec<u32> = facets.iter().flat_map(|&f| b.facet(f)).copied().collect();
        // a quad's sides and C3D8's faces S1.. are the facets' local
        // sides 0.. (for hexes: OUTWARD_FACES, bottom, top, then the sides
        // over edges 1-2, 2-3, 3-4, 4-1)
        let sides: Vec<(usize, usize)> = facets
            .iter()
            .filter(|&&f| b.owner[f] != NO_OWNER)
            .map(|&f| (b.owner[f] as usize, b.local[f] as usize + 1))
            .collect();
        let elements: Vec<usize> = sides.iter().map(|s| s.0).collect();
        write_sets(
            w,
            &set_name(&patch.name),
            &nodes,
            &elements,
            sides.into_iter(),
        )?;
    }
    if v.kind() == CellKind::Quad {
        for zone in v.zones() {
            writeln!(w, "*NSET, NSET={}", set_name(zone.name))?;
            let mut ids: Vec<u32> = zone.nodes.to_vec();
            ids.sort_unstable();
            ids.dedup();
            id_lines(w, ids.iter().map(|&n| n as u64 + 1))?;
        }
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
