//! Reading finished mesh files back (`blk view FILE`, docs/serve.md):
//! VTK XML (`.vtu`), legacy VTK (`.vtk`) and Gmsh (`.msh`, versions 2.2
//! and 4.1, ASCII or binary), whoever wrote them. One file per format over
//! one [`FileMesh`]; [`structure`] finds the blocks of a 2D quad mesh and
//! the singular and feature edges of a hex mesh, so that the page can draw
//! a file as it draws a script.

pub mod msh;
pub mod structure;
pub mod vtk;
pub mod vtu;

use glam::DVec3;
use std::collections::BTreeMap;
use std::path::Path;

/// The cells of a mesh file that blk can show, with the boundary facets
/// that the file names.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FileMesh {
    pub points: Vec<DVec3>,
    /// Quads (a 2D mesh, or a hex mesh's named boundary faces).
    pub quads: Vec<[u32; 4]>,
    pub hexes: Vec<[u32; 8]>,
    /// Lines (a 2D mesh's named boundary edges).
    pub lines: Vec<[u32; 2]>,
    /// The name of each quad / line, if the file names it (Gmsh physical
    /// groups).
    pub quad_names: Vec<Option<String>>,
    pub line_names: Vec<Option<String>>,
    /// Cells of other kinds (triangles, tetrahedra, …) by kind.
    pub others: BTreeMap<&'static str, usize>,
}

/// Why a file cannot be shown.
#[derive(Debug, Clone, PartialEq)]
pub struct ReadError(pub String);

impl std::fmt::Display for ReadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ReadError {}

pub(crate) fn bad<T>(msg: impl Into<String>) -> Result<T, ReadError> {
    Err(ReadError(msg.into()))
}

/// The largest mesh file read (a 10M-hex binary `.vtu` is ~1 GB).
pub const MAX_FILE_BYTES: u64 = 4 << 30;

/// Reads a mesh file by its extension.
pub fn read_mesh(path: &Path) -> Result<FileMesh, ReadError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let read = |path: &Path| -> Result<Vec<u8>, ReadError> {
        let meta = std::fs::metadata(path)
            .map_err(|e| ReadError(format!("cannot read {}: {e}", path.display())))?;
        if !meta.is_file() {
            return bad(format!("{} is not a regular file", path.display()));
        }
        if meta.len() > MAX_FILE_BYTES {
            return bad(format!(
                "{} has {} bytes, more than blk view reads ({MAX_FILE_BYTES})",
                path.display(),
                meta.len()
            ));
        }
        std::fs::read(path).map_err(|e| ReadError(format!("cannot read {}: {e}", path.display())))
    };
    let mesh = match ext.as_str() {
        "vtu" => vtu::read(&read(path)?)?,
        "vtk" => vtk::read(&read(path)?)?,
        "msh" => msh::read(&read(path)?)?,
        _ => {
            return bad(format!(
                "{}: blk view reads .vtu, .vtk and .msh files",
                path.display()
            ))
        }
    };
    mesh.check()?;
    Ok(mesh)
}

impl FileMesh {
    /// Node ids in range, cells of one dimension.
    fn check(&self) -> Result<(), ReadError> {
        let n = self.points.len() as u64;
        let in_range = |ids: &[u32]| ids.iter().all(|&i| (i as u64) < n);
        let ok = self.quads.iter().all(|c| in_range(c))
            && self.hexes.iter().all(|c| in_range(c))
            && self.lines.iter().all(|c| in_range(c));
        if !ok {
            return bad("a cell names a point the file does not have");
        }
        if self.points.iter().any(|p| !p.is_finite()) {
            return bad("a point has a coordinate that is not a finite number");
        }
        let volume_others: Vec<String> = self
            .others
            .iter()
            .filter(|(k, _)| **k != "vertices")
            .map(|(k, c)| crate::fmt::count(*c, singular(k), k))
            .collect();
        if !volume_others.is_empty() {
            return bad(format!(
                "the file has {}: blk view shows quad and hex meshes",
                volume_others.join(", ")
            ));
        }
        if self.hexes.is_empty() && self.quads.is_empty() {
            return bad("the file has no quads or hexes");
        }
        Ok(())
    }

    /// 3 for a hex mesh, 2 for a quad mesh.
    pub fn dimension(&self) -> usize {
        if self.hexes.is_empty() {
            2
        } else {
            3
        }
    }
}

/// The singular of a kind of cell in [`FileMesh::others`].
fn singular(plural: &str) -> &str {
    match plural {
        "tetrahedra" => "tetrahedron",
        "polyhedra" => "polyhedron",
        "vertices" => "vertex",
        "cells of other types" => "cell of another type",
        p => p.strip_suffix('s').unwrap_or(p),
    }
}

/// A little-endian or big-endian number reader over a byte slice, with
/// bounds checks (a truncated file is an error, not a panic).
pub(crate) struct Bytes<'a> {
    pub data: &'a [u8],
    pub at: usize,
    pub big_endian: bool,
}

impl<'a> Bytes<'a> {
    pub fn new(data: &'a [u8], big_endian: bool) -> Self {
        Bytes {
            data,
            at: 0,
            big_endian,
        }
    }
    pub fn take(&mut self, n: usize) -> Result<&'a [u8], ReadError> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.data.len())
            .ok_or_else(|| ReadError("the file ends inside its binary data".into()))?;
        let s = &self.data[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], ReadError> {
        let mut a = [0u8; N];
        a.copy_from_slice(self.take(N)?);
        if self.big_endian {
            a.reverse();
        }
        Ok(a)
    }
    pub fn f64(&mut self) -> Result<f64, ReadError> {
        Ok(f64::from_le_bytes(self.array()?))
    }
    pub fn f32(&mut self) -> Result<f32, ReadError> {
        Ok(f32::from_le_bytes(self.array()?))
    }
    pub fn i32(&mut self) -> Result<i32, ReadError> {
        Ok(i32::from_le_bytes(self.array()?))
    }
    pub fn u32(&mut self) -> Result<u32, ReadError> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    pub fn i64(&mut self) -> Result<i64, ReadError> {
        Ok(i64::from_le_bytes(self.array()?))
    }
    pub fn u64(&mut self) -> Result<u64, ReadError> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    pub fn u8(&mut self) -> Result<u8, ReadError> {
        Ok(self.take(1)?[0])
    }
    /// A number of `size` bytes (1, 2, 4 or 8), signed or not, as i64.
    pub fn int(&mut self, size: usize, signed: bool) -> Result<i64, ReadError> {
        Ok(match (size, signed) {
            (1, false) => self.u8()? as i64,
            (1, true) => self.u8()? as i8 as i64,
            (2, _) => {
                let a: [u8; 2] = self.array()?;
                if signed {
                    i16::from_le_bytes(a) as i64
                } else {
                    u16::from_le_bytes(a) as i64
                }
            }
            (4, false) => self.u32()? as i64,
            (4, true) => self.i32()? as i64,
            (8, false) => i64::try_from(self.u64()?)
                .map_err(|_| ReadError("an integer larger than 2^63".into()))?,
            (8, true) => self.i64()?,
            _ => return bad(format!("integers of {size} bytes")),
        })
    }
}

/// A node id from a file's integer (0-based after `offset` is taken off).
pub(crate) fn node_id(v: i64, offset: i64) -> Result<u32, ReadError> {
    u32::try_from(v - offset)
        .map_err(|_| ReadError(format!("a cell names point {v}, which is out of range")))
}

/// A cursor over a file's bytes: words and lines as text, binary parts
/// through [`Bytes`] at [`TextCursor::rest`].
pub(crate) struct TextCursor<'a> {
    pub data: &'a [u8],
    pub at: usize,
}

impl<'a> TextCursor<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        TextCursor { data, at: 0 }
    }
    pub fn left(&self) -> usize {
        self.data.len() - self.at
    }
    pub fn rest(&self) -> &'a [u8] {
        &self.data[self.at..]
    }
    fn skip_space(&mut self) {
        while self.at < self.data.len() && self.data[self.at].is_ascii_whitespace() {
            self.at += 1;
        }
    }
    pub fn word(&mut self) -> Result<&'a str, ReadError> {
        self.skip_space();
        let start = self.at;
        while self.at < self.data.len() && !self.data[self.at].is_ascii_whitespace() {
            self.at += 1;
        }
        if start == self.at {
            return bad("the file ends early");
        }
        std::str::from_utf8(&self.data[start..self.at])
            .map_err(|_| ReadError(format!("a word at byte {start} is not text")))
    }
    /// The rest of the line (without its newline), and past it.
    pub fn line(&mut self) -> &'a [u8] {
        let start = self.at;
        while self.at < self.data.len() && self.data[self.at] != b'\n' {
            self.at += 1;
        }
        let line = &self.data[start..self.at];
        self.at = (self.at + 1).min(self.data.len());
        line
    }
    pub fn count(&mut self) -> Result<usize, ReadError> {
        let w = self.word()?;
        w.parse()
            .map_err(|_| ReadError(format!("`{w}` is not a count")))
    }
    pub fn int(&mut self) -> Result<i64, ReadError> {
        let w = self.word()?;
        w.parse()
            .map_err(|_| ReadError(format!("`{w}` is not an integer")))
    }
    pub fn float(&mut self) -> Result<f64, ReadError> {
        let w = self.word()?;
        w.parse()
            .map_err(|_| ReadError(format!("`{w}` is not a number")))
    }
    /// Reads binary data from here with `f`, then moves past it.
    pub fn binary<T>(
        &mut self,
        big_endian: bool,
        f: impl FnOnce(&mut Bytes<'a>) -> Result<T, ReadError>,
    ) -> Result<T, ReadError> {
        let mut b = Bytes::new(self.rest(), big_endian);
        let out = f(&mut b)?;
        self.at += b.at;
        Ok(out)
    }
}

/// A count from a file, limited by what the data can hold (a corrupt count
/// must not allocate gigabytes).
pub(crate) fn capacity(count: usize, bytes_left: usize, min_bytes_each: usize) -> usize {
    count.min(bytes_left / min_bytes_each.max(1))
}
