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
//! Networks: a plain block next to a template meets several of its
//! sub-blocks along one edge; blockMesh only merges block faces that match
//! one to one, so the sub-blocks are cut into pieces that do (see
//! `conforming_pieces`). Patches: one per boundary name, with its type;
//! unnamed boundary in the default patch; `frontAndBack` (`empty`).

use super::view::{Cells, MeshView};
use glam::DVec2;
use std::collections::BTreeMap;
use std::io::{self, Write};

pub(crate) fn word(name: &str) -> String {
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

fn is_straight(p: &[DVec2]) -> bool {
    let (Some(&a), Some(&b)) = (p.first(), p.last()) else {
        return true;
    };
    let d = b - a;
    let len = d.length();
    p.iter()
        .all(|&q| (q - a).perp_dot(d).abs() <= 1e-12 * len * len.max(f64::MIN_POSITIVE))
}

/// blockMesh's grading of an edge through points with these distances:
/// `1` where they are uniform, else one section per cell, `(length 1 1)`.
fn grading(l: &[f64]) -> String {
    let total: f64 = l.iter().sum();
    let n = l.len().max(1) as f64;
    if l.iter().all(|&x| (x - total / n).abs() <= 1e-12 * total) {
        return "1".to_string();
    }
    let secs: Vec<String> = l.iter().map(|l| format!("({l:?} 1 1)")).collect();
    format!("({})", secs.join(" "))
}

/// The distances between consecutive points (2D or 3D).
fn lengths<P: Copy + std::ops::Sub<Output = P>>(p: &[P], len: fn(P) -> f64) -> Vec<f64> {
    p.windows(2).map(|w| len(w[1] - w[0])).collect()
}

/// A blockMesh block: the index range `[i0, i1] × [j0, j1]` of one
/// sub-block grid.
#[derive(Debug, Clone, Copy)]
struct Piece {
    grid: usize,
    i: [u32; 2],
    j: [u32; 2],
}

/// Splits the sub-block grids into pieces that meet face to face: wherever
/// a corner of one piece lies inside another piece's side (a template's
/// block vertex on a plain neighbour's edge, or the end of a named
/// boundary run), that piece is cut there, straight across its grid, and
/// the cut's far end becomes a corner too, so the split travels along the
/// chord until it reaches a boundary or a vertex that is already a corner.
fn conforming_pieces(m: &crate::mesh::Mesh) -> (Vec<Piece>, Vec<bool>) {
    let mut corner = vec![false; m.nodes.len()];
    for g in &m.grids {
        let [a, b] = g.dims;
        for (i, j) in [(0, 0), (a, 0), (a, b), (0, b)] {
            corner[g.node(i, j) as usize] = true;
        }
    }
    for run in &m.boundary {
        for n in [run.nodes.first(), run.nodes.last()].into_iter().flatten() {
            corner[*n as usize] = true;
        }
    }
    let mut pieces: Vec<Piece> = m
        .grids
        .iter()
        .enumerate()
        .map(|(g, grid)| Piece {
            grid: g,
            i: [0, grid.dims[0]],
            j: [0, grid.dims[1]],
        })
        .collect();
    loop {
        let mut next = Vec::with_capacity(pieces.len());
        let mut changed = false;
        for p in pieces {
            let g = &m.grids[p.grid];
            let r = [p.i, p.j];
            // node at index x of axis d, at end `end` of the other axis
            let at = |d: usize, x: u32, end: usize| {
                let y = r[1 - d][end];
                (if d == 0 { g.node(x, y) } else { g.node(y, x) }) as usize
            };
            let cut = (0..2).find_map(|d| {
                (r[d][0] + 1..r[d][1])
                    .find(|&x| corner[at(d, x, 0)] || corner[at(d, x, 1)])
                    .map(|x| (d, x))
            });
            match cut {
                Some((d, x)) => {
                    corner[at(d, x, 0)] = true;
                    corner[at(d, x, 1)] = true;
                    let (mut lo, mut hi) = (p, p);
                    if d == 0 {
                        (lo.i[1], hi.i[0]) = (x, x);
                    } else {
                        (lo.j[1], hi.j[0]) = (x, x);
                    }
                    next.push(lo);
                    next.push(hi);
                    changed = true;
                }
                None => next.push(p),
            }
        }
        pieces = next;
        if !changed {
            return (pieces, corner);
        }
    }
}

/// Refuses, before any file or folder is made, a mesh whose blockMeshDict
/// cannot say what blk did: faces projected onto an STL surface.
pub fn check_block_mesh_dict(v: &MeshView) -> io::Result<()> {
    let Cells::Hexes(h) = &v.cells else {
        return Ok(());
    };
    let m = h.mesh;
    for &(_, _, s) in &m.projected_sides {
        if let Some(crate::surface::Surface::Triangles(t)) = m.surfaces.get(s as usize) {
            return Err(stl_refused(t));
        }
    }
    Ok(())
}

/// Why a face projected onto an STL is not written to a blockMeshDict.
fn stl_refused(t: &crate::surface::TriSurface) -> io::Error {
    io::Error::other(format!(
        "a face is projected onto the STL surface {:?}, which a blockMeshDict cannot carry; write the polyMesh (…/constant/polyMesh) instead",
        t.name
    ))
}

/// OpenFOAM `blockMeshDict` of a mesh: 2D one cell thick (see
/// [`write_2d`]), 3D as it is (see [`write_3d`]).
pub fn write_block_mesh_dict(w: &mut dyn Write, v: &MeshView) -> io::Result<()> {
    match &v.cells {
        Cells::Quads(q) => write_2d(w, v, q.mesh),
        Cells::Hexes(h) => write_3d(w, v, h.mesh),
    }
}

/// The block vertices: the corner nodes, in node order, and the vertex
/// label of each corner node (`u32::MAX` elsewhere).
struct Vertices {
    nodes: Vec<u32>,
    label_of: Vec<u32>,
}

impl Vertices {
    fn of(corner: &[bool]) -> Vertices {
        let mut label_of = vec![u32::MAX; corner.len()];
        let mut nodes = Vec::new();
        for (n, &c) in corner.iter().enumerate() {
            if c {
                label_of[n] = nodes.len() as u32;
                nodes.push(n as u32);
            }
        }
        Vertices { nodes, label_of }
    }
}

/// The dictionary header and the comment line naming the mesh.
fn write_header(w: &mut dyn Write, comment: std::fmt::Arguments) -> io::Result<()> {
    writeln!(
        w,
        "FoamFile\n{{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n    object      blockMeshDict;\n}}"
    )?;
    writeln!(w, "// blkmesh {comment}")?;
    writeln!(w, "scale 1;")
}

/// Keeps the nodes of a curved edge between vertices `a` and `b`, from the
/// lower label to the higher, the first time the edge is seen.
fn note_curved<P: Copy>(curved: &mut BTreeMap<(u32, u32), Vec<P>>, a: u32, b: u32, pts: &[P]) {
    curved.entry((a.min(b), a.max(b))).or_insert_with(|| {
        if a <= b {
            pts.to_vec()
        } else {
            pts.iter().rev().copied().collect()
        }
    });
}

/// One `polyLine` entry through the inner points of a curved edge.
fn write_poly_line(
    w: &mut dyn Write,
    a: usize,
    b: usize,
    inner: impl Iterator<Item = glam::DVec3>,
) -> io::Result<()> {
    write!(w, "    polyLine {a} {b} (")?;
    for (k, q) in inner.enumerate() {
        if k > 0 {
            w.write_all(b" ")?;
        }
        write!(w, "({:?} {:?} {:?})", q.x, q.y, q.z)?;
    }
    writeln!(w, ")")
}

/// `(a b c d)`, the vertex labels of a face.
fn face<T: std::fmt::Display>(f: &[T; 4]) -> String {
    format!("({} {} {} {})", f[0], f[1], f[2], f[3])
}

/// One patch of the `boundary` list with its type and faces.
fn write_patch(
    w: &mut dyn Write,
    patch: &crate::boundary::Patch,
    faces: &[String],
) -> io::Result<()> {
    writeln!(
        w,
        "    {}\n    {{\n        type {};\n{}        faces ( {} );\n    }}",
        word(&patch.name),
        patch.kind.word(),
        neighbour_line(&patch.kind),
        faces.join(" ")
    )
}

/// OpenFOAM `blockMeshDict` of a 2D mesh, one cell thick: one `hex` per
/// piece of a sub-block (see [`conforming_pieces`]), so blockMesh makes
/// exactly blk's points and one connected region; patches by boundary
/// name with their types, unnamed boundary in the default patch, the caps
/// in `frontAndBack` (`empty`).
fn write_2d(w: &mut dyn Write, v: &MeshView, m: &crate::mesh::Mesh) -> io::Result<()> {
    let (pieces, corner) = conforming_pieces(m);
    let vs = Vertices::of(&corner);
    let nv = vs.nodes.len();
    let dz = super::polymesh::thickness_2d(&m.nodes);
    write_header(
        w,
        format_args!(
            "{}: the 2D mesh extruded one cell thick, blocks meeting face to face",
            word(v.name)
        ),
    )?;
    writeln!(w, "vertices\n(")?;
    for (z, zv) in [(0, 0.0), (1, dz)] {
        for (i, &n) in vs.nodes.iter().enumerate() {
            let p = m.nodes[n as usize];
            writeln!(
                w,
                "    ({:?} {:?} {:?}) // {} {}",
                p.x,
                p.y,
                zv,
                i + z * nv,
                v.vertex_name(n as usize)
            )?;
        }
    }
    writeln!(w, ");")?;
    let curved = write_blocks_2d(w, m, &pieces, &vs)?;
    writeln!(w, "edges\n(")?;
    for (&(a, b), p) in &curved {
        for z in [0, nv] {
            let zv = if z == 0 { 0.0 } else { dz };
            let inner = p[1..p.len() - 1]
                .iter()
                .map(|q| glam::DVec3::new(q.x, q.y, zv));
            write_poly_line(w, a as usize + z, b as usize + z, inner)?;
        }
    }
    writeln!(w, ");")?;
    write_boundary_2d(w, v, m, &pieces, &vs)?;
    writeln!(w, "mergePatchPairs ();")?;
    Ok(())
}

/// The fine nodes from grid index `from` to `to` along one grid line.
fn run_pts(
    m: &crate::mesh::Mesh,
    g: &crate::mesh::SubBlockGrid,
    from: (u32, u32),
    to: (u32, u32),
) -> Vec<DVec2> {
    let steps = from.0.abs_diff(to.0).max(from.1.abs_diff(to.1));
    (0..=steps)
        .map(|k| {
            let t = |a: u32, b: u32| if b >= a { a + k } else { a - k };
            let (i, j) = if from.0 == to.0 {
                (from.0, t(from.1, to.1))
            } else {
                (t(from.0, to.0), from.1)
            };
            m.nodes[g.node(i, j) as usize]
        })
        .collect()
}

/// The vertex labels of a piece's corners, counter-clockwise.
fn corners_2d(g: &crate::mesh::SubBlockGrid, p: &Piece, vs: &Vertices) -> [usize; 4] {
    let ([i0, i1], [j0, j1]) = (p.i, p.j);
    [(i0, j0), (i1, j0), (i1, j1), (i0, j1)]
        .map(|(i, j)| vs.label_of[g.node(i, j) as usize] as usize)
}

/// The `blocks` list of a 2D mesh (bottom and top vertices, gradings);
/// returns the curved edges found on the way.
fn write_blocks_2d(
    w: &mut dyn Write,
    m: &crate::mesh::Mesh,
    pieces: &[Piece],
    vs: &Vertices,
) -> io::Result<BTreeMap<(u32, u32), Vec<DVec2>>> {
    let nv = vs.nodes.len();
    writeln!(w, "blocks\n(")?;
    let mut curved: BTreeMap<(u32, u32), Vec<DVec2>> = BTreeMap::new();
    for p in pieces {
        let g = &m.grids[p.grid];
        let ([i0, i1], [j0, j1]) = (p.i, p.j);
        let c = corners_2d(g, p, vs);
        let bottom_p = run_pts(m, g, (i0, j0), (i1, j0));
        let top_p = run_pts(m, g, (i0, j1), (i1, j1));
        let left_p = run_pts(m, g, (i0, j0), (i0, j1));
        let right_p = run_pts(m, g, (i1, j0), (i1, j1));
        for (pts, a, b) in [
            (&bottom_p, c[0], c[1]),
            (&top_p, c[3], c[2]),
            (&left_p, c[0], c[3]),
            (&right_p, c[1], c[2]),
        ] {
            if pts.len() > 2 && !is_straight(pts) {
                note_curved(&mut curved, a as u32, b as u32, pts);
            }
        }
        let g2 = |p: &[DVec2]| grading(&lengths(p, DVec2::length));
        let (bottom, top, left, right) = (g2(&bottom_p), g2(&top_p), g2(&left_p), g2(&right_p));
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
            i1 - i0,
            j1 - j0
        )?;
    }
    writeln!(w, ");")?;
    Ok(curved)
}

/// The `boundary` list of a 2D mesh: piece sides whose fine edges are on
/// the boundary, by patch, then the caps in `frontAndBack`.
fn write_boundary_2d(
    w: &mut dyn Write,
    v: &MeshView,
    m: &crate::mesh::Mesh,
    pieces: &[Piece],
    vs: &Vertices,
) -> io::Result<()> {
    let nv = vs.nodes.len();
    let p2 = crate::boundary::patches_2d(m, v.names);
    let sides = p2.side_map(m);
    let mut faces: Vec<Vec<[usize; 4]>> = vec![Vec::new(); p2.patches().len()];
    for p in pieces {
        let g = &m.grids[p.grid];
        let ([i0, i1], [j0, j1]) = (p.i, p.j);
        // counter-clockwise sides: (from, to, a neighbour node along it)
        for (from, to, next) in [
            ((i0, j0), (i1, j0), (i0 + 1, j0)),
            ((i1, j0), (i1, j1), (i1, j0 + 1)),
            ((i1, j1), (i0, j1), (i1 - 1, j1)),
            ((i0, j1), (i0, j0), (i0, j1 - 1)),
        ] {
            let (a, n) = (g.node(from.0, from.1), g.node(next.0, next.1));
            if let Some(&patch) = sides.get(&(a.min(n), a.max(n))) {
                let u = vs.label_of[a as usize] as usize;
                let v = vs.label_of[g.node(to.0, to.1) as usize] as usize;
                faces[patch].push([u, v, v + nv, u + nv]);
            }
        }
    }
    writeln!(w, "boundary\n(")?;
    for (patch, list) in p2.patches().iter().zip(&faces) {
        if list.is_empty() {
            continue;
        }
        let fs: Vec<String> = list.iter().map(face).collect();
        write_patch(w, patch, &fs)?;
    }
    let mut fb = Vec::new();
    for p in pieces {
        let c = corners_2d(&m.grids[p.grid], p, vs);
        fb.push(face(&[c[0], c[3], c[2], c[1]]));
        fb.push(face(&[c[0] + nv, c[1] + nv, c[2] + nv, c[3] + nv]));
    }
    writeln!(
        w,
        "    frontAndBack\n    {{\n        type empty;\n        faces ( {} );\n    }}",
        fb.join(" ")
    )?;
    writeln!(w, ");")
}

/// `neighbourPatch` of a cyclic patch (blockMesh matches the faces), the
/// entries of a mapped one.
fn neighbour_line(kind: &crate::boundary::PatchKind) -> String {
    match kind {
        crate::boundary::PatchKind::Cyclic { partner } => {
            format!("        neighbourPatch {};\n", word(partner))
        }
        crate::boundary::PatchKind::Mapped { entries, .. } => entries
            .split(';')
            .map(str::trim)
            .filter(|e| !e.is_empty())
            .map(|e| format!("        {e};\n"))
            .collect(),
        _ => String::new(),
    }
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

/// A blockMesh block of a hex mesh: index ranges of one sub-block grid.
#[derive(Debug, Clone, Copy)]
struct Piece3 {
    grid: usize,
    r: [[u32; 2]; 3],
}

/// The 3D form of [`conforming_pieces`]: a piece is cut at index x of axis
/// d wherever a corner of any piece lies on its surface at that index (on
/// an edge or inside a face), and the four nodes of the cut at the piece's
/// edges become corners, until every piece face matches one other face.
fn conforming_pieces3(m: &crate::mesh::hex::HexMesh) -> (Vec<Piece3>, Vec<bool>) {
    let mut corner = vec![false; m.nodes.len()];
    let mut pieces = Vec::with_capacity(m.grids.len());
    for (g, grid) in m.grids.iter().enumerate() {
        let [a, b, c] = grid.dims;
        for k in [0, c] {
            for j in [0, b] {
                for i in [0, a] {
                    corner[grid.node(i, j, k) as usize] = true;
                }
            }
        }
        pieces.push(Piece3 {
            grid: g,
            r: [[0, a], [0, b], [0, c]],
        });
    }
    loop {
        let mut next = Vec::with_capacity(pieces.len());
        let mut changed = false;
        for p in pieces {
            let g = &m.grids[p.grid];
            let node = |idx: [u32; 3]| g.node(idx[0], idx[1], idx[2]) as usize;
            let mut cut = None;
            'axes: for d in 0..3 {
                let (e, f) = ((d + 1) % 3, (d + 2) % 3);
                for x in p.r[d][0] + 1..p.r[d][1] {
                    let mut idx = [0u32; 3];
                    idx[d] = x;
                    // the ring of surface nodes at index x of axis d
                    for &ye in &p.r[e] {
                        for yf in p.r[f][0]..=p.r[f][1] {
                            idx[e] = ye;
                            idx[f] = yf;
                            if corner[node(idx)] {
                                cut = Some((d, x));
                                break 'axes;
                            }
                        }
                    }
                    for &yf in &p.r[f] {
                        for ye in p.r[e][0]..=p.r[e][1] {
                            idx[e] = ye;
                            idx[f] = yf;
                            if corner[node(idx)] {
                                cut = Some((d, x));
                                break 'axes;
                            }
                        }
                    }
                }
            }
            match cut {
                Some((d, x)) => {
                    let (e, f) = ((d + 1) % 3, (d + 2) % 3);
                    for &ye in &p.r[e] {
                        for &yf in &p.r[f] {
                            let mut idx = [0u32; 3];
                            idx[d] = x;
                            idx[e] = ye;
                            idx[f] = yf;
                            corner[node(idx)] = true;
                        }
                    }
                    let (mut lo, mut hi) = (p, p);
                    lo.r[d][1] = x;
                    hi.r[d][0] = x;
                    next.push(lo);
                    next.push(hi);
                    changed = true;
                }
                None => next.push(p),
            }
        }
        pieces = next;
        if !changed {
            return (pieces, corner);
        }
    }
}

/// OpenFOAM `blockMeshDict` of a hex mesh: one `hex` per piece of a
/// sub-block grid (see [`conforming_pieces3`]; pair3d blockings are
/// conforming as they are, extruded networks with templates get cut), an
/// `edgeGrading` per edge that reproduces blk's nodes (multi-section where
/// they are not uniform), `polyLine`s for curved edges, and one patch per
/// boundary name with its type (unnamed faces in the default patch).
fn write_3d(w: &mut dyn Write, v: &MeshView, m: &crate::mesh::hex::HexMesh) -> io::Result<()> {
    let (pieces, corner) = conforming_pieces3(m);
    let vs = Vertices::of(&corner);
    write_header(
        w,
        format_args!(
            "block {}: hex blocking ({}), blocks meeting face to face",
            word(v.name),
            word(v.template)
        ),
    )?;
    writeln!(w, "vertices\n(")?;
    for (i, &n) in vs.nodes.iter().enumerate() {
        let p = m.nodes[n as usize];
        let label = v.vertex_name(n as usize);
        writeln!(w, "    ({:?} {:?} {:?}) // {} {}", p.x, p.y, p.z, i, label)?;
    }
    writeln!(w, ");")?;
    let (curved, piece_corners) = write_blocks_3d(w, m, &pieces, &vs)?;
    writeln!(w, "edges\n(")?;
    for (&(a, b), p) in &curved {
        write_poly_line(w, a as usize, b as usize, p[1..p.len() - 1].iter().copied())?;
    }
    writeln!(w, ");")?;
    write_projected_faces(w, m, &pieces, &piece_corners)?;
    let pm = super::polymesh::from_view(v, true).map_err(io::Error::other)?;
    let faces = piece_faces_3d(m, &pm, &pieces, &piece_corners);
    writeln!(w, "boundary\n(")?;
    for (patch, list) in pm.patches.iter().zip(&faces) {
        let fs: Vec<String> = list.iter().map(face).collect();
        write_patch(w, patch, &fs)?;
    }
    writeln!(w, ");")?;
    writeln!(w, "mergePatchPairs ();")?;
    Ok(())
}

/// blockMesh's `geometry` and `faces ( project (…) name )` for the piece
/// faces on projected sub-block faces: blockMesh projects them itself (its
/// own iterative placement, so its face nodes differ from blk's by a
/// fraction of a cell). Faces on an STL are refused: blockMesh would need
/// the file beside the dictionary.
fn write_projected_faces(
    w: &mut dyn Write,
    m: &crate::mesh::hex::HexMesh,
    pieces: &[Piece3],
    piece_corners: &[[u32; 8]],
) -> io::Result<()> {
    use crate::blocking::hex::HEX_FACES;
    use crate::surface::Surface;
    if m.projected_sides.is_empty() {
        return Ok(());
    }
    let v3 = |p: glam::DVec3| format!("({:?} {:?} {:?})", p.x, p.y, p.z);
    let (lo, hi) = m.nodes.iter().fold(
        (
            glam::DVec3::splat(f64::INFINITY),
            glam::DVec3::splat(f64::NEG_INFINITY),
        ),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    writeln!(w, "geometry\n{{")?;
    for (i, s) in m.surfaces.iter().enumerate() {
        writeln!(w, "    surface{i}\n    {{")?;
        match s {
            Surface::Sphere { centre, radius } => writeln!(
                w,
                "        type sphere;\n        origin {};\n        radius {radius:?};",
                v3(*centre)
            )?,
            Surface::Cylinder {
                point,
                axis,
                radius,
                ..
            } => {
                // a finite cylinder well past the mesh along the axis
                let centre = 0.5 * (lo + hi);
                let t = (centre - *point).dot(*axis);
                let half = (hi - lo).length() + radius;
                writeln!(
                    w,
                    "        type cylinder;\n        point1 {};\n        point2 {};\n        radius {radius:?};",
                    v3(*point + (t - half) * *axis),
                    v3(*point + (t + half) * *axis)
                )?
            }
            Surface::Plane { point, normal, .. } => writeln!(
                w,
                "        type plane;\n        planeType pointAndNormal;\n        pointAndNormalDict\n        {{\n            point {};\n            normal {};\n        }}",
                v3(*point),
                v3(*normal)
            )?,
            Surface::Triangles(t) => {
                return Err(stl_refused(t))
            }
        }
        writeln!(w, "    }}")?;
    }
    writeln!(w, "}}")?;
    writeln!(w, "faces\n(")?;
    for (p, c) in pieces.iter().zip(piece_corners) {
        let g = &m.grids[p.grid];
        for (f, face) in HEX_FACES.iter().enumerate() {
            let (axis, side) = (face.1, face.2);
            let at = if side == 0 { 0 } else { g.dims[axis] };
            if p.r[axis][side as usize] != at {
                continue;
            }
            let Some(&(_, _, surface)) = m
                .projected_sides
                .iter()
                .find(|&&(grid, ff, _)| grid as usize == p.grid && ff as usize == f)
            else {
                continue;
            };
            let q = face.0.map(|i| c[i]);
            writeln!(
                w,
                "    project ({} {} {} {}) surface{surface}",
                q[0], q[1], q[2], q[3]
            )?;
        }
    }
    writeln!(w, ");")
}

/// The grid index of corner `c` (VTK order) of a piece.
fn corner_idx(p: &Piece3, c: usize) -> [u32; 3] {
    let stu = crate::blocking::hex::CORNER_STU[c];
    [0, 1, 2].map(|d| p.r[d][stu[d] as usize])
}

/// The curved edges of a hex mesh's blocks, and each piece's vertex labels.
type Blocks3 = (BTreeMap<(u32, u32), Vec<glam::DVec3>>, Vec<[u32; 8]>);

/// The `blocks` list of a hex mesh with an `edgeGrading` per edge.
fn write_blocks_3d(
    w: &mut dyn Write,
    m: &crate::mesh::hex::HexMesh,
    pieces: &[Piece3],
    vs: &Vertices,
) -> io::Result<Blocks3> {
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
    let mut curved: BTreeMap<(u32, u32), Vec<glam::DVec3>> = BTreeMap::new();
    let mut piece_corners = Vec::with_capacity(pieces.len());
    writeln!(w, "blocks\n(")?;
    for p in pieces {
        let g = &m.grids[p.grid];
        let c: [u32; 8] = std::array::from_fn(|k| {
            let idx = corner_idx(p, k);
            vs.label_of[g.node(idx[0], idx[1], idx[2]) as usize]
        });
        piece_corners.push(c);
        let mut gr = Vec::with_capacity(12);
        for &(a, b, axis) in &ORDER {
            let (ia, ib) = (corner_idx(p, a), corner_idx(p, b));
            let pts: Vec<glam::DVec3> = (ia[axis]..=ib[axis])
                .map(|x| {
                    let mut idx = ia;
                    idx[axis] = x;
                    m.nodes[g.node(idx[0], idx[1], idx[2]) as usize]
                })
                .collect();
            gr.push(grading(&lengths(&pts, glam::DVec3::length)));
            if pts.len() > 2 && !is_straight3(&pts) {
                note_curved(&mut curved, c[a], c[b], &pts);
            }
        }
        writeln!(
            w,
            "    // {}\n    hex ({} {} {} {} {} {} {} {}) ({} {} {})\n        edgeGrading ({})",
            word(&g.name),
            c[0],
            c[1],
            c[2],
            c[3],
            c[4],
            c[5],
            c[6],
            c[7],
            p.r[0][1] - p.r[0][0],
            p.r[1][1] - p.r[1][0],
            p.r[2][1] - p.r[2][0],
            gr.join(" ")
        )?;
    }
    writeln!(w, ");")?;
    Ok((curved, piece_corners))
}

/// The boundary piece faces of a hex mesh by patch, each patch taken from
/// the polyMesh's labelling of one fine face on it.
fn piece_faces_3d(
    m: &crate::mesh::hex::HexMesh,
    pm: &super::polymesh::PolyMesh,
    pieces: &[Piece3],
    piece_corners: &[[u32; 8]],
) -> Vec<Vec<[u32; 4]>> {
    use super::polymesh::OUTWARD_FACES;
    // the patch of every boundary fine face
    let first = pm.neighbour.len();
    let mut face_patch: std::collections::HashMap<(u32, u8), usize> =
        std::collections::HashMap::with_capacity(pm.boundary_local.len());
    for (k, &(start, n)) in pm.ranges.iter().enumerate() {
        for f in start..start + n {
            face_patch.insert((pm.owner[f], pm.boundary_local[f - first]), k);
        }
    }
    let mut faces: Vec<Vec<[u32; 4]>> = vec![Vec::new(); pm.patches.len()];
    // OUTWARD_FACES[f] lies on axis FACE_AXIS[f] at its low (0) or high (1) end
    const FACE_SIDE: [(usize, usize); 6] = [(2, 0), (2, 1), (1, 0), (0, 1), (1, 1), (0, 0)];
    for (p, c) in pieces.iter().zip(piece_corners) {
        let g = &m.grids[p.grid];
        let [a, b, _] = g.dims;
        for (f, &(axis, end)) in FACE_SIDE.iter().enumerate() {
            // one fine cell on this piece face
            let mut idx = [p.r[0][0], p.r[1][0], p.r[2][0]];
            idx[axis] = if end == 1 {
                p.r[axis][1] - 1
            } else {
                p.r[axis][0]
            };
            let cell = g.first_cell as u32 + (idx[2] * b + idx[1]) * a + idx[0];
            if let Some(&k) = face_patch.get(&(cell, f as u8)) {
                faces[k].push(OUTWARD_FACES[f].map(|j| c[j]));
            }
        }
    }
    faces
}
