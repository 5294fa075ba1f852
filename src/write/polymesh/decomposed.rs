//! A decomposed OpenFOAM case written in one go: the serial mesh in
//! `CASE/constant/polyMesh` (kept: `reconstructPar` maps fields back onto
//! it), `CASE/processorK/constant/polyMesh` with the addressing lists for
//! every part K, `CASE/constant/cellDecomposition` (the part of each cell)
//! and, unless the case has its own, `CASE/system/decomposeParDict`
//! (`numberOfSubdomains N`, needed by every `-parallel` run; method
//! `manual` on `cellDecomposition`, so that `decomposePar` of fields or of
//! the serial mesh gives back these same parts).
//!
//! Every file is staged first and all are renamed together, so a failure
//! leaves the case as it was. `processorK` directories of an earlier,
//! larger decomposition are removed afterwards (as `decomposePar -force`
//! does): OpenFOAM counts the processor directories of a case.

use super::files::{self, write_labels, Location};
use super::partition::{Partition, PartitionError};
use super::processor::{processor_mesh, split_cyclic};
use super::PolyMesh;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// What was written, for the line blk prints after the write.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DecompositionReport {
    pub parts: usize,
    /// The fewest and the most cells of a part.
    pub min_cells: usize,
    pub max_cells: usize,
    /// Faces between two parts (each counted once).
    pub interface_faces: usize,
}

impl std::fmt::Display for DecompositionReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} partitions, {}..{} cells each, {} interface faces",
            self.parts, self.min_cells, self.max_cells, self.interface_faces
        )
    }
}

/// Marks the decomposeParDict blk writes, so a later write may replace it
/// (and never a dictionary of the user's).
const DICT_NOTE: &str = "blkmesh partitions";

/// The case directory of a polyMesh target `CASE/constant/polyMesh`.
pub fn case_of(target: &Path) -> Option<PathBuf> {
    let constant = target.parent()?;
    if target.file_name()? != "polyMesh" || constant.file_name()? != "constant" {
        return None;
    }
    Some(
        constant
            .parent()
            .filter(|c| !c.as_os_str().is_empty())
            .unwrap_or(Path::new("."))
            .to_path_buf(),
    )
}

/// The files of a processor's polyMesh directory.
pub const PROCESSOR_FILES: [&str; 9] = [
    "points",
    "faces",
    "owner",
    "neighbour",
    "boundary",
    "pointProcAddressing",
    "faceProcAddressing",
    "cellProcAddressing",
    "boundaryProcAddressing",
];

/// Writes the serial polyMesh `serial` to `target` (`CASE/constant/polyMesh`)
/// and its decomposition by `partition` (see the module's comment).
pub fn write_decomposed(
    target: &Path,
    serial: &PolyMesh,
    partition: &Partition,
    binary: bool,
    note: &str,
) -> io::Result<DecompositionReport> {
    let case = case_of(target).ok_or_else(|| {
        io::Error::other(PartitionError::Layout {
            path: target.display().to_string(),
        })
    })?;
    if let Some(patch) = split_cyclic(serial, partition) {
        return Err(io::Error::other(PartitionError::CyclicSplit { patch }));
    }
    let mut staged = files::stage_dir(target, serial, binary, note)?;
    let mut interface_faces = 0;
    for me in 0..partition.parts {
        let pm = processor_mesh(serial, partition, me as u32);
        interface_faces += pm.processor_patches.iter().map(|p| p.faces).sum::<usize>();
        let dir = case.join(format!("processor{me}/constant/polyMesh"));
        for name in PROCESSOR_FILES {
            staged.push(crate::write::stage(&dir.join(name), |w| {
                files::write_processor_file(w, &pm, name, binary, note)
            })?);
        }
    }
    staged.push(crate::write::stage(
        &case.join("constant/cellDecomposition"),
        |w| {
            let n = partition.part_of.len();
            let parts = partition.part_of.iter().map(|&p| p as i32);
            let at = Location::Constant;
            write_labels(w, "cellDecomposition", at, n, parts, binary, note)
        },
    )?);
    let dict = case.join("system/decomposeParDict");
    if !dict.exists() || is_ours(&dict) {
        staged.push(crate::write::stage(&dict, |w| {
            write_decompose_par_dict(w, partition.parts)
        })?);
    }
    crate::write::commit(staged)?;
    files::remove_stale_zones(target)?;
    for me in 0..partition.parts {
        files::remove_stale_zones(&case.join(format!("processor{me}/constant/polyMesh")))?;
    }
    remove_stale_processors(&case, partition.parts)?;
    let counts = partition.cells_per_part();
    Ok(DecompositionReport {
        parts: partition.parts,
        min_cells: counts.iter().copied().min().unwrap_or(0),
        max_cells: counts.iter().copied().max().unwrap_or(0),
        // each interface face is in two processor patches
        interface_faces: interface_faces / 2,
    })
}

fn is_ours(dict: &Path) -> bool {
    std::fs::read(dict).is_ok_and(|b| {
        let head = &b[..b.len().min(1024)];
        String::from_utf8_lossy(head).contains(DICT_NOTE)
    })
}

fn write_decompose_par_dict(w: &mut dyn Write, parts: usize) -> io::Result<()> {
    write!(
        w,
        "FoamFile\n{{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n    note        \"{DICT_NOTE}\";\n    location    \"system\";\n    object      decomposeParDict;\n}}\n\n\
         // blk wrote processor0..{} with the mesh; constant/cellDecomposition\n\
         // holds the part of each cell, so decomposePar gives the same parts.\n\
         // Replace this file to decompose differently (blk then keeps yours).\n\n\
         numberOfSubdomains {parts};\n\nmethod          manual;\n\nmanualCoeffs\n{{\n    dataFile    \"cellDecomposition\";\n}}\n",
        parts.saturating_sub(1)
    )
}

/// Removes `processorK` directories of `case` with K ≥ `parts`.
fn remove_stale_processors(case: &Path, parts: usize) -> io::Result<()> {
    let Ok(entries) = std::fs::read_dir(case) else {
        return Ok(());
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(k) = name
            .to_str()
            .and_then(|n| n.strip_prefix("processor"))
            .filter(|k| !k.is_empty() && k.bytes().all(|b| b.is_ascii_digit()))
            .and_then(|k| k.parse::<usize>().ok())
        else {
            continue;
        };
        if k >= parts && entry.file_type().is_ok_and(|t| t.is_dir()) {
            std::fs::remove_dir_all(entry.path())?;
        }
    }
    Ok(())
}
