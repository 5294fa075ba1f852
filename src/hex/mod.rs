//! Hex blockings (docs/design.md §8.1 and §8.2–§8.3): topology, the
//! 3D block-vertex energy, the fine fill by trilinearly blended transfinite
//! interpolation, hex quality, extrusion of 2D results and the paper's
//! genuine 3D template (Fig. 16).
//!
//! Hex corner order is VTK's: bottom face 0,1,2,3 counter-clockwise seen from
//! above, then the top face 4,5,6,7 over them. Local coordinates
//! (s, t, u) ∈ [0,1]³: corner i sits at [`CORNER_STU`]`[i]`; `dims[0]` runs
//! along 0→1, `dims[1]` along 0→3, `dims[2]` along 0→4.

pub mod arc3;
pub mod blocking;
pub mod extrude;
pub mod faces;
pub mod lang;
pub mod mesh;
pub mod mirror;
pub mod quality;
pub mod solve;
pub mod template3d;

pub use blocking::{Hex, HexBlocking, HexVertex};
pub use mesh::{fill, HexMesh};
pub use solve::solve_positions;

/// Local (s, t, u) of each hex corner, VTK order.
pub const CORNER_STU: [[u32; 3]; 8] = [
    [0, 0, 0],
    [1, 0, 0],
    [1, 1, 0],
    [0, 1, 0],
    [0, 0, 1],
    [1, 0, 1],
    [1, 1, 1],
    [0, 1, 1],
];

/// Sign of each corner in the trilinear stu coefficient, (−1)^(s+t+u)
/// (up to a global sign): D = Σ SIGN3[i] x_i.
pub const SIGN3: [f64; 8] = [1.0, -1.0, 1.0, -1.0, -1.0, 1.0, -1.0, 1.0];

/// The 12 hex edges (VTK order) as local corner pairs.
pub const HEX_EDGES: [(usize, usize); 12] = [
    (0, 1),
    (1, 2),
    (2, 3),
    (3, 0),
    (4, 5),
    (5, 6),
    (6, 7),
    (7, 4),
    (0, 4),
    (1, 5),
    (2, 6),
    (3, 7),
];

/// The 6 hex faces as (local corners a, b, c, d cyclic with a at the
/// face's local origin, b along its first free axis, d along its second;
/// the fixed axis; its value; the two free axes).
pub const HEX_FACES: [([usize; 4], usize, u32, [usize; 2]); 6] = [
    ([0, 1, 2, 3], 2, 0, [0, 1]),
    ([4, 5, 6, 7], 2, 1, [0, 1]),
    ([0, 1, 5, 4], 1, 0, [0, 2]),
    ([3, 2, 6, 7], 1, 1, [0, 2]),
    ([0, 3, 7, 4], 0, 0, [1, 2]),
    ([1, 2, 6, 5], 0, 1, [1, 2]),
];
