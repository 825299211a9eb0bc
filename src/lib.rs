//! `asmc` — a compiler for robotic assembly programs.
//!
//! The phases are modules and data flows one way through them:
//! [`syntax`] (text → typed AST, and the canonical printer back) → `sema`
//! (names, units, types → a checked model) → `geom` → `plan` / `kin` →
//! `traj` → `emit`. The library does no printing of its own: it returns
//! values and diagnostics, and the binary (`src/main.rs`) decides what to show.

pub mod diagnostics;
pub mod geom;
pub mod io;
pub mod sema;
pub mod suggest;
pub mod syntax;

use diagnostics::{BoxedDiagnostic, SourceFile};

/// Check a source file: every diagnostic found (none when clean), and the
/// checked model when the file has a program and no errors.
pub fn check(file: &SourceFile) -> (Option<sema::Model>, Vec<BoxedDiagnostic>) {
    match syntax::parse(&file.text) {
        Ok(ast) => {
            let analysis = sema::analyse(&ast);
            let mut diags = diagnostics::boxed(analysis.diagnostics);
            let Some(model) = analysis.model else {
                return (None, diags);
            };
            let (_, geometry) = geom::check(&model);
            let clean = geometry.is_empty();
            diags.extend(diagnostics::boxed(geometry));
            (clean.then_some(model), diags)
        }
        Err(errors) => (None, diagnostics::boxed(errors)),
    }
}

/// The canonical form of a source file, or the syntax diagnostics that stop it.
pub fn format(file: &SourceFile) -> Result<String, Vec<BoxedDiagnostic>> {
    syntax::parse(&file.text)
        .map(|ast| syntax::print(&ast))
        .map_err(diagnostics::boxed)
}
