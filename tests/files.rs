//! What `--out` guarantees on a real file system: no write through a link,
//! no predictable temporary name, permissions kept, companions replaced
//! together with their mesh, long names accepted, nothing left behind.

#![cfg(unix)]

use std::os::unix::fs::{symlink, PermissionsExt};
use std::path::{Path, PathBuf};
use std::process::Command;

const BLOCK: &str = "block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [2, 2, 2, 2]\n";

fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("files-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(d.join("out")).expect("scratch");
    d
}

/// Runs `writes` after the block; returns (exit code, stderr).
fn run(dir: &Path, writes: &str) -> (Option<i32>, String) {
    let script = dir.join("s.blk");
    std::fs::write(&script, format!("{BLOCK}{writes}")).expect("script");
    let o = Command::new(env!("CARGO_BIN_EXE_blk"))
        .arg("run")
        .arg(&script)
        .arg("--out")
        .arg(dir.join("out"))
        .output()
        .expect("blk");
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

fn listing(d: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(d)
        .expect("dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn links_inside_the_output_directory_are_not_followed() {
    let d = scratch("links");
    let elsewhere = d.join("elsewhere");
    std::fs::create_dir_all(&elsewhere).expect("dir");
    std::fs::write(elsewhere.join("victim"), "keep").expect("victim");
    symlink(&elsewhere, d.join("out/link")).expect("dir link");
    symlink(elsewhere.join("victim"), d.join("out/x.vtk")).expect("file link");
    let (code, err) = run(&d, "write B \"link/x.vtk\"\n");
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("blk::path") && err.contains("symbolic link"),
        "{err}"
    );
    let (code, err) = run(&d, "write B \"x.vtk\"\n");
    assert_eq!(code, Some(1), "{err}");
    assert_eq!(listing(&elsewhere), ["victim"]);
    assert_eq!(
        std::fs::read_to_string(elsewhere.join("victim")).expect("read"),
        "keep"
    );
    // a directory that does not exist yet is created as a real one
    let (code, err) = run(&d, "write B \"new/dir/y.vtk\"\n");
    assert_eq!(code, Some(0), "{err}");
    let meta = std::fs::symlink_metadata(d.join("out/new/dir")).expect("made");
    assert!(meta.is_dir());
}

#[test]
fn permissions_are_kept_and_new_files_follow_the_umask() {
    let d = scratch("perms");
    let (code, err) = run(&d, "write B \"a.vtk\"\n");
    assert_eq!(code, Some(0), "{err}");
    // what this process's umask makes of a plain new file
    let reference = d.join("reference");
    std::fs::write(&reference, "x").expect("reference");
    let mode = |p: &Path| std::fs::metadata(p).expect("meta").permissions().mode() & 0o777;
    assert_eq!(mode(&d.join("out/a.vtk")), mode(&reference));
    std::fs::set_permissions(d.join("out/a.vtk"), std::fs::Permissions::from_mode(0o444))
        .expect("chmod");
    let (code, err) = run(&d, "write B \"a.vtk\"\n");
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(mode(&d.join("out/a.vtk")), 0o444);
}

#[test]
fn a_mesh_and_its_companion_are_replaced_together() {
    let d = scratch("pair");
    std::fs::write(d.join("out/m.xyz"), "old").expect("old");
    // the companion's place is taken by a directory: nothing may change
    std::fs::create_dir_all(d.join("out/m.xyz.json/inside")).expect("dir");
    let (code, err) = run(&d, "write B \"m.xyz\"\n");
    assert_eq!(code, Some(1), "{err}");
    assert_eq!(
        std::fs::read_to_string(d.join("out/m.xyz")).expect("read"),
        "old"
    );
    assert_eq!(listing(&d.join("out")), ["m.xyz", "m.xyz.json"]);
}

#[test]
fn long_names_and_no_leftovers() {
    let d = scratch("long");
    let name = format!("{}.vtk", "n".repeat(240));
    let (code, err) = run(
        &d,
        &format!("write B \"{name}\"\nwrite B \"p/constant/polyMesh\"\n"),
    );
    assert_eq!(code, Some(0), "{err}");
    let stem = "n".repeat(240);
    assert_eq!(
        listing(&d.join("out")),
        [format!("{stem}.boundary.vtk"), name, "p".to_string()]
    );
    assert_eq!(
        listing(&d.join("out/p/constant/polyMesh")),
        ["boundary", "faces", "neighbour", "owner", "points"]
    );
}
