//! Gmsh MSH 4.1 (`.msh`), ASCII (default) or binary (little-endian,
//! `size_t` = 8 bytes). Physical groups: one 1D group per boundary name
//! (all its line elements, whatever block edge they come from; unnamed
//! boundary in the default patch) and one 2D group per sub-block (named by
//! the sub-block, its quads). Physical tags are unique over both
//! dimensions: boundary names first (1..), then sub-blocks. Geometric
//! entities: one curve per boundary run (k+1, tagged with its name's
//! group) and one surface per sub-block (g+1); all nodes
//! are listed in surface entity 1. Node tags are node id + 1, quad element
//! tags cell index + 1, line elements follow.

use super::{Chunked, Output};
use glam::DVec2;
use std::io::{self, Write};

fn bbox(pts: impl Iterator<Item = DVec2>) -> [f64; 6] {
    let mut lo = DVec2::splat(f64::INFINITY);
    let mut hi = DVec2::splat(f64::NEG_INFINITY);
    for p in pts {
        lo = lo.min(p);
        hi = hi.max(p);
    }
    if lo.x > hi.x {
        return [0.0; 6];
    }
    [lo.x, lo.y, 0.0, hi.x, hi.y, 0.0]
}

fn quoted(name: &str) -> String {
    name.replace('"', "'")
}

struct Writer<'w> {
    w: &'w mut dyn Write,
    binary: bool,
    /// Reused ASCII line buffer.
    line: Vec<u8>,
}

/// Decimal digits of `x`, appended.
fn push_u64(out: &mut Vec<u8>, mut x: u64) {
    let mut digits = [0u8; 20];
    let mut i = digits.len();
    loop {
        i -= 1;
        digits[i] = b'0' + (x % 10) as u8;
        x /= 10;
        if x == 0 {
            break;
        }
    }
    out.extend_from_slice(&digits[i..]);
}

impl Writer<'_> {
    fn i32s(&mut self, xs: &[i32]) -> io::Result<()> {
        if self.binary {
            for x in xs {
                self.w.write_all(&x.to_le_bytes())?;
            }
            Ok(())
        } else {
            self.ascii_list(xs, |line, &x| {
                if x < 0 {
                    line.push(b'-');
                }
                push_u64(line, u64::from(x.unsigned_abs()));
            })
        }
    }
    fn u64s(&mut self, xs: &[u64]) -> io::Result<()> {
        if self.binary {
            for x in xs {
                self.w.write_all(&x.to_le_bytes())?;
            }
            Ok(())
        } else {
            self.ascii_list(xs, |line, &x| push_u64(line, x))
        }
    }
    /// Space-separated items formatted into one reused buffer (no string
    /// per number: the ASCII writer's cost was the allocations).
    fn ascii_list<T>(
        &mut self,
        xs: &[T],
        mut item: impl FnMut(&mut Vec<u8>, &T),
    ) -> io::Result<()> {
        let mut line = std::mem::take(&mut self.line);
        line.clear();
        for (i, x) in xs.iter().enumerate() {
            if i > 0 {
                line.push(b' ');
            }
            item(&mut line, x);
        }
        let r = self.w.write_all(&line);
        self.line = line;
        r
    }
    /// The tags 1..=np and the coordinates of a `$Nodes` entity block,
    /// streamed in chunks: no tag or coordinate array beside the mesh.
    fn node_block(&mut self, np: u64, points: impl Iterator<Item = [f64; 3]>) -> io::Result<()> {
        if self.binary {
            let mut c = Chunked::new(self.w);
            for t in 1..=np {
                c.put(&t.to_le_bytes())?;
            }
            for p in points {
                let mut rec = [0u8; 24];
                for (k, v) in p.iter().enumerate() {
                    rec[8 * k..8 * k + 8].copy_from_slice(&v.to_le_bytes());
                }
                c.put(&rec)?;
            }
            return c.finish();
        }
        self.ascii_rows(1..=np, push_u64)?;
        let mut f = ryu::Buffer::new();
        self.ascii_rows(points, |b, p| {
            for (k, v) in p.iter().enumerate() {
                if k > 0 {
                    b.push(b' ');
                }
                b.extend_from_slice(f.format(*v).as_bytes());
            }
        })
    }
    /// ASCII rows, one per item, collected into chunks of
    /// [`super::CHUNK`] bytes before each write (the bulk sections: node
    /// tags, coordinates, elements).
    fn ascii_rows<T>(
        &mut self,
        items: impl Iterator<Item = T>,
        mut row: impl FnMut(&mut Vec<u8>, T),
    ) -> io::Result<()> {
        let mut buf: Vec<u8> = Vec::with_capacity(super::CHUNK + 256);
        for item in items {
            row(&mut buf, item);
            buf.push(b'\n');
            if buf.len() >= super::CHUNK {
                self.w.write_all(&buf)?;
                buf.clear();
            }
        }
        self.w.write_all(&buf)
    }
    /// Ends an ASCII line (no-op in binary).
    fn eol(&mut self) -> io::Result<()> {
        if self.binary {
            Ok(())
        } else {
            self.w.write_all(b"\n")
        }
    }
    /// Separator between items on one ASCII line (no-op in binary).
    fn sep(&mut self) -> io::Result<()> {
        if self.binary {
            Ok(())
        } else {
            self.w.write_all(b" ")
        }
    }
    fn f64s(&mut self, xs: &[f64]) -> io::Result<()> {
        if self.binary {
            for x in xs {
                self.w.write_all(&x.to_le_bytes())?;
            }
            Ok(())
        } else {
            // the shortest text that reads back as the same f64 (ryu)
            let mut buf = ryu::Buffer::new();
            self.ascii_list(xs, |line, &x| {
                line.extend_from_slice(buf.format(x).as_bytes());
            })
        }
    }
    fn section_end(&mut self, name: &str) -> io::Result<()> {
        if self.binary {
            writeln!(self.w)?;
        }
        writeln!(self.w, "$End{name}")
    }
}

pub fn write_msh(w: &mut dyn Write, out: &Output, binary: bool) -> io::Result<()> {
    let m = out.mesh;
    let nb = m.boundary.len();
    let ng = m.grids.len();
    let patches = out.patches();
    let npg = patches.patches().len();
    writeln!(w, "$MeshFormat")?;
    if binary {
        writeln!(w, "4.1 1 8")?;
        w.write_all(&1i32.to_le_bytes())?;
        writeln!(w)?;
    } else {
        writeln!(w, "4.1 0 8")?;
    }
    writeln!(w, "$EndMeshFormat")?;
    writeln!(w, "$PhysicalNames")?;
    writeln!(w, "{}", npg + ng)?;
    for (k, p) in patches.patches().iter().enumerate() {
        writeln!(w, "1 {} \"{}\"", k + 1, quoted(&p.name))?;
    }
    for (g, grid) in m.grids.iter().enumerate() {
        writeln!(w, "2 {} \"{}\"", npg + g + 1, quoted(&grid.name))?;
    }
    writeln!(w, "$EndPhysicalNames")?;

    let mut x = Writer {
        w,
        binary,
        line: Vec::new(),
    };
    writeln!(x.w, "$Entities")?;
    x.u64s(&[0, nb as u64, ng as u64, 0])?;
    x.eol()?;
    for (k, e) in m.boundary.iter().enumerate() {
        x.i32s(&[k as i32 + 1])?;
        x.sep()?;
        x.f64s(&bbox(e.nodes.iter().map(|&n| m.nodes[n as usize])))?;
        x.sep()?;
        x.u64s(&[1])?;
        x.sep()?;
        x.i32s(&[patches.run_patch[k] as i32 + 1])?;
        x.sep()?;
        x.u64s(&[0])?;
        x.eol()?;
    }
    for (g, grid) in m.grids.iter().enumerate() {
        x.i32s(&[g as i32 + 1])?;
        x.sep()?;
        x.f64s(&bbox(grid.nodes.iter().map(|&n| m.nodes[n as usize])))?;
        x.sep()?;
        x.u64s(&[1])?;
        x.sep()?;
        x.i32s(&[(npg + g) as i32 + 1])?;
        x.sep()?;
        x.u64s(&[0])?;
        x.eol()?;
    }
    x.section_end("Entities")?;

    let np = m.nodes.len() as u64;
    writeln!(x.w, "$Nodes")?;
    x.u64s(&[1, np, 1.min(np), np])?;
    x.eol()?;
    x.i32s(&[2, 1, 0])?;
    x.sep()?;
    x.u64s(&[np])?;
    x.eol()?;
    x.node_block(np, m.nodes.iter().map(|p| [p.x, p.y, 0.0]))?;
    x.section_end("Nodes")?;

    let nlines: usize = m
        .boundary
        .iter()
        .map(|e| e.nodes.len().saturating_sub(1))
        .sum();
    let ne = (m.cells.len() + nlines) as u64;
    writeln!(x.w, "$Elements")?;
    x.u64s(&[(ng + nb) as u64, ne, 1.min(ne), ne])?;
    x.eol()?;
    for (g, grid) in m.grids.iter().enumerate() {
        let n = (grid.dims[0] * grid.dims[1]) as usize;
        x.i32s(&[2, g as i32 + 1, 3])?;
        x.sep()?;
        x.u64s(&[n as u64])?;
        x.eol()?;
        let cells = &m.cells[grid.first_cell..grid.first_cell + n];
        if binary {
            let mut ch = Chunked::new(x.w);
            for (c, q) in (grid.first_cell as u64 + 1..).zip(cells) {
                let mut rec = [0u8; 40];
                rec[..8].copy_from_slice(&c.to_le_bytes());
                for k in 0..4 {
                    rec[8 + 8 * k..16 + 8 * k].copy_from_slice(&(q[k] as u64 + 1).to_le_bytes());
                }
                ch.put(&rec)?;
            }
            ch.finish()?;
        } else {
            x.ascii_rows((grid.first_cell as u64 + 1..).zip(cells), |b, (c, q)| {
                push_u64(b, c);
                for &v in q {
                    b.push(b' ');
                    push_u64(b, u64::from(v) + 1);
                }
            })?;
        }
    }
    let mut tag = m.cells.len() as u64;
    for (k, e) in m.boundary.iter().enumerate() {
        x.i32s(&[1, k as i32 + 1, 1])?;
        x.sep()?;
        x.u64s(&[e.nodes.len().saturating_sub(1) as u64])?;
        x.eol()?;
        if binary {
            let mut ch = Chunked::new(x.w);
            for s in e.nodes.windows(2) {
                tag += 1;
                let mut rec = [0u8; 24];
                rec[..8].copy_from_slice(&tag.to_le_bytes());
                rec[8..16].copy_from_slice(&(s[0] as u64 + 1).to_le_bytes());
                rec[16..].copy_from_slice(&(s[1] as u64 + 1).to_le_bytes());
                ch.put(&rec)?;
            }
            ch.finish()?;
        } else {
            for s in e.nodes.windows(2) {
                tag += 1;
                x.u64s(&[tag, s[0] as u64 + 1, s[1] as u64 + 1])?;
                x.eol()?;
            }
        }
    }
    x.section_end("Elements")?;
    Ok(())
}

/// Gmsh MSH 4.1 for hexes (element type 5): one volume entity and 3D
/// physical group per sub-block (named by it), all nodes in volume 1; one
/// surface entity and 2D physical group per boundary name (its boundary
/// quads, type 3, normals pointing out). Physical tags: boundary names
/// 1.., then sub-blocks; element tags: hexes 1.., then boundary quads.
pub fn write_msh_hex(w: &mut dyn Write, out: &super::HexOutput, binary: bool) -> io::Result<()> {
    let m = out.mesh;
    let ng = m.grids.len();
    let pm = super::polymesh::boundary_of_hexes(out).map_err(io::Error::other)?;
    let nb = pm.patches.len();
    writeln!(w, "$MeshFormat")?;
    if binary {
        writeln!(w, "4.1 1 8")?;
        w.write_all(&1i32.to_le_bytes())?;
        writeln!(w)?;
    } else {
        writeln!(w, "4.1 0 8")?;
    }
    writeln!(w, "$EndMeshFormat")?;
    writeln!(w, "$PhysicalNames")?;
    writeln!(w, "{}", nb + ng)?;
    for (k, p) in pm.patches.iter().enumerate() {
        writeln!(w, "2 {} \"{}\"", k + 1, quoted(&p.name))?;
    }
    for (g, grid) in m.grids.iter().enumerate() {
        writeln!(w, "3 {} \"{}\"", nb + g + 1, quoted(&grid.name))?;
    }
    writeln!(w, "$EndPhysicalNames")?;
    let bbox3 = |ids: &[u32]| -> [f64; 6] {
        let mut lo = glam::DVec3::splat(f64::INFINITY);
        let mut hi = glam::DVec3::splat(f64::NEG_INFINITY);
        for &n in ids {
            let p = m.nodes[n as usize];
            lo = lo.min(p);
            hi = hi.max(p);
        }
        if lo.x > hi.x {
            return [0.0; 6];
        }
        [lo.x, lo.y, lo.z, hi.x, hi.y, hi.z]
    };
    let mut x = Writer {
        w,
        binary,
        line: Vec::new(),
    };
    writeln!(x.w, "$Entities")?;
    x.u64s(&[0, 0, nb as u64, ng as u64])?;
    x.eol()?;
    for (k, &(start, n)) in pm.ranges.iter().enumerate() {
        let ids: Vec<u32> = pm.faces[start..start + n]
            .iter()
            .flatten()
            .copied()
            .collect();
        x.i32s(&[k as i32 + 1])?;
        x.sep()?;
        x.f64s(&bbox3(&ids))?;
        x.sep()?;
        x.u64s(&[1])?;
        x.sep()?;
        x.i32s(&[k as i32 + 1])?;
        x.sep()?;
        x.u64s(&[0])?;
        x.eol()?;
    }
    for (g, grid) in m.grids.iter().enumerate() {
        x.i32s(&[g as i32 + 1])?;
        x.sep()?;
        x.f64s(&bbox3(&grid.nodes))?;
        x.sep()?;
        x.u64s(&[1])?;
        x.sep()?;
        x.i32s(&[(nb + g) as i32 + 1])?;
        x.sep()?;
        x.u64s(&[0])?;
        x.eol()?;
    }
    x.section_end("Entities")?;
    let np = m.nodes.len() as u64;
    writeln!(x.w, "$Nodes")?;
    x.u64s(&[1, np, 1.min(np), np])?;
    x.eol()?;
    x.i32s(&[3, 1, 0])?;
    x.sep()?;
    x.u64s(&[np])?;
    x.eol()?;
    x.node_block(np, m.nodes.iter().map(|p| [p.x, p.y, p.z]))?;
    x.section_end("Nodes")?;
    let nq: usize = pm.ranges.iter().map(|r| r.1).sum();
    let ne = (m.cells.len() + nq) as u64;
    writeln!(x.w, "$Elements")?;
    x.u64s(&[(ng + nb) as u64, ne, 1.min(ne), ne])?;
    x.eol()?;
    for (g, grid) in m.grids.iter().enumerate() {
        let n = grid.dims.iter().map(|&d| d as usize).product::<usize>();
        x.i32s(&[3, g as i32 + 1, 5])?;
        x.sep()?;
        x.u64s(&[n as u64])?;
        x.eol()?;
        if binary {
            let mut ch = Chunked::new(x.w);
            for c in grid.first_cell..grid.first_cell + n {
                let q = m.cells[c];
                let mut rec = [0u8; 72];
                rec[..8].copy_from_slice(&(c as u64 + 1).to_le_bytes());
                for k in 0..8 {
                    rec[8 + 8 * k..16 + 8 * k].copy_from_slice(&(q[k] as u64 + 1).to_le_bytes());
                }
                ch.put(&rec)?;
            }
            ch.finish()?;
            continue;
        }
        x.ascii_rows(grid.first_cell..grid.first_cell + n, |b, c| {
            push_u64(b, c as u64 + 1);
            for &v in &m.cells[c] {
                b.push(b' ');
                push_u64(b, u64::from(v) + 1);
            }
        })?;
    }
    let mut tag = m.cells.len() as u64;
    for (k, &(start, n)) in pm.ranges.iter().enumerate() {
        x.i32s(&[2, k as i32 + 1, 3])?;
        x.sep()?;
        x.u64s(&[n as u64])?;
        x.eol()?;
        for f in &pm.faces[start..start + n] {
            tag += 1;
            x.u64s(&[
                tag,
                f[0] as u64 + 1,
                f[1] as u64 + 1,
                f[2] as u64 + 1,
                f[3] as u64 + 1,
            ])?;
            x.eol()?;
        }
    }
    x.section_end("Elements")?;
    Ok(())
}
