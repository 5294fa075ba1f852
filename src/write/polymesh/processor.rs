//! The mesh of one processor of a decomposed OpenFOAM case, cut from the
//! serial polyMesh by a [`Partition`], as `decomposePar` would write it:
//! the part's cells in serial order, its internal faces, every serial
//! patch (empty ones too: fields are reconstructed patch by patch), then
//! one `processor` patch per neighbouring part, and the four addressing
//! lists back into the serial mesh that `reconstructPar` and
//! `reconstructParMesh` read.

use super::partition::Partition;
use super::{PolyMesh, NONE};

/// The faces shared with processor `neighbour`: `faces` faces from
/// `start` (`procBoundary{me}to{neighbour}`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ProcessorPatch {
    pub neighbour: u32,
    pub start: usize,
    pub faces: usize,
}

/// One processor's mesh and its addressing into the serial mesh.
pub struct ProcessorMesh {
    /// This processor's number.
    pub me: u32,
    /// Points, faces (internal, the serial patches, then the processor
    /// patches), owner, neighbour; `patches`/`ranges` are the serial
    /// patches (all of them, some with no faces).
    pub mesh: PolyMesh,
    pub processor_patches: Vec<ProcessorPatch>,
    /// The serial point of each point.
    pub point_addressing: Vec<u32>,
    /// The serial face of each face, 1-based, negative where the face is
    /// the serial face turned round (a processor face whose cell here is
    /// the serial neighbour): OpenFOAM's convention.
    pub face_addressing: Vec<i32>,
    /// The serial cell of each cell.
    pub cell_addressing: Vec<u32>,
    /// The serial patch of each patch, -1 for the processor patches.
    pub boundary_addressing: Vec<i32>,
}

impl ProcessorMesh {
    /// The name OpenFOAM gives the processor patch towards `neighbour`.
    pub fn patch_name(&self, neighbour: u32) -> String {
        format!("procBoundary{}to{neighbour}", self.me)
    }
}

/// `face` seen from the other side, starting at the same point (as
/// OpenFOAM's `face::reverseFace`, so both sides of a processor patch
/// begin each face at the same point).
fn turned(face: [u32; 4]) -> [u32; 4] {
    [face[0], face[3], face[2], face[1]]
}

/// The 1-based signed face address of serial face `f`.
fn address(f: usize, turned: bool) -> i32 {
    let a = (f + 1) as i32;
    if turned {
        -a
    } else {
        a
    }
}

/// The mesh of processor `me`.
pub fn processor_mesh(serial: &PolyMesh, partition: &Partition, me: u32) -> ProcessorMesh {
    let part = &partition.part_of;
    let mut local_cell = vec![NONE; serial.cells];
    let mut cell_addressing = Vec::new();
    for (c, &p) in part.iter().enumerate() {
        if p == me {
            local_cell[c] = cell_addressing.len() as u32;
            cell_addressing.push(c as u32);
        }
    }
    let ni = serial.neighbour.len();
    let mut faces = Vec::new();
    let mut owner = Vec::new();
    let mut neighbour = Vec::new();
    let mut face_addressing = Vec::new();
    // (other processor, serial face, turned), in serial face order
    let mut shared: Vec<(u32, usize, bool)> = Vec::new();
    for f in 0..ni {
        let (o, n) = (serial.owner[f] as usize, serial.neighbour[f] as usize);
        match (part[o] == me, part[n] == me) {
            (true, true) => {
                // local ids keep the serial order: still upper-triangular
                faces.push(serial.faces[f]);
                owner.push(local_cell[o]);
                neighbour.push(local_cell[n]);
                face_addressing.push(address(f, false));
            }
            (true, false) => shared.push((part[n], f, false)),
            (false, true) => shared.push((part[o], f, true)),
            (false, false) => {}
        }
    }
    let mut ranges = Vec::with_capacity(serial.ranges.len());
    for &(start, n) in &serial.ranges {
        let first = faces.len();
        for f in start..start + n {
            let o = serial.owner[f] as usize;
            if part[o] == me {
                faces.push(serial.faces[f]);
                owner.push(local_cell[o]);
                face_addressing.push(address(f, false));
            }
        }
        ranges.push((first, faces.len() - first));
    }
    // both sides list a patch's faces in serial order, so face i here is
    // face i there
    shared.sort_by_key(|&(q, _, _)| q);
    let mut processor_patches: Vec<ProcessorPatch> = Vec::new();
    for &(q, f, turn) in &shared {
        match processor_patches.last_mut() {
            Some(pp) if pp.neighbour == q => pp.faces += 1,
            _ => processor_patches.push(ProcessorPatch {
                neighbour: q,
                start: faces.len(),
                faces: 1,
            }),
        }
        let (face, cell) = if turn {
            (turned(serial.faces[f]), serial.neighbour[f])
        } else {
            (serial.faces[f], serial.owner[f])
        };
        faces.push(face);
        owner.push(local_cell[cell as usize]);
        face_addressing.push(address(f, turn));
    }
    // the points this processor's faces use, in serial order
    let mut local_point = vec![NONE; serial.points.len()];
    for face in &faces {
        for &p in face {
            local_point[p as usize] = 0;
        }
    }
    let mut point_addressing = Vec::new();
    for (p, l) in local_point.iter_mut().enumerate() {
        if *l != NONE {
            *l = point_addressing.len() as u32;
            point_addressing.push(p as u32);
        }
    }
    for face in &mut faces {
        for p in face.iter_mut() {
            *p = local_point[*p as usize];
        }
    }
    let points = point_addressing
        .iter()
        .map(|&p| serial.points[p as usize])
        .collect();
    let mut boundary_addressing: Vec<i32> = (0..serial.patches.len() as i32).collect();
    boundary_addressing.extend(processor_patches.iter().map(|_| -1));
    ProcessorMesh {
        me,
        mesh: PolyMesh {
            points,
            faces,
            owner,
            neighbour,
            patches: serial.patches.clone(),
            ranges,
            cells: cell_addressing.len(),
            boundary_local: Vec::new(),
        },
        processor_patches,
        point_addressing,
        face_addressing,
        cell_addressing,
        boundary_addressing,
    }
}

/// The first cyclic patch whose faces and partner faces lie in different
/// parts (blk writes no `processorCyclic` patches, so such a partition
/// cannot be written). Face i of a cyclic patch is the partner of face i
/// of its partner patch.
pub fn split_cyclic(serial: &PolyMesh, partition: &Partition) -> Option<String> {
    use crate::boundary::PatchKind;
    for (p, patch) in serial.patches.iter().enumerate() {
        let PatchKind::Cyclic { partner } = &patch.kind else {
            continue;
        };
        let Some(q) = serial.patches.iter().position(|x| &x.name == partner) else {
            continue;
        };
        let ((a, na), (b, nb)) = (serial.ranges[p], serial.ranges[q]);
        let split = (0..na.min(nb)).any(|i| {
            let (o1, o2) = (serial.owner[a + i], serial.owner[b + i]);
            partition.part_of[o1 as usize] != partition.part_of[o2 as usize]
        });
        if split {
            return Some(patch.name.clone());
        }
    }
    None
}
