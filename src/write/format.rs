//! Which format a path names (`blockMeshDict`, `polyMesh`, or the extension),
//! and the encodings each format offers.

use std::fmt;
use std::path::Path;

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
    Png,
    Csv,
    Json,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Encoding {
    Default,
    Ascii,
    Binary,
    /// SVG only: every element drawn, however many (by default a picture
    /// of more than [`super::svg::MAX_DRAWN_ELEMENTS`] elements draws the blocking
    /// and says that the element lines are left out).
    Full,
}

impl Encoding {
    pub fn checked(self, format: Format) -> Result<Encoding, String> {
        if self == Encoding::Binary && !format.has_binary() {
            Err(format!("the {} format has no binary form", format.name()))
        } else if self == Encoding::Full && !format.is_picture() {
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

/// One output format: how a path names it, what it is called, whether it
/// has a binary form, and the one-line description the `blk::format`
/// help and the README's table show.
#[derive(Debug, Clone, Copy)]
pub struct FormatInfo {
    pub format: Format,
    /// The extension (lower case, without the dot), or the whole file name
    /// (`blockMeshDict`, `polyMesh`).
    pub named_by: Named,
    pub name: &'static str,
    pub binary: bool,
    /// How it is written in a `write` path, and what it holds.
    pub described: &'static str,
}

/// How a path names a format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Named {
    Extension(&'static str),
    FileName(&'static str),
}

const fn info(
    format: Format,
    named_by: Named,
    name: &'static str,
    binary: bool,
    described: &'static str,
) -> FormatInfo {
    FormatInfo {
        format,
        named_by,
        name,
        binary,
        described,
    }
}

/// Every output format, once (variant families have their own formats,
/// `write::family`).
pub const FORMATS: &[FormatInfo] = &[
    info(
        Format::Vtk,
        Named::Extension("vtk"),
        "legacy VTK",
        true,
        ".vtk (legacy VTK; ascii default, binary)",
    ),
    info(
        Format::Vtu,
        Named::Extension("vtu"),
        "VTK XML",
        true,
        ".vtu (VTK XML; binary default = appended raw, ascii)",
    ),
    info(
        Format::Msh,
        Named::Extension("msh"),
        "Gmsh",
        true,
        ".msh (Gmsh 4.1; ascii default, binary)",
    ),
    info(
        Format::Inp,
        Named::Extension("inp"),
        "Abaqus",
        false,
        ".inp (Abaqus, ascii)",
    ),
    info(
        Format::Plot3d,
        Named::Extension("xyz"),
        "Plot3D",
        true,
        ".xyz (Plot3D multi-block 2D; ascii default, binary) + .xyz.json interfaces",
    ),
    info(
        Format::Foam,
        Named::FileName("blockMeshDict"),
        "OpenFOAM blockMeshDict",
        false,
        "blockMeshDict (OpenFOAM, ascii)",
    ),
    info(
        Format::PolyMesh,
        Named::FileName("polyMesh"),
        "OpenFOAM polyMesh",
        true,
        "…/polyMesh (OpenFOAM mesh directory; ascii default, binary)",
    ),
    info(
        Format::Svg,
        Named::Extension("svg"),
        "SVG",
        false,
        ".svg (picture of blocking and mesh)",
    ),
    info(
        Format::Png,
        Named::Extension("png"),
        "PNG",
        false,
        ".png (the .svg picture as pixels)",
    ),
    info(
        Format::Csv,
        Named::Extension("csv"),
        "CSV",
        false,
        ".csv (node table id,x,y)",
    ),
    info(
        Format::Json,
        Named::Extension("json"),
        "JSON",
        false,
        ".json (summary)",
    ),
];

impl Format {
    /// Every format's description, in table order.
    pub fn supported() -> impl Iterator<Item = &'static str> {
        FORMATS.iter().map(|f| f.described)
    }

    fn info(self) -> &'static FormatInfo {
        FORMATS
            .iter()
            .find(|f| f.format == self)
            .expect("every format is in FORMATS")
    }

    pub fn from_path(path: &str) -> Result<Format, UnknownFormat> {
        let p = Path::new(path);
        let file = p.file_name().and_then(|n| n.to_str());
        let ext = p
            .extension()
            .and_then(|e| e.to_str())
            .map(|e| e.to_ascii_lowercase());
        FORMATS
            .iter()
            .find(|f| match f.named_by {
                Named::FileName(n) => file == Some(n),
                Named::Extension(e) => ext.as_deref() == Some(e),
            })
            .map(|f| f.format)
            .ok_or_else(|| UnknownFormat(path.to_string()))
    }

    pub fn name(self) -> &'static str {
        self.info().name
    }

    pub fn has_binary(self) -> bool {
        self.info().binary
    }

    /// Whether the format is written in partitions (`partitions = n`): a
    /// polyMesh with processor directories, a `.vtu` as `.pvtu` + pieces.
    pub fn has_partitions(self) -> bool {
        matches!(self, Format::PolyMesh | Format::Vtu)
    }

    /// Whether the format is a picture (`.svg`, `.png`): picture options
    /// and `full` apply.
    pub fn is_picture(self) -> bool {
        matches!(self, Format::Svg | Format::Png)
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

#[cfg(test)]
mod tests {
    use super::*;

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
            ("x.png", Format::Png),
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
}
