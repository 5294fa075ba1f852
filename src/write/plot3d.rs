//! Plot3D multi-block structured grid, 2D whole format (`.xyz`): one zone
//! per sub-block, `i` along corner 0→1, `j` along corner 0→3.
//!
//! ASCII (default): `nblocks`, then `idim jdim` per zone (one line each),
//! then per zone all x (i fastest) followed by all y, one value per line.
//! Binary: the same sequence as raw little-endian values, int32 for the
//! counts and float64 for coordinates, no Fortran record markers ("C
//! binary", as read by e.g. Tecplot/Pointwise with that option).
//!
//! Beside it, `X.xyz.json` lists the zones and the 1-to-1 interfaces:
//! for every blocking edge shared by two sub-blocks, the two zone sides with
//! 0-based `[i, j]` index ranges `from`..`to`, aligned so that point `from`
//! of one is point `from` of the other; and for every zone side on the
//! outer boundary, the block edge it lies on.

use super::Output;
use crate::blocking::edge_key;
use serde_json::{json, Value};
use std::collections::BTreeMap;
use std::io::{self, Write};

pub fn write_xyz(w: &mut dyn Write, out: &Output, binary: bool) -> io::Result<()> {
    let m = out.mesh;
    let dims: Vec<[i32; 2]> = m
        .grids
        .iter()
        .map(|g| [g.dims[0] as i32 + 1, g.dims[1] as i32 + 1])
        .collect();
    if binary {
        w.write_all(&(m.grids.len() as i32).to_le_bytes())?;
        for d in &dims {
            w.write_all(&d[0].to_le_bytes())?;
            w.write_all(&d[1].to_le_bytes())?;
        }
    } else {
        writeln!(w, "{}", m.grids.len())?;
        for d in &dims {
            writeln!(w, "{} {}", d[0], d[1])?;
        }
    }
    for g in &m.grids {
        for comp in 0..2 {
            for &n in &g.nodes {
                let p = m.nodes[n as usize];
                let v = if comp == 0 { p.x } else { p.y };
                if binary {
                    w.write_all(&v.to_le_bytes())?;
                } else {
                    writeln!(w, "{v:?}")?;
                }
            }
        }
    }
    Ok(())
}

/// (zone, side, from index, to index), from/to in edge-key order.
type ZoneSide = (usize, usize, [u32; 2], [u32; 2]);

const SIDES: [&str; 4] = ["jmin", "imax", "jmax", "imin"];

/// Index of corner `k` of a zone with `dims` divisions.
fn corner_index(dims: [u32; 2], k: usize) -> [u32; 2] {
    match k % 4 {
        0 => [0, 0],
        1 => [dims[0], 0],
        2 => [dims[0], dims[1]],
        _ => [0, dims[1]],
    }
}

pub fn interfaces(out: &Output) -> Value {
    let m = out.mesh;
    // edge key -> [(zone, side, from corner, to corner)] with from/to in key order
    let mut by_edge: BTreeMap<_, Vec<ZoneSide>> = BTreeMap::new();
    for (z, g) in m.grids.iter().enumerate() {
        for k in 0..4 {
            let (u, v) = (g.corners[k], g.corners[(k + 1) % 4]);
            let (a, b) = (corner_index(g.dims, k), corner_index(g.dims, k + 1));
            let (from, to) = if u <= v { (a, b) } else { (b, a) };
            by_edge
                .entry(edge_key(u, v))
                .or_default()
                .push((z, k, from, to));
        }
    }
    // boundary: which block edge a side's end vertices share
    let side_json = |s: &ZoneSide| json!({"zone": s.0, "name": m.grids[s.0].name, "side": SIDES[s.1], "from": s.2, "to": s.3});
    let mut ifaces = Vec::new();
    let mut boundary = Vec::new();
    for (key, sides) in &by_edge {
        if sides.len() == 2 {
            ifaces.push(json!({"a": side_json(&sides[0]), "b": side_json(&sides[1])}));
        } else {
            let edge = out
                .built
                .blocking
                .shared_curve(key.0, key.1)
                .and_then(|(c, _, _)| out.built.blocking.curves.get(c.0 as usize))
                .map(|c| c.name.clone());
            for s in sides {
                boundary.push(json!({"side": side_json(s), "edge": edge}));
            }
        }
    }
    let zones: Vec<Value> = m
        .grids
        .iter()
        .enumerate()
        .map(|(z, g)| json!({"zone": z, "name": g.name, "idim": g.dims[0] + 1, "jdim": g.dims[1] + 1}))
        .collect();
    json!({
        "format": "plot3d-2d-multiblock-whole",
        "index_base": 0,
        "zones": zones,
        "interfaces": ifaces,
        "boundary": boundary,
    })
}

pub fn write_interfaces(w: &mut dyn Write, out: &Output) -> io::Result<()> {
    serde_json::to_writer_pretty(&mut *w, &interfaces(out)).map_err(io::Error::other)?;
    writeln!(w)
}

/// Plot3D multi-block 3D whole format: `nblocks`, `idim jdim kdim` per zone,
/// then per zone all x, all y, all z (i fastest, then j, then k); one zone
/// per hex sub-block. ASCII or raw little-endian binary as in 2D.
pub fn write_xyz_hex(w: &mut dyn Write, out: &super::HexOutput, binary: bool) -> io::Result<()> {
    let m = out.mesh;
    let dims: Vec<[i32; 3]> = m
        .grids
        .iter()
        .map(|g| g.dims.map(|d| d as i32 + 1))
        .collect();
    if binary {
        w.write_all(&(m.grids.len() as i32).to_le_bytes())?;
        for d in &dims {
            for v in d {
                w.write_all(&v.to_le_bytes())?;
            }
        }
    } else {
        writeln!(w, "{}", m.grids.len())?;
        for d in &dims {
            writeln!(w, "{} {} {}", d[0], d[1], d[2])?;
        }
    }
    for g in &m.grids {
        for comp in 0..3 {
            for &n in &g.nodes {
                let v = m.nodes[n as usize][comp];
                if binary {
                    w.write_all(&v.to_le_bytes())?;
                } else {
                    writeln!(w, "{v:?}")?;
                }
            }
        }
    }
    Ok(())
}
