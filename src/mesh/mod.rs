//! Filling sub-blocks with the fine mesh: `coons` (Coons patches with arc-length parameters, 2D and 3D), `quad` (sub-blocks, global numbering), `hex` (transfinite hexes), `extrude` (2D into hexes), `faces` (the host faces of a hex block and their names).

pub mod coons;
pub mod extrude;
pub mod faces;
pub mod hex;
mod quad;

pub use quad::*;
