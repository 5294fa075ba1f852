//! Filling sub-blocks with the fine mesh: `coons` (Coons patches with arc-length parameters, 2D and 3D), `lines` (curve node ids, edge node lines and grid frames, shared by the 2D and 3D fills), `quad` (sub-blocks, global numbering), `hex` (transfinite hexes), `blockmesh_fill` (blockMesh's edge-weighted interpolation, for imports), `extrude` (2D into hexes), `faces` (the host faces of a hex block and their names).

pub mod blockmesh_fill;
pub mod coons;
pub mod extrude;
pub mod faces;
pub mod hex;
mod lines;
mod quad;

pub use quad::*;
