//! 3D networks (`network(H1, H2, …)` of hex blocks): conformity, sheets,
//! orientation, smoothing fixed points, face names, and the language's
//! diagnostics for blocks that do not fit together.

use blkmesh::blocking::hex::CORNER_STU;
use blkmesh::build::solid::{box_corners, expand_divisions, HexBlock};
use blkmesh::mesh::hex::{HexMesh, OUTWARD_FACES};
use blkmesh::network::hex::{build, HexNetwork, HexNetworkOptions};
use glam::DVec3;
use std::collections::BTreeMap;
mod common;

fn block(corners: [DVec3; 8], n: [u32; 3]) -> HexBlock {
    HexBlock {
        corners,
        divisions: Some(expand_divisions(&n).expect("divisions")),
        refinement: None,
        pattern: 1,
        edges: Default::default(),
        face_names: Default::default(),
        face_surfaces: Default::default(),
        built: None,
    }
}

/// The same hex with its local axes turned: new (s, t, u) = old (u, s, t)
/// `turns` times (a cyclic permutation keeps it right-handed), then
/// `flip`: a half turn about the new u axis. Returns the corners and how
/// the old divisions [nx, ny, nz] map to the new ones.
fn turned(c: [DVec3; 8], n: [u32; 3], turns: usize, flip: bool) -> ([DVec3; 8], [u32; 3]) {
    let mut c = c;
    let mut n = n;
    for _ in 0..turns {
        let old = c;
        c = CORNER_STU.map(|stu| {
            let want = [stu[1], stu[2], stu[0]];
            old[CORNER_STU.iter().position(|x| *x == want).expect("corner")]
        });
        n = [n[2], n[0], n[1]];
    }
    if flip {
        let old = c;
        c = CORNER_STU.map(|stu| {
            let want = [1 - stu[0], 1 - stu[1], stu[2]];
            old[CORNER_STU.iter().position(|x| *x == want).expect("corner")]
        });
    }
    (c, n)
}

/// A 2 × 2 × 2 network of parallelepipeds: the affine image of boxes with
/// unequal widths, each block's local axes turned its own way.
fn sheared_grid(turn: bool) -> (Vec<HexBlock>, [u32; 3]) {
    let xs = [0.0, 0.7, 2.0];
    let ys = [0.0, 1.1, 1.6];
    let zs = [0.0, 0.4, 1.3];
    let nx = [3, 5];
    let ny = [4, 2];
    let nz = [2, 6];
    let affine = |p: DVec3| {
        DVec3::new(
            p.x + 0.3 * p.y + 0.1 * p.z,
            0.9 * p.y + 0.2 * p.z,
            p.z - 0.15 * p.x,
        )
    };
    let mut out = Vec::new();
    for k in 0..2 {
        for j in 0..2 {
            for i in 0..2 {
                let c = box_corners(
                    DVec3::new(xs[i], ys[j], zs[k]),
                    DVec3::new(xs[i + 1], ys[j + 1], zs[k + 1]),
                )
                .expect("box")
                .map(affine);
                let n = [nx[i], ny[j], nz[k]];
                let idx = i + 2 * j + 4 * k;
                let (c, n) = if turn {
                    turned(c, n, idx % 3, idx % 2 == 1)
                } else {
                    (c, n)
                };
                out.push(block(c, n));
            }
        }
    }
    (out, [8, 6, 8])
}

fn network(blocks: &[HexBlock], size: Option<f64>) -> HexNetwork {
    let names: Vec<String> = (0..blocks.len()).map(|i| format!("B{i}")).collect();
    let refs: Vec<(&str, &HexBlock)> = names.iter().map(String::as_str).zip(blocks).collect();
    build(
        &refs,
        &HexNetworkOptions {
            size,
            mesh: true,
            ..Default::default()
        },
    )
    .expect("network")
}

/// Every cell face by its sorted node ids, with how many cells use it.
fn face_uses(m: &HexMesh) -> BTreeMap<[u32; 4], usize> {
    let mut uses = BTreeMap::new();
    for c in &m.cells {
        for f in OUTWARD_FACES {
            let mut k = f.map(|i| c[i]);
            k.sort_unstable();
            *uses.entry(k).or_insert(0) += 1;
        }
    }
    uses
}

fn quantized(p: DVec3) -> [i64; 3] {
    [p.x, p.y, p.z].map(|c| (c * 1e9).round() as i64)
}

#[test]
fn a_network_of_turned_blocks_is_one_conformal_mesh() {
    let (blocks, [nx, ny, nz]) = sheared_grid(true);
    let net = network(&blocks, None);
    let m = net.mesh.as_ref().expect("mesh");
    assert_eq!(m.cells.len() as u32, nx * ny * nz);
    // one structured grid: no node twice
    assert_eq!(m.nodes.len() as u32, (nx + 1) * (ny + 1) * (nz + 1));
    let mut seen = std::collections::BTreeSet::new();
    for p in &m.nodes {
        assert!(seen.insert(quantized(*p)), "duplicate node at {p}");
    }
    // every interior face in exactly two cells; the rest is the box's surface
    let uses = face_uses(m);
    assert!(uses.values().all(|&u| u <= 2));
    let boundary = uses.values().filter(|&&u| u == 1).count() as u32;
    assert_eq!(boundary, 2 * (nx * ny + ny * nz + nz * nx));
    // 12 shared faces in a 2 × 2 × 2 arrangement
    assert_eq!(net.shared_faces.len(), 12);
    // the four parallel edges of each hex and every shared edge: one sheet per
    // slab of blocks along each axis
    assert_eq!(net.sheets, 6);
}

#[test]
fn turning_the_blocks_leaves_the_nodes_where_they_were() {
    let plain = network(&sheared_grid(false).0, None);
    let turned = network(&sheared_grid(true).0, None);
    let set = |n: &HexNetwork| -> Vec<[i64; 3]> {
        let mut v: Vec<[i64; 3]> = n
            .mesh
            .as_ref()
            .expect("mesh")
            .nodes
            .iter()
            .map(|p| quantized(*p))
            .collect();
        v.sort_unstable();
        v
    };
    assert_eq!(set(&plain), set(&turned));
}

#[test]
fn a_straight_uniform_network_of_parallelepipeds_is_a_smoothing_fixed_point() {
    let net = network(&sheared_grid(true).0, None);
    let m = net.mesh.as_ref().expect("mesh");
    let moved = blkmesh::quality::hex::max_smoothing_move(m);
    let h = m.mean_edge_length();
    assert!(
        moved <= 1e-12 * h,
        "smoothing moves a node by {moved:e} (h = {h})"
    );
}

#[test]
fn a_size_gives_the_sheets_without_numbers_their_counts() {
    let mut blocks = sheared_grid(false).0;
    for b in &mut blocks {
        b.divisions = None;
    }
    blocks[0].divisions = Some(expand_divisions(&[3, 4, 2]).expect("n"));
    let net = network(&blocks, Some(0.1));
    // block 1 (the second along x) got its x count from its edges' mean length
    let b = &blocks[1];
    let mean = [0usize, 2, 4, 6]
        .iter()
        .map(|&e| {
            let (a, z) = blkmesh::blocking::hex::HEX_EDGES[e];
            (b.corners[a] - b.corners[z]).length()
        })
        .sum::<f64>()
        / 4.0;
    assert_eq!(net.external[1][0], (mean / 0.1).round() as u32);
    // and shares y and z with block 0
    assert_eq!(net.external[1][1], 4);
    assert_eq!(net.external[1][8], 2);
}

fn run(source: &str) -> (bool, String) {
    common::run_script("hex-network", source)
}

#[test]
fn blocks_that_do_not_fit_together_are_coded_diagnostics() {
    let a = "block A = box((0, 0, 0), (1, 1, 1)) divisions [2, 2, 2]\n";
    for (case, extra, code, words) in [
        (
            "gap",
            "block B = box((1.00001, 0, 0), (2, 1, 1)) divisions [2, 2, 2]\nlet W = network(A, B)\n",
            "blk::gap",
            "apart",
        ),
        (
            "t-junction",
            "block B = box((1, 0, 0), (2, 0.5, 1)) divisions [2, 2, 2]\nlet W = network(A, B)\n",
            "blk::non-matching-edge",
            "T-junction",
        ),
        (
            "overlap",
            "block B = box((0.5, 0.5, 0.5), (1.5, 1.5, 1.5)) divisions [2, 2, 2]\nlet W = network(A, B)\n",
            "blk::overlap",
            "overlap",
        ),
        (
            "sheet conflict",
            "block B = box((1, 0, 0), (2, 1, 1)) divisions [2, 3, 2]\nlet W = network(A, B)\n",
            "blk::chord-conflict",
            "one sheet joins them",
        ),
        (
            "unresolved",
            "block B = box((1, 0, 0), (2, 1, 1))\nlet W = network(A, B)\n",
            "blk::unresolved-divisions",
            "size = h",
        ),
        (
            "named interior face",
            "block B = box((1, 0, 0), (2, 1, 1)) divisions [2, 2, 2]\nface A[1] named \"wall\"\nlet W = network(A, B)\n",
            "blk::interior-name",
            "inside the network",
        ),
        (
            "pattern of 2",
            "block B = box((1, 0, 0), (2, 1, 1))\nrefine B with pair3d(n = [1, 2, 2, 1, 2, 1, 2], pattern = 2)\nlet W = network(A, B)\n",
            "blk::network",
            "pattern = 8",
        ),
        (
            "singular face shared",
            "block B = box((1, 0, 0), (2, 1, 1))\nrefine B with pair3d(n = [2, 4, 2, 2, 4, 2, 2])\nlet W = network(A, B)\n",
            "blk::network",
            "corner 0",
        ),
        (
            "graded pattern edge",
            "block B = box((1, 0, 0), (2, 1, 1))\nrefine B with pair3d(n = [1, 2, 2, 1, 2, 1, 2], pattern = 8)\nedge B[0] = graded(2)\nblock A2 = box((0, 0, 0), (1, 1, 1))\nlet W = network(A2, B, size = 0.25)\n",
            "blk::network",
            "graded or curved",
        ),
        (
            "2D with 3D",
            "block Q = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [2, 2, 2, 2]\nlet W = network(A, Q)\n",
            "blk::network",
            "not both",
        ),
    ] {
        let (ok, err) = run(&format!("{a}{extra}"));
        assert!(!ok, "{case}: expected a failure");
        assert!(err.contains(code), "{case}: no {code} in\n{err}");
        assert!(err.contains(words), "{case}: no '{words}' in\n{err}");
        assert!(err.contains("help"), "{case}: no help in\n{err}");
        assert!(!err.contains("panicked"), "{case}: {err}");
    }
}

fn pair3d_block(lo: [f64; 3], hi: [f64; 3], n: [u32; 7]) -> HexBlock {
    let p = blkmesh::template::hex::Pair3d::from_numbers(&n).expect("pair3d numbers");
    HexBlock {
        corners: box_corners(DVec3::from(lo), DVec3::from(hi)).expect("box"),
        divisions: None,
        refinement: Some(blkmesh::build::solid::HexRefinement::Given(p)),
        pattern: 1,
        edges: Default::default(),
        face_names: Default::default(),
        face_surfaces: Default::default(),
        built: None,
    }
}

#[test]
fn a_pair3d_block_inside_a_network_keeps_its_refinement_local() {
    // B refined at its corner 0 (the far corner from A); A and C plain, C
    // on B's other side in y: the neighbours see B's faces away from corner 0
    let b = pair3d_block([0.0; 3], [1.0; 3], [2, 2, 3, 2, 3, 3, 2]);
    let a = block(
        box_corners(DVec3::new(1.0, 0.0, 0.0), DVec3::new(2.0, 1.0, 1.0)).expect("box"),
        [4, 5, 6],
    );
    let mut c = block(
        box_corners(DVec3::new(0.0, 1.0, 0.0), DVec3::new(1.0, 2.0, 1.0)).expect("box"),
        [1, 1, 1],
    );
    c.divisions = None;
    let net = network(&[a, b, c], Some(0.25));
    let m = net.mesh.as_ref().expect("mesh");
    // B's faces at x = 1 and y = 1 carry its regular layout: 5 × 6 and 4 × 6
    assert_eq!(&net.external[1][..], &[6, 5, 4, 7, 4, 5, 4, 5, 8, 6, 6, 6]);
    // C takes B's x and z away from corner 0, A keeps its numbers
    assert_eq!(net.external[2][0], 4);
    assert_eq!(net.external[2][8], 6);
    assert_eq!(net.external[0][..3], [4, 5, 4]);
    let uses = face_uses(m);
    assert!(uses.values().all(|&u| u <= 2), "a face in three cells");
    let mut seen = std::collections::BTreeSet::new();
    for p in &m.nodes {
        assert!(seen.insert(quantized(*p)), "duplicate node at {p}");
    }
    // the shared faces are interior: every boundary face lies on the outer
    // surface of the L-shaped union
    let boundary: Vec<&[u32; 4]> = uses
        .iter()
        .filter(|(_, &u)| u == 1)
        .map(|(k, _)| k)
        .collect();
    for f in boundary {
        let c = f.map(|i| m.nodes[i as usize]);
        let centre = c.iter().copied().sum::<DVec3>() / 4.0;
        let outer = [centre.x, centre.y, centre.z]
            .iter()
            .any(|&v| v.abs() < 1e-12 || (v - 1.0).abs() < 1e-12 || (v - 2.0).abs() < 1e-12);
        assert!(outer, "a boundary face inside the union at {centre}");
        let on_ab = (centre.x - 1.0).abs() < 1e-12 && centre.y < 1.0;
        let on_bc = (centre.y - 1.0).abs() < 1e-12 && centre.x < 1.0;
        assert!(
            !on_ab && !on_bc,
            "a shared face left as boundary at {centre}"
        );
    }
    let (_, inverted) = net.jacobian.expect("quality");
    assert_eq!(inverted, 0);
    let moved = blkmesh::quality::hex::max_smoothing_move(m) / m.mean_edge_length();
    eprintln!("pair3d in a network: smoothing moves a node by {moved:.2e} × h");
}

/// Node positions of the grid of the sub-block called `name`.
fn grid_nodes(m: &HexMesh, name: &str) -> Vec<[i64; 3]> {
    let g = m.grids.iter().find(|g| g.name == name).expect("grid");
    g.nodes
        .iter()
        .map(|&i| quantized(m.nodes[i as usize]))
        .collect()
}

#[test]
fn an_eight_part_pattern_refines_one_block_and_leaves_its_neighbours_alone() {
    let plain = |lo: [f64; 3], hi: [f64; 3], n: [u32; 3]| {
        block(
            box_corners(DVec3::from(lo), DVec3::from(hi)).expect("box"),
            n,
        )
    };
    let mut k = pair3d_block([1.0, 0.0, 0.0], [2.0, 1.0, 1.0], [1, 2, 2, 1, 2, 1, 2]);
    k.pattern = 8;
    let around = [
        plain([0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [4, 8, 6]),
        plain([2.0, 0.0, 0.0], [3.0, 1.0, 1.0], [4, 8, 6]),
        plain([1.0, 1.0, 0.0], [2.0, 2.0, 1.0], [4, 4, 6]),
    ];
    let refined = network(
        &[around[0].clone(), k, around[1].clone(), around[2].clone()],
        None,
    );
    let unrefined = network(
        &[
            around[0].clone(),
            plain([1.0, 0.0, 0.0], [2.0, 1.0, 1.0], [4, 8, 6]),
            around[1].clone(),
            around[2].clone(),
        ],
        None,
    );
    // the pattern's outer edges carry 2 × (t + s): a plain block's numbers
    assert_eq!(refined.external, unrefined.external);
    let (m, m0) = (
        refined.mesh.as_ref().expect("mesh"),
        unrefined.mesh.as_ref().expect("mesh"),
    );
    // more cells inside K only: 8 parts of 40 hexes against 4 × 8 × 6
    assert_eq!(m.cells.len() - m0.cells.len(), 8 * 40 - 4 * 8 * 6);
    // the neighbours' nodes are where they were without the refinement
    for (b, name) in [(0, "B0"), (2, "B2"), (3, "B3")] {
        let _ = b;
        assert_eq!(grid_nodes(m, name), grid_nodes(m0, name), "{name} moved");
    }
    let uses = face_uses(m);
    assert!(uses.values().all(|&u| u <= 2));
    let boundary = uses.values().filter(|&&u| u == 1).count();
    assert_eq!(
        boundary,
        face_uses(m0).values().filter(|&&u| u == 1).count()
    );
    let mut seen = std::collections::BTreeSet::new();
    for p in &m.nodes {
        assert!(seen.insert(quantized(*p)), "duplicate node at {p}");
    }
    assert_eq!(refined.jacobian.expect("quality").1, 0);
}

#[test]
fn two_templates_meeting_face_to_face_share_every_node_of_the_face() {
    // scripts/refine3d.blk without I and O: K refined by the 8-part pattern,
    // P by pair3d turned upside down so that its regular face (a 2 × 2
    // layout around one face vertex) lies on K's top; the face vertex and
    // K's part vertex at the face's centre are one node, not two
    let mut k = pair3d_block([1.0, 0.0, 0.0], [2.0, 1.0, 1.0], [1, 2, 2, 1, 2, 1, 2]);
    k.pattern = 8;
    let mut p = pair3d_block([0.0; 3], [1.0; 3], [2, 4, 2, 2, 4, 2, 2]);
    p.corners = [
        [1.0, 1.0, 2.0],
        [2.0, 1.0, 2.0],
        [2.0, 0.0, 2.0],
        [1.0, 0.0, 2.0],
        [1.0, 1.0, 1.0],
        [2.0, 1.0, 1.0],
        [2.0, 0.0, 1.0],
        [1.0, 0.0, 1.0],
    ]
    .map(DVec3::from);
    let net = network(&[k, p], None);
    let m = net.mesh.as_ref().expect("mesh");
    let mut seen = std::collections::BTreeSet::new();
    for q in &m.nodes {
        assert!(seen.insert(quantized(*q)), "duplicate node at {q}");
    }
    let uses = face_uses(m);
    assert!(uses.values().all(|&u| u <= 2));
    // no boundary face on the shared face z = 1 inside the union
    for (f, _) in uses.iter().filter(|(_, &u)| u == 1) {
        let c = f.map(|i| m.nodes[i as usize]);
        let centre = c.iter().copied().sum::<DVec3>() / 4.0;
        assert!(
            (centre.z - 1.0).abs() > 1e-12 || centre.x < 1.0 || centre.x > 2.0,
            "a shared face left as boundary at {centre}"
        );
    }
    // every node is used by a cell
    let mut used = vec![false; m.nodes.len()];
    for c in &m.cells {
        for &i in c {
            used[i as usize] = true;
        }
    }
    assert!(used.iter().all(|&u| u), "a node no cell uses");
}

#[test]
fn grid_sides_the_fill_marks_outer_are_the_boundary() {
    let (blocks, _) = sheared_grid(true);
    let net = network(&blocks, None);
    let m = net.mesh.as_ref().expect("mesh");
    let uses = face_uses(m);
    let mut outer_sides = 0;
    for g in &m.grids {
        for axis in 0..3 {
            for high in [false, true] {
                // the fine faces of this side, by their sorted node ids
                let (e, f) = ((axis + 1) % 3, (axis + 2) % 3);
                let at = if high { g.dims[axis] } else { 0 };
                let mut all_once = true;
                for x in 0..g.dims[e] {
                    for y in 0..g.dims[f] {
                        let corner = |dx: u32, dy: u32| {
                            let mut idx = [0u32; 3];
                            idx[axis] = at;
                            idx[e] = x + dx;
                            idx[f] = y + dy;
                            g.node(idx[0], idx[1], idx[2])
                        };
                        let mut k = [corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)];
                        k.sort_unstable();
                        all_once &= uses.get(&k) == Some(&1);
                    }
                }
                assert_eq!(
                    g.outer_side(axis, high),
                    all_once,
                    "{} {axis} {high}",
                    g.name
                );
                outer_sides += usize::from(all_once);
            }
        }
    }
    // 2 × 2 × 2 blocks: 4 on each face of the box
    assert_eq!(outer_sides, 24);
    // the quality and the polyMesh's boundary do not depend on the flags
    let mut unflagged = m.clone();
    for g in &mut unflagged.grids {
        g.outer = [false; 6];
    }
    let (q1, q2) = (
        blkmesh::quality::hex::quality(m),
        blkmesh::quality::hex::quality(&unflagged),
    );
    assert_eq!(format!("{q1:?}"), format!("{q2:?}"));
}
