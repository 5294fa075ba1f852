//! Gmsh MSH 4.1 (`.msh`), ASCII (default) or binary (little-endian,
//! `size_t` = 8 bytes). Physical groups: one boundary group per boundary
//! name (2D: dimension 1, its line elements; 3D: dimension 2, its boundary
//! quads, normals pointing out; whatever block they come from, unnamed
//! boundary in the default patch) and one group per sub-block (dimension
//! 2 or 3, named by the sub-block, its quads or hexes). Physical tags are
//! unique over both dimensions: boundary names first (1..), then
//! sub-blocks. Geometric entities: one boundary entity per boundary group
//! of [`super::view::Facets`] (2D: a curve per boundary run, 3D: a surface
//! per boundary name), tagged with its name's group, and one surface or
//! volume per sub-block (g+1); all nodes are listed in entity 1 of the
//! mesh's dimension. Node tags are node id + 1, cell element tags cell
//! index + 1 (element type 3 = quad, 5 = hex), boundary elements follow
//! (type 1 = line, 3 = quad).

use super::view::{CellKind, MeshView};
use super::Chunked;
use glam::DVec3;
use std::io::{self, Write};

fn bbox(pts: impl Iterator<Item = DVec3>) -> [f64; 6] {
    let mut lo = DVec3::splat(f64::INFINITY);
    let mut hi = DVec3::splat(f64::NEG_INFINITY);
    for p in pts {
        lo = lo.min(p);
        hi = hi.max(p);
    }
    if lo.x > hi.x {
        return [0.0; 6];
    }
    [lo.x, lo.y, lo.z, hi.x, hi.y, hi.z]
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

/// Decimal digits of `x`, appended (the polyMesh writer's label writer,
/// its end byte taken off again).
fn push_u64(out: &mut Vec<u8>, x: u64) {
    super::chunk::push_label(out, x, b' ');
    out.pop();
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
        self.ascii_rows(points, |b, p| {
            let mut f = ryu::Buffer::new();
            for (k, v) in p.iter().enumerate() {
                if k > 0 {
                    b.push(b' ');
                }
                b.extend_from_slice(f.format(*v).as_bytes());
            }
        })
    }
    /// ASCII rows, one per item, formatted in batches on the worker
    /// threads (formatting numbers is most of an ASCII writer's time) and
    /// written in order while the next batches are formatted: the same
    /// bytes as one thread would write.
    fn ascii_rows<T: Send>(
        &mut self,
        mut items: impl Iterator<Item = T>,
        row: impl Fn(&mut Vec<u8>, T) + Sync,
    ) -> io::Result<()> {
        use rayon::prelude::*;
        // rows per batch (0.25–2.4 MB of text: most batches go past the
        // file's buffer without a copy), batches formatted together
        const ROWS: usize = 32_768;
        let threads = rayon::current_num_threads().max(1);
        let format = |batch: Vec<T>| {
            // room for the longest row (three shortest f64s) at once
            let mut buf = Vec::with_capacity(batch.len() * 80);
            for item in batch {
                row(&mut buf, item);
                buf.push(b'\n');
            }
            buf
        };
        let mut take_group = || -> Vec<Vec<T>> {
            (0..2 * threads)
                .map(|_| items.by_ref().take(ROWS).collect::<Vec<T>>())
                .filter(|b| !b.is_empty())
                .collect()
        };
        let mut done: Vec<Vec<u8>> = Vec::new();
        loop {
            let group = take_group();
            if group.is_empty() {
                break;
            }
            // the writer stays on this thread (it need not be Send)
            let w = &mut *self.w;
            let mut next = Vec::new();
            rayon::in_place_scope(|scope| {
                scope.spawn(|_| next = group.into_par_iter().map(&format).collect());
                done.iter().try_for_each(|b| w.write_all(b))
            })?;
            done = next;
        }
        done.iter().try_for_each(|b| self.w.write_all(b))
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

/// Elements of one entity block: tags from `first_tag`, node ids + 1.
fn elements<'c>(
    x: &mut Writer,
    first_tag: u64,
    cells: impl Iterator<Item = &'c [u32]>,
) -> io::Result<()> {
    if x.binary {
        let mut ch = Chunked::new(x.w);
        let mut rec = [0u8; 72];
        for (tag, q) in (first_tag..).zip(cells) {
            rec[..8].copy_from_slice(&tag.to_le_bytes());
            for (k, &v) in q.iter().enumerate() {
                rec[8 + 8 * k..16 + 8 * k].copy_from_slice(&(u64::from(v) + 1).to_le_bytes());
            }
            ch.put_slice(&rec[..8 + 8 * q.len()])?;
        }
        return ch.finish();
    }
    x.ascii_rows((first_tag..).zip(cells), |b, (tag, q)| {
        push_u64(b, tag);
        for &v in q {
            b.push(b' ');
            push_u64(b, u64::from(v) + 1);
        }
    })
}

/// One line of `$Entities`: tag, bounding box, its physical group.
fn entity(x: &mut Writer, tag: usize, bounds: [f64; 6], group: usize) -> io::Result<()> {
    x.i32s(&[tag as i32 + 1])?;
    x.sep()?;
    x.f64s(&bounds)?;
    x.sep()?;
    x.u64s(&[1])?;
    x.sep()?;
    x.i32s(&[group as i32 + 1])?;
    x.sep()?;
    x.u64s(&[0])?;
    x.eol()
}

pub fn write_msh(w: &mut dyn Write, v: &MeshView, binary: bool) -> io::Result<()> {
    let b = v.boundary()?;
    let dim = v.dim() as i32;
    let (cell_type, facet_type) = match v.kind() {
        CellKind::Quad => (3, 1),
        CellKind::Hex => (5, 3),
    };
    let nb = b.groups.len();
    let ng = v.zone_count();
    let npg = b.patches.len();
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
    for (k, p) in b.patches.iter().enumerate() {
        writeln!(w, "{} {} \"{}\"", dim - 1, k + 1, quoted(&p.name))?;
    }
    for (g, zone) in v.zones().enumerate() {
        writeln!(w, "{dim} {} \"{}\"", npg + g + 1, quoted(zone.name))?;
    }
    writeln!(w, "$EndPhysicalNames")?;

    let mut x = Writer {
        w,
        binary,
        line: Vec::new(),
    };
    writeln!(x.w, "$Entities")?;
    let mut counts = [0u64; 4];
    counts[dim as usize - 1] = nb as u64;
    counts[dim as usize] = ng as u64;
    x.u64s(&counts)?;
    x.eol()?;
    for (k, &(patch, start, n)) in b.groups.iter().enumerate() {
        let nodes = &b.nodes[b.arity * start..b.arity * (start + n)];
        let bounds = bbox(nodes.iter().map(|&n| v.point(n as usize)));
        entity(&mut x, k, bounds, patch)?;
    }
    for (g, zone) in v.zones().enumerate() {
        let bounds = bbox(zone.nodes.iter().map(|&n| v.point(n as usize)));
        entity(&mut x, g, bounds, npg + g)?;
    }
    x.section_end("Entities")?;

    let np = v.point_count() as u64;
    writeln!(x.w, "$Nodes")?;
    x.u64s(&[1, np, 1.min(np), np])?;
    x.eol()?;
    x.i32s(&[dim, 1, 0])?;
    x.sep()?;
    x.u64s(&[np])?;
    x.eol()?;
    x.node_block(np, v.points().map(|p| [p.x, p.y, p.z]))?;
    x.section_end("Nodes")?;

    let ne = (v.cell_count() + b.len()) as u64;
    writeln!(x.w, "$Elements")?;
    x.u64s(&[(ng + nb) as u64, ne, 1.min(ne), ne])?;
    x.eol()?;
    for (g, zone) in v.zones().enumerate() {
        x.i32s(&[dim, g as i32 + 1, cell_type])?;
        x.sep()?;
        x.u64s(&[zone.cell_count() as u64])?;
        x.eol()?;
        elements(
            &mut x,
            zone.first_cell as u64 + 1,
            zone.cells().map(|c| v.cell(c)),
        )?;
    }
    let mut tag = v.cell_count() as u64;
    for (k, &(_, start, n)) in b.groups.iter().enumerate() {
        x.i32s(&[dim - 1, k as i32 + 1, facet_type])?;
        x.sep()?;
        x.u64s(&[n as u64])?;
        x.eol()?;
        elements(&mut x, tag + 1, (start..start + n).map(|f| b.facet(f)))?;
        tag += n as u64;
    }
    x.section_end("Elements")?;
    Ok(())
}
