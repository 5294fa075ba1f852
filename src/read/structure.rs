//! The block structure of a mesh read from a file, so that `blk view`
//! draws it as a script's mesh is drawn.
//!
//! 2D: a quad mesh's blocks are found from its irregular nodes — interior
//! nodes with other than 4 quads, boundary nodes with other than 2, and
//! boundary nodes where the boundary's name changes. From each, grid lines
//! are followed straight (across regular nodes) until they meet the
//! boundary or another irregular node; these lines and the boundary cut
//! the quads into regions, and each region is a structured grid: a
//! sub-block. A region that is not a rectangle of quads (an annulus, or a
//! side that would start and end at one block vertex) gets more lines from
//! one of its nodes until every region is one. The result is a
//! [`Blocking`] and a [`Mesh`] whose block vertices are the grid corners,
//! singular where the valence is not 4.
//!
//! 3D: a hex mesh's boundary faces (named by the file's boundary quads
//! where it has them), its boundary edges where the boundary bends by the
//! grid (1 or 3 hexes around the edge instead of 2) or changes its name,
//! and its singular edges (interior edges with other than 4 hexes, boundary
//! edges with more than 3).

use super::{bad, FileMesh, ReadError};
use crate::blocking::{BlockVertex, Blocking, Curve, CurveId, SubBlock, VertexId};
use crate::fast_hash::FastMap;
use crate::mesh::{BoundaryEdge, Mesh, SubBlockGrid};
use glam::{DVec2, DVec3};
use std::collections::{BTreeMap, BTreeSet, HashMap};

/// A 2D quad mesh with its found blocks: what [`crate::write::MeshView::quads`] takes.
#[derive(Debug, Clone)]
pub struct Blocks2d {
    pub mesh: Mesh,
    pub blocking: Blocking,
    pub positions: Vec<DVec2>,
    /// Which two coordinates the plane of the mesh is drawn in (`x, y`).
    pub axes: &'static str,
    /// The cells were clockwise and were turned.
    pub turned: bool,
}

/// The sides of the quads, each once: an id per (smaller, larger) node
/// pair, the quads on each (with their side index) and each quad's four.
struct Sides {
    id: FastMap<(u32, u32), u32>,
    cells: Vec<([(u32, u8); 2], u8)>,
    of_cell: Vec<[u32; 4]>,
}

impl Sides {
    fn new(cells: &[[u32; 4]]) -> Result<Sides, ReadError> {
        let mut sides = Sides {
            id: FastMap::default(),
            cells: Vec::with_capacity(cells.len() * 2 + 4),
            of_cell: Vec::with_capacity(cells.len()),
        };
        sides.id.reserve(cells.len() * 2 + 4);
        for (ci, c) in cells.iter().enumerate() {
            let mut mine = [0u32; 4];
            for (s, slot) in mine.iter_mut().enumerate() {
                let next = sides.cells.len() as u32;
                let e = *sides.id.entry(key(c[s], c[(s + 1) % 4])).or_insert(next);
                if e == next {
                    sides.cells.push(([(0, 0); 2], 0));
                }
                let on = &mut sides.cells[e as usize];
                if on.1 >= 2 {
                    return bad("an edge is shared by more than two quads: not a 2D mesh");
                }
                on.0[on.1 as usize] = (ci as u32, s as u8);
                on.1 += 1;
                *slot = e;
            }
            sides.of_cell.push(mine);
        }
        Ok(sides)
    }
    fn get(&self, a: u32, b: u32) -> Option<u32> {
        self.id.get(&key(a, b)).copied()
    }
    fn is_boundary(&self, e: u32) -> bool {
        self.cells[e as usize].1 == 1
    }
}

/// The cut sides, by side id.
struct Cut {
    is: Vec<bool>,
    count: usize,
}

impl Cut {
    /// Cuts the side from a to b; false if it was cut (or is no side).
    fn insert(&mut self, sides: &Sides, a: u32, b: u32) -> bool {
        match sides.get(a, b) {
            Some(e) if !self.is[e as usize] => {
                self.is[e as usize] = true;
                self.count += 1;
                true
            }
            _ => false,
        }
    }
}

fn key(a: u32, b: u32) -> (u32, u32) {
    (a.min(b), a.max(b))
}

/// Finds the blocks of a planar quad mesh.
pub fn blocks_2d(file: &FileMesh) -> Result<Blocks2d, ReadError> {
    // the plane: the two coordinates that vary
    let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
    for c in &file.quads {
        for &n in c {
            let p = file.points[n as usize];
            lo = lo.min(p);
            hi = hi.max(p);
        }
    }
    let ext = hi - lo;
    let flat = 1e-9 * ext.max_element().max(1e-300);
    let (axes, pick): (&'static str, fn(DVec3) -> DVec2) = if ext.z <= flat {
        ("x, y", |p| DVec2::new(p.x, p.y))
    } else if ext.y <= flat {
        ("x, z", |p| DVec2::new(p.x, p.z))
    } else if ext.x <= flat {
        ("y, z", |p| DVec2::new(p.y, p.z))
    } else {
        return bad(
            "the quads do not lie in a plane: blk view draws planar quad meshes and hex meshes",
        );
    };
    // the nodes the quads use, in file order
    let mut new_id = vec![u32::MAX; file.points.len()];
    let mut nodes = Vec::new();
    for c in &file.quads {
        for &n in c {
            if new_id[n as usize] == u32::MAX {
                new_id[n as usize] = nodes.len() as u32;
                nodes.push(pick(file.points[n as usize]));
            }
        }
    }
    let mut cells: Vec<[u32; 4]> = file
        .quads
        .iter()
        .map(|c| c.map(|n| new_id[n as usize]))
        .collect();
    let area = |c: &[u32; 4]| -> f64 {
        (0..4)
            .map(|k| nodes[c[k] as usize].perp_dot(nodes[c[(k + 1) % 4] as usize]))
            .sum::<f64>()
    };
    let turned = cells.iter().map(area).sum::<f64>() < 0.0;
    if turned {
        for c in &mut cells {
            c.reverse();
        }
    }
    if cells
        .iter()
        .any(|c| (0..4).any(|i| (i + 1..4).any(|j| c[i] == c[j])))
    {
        return bad("a quad uses one point twice");
    }
    let sides = Sides::new(&cells)?;
    // the boundary's names (from the file's lines)
    let mut line_name: HashMap<(u32, u32), &str> = HashMap::new();
    for (l, name) in file.lines.iter().zip(&file.line_names) {
        if let Some(name) = name {
            let (a, b) = (new_id[l[0] as usize], new_id[l[1] as usize]);
            if a != u32::MAX && b != u32::MAX {
                line_name.insert(key(a, b), name);
            }
        }
    }
    let topo = Topology::new(&cells, nodes.len(), &sides);
    let mut sources: BTreeSet<u32> = BTreeSet::new();
    for n in 0..nodes.len() as u32 {
        let val = topo.valence(n);
        let boundary = topo.boundary[n as usize];
        if (boundary && val != 2) || (!boundary && val != 4) {
            sources.insert(n);
        }
    }
    // boundary nodes where the name changes
    if !line_name.is_empty() {
        let mut boundary_names: BTreeMap<u32, BTreeSet<&str>> = BTreeMap::new();
        for (k, &e) in &sides.id {
            if sides.is_boundary(e) {
                let name = line_name.get(k).copied().unwrap_or("");
                boundary_names.entry(k.0).or_default().insert(name);
                boundary_names.entry(k.1).or_default().insert(name);
            }
        }
        sources.extend(
            boundary_names
                .iter()
                .filter(|(_, s)| s.len() > 1)
                .map(|(n, _)| *n),
        );
    }
    let is: Vec<bool> = sides.cells.iter().map(|c| c.1 == 1).collect();
    let count = is.iter().filter(|&&b| b).count();
    let mut cut = Cut { is, count };
    for &s in &sources {
        topo.trace_from(s, &sides, &mut cut);
    }
    for _round in 0..256 {
        match regions(&cells, &sides, &cut) {
            Ok(grids) => {
                return Ok(assemble(
                    nodes, &cells, grids, &sides, &line_name, axes, turned,
                ));
            }
            Err(candidates) => {
                // more grid lines from a node of the region that is not a
                // grid (or from a side's middle): the first that cuts more
                let before = cut.count;
                for n in candidates {
                    topo.trace_from(n, &sides, &mut cut);
                    if cut.count > before {
                        break;
                    }
                }
                if cut.count == before {
                    break;
                }
            }
        }
    }
    bad("the quads could not be split into structured blocks")
}

/// Which quads are around each node (for walking grid lines).
struct Topology<'a> {
    cells: &'a [[u32; 4]],
    /// CSR: the cells at node n are `at[start[n]..start[n + 1]]`.
    start: Vec<usize>,
    at: Vec<u32>,
    boundary: Vec<bool>,
}

impl<'a> Topology<'a> {
    fn new(cells: &'a [[u32; 4]], nodes: usize, sides: &Sides) -> Self {
        let mut count = vec![0usize; nodes + 1];
        for c in cells {
            for &n in c {
                count[n as usize + 1] += 1;
            }
        }
        for i in 0..nodes {
            count[i + 1] += count[i];
        }
        let start = count.clone();
        let mut fill = count;
        let mut at = vec![0u32; start[nodes]];
        for (ci, c) in cells.iter().enumerate() {
            for &n in c {
                at[fill[n as usize]] = ci as u32;
                fill[n as usize] += 1;
            }
        }
        let mut boundary = vec![false; nodes];
        for (c, ids) in cells.iter().zip(&sides.of_cell) {
            for s in 0..4 {
                if sides.is_boundary(ids[s]) {
                    boundary[c[s] as usize] = true;
                    boundary[c[(s + 1) % 4] as usize] = true;
                }
            }
        }
        Topology {
            cells,
            start,
            at,
            boundary,
        }
    }
    fn valence(&self, n: u32) -> usize {
        self.start[n as usize + 1] - self.start[n as usize]
    }
    /// The nodes joined to n by a cell side, each once.
    fn neighbours(&self, n: u32) -> Vec<u32> {
        let mut out = vec![];
        for &c in &self.at[self.start[n as usize]..self.start[n as usize + 1]] {
            let q = self.cells[c as usize];
            let k = q.iter().position(|&x| x == n).unwrap_or(0);
            for m in [q[(k + 1) % 4], q[(k + 3) % 4]] {
                if !out.contains(&m) {
                    out.push(m);
                }
            }
        }
        out
    }
    /// The grid line through regular interior node t coming from s: the
    /// neighbour of t that shares no quad with the side s–t.
    fn straight_on(&self, s: u32, t: u32) -> Option<u32> {
        let mut beside = vec![s];
        for &c in &self.at[self.start[t as usize]..self.start[t as usize + 1]] {
            let q = self.cells[c as usize];
            let k = q.iter().position(|&x| x == t)?;
            let (next, prev) = (q[(k + 1) % 4], q[(k + 3) % 4]);
            if next == s {
                beside.push(prev);
            } else if prev == s {
                beside.push(next);
            }
        }
        let rest: Vec<u32> = self
            .neighbours(t)
            .into_iter()
            .filter(|m| !beside.contains(m))
            .collect();
        (rest.len() == 1).then(|| rest[0])
    }
    /// Cuts along every grid line leaving node s into the interior.
    fn trace_from(&self, s: u32, sides: &Sides, cut: &mut Cut) {
        for first in self.neighbours(s) {
            let (mut a, mut b) = (s, first);
            let mut steps = 0usize;
            while cut.insert(sides, a, b) {
                steps += 1;
                let regular = !self.boundary[b as usize] && self.valence(b) == 4;
                if !regular || steps > self.cells.len() * 4 {
                    break;
                }
                match self.straight_on(a, b) {
                    Some(c) => (a, b) = (b, c),
                    None => break,
                }
            }
        }
    }
}

/// A region of quads as a grid: dims and nodes (i fastest).
struct Grid {
    dims: [u32; 2],
    nodes: Vec<u32>,
}

/// Splits the quads into regions at the cut sides; each must be a grid.
/// Err(nodes): a region that is not, and the nodes to cut it further from.
fn regions(cells: &[[u32; 4]], sides: &Sides, cut: &Cut) -> Result<Vec<Grid>, Vec<u32>> {
    let across = |c: u32, s: usize| -> Option<u32> {
        let e = sides.of_cell[c as usize][s];
        if cut.is[e as usize] {
            return None;
        }
        let on = &sides.cells[e as usize];
        (0..on.1 as usize).map(|i| on.0[i].0).find(|&o| o != c)
    };
    let mut region = vec![u32::MAX; cells.len()];
    let mut grids = Vec::new();
    for seed in 0..cells.len() as u32 {
        if region[seed as usize] != u32::MAX {
            continue;
        }
        let id = grids.len() as u32;
        let mut members = vec![seed];
        region[seed as usize] = id;
        let mut i = 0;
        while i < members.len() {
            let c = members[i];
            i += 1;
            for s in 0..4 {
                if let Some(o) = across(c, s) {
                    if region[o as usize] == u32::MAX {
                        region[o as usize] = id;
                        members.push(o);
                    }
                }
            }
        }
        let Some(grid) = grid_of(cells, &members, &across) else {
            return Err(members.iter().flat_map(|&c| cells[c as usize]).collect());
        };
        grids.push(grid);
    }
    // a side of a grid from a vertex back to itself, or two sides between
    // the same two vertices, cannot be one blocking edge: cut at its middle
    let mut sides: HashMap<(u32, u32), Vec<u32>> = HashMap::new();
    for g in &grids {
        for path in grid_sides(g) {
            let (a, b) = (path[0], path[path.len() - 1]);
            let mid = path[path.len() / 2];
            if a == b {
                return Err(vec![mid]);
            }
            let mut canonical = path.clone();
            if a > b {
                canonical.reverse();
            }
            match sides.get(&key(a, b)) {
                Some(other) if *other != canonical => return Err(vec![mid]),
                Some(_) => {}
                None => {
                    sides.insert(key(a, b), canonical);
                }
            }
        }
    }
    Ok(grids)
}

/// The four sides of a grid as node paths (corner k → corner k+1,
/// counter-clockwise).
fn grid_sides(g: &Grid) -> [Vec<u32>; 4] {
    let [a, b] = g.dims;
    let n = |i: u32, j: u32| g.nodes[(j * (a + 1) + i) as usize];
    [
        (0..=a).map(|i| n(i, 0)).collect(),
        (0..=b).map(|j| n(a, j)).collect(),
        (0..=a).rev().map(|i| n(i, b)).collect(),
        (0..=b).rev().map(|j| n(0, j)).collect(),
    ]
}

/// The grid of a region: from a corner quad (two consecutive sides cut),
/// rows along one cut side, row after row along the other.
fn grid_of(
    cells: &[[u32; 4]],
    members: &[u32],
    across: &dyn Fn(u32, usize) -> Option<u32>,
) -> Option<Grid> {
    let is_cut = |c: u32, s: usize| across(c, s).is_none();
    // (cell, the side index that is its bottom): left = bottom + 3
    let corner = members.iter().find_map(|&c| {
        (0..4)
            .find(|&s| is_cut(c, s) && is_cut(c, (s + 3) % 4))
            .map(|s| (c, s))
    })?;
    // a quad oriented by its bottom side's index: a b c d counter-clockwise
    let oriented = |c: u32, bottom: usize| -> [u32; 4] {
        let q = cells[c as usize];
        [
            q[bottom],
            q[(bottom + 1) % 4],
            q[(bottom + 2) % 4],
            q[(bottom + 3) % 4],
        ]
    };
    // the side index of cell o whose nodes are (from, to) in its order
    let side_of = |o: u32, from: u32, to: u32| -> Option<usize> {
        let q = cells[o as usize];
        (0..4).find(|&s| q[s] == from && q[(s + 1) % 4] == to)
    };
    let mut rows: Vec<Vec<(u32, [u32; 4])>> = vec![];
    let (mut row_start, mut bottom) = (Some(corner.0), corner.1);
    while let Some(c0) = row_start {
        let mut row = vec![];
        let (mut c, mut bot) = (c0, bottom);
        loop {
            let q = oriented(c, bot);
            row.push((c, q));
            if row.len() > members.len() {
                return None;
            }
            // right side b→c: the neighbour has it as c→b, its left side
            match across(c, (bot + 1) % 4) {
                None => break,
                Some(o) => {
                    let left = side_of(o, q[2], q[1])?;
                    bot = (left + 1) % 4;
                    c = o;
                }
            }
        }
        // up: the top side c→d of the row's first quad is the next
        // row's bottom d→c
        let q = row[0].1;
        let start = &row[0];
        row_start = match across(start.0, (bottom + 2) % 4) {
            None => None,
            Some(o) => {
                bottom = side_of(o, q[3], q[2])?;
                Some(o)
            }
        };
        rows.push(row);
        if rows.len() > members.len() {
            return None;
        }
    }
    let a = rows[0].len();
    if rows.iter().any(|r| r.len() != a) || rows.len() * a != members.len() {
        return None;
    }
    let b = rows.len();
    let mut nodes = vec![u32::MAX; (a + 1) * (b + 1)];
    let mut set = |i: usize, j: usize, n: u32| -> bool {
        let slot = &mut nodes[j * (a + 1) + i];
        if *slot == u32::MAX {
            *slot = n;
            true
        } else {
            *slot == n
        }
    };
    let mut seen = Vec::with_capacity(members.len());
    for (j, row) in rows.iter().enumerate() {
        for (i, (c, q)) in row.iter().enumerate() {
            let ok = set(i, j, q[0])
                && set(i + 1, j, q[1])
                && set(i + 1, j + 1, q[2])
                && set(i, j + 1, q[3]);
            if !ok {
                return None;
            }
            seen.push(*c);
        }
    }
    // each quad once, and a grid's nodes distinct (a strip closed on
    // itself is not a grid)
    let all_distinct = |mut v: Vec<u32>| {
        v.sort_unstable();
        v.windows(2).all(|w| w[0] != w[1])
    };
    if !all_distinct(seen) || !all_distinct(nodes.clone()) {
        return None;
    }
    Some(Grid {
        dims: [a as u32, b as u32],
        nodes,
    })
}

/// The mesh and blocking from the grids: block vertices (the grid corners)
/// are nodes 0.., then every other node in file order.
fn assemble(
    nodes: Vec<DVec2>,
    cells: &[[u32; 4]],
    grids: Vec<Grid>,
    sides: &Sides,
    line_name: &HashMap<(u32, u32), &str>,
    axes: &'static str,
    turned: bool,
) -> Blocks2d {
    let corners: BTreeSet<u32> = grids
        .iter()
        .flat_map(|g| {
            let [a, b] = g.dims;
            let w = a + 1;
            [0, a, b * w, b * w + a].map(|k| g.nodes[k as usize])
        })
        .collect();
    let mut renumber = vec![u32::MAX; nodes.len()];
    let mut order: Vec<u32> = corners.iter().copied().collect();
    for &v in &order {
        renumber[v as usize] = 0;
    }
    order.extend((0..nodes.len() as u32).filter(|&n| renumber[n as usize] == u32::MAX));
    for (new, &old) in order.iter().enumerate() {
        renumber[old as usize] = new as u32;
    }
    let vertex = |n: u32| VertexId(renumber[n as usize]);
    let mut mesh_cells = Vec::with_capacity(cells.len());
    let mut sub_grids = Vec::with_capacity(grids.len());
    let mut sub_blocks = Vec::with_capacity(grids.len());
    for (k, g) in grids.iter().enumerate() {
        let [a, b] = g.dims;
        let w = a + 1;
        let corner_ids = [0, a, b * w + a, b * w].map(|i| vertex(g.nodes[i as usize]));
        let name = format!("s{k}");
        sub_grids.push(SubBlockGrid {
            name: name.clone(),
            dims: g.dims,
            corners: corner_ids,
            nodes: g.nodes.iter().map(|&n| renumber[n as usize]).collect(),
            first_cell: mesh_cells.len(),
        });
        for j in 0..b {
            for i in 0..a {
                let n = |i: u32, j: u32| renumber[g.nodes[(j * w + i) as usize] as usize];
                mesh_cells.push([n(i, j), n(i + 1, j), n(i + 1, j + 1), n(i, j + 1)]);
            }
        }
        sub_blocks.push(SubBlock {
            name,
            corners: corner_ids,
            dims: g.dims,
        });
    }
    let positions: Vec<DVec2> = corners.iter().map(|&n| nodes[n as usize]).collect();
    let new_nodes: Vec<DVec2> = order.iter().map(|&o| nodes[o as usize]).collect();
    // the boundary runs: grid sides along the boundary, once each
    let mut runs: BTreeMap<(u32, u32), Vec<u32>> = BTreeMap::new();
    for g in &grids {
        for path in grid_sides(g) {
            let on_boundary = path
                .windows(2)
                .all(|p| sides.get(p[0], p[1]).is_some_and(|e| sides.is_boundary(e)));
            if on_boundary {
                let (a, b) = (path[0], path[path.len() - 1]);
                runs.entry(key(renumber[a as usize], renumber[b as usize]))
                    .or_insert(path);
            }
        }
    }
    let mut vertices: Vec<BlockVertex> = (0..corners.len())
        .map(|i| BlockVertex {
            name: format!("v{i}"),
            on_curves: vec![],
        })
        .collect();
    let mut curves = vec![];
    let mut boundary = vec![];
    for path in runs.values() {
        let names: BTreeSet<&str> = path
            .windows(2)
            .map(|p| line_name.get(&key(p[0], p[1])).copied().unwrap_or(""))
            .collect();
        let name = names
            .iter()
            .next()
            .copied()
            .filter(|n| names.len() == 1 && !n.is_empty());
        let id = CurveId(curves.len() as u32);
        let (a, b) = (
            renumber[path[0] as usize],
            renumber[path[path.len() - 1] as usize],
        );
        vertices[a as usize].on_curves.push((id, 0));
        vertices[b as usize]
            .on_curves
            .push((id, (path.len() - 1) as u32));
        curves.push(Curve {
            name: name.unwrap_or("boundary").to_string(),
            nodes: path.iter().map(|&n| nodes[n as usize]).collect(),
            interior: false,
            named: name.is_some(),
        });
        boundary.push(BoundaryEdge {
            name: name.unwrap_or("boundary").to_string(),
            named: name.is_some(),
            nodes: path.iter().map(|&n| renumber[n as usize]).collect(),
        });
    }
    let blocking = Blocking {
        vertices,
        sub_blocks,
        curves,
    };
    let valence = blocking.valences();
    let mesh = Mesh {
        nodes: new_nodes,
        cells: mesh_cells,
        grids: sub_grids,
        block_vertex_count: positions.len(),
        valence,
        boundary,
    };
    Blocks2d {
        mesh,
        blocking,
        positions,
        axes,
        turned,
    }
}

/// A hex mesh's boundary as the 3D view draws it.
pub fn boundary_3d(file: &FileMesh) -> Result<crate::eval::Boundary3d, ReadError> {
    use crate::blocking::hex::{HEX_EDGES, HEX_FACES};
    let sorted = |f: [u32; 4]| {
        let mut s = f;
        s.sort_unstable();
        s
    };
    let mut faces: HashMap<[u32; 4], ([u32; 4], u8)> = HashMap::with_capacity(file.hexes.len() * 3);
    for h in &file.hexes {
        for (local, ..) in HEX_FACES {
            let f = local.map(|k| h[k]);
            let e = faces.entry(sorted(f)).or_insert((f, 0));
            e.1 = e.1.saturating_add(1);
        }
    }
    if faces.values().any(|f| f.1 > 2) {
        return bad("a face is shared by more than two hexes");
    }
    let mut names: HashMap<[u32; 4], &str> = HashMap::new();
    for (q, n) in file.quads.iter().zip(&file.quad_names) {
        if let Some(n) = n {
            names.insert(sorted(*q), n);
        }
    }
    // boundary faces in hex order (deterministic), grouped by name
    let mut by_name: BTreeMap<&str, Vec<[u32; 4]>> = BTreeMap::new();
    for h in &file.hexes {
        let centre = h.iter().map(|&n| file.points[n as usize]).sum::<DVec3>() / 8.0;
        for (local, ..) in HEX_FACES {
            let mut f = local.map(|k| h[k]);
            let s = sorted(f);
            if faces[&s].1 == 1 {
                // outward, as the 3D view's lighting needs
                let p = f.map(|n| file.points[n as usize]);
                let normal = (p[2] - p[0]).cross(p[3] - p[1]);
                let mid = (p[0] + p[1] + p[2] + p[3]) / 4.0;
                if normal.dot(mid - centre) < 0.0 {
                    f.reverse();
                }
                let name = names.get(&s).copied().unwrap_or("boundary");
                by_name.entry(name).or_default().push(f);
            }
        }
    }
    let mut out = crate::eval::Boundary3d::default();
    let mut index: HashMap<u32, u32> = HashMap::new();
    let mut id = |n: u32, out: &mut crate::eval::Boundary3d| -> u32 {
        *index.entry(n).or_insert_with(|| {
            let p = file.points[n as usize];
            out.positions.extend([p.x as f32, p.y as f32, p.z as f32]);
            (out.positions.len() / 3 - 1) as u32
        })
    };
    // hexes around each edge; the boundary faces' names at each boundary edge
    let mut around: HashMap<(u32, u32), u32> = HashMap::with_capacity(file.hexes.len() * 3);
    for h in &file.hexes {
        for (a, b) in HEX_EDGES {
            *around.entry(key(h[a], h[b])).or_default() += 1;
        }
    }
    let mut edge_faces: HashMap<(u32, u32), Vec<&str>> = HashMap::new();
    for (name, list) in &by_name {
        let mut quads = Vec::with_capacity(list.len() * 4);
        for f in list {
            for k in 0..4 {
                quads.push(id(f[k], &mut out));
                edge_faces
                    .entry(key(f[k], f[(k + 1) % 4]))
                    .or_default()
                    .push(name);
            }
        }
        out.patches.push((name.to_string(), "patch", quads));
    }
    let mut edges: Vec<((u32, u32), bool)> = around
        .iter()
        .filter_map(|(k, &n)| {
            let on = edge_faces.get(k);
            let singular = match on {
                None => n != 4,
                Some(_) => n > 3,
            };
            let feature =
                on.is_some_and(|names| n != 2 || names.iter().collect::<BTreeSet<_>>().len() > 1);
            (singular || feature).then_some((*k, singular))
        })
        .collect();
    edges.sort_unstable();
    for ((a, b), singular) in edges {
        let run = vec![id(a, &mut out), id(b, &mut out)];
        if singular {
            out.singular.push(run);
        } else {
            out.edges.push(run);
        }
    }
    Ok(out)
}
