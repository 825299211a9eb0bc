//! `robot NAME urdf "FILE" [at POSE] { tip LINK  amax … }`: a robot read from
//! a ROS URDF. The chain runs from the root link to the tip; the URDF gives
//! the geometry, the ranges and the speeds, the block the accelerations
//! (URDF has none) and any limit it changes.

use super::error::SemaError;
use super::library::override_joints;
use super::model::{Joint, JointKind};
use super::robot::Built;
use super::units::Units;
use crate::kin::chain::{Chain, Link};
use crate::kin::urdf::{self, UrdfError};
use crate::syntax::Span;
use crate::syntax::ast::{self, LimitKind};
use std::path::PathBuf;

/// The environment variable of the directories `package://` URIs are looked
/// up in (after the URDF's own ancestors), colon-separated as in ROS.
pub const PACKAGE_PATH: &str = "ROS_PACKAGE_PATH";

/// What the robot block around a URDF says.
pub(super) struct Block<'a> {
    pub robot: &'a ast::Robot,
    pub file: &'a ast::StringLit,
    pub dir: Option<&'a std::path::Path>,
    pub tip: Option<&'a ast::StringLit>,
    pub joints: &'a [(&'a ast::Joint, Span)],
    pub defaults: &'a [(LimitKind, Option<JointKind>, &'a ast::Quantity)],
}

pub(super) fn from_urdf(b: Block<'_>, units: &Units, errors: &mut Vec<SemaError>) -> Option<Built> {
    let path = match b.dir {
        Some(dir) => dir.join(&b.file.value),
        None => PathBuf::from(&b.file.value),
    };
    let packages: Vec<PathBuf> = std::env::var_os(PACKAGE_PATH)
        .map(|v| std::env::split_paths(&v).collect())
        .unwrap_or_default();
    let loaded = urdf::load(&path, b.tip.map(|t| t.value.as_str()), &packages);
    let chain = match loaded {
        Ok(chain) => chain,
        Err(e) => {
            errors.push(urdf_error(&b, &e));
            return None;
        }
    };
    let mut joints: Vec<Joint> = chain
        .joints
        .iter()
        .map(|j| {
            let kind = j.kind;
            let default = |limit, errors: &mut Vec<SemaError>| {
                super::robot::default_limit(b.defaults, limit, &j.name, kind, units, errors)
            };
            Joint {
                name: j.name.clone(),
                kind,
                // A continuous joint turns without end.
                range: j.limits.unwrap_or((f64::NEG_INFINITY, f64::INFINITY)),
                vmax: default(LimitKind::Velocity, errors)
                    .map_or(j.velocity.unwrap_or(f64::NAN), |v| {
                        v.min(j.velocity.unwrap_or(v))
                    }),
                amax: default(LimitKind::Acceleration, errors).unwrap_or(f64::NAN),
                jmax: default(LimitKind::Jerk, errors),
                span: b.file.span,
            }
        })
        .collect();
    override_joints(&b.robot.name.name, &mut joints, b.joints, units, errors);
    for joint in &joints {
        for (missing, what, keyword, why) in [
            (
                joint.vmax.is_nan(),
                "velocity limit",
                "vmax",
                "the URDF gives it no `velocity`",
            ),
            (
                joint.amax.is_nan(),
                "acceleration limit",
                "amax",
                "URDF has no acceleration limits",
            ),
        ] {
            if missing {
                let unit = match joint.kind {
                    JointKind::Revolute => "deg/s",
                    JointKind::Prismatic => "mm/s",
                };
                let order = if keyword == "amax" { "2" } else { "" };
                errors.push(SemaError::MissingProperty {
                    owner: format!("the joint `{}` of the URDF", joint.name),
                    what,
                    span: b.file.span,
                    wanted: format!("`{keyword}`"),
                    help: format!(
                        "{why}: give one for every joint in the robot block (`{keyword} 180 {unit}{order}`) or for this one (`joint {} {keyword} 180 {unit}{order}`)",
                        joint.name
                    ),
                });
            }
        }
    }
    Some(Built {
        kind: super::model::RobotKind::Chain,
        chain: Chain {
            links: chain
                .joints
                .iter()
                .zip(&joints)
                .map(|(j, joint)| Link {
                    origin: j.origin,
                    axis: j.axis,
                    kind: joint.kind,
                    zero: 0.0,
                })
                .collect(),
            flange: chain.flange,
        },
        joints,
        tool: crate::kin::Frame::identity(),
        home: Vec::new(),
        meshes: chain.meshes,
        link_radii: Vec::new(),
        base_frame: Some(chain.root.clone()),
    })
}

/// The diagnostic of a URDF that gives no chain: at the `tip` for a tip the
/// URDF does not have or needs, else at the file's name.
fn urdf_error(b: &Block<'_>, e: &UrdfError) -> SemaError {
    let at_tip = matches!(
        e,
        UrdfError::UnknownTip { .. } | UrdfError::SeveralLeaves { .. }
    );
    let (span, label) = match (at_tip, b.tip) {
        (true, Some(tip)) => (tip.span, "this link".to_string()),
        _ => (b.file.span, "this file".to_string()),
    };
    SemaError::BadUrdf {
        file: crate::syntax::printer::string(&b.file.value),
        problem: e.to_string(),
        span,
        label,
        help: e.help(),
    }
}
