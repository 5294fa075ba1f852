//! The polyMesh of a hex mesh made of sub-block grids, with its internal
//! faces generated in OpenFOAM's order while the files are written rather
//! than held: a cell's neighbours inside its grid follow from its (i, j, k),
//! and only the faces on grid sides that are not known to be outer are
//! matched (and kept, in a short sorted list). At 10⁷ hexes the held faces,
//! owners and neighbours were 1.2 GB, twice the mesh itself.

use super::{check_openfoam, PolyMeshError, NONE, OUTWARD_FACES};
use crate::boundary::{BoundaryNames, Patch};
use crate::mesh::hex::{HexGrid, HexMesh};
use glam::DVec3;

/// The cell on the other side of every face of a grid-made hex mesh,
/// computed cell by cell in cell order.
pub struct GridNeighbours<'a> {
    mesh: &'a HexMesh,
    /// The grids in cell order (they cover the cells one after another).
    grids: Vec<&'a HexGrid>,
    /// (6 c + local face, neighbour) of the faces on the grid sides that
    /// may be shared which another grid's face matches, by face.
    open: Vec<(u32, u32)>,
}

impl<'a> GridNeighbours<'a> {
    /// `None` when the grids do not cover the cells one after another (the
    /// general matching of [`super::face_neighbours`] is needed then).
    pub fn new(mesh: &'a HexMesh) -> Option<Self> {
        let mut grids: Vec<&HexGrid> = mesh.grids.iter().collect();
        grids.sort_by_key(|g| g.first_cell);
        let mut next = 0;
        for g in &grids {
            if g.first_cell != next {
                return None;
            }
            next += g.dims.iter().map(|&d| d as usize).product::<usize>();
        }
        if next != mesh.cells.len() || mesh.cells.len() > (u32::MAX / 6) as usize {
            return None;
        }
        let mut open: Vec<u32> = Vec::new();
        for g in &grids {
            for ([i, j, k], ci) in g.cells() {
                for (f, inside) in inside_neighbours(g, [i, j, k]).into_iter().enumerate() {
                    let (axis, high) = SIDE_OF_FACE[f];
                    if inside.is_none() && !g.outer_side(axis, high) {
                        open.push((6 * ci + f) as u32);
                    }
                }
            }
        }
        let key = |i: u32| -> [u32; 4] {
            let c = &mesh.cells[i as usize / 6];
            let mut k = OUTWARD_FACES[i as usize % 6].map(|j| c[j]);
            k.sort_unstable();
            k
        };
        let mut keyed: Vec<([u32; 4], u32)> = open.into_iter().map(|i| (key(i), i)).collect();
        keyed.sort_unstable();
        // consecutive equal keys pair, in face order (as the bucket search
        // of the general matching pairs them)
        let mut matched = Vec::new();
        let mut x = 0;
        while x + 1 < keyed.len() {
            if keyed[x].0 == keyed[x + 1].0 {
                let (fa, fb) = (keyed[x].1, keyed[x + 1].1);
                matched.push((fa, fb / 6));
                matched.push((fb, fa / 6));
                x += 2;
            } else {
                x += 1;
            }
        }
        matched.sort_unstable();
        Some(GridNeighbours {
            mesh,
            grids,
            open: matched,
        })
    }

    /// Calls `visit(c, neighbours)` for every cell in cell order, the
    /// neighbour of each local face of [`OUTWARD_FACES`] or `NONE`.
    pub fn each_cell<E>(
        &self,
        mut visit: impl FnMut(usize, &[u32; 6]) -> Result<(), E>,
    ) -> Result<(), E> {
        let mut cursor = 0;
        for g in &self.grids {
            for ([i, j, k], ci) in g.cells() {
                let mut nbr = [NONE; 6];
                for (f, inside) in inside_neighbours(g, [i, j, k]).into_iter().enumerate() {
                    nbr[f] = match inside {
                        Some(other) => other as u32,
                        None => {
                            let id = (6 * ci + f) as u32;
                            while cursor < self.open.len() && self.open[cursor].0 < id {
                                cursor += 1;
                            }
                            match self.open.get(cursor) {
                                Some(&(face, other)) if face == id => other,
                                _ => NONE,
                            }
                        }
                    };
                }
                visit(ci, &nbr)?;
            }
        }
        Ok(())
    }

    /// The neighbour of every local face (index 6 c + f).
    pub fn collect(&self) -> Vec<u32> {
        let mut all = vec![NONE; 6 * self.mesh.cells.len()];
        let _ = self.each_cell(|c, n| -> Result<(), ()> {
            all[6 * c..6 * c + 6].copy_from_slice(n);
            Ok(())
        });
        all
    }
}

/// The grid side each local face of [`OUTWARD_FACES`] lies on when the
/// cell is at that side: (axis, high end). OUTWARD_FACES is z−, z+, then
/// the sides over the bottom edges 0→1 (j = 0), 1→2 (i = a), 2→3 (j = b),
/// 3→0 (i = 0).
pub(super) const SIDE_OF_FACE: [(usize, bool); 6] = [
    (2, false),
    (2, true),
    (1, false),
    (0, true),
    (1, true),
    (0, false),
];

/// The neighbour inside the grid across each local face of cell (i, j, k).
pub(super) fn inside_neighbours(g: &HexGrid, [i, j, k]: [usize; 3]) -> [Option<usize>; 6] {
    let [a, b, c] = g.dims.map(|d| d as usize);
    [
        (k > 0).then(|| g.cell_at(i, j, k.wrapping_sub(1))),
        (k + 1 < c).then(|| g.cell_at(i, j, k + 1)),
        (j > 0).then(|| g.cell_at(i, j.wrapping_sub(1), k)),
        (i + 1 < a).then(|| g.cell_at(i + 1, j, k)),
        (j + 1 < b).then(|| g.cell_at(i, j + 1, k)),
        (i > 0).then(|| g.cell_at(i.wrapping_sub(1), j, k)),
    ]
}

/// A hex mesh's polyMesh whose internal faces are generated when written:
/// the same files, byte for byte, as [`super::PolyMesh`] of the mesh, in
/// little more memory than the mesh.
pub struct GridPolyMesh<'a> {
    pub neighbours: GridNeighbours<'a>,
    pub internal: usize,
    pub patches: Vec<Patch>,
    /// (start face, face count) of each patch.
    pub ranges: Vec<(usize, usize)>,
    /// (cell, local face, rotation of its points) of each boundary face,
    /// patch by patch.
    pub boundary: Vec<(u32, u8, u8)>,
}

impl<'a> GridPolyMesh<'a> {
    /// `None` when the mesh's grids do not cover its cells (take
    /// [`super::from_view`] then). The same checks as the held polyMesh.
    pub fn new(
        mesh: &'a HexMesh,
        names: &BoundaryNames,
        openfoam: bool,
    ) -> Option<Result<Self, PolyMeshError>> {
        let neighbours = GridNeighbours::new(mesh)?;
        Some(Self::labelled(neighbours, names, openfoam))
    }

    fn labelled(
        neighbours: GridNeighbours<'a>,
        names: &BoundaryNames,
        openfoam: bool,
    ) -> Result<Self, PolyMeshError> {
        let m = neighbours.mesh;
        let (list, labels) = crate::boundary::patches_3d(&m.face_tags, &m.face_tag_names, names);
        let default = list.find(&names.default.name);
        let patches = &list.patches;
        let mut boundary: Vec<Vec<(usize, usize, usize)>> = vec![Vec::new(); patches.len()];
        let mut open_faces = 0;
        neighbours.each_cell(|c, nbr| {
            for (f, &n) in nbr.iter().enumerate() {
                if n == NONE {
                    let p = labels
                        .get(&(c as u32, f as u8))
                        .copied()
                        .or(default)
                        .filter(|&p| p < patches.len())
                        .ok_or(PolyMeshError::Unlabelled { cell: c, face: f })?;
                    boundary[p].push((c, f, 0));
                    open_faces += 1;
                }
            }
            Ok(())
        })?;
        if openfoam {
            check_openfoam(&m.nodes, &m.cells, patches, &mut boundary)?;
        }
        let internal = (6 * m.cells.len() - open_faces) / 2;
        let mut kept = Vec::new();
        let mut ranges = Vec::new();
        let mut flat = Vec::with_capacity(open_faces);
        for (p, faces) in boundary.iter().enumerate() {
            if faces.is_empty() {
                continue;
            }
            ranges.push((internal + flat.len(), faces.len()));
            kept.push(patches[p].clone());
            // a cell index fits in u32 (checked by GridNeighbours::new)
            flat.extend(faces.iter().map(|&(c, f, r)| (c as u32, f as u8, r as u8)));
        }
        Ok(GridPolyMesh {
            neighbours,
            internal,
            patches: kept,
            ranges,
            boundary: flat,
        })
    }

    pub fn points(&self) -> &[DVec3] {
        &self.neighbours.mesh.nodes
    }

    pub fn cells(&self) -> usize {
        self.neighbours.mesh.cells.len()
    }

    pub fn faces(&self) -> usize {
        self.internal + self.boundary.len()
    }

    /// Calls `visit(points, owner, neighbour)` for every face in polyMesh
    /// order — the internal faces by owner, then neighbour (neighbour
    /// `NONE` on the boundary faces, which follow patch by patch) — or only
    /// for the internal faces.
    pub fn each_face<E>(
        &self,
        internal_only: bool,
        mut visit: impl FnMut([u32; 4], u32, u32) -> Result<(), E>,
    ) -> Result<(), E> {
        let cells = &self.neighbours.mesh.cells;
        self.neighbours.each_cell(|c, nbr| {
            let mut mine = [(0u32, 0usize); 6];
            let mut len = 0;
            // inside a grid the higher neighbours i + 1, j + 1, k + 1 (faces
            // 3, 4, 1) come in order when visited in this order
            for f in [3, 4, 1, 0, 2, 5] {
                let n = nbr[f];
                if n != NONE && n as usize > c {
                    mine[len] = (n, f);
                    len += 1;
                }
            }
            let mine = &mut mine[..len];
            if !mine.is_sorted() {
                mine.sort_unstable();
            }
            let cell = &cells[c];
            for &(n, f) in mine.iter() {
                let [a, b, c2, d] = OUTWARD_FACES[f];
                visit([cell[a], cell[b], cell[c2], cell[d]], c as u32, n)?;
            }
            Ok(())
        })?;
        if internal_only {
            return Ok(());
        }
        for &(c, f, rot) in &self.boundary {
            let mut face = OUTWARD_FACES[f as usize].map(|j| cells[c as usize][j]);
            face.rotate_left(rot as usize);
            visit(face, c, NONE)?;
        }
        Ok(())
    }
}
