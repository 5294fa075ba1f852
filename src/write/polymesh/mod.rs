//! OpenFOAM `constant/polyMesh` written directly from blk's own fine mesh:
//! `points`, `faces`, `owner`, `neighbour`, `boundary` (ASCII, or binary
//! with `faceCompactList`). No blockMesh step: the points are exactly
//! blk's nodes, any valence, and the mesh is one connected region because
//! shared nodes are shared ids.
//!
//! OpenFOAM's ordering rules: internal faces first, in upper-triangular
//! order (by owner, then by neighbour; owner < neighbour, normal pointing
//! from owner to neighbour), then the boundary faces patch by patch, each
//! pointing out of its cell. A 2D mesh goes out one cell thick with its
//! two caps in `frontAndBack` (type `empty`).

use crate::boundary::{BoundaryNames, Patch, PatchKind};
use crate::mesh::hex::HexMesh;
use glam::DVec3;

mod checks;
mod decomposed;
mod files;
mod grids;
pub mod partition;
pub mod processor;

use checks::check_openfoam;
pub use decomposed::{case_of, write_decomposed, DecompositionReport, PROCESSOR_FILES};
pub use files::{write_dir, write_file, write_processor_file, FaceLists, FILES};
pub use grids::{GridNeighbours, GridPolyMesh};
pub use partition::{interface_faces, partition, Partition, PartitionError};

pub use crate::mesh::hex::OUTWARD_FACES;

pub(crate) const NONE: u32 = u32::MAX;

/// A polyMesh in memory (faces of four points each).
pub struct PolyMesh {
    pub points: Vec<DVec3>,
    pub faces: Vec<[u32; 4]>,
    pub owner: Vec<u32>,
    pub neighbour: Vec<u32>,
    pub patches: Vec<Patch>,
    /// (start face, face count) of each patch.
    pub ranges: Vec<(usize, usize)>,
    pub cells: usize,
    /// Local face (index into [`OUTWARD_FACES`]) of each boundary face, in
    /// face order from the first boundary face on; the cell is its owner.
    pub boundary_local: Vec<u8>,
}

/// For every local face of every cell (index `6 c + f`), the cell on the
/// other side, or `NONE` on the boundary. Faces are matched by their sorted
/// node ids, bucketed by their smallest node (linear in the cell count).
pub fn face_neighbours(cells: &[[u32; 8]], points: usize) -> Vec<u32> {
    let nf = cells.len() * 6;
    let key = |i: usize| -> [u32; 4] {
        let c = &cells[i / 6];
        let mut k = OUTWARD_FACES[i % 6].map(|j| c[j]);
        k.sort_unstable();
        k
    };
    let mut start = vec![0u32; points + 1];
    for i in 0..nf {
        start[key(i)[0] as usize + 1] += 1;
    }
    for p in 0..points {
        start[p + 1] += start[p];
    }
    let mut fill = start.clone();
    let mut bucket = vec![0u32; nf];
    for i in 0..nf {
        let b = key(i)[0] as usize;
        bucket[fill[b] as usize] = i as u32;
        fill[b] += 1;
    }
    let mut nbr = vec![NONE; nf];
    for p in 0..points {
        let list = &bucket[start[p] as usize..start[p + 1] as usize];
        for (x, &a) in list.iter().enumerate() {
            if nbr[a as usize] != NONE {
                continue;
            }
            let ka = key(a as usize);
            for &b in &list[x + 1..] {
                if nbr[b as usize] == NONE && key(b as usize) == ka {
                    nbr[a as usize] = b / 6;
                    nbr[b as usize] = a / 6;
                    break;
                }
            }
        }
    }
    nbr
}

/// [`face_neighbours`] of a hex mesh made of sub-block grids: inside a grid
/// the neighbours are structural, a side the fill knows is outer has none,
/// and only the faces on the other sides are matched by their sorted node
/// ids — consecutive equal keys paired in face order, as the bucket search
/// pairs them. (The 100³ box: 6M faces matched before, none now.) A mesh
/// whose grids do not cover its cells takes the general matching.
pub fn hex_face_neighbours(m: &crate::mesh::hex::HexMesh) -> Vec<u32> {
    match GridNeighbours::new(m) {
        Some(g) => g.collect(),
        None => face_neighbours(&m.cells, m.nodes.len()),
    }
}

/// Errors that make a polyMesh impossible to write as asked.
#[derive(Debug)]
pub enum PolyMeshError {
    /// A boundary face the labelling gives no patch.
    Unlabelled { cell: usize, face: usize },
    /// A cyclic patch whose partner has no faces, or faces that do not match.
    Cyclic { patch: String, why: String },
    /// `empty` patches that do not make a 2D or 1D mesh. `counts_ok` false:
    /// not two (or four) on every cell; true: the counts are right but the
    /// normals do not lie along one (or two) axes.
    Empty {
        faces: usize,
        cells: usize,
        counts_ok: bool,
    },
    /// A 2D boundary name that is the name of the caps.
    Reserved { name: String },
    /// A `symmetryPlane` patch whose faces do not lie in one plane.
    NotPlanar { patch: String, deviation: f64 },
}

impl std::fmt::Display for PolyMeshError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PolyMeshError::Unlabelled { cell, face } => {
                write!(f, "boundary face {face} of cell {cell} has no patch")
            }
            PolyMeshError::Cyclic { patch, why } => write!(f, "cyclic patch {patch}: {why}"),
            PolyMeshError::Reserved { name } => write!(
                f,
                "the boundary name {name} is taken by the front and back caps of the 2D mesh"
            ),
            PolyMeshError::NotPlanar { patch, deviation } => write!(
                f,
                "symmetryPlane patch {patch} is not planar (a face normal differs from the patch's mean normal by {deviation:.3})"
            ),
            PolyMeshError::Empty {
                faces,
                cells,
                counts_ok: false,
            } => write!(
                f,
                "`empty` patches hold {faces} faces, but OpenFOAM needs two for every cell ({}) or four ({}): only the front and back of a one-cell-thick mesh (or the four sides of a row of cells) can be empty",
                2 * cells,
                4 * cells
            ),
            PolyMeshError::Empty { faces, .. } => write!(
                f,
                "the {faces} faces of the `empty` patches do not face along one axis (a 2D mesh) or two (a row of cells): OpenFOAM takes the empty directions from their normals"
            ),
        }
    }
}

impl std::error::Error for PolyMeshError {}

/// Builds the polyMesh of hex `cells`. `patch_of(cell, local face)` names
/// the patch (index into `patches`) of each boundary face. Patches without
/// faces are dropped.
pub fn build(
    points: Vec<DVec3>,
    cells: &[[u32; 8]],
    patches: &[Patch],
    patch_of: &dyn Fn(usize, usize) -> Option<usize>,
    openfoam: bool,
) -> Result<PolyMesh, PolyMeshError> {
    let nbr = face_neighbours(cells, points.len());
    build_from_neighbours(points, cells, nbr, patches, patch_of, openfoam)
}

/// [`build`] with the neighbour of every local face given
/// ([`face_neighbours`] or [`hex_face_neighbours`]).
fn build_from_neighbours(
    points: Vec<DVec3>,
    cells: &[[u32; 8]],
    nbr: Vec<u32>,
    patches: &[Patch],
    patch_of: &dyn Fn(usize, usize) -> Option<usize>,
    openfoam: bool,
) -> Result<PolyMesh, PolyMeshError> {
    let mut faces = Vec::new();
    let mut owner = Vec::new();
    let mut neighbour = Vec::new();
    let mut mine: Vec<(u32, usize)> = Vec::with_capacity(6);
    for (c, cell) in cells.iter().enumerate() {
        mine.clear();
        for f in 0..6 {
            let n = nbr[6 * c + f];
            if n != NONE && n as usize > c {
                mine.push((n, f));
            }
        }
        mine.sort_unstable();
        for &(n, f) in &mine {
            faces.push(OUTWARD_FACES[f].map(|j| cell[j]));
            owner.push(c as u32);
            neighbour.push(n);
        }
    }
    // (cell, local face, rotation of the face's points)
    let mut boundary: Vec<Vec<(usize, usize, usize)>> = vec![Vec::new(); patches.len()];
    for c in 0..cells.len() {
        for f in 0..6 {
            if nbr[6 * c + f] == NONE {
                let p = patch_of(c, f)
                    .filter(|&p| p < patches.len())
                    .ok_or(PolyMeshError::Unlabelled { cell: c, face: f })?;
                boundary[p].push((c, f, 0));
            }
        }
    }
    if openfoam {
        check_openfoam(&points, cells, patches, &mut boundary)?;
    }
    let mut kept = Vec::new();
    let mut ranges = Vec::new();
    let mut boundary_local = Vec::new();
    for (p, list) in boundary.iter().enumerate() {
        if list.is_empty() {
            continue;
        }
        ranges.push((faces.len(), list.len()));
        kept.push(patches[p].clone());
        for &(c, f, rot) in list {
            let mut face = OUTWARD_FACES[f].map(|j| cells[c][j]);
            face.rotate_left(rot);
            faces.push(face);
            owner.push(c as u32);
            boundary_local.push(f as u8);
        }
    }
    Ok(PolyMesh {
        points,
        faces,
        owner,
        neighbour,
        patches: kept,
        ranges,
        cells: cells.len(),
        boundary_local,
    })
}

/// Thickness of the one-cell extrusion of a 2D mesh: a tenth of its larger
/// extent (the same as the blockMeshDict writer's).
pub fn thickness_2d(nodes: &[glam::DVec2]) -> f64 {
    let (lo, hi) = nodes.iter().fold(
        (
            glam::DVec2::splat(f64::INFINITY),
            glam::DVec2::splat(f64::NEG_INFINITY),
        ),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let extent = (hi - lo).max_element();
    if extent.is_finite() && extent > 0.0 {
        0.1 * extent
    } else {
        1.0
    }
}

/// The patch of the caps of a 2D mesh written one cell thick.
pub const CAPS: &str = "frontAndBack";

/// Writes the polyMesh of a mesh into the directory `dir`: a hex mesh made
/// of sub-block grids with its faces generated as they are written
/// ([`GridPolyMesh`]), any other through [`from_view`] — the same bytes.
pub fn write_view_dir(
    dir: &std::path::Path,
    v: &super::view::MeshView,
    binary: bool,
    note: &str,
) -> std::io::Result<()> {
    if let super::view::Cells::Hexes(h) = &v.cells {
        if let Some(pm) = GridPolyMesh::new(h.mesh, v.names, true) {
            let pm = pm.map_err(std::io::Error::other)?;
            return write_dir(dir, &pm, binary, note);
        }
    }
    let pm = from_view(v, true).map_err(std::io::Error::other)?;
    write_dir(dir, &pm, binary, note)
}

/// The polyMesh of a mesh. A 2D mesh goes out one cell thick: node n at
/// z = 0 is point n, at z = thickness point n + nodes; the caps form
/// `frontAndBack` (type `empty`). A hex mesh goes out as it is, boundary
/// faces by the mesh's face labels (the default patch where it has none).
/// `openfoam`: also check what OpenFOAM demands of the patches (cyclic,
/// empty, symmetryPlane); the other formats only need the faces.
pub fn from_view(v: &super::view::MeshView, openfoam: bool) -> Result<PolyMesh, PolyMeshError> {
    match &v.cells {
        super::view::Cells::Quads(q) => from_quads(q.mesh, v.names),
        super::view::Cells::Hexes(h) => from_hexes(h.mesh, v.names, openfoam),
    }
}

fn from_quads(m: &crate::mesh::Mesh, names: &BoundaryNames) -> Result<PolyMesh, PolyMeshError> {
    let np = m.nodes.len() as u32;
    let dz = thickness_2d(&m.nodes);
    let mut points: Vec<DVec3> = m.nodes.iter().map(|p| DVec3::new(p.x, p.y, 0.0)).collect();
    points.extend(m.nodes.iter().map(|p| DVec3::new(p.x, p.y, dz)));
    let cells: Vec<[u32; 8]> = m
        .cells
        .iter()
        .map(|q| {
            [
                q[0],
                q[1],
                q[2],
                q[3],
                q[0] + np,
                q[1] + np,
                q[2] + np,
                q[3] + np,
            ]
        })
        .collect();
    let p2 = crate::boundary::patches_2d(m, names);
    let sides = p2.side_map(m);
    let mut list = p2.list.clone();
    if list.find(CAPS).is_some() {
        return Err(PolyMeshError::Reserved {
            name: CAPS.to_string(),
        });
    }
    let caps = list.id(Patch {
        name: CAPS.to_string(),
        kind: PatchKind::Empty,
    });
    let patch_of = |c: usize, f: usize| -> Option<usize> {
        if f < 2 {
            return Some(caps);
        }
        let q = &m.cells[c];
        let (a, b) = (q[f - 2], q[(f - 1) % 4]);
        sides.get(&(a.min(b), a.max(b))).copied()
    };
    build(points, &cells, &list.patches, &patch_of, true)
}

/// Only the boundary faces of a hex mesh, patch by patch, in the order
/// [`from_view`] lists them (owner cell, then local face): what the
/// writers of other formats need, without the internal faces or a copy of
/// the points. Faces inside a sub-block grid are never on the boundary, so
/// only the faces on the sides of the grids are matched.
pub fn boundary_of_hexes(m: &HexMesh, names: &BoundaryNames) -> Result<PolyMesh, PolyMeshError> {
    let (list, labels) = crate::boundary::patches_3d(&m.face_tags, &m.face_tag_names, names);
    let default = list.find(&names.default.name);
    let (sure, maybe) = candidate_faces(m);
    let mut faces_on = unpaired(m, &maybe);
    faces_on.extend(sure);
    faces_on.sort_unstable();
    let mut boundary: Vec<Vec<(usize, usize)>> = vec![Vec::new(); list.patches.len()];
    for (c, f) in faces_on {
        let p = labels
            .get(&(c as u32, f as u8))
            .copied()
            .or(default)
            .filter(|&p| p < list.patches.len())
            .ok_or(PolyMeshError::Unlabelled { cell: c, face: f })?;
        boundary[p].push((c, f));
    }
    let mut pm = PolyMesh {
        points: Vec::new(),
        faces: Vec::new(),
        owner: Vec::new(),
        neighbour: Vec::new(),
        patches: Vec::new(),
        ranges: Vec::new(),
        cells: m.cells.len(),
        boundary_local: Vec::new(),
    };
    for (p, faces) in boundary.iter().enumerate() {
        if faces.is_empty() {
            continue;
        }
        pm.ranges.push((pm.faces.len(), faces.len()));
        pm.patches.push(list.patches[p].clone());
        for &(c, f) in faces {
            pm.faces.push(OUTWARD_FACES[f].map(|j| m.cells[c][j]));
            pm.owner.push(c as u32);
            pm.boundary_local.push(f as u8);
        }
    }
    Ok(pm)
}

/// The (cell, local face) pairs on the boundary of a hex mesh for sure
/// (on grid sides the fill knows are outer), and those that may lie on
/// it: the faces on the other sides of the sub-block grids, or every face
/// when the grids do not cover all cells.
type Candidates = (Vec<(usize, usize)>, Vec<(usize, usize)>);

fn candidate_faces(m: &HexMesh) -> Candidates {
    let covered: usize = m
        .grids
        .iter()
        .map(|g| g.dims.iter().map(|&d| d as usize).product::<usize>())
        .sum();
    let mut candidates: Vec<(usize, usize)> = Vec::new();
    let mut sure: Vec<(usize, usize)> = Vec::new();
    if covered == m.cells.len() {
        for g in &m.grids {
            for (ijk, ci) in g.cells() {
                // a face without a neighbour inside the grid is on its side
                for (f, inside) in grids::inside_neighbours(g, ijk).into_iter().enumerate() {
                    let (axis, high) = grids::SIDE_OF_FACE[f];
                    match inside {
                        Some(_) => {}
                        None if g.outer_side(axis, high) => sure.push((ci, f)),
                        None => candidates.push((ci, f)),
                    }
                }
            }
        }
    } else {
        candidates.extend((0..m.cells.len()).flat_map(|c| (0..6).map(move |f| (c, f))));
    }
    (sure, candidates)
}

/// The candidates met once, sorted (a candidate met twice is a face
/// between two grids).
fn unpaired(m: &HexMesh, candidates: &[(usize, usize)]) -> Vec<(usize, usize)> {
    let key = |c: usize, f: usize| -> [u32; 4] {
        let mut k = OUTWARD_FACES[f].map(|j| m.cells[c][j]);
        k.sort_unstable();
        k
    };
    let mut open: crate::blocking::hex::FaceMap<usize> =
        crate::blocking::hex::FaceMap::with_capacity_and_hasher(
            candidates.len(),
            Default::default(),
        );
    let mut paired = vec![false; candidates.len()];
    for (x, &(c, f)) in candidates.iter().enumerate() {
        match open.remove(&key(c, f)) {
            Some(y) => {
                paired[x] = true;
                paired[y] = true;
            }
            None => {
                open.insert(key(c, f), x);
            }
        }
    }
    let mut faces_on: Vec<(usize, usize)> = candidates
        .iter()
        .zip(&paired)
        .filter(|(_, &p)| !p)
        .map(|(&cf, _)| cf)
        .collect();
    faces_on.sort_unstable();
    faces_on
}

fn from_hexes(
    m: &HexMesh,
    names: &BoundaryNames,
    openfoam: bool,
) -> Result<PolyMesh, PolyMeshError> {
    let (list, labels) = crate::boundary::patches_3d(&m.face_tags, &m.face_tag_names, names);
    let default = list.find(&names.default.name);
    let patch_of = |c: usize, f: usize| -> Option<usize> {
        labels.get(&(c as u32, f as u8)).copied().or(default)
    };
    build_from_neighbours(
        m.nodes.clone(),
        &m.cells,
        hex_face_neighbours(m),
        &list.patches,
        &patch_of,
        openfoam,
    )
}
