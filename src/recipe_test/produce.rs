//! Running one recipe in a scratch folder and recording what it produced.

use super::*;

// ---------------------------------------------------------------- running

/// What running one recipe produced.
pub struct Produced {
    pub snapshot: Snapshot,
    pub source: String,
    /// The recipe and its modules, as the diagnostics' spans see them.
    pub sources: crate::diag::Sources,
    /// All diagnostics (errors and warnings).
    pub diagnostics: Vec<Diagnostic>,
}

impl Produced {
    pub fn failed(&self) -> bool {
        self.snapshot.fails
    }
}

/// A fresh, empty scratch folder, removed on drop.
pub struct Scratch {
    pub path: PathBuf,
}

impl Scratch {
    pub fn new() -> std::io::Result<Scratch> {
        use std::sync::atomic::{AtomicUsize, Ordering};
        static COUNTER: AtomicUsize = AtomicUsize::new(0);
        let base = std::env::temp_dir();
        loop {
            let nanos = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map(|d| d.subsec_nanos())
                .unwrap_or(0);
            let n = COUNTER.fetch_add(1, Ordering::Relaxed);
            let path = base.join(format!("blk-test-{}-{n}-{nanos:08x}", std::process::id()));
            match std::fs::create_dir(&path) {
                Ok(()) => return Ok(Scratch { path }),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
                Err(e) => return Err(e),
            }
        }
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.path);
    }
}

/// Files under `dir`, relative, `/`-separated, sorted.
fn list_files(dir: &Path) -> std::io::Result<Vec<(String, PathBuf)>> {
    let mut out = Vec::new();
    let mut stack = vec![(dir.to_path_buf(), String::new())];
    while let Some((d, prefix)) = stack.pop() {
        for entry in std::fs::read_dir(&d)? {
            let entry = entry?;
            let name = entry.file_name().to_string_lossy().into_owned();
            let rel = if prefix.is_empty() {
                name
            } else {
                format!("{prefix}/{name}")
            };
            if entry.file_type()?.is_dir() {
                stack.push((entry.path(), rel));
            } else {
                out.push((rel, entry.path()));
            }
        }
    }
    out.sort();
    Ok(out)
}

/// Runs `source` with its output in a fresh scratch folder and builds the
/// snapshot of what it produced. `tolerance` is recorded in the snapshot;
/// `file_name` names the source in rendered diagnostics.
pub fn produce(
    source: &str,
    file_name: &str,
    source_dir: &std::path::Path,
    tolerance: f64,
) -> std::io::Result<Produced> {
    let scratch = Scratch::new()?;
    let mut session = Session::new(Options {
        out_dir: scratch.path.clone(),
        allow_outside_out: false,
        check_only: false,
        source_dir: source_dir.to_path_buf(),
        project_dir: source_dir.to_path_buf(),
        script_file: Some(source_dir.join(file_name)),
        module_names_with_project_dir: false,
        ..Options::default()
    });
    let diags = session.run_named(file_name, source);
    let printed: Vec<String> = session.take_output().lines().map(str::to_string).collect();
    let fails = diags.iter().any(|d| d.severity == Severity::Error);
    let mut blocks = Vec::new();
    let mut files = Vec::new();
    if !fails {
        // Blocks the recipe never used are built too; one that cannot be
        // is recorded as a figure (`blk run` would not fail on it either).
        for (name, r) in session.built_blocks() {
            let figs = match r {
                Ok(b) => block_figures(&b),
                Err(ds) => {
                    let codes: Vec<String> =
                        ds.iter().map(|d| diagnostic_line(d, source)).collect();
                    vec![("build_error".into(), codes.join("; "))]
                }
            };
            blocks.push((name, figs));
        }
        for (rel, path) in list_files(&scratch.path)? {
            let bytes = std::fs::read(&path)?;
            files.push(FileEntry {
                name: rel,
                size: bytes.len() as u64,
                hash: format!("fnv1a64:{:016x}", fnv1a64(&bytes)),
            });
        }
    }
    let mut diagnostics: Vec<String> = diags.iter().map(|d| diagnostic_line(d, source)).collect();
    let (mut printed, mut rendered) = (Some(printed), None);
    if fails {
        printed = None;
        rendered = Some(
            diag::render_sources(&diags, &session.sources, false)
                .lines()
                .map(str::to_string)
                .collect(),
        );
        // an expected failure records only its errors
        blocks.clear();
        files.clear();
        diagnostics = diags
            .iter()
            .filter(|d| d.severity == Severity::Error)
            .map(|d| diagnostic_line(d, source))
            .collect();
    }
    Ok(Produced {
        snapshot: Snapshot {
            tolerance,
            fails,
            diagnostics,
            printed,
            rendered,
            blocks,
            files,
        },
        source: source.to_string(),
        sources: session.sources.clone(),
        diagnostics: diags,
    })
}
