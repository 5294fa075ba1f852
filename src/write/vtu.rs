//! VTK XML unstructured grid (`.vtu`). Binary (the default) is appended raw
//! data (`<AppendedData encoding="raw">`, UInt32 byte-count header before
//! each array, little-endian); `ascii` writes inline ASCII arrays. Same data
//! as the legacy writer: cell data `sub_block`, point data `block_vertex`.

use super::vtk::block_vertex_valence;
use super::{Chunked, Output};
use std::io::{self, Write};

struct Array {
    name: &'static str,
    ty: &'static str,
    comps: usize,
    count: usize,
    elem: usize,
}

pub fn write_vtu(w: &mut dyn Write, out: &Output, binary: bool) -> io::Result<()> {
    let m = out.mesh;
    let (np, nc) = (m.nodes.len(), m.cells.len());
    let arrays = [
        Array {
            name: "block_vertex",
            ty: "Int32",
            comps: 1,
            count: np,
            elem: 4,
        },
        Array {
            name: "sub_block",
            ty: "Int32",
            comps: 1,
            count: nc,
            elem: 4,
        },
        Array {
            name: "Points",
            ty: "Float64",
            comps: 3,
            count: np * 3,
            elem: 8,
        },
        Array {
            name: "connectivity",
            ty: "Int64",
            comps: 1,
            count: nc * 4,
            elem: 8,
        },
        Array {
            name: "offsets",
            ty: "Int64",
            comps: 1,
            count: nc,
            elem: 8,
        },
        Array {
            name: "types",
            ty: "UInt8",
            comps: 1,
            count: nc,
            elem: 1,
        },
    ];
    let mut offsets = Vec::with_capacity(arrays.len());
    let mut off = 0usize;
    for a in &arrays {
        offsets.push(off);
        off += 4 + a.count * a.elem;
    }
    for a in &arrays {
        if a.count * a.elem > u32::MAX as usize {
            return Err(io::Error::other(format!(
                "array {} is too large for a UInt32 header",
                a.name
            )));
        }
    }
    writeln!(w, "<?xml version=\"1.0\"?>")?;
    writeln!(
        w,
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt32\">"
    )?;
    writeln!(w, "<UnstructuredGrid>")?;
    writeln!(w, "<Piece NumberOfPoints=\"{np}\" NumberOfCells=\"{nc}\">")?;
    let open = |w: &mut dyn Write, k: usize| -> io::Result<()> {
        let a = &arrays[k];
        if binary {
            writeln!(
                w,
                "<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" offset=\"{}\"/>",
                a.ty, a.name, a.comps, offsets[k]
            )
        } else {
            writeln!(
                w,
                "<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">",
                a.ty, a.name, a.comps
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
    writeln!(w, "<PointData Scalars=\"block_vertex\">")?;
    open(w, 0)?;
    if !binary {
        for v in block_vertex_valence(out) {
            writeln!(w, "{v}")?;
        }
    }
    close(w)?;
    writeln!(w, "</PointData>")?;
    writeln!(w, "<CellData Scalars=\"sub_block\">")?;
    open(w, 1)?;
    if !binary {
        for v in m.cell_sub_block() {
            writeln!(w, "{v}")?;
        }
    }
    close(w)?;
    writeln!(w, "</CellData>")?;
    writeln!(w, "<Points>")?;
    open(w, 2)?;
    if !binary {
        for p in &m.nodes {
            writeln!(w, "{:?} {:?} 0", p.x, p.y)?;
        }
    }
    close(w)?;
    writeln!(w, "</Points>")?;
    writeln!(w, "<Cells>")?;
    open(w, 3)?;
    if !binary {
        for c in &m.cells {
            writeln!(w, "{} {} {} {}", c[0], c[1], c[2], c[3])?;
        }
    }
    close(w)?;
    open(w, 4)?;
    if !binary {
        for k in 1..=nc {
            writeln!(w, "{}", 4 * k)?;
        }
    }
    close(w)?;
    open(w, 5)?;
    if !binary {
        for _ in 0..nc {
            writeln!(w, "9")?;
        }
    }
    close(w)?;
    writeln!(w, "</Cells>")?;
    writeln!(w, "</Piece>")?;
    writeln!(w, "</UnstructuredGrid>")?;
    if binary {
        // meshio's raw parser needs the tag to end in `">` and a newline
        // right before `</AppendedData>`.
        writeln!(w, "<AppendedData encoding=\"raw\">")?;
        w.write_all(b"_")?;
        let mut c = Chunked::new(w);
        let header = |c: &mut Chunked, k: usize| -> io::Result<()> {
            let a = &arrays[k];
            c.put(&((a.count * a.elem) as u32).to_le_bytes())
        };
        header(&mut c, 0)?;
        for v in block_vertex_valence(out) {
            c.put(&v.to_le_bytes())?;
        }
        header(&mut c, 1)?;
        // sub-block index per cell, grid by grid when the grids' cells are
        // contiguous and in order (as `mesh::fill` makes them), otherwise
        // from `cell_sub_block`
        let mut in_order = m.grids.iter().scan(0usize, |end, g| {
            let ok = g.first_cell >= *end;
            *end = g.first_cell + (g.dims[0] * g.dims[1]) as usize;
            Some(ok && *end <= nc)
        });
        if in_order.all(|ok| ok) {
            let mut next = 0;
            for (g, grid) in m.grids.iter().enumerate() {
                for _ in next..grid.first_cell {
                    c.put(&0i32.to_le_bytes())?;
                }
                let n = (grid.dims[0] * grid.dims[1]) as usize;
                let gb = (g as i32).to_le_bytes();
                for _ in 0..n {
                    c.put(&gb)?;
                }
                next = grid.first_cell + n;
            }
            for _ in next..nc {
                c.put(&0i32.to_le_bytes())?;
            }
        } else {
            for v in m.cell_sub_block() {
                c.put(&(v as i32).to_le_bytes())?;
            }
        }
        header(&mut c, 2)?;
        for p in &m.nodes {
            let mut rec = [0u8; 24];
            rec[..8].copy_from_slice(&p.x.to_le_bytes());
            rec[8..16].copy_from_slice(&p.y.to_le_bytes());
            c.put(&rec)?;
        }
        header(&mut c, 3)?;
        for q in &m.cells {
            let mut rec = [0u8; 32];
            for k in 0..4 {
                rec[8 * k..8 * k + 8].copy_from_slice(&(q[k] as i64).to_le_bytes());
            }
            c.put(&rec)?;
        }
        header(&mut c, 4)?;
        for k in 1..=nc {
            c.put(&(4 * k as i64).to_le_bytes())?;
        }
        header(&mut c, 5)?;
        for _ in 0..nc {
            c.put(&[9u8])?;
        }
        c.finish()?;
        writeln!(w)?;
        writeln!(w, "</AppendedData>")?;
    }
    writeln!(w, "</VTKFile>")?;
    Ok(())
}

/// VTK XML for hexes (cell type 12), UInt64 block headers (10⁷ hexes
/// exceed the UInt32 limit); same data arrays as the 2D writer.
pub fn write_vtu_hex(w: &mut dyn Write, out: &super::HexOutput, binary: bool) -> io::Result<()> {
    let m = out.mesh;
    let (np, nc) = (m.nodes.len(), m.cells.len());
    let nv = m.block_vertex_count;
    // (name, type, components, count, element size)
    let arrays: [(&str, &str, usize, usize, usize); 6] = [
        ("block_vertex", "Int32", 1, np, 4),
        ("sub_block", "Int32", 1, nc, 4),
        ("Points", "Float64", 3, np * 3, 8),
        ("connectivity", "Int64", 1, nc * 8, 8),
        ("offsets", "Int64", 1, nc, 8),
        ("types", "UInt8", 1, nc, 1),
    ];
    let mut offsets = Vec::with_capacity(6);
    let mut off = 0usize;
    for a in &arrays {
        offsets.push(off);
        off += 8 + a.3 * a.4;
    }
    writeln!(w, "<?xml version=\"1.0\"?>")?;
    writeln!(
        w,
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">"
    )?;
    writeln!(w, "<UnstructuredGrid>")?;
    writeln!(w, "<Piece NumberOfPoints=\"{np}\" NumberOfCells=\"{nc}\">")?;
    let open = |w: &mut dyn Write, k: usize| -> io::Result<()> {
        let a = &arrays[k];
        if binary {
            writeln!(
                w,
                "<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" offset=\"{}\"/>",
                a.1, a.0, a.2, offsets[k]
            )
        } else {
            writeln!(
                w,
                "<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">",
                a.1, a.0, a.2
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
    writeln!(w, "<PointData Scalars=\"block_vertex\">")?;
    open(w, 0)?;
    if !binary {
        for i in 0..np {
            writeln!(w, "{}", (i < nv) as i32)?;
        }
    }
    close(w)?;
    writeln!(w, "</PointData>")?;
    writeln!(w, "<CellData Scalars=\"sub_block\">")?;
    open(w, 1)?;
    if !binary {
        for v in &m.cell_block {
            writeln!(w, "{v}")?;
        }
    }
    close(w)?;
    writeln!(w, "</CellData>")?;
    writeln!(w, "<Points>")?;
    open(w, 2)?;
    if !binary {
        for p in &m.nodes {
            writeln!(w, "{:?} {:?} {:?}", p.x, p.y, p.z)?;
        }
    }
    close(w)?;
    writeln!(w, "</Points>")?;
    writeln!(w, "<Cells>")?;
    open(w, 3)?;
    if !binary {
        for c in &m.cells {
            let s: Vec<String> = c.iter().map(|i| i.to_string()).collect();
            writeln!(w, "{}", s.join(" "))?;
        }
    }
    close(w)?;
    open(w, 4)?;
    if !binary {
        for k in 1..=nc {
            writeln!(w, "{}", 8 * k)?;
        }
    }
    close(w)?;
    open(w, 5)?;
    if !binary {
        for _ in 0..nc {
            writeln!(w, "12")?;
        }
    }
    close(w)?;
    writeln!(w, "</Cells>")?;
    writeln!(w, "</Piece>")?;
    writeln!(w, "</UnstructuredGrid>")?;
    if binary {
        writeln!(w, "<AppendedData encoding=\"raw\">")?;
        w.write_all(b"_")?;
        let header = |w: &mut dyn Write, k: usize| -> io::Result<()> {
            let a = &arrays[k];
            w.write_all(&((a.3 * a.4) as u64).to_le_bytes())
        };
        let mut buf: Vec<u8> = Vec::with_capacity(1 << 16);
        header(w, 0)?;
        for i in 0..np {
            w.write_all(&((i < nv) as i32).to_le_bytes())?;
        }
        header(w, 1)?;
        for &v in &m.cell_block {
            w.write_all(&(v as i32).to_le_bytes())?;
        }
        header(w, 2)?;
        for p in &m.nodes {
            buf.clear();
            for v in [p.x, p.y, p.z] {
                buf.extend_from_slice(&v.to_le_bytes());
            }
            w.write_all(&buf)?;
        }
        header(w, 3)?;
        for c in &m.cells {
            buf.clear();
            for &i in c {
                buf.extend_from_slice(&(i as i64).to_le_bytes());
            }
            w.write_all(&buf)?;
        }
        header(w, 4)?;
        for k in 1..=nc {
            w.write_all(&(8 * k as i64).to_le_bytes())?;
        }
        header(w, 5)?;
        w.write_all(&vec![12u8; nc])?;
        writeln!(w)?;
        writeln!(w, "</AppendedData>")?;
    }
    writeln!(w, "</VTKFile>")?;
    Ok(())
}

/// The boundary of a mesh as VTK sees it: boundary nodes (renumbered),
/// boundary cells (lines in 2D, quads in 3D), each with its patch.
pub struct BoundaryCells {
    pub points: Vec<glam::DVec3>,
    /// Node id of each point in the main mesh file.
    pub node_ids: Vec<u32>,
    pub cells: Vec<Vec<u32>>,
    pub patch: Vec<u32>,
    pub names: Vec<String>,
    /// OpenFOAM type word of each name.
    pub types: Vec<&'static str>,
    /// VTK cell type of every cell (3 = line, 9 = quad).
    pub cell_type: u8,
}

impl BoundaryCells {
    fn from_lists(
        lists: Vec<Vec<Vec<u32>>>,
        names: Vec<String>,
        types: Vec<&'static str>,
        cell_type: u8,
        pos: &dyn Fn(u32) -> glam::DVec3,
    ) -> Self {
        let mut index = std::collections::HashMap::new();
        let mut points = Vec::new();
        let mut node_ids = Vec::new();
        let mut cells = Vec::new();
        let mut patch = Vec::new();
        for (p, list) in lists.into_iter().enumerate() {
            for cell in list {
                let local = cell
                    .iter()
                    .map(|&n| {
                        *index.entry(n).or_insert_with(|| {
                            points.push(pos(n));
                            node_ids.push(n);
                            (points.len() - 1) as u32
                        })
                    })
                    .collect();
                cells.push(local);
                patch.push(p as u32);
            }
        }
        BoundaryCells {
            points,
            node_ids,
            cells,
            patch,
            names,
            types,
            cell_type,
        }
    }

    /// The boundary edges of a 2D mesh, patch by patch.
    pub fn of_quads(out: &Output) -> Self {
        let p = out.patches();
        let lists = p
            .edges_of(out.mesh)
            .into_iter()
            .map(|l| l.into_iter().map(|e| e.to_vec()).collect())
            .collect();
        let names = p.patches().iter().map(|x| x.name.clone()).collect();
        let types = p.patches().iter().map(|x| x.kind.word()).collect();
        let nodes = &out.mesh.nodes;
        Self::from_lists(lists, names, types, 3, &|n| {
            let q = nodes[n as usize];
            glam::DVec3::new(q.x, q.y, 0.0)
        })
    }

    /// The boundary faces of a hex mesh (outward), patch by patch.
    pub fn of_hexes(out: &super::HexOutput) -> io::Result<Self> {
        let pm = super::polymesh::boundary_of_hexes(out).map_err(io::Error::other)?;
        let lists = pm
            .ranges
            .iter()
            .map(|&(s, n)| pm.faces[s..s + n].iter().map(|f| f.to_vec()).collect())
            .collect();
        let names = pm.patches.iter().map(|x| x.name.clone()).collect();
        let types = pm.patches.iter().map(|x| x.kind.word()).collect();
        let nodes = &out.mesh.nodes;
        Ok(Self::from_lists(lists, names, types, 9, &|n| {
            nodes[n as usize]
        }))
    }
}

/// The boundary side file `X.boundary.vtu` (ASCII): cell data `boundary`
/// (patch index), point data `node_id` (the node in `X.vtu`), and one
/// FieldData array per name holding its index (as Gmsh's physical names in
/// meshio), so ParaView can colour or threshold by boundary name.
pub fn write_boundary_vtu(w: &mut dyn Write, b: &BoundaryCells) -> io::Result<()> {
    writeln!(w, "<?xml version=\"1.0\"?>")?;
    writeln!(
        w,
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">"
    )?;
    writeln!(w, "<UnstructuredGrid>")?;
    writeln!(w, "<FieldData>")?;
    for (k, name) in b.names.iter().enumerate() {
        writeln!(
            w,
            "<DataArray type=\"Int32\" Name=\"{}\" NumberOfTuples=\"1\" format=\"ascii\">{k}</DataArray>",
            super::foam::word(name)
        )?;
    }
    writeln!(w, "</FieldData>")?;
    writeln!(
        w,
        "<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">",
        b.points.len(),
        b.cells.len()
    )?;
    writeln!(
        w,
        "<PointData>\n<DataArray type=\"Int64\" Name=\"node_id\" format=\"ascii\">"
    )?;
    for n in &b.node_ids {
        writeln!(w, "{n}")?;
    }
    writeln!(w, "</DataArray>\n</PointData>")?;
    writeln!(
        w,
        "<CellData>\n<DataArray type=\"Int32\" Name=\"boundary\" format=\"ascii\">"
    )?;
    for p in &b.patch {
        writeln!(w, "{p}")?;
    }
    writeln!(w, "</DataArray>\n</CellData>")?;
    writeln!(
        w,
        "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">"
    )?;
    for p in &b.points {
        writeln!(w, "{:?} {:?} {:?}", p.x, p.y, p.z)?;
    }
    writeln!(w, "</DataArray>\n</Points>")?;
    writeln!(
        w,
        "<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">"
    )?;
    for c in &b.cells {
        let s: Vec<String> = c.iter().map(u32::to_string).collect();
        writeln!(w, "{}", s.join(" "))?;
    }
    writeln!(
        w,
        "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">"
    )?;
    let mut off = 0;
    for c in &b.cells {
        off += c.len();
        writeln!(w, "{off}")?;
    }
    writeln!(
        w,
        "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">"
    )?;
    for _ in &b.cells {
        writeln!(w, "{}", b.cell_type)?;
    }
    writeln!(
        w,
        "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>"
    )
}
