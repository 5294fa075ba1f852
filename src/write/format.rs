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
