//! Writers: one file per format, each one function of a [`MeshView`] (the
//! mesh, 2D or 3D, its sub-blocks, boundary and summary) into `impl Write`. All writers are deterministic (no
//! timestamps, fixed number formatting). Files are written to a temporary
//! name beside the target and renamed when complete, so a failed write
//! leaves the previous file untouched and no partial file behind.

pub mod csv;
pub mod family;
pub mod foam;
pub mod inp;
pub mod json;
pub mod msh;
pub mod plot3d;
pub mod polymesh;
pub mod svg;
pub mod view;
pub mod vtk;
pub mod vtu;

use crate::boundary::BoundaryNames;
use crate::build::{BlockSpec, Built};
use std::collections::BTreeSet;
use std::fmt;
use std::io::{self, BufWriter, Write};
use std::path::{Component, Path, PathBuf};
pub use view::MeshView;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Vtk,
    Vtu,
    Msh,
    Inp,
    Plot3d,
    Foam,
    PolyMesh,
    Svg,
    Csv,
    Json,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Encoding {
    Default,
    Ascii,
    Binary,
    /// SVG only: every element drawn, however many (by default a picture
    /// of more than [`svg::MAX_DRAWN_ELEMENTS`] elements draws the blocking
    /// and says that the element lines are left out).
    Full,
}

impl Encoding {
    pub fn checked(self, format: Format) -> Result<Encoding, String> {
        if self == Encoding::Binary && !format.has_binary() {
            Err(format!("the {} format has no binary form", format.name()))
        } else if self == Encoding::Full && format != Format::Svg {
            Err(format!(
                "`full` is for SVG pictures (every element drawn), not for {}",
                format.name()
            ))
        } else {
            Ok(self)
        }
    }
}

#[derive(Debug)]
pub struct UnknownFormat(String);

impl fmt::Display for UnknownFormat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "unknown output format for {:?}", self.0)
    }
}

impl Format {
    pub const SUPPORTED: &'static [&'static str] = &[
        ".vtk (legacy VTK; ascii default, binary)",
        ".vtu (VTK XML; binary default = appended raw, ascii)",
        ".msh (Gmsh 4.1; ascii default, binary)",
        ".inp (Abaqus, ascii)",
        ".xyz (Plot3D multi-block 2D; ascii default, binary) + .xyz.json interfaces",
        "blockMeshDict (OpenFOAM, ascii)",
        "…/polyMesh (OpenFOAM mesh directory; ascii default, binary)",
        ".svg (picture of blocking and mesh)",
        ".csv (node table id,x,y)",
        ".json (summary)",
    ];

    pub fn from_path(path: &str) -> Result<Format, UnknownFormat> {
        let p = Path::new(path);
        if p.file_name().and_then(|n| n.to_str()) == Some("blockMeshDict") {
            return Ok(Format::Foam);
        }
        if p.file_name().and_then(|n| n.to_str()) == Some("polyMesh") {
            return Ok(Format::PolyMesh);
        }
        let ext = p
            .extension()
            .and_then(|e| e.to_str())
            .map(|e| e.to_ascii_lowercase());
        match ext.as_deref() {
            Some("vtk") => Ok(Format::Vtk),
            Some("vtu") => Ok(Format::Vtu),
            Some("msh") => Ok(Format::Msh),
            Some("inp") => Ok(Format::Inp),
            Some("xyz") => Ok(Format::Plot3d),
            Some("svg") => Ok(Format::Svg),
            Some("csv") => Ok(Format::Csv),
            Some("json") => Ok(Format::Json),
            _ => Err(UnknownFormat(path.to_string())),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Format::Vtk => "legacy VTK",
            Format::Vtu => "VTK XML",
            Format::Msh => "Gmsh",
            Format::Inp => "Abaqus",
            Format::Plot3d => "Plot3D",
            Format::Foam => "OpenFOAM blockMeshDict",
            Format::PolyMesh => "OpenFOAM polyMesh",
            Format::Svg => "SVG",
            Format::Csv => "CSV",
            Format::Json => "JSON",
        }
    }

    pub fn has_binary(self) -> bool {
        matches!(
            self,
            Format::Vtk | Format::Vtu | Format::Msh | Format::Plot3d | Format::PolyMesh
        )
    }

    /// Whether `encoding` means binary for this format.
    pub fn is_binary(self, encoding: Encoding) -> bool {
        match encoding {
            Encoding::Binary => true,
            Encoding::Ascii | Encoding::Full => false,
            Encoding::Default => self == Format::Vtu,
        }
    }
}

#[derive(Debug)]
pub enum PathError {
    Absolute,
    Escapes,
    Empty,
    /// A symbolic link inside the output directory (it could lead outside).
    Symlink(PathBuf),
}

impl fmt::Display for PathError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PathError::Absolute => write!(f, "absolute output paths are refused"),
            PathError::Escapes => write!(
                f,
                "output paths may not leave the output directory with `..`"
            ),
            PathError::Empty => write!(f, "empty output path"),
            PathError::Symlink(p) => write!(
                f,
                "{} is a symbolic link; writes do not follow links inside the output directory",
                p.display()
            ),
        }
    }
}

/// The target file for a script path: inside `out_dir` unless allowed.
pub fn resolve_path(out_dir: &Path, path: &str, allow_outside: bool) -> Result<PathBuf, PathError> {
    let p = Path::new(path);
    if path.is_empty() || p.file_name().is_none() {
        return Err(PathError::Empty);
    }
    if allow_outside {
        return Ok(if p.is_absolute() {
            p.to_path_buf()
        } else {
            out_dir.join(p)
        });
    }
    if p.is_absolute() || p.has_root() {
        return Err(PathError::Absolute);
    }
    for c in p.components() {
        match c {
            Component::ParentDir => return Err(PathError::Escapes),
            Component::Prefix(_) | Component::RootDir => return Err(PathError::Absolute),
            _ => {}
        }
    }
    // the text stays inside; so must the directories it names: no existing
    // component below the output directory may be a link (a missing one is
    // created as a plain directory)
    let mut at = out_dir.to_path_buf();
    for c in p.components() {
        at.push(c);
        match std::fs::symlink_metadata(&at) {
            Ok(m) if m.file_type().is_symlink() => return Err(PathError::Symlink(at)),
            Ok(_) => {}
            Err(_) => break,
        }
    }
    Ok(out_dir.join(p))
}

const TEMP_SUFFIX: &str = ".blk-tmp";

/// The writer's process id in a temporary name `.NAME.PID.RANDOM.blk-tmp`.
fn temp_owner(file_name: &str) -> Option<u32> {
    let stem = file_name.strip_prefix('.')?.strip_suffix(TEMP_SUFFIX)?;
    let mut parts = stem.rsplitn(3, '.');
    let random = parts.next()?;
    let pid = parts.next()?;
    parts.next()?;
    if random.is_empty() || pid.is_empty() || !pid.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    pid.parse().ok()
}

/// Whether process `pid` runs on this machine (`/proc`; where there is no
/// `/proc`, every writer counts as alive and nothing is removed).
fn process_alive(pid: u32) -> bool {
    let proc_dir = Path::new("/proc");
    !proc_dir.join("self").exists() || proc_dir.join(pid.to_string()).exists()
}

/// Removes temporary files of blk's own naming whose writer is no longer
/// running (a run killed mid-write by SIGKILL or SIGTERM leaves one), once
/// per directory and process. Files of live writers and every other file
/// are left alone.
fn remove_stale_temps(dir: &Path) {
    static CLEANED: std::sync::Mutex<BTreeSet<PathBuf>> = std::sync::Mutex::new(BTreeSet::new());
    let key = dir.canonicalize().unwrap_or_else(|_| dir.to_path_buf());
    let first_time = CLEANED.lock().is_ok_and(|mut done| done.insert(key));
    if !first_time {
        return;
    }
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let me = std::process::id();
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(pid) = name.to_str().and_then(temp_owner) else {
            continue;
        };
        let is_file = entry.file_type().is_ok_and(|t| t.is_file());
        if is_file && pid != me && !process_alive(pid) {
            // best effort: another run may remove it at the same time
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

/// A file written completely under a fresh temporary name beside its
/// target, waiting to be renamed into place by [`commit`].
pub struct Staged {
    tmp: tempfile::NamedTempFile,
    target: PathBuf,
}

/// Writes `body` to a temporary file in the target's directory: a random
/// name, created exclusively (never through a planted symlink), flushed and
/// synced. Dropping the result removes the temporary file.
pub fn stage(
    target: &Path,
    body: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> io::Result<Staged> {
    let dir = target
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir)?;
    let name = target
        .file_name()
        .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "no file name"))?;
    remove_stale_temps(dir);
    // a short prefix keeps the temporary name within NAME_MAX for any
    // target name the file system accepts; the process id lets a later run
    // tell a temporary file left by a killed writer from a live one
    let short: String = name.to_string_lossy().chars().take(16).collect();
    let prefix = format!(".{short}.{}.", std::process::id());
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(TEMP_SUFFIX);
    // a new file gets the usual 0666 & !umask (the kernel applies the umask
    // to the mode of an exclusive create), not the temporary file's 0600
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let tmp = builder.tempfile_in(dir)?;
    let mut w = BufWriter::with_capacity(1 << 20, tmp);
    body(&mut w)?;
    w.flush()?;
    let tmp = w.into_inner().map_err(|e| e.into_error())?;
    // an overwritten file keeps its permissions
    if let Ok(meta) = std::fs::symlink_metadata(target) {
        if meta.is_file() {
            std::fs::set_permissions(tmp.path(), meta.permissions())?;
        }
    }
    tmp.as_file().sync_all()?;
    Ok(Staged {
        tmp,
        target: target.to_path_buf(),
    })
}

/// Renames staged files into place, in order. A target that is a symlink
/// is replaced, never followed.
pub fn commit(staged: Vec<Staged>) -> io::Result<()> {
    // what would make a rename fail is checked for all files first, so a
    // set of files (a mesh and its companion, a polyMesh) is replaced
    // together or not at all
    for s in &staged {
        if std::fs::symlink_metadata(&s.target).is_ok_and(|m| m.is_dir()) {
            return Err(io::Error::new(
                io::ErrorKind::AlreadyExists,
                format!("{} is a directory", s.target.display()),
            ));
        }
    }
    for s in staged {
        s.tmp.persist(&s.target).map_err(|e| e.error)?;
    }
    Ok(())
}

/// Writes a file atomically: a temporary file in the same directory, then
/// a rename.
pub fn atomic_write(
    target: &Path,
    body: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> io::Result<()> {
    commit(vec![stage(target, body)?])
}

/// Size of the chunks binary writers assemble before one `write_all`: at
/// least the `BufWriter` capacity of `atomic_write`, so a full chunk goes
/// straight to the file without a second copy.
pub(crate) const CHUNK: usize = 1 << 20;
/// Room for one record beyond a full chunk.
const CHUNK_SLACK: usize = 256;

/// Collects small binary records into `CHUNK`-sized blocks, so big arrays
/// cost one dynamic `write_all` per chunk instead of one per number.
pub(crate) struct Chunked<'w> {
    w: &'w mut dyn Write,
    buf: Vec<u8>,
}

impl<'w> Chunked<'w> {
    pub(crate) fn new(w: &'w mut dyn Write) -> Self {
        Chunked {
            w,
            buf: Vec::with_capacity(CHUNK + CHUNK_SLACK),
        }
    }
    /// Appends one record (small, at most a few dozen bytes); a chunk is
    /// passed on once it holds at least `CHUNK` bytes.
    /// (A fixed-size record, so the copy is inlined, not a memcpy call.)
    #[inline(always)]
    pub(crate) fn put<const N: usize>(&mut self, bytes: &[u8; N]) -> io::Result<()> {
        self.buf.extend_from_slice(bytes);
        if self.buf.len() >= CHUNK {
            self.flush_chunk()?;
        }
        Ok(())
    }
    /// Appends a record of any length (a cell of 4 or 8 ids).
    #[inline]
    pub(crate) fn put_slice(&mut self, bytes: &[u8]) -> io::Result<()> {
        self.buf.extend_from_slice(bytes);
        if self.buf.len() >= CHUNK {
            self.flush_chunk()?;
        }
        Ok(())
    }
    #[cold]
    #[inline(never)]
    fn flush_chunk(&mut self) -> io::Result<()> {
        self.w.write_all(&self.buf)?;
        self.buf.clear();
        Ok(())
    }
    /// Writes what is left; the inner writer is then free again.
    pub(crate) fn finish(mut self) -> io::Result<()> {
        self.w.write_all(&self.buf)?;
        self.buf.clear();
        Ok(())
    }
}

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
        Format::PolyMesh | Format::Foam | Format::Json | Format::Svg | Format::Csv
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

/// Element count above which a progress bar is shown (when stderr is a terminal).
pub const PROGRESS_ELEMENTS: usize = 1_000_000;

/// Counts bytes into a progress spinner.
struct Progress<'w> {
    inner: &'w mut dyn Write,
    bar: indicatif::ProgressBar,
}

impl Write for Progress<'_> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let n = self.inner.write(buf)?;
        self.bar.inc(n as u64);
        Ok(n)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.inner.flush()
    }
}

fn progress_bar(target: &Path, elements: usize) -> Option<indicatif::ProgressBar> {
    use std::io::IsTerminal;
    if elements <= PROGRESS_ELEMENTS || !io::stderr().is_terminal() {
        return None;
    }
    let bar = indicatif::ProgressBar::new_spinner();
    let style =
        indicatif::ProgressStyle::with_template("{spinner} {msg} {bytes} ({bytes_per_sec})")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner());
    bar.set_style(style);
    bar.set_message(format!("writing {}", target.display()));
    Some(bar)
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
    check_kinds(format, &mut v.patch_list().iter())?;
    if format == Format::Foam && v.kind() == view::CellKind::Quad {
        // blockMesh would fail on the same cyclic or empty patches
        polymesh::from_view(v, true).map_err(io::Error::other)?;
    }
    if format == Format::PolyMesh {
        let pm = polymesh::from_view(v, true).map_err(io::Error::other)?;
        let note = format!("blkmesh {}", v.name);
        return polymesh::write_dir(target, &pm, format.is_binary(encoding), &note);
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
    commit(staged)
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

    #[test]
    fn formats_from_paths() {
        let cases = [
            ("a.vtk", Format::Vtk),
            ("a.VTU", Format::Vtu),
            ("mesh.msh", Format::Msh),
            ("a.inp", Format::Inp),
            ("mesh.xyz", Format::Plot3d),
            ("blockMeshDict", Format::Foam),
            ("case/system/blockMeshDict", Format::Foam),
            ("x.svg", Format::Svg),
            ("x.csv", Format::Csv),
            ("x.json", Format::Json),
        ];
        for (p, f) in cases {
            assert_eq!(Format::from_path(p).ok(), Some(f), "{p}");
        }
        assert!(Format::from_path("x.stl").is_err());
        assert!(Format::from_path("blockMeshDict.bak").is_err());
        assert!(Encoding::Binary.checked(Format::Inp).is_err());
        assert!(Encoding::Binary.checked(Format::Msh).is_ok());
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
    fn temporary_names_carry_their_writer() {
        assert_eq!(temp_owner(".x.vtk.123.AbC9zq.blk-tmp"), Some(123));
        assert_eq!(temp_owner(".a.b.c.7.q.blk-tmp"), Some(7));
        for other in [
            "x.vtk.123.AbC9zq.blk-tmp",
            ".x.vtk.12a.AbC9zq.blk-tmp",
            ".x.vtk.123..blk-tmp",
            ".123.blk-tmp",
            ".x.vtk.123.AbC9zq.tmp",
        ] {
            assert_eq!(temp_owner(other), None, "{other}");
        }
        assert!(process_alive(std::process::id()));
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
