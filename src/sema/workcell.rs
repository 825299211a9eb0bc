//! The workcell: table, robot, gripper, stock poses and home.

use super::error::SemaError;
use super::model::{Gripper, GripperShape, Joint, JointKind, Pose, Robot, RobotKind, Table};
use super::robot::{Built, joint_kind};
use super::solids::Solids;
use super::units::{Dimension, Kind, Units};
use crate::base;
use crate::suggest;
use crate::syntax::Span;
use crate::syntax::ast::{self, BaseUnit, GripperProp, LimitKind, MemberKind};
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
    /// The span of each stock pose in the source, by part name.
    pub stock_spans: HashMap<&'a str, Span>,
    /// The clearance kept in free motion, m.
    pub clearance: f64,
}

/// Convert a pose to SI.
pub fn pose(units: &Units, p: &ast::Pose, errors: &mut Vec<SemaError>) -> Pose {
    Pose {
        position: point(units, &p.position, errors),
        yaw: p
            .yaw
            .as_ref()
            .map_or(0.0, |yaw| units.si(yaw, Kind::ANGLE, errors)),
    }
}

/// Convert a point to SI.
pub fn point(units: &Units, p: &ast::Point3, errors: &mut Vec<SemaError>) -> [f64; 3] {
    p.coords
        .each_ref()
        .map(|q| units.si(q, Kind::LENGTH, errors))
}

pub fn check<'a>(
    cell: &'a ast::Workcell,
    units: &Units,
    solids: &mut Solids<'a>,
    part_names: &[&'a str],
    dir: Option<&std::path::Path>,
    errors: &mut Vec<SemaError>,
) -> Cell<'a> {
    let mut out = Cell {
        name: &cell.name.name,
        table: None,
        robot: None,
        gripper: None,
        stocks: HashMap::new(),
        stock_spans: HashMap::new(),
        clearance: 0.0,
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
            MemberKind::Clearance { .. } => "clearance",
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
            MemberKind::Robot(robot) => {
                out.robot = super::robot::check_robot(robot, member.span, units, dir, errors)
            }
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
                    out.stock_spans.insert(name, at.span);
                    out.stocks.insert(name, pose(units, at, errors));
                }
            }
            MemberKind::Home { values } => home = Some((values, member.span)),
            MemberKind::Clearance { value } => {
                let before = errors.len();
                let c = units.si(value, Kind::LENGTH, errors);
                if errors.len() == before && !(0.0..=MAX_CLEARANCE).contains(&c) {
                    errors.push(SemaError::OutOfRange {
                        what: "the clearance".into(),
                        bound: if c < 0.0 { "zero or more" } else { "at most 1 m" },
                        value: printer::quantity(value),
                        span: value.span,
                        help: "the distance the robot keeps from everything in free motion, e.g. `clearance 5 mm`".into(),
                    });
                }
                out.clearance = c.clamp(0.0, MAX_CLEARANCE);
            }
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
            None if !robot.home.is_empty() => std::mem::take(&mut robot.home),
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
    if !misspelt && home.iter().any(Option::is_none) {
        let example = home_example(robot, values, units);
        for (joint, value) in robot.joints.iter().zip(&home) {
            if value.is_none() {
                errors.push(SemaError::HomeIncomplete {
                    joint: joint.name.clone(),
                    span,
                    help: format!("`home` lists every joint once, e.g. `{example}`"),
                });
            }
        }
    }
    home.into_iter()
        .zip(default_home(&robot.joints))
        .map(|(v, d)| v.map_or(d, |(v, _)| v))
        .collect()
}

/// `home theta1 0, a2 300, d3 0 mm`: every joint of the robot in its order,
/// at its value as written or, for the joints left out, at the default home
/// (zero, or the end of the range nearest to it).
fn home_example(robot: &Robot, values: &[ast::JointValue], units: &Units) -> String {
    let defaults = default_home(&robot.joints);
    // The unit is left out where the file's `units` line gives it.
    let unit = |dimension, base, name| {
        if units.default_for(dimension) == Some(base) {
            ""
        } else {
            name
        }
    };
    let deg = unit(Dimension::Angle, BaseUnit::Degree, " deg");
    let mm = unit(Dimension::Length, BaseUnit::Millimetre, " mm");
    let listed: Vec<String> = robot
        .joints
        .iter()
        .zip(defaults)
        .map(|(joint, default)| {
            let value = match values.iter().find(|v| v.joint.name == joint.name) {
                Some(v) => printer::quantity(&v.value),
                None => match joint.kind {
                    JointKind::Revolute => {
                        format!("{}{deg}", base::rounded(default.to_degrees(), 3))
                    }
                    JointKind::Prismatic => format!("{}{mm}", base::mm(default, 3)),
                },
            };
            format!("{} {value}", joint.name)
        })
        .collect();
    format!("home {}", listed.join(", "))
}

fn names(joints: &[Joint]) -> String {
    let names: Vec<String> = joints.iter().map(|j| format!("`{}`", j.name)).collect();
    names.join(", ")
}

/// The longest gripper actuation accepted, seconds.
const MAX_ACTUATION: f64 = 60.0;

/// The sane interval of a joint's limit of the given order (1 velocity,
/// 2 acceleration, 3 jerk) in SI units, and how it reads. Outside it a
/// trajectory would take days (and its file terabytes) or no joint could follow.
pub(super) fn sane_limit(kind: JointKind, order: u8) -> (f64, f64, &'static str) {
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
    let mut body: Option<([f64; 3], Span)> = None;
    let mut fingers: Option<([f64; 3], Span)> = None;
    let mut reach: Option<(f64, Span)> = None;
    for prop in props {
        let (keyword, span, first) = match prop {
            GripperProp::Body(p) => ("body", p.span, body.map(|b| b.1)),
            GripperProp::Fingers(p) => ("fingers", p.span, fingers.map(|f| f.1)),
            GripperProp::Reach(q) => ("reach", q.span, reach.map(|r| r.1)),
            _ => ("", span, None),
        };
        if let Some(first) = first {
            errors.push(SemaError::RepeatedProperty {
                owner: owner.clone(),
                keyword,
                span,
                first,
            });
            continue;
        }
        match prop {
            GripperProp::Body(p) => {
                body = Some((sizes(units, p, "the gripper's body", errors), p.span))
            }
            GripperProp::Fingers(p) => {
                fingers = Some((sizes(units, p, "a finger", errors), p.span))
            }
            GripperProp::Reach(q) => {
                let before = errors.len();
                let r = units.si(q, Kind::LENGTH, errors);
                if errors.len() == before && r < 0.0 {
                    errors.push(SemaError::OutOfRange {
                        what: "the fingers' reach".into(),
                        bound: "zero or more",
                        value: printer::quantity(q),
                        span: q.span,
                        help: "how far the fingertips reach below the grasp point, e.g. `reach 5`"
                            .into(),
                    });
                }
                reach = Some((r.max(0.0), q.span));
            }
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
    let mut shape = GripperShape::default_for(opening.map_or(0.0, |(r, _)| r.1));
    if let Some((f, _)) = fingers {
        shape.finger = f;
        shape.body[0] = opening.map_or(0.0, |(r, _)| r.1) + 2.0 * f[0];
    }
    if let Some((b, _)) = body {
        shape.body = b;
        shape.fitted = false;
    }
    if let Some((r, s)) = reach {
        if r > shape.finger[2] {
            errors.push(SemaError::OutOfRange {
                what: "the fingers' reach".into(),
                bound: "at most the fingers' length",
                value: crate::base::mm(r, 3) + " mm",
                span: s,
                help: format!(
                    "the fingertips reach below the grasp point at most their length, {} mm; lengthen the `fingers` or shorten the `reach`",
                    crate::base::mm(shape.finger[2], 3)
                ),
            });
        }
        shape.reach = r.min(shape.finger[2]);
    }
    Gripper {
        name: name.name.clone(),
        opening: opening.map_or((0.0, 0.0), |(r, _)| r),
        actuation: actuation.map_or(0.0, |(t, _)| t),
        shape,
        span,
    }
}

/// The three sizes of a box (`body`, `fingers`), each a positive length.
fn sizes(units: &Units, p: &ast::Point3, what: &str, errors: &mut Vec<SemaError>) -> [f64; 3] {
    let mut out = [0.0; 3];
    for (k, q) in p.coords.iter().enumerate() {
        let before = errors.len();
        let v = units.si(q, Kind::LENGTH, errors);
        if errors.len() == before && !(v > 0.0 && v <= MAX_GRIPPER_SIZE) {
            errors.push(SemaError::OutOfRange {
                what: format!("a size of {what}"),
                bound: if v <= 0.0 { "more than zero" } else { "at most 1 m" },
                value: printer::quantity(q),
                span: q.span,
                help: "give its sizes as lengths, e.g. `body (140, 40, 40)` or `fingers (5, 20, 30)` in millimetres".into(),
            });
        }
        out[k] = v.clamp(1e-6, MAX_GRIPPER_SIZE);
    }
    out
}

/// The largest clearance a cell may ask for, m.
const MAX_CLEARANCE: f64 = 1.0;
/// The largest size of a gripper's body or finger, m.
const MAX_GRIPPER_SIZE: f64 = 1.0;

/// The thesis robot: `d1`, then θ1 revolute z, a2 prismatic x, d3 prismatic −z,
/// and optionally a wrist roll revolute z.
pub(super) fn check_cylindrical(
    robot: &ast::Robot,
    params: &[(&ast::Ident, f64)],
    written: &[(&ast::Joint, Span)],
    defaults: &[(LimitKind, Option<JointKind>, &ast::Quantity)],
    units: &Units,
    errors: &mut Vec<SemaError>,
) -> Option<Built> {
    let mut joints: Vec<(Joint, &ast::Joint)> = Vec::with_capacity(written.len());
    for (j, span) in written {
        let kind = j.kind.map_or(JointKind::Revolute, |(k, _)| k);
        let (joint, params) = super::robot::limits_of(j, kind, *span, defaults, units, errors);
        if let Some((name, _, span)) = params.first() {
            errors.push(SemaError::BadCylindrical {
                problem: format!("has no joint parameter `{name}`"),
                span: *span,
                label: "not allowed here".into(),
                help: "its geometry is fixed by `d1`, written before the joints; use a `serial` or `dh` robot for other geometries".into(),
            });
        }
        joints.push((joint, j));
    }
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
        let axis_written = match &written.axis {
            Some(ast::JointAxis::Axis(a)) => Some(a.to_string()),
            _ => None,
        };
        if written.kind.map(|(k, _)| k) != Some(*kind) || axis_written.as_deref() != Some(*axis) {
            let span = match (written.kind, &written.axis) {
                (Some((_, k)), Some(a)) => k.to(a.span()),
                (Some((_, k)), None) => k,
                (None, Some(a)) => a.span(),
                (None, None) => written.name.span,
            };
            let label = [
                written.kind.map(|(k, _)| k.keyword().to_string()),
                written.axis.as_ref().map(|a| match a {
                    ast::JointAxis::Axis(a) => a.to_string(),
                    ast::JointAxis::Vector(p) => printer::point3(p),
                }),
            ]
            .into_iter()
            .flatten()
            .collect::<Vec<_>>()
            .join(" ");
            errors.push(SemaError::BadCylindrical {
                problem: format!("needs joint {} to be {role}", i + 1),
                span,
                label: if label.is_empty() {
                    "no kind or axis".into()
                } else {
                    label
                },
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
    let d1 = d1.unwrap_or(0.0);
    let n = joints.len().min(4);
    Some(Built {
        kind: RobotKind::Cylindrical { d1 },
        chain: crate::kin::library::cylindrical_chain(d1, n),
        joints: joints.into_iter().map(|(j, _)| j).collect(),
        tool: crate::kin::downward_tool([0.0; 3]),
        home: Vec::new(),
        meshes: Vec::new(),
        link_radii: crate::kin::library::CYLINDRICAL_RADII[..=n].to_vec(),
        base_frame: None,
    })
}
