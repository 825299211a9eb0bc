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
pub mod plan;
pub mod sema;
pub mod suggest;
pub mod syntax;

use diagnostics::{BoxedDiagnostic, SourceFile};

/// What checking a file gives.
pub struct Checked {
    /// The checked model, when the file has a program and no errors.
    pub model: Option<sema::Model>,
    /// The scene of the model's solids in their final poses, with the model.
    pub scene: Option<geom::Scene>,
    /// Every diagnostic found (none when clean), errors and warnings.
    pub diagnostics: Vec<BoxedDiagnostic>,
}

/// Check a source file: syntax, semantics and, when those are clean, geometry.
pub fn check(file: &SourceFile) -> Checked {
    let ast = match syntax::parse(&file.text) {
        Ok(ast) => ast,
        Err(errors) => {
            return Checked {
                model: None,
                scene: None,
                diagnostics: diagnostics::boxed(errors),
            };
        }
    };
    let analysis = sema::analyse(&ast);
    let mut diagnostics = diagnostics::boxed(analysis.diagnostics);
    let Some(model) = analysis.model else {
        return Checked {
            model: None,
            scene: None,
            diagnostics,
        };
    };
    let (scene, geometry) = geom::check(&model);
    let clean = geometry.is_empty();
    diagnostics.extend(diagnostics::boxed(geometry));
    Checked {
        model: clean.then_some(model),
        scene: scene.filter(|_| clean),
        diagnostics,
    }
}

/// Check and plan a source file. On failure, every diagnostic found; a file
/// without a program is an error here.
pub fn plan(
    file: &SourceFile,
) -> Result<(sema::Model, plan::Plan, Vec<BoxedDiagnostic>), Vec<BoxedDiagnostic>> {
    let checked = check(file);
    let (Some(model), Some(scene)) = (checked.model, checked.scene) else {
        let mut diagnostics = checked.diagnostics;
        if !diagnostics::has_errors(&diagnostics) {
            diagnostics.push(Box::new(sema::SemaError::MissingItem {
                what: "program",
                span: syntax::Span::new(0, 0),
                help: "planning orders the tasks of a `program`; add one, e.g. `program Assembly on Cell { … }`".into(),
            }));
        }
        return Err(diagnostics);
    };
    match plan::plan(&model, &scene) {
        Ok(plan) => Ok((model, plan, checked.diagnostics)),
        Err(errors) => {
            let mut diagnostics = checked.diagnostics;
            diagnostics.extend(diagnostics::boxed(errors));
            Err(diagnostics)
        }
    }
}

/// The canonical form of a source file, or the syntax diagnostics that stop it.
pub fn format(file: &SourceFile) -> Result<String, Vec<BoxedDiagnostic>> {
    syntax::parse(&file.text)
        .map(|ast| syntax::print(&ast))
        .map_err(diagnostics::boxed)
}
