//! OpenFOAM `blockMeshDict` (ASCII): the blocking extruded one cell thick.
//!
//! Vertices: the block vertices at z = 0 (labels 0..nv) and again at
//! z = 0.1·extent (labels nv..2nv), extent = larger side of the bounding
//! box. One `hex` per sub-block with its divisions `(a b 1)`. Each in-plane
//! hex edge gets `edgeGrading`: `1` where our nodes are uniform, otherwise a
//! multi-section grading with one section per cell, `(length 1 1)`, so that
//! blockMesh's length fractions are our cumulative chord lengths. Edges whose
//! nodes are not on the straight line are `polyLine`s through our nodes
//! (blockMesh parameterises polyLines by chord length). Together, blockMesh
//! puts every node of every blocking edge exactly where we have it; inside a
//! sub-block it interpolates by itself, which equals our fill wherever the
//! sub-block's four sides are straight and uniform.
//!
//! Patches: one `patch` per block edge name, and `frontAndBack` (`empty`).

use super::Output;
use crate::blocking::{edge_key, EdgeKey};
use glam::DVec2;
use std::collections::BTreeMap;
use std::io::{self, Write};

fn word(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.is_empty() {
        "_".to_string()
    } else {
        s
    }
}

fn lengths(p: &[DVec2]) -> Vec<f64> {
    p.windows(2).map(|w| (w[1] - w[0]).length()).collect()
}

fn is_uniform(p: &[DVec2]) -> bool {
    let l = lengths(p);
    let total: f64 = l.iter().sum();
    let n = l.len().max(1) as f64;
    l.iter().all(|&x| (x - total / n).abs() <= 1e-12 * total)
}

fn is_straight(p: &[DVec2]) -> bool {
    let (Some(&a), Some(&b)) = (p.first(), p.last()) else {
        return true;
    };
    let d = b - a;
    let len = d.length();
    p.iter()
        .all(|&q| (q - a).perp_dot(d).abs() <= 1e-12 * len * len.max(f64::MIN_POSITIVE))
}

fn grading(p: &[DVec2]) -> String {
    if is_uniform(p) {
        return "1".to_string();
    }
    let secs: Vec<String> = lengths(p).iter().map(|l| format!("({l:?} 1 1)")).collect();
    format!("({})", secs.join(" "))
}

pub fn write_block_mesh_dict(w: &mut dyn Write, out: &Output) -> io::Result<()> {
    let m = out.mesh;
    let bl = &out.built.blocking;
    let pos = &out.built.positions;
    let nv = pos.len();
    let (lo, hi) = pos.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let extent = (hi - lo).max_element();
    let dz = if extent.is_finite() && extent > 0.0 {
        0.1 * extent
    } else {
        1.0
    };
    // node positions of every blocking edge, from key.0 to key.1
    let mut edge_pts: BTreeMap<EdgeKey, Vec<DVec2>> = BTreeMap::new();
    let mut edge_use: BTreeMap<EdgeKey, usize> = BTreeMap::new();
    let side_pts = |g: &crate::mesh::SubBlockGrid, k: usize| -> Vec<DVec2> {
        let [a, b] = g.dims;
        let ids: Vec<u32> = match k {
            0 => (0..=a).map(|i| g.node(i, 0)).collect(),
            1 => (0..=b).map(|j| g.node(a, j)).collect(),
            2 => (0..=a).rev().map(|i| g.node(i, b)).collect(),
            _ => (0..=b).rev().map(|j| g.node(0, j)).collect(),
        };
        ids.iter().map(|&n| m.nodes[n as usize]).collect()
    };
    for g in &m.grids {
        for k in 0..4 {
            let (u, v) = (g.corners[k], g.corners[(k + 1) % 4]);
            let key = edge_key(u, v);
            *edge_use.entry(key).or_default() += 1;
            edge_pts.entry(key).or_insert_with(|| {
                let mut p = side_pts(g, k);
                if u > v {
                    p.reverse();
                }
                p
            });
        }
    }
    // along hex edge u -> v
    let directed = |u: crate::blocking::VertexId, v: crate::blocking::VertexId| -> Vec<DVec2> {
        let mut p = edge_pts.get(&edge_key(u, v)).cloned().unwrap_or_default();
        if u > v {
            p.reverse();
        }
        p
    };

    writeln!(
        w,
        "FoamFile\n{{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n    object      blockMeshDict;\n}}"
    )?;
    writeln!(
        w,
        "// blkmesh block {}: the 2D blocking extruded one cell thick",
        word(&out.spec.name)
    )?;
    writeln!(w, "scale 1;")?;
    writeln!(w, "vertices\n(")?;
    for (z, zv) in [(0, 0.0), (1, dz)] {
        for (i, p) in pos.iter().enumerate() {
            writeln!(
                w,
                "    ({:?} {:?} {:?}) // {} {}",
                p.x,
                p.y,
                zv,
                i + z * nv,
                bl.vertices.get(i).map(|v| v.name.as_str()).unwrap_or("")
            )?;
        }
    }
    writeln!(w, ");")?;
    writeln!(w, "blocks\n(")?;
    for g in &m.grids {
        let c = g.corners.map(|v| v.0 as usize);
        let bottom = grading(&directed(g.corners[0], g.corners[1]));
        let top = grading(&directed(g.corners[3], g.corners[2]));
        let left = grading(&directed(g.corners[0], g.corners[3]));
        let right = grading(&directed(g.corners[1], g.corners[2]));
        writeln!(
            w,
            "    // {}\n    hex ({} {} {} {} {} {} {} {}) ({} {} 1)\n        edgeGrading ({bottom} {top} {top} {bottom}  {left} {right} {right} {left}  1 1 1 1)",
            word(&g.name),
            c[0],
            c[1],
            c[2],
            c[3],
            c[0] + nv,
            c[1] + nv,
            c[2] + nv,
            c[3] + nv,
            g.dims[0],
            g.dims[1]
        )?;
    }
    writeln!(w, ");")?;
    writeln!(w, "edges\n(")?;
    for (key, p) in &edge_pts {
        if p.len() <= 2 || is_straight(p) {
            continue;
        }
        for (z, zv) in [(0, 0.0), (1, dz)] {
            write!(
                w,
                "    polyLine {} {} (",
                key.0 .0 as usize + z * nv,
                key.1 .0 as usize + z * nv
            )?;
            for (k, q) in p[1..p.len() - 1].iter().enumerate() {
                if k > 0 {
                    w.write_all(b" ")?;
                }
                write!(w, "({:?} {:?} {:?})", q.x, q.y, zv)?;
            }
            writeln!(w, ")")?;
        }
    }
    writeln!(w, ");")?;
    // patches per block edge (curve) name, merged by name, in curve order
    let mut patches: Vec<(String, Vec<[usize; 4]>)> = bl
        .curves
        .iter()
        .map(|c| (word(&c.name), Vec::new()))
        .collect();
    for g in &m.grids {
        for k in 0..4 {
            let (u, v) = (g.corners[k], g.corners[(k + 1) % 4]);
            if edge_use.get(&edge_key(u, v)) != Some(&1) {
                continue;
            }
            if let Some((c, _, _)) = bl.shared_curve(u, v) {
                if let Some(patch) = patches.get_mut(c.0 as usize) {
                    let (u, v) = (u.0 as usize, v.0 as usize);
                    patch.1.push([u, v, v + nv, u + nv]);
                }
            }
        }
    }
    let mut merged: Vec<(String, Vec<[usize; 4]>)> = Vec::new();
    for (name, faces) in patches {
        match merged.iter_mut().find(|(n, _)| *n == name) {
            Some((_, f)) => f.extend(faces),
            None => merged.push((name, faces)),
        }
    }
    writeln!(w, "boundary\n(")?;
    let face = |f: &[usize; 4]| format!("({} {} {} {})", f[0], f[1], f[2], f[3]);
    for (name, faces) in &merged {
        let fs: Vec<String> = faces.iter().map(face).collect();
        writeln!(
            w,
            "    {name}\n    {{\n        type patch;\n        faces ( {} );\n    }}",
            fs.join(" ")
        )?;
    }
    let mut fb = Vec::new();
    for g in &m.grids {
        let c = g.corners.map(|v| v.0 as usize);
        fb.push(face(&[c[0], c[3], c[2], c[1]]));
        fb.push(face(&[c[0] + nv, c[1] + nv, c[2] + nv, c[3] + nv]));
    }
    writeln!(
        w,
        "    frontAndBack\n    {{\n        type empty;\n        faces ( {} );\n    }}",
        fb.join(" ")
    )?;
    writeln!(w, ");")?;
    writeln!(w, "mergePatchPairs ();")?;
    Ok(())
}

fn lengths3(p: &[glam::DVec3]) -> Vec<f64> {
    p.windows(2).map(|w| (w[1] - w[0]).length()).collect()
}

fn grading3(p: &[glam::DVec3]) -> String {
    let l = lengths3(p);
    let total: f64 = l.iter().sum();
    let n = l.len().max(1) as f64;
    if l.iter().all(|&x| (x - total / n).abs() <= 1e-12 * total) {
        return "1".to_string();
    }
    let secs: Vec<String> = l.iter().map(|l| format!("({l:?} 1 1)")).collect();
    format!("({})", secs.join(" "))
}

fn is_straight3(p: &[glam::DVec3]) -> bool {
    let (Some(&a), Some(&b)) = (p.first(), p.last()) else {
        return true;
    };
    let d = b - a;
    let len = d.length();
    p.iter()
        .all(|&q| (q - a).cross(d).length() <= 1e-12 * len * len.max(f64::MIN_POSITIVE))
}

/// OpenFOAM `blockMeshDict` of a hex blocking: one `hex` per sub-block
/// (VTK corner order is blockMesh's), `edgeGrading` per edge as in 2D
/// (multi-section grading reproducing our nodes where they are not
/// uniform), `polyLine`s for curved edges, and every boundary face in the
/// default patch `walls` (type wall).
pub fn write_block_mesh_dict_hex(w: &mut dyn Write, out: &super::HexOutput) -> io::Result<()> {
    use crate::hex::mesh::edge_points;
    let bl = out.blocking;
    let pos = out.positions;
    writeln!(
        w,
        "FoamFile\n{{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n    object      blockMeshDict;\n}}"
    )?;
    writeln!(
        w,
        "// blkmesh block {}: hex blocking ({})",
        word(out.name),
        word(out.template)
    )?;
    writeln!(w, "scale 1;")?;
    writeln!(w, "vertices\n(")?;
    for (i, p) in pos.iter().enumerate() {
        writeln!(
            w,
            "    ({:?} {:?} {:?}) // {} {}",
            p.x,
            p.y,
            p.z,
            i,
            bl.vertices.get(i).map(|v| v.name.as_str()).unwrap_or("")
        )?;
    }
    writeln!(w, ");")?;
    // blockMesh edge order: x (0-1 3-2 7-6 4-5), y (0-3 1-2 5-6 4-7), z (0-4 1-5 2-6 3-7)
    const ORDER: [(usize, usize, usize); 12] = [
        (0, 1, 0),
        (3, 2, 0),
        (7, 6, 0),
        (4, 5, 0),
        (0, 3, 1),
        (1, 2, 1),
        (5, 6, 1),
        (4, 7, 1),
        (0, 4, 2),
        (1, 5, 2),
        (2, 6, 2),
        (3, 7, 2),
    ];
    let mut curved: BTreeMap<EdgeKey, Vec<glam::DVec3>> = BTreeMap::new();
    writeln!(w, "blocks\n(")?;
    for h in &bl.hexes {
        let c = h.corners.map(|v| v.0);
        let mut gr = Vec::with_capacity(12);
        for &(a, b, axis) in &ORDER {
            let p = edge_points(bl, pos, h.corners[a], h.corners[b], h.dims[axis]);
            gr.push(grading3(&p));
            if p.len() > 2 && !is_straight3(&p) {
                let key = edge_key(h.corners[a], h.corners[b]);
                curved.entry(key).or_insert_with(|| {
                    if h.corners[a] <= h.corners[b] {
                        p.clone()
                    } else {
                        p.iter().rev().copied().collect()
                    }
                });
            }
        }
        writeln!(
            w,
            "    // {}\n    hex ({} {} {} {} {} {} {} {}) ({} {} {})\n        edgeGrading ({})",
            word(&h.name),
            c[0],
            c[1],
            c[2],
            c[3],
            c[4],
            c[5],
            c[6],
            c[7],
            h.dims[0],
            h.dims[1],
            h.dims[2],
            gr.join(" ")
        )?;
    }
    writeln!(w, ");")?;
    writeln!(w, "edges\n(")?;
    for (key, p) in &curved {
        write!(w, "    polyLine {} {} (", key.0 .0, key.1 .0)?;
        for (k, q) in p[1..p.len() - 1].iter().enumerate() {
            if k > 0 {
                w.write_all(b" ")?;
            }
            write!(w, "({:?} {:?} {:?})", q.x, q.y, q.z)?;
        }
        writeln!(w, ")")?;
    }
    writeln!(w, ");")?;
    writeln!(w, "boundary\n(\n);")?;
    writeln!(w, "defaultPatch\n{{\n    name walls;\n    type wall;\n}}")?;
    writeln!(w, "mergePatchPairs ();")?;
    Ok(())
}
