//! The five files of a polyMesh, ASCII or binary, and the directory
//! written with all of them renamed into place together.

use super::processor::ProcessorMesh;
use super::{PatchKind, PolyMesh, NONE};
use crate::boundary::Patch;
use glam::DVec3;
use std::io::{self, Write};

/// The directory a file's header names (`location`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Location {
    PolyMesh,
    Constant,
}

impl Location {
    fn word(self) -> &'static str {
        match self {
            Location::PolyMesh => "constant/polyMesh",
            Location::Constant => "constant",
        }
    }
}

/// The five files of a polyMesh, in the order they are written.
pub const FILES: [&str; 5] = ["points", "faces", "owner", "neighbour", "boundary"];

/// What the five files are written from: a polyMesh held in memory
/// ([`PolyMesh`]) or one whose faces are generated in order as they are
/// written ([`super::GridPolyMesh`]).
pub trait FaceLists {
    fn points(&self) -> &[DVec3];
    fn cell_count(&self) -> usize;
    fn face_count(&self) -> usize;
    fn internal_count(&self) -> usize;
    fn patch_ranges(&self) -> (&[Patch], &[(usize, usize)]);
    /// `visit(points, owner, neighbour)` for every face in order (the
    /// neighbour `NONE` on the boundary), or only for the internal faces.
    fn each_face<F: FnMut([u32; 4], u32, u32) -> io::Result<()>>(
        &self,
        internal_only: bool,
        visit: F,
    ) -> io::Result<()>;
}

impl FaceLists for PolyMesh {
    fn points(&self) -> &[DVec3] {
        &self.points
    }
    fn cell_count(&self) -> usize {
        self.cells
    }
    fn face_count(&self) -> usize {
        self.faces.len()
    }
    fn internal_count(&self) -> usize {
        self.neighbour.len()
    }
    fn patch_ranges(&self) -> (&[Patch], &[(usize, usize)]) {
        (&self.patches, &self.ranges)
    }
    fn each_face<F: FnMut([u32; 4], u32, u32) -> io::Result<()>>(
        &self,
        internal_only: bool,
        mut visit: F,
    ) -> io::Result<()> {
        let n = if internal_only {
            self.neighbour.len()
        } else {
            self.faces.len()
        };
        for (i, (&face, &owner)) in self.faces[..n].iter().zip(&self.owner).enumerate() {
            visit(face, owner, self.neighbour.get(i).copied().unwrap_or(NONE))?;
        }
        Ok(())
    }
}

impl FaceLists for super::GridPolyMesh<'_> {
    fn points(&self) -> &[DVec3] {
        self.points()
    }
    fn cell_count(&self) -> usize {
        self.cells()
    }
    fn face_count(&self) -> usize {
        self.faces()
    }
    fn internal_count(&self) -> usize {
        self.internal
    }
    fn patch_ranges(&self) -> (&[Patch], &[(usize, usize)]) {
        (&self.patches, &self.ranges)
    }
    fn each_face<F: FnMut([u32; 4], u32, u32) -> io::Result<()>>(
        &self,
        internal_only: bool,
        visit: F,
    ) -> io::Result<()> {
        super::GridPolyMesh::each_face(self, internal_only, visit)
    }
}

/// Writes polyMesh file `name` (one of [`FILES`]) of `mesh`.
pub fn write_file<M: FaceLists>(
    w: &mut dyn Write,
    mesh: &M,
    name: &str,
    binary: bool,
    note: &str,
) -> io::Result<()> {
    use crate::write::Chunked;
    let np = mesh.points().len();
    let nf = mesh.face_count();
    let ni = mesh.internal_count();
    match name {
        "points" => {
            header(w, "vectorField", "points", binary, note)?;
            write_count(w, np, binary)?;
            if binary {
                let mut c = Chunked::new(w);
                for p in mesh.points() {
                    let mut rec = [0u8; 24];
                    rec[..8].copy_from_slice(&p.x.to_le_bytes());
                    rec[8..16].copy_from_slice(&p.y.to_le_bytes());
                    rec[16..].copy_from_slice(&p.z.to_le_bytes());
                    c.put(&rec)?;
                }
                c.finish()?;
            } else {
                // text lines into chunks: the shortest round-trip text of
                // each float (the bytes OpenFOAM reads back exactly), one
                // line buffer reused
                let mut c = Chunked::new(w);
                let mut line = Vec::with_capacity(80);
                let mut f = ryu::Buffer::new();
                for p in mesh.points() {
                    line.clear();
                    line.push(b'(');
                    for (k, x) in [p.x, p.y, p.z].into_iter().enumerate() {
                        if k > 0 {
                            line.push(b' ');
                        }
                        push_float(&mut line, x, &mut f);
                    }
                    line.extend_from_slice(b")\n");
                    c.put_slice(&line)?;
                }
                c.finish()?;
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
            mesh.each_face(false, |f, _, _| {
                let mut rec = [0u8; 16];
                for (k, &v) in f.iter().enumerate() {
                    rec[4 * k..4 * k + 4].copy_from_slice(&(v as i32).to_le_bytes());
                }
                c.put(&rec)
            })?;
            c.finish()?;
        }
        "faces" => {
            header(w, "faceList", "faces", binary, note)?;
            write_count(w, nf, binary)?;
            let mut c = Chunked::new(w);
            mesh.each_face(false, |f, _, _| {
                c.put(b"4(")?;
                for (k, &v) in f.iter().enumerate() {
                    c.put_label(u64::from(v), if k < 3 { b' ' } else { b')' })?;
                }
                c.put(b"\n")
            })?;
            c.finish()?;
        }
        "owner" | "neighbour" => {
            let owners = name == "owner";
            let counts = format!(
                "nPoints:{np}  nCells:{}  nFaces:{nf}  nInternalFaces:{ni}",
                mesh.cell_count()
            );
            header(w, "labelList", name, binary, &counts)?;
            write_count(w, if owners { nf } else { ni }, binary)?;
            let mut c = Chunked::new(w);
            mesh.each_face(!owners, |_, owner, neighbour| {
                let x = if owners { owner } else { neighbour };
                if binary {
                    c.put(&(x as i32).to_le_bytes())
                } else {
                    c.put_label(u64::from(x), b'\n')
                }
            })?;
            c.finish()?;
        }
        _ => return write_boundary(w, mesh, None, note),
    }
    w.write_all(b")\n")
}

/// Writes file `name` of a processor's polyMesh (one of
/// `decomposed::PROCESSOR_FILES`): the five mesh files, the boundary with
/// the processor patches, and the four addressing lists.
pub fn write_processor_file(
    w: &mut dyn Write,
    pm: &ProcessorMesh,
    name: &str,
    binary: bool,
    note: &str,
) -> io::Result<()> {
    let at = Location::PolyMesh;
    match name {
        "boundary" => write_boundary(w, &pm.mesh, Some(pm), note),
        "pointProcAddressing" => {
            let list = pm.point_addressing.iter().map(|&x| x as i32);
            write_labels(w, name, at, pm.point_addressing.len(), list, binary, note)
        }
        "faceProcAddressing" => {
            let list = pm.face_addressing.iter().copied();
            write_labels(w, name, at, pm.face_addressing.len(), list, binary, note)
        }
        "cellProcAddressing" => {
            let list = pm.cell_addressing.iter().map(|&x| x as i32);
            write_labels(w, name, at, pm.cell_addressing.len(), list, binary, note)
        }
        "boundaryProcAddressing" => {
            let list = pm.boundary_addressing.iter().copied();
            write_labels(
                w,
                name,
                at,
                pm.boundary_addressing.len(),
                list,
                binary,
                note,
            )
        }
        _ => write_file(w, &pm.mesh, name, binary, note),
    }
}

/// One label per line, as `{x}` would write it, gathered into chunks.
fn write_text_labels<T: itoa::Integer>(
    w: &mut dyn Write,
    labels: impl Iterator<Item = T>,
) -> io::Result<()> {
    let mut c = crate::write::Chunked::new(w);
    let mut num = itoa::Buffer::new();
    for x in labels {
        c.put_slice(num.format(x).as_bytes())?;
        c.put(b"\n")?;
    }
    c.finish()
}

/// A `labelList` file of `n` labels.
pub fn write_labels(
    w: &mut dyn Write,
    object: &str,
    location: Location,
    n: usize,
    labels: impl Iterator<Item = i32>,
    binary: bool,
    note: &str,
) -> io::Result<()> {
    use crate::write::Chunked;
    header_at(w, "labelList", object, location, binary, note)?;
    write_count(w, n, binary)?;
    if binary {
        let mut c = Chunked::new(w);
        for x in labels {
            c.put(&x.to_le_bytes())?;
        }
        c.finish()?;
    } else {
        write_text_labels(w, labels)?;
    }
    w.write_all(b")\n")
}

/// The `boundary` file: the patches of `mesh`, then, for a processor's
/// mesh, its processor patches.
fn write_boundary<M: FaceLists>(
    w: &mut dyn Write,
    mesh: &M,
    processor: Option<&ProcessorMesh>,
    note: &str,
) -> io::Result<()> {
    header(w, "polyBoundaryMesh", "boundary", false, note)?;
    let procs = processor.map_or(&[][..], |p| &p.processor_patches[..]);
    let (patches, ranges) = mesh.patch_ranges();
    writeln!(w, "{}\n(", patches.len() + procs.len())?;
    for (patch, &(start, n)) in patches.iter().zip(ranges) {
        writeln!(
            w,
            "    {}\n    {{\n        type            {};",
            crate::write::foam::word(&patch.name),
            patch.kind.word()
        )?;
        if patch.kind != PatchKind::Patch {
            writeln!(w, "        inGroups        1({});", patch.kind.word())?;
        }
        if let PatchKind::Mapped { entries, .. } = &patch.kind {
            for e in entries.split(';').map(str::trim).filter(|e| !e.is_empty()) {
                writeln!(w, "        {e};")?;
            }
        }
        if let PatchKind::Cyclic { partner } = &patch.kind {
            // OpenFOAM works out the translation from the matched faces
            writeln!(
                w,
                "        neighbourPatch  {};",
                crate::write::foam::word(partner)
            )?;
        }
        writeln!(
            w,
            "        nFaces          {n};\n        startFace       {start};\n    }}"
        )?;
    }
    for (pp, pm) in procs.iter().filter_map(|pp| Some((pp, processor?))) {
        writeln!(
            w,
            "    {}\n    {{\n        type            processor;\n        inGroups        1(processor);\n        nFaces          {};\n        startFace       {};\n        matchTolerance  0.0001;\n        transform       unknown;\n        myProcNo        {};\n        neighbProcNo    {};\n    }}",
            pm.patch_name(pp.neighbour),
            pp.faces,
            pp.start,
            pm.me,
            pp.neighbour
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
    header_at(w, class, object, Location::PolyMesh, binary, note)
}

fn header_at(
    w: &mut dyn Write,
    class: &str,
    object: &str,
    location: Location,
    binary: bool,
    note: &str,
) -> io::Result<()> {
    write!(
        w,
        "FoamFile\n{{\n    version     2.0;\n    format      {};\n    arch        \"LSB;label=32;scalar=64\";\n    class       {class};\n    note        \"{}\";\n    location    \"{}\";\n    object      {object};\n}}\n\n",
        if binary { "binary" } else { "ascii" },
        note.replace('"', "'"),
        location.word()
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
pub fn write_dir<M: FaceLists + Sync>(
    dir: &std::path::Path,
    mesh: &M,
    binary: bool,
    note: &str,
) -> io::Result<()> {
    crate::write::commit(stage_dir(dir, mesh, binary, note)?)?;
    remove_stale_zones(dir)
}

/// Every file of `mesh` staged for the directory `dir` (see [`write_dir`]).
pub fn stage_dir<M: FaceLists + Sync>(
    dir: &std::path::Path,
    mesh: &M,
    binary: bool,
    note: &str,
) -> io::Result<Vec<crate::write::Staged>> {
    use rayon::prelude::*;
    // the files at once on the worker threads (formatting the points'
    // floats and the faces' labels is most of an ASCII polyMesh's time);
    // each file's bytes are what one thread writes
    FILES
        .par_iter()
        .map(|&name| {
            crate::write::stage(&dir.join(name), |w| write_file(w, mesh, name, binary, note))
        })
        .collect()
}

/// Zones of an earlier mesh in polyMesh directory `dir` would index the
/// wrong cells: they go.
pub fn remove_stale_zones(dir: &std::path::Path) -> io::Result<()> {
    for stale in ["cellZones", "faceZones", "pointZones"] {
        let p = dir.join(stale);
        if p.is_file() {
            std::fs::remove_file(p)?;
        }
    }
    Ok(())
}

/// Appends the shortest text of `x` that reads back as `x` (what OpenFOAM
/// needs to read the points exactly): ryu's digits in the decimal form of
/// Rust's `{:?}` for |x| in [1e-4, 1e16), `{:?}` itself (its exponent
/// form) elsewhere. The two pick different digits only when two shortest
/// texts are equally close (…797.2 or …797.3 for a value between them).
fn push_float(out: &mut Vec<u8>, x: f64, f: &mut ryu::Buffer) {
    let a = x.abs();
    if x.is_finite() && (a == 0.0 || (1e-4..1e16).contains(&a)) {
        out.extend_from_slice(f.format_finite(x).as_bytes());
    } else {
        out.extend_from_slice(format!("{x:?}").as_bytes());
    }
}

#[cfg(test)]
mod float_tests {
    use super::push_float;

    #[test]
    fn floats_are_the_shortest_text_that_reads_back() {
        let mut f = ryu::Buffer::new();
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut check = |x: f64| {
            let mut out = Vec::new();
            push_float(&mut out, x, &mut f);
            let text = String::from_utf8(out).unwrap_or_default();
            let debug = format!("{x:?}");
            // reads back exactly, as short as `{:?}`, in its form
            assert_eq!(text.parse::<f64>().ok(), Some(x), "{text}");
            assert_eq!(text.len(), debug.len(), "{text} vs {debug}");
            assert_eq!(text.contains('e'), debug.contains('e'), "{text} vs {debug}");
            if x.abs() < 1e9 {
                // everyday coordinates: the very same bytes
                assert_eq!(text, debug);
            }
        };
        for x in [
            0.0, -0.0, 1.0, -1.0, 0.1, 1e-4, 9.99e-5, 1e-5, 1e15, 1e16, 9.999e15, 123.456, 1e-300,
            1e300,
        ] {
            check(x);
        }
        for _ in 0..200_000 {
            let bits = next();
            let x = f64::from_bits(bits);
            if x.is_finite() {
                check(x);
            }
            // coordinates of everyday sizes
            let m = (next() % 1_000_000_007) as f64 / 1e3 - 5e5;
            check(m * 10f64.powi((next() % 30) as i32 - 15));
        }
    }
}
