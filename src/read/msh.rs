//! Gmsh meshes (`.msh`), versions 2.2 and 4.1, ASCII or binary, as blk,
//! Gmsh and meshio write them. Quads and hexes are kept (second-order ones
//! by their corners), lines and quads of a lower dimension are the named
//! boundary: their physical group's name from `$PhysicalNames` (4.1: the
//! first physical tag of their entity; 2.2: their first tag). Nodes may be
//! numbered in any order, with gaps.

use super::{bad, capacity, Bytes, FileMesh, ReadError, TextCursor};
use glam::DVec3;
use std::collections::{BTreeMap, HashMap};

/// Nodes per element of each Gmsh element type that may appear.
fn nodes_of(ty: i64) -> Option<usize> {
    Some(match ty {
        1 => 2,
        2 => 3,
        3 => 4,
        4 => 4,
        5 => 8,
        6 => 6,
        7 => 5,
        8 => 3,
        9 => 6,
        10 => 9,
        11 => 10,
        12 => 27,
        13 => 18,
        14 => 14,
        15 => 1,
        16 => 8,
        17 => 20,
        18 => 15,
        19 => 13,
        20 => 9,
        21 => 10,
        26 => 4,
        27 => 5,
        28 => 6,
        29 => 20,
        36 => 16,
        _ => return None,
    })
}

/// What a file's elements are, before node tags become indices.
#[derive(Default)]
struct Raw {
    points: Vec<DVec3>,
    /// Node tag → index.
    tags: crate::fast_hash::FastMap<i64, u32>,
    /// (element type, physical tag or 0, node tags), of the kinds kept.
    elements: Vec<(i64, i64, Vec<i64>)>,
    others: BTreeMap<&'static str, usize>,
    names: HashMap<(i64, i64), String>,
}

impl Raw {
    fn node(&mut self, tag: i64, p: DVec3) {
        self.tags.insert(tag, self.points.len() as u32);
        self.points.push(p);
    }
    fn element(&mut self, ty: i64, physical: i64, nodes: Vec<i64>) {
        match ty {
            1 | 8 | 26 | 27 | 28 | 3 | 10 | 16 | 36 | 5 | 12 | 17 | 29 => {
                self.elements.push((ty, physical, nodes))
            }
            15 => {}
            2 | 9 | 20 | 21 => *self.others.entry("triangles").or_default() += 1,
            4 | 11 => *self.others.entry("tetrahedra").or_default() += 1,
            6 | 13 | 18 => *self.others.entry("prisms").or_default() += 1,
            7 | 14 | 19 => *self.others.entry("pyramids").or_default() += 1,
            _ => *self.others.entry("cells of other types").or_default() += 1,
        }
    }
    fn finish(self) -> Result<FileMesh, ReadError> {
        let mut mesh = FileMesh {
            points: self.points,
            others: self.others,
            ..FileMesh::default()
        };
        let id = |t: i64| -> Result<u32, ReadError> {
            self.tags.get(&t).copied().ok_or_else(|| {
                ReadError(format!(
                    "an element names node {t}, which the file does not list"
                ))
            })
        };
        for (ty, physical, nodes) in &self.elements {
            let dim = match ty {
                1 | 8 | 26 | 27 | 28 => 1,
                3 | 10 | 16 | 36 => 2,
                _ => 3,
            };
            let name = self.names.get(&(dim, *physical)).cloned();
            match dim {
                1 => {
                    mesh.lines.push([id(nodes[0])?, id(nodes[1])?]);
                    mesh.line_names.push(name);
                }
                2 => {
                    mesh.quads
                        .push([id(nodes[0])?, id(nodes[1])?, id(nodes[2])?, id(nodes[3])?]);
                    mesh.quad_names.push(name);
                }
                _ => {
                    let mut h = [0u32; 8];
                    for (k, v) in h.iter_mut().enumerate() {
                        *v = id(nodes[k])?;
                    }
                    mesh.hexes.push(h);
                }
            }
        }
        Ok(mesh)
    }
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

pub fn read(data: &[u8]) -> Result<FileMesh, ReadError> {
    let mut c = TextCursor::new(data);
    if c.word()? != "$MeshFormat" {
        return bad("not a Gmsh file (no $MeshFormat)");
    }
    let version = c.word()?.to_string();
    let v4 = match version.as_str() {
        "4.1" => true,
        "2.2" | "2.1" | "2" | "2.0" => false,
        "4" | "4.0" => return bad("MSH 4.0 is not read (4.1 and 2.2 are)"),
        other => return bad(format!("MSH version {other} (4.1 and 2.2 are read)")),
    };
    let binary = c.int()? == 1;
    let size_t = c.count()?;
    if binary {
        c.line();
        let one = c.binary(false, |b| b.i32())?;
        if one != 1 {
            return bad("a big-endian binary .msh is not read");
        }
    }
    if c.word()? != "$EndMeshFormat" {
        return bad("$MeshFormat is not closed");
    }
    if binary && size_t != 8 && v4 {
        return bad(format!("a binary .msh with {size_t}-byte size_t"));
    }
    let mut raw = Raw::default();
    // entity (dim, tag) → its first physical tag (4.1)
    let mut entity_physical: HashMap<(i64, i64), i64> = HashMap::new();
    while let Ok(section) = c.word() {
        let Some(title) = section.strip_prefix('$') else {
            return bad(format!("`{section}` where a $Section belongs"));
        };
        let end = format!("$End{title}");
        match section {
            "$PhysicalNames" => {
                let n = c.count()?;
                for _ in 0..n {
                    let dim = c.int()?;
                    let tag = c.int()?;
                    let line = String::from_utf8_lossy(c.line()).trim().to_string();
                    raw.names
                        .insert((dim, tag), line.trim_matches('"').to_string());
                }
            }
            "$Entities" if v4 => entities(&mut c, binary, &mut entity_physical)?,
            "$Nodes" if v4 => nodes_v4(&mut c, binary, &mut raw)?,
            "$Elements" if v4 => elements_v4(&mut c, binary, &entity_physical, &mut raw)?,
            "$Nodes" => nodes_v2(&mut c, binary, &mut raw)?,
            "$Elements" => elements_v2(&mut c, binary, &mut raw)?,
            _ => {}
        }
        // to the section's end (sections blk does not read are skipped,
        // binary ones too)
        let Some(at) = find(c.rest(), end.as_bytes()) else {
            return bad(format!("{section} is not closed by {end}"));
        };
        c.at += at + end.len();
    }
    raw.finish()
}

fn entities(
    c: &mut TextCursor,
    binary: bool,
    physical: &mut HashMap<(i64, i64), i64>,
) -> Result<(), ReadError> {
    if binary {
        c.line();
        c.binary(false, |b| {
            let counts = [b.u64()?, b.u64()?, b.u64()?, b.u64()?];
            for (dim, &n) in counts.iter().enumerate() {
                for _ in 0..n {
                    let tag = b.i32()? as i64;
                    let coords = if dim == 0 { 3 } else { 6 };
                    for _ in 0..coords {
                        b.f64()?;
                    }
                    let np = b.u64()?;
                    let mut first = None;
                    for _ in 0..np {
                        let p = b.i32()? as i64;
                        first.get_or_insert(p);
                    }
                    if let Some(p) = first {
                        physical.insert((dim as i64, tag), p.abs());
                    }
                    if dim > 0 {
                        let nb = b.u64()?;
                        for _ in 0..nb {
                            b.i32()?;
                        }
                    }
                }
            }
            Ok(())
        })
    } else {
        let counts = [c.count()?, c.count()?, c.count()?, c.count()?];
        for (dim, &n) in counts.iter().enumerate() {
            for _ in 0..n {
                let tag = c.int()?;
                let coords = if dim == 0 { 3 } else { 6 };
                for _ in 0..coords {
                    c.float()?;
                }
                let np = c.count()?;
                let mut first = None;
                for _ in 0..np {
                    first.get_or_insert(c.int()?);
                }
                if let Some(p) = first {
                    physical.insert((dim as i64, tag), p.abs());
                }
                if dim > 0 {
                    let nb = c.count()?;
                    for _ in 0..nb {
                        c.int()?;
                    }
                }
            }
        }
        Ok(())
    }
}

fn nodes_v4(c: &mut TextCursor, binary: bool, raw: &mut Raw) -> Result<(), ReadError> {
    if binary {
        c.line();
        c.binary(false, |b| {
            let blocks = b.u64()?;
            let total = b.u64()? as usize;
            b.u64()?;
            b.u64()?;
            raw.points.reserve(capacity(total, b.data.len(), 32));
            for _ in 0..blocks {
                let _dim = b.i32()?;
                let _tag = b.i32()?;
                let parametric = b.i32()?;
                let n = b.u64()? as usize;
                let tags: Vec<i64> = (0..capacity(n, b.data.len(), 8))
                    .map(|_| b.int(8, false))
                    .collect::<Result<_, _>>()?;
                if tags.len() != n {
                    return bad("the file ends inside its nodes");
                }
                let extra = if parametric != 0 { 3 } else { 0 };
                for t in tags {
                    let p = DVec3::new(b.f64()?, b.f64()?, b.f64()?);
                    for _ in 0..extra {
                        b.f64()?;
                    }
                    raw.node(t, p);
                }
            }
            Ok(())
        })
    } else {
        let blocks = c.count()?;
        let total = c.count()?;
        c.int()?;
        c.int()?;
        raw.points.reserve(capacity(total, c.left(), 8));
        for _ in 0..blocks {
            let dim = c.int()?;
            let _tag = c.int()?;
            let parametric = c.int()?;
            let n = c.count()?;
            let tags: Vec<i64> = (0..capacity(n, c.left(), 2))
                .map(|_| c.int())
                .collect::<Result<_, _>>()?;
            if tags.len() != n {
                return bad("the file ends inside its nodes");
            }
            let extra = if parametric != 0 {
                dim.clamp(0, 3) as usize
            } else {
                0
            };
            for t in tags {
                let p = DVec3::new(c.float()?, c.float()?, c.float()?);
                for _ in 0..extra {
                    c.float()?;
                }
                raw.node(t, p);
            }
        }
        Ok(())
    }
}

fn elements_v4(
    c: &mut TextCursor,
    binary: bool,
    physical: &HashMap<(i64, i64), i64>,
    raw: &mut Raw,
) -> Result<(), ReadError> {
    let unknown = |ty: i64| ReadError(format!("Gmsh element type {ty} is not known to blk"));
    if binary {
        c.line();
        c.binary(false, |b| {
            let blocks = b.u64()?;
            b.u64()?;
            b.u64()?;
            b.u64()?;
            for _ in 0..blocks {
                let dim = b.i32()? as i64;
                let tag = b.i32()? as i64;
                let ty = b.i32()? as i64;
                let n = b.u64()? as usize;
                let k = nodes_of(ty).ok_or_else(|| unknown(ty))?;
                let group = physical.get(&(dim, tag)).copied().unwrap_or(0);
                for _ in 0..n {
                    b.u64()?;
                    let nodes: Vec<i64> =
                        (0..k).map(|_| b.int(8, false)).collect::<Result<_, _>>()?;
                    raw.element(ty, group, nodes);
                }
            }
            Ok(())
        })
    } else {
        let blocks = c.count()?;
        c.int()?;
        c.int()?;
        c.int()?;
        for _ in 0..blocks {
            let dim = c.int()?;
            let tag = c.int()?;
            let ty = c.int()?;
            let n = c.count()?;
            let k = nodes_of(ty).ok_or_else(|| unknown(ty))?;
            let group = physical.get(&(dim, tag)).copied().unwrap_or(0);
            for _ in 0..n {
                c.int()?;
                let nodes: Vec<i64> = (0..k).map(|_| c.int()).collect::<Result<_, _>>()?;
                raw.element(ty, group, nodes);
            }
        }
        Ok(())
    }
}

fn nodes_v2(c: &mut TextCursor, binary: bool, raw: &mut Raw) -> Result<(), ReadError> {
    let n = c.count()?;
    if binary {
        c.line();
        c.binary(false, |b| {
            raw.points.reserve(capacity(n, b.data.len(), 28));
            for _ in 0..n {
                let t = b.i32()? as i64;
                let p = DVec3::new(b.f64()?, b.f64()?, b.f64()?);
                raw.node(t, p);
            }
            Ok(())
        })
    } else {
        raw.points.reserve(capacity(n, c.left(), 8));
        for _ in 0..n {
            let t = c.int()?;
            let p = DVec3::new(c.float()?, c.float()?, c.float()?);
            raw.node(t, p);
        }
        Ok(())
    }
}

fn elements_v2(c: &mut TextCursor, binary: bool, raw: &mut Raw) -> Result<(), ReadError> {
    let n = c.count()?;
    let unknown = |ty: i64| ReadError(format!("Gmsh element type {ty} is not known to blk"));
    if binary {
        c.line();
        c.binary(false, |b: &mut Bytes| {
            let mut done = 0usize;
            while done < n {
                let ty = b.i32()? as i64;
                let count = b.i32()?.max(0) as usize;
                let ntags = b.i32()?.max(0) as usize;
                let k = nodes_of(ty).ok_or_else(|| unknown(ty))?;
                if count == 0 {
                    return bad("an element block of no elements");
                }
                for _ in 0..count {
                    b.i32()?;
                    let tags: Vec<i64> = (0..ntags)
                        .map(|_| b.i32().map(i64::from))
                        .collect::<Result<_, _>>()?;
                    let nodes: Vec<i64> = (0..k)
                        .map(|_| b.i32().map(i64::from))
                        .collect::<Result<_, _>>()?;
                    raw.element(ty, tags.first().copied().unwrap_or(0), nodes);
                }
                done += count;
            }
            Ok(())
        })
    } else {
        for _ in 0..n {
            c.int()?;
            let ty = c.int()?;
            let ntags = c.count()?;
            let tags: Vec<i64> = (0..ntags).map(|_| c.int()).collect::<Result<_, _>>()?;
            let k = nodes_of(ty).ok_or_else(|| unknown(ty))?;
            let nodes: Vec<i64> = (0..k).map(|_| c.int()).collect::<Result<_, _>>()?;
            raw.element(ty, tags.first().copied().unwrap_or(0), nodes);
        }
        Ok(())
    }
}
