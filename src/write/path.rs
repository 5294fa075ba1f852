//! Where a script's output path may point: inside `--out`, through no
//! symbolic link below it (unless outside writes are allowed).

use std::fmt;
use std::path::{Component, Path, PathBuf};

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
