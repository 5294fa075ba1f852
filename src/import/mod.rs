//! `blk import`: a blockMeshDict → a readable `.blk` script
//! (docs/import.md). Stages: `dict` (tokens, entries, `$var`, `#include`,
//! `#calc`/`#eval` through `expr`) → `translate` (blocks, gradings by
//! blockMesh's section rule in `edge_mesh::sections`, arcs, patches →
//! script text).

pub mod dict;
pub mod expr;
pub mod translate;

use crate::diag::Diagnostic;
use std::path::Path;

/// An imported script and the warnings (what blk drops without changing
/// the mesh, such as cell zone names).
pub struct Imported {
    pub script: String,
    pub warnings: Vec<Diagnostic>,
}

/// Translates the blockMeshDict `source`, read from `path` (included
/// files are found relative to it, inside its case). Every diagnostic's
/// spans are in `source`; one that comes from an included file points at
/// its `#include` and names the file and line.
pub fn import(source: &str, path: &Path) -> Result<Imported, Vec<Diagnostic>> {
    let (files, entries) = dict::parse(source, path);
    let entries = entries?;
    let name = path.display().to_string();
    translate::translate(&files, &entries, &name).map(|o| Imported {
        script: o.script,
        warnings: o.warnings,
    })
}
