//! The fine hex mesh of a hex blocking.
//!
//! Node numbering is topological and deterministic: block vertices first,
//! then the interior nodes of each blocking edge (edge-key order), of each
//! blocking face (face-key order, in the face's canonical frame: origin at
//! its smallest vertex, first axis towards the smaller of its two
//! neighbours), then each hex's interior nodes (k, j, i order). Shared edges
//! and faces are meshed once, so the mesh is conformal by construction.
//! Edges along a boundary curve take the curve's nodes, other edges are
//! straight and uniform; faces are Coons patches of their four edges (the
//! 2D fill, arc-length parameters) and hex interiors trilinearly blended
//! transfinite interpolation of their six faces.

use super::lines::{curve_span, edge_lines, CurveIds, Frame, Lines, OnCurve};
use crate::blocking::hex::HEX_FACES;
use crate::blocking::hex::{face_key, FaceKey, Hex, HexBlocking, HexTopologyError};
use crate::blocking::VertexId;
use glam::DVec3;
use std::collections::BTreeMap;
use std::collections::HashMap;

/// A labelled boundary face of a hex mesh: cell, local face (index into
/// [`OUTWARD_FACES`]) and a tag (index into
/// `HexMesh::face_tag_names`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FaceTag {
    pub cell: u32,
    pub face: u8,
    pub tag: u32,
}

/// Local faces of a VTK-ordered hex, each ordered so that its normal (right
/// hand) points out of the cell: z−, z+, then the four sides over the
/// bottom edges 0→1, 1→2, 2→3, 3→0 (a 2D quad's side k is face 2 + k).
pub const OUTWARD_FACES: [[usize; 4]; 6] = [
    [0, 3, 2, 1],
    [4, 5, 6, 7],
    [0, 1, 5, 4],
    [1, 2, 6, 5],
    [2, 3, 7, 6],
    [3, 0, 4, 7],
];

#[derive(Debug, Clone, PartialEq, Default)]
pub struct HexMesh {
    pub nodes: Vec<DVec3>,
    /// VTK hex order.
    pub cells: Vec<[u32; 8]>,
    /// Sub-block (hex of the blocking, or extruded quad sub-block) of each cell.
    pub cell_block: Vec<u32>,
    pub block_names: Vec<String>,
    /// Nodes 0..block_vertex_count are the block vertices.
    pub block_vertex_count: usize,
    /// Whether each node lies on the outer boundary.
    pub boundary: Vec<bool>,
    /// The structured grid of each sub-block.
    pub grids: Vec<HexGrid>,
    /// Boundary faces with a name (the rest go to the default patch).
    pub face_tags: Vec<FaceTag>,
    /// The name of each face tag; `None` = the default patch.
    pub face_tag_names: Vec<Option<String>>,
    /// Sub-block faces projected onto surfaces: (grid, face index into
    /// `HEX_FACES`, index into `surfaces`), so that a blockMeshDict can ask
    /// blockMesh for the same projection.
    pub projected_sides: Vec<(u32, u8, u32)>,
    pub surfaces: Vec<crate::surface::Surface>,
}

/// Node ids of one sub-block, (k, j, i) order with i fastest; its cells are
/// `first_cell..first_cell + a·b·c` in the same order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct HexGrid {
    pub name: String,
    pub dims: [u32; 3],
    pub nodes: Vec<u32>,
    pub first_cell: usize,
    /// Sides known to lie on the mesh's outer boundary (no other grid
    /// shares a face there), in `HEX_FACES` order: u = 0, u = c, t = 0,
    /// t = b, s = 0, s = a. `false` means "may be shared": face matching
    /// (quality, polyMesh) then looks at it; the fill sets them, so that
    /// millions of boundary faces skip the matching.
    pub outer: [bool; 6],
}

impl HexGrid {
    /// Whether the side of local axis `axis` (0 = s, 1 = t, 2 = u) at its
    /// high (`true`) or low end is known to be outer boundary.
    pub fn outer_side(&self, axis: usize, high: bool) -> bool {
        self.outer[2 * (2 - axis) + usize::from(high)]
    }

    pub fn node(&self, i: u32, j: u32, k: u32) -> u32 {
        let [a, b, _] = self.dims;
        self.nodes[((k * (b + 1) + j) * (a + 1) + i) as usize]
    }

    /// The index in the mesh of the grid's cell (i, j, k).
    pub fn cell_at(&self, i: usize, j: usize, k: usize) -> usize {
        let [a, b, _] = self.dims.map(|d| d as usize);
        self.first_cell + (k * b + j) * a + i
    }

    /// Every cell of the grid as ([i, j, k], its index in the mesh), in
    /// cell order.
    pub fn cells(&self) -> impl Iterator<Item = ([usize; 3], usize)> + '_ {
        let [a, b, c] = self.dims.map(|d| d as usize);
        (0..c).flat_map(move |k| {
            (0..b).flat_map(move |j| (0..a).map(move |i| ([i, j, k], self.cell_at(i, j, k))))
        })
    }
}

impl HexMesh {
    pub fn mean_edge_length(&self) -> f64 {
        let mut sum = 0.0;
        for c in &self.cells {
            for &(a, b) in &crate::blocking::hex::HEX_EDGES {
                sum += (self.nodes[c[a] as usize] - self.nodes[c[b] as usize]).length();
            }
        }
        sum / (12 * self.cells.len()).max(1) as f64
    }
}

/// A face grid in its canonical frame: (p+1) × (q+1), row-major in i.
struct FaceGrid {
    corners: [VertexId; 4],
    p: u32,
    pos: Vec<DVec3>,
    ids: Vec<u32>,
}

/// The grid of every blocking face, by face key.
type FaceGrids = BTreeMap<FaceKey, FaceGrid>;

/// Canonical cyclic order of a face: smallest vertex first, then its
/// smaller neighbour.
fn canonical(c: [VertexId; 4]) -> ([VertexId; 4], usize, bool) {
    let r = (0..4).min_by_key(|&i| c[i]).unwrap_or(0);
    let fwd = c[(r + 1) % 4] < c[(r + 3) % 4];
    let out = if fwd {
        [c[r], c[(r + 1) % 4], c[(r + 2) % 4], c[(r + 3) % 4]]
    } else {
        [c[r], c[(r + 3) % 4], c[(r + 2) % 4], c[(r + 1) % 4]]
    };
    (out, r, fwd)
}

/// Maps local face grid index (i, j) (dims m × n, corner 0 at (0,0),
/// corner 1 at (m,0), corner 3 at (0,n)) to canonical (I, J).
fn local_to_canonical(r: usize, fwd: bool, m: u32, n: u32) -> impl Fn(u32, u32) -> (u32, u32) {
    let lpos = [
        (0i64, 0i64),
        (m as i64, 0),
        (m as i64, n as i64),
        (0, n as i64),
    ];
    let o = lpos[r];
    let (c1, c3) = if fwd {
        (lpos[(r + 1) % 4], lpos[(r + 3) % 4])
    } else {
        (lpos[(r + 3) % 4], lpos[(r + 1) % 4])
    };
    let unit = |p: (i64, i64)| ((p.0 - o.0).signum(), (p.1 - o.1).signum());
    let (ei, ej) = (unit(c1), unit(c3));
    move |i, j| {
        let (x, y) = (i as i64 - o.0, j as i64 - o.1);
        ((x * ei.0 + y * ei.1) as u32, (x * ej.0 + y * ej.1) as u32)
    }
}

/// Canonical dims (p, q) of a face with local dims (m, n).
fn canonical_dims(r: usize, fwd: bool, m: u32, n: u32) -> (u32, u32) {
    let along_first = r.is_multiple_of(2) == fwd;
    if along_first {
        (m, n)
    } else {
        (n, m)
    }
}

/// Boundary faces of a blocking projected onto surfaces (`face H[k] =
/// project(S)`): face key → index into `surfaces`.
#[derive(Debug, Clone, Default)]
pub struct ProjectedFaces {
    pub faces: BTreeMap<FaceKey, usize>,
    pub surfaces: Vec<crate::surface::Surface>,
}

impl ProjectedFaces {
    /// Projects face `key` onto `surface`.
    pub fn add(&mut self, key: FaceKey, surface: &crate::surface::Surface) {
        let i = match self.surfaces.iter().position(|s| s == surface) {
            Some(i) => i,
            None => {
                self.surfaces.push(surface.clone());
                self.surfaces.len() - 1
            }
        };
        self.faces.insert(key, i);
    }

    fn surface(&self, key: &FaceKey) -> Option<&crate::surface::Surface> {
        self.faces.get(key).map(|&i| &self.surfaces[i])
    }
}

/// Fills every hex of `blocking` placed at `positions`.
pub fn fill(blocking: &HexBlocking, positions: &[DVec3]) -> Result<HexMesh, HexTopologyError> {
    fill_projected(blocking, positions, &ProjectedFaces::default())
}

/// As [`fill`], with boundary faces projected onto surfaces: their block
/// vertices off the boundary curves, the straight blocking edges on them
/// and their interior nodes go to the nearest surface point before the hex
/// interiors are interpolated from the faces, so the volume follows.
pub fn fill_projected(
    blocking: &HexBlocking,
    positions: &[DVec3],
    projected: &ProjectedFaces,
) -> Result<HexMesh, HexTopologyError> {
    let elements = blocking.elements();
    if crate::blocking::check_size(elements).is_err() {
        return Err(HexTopologyError::TooLarge {
            elements,
            cap: crate::blocking::max_elements(),
        });
    }
    let edges = blocking.edges()?;
    blocking.check_curve_spans()?;
    blocking.check_faces()?;
    let mut moved: Vec<DVec3>;
    let positions = if projected.faces.is_empty() {
        positions
    } else {
        moved = positions.to_vec();
        for (key, &i) in &projected.faces {
            for &v in key {
                let on_curve = !blocking.vertices[v as usize].on_curves.is_empty();
                if !on_curve {
                    let p = moved[v as usize];
                    moved[v as usize] = projected.surfaces[i].project(p).unwrap_or(p);
                }
            }
        }
        &moved[..]
    };
    let mut nodes: Vec<DVec3> = positions.to_vec();
    // curve nodes are numbered as the edges along them reach them
    let pins = blocking.vertices.iter().enumerate().flat_map(|(v, bv)| {
        bv.on_curves
            .iter()
            .map(move |&(c, i)| (c as usize, i as usize, v as u32))
    });
    let mut curve_ids = CurveIds::new(blocking.curves.iter().map(|c| c.nodes.len()), pins);
    let surfaces = SurfaceGrids::new(blocking, &mut curve_ids, &mut nodes)?;
    let on_curve = |a, b| {
        let Some((c, ia, ib)) = blocking.shared_curve(a, b) else {
            return surfaces.line(blocking, a, b);
        };
        Some(OnCurve {
            curve: c as usize,
            nodes: &blocking.curves[c as usize].nodes[..],
            ia,
            ib,
        })
    };
    let mut lines = edge_lines(&edges, positions, on_curve, &mut curve_ids, &mut nodes);
    project_face_edges(blocking, projected, &mut lines, &mut nodes);
    let (faces, boundary_faces) = face_grids(blocking, &lines, &surfaces, projected, &mut nodes)?;
    let outer_faces: std::collections::BTreeSet<FaceKey> = boundary_faces.iter().copied().collect();
    let mut boundary = vec![false; nodes.len()];
    for key in &boundary_faces {
        for &id in &faces[key].ids {
            boundary[id as usize] = true;
        }
    }
    let mut cells = Vec::with_capacity(blocking.elements() as usize);
    let mut cell_block = Vec::with_capacity(blocking.elements() as usize);
    let mut grids = Vec::with_capacity(blocking.hexes.len());
    let mut projected_sides = Vec::new();
    for (hidx, hex) in blocking.hexes.iter().enumerate() {
        let (sides, mut ids) = hex_frame(hex, &faces);
        let g = Ijk::of(hex.dims);
        tfi_interior(g, &sides, &mut nodes, &mut ids);
        boundary.resize(nodes.len(), false);
        for (f, face) in HEX_FACES.iter().enumerate() {
            let key = face_key(face.0.map(|i| hex.corners[i]));
            if let Some(&i) = projected.faces.get(&key) {
                projected_sides.push((hidx as u32, f as u8, i as u32));
            }
        }
        let first_cell = cells.len();
        push_cells(g, &ids, &mut cells);
        cell_block.resize(cells.len(), hidx as u32);
        let outer =
            HEX_FACES.map(|face| outer_faces.contains(&face_key(face.0.map(|i| hex.corners[i]))));
        grids.push(HexGrid {
            name: hex.name.clone(),
            dims: hex.dims,
            nodes: ids,
            first_cell,
            outer,
        });
    }
    boundary.resize(nodes.len(), false);
    Ok(HexMesh {
        nodes,
        cells,
        cell_block,
        block_names: blocking.hexes.iter().map(|h| h.name.clone()).collect(),
        block_vertex_count: blocking.vertices.len(),
        boundary,
        grids,
        face_tags: Vec::new(),
        face_tag_names: Vec::new(),
        projected_sides,
        surfaces: projected.surfaces.clone(),
    })
}

/// The grid of every blocking face in its canonical frame (face-key
/// order; interior nodes numbered here), and the keys of the boundary
/// faces. A face shared by two hexes must have the same corners and dims
/// seen from both.
fn face_grids(
    blocking: &HexBlocking,
    lines: &Lines<DVec3>,
    surfaces: &SurfaceGrids,
    projected: &ProjectedFaces,
    nodes: &mut Vec<DVec3>,
) -> Result<(FaceGrids, Vec<FaceKey>), HexTopologyError> {
    // corners and dims of face f of hex h, canonical
    let canonical_face = |(h, f): (usize, usize)| {
        let (hex, face) = (&blocking.hexes[h], &HEX_FACES[f]);
        let (c, r, fwd) = canonical(face.0.map(|i| hex.corners[i]));
        let dims = canonical_dims(r, fwd, hex.dims[face.3[0]], hex.dims[face.3[1]]);
        (c, dims)
    };
    let mut faces = FaceGrids::new();
    let mut boundary_faces: Vec<FaceKey> = Vec::new();
    for (key, users) in blocking.faces() {
        let (c, (p, q)) = canonical_face(users[0]);
        if users.len() == 2 && canonical_face(users[1]) != (c, (p, q)) {
            return Err(HexTopologyError::Face { face: key });
        }
        if let Some((pos, ids)) = surfaces.face(blocking, c, p, q) {
            // on an interior surface: its nodes, and never the boundary
            faces.insert(
                key,
                FaceGrid {
                    corners: c,
                    p,
                    pos,
                    ids,
                },
            );
            continue;
        }
        if users.len() != 2 {
            boundary_faces.push(key);
        }
        let frame = Frame::new(lines, c);
        debug_assert_eq!(frame.size(), (p as usize + 1, q as usize + 1));
        let (w, h) = frame.size();
        let mut pos = frame.positions();
        let mut ids = frame.ids();
        let patch = frame.patch();
        let onto = projected.surface(&key).filter(|_| users.len() == 1);
        if let Some(s) = onto {
            project_patch(&mut pos, w, h, s);
        }
        for j in 1..h - 1 {
            for i in 1..w - 1 {
                let x = if onto.is_some() {
                    pos[j * w + i]
                } else {
                    patch.at(i, j)
                };
                pos[j * w + i] = x;
                ids[j * w + i] = nodes.len() as u32;
                nodes.push(x);
            }
        }
        let grid = FaceGrid {
            corners: c,
            p,
            pos,
            ids,
        };
        faces.insert(key, grid);
    }
    Ok((faces, boundary_faces))
}

/// Fills the interior of the w × h grid `pos` (its border set) on
/// `surface`: the middle grid lines of the Coons patch of the border are
/// projected, then each of the (up to) four parts is filled the same way
/// from its own border. Each level halves the patch, so the patch a node
/// is projected from lies within a distance of the surface that falls
/// fourfold per level: nodes keep the patch's spacing on a curved
/// surface, and on a triangulated one (whose nearest point jumps across
/// the planes bisecting two facets, by a fraction of that distance) the
/// jumps shrink to nothing at the finest level.
fn project_patch(pos: &mut [DVec3], w: usize, h: usize, surface: &crate::surface::Surface) {
    let mut todo = vec![(0usize, w - 1, 0usize, h - 1)];
    while let Some((i0, i1, j0, j1)) = todo.pop() {
        if i1 - i0 < 2 && j1 - j0 < 2 {
            continue;
        }
        let bottom: Vec<DVec3> = (i0..=i1).map(|i| pos[j0 * w + i]).collect();
        let top: Vec<DVec3> = (i0..=i1).map(|i| pos[j1 * w + i]).collect();
        let left: Vec<DVec3> = (j0..=j1).map(|j| pos[j * w + i0]).collect();
        let right: Vec<DVec3> = (j0..=j1).map(|j| pos[j * w + i1]).collect();
        let patch = super::coons::Coons::new(&bottom, &top, &left, &right);
        let mut put = |i: usize, j: usize| {
            let x = patch.at(i - i0, j - j0);
            pos[j * w + i] = surface.project(x).unwrap_or(x);
        };
        let im = (i1 - i0 >= 2).then_some((i0 + i1) / 2);
        let jm = (j1 - j0 >= 2).then_some((j0 + j1) / 2);
        if let Some(im) = im {
            for j in j0 + 1..j1 {
                put(im, j);
            }
        }
        if let Some(jm) = jm {
            for i in i0 + 1..i1 {
                if Some(i) != im {
                    put(i, jm);
                }
            }
        }
        let is = im.map_or(vec![(i0, i1)], |m| vec![(i0, m), (m, i1)]);
        let js = jm.map_or(vec![(j0, j1)], |m| vec![(j0, m), (m, j1)]);
        for &(a, b) in &is {
            for &(c, d) in &js {
                todo.push((a, b, c, d));
            }
        }
    }
}

/// Moves the interior nodes of the straight blocking edges of projected
/// faces onto their surfaces (edges along boundary curves are the curves'
/// own nodes, projected where the curve is).
fn project_face_edges(
    blocking: &HexBlocking,
    projected: &ProjectedFaces,
    lines: &mut Lines<DVec3>,
    nodes: &mut [DVec3],
) {
    for (key, &i) in &projected.faces {
        let Some(corners) = face_corners(blocking, key) else {
            continue;
        };
        for k in 0..4 {
            let (a, b) = (corners[k], corners[(k + 1) % 4]);
            lines.project_straight(a, b, nodes, |p| {
                projected.surfaces[i].project(p).unwrap_or(p)
            });
        }
    }
}

/// The corners of the blocking face `key`, cyclic, from the hex that has it.
fn face_corners(blocking: &HexBlocking, key: &FaceKey) -> Option<[VertexId; 4]> {
    blocking.hexes.iter().find_map(|hex| {
        HEX_FACES.iter().find_map(|face| {
            let c = face.0.map(|i| hex.corners[i]);
            (face_key(c) == *key).then_some(c)
        })
    })
}

/// The node ids of every surface (border nodes are their curves' nodes,
/// pinned block vertices are themselves, the rest numbered here, surface by
/// surface in row order), and each surface's interior grid lines as extra
/// curves of `CurveIds` (all ids set), so that blocking edges along them
/// take the surface's nodes.
struct SurfaceGrids {
    ids: Vec<Vec<u32>>,
    /// Nodes of every interior grid line: per surface, rows j = 1..q, then
    /// columns i = 1..p.
    lines: Vec<Vec<DVec3>>,
    /// Index (into `lines`) of each surface's first line.
    first_line: Vec<usize>,
    /// `CurveIds` index of `lines[0]`.
    curve_base: usize,
    /// The surfaces each vertex is pinned to, in surface order: (surface,
    /// i, j). Lookups by vertex keep a network of thousands of shared
    /// faces linear.
    by_vertex: HashMap<u32, Vec<(usize, u32, u32)>>,
}

impl SurfaceGrids {
    fn new(
        blocking: &HexBlocking,
        curve_ids: &mut CurveIds,
        nodes: &mut Vec<DVec3>,
    ) -> Result<SurfaceGrids, HexTopologyError> {
        let curve_base = curve_ids.0.len();
        let mut out = SurfaceGrids {
            ids: Vec::new(),
            lines: Vec::new(),
            first_line: Vec::new(),
            curve_base,
            by_vertex: HashMap::new(),
        };
        for (k, s) in blocking.surfaces.iter().enumerate() {
            for &(v, i, j) in &s.pins {
                out.by_vertex.entry(v.0).or_default().push((k, i, j));
            }
        }
        for s in &blocking.surfaces {
            let (p, q) = (s.p, s.q);
            let w = p as usize + 1;
            let mut ids = vec![u32::MAX; w * (q as usize + 1)];
            for &(v, i, j) in &s.pins {
                ids[j as usize * w + i as usize] = v.0;
            }
            let corner = |i: u32, j: u32| {
                s.pins
                    .iter()
                    .find(|&&(_, a, b)| (a, b) == (i, j))
                    .map(|&(v, _, _)| v)
            };
            // the border: along the host-edge curves between the corners
            for ((i0, j0), (i1, j1)) in [
                ((0, 0), (p, 0)),
                ((0, q), (p, q)),
                ((0, 0), (0, q)),
                ((p, 0), (p, q)),
            ] {
                let (Some(a), Some(b)) = (corner(i0, j0), corner(i1, j1)) else {
                    return Err(HexTopologyError::Surface);
                };
                let Some((c, ia, ib)) = blocking.shared_curve(a, b) else {
                    return Err(HexTopologyError::Surface);
                };
                let n = i1 - i0 + j1 - j0;
                if ia.abs_diff(ib) != n {
                    return Err(HexTopologyError::Surface);
                }
                for k in 0..=n {
                    let at = if ia < ib { ia + k } else { ia - k };
                    let (i, j) = if i1 > i0 { (i0 + k, j0) } else { (i0, j0 + k) };
                    let x = blocking.curves[c as usize].nodes[at as usize];
                    ids[j as usize * w + i as usize] =
                        curve_ids.id(c as usize, at as usize, x, nodes);
                }
            }
            for (k, id) in ids.iter_mut().enumerate() {
                if *id == u32::MAX {
                    *id = nodes.len() as u32;
                    nodes.push(s.nodes[k]);
                }
            }
            out.first_line.push(out.lines.len());
            let grid = |i: u32, j: u32| j as usize * w + i as usize;
            for j in 1..q {
                out.lines
                    .push((0..=p).map(|i| s.nodes[grid(i, j)]).collect());
                curve_ids.0.push((0..=p).map(|i| ids[grid(i, j)]).collect());
            }
            for i in 1..p {
                out.lines
                    .push((0..=q).map(|j| s.nodes[grid(i, j)]).collect());
                curve_ids.0.push((0..=q).map(|j| ids[grid(i, j)]).collect());
            }
            out.ids.push(ids);
        }
        Ok(out)
    }

    /// The grid line blocking edge a–b runs along, if both ends are pinned
    /// to one surface on one interior row or column.
    fn line(&self, blocking: &HexBlocking, a: VertexId, b: VertexId) -> Option<OnCurve<'_, DVec3>> {
        let (on_a, on_b) = (self.by_vertex.get(&a.0)?, self.by_vertex.get(&b.0)?);
        for &(s, ia, ja) in on_a {
            let Some(&(_, ib, jb)) = on_b.iter().find(|e| e.0 == s) else {
                continue;
            };
            let surface = &blocking.surfaces[s];
            let (index, from, to) = if ja == jb && ja > 0 && ja < surface.q {
                (self.first_line[s] + ja as usize - 1, ia, ib)
            } else if ia == ib && ia > 0 && ia < surface.p {
                (
                    self.first_line[s] + (surface.q as usize - 1) + ia as usize - 1,
                    ja,
                    jb,
                )
            } else {
                continue;
            };
            return Some(OnCurve {
                curve: self.curve_base + index,
                nodes: &self.lines[index][..],
                ia: from,
                ib: to,
            });
        }
        None
    }

    /// Positions and ids of a blocking face with canonical corners `c` and
    /// dims p × q, if its corners are pinned to one surface at the corners
    /// of a p × q index rectangle.
    fn face(
        &self,
        blocking: &HexBlocking,
        c: [VertexId; 4],
        p: u32,
        q: u32,
    ) -> Option<(Vec<DVec3>, Vec<u32>)> {
        for &(s, _, _) in self.by_vertex.get(&c[0].0)? {
            let surface = &blocking.surfaces[s];
            let Some(r) = surface.rectangle(c, p, q) else {
                continue;
            };
            let (c0, u, v) = (r.origin, r.di, r.dj);
            let w = surface.p as i64 + 1;
            let mut pos = Vec::with_capacity(((p + 1) * (q + 1)) as usize);
            let mut ids = Vec::with_capacity(pos.capacity());
            for jj in 0..=q as i64 {
                for ii in 0..=p as i64 {
                    let i = c0.0 as i64 + ii * u.0 + jj * v.0;
                    let j = c0.1 as i64 + ii * u.1 + jj * v.1;
                    let k = (j * w + i) as usize;
                    pos.push(surface.nodes[k]);
                    ids.push(self.ids[s][k]);
                }
            }
            return Some((pos, ids));
        }
        None
    }
}

/// Index of node (i, j, k) in a hex's node array ((k, j, i) order, i
/// fastest), and the hex's dims.
#[derive(Clone, Copy)]
struct Ijk {
    dims: [usize; 3],
}

impl Ijk {
    fn of(dims: [u32; 3]) -> Ijk {
        Ijk {
            dims: dims.map(|d| d as usize),
        }
    }

    fn len(self) -> usize {
        let [a, b, c] = self.dims;
        (a + 1) * (b + 1) * (c + 1)
    }

    #[inline]
    fn at(self, i: usize, j: usize, k: usize) -> usize {
        let [a, b, _] = self.dims;
        (k * (b + 1) + j) * (a + 1) + i
    }
}

/// Positions and ids of a hex's nodes on its six faces, copied from the
/// face grids (interior: placeholders, `u32::MAX`).
/// The positions on the six sides of a sub-block grid, each side an array
/// over its two other indices. A node on an edge or corner of the grid is
/// in two or three of them, and every one holds the value written last (as
/// one array of the whole grid would: the fill's values stay the same bytes
/// — shared faces of a network can differ in the last bit). The six sides
/// instead of the whole grid: at 10⁷ hexes a copy of the grid's positions
/// was a third of the peak memory.
struct GridSides {
    dims: [usize; 3],
    /// Sides i = 0, i = a, j = 0, j = b, k = 0, k = c.
    sides: [Vec<DVec3>; 6],
}

impl GridSides {
    fn new(dims: [usize; 3]) -> Self {
        let [a, b, c] = dims;
        let (jk, ik, ij) = ((b + 1) * (c + 1), (a + 1) * (c + 1), (a + 1) * (b + 1));
        GridSides {
            dims,
            sides: [jk, jk, ik, ik, ij, ij].map(|n| vec![DVec3::ZERO; n]),
        }
    }

    /// The sides through node (i, j, k) with the node's index in each.
    fn places(
        dims: [usize; 3],
        i: usize,
        j: usize,
        k: usize,
    ) -> impl Iterator<Item = (usize, usize)> {
        let [a, b, c] = dims;
        let jk = k * (b + 1) + j;
        let ik = k * (a + 1) + i;
        let ij = j * (a + 1) + i;
        [
            (i == 0, 0, jk),
            (i == a, 1, jk),
            (j == 0, 2, ik),
            (j == b, 3, ik),
            (k == 0, 4, ij),
            (k == c, 5, ij),
        ]
        .into_iter()
        .filter(|p| p.0)
        .map(|p| (p.1, p.2))
    }

    fn set(&mut self, [i, j, k]: [usize; 3], x: DVec3) {
        for (side, at) in Self::places(self.dims, i, j, k) {
            self.sides[side][at] = x;
        }
    }

    /// The node (i, j, k) on a side of the grid (the first side through it:
    /// all hold the same value).
    #[inline]
    fn get(&self, i: usize, j: usize, k: usize) -> DVec3 {
        let [a, b, c] = self.dims;
        if i == 0 || i == a {
            self.sides[usize::from(i == a && i != 0)][k * (b + 1) + j]
        } else if j == 0 || j == b {
            self.sides[2 + usize::from(j == b && j != 0)][k * (a + 1) + i]
        } else if k == 0 || k == c {
            self.sides[4 + usize::from(k == c && k != 0)][j * (a + 1) + i]
        } else {
            DVec3::NAN
        }
    }
}

fn hex_frame(hex: &Hex, faces: &FaceGrids) -> (GridSides, Vec<u32>) {
    let g = Ijk::of(hex.dims);
    let mut pos = GridSides::new(g.dims);
    let mut ids = vec![u32::MAX; g.len()];
    for face in HEX_FACES.iter() {
        let local = face.0.map(|i| hex.corners[i]);
        let fg = &faces[&face_key(local)];
        let (m, n) = (hex.dims[face.3[0]], hex.dims[face.3[1]]);
        let (_, r, fwd) = canonical(local);
        debug_assert_eq!(canonical(local).0, fg.corners);
        let map = local_to_canonical(r, fwd, m, n);
        let fw = fg.p as usize + 1;
        let mut ijk = [0usize; 3];
        ijk[face.1] = if face.2 == 0 { 0 } else { g.dims[face.1] };
        for jj in 0..=n {
            for ii in 0..=m {
                let (ci, cj) = map(ii, jj);
                let src = cj as usize * fw + ci as usize;
                ijk[face.3[0]] = ii as usize;
                ijk[face.3[1]] = jj as usize;
                let dst = g.at(ijk[0], ijk[1], ijk[2]);
                pos.set(ijk, fg.pos[src]);
                ids[dst] = fg.ids[src];
            }
        }
    }
    (pos, ids)
}

/// Trilinearly blended transfinite interpolation of the hex's interior
/// nodes from the nodes on its sides, appended to `nodes` in (k, j, i)
/// order with their ids set. The points are independent, so planes of them
/// are computed in parallel straight into their places (the same values
/// and order as one loop: the written bytes do not depend on the threads).
fn tfi_interior(g: Ijk, sides: &GridSides, nodes: &mut Vec<DVec3>, ids: &mut [u32]) {
    use rayon::prelude::*;
    let [ia, ib, ic] = g.dims;
    if ia < 2 || ib < 2 || ic < 2 {
        return;
    }
    let (row, plane) = (ia - 1, (ia - 1) * (ib - 1));
    let base = nodes.len();
    nodes.resize(base + plane * (ic - 1), DVec3::ZERO);
    let interior = &mut nodes[base..];
    let fill = |(kk, out): (usize, &mut [DVec3])| {
        let k = kk + 1;
        for (jj, line) in out.chunks_mut(row).enumerate() {
            for (ii, x) in line.iter_mut().enumerate() {
                *x = tfi_point(g, sides, ii + 1, jj + 1, k);
            }
        }
    };
    // below a few planes' worth the threads cost more than they give
    if interior.len() >= 1 << 15 {
        interior.par_chunks_mut(plane).enumerate().for_each(fill);
    } else {
        interior.chunks_mut(plane).enumerate().for_each(fill);
    }
    let mut id = base as u32;
    for k in 1..ic {
        for j in 1..ib {
            for i in 1..ia {
                ids[g.at(i, j, k)] = id;
                id += 1;
            }
        }
    }
}

/// The transfinite point at interior node (i, j, k): faces − edges +
/// corners, each term summed in a fixed order (the written bytes depend on
/// it).
#[inline]
fn tfi_point(g: Ijk, sides: &GridSides, i: usize, j: usize, k: usize) -> DVec3 {
    let [ia, ib, ic] = g.dims;
    let (s, t, u) = (
        i as f64 / ia as f64,
        j as f64 / ib as f64,
        k as f64 / ic as f64,
    );
    let p = |i, j, k| sides.get(i, j, k);
    let faces_term = (1.0 - s) * p(0, j, k)
        + s * p(ia, j, k)
        + (1.0 - t) * p(i, 0, k)
        + t * p(i, ib, k)
        + (1.0 - u) * p(i, j, 0)
        + u * p(i, j, ic);
    let mut edges_term = DVec3::ZERO;
    for (wj, jj) in [(1.0 - t, 0), (t, ib)] {
        for (wk, kk) in [(1.0 - u, 0), (u, ic)] {
            edges_term += wj * wk * p(i, jj, kk);
        }
    }
    for (wi, ii) in [(1.0 - s, 0), (s, ia)] {
        for (wk, kk) in [(1.0 - u, 0), (u, ic)] {
            edges_term += wi * wk * p(ii, j, kk);
        }
        for (wj, jj) in [(1.0 - t, 0), (t, ib)] {
            edges_term += wi * wj * p(ii, jj, k);
        }
    }
    let mut corners_term = DVec3::ZERO;
    for (wi, ii) in [(1.0 - s, 0), (s, ia)] {
        for (wj, jj) in [(1.0 - t, 0), (t, ib)] {
            for (wk, kk) in [(1.0 - u, 0), (u, ic)] {
                corners_term += wi * wj * wk * p(ii, jj, kk);
            }
        }
    }
    faces_term - edges_term + corners_term
}

/// The hex's cells (VTK order), (k, j, i) order.
fn push_cells(g: Ijk, ids: &[u32], cells: &mut Vec<[u32; 8]>) {
    let [ia, ib, ic] = g.dims;
    let id = |i, j, k| ids[g.at(i, j, k)];
    for k in 0..ic {
        for j in 0..ib {
            for i in 0..ia {
                cells.push([
                    id(i, j, k),
                    id(i + 1, j, k),
                    id(i + 1, j + 1, k),
                    id(i, j + 1, k),
                    id(i, j, k + 1),
                    id(i + 1, j, k + 1),
                    id(i + 1, j + 1, k + 1),
                    id(i, j + 1, k + 1),
                ]);
            }
        }
    }
}

/// Fine node positions along the blocking edge a → b with `n` divisions, as
/// the fill places them (the boundary curve's nodes, else straight uniform).
pub fn edge_points(
    blocking: &HexBlocking,
    positions: &[DVec3],
    a: VertexId,
    b: VertexId,
    n: u32,
) -> Vec<DVec3> {
    if let Some((c, ia, ib)) = blocking.shared_curve(a, b) {
        return curve_span(&blocking.curves[c as usize].nodes, ia, ib);
    }
    let (pa, pb) = (positions[a.0 as usize], positions[b.0 as usize]);
    (0..=n)
        .map(|i| pa.lerp(pb, i as f64 / n.max(1) as f64))
        .collect()
}
