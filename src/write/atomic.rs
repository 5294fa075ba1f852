//! Files written whole or not at all: staged under an exclusive random
//! temporary name beside the target, renamed into place together; stale
//! temporaries of killed writers are removed.

use std::collections::BTreeSet;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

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
    // a path, not an open file: a decomposed case stages hundreds of files
    tmp: tempfile::TempPath,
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
        tmp: tmp.into_temp_path(),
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

#[cfg(test)]
mod tests {
    use super::*;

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
}
