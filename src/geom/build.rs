//! CSG trees → stacks of vertical prisms.

use super::region::Region;
use super::stack::Stack;
use crate::base::Dim;
use crate::sema::model::{Pose, Solid};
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

/// A rotation the prism representation cannot express exactly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unsupported {
    pub dim: Dim,
    pub angle: f64,
}

/// Why a solid has no stack.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BuildError {
    Unsupported(Unsupported),
    /// Its 2D Booleans would pass over more than [`MAX_BOOLEAN_VERTICES`] corners.
    TooCostly,
}

impl From<Unsupported> for BuildError {
    fn from(u: Unsupported) -> BuildError {
        BuildError::Unsupported(u)
    }
}

/// The corners all the 2D Booleans of one solid may pass over, the corners of
/// both operands of each counted: about 3 s of 2D Booleans here. A plate less
/// 1 000 square holes, one after the other, passes over 2·10⁶ (1.5 s); 2 000
/// holes over 8·10⁶ (7 s): the work of a chain grows as its square.
pub const MAX_BOOLEAN_VERTICES: u64 = 3_000_000;

/// The stack of a solid in its own frame.
///
/// An operand shared by several nodes (a named solid used twice) is built
/// once: `S2 = S1 & S1` builds `S1` once, however deep the sharing goes.
pub fn stack(solid: &Solid) -> Result<Stack, BuildError> {
    let mut builder = Builder {
        built: HashMap::new(),
        work: 0,
    };
    builder.stack(solid)
}

struct Builder {
    /// Stacks already built, by the address of their shared operand.
    built: HashMap<*const Solid, Result<Stack, BuildError>>,
    /// Corners the 2D Booleans have passed over so far.
    work: u64,
}

impl Builder {
    fn operand(&mut self, solid: &Arc<Solid>) -> Result<Stack, BuildError> {
        // Only an operand used more than once is worth keeping.
        if Arc::strong_count(solid) == 1 {
            return self.stack(solid);
        }
        let key = Arc::as_ptr(solid);
        if let Some(done) = self.built.get(&key) {
            return done.clone();
        }
        let done = self.stack(solid);
        self.built.insert(key, done.clone());
        done
    }

    fn stack(&mut self, solid: &Solid) -> Result<Stack, BuildError> {
        Ok(match solid {
            Solid::Box { size } => Stack::prism(Region::rectangle(size[0], size[1]), 0.0, size[2]),
            Solid::Cylinder { radius, height } => Stack::prism(
                Region::disc(*radius, circle_segments(*radius)),
                0.0,
                *height,
            ),
            Solid::Prism { polygon, height } => {
                Stack::prism(Region::polygon(polygon), 0.0, *height)
            }
            Solid::Boolean { op, lhs, rhs } => {
                let lhs = self.operand(lhs)?;
                let rhs = self.operand(rhs)?;
                self.work += (lhs.vertex_count() + rhs.vertex_count()) as u64;
                if self.work > MAX_BOOLEAN_VERTICES {
                    return Err(BuildError::TooCostly);
                }
                lhs.boolean(&rhs, *op)
            }
            Solid::Translate { solid, offset } => self.operand(solid)?.translated(*offset),
            Solid::Rotate { solid, axis, angle } => {
                let inner = self.operand(solid)?;
                let angle = if axis.negative { -angle } else { *angle };
                let turns = angle.rem_euclid(TAU);
                let is = |target: f64| {
                    (turns - target).abs() < 1e-12 || (turns - target - TAU).abs() < 1e-12
                };
                match axis.dim {
                    Dim::Z => inner.rotated_z(angle),
                    _ if is(0.0) => inner,
                    Dim::X if is(PI) => inner.flipped_about_x(),
                    Dim::Y if is(PI) => inner.flipped_about_y(),
                    dim => return Err(Unsupported { dim, angle }.into()),
                }
            }
        })
    }
}

/// The primitives of a solid, each use of a shared operand counted.
pub fn primitives(solid: &Solid) -> u64 {
    match solid {
        Solid::Box { .. } | Solid::Cylinder { .. } | Solid::Prism { .. } => 1,
        Solid::Boolean { lhs, rhs, .. } => primitives(lhs) + primitives(rhs),
        Solid::Translate { solid, .. } | Solid::Rotate { solid, .. } => primitives(solid),
    }
}

/// The stack of a solid placed at a pose: turned by the yaw about its own
/// origin, then moved to the pose's position.
pub fn placed(stack: &Stack, pose: &Pose) -> Stack {
    stack.rotated_z(pose.yaw).translated(pose.position)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::base::BoolOp;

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
        let volume = stack(&solid).expect("no rotation").volume();
        // 6 cm³, to the 2D engine's snapping (about 1e-9 relative).
        assert!((volume - 6e-6).abs() < 6e-6 * 1e-8, "volume {volume}");
    }
}
