//! Blockings: block vertices, sub-blocks, edges with division numbers, typed ids. `quad` for 2D, `hex` for 3D.

pub mod hex;
mod quad;

pub use quad::*;
