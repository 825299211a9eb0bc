//! The one boundary between the compiler's geometry and parry3d's: frames
//! and poses as parry isometries, prism stacks as compounds of convex pieces.
//!
//! A stack's slab is a polygon with holes × a z-interval; its triangulation
//! makes it triangles × the interval, each a convex prism of six vertices. A
//! compound of them is solid for parry's queries (a point inside the solid is
//! inside a piece), unlike a surface mesh, which parry sees as a shell.

use crate::geom::body;
use crate::geom::{Form, Stack};
use crate::kin::Frame;
use crate::sema::model::Pose;
use nalgebra::{Translation3, UnitQuaternion, Vector3};
use parry3d_f64::math::{Isometry, Point};
use parry3d_f64::shape::{Compound, ConvexPolyhedron, SharedShape};

/// A frame (a rotation matrix and a translation) as parry's isometry.
pub fn iso(frame: &Frame) -> Isometry<f64> {
    Isometry::from_parts(
        frame.translation,
        UnitQuaternion::from_rotation_matrix(&frame.rotation),
    )
}

/// A part's pose (a position and a yaw) as parry's isometry.
pub fn pose_iso(pose: &Pose) -> Isometry<f64> {
    let [x, y, z] = pose.position;
    Isometry::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), pose.yaw),
    )
}

/// A solid for the collision checks: convex pieces, and their hull (a
/// lower bound of any distance to it, found in one query).
#[derive(Clone)]
pub struct Solid {
    pub shape: SharedShape,
    pub hull: SharedShape,
}

/// A part's solid as a compound of its convex pieces in its own frame
/// (a stack's slabs cut into convex prisms, [`body::prisms`]); `None` for
/// an empty one (or one whose pieces are all degenerate). The hull is that
/// of its surface's corners (a body's cylinder within the chord tolerance).
pub fn solid(form: &Form) -> Option<Solid> {
    let pieces: Vec<(Isometry<f64>, SharedShape)> = match form {
        Form::Prisms(stack) => body::prisms(stack)
            .into_iter()
            .map(|p| (Isometry::identity(), p))
            .collect(),
        Form::Body(b) => b.pieces().map(|(at, s)| (at, s.clone())).collect(),
    };
    let all: Vec<Point<f64>> = form.surface().iter().flatten().map(|&p| p.into()).collect();
    let hull = ConvexPolyhedron::from_convex_hull(&all)?;
    (!pieces.is_empty()).then(|| Solid {
        shape: SharedShape::new(Compound::new(pieces)),
        hull: SharedShape::new(hull),
    })
}

/// The table (a stack) as a solid.
pub fn stack_solid(stack: &Stack) -> Option<Solid> {
    solid(&Form::Prisms(stack.clone()))
}

/// An axis-aligned box of the given half extents, at `centre` of the frame
/// it is placed in: a shape and its pose there.
pub fn cuboid(half: [f64; 3], centre: [f64; 3]) -> (SharedShape, Isometry<f64>) {
    (
        SharedShape::cuboid(half[0], half[1], half[2]),
        Isometry::translation(centre[0], centre[1], centre[2]),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Region;
    use parry3d_f64::query;

    fn plate() -> Stack {
        Stack::prism(Region::rectangle(0.1, 0.1), 0.0, 0.01)
    }

    #[test]
    fn a_prism_is_solid_inside_and_measured_outside() {
        let shape = stack_solid(&plate()).expect("a plate has pieces").shape;
        // A small ball in the middle of the plate touches it (distance 0);
        // one 50 mm above its top is 50 mm away.
        let ball = SharedShape::ball(0.001);
        let inside = Isometry::translation(0.05, 0.05, 0.005);
        let above = Isometry::translation(0.05, 0.05, 0.061);
        let d = |at: &Isometry<f64>| {
            query::distance(&Isometry::identity(), &*shape, at, &*ball).expect("supported")
        };
        assert_eq!(d(&inside), 0.0);
        assert!((d(&above) - 0.05).abs() < 1e-9, "{}", d(&above));
    }

    #[test]
    fn a_hole_is_empty() {
        // A 100 mm plate with a 40 mm square hole: a 10 mm ball in the hole's
        // middle is 15 mm from its walls.
        let holed = Stack::prism(
            Region::rectangle(0.1, 0.1)
                .difference(&Region::rectangle(0.04, 0.04).translated(0.03, 0.03)),
            0.0,
            0.01,
        );
        let shape = stack_solid(&holed).expect("pieces").shape;
        let ball = SharedShape::ball(0.005);
        let d = query::distance(
            &Isometry::identity(),
            &*shape,
            &Isometry::translation(0.05, 0.05, 0.005),
            &*ball,
        )
        .expect("supported");
        assert!((d - 0.015).abs() < 1e-9, "{d}");
    }

    #[test]
    fn frames_and_poses_convert_alike() {
        let pose = Pose {
            position: [0.1, -0.2, 0.3],
            yaw: 0.7,
        };
        let frame = Frame::from_parts(
            Translation3::new(0.1, -0.2, 0.3),
            nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), 0.7),
        );
        let p = Point::new(0.01, 0.02, 0.03);
        assert!((iso(&frame) * p - pose_iso(&pose) * p).norm() < 1e-15);
        assert!((iso(&frame) * p - frame * p).norm() < 1e-15);
    }

    #[test]
    fn nothing_is_no_shape() {
        assert!(stack_solid(&Stack::default()).is_none());
    }
}
