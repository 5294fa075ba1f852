//! Writers: one file per format, each one function of a [`MeshView`] (the
//! mesh, 2D or 3D, its sub-blocks, boundary and summary) into `impl Write`. All writers are deterministic (no
//! timestamps, fixed number formatting). Files are written to a temporary
//! name beside the target and renamed when complete, so a failed write
//! leaves the previous file untouched and no partial file behind.

mod atomic;
mod chunk;
pub mod csv;
pub mod family;
pub mod foam;
mod format;
pub mod inp;
pub mod json;
pub mod msh;
mod path;
pub mod plot3d;
pub mod png;
pub mod polymesh;
mod progress;
pub mod pvtu;
pub mod svg;
pub mod view;
pub mod vtk;
pub mod vtu;

pub use atomic::{atomic_write, commit, stage, Staged};
pub(crate) use chunk::Chunked;
pub use format::{Encoding, Format, FormatInfo, Named, UnknownFormat, FORMATS};
pub use path::{resolve_path, PathError};
pub use progress::PROGRESS_ELEMENTS;
pub use svg::{Colour, PictureOptions};
pub use view::MeshView;

use crate::boundary::BoundaryNames;
use crate::build::{BlockSpec, Built};
use progress::{progress_bar, Progress};
use std::fmt;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// A boundary patch type the chosen format cannot carry (periodic pairs
/// exist only in OpenFOAM's formats).
#[derive(Debug)]
pub struct Unsupported(pub String);

impl fmt::Display for Unsupported {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Unsupported {}

/// Cyclic patches only go to polyMesh and blockMeshDict: any other format
/// would silently drop the periodicity.
fn check_kinds(
    format: Format,
    kinds: &mut dyn Iterator<Item = &crate::boundary::Patch>,
) -> io::Result<()> {
    if matches!(
        format,
        Format::PolyMesh | Format::Foam | Format::Json | Format::Svg | Format::Png | Format::Csv
    ) {
        return Ok(());
    }
    for p in kinds {
        if let crate::boundary::PatchKind::Cyclic { partner } = &p.kind {
            return Err(io::Error::other(Unsupported(format!(
                "the {} format cannot express the cyclic pair {:?}–{partner:?}",
                format.name(),
                p.name
            ))));
        }
    }
    Ok(())
}

/// Writes one format's body (a polyMesh is a directory: see
/// [`write_view`]; SVG draws 2D meshes only).
pub fn write_format(
    w: &mut dyn Write,
    format: Format,
    encoding: Encoding,
    v: &MeshView,
) -> io::Result<()> {
    let binary = format.is_binary(encoding);
    match format {
        Format::Vtk => vtk::write_legacy(w, v, binary),
        Format::Vtu => vtu::write_vtu(w, v, binary),
        Format::Msh => msh::write_msh(w, v, binary),
        Format::Inp => inp::write_inp(w, v),
        Format::Plot3d => plot3d::write_xyz(w, v, binary),
        Format::Foam => foam::write_block_mesh_dict(w, v),
        Format::PolyMesh => Err(io::Error::other("a polyMesh is a directory")),
        Format::Svg => svg::write_svg(w, v, encoding == Encoding::Full),
        Format::Png => png::write_png(w, v, encoding == Encoding::Full),
        Format::Csv => csv::write_nodes(w, v),
        Format::Json => json::write_summary(w, v),
    }
}

/// Writes the companion file of `format` (see [`companion_path`]).
fn write_companion(w: &mut dyn Write, format: Format, v: &MeshView) -> io::Result<()> {
    match format {
        Format::Vtk => vtk::write_boundary_legacy(w, &vtu::BoundaryCells::of(v)?),
        Format::Vtu => vtu::write_boundary_vtu(w, &vtu::BoundaryCells::of(v)?),
        Format::Csv => csv::write_boundary(w, &vtu::BoundaryCells::of(v)?),
        _ => plot3d::write_interfaces(w, v),
    }
}

/// The file written beside `target` for formats that have one: Plot3D's
/// interface connectivity `X.xyz.json`, and the boundary names of VTK and
/// CSV files as `X.boundary.vtk` / `.vtu` / `.csv`.
pub fn companion_path(target: &Path, format: Format) -> Option<PathBuf> {
    match format {
        Format::Plot3d => {
            let mut s = target.as_os_str().to_os_string();
            s.push(".json");
            Some(PathBuf::from(s))
        }
        Format::Vtk | Format::Vtu | Format::Csv => {
            let ext = match format {
                Format::Vtk => "vtk",
                Format::Vtu => "vtu",
                _ => "csv",
            };
            Some(target.with_extension(format!("boundary.{ext}")))
        }
        _ => None,
    }
}

/// Writes a 2D block's mesh (see [`write_view`]).
pub fn write_block(
    target: &Path,
    format: Format,
    encoding: Encoding,
    spec: &BlockSpec,
    built: &Built,
    names: &BoundaryNames,
) -> io::Result<()> {
    let mesh = built
        .mesh
        .as_ref()
        .ok_or_else(|| io::Error::other("the block has no mesh"))?;
    write_view(
        target,
        format,
        encoding,
        &MeshView::block(spec, built, mesh, names),
    )
}

/// Everything a hex writer may use (3D results: `box`/`hex` blocks,
/// `pair3d`, extrusions); the evaluator's side of [`MeshView::hexes`].
pub struct HexOutput<'a> {
    pub name: &'a str,
    pub template: &'a str,
    /// External division numbers (the 12 host edges, VTK order) if any.
    pub external: &'a [u32],
    pub internal: &'a [u32],
    pub mesh: &'a crate::mesh::hex::HexMesh,
    pub blocking: &'a crate::blocking::hex::HexBlocking,
    pub positions: &'a [glam::DVec3],
    /// Patch types of names and the default patch.
    pub names: &'a BoundaryNames,
}

impl<'a> HexOutput<'a> {
    pub fn view(&self) -> MeshView<'a> {
        MeshView {
            template: self.template,
            external: self.external,
            internal: self.internal,
            ..MeshView::hexes(
                self.name,
                self.mesh,
                self.blocking,
                self.positions,
                self.names,
            )
        }
    }
}

/// Writes a hex mesh (see [`write_view`]).
pub fn write_hex(
    target: &Path,
    format: Format,
    encoding: Encoding,
    out: &HexOutput,
) -> io::Result<()> {
    write_view(target, format, encoding, &out.view())
}

/// Writes a mesh file atomically, with its companion file if the format
/// has one (renamed together), or a polyMesh directory. A patch type the
/// format cannot carry is refused before anything is written, and so is a
/// 2D mesh blockMesh would refuse (a hex mesh's blockMeshDict builds the
/// polyMesh it takes its patches from, and fails the same way).
pub fn write_view(
    target: &Path,
    format: Format,
    encoding: Encoding,
    v: &MeshView,
) -> io::Result<()> {
    write_view_partitioned(target, format, encoding, v, None).map(|_| ())
}

/// [`write_view`], or with `partitions`: the mesh cut into that many parts
/// (`polymesh::partition`) and written as a decomposed OpenFOAM case
/// (`polymesh::write_decomposed`) or as `.pvtu` + pieces ([`pvtu`]); what
/// was cut is returned for the report. Other formats are refused.
pub fn write_view_partitioned(
    target: &Path,
    format: Format,
    encoding: Encoding,
    v: &MeshView,
    partitions: Option<usize>,
) -> io::Result<Option<polymesh::DecompositionReport>> {
    check_kinds(format, &mut v.patch_list().iter())?;
    if let Some(parts) = partitions {
        return write_partitioned(target, format, encoding, v, parts).map(Some);
    }
    if format == Format::Foam {
        foam::check_block_mesh_dict(v)?;
    }
    if format == Format::Foam && v.kind() == view::CellKind::Quad {
        // blockMesh would fail on the same cyclic or empty patches
        polymesh::from_view(v, true).map_err(io::Error::other)?;
    }
    if format == Format::PolyMesh {
        let note = format!("blkmesh {}", v.name);
        return polymesh::write_view_dir(target, v, format.is_binary(encoding), &note)
            .map(|()| None);
    }
    let bar = progress_bar(target, v.cell_count());
    let mut staged = vec![stage(target, |w| match &bar {
        Some(bar) => {
            let mut p = Progress {
                inner: w,
                bar: bar.clone(),
            };
            write_format(&mut p, format, encoding, v)
        }
        None => write_format(w, format, encoding, v),
    })?];
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    // the companion is renamed together with the main file, or neither is
    if let Some(c) = companion_path(target, format) {
        staged.push(stage(&c, |w| write_companion(w, format, v))?);
    }
    commit(staged).map(|()| None)
}

fn write_partitioned(
    target: &Path,
    format: Format,
    encoding: Encoding,
    v: &MeshView,
    parts: usize,
) -> io::Result<polymesh::DecompositionReport> {
    use polymesh::PartitionError;
    if !format.has_partitions() {
        return Err(io::Error::other(PartitionError::Format {
            format: format.name().to_string(),
        }));
    }
    let partition = polymesh::partition(v, parts).map_err(io::Error::other)?;
    let binary = format.is_binary(encoding);
    if format == Format::PolyMesh {
        let pm = polymesh::from_view(v, true).map_err(io::Error::other)?;
        let note = format!("blkmesh {}", v.name);
        return polymesh::write_decomposed(target, &pm, &partition, binary, &note);
    }
    // .vtu: the pieces, the .pvtu naming them and the boundary companion,
    // renamed together
    let (pvtu, pieces) = pvtu::piece_paths(target, parts);
    let mut staged = Vec::with_capacity(parts + 2);
    for (k, piece) in pieces.iter().enumerate() {
        staged.push(stage(piece, |w| {
            pvtu::write_piece(w, v, &partition, k, binary)
        })?);
    }
    staged.push(stage(&pvtu, |w| pvtu::write_pvtu(w, v, &pieces))?);
    if let Some(c) = companion_path(target, format) {
        staged.push(stage(&c, |w| write_companion(w, format, v))?);
    }
    commit(staged)?;
    // the faces between parts, from the faces of the mesh
    let pm = polymesh::from_view(v, false).map_err(io::Error::other)?;
    let counts = partition.cells_per_part();
    Ok(polymesh::DecompositionReport {
        parts,
        min_cells: counts.iter().copied().min().unwrap_or(0),
        max_cells: counts.iter().copied().max().unwrap_or(0),
        interface_faces: polymesh::interface_faces(&pm, &partition),
    })
}
#[cfg(test)]
mod tests {
    use super::*;
    use crate::build::{build, BlockSpec};
    use crate::edge_mesh::{Distribution, EdgeMesh, Shape};
    use glam::DVec2;

    fn spec() -> BlockSpec {
        let mut edges: Vec<EdgeMesh> = vec![EdgeMesh::default(); 4];
        edges[0].distribution = Distribution::Geometric { ratio: 2.0 };
        edges[2].shape = Shape::Arc {
            through: DVec2::new(1.0, 1.3),
        };
        BlockSpec {
            name: "B".into(),
            corners: vec![
                DVec2::new(0.0, 0.0),
                DVec2::new(2.0, 0.1),
                DVec2::new(1.9, 1.2),
                DVec2::new(0.1, 1.0),
            ],
            edges,
            edge_names: vec!["south".into(), "east".into(), "north".into(), "west".into()],
            edge_named: vec![true; 4],
            divisions: Some(vec![6, 4, 6, 4]),
            refinement: None,
        }
    }

    const ALL: [Format; 9] = [
        Format::Vtk,
        Format::Vtu,
        Format::Msh,
        Format::Inp,
        Format::Plot3d,
        Format::Foam,
        Format::Svg,
        Format::Csv,
        Format::Json,
    ];

    fn render(format: Format, encoding: Encoding) -> Vec<u8> {
        let spec = spec();
        let built = build(&spec, false).expect("builds");
        let mesh = built.mesh.as_ref().expect("mesh");
        let names = BoundaryNames::default();
        let v = MeshView::block(&spec, &built, mesh, &names);
        let mut buf = Vec::new();
        write_format(&mut buf, format, encoding, &v).expect("writes");
        buf
    }

    #[test]
    fn every_format_is_deterministic() {
        for f in ALL {
            let mut encodings = vec![Encoding::Default, Encoding::Ascii];
            if f.has_binary() {
                encodings.push(Encoding::Binary);
            }
            for e in encodings {
                let a = render(f, e);
                let b = render(f, e);
                assert!(!a.is_empty(), "{f:?} {e:?} wrote nothing");
                assert_eq!(a, b, "{f:?} {e:?} differs between two runs");
            }
        }
    }

    #[test]
    fn binary_and_ascii_differ_where_offered() {
        for f in ALL.iter().copied().filter(|f| f.has_binary()) {
            assert_ne!(
                render(f, Encoding::Ascii),
                render(f, Encoding::Binary),
                "{f:?}"
            );
        }
        assert_eq!(
            render(Format::Vtu, Encoding::Default),
            render(Format::Vtu, Encoding::Binary)
        );
        assert_eq!(
            render(Format::Msh, Encoding::Default),
            render(Format::Msh, Encoding::Ascii)
        );
    }

    /// Accepts `limit` bytes, then fails.
    struct FailAfter<'a> {
        inner: &'a mut dyn Write,
        limit: usize,
    }

    impl Write for FailAfter<'_> {
        fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
            if self.limit == 0 {
                return Err(io::Error::other("injected failure"));
            }
            let n = buf.len().min(self.limit);
            self.limit -= n;
            self.inner.write(&buf[..n])
        }
        fn flush(&mut self) -> io::Result<()> {
            self.inner.flush()
        }
    }

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("blk-write-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).expect("scratch dir");
        d
    }

    fn entries(d: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(d)
            .expect("read dir")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn failed_write_keeps_previous_file_and_leaves_no_temp() {
        let d = scratch("fail");
        let target = d.join("mesh.msh");
        std::fs::write(&target, b"previous contents").expect("seed");
        // the body fails after 3 MiB, more than the 1 MiB buffer, so part
        // of the data has reached the temporary file
        let chunk = render(Format::Msh, Encoding::Ascii);
        let r = atomic_write(&target, |w| {
            let mut f = FailAfter {
                inner: w,
                limit: 3 << 20,
            };
            loop {
                f.write_all(&chunk)?;
            }
        });
        assert!(r.is_err());
        assert_eq!(
            std::fs::read(&target).expect("still there"),
            b"previous contents"
        );
        assert_eq!(entries(&d), vec!["mesh.msh".to_string()]);
        // a successful write replaces it and also leaves no temp file
        atomic_write(&target, |w| w.write_all(b"new")).expect("writes");
        assert_eq!(std::fs::read(&target).expect("read"), b"new");
        assert_eq!(entries(&d), vec!["mesh.msh".to_string()]);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn unwritable_targets_fail_cleanly() {
        let d = scratch("unwritable");
        // target is an existing non-empty directory: the rename fails
        let target = d.join("out.vtk");
        std::fs::create_dir(&target).expect("dir");
        std::fs::write(target.join("keep"), b"keep").expect("seed");
        assert!(atomic_write(&target, |w| w.write_all(b"data")).is_err());
        assert_eq!(std::fs::read(target.join("keep")).expect("kept"), b"keep");
        assert_eq!(entries(&d), vec!["out.vtk".to_string()]);
        // parent is a regular file: nothing can be created
        let file = d.join("plain");
        std::fs::write(&file, b"plain").expect("seed");
        assert!(atomic_write(&file.join("x.vtk"), |w| w.write_all(b"data")).is_err());
        assert_eq!(std::fs::read(&file).expect("kept"), b"plain");
        assert_eq!(
            entries(&d),
            vec!["out.vtk".to_string(), "plain".to_string()]
        );
        let _ = std::fs::remove_dir_all(&d);
    }
}
