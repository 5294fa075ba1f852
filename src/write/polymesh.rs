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
use std::collections::HashMap;
use std::io::{self, Write};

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
pub(crate) fn face_neighbours(cells: &[[u32; 8]], points: usize) -> Vec<u32> {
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

/// Errors that make a polyMesh impossible to write as asked.
#[derive(Debug)]
pub enum PolyMeshError {
    /// A boundary face the labelling gives no patch.
    Unlabelled { cell: usize, face: usize },
    /// A cyclic patch whose partner has no faces, or faces that do not match.
    Cyclic { patch: String, why: String },
    /// `empty` patches that are not the two sides of a one-cell-thick mesh.
    Empty { faces: usize, cells: usize },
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
            PolyMeshError::Empty { faces, cells } => write!(
                f,
                "`empty` patches hold {faces} faces, but OpenFOAM needs exactly two per cell ({}): only the front and back of a one-cell-thick mesh can be empty",
                2 * cells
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

/// OpenFOAM refuses a `symmetryPlane` whose face normals differ from their
/// mean (it suggests `symmetry`); so do we, before anything is written.
fn check_planar(
    points: &[DVec3],
    cells: &[[u32; 8]],
    name: &str,
    list: &[(usize, usize, usize)],
) -> Result<(), PolyMeshError> {
    let normal = |&(c, f, _): &(usize, usize, usize)| {
        let p = OUTWARD_FACES[f].map(|j| points[cells[c][j] as usize]);
        (p[2] - p[0]).cross(p[3] - p[1])
    };
    let mean = list.iter().map(normal).sum::<DVec3>().normalize_or_zero();
    let worst = list
        .iter()
        .map(|x| (normal(x).normalize_or_zero() - mean).length())
        .fold(0.0, f64::max);
    if worst * worst > 1e-15 {
        return Err(PolyMeshError::NotPlanar {
            patch: name.to_string(),
            deviation: worst,
        });
    }
    Ok(())
}

/// What OpenFOAM demands of the patches beyond topology: cyclic pairs
/// matched face by face (and ordered so), `empty` faces two per cell,
/// `symmetryPlane`s flat.
fn check_openfoam(
    points: &[DVec3],
    cells: &[[u32; 8]],
    patches: &[Patch],
    boundary: &mut [Vec<(usize, usize, usize)>],
) -> Result<(), PolyMeshError> {
    order_cyclics(points, cells, patches, boundary)?;
    let mut per_cell = vec![0u8; cells.len()];
    let mut empty = 0;
    for (p, list) in patches.iter().zip(boundary.iter()) {
        if p.kind == PatchKind::Empty {
            for &(c, _, _) in list {
                per_cell[c] = per_cell[c].saturating_add(1);
                empty += 1;
            }
        }
        if p.kind == PatchKind::SymmetryPlane {
            check_planar(points, cells, &p.name, list)?;
        }
    }
    if empty > 0 && per_cell.iter().any(|&n| n != 2) {
        return Err(PolyMeshError::Empty {
            faces: empty,
            cells: cells.len(),
        });
    }
    Ok(())
}

fn centre(points: &[DVec3], cell: &[u32; 8], f: usize) -> DVec3 {
    OUTWARD_FACES[f]
        .iter()
        .map(|&j| points[cell[j] as usize])
        .sum::<DVec3>()
        / 4.0
}

/// Orders the faces of each cyclic pair so that face i of one patch is the
/// translate of face i of its partner (OpenFOAM matches them by index).
/// The translation is the difference of the two patches' face centroids.
fn order_cyclics(
    points: &[DVec3],
    cells: &[[u32; 8]],
    patches: &[Patch],
    boundary: &mut [Vec<(usize, usize, usize)>],
) -> Result<(), PolyMeshError> {
    for (p, patch) in patches.iter().enumerate() {
        let PatchKind::Cyclic { partner } = &patch.kind else {
            continue;
        };
        let bad = |why: String| PolyMeshError::Cyclic {
            patch: patch.name.clone(),
            why,
        };
        let q = patches
            .iter()
            .position(|x| &x.name == partner)
            .ok_or_else(|| bad(format!("its partner {partner} has no faces")))?;
        let back = PatchKind::Cyclic {
            partner: patch.name.clone(),
        };
        if patches[q].kind != back {
            return Err(bad(format!(
                "its partner {partner} is of type {}, not cyclic back",
                patches[q].kind.word()
            )));
        }
        if q < p {
            continue; // ordered with its partner
        }
        if boundary[p].len() != boundary[q].len() {
            return Err(bad(format!(
                "{} faces, but its partner {partner} has {}",
                boundary[p].len(),
                boundary[q].len()
            )));
        }
        let faces = Faces { points, cells };
        boundary[q] = faces.pair(&boundary[p], &boundary[q]).map_err(|c| {
            bad(format!(
                "its face at ({}, {}, {}) has no translated partner face in {partner}",
                c.x, c.y, c.z
            ))
        })?;
    }
    Ok(())
}

/// The faces of a hex mesh's cells, by (cell, local face).
#[derive(Clone, Copy)]
struct Faces<'a> {
    points: &'a [DVec3],
    cells: &'a [[u32; 8]],
}

impl Faces<'_> {
    fn centre(&self, c: usize, f: usize) -> DVec3 {
        centre(self.points, &self.cells[c], f)
    }

    /// Point `j` of local face `f` of cell `c`.
    fn point(&self, c: usize, f: usize, j: usize) -> DVec3 {
        self.points[self.cells[c][OUTWARD_FACES[f][j]] as usize]
    }

    /// The faces of `other` in the order of their translates in `this`,
    /// each rotated to start at the translate of its match's first point;
    /// the centre of a face without a partner is the error.
    fn pair(
        self,
        this: &[(usize, usize, usize)],
        other: &[(usize, usize, usize)],
    ) -> Result<Vec<(usize, usize, usize)>, DVec3> {
        let mean = |list: &[(usize, usize, usize)]| {
            list.iter()
                .map(|&(c, f, _)| self.centre(c, f))
                .sum::<DVec3>()
                / list.len().max(1) as f64
        };
        let shift = mean(other) - mean(this);
        let scale = this
            .iter()
            .map(|&(c, f, _)| (self.point(c, f, 0) - self.point(c, f, 1)).length())
            .fold(f64::INFINITY, f64::min);
        let extent = self
            .points
            .iter()
            .fold(0.0f64, |a, p| a.max(p.abs().max_element()));
        let tol = 1e-6 * scale.max(f64::MIN_POSITIVE) + 1e-12 * extent;
        let grid = CentreGrid::of(self, other, scale.max(f64::MIN_POSITIVE));
        let mut taken = vec![false; other.len()];
        let mut ordered = Vec::with_capacity(other.len());
        for &(c, f, _) in this {
            let target = self.centre(c, f) + shift;
            let (k, d) = grid.nearest(self, other, &taken, target);
            if k == usize::MAX || d > tol {
                return Err(self.centre(c, f));
            }
            // OpenFOAM pairs point 0 with point 0 (the rest run the other
            // way): rotate the partner face so that its first point is the
            // translate of this face's first point
            taken[k] = true;
            let (c2, f2, _) = other[k];
            let first = self.point(c, f, 0) + shift;
            let rot = (0..4)
                .min_by(|&a, &b| {
                    let da = (self.point(c2, f2, a) - first).length();
                    let db = (self.point(c2, f2, b) - first).length();
                    da.total_cmp(&db)
                })
                .unwrap_or(0);
            ordered.push((c2, f2, rot));
        }
        Ok(ordered)
    }
}

/// Partner face centres in a grid of cells one smallest edge wide: each
/// face looks in the 27 cells around its translate (linear time).
struct CentreGrid {
    h: f64,
    cells: HashMap<[i64; 3], Vec<usize>>,
}

impl CentreGrid {
    fn of(faces: Faces, list: &[(usize, usize, usize)], h: f64) -> CentreGrid {
        let mut grid = CentreGrid {
            h,
            cells: HashMap::new(),
        };
        for (k, &(c2, f2, _)) in list.iter().enumerate() {
            let key = grid.cell_of(faces.centre(c2, f2));
            grid.cells.entry(key).or_default().push(k);
        }
        grid
    }

    fn cell_of(&self, x: DVec3) -> [i64; 3] {
        (x / self.h).floor().as_i64vec3().to_array()
    }

    /// The untaken face of `list` whose centre is nearest `target`, and its
    /// distance (`usize::MAX` if none is in the 27 cells around it).
    fn nearest(
        &self,
        faces: Faces,
        list: &[(usize, usize, usize)],
        taken: &[bool],
        target: DVec3,
    ) -> (usize, f64) {
        let at = self.cell_of(target);
        let mut best = (usize::MAX, f64::INFINITY);
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let key = [at[0] + dx, at[1] + dy, at[2] + dz];
                    for &k in self.cells.get(&key).map(Vec::as_slice).unwrap_or(&[]) {
                        let (c2, f2, _) = list[k];
                        let d = (faces.centre(c2, f2) - target).length();
                        if !taken[k] && d < best.1 {
                            best = (k, d);
                        }
                    }
                }
            }
        }
        best
    }
}

/// The five files of a polyMesh, in the order they are written.
pub const FILES: [&str; 5] = ["points", "faces", "owner", "neighbour", "boundary"];

/// Writes polyMesh file `name` (one of [`FILES`]) of `mesh`.
pub fn write_file(
    w: &mut dyn Write,
    mesh: &PolyMesh,
    name: &str,
    binary: bool,
    note: &str,
) -> io::Result<()> {
    use super::Chunked;
    let np = mesh.points.len();
    let nf = mesh.faces.len();
    let ni = mesh.neighbour.len();
    match name {
        "points" => {
            header(w, "vectorField", "points", binary, note)?;
            write_count(w, np, binary)?;
            if binary {
                let mut c = Chunked::new(w);
                for p in &mesh.points {
                    let mut rec = [0u8; 24];
                    rec[..8].copy_from_slice(&p.x.to_le_bytes());
                    rec[8..16].copy_from_slice(&p.y.to_le_bytes());
                    rec[16..].copy_from_slice(&p.z.to_le_bytes());
                    c.put(&rec)?;
                }
                c.finish()?;
            } else {
                for p in &mesh.points {
                    writeln!(w, "({:?} {:?} {:?})", p.x, p.y, p.z)?;
                }
            }
        }
        "faces" if binary => {
            header(w, "faceCompactList", "faces", binary, note)?;
            write_count(w, nf + 1, binary)?;
            let mut c = Chunked::new(w);
            for i in 0..=nf {
                c.put(&((4 * i) as i32).to_le_bytes())?;
            }
            c.finish()?;
            w.write_all(b")\n\n")?;
            write_count(w, 4 * nf, binary)?;
            let mut c = Chunked::new(w);
            for f in &mesh.faces {
                let mut rec = [0u8; 16];
                for (k, &v) in f.iter().enumerate() {
                    rec[4 * k..4 * k + 4].copy_from_slice(&(v as i32).to_le_bytes());
                }
                c.put(&rec)?;
            }
            c.finish()?;
        }
        "faces" => {
            header(w, "faceList", "faces", binary, note)?;
            write_count(w, nf, binary)?;
            for f in &mesh.faces {
                writeln!(w, "4({} {} {} {})", f[0], f[1], f[2], f[3])?;
            }
        }
        "owner" | "neighbour" => {
            let list = if name == "owner" {
                &mesh.owner
            } else {
                &mesh.neighbour
            };
            let counts = format!(
                "nPoints:{np}  nCells:{}  nFaces:{nf}  nInternalFaces:{ni}",
                mesh.cells
            );
            header(w, "labelList", name, binary, &counts)?;
            write_count(w, list.len(), binary)?;
            if binary {
                let mut c = Chunked::new(w);
                for &x in list.iter() {
                    c.put(&(x as i32).to_le_bytes())?;
                }
                c.finish()?;
            } else {
                for &x in list.iter() {
                    writeln!(w, "{x}")?;
                }
            }
        }
        _ => return write_boundary(w, mesh, note),
    }
    w.write_all(b")\n")
}

fn write_boundary(w: &mut dyn Write, mesh: &PolyMesh, note: &str) -> io::Result<()> {
    header(w, "polyBoundaryMesh", "boundary", false, note)?;
    writeln!(w, "{}\n(", mesh.patches.len())?;
    for (patch, &(start, n)) in mesh.patches.iter().zip(&mesh.ranges) {
        writeln!(
            w,
            "    {}\n    {{\n        type            {};",
            super::foam::word(&patch.name),
            patch.kind.word()
        )?;
        if patch.kind != PatchKind::Patch {
            writeln!(w, "        inGroups        1({});", patch.kind.word())?;
        }
        if let PatchKind::Cyclic { partner } = &patch.kind {
            // OpenFOAM works out the translation from the matched faces
            writeln!(w, "        neighbourPatch  {};", super::foam::word(partner))?;
        }
        writeln!(
            w,
            "        nFaces          {n};\n        startFace       {start};\n    }}"
        )?;
    }
    writeln!(w, ")")
}

fn header(
    w: &mut dyn Write,
    class: &str,
    object: &str,
    binary: bool,
    note: &str,
) -> io::Result<()> {
    write!(
        w,
        "FoamFile\n{{\n    version     2.0;\n    format      {};\n    arch        \"LSB;label=32;scalar=64\";\n    class       {class};\n    note        \"{}\";\n    location    \"constant/polyMesh\";\n    object      {object};\n}}\n\n",
        if binary { "binary" } else { "ascii" },
        note.replace('"', "'")
    )
}

fn write_count(w: &mut dyn Write, n: usize, binary: bool) -> io::Result<()> {
    // binary data follows "(" directly; ASCII items start on a new line
    write!(w, "{n}\n(")?;
    if !binary {
        writeln!(w)?;
    }
    Ok(())
}

/// Writes every file of `mesh` into the directory `dir`: all files go to
/// fresh temporary names first (created exclusively, random names) and are
/// renamed only when all of them are complete, so a failure leaves neither
/// partial files nor a polyMesh mixed from two runs.
pub fn write_dir(
    dir: &std::path::Path,
    mesh: &PolyMesh,
    binary: bool,
    note: &str,
) -> io::Result<()> {
    let mut staged = Vec::with_capacity(FILES.len());
    for name in FILES {
        staged.push(super::stage(&dir.join(name), |w| {
            write_file(w, mesh, name, binary, note)
        })?);
    }
    super::commit(staged)?;
    // zones of an earlier mesh in this directory would index the wrong cells
    for stale in ["cellZones", "faceZones", "pointZones"] {
        let p = dir.join(stale);
        if p.is_file() {
            std::fs::remove_file(p)?;
        }
    }
    Ok(())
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
    let key = |c: usize, f: usize| -> [u32; 4] {
        let mut k = OUTWARD_FACES[f].map(|j| m.cells[c][j]);
        k.sort_unstable();
        k
    };
    let covered: usize = m
        .grids
        .iter()
        .map(|g| g.dims.iter().map(|&d| d as usize).product::<usize>())
        .sum();
    // faces that may lie on the boundary
    let mut candidates: Vec<(usize, usize)> = Vec::new();
    if covered == m.cells.len() {
        for g in &m.grids {
            let [a, b, c] = g.dims.map(|d| d as usize);
            let at = |i: usize, j: usize, k: usize| g.first_cell + (k * b + j) * a + i;
            for k in 0..c {
                for j in 0..b {
                    for i in 0..a {
                        // OUTWARD_FACES: z−, z+, then the sides over
                        // edges 0-1 (j = 0), 1-2 (i = a), 2-3 (j = b), 3-0 (i = 0)
                        let on = [
                            (k == 0, 0),
                            (k + 1 == c, 1),
                            (j == 0, 2),
                            (i + 1 == a, 3),
                            (j + 1 == b, 4),
                            (i == 0, 5),
                        ];
                        for (side, f) in on {
                            if side {
                                candidates.push((at(i, j, k), f));
                            }
                        }
                    }
                }
            }
        }
    } else {
        candidates.extend((0..m.cells.len()).flat_map(|c| (0..6).map(move |f| (c, f))));
    }
    // a candidate met twice is a face between two grids
    let mut open: std::collections::HashMap<[u32; 4], usize> =
        std::collections::HashMap::with_capacity(candidates.len());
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
    build(
        m.nodes.clone(),
        &m.cells,
        &list.patches,
        &patch_of,
        openfoam,
    )
}
