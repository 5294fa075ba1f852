//! What `--out` guarantees on a real file system: no write through a link,
//! no predictable temporary name, permissions kept, companions replaced
//! together with their mesh, long names accepted, nothing left behind.

#![cfg(unix)]

mod common;

use std::os::unix::fs::{symlink, PermissionsExt};
use std::path::{Path, PathBuf};
use std::process::Command;
use tempfile::TempDir;

const BLOCK: &str = "block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [2, 2, 2, 2]\n";

/// A scratch folder with an empty `out` inside.
fn scratch(name: &str) -> TempDir {
    let d = common::scratch(&format!("files-{name}"));
    std::fs::create_dir_all(d.path().join("out")).expect("scratch");
    d
}

/// Runs `writes` after the block; returns (exit code, stderr).
fn run(dir: &Path, writes: &str) -> (Option<i32>, String) {
    let script = dir.join("s.blk");
    std::fs::write(&script, format!("{BLOCK}{writes}")).expect("script");
    let o = common::blk()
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
    let scratch_dir = scratch("links");
    let d = scratch_dir.path();
    let elsewhere = d.join("elsewhere");
    std::fs::create_dir_all(&elsewhere).expect("dir");
    std::fs::write(elsewhere.join("victim"), "keep").expect("victim");
    symlink(&elsewhere, d.join("out/link")).expect("dir link");
    symlink(elsewhere.join("victim"), d.join("out/x.vtk")).expect("file link");
    let (code, err) = run(d, "write B \"link/x.vtk\"\n");
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("blk::path") && err.contains("symbolic link"),
        "{err}"
    );
    let (code, err) = run(d, "write B \"x.vtk\"\n");
    assert_eq!(code, Some(1), "{err}");
    assert_eq!(listing(&elsewhere), ["victim"]);
    assert_eq!(
        std::fs::read_to_string(elsewhere.join("victim")).expect("read"),
        "keep"
    );
    // a directory that does not exist yet is created as a real one
    let (code, err) = run(d, "write B \"new/dir/y.vtk\"\n");
    assert_eq!(code, Some(0), "{err}");
    let meta = std::fs::symlink_metadata(d.join("out/new/dir")).expect("made");
    assert!(meta.is_dir());
}

#[test]
fn permissions_are_kept_and_new_files_follow_the_umask() {
    let scratch_dir = scratch("perms");
    let d = scratch_dir.path();
    let (code, err) = run(d, "write B \"a.vtk\"\n");
    assert_eq!(code, Some(0), "{err}");
    // what this process's umask makes of a plain new file
    let reference = d.join("reference");
    std::fs::write(&reference, "x").expect("reference");
    let mode = |p: &Path| std::fs::metadata(p).expect("meta").permissions().mode() & 0o777;
    assert_eq!(mode(&d.join("out/a.vtk")), mode(&reference));
    std::fs::set_permissions(d.join("out/a.vtk"), std::fs::Permissions::from_mode(0o444))
        .expect("chmod");
    let (code, err) = run(d, "write B \"a.vtk\"\n");
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(mode(&d.join("out/a.vtk")), 0o444);
}

#[test]
fn a_mesh_and_its_companion_are_replaced_together() {
    let scratch_dir = scratch("pair");
    let d = scratch_dir.path();
    std::fs::write(d.join("out/m.xyz"), "old").expect("old");
    // the companion's place is taken by a directory: nothing may change
    std::fs::create_dir_all(d.join("out/m.xyz.json/inside")).expect("dir");
    let (code, err) = run(d, "write B \"m.xyz\"\n");
    assert_eq!(code, Some(2), "{err}");
    assert_eq!(
        std::fs::read_to_string(d.join("out/m.xyz")).expect("read"),
        "old"
    );
    assert_eq!(listing(&d.join("out")), ["m.xyz", "m.xyz.json"]);
}

#[test]
fn long_names_and_no_leftovers() {
    let scratch_dir = scratch("long");
    let d = scratch_dir.path();
    let name = format!("{}.vtk", "n".repeat(240));
    let (code, err) = run(
        d,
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

/// A temporary name of blk's own form whose writer cannot be running
/// (above the largest pid Linux can give, 2^22).
const DEAD_WRITER_TEMP: &str = ".x.vtk.4194305.AbC123.blk-tmp";

#[test]
fn stale_temporary_files_of_dead_writers_are_removed() {
    let scratch_dir = scratch("stale");
    let d = scratch_dir.path();
    let out = d.join("out");
    let alive = format!(".x.vtk.{}.AbC123.blk-tmp", std::process::id());
    for f in [
        DEAD_WRITER_TEMP,
        alive.as_str(),
        ".notes.blk-tmp",
        "keep.txt",
    ] {
        std::fs::write(out.join(f), "partial").expect("plant");
    }
    // a directory of that form is not blk's
    std::fs::create_dir_all(out.join(".d.vtk.4194305.AbC123.blk-tmp")).expect("dir");
    let (code, err) = run(d, "write B \"x.vtk\"\n");
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(
        listing(&out),
        [
            ".d.vtk.4194305.AbC123.blk-tmp".to_string(),
            ".notes.blk-tmp".to_string(),
            alive,
            "keep.txt".to_string(),
            "x.boundary.vtk".to_string(),
            "x.vtk".to_string(),
        ]
    );
}

/// Waits until a temporary file of blk's naming with some content appears
/// in `dir` (the writer is then mid-write).
fn wait_for_temp(dir: &Path, child: &mut std::process::Child) -> bool {
    let start = std::time::Instant::now();
    while start.elapsed() < std::time::Duration::from_secs(120) {
        if let Ok(Some(_)) = child.try_wait() {
            return false;
        }
        let mid_write = std::fs::read_dir(dir).expect("dir").flatten().any(|e| {
            let n = e.file_name().to_string_lossy().into_owned();
            n.ends_with(".blk-tmp") && e.metadata().is_ok_and(|m| m.len() > 0)
        });
        if mid_write {
            return true;
        }
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    false
}

#[test]
fn a_write_killed_midway_leaves_the_old_file_and_the_next_run_cleans_up() {
    let scratch_dir = scratch("kill");
    let d = scratch_dir.path();
    let out = d.join("out");
    std::fs::write(out.join("big.vtk"), "old").expect("old");
    let script = d.join("big.blk");
    std::fs::write(
        &script,
        "block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [1500, 1500, 1500, 1500]\nwrite B \"big.vtk\"\n",
    )
    .expect("script");
    let mut child = common::blk()
        .arg("run")
        .arg(&script)
        .arg("--out")
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("blk");
    assert!(
        wait_for_temp(&out, &mut child),
        "the write was never seen in progress"
    );
    child.kill().expect("SIGKILL");
    child.wait().expect("reaped");
    assert_eq!(
        std::fs::read_to_string(out.join("big.vtk")).expect("read"),
        "old"
    );
    let temps = |d: &Path| {
        listing(d)
            .into_iter()
            .filter(|n| n.ends_with(".blk-tmp"))
            .count()
    };
    assert_eq!(temps(&out), 1, "{:?}", listing(&out));
    // the next run in that directory removes what the killed one left
    let (code, err) = run(d, "write B \"small.vtk\"\n");
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(temps(&out), 0, "{:?}", listing(&out));
    assert_eq!(
        std::fs::read_to_string(out.join("big.vtk")).expect("read"),
        "old"
    );
}

#[test]
fn two_runs_writing_one_file_leave_one_whole_file() {
    let scratch_dir = scratch("race");
    let d = scratch_dir.path();
    let out = d.join("out");
    let scripts: Vec<PathBuf> = [40, 41]
        .iter()
        .map(|n| {
            let p = d.join(format!("r{n}.blk"));
            std::fs::write(
                &p,
                format!("block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [{n}, {n}, {n}, {n}]\nwrite B \"same.vtk\"\n"),
            )
            .expect("script");
            p
        })
        .collect();
    // each alone, for the two possible results
    let mut whole = Vec::new();
    for s in &scripts {
        let o = common::blk()
            .args(["run", s.to_str().expect("utf-8"), "--out"])
            .arg(&out)
            .output()
            .expect("blk");
        assert!(o.status.success());
        whole.push(std::fs::read(out.join("same.vtk")).expect("read"));
    }
    assert_ne!(whole[0], whole[1]);
    for _ in 0..5 {
        let children: Vec<_> = scripts
            .iter()
            .map(|s| {
                common::blk()
                    .args(["run", s.to_str().expect("utf-8"), "--out"])
                    .arg(&out)
                    .stdout(std::process::Stdio::null())
                    .spawn()
                    .expect("blk")
            })
            .collect();
        for mut c in children {
            assert!(c.wait().expect("wait").success());
        }
        let got = std::fs::read(out.join("same.vtk")).expect("read");
        assert!(got == whole[0] || got == whole[1], "a mixed file");
        assert!(!listing(&out).iter().any(|n| n.ends_with(".blk-tmp")));
    }
}

/// A small tmpfs, unmounted when dropped (mounting needs root; where it is
/// refused the full-disk case is covered by the injected write failure in
/// `src/write/mod.rs`).
struct SmallDisk(PathBuf);

impl SmallDisk {
    fn mount(at: &Path, kib: u32) -> Option<SmallDisk> {
        let ok = Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={kib}k"), "tmpfs"])
            .arg(at)
            .stderr(std::process::Stdio::null())
            .status()
            .is_ok_and(|s| s.success());
        ok.then(|| SmallDisk(at.to_path_buf()))
    }
}

impl Drop for SmallDisk {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(&self.0).status();
    }
}

#[test]
fn a_full_disk_changes_nothing() {
    let scratch_dir = scratch("full");
    let d = scratch_dir.path();
    let out = d.join("out");
    let Some(_disk) = SmallDisk::mount(&out, 256) else {
        eprintln!("cannot mount a tmpfs here: the full-disk case runs as an injected failure only");
        return;
    };
    let (code, err) = run(d, "write B \"m.xyz\"\n");
    assert_eq!(code, Some(0), "{err}");
    let before: Vec<Vec<u8>> = ["m.xyz", "m.xyz.json"]
        .iter()
        .map(|f| std::fs::read(out.join(f)).expect("read"))
        .collect();
    // fill the disk, then ask for a mesh much larger than what is left
    let filler = vec![7u8; 8192];
    let mut f = std::fs::File::create(out.join("filler")).expect("filler");
    while std::io::Write::write_all(&mut f, &filler).is_ok() {}
    drop(f);
    let script = d.join("big.blk");
    std::fs::write(
        &script,
        "block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [300, 300, 300, 300]\nwrite B \"m.xyz\"\n",
    )
    .expect("script");
    let o = common::blk()
        .arg("run")
        .arg(&script)
        .arg("--out")
        .arg(&out)
        .output()
        .expect("blk");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("No space left"), "{err}");
    let after: Vec<Vec<u8>> = ["m.xyz", "m.xyz.json"]
        .iter()
        .map(|f| std::fs::read(out.join(f)).expect("read"))
        .collect();
    assert_eq!(before, after);
    assert_eq!(listing(&out), ["filler", "m.xyz", "m.xyz.json"]);
}
