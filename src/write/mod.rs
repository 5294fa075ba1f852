//! Writers: one file per format, each a function of the block's mesh (and
//! summary) into `impl Write`. All writers are deterministic (no
//! timestamps, fixed number formatting). Files are written to a temporary
//! name beside the target and renamed when complete, so a failed write
//! leaves the previous file untouched and no partial file behind.

pub mod family;
pub mod json;
pub mod vtk;

use crate::build::{BlockSpec, Built};
use crate::mesh::Mesh;
use std::fmt;
use std::io::{self, BufWriter, Write};
use std::path::{Component, Path, PathBuf};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Vtk,
    Json,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Encoding {
    Default,
    Ascii,
    Binary,
}

impl Encoding {
    pub fn checked(self, format: Format) -> Result<Encoding, String> {
        if self == Encoding::Binary && !format.has_binary() {
            Err(format!("the {} format has no binary form", format.name()))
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
    pub const SUPPORTED: &'static [&'static str] = &[".vtk (legacy VTK)", ".json (summary)"];

    pub fn from_path(path: &str) -> Result<Format, UnknownFormat> {
        let ext = Path::new(path)
            .extension()
            .and_then(|e| e.to_str())
            .map(|e| e.to_ascii_lowercase());
        match ext.as_deref() {
            Some("vtk") => Ok(Format::Vtk),
            Some("json") => Ok(Format::Json),
            _ => Err(UnknownFormat(path.to_string())),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Format::Vtk => "legacy VTK",
            Format::Json => "JSON",
        }
    }

    pub fn has_binary(self) -> bool {
        matches!(self, Format::Vtk)
    }
}

#[derive(Debug)]
pub enum PathError {
    Absolute,
    Escapes,
    Empty,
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
    Ok(out_dir.join(p))
}

/// Writes a file atomically: temp file in the same directory, then rename.
pub fn atomic_write(
    target: &Path,
    body: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> io::Result<()> {
    let dir = target
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir)?;
    let name = target
        .file_name()
        .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "no file name"))?;
    let tmp = dir.join(format!(
        ".{}.blk-tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let file = std::fs::File::create(&tmp)?;
        let mut w = BufWriter::with_capacity(1 << 20, file);
        body(&mut w)?;
        w.flush()?;
        let file = w.into_inner().map_err(|e| e.into_error())?;
        file.sync_all()?;
        drop(file);
        std::fs::rename(&tmp, target)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// Everything a writer may use.
pub struct Output<'a> {
    pub spec: &'a BlockSpec,
    pub built: &'a Built,
    pub mesh: &'a Mesh,
}

pub fn write_block(
    target: &Path,
    format: Format,
    encoding: Encoding,
    spec: &BlockSpec,
    built: &Built,
) -> io::Result<()> {
    let mesh = built
        .mesh
        .as_ref()
        .ok_or_else(|| io::Error::other("the block has no mesh"))?;
    let out = Output { spec, built, mesh };
    atomic_write(target, |w| match format {
        Format::Vtk => vtk::write_legacy(w, &out, encoding == Encoding::Binary),
        Format::Json => json::write_summary(w, &out),
    })
}
