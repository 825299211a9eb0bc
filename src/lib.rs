//! `asmc` — a compiler for robotic assembly programs.
//!
//! The phases are modules and data flows one way through them:
//! [`syntax`] (text → typed AST, and the canonical printer back) → `sema`
//! (names, units, types → a checked model) → `geom` → `plan` / `kin` →
//! `traj` → `emit`. The library does no printing of its own: it returns
//! values and diagnostics, and the binary (`src/main.rs`) decides what to show.

pub mod diagnostics;
pub mod io;
pub mod suggest;
pub mod syntax;

use diagnostics::{BoxedDiagnostic, SourceFile};

/// Check a source file; returns every diagnostic found (empty when clean).
pub fn check(file: &SourceFile) -> Vec<BoxedDiagnostic> {
    match syntax::parse(&file.text) {
        Ok(_) => Vec::new(),
        Err(errors) => diagnostics::boxed(errors),
    }
}

/// The canonical form of a source file, or the syntax diagnostics that stop it.
pub fn format(file: &SourceFile) -> Result<String, Vec<BoxedDiagnostic>> {
    syntax::parse(&file.text)
        .map(|ast| syntax::print(&ast))
        .map_err(diagnostics::boxed)
}
