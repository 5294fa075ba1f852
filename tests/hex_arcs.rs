//! Circular arcs on 3D block edges: `edge H[k] = arc((x, y, z))`.

mod common;

use blkmesh::build::solid::Solid;
use blkmesh::eval::Session;
use glam::DVec3;
use std::rc::Rc;
use tempfile::TempDir;

fn session(tag: &str) -> (Session, TempDir) {
    common::session(&format!("hex-arcs-{tag}"))
}

fn solid(s: &Session, name: &str) -> Rc<Solid> {
    s.hex_blocks[name].built.clone().expect("built")
}

/// Circumcentre of three points (independent of the library's Arc3).
fn circumcentre(a: DVec3, b: DVec3, c: DVec3) -> DVec3 {
    let (u, v) = (b - a, c - a);
    let w = u.cross(v);
    a + (u.length_squared() * v - v.length_squared() * u).cross(w) / (2.0 * w.length_squared())
}

// box (0,0,0)-(1,1,1), edge 0 from (0,0,0) to (1,0,0) bulging outward (−y)
const A: DVec3 = DVec3::new(0.0, 0.0, 0.0);
const B: DVec3 = DVec3::new(1.0, 0.0, 0.0);
const M: DVec3 = DVec3::new(0.5, -0.3, 0.0);

fn max_radial_deviation(pts: &[DVec3]) -> f64 {
    let c = circumcentre(A, M, B);
    let r = (A - c).length();
    pts.iter()
        .map(|p| ((*p - c).length() - r).abs().max(p.z.abs()))
        .fold(0.0, f64::max)
}

#[test]
fn structured_block_with_an_arc_edge() {
    let (mut s, dir) = session("structured");
    let d = s.run_source(
        "block H = box((0, 0, 0), (1, 1, 1)) divisions [6, 4, 3]\n\
         edge H[0] = arc((0.5, -0.3, 0))\n\
         write H \"h.vtk\"\n",
    );
    assert!(d.is_empty(), "{d:?}");
    let h = solid(&s, "H");
    assert_eq!(h.quality().expect("quality").inverted, 0);
    assert!(h.quality().expect("quality").min_scaled_jacobian > 0.0);
    let g = &h.mesh.as_ref().expect("mesh").grids[0];
    let edge: Vec<DVec3> = (0..=6)
        .map(|i| h.mesh.as_ref().expect("mesh").nodes[g.node(i, 0, 0) as usize])
        .collect();
    let dev = max_radial_deviation(&edge);
    println!(
        "structured: max radial deviation {dev:e}, min SJ {}",
        h.quality().expect("quality").min_scaled_jacobian
    );
    assert!(dev < 1e-12, "{dev}");
    // 6 divisions: node 3 is the through-point (symmetric arc)
    assert!((edge[3] - M).length() < 1e-12, "{}", edge[3]);
    assert_eq!(edge[0], A);
    assert_eq!(edge[6], B);
    // the edge really bulges: interior nodes below y = 0
    assert!(edge[1..6].iter().all(|p| p.y < -0.05));
    assert!(dir.path().join("h.vtk").exists());
}

#[test]
fn pair3d_block_with_a_graded_arc_edge() {
    let (mut s, dir) = session("pair3d");
    let d = s.run_source(
        "block H = box((0, 0, 0), (1, 1, 1))\n\
         edge H[0] = arc((0.5, -0.3, 0), ratio = 2)\n\
         refine H with pair3d(n = [4, 3, 3, 3, 4, 3, 4])\n\
         write H \"h.vtk\"\n\
         write H \"foam/system/blockMeshDict\"\n",
    );
    assert!(d.is_empty(), "{d:?}");
    let h = solid(&s, "H");
    assert_eq!(h.quality().expect("quality").inverted, 0);
    let curve = &h.blocking.curves[0].nodes;
    assert_eq!(curve.len() as u32, h.external[0] + 1);
    // every node of host edge 0 is a mesh node and on the circle
    for p in curve {
        assert!(
            h.mesh.as_ref().expect("mesh").nodes.iter().any(|q| q == p),
            "{p} not a mesh node"
        );
    }
    let dev = max_radial_deviation(curve);
    println!(
        "pair3d: {} hexes, max radial deviation {dev:e}, min SJ {}",
        h.mesh.as_ref().expect("mesh").cells.len(),
        h.quality().expect("quality").min_scaled_jacobian
    );
    assert!(dev < 1e-12, "{dev}");
    // block vertices on edge 0 sit at the arc node with their index
    for (v, bv) in h.blocking.vertices.iter().enumerate() {
        for &(c, i) in &bv.on_curves {
            if c == 0 {
                assert_eq!(h.positions[v], curve[i as usize], "{}", bv.name);
            }
        }
    }
    // blockMeshDict reproduces the curved edge as a polyLine
    let dict = std::fs::read_to_string(dir.path().join("foam/system/blockMeshDict")).unwrap();
    assert!(dict.contains("polyLine"), "{dict}");
}

fn errors(src: &str) -> String {
    let (mut s, _dir) = session("err");
    let d = s.run_source(src);
    assert!(!d.is_empty(), "expected a diagnostic for {src}");
    format!("{d:?}")
}

#[test]
fn bad_arcs_are_diagnostics() {
    let e = errors(
        "block H = box((0, 0, 0), (1, 1, 1)) divisions [4, 4, 4]\nedge H[0] = arc((0.5, 0, 0))\n",
    );
    assert!(e.contains("straight line"), "{e}");
    let e = errors(
        "block H = box((0, 0, 0), (1, 1, 1)) divisions [4, 4, 4]\nedge H[0] = arc((0.5, -0.2))\n",
    );
    assert!(e.contains("3D points"), "{e}");
    let e = errors(
        "block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [4, 4, 4, 4]\nedge B[0] = arc((0.5, -0.2, 0))\n",
    );
    assert!(e.contains("2D points"), "{e}");
    // an arc bulging far inward inverts hexes: a diagnostic, nothing written
    let e = errors(
        "block H = box((0, 0, 0), (1, 1, 1)) divisions [4, 4, 4]\nedge H[0] = arc((0.5, 1.6, 0))\nwrite H \"x.vtk\"\n",
    );
    assert!(e.contains("inverted"), "{e}");
}

/// Largest 3D smoothing move over interior nodes / mean edge (as in
/// tests/hex_lang.rs, on the in-memory mesh).
fn smoothing_move(h: &Solid) -> f64 {
    const S: [f64; 8] = [1.0, -1.0, 1.0, -1.0, -1.0, 1.0, -1.0, 1.0];
    let pts = &h.mesh.as_ref().expect("mesh").nodes;
    let mut sum = vec![DVec3::ZERO; pts.len()];
    let mut cnt = vec![0.0; pts.len()];
    let mut edge = 0.0;
    for c in &h.mesh.as_ref().expect("mesh").cells {
        let c = c.map(|i| i as usize);
        let d: DVec3 = (0..8).map(|j| S[j] * pts[c[j]]).sum();
        for i in 0..8 {
            sum[c[i]] += pts[c[i]] - S[i] * d;
            cnt[c[i]] += 1.0;
        }
        edge += (pts[c[1]] - pts[c[0]]).length()
            + (pts[c[3]] - pts[c[0]]).length()
            + (pts[c[4]] - pts[c[0]]).length();
    }
    let hh = edge / (3 * h.mesh.as_ref().expect("mesh").cells.len()) as f64;
    (0..pts.len())
        .filter(|&i| !h.mesh.as_ref().expect("mesh").boundary[i] && cnt[i] > 0.0)
        .map(|i| (sum[i] / cnt[i] - pts[i]).length())
        .fold(0.0, f64::max)
        / hh
}

#[test]
fn arc_meshes_are_not_smoothing_fixed_points() {
    // exactness (docs/design.md §8.7) needs straight, uniform host edges: the same
    // pair3d block is a fixed point when straight and is not with an arc
    let (mut s, _dir) = session("fixed");
    let d = s.run_source(
        "block S = box((0, 0, 0), (1, 1, 1))\n\
         refine S with pair3d(n = [4, 3, 3, 3, 4, 3, 4])\n\
         block H = box((0, 0, 0), (1, 1, 1))\n\
         edge H[0] = arc((0.5, -0.3, 0))\n\
         refine H with pair3d(n = [4, 3, 3, 3, 4, 3, 4])\n",
    );
    assert!(d.is_empty(), "{d:?}");
    let straight = smoothing_move(&solid(&s, "S"));
    let curved = smoothing_move(&solid(&s, "H"));
    println!("smoothing move / mean edge: straight {straight:e}, arc {curved:e}");
    assert!(straight < 1e-12, "{straight}");
    assert!(
        curved > 1e-6,
        "an arc mesh should not be a fixed point: {curved}"
    );
}
