//! Plot3D multi-block structured grid, 2D or 3D whole format (`.xyz`): one
//! zone per sub-block, `i` along corner 0→1, `j` along corner 0→3 (and `k`
//! along 0→4).
//!
//! ASCII (default): `nblocks`, then `idim jdim [kdim]` per zone (one line
//! each), then per zone all x (i fastest, then j, then k) followed by all
//! y (and all z), one value per line.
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
//! internal side is ever listed as boundary. In 3D the same for zone
//! faces (see [`interfaces_3d`]).

use super::view::{Cells, MeshView};
use serde_json::{json, Value};
use std::collections::HashMap;
use std::io::{self, Write};

pub fn write_xyz(w: &mut dyn Write, v: &MeshView, binary: bool) -> io::Result<()> {
    let nz = v.zone_count();
    if binary {
        w.write_all(&(nz as i32).to_le_bytes())?;
        for z in v.zones() {
            for &d in z.dims {
                w.write_all(&(d as i32 + 1).to_le_bytes())?;
            }
        }
    } else {
        writeln!(w, "{nz}")?;
        for z in v.zones() {
            let d: Vec<String> = z.dims.iter().map(|&d| (d as i32 + 1).to_string()).collect();
            writeln!(w, "{}", d.join(" "))?;
        }
    }
    for z in v.zones() {
        for comp in 0..v.dim() {
            for &n in z.nodes {
                let x = v.coords(n as usize)[comp];
                if binary {
                    w.write_all(&x.to_le_bytes())?;
                } else {
                    writeln!(w, "{x:?}")?;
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
fn interfaces_2d(m: &crate::mesh::Mesh, names: &crate::boundary::BoundaryNames) -> Value {
    let patches = crate::boundary::patches_2d(m, names);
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

/// The interface file of a mesh: zones, interfaces and boundary, found on
/// the fine mesh (2D: zone sides, 3D: zone faces).
pub fn interfaces(v: &MeshView) -> io::Result<Value> {
    match &v.cells {
        Cells::Quads(q) => Ok(interfaces_2d(q.mesh, v.names)),
        Cells::Hexes(h) => interfaces_3d(v, h.mesh),
    }
}

pub fn write_interfaces(w: &mut dyn Write, v: &MeshView) -> io::Result<()> {
    serde_json::to_writer_pretty(&mut *w, &interfaces(v)?).map_err(io::Error::other)?;
    writeln!(w)
}

/// `[i, j, k]` of every node on the surface of every hex zone, by (zone,
/// node id).
fn surface_indices(m: &crate::mesh::hex::HexMesh) -> HashMap<(usize, u32), [u32; 3]> {
    let mut out = HashMap::new();
    for (z, g) in m.grids.iter().enumerate() {
        let [a, b, c] = g.dims;
        for k in 0..=c {
            for j in 0..=b {
                for i in 0..=a {
                    if i == 0 || i == a || j == 0 || j == b || k == 0 || k == c {
                        out.insert((z, g.node(i, j, k)), [i, j, k]);
                    }
                }
            }
        }
    }
    out
}

/// Fine faces of each (zone, local face) by what they meet: another zone's
/// face, or a boundary patch.
type FaceGroups =
    std::collections::BTreeMap<(usize, usize, Result<(usize, usize), usize>), Vec<[u32; 4]>>;

const SIDES3: [&str; 6] = ["kmin", "kmax", "jmin", "imax", "jmax", "imin"];

/// The 3D interface file: for each zone face (named by its fixed index,
/// e.g. `imin`), the parts that meet another zone — as two index ranges
/// and, for the four corners of this zone's range, the matching node
/// indices in the other zone — and the parts on the boundary with their
/// names. Found on the fine mesh, so partial faces (an extruded plain
/// block against a template) are exact.
fn interfaces_3d(v: &MeshView, m: &crate::mesh::hex::HexMesh) -> io::Result<Value> {
    let pm = v.boundary()?;
    let groups = face_groups(&pm, m);
    let surface = surface_indices(m);
    let mut ifaces = Vec::new();
    let mut boundary = Vec::new();
    for (&(z, f, target), faces) in &groups {
        let g = &m.grids[z];
        let Some((lo, hi)) = range_of(&surface, z, faces) else {
            continue;
        };
        let side = json!({"zone": z, "name": g.name, "face": SIDES3[f], "from": lo, "to": hi});
        match target {
            Ok(partner) => {
                if (z, f) > partner {
                    continue; // listed from the other side
                }
                let a = ZoneFace { z, f, lo, hi };
                if let Some(j) = interface_3d(m, &surface, &groups, &a, partner, side, faces.len())
                {
                    ifaces.push(j);
                }
            }
            Err(p) => {
                let patch = &pm.patches[p];
                boundary.push(json!({"side": side, "name": patch.name, "type": patch.kind.word(), "faces": faces.len()}));
            }
        }
    }
    let zones: Vec<Value> = m
        .grids
        .iter()
        .enumerate()
        .map(|(z, g)| json!({"zone": z, "name": g.name, "idim": g.dims[0] + 1, "jdim": g.dims[1] + 1, "kdim": g.dims[2] + 1}))
        .collect();
    Ok(json!({
        "format": "plot3d-3d-multiblock-whole",
        "index_base": 0,
        "zones": zones,
        "interfaces": ifaces,
        "boundary": boundary,
    }))
}

/// The fine faces on the zone faces, by what each meets: a face between
/// two zones by the other zone's face, a boundary face by its patch
/// (faces inside a zone are left out).
fn face_groups(pm: &super::view::Facets, m: &crate::mesh::hex::HexMesh) -> FaceGroups {
    use super::polymesh::{face_neighbours, NONE, OUTWARD_FACES};
    let mut patch_of: HashMap<(u32, u8), usize> = HashMap::new();
    for &(k, start, n) in &pm.groups {
        for f in start..start + n {
            patch_of.insert((pm.owner[f], pm.local[f]), k);
        }
    }
    let nbr = face_neighbours(&m.cells, m.nodes.len());
    let mut zone_of = vec![0usize; m.cells.len()];
    for (z, g) in m.grids.iter().enumerate() {
        let n: usize = g.dims.iter().map(|&d| d as usize).product();
        zone_of[g.first_cell..g.first_cell + n].fill(z);
    }
    let key = |c: &[u32; 8], f: usize| {
        let mut k = OUTWARD_FACES[f].map(|j| c[j]);
        k.sort_unstable();
        k
    };
    let mut groups: FaceGroups = Default::default();
    for (z, g) in m.grids.iter().enumerate() {
        let n: usize = g.dims.iter().map(|&d| d as usize).product();
        for c in g.first_cell..g.first_cell + n {
            let cell = &m.cells[c];
            for f in 0..6 {
                let other = nbr[6 * c + f];
                let face = OUTWARD_FACES[f].map(|j| cell[j]);
                let target = if other == NONE {
                    match patch_of.get(&(c as u32, f as u8)) {
                        Some(&p) => Err(p),
                        None => continue,
                    }
                } else {
                    let z2 = zone_of[other as usize];
                    if z2 == z {
                        continue;
                    }
                    let oc = &m.cells[other as usize];
                    let k = key(cell, f);
                    let f2 = (0..6).find(|&f2| key(oc, f2) == k).unwrap_or(0);
                    Ok((z2, f2))
                };
                groups.entry((z, f, target)).or_default().push(face);
            }
        }
    }
    groups
}

/// The `[i, j, k]` range a set of fine faces covers in zone `z` (none if a
/// node is not on the zone's surface).
fn range_of(
    surface: &HashMap<(usize, u32), [u32; 3]>,
    z: usize,
    faces: &[[u32; 4]],
) -> Option<([u32; 3], [u32; 3])> {
    let mut lo = [u32::MAX; 3];
    let mut hi = [0u32; 3];
    for f in faces {
        for &n in f {
            let idx = *surface.get(&(z, n))?;
            for d in 0..3 {
                lo[d] = lo[d].min(idx[d]);
                hi[d] = hi[d].max(idx[d]);
            }
        }
    }
    Some((lo, hi))
}

/// One side of a 3D interface: zone, local face and its index range.
struct ZoneFace {
    z: usize,
    f: usize,
    lo: [u32; 3],
    hi: [u32; 3],
}

/// The interface between zone face `a` (its JSON `side`, `count` fine
/// faces) and the `partner` zone face: the partner's range and the four
/// corners of `a`'s range with their indices in the partner zone.
fn interface_3d(
    m: &crate::mesh::hex::HexMesh,
    surface: &HashMap<(usize, u32), [u32; 3]>,
    groups: &FaceGroups,
    a: &ZoneFace,
    (z2, f2): (usize, usize),
    side: Value,
    count: usize,
) -> Option<Value> {
    let (g, g2) = (&m.grids[a.z], &m.grids[z2]);
    let (lo, hi) = (a.lo, a.hi);
    // the four corners of this range, over its two free axes
    let free: Vec<usize> = (0..3).filter(|&d| lo[d] != hi[d]).collect();
    if free.len() != 2 {
        return None;
    }
    let (p, q) = (free[0], free[1]);
    let mut points = Vec::new();
    for (up, uq) in [(false, false), (true, false), (true, true), (false, true)] {
        let mut idx = lo;
        idx[p] = if up { hi[p] } else { lo[p] };
        idx[q] = if uq { hi[q] } else { lo[q] };
        let node = g.node(idx[0], idx[1], idx[2]);
        points.push(json!({"a": idx, "b": surface.get(&(z2, node)).copied()}));
    }
    let other = faces_of_partner(groups, z2, f2, a.z, a.f);
    let (lo2, hi2) = range_of(surface, z2, other)?;
    Some(json!({
        "a": side,
        "b": {"zone": z2, "name": g2.name, "face": SIDES3[f2], "from": lo2, "to": hi2},
        "corners": points,
        "faces": count,
    }))
}

fn faces_of_partner(groups: &FaceGroups, z2: usize, f2: usize, z: usize, f: usize) -> &[[u32; 4]] {
    groups
        .get(&(z2, f2, Ok((z, f))))
        .map(Vec::as_slice)
        .unwrap_or(&[])
}
