//! Phase 7: output files.

pub mod render;
pub mod svg;
pub mod trajectory;
