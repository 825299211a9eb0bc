//! A part's solid as the geometry holds it: a stack of prisms wherever that
//! is exact (the thesis' world: every primitive, Boolean, turn about z, half
//! turn about x or y, and every mesh whose faces are horizontal or vertical),
//! else a [`Body`] of parry3d pieces. The pair queries take either: two
//! stacks are compared exactly by their slabs, anything else by parry's
//! queries on convex pieces (a stack cut into convex prisms).

use super::body::{self, Body};
use super::query;
use super::region::{AREA_TOLERANCE, Region};
use super::stack::{Aabb, Stack};
use crate::base::Dim;
use crate::sema::model::{Axis, Pose};
use nalgebra::{UnitQuaternion, Vector3};
use parry3d_f64::math::Isometry;

#[derive(Clone, Debug)]
pub enum Form {
    Prisms(Stack),
    Body(Body),
}

impl Default for Form {
    fn default() -> Form {
        Form::Prisms(Stack::default())
    }
}

/// How much two solids share.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Overlap {
    /// m³, between stacks.
    Volume(f64),
    /// m, the deepest penetration, where a body is involved.
    Depth(f64),
}

impl Overlap {
    /// `12.5 mm³`, `0.8 mm deep`.
    pub fn text(&self) -> String {
        match self {
            Overlap::Volume(v) => format!("{} mm³", crate::base::rounded(v * 1e9, 2)),
            Overlap::Depth(d) => format!("{} mm deep", crate::base::mm(*d, 4)),
        }
    }
}

/// Where a solid rests on another.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Contact {
    /// m², faces on faces, between stacks.
    Area(f64),
    /// A point of contact (m), where a body is involved.
    At([f64; 3]),
}

impl Contact {
    /// `over 1600 mm²`, `at (20, 0, 10) mm`.
    pub fn text(&self) -> String {
        match self {
            Contact::Area(a) => format!("over {} mm²", crate::base::rounded(a * 1e6, 2)),
            Contact::At(p) => format!(
                "at ({}, {}, {}) mm",
                crate::base::rounded(p[0] * 1e3, 3),
                crate::base::rounded(p[1] * 1e3, 3),
                crate::base::rounded(p[2] * 1e3, 3)
            ),
        }
    }
}

impl Form {
    pub fn is_empty(&self) -> bool {
        match self {
            Form::Prisms(s) => s.is_empty(),
            Form::Body(b) => b.volume() <= 0.0 || b.bounds().is_none(),
        }
    }

    pub fn stack(&self) -> Option<&Stack> {
        match self {
            Form::Prisms(s) => Some(s),
            Form::Body(_) => None,
        }
    }

    /// The solid as a body (a stack cut into convex prisms).
    pub fn body(&self) -> Body {
        match self {
            Form::Prisms(s) => Body::of_stack(s),
            Form::Body(b) => b.clone(),
        }
    }

    pub fn bounds(&self) -> Option<Aabb> {
        match self {
            Form::Prisms(s) => s.bounds(),
            Form::Body(b) => b.bounds(),
        }
    }

    /// The XY projection.
    pub fn footprint(&self) -> Region {
        match self {
            Form::Prisms(s) => s.footprint(),
            Form::Body(b) => b.footprint(),
        }
    }

    pub fn volume(&self) -> f64 {
        match self {
            Form::Prisms(s) => s.volume(),
            Form::Body(b) => b.volume(),
        }
    }

    /// The triangles of its surface, wound outward.
    pub fn surface(&self) -> Vec<[[f64; 3]; 3]> {
        match self {
            Form::Prisms(s) => s.surface(),
            Form::Body(b) => b.world_surface().collect(),
        }
    }

    pub fn translated(&self, offset: [f64; 3]) -> Form {
        match self {
            Form::Prisms(s) => Form::Prisms(s.translated(offset)),
            Form::Body(b) => {
                Form::Body(b.moved(&Isometry::translation(offset[0], offset[1], offset[2])))
            }
        }
    }

    /// Turned by `angle` about the z axis.
    pub fn rotated_z(&self, angle: f64) -> Form {
        match self {
            Form::Prisms(s) => Form::Prisms(s.rotated_z(angle)),
            Form::Body(b) => Form::Body(b.moved(&turn(Dim::Z, angle))),
        }
    }

    /// At a pose: turned by its yaw about its own origin, then moved to its position.
    pub fn placed(&self, pose: &Pose) -> Form {
        self.rotated_z(pose.yaw).translated(pose.position)
    }
}

/// A turn about a coordinate axis, as parry's isometry.
pub fn turn(dim: Dim, angle: f64) -> Isometry<f64> {
    let axis = match dim {
        Dim::X => Vector3::x_axis(),
        Dim::Y => Vector3::y_axis(),
        Dim::Z => Vector3::z_axis(),
    };
    Isometry::from_parts(
        Default::default(),
        UnitQuaternion::from_axis_angle(&axis, angle),
    )
}

/// What two solids share, if more than the tolerance (10⁻³ mm³ between
/// stacks, [`body::BODY_TOLERANCE`] deep otherwise).
pub fn overlap(a: &Form, b: &Form) -> Option<Overlap> {
    match (a, b) {
        (Form::Prisms(a), Form::Prisms(b)) => {
            let v = query::overlap_volume(a, b);
            (v > query::VOLUME_TOLERANCE).then_some(Overlap::Volume(v))
        }
        _ => body::overlap_depth(a, b).map(Overlap::Depth),
    }
}

/// Where `upper` rests on `lower`, if it does.
pub fn contact(upper: &Form, lower: &Form) -> Option<Contact> {
    match (upper, lower) {
        (Form::Prisms(u), Form::Prisms(l)) => {
            let area = query::contact_area(u, l);
            (area > AREA_TOLERANCE).then_some(Contact::Area(area))
        }
        _ => body::resting_contact(upper, lower).map(Contact::At),
    }
}

/// The gap between `upper` and the top of `lower` straight under it.
pub fn gap_below(upper: &Form, lower: &Form) -> Option<f64> {
    match (upper, lower) {
        (Form::Prisms(u), Form::Prisms(l)) => query::gap_below(u, l),
        _ => body::gap_below(upper, lower),
    }
}

/// Whether `placed` is in the way of `inserted` arriving along `motion`.
pub fn blocks_insertion(placed: &Form, inserted: &Form, motion: Axis) -> bool {
    match (placed, inserted) {
        (Form::Prisms(p), Form::Prisms(i)) => query::blocks_insertion(p, i, motion),
        _ => {
            let mut d = [0.0; 3];
            d[motion.dim.index()] = if motion.negative { -1.0 } else { 1.0 };
            body::blocks_insertion(placed, inserted, d)
        }
    }
}
