//! `asmc` — a compiler for robotic assembly programs.
//!
//! The phases are modules and data flows one way through them:
//! [`syntax`] (text → typed AST, and the canonical printer back) → `sema`
//! (names, units, types → a checked model) → `geom` → `plan` / `kin` →
//! `traj` → `emit`. The library does no printing of its own: it returns
//! values and diagnostics, and the command line's layer ([`cli`], run by
//! `src/main.rs`) decides what to show.

pub mod base;
pub mod cli;
pub mod diagnostics;
pub mod emit;
pub mod geom;
pub mod include;
pub mod io;
pub mod kin;
pub mod lsp;
pub mod plan;
pub mod reseq;
pub mod sema;
pub(crate) mod suggest;
pub mod syntax;
pub mod traj;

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
    let ast = match syntax::parse(&file.text).and_then(|ast| include::expand(file, &ast)) {
        Ok(ast) => ast,
        Err(errors) => {
            return Checked {
                model: None,
                scene: None,
                diagnostics: diagnostics::boxed(errors),
            };
        }
    };
    let dir = std::path::Path::new(&file.name).parent();
    let analysis = sema::analyse_in(&ast, dir);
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

/// The checked model and scene of a file that must have a program; `purpose`
/// says what the program is needed for, in the diagnostic when it is missing.
pub fn checked_program(
    file: &SourceFile,
    purpose: &str,
) -> Result<(sema::Model, geom::Scene, Vec<BoxedDiagnostic>), Vec<BoxedDiagnostic>> {
    let checked = check(file);
    match (checked.model, checked.scene) {
        (Some(model), Some(scene)) => Ok((model, scene, checked.diagnostics)),
        _ => {
            let mut diagnostics = checked.diagnostics;
            if !diagnostics::has_errors(&diagnostics) {
                diagnostics.push(Box::new(sema::SemaError::MissingItem {
                    what: "program",
                    span: syntax::Span::new(0, 0),
                    help: format!("{purpose}; add one, e.g. `program Assembly on Cell {{ … }}`"),
                }));
            }
            Err(diagnostics)
        }
    }
}

/// Check and plan a source file. On failure, every diagnostic found; a file
/// without a program is an error here.
pub fn plan(
    file: &SourceFile,
) -> Result<(sema::Model, plan::Plan, Vec<BoxedDiagnostic>), Vec<BoxedDiagnostic>> {
    planned(file).map(|(model, _, plan, diagnostics)| (model, plan, diagnostics))
}

/// [`plan()`], with the scene.
pub fn planned(
    file: &SourceFile,
) -> Result<(sema::Model, geom::Scene, plan::Plan, Vec<BoxedDiagnostic>), Vec<BoxedDiagnostic>> {
    let (model, scene, mut diagnostics) =
        checked_program(file, "planning orders the tasks of a `program`")?;
    match plan::plan(&model, &scene) {
        Ok((plan, warnings)) => {
            diagnostics.extend(diagnostics::boxed(warnings));
            Ok((model, scene, plan, diagnostics))
        }
        Err(errors) => {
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

/// Check and compile a source file to a trajectory. On failure, every
/// diagnostic found; warnings travel with the result.
pub fn compile(
    file: &SourceFile,
) -> Result<(sema::Model, traj::Trajectory, Vec<BoxedDiagnostic>), Vec<BoxedDiagnostic>> {
    compiled(file).map(|(model, compiled, diagnostics)| (model, compiled.trajectory, diagnostics))
}

/// [`compile`], with what the collision pass found: the paths planned
/// around obstacles, the nearest approach per task.
pub fn compiled(
    file: &SourceFile,
) -> Result<(sema::Model, traj::lower::Compiled, Vec<BoxedDiagnostic>), Vec<BoxedDiagnostic>> {
    let (model, scene, mut diagnostics) =
        checked_program(file, "compiling lowers a `program` to joint motion")?;
    match traj::lower(&model, &scene) {
        Ok(mut compiled) => {
            diagnostics.extend(diagnostics::boxed(std::mem::take(&mut compiled.warnings)));
            Ok((model, compiled, diagnostics))
        }
        Err(errors) => {
            diagnostics.extend(diagnostics::boxed(errors));
            Err(diagnostics)
        }
    }
}

/// Check a source file and lay out its motion steps (tool poses, before any
/// inverse kinematics). On failure, every diagnostic found.
pub fn motion_steps(
    file: &SourceFile,
) -> Result<(sema::Model, Vec<traj::steps::Step>, Vec<BoxedDiagnostic>), Vec<BoxedDiagnostic>> {
    let (model, scene, mut diagnostics) =
        checked_program(file, "the motion steps are those of a `program`")?;
    let planned = traj::steps::plan(&model, &scene);
    match planned.failure {
        Some(e) => {
            diagnostics.push(Box::new(e));
            Err(diagnostics)
        }
        None => Ok((model, planned.steps, diagnostics)),
    }
}

/// Everything the pictures draw, from one check: the model, its scene, its
/// plan and its compiled trajectory, with the warnings met.
pub struct Compiled {
    pub model: sema::Model,
    pub scene: geom::Scene,
    pub plan: plan::Plan,
    pub trajectory: traj::Trajectory,
}

/// Check, plan and compile a source file, checking it once.
/// A program that plans, and compiles but for a collision: its model,
/// scene, plan and trajectory, and the collision (what `asmc render` marks).
pub fn collided(file: &SourceFile) -> Option<(Compiled, traj::collide::Collision)> {
    let (model, scene, _) = checked_program(file, "the pictures").ok()?;
    let (plan, _) = plan::plan(&model, &scene).ok()?;
    let (trajectory, hit) = traj::lower::collided(&model, &scene)?;
    Some((
        Compiled {
            model,
            scene,
            plan,
            trajectory,
        },
        hit,
    ))
}

pub fn plan_and_compile(
    file: &SourceFile,
) -> Result<(Compiled, Vec<BoxedDiagnostic>), Vec<BoxedDiagnostic>> {
    let (model, scene, mut diagnostics) =
        checked_program(file, "the pictures show a `program` planned and compiled")?;
    let plan = match plan::plan(&model, &scene) {
        Ok((plan, warnings)) => {
            diagnostics.extend(diagnostics::boxed(warnings));
            plan
        }
        Err(errors) => {
            diagnostics.extend(diagnostics::boxed(errors));
            return Err(diagnostics);
        }
    };
    match traj::lower(&model, &scene) {
        Ok(compiled) => {
            diagnostics.extend(diagnostics::boxed(compiled.warnings));
            let trajectory = compiled.trajectory;
            Ok((
                Compiled {
                    model,
                    scene,
                    plan,
                    trajectory,
                },
                diagnostics,
            ))
        }
        Err(errors) => {
            diagnostics.extend(diagnostics::boxed(errors));
            Err(diagnostics)
        }
    }
}
