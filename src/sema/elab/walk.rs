//! Every quantity and every pose of a file, visited in place.

use crate::syntax::ast::*;

/// Call `f` on every quantity the file's items use, in source order (a
/// pose's and a frame's included; a constant's own value is not a use).
pub(super) fn quantities(file: &mut File, f: &mut dyn FnMut(&mut Quantity)) {
    for item in &mut file.items {
        match item {
            Item::Include(_) | Item::Const(_) => {}
            Item::Frame(frame) => pose(&mut frame.pose, f),
            Item::Solid(SolidDecl { body, .. }) | Item::Part(PartDecl { body, .. }) => csg(body, f),
            Item::Workcell(w) => {
                for m in &mut w.members {
                    member(&mut m.kind, f);
                }
            }
            Item::Program(p) => {
                p.blend.iter_mut().for_each(&mut *f);
                for op in p.tasks.iter_mut().flat_map(|t| &mut t.ops) {
                    match &mut op.kind {
                        OpKind::Pick {
                            approach,
                            depart,
                            speed,
                            ..
                        } => [approach, depart, speed]
                            .into_iter()
                            .flatten()
                            .for_each(&mut *f),
                        OpKind::Move {
                            via,
                            to,
                            blend,
                            speed,
                            ..
                        } => {
                            via.iter_mut().for_each(|p| point3(p, f));
                            pose(to, f);
                            [blend, speed].into_iter().flatten().for_each(&mut *f);
                        }
                        OpKind::Rotate { angle, speed, .. } => {
                            f(angle);
                            speed.iter_mut().for_each(&mut *f);
                        }
                        OpKind::Place {
                            at,
                            along,
                            from,
                            depart,
                            speed,
                            ..
                        } => {
                            pose(at, f);
                            if let Some(JointAxis::Vector(p)) = along.as_mut().map(|d| &mut d.dir) {
                                point3(p, f);
                            }
                            [from, depart, speed]
                                .into_iter()
                                .flatten()
                                .for_each(&mut *f);
                        }
                    }
                }
            }
        }
    }
}

/// How a pose is used: a `move`'s target without a yaw keeps the held part's
/// turn, which no frame changes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Use {
    MoveTarget,
    Other,
}

/// Call `f` on every insertion direction of the file, in source order.
pub(super) fn directions(file: &mut File, f: &mut dyn FnMut(&mut Direction)) {
    for item in &mut file.items {
        let Item::Program(p) = item else { continue };
        for op in p.tasks.iter_mut().flat_map(|t| &mut t.ops) {
            if let OpKind::Place {
                along: Some(along), ..
            } = &mut op.kind
            {
                f(along);
            }
        }
    }
}

/// Call `f` on every pose of the file, in source order.
pub(super) fn poses(file: &mut File, f: &mut dyn FnMut(&mut Pose, Use)) {
    for item in &mut file.items {
        match item {
            Item::Frame(frame) => f(&mut frame.pose, Use::Other),
            Item::Workcell(w) => {
                for m in &mut w.members {
                    match &mut m.kind {
                        MemberKind::Stock { pose, .. } => f(pose, Use::Other),
                        MemberKind::Robot(Robot {
                            base: Some(base), ..
                        }) => f(base, Use::Other),
                        _ => {}
                    }
                }
            }
            Item::Program(p) => {
                for op in p.tasks.iter_mut().flat_map(|t| &mut t.ops) {
                    match &mut op.kind {
                        OpKind::Move { to, .. } => f(to, Use::MoveTarget),
                        OpKind::Place { at, .. } => f(at, Use::Other),
                        OpKind::Pick { .. } | OpKind::Rotate { .. } => {}
                    }
                }
            }
            Item::Include(_) | Item::Const(_) | Item::Solid(_) | Item::Part(_) => {}
        }
    }
}

fn csg(c: &mut Csg, f: &mut dyn FnMut(&mut Quantity)) {
    match &mut c.kind {
        CsgKind::Primitive(p) => match &mut p.kind {
            PrimitiveKind::Box { size } => size.iter_mut().for_each(&mut *f),
            PrimitiveKind::Cylinder { radius, height } => {
                f(radius);
                f(height);
            }
            PrimitiveKind::Prism { polygon, height } => {
                for point in &mut polygon.points {
                    point.coords.iter_mut().for_each(&mut *f);
                }
                f(height);
            }
        },
        CsgKind::Ref(_) | CsgKind::Mesh(_) => {}
        CsgKind::Boolean { lhs, rhs, .. } => {
            csg(lhs, f);
            csg(rhs, f);
        }
        CsgKind::Transformed { solid, transform } => {
            csg(solid, f);
            match &mut transform.kind {
                TransformKind::Translate(p) => point3(p, f),
                TransformKind::Rotate { angle, .. } => f(angle),
            }
        }
        CsgKind::Pattern(p) => {
            csg(&mut p.solid, f);
            f(&mut p.count);
            match &mut p.kind {
                PatternKind::Linear { step } => point3(step, f),
                PatternKind::Polar { radius } => f(radius),
            }
        }
    }
}

/// Call `f` on every CSG expression of the file: solids', parts', tables'.
pub(super) fn csgs(file: &mut File, f: &mut dyn FnMut(&mut Csg)) {
    for item in &mut file.items {
        match item {
            Item::Solid(SolidDecl { body, .. }) | Item::Part(PartDecl { body, .. }) => f(body),
            Item::Workcell(w) => {
                for m in &mut w.members {
                    if let MemberKind::Table { body, .. } = &mut m.kind {
                        f(body);
                    }
                }
            }
            _ => {}
        }
    }
}

fn member(m: &mut MemberKind, f: &mut dyn FnMut(&mut Quantity)) {
    match m {
        MemberKind::Table { body, .. } => csg(body, f),
        MemberKind::Robot(robot) => {
            if let Some(base) = &mut robot.base {
                pose(base, f);
            }
            for rm in &mut robot.members {
                match &mut rm.kind {
                    RobotMemberKind::Param { value, .. } | RobotMemberKind::Limit { value, .. } => {
                        f(value)
                    }
                    RobotMemberKind::Joint(j) => joint(j, f),
                    RobotMemberKind::Tool { at, rpy } => {
                        point3(at, f);
                        if let Some(rpy) = rpy {
                            point3(rpy, f);
                        }
                    }
                    RobotMemberKind::Tip(_) | RobotMemberKind::Config(_) => {}
                }
            }
        }
        MemberKind::Gripper { props, .. } => {
            for prop in props {
                match prop {
                    GripperProp::Opening(r) => range(r, f),
                    GripperProp::Actuation(q) | GripperProp::Reach(q) => f(q),
                    GripperProp::Body(p) | GripperProp::Fingers(p) => point3(p, f),
                }
            }
        }
        MemberKind::Stock { pose: p, .. } => pose(p, f),
        MemberKind::Home { values } => values.iter_mut().for_each(|v| f(&mut v.value)),
        MemberKind::Clearance { value } => f(value),
    }
}

fn joint(j: &mut Joint, f: &mut dyn FnMut(&mut Quantity)) {
    if let Some(JointAxis::Vector(p)) = &mut j.axis {
        point3(p, f);
    }
    for p in j.offset.iter_mut().chain(&mut j.rpy) {
        point3(p, f);
    }
    for prop in &mut j.props {
        match prop {
            JointProp::Range(r) => range(r, f),
            JointProp::Param { value, .. } | JointProp::Limit { value, .. } => f(value),
        }
    }
}

fn pose(p: &mut Pose, f: &mut dyn FnMut(&mut Quantity)) {
    point3(&mut p.position, f);
    if let Some(yaw) = &mut p.yaw {
        f(yaw);
    }
}

fn point3(p: &mut Point3, f: &mut dyn FnMut(&mut Quantity)) {
    p.coords.iter_mut().for_each(f);
}

fn range(r: &mut Range, f: &mut dyn FnMut(&mut Quantity)) {
    f(&mut r.lo);
    f(&mut r.hi);
}
