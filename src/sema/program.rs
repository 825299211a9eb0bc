//! The task rules: what the gripper holds, op by op, and what is placed on what.

use super::error::SemaError;
use super::model::{Axis, Op, OpKind, PartId, Placement, Pose, Robot, RobotKind, Support, Task};
use super::params;
use super::units::{Kind, Units};
use super::workcell::{point, pose};
use crate::base::{self, Dim, JointKind};
use crate::suggest;
use crate::syntax::Span;
use crate::syntax::ast;
use std::collections::HashMap;
use std::f64::consts::{PI, TAU};

/// The declared parts, by name: their index in the file and their span.
pub struct PartNames<'a> {
    pub index: HashMap<&'a str, usize>,
    pub names: Vec<&'a str>,
    pub spans: Vec<Span>,
}

/// What the program checks need to know of the workcell.
pub struct Context<'a> {
    pub units: &'a Units,
    pub parts: &'a PartNames<'a>,
    pub table: Option<&'a str>,
    /// `None` when the file has no workcell (reported already).
    pub stocks: Option<&'a HashMap<&'a str, Pose>>,
    pub robot: Option<&'a Robot>,
}

/// The checked tasks, and the parts (by declaration index) in the taught order.
pub struct Checked {
    pub order: Vec<usize>,
    pub tasks: Vec<Task>,
    /// The header's `blend` radius, m (0 when none).
    pub blend: f64,
}

#[derive(Clone, Copy)]
enum State {
    Waiting,
    Held { picked: Span },
    Placed { placed: Span },
}

/// A rotation matrix, rows first.
type Rotation = [[f64; 3]; 3];

/// The part in the gripper and how it is turned in the world.
struct Held {
    part: usize,
    picked: Span,
    orientation: Rotation,
}

/// The rotation by `angle` about a world axis.
fn about(dim: Dim, angle: f64) -> Rotation {
    let (s, c) = angle.sin_cos();
    match dim {
        Dim::X => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        Dim::Y => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        Dim::Z => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    }
}

fn compose(a: &Rotation, b: &Rotation) -> Rotation {
    let mut out = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    out
}

/// The turn about z of an upright orientation.
fn yaw_of(r: &Rotation) -> f64 {
    r[1][0].atan2(r[0][0])
}

/// The angle between the part's up axis and the world's.
fn tilt_of(r: &Rotation) -> f64 {
    r[2][2].clamp(-1.0, 1.0).acos()
}

pub fn check(program: &ast::Program, cx: &Context<'_>, errors: &mut Vec<SemaError>) -> Checked {
    let n = cx.parts.names.len();
    let mut walk = Walk {
        cx,
        state: vec![State::Waiting; n],
        order: Vec::new(),
        no_stock_reported: vec![false; n],
        troubled: vec![false; n],
    };
    let mut tasks = Vec::new();
    let mut labels: HashMap<&str, Span> = HashMap::new();
    for task in &program.tasks {
        if let Some(&first) = labels.get(task.label.name.as_str()) {
            errors.push(SemaError::Duplicate {
                kind: "task",
                name: task.label.name.clone(),
                span: task.label.span,
                first,
            });
        }
        labels.insert(&task.label.name, task.label.span);
        if task.ops.is_empty() {
            errors.push(SemaError::EmptyTask {
                task: task.label.name.clone(),
                span: task.span,
            });
            continue;
        }
        tasks.extend(walk.task(task, errors));
    }
    for (part, s) in walk.state.iter().enumerate() {
        if !matches!(s, State::Placed { .. }) && !walk.troubled[part] {
            errors.push(SemaError::NeverPlaced {
                part: cx.parts.names[part].to_string(),
                span: cx.parts.spans[part],
                help: format!(
                    "add a task that picks and places it: `T {{ pick {0} place {0} on … at (x, y, z) }}`, or remove the part",
                    cx.parts.names[part]
                ),
            });
        }
    }
    let blend = program
        .blend
        .as_ref()
        .map_or(0.0, |b| params::blend(cx.units, b, errors));
    Checked {
        order: walk.order,
        tasks,
        blend,
    }
}

/// The walk over the program's operations: where each part is.
struct Walk<'c, 'a> {
    cx: &'c Context<'a>,
    state: Vec<State>,
    /// The parts placed so far, in order.
    order: Vec<usize>,
    no_stock_reported: Vec<bool>,
    /// Parts an error was reported for: "never placed" would only repeat it.
    troubled: Vec<bool>,
}

/// Where a task is: what the gripper holds, what the task has placed.
struct InTask<'t> {
    task: &'t ast::Task,
    /// After a name that does not resolve, what the gripper holds is a guess:
    /// gripper-state errors in the rest of the task would be cascades.
    poisoned: bool,
    held: Option<Held>,
    /// The part this task places (its place in the taught order) and how.
    placed_here: Option<(PartId, Placement)>,
}

impl Walk<'_, '_> {
    /// Check a task's operations; the task, when it places a part.
    fn task(&mut self, task: &ast::Task, errors: &mut Vec<SemaError>) -> Option<Task> {
        let mut t = InTask {
            task,
            poisoned: false,
            held: None,
            placed_here: None,
        };
        let mut ops = Vec::new();
        for op in &task.ops {
            let Some(part) = resolve_part(op.kind.part(), self.cx, errors) else {
                t.poisoned = true;
                continue;
            };
            let op_errors = errors.len();
            let kind = self.op(op, part, &mut t, errors);
            if errors.len() > op_errors || t.poisoned {
                self.troubled[part] = true;
            }
            let speed = op.kind.speed().map_or(1.0, |s| params::speed(s, errors));
            ops.push(Op {
                kind,
                speed,
                span: op.span,
            });
        }
        if let Some(h) = t.held.filter(|_| !t.poisoned) {
            errors.push(SemaError::TaskEndsHolding {
                task: task.label.name.clone(),
                part: self.cx.parts.names[h.part].to_string(),
                span: task.span,
                picked: h.picked,
            });
            // Reported once: later tasks start with an empty gripper.
            self.state[h.part] = State::Waiting;
            self.troubled[h.part] = true;
        }
        // A task that places nothing has reported why: it ends holding the
        // part, or it never held one.
        let (part, placement) = t.placed_here?;
        Some(Task {
            label: task.label.name.clone(),
            description: task.description.as_ref().map(|d| d.value.clone()),
            part,
            placement,
            ops,
            span: task.span,
        })
    }

    /// Check one operation on `part`; the operation in SI units.
    fn op(
        &mut self,
        op: &ast::Operation,
        part: usize,
        t: &mut InTask<'_>,
        errors: &mut Vec<SemaError>,
    ) -> OpKind {
        let cx = self.cx;
        let name = cx.parts.names[part];
        match &op.kind {
            ast::OpKind::Pick {
                approach, depart, ..
            } => {
                self.pick(part, op.span, t, errors);
                let distance = |q: &Option<_>, what, errors: &mut Vec<_>| {
                    q.as_ref()
                        .map(|q| params::distance(cx.units, q, what, errors))
                };
                OpKind::Pick {
                    approach: distance(approach, "an approach distance", errors),
                    depart: distance(depart, "a depart distance", errors),
                }
            }
            ast::OpKind::Move {
                via,
                to,
                linear,
                blend,
                ..
            } => {
                let holding = t.held.as_ref().filter(|h| h.part == part);
                let mut to_si = pose(cx.units, to, errors);
                // A move keeps the part's turn: a target without a yaw has the held one.
                if to.yaw.is_none()
                    && let Some(h) = holding
                {
                    to_si.yaw = yaw_of(&h.orientation);
                }
                match holding {
                    // A move keeps the part's turn; a yaw written on it must agree.
                    Some(h) if to.yaw.is_some() => {
                        check_yaw(name, "moved", h, to, to_si.yaw, errors)
                    }
                    Some(_) => {}
                    None if t.poisoned => {}
                    None => not_held(
                        name,
                        "moved",
                        op.span,
                        self.state[part],
                        &t.held,
                        cx,
                        errors,
                    ),
                }
                OpKind::Move {
                    via: via.iter().map(|p| point(cx.units, p, errors)).collect(),
                    to: to_si,
                    linear: *linear,
                    blend: blend.as_ref().map(|b| params::blend(cx.units, b, errors)),
                }
            }
            ast::OpKind::Rotate { angle, axis, .. } => {
                let angle_si = cx.units.si(angle, Kind::ANGLE, errors);
                let axis = Axis {
                    dim: axis.dim,
                    negative: axis.negative,
                };
                if let Some(robot) = cx.robot
                    && !can_rotate(robot, axis.dim)
                {
                    errors.push(cannot_rotate(robot, axis, op.span));
                }
                match t.held.as_mut().filter(|h| h.part == part) {
                    Some(h) if angle_si.is_finite() => {
                        let signed = if axis.negative { -angle_si } else { angle_si };
                        h.orientation = compose(&about(axis.dim, signed), &h.orientation);
                    }
                    Some(_) => {}
                    None if t.poisoned => {}
                    None => not_held(
                        name,
                        "rotated",
                        op.span,
                        self.state[part],
                        &t.held,
                        cx,
                        errors,
                    ),
                }
                OpKind::Rotate {
                    angle: angle_si,
                    axis,
                }
            }
            ast::OpKind::Place {
                supports,
                at,
                along,
                from,
                compliance,
                depart,
                ..
            } => {
                let placement = Placement {
                    at: pose(cx.units, at, errors),
                    supports: check_supports(part, supports, &self.state, &self.order, cx, errors),
                    along: along
                        .as_ref()
                        .map_or(Axis::NEG_Z, |d| params::axis(d, errors)),
                    compliance: *compliance,
                    from: from
                        .as_ref()
                        .map(|q| params::distance(cx.units, q, "an insertion distance", errors)),
                    depart: depart
                        .as_ref()
                        .map(|q| params::distance(cx.units, q, "a depart distance", errors)),
                    span: op.span,
                };
                self.place(part, at, placement, t, errors);
                OpKind::Place
            }
        }
    }

    /// `pick`: the part must wait in its stock and the gripper be empty.
    fn pick(&mut self, part: usize, span: Span, t: &mut InTask<'_>, errors: &mut Vec<SemaError>) {
        let cx = self.cx;
        let name = cx.parts.names[part];
        match (self.state[part], &t.held) {
            (State::Placed { placed }, _) => errors.push(SemaError::AfterPlaced {
                part: name.to_string(),
                verb: "picked",
                span,
                placed,
            }),
            (State::Held { picked }, _) => errors.push(SemaError::PickedTwice {
                part: name.to_string(),
                span,
                first: picked,
                earlier: "already picked here",
                help: "the part is in the gripper already; remove this `pick`".into(),
            }),
            (State::Waiting, Some(other)) => errors.push(SemaError::PickWhileHolding {
                part: name.to_string(),
                held: cx.parts.names[other.part].to_string(),
                span,
                held_at: other.picked,
            }),
            (State::Waiting, None) => {
                let stock = cx.stocks.and_then(|stocks| stocks.get(name));
                if cx.stocks.is_some() && stock.is_none() && !self.no_stock_reported[part] {
                    self.no_stock_reported[part] = true;
                    errors.push(SemaError::NoStock {
                        part: name.to_string(),
                        span,
                        help: format!(
                            "say where it waits, in the workcell: `stock {name} at (x, y, z)`"
                        ),
                    });
                }
                self.state[part] = State::Held { picked: span };
                t.held = Some(Held {
                    part,
                    picked: span,
                    orientation: about(Dim::Z, stock.map_or(0.0, |s| s.yaw)),
                });
            }
        }
    }

    /// `place`: the part must be held, upright, at its held turn, and be the
    /// task's only placement.
    fn place(
        &mut self,
        part: usize,
        at: &ast::Pose,
        placement: Placement,
        t: &mut InTask<'_>,
        errors: &mut Vec<SemaError>,
    ) {
        let span = placement.span;
        let name = self.cx.parts.names[part];
        match (self.state[part], t.held.as_ref().filter(|h| h.part == part)) {
            (State::Placed { placed }, _) => errors.push(SemaError::PlacedTwice {
                part: name.to_string(),
                span,
                first: placed,
            }),
            // The task's pick did not resolve: the part is taken as placed,
            // so that the tasks building on it do not each report it missing.
            (_, None) if t.poisoned => self.state[part] = State::Placed { placed: span },
            (_, None) => not_held(
                name,
                "placed",
                span,
                self.state[part],
                &t.held,
                self.cx,
                errors,
            ),
            (_, Some(h)) => {
                check_upright(name, h, at, errors);
                check_yaw(name, "placed", h, at, placement.at.yaw, errors);
                if let Some((_, first)) = &t.placed_here {
                    errors.push(SemaError::TaskPlacesTwo {
                        task: t.task.label.name.clone(),
                        span,
                        first: first.span,
                    });
                } else {
                    t.placed_here = Some((PartId(self.order.len()), placement));
                }
                self.state[part] = State::Placed { placed: span };
                self.order.push(part);
                t.held = None;
            }
        }
    }
}

fn resolve_part(
    ident: &ast::Ident,
    cx: &Context<'_>,
    errors: &mut Vec<SemaError>,
) -> Option<usize> {
    if let Some(&i) = cx.parts.index.get(ident.name.as_str()) {
        return Some(i);
    }
    if cx.table == Some(ident.name.as_str()) {
        errors.push(SemaError::WrongKind {
            name: ident.name.clone(),
            found: "table",
            expected: "part",
            span: ident.span,
            help: "the table is the fixed workstation; the robot picks and places parts".into(),
        });
        return None;
    }
    let help = match suggest::closest(&ident.name, cx.parts.names.iter().copied()) {
        Some(s) => format!("did you mean `{s}`?"),
        None => format!("declare it: `part {} = box(…)`", ident.name),
    };
    errors.push(SemaError::Undefined {
        kind: "part",
        name: ident.name.clone(),
        span: ident.span,
        help,
    });
    None
}

fn not_held(
    name: &str,
    verb: &'static str,
    span: Span,
    state: State,
    held: &Option<Held>,
    cx: &Context<'_>,
    errors: &mut Vec<SemaError>,
) {
    if let State::Placed { placed } = state {
        errors.push(SemaError::AfterPlaced {
            part: name.to_string(),
            verb,
            span,
            placed,
        });
        return;
    }
    let help = match held {
        Some(other) => format!(
            "the gripper holds `{}`; place it, then `pick {name}`",
            cx.parts.names[other.part]
        ),
        None => format!("pick it first: `pick {name}`"),
    };
    errors.push(SemaError::NotHeld {
        part: name.to_string(),
        verb,
        span,
        help,
    });
}

/// The supports of a place, as taught indices (`order` lists the parts placed
/// so far, by declaration index).
fn check_supports(
    part: usize,
    supports: &[ast::Ident],
    state: &[State],
    order: &[usize],
    cx: &Context<'_>,
    errors: &mut Vec<SemaError>,
) -> Vec<Support> {
    let mut out: Vec<Support> = Vec::new();
    for s in supports {
        let support = if cx.table == Some(s.name.as_str()) {
            Support::Table
        } else if let Some(&i) = cx.parts.index.get(s.name.as_str()) {
            if i == part {
                errors.push(SemaError::PlacedOnItself {
                    part: s.name.clone(),
                    span: s.span,
                });
                continue;
            }
            let Some(taught) = order.iter().position(|&p| p == i) else {
                if !matches!(state[i], State::Placed { .. }) {
                    errors.push(SemaError::SupportNotPlaced {
                        part: cx.parts.names[part].to_string(),
                        support: s.name.clone(),
                        span: s.span,
                        help: format!(
                            "place `{}` in an earlier task, or name what `{}` really rests on",
                            s.name, cx.parts.names[part]
                        ),
                    });
                }
                continue;
            };
            Support::Part(PartId(taught))
        } else if cx.table.is_none() {
            // No table (or no workcell), reported already: the name is likely it.
            continue;
        } else {
            let candidates = cx.parts.names.iter().copied().chain(cx.table);
            let help = match suggest::closest(&s.name, candidates) {
                Some(c) => format!("did you mean `{c}`?"),
                None => "a part rests on the table or on parts already placed".to_string(),
            };
            errors.push(SemaError::Undefined {
                kind: "part or table",
                name: s.name.clone(),
                span: s.span,
                help,
            });
            continue;
        };
        if out.contains(&support) {
            errors.push(SemaError::RepeatedSupport {
                support: s.name.clone(),
                span: s.span,
            });
            continue;
        }
        out.push(support);
    }
    out
}

/// A part is inserted upright.
fn check_upright(name: &str, held: &Held, at: &ast::Pose, errors: &mut Vec<SemaError>) {
    let tilt = tilt_of(&held.orientation);
    if tilt > 1e-9 {
        errors.push(SemaError::PlacedTilted {
            part: name.to_string(),
            angle: degrees(tilt),
            span: at.span,
        });
    }
}

/// A pose's yaw must be the turn the part is held at.
fn check_yaw(
    name: &str,
    verb: &'static str,
    held: &Held,
    at: &ast::Pose,
    yaw: f64,
    errors: &mut Vec<SemaError>,
) {
    if !yaw.is_finite() || tilt_of(&held.orientation) > 1e-9 {
        return;
    }
    let held_yaw = yaw_of(&held.orientation);
    let difference = wrap(yaw - held_yaw);
    if !is_whole_turn(difference) {
        errors.push(SemaError::YawMismatch {
            part: name.to_string(),
            verb,
            placed: degrees(yaw),
            held: degrees(held_yaw),
            span: at.yaw.as_ref().map_or(at.span, |y| y.span),
            help: format!(
                "turn it first with `rotate {name} by {} about z`, or write `yaw {}`",
                degrees(difference),
                degrees(held_yaw)
            ),
        });
    }
}

/// An angle in (−π, π].
fn wrap(angle: f64) -> f64 {
    let a = angle.rem_euclid(TAU);
    if a > PI { a - TAU } else { a }
}

fn is_whole_turn(angle: f64) -> bool {
    wrap(angle).abs() < 1e-9
}

fn degrees(angle: f64) -> String {
    base::deg(angle, 6)
}

/// Whether the robot has a joint that turns the held part about `dim`.
fn can_rotate(robot: &Robot, dim: Dim) -> bool {
    match robot.kind {
        // θ1 turns the whole arm; only the wrist roll turns the part in the gripper.
        RobotKind::Cylindrical { .. } => dim == Dim::Z && robot.joints.len() == 4,
        // Six joints turn the tool every way; fewer, only about the axes of
        // their revolute joints (as they stand at zero).
        _ if robot.chain.links.len() >= 6 => true,
        _ => {
            let zeros = vec![0.0; robot.chain.links.len()];
            let frames = robot.chain.frames(&zeros);
            robot.chain.links.iter().zip(&frames).any(|(link, frame)| {
                let axis = frame.rotation * link.axis.into_inner();
                link.kind == JointKind::Revolute && axis[dim.index()].abs() > 1.0 - 1e-9
            })
        }
    }
}

fn cannot_rotate(robot: &Robot, axis: Axis, span: Span) -> SemaError {
    let help = match (robot.kind, axis.dim) {
        (RobotKind::Cylindrical { .. }, Dim::Z) => {
            "add a wrist roll as the fourth joint: `joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2`".to_string()
        }
        (RobotKind::Cylindrical { .. }, _) => {
            "a cylindrical robot can only turn a part about z, with a wrist roll".to_string()
        }
        (_, dim) => format!(
            "add a revolute joint about {} to the robot, or turn the part in its stock pose instead",
            dim.name()
        ),
    };
    SemaError::CannotRotate {
        robot: robot.name.clone(),
        axis: axis.dim.name().to_string(),
        span,
        help,
    }
}
