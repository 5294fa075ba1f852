//! Filling sub-blocks with the fine mesh: `quad` (Coons patches, global numbering), `hex` (transfinite hexes), `extrude` (2D into hexes), `faces` (the host faces of a hex block and their names).

pub mod extrude;
pub mod faces;
pub mod hex;
mod quad;

pub use quad::*;
