//! Every size guard triggers before the memory is allocated: a refused (or,
//! under `blk check`, an accepted but unbuilt) huge request runs in bounded
//! time and peak memory. Measured on the real binary with `getrusage`.

mod common;

use nix::sys::resource::{getrusage, UsageWho};
use std::time::{Duration, Instant};

/// Peak resident memory of the largest child waited for so far, in bytes.
fn children_peak() -> u64 {
    let r = getrusage(UsageWho::RUSAGE_CHILDREN).expect("getrusage");
    // Linux reports kilobytes
    r.max_rss() as u64 * 1024
}

/// (name, source, mode, expected exit code)
const CASES: &[(&str, &str, &str, i32)] = &[
    (
        "2D block of 10^12 quads",
        "block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [1e6, 1e6, 1e6, 1e6]\nwrite B \"b.vtu\"\n",
        "run",
        1,
    ),
    (
        "pair with 10^5 on every number",
        "block B = quad((0, 0), (1, 0), (1, 1), (0, 1))\nrefine B with pair(n = [1e5, 1e5, 1e5, 1e5, 1e5, 1e5])\nwrite B \"b.vtu\"\n",
        "run",
        1,
    ),
    (
        "box of 1.25 × 10^11 hexes",
        "block H = box((0, 0, 0), (1, 1, 1)) divisions [5000, 5000, 5000]\nwrite H \"h.vtu\"\n",
        "run",
        1,
    ),
    (
        "pair3d with a 10^7 number",
        "block H = box((0, 0, 0), (1, 1, 1))\nrefine H with pair3d(n = [4, 3, 1e7, 3, 4, 3, 4])\nwrite H \"h.vtu\"\n",
        "check",
        1,
    ),
    (
        "extrusion of 10^12 layers",
        "block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [10, 10, 10, 10]\nlet E = extrude(B, layers = 1e12)\n",
        "check",
        1,
    ),
    (
        "extrusion over the cap",
        "block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [1000, 1000, 1000, 1000]\nblock E = extrude(B, layers = 1000)\nwrite E \"e.vtu\"\n",
        "run",
        1,
    ),
    (
        "user blocking of 10^14 quads",
        "let W = blocking(vertices = [(0, 0), (1, 0), (1, 1), (0, 1)], quads = [[0, 1, 2, 3]], dims = [1e7, 1e7])\nprint W.elements\n",
        "run",
        1,
    ),
    (
        "network with a size of 1e-12",
        "block A = quad((0, 0), (1, 0), (1, 1), (0, 1))\nblock C = quad((1, 0), (2, 0), (2, 1), (1, 1))\nlet W = network(A, C, size = 1e-12)\nwrite W \"w.vtu\"\n",
        "check",
        1,
    ),
    // accepted: 150M hexes under the cap, but `blk check` builds no mesh
    (
        "check of a 150M-hex extrusion",
        "block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [1000, 1000, 1000, 1000]\nblock E = extrude(B, layers = 150)\nlet n = E.elements\nconstrain n == 150000000\nwrite E \"e.vtu\"\n",
        "check",
        0,
    ),
    (
        "check of a 10^8-quad block",
        "block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [1e4, 1e4, 1e4, 1e4]\nwrite B \"b.vtu\"\n",
        "check",
        0,
    ),
];

/// A refused request is answered well inside these (a regression that
/// allocates first uses gigabytes, or aborts).
const MAX_PEAK: u64 = 100 << 20;
const MAX_TIME: Duration = Duration::from_secs(20);

#[test]
fn guards_trigger_before_allocation() {
    let dir_tmp = common::scratch("resources");
    let dir = dir_tmp.path();
    let out = dir.join("out");
    let mut report = Vec::new();
    for (i, (name, src, mode, code)) in CASES.iter().enumerate() {
        let script = dir.join(format!("case{i}.blk"));
        std::fs::write(&script, src).unwrap();
        let t = Instant::now();
        let mut cmd = common::blk();
        cmd.arg(mode).arg(&script);
        if *mode == "run" {
            cmd.arg("--out").arg(&out);
        }
        let o = cmd.output().expect("runs blk");
        let time = t.elapsed();
        // the children's peak only grows: under the bound after each case
        // means each case stayed under it
        let peak = children_peak();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(*code), "{name}: {stderr}");
        if *code != 0 {
            assert!(
                stderr.contains("blk::"),
                "{name}: no diagnostic code in {stderr}"
            );
        }
        assert!(peak < MAX_PEAK, "{name}: peak memory {} MiB", peak >> 20);
        assert!(time < MAX_TIME, "{name}: {time:?}");
        report.push(format!("{name}: {time:?}, peak so far {} MiB", peak >> 20));
    }
    // nothing was written by any of them
    let written = std::fs::read_dir(&out).map(|d| d.count()).unwrap_or(0);
    assert_eq!(written, 0, "files were written");
    eprintln!("{}", report.join("\n"));
}
