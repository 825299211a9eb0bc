//! Phase 7: output files.

pub mod gltf;
pub mod render;
pub(crate) mod svg;
pub mod trajectory;
