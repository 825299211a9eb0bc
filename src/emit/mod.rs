//! Phase 7: output files.

pub mod trajectory;
