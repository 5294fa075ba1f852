//! Tolerances follow the block's own size: the same recipe at any scale in
//! blk's range (coordinates up to 1e100, blocks at least 1e-100 across)
//! gives the same mesh, scaled; outside the range a `blk::range` diagnostic.

mod common;

/// (min scaled Jacobian, min element angle, singular point / s, hex
/// Jacobian, an interior 3D vertex / s) of the recipe at scale `s`.
fn measures(s: f64) -> Vec<f64> {
    let src = format!(
        "let s = {s:e}
block B = quad((0, 0), (s, 0), (1.3 * s, 0.9 * s), (-0.1 * s, 1.1 * s))
refine B with pair(n = [4, 3, 1, 4, 3, 3])
let j = B.min_scaled_jacobian
let a = B.min_element_angle
let px = B.singular[0].x / s
let py = B.singular[0].y / s
block H = box((0, 0, 0), (s, 2 * s, s))
refine H with pair3d(n = [4, 3, 3, 3, 4, 3, 4])
let hj = H.min_scaled_jacobian
let bx = H.bt.x / s
let bz = H.bt.z / s
"
    );
    let (mut sess, _dir) = common::session("scale");
    let d = sess.run_source(&src);
    assert!(d.is_empty(), "scale {s:e}: {d:?}");
    ["j", "a", "px", "py", "hj", "bx", "bz"]
        .iter()
        .map(|n| sess.bound_number(n).expect("a number"))
        .collect()
}

#[test]
fn the_same_recipe_at_any_scale_gives_the_same_mesh() {
    let reference = measures(1.0);
    for s in [1e-90, 1e-12, 1e-7, 1e7, 1e12, 1e90] {
        let m = measures(s);
        for (k, (a, b)) in reference.iter().zip(&m).enumerate() {
            assert!(
                (a - b).abs() <= 1e-9 * a.abs().max(1.0),
                "scale {s:e}, measure {k}: {a} vs {b}"
            );
        }
    }
}

#[test]
fn outside_the_range_is_a_diagnostic() {
    for (corner, what) in [("1e160", "huge"), ("1e-160", "tiny")] {
        let src = format!(
            "block B = quad((0, 0), ({corner}, 0), ({corner}, {corner}), (0, {corner})) divisions [2, 2, 2, 2]\nblock H = box((0, 0, 0), ({corner}, {corner}, {corner})) divisions [2, 2, 2]\n"
        );
        let (mut sess, _dir) = common::session("scale");
        let d = sess.run_source(&src);
        let codes: Vec<&str> = d.iter().map(|d| d.code).collect();
        assert_eq!(codes, ["blk::range", "blk::range"], "{what}: {d:?}");
    }
    // a small block far from the origin is still a block
    let (mut sess, _dir) = common::session("scale");
    let d = sess.run_source(
        "block B = quad((1000, 0), (1000.0000001, 0), (1000.0000001, 1e-7), (1000, 1e-7)) divisions [2, 2, 2, 2]\nlet j = B.min_scaled_jacobian\n",
    );
    assert!(d.is_empty(), "{d:?}");
}
