//! `blk check` never builds a 3D mesh: it answers from the blocking, and the
//! answers equal the ones the built mesh gives under `blk run`.

mod common;

use blkmesh::eval::{Options, Session};
use tempfile::TempDir;

fn session(check_only: bool, tag: &str) -> (Session, TempDir) {
    common::session_with(
        &format!("check-mode-{tag}"),
        Options {
            check_only,
            ..Options::default()
        },
    )
}

const SOLIDS: &str = r#"
block H = box((0, 0, 0), (1, 1, 1)) divisions [3, 4, 5]
block P = box((0, 0, 0), (1, 1, 1))
refine P with pair3d(n = [4, 3, 3, 3, 4, 3, 4])
block K = box((0, 0, 0), (2, 2, 2))
refine K with pair3d(n = [3, 2, 2, 2, 3, 2, 3], pattern = 8)
block G = box((0, 0, 0), (1, 1, 1)) divisions [11, 7, 7, 11, 7, 7, 7, 7, 10, 6, 6, 6]
refine G with pair3d(choose = max_min_jacobian)
block B = quad((0, 0), (1, 0), (1, 1), (0, 1))
refine B with pair(n = [4, 3, 1, 4, 3, 3])
block C = quad((1, 0), (2, 0), (2, 1), (1, 1)) divisions [4, 6, 4, 6]
block E = extrude(B, layers = 4, height = 0.5, ratio = 1.5)
block F = extrude(network(B, C), layers = 3)
let sizes = [H.elements, P.elements, K.elements, G.elements, E.elements, F.elements]
"#;

#[test]
fn check_answers_counts_from_the_blocking() {
    let (mut run, _run_dir) = session(false, "run");
    assert!(run.run_source(SOLIDS).is_empty());
    let (mut check, _check_dir) = session(true, "check");
    assert!(check.run_source(SOLIDS).is_empty());
    for name in ["H", "P", "K", "G", "E", "F"] {
        let r = run.hex_blocks[name].built.clone().expect("built");
        let c = check.hex_blocks[name].built.clone().expect("built");
        let mesh = r.mesh.as_ref().expect("blk run builds the mesh");
        assert!(c.mesh.is_none(), "{name}: blk check built a mesh");
        assert_eq!(c.elements(), mesh.cells.len() as u64, "{name}");
        assert_eq!(c.positions, r.positions, "{name}");
        assert_eq!(c.internal, r.internal, "{name}");
    }
}

#[test]
fn a_quality_member_builds_the_same_mesh_under_check() {
    let src = format!(
        "{SOLIDS}\nlet qe = E.min_scaled_jacobian\nlet qf = F.max_skewness\nlet qp = P.max_non_orthogonality\nlet q2 = B.min_element_angle\nlet n2 = network(B, C).nodes\nlet n3 = F.nodes\n"
    );
    let (mut run, _run_dir) = session(false, "run-q");
    assert!(run.run_source(&src).is_empty());
    let (mut check, _check_dir) = session(true, "check-q");
    assert!(check.run_source(&src).is_empty());
    for name in ["qe", "qf", "qp", "q2", "n2", "n3"] {
        let (a, b) = (run.bound_number(name), check.bound_number(name));
        assert!(a.is_some() && a == b, "{name}: run {a:?}, check {b:?}");
    }
    assert!(run.bound_number("n2").unwrap() > 100.0);
}
