//! CSG trees → stacks of vertical prisms.

use super::body::{self, Body};
use super::form::{Form, turn};
use super::import::{self, MeshProblem};
use super::region::Region;
use super::stack::Stack;
use crate::base::{BoolOp, Dim};
use crate::sema::model::Solid;
use crate::syntax::Span;
use parry3d_f64::math::Isometry;
use std::collections::HashMap;
use std::f64::consts::{PI, TAU};
use std::sync::Arc;

/// The largest distance (m, i.e. 0.01 mm) between a circle and the polygon
/// standing for it: cylinders become inscribed regular polygons.
pub const CHORD_TOLERANCE: f64 = 1e-5;

/// How many corners the polygon of a circle of `radius` has: enough for the
/// chord tolerance, at least 16, a multiple of 4 (so the polygon reaches the
/// circle's extremes along x and y), at most 1024.
pub fn circle_segments(radius: f64) -> usize {
    let ratio = (1.0 - CHORD_TOLERANCE / radius).clamp(-1.0, 1.0);
    let needed = (PI / ratio.acos()).ceil();
    let n = if needed.is_finite() {
        needed as usize
    } else {
        1024
    };
    n.clamp(16, 1024).div_ceil(4) * 4
}

/// Why a solid cannot be built.
#[derive(Clone, Debug, PartialEq)]
pub enum BuildError {
    /// Its 2D Booleans would pass over more than [`MAX_BOOLEAN_VERTICES`] corners.
    TooCostly,
    /// A mesh that bounds no solid: the problem, the file, its `mesh(…)`.
    Mesh(Box<(MeshProblem, String, Span)>),
    /// A difference or intersection with a body operand.
    BodyBoolean(BoolOp),
    /// The operands of a union with a body operand overlap (by a depth, m).
    UnionOverlap(f64),
}

/// The corners all the 2D Booleans of one solid may pass over, the corners of
/// both operands of each counted: about 3 s of 2D Booleans here. A plate less
/// 1 000 square holes, one after the other, passes over 2·10⁶ (1.5 s); 2 000
/// holes over 8·10⁶ (7 s): the work of a chain grows as its square.
pub const MAX_BOOLEAN_VERTICES: u64 = 3_000_000;

/// The form of a solid in its own frame: prisms where they are exact, else
/// a body ([`Form`]).
///
/// An operand shared by several nodes (a named solid used twice) is built
/// once: `S2 = S1 & S1` builds `S1` once, however deep the sharing goes.
pub fn form(solid: &Solid) -> Result<Form, BuildError> {
    let mut builder = Builder {
        built: HashMap::new(),
        work: 0,
    };
    builder.form(solid)
}

struct Builder {
    /// Forms already built, by the address of their shared operand.
    built: HashMap<*const Solid, Result<Form, BuildError>>,
    /// Corners the 2D Booleans have passed over so far.
    work: u64,
}

impl Builder {
    fn operand(&mut self, solid: &Arc<Solid>) -> Result<Form, BuildError> {
        // Only an operand used more than once is worth keeping.
        if Arc::strong_count(solid) == 1 {
            return self.form(solid);
        }
        let key = Arc::as_ptr(solid);
        if let Some(done) = self.built.get(&key) {
            return done.clone();
        }
        let done = self.form(solid);
        self.built.insert(key, done.clone());
        done
    }

    fn form(&mut self, solid: &Solid) -> Result<Form, BuildError> {
        let prisms = |region: Region, height: f64| Form::Prisms(Stack::prism(region, 0.0, height));
        Ok(match solid {
            Solid::Box { size } => prisms(Region::rectangle(size[0], size[1]), size[2]),
            Solid::Cylinder { radius, height } => {
                prisms(Region::disc(*radius, circle_segments(*radius)), *height)
            }
            Solid::Prism { polygon, height } => prisms(Region::polygon(polygon), *height),
            Solid::Mesh(m) => {
                let problem = |p| BuildError::Mesh(Box::new((p, m.file.clone(), m.span)));
                import::form(&import::weld(m).map_err(problem)?).map_err(problem)?
            }
            Solid::Boolean { op, lhs, rhs } => {
                let lhs = self.operand(lhs)?;
                let rhs = self.operand(rhs)?;
                match (lhs, rhs) {
                    (Form::Prisms(lhs), Form::Prisms(rhs)) => {
                        self.work += (lhs.vertex_count() + rhs.vertex_count()) as u64;
                        if self.work > MAX_BOOLEAN_VERTICES {
                            return Err(BuildError::TooCostly);
                        }
                        Form::Prisms(lhs.boolean(&rhs, *op))
                    }
                    (lhs, rhs) if *op == BoolOp::Union => {
                        if let Some(depth) = body::overlap_depth(&lhs, &rhs) {
                            return Err(BuildError::UnionOverlap(depth));
                        }
                        Form::Body(lhs.body().union(&rhs.body()))
                    }
                    _ => return Err(BuildError::BodyBoolean(*op)),
                }
            }
            Solid::Translate { solid, offset } => self.operand(solid)?.translated(*offset),
            Solid::Rotate { solid, axis, angle } => {
                let angle = if axis.negative { -angle } else { *angle };
                let turns = angle.rem_euclid(TAU);
                let is = |target: f64| {
                    (turns - target).abs() < 1e-12 || (turns - target - TAU).abs() < 1e-12
                };
                if axis.dim != Dim::Z && is(0.0) {
                    return self.operand(solid);
                }
                match (self.operand(solid)?, axis.dim) {
                    (inner, Dim::Z) => inner.rotated_z(angle),
                    (Form::Prisms(inner), Dim::X) if is(PI) => {
                        Form::Prisms(inner.flipped_about_x())
                    }
                    (Form::Prisms(inner), Dim::Y) if is(PI) => {
                        Form::Prisms(inner.flipped_about_y())
                    }
                    (inner, dim) => Form::Body(exact_body(solid, inner).moved(&turn(dim, angle))),
                }
            }
        })
    }
}

/// The body of a solid about to be turned off the vertical: boxes and
/// cylinders as parry's own cuboids and cylinders (a cylinder exact, not
/// the stack's polygon), through translations, turns and unions; anything
/// else from its form.
fn exact_body(solid: &Solid, built: Form) -> Body {
    fn exact(solid: &Solid) -> Option<Body> {
        match solid {
            Solid::Box { size } => Some(Body::cuboid(*size)),
            Solid::Cylinder { radius, height } => Some(Body::cylinder(*radius, *height)),
            Solid::Translate { solid, offset } => {
                Some(exact(solid)?.moved(&Isometry::translation(offset[0], offset[1], offset[2])))
            }
            Solid::Rotate { solid, axis, angle } => {
                let angle = if axis.negative { -angle } else { *angle };
                Some(exact(solid)?.moved(&turn(axis.dim, angle)))
            }
            Solid::Boolean {
                op: BoolOp::Union,
                lhs,
                rhs,
            } => {
                let (a, b) = (exact(lhs)?, exact(rhs)?);
                let overlapping =
                    body::overlap_depth(&Form::Body(a.clone()), &Form::Body(b.clone()));
                overlapping.is_none().then(|| a.union(&b))
            }
            _ => None,
        }
    }
    exact(solid).unwrap_or_else(|| built.body())
}

/// The primitives of a solid, each use of a shared operand counted.
pub fn primitives(solid: &Solid) -> u64 {
    match solid {
        Solid::Box { .. } | Solid::Cylinder { .. } | Solid::Prism { .. } | Solid::Mesh(_) => 1,
        Solid::Boolean { lhs, rhs, .. } => primitives(lhs) + primitives(rhs),
        Solid::Translate { solid, .. } | Solid::Rotate { solid, .. } => primitives(solid),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_solid_shared_sixty_times_over_is_built_once_per_level() {
        // Expanded, this is 2⁶⁰ boxes; shared, 60 Booleans of a box with itself.
        let mut solid = Arc::new(Solid::Box {
            size: [0.01, 0.02, 0.03],
        });
        for _ in 0..60 {
            solid = Arc::new(Solid::Boolean {
                op: BoolOp::Intersection,
                lhs: solid.clone(),
                rhs: solid,
            });
        }
        let volume = form(&solid).expect("no rotation").volume();
        // 6 cm³, to the 2D engine's snapping (about 1e-9 relative).
        assert!((volume - 6e-6).abs() < 6e-6 * 1e-8, "volume {volume}");
    }
}
