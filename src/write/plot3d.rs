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
//! wherever two zones share mesh points along a side (the whole side, or
//! part of it where a plain block meets a template's sub-blocks), the two
//! zone sides with 0-based `[i, j]` index ranges `from`..`to`, aligned so
//! that point `from` of one is point `from` of the other; and every run of
//! a zone side on the outer boundary with its boundary name and type. No
//! internal side is ever listed as boundary.

use super::Output;
use serde_json::{json, Value};
use std::collections::HashMap;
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

/// (zone, side, edge position along the side).
type ZoneSideEdge = (usize, usize, usize);
/// Node ids along a zone side with their `[i, j]` indices.
type SideNodes = Vec<(u32, [u32; 2])>;

/// Node ids along side `k` of a zone (corner k → corner k+1) with their
/// `[i, j]` indices.
fn side_nodes(g: &crate::mesh::SubBlockGrid, k: usize) -> SideNodes {
    let (a, b) = (corner_index(g.dims, k), corner_index(g.dims, k + 1));
    let n = a[0].abs_diff(b[0]).max(a[1].abs_diff(b[1]));
    (0..=n)
        .map(|t| {
            let step = |x: u32, y: u32| if y >= x { x + t } else { x - t };
            let idx = if a[0] == b[0] {
                [a[0], step(a[1], b[1])]
            } else {
                [step(a[0], b[0]), a[1]]
            };
            (g.node(idx[0], idx[1]), idx)
        })
        .collect()
}

/// Interfaces and boundary of the zones, found on the fine mesh: two zone
/// sides that share fine edges meet in a 1-to-1 interface over exactly the
/// shared range (also where a plain block meets several sub-blocks of a
/// template), and every run of unshared edges is boundary, with its name.
pub fn interfaces(out: &Output) -> Value {
    let m = out.mesh;
    let patches = out.patches();
    let sides = patches.side_map(m);
    // fine edge -> the zone sides it lies on, with its position there
    let mut by_edge: HashMap<(u32, u32), Vec<ZoneSideEdge>> = HashMap::new();
    let all: Vec<Vec<SideNodes>> = m
        .grids
        .iter()
        .map(|g| (0..4).map(|k| side_nodes(g, k)).collect())
        .collect();
    for (z, zs) in all.iter().enumerate() {
        for (k, nodes) in zs.iter().enumerate() {
            for (t, w) in nodes.windows(2).enumerate() {
                let (a, b) = (w[0].0, w[1].0);
                by_edge
                    .entry((a.min(b), a.max(b)))
                    .or_default()
                    .push((z, k, t));
            }
        }
    }
    let side_json = |z: usize, k: usize, from: [u32; 2], to: [u32; 2]| json!({"zone": z, "name": m.grids[z].name, "side": SIDES[k], "from": from, "to": to});
    let mut ifaces = Vec::new();
    let mut boundary = Vec::new();
    for (z, zs) in all.iter().enumerate() {
        for (k, nodes) in zs.iter().enumerate() {
            // what each fine edge of this side meets: Ok(other side) or Err(patch)
            let meets: Vec<Result<(usize, usize), Option<usize>>> = nodes
                .windows(2)
                .map(|w| {
                    let key = (w[0].0.min(w[1].0), w[0].0.max(w[1].0));
                    match by_edge[&key]
                        .iter()
                        .find(|&&(z2, k2, _)| (z2, k2) != (z, k))
                    {
                        Some(&(z2, k2, _)) => Ok((z2, k2)),
                        None => Err(sides.get(&key).copied()),
                    }
                })
                .collect();
            let mut t0 = 0;
            while t0 < meets.len() {
                let mut t1 = t0 + 1;
                while t1 < meets.len() && meets[t1] == meets[t0] {
                    t1 += 1;
                }
                let (from, to) = (nodes[t0], nodes[t1]);
                match meets[t0] {
                    Ok((z2, k2)) => {
                        // each interface once, from its smaller side
                        if (z, k) < (z2, k2) {
                            let other = &all[z2][k2];
                            let at = |n: u32| other.iter().find(|x| x.0 == n).map(|x| x.1);
                            if let (Some(bf), Some(bt)) = (at(from.0), at(to.0)) {
                                ifaces.push(json!({
                                    "a": side_json(z, k, from.1, to.1),
                                    "b": side_json(z2, k2, bf, bt),
                                }));
                            }
                        }
                    }
                    Err(p) => {
                        let patch = p.map(|p| &patches.patches()[p]);
                        boundary.push(json!({
                            "side": side_json(z, k, from.1, to.1),
                            "name": patch.map(|p| p.name.clone()),
                            "type": patch.map(|p| p.kind.word()),
                        }));
                    }
                }
                t0 = t1;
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
