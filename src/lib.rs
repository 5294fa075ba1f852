//! blkmesh: structured multiblock quad meshes with local refinement by
//! singularity pairs (see ARCHITECTURE.md for the stage graph).
//!
//! Stages: `syntax` (pest → AST) → `eval` (AST → values, diagnostics) →
//! `blocking` (topology, typed ids) → `solve` (block-vertex positions) →
//! `mesh` (fine nodes and cells) → `write` (one file per format).

pub mod blocking;
pub mod boundary;
pub mod build;
pub mod codes;
pub mod diag;
pub mod divisions;
pub mod edge_mesh;
pub mod eval;
pub mod exact;
pub(crate) mod fast_hash;
pub mod fmt;
pub mod import;
pub mod intervals;
pub mod lsp;
pub mod mesh;
pub mod names;
pub mod network;
pub mod quality;
pub mod read;
pub mod recipe_test;
pub mod repl;
pub mod serve;
pub mod smoothing;
pub mod solve;
pub mod surface;
pub mod syntax;
pub mod template;
pub(crate) mod union_find;
pub mod user_blocking;
pub use build::variant_eval;
pub mod write;

pub use glam::DVec2;
