//! The robot block: its kinematic model (cylindrical, serial, DH, URDF or a
//! library robot) lowered to one chain of joints, its joints' limits, its
//! tool frame and the configuration it keeps to.

use super::error::SemaError;
use super::model::{Joint, JointKind, Pose, Robot, RobotKind};
use super::units::{Dimension, Kind, Units};
use super::workcell::{point, pose};
use crate::kin::branch::{Elbow, Shoulder, Wrist};
use crate::kin::chain::{Chain, xyz_rpy};
use crate::kin::solve::ConfigChoice;
use crate::kin::{self, Frame};
use crate::syntax::Span;
use crate::syntax::ast::{self, JointProp, LimitKind, RobotMemberKind};
use crate::syntax::printer;

/// What the members of a robot block say, gathered before the kind decides.
pub(super) struct Members<'a> {
    pub(super) params: Vec<(&'a ast::Ident, f64)>,
    pub(super) joints: Vec<(&'a ast::Joint, Span)>,
    pub(super) tool: Option<(&'a ast::Point3, Option<&'a ast::Point3>)>,
    pub(super) tip: Option<&'a ast::StringLit>,
    pub(super) config: Option<(&'a [(ast::Ident, ast::Ident)], Span)>,
    /// `amax 180 deg/s2` for every joint: (limit, joint kind or both, value, span).
    pub(super) defaults: Vec<(LimitKind, Option<JointKind>, &'a ast::Quantity)>,
}

/// A joint's limits as written (SI), each with its span.
#[derive(Default)]
pub(super) struct Written {
    pub(super) range: Option<((f64, f64), Span)>,
    /// vmax, amax, jmax.
    pub(super) limits: [Option<(f64, Span)>; 3],
    pub(super) params: Vec<(String, f64, Span)>,
}

pub fn check_robot(
    robot: &ast::Robot,
    span: Span,
    units: &Units,
    dir: Option<&std::path::Path>,
    errors: &mut Vec<SemaError>,
) -> Option<Robot> {
    let before = errors.len();
    let m = gather(robot, units, errors);
    let base = robot.base.as_ref().map_or(
        Pose {
            position: [0.0; 3],
            yaw: 0.0,
        },
        |p| pose(units, p, errors),
    );
    let built = match &robot.kind {
        ast::RobotKind::Cylindrical => super::workcell::check_cylindrical(
            robot,
            &m.params,
            &m.joints,
            &m.defaults,
            units,
            errors,
        ),
        ast::RobotKind::Serial => super::chains::serial(robot, &m, units, errors),
        ast::RobotKind::Dh(convention) => {
            super::chains::dh(robot, convention.as_ref(), &m, units, errors)
        }
        ast::RobotKind::Library(name) => super::library::from_library(name, &m, units, errors),
        ast::RobotKind::Urdf(file) => super::urdf::from_urdf(
            super::urdf::Block {
                robot,
                file,
                dir,
                tip: m.tip,
                joints: &m.joints,
                defaults: &m.defaults,
            },
            units,
            errors,
        ),
    };
    let mut built = built?;
    let chain_kind = match &robot.kind {
        ast::RobotKind::Serial => Some((
            "serial",
            "a serial robot gives its dimensions as joint offsets: `joint j2 revolute z at (250, 0, 0) …`",
        )),
        ast::RobotKind::Dh(_) => Some((
            "DH",
            "a DH robot gives its dimensions in its joints' rows: `joint j2 revolute a 425 alpha 0 d 0 …`",
        )),
        ast::RobotKind::Urdf(_) => Some((
            "URDF",
            "a URDF robot's dimensions are the URDF's; the block gives `tip`, `tool`, limits and `config`",
        )),
        _ => None,
    };
    if let (Some((kind, help)), Some((name, _))) = (chain_kind, m.params.first()) {
        errors.push(SemaError::UnknownRobotParam {
            kind,
            name: name.name.clone(),
            span: name.span,
            help: help.into(),
        });
    }
    if let Some((at, rpy)) = m.tool {
        built.tool = tool_frame(&robot.kind, at, rpy, units, errors);
    }
    let config = m
        .config
        .and_then(|(pairs, span)| config(&built.kind, pairs, span, errors));
    (errors.len() == before).then(|| Robot {
        name: robot.name.name.clone(),
        kind: built.kind,
        base,
        joints: built.joints,
        chain: built.chain,
        tool: built.tool,
        home: built.home,
        meshes: built.meshes,
        link_radii: built.link_radii,
        base_frame: built.base_frame.unwrap_or_else(|| "base_link".into()),
        config,
        span,
    })
}

/// A robot's model before the block's `tool`, `config` and `home` apply.
pub struct Built {
    pub kind: RobotKind,
    pub joints: Vec<Joint>,
    pub chain: Chain,
    pub tool: Frame,
    /// The home of a library robot; empty for the others (the workcell's
    /// `home`, or the value nearest zero in each range).
    pub home: Vec<f64>,
    /// The links' geometry, where a URDF gives it.
    pub meshes: Vec<crate::kin::urdf::LinkMesh>,
    /// The radii of the links as bars, where the maker's drawings give them.
    pub link_radii: Vec<f64>,
    /// The base link's name, where a URDF gives it.
    pub base_frame: Option<String>,
}

fn gather<'a>(robot: &'a ast::Robot, units: &Units, errors: &mut Vec<SemaError>) -> Members<'a> {
    let owner = format!("the robot `{}`", robot.name.name);
    let mut m = Members {
        params: Vec::new(),
        joints: Vec::new(),
        tool: None,
        tip: None,
        config: None,
        defaults: Vec::new(),
    };
    let mut first: Vec<(&'static str, Span)> = Vec::new();
    let mut once = |keyword: &'static str, span: Span, errors: &mut Vec<SemaError>| {
        if let Some((_, f)) = first.iter().find(|(k, _)| *k == keyword) {
            errors.push(SemaError::RepeatedProperty {
                owner: owner.clone(),
                keyword,
                span,
                first: *f,
            });
            return false;
        }
        first.push((keyword, span));
        true
    };
    for member in &robot.members {
        match &member.kind {
            RobotMemberKind::Param { name, value } => {
                if let Some((f, _)) = m.params.iter().find(|(p, _)| p.name == name.name) {
                    errors.push(SemaError::Duplicate {
                        kind: "robot dimension",
                        name: name.name.clone(),
                        span: name.span,
                        first: f.span,
                    });
                    continue;
                }
                m.params.push((name, units.si(value, Kind::LENGTH, errors)));
            }
            RobotMemberKind::Tool { at, rpy } => {
                if once("tool", member.span, errors) {
                    m.tool = Some((at, rpy.as_ref()));
                }
            }
            RobotMemberKind::Tip(link) => {
                if once("tip", member.span, errors) {
                    m.tip = Some(link);
                }
            }
            RobotMemberKind::Config(pairs) => {
                if once("config", member.span, errors) {
                    m.config = Some((pairs, member.span));
                }
            }
            RobotMemberKind::Limit { kind, value, span } => {
                let joint = value.unit.map(|u| match Dimension::of(u.base) {
                    Dimension::Length => JointKind::Prismatic,
                    _ => JointKind::Revolute,
                });
                if let Some((_, _, first)) = m
                    .defaults
                    .iter()
                    .find(|(k, j, _)| k == kind && (j.is_none() || joint.is_none() || *j == joint))
                {
                    errors.push(SemaError::RepeatedProperty {
                        owner: owner.clone(),
                        keyword: kind.keyword(),
                        span: *span,
                        first: first.span,
                    });
                    continue;
                }
                m.defaults.push((*kind, joint, value));
            }
            RobotMemberKind::Joint(j) => {
                if let Some((_, f)) = m.joints.iter().find(|(k, _)| k.name.name == j.name.name) {
                    errors.push(SemaError::Duplicate {
                        kind: "joint",
                        name: j.name.name.clone(),
                        span: j.name.span,
                        first: *f,
                    });
                }
                m.joints.push((j, member.span));
            }
        }
    }
    m
}

/// What a joint's position (or its `per_second` derivative) measures.
pub fn joint_kind(kind: JointKind, per_second: u8) -> Kind {
    match kind {
        JointKind::Revolute => Kind::new(Dimension::Angle, per_second),
        JointKind::Prismatic => Kind::new(Dimension::Length, per_second),
    }
}

/// The range, limits and named parameters a joint writes.
pub(super) fn written(
    j: &ast::Joint,
    kind: JointKind,
    units: &Units,
    errors: &mut Vec<SemaError>,
) -> Written {
    let owner = format!("the joint `{}`", j.name.name);
    let mut w = Written::default();
    for prop in &j.props {
        match prop {
            JointProp::Range(r) => {
                if let Some((_, first)) = w.range {
                    errors.push(SemaError::RepeatedProperty {
                        owner: owner.clone(),
                        keyword: "range",
                        span: r.span,
                        first,
                    });
                    continue;
                }
                w.range = Some((units.proper_range(r, joint_kind(kind, 0), errors), r.span));
            }
            JointProp::Limit {
                kind: limit,
                value,
                span,
            } => {
                let index = limit_index(*limit);
                if let Some((_, first)) = w.limits[index] {
                    errors.push(SemaError::RepeatedProperty {
                        owner: owner.clone(),
                        keyword: limit.keyword(),
                        span: *span,
                        first,
                    });
                    continue;
                }
                let v = limit_value(&j.name.name, kind, *limit, value, units, errors);
                w.limits[index] = Some((v, *span));
            }
            JointProp::Param { name, value } => {
                let what = match name.name.as_str() {
                    "a" | "d" => Kind::LENGTH,
                    _ => Kind::ANGLE,
                };
                let v = units.si(value, what, errors);
                w.params.push((name.name.clone(), v, name.span));
            }
        }
    }
    w
}

fn limit_index(limit: LimitKind) -> usize {
    match limit {
        LimitKind::Velocity => 0,
        LimitKind::Acceleration => 1,
        LimitKind::Jerk => 2,
    }
}

/// A limit in SI, checked to be positive and sane.
fn limit_value(
    joint: &str,
    kind: JointKind,
    limit: LimitKind,
    value: &ast::Quantity,
    units: &Units,
    errors: &mut Vec<SemaError>,
) -> f64 {
    let order = limit_index(limit) as u8 + 1;
    let before = errors.len();
    let v = units.si(value, joint_kind(kind, order), errors);
    let (lo, hi, sane) = super::workcell::sane_limit(kind, order);
    let bound = if errors.len() > before {
        None
    } else if v <= 0.0 {
        Some((
            "positive",
            "a limit is the largest magnitude allowed, greater than zero",
        ))
    } else if !(lo * (1.0 - 1e-9)..=hi * (1.0 + 1e-9)).contains(&v) {
        // (the tolerance lets the bounds themselves through their unit conversion)
        Some((
            sane,
            "a limit below this would make one move last for days, one above it is no robot's; give the joint's data-sheet value",
        ))
    } else {
        None
    };
    if let Some((bound, help)) = bound {
        errors.push(SemaError::OutOfRange {
            what: format!("`{}` of the joint `{joint}`", limit.keyword()),
            bound,
            value: printer::quantity(value),
            span: value.span,
            help: help.into(),
        });
    }
    v
}

/// The robot-wide default of a limit for a joint of `kind`, in SI.
pub(super) fn default_limit(
    defaults: &[(LimitKind, Option<JointKind>, &ast::Quantity)],
    limit: LimitKind,
    joint: &str,
    kind: JointKind,
    units: &Units,
    errors: &mut Vec<SemaError>,
) -> Option<f64> {
    let (_, _, q) = defaults
        .iter()
        .find(|(l, k, _)| *l == limit && k.is_none_or(|k| k == kind))?;
    Some(limit_value(joint, kind, limit, q, units, errors))
}

/// A joint of a chain written in the file: its limits, each required one
/// given or defaulted, else a diagnostic.
pub(super) fn limits_of(
    j: &ast::Joint,
    kind: JointKind,
    span: Span,
    defaults: &[(LimitKind, Option<JointKind>, &ast::Quantity)],
    units: &Units,
    errors: &mut Vec<SemaError>,
) -> (Joint, Vec<(String, f64, Span)>) {
    let w = written(j, kind, units, errors);
    let name = &j.name.name;
    let limit = |l: LimitKind, errors: &mut Vec<SemaError>| {
        w.limits[limit_index(l)]
            .map(|(v, _)| v)
            .or_else(|| default_limit(defaults, l, name, kind, units, errors))
    };
    let vmax = limit(LimitKind::Velocity, errors);
    let amax = limit(LimitKind::Acceleration, errors);
    let jmax = limit(LimitKind::Jerk, errors);
    let example = match kind {
        JointKind::Revolute => "range -170..170 deg vmax 90 deg/s amax 180 deg/s2",
        JointKind::Prismatic => "range 0..600 mm vmax 300 mm/s amax 600 mm/s2",
    };
    for (missing, what, keyword) in [
        (w.range.is_none(), "range", "range"),
        (vmax.is_none(), "velocity limit", "vmax"),
        (amax.is_none(), "acceleration limit", "amax"),
    ] {
        if missing {
            errors.push(SemaError::MissingProperty {
                owner: format!("the joint `{name}`"),
                what,
                span: j.name.span,
                wanted: format!("`{keyword}`"),
                help: format!("every joint gives its travel and limits, e.g. `{example}`; a limit for every joint may be given once in the robot block, before the joints (`amax 180 deg/s2`)"),
            });
        }
    }
    (
        Joint {
            name: name.clone(),
            kind,
            range: w.range.map_or((0.0, 0.0), |(r, _)| r),
            vmax: vmax.unwrap_or(0.0),
            amax: amax.unwrap_or(0.0),
            jmax,
            span,
        },
        w.params,
    )
}

/// The tool frame a `tool` gives.
fn tool_frame(
    kind: &ast::RobotKind,
    at: &ast::Point3,
    rpy: Option<&ast::Point3>,
    units: &Units,
    errors: &mut Vec<SemaError>,
) -> Frame {
    let p = point(units, at, errors);
    let cylindrical = matches!(kind, ast::RobotKind::Cylindrical)
        || matches!(kind, ast::RobotKind::Library(n) if n.name == "thesis_cylindrical");
    match (cylindrical, rpy) {
        (true, Some(r)) => {
            errors.push(SemaError::BadRobot {
                problem: "the cylindrical robot's tool has no orientation".into(),
                span: r.span,
                label: "not allowed here".into(),
                help: "its gripper always points straight down; give the grasp point alone: `tool (0, 0, -50)`".into(),
            });
            kin::downward_tool(p)
        }
        (true, None) => kin::downward_tool(p),
        (false, r) => xyz_rpy(
            p,
            r.map_or([0.0; 3], |r| super::chains::angles(r, units, errors)),
        ),
    }
}

/// `config shoulder right elbow up wrist noflip`.
fn config(
    kind: &RobotKind,
    pairs: &[(ast::Ident, ast::Ident)],
    span: Span,
    errors: &mut Vec<SemaError>,
) -> Option<ConfigChoice> {
    if !matches!(kind, RobotKind::Ur(_) | RobotKind::Opw(_)) {
        errors.push(SemaError::BadConfig {
            problem: "this robot has no configurations to choose from".into(),
            span,
            label: "only for a 6-axis arm solved in closed form".into(),
            help: "a configuration (shoulder, elbow, wrist) is chosen for the UR family and the spherical-wrist arms of the library, or a `dh` table of UR shape; remove `config`".into(),
        });
        return None;
    }
    let mut c = ConfigChoice::default();
    let before = errors.len();
    for (group, choice) in pairs {
        let repeated = match group.name.as_str() {
            "shoulder" => c.shoulder.is_some(),
            "elbow" => c.elbow.is_some(),
            "wrist" => c.wrist.is_some(),
            _ => false,
        };
        let known = match (group.name.as_str(), choice.name.as_str()) {
            ("shoulder", "left") => c.shoulder.replace(Shoulder::Left).is_none(),
            ("shoulder", "right") => c.shoulder.replace(Shoulder::Right).is_none(),
            ("elbow", "up") => c.elbow.replace(Elbow::Up).is_none(),
            ("elbow", "down") => c.elbow.replace(Elbow::Down).is_none(),
            ("wrist", "flip") => c.wrist.replace(Wrist::Flip).is_none(),
            ("wrist", "noflip") => c.wrist.replace(Wrist::NoFlip).is_none(),
            _ => false,
        };
        if !known || repeated {
            errors.push(SemaError::BadConfig {
                problem: format!(
                    "`{} {}` is {}",
                    group.name,
                    choice.name,
                    if repeated { "a second choice of the same group" } else { "not a configuration choice" }
                ),
                span: group.span.to(choice.span),
                label: if repeated { "chosen before".into() } else { "unknown".into() },
                help: "write `config shoulder left|right elbow up|down wrist flip|noflip`, each group at most once; a group left out is free".into(),
            });
        }
    }
    (errors.len() == before).then_some(c)
}
