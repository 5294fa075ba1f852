//! Cutting a mesh into `n` parts for a distributed solver: recursive
//! bisection along the structured sub-block grids.
//!
//! The unit that is cut is a box of one sub-block grid (a range of cells
//! along i, j and k). At each level the boxes are ordered by their centre
//! along the longest side of their bounding box, taken in that order until
//! the first half's share of cells is reached, and the one box that
//! straddles the share is cut across its longest index axis, between two
//! layers of cells. Cutting across the longest axis cuts the fewest faces
//! of that box and gives the finest layers, so the parts are balanced to
//! within half a layer of the box that was cut; cutting along grid layers
//! keeps every interface a set of whole grid faces. Everything is integer
//! arithmetic on the grids plus a sort by coordinate with ties broken by
//! position in the list, so the same mesh always gives the same parts.
//!
//! When the grids do not cover the mesh exactly (a cell in no grid, or in
//! two), the boxes are the single cells, and the method is plain recursive
//! coordinate bisection of the cell centres.

use crate::write::view::MeshView;
use glam::DVec3;

/// Why a mesh cannot be cut as asked.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PartitionError {
    /// Zero parts.
    Zero,
    /// More parts than cells.
    TooMany { parts: usize, cells: usize },
    /// A cyclic face and its partner would lie in different parts (blk
    /// writes no `processorCyclic` patches).
    CyclicSplit { patch: String },
    /// The format has no partitioned form.
    Format { format: String },
    /// A polyMesh target that is not `CASE/constant/polyMesh`.
    Layout { path: String },
}

impl std::fmt::Display for PartitionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PartitionError::Zero => write!(f, "a mesh cannot be cut into 0 partitions"),
            PartitionError::TooMany { parts, cells } => write!(
                f,
                "{parts} partitions are more than the mesh's {cells} cells"
            ),
            PartitionError::CyclicSplit { patch } => write!(
                f,
                "the cyclic patch {patch} would be split between partitions (processorCyclic patches are not written)"
            ),
            PartitionError::Format { format } => {
                write!(f, "the {format} format is not written in partitions")
            }
            PartitionError::Layout { path } => write!(
                f,
                "a partitioned polyMesh goes to CASE/constant/polyMesh (the processor directories go into CASE), not {path}"
            ),
        }
    }
}

impl std::error::Error for PartitionError {}

/// The part of every cell.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Partition {
    /// The part (0..parts) of each cell, in cell order.
    pub part_of: Vec<u32>,
    pub parts: usize,
}

impl Partition {
    /// The number of cells in each part.
    pub fn cells_per_part(&self) -> Vec<usize> {
        let mut n = vec![0usize; self.parts];
        for &p in &self.part_of {
            n[p as usize] += 1;
        }
        n
    }

    /// The cells of part `p`, in cell order.
    pub fn cells_of(&self, p: usize) -> impl Iterator<Item = usize> + '_ {
        self.part_of
            .iter()
            .enumerate()
            .filter(move |(_, &q)| q as usize == p)
            .map(|(c, _)| c)
    }
}

/// The internal faces of `pm` whose two cells lie in different parts.
pub fn interface_faces(pm: &super::PolyMesh, partition: &Partition) -> usize {
    let part = &partition.part_of;
    pm.owner
        .iter()
        .zip(&pm.neighbour)
        .filter(|(&o, &n)| part[o as usize] != part[n as usize])
        .count()
}

/// One sub-block grid as the partitioner needs it.
struct Grid<'a> {
    /// Cells along i, j, k (k = 1 in 2D).
    dims: [u32; 3],
    first_cell: usize,
    /// Node ids, i fastest; one layer of nodes in 2D.
    nodes: &'a [u32],
    flat: bool,
}

impl Grid<'_> {
    fn node(&self, i: u32, j: u32, k: u32) -> u32 {
        let [a, b, _] = self.dims.map(|d| d as usize);
        let k = if self.flat { 0 } else { k as usize };
        self.nodes[(k * (b + 1) + j as usize) * (a + 1) + i as usize]
    }
    fn cell(&self, i: u32, j: u32, k: u32) -> usize {
        let [a, b, _] = self.dims.map(|d| d as usize);
        self.first_cell + (k as usize * b + j as usize) * a + i as usize
    }
}

/// What is cut: a box `lo..hi` (cells) of grid `grid`, or one cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Piece {
    Box {
        grid: usize,
        lo: [u32; 3],
        hi: [u32; 3],
    },
    Cell(usize),
}

struct Cutter<'a, 'v> {
    view: &'a MeshView<'v>,
    grids: Vec<Grid<'a>>,
}

impl Cutter<'_, '_> {
    fn cells(&self, p: &Piece) -> usize {
        match *p {
            Piece::Box { lo, hi, .. } => (0..3).map(|a| (hi[a] - lo[a]) as usize).product(),
            Piece::Cell(_) => 1,
        }
    }

    /// The corner points of a piece (a box's 8, or 4 in 2D; a cell's nodes).
    fn corners(&self, p: &Piece) -> Vec<DVec3> {
        match *p {
            Piece::Box { grid, lo, hi } => {
                let g = &self.grids[grid];
                let mut out = Vec::with_capacity(8);
                let ks: &[u32] = if g.flat { &[0] } else { &[lo[2], hi[2]] };
                for &k in ks {
                    for j in [lo[1], hi[1]] {
                        for i in [lo[0], hi[0]] {
                            out.push(self.view.point(g.node(i, j, k) as usize));
                        }
                    }
                }
                out
            }
            Piece::Cell(c) => self
                .view
                .cell(c)
                .iter()
                .map(|&n| self.view.point(n as usize))
                .collect(),
        }
    }

    fn centre(&self, p: &Piece) -> DVec3 {
        let c = self.corners(p);
        c.iter().copied().sum::<DVec3>() / c.len().max(1) as f64
    }

    /// The centre of the side of box `p` at index `at` of index axis `ax`.
    fn side_centre(&self, p: &Piece, ax: usize, at: u32) -> DVec3 {
        let mut side = *p;
        if let Piece::Box { lo, hi, .. } = &mut side {
            lo[ax] = at;
            hi[ax] = at;
        }
        self.centre(&side)
    }

    fn assign(&self, p: &Piece, part: u32, out: &mut [u32]) {
        match *p {
            Piece::Box { grid, lo, hi } => {
                let g = &self.grids[grid];
                for k in lo[2]..hi[2] {
                    for j in lo[1]..hi[1] {
                        for i in lo[0]..hi[0] {
                            out[g.cell(i, j, k)] = part;
                        }
                    }
                }
            }
            Piece::Cell(c) => out[c] = part,
        }
    }

    /// Gives `pieces` to parts `first..first + parts`.
    fn bisect(&self, mut pieces: Vec<Piece>, parts: usize, first: u32, out: &mut [u32]) {
        if parts <= 1 || pieces.is_empty() {
            for p in &pieces {
                self.assign(p, first, out);
            }
            return;
        }
        let n_lo = parts / 2;
        let n_hi = parts - n_lo;
        let total: usize = pieces.iter().map(|p| self.cells(p)).sum();
        // the first half's share, rounded to the nearest cell
        let target = ((total as u128 * n_lo as u128 + parts as u128 / 2) / parts as u128) as usize;
        let axis = self.longest_axis(&pieces);
        let mut keyed: Vec<(f64, usize, Piece)> = pieces
            .drain(..)
            .enumerate()
            .map(|(x, p)| (self.centre(&p)[axis], x, p))
            .collect();
        keyed.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let mut lo_half = Vec::new();
        let mut hi_half = Vec::new();
        let mut acc = 0usize;
        let mut rest = keyed.into_iter().map(|(_, _, p)| p);
        for p in rest.by_ref() {
            let n = self.cells(&p);
            if acc + n <= target {
                acc += n;
                lo_half.push(p);
                if acc == target {
                    break;
                }
                continue;
            }
            // p straddles the share: cut it
            let after = total - acc - n;
            let (a, b) = self.cut(&p, axis, acc, after, target, (n_lo, n_hi));
            lo_half.extend(a);
            hi_half.extend(b);
            break;
        }
        hi_half.extend(rest);
        self.bisect(lo_half, n_lo, first, out);
        self.bisect(hi_half, n_hi, first + n_lo as u32, out);
    }

    /// The longest side (x, y or z) of the bounding box of the pieces.
    fn longest_axis(&self, pieces: &[Piece]) -> usize {
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for p in pieces {
            for c in self.corners(p) {
                lo = lo.min(c);
                hi = hi.max(c);
            }
        }
        let e = hi - lo;
        let e = [e.x, e.y, e.z].map(|x| if x.is_finite() { x } else { 0.0 });
        let mut best = 0;
        for a in 1..3 {
            if e[a] > e[best] {
                best = a;
            }
        }
        best
    }

    /// Splits piece `p` between the halves: `before` cells are already in
    /// the first half, `after` in the second; each half must keep at least
    /// as many cells as it has parts. The cut is across the index axis
    /// that meets the share best, the longest of those that meet it
    /// equally well (layers of the box towards the smaller coordinate go
    /// to the first half).
    fn cut(
        &self,
        p: &Piece,
        axis: usize,
        before: usize,
        after: usize,
        target: usize,
        (n_lo, n_hi): (usize, usize),
    ) -> (Vec<Piece>, Vec<Piece>) {
        let n = self.cells(p);
        let whole = || -> (Vec<Piece>, Vec<Piece>) {
            // the first half may take it if the second keeps enough cells
            let first_ok = after >= n_hi;
            let second_ok = before >= n_lo;
            let closer_first = (before + n).abs_diff(target) < before.abs_diff(target);
            if first_ok && (!second_ok || closer_first) {
                (vec![*p], vec![])
            } else {
                (vec![], vec![*p])
            }
        };
        let Piece::Box { lo, hi, .. } = *p else {
            return whole();
        };
        let mut axes: Vec<usize> = (0..3).filter(|&a| hi[a] - lo[a] > 1).collect();
        axes.sort_by_key(|&a| std::cmp::Reverse(hi[a] - lo[a]));
        // best (distance from the share, axis, layers to the first half)
        let mut best: Option<(usize, usize, u32)> = None;
        let feasible = |first: usize| first >= n_lo && before + n + after - first >= n_hi;
        for &a in &axes {
            let dim = hi[a] - lo[a];
            let slab = n / dim as usize;
            let want = target - before;
            let m = ((want + slab / 2) / slab).min(dim as usize) as u32;
            // nearest feasible layer count to m
            let found = (0..=dim).filter_map(|d| {
                let cand = [m.saturating_sub(d), m + d];
                cand.into_iter()
                    .find(|&l| l <= dim && feasible(before + l as usize * slab))
            });
            if let Some(l) = found.into_iter().next() {
                let dist = (before + l as usize * slab).abs_diff(target);
                // balance first; of equal cuts the longest axis (the
                // fewest faces cut)
                if best.is_none_or(|b| dist < b.0) {
                    best = Some((dist, a, l));
                }
            }
        }
        let Some((_, a, l)) = best else {
            return whole();
        };
        let dim = hi[a] - lo[a];
        if l == 0 {
            return (vec![], vec![*p]);
        }
        if l == dim {
            return (vec![*p], vec![]);
        }
        // which end of the box lies towards the first half
        let low_first = self.side_centre(p, a, lo[a])[axis] <= self.side_centre(p, a, hi[a])[axis];
        let split = |at: u32| {
            let (mut x, mut y) = (*p, *p);
            if let (Piece::Box { hi: xh, .. }, Piece::Box { lo: yl, .. }) = (&mut x, &mut y) {
                xh[a] = at;
                yl[a] = at;
            }
            (x, y)
        };
        if low_first {
            let (x, y) = split(lo[a] + l);
            (vec![x], vec![y])
        } else {
            let (x, y) = split(hi[a] - l);
            (vec![y], vec![x])
        }
    }
}

/// Cuts the cells of `v` into `parts` parts (see the module's comment).
pub fn partition(v: &MeshView, parts: usize) -> Result<Partition, PartitionError> {
    let cells = v.cell_count();
    if parts == 0 {
        return Err(PartitionError::Zero);
    }
    if parts > cells {
        return Err(PartitionError::TooMany { parts, cells });
    }
    let flat = v.dim() == 2;
    let mut grids = Vec::with_capacity(v.zone_count());
    for z in 0..v.zone_count() {
        let zone = v.zone(z);
        let mut dims = [1u32; 3];
        for (d, &x) in dims.iter_mut().zip(zone.dims) {
            *d = x;
        }
        let nodes_needed: usize = dims
            .iter()
            .take(if flat { 2 } else { 3 })
            .map(|&d| d as usize + 1)
            .product();
        grids.push(Grid {
            dims,
            first_cell: zone.first_cell,
            nodes: zone.nodes,
            flat,
        });
        if zone.nodes.len() < nodes_needed {
            grids.clear();
            break;
        }
    }
    let mut seen = vec![false; cells];
    let mut exact_cover = !grids.is_empty();
    'cover: for g in &grids {
        let n: usize = g.dims.iter().map(|&d| d as usize).product();
        for c in g.first_cell..g.first_cell + n {
            match seen.get_mut(c) {
                Some(s) if !*s => *s = true,
                _ => {
                    exact_cover = false;
                    break 'cover;
                }
            }
        }
    }
    exact_cover = exact_cover && seen.iter().all(|&s| s);
    let pieces: Vec<Piece> = if exact_cover {
        grids
            .iter()
            .enumerate()
            .filter(|(_, g)| g.dims.iter().all(|&d| d > 0))
            .map(|(grid, g)| Piece::Box {
                grid,
                lo: [0; 3],
                hi: g.dims,
            })
            .collect()
    } else {
        (0..cells).map(Piece::Cell).collect()
    };
    let cutter = Cutter { view: v, grids };
    let mut part_of = vec![0u32; cells];
    cutter.bisect(pieces, parts, 0, &mut part_of);
    Ok(Partition { part_of, parts })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::boundary::BoundaryNames;
    use crate::mesh::hex::{HexGrid, HexMesh};
    use crate::write::polymesh::{build, PolyMesh};

    /// An a × b × c box of unit cells as one grid, or as two grids side by
    /// side along x when `split_at` is given.
    fn box_mesh(dims: [u32; 3], split_at: Option<u32>) -> HexMesh {
        let [a, b, c] = dims;
        let node = |i: u32, j: u32, k: u32| (k * (b + 1) + j) * (a + 1) + i;
        let mut m = HexMesh::default();
        for k in 0..=c {
            for j in 0..=b {
                for i in 0..=a {
                    m.nodes.push(DVec3::new(i as f64, j as f64, k as f64));
                }
            }
        }
        let ranges = match split_at {
            Some(s) => vec![(0, s), (s, a)],
            None => vec![(0, a)],
        };
        for (g, &(i0, i1)) in ranges.iter().enumerate() {
            let first_cell = m.cells.len();
            let mut nodes = Vec::new();
            for k in 0..=c {
                for j in 0..=b {
                    for i in i0..=i1 {
                        nodes.push(node(i, j, k));
                    }
                }
            }
            for k in 0..c {
                for j in 0..b {
                    for i in i0..i1 {
                        m.cells.push([
                            node(i, j, k),
                            node(i + 1, j, k),
                            node(i + 1, j + 1, k),
                            node(i, j + 1, k),
                            node(i, j, k + 1),
                            node(i + 1, j, k + 1),
                            node(i + 1, j + 1, k + 1),
                            node(i, j + 1, k + 1),
                        ]);
                        m.cell_block.push(g as u32);
                    }
                }
            }
            m.grids.push(HexGrid {
                name: format!("g{g}"),
                dims: [i1 - i0, b, c],
                nodes,
                first_cell,
                outer: [false; 6],
            });
        }
        m
    }

    fn cut(m: &HexMesh, parts: usize) -> Partition {
        let names = BoundaryNames::default();
        let blocking = crate::blocking::hex::HexBlocking::default();
        let v = MeshView::hexes("t", m, &blocking, &[], &names);
        partition(&v, parts).expect("partitions")
    }

    fn serial(m: &HexMesh) -> PolyMesh {
        let patches = [crate::boundary::Patch {
            name: "walls".into(),
            kind: crate::boundary::PatchKind::Wall,
        }];
        build(m.nodes.clone(), &m.cells, &patches, &|_, _| Some(0), false).expect("builds")
    }

    /// (faces between parts counted from each part's side, summed).
    fn interface_faces(pm: &PolyMesh, p: &Partition) -> Vec<usize> {
        let mut per = vec![0usize; p.parts];
        for (&o, &n) in pm.owner.iter().zip(&pm.neighbour) {
            let (a, b) = (p.part_of[o as usize], p.part_of[n as usize]);
            if a != b {
                per[a as usize] += 1;
                per[b as usize] += 1;
            }
        }
        per
    }

    #[test]
    fn a_cube_in_eight_is_eight_cubes() {
        let m = box_mesh([8, 8, 8], None);
        let p = cut(&m, 8);
        assert_eq!(p.cells_per_part(), vec![64; 8]);
        // 3 planes of 8 × 8 faces
        let pm = serial(&m);
        let per = interface_faces(&pm, &p);
        assert_eq!(per.iter().sum::<usize>(), 2 * 3 * 64);
        assert!(per.iter().all(|&n| n == 3 * 16), "{per:?}");
    }

    #[test]
    fn every_cell_in_one_part_and_balanced() {
        for (dims, split) in [
            ([10, 7, 3], None),
            ([9, 4, 5], Some(4)),
            ([13, 5, 2], Some(2)),
            ([3, 1, 1], None),
        ] {
            let m = box_mesh(dims, split);
            let cells = m.cells.len();
            for parts in 1..=cells.min(9) {
                let p = cut(&m, parts);
                assert_eq!(p.part_of.len(), cells);
                let counts = p.cells_per_part();
                assert_eq!(counts.iter().sum::<usize>(), cells, "{dims:?} {parts}");
                assert!(
                    counts.iter().all(|&n| n > 0),
                    "{dims:?} {parts}: {counts:?}"
                );
                let (lo, hi) = (
                    counts.iter().min().copied().unwrap_or(0),
                    counts.iter().max().copied().unwrap_or(0),
                );
                // within two layers of the thinnest box side of the ideal
                let ideal = cells as f64 / parts as f64;
                let slack = (dims[1] * dims[2])
                    .max(dims[0] * dims[2])
                    .min(dims[0] * dims[1]);
                assert!(
                    (hi as f64) <= ideal + 2.0 * slack as f64
                        && (lo as f64) >= ideal - 2.0 * slack as f64,
                    "{dims:?} {parts}: {counts:?}"
                );
            }
        }
    }

    #[test]
    fn the_same_mesh_gives_the_same_parts() {
        let m = box_mesh([11, 6, 4], Some(5));
        for parts in [2, 3, 5, 7] {
            assert_eq!(cut(&m, parts), cut(&m, parts));
        }
    }

    #[test]
    fn interface_faces_agree_from_both_sides() {
        let m = box_mesh([9, 4, 5], Some(4));
        let pm = serial(&m);
        for parts in [2, 3, 4, 6] {
            let p = cut(&m, parts);
            // faces from a to b == faces from b to a, pair by pair
            let mut pair = std::collections::BTreeMap::new();
            for (&o, &n) in pm.owner.iter().zip(&pm.neighbour) {
                let (a, b) = (p.part_of[o as usize], p.part_of[n as usize]);
                if a != b {
                    *pair.entry((a, b)).or_insert(0usize) += 1;
                }
            }
            let procs: Vec<_> = (0..parts as u32)
                .map(|me| super::super::processor::processor_mesh(&pm, &p, me))
                .collect();
            for pr in &procs {
                for pp in &pr.processor_patches {
                    let other = &procs[pp.neighbour as usize];
                    let back = other
                        .processor_patches
                        .iter()
                        .find(|q| q.neighbour == pr.me)
                        .expect("the neighbour has the patch back");
                    assert_eq!(back.faces, pp.faces);
                    let (a, b) = (pr.me.min(pp.neighbour), pr.me.max(pp.neighbour));
                    let want = pair.get(&(a, b)).unwrap_or(&0) + pair.get(&(b, a)).unwrap_or(&0);
                    assert_eq!(pp.faces, want);
                }
            }
            // a cut of single-layer slabs through 9 × 4 × 5: at most 5 × 9 faces a cut
            let total: usize = interface_faces(&pm, &p).iter().sum::<usize>() / 2;
            assert!(total <= (parts - 1) * 45, "{parts}: {total}");
        }
    }

    #[test]
    fn zero_and_too_many_parts_are_refused() {
        let m = box_mesh([2, 1, 1], None);
        let names = BoundaryNames::default();
        let blocking = crate::blocking::hex::HexBlocking::default();
        let v = MeshView::hexes("t", &m, &blocking, &[], &names);
        assert_eq!(partition(&v, 0), Err(PartitionError::Zero));
        assert_eq!(
            partition(&v, 3),
            Err(PartitionError::TooMany { parts: 3, cells: 2 })
        );
    }

    #[test]
    fn loose_cells_are_cut_by_their_centres() {
        let mut m = box_mesh([6, 2, 1], None);
        m.grids.clear();
        let p = cut(&m, 3);
        assert_eq!(p.cells_per_part(), vec![4, 4, 4]);
        // x is the longest side: the parts are slabs across x
        for (c, &q) in p.part_of.iter().enumerate() {
            assert_eq!(q as usize, (c % 6) / 2, "cell {c}");
        }
    }
}
