//! The block-vertex energy and its solve: `quad` for 2D blockings, `hex` for hex blockings (boundary faces first, then the volume).

pub mod hex;
mod quad;

pub use quad::*;
