//! VTK XML unstructured grid (`.vtu`). Binary (the default) is appended raw
//! data (`<AppendedData encoding="raw">`, a byte-count header before each
//! array — UInt32 for quads, UInt64 for hexes —, little-endian); `ascii`
//! writes inline ASCII arrays. Same data as the legacy writer: cell data
//! `sub_block`, point data `block_vertex`.

use super::view::{CellKind, MeshView};
use super::Chunked;
use std::io::{self, Write};

struct Array {
    name: &'static str,
    ty: &'static str,
    comps: usize,
    count: usize,
    elem: usize,
}

/// The width of the byte count before each appended array.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HeaderType {
    UInt32,
    /// 10⁷ hexes exceed the UInt32 limit.
    UInt64,
}

impl HeaderType {
    /// What each kind of mesh has always been written with: UInt32 for
    /// quads, UInt64 for hexes.
    pub fn of(kind: CellKind) -> Self {
        match kind {
            CellKind::Quad => HeaderType::UInt32,
            CellKind::Hex => HeaderType::UInt64,
        }
    }
    fn bytes(self) -> usize {
        match self {
            HeaderType::UInt32 => 4,
            HeaderType::UInt64 => 8,
        }
    }
}

/// VTK XML of quads (cell type 9) or hexes (cell type 12), with the
/// header type of [`HeaderType::of`] the cell kind.
pub fn write_vtu(w: &mut dyn Write, v: &MeshView, binary: bool) -> io::Result<()> {
    write_vtu_with(w, v, binary, HeaderType::of(v.kind()))
}

pub fn write_vtu_with(
    w: &mut dyn Write,
    v: &MeshView,
    binary: bool,
    header_type: HeaderType,
) -> io::Result<()> {
    let (np, nc) = (v.point_count(), v.cell_count());
    let layout = Layout::of(v, header_type)?;
    writeln!(w, "<?xml version=\"1.0\"?>")?;
    writeln!(
        w,
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"{header_type:?}\">"
    )?;
    writeln!(w, "<UnstructuredGrid>")?;
    writeln!(w, "<Piece NumberOfPoints=\"{np}\" NumberOfCells=\"{nc}\">")?;
    write_piece_arrays(w, v, &layout, binary)?;
    writeln!(w, "</Piece>")?;
    writeln!(w, "</UnstructuredGrid>")?;
    if binary {
        write_appended(w, v, &layout)?;
    }
    writeln!(w, "</VTKFile>")?;
    Ok(())
}

/// The six arrays in file order and where each starts in the appended data.
struct Layout {
    arrays: [Array; 6],
    offsets: [usize; 6],
    header_type: HeaderType,
}

impl Layout {
    fn of(v: &MeshView, header_type: HeaderType) -> io::Result<Layout> {
        let (np, nc) = (v.point_count(), v.cell_count());
        let k = v.nodes_per_cell();
        let array = |name, ty, comps, count, elem| Array {
            name,
            ty,
            comps,
            count,
            elem,
        };
        let arrays = [
            array("block_vertex", "Int32", 1, np, 4),
            array("sub_block", "Int32", 1, nc, 4),
            array("Points", "Float64", 3, np * 3, 8),
            array("connectivity", "Int64", 1, nc * k, 8),
            array("offsets", "Int64", 1, nc, 8),
            array("types", "UInt8", 1, nc, 1),
        ];
        let mut offsets = [0usize; 6];
        let mut off = 0usize;
        for (o, a) in offsets.iter_mut().zip(&arrays) {
            *o = off;
            off += header_type.bytes() + a.count * a.elem;
        }
        if header_type == HeaderType::UInt32 {
            for a in &arrays {
                if a.count * a.elem > u32::MAX as usize {
                    return Err(io::Error::other(format!(
                        "array {} is too large for a UInt32 header",
                        a.name
                    )));
                }
            }
        }
        Ok(Layout {
            arrays,
            offsets,
            header_type,
        })
    }

    /// The `<DataArray>` tag of array `k`: a reference into the appended
    /// data (binary) or the start of inline ASCII values.
    fn open(&self, w: &mut dyn Write, k: usize, binary: bool) -> io::Result<()> {
        let a = &self.arrays[k];
        if binary {
            writeln!(
                w,
                "<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" offset=\"{}\"/>",
                a.ty, a.name, a.comps, self.offsets[k]
            )
        } else {
            writeln!(
                w,
                "<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">",
                a.ty, a.name, a.comps
            )
        }
    }

    fn close(w: &mut dyn Write, binary: bool) -> io::Result<()> {
        if binary {
            Ok(())
        } else {
            writeln!(w, "</DataArray>")
        }
    }

    /// The byte count before array `k` in the appended data.
    fn header(&self, c: &mut Chunked, k: usize) -> io::Result<()> {
        let a = &self.arrays[k];
        let n = a.count * a.elem;
        match self.header_type {
            HeaderType::UInt32 => c.put(&(n as u32).to_le_bytes()),
            HeaderType::UInt64 => c.put(&(n as u64).to_le_bytes()),
        }
    }
}

/// Point data, cell data, points and cells: the tags, with the values
/// inline when ASCII.
fn write_piece_arrays(
    w: &mut dyn Write,
    v: &MeshView,
    layout: &Layout,
    binary: bool,
) -> io::Result<()> {
    let nc = v.cell_count();
    let k = v.nodes_per_cell();
    let ty = super::vtk::cell_type(v.kind());
    let close = |w: &mut dyn Write| Layout::close(w, binary);
    writeln!(w, "<PointData Scalars=\"block_vertex\">")?;
    layout.open(w, 0, binary)?;
    if !binary {
        for x in v.block_vertex_values() {
            writeln!(w, "{x}")?;
        }
    }
    close(w)?;
    writeln!(w, "</PointData>")?;
    writeln!(w, "<CellData Scalars=\"sub_block\">")?;
    layout.open(w, 1, binary)?;
    if !binary {
        for x in v.cell_zones() {
            writeln!(w, "{x}")?;
        }
    }
    close(w)?;
    writeln!(w, "</CellData>")?;
    writeln!(w, "<Points>")?;
    layout.open(w, 2, binary)?;
    if !binary {
        super::vtk::write_points_ascii(w, v)?;
    }
    close(w)?;
    writeln!(w, "</Points>")?;
    writeln!(w, "<Cells>")?;
    layout.open(w, 3, binary)?;
    if !binary {
        for c in 0..nc {
            for (x, i) in v.cell(c).iter().enumerate() {
                if x > 0 {
                    w.write_all(b" ")?;
                }
                write!(w, "{i}")?;
            }
            writeln!(w)?;
        }
    }
    close(w)?;
    layout.open(w, 4, binary)?;
    if !binary {
        for c in 1..=nc {
            writeln!(w, "{}", k * c)?;
        }
    }
    close(w)?;
    layout.open(w, 5, binary)?;
    if !binary {
        for _ in 0..nc {
            writeln!(w, "{ty}")?;
        }
    }
    close(w)?;
    writeln!(w, "</Cells>")
}

/// The binary arrays, raw little-endian, each after its byte count.
fn write_appended(w: &mut dyn Write, v: &MeshView, layout: &Layout) -> io::Result<()> {
    let nc = v.cell_count();
    let k = v.nodes_per_cell();
    let ty = super::vtk::cell_type(v.kind());
    // meshio's raw parser needs the tag to end in `">` and a newline
    // right before `</AppendedData>`.
    writeln!(w, "<AppendedData encoding=\"raw\">")?;
    w.write_all(b"_")?;
    let mut c = Chunked::new(w);
    layout.header(&mut c, 0)?;
    for x in v.block_vertex_values() {
        c.put(&x.to_le_bytes())?;
    }
    layout.header(&mut c, 1)?;
    for x in v.cell_zones() {
        c.put(&(x as i32).to_le_bytes())?;
    }
    layout.header(&mut c, 2)?;
    for p in v.points() {
        let mut rec = [0u8; 24];
        rec[..8].copy_from_slice(&p.x.to_le_bytes());
        rec[8..16].copy_from_slice(&p.y.to_le_bytes());
        rec[16..].copy_from_slice(&p.z.to_le_bytes());
        c.put(&rec)?;
    }
    layout.header(&mut c, 3)?;
    let mut rec = [0u8; 64];
    for cell in 0..nc {
        let ids = v.cell(cell);
        for (x, &i) in ids.iter().enumerate() {
            rec[8 * x..8 * x + 8].copy_from_slice(&i64::from(i).to_le_bytes());
        }
        c.put_slice(&rec[..8 * ids.len()])?;
    }
    layout.header(&mut c, 4)?;
    for cell in 1..=nc {
        c.put(&((k * cell) as i64).to_le_bytes())?;
    }
    layout.header(&mut c, 5)?;
    for _ in 0..nc {
        c.put(&[ty])?;
    }
    c.finish()?;
    writeln!(w)?;
    writeln!(w, "</AppendedData>")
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

    /// The boundary facets of a mesh (2D edges, 3D outward faces), patch
    /// by patch.
    pub fn of(v: &MeshView) -> io::Result<Self> {
        let b = v.boundary()?;
        let lists = (0..b.patches.len())
            .map(|p| b.of_patch(p).map(|f| b.facet(f).to_vec()).collect())
            .collect();
        let names = b.patches.iter().map(|x| x.name.clone()).collect();
        let types = b.patches.iter().map(|x| x.kind.word()).collect();
        let cell_type = match v.kind() {
            CellKind::Quad => 3,
            CellKind::Hex => 9,
        };
        Ok(Self::from_lists(lists, names, types, cell_type, &|n| {
            v.point(n as usize)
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
