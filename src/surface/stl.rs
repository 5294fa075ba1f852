//! Triangulated surfaces from STL files (ASCII or binary, read by `stl_io`)
//! and their nearest-point queries (parry's triangle mesh, whose bounding-
//! volume hierarchy makes a query O(log n) in the number of triangles).

use glam::DVec3;
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::TriMesh;
use std::path::Path;

/// The largest STL file read (a binary STL of 20M triangles).
pub const MAX_STL_BYTES: u64 = 1 << 30;

/// A triangulated surface: its triangles in a BVH, and where it came from.
pub struct TriSurface {
    /// The file as the script named it.
    pub name: String,
    pub triangles: usize,
    mesh: TriMesh,
    lo: DVec3,
    hi: DVec3,
}

impl std::fmt::Debug for TriSurface {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "TriSurface({}, {} triangles)", self.name, self.triangles)
    }
}

/// Why [`read_capped`] read nothing.
#[derive(Debug)]
pub enum Capped {
    Io(String),
    /// More than the cap: the bytes read before stopping.
    TooLarge(u64),
}

/// The bytes of a regular file of at most `cap` bytes. A device, a pipe
/// or a folder is refused (`/dev/zero` never ends), and a file that grows
/// past the cap while it is read is cut off there and refused.
pub fn read_capped(path: &Path, cap: u64) -> Result<Vec<u8>, Capped> {
    use std::io::Read;
    let meta = std::fs::metadata(path).map_err(|e| Capped::Io(e.to_string()))?;
    if !meta.is_file() {
        return Err(Capped::Io("it is not a regular file".to_string()));
    }
    if meta.len() > cap {
        return Err(Capped::TooLarge(meta.len()));
    }
    let file = std::fs::File::open(path).map_err(|e| Capped::Io(e.to_string()))?;
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(cap + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| Capped::Io(e.to_string()))?;
    if bytes.len() as u64 > cap {
        return Err(Capped::TooLarge(bytes.len() as u64));
    }
    Ok(bytes)
}

/// Why an STL file gives no surface.
#[derive(Debug, Clone, PartialEq)]
pub enum StlError {
    Read(String),
    TooLarge(u64),
    Parse(String),
    Empty,
    /// A coordinate that is not finite.
    NotFinite(usize),
}

impl std::fmt::Display for StlError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StlError::Read(e) => write!(f, "cannot read it: {e}"),
            StlError::TooLarge(n) => write!(
                f,
                "it has {n} bytes, more than the {} bytes read",
                MAX_STL_BYTES
            ),
            StlError::Parse(e) => write!(f, "it is not an STL file: {e}"),
            StlError::Empty => write!(f, "it has no triangles"),
            StlError::NotFinite(i) => write!(f, "vertex {i} has a coordinate that is not finite"),
        }
    }
}

impl TriSurface {
    /// Reads `path` (named `name` in messages).
    pub fn read(path: &Path, name: &str) -> Result<TriSurface, StlError> {
        let bytes = read_capped(path, MAX_STL_BYTES).map_err(|e| match e {
            Capped::Io(e) => StlError::Read(e),
            Capped::TooLarge(n) => StlError::TooLarge(n),
        })?;
        Self::from_bytes(&bytes, name)
    }

    /// Parses the bytes of an STL file.
    pub fn from_bytes(bytes: &[u8], name: &str) -> Result<TriSurface, StlError> {
        let mut cursor = std::io::Cursor::new(bytes);
        let stl = stl_io::read_stl(&mut cursor).map_err(|e| StlError::Parse(e.to_string()))?;
        let vertices: Vec<DVec3> = stl
            .vertices
            .iter()
            .map(|v| DVec3::new(v.0[0] as f64, v.0[1] as f64, v.0[2] as f64))
            .collect();
        if let Some(i) = vertices.iter().position(|v| !v.is_finite()) {
            return Err(StlError::NotFinite(i));
        }
        let indices: Vec<[u32; 3]> = stl
            .faces
            .iter()
            .filter(|f| f.vertices.iter().all(|&i| i < vertices.len()))
            .map(|f| f.vertices.map(|i| i as u32))
            .collect();
        if indices.is_empty() {
            return Err(StlError::Empty);
        }
        let (lo, hi) = vertices.iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), v| (lo.min(*v), hi.max(*v)),
        );
        let triangles = indices.len();
        let points = vertices
            .iter()
            .map(|v| parry3d_f64::math::Vector::new(v.x, v.y, v.z))
            .collect();
        let mesh = TriMesh::new(points, indices).map_err(|e| StlError::Parse(format!("{e:?}")))?;
        Ok(TriSurface {
            name: name.to_string(),
            triangles,
            mesh,
            lo,
            hi,
        })
    }

    /// The nearest point of the triangles to `p`.
    pub fn nearest(&self, p: DVec3) -> DVec3 {
        let q = self
            .mesh
            .project_local_point(parry3d_f64::math::Vector::new(p.x, p.y, p.z), false)
            .point;
        DVec3::new(q.x, q.y, q.z)
    }

    /// The diagonal of the bounding box.
    pub fn diameter(&self) -> f64 {
        (self.hi - self.lo).length()
    }

    /// The same file read twice.
    pub fn same(&self, other: &TriSurface) -> bool {
        self.name == other.name
            && self.triangles == other.triangles
            && self.lo == other.lo
            && self.hi == other.hi
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An ASCII STL of the unit square at z = 0 as two triangles.
    const SQUARE: &str = "solid sq
facet normal 0 0 1
outer loop
vertex 0 0 0
vertex 1 0 0
vertex 1 1 0
endloop
endfacet
facet normal 0 0 1
outer loop
vertex 0 0 0
vertex 1 1 0
vertex 0 1 0
endloop
endfacet
endsolid sq
";

    #[test]
    fn nearest_points_on_two_triangles() {
        let s = TriSurface::from_bytes(SQUARE.as_bytes(), "sq.stl").expect("stl");
        assert_eq!(s.triangles, 2);
        let q = s.nearest(DVec3::new(0.25, 0.75, 3.0));
        assert!((q - DVec3::new(0.25, 0.75, 0.0)).length() < 1e-15, "{q}");
        let q = s.nearest(DVec3::new(2.0, 0.5, -1.0));
        assert!((q - DVec3::new(1.0, 0.5, 0.0)).length() < 1e-15, "{q}");
        assert!(TriSurface::from_bytes(b"not an stl", "x.stl").is_err());
    }
}
