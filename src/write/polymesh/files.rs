//! The five files of a polyMesh, ASCII or binary, and the directory
//! written with all of them renamed into place together.

use super::{PatchKind, PolyMesh};
use std::io::{self, Write};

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
    use crate::write::Chunked;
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
            crate::write::foam::word(&patch.name),
            patch.kind.word()
        )?;
        if patch.kind != PatchKind::Patch {
            writeln!(w, "        inGroups        1({});", patch.kind.word())?;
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
        staged.push(crate::write::stage(&dir.join(name), |w| {
            write_file(w, mesh, name, binary, note)
        })?);
    }
    crate::write::commit(staged)?;
    // zones of an earlier mesh in this directory would index the wrong cells
    for stale in ["cellZones", "faceZones", "pointZones"] {
        let p = dir.join(stale);
        if p.is_file() {
            std::fs::remove_file(p)?;
        }
    }
    Ok(())
}
