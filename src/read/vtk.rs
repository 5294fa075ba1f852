//! Legacy VTK (`.vtk`): `DATASET UNSTRUCTURED_GRID` (the classic `CELLS n
//! size` lists and version 5.1's `OFFSETS`/`CONNECTIVITY`) and
//! `STRUCTURED_GRID`, ASCII or BINARY (big-endian, as the format says).
//! Point and cell data are skipped.

use super::{bad, capacity, node_id, Bytes, FileMesh, ReadError, TextCursor};
use glam::DVec3;

/// A cursor over the file: header words as text, arrays as text or binary.
struct Cursor<'a> {
    text: TextCursor<'a>,
    binary: bool,
}

impl<'a> Cursor<'a> {
    fn word(&mut self) -> Result<&'a str, ReadError> {
        self.text.word()
    }
    fn line(&mut self) -> &'a [u8] {
        self.text.line()
    }
    fn count(&mut self) -> Result<usize, ReadError> {
        self.text.count()
    }
    /// Binary data starts after the header line's newline.
    fn start_binary(&mut self) {
        self.text.line();
    }
    /// `n` values of type `ty`: binary (big-endian) or words.
    fn values<T: std::str::FromStr>(
        &mut self,
        n: usize,
        ty: &str,
        binary: impl Fn(&mut Bytes, usize, bool) -> Result<T, ReadError>,
    ) -> Result<Vec<T>, ReadError> {
        let size = type_size(ty)?;
        let signed = !ty.starts_with("unsigned") && !ty.contains("uint");
        let mut out = Vec::with_capacity(capacity(n, self.text.left(), 1));
        if self.binary {
            self.start_binary();
            let mut b = Bytes::new(self.text.rest(), true);
            for _ in 0..n {
                out.push(binary(&mut b, size, signed)?);
            }
            self.text.at += b.at;
        } else {
            for _ in 0..n {
                let w = self.word()?;
                out.push(
                    w.parse()
                        .map_err(|_| ReadError(format!("`{w}` is not a {ty} number")))?,
                );
            }
        }
        Ok(out)
    }
    fn numbers(&mut self, n: usize, ty: &str) -> Result<Vec<f64>, ReadError> {
        let float = ty == "float";
        let double = ty == "double";
        self.values(n, ty, |b, size, signed| {
            if float {
                Ok(b.f32()? as f64)
            } else if double {
                b.f64()
            } else {
                Ok(b.int(size, signed)? as f64)
            }
        })
    }
    fn ints(&mut self, n: usize, ty: &str) -> Result<Vec<i64>, ReadError> {
        self.values(n, ty, |b, size, signed| b.int(size, signed))
    }
}

fn type_size(ty: &str) -> Result<usize, ReadError> {
    Ok(match ty {
        "bit" => return bad("bit arrays are not read"),
        "unsigned_char" | "char" | "vtktypeint8" | "vtktypeuint8" => 1,
        "unsigned_short" | "short" | "vtktypeint16" | "vtktypeuint16" => 2,
        "unsigned_int" | "int" | "float" | "vtktypeint32" | "vtktypeuint32" => 4,
        "unsigned_long" | "long" | "double" | "vtktypeint64" | "vtktypeuint64" | "vtkIdType" => 8,
        _ => return bad(format!("unknown data type `{ty}`")),
    })
}

pub fn read(data: &[u8]) -> Result<FileMesh, ReadError> {
    let mut c = Cursor {
        text: TextCursor::new(data),
        binary: false,
    };
    let first = c.line();
    if !first.starts_with(b"# vtk DataFile") {
        return bad("not a legacy VTK file (no `# vtk DataFile` line)");
    }
    let _title = c.line();
    match c.word()? {
        "ASCII" => {}
        "BINARY" => c.binary = true,
        other => return bad(format!("`{other}`: a legacy VTK file is ASCII or BINARY")),
    }
    if c.word()? != "DATASET" {
        return bad("expected `DATASET`");
    }
    let dataset = c.word()?.to_string();
    let mut mesh = FileMesh::default();
    let mut dims: Option<[usize; 3]> = None;
    let mut cell_lists: Option<Vec<Vec<i64>>> = None;
    let mut types: Option<Vec<i64>> = None;
    while let Ok(word) = c.word() {
        match word {
            "DIMENSIONS" => dims = Some([c.count()?, c.count()?, c.count()?]),
            "POINTS" => {
                let n = c.count()?;
                let ty = c.word()?;
                let xs = c.numbers(3 * n, ty)?;
                mesh.points = xs
                    .chunks_exact(3)
                    .map(|p| DVec3::new(p[0], p[1], p[2]))
                    .collect();
            }
            "CELLS" => {
                let (a, b) = (c.count()?, c.count()?);
                // 5.1: `CELLS offsets connectivity` then OFFSETS / CONNECTIVITY
                let save = c.text.at;
                c.line();
                let v5 = c.text.rest().trim_ascii_start().starts_with(b"OFFSETS");
                c.text.at = save;
                if v5 {
                    c.word()?;
                    let ty = c.word()?;
                    let off = c.ints(a, ty)?;
                    if c.word()? != "CONNECTIVITY" {
                        return bad("expected `CONNECTIVITY` after the offsets");
                    }
                    let ty = c.word()?;
                    let conn = c.ints(b, ty)?;
                    let mut lists = Vec::with_capacity(off.len().saturating_sub(1));
                    for w in off.windows(2) {
                        let (s, e) = (w[0], w[1]);
                        if s < 0 || e < s || e as usize > conn.len() {
                            return bad("the cell offsets do not fit the connectivity");
                        }
                        lists.push(conn[s as usize..e as usize].to_vec());
                    }
                    cell_lists = Some(lists);
                } else {
                    let all = c.ints(b, "int")?;
                    let mut lists = Vec::with_capacity(capacity(a, all.len(), 1));
                    let mut at = 0usize;
                    for _ in 0..a {
                        let k = *all
                            .get(at)
                            .ok_or_else(|| ReadError("the cell list ends early".into()))?;
                        let k = usize::try_from(k)
                            .map_err(|_| ReadError("a negative cell size".into()))?;
                        let ids = all
                            .get(at + 1..at + 1 + k)
                            .ok_or_else(|| ReadError("the cell list ends early".into()))?;
                        lists.push(ids.to_vec());
                        at += 1 + k;
                    }
                    cell_lists = Some(lists);
                }
            }
            "CELL_TYPES" => {
                let n = c.count()?;
                types = Some(c.ints(n, "int")?);
            }
            "CELL_DATA" | "POINT_DATA" | "METADATA" => break,
            "FIELD" => break,
            other => {
                return bad(format!("`{other}` is not read in a legacy VTK file"));
            }
        }
    }
    match dataset.as_str() {
        "UNSTRUCTURED_GRID" => {
            let lists = cell_lists.ok_or_else(|| ReadError("the file has no CELLS".into()))?;
            let types = types.ok_or_else(|| ReadError("the file has no CELL_TYPES".into()))?;
            if types.len() != lists.len() {
                return bad(format!(
                    "{} cells but {} cell types",
                    lists.len(),
                    types.len()
                ));
            }
            for (ids, &ty) in lists.iter().zip(&types) {
                add_vtk_cell(&mut mesh, ty, ids)?;
            }
        }
        "STRUCTURED_GRID" => {
            let [a, b, k] = dims.ok_or_else(|| ReadError("the grid has no DIMENSIONS".into()))?;
            structured(&mut mesh, [a, b, k])?;
        }
        other => {
            return bad(format!(
                "DATASET {other}: blk view reads unstructured and structured grids"
            ))
        }
    }
    Ok(mesh)
}

/// The cells of a structured grid of `dims` points (i fastest).
pub(crate) fn structured(mesh: &mut FileMesh, dims: [usize; 3]) -> Result<(), ReadError> {
    let [a, b, k] = dims;
    if a.checked_mul(b).and_then(|x| x.checked_mul(k)) != Some(mesh.points.len()) {
        return bad(format!(
            "DIMENSIONS {a} {b} {k} do not match the {} points",
            mesh.points.len()
        ));
    }
    let id = |i: usize, j: usize, l: usize| ((l * b + j) * a + i) as u32;
    let cells = |n: usize| n.saturating_sub(1);
    let active: Vec<usize> = [a, b, k].iter().map(|&n| usize::from(n > 1)).collect();
    match active.iter().sum::<usize>() {
        3 => {
            for l in 0..cells(k) {
                for j in 0..cells(b) {
                    for i in 0..cells(a) {
                        mesh.hexes.push([
                            id(i, j, l),
                            id(i + 1, j, l),
                            id(i + 1, j + 1, l),
                            id(i, j + 1, l),
                            id(i, j, l + 1),
                            id(i + 1, j, l + 1),
                            id(i + 1, j + 1, l + 1),
                            id(i, j + 1, l + 1),
                        ]);
                    }
                }
            }
        }
        2 => {
            // the two directions with more than one point
            let (n0, n1, step0, step1) = match (a > 1, b > 1) {
                (true, true) => (a, b, 1, a),
                (true, false) => (a, k, 1, a * b),
                _ => (b, k, a, a * b),
            };
            for j in 0..n1 - 1 {
                for i in 0..n0 - 1 {
                    let p = (i * step0 + j * step1) as u32;
                    let (s0, s1) = (step0 as u32, step1 as u32);
                    mesh.quads.push([p, p + s0, p + s0 + s1, p + s1]);
                }
            }
        }
        _ => return bad("a structured grid of one line of points has no cells"),
    }
    Ok(())
}

/// One VTK cell: quads (9), hexes (12), quadratic ones by their corners
/// (23, 25, 28, 29); lines (3) and vertices (1) are dropped, others counted.
pub(crate) fn add_vtk_cell(mesh: &mut FileMesh, ty: i64, ids: &[i64]) -> Result<(), ReadError> {
    let need = |n: usize| -> Result<(), ReadError> {
        if ids.len() < n {
            bad(format!(
                "a cell of type {ty} has {} points, not {n}",
                ids.len()
            ))
        } else {
            Ok(())
        }
    };
    match ty {
        9 | 23 | 28 => {
            need(4)?;
            mesh.quads.push([
                node_id(ids[0], 0)?,
                node_id(ids[1], 0)?,
                node_id(ids[2], 0)?,
                node_id(ids[3], 0)?,
            ]);
            mesh.quad_names.push(None);
        }
        12 | 25 | 29 => {
            need(8)?;
            let mut h = [0u32; 8];
            for (k, v) in h.iter_mut().enumerate() {
                *v = node_id(ids[k], 0)?;
            }
            mesh.hexes.push(h);
        }
        3 | 21 => {
            need(2)?;
            mesh.lines.push([node_id(ids[0], 0)?, node_id(ids[1], 0)?]);
            mesh.line_names.push(None);
        }
        1 | 2 => *mesh.others.entry("vertices").or_default() += 1,
        5 | 22 => *mesh.others.entry("triangles").or_default() += 1,
        7 => *mesh.others.entry("polygons").or_default() += 1,
        10 | 24 => *mesh.others.entry("tetrahedra").or_default() += 1,
        13 | 26 => *mesh.others.entry("wedges").or_default() += 1,
        14 | 27 => *mesh.others.entry("pyramids").or_default() += 1,
        42 => *mesh.others.entry("polyhedra").or_default() += 1,
        _ => *mesh.others.entry("cells of other types").or_default() += 1,
    }
    Ok(())
}
