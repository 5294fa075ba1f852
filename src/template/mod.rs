//! Templates as data: `quad` (every 2D template, `midpoint`, orientation, instantiation), `hex` (`pair3d`), `patterns` (its 2/4/8 mirrored patterns).

pub mod hex;
pub mod patterns;
mod quad;

pub use quad::*;
