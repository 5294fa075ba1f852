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

#[test]
fn boundary_faces_equal_the_polymesh_boundary() {
    let (mut s, _dir) = common::session("bfaces");
    assert!(s.run_source(SOLIDS).is_empty());
    for name in ["H", "P", "K", "E", "F"] {
        let solid = s.hex_blocks[name].built.clone().expect("built");
        let out = HexOutput {
            name: &solid.name,
            template: &solid.template,
            external: &solid.external,
            internal: &solid.internal,
            mesh: solid.mesh.as_ref().expect("a mesh"),
            blocking: &solid.blocking,
            positions: &solid.positions,
            names: &s.boundary,
        };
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
