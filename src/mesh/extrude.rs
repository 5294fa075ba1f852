//! Extrusion of 2D results into hexes: every quad × every layer of a z
//! distribution (paper §9: "3D transitions can be constructed as 2D
//! extrusions"). Extruded hexes are prisms, so their stu coefficient is
//! D = D_bottom − D_top = 0: an extruded mesh is always a fixed point of 3D
//! iso-parametric smoothing, whatever the 2D mesh.

use crate::blocking::hex::{Hex, HexBlocking, HexCurve, HexVertex};
use crate::blocking::{Blocking, VertexId};
use crate::mesh::hex::FaceTag;
use crate::mesh::hex::HexMesh;
use crate::mesh::Mesh;
use glam::DVec3;

/// z levels z0 + h · t_k of `layers` layers, geometric with last/first
/// cell length `ratio` (1 = uniform).
pub fn layer_levels(z0: f64, height: f64, layers: u32, ratio: f64) -> Vec<f64> {
    let n = layers.max(1);
    let mut w: Vec<f64> = Vec::with_capacity(n as usize);
    let q = if n > 1 {
        ratio.powf(1.0 / (n - 1) as f64)
    } else {
        1.0
    };
    let mut len = 1.0;
    for _ in 0..n {
        w.push(len);
        len *= q;
    }
    let total: f64 = w.iter().sum();
    let mut out = vec![z0];
    let mut acc = 0.0;
    for l in w {
        acc += l;
        out.push(z0 + height * acc / total);
    }
    out
}

/// Extrudes a 2D mesh over the z levels; node (n, k) is k·nodes + n, cells
/// keep the 2D sub-block ids. Each 2D boundary edge's name goes to the side
/// faces swept from it; the caps at z[0] and z[last] get `caps` (`None`:
/// the default patch).
pub fn extrude_mesh(mesh: &Mesh, z: &[f64], caps: [Option<&str>; 2]) -> HexMesh {
    let n2 = mesh.nodes.len();
    let layers = z.len().saturating_sub(1);
    let mut nodes = Vec::with_capacity(n2 * z.len());
    for &zk in z {
        nodes.extend(mesh.nodes.iter().map(|p| DVec3::new(p.x, p.y, zk)));
    }
    let sub = mesh.cell_sub_block();
    let mut cells = Vec::with_capacity(mesh.cells.len() * layers);
    let mut cell_block = Vec::with_capacity(cells.capacity());
    for k in 0..layers {
        let (lo, hi) = ((k * n2) as u32, ((k + 1) * n2) as u32);
        for (c, q) in mesh.cells.iter().enumerate() {
            cells.push([
                q[0] + lo,
                q[1] + lo,
                q[2] + lo,
                q[3] + lo,
                q[0] + hi,
                q[1] + hi,
                q[2] + hi,
                q[3] + hi,
            ]);
            cell_block.push(sub[c]);
        }
    }
    let b2 = mesh.boundary_flags();
    let mut boundary = Vec::with_capacity(nodes.len());
    for k in 0..z.len() {
        let cap = k == 0 || k + 1 == z.len();
        boundary.extend(b2.iter().map(|&b| b || cap));
    }
    // cells are layer-major; a sub-block's cells are contiguous only per
    // layer, so each zone is (sub-block, layer)
    let mut grids = Vec::with_capacity(mesh.grids.len() * layers);
    for k in 0..layers {
        for g in &mesh.grids {
            let [a, b] = g.dims;
            let mut ids = Vec::with_capacity(((a + 1) * (b + 1) * 2) as usize);
            for kk in k..=k + 1 {
                for j in 0..=b {
                    for i in 0..=a {
                        ids.push(g.node(i, j) + (kk * n2) as u32);
                    }
                }
            }
            grids.push(crate::mesh::hex::HexGrid {
                name: if layers > 1 {
                    format!("{}_L{k}", g.name)
                } else {
                    g.name.clone()
                },
                dims: [a, b, 1],
                outer: [false; 6],
                nodes: ids,
                first_cell: k * mesh.cells.len() + g.first_cell,
            });
        }
    }
    let (face_tags, face_tag_names) = extruded_face_tags(mesh, layers, caps);
    HexMesh {
        face_tags,
        face_tag_names,
        grids,
        nodes,
        cells,
        cell_block,
        block_names: mesh.grids.iter().map(|g| g.name.clone()).collect(),
        block_vertex_count: mesh.block_vertex_count,
        boundary,
        projected_sides: Vec::new(),
        surfaces: Vec::new(),
    }
}

/// Extrudes a 2D blocking placed at `positions` into one layer of hex
/// sub-blocks with `layers` divisions in z (vertex v at the bottom is v,
/// at the top nv + v). Boundary curves are extruded as straight edges at
/// both caps; the vertical edges are straight with the z levels.
pub fn extrude_blocking(blocking: &Blocking, positions: &[glam::DVec2], z: &[f64]) -> HexBlocking {
    let nv = blocking.vertices.len();
    let (z0, z1) = (z[0], z[z.len() - 1]);
    let layers = (z.len() - 1) as u32;
    let nc = blocking.curves.len() as u32;
    let mut curves = Vec::new();
    for (zk, tag) in [(z0, "bottom"), (z1, "top")] {
        for c in &blocking.curves {
            curves.push(HexCurve {
                name: format!("{}_{tag}", c.name),
                nodes: c.nodes.iter().map(|p| DVec3::new(p.x, p.y, zk)).collect(),
            });
        }
    }
    let mut vertices = Vec::with_capacity(2 * nv);
    for (level, tag) in [(0u32, "bottom"), (1, "top")] {
        for (i, v) in blocking.vertices.iter().enumerate() {
            let mut on: Vec<(u32, u32)> = v
                .on_curves
                .iter()
                .map(|&(c, k)| (c.0 + level * nc, k))
                .collect();
            // a vertical curve through every block vertex pins both ends
            let vc = curves.len() as u32 + i as u32;
            on.push((vc, level * layers));
            vertices.push(HexVertex {
                name: format!("{}_{tag}", v.name),
                on_curves: on,
            });
        }
    }
    for (i, v) in blocking.vertices.iter().enumerate() {
        let p = positions[i];
        curves.push(HexCurve {
            name: format!("{}_z", v.name),
            nodes: z.iter().map(|&zk| DVec3::new(p.x, p.y, zk)).collect(),
        });
    }
    let hexes = blocking
        .sub_blocks
        .iter()
        .map(|sb| prism(sb, nv as u32, layers))
        .collect();
    HexBlocking {
        vertices,
        hexes,
        curves,
        surfaces: Vec::new(),
    }
}

/// The hex swept from 2D sub-block `sb` through `layers` layers, its top
/// vertices `nv` after its bottom ones (2D vertex v at v and v + nv).
pub fn prism(sb: &crate::blocking::SubBlock, nv: u32, layers: u32) -> Hex {
    let c = sb.corners;
    let top = |v: VertexId| VertexId(v.0 + nv);
    Hex {
        name: sb.name.clone(),
        corners: [
            c[0],
            c[1],
            c[2],
            c[3],
            top(c[0]),
            top(c[1]),
            top(c[2]),
            top(c[3]),
        ],
        dims: [sb.dims[0], sb.dims[1], layers],
    }
}

/// Face tags of an extruded mesh: side faces from the named 2D boundary
/// runs (one tag per run, its name or `None`), then the two caps.
fn extruded_face_tags(
    mesh: &Mesh,
    layers: usize,
    caps: [Option<&str>; 2],
) -> (Vec<FaceTag>, Vec<Option<String>>) {
    let mut names: Vec<Option<String>> = mesh
        .boundary
        .iter()
        .map(|r| r.named.then(|| r.name.clone()))
        .collect();
    let mut run_of = std::collections::HashMap::new();
    for (t, r) in mesh.boundary.iter().enumerate() {
        for w in r.nodes.windows(2) {
            run_of.insert((w[0].min(w[1]), w[0].max(w[1])), t as u32);
        }
    }
    let nc = mesh.cells.len();
    let mut tags = Vec::new();
    let back = names.len() as u32;
    names.push(caps[0].map(str::to_string));
    let front = names.len() as u32;
    names.push(caps[1].map(str::to_string));
    for k in 0..layers {
        for (c, q) in mesh.cells.iter().enumerate() {
            let cell = (k * nc + c) as u32;
            for s in 0..4 {
                let (a, b) = (q[s], q[(s + 1) % 4]);
                if let Some(&t) = run_of.get(&(a.min(b), a.max(b))) {
                    tags.push(FaceTag {
                        cell,
                        face: 2 + s as u8,
                        tag: t,
                    });
                }
            }
            if k == 0 {
                tags.push(FaceTag {
                    cell,
                    face: 0,
                    tag: back,
                });
            }
            if k + 1 == layers {
                tags.push(FaceTag {
                    cell,
                    face: 1,
                    tag: front,
                });
            }
        }
    }
    (tags, names)
}
