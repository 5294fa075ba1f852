//! `blk test` (snapshot tests of recipes) and `blk check --format json`,
//! driven through the binary in scratch folders.

mod common;

use common::{code, stdout};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Output;

const FIG8: &str = "\
block B = quad((0, 0), (1, 0), (1, 1), (0, 1))
refine B with pair(n = [4, 3, 1, 4, 3, 3])
write B \"fig08.vtk\"
write B \"fig08.json\"
";

/// A scratch folder removed on drop.
struct Dir(tempfile::TempDir);

impl Dir {
    fn new(tag: &str) -> Dir {
        Dir(common::scratch(&format!("it-{tag}")))
    }
    fn path(&self) -> &Path {
        self.0.path()
    }
    fn write(&self, name: &str, text: &str) -> PathBuf {
        let p = self.path().join(name);
        fs::write(&p, text).expect("write file");
        p
    }
    fn read(&self, name: &str) -> String {
        fs::read_to_string(self.path().join(name)).expect("read file")
    }
}

fn blk(dir: &Path, args: &[&str]) -> Output {
    blk_env(dir, args, &[])
}

fn blk_env(dir: &Path, args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut c = common::blk();
    c.args(args).current_dir(dir).env("NO_COLOR", "1");
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().expect("run blk")
}

/// A folder with the Fig. 8 recipe and an accepted snapshot.
fn accepted() -> Dir {
    let d = Dir::new("acc");
    d.write("fig08.blk", FIG8);
    let o = blk(d.path(), &["test", "--update"]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
    d
}

#[test]
fn new_recipe_is_reported_not_passed() {
    let d = Dir::new("new");
    d.write("fig08.blk", FIG8);
    let o = blk(d.path(), &["test"]);
    let out = stdout(&o);
    assert_eq!(code(&o), 1, "{out}");
    assert!(out.contains("fig08.blk: new"), "{out}");
    assert!(out.contains("0 passed, 0 failed, 1 new"), "{out}");
    assert!(!d.path().join("fig08.blk.snap").exists());
}

#[test]
fn fresh_snapshot_passes() {
    let d = accepted();
    let snap = d.read("fig08.blk.snap");
    assert!(snap.starts_with("# blk snapshot v1"), "{snap}");
    assert!(snap.contains("tolerance 1e-9\n"), "{snap}");
    assert!(snap.contains("  external [12, 6, 7, 11]\n"), "{snap}");
    assert!(snap.contains("  internal [4, 3, 1, 4, 3, 3]\n"), "{snap}");
    assert!(snap.contains("  elements 77\n"), "{snap}");
    assert!(snap.contains("  nodes 96\n"), "{snap}");
    assert!(snap.contains("  singular xt 3 ("), "{snap}");
    assert!(snap.contains("  min_block_angle_deg 4.086"), "{snap}");
    assert!(snap.contains("\nfile fig08.json "), "{snap}");
    assert!(snap.contains("\nfile fig08.vtk "), "{snap}");
    assert!(snap.contains(" fnv1a64:"), "{snap}");
    let o = blk(d.path(), &["test"]);
    let out = stdout(&o);
    assert_eq!(code(&o), 0, "{out}");
    assert!(out.contains("1 passed, 0 failed"), "{out}");
    // the recipe's output went to a scratch folder, not beside it
    assert!(!d.path().join("fig08.vtk").exists());
}

#[test]
fn changed_division_fails_with_diff_then_update_passes() {
    let d = accepted();
    d.write(
        "fig08.blk",
        &FIG8.replace("[4, 3, 1, 4, 3, 3]", "[5, 3, 1, 4, 3, 3]"),
    );
    let o = blk(d.path(), &["test"]);
    let out = stdout(&o);
    assert_eq!(code(&o), 1, "{out}");
    assert!(
        out.contains("fig08.blk: block B: external [12, 6, 7, 11] → [13, 6, 8, 11]"),
        "{out}"
    );
    assert!(
        out.contains("block B: internal [4, 3, 1, 4, 3, 3] → [5, 3, 1, 4, 3, 3]"),
        "{out}"
    );
    assert!(out.contains("file fig08.vtk: hash changed (size "), "{out}");
    assert!(out.contains("0 passed, 1 failed"), "{out}");

    let o = blk(d.path(), &["test", "--update"]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
    assert!(stdout(&o).contains("1 updated"));
    let o = blk(d.path(), &["test"]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
    assert!(d.read("fig08.blk.snap").contains("external [13, 6, 8, 11]"));
}

#[test]
fn changed_output_files_fail() {
    let d = accepted();
    d.write("fig08.blk", &format!("{FIG8}write B \"extra.json\"\n"));
    let o = blk(d.path(), &["test"]);
    let out = stdout(&o);
    assert_eq!(code(&o), 1, "{out}");
    assert!(out.contains("file extra.json: new file"), "{out}");

    d.write("fig08.blk", &FIG8.replace("write B \"fig08.json\"\n", ""));
    let o = blk(d.path(), &["test"]);
    let out = stdout(&o);
    assert_eq!(code(&o), 1, "{out}");
    assert!(out.contains("file fig08.json: no longer written"), "{out}");
}

/// Rewrites the recorded value of `figure` in a snapshot by a relative factor.
fn nudge(snap: &str, figure: &str, rel: f64) -> String {
    let mut found = false;
    let lines: Vec<String> = snap
        .lines()
        .map(|l| {
            let t = l.trim_start();
            match t.strip_prefix(figure).and_then(|r| r.strip_prefix(' ')) {
                Some(v) => {
                    let x: f64 = v.trim().parse().expect("float figure");
                    found = true;
                    format!("  {figure} {:e}", x * (1.0 + rel))
                }
                None => l.to_string(),
            }
        })
        .collect();
    assert!(found, "no {figure} in snapshot");
    lines.join("\n") + "\n"
}

#[test]
fn float_change_below_tolerance_passes_above_fails() {
    let d = accepted();
    let snap = d.read("fig08.blk.snap");

    d.write(
        "fig08.blk.snap",
        &nudge(&snap, "min_scaled_jacobian", 1e-12),
    );
    let o = blk(d.path(), &["test"]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));

    d.write("fig08.blk.snap", &nudge(&snap, "min_scaled_jacobian", 1e-6));
    let o = blk(d.path(), &["test"]);
    let out = stdout(&o);
    assert_eq!(code(&o), 1, "{out}");
    assert!(out.contains("block B: min_scaled_jacobian "), "{out}");
    assert!(out.contains("> tolerance 1e-9"), "{out}");

    // the tolerance the snapshot records is the one used
    let loose =
        nudge(&snap, "min_scaled_jacobian", 1e-6).replace("tolerance 1e-9", "tolerance 1e-4");
    d.write("fig08.blk.snap", &loose);
    let o = blk(d.path(), &["test"]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
    // a passing recipe's snapshot is left alone by --update (edits stay)
    let o = blk(d.path(), &["test", "--update"]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
    assert_eq!(d.read("fig08.blk.snap"), loose);
}

#[test]
fn recipe_that_now_fails_shows_its_diagnostic() {
    let d = accepted();
    d.write("fig08.blk", &FIG8.replace("3, 3]", "3 3]"));
    let o = blk(d.path(), &["test"]);
    let out = stdout(&o);
    assert_eq!(code(&o), 1, "{out}");
    assert!(out.contains("fig08.blk: error"), "{out}");
    assert!(out.contains("the recipe now fails to run"), "{out}");
    assert!(out.contains("blk::parse"), "{out}");
    assert!(out.contains("expected `,` or `]`"), "{out}");
}

#[test]
fn expected_failure_snapshot_passes() {
    let d = Dir::new("fails");
    d.write("bad.blk", "let a = 1\nlet x = [1, 2 3]\n");
    let o = blk(d.path(), &["test", "--update"]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
    let snap = d.read("bad.blk.snap");
    assert!(
        snap.contains("\nfails\nerror blk::parse at 2:15\n"),
        "{snap}"
    );
    let o = blk(d.path(), &["test"]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
    // fixed: no longer the expected failure
    d.write("bad.blk", "let x = 3\n");
    let o = blk(d.path(), &["test"]);
    let out = stdout(&o);
    assert_eq!(code(&o), 1, "{out}");
    assert!(out.contains("the recipe now runs"), "{out}");
}

#[test]
fn output_is_deterministic_across_runs_and_thread_counts() {
    let a = Dir::new("detA");
    let b = Dir::new("detB");
    a.write("fig08.blk", FIG8);
    b.write("fig08.blk", FIG8);
    let oa = blk_env(
        a.path(),
        &["test", "--update"],
        &[("RAYON_NUM_THREADS", "1")],
    );
    let ob = blk_env(
        b.path(),
        &["test", "--update"],
        &[("RAYON_NUM_THREADS", "2")],
    );
    assert_eq!(code(&oa), 0);
    assert_eq!(code(&ob), 0);
    let (sa, sb) = (a.read("fig08.blk.snap"), b.read("fig08.blk.snap"));
    assert_eq!(sa, sb, "snapshots differ between runs");
    // a snapshot made in one folder passes in the other
    b.write("fig08.blk.snap", &sa);
    let o = blk_env(b.path(), &["test"], &[("RAYON_NUM_THREADS", "3")]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
    // and the written bytes themselves are identical
    for d in [&a, &b] {
        let o = blk(d.path(), &["run", "fig08.blk", "--out", "."]);
        assert_eq!(code(&o), 0);
    }
    for f in ["fig08.vtk", "fig08.json"] {
        assert_eq!(
            fs::read(a.path().join(f)).expect("a"),
            fs::read(b.path().join(f)).expect("b")
        );
    }
}

#[test]
fn check_json_parses_and_carries_spans() {
    let d = Dir::new("json");
    d.write("bad.blk", "let a = 1\nlet x = [1, 2 3]\n");
    let o = blk(d.path(), &["check", "--format", "json", "bad.blk"]);
    assert_eq!(code(&o), 1);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("valid JSON");
    assert_eq!(v["file"], "bad.blk");
    assert_eq!(v["ok"], false);
    let d0 = &v["diagnostics"][0];
    assert_eq!(d0["severity"], "error");
    assert_eq!(d0["code"], "blk::parse");
    assert!(d0["message"].as_str().is_some_and(|m| !m.is_empty()));
    assert!(d0.get("help").is_some());
    let l = &d0["labels"][0];
    assert_eq!(l["start"]["line"], 2);
    assert_eq!(l["start"]["column"], 15);
    assert_eq!(l["byte_start"], 24);
    assert!(l["end"]["column"].as_u64() >= l["start"]["column"].as_u64());

    d.write("good.blk", FIG8);
    let o = blk(d.path(), &["check", "--format", "json", "good.blk"]);
    assert_eq!(code(&o), 0);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("valid JSON");
    assert_eq!(v["ok"], true);
    assert_eq!(v["diagnostics"], serde_json::json!([]));
}

#[test]
fn test_json_reports_results() {
    let d = accepted();
    d.write("broken.blk", "let x = [1, 2 3]\n");
    d.write(
        "other.blk",
        &FIG8.replace("[4, 3, 1, 4, 3, 3]", "[4, 3, 1, 4, 3, 4]"),
    );
    let o = blk(d.path(), &["test", "--format", "json"]);
    assert_eq!(code(&o), 1);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("valid JSON");
    let results = v["results"].as_array().expect("results");
    let names: Vec<&str> = results
        .iter()
        .filter_map(|r| r["recipe"].as_str())
        .collect();
    assert_eq!(names, ["broken.blk", "fig08.blk", "other.blk"]);
    assert_eq!(results[0]["status"], "new");
    assert_eq!(results[0]["diagnostics"][0]["code"], "blk::parse");
    assert_eq!(
        results[0]["diagnostics"][0]["labels"][0]["start"]["line"],
        1
    );
    assert_eq!(results[1]["status"], "passed");
    assert_eq!(results[2]["status"], "new");
    assert_eq!(v["passed"], 1);
    assert_eq!(v["failed"], 0);
    assert_eq!(v["new"], 2);

    d.write(
        "fig08.blk",
        &FIG8.replace("[4, 3, 1, 4, 3, 3]", "[5, 3, 1, 4, 3, 3]"),
    );
    let o = blk(d.path(), &["test", "--format", "json", "fig08.blk"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("valid JSON");
    assert_eq!(v["results"][0]["status"], "failed");
    let diffs = v["results"][0]["differences"].as_array().expect("diffs");
    assert!(diffs.iter().any(|x| x
        .as_str()
        .is_some_and(|s| s.starts_with("block B: external"))));
    assert_eq!(v["failed"], 1);
}

#[test]
fn folders_are_walked_recursively_and_missing_paths_are_usage_errors() {
    let d = Dir::new("walk");
    fs::create_dir_all(d.path().join("sub/deeper")).expect("mkdir");
    d.write("sub/deeper/fig08.blk", FIG8);
    d.write("sub/a.blk", "let x = 1\n");
    let o = blk(d.path(), &["test", "--update"]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
    assert!(d.path().join("sub/deeper/fig08.blk.snap").exists());
    let o = blk(d.path(), &["test", "sub"]);
    let out = stdout(&o);
    assert_eq!(code(&o), 0, "{out}");
    let a = out.find("sub/a.blk").expect("a listed");
    let b = out.find("sub/deeper/fig08.blk").expect("fig08 listed");
    assert!(a < b, "sorted walk: {out}");
    assert!(out.contains("2 passed, 0 failed"), "{out}");

    let o = blk(d.path(), &["test", "no-such-folder"]);
    assert_eq!(code(&o), 2);
}

/// The project's own scripts are snapshot-tested: a change in what any of
/// them produces fails here until `blk test --update scripts/` accepts it.
#[test]
fn project_scripts_match_their_snapshots() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let o = blk(root, &["test", "scripts"]);
    let out = stdout(&o);
    assert_eq!(
        code(&o),
        0,
        "blk test scripts/ failed (run `blk test --update scripts/` if the change is intended):\n{out}"
    );
    assert!(out.contains(" failed"), "{out}");
}

#[test]
fn unused_block_that_cannot_be_built_is_recorded_not_fatal() {
    let d = Dir::new("unbuilt");
    d.write(
        "u.blk",
        "block B = quad((0, 0), (1, 0), (1, 1), (0, 1))\nlet x = 1\n",
    );
    let o = blk(d.path(), &["test", "--update"]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
    let snap = d.read("u.blk.snap");
    assert!(
        snap.contains("block B\n  build_error error blk::"),
        "{snap}"
    );
    assert!(!snap.contains("fails"), "{snap}");
    let o = blk(d.path(), &["test"]);
    assert_eq!(code(&o), 0, "{}", stdout(&o));
}
