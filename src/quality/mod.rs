//! Element and block quality: `quad` (angles, scaled Jacobian), `hex` (scaled Jacobian, non-orthogonality, skewness, 3D smoothing).

pub mod hex;
mod quad;

pub use quad::*;
