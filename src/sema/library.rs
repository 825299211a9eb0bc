//! The robots of the library by name, and the limits a block changes on a
//! library or URDF robot's joints.

use super::chains::unknown_param;
use super::error::SemaError;
use super::model::{Joint, RobotKind};
use super::robot::{Built, Members, default_limit, written};
use super::units::Units;
use crate::kin::library;
use crate::suggest;
use crate::syntax::Span;
use crate::syntax::ast::{self, JointAxis, LimitKind};

/// `robot NAME ur5e { … }`: a robot of the library, its joints' limits
/// changed where the block names them.
pub(super) fn from_library(
    name: &ast::Ident,
    m: &Members,
    units: &Units,
    errors: &mut Vec<SemaError>,
) -> Option<Built> {
    let Some(entry) = library::get(&name.name) else {
        let help = match suggest::closest(&name.name, library::NAMES.iter().copied()) {
            Some(s) => format!(
                "did you mean `{s}`? The library has {}; or write the robot as `serial`, `dh` or `urdf \"FILE\"`",
                library::NAMES.join(", ")
            ),
            None => format!(
                "the robot kinds are `cylindrical`, `serial`, `dh` and `urdf \"FILE\"`; the library has {}",
                library::NAMES.join(", ")
            ),
        };
        errors.push(SemaError::UnknownRobot {
            name: name.name.clone(),
            span: name.span,
            help,
        });
        return None;
    };
    if let Some((p, _)) = m.params.first() {
        errors.push(SemaError::UnknownRobotParam {
            kind: "library",
            name: p.name.clone(),
            span: p.span,
            help: format!("`{}` has its maker's dimensions; only its joints' limits, its `tool`, `config` and `home` can be given", entry.name),
        });
    }
    let mut joints: Vec<Joint> = entry
        .joints
        .iter()
        .map(|s| {
            let mut joint = Joint {
                name: s.name.to_string(),
                kind: s.kind,
                range: s.range,
                vmax: s.vmax,
                amax: s.amax,
                jmax: None,
                span: name.span,
            };
            if let Some(a) = default_limit(
                &m.defaults,
                LimitKind::Acceleration,
                s.name,
                s.kind,
                units,
                errors,
            ) {
                joint.amax = a;
            }
            joint.jmax = default_limit(&m.defaults, LimitKind::Jerk, s.name, s.kind, units, errors);
            if let Some(v) = default_limit(
                &m.defaults,
                LimitKind::Velocity,
                s.name,
                s.kind,
                units,
                errors,
            ) {
                joint.vmax = v.min(s.vmax);
            }
            joint
        })
        .collect();
    override_joints(entry.name, &mut joints, &m.joints, units, errors);
    Some(Built {
        kind: match entry.solver {
            library::Solver::Cylindrical { d1 } => RobotKind::Cylindrical { d1 },
            library::Solver::Ur(g) => RobotKind::Ur(g),
            library::Solver::Opw(g) => RobotKind::Opw(g),
            library::Solver::Chain => RobotKind::Chain,
        },
        joints,
        chain: entry.chain,
        tool: entry.tool,
        home: entry.home,
        meshes: Vec::new(),
        link_radii: entry.radii,
        base_frame: None,
    })
}

/// The joints a library or URDF robot's block names: their limits changed,
/// a range only narrowed, a speed only lowered.
pub(super) fn override_joints(
    robot: &str,
    joints: &mut [Joint],
    written_joints: &[(&ast::Joint, Span)],
    units: &Units,
    errors: &mut Vec<SemaError>,
) {
    for (j, _) in written_joints {
        let names: Vec<&str> = joints.iter().map(|k| k.name.as_str()).collect();
        let help = match suggest::closest(&j.name.name, names.iter().copied()) {
            Some(s) => format!("did you mean `{s}`? Its joints are {}", names.join(", ")),
            None => format!("its joints are {}", names.join(", ")),
        };
        let Some(joint) = joints.iter_mut().find(|k| k.name == j.name.name) else {
            errors.push(SemaError::BadRobot {
                problem: format!("`{robot}` has no joint `{}`", j.name.name),
                span: j.name.span,
                label: "unknown joint".into(),
                help,
            });
            continue;
        };
        let structural = j
            .kind
            .map(|(_, s)| s)
            .or(j.axis.as_ref().map(JointAxis::span))
            .or(j.offset.as_ref().map(|p| p.span));
        if let Some(span) = structural {
            errors.push(SemaError::BadRobot {
                problem: format!("the joint `{}` of `{robot}` has its maker's geometry", j.name.name),
                span,
                label: "its kind, axis and origin cannot be changed".into(),
                help: format!("only limits can be given: `joint {} range -90..90 deg vmax 90 deg/s amax 180 deg/s2`", j.name.name),
            });
        }
        let w = written(j, joint.kind, units, errors);
        if let Some(((lo, hi), span)) = w.range {
            if lo < joint.range.0 - 1e-9 || hi > joint.range.1 + 1e-9 {
                errors.push(SemaError::BadRobot {
                    problem: format!("the range of `{}` is wider than the robot's", j.name.name),
                    span,
                    label: format!("the robot allows {}", joint.range_text()),
                    help: "a range can only be narrowed (to keep the arm out of the way)".into(),
                });
            }
            joint.range = (lo, hi);
        }
        if let Some((v, _)) = w.limits[0] {
            joint.vmax = v;
        }
        if let Some((a, _)) = w.limits[1] {
            joint.amax = a;
        }
        if let Some((jm, _)) = w.limits[2] {
            joint.jmax = Some(jm);
        }
        if let Some((name, _, span)) = w.params.first() {
            errors.push(unknown_param(
                &j.name.name,
                name,
                *span,
                &[],
                "a library or URDF joint takes only `range`, `vmax`, `amax` and `jmax`",
            ));
        }
    }
}
