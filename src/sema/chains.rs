//! The chains written in the file: `serial` (each joint at its own origin,
//! about its own axis) and `dh` tables, each lowered to the one chain model.

use super::error::SemaError;
use super::model::{JointKind, RobotKind};
use super::robot::{Built, Members, limits_of};
use super::units::{Kind, Units};
use super::workcell::point;
use crate::kin::chain::{Chain, Dh, DhRow, Link, dh_chain, xyz_rpy};
use crate::kin::{self, Frame};
use crate::suggest;
use crate::syntax::Span;
use crate::syntax::ast::{self, JointAxis};
use nalgebra::{Unit, Vector3};

/// A joint's kind, which a chain written in the file must give.
fn required_kind(j: &ast::Joint, errors: &mut Vec<SemaError>) -> JointKind {
    match j.kind {
        Some((kind, _)) => kind,
        None => {
            errors.push(SemaError::BadRobot {
                problem: format!("the joint `{}` has no kind", j.name.name),
                span: j.name.span,
                label: "`revolute` or `prismatic` expected after the name".into(),
                help: format!(
                    "write `joint {} revolute …` (turns) or `joint {} prismatic …` (slides)",
                    j.name.name, j.name.name
                ),
            });
            JointKind::Revolute
        }
    }
}

/// A unit axis vector, or a diagnostic for a zero one.
fn axis_vector(axis: &JointAxis, units: &Units, errors: &mut Vec<SemaError>) -> Unit<Vector3<f64>> {
    match axis {
        JointAxis::Axis(a) => {
            let mut v = Vector3::zeros();
            v[a.dim.index()] = if a.negative { -1.0 } else { 1.0 };
            Unit::new_unchecked(v)
        }
        JointAxis::Vector(p) => {
            // A direction has no unit: only the ratios of its coordinates count.
            let _ = units;
            let v = Vector3::from(p.coords.each_ref().map(|q| q.value));
            match Unit::try_new(v, 1e-9) {
                Some(u) if v.iter().all(|c| c.is_finite()) => u,
                _ => {
                    errors.push(SemaError::BadRobot {
                        problem: "a joint's axis has no direction".into(),
                        span: p.span,
                        label: "a zero vector".into(),
                        help: "give the direction the joint turns about or slides along, e.g. `(0, 0, 1)` or `z`".into(),
                    });
                    Vector3::z_axis()
                }
            }
        }
    }
}

/// Three angles in SI.
pub(super) fn angles(p: &ast::Point3, units: &Units, errors: &mut Vec<SemaError>) -> [f64; 3] {
    p.coords
        .each_ref()
        .map(|q| units.si(q, Kind::ANGLE, errors))
}

/// `robot NAME serial { joint … }`: each joint at its own origin, about its own axis.
pub(super) fn serial(
    robot: &ast::Robot,
    m: &Members,
    units: &Units,
    errors: &mut Vec<SemaError>,
) -> Option<Built> {
    if m.joints.is_empty() {
        errors.push(no_joints(
            robot,
            "joint j1 revolute z range -150..150 deg vmax 180 deg/s amax 360 deg/s2",
        ));
    }
    let mut joints = Vec::new();
    let mut links = Vec::new();
    for (j, span) in &m.joints {
        let kind = required_kind(j, errors);
        let axis = match &j.axis {
            Some(a) => axis_vector(a, units, errors),
            None => {
                errors.push(SemaError::BadRobot {
                    problem: format!("the joint `{}` has no axis", j.name.name),
                    span: j.name.span,
                    label: "an axis expected after the kind".into(),
                    help: "a serial joint turns about or slides along an axis of its frame: `x`, `-y`, `z`, or a direction `(0, 0.6, 0.8)`".into(),
                });
                Vector3::z_axis()
            }
        };
        let origin = xyz_rpy(
            j.offset
                .as_ref()
                .map_or([0.0; 3], |p| point(units, p, errors)),
            j.rpy
                .as_ref()
                .map_or([0.0; 3], |p| angles(p, units, errors)),
        );
        let (joint, params) = limits_of(j, kind, *span, &m.defaults, units, errors);
        let mut zero = 0.0;
        for (name, value, span) in params {
            if name == "zero" {
                zero = value;
            } else {
                errors.push(unknown_param(&j.name.name, &name, span, &["zero"], "a serial joint has one parameter, its `zero` (the joint value the geometry is drawn at, e.g. `zero 90 deg`)"));
            }
        }
        joints.push(joint);
        links.push(Link {
            origin,
            axis,
            kind,
            zero,
        });
    }
    Some(Built {
        kind: RobotKind::Chain,
        joints,
        chain: Chain {
            links,
            flange: Frame::identity(),
        },
        tool: Frame::identity(),
        home: Vec::new(),
        meshes: Vec::new(),
        link_radii: Vec::new(),
        base_frame: None,
    })
}

fn no_joints(robot: &ast::Robot, example: &str) -> SemaError {
    SemaError::MissingProperty {
        owner: format!("the robot `{}`", robot.name.name),
        what: "joints",
        span: robot.name.span,
        wanted: "at least one `joint`".into(),
        help: format!("list the joints from the base outwards: `{example}`"),
    }
}

pub(super) fn unknown_param(
    joint: &str,
    name: &str,
    span: Span,
    known: &[&str],
    help: &str,
) -> SemaError {
    let help = match suggest::closest(name, known.iter().copied()) {
        Some(s) => format!("did you mean `{s}`? {help}"),
        None => help.to_string(),
    };
    SemaError::BadRobot {
        problem: format!("the joint `{joint}` has no parameter `{name}`"),
        span,
        label: "unknown parameter".into(),
        help,
    }
}

/// `robot NAME dh [standard | modified] { joint NAME KIND a … alpha … d … theta … }`.
pub(super) fn dh(
    robot: &ast::Robot,
    convention: Option<&ast::Ident>,
    m: &Members,
    units: &Units,
    errors: &mut Vec<SemaError>,
) -> Option<Built> {
    let convention = match convention.map(|c| c.name.as_str()) {
        None | Some("standard") => Dh::Standard,
        Some("modified") => Dh::Modified,
        Some(other) => {
            let span = convention.map_or(robot.kind_span, |c| c.span);
            errors.push(SemaError::BadRobot {
                problem: format!("there is no DH convention `{other}`"),
                span,
                label: "`standard` or `modified` expected".into(),
                help: "`dh` (or `dh standard`) reads rows as Rz(θ) Tz(d) Tx(a) Rx(α); `dh modified` as Craig's Rx(α) Tx(a) Rz(θ) Tz(d)".into(),
            });
            Dh::Standard
        }
    };
    if m.joints.is_empty() {
        errors.push(no_joints(robot, "joint j1 revolute a 0 alpha 90 deg d 162.5 range -360..360 deg vmax 180 deg/s amax 360 deg/s2"));
    }
    let mut joints = Vec::new();
    let mut rows = Vec::new();
    for (j, span) in &m.joints {
        let kind = required_kind(j, errors);
        for (what, s) in [
            ("an axis", j.axis.as_ref().map(JointAxis::span)),
            ("an origin", j.offset.as_ref().map(|p| p.span)),
        ] {
            if let Some(s) = s {
                errors.push(SemaError::BadRobot {
                    problem: format!("a DH joint has no {}", &what[what.find(' ').unwrap_or(0) + 1..]),
                    span: s,
                    label: "not in a DH row".into(),
                    help: "a DH row is its joint's `a`, `alpha`, `d` and `theta`: the axis is always z of the joint's frame".into(),
                });
            }
        }
        let (joint, params) = limits_of(j, kind, *span, &m.defaults, units, errors);
        let mut row = DhRow {
            a: 0.0,
            alpha: 0.0,
            d: 0.0,
            theta: 0.0,
            kind,
        };
        for (name, value, span) in params {
            match name.as_str() {
                "a" => row.a = value,
                "alpha" => row.alpha = value,
                "d" => row.d = value,
                "theta" => row.theta = value,
                _ => errors.push(unknown_param(&j.name.name, &name, span, &["a", "alpha", "d", "theta"], "a DH row gives `a`, `alpha`, `d` and `theta` (each 0 when left out); `theta` of a revolute joint and `d` of a prismatic one are its zero offset")),
            }
        }
        joints.push(joint);
        rows.push(row);
    }
    let kind = match convention {
        Dh::Standard => ur_of_table(&rows).map_or(RobotKind::Chain, RobotKind::Ur),
        Dh::Modified => RobotKind::Chain,
    };
    Some(Built {
        kind,
        joints,
        chain: dh_chain(&rows, convention),
        tool: Frame::identity(),
        home: Vec::new(),
        meshes: Vec::new(),
        link_radii: Vec::new(),
        base_frame: None,
    })
}

/// The UR geometry of a standard DH table of the UR family's shape, which
/// the closed form solves.
fn ur_of_table(rows: &[DhRow]) -> Option<kin::ur::Ur> {
    use std::f64::consts::FRAC_PI_2;
    const ALPHA: [f64; 6] = [FRAC_PI_2, 0.0, 0.0, FRAC_PI_2, -FRAC_PI_2, 0.0];
    let near = |a: f64, b: f64| (a - b).abs() < 1e-12;
    let shaped = rows.len() == 6
        && rows.iter().zip(ALPHA).enumerate().all(|(i, (r, alpha))| {
            r.kind == JointKind::Revolute
                && near(r.alpha, alpha)
                && near(r.theta, 0.0)
                && (matches!(i, 1 | 2) || near(r.a, 0.0))
                && (!matches!(i, 1 | 2) || near(r.d, 0.0))
        });
    shaped.then(|| kin::ur::Ur {
        d1: rows[0].d,
        a2: rows[1].a,
        a3: rows[2].a,
        d4: rows[3].d,
        d5: rows[4].d,
        d6: rows[5].d,
    })
}
