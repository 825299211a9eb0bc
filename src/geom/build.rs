//! CSG trees → stacks of vertical prisms.

use super::region::Region;
use super::stack::Stack;
use crate::sema::model::{Pose, Solid};
use crate::syntax::ast::Dim;
use std::f64::consts::{PI, TAU};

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

/// The stack of a solid in its own frame.
pub fn stack(solid: &Solid) -> Result<Stack, Unsupported> {
    Ok(match solid {
        Solid::Box { size } => Stack::prism(Region::rectangle(size[0], size[1]), 0.0, size[2]),
        Solid::Cylinder { radius, height } => Stack::prism(
            Region::disc(*radius, circle_segments(*radius)),
            0.0,
            *height,
        ),
        Solid::Prism { polygon, height } => Stack::prism(Region::polygon(polygon), 0.0, *height),
        Solid::Boolean { op, lhs, rhs } => stack(lhs)?.boolean(&stack(rhs)?, *op),
        Solid::Translate { solid, offset } => stack(solid)?.translated(*offset),
        Solid::Rotate { solid, axis, angle } => {
            let inner = stack(solid)?;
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
                dim => return Err(Unsupported { dim, angle }),
            }
        }
    })
}

/// The stack of a solid placed at a pose: turned by the yaw about its own
/// origin, then moved to the pose's position.
pub fn placed(stack: &Stack, pose: &Pose) -> Stack {
    stack.rotated_z(pose.yaw).translated(pose.position)
}
