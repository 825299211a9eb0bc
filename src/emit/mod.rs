//! Phase 7: output files.

pub mod gltf;
pub mod render;
pub mod steps;
pub(crate) mod svg;
pub mod trajectory;
