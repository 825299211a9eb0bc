//! The workcell: table, robot, gripper, stock poses and home.

use super::error::SemaError;
use super::model::{Axis, Gripper, Joint, JointKind, Pose, Robot, RobotKind, Table};
use super::solids::Solids;
use super::units::{Dimension, Kind, Units};
use crate::suggest;
use crate::syntax::Span;
use crate::syntax::ast::{self, GripperProp, JointProp, LimitKind, MemberKind, RobotMemberKind};
use crate::syntax::printer;
use std::collections::HashMap;

/// What the workcell declares, as far as it checks.
pub struct Cell<'a> {
    pub name: &'a str,
    pub table: Option<Table>,
    pub robot: Option<Robot>,
    pub gripper: Option<Gripper>,
    /// Stock pose of each part, by part name.
    pub stocks: HashMap<&'a str, Pose>,
}

/// Convert a pose to SI.
pub fn pose(units: &Units, p: &ast::Pose, errors: &mut Vec<SemaError>) -> Pose {
    Pose {
        position: point(units, &p.position, errors),
        yaw: p.yaw.map_or(0.0, |yaw| units.si(&yaw, Kind::ANGLE, errors)),
    }
}

/// Convert a point to SI.
pub fn point(units: &Units, p: &ast::Point3, errors: &mut Vec<SemaError>) -> [f64; 3] {
    p.coords.map(|q| units.si(&q, Kind::LENGTH, errors))
}

pub fn check<'a>(
    cell: &'a ast::Workcell,
    units: &Units,
    solids: &mut Solids<'a>,
    part_names: &[&'a str],
    errors: &mut Vec<SemaError>,
) -> Cell<'a> {
    let mut out = Cell {
        name: &cell.name.name,
        table: None,
        robot: None,
        gripper: None,
        stocks: HashMap::new(),
    };
    let mut first: HashMap<&'static str, Span> = HashMap::new();
    let mut stock_spans: HashMap<&str, Span> = HashMap::new();
    let mut home = None;
    for member in &cell.members {
        let what = match &member.kind {
            MemberKind::Table { .. } => "table",
            MemberKind::Robot(_) => "robot",
            MemberKind::Gripper { .. } => "gripper",
            MemberKind::Home { .. } => "home",
            MemberKind::Stock { .. } => "stock",
        };
        if what != "stock" {
            if let Some(&first) = first.get(what) {
                errors.push(SemaError::SecondMember {
                    what,
                    span: member.span,
                    first,
                });
                continue;
            }
            first.insert(what, member.span);
        }
        match &member.kind {
            MemberKind::Table { name, body } => {
                if let Some(solid) = solids.resolve(body, errors) {
                    out.table = Some(Table {
                        name: name.name.clone(),
                        solid,
                        span: member.span,
                    });
                }
            }
            MemberKind::Robot(robot) => out.robot = check_robot(robot, member.span, units, errors),
            MemberKind::Gripper { name, props } => {
                out.gripper = Some(check_gripper(name, props, member.span, units, errors));
            }
            MemberKind::Stock { part, pose: at } => {
                let name = part.name.as_str();
                if !part_names.contains(&name) {
                    let help = match suggest::closest(name, part_names.iter().copied()) {
                        Some(s) => format!("did you mean `{s}`?"),
                        None => "a stock pose is given for a declared `part`".to_string(),
                    };
                    errors.push(SemaError::Undefined {
                        kind: "part",
                        name: name.to_string(),
                        span: part.span,
                        help,
                    });
                } else if let Some(&first) = stock_spans.get(name) {
                    errors.push(SemaError::SecondStock {
                        part: name.to_string(),
                        span: member.span,
                        first,
                    });
                } else {
                    stock_spans.insert(name, member.span);
                    out.stocks.insert(name, pose(units, at, errors));
                }
            }
            MemberKind::Home { values } => home = Some((values, member.span)),
        }
    }
    for (what, help) in [
        (
            "table",
            "add the stable workstation, e.g. `table Table = box(1200, 1200, 20) @ translate(-600, -600, -20)`",
        ),
        (
            "robot",
            "add the robot arm, e.g. `robot Arm cylindrical { d1 600 joint … }`",
        ),
        (
            "gripper",
            "add the end effector, e.g. `gripper Grip opening 0..80 mm`",
        ),
    ] {
        if !first.contains_key(what) {
            errors.push(SemaError::MissingMember {
                cell: cell.name.name.clone(),
                what,
                span: cell.name.span,
                help: help.to_string(),
            });
        }
    }
    if let Some(robot) = &mut out.robot {
        robot.home = match home {
            Some((values, span)) => check_home(robot, values, span, units, errors),
            None => default_home(&robot.joints),
        };
    }
    out
}

/// Without a `home`, each joint starts at the value nearest zero in its range.
fn default_home(joints: &[Joint]) -> Vec<f64> {
    joints
        .iter()
        .map(|j| 0.0f64.clamp(j.range.0, j.range.1))
        .collect()
}

fn check_home(
    robot: &Robot,
    values: &[ast::JointValue],
    span: Span,
    units: &Units,
    errors: &mut Vec<SemaError>,
) -> Vec<f64> {
    let mut home: Vec<Option<(f64, Span)>> = vec![None; robot.joints.len()];
    for v in values {
        let Some(index) = robot.joints.iter().position(|j| j.name == v.joint.name) else {
            let help =
                match suggest::closest(&v.joint.name, robot.joints.iter().map(|j| j.name.as_str()))
                {
                    Some(s) => format!("did you mean `{s}`?"),
                    None => format!(
                        "the joints of `{}` are {}",
                        robot.name,
                        names(&robot.joints)
                    ),
                };
            errors.push(SemaError::Undefined {
                kind: "joint",
                name: v.joint.name.clone(),
                span: v.joint.span,
                help,
            });
            continue;
        };
        if let Some((_, first)) = home[index] {
            errors.push(SemaError::Duplicate {
                kind: "value in `home` for the joint",
                name: v.joint.name.clone(),
                span: v.span,
                first,
            });
            continue;
        }
        let joint = &robot.joints[index];
        let before = errors.len();
        let value = units.si(&v.value, joint_kind(joint.kind, 0), errors);
        if errors.len() == before && !(joint.range.0..=joint.range.1).contains(&value) {
            errors.push(SemaError::OutsideJointRange {
                what: "home value",
                joint: joint.name.clone(),
                value: printer::quantity(&v.value),
                range: joint.range_text(),
                span: v.value.span,
            });
        }
        home[index] = Some((value, v.span));
    }
    // A name that does not resolve is most likely the missing joint, misspelt.
    let misspelt = values
        .iter()
        .any(|v| !robot.joints.iter().any(|j| j.name == v.joint.name));
    for (joint, value) in robot.joints.iter().zip(&home) {
        if value.is_none() && !misspelt {
            errors.push(SemaError::HomeIncomplete {
                joint: joint.name.clone(),
                span,
            });
        }
    }
    home.into_iter()
        .zip(default_home(&robot.joints))
        .map(|(v, d)| v.map_or(d, |(v, _)| v))
        .collect()
}

fn names(joints: &[Joint]) -> String {
    let names: Vec<String> = joints.iter().map(|j| format!("`{}`", j.name)).collect();
    names.join(", ")
}

/// What a joint's position (or its `per_second` derivative) measures.
fn joint_kind(kind: JointKind, per_second: u8) -> Kind {
    match kind {
        JointKind::Revolute => Kind::new(Dimension::Angle, per_second),
        JointKind::Prismatic => Kind::new(Dimension::Length, per_second),
    }
}

/// The longest gripper actuation accepted, seconds.
const MAX_ACTUATION: f64 = 60.0;

/// The sane interval of a joint's limit of the given order (1 velocity,
/// 2 acceleration, 3 jerk) in SI units, and how it reads. Outside it a
/// trajectory would take days (and its file terabytes) or no joint could follow.
fn sane_limit(kind: JointKind, order: u8) -> (f64, f64, &'static str) {
    let degree = std::f64::consts::PI / 180.0;
    match (kind, order) {
        (JointKind::Prismatic, 1) => (1e-5, 100.0, "from 0.01 mm/s to 100 m/s"),
        (JointKind::Prismatic, 2) => (1e-5, 1e4, "from 0.01 mm/s2 to 10 km/s2"),
        (JointKind::Prismatic, _) => (1e-5, 1e7, "from 0.01 mm/s3 to 10 000 km/s3"),
        (JointKind::Revolute, 1) => (
            0.01 * degree,
            36e3 * degree,
            "from 0.01 deg/s to 36 000 deg/s",
        ),
        (JointKind::Revolute, 2) => (
            0.01 * degree,
            1e6 * degree,
            "from 0.01 deg/s2 to 1 000 000 deg/s2",
        ),
        (JointKind::Revolute, _) => (
            0.01 * degree,
            1e8 * degree,
            "from 0.01 deg/s3 to 100 000 000 deg/s3",
        ),
    }
}

fn check_gripper(
    name: &ast::Ident,
    props: &[GripperProp],
    span: Span,
    units: &Units,
    errors: &mut Vec<SemaError>,
) -> Gripper {
    let owner = format!("the gripper `{}`", name.name);
    let mut opening: Option<((f64, f64), Span)> = None;
    let mut actuation: Option<(f64, Span)> = None;
    for prop in props {
        match prop {
            GripperProp::Opening(r) => {
                if let Some((_, first)) = opening {
                    errors.push(SemaError::RepeatedProperty {
                        owner: owner.clone(),
                        keyword: "opening",
                        span: r.span,
                        first,
                    });
                    continue;
                }
                let (lo, hi) = units.proper_range(r, Kind::LENGTH, errors);
                if lo < 0.0 {
                    errors.push(SemaError::OutOfRange {
                        what: "the smallest opening".into(),
                        bound: "zero or more",
                        value: printer::quantity(&r.lo),
                        span: r.lo.span,
                        help: "jaws cannot open less than closed: start the range at 0 or above"
                            .into(),
                    });
                }
                opening = Some(((lo, hi), r.span));
            }
            GripperProp::Actuation(q) => {
                if let Some((_, first)) = actuation {
                    errors.push(SemaError::RepeatedProperty {
                        owner: owner.clone(),
                        keyword: "actuation",
                        span: q.span,
                        first,
                    });
                    continue;
                }
                let before = errors.len();
                let t = units.si(q, Kind::TIME, errors);
                if errors.len() == before && !(0.0..=MAX_ACTUATION).contains(&t) {
                    errors.push(SemaError::OutOfRange {
                        what: "the actuation time".into(),
                        bound: if t < 0.0 {
                            "zero or more"
                        } else {
                            "at most 60 s"
                        },
                        value: printer::quantity(q),
                        span: q.span,
                        help: "the time the jaws take to close or open, e.g. `actuation 0.2 s`"
                            .into(),
                    });
                }
                actuation = Some((t, q.span));
            }
        }
    }
    if opening.is_none() {
        errors.push(SemaError::MissingProperty {
            owner: owner.clone(),
            what: "opening",
            span: name.span,
            wanted: "`opening lo..hi`".into(),
            help: "give the jaw travel, e.g. `gripper Grip opening 0..80 mm`".into(),
        });
    }
    Gripper {
        name: name.name.clone(),
        opening: opening.map_or((0.0, 0.0), |(r, _)| r),
        actuation: actuation.map_or(0.0, |(t, _)| t),
        span,
    }
}

fn check_robot(
    robot: &ast::Robot,
    span: Span,
    units: &Units,
    errors: &mut Vec<SemaError>,
) -> Option<Robot> {
    let before = errors.len();
    let owner = format!("the robot `{}`", robot.name.name);
    let mut params: Vec<(&ast::Ident, f64)> = Vec::new();
    let mut joints: Vec<(Joint, &ast::Joint)> = Vec::new();
    let mut tool: Option<([f64; 3], Span)> = None;
    for member in &robot.members {
        match &member.kind {
            RobotMemberKind::Param { name, value } => {
                if let Some((first, _)) = params.iter().find(|(p, _)| p.name == name.name) {
                    errors.push(SemaError::Duplicate {
                        kind: "robot dimension",
                        name: name.name.clone(),
                        span: name.span,
                        first: first.span,
                    });
                    continue;
                }
                params.push((name, units.si(value, Kind::LENGTH, errors)));
            }
            RobotMemberKind::Tool(p) => {
                if let Some((_, first)) = tool {
                    errors.push(SemaError::RepeatedProperty {
                        owner: owner.clone(),
                        keyword: "tool",
                        span: member.span,
                        first,
                    });
                    continue;
                }
                tool = Some((point(units, p, errors), member.span));
            }
            RobotMemberKind::Joint(j) => {
                // Reported, but kept: the robot's shape is still checked with it.
                if let Some((first, _)) = joints.iter().find(|(k, _)| k.name == j.name.name) {
                    errors.push(SemaError::Duplicate {
                        kind: "joint",
                        name: j.name.name.clone(),
                        span: j.name.span,
                        first: first.span,
                    });
                }
                joints.push((check_joint(j, member.span, units, errors), j));
            }
        }
    }
    let kind = match robot.kind {
        ast::RobotKind::Cylindrical => check_cylindrical(robot, &params, &joints, errors),
        ast::RobotKind::Serial => {
            for (name, _) in &params {
                errors.push(SemaError::UnknownRobotParam {
                    kind: "serial",
                    name: name.name.clone(),
                    span: name.span,
                    help: "a serial robot gives its dimensions as joint offsets: `joint j2 revolute z at (250, 0, 0) …`".into(),
                });
            }
            if joints.is_empty() {
                errors.push(SemaError::MissingProperty {
                    owner: owner.clone(),
                    what: "joints",
                    span: robot.name.span,
                    wanted: "at least one `joint`".into(),
                    help: "list the joints from the base outwards: `joint j1 revolute z range -150..150 deg vmax 180 deg/s amax 360 deg/s2`".into(),
                });
            }
            RobotKind::Serial
        }
    };
    let base = robot.base.as_ref().map_or(
        Pose {
            position: [0.0; 3],
            yaw: 0.0,
        },
        |p| pose(units, p, errors),
    );
    (errors.len() == before).then(|| Robot {
        name: robot.name.name.clone(),
        kind,
        base,
        joints: joints.into_iter().map(|(j, _)| j).collect(),
        tool: tool.map_or([0.0; 3], |(t, _)| t),
        home: Vec::new(),
        span,
    })
}

/// The thesis robot: `d1`, then θ1 revolute z, a2 prismatic x, d3 prismatic −z,
/// and optionally a wrist roll revolute z.
fn check_cylindrical(
    robot: &ast::Robot,
    params: &[(&ast::Ident, f64)],
    joints: &[(Joint, &ast::Joint)],
    errors: &mut Vec<SemaError>,
) -> RobotKind {
    let mut d1 = None;
    for (name, value) in params {
        if name.name == "d1" {
            if *value <= 0.0 {
                errors.push(SemaError::OutOfRange {
                    what: "the column height `d1`".into(),
                    bound: "positive",
                    value: format!("{} mm", crate::base::number(value * 1e3)),
                    span: name.span,
                    help: "`d1` is the height of the arm above the robot's base".into(),
                });
            }
            d1 = Some(*value);
        } else {
            errors.push(SemaError::UnknownRobotParam {
                kind: "cylindrical",
                name: name.name.clone(),
                span: name.span,
                help: "a cylindrical robot has one dimension, its column height `d1`".into(),
            });
        }
    }
    if d1.is_none() {
        errors.push(SemaError::BadCylindrical {
            problem: "needs its column height `d1`".into(),
            span: robot.name.span,
            label: "no `d1`".into(),
            help: "add `d1 600` (the height of the arm above the base) to the robot".into(),
        });
    }
    const SHAPE: [(JointKind, &str, &str); 4] = [
        (
            JointKind::Revolute,
            "z",
            "θ1, the base rotation: `joint theta1 revolute z …`",
        ),
        (
            JointKind::Prismatic,
            "x",
            "a2, the radial reach: `joint a2 prismatic x …`",
        ),
        (
            JointKind::Prismatic,
            "-z",
            "d3, the vertical stroke: `joint d3 prismatic -z …`",
        ),
        (
            JointKind::Revolute,
            "z",
            "an optional wrist roll: `joint roll revolute z …`",
        ),
    ];
    let help = "a cylindrical robot has the joints θ1 (revolute z), a2 (prismatic x), d3 (prismatic -z) and optionally a wrist roll (revolute z), in that order";
    if joints.len() < 3 {
        errors.push(SemaError::BadCylindrical {
            problem: format!("needs three joints, but has {}", joints.len()),
            span: robot.name.span,
            label: format!(
                "{} joint{}",
                joints.len(),
                if joints.len() == 1 { "" } else { "s" }
            ),
            help: help.into(),
        });
    }
    for (i, (joint, written)) in joints.iter().enumerate() {
        let Some((kind, axis, role)) = SHAPE.get(i) else {
            errors.push(SemaError::BadCylindrical {
                problem: format!("has at most four joints; `{}` is a fifth", joint.name),
                span: written.name.span,
                label: "one joint too many".into(),
                help: help.into(),
            });
            continue;
        };
        if joint.kind != *kind || joint.axis.to_string() != *axis {
            errors.push(SemaError::BadCylindrical {
                problem: format!("needs joint {} to be {role}", i + 1),
                span: written.kind_span.to(written.axis.span),
                label: format!("{} {}", written.kind.keyword(), written.axis),
                help: help.into(),
            });
        }
        if let Some(offset) = &written.offset {
            errors.push(SemaError::BadCylindrical {
                problem: "has no joint offsets: its geometry is fixed by `d1`".into(),
                span: offset.span,
                label: "not allowed here".into(),
                help: "remove `at (…)`; use a `serial` robot for other geometries".into(),
            });
        }
    }
    RobotKind::Cylindrical {
        d1: d1.unwrap_or(0.0),
    }
}

fn check_joint(j: &ast::Joint, span: Span, units: &Units, errors: &mut Vec<SemaError>) -> Joint {
    let owner = format!("the joint `{}`", j.name.name);
    let mut range: Option<((f64, f64), Span)> = None;
    let mut limits: [Option<(f64, Span)>; 3] = [None; 3];
    for prop in &j.props {
        match prop {
            JointProp::Range(r) => {
                if let Some((_, first)) = range {
                    errors.push(SemaError::RepeatedProperty {
                        owner: owner.clone(),
                        keyword: "range",
                        span: r.span,
                        first,
                    });
                    continue;
                }
                range = Some((units.proper_range(r, joint_kind(j.kind, 0), errors), r.span));
            }
            JointProp::Limit { kind, value, span } => {
                let (index, order) = match kind {
                    LimitKind::Velocity => (0, 1),
                    LimitKind::Acceleration => (1, 2),
                    LimitKind::Jerk => (2, 3),
                };
                if let Some((_, first)) = limits[index] {
                    errors.push(SemaError::RepeatedProperty {
                        owner: owner.clone(),
                        keyword: kind.keyword(),
                        span: *span,
                        first,
                    });
                    continue;
                }
                let before = errors.len();
                let v = units.si(value, joint_kind(j.kind, order), errors);
                let (lo, hi, sane) = sane_limit(j.kind, order);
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
                        what: format!("`{}` of the joint `{}`", kind.keyword(), j.name.name),
                        bound,
                        value: printer::quantity(value),
                        span: value.span,
                        help: help.into(),
                    });
                }
                limits[index] = Some((v, *span));
            }
        }
    }
    let example = match j.kind {
        JointKind::Revolute => "range -170..170 deg vmax 90 deg/s amax 180 deg/s2",
        JointKind::Prismatic => "range 0..600 mm vmax 300 mm/s amax 600 mm/s2",
    };
    for (missing, what, keyword) in [
        (range.is_none(), "range", "range"),
        (limits[0].is_none(), "velocity limit", "vmax"),
        (limits[1].is_none(), "acceleration limit", "amax"),
    ] {
        if missing {
            errors.push(SemaError::MissingProperty {
                owner: owner.clone(),
                what,
                span: j.name.span,
                wanted: format!("`{keyword}`"),
                help: format!("every joint gives its travel and limits, e.g. `{example}`"),
            });
        }
    }
    Joint {
        name: j.name.name.clone(),
        kind: j.kind,
        axis: Axis {
            dim: j.axis.dim,
            negative: j.axis.negative,
        },
        offset: j
            .offset
            .as_ref()
            .map_or([0.0; 3], |p| point(units, p, errors)),
        range: range.map_or((0.0, 0.0), |(r, _)| r),
        vmax: limits[0].map_or(0.0, |(v, _)| v),
        amax: limits[1].map_or(0.0, |(v, _)| v),
        jmax: limits[2].map(|(v, _)| v),
        span,
    }
}
