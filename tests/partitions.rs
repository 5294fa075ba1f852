//! `write … partitions = n` read by the real clients: OpenFOAM runs the
//! decomposed case blk wrote (`mpirun checkMesh -parallel` says Mesh OK,
//! `reconstructParMesh` from the processor directories alone gives back the
//! serial mesh, laplacianFoam in parallel — fields decomposed and
//! reconstructed through blk's addressing — gives the serial solution), for
//! the 2D channel network (one cell thick) and a 3D pair3d box; meshio reads
//! every piece of a `.pvtu`. The output is the same bytes on every run.
//!
//! Needs `scripts/ci/install-deps.sh` (OpenFOAM with mpirun, meshio);
//! `BLK_SKIP_READERS=1` skips loudly.

mod common;

use std::path::Path;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn skip() -> bool {
    if std::env::var("BLK_SKIP_READERS").as_deref() == Ok("1") {
        eprintln!("!!! BLK_SKIP_READERS=1: SKIPPING the parallel OpenFOAM / meshio tests !!!");
        return true;
    }
    false
}

/// The 3D case: a pair3d box, inlet at x = 0, outlet at x = 1.
const BOX: &str = "block H = box((0, 0, 0), (1, 1, 1))\n\
                   refine H with pair3d(n = [4, 3, 3, 3, 4, 3, 4])\n\
                   face H[0] named \"inlet\"\nface H[1] named \"outlet\"\n";

fn channel() -> String {
    std::fs::read_to_string(Path::new(ROOT).join("scripts/channel.blk")).expect("channel")
}

/// Checks one decomposed case (see tests/py/foam_parallel.py).
fn check_parallel(case: &Path, parts: usize, laplace: &[&str]) {
    let np = parts.to_string();
    let mut args = vec![case.to_str().expect("utf-8 path"), "--np", &np];
    args.extend_from_slice(laplace);
    let r = common::py("foam_parallel.py", &args);
    let label = case.display();
    assert_eq!(r["check_ok"], true, "{label}: checkMesh -parallel: {r}");
    assert_eq!(r["recon"], r["serial"], "{label}: reconstructParMesh: {r}");
    assert_eq!(r["check_cells"], r["serial"]["cells"], "{label}: {r}");
    let dev = r["max_dev"].as_f64().unwrap_or(f64::INFINITY);
    assert!(dev <= 1e-12, "{label}: reconstructed points off by {dev}");
    assert_eq!(r["parallel_converged"], true, "{label}: {r}");
    let diff = r["t_max_diff"].as_f64().unwrap_or(f64::INFINITY);
    // PCG to 1e-12 both ways; the processor boundaries change only the
    // preconditioner, not the solution
    assert!(diff < 1e-8, "{label}: parallel T differs by {diff}: {r}");
    eprintln!(
        "{label}: {parts} partitions: Mesh OK, reconstructed = serial, laplacianFoam parallel vs serial {diff:.1e}"
    );
}

/// The line blk prints after a partitioned write: (min, max, interface).
fn report(stdout: &str, path: &str) -> (usize, usize, usize) {
    let line = stdout
        .lines()
        .find(|l| l.starts_with(&format!("wrote {path}: ")))
        .unwrap_or_else(|| panic!("no report for {path} in:\n{stdout}"));
    let nums: Vec<usize> = line
        .split(|c: char| !c.is_ascii_digit())
        .filter(|s| !s.is_empty())
        .filter_map(|s| s.parse().ok())
        .collect();
    // "… N partitions, MIN..MAX cells each, F interface faces"
    let n = nums.len();
    assert!(n >= 4, "{line}");
    (nums[n - 3], nums[n - 2], nums[n - 1])
}

#[test]
fn openfoam_runs_the_decomposed_channel_and_box_in_parallel() {
    if skip() {
        return;
    }
    let tmp = common::scratch("partitions-foam");
    let dir = tmp.path();
    let src = channel()
        + "\nwrite channel \"ch2/constant/polyMesh\" partitions = 2\n\
           write channel \"ch3/constant/polyMesh\" binary partitions = 3\n";
    let out = common::run_in(dir, "channel", &src);
    let (lo, hi, faces) = report(&out, "ch3/constant/polyMesh");
    assert!(hi - lo <= hi / 10, "channel in 3: {lo}..{hi} cells");
    assert!(faces > 0, "{out}");
    let hot = [
        "--hot", "wall", "--cold", "top", "--axis", "y", "--lo", "0", "--hi", "3",
    ];
    check_parallel(&dir.join("ch2"), 2, &hot);
    check_parallel(&dir.join("ch3"), 3, &hot);
    let src = format!(
        "{BOX}write H \"box2/constant/polyMesh\" partitions = 2\n\
         write H \"box4/constant/polyMesh\" binary partitions = 4\n"
    );
    let out = common::run_in(dir, "box", &src);
    let (lo, hi, _) = report(&out, "box4/constant/polyMesh");
    assert!(hi - lo <= hi / 10, "box in 4: {lo}..{hi} cells");
    let x = [
        "--hot", "inlet", "--cold", "outlet", "--axis", "x", "--lo", "0", "--hi", "1",
    ];
    check_parallel(&dir.join("box2"), 2, &x);
    check_parallel(&dir.join("box4"), 4, &x);
    // a 3D network with templates (its shared faces on one grid) cut in 3
    let net =
        std::fs::read_to_string(Path::new(ROOT).join("scripts/refine3d.blk")).expect("refine3d");
    let net: String = net
        .lines()
        .filter(|l| !l.starts_with("write"))
        .fold(String::new(), |acc, l| acc + l + "\n")
        + "write W \"net3/constant/polyMesh\" partitions = 3\n";
    let out = common::run_in(dir, "refine3d", &net);
    let (lo, hi, _) = report(&out, "net3/constant/polyMesh");
    assert!(hi - lo <= hi / 10, "refine3d in 3: {lo}..{hi} cells");
    let x = [
        "--hot", "inlet", "--cold", "outlet", "--axis", "x", "--lo", "0", "--hi", "3",
    ];
    check_parallel(&dir.join("net3"), 3, &x);
}

/// Every file under `dir`, relative path → bytes.
fn tree(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    for f in common::files_under(dir) {
        let rel = f
            .strip_prefix(dir)
            .expect("under dir")
            .to_string_lossy()
            .into_owned();
        out.push((rel, std::fs::read(&f).expect("read")));
    }
    out.sort();
    out
}

#[test]
fn partitioned_output_is_the_same_bytes_every_run() {
    let runs: Vec<_> = (0..2)
        .map(|k| {
            let tmp = common::scratch(&format!("partitions-bytes-{k}"));
            let src = format!(
                "{BOX}write H \"box/constant/polyMesh\" partitions = 3\n\
                 write H \"boxb/constant/polyMesh\" binary partitions = 5\n\
                 write H \"box.vtu\" partitions = 3\n\
                 write H \"boxa.vtu\" ascii partitions = 2\n"
            );
            common::run_in(tmp.path(), "box", &src);
            let t = tree(tmp.path());
            (tmp, t)
        })
        .collect();
    let names: Vec<&String> = runs[0].1.iter().map(|(n, _)| n).collect();
    for want in [
        "box/processor2/constant/polyMesh/faceProcAddressing",
        "box/constant/cellDecomposition",
        "box/system/decomposeParDict",
        "box.pvtu",
        "box_2.vtu",
    ] {
        assert!(
            names.iter().any(|n| n.as_str() == want),
            "no {want}: {names:?}"
        );
    }
    assert!(!names.iter().any(|n| n.as_str() == "box.vtu"), "{names:?}");
    assert_eq!(runs[0].1, runs[1].1, "two runs wrote different files");
}

#[test]
fn fewer_partitions_remove_the_processor_directories_of_more() {
    let tmp = common::scratch("partitions-fewer");
    let dir = tmp.path();
    common::run_in(
        dir,
        "four",
        &format!("{BOX}write H \"c/constant/polyMesh\" partitions = 4\n"),
    );
    std::fs::write(dir.join("c/processor3/keep"), "x").expect("seed");
    common::run_in(
        dir,
        "two",
        &format!("{BOX}write H \"c/constant/polyMesh\" partitions = 2\n"),
    );
    for k in 0..4 {
        assert_eq!(dir.join(format!("c/processor{k}")).is_dir(), k < 2, "{k}");
    }
    let dict = std::fs::read_to_string(dir.join("c/system/decomposeParDict")).expect("dict");
    assert!(dict.contains("numberOfSubdomains 2;"), "{dict}");
    // a decomposeParDict of the user's is kept
    std::fs::write(dir.join("c/system/decomposeParDict"), "mine").expect("seed");
    common::run_in(
        dir,
        "three",
        &format!("{BOX}write H \"c/constant/polyMesh\" partitions = 3\n"),
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("c/system/decomposeParDict")).expect("dict"),
        "mine"
    );
}

#[test]
fn meshio_reads_every_piece_of_a_pvtu() {
    if skip() {
        return;
    }
    let tmp = common::scratch("partitions-pvtu");
    let dir = tmp.path();
    let src = format!(
        "{BOX}write H \"box.vtu\"\nwrite H \"p/box.vtu\" partitions = 3\n\
         write H \"pa/box.vtu\" ascii partitions = 2\n"
    );
    common::run_in(dir, "box", &src);
    let serial = dir.join("box.vtu");
    for (sub, parts) in [("p", 3), ("pa", 2)] {
        let pvtu = dir.join(sub).join("box.pvtu");
        let r = common::py(
            "pvtu_pieces.py",
            &[
                pvtu.to_str().expect("utf-8"),
                serial.to_str().expect("utf-8"),
            ],
        );
        assert_eq!(r["pieces"], parts, "{r}");
        assert_eq!(r["cells"], r["serial_cells"], "{r}");
        assert_eq!(r["points_matched"], true, "{r}");
        assert_eq!(r["partitions_ok"], true, "{r}");
        assert_eq!(r["sub_block_ok"], true, "{r}");
    }
}
