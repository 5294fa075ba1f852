//! A partitioned `.vtu` for ParaView: `X.pvtu` (a `PUnstructuredGrid`
//! naming the pieces) and one piece `X_K.vtu` per partition beside it,
//! instead of `X.vtu`. Each piece holds its partition's cells and the
//! points they use (numbered in mesh order), the arrays of the serial
//! file (`block_vertex`, `sub_block`) and `partition`; binary pieces are
//! appended raw data as in [`super::vtu`].

use super::polymesh::Partition;
use super::view::MeshView;
use super::vtu::HeaderType;
use super::Chunked;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// The piece files of `target` (`X.vtu` → `X_0.vtu`, …) and the `.pvtu`.
pub fn piece_paths(target: &Path, parts: usize) -> (PathBuf, Vec<PathBuf>) {
    let stem = target
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let pieces = (0..parts)
        .map(|k| target.with_file_name(format!("{stem}_{k}.vtu")))
        .collect();
    (target.with_extension("pvtu"), pieces)
}

/// The `.pvtu` naming `pieces` (file names, beside it).
pub fn write_pvtu(w: &mut dyn Write, v: &MeshView, pieces: &[PathBuf]) -> io::Result<()> {
    let header = HeaderType::of(v.kind());
    writeln!(w, "<?xml version=\"1.0\"?>")?;
    writeln!(
        w,
        "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"{header:?}\">"
    )?;
    writeln!(w, "<PUnstructuredGrid GhostLevel=\"0\">")?;
    writeln!(w, "<PPointData Scalars=\"block_vertex\">")?;
    writeln!(
        w,
        "<PDataArray type=\"Int32\" Name=\"block_vertex\" NumberOfComponents=\"1\"/>"
    )?;
    writeln!(w, "</PPointData>")?;
    writeln!(w, "<PCellData Scalars=\"sub_block\">")?;
    writeln!(
        w,
        "<PDataArray type=\"Int32\" Name=\"sub_block\" NumberOfComponents=\"1\"/>"
    )?;
    writeln!(
        w,
        "<PDataArray type=\"Int32\" Name=\"partition\" NumberOfComponents=\"1\"/>"
    )?;
    writeln!(w, "</PCellData>")?;
    writeln!(w, "<PPoints>")?;
    writeln!(
        w,
        "<PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>"
    )?;
    writeln!(w, "</PPoints>")?;
    for p in pieces {
        let name = p
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        writeln!(w, "<Piece Source=\"{}\"/>", xml_attr(&name))?;
    }
    writeln!(w, "</PUnstructuredGrid>")?;
    writeln!(w, "</VTKFile>")
}

fn xml_attr(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('"', "&quot;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The arrays of one piece.
struct Piece {
    block_vertex: Vec<i32>,
    sub_block: Vec<i32>,
    points: Vec<glam::DVec3>,
    /// Local point ids, `k` per cell.
    connectivity: Vec<u32>,
    cells: usize,
}

fn piece(v: &MeshView, partition: &Partition, part: usize) -> Piece {
    const UNUSED: u32 = u32::MAX;
    let cells: Vec<usize> = partition.cells_of(part).collect();
    let mut local = vec![UNUSED; v.point_count()];
    for &c in &cells {
        for &n in v.cell(c) {
            local[n as usize] = 0;
        }
    }
    let vertex: Vec<i32> = v.block_vertex_values().collect();
    let mut points = Vec::new();
    let mut block_vertex = Vec::new();
    for (n, l) in local.iter_mut().enumerate() {
        if *l != UNUSED {
            *l = points.len() as u32;
            points.push(v.point(n));
            block_vertex.push(vertex[n]);
        }
    }
    let zones: Vec<u32> = v.cell_zones().collect();
    let sub_block = cells.iter().map(|&c| zones[c] as i32).collect();
    let connectivity = cells
        .iter()
        .flat_map(|&c| v.cell(c).iter().map(|&n| local[n as usize]))
        .collect();
    Piece {
        block_vertex,
        sub_block,
        points,
        connectivity,
        cells: cells.len(),
    }
}

/// Piece `part` of `v` as a `.vtu`.
pub fn write_piece(
    w: &mut dyn Write,
    v: &MeshView,
    partition: &Partition,
    part: usize,
    binary: bool,
) -> io::Result<()> {
    let p = piece(v, partition, part);
    let k = v.nodes_per_cell();
    let ty = super::vtk::cell_type(v.kind());
    let header = HeaderType::of(v.kind());
    let hb = match header {
        HeaderType::UInt32 => 4,
        HeaderType::UInt64 => 8,
    };
    let (np, nc) = (p.points.len(), p.cells);
    // (type, name, components, bytes) in file order
    let arrays = [
        ("Int32", "block_vertex", 1, 4 * np),
        ("Int32", "sub_block", 1, 4 * nc),
        ("Int32", "partition", 1, 4 * nc),
        ("Float64", "Points", 3, 24 * np),
        ("Int64", "connectivity", 1, 8 * k * nc),
        ("Int64", "offsets", 1, 8 * nc),
        ("UInt8", "types", 1, nc),
    ];
    if header == HeaderType::UInt32 && arrays.iter().any(|a| a.3 > u32::MAX as usize) {
        return Err(io::Error::other("a piece is too large for a UInt32 header"));
    }
    let mut offsets = [0usize; 7];
    let mut off = 0;
    for (o, a) in offsets.iter_mut().zip(&arrays) {
        *o = off;
        off += hb + a.3;
    }
    let open = |w: &mut dyn Write, i: usize| -> io::Result<()> {
        let (ty, name, comps, _) = arrays[i];
        if binary {
            writeln!(
                w,
                "<DataArray type=\"{ty}\" Name=\"{name}\" NumberOfComponents=\"{comps}\" format=\"appended\" offset=\"{}\"/>",
                offsets[i]
            )
        } else {
            writeln!(
                w,
                "<DataArray type=\"{ty}\" Name=\"{name}\" NumberOfComponents=\"{comps}\" format=\"ascii\">"
            )
        }
    };
    let close = |w: &mut dyn Write| -> io::Result<()> {
        if binary {
            Ok(())
        } else {
            writeln!(w, "</DataArray>")
        }
    };
    let ascii = |w: &mut dyn Write, items: &mut dyn Iterator<Item = String>| -> io::Result<()> {
        if !binary {
            for x in items {
                writeln!(w, "{x}")?;
            }
        }
        Ok(())
    };
    let part_id = part as i32;
    writeln!(w, "<?xml version=\"1.0\"?>")?;
    writeln!(
        w,
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"{header:?}\">"
    )?;
    writeln!(w, "<UnstructuredGrid>")?;
    writeln!(w, "<Piece NumberOfPoints=\"{np}\" NumberOfCells=\"{nc}\">")?;
    writeln!(w, "<PointData Scalars=\"block_vertex\">")?;
    open(w, 0)?;
    ascii(w, &mut p.block_vertex.iter().map(i32::to_string))?;
    close(w)?;
    writeln!(w, "</PointData>")?;
    writeln!(w, "<CellData Scalars=\"sub_block\">")?;
    open(w, 1)?;
    ascii(w, &mut p.sub_block.iter().map(i32::to_string))?;
    close(w)?;
    open(w, 2)?;
    ascii(w, &mut (0..nc).map(|_| part_id.to_string()))?;
    close(w)?;
    writeln!(w, "</CellData>")?;
    writeln!(w, "<Points>")?;
    open(w, 3)?;
    ascii(
        w,
        &mut p
            .points
            .iter()
            .map(|q| format!("{:?} {:?} {:?}", q.x, q.y, q.z)),
    )?;
    close(w)?;
    writeln!(w, "</Points>")?;
    writeln!(w, "<Cells>")?;
    open(w, 4)?;
    ascii(
        w,
        &mut p
            .connectivity
            .chunks(k.max(1))
            .map(|c| c.iter().map(u32::to_string).collect::<Vec<_>>().join(" ")),
    )?;
    close(w)?;
    open(w, 5)?;
    ascii(w, &mut (1..=nc).map(|c| (k * c).to_string()))?;
    close(w)?;
    open(w, 6)?;
    ascii(w, &mut (0..nc).map(|_| ty.to_string()))?;
    close(w)?;
    writeln!(w, "</Cells>")?;
    writeln!(w, "</Piece>")?;
    writeln!(w, "</UnstructuredGrid>")?;
    if binary {
        writeln!(w, "<AppendedData encoding=\"raw\">")?;
        w.write_all(b"_")?;
        let mut c = Chunked::new(w);
        let count = |c: &mut Chunked, i: usize| match header {
            HeaderType::UInt32 => c.put(&(arrays[i].3 as u32).to_le_bytes()),
            HeaderType::UInt64 => c.put(&(arrays[i].3 as u64).to_le_bytes()),
        };
        count(&mut c, 0)?;
        for x in &p.block_vertex {
            c.put(&x.to_le_bytes())?;
        }
        count(&mut c, 1)?;
        for x in &p.sub_block {
            c.put(&x.to_le_bytes())?;
        }
        count(&mut c, 2)?;
        for _ in 0..nc {
            c.put(&part_id.to_le_bytes())?;
        }
        count(&mut c, 3)?;
        for q in &p.points {
            let mut rec = [0u8; 24];
            rec[..8].copy_from_slice(&q.x.to_le_bytes());
            rec[8..16].copy_from_slice(&q.y.to_le_bytes());
            rec[16..].copy_from_slice(&q.z.to_le_bytes());
            c.put(&rec)?;
        }
        count(&mut c, 4)?;
        for &n in &p.connectivity {
            c.put(&i64::from(n).to_le_bytes())?;
        }
        count(&mut c, 5)?;
        for cell in 1..=nc {
            c.put(&((k * cell) as i64).to_le_bytes())?;
        }
        count(&mut c, 6)?;
        for _ in 0..nc {
            c.put(&[ty])?;
        }
        c.finish()?;
        writeln!(w)?;
        writeln!(w, "</AppendedData>")?;
    }
    writeln!(w, "</VTKFile>")
}
