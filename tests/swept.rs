//! 2D templates swept through hex blocks (`refine H with pair(…, along =
//! z)`): the swept mesh is the 2D template's mesh extruded — checked
//! against the 2D build of the same template on the same quad, for every
//! sweep axis and orientation — a smoothing fixed point on a straight
//! uniform box, local inside a 3D network, and its misuses are coded
//! diagnostics.

use blkmesh::build::solid::{box_corners, build_block3, HexBlock, HexRefinement, SweptTemplate};
use blkmesh::build::{BlockSpec, Internal, Objective, Refinement};
use blkmesh::edge_mesh::{Distribution, EdgeMesh, Shape};
use blkmesh::network::hex::{build, HexNetworkOptions};
use blkmesh::template::Orientation;
use glam::{DVec2, DVec3};
use std::collections::BTreeMap;
mod common;

fn swept(
    template: &'static str,
    n: &[u32],
    orientation: Orientation,
    axis: usize,
) -> SweptTemplate {
    SweptTemplate {
        template,
        n: Some(n.to_vec()),
        objective: Objective::MaxMinAngle,
        min: 1,
        orientation,
        axis,
        layers: None,
    }
}

/// The 3D point of frame coordinates (u, v) on the caps and w across, for
/// a sweep along `axis` (the frame is the block's axes turned so that the
/// sweep is its third).
fn frame_point(axis: usize, u: f64, v: f64, w: f64) -> DVec3 {
    match axis {
        0 => DVec3::new(w, u, v),
        1 => DVec3::new(v, w, u),
        _ => DVec3::new(u, v, w),
    }
}

fn frame_coords(axis: usize, p: DVec3) -> (DVec2, f64) {
    match axis {
        0 => (DVec2::new(p.y, p.z), p.x),
        1 => (DVec2::new(p.z, p.x), p.y),
        _ => (DVec2::new(p.x, p.y), p.z),
    }
}

fn key2(p: DVec2) -> [i64; 2] {
    [p.x, p.y].map(|c| (c * 1e9).round() as i64)
}

/// A quad with a graded edge 0 in 2D, and the same quad swept along
/// `axis` (depth 0.7, `layers` across graded 2:1) as a hex block: the 3D
/// nodes are the 2D nodes at every layer level, and the hexes are the quads
/// times the layers.
fn compare_with_2d(template: &'static str, n: &[u32], orientation: Orientation, axis: usize) {
    let quad = [
        DVec2::new(0.0, 0.0),
        DVec2::new(2.0, 0.2),
        DVec2::new(2.3, 1.4),
        DVec2::new(-0.1, 1.0),
    ];
    let ratio = 1.7;
    let graded = |r: f64| EdgeMesh {
        shape: Shape::Line,
        distribution: Distribution::Geometric { ratio: r },
    };
    let def = blkmesh::template::find(template).expect("template");
    let spec = BlockSpec {
        name: "Q".into(),
        corners: quad.to_vec(),
        edges: vec![
            graded(ratio),
            EdgeMesh::default(),
            EdgeMesh::default(),
            EdgeMesh::default(),
        ],
        edge_names: vec![String::new(); 4],
        edge_named: vec![false; 4],
        divisions: None,
        refinement: Some(Refinement {
            template: def,
            internal: Internal::Given(n.to_vec()),
            orientation,
            exact: false,
        }),
    };
    let b2 = blkmesh::build::build(&spec, false).expect("2D build");
    let m2 = b2.mesh.as_ref().expect("2D mesh");

    let mut t = swept(template, n, orientation, axis);
    let layers = 3;
    t.layers = Some(layers);
    let frame = t.frame();
    let fe = t.frame_edges();
    let depth = 0.7;
    let mut corners = [DVec3::ZERO; 8];
    for f in 0..8 {
        let q = quad[f % 4];
        corners[frame[f]] = frame_point(axis, q.x, q.y, if f < 4 { 0.0 } else { depth });
    }
    let mut edges: [Option<EdgeMesh>; 12] = Default::default();
    // the graded 2D edge on both caps, and the edges across graded 2:1,
    // each given in the block edge's own direction
    for (e, r) in [
        (0, ratio),
        (4, ratio),
        (8, 2.0),
        (9, 2.0),
        (10, 2.0),
        (11, 2.0),
    ] {
        let (k, forward) = fe[e];
        edges[k] = Some(graded(if forward { r } else { 1.0 / r }));
    }
    let block = HexBlock {
        corners,
        divisions: None,
        refinement: Some(HexRefinement::Swept(t)),
        pattern: 1,
        edges,
        face_names: Default::default(),
        face_surfaces: Default::default(),
        built: None,
    };
    let s = build_block3("H", &block, true).expect("swept build");
    let m3 = s.mesh.as_ref().expect("3D mesh");
    let what = format!("{template} {orientation} along {axis}");
    assert_eq!(m3.cells.len(), m2.cells.len() * layers as usize, "{what}");
    assert_eq!(
        m3.nodes.len(),
        m2.nodes.len() * (layers as usize + 1),
        "{what}"
    );
    let levels = blkmesh::mesh::extrude::layer_levels(0.0, depth, layers, 2.0);
    let flat: std::collections::BTreeSet<[i64; 2]> = m2.nodes.iter().map(|p| key2(*p)).collect();
    let mut per_level: BTreeMap<usize, usize> = BTreeMap::new();
    for p in &m3.nodes {
        let (uv, w) = frame_coords(axis, *p);
        assert!(
            flat.contains(&key2(uv)),
            "{what}: node {p} is not over a 2D node"
        );
        let level = levels
            .iter()
            .position(|z| (z - w).abs() <= 1e-12)
            .unwrap_or_else(|| panic!("{what}: node {p} off the layer levels {levels:?}"));
        *per_level.entry(level).or_default() += 1;
    }
    assert!(
        per_level.values().all(|&c| c == m2.nodes.len()),
        "{what}: {per_level:?}"
    );
    // the closest 3D node to every 2D node, to round-off
    let mut worst: f64 = 0.0;
    for p in &m2.nodes {
        let best = m3
            .nodes
            .iter()
            .map(|q| (frame_coords(axis, *q).0 - *p).length())
            .fold(f64::INFINITY, f64::min);
        worst = worst.max(best);
    }
    assert!(
        worst <= 1e-12,
        "{what}: a 2D node is {worst:e} from the swept mesh"
    );
    let q = s.quality().expect("quality");
    assert_eq!(q.inverted, 0, "{what}");
}

#[test]
fn a_swept_template_is_the_2d_mesh_extruded_along_every_axis_and_orientation() {
    for axis in 0..3 {
        for (corner, mirror) in [(0, false), (1, false), (2, true), (3, true)] {
            let o = Orientation::new(corner, mirror, 4);
            compare_with_2d("pair", &[4, 3, 1, 4, 3, 2], o, axis);
            compare_with_2d("pair_apart", &[3, 3, 2, 3, 3, 2, 2, 2], o, axis);
        }
    }
}

#[test]
fn a_swept_template_on_a_straight_uniform_box_is_a_smoothing_fixed_point() {
    let mut t = swept("pair", &[4, 3, 1, 4, 3, 2], Orientation::default(), 1);
    t.layers = Some(5);
    let block = HexBlock {
        corners: box_corners(DVec3::ZERO, DVec3::new(1.0, 0.6, 2.0)).expect("box"),
        divisions: None,
        refinement: Some(HexRefinement::Swept(t)),
        pattern: 1,
        edges: Default::default(),
        face_names: Default::default(),
        face_surfaces: Default::default(),
        built: None,
    };
    let s = build_block3("H", &block, true).expect("build");
    let m = s.mesh.as_ref().expect("mesh");
    let moved = blkmesh::quality::hex::max_smoothing_move(m) / m.mean_edge_length();
    assert!(moved <= 1e-12, "smoothing moves a node by {moved:e} × h");
}

#[test]
fn a_swept_block_in_a_network_changes_only_the_sheets_it_promises() {
    // I | K | O along x, one cell thick in z; K is a pair swept along z with
    // N = [12, 5, 7, 10]: I meets its left side (10), O its right side (5)
    let bx = common::hex_box;
    let i = bx([0.0, 0.0, 0.0], [1.0, 1.0, 0.1], Some([6, 10, 2]));
    let mut k = bx([1.0, 0.0, 0.0], [2.0, 1.0, 0.1], None);
    k.refinement = Some(HexRefinement::Swept(swept(
        "pair",
        &[4, 3, 1, 4, 3, 2],
        Orientation::default(),
        2,
    )));
    let o = bx([2.0, 0.0, 0.0], [3.0, 1.0, 0.1], None);
    let blocks = [("I", &i), ("K", &k), ("O", &o)];
    let net = build(
        &blocks,
        &HexNetworkOptions {
            size: Some(0.1),
            mesh: true,
            ..Default::default()
        },
    )
    .expect("network");
    assert_eq!(net.external[0], [6, 10, 6, 10, 6, 10, 6, 10, 2, 2, 2, 2]);
    assert_eq!(net.external[1], [12, 5, 7, 10, 12, 5, 7, 10, 2, 2, 2, 2]);
    // O takes K's right side (5) and its own x from the size
    assert_eq!(net.external[2], [10, 5, 10, 5, 10, 5, 10, 5, 2, 2, 2, 2]);
    let m = net.mesh.as_ref().expect("mesh");
    assert_eq!(m.cells.len(), 2 * (60 + 70 + 50));
    // conformal: every face in at most two cells, no node twice
    let mut uses: BTreeMap<[u32; 4], usize> = BTreeMap::new();
    for c in &m.cells {
        for f in blkmesh::mesh::hex::OUTWARD_FACES {
            let mut key = f.map(|i| c[i]);
            key.sort_unstable();
            *uses.entry(key).or_default() += 1;
        }
    }
    assert!(uses.values().all(|&u| u <= 2));
    let mut seen = std::collections::BTreeSet::new();
    for p in &m.nodes {
        assert!(
            seen.insert([p.x, p.y, p.z].map(|c| (c * 1e9).round() as i64)),
            "node {p} twice"
        );
    }
    // the faces x = 1 and x = 2 are interior: 10 × 2 and 5 × 2 faces
    let interior_at = |x: f64| {
        uses.iter()
            .filter(|(key, &u)| {
                u == 2
                    && key
                        .iter()
                        .all(|&n| (m.nodes[n as usize].x - x).abs() < 1e-12)
            })
            .count()
    };
    assert_eq!(interior_at(1.0), 20);
    assert_eq!(interior_at(2.0), 10);
}

#[test]
fn misuses_of_a_swept_template_are_coded_diagnostics() {
    let plain = "block A = box((0, 0, 0), (1, 1, 1)) divisions [4, 4, 4]\n";
    for (case, source, code, words) in [
        (
            "a cap met by a neighbour",
            format!("{plain}block B = box((0, 0, 1), (1, 1, 2))\nrefine B with pair(n = [1, 1, 1, 1, 1, 1], layers = 2)\nlet W = network(A, B)\nprint W\n"),
            "blk::network",
            "is a cap of the swept template",
        ),
        (
            "choose without cap numbers that fit",
            "block B = box((0, 0, 0), (1, 1, 1)) divisions [4, 4, 4]\nrefine B with pair(choose = max_min_angle)\nprint B\n".to_string(),
            "blk::infeasible",
            "cannot meet the cap divisions [4, 4, 4, 4]",
        ),
        (
            "an axis that is not one",
            "block B = box((0, 0, 0), (1, 1, 1))\nrefine B with pair(n = [4, 3, 1, 4, 3, 2], along = w)\n".to_string(),
            "blk::argument",
            "`along` takes the block's local axis x, y or z",
        ),
        (
            "no number across, alone",
            "block B = box((0, 0, 0), (1, 1, 1))\nrefine B with pair(n = [4, 3, 1, 4, 3, 2])\nprint B\n".to_string(),
            "blk::no-divisions",
            "no divisions across the swept template",
        ),
        (
            "divisions that the template does not give",
            "block B = box((0, 0, 0), (1, 1, 1)) divisions [4, 4, 4]\nrefine B with pair(n = [4, 3, 1, 4, 3, 2])\n".to_string(),
            "blk::divisions-mismatch",
            "gives edge 0 12 divisions, but the block has 4",
        ),
        (
            "auto orientation",
            "block B = box((0, 0, 0), (1, 1, 1))\nrefine B with pair(n = [4, 3, 1, 4, 3, 2], corner = auto, layers = 2)\n".to_string(),
            "blk::argument",
            "takes one orientation",
        ),
    ] {
        let (ok, err) = common::run_script("swept", &source);
        assert!(!ok, "{case}: the script ran");
        assert!(err.contains(code), "{case}: expected {code}:\n{err}");
        assert!(err.contains(words), "{case}: expected «{words}»:\n{err}");
        assert!(!err.contains("panicked"), "{case}: {err}");
    }
}

#[test]
fn choose_on_a_swept_block_picks_what_the_2d_block_picks() {
    // the channel's transition block: pair_apart on [16, 8, 8, 8]
    let dir = common::scratch("swept-choose");
    let src = "block Q = quad((0, 0.3), (2, 0.3), (2, 1.4), (0, 1.4)) divisions [16, 8, 8, 8]\n\
               refine Q with pair_apart(choose = max_min_angle)\n\
               print Q.n\n\
               block H = box((0, 0.3, 0), (2, 1.4, 1)) divisions [16, 8, 8, 8, 16, 8, 8, 8, 6, 6, 6, 6]\n\
               refine H with pair_apart(choose = max_min_angle, along = z)\n\
               print H.n\n";
    let path = dir.path().join("c.blk");
    std::fs::write(&path, src).expect("script");
    let out = common::blk().arg("run").arg(&path).output().expect("blk");
    assert!(out.status.success(), "{}", common::stderr(&out));
    let text = common::stdout(&out);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 2, "{text}");
    // the 3D vector is the 2D one with the layers appended
    let two = lines[0].trim_end_matches(']');
    assert!(lines[1].starts_with(two), "{text}");
    assert!(lines[1].ends_with(", 6]"), "{text}");
}
