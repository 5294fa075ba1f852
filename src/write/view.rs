//! The one view of a mesh that every writer takes, whatever its dimension:
//! points (3D; a 2D mesh lies at z = 0), cells of one kind (quads or
//! hexes, VTK order), its sub-blocks (zones: name, dims, first cell, node
//! grid), the boundary patches with their facets (edges in 2D, outward
//! faces in 3D), and what the summary says about the blocking. Nothing is
//! copied: the view borrows the mesh, and a writer asks for points, cells
//! and zones one at a time. Where a file format really differs between 2D
//! and 3D (VTK cell type 9 or 12, Abaqus CPS4 or C3D8, Gmsh element type 3
//! or 5) a writer matches on [`CellKind`].

use crate::blocking::hex::HexBlocking;
use crate::blocking::Blocking;
use crate::boundary::{BoundaryNames, Patch};
use crate::mesh::hex::HexMesh;
use crate::mesh::Mesh;
use crate::quality::Quality;
use crate::template::Orientation;
use glam::{DVec2, DVec3};
use std::io;

/// The kind of every cell of a mesh.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CellKind {
    /// Counter-clockwise quads of a 2D mesh.
    Quad,
    /// Hexes in VTK order.
    Hex,
}

/// A 2D mesh and its blocking (the summary's block vertices, singular
/// vertices and sub-blocks; the picture's labels).
#[derive(Debug, Clone)]
pub struct Quads<'a> {
    pub mesh: &'a Mesh,
    pub blocking: &'a Blocking,
    /// Block vertex positions.
    pub positions: &'a [DVec2],
    pub orientation: Orientation,
    pub quality: Option<Quality>,
    /// With `exact`: the largest node distance between the explicit and
    /// the exact fine-level mesh, relative to the mean edge length.
    pub exact: Option<f64>,
    /// The names of the boundary runs (the summary's `edges`).
    pub edges: Vec<&'a str>,
    /// A single block's edges as meshed (the summary's `grading`).
    pub grading: Vec<crate::edge_mesh::CellSizes>,
}

/// A hex mesh and its blocking.
#[derive(Debug, Clone)]
pub struct Hexes<'a> {
    pub mesh: &'a HexMesh,
    pub blocking: &'a HexBlocking,
    /// Block vertex positions.
    pub positions: &'a [DVec3],
}

/// The mesh of a view, by cell kind.
#[derive(Debug, Clone)]
pub enum Cells<'a> {
    Quads(Quads<'a>),
    Hexes(Hexes<'a>),
}

/// Everything a writer may use.
#[derive(Debug, Clone)]
pub struct MeshView<'a> {
    /// The block's name (file headers, titles, notes).
    pub name: &'a str,
    /// The template's name (`network` for merged blockings).
    pub template: &'a str,
    /// External division numbers (2D: block edge order; 3D: the 12 host
    /// edges, VTK order), if any.
    pub external: &'a [u32],
    pub internal: &'a [u32],
    /// Patch types of names and the default patch.
    pub names: &'a BoundaryNames,
    pub cells: Cells<'a>,
    /// What a picture (`.svg`, `.png`) shows; the other formats ignore it.
    pub picture: super::svg::PictureOptions,
}

/// One sub-block: a structured grid of nodes whose cells are contiguous.
#[derive(Debug, Clone, Copy)]
pub struct Zone<'a> {
    pub name: &'a str,
    /// Divisions along i, j (and k).
    pub dims: &'a [u32],
    /// Node ids, i fastest, then j (then k).
    pub nodes: &'a [u32],
    pub first_cell: usize,
}

impl Zone<'_> {
    /// The number of cells: the product of the dims.
    pub fn cell_count(&self) -> usize {
        self.dims.iter().map(|&d| d as usize).product()
    }
    pub fn cells(&self) -> std::ops::Range<usize> {
        self.first_cell..self.first_cell + self.cell_count()
    }
}

/// A cell side not shared with another cell: no owner known.
pub const NO_OWNER: u32 = u32::MAX;

/// The boundary of a mesh as its facets (2D: edges of two nodes, 3D:
/// outward faces of four), grouped in runs that each belong to one patch:
/// in 2D one group per boundary run (host-block edge), in 3D one group per
/// patch. Every writer takes its boundary groups from here.
#[derive(Debug, Clone)]
pub struct Facets {
    /// 2D: every patch a boundary run uses; 3D: the patches with faces.
    pub patches: Vec<Patch>,
    /// (patch, first facet, facet count), in facet order.
    pub groups: Vec<(usize, usize, usize)>,
    /// Nodes per facet: 2 or 4.
    pub arity: usize,
    /// `arity` node ids per facet.
    pub nodes: Vec<u32>,
    /// The cell of each facet ([`NO_OWNER`] if none).
    pub owner: Vec<u32>,
    /// The facet's side of its cell: 2D side k = corner k → k+1, 3D an
    /// index into `polymesh::OUTWARD_FACES`.
    pub local: Vec<u8>,
}

impl Facets {
    pub fn facet(&self, i: usize) -> &[u32] {
        &self.nodes[self.arity * i..self.arity * (i + 1)]
    }
    pub fn len(&self) -> usize {
        self.owner.len()
    }
    pub fn is_empty(&self) -> bool {
        self.owner.is_empty()
    }
    /// The facets of patch `p`, group by group.
    pub fn of_patch(&self, p: usize) -> impl Iterator<Item = usize> + '_ {
        self.groups
            .iter()
            .filter(move |g| g.0 == p)
            .flat_map(|&(_, s, n)| s..s + n)
    }
}

impl<'a> MeshView<'a> {
    /// A view of a 2D mesh that needs no `BlockSpec` or `Built` (networks,
    /// user blockings, anything with a blocking and its fine mesh): the
    /// template is `network`, no division numbers, quality or orientation,
    /// and the summary's `edges` are the names of the mesh's boundary runs.
    /// Set the public fields to say more.
    pub fn quads(
        name: &'a str,
        mesh: &'a Mesh,
        blocking: &'a Blocking,
        positions: &'a [DVec2],
        names: &'a BoundaryNames,
    ) -> Self {
        MeshView {
            name,
            template: "network",
            external: &[],
            internal: &[],
            names,
            cells: Cells::Quads(Quads {
                mesh,
                blocking,
                positions,
                orientation: Orientation::default(),
                quality: None,
                exact: None,
                edges: mesh.boundary.iter().map(|b| b.name.as_str()).collect(),
                grading: vec![],
            }),
            picture: Default::default(),
        }
    }

    /// A view of one 2D block as `build` made it (template, numbers,
    /// orientation, quality, its edge names).
    pub fn block(
        spec: &'a crate::build::BlockSpec,
        built: &'a crate::build::Built,
        mesh: &'a Mesh,
        names: &'a BoundaryNames,
    ) -> Self {
        MeshView {
            name: &spec.name,
            template: built.template.name,
            external: &built.external,
            internal: &built.internal,
            names,
            cells: Cells::Quads(Quads {
                mesh,
                blocking: &built.blocking,
                positions: &built.positions,
                orientation: built.orientation,
                quality: built.quality,
                exact: built.exact.map(|e| e.0),
                edges: spec.edge_names.iter().map(String::as_str).collect(),
                grading: spec.edge_cell_sizes(&built.external),
            }),
            picture: Default::default(),
        }
    }

    /// A view of a hex mesh (no template or division numbers: set the
    /// public fields to say more).
    pub fn hexes(
        name: &'a str,
        mesh: &'a HexMesh,
        blocking: &'a HexBlocking,
        positions: &'a [DVec3],
        names: &'a BoundaryNames,
    ) -> Self {
        MeshView {
            name,
            template: "",
            external: &[],
            internal: &[],
            names,
            cells: Cells::Hexes(Hexes {
                mesh,
                blocking,
                positions,
            }),
            picture: Default::default(),
        }
    }

    pub fn kind(&self) -> CellKind {
        match self.cells {
            Cells::Quads(_) => CellKind::Quad,
            Cells::Hexes(_) => CellKind::Hex,
        }
    }

    /// 2 or 3.
    pub fn dim(&self) -> usize {
        match self.cells {
            Cells::Quads(_) => 2,
            Cells::Hexes(_) => 3,
        }
    }

    pub fn nodes_per_cell(&self) -> usize {
        match self.cells {
            Cells::Quads(_) => 4,
            Cells::Hexes(_) => 8,
        }
    }

    pub fn point_count(&self) -> usize {
        match &self.cells {
            Cells::Quads(q) => q.mesh.nodes.len(),
            Cells::Hexes(h) => h.mesh.nodes.len(),
        }
    }

    /// Node `n` in 3D (z = 0 in 2D).
    #[inline]
    pub fn point(&self, n: usize) -> DVec3 {
        match &self.cells {
            Cells::Quads(q) => q.mesh.nodes[n].extend(0.0),
            Cells::Hexes(h) => h.mesh.nodes[n],
        }
    }

    pub fn points(&self) -> impl Iterator<Item = DVec3> + '_ {
        (0..self.point_count()).map(|n| self.point(n))
    }

    /// The `dim` coordinates of node `n`.
    #[inline]
    pub fn coords(&self, n: usize) -> &[f64] {
        match &self.cells {
            Cells::Quads(q) => q.mesh.nodes[n].as_ref(),
            Cells::Hexes(h) => h.mesh.nodes[n].as_ref(),
        }
    }

    pub fn cell_count(&self) -> usize {
        match &self.cells {
            Cells::Quads(q) => q.mesh.cells.len(),
            Cells::Hexes(h) => h.mesh.cells.len(),
        }
    }

    /// The node ids of cell `c`.
    #[inline]
    pub fn cell(&self, c: usize) -> &[u32] {
        match &self.cells {
            Cells::Quads(q) => &q.mesh.cells[c],
            Cells::Hexes(h) => &h.mesh.cells[c],
        }
    }

    pub fn zone_count(&self) -> usize {
        match &self.cells {
            Cells::Quads(q) => q.mesh.grids.len(),
            Cells::Hexes(h) => h.mesh.grids.len(),
        }
    }

    pub fn zone(&self, z: usize) -> Zone<'_> {
        match &self.cells {
            Cells::Quads(q) => {
                let g = &q.mesh.grids[z];
                Zone {
                    name: &g.name,
                    dims: &g.dims,
                    nodes: &g.nodes,
                    first_cell: g.first_cell,
                }
            }
            Cells::Hexes(h) => {
                let g = &h.mesh.grids[z];
                Zone {
                    name: &g.name,
                    dims: &g.dims,
                    nodes: &g.nodes,
                    first_cell: g.first_cell,
                }
            }
        }
    }

    pub fn zones(&self) -> impl Iterator<Item = Zone<'_>> + '_ {
        (0..self.zone_count()).map(|z| self.zone(z))
    }

    /// The sub-block of each cell, in cell order (0 for a cell of no
    /// sub-block). A 2D mesh's cells are found grid by grid when the
    /// grids' cells are contiguous and in order (as `mesh::fill` makes
    /// them), without a table.
    pub fn cell_zones(&self) -> Box<dyn Iterator<Item = u32> + '_> {
        match &self.cells {
            Cells::Hexes(h) => Box::new(h.mesh.cell_block.iter().copied()),
            Cells::Quads(q) => {
                let m = q.mesh;
                let nc = m.cells.len();
                let ranges: Vec<(usize, usize, u32)> = m
                    .grids
                    .iter()
                    .enumerate()
                    .map(|(g, grid)| {
                        let n = (grid.dims[0] * grid.dims[1]) as usize;
                        (grid.first_cell, grid.first_cell + n, g as u32)
                    })
                    .collect();
                let mut end = 0;
                let in_order = ranges.iter().all(|&(first, e, _)| {
                    let ok = first >= end && e <= nc;
                    end = e;
                    ok
                });
                if !in_order {
                    return Box::new(m.cell_sub_block().into_iter());
                }
                let mut k = 0;
                Box::new((0..nc).map(move |c| {
                    while k < ranges.len() && c >= ranges[k].1 {
                        k += 1;
                    }
                    match ranges.get(k) {
                        Some(&(first, _, g)) if c >= first => g,
                        _ => 0,
                    }
                }))
            }
        }
    }

    /// Per node, the point data `block_vertex`: 2D the valence of a block
    /// vertex, 3D 1 at block vertices; 0 for every other node.
    pub fn block_vertex_values(&self) -> impl Iterator<Item = i32> + '_ {
        (0..self.point_count()).map(move |i| match &self.cells {
            Cells::Quads(q) if i < q.mesh.block_vertex_count => {
                q.mesh.valence.get(i).copied().unwrap_or(0) as i32
            }
            Cells::Hexes(h) if i < h.mesh.block_vertex_count => 1,
            _ => 0,
        })
    }

    /// The name of node `n` if it is a block vertex, else "".
    pub fn vertex_name(&self, n: usize) -> &str {
        let name = match &self.cells {
            Cells::Quads(q) if n < q.mesh.block_vertex_count => {
                q.blocking.vertices.get(n).map(|v| v.name.as_str())
            }
            Cells::Hexes(h) if n < h.mesh.block_vertex_count => {
                h.blocking.vertices.get(n).map(|v| v.name.as_str())
            }
            _ => None,
        };
        name.unwrap_or("")
    }

    /// Every patch a boundary facet may be given, in the order the
    /// boundary module makes them (3D: with the default patch even when
    /// no face is left for it), for the check of what a format can carry.
    pub fn patch_list(&self) -> Vec<Patch> {
        match &self.cells {
            Cells::Quads(q) => crate::boundary::patches_2d(q.mesh, self.names).list.patches,
            Cells::Hexes(h) => {
                crate::boundary::patch_list_3d(&h.mesh.face_tag_names, self.names)
                    .0
                    .patches
            }
        }
    }

    /// The boundary facets, grouped: 2D by boundary run (in run order, each
    /// run's edges from its first node), 3D by patch (the faces found on the
    /// sides of the sub-block grids, in owner-cell then local-face order).
    pub fn boundary(&self) -> io::Result<Facets> {
        match &self.cells {
            Cells::Quads(q) => Ok(facets_2d(q.mesh, self.names)),
            Cells::Hexes(h) => {
                let pm = super::polymesh::boundary_of_hexes(h.mesh, self.names)
                    .map_err(io::Error::other)?;
                Ok(Facets {
                    groups: pm
                        .ranges
                        .iter()
                        .enumerate()
                        .map(|(p, &(s, n))| (p, s, n))
                        .collect(),
                    patches: pm.patches,
                    arity: 4,
                    nodes: pm.faces.iter().flatten().copied().collect(),
                    owner: pm.owner,
                    local: pm.boundary_local,
                })
            }
        }
    }
}

/// The boundary edges of a 2D mesh, run by run, each with the cell it
/// bounds: only the cells on the sides of the sub-block grids are looked
/// at (a side inside a grid has a cell on either side); of two cells with
/// the same side, the later one.
fn facets_2d(mesh: &Mesh, names: &BoundaryNames) -> Facets {
    let p = crate::boundary::patches_2d(mesh, names);
    let mut nodes = Vec::new();
    let mut groups = Vec::with_capacity(mesh.boundary.len());
    for (run, &patch) in mesh.boundary.iter().zip(&p.run_patch) {
        let first = nodes.len() / 2;
        for w in run.nodes.windows(2) {
            nodes.extend_from_slice(w);
        }
        groups.push((patch, first, nodes.len() / 2 - first));
    }
    // cell sides (sorted node pair) -> (cell, side)
    let mut side_cell = std::collections::HashMap::new();
    let mut sides_of = |c: usize| {
        let q = &mesh.cells[c];
        for k in 0..4 {
            let (a, b) = (q[k], q[(k + 1) % 4]);
            side_cell.insert((a.min(b), a.max(b)), (c as u32, k as u8));
        }
    };
    let mut end = 0;
    let contiguous = mesh.grids.iter().all(|g| {
        let ok = g.first_cell == end;
        end = g.first_cell + (g.dims[0] * g.dims[1]) as usize;
        ok
    });
    if contiguous && end == mesh.cells.len() {
        for g in &mesh.grids {
            let [a, b] = g.dims.map(|d| d as usize);
            for j in 0..b {
                let row = g.first_cell + j * a;
                if j == 0 || j + 1 == b {
                    (row..row + a).for_each(&mut sides_of);
                } else {
                    sides_of(row);
                    if a > 1 {
                        sides_of(row + a - 1);
                    }
                }
            }
        }
    } else {
        (0..mesh.cells.len()).for_each(sides_of);
    }
    let (owner, local) = nodes
        .chunks_exact(2)
        .map(|e| {
            side_cell
                .get(&(e[0].min(e[1]), e[0].max(e[1])))
                .copied()
                .unwrap_or((NO_OWNER, 0))
        })
        .unzip();
    Facets {
        patches: p.list.patches,
        groups,
        arity: 2,
        nodes,
        owner,
        local,
    }
}
