//! The boundary faces the non-OpenFOAM writers use (found on the sides of
//! the sub-block grids only) are exactly the boundary part of the full
//! polyMesh: same patches, same faces, same order.

mod common;

use blkmesh::write::{polymesh, HexOutput};

const SOLIDS: &str = r#"
block H = box((0, 0, 0), (1, 1, 1)) divisions [3, 4, 5]
face H[0] named "floor"
block P = box((0, 0, 0), (1, 1, 1))
refine P with pair3d(n = [4, 3, 3, 3, 4, 3, 4])
face P[3] named "side" type wall
block K = box((0, 0, 0), (2, 2, 2))
refine K with pair3d(n = [3, 2, 2, 2, 3, 2, 3], pattern = 8)
block B = quad((0, 0), (1, 0), (1, 1), (0, 1))
refine B with pair(n = [4, 3, 1, 4, 3, 3])
edge B[0] named "wall"
block C = quad((1, 0), (2, 0), (2, 1), (1, 1)) divisions [4, 6, 4, 6]
block E = extrude(B, layers = 4, height = 0.5, ratio = 1.5)
block F = extrude(network(B, C), layers = 3, back = "lo", front = "hi")
let sizes = [H.elements, P.elements, K.elements, E.elements, F.elements]
"#;

/// What the writers take of a built 3D block.
fn output<'a>(
    solid: &'a blkmesh::build::solid::Solid,
    names: &'a blkmesh::boundary::BoundaryNames,
) -> HexOutput<'a> {
    HexOutput {
        name: &solid.name,
        template: &solid.template,
        external: &solid.external,
        internal: &solid.internal,
        mesh: solid.mesh.as_ref().expect("a mesh"),
        blocking: &solid.blocking,
        positions: &solid.positions,
        names,
    }
}

#[test]
fn boundary_faces_equal_the_polymesh_boundary() {
    let (mut s, _dir) = common::session("bfaces");
    assert!(s.run_source(SOLIDS).is_empty());
    for name in ["H", "P", "K", "E", "F"] {
        let solid = s.hex_blocks[name].built.clone().expect("built");
        let out = output(&solid, &s.boundary);
        let full = polymesh::from_view(&out.view(), false).expect("full");
        let b = polymesh::boundary_of_hexes(out.mesh, out.names).expect("boundary");
        let first = full.neighbour.len();
        assert_eq!(b.patches, full.patches, "{name}");
        assert_eq!(&b.faces[..], &full.faces[first..], "{name}");
        assert_eq!(&b.owner[..], &full.owner[first..], "{name}");
        assert_eq!(b.boundary_local, full.boundary_local, "{name}");
        let shifted: Vec<(usize, usize)> =
            full.ranges.iter().map(|&(s, n)| (s - first, n)).collect();
        assert_eq!(b.ranges, shifted, "{name}");
    }
}

/// The polyMesh writer's structural neighbours (inside the sub-block
/// grids, none on their known outer sides, matching only on the other
/// sides) are the neighbours the general face matching finds, on the
/// solids above and on every 3D script's blocks and networks.
#[test]
fn structural_face_neighbours_equal_the_general_matching() {
    let (mut s, _dir) = common::session("nbrs");
    assert!(s.run_source(SOLIDS).is_empty());
    let mut checked = 0;
    let mut networks = 0;
    let mut check = |s: &blkmesh::eval::Session, what: &str| {
        for (name, block) in &s.hex_blocks {
            let Some(mesh) = block.built.as_ref().and_then(|b| b.mesh.as_ref()) else {
                continue;
            };
            let general = polymesh::face_neighbours(&mesh.cells, mesh.nodes.len());
            // the structural path, not the general matching's fallback
            assert!(
                polymesh::GridNeighbours::new(mesh).is_some(),
                "{what} {name}"
            );
            let structural = polymesh::hex_face_neighbours(mesh);
            if let Some(i) = (0..general.len()).find(|&i| general[i] != structural[i]) {
                panic!(
                    "{what} {name}: cell {} face {}: {} vs {}",
                    i / 6,
                    i % 6,
                    general[i],
                    structural[i]
                );
            }
            checked += 1;
        }
    };
    check(&s, "solids");
    for script in [
        "channel3d",
        "bend3d",
        "refine3d",
        "cylinder3d",
        "sphere",
        "formats3d",
    ] {
        let path = format!("{}/scripts/{script}.blk", env!("CARGO_MANIFEST_DIR"));
        let (mut s, _dir) = common::session(script);
        let source = std::fs::read_to_string(&path).expect("script");
        let d = s.run_source(&source);
        assert!(d.is_empty(), "{script}: {d:?}");
        check(&s, script);
        // the script's blocks as one network (its own network, for the
        // scripts that make one): grids that meet on shared sides
        let blocks: Vec<(&str, &blkmesh::build::solid::HexBlock)> = s
            .hex_blocks
            .iter()
            .filter(|(_, b)| b.built.is_some())
            .map(|(n, b)| (n.as_ref(), b))
            .collect();
        let options = blkmesh::network::hex::HexNetworkOptions {
            mesh: true,
            ..Default::default()
        };
        if let Ok(net) = blkmesh::network::hex::build(&blocks, &options) {
            let mesh = net.mesh.as_ref().expect("a mesh");
            assert!(polymesh::GridNeighbours::new(mesh).is_some(), "{script}");
            let general = polymesh::face_neighbours(&mesh.cells, mesh.nodes.len());
            assert_eq!(
                general,
                polymesh::hex_face_neighbours(mesh),
                "{script} network"
            );
            networks += 1;
        }
    }
    assert!(
        checked >= 9 && networks >= 3,
        "{checked} meshes, {networks} networks"
    );
}

/// The polyMesh whose faces are generated as they are written (what
/// `write … "constant/polyMesh"` uses for a hex mesh) gives the same bytes,
/// file by file, ASCII and binary, as the polyMesh held in memory.
#[test]
fn streamed_polymesh_files_equal_the_held_ones() {
    let (mut s, _dir) = common::session("streamed");
    let source = format!(
        "{SOLIDS}\nface K[1] named \"top\" type wall\nblock L = box((2, 0, 0), (3, 1, 1)) divisions [2, 3, 4]\nface L[1] named \"left\" type cyclic(\"right\")\nface L[0] named \"right\" type cyclic(\"left\")\nlet m = [K.elements, L.elements]\n"
    );
    let d = s.run_source(&source);
    assert!(d.is_empty(), "{d:?}");
    let mut compared = 0;
    for name in ["H", "P", "K", "E", "F", "L"] {
        let solid = s.hex_blocks[name].built.clone().expect(name);
        let out = output(&solid, &s.boundary);
        let held = polymesh::from_view(&out.view(), true).expect("held");
        let streamed = polymesh::GridPolyMesh::new(out.mesh, out.names, true)
            .expect("grids cover the cells")
            .expect("streamed");
        assert_eq!(streamed.internal, held.neighbour.len(), "{name}");
        for file in polymesh::FILES {
            for binary in [false, true] {
                let mut a = Vec::new();
                let mut b = Vec::new();
                polymesh::write_file(&mut a, &held, file, binary, "n").expect("held");
                polymesh::write_file(&mut b, &streamed, file, binary, "n").expect("streamed");
                assert!(a == b, "{name} {file} binary={binary}");
                assert!(a.len() > 100, "{name} {file}");
                if name == "L" && file == "boundary" {
                    let text = String::from_utf8_lossy(&a);
                    assert!(text.contains("neighbourPatch  right"), "{text}");
                }
                compared += 1;
            }
        }
    }
    assert_eq!(compared, 60);
}
