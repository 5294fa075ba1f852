//! What OpenFOAM demands of a polyMesh's patches beyond topology: cyclic
//! pairs matched and ordered face by face, `empty` faces two (2D) or four
//! (1D) per cell with their normals along one or two axes, `symmetryPlane`s
//! flat.

use super::{PolyMeshError, OUTWARD_FACES};
use crate::boundary::{Patch, PatchKind};
use glam::DVec3;
use std::collections::HashMap;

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
/// matched face by face (and ordered so), `empty` faces two (2D) or four
/// (1D) per cell,
/// `symmetryPlane`s flat.
pub(super) fn check_openfoam(
    points: &[DVec3],
    cells: &[[u32; 8]],
    patches: &[Patch],
    boundary: &mut [Vec<(usize, usize, usize)>],
) -> Result<(), PolyMeshError> {
    order_cyclics(points, cells, patches, boundary)?;
    let mut per_cell = vec![0u8; cells.len()];
    let mut empty = 0;
    // the axes the empty faces' normals lie along (None: a face along none)
    let mut axes: Option<[bool; 3]> = Some([false; 3]);
    for (p, list) in patches.iter().zip(boundary.iter()) {
        if p.kind == PatchKind::Empty {
            for &(c, f, _) in list {
                per_cell[c] = per_cell[c].saturating_add(1);
                empty += 1;
                let q = OUTWARD_FACES[f].map(|j| points[cells[c][j] as usize]);
                let n = (q[2] - q[0]).cross(q[3] - q[1]).abs();
                let k = if n.x >= n.y && n.x >= n.z {
                    0
                } else if n.y >= n.z {
                    1
                } else {
                    2
                };
                let along = n[k] >= (1.0 - 1e-12) * n.length() && n[k] > 0.0;
                axes = axes.filter(|_| along).map(|mut a| {
                    a[k] = true;
                    a
                });
            }
        }
        if p.kind == PatchKind::SymmetryPlane {
            check_planar(points, cells, &p.name, list)?;
        }
    }
    // OpenFOAM's 2D (two empty faces per cell) or 1D (four: a row of cells
    // one cell thick in two directions), the same for every cell
    // ... and OpenFOAM takes the empty directions from the faces' normals
    // (the components their areas add up to): one axis for 2D, two for 1D
    let per = per_cell.first().copied().unwrap_or(0);
    let uniform = per_cell.iter().all(|&n| n == per) && (per == 2 || per == 4);
    let n_axes = axes.map(|a| a.iter().filter(|&&x| x).count());
    if empty > 0 && !(uniform && n_axes == Some(usize::from(per / 2))) {
        return Err(PolyMeshError::Empty {
            faces: empty,
            cells: cells.len(),
            counts_ok: uniform,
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
