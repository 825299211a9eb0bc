//! ERATO → Cartesian waypoints → joint segments (thesis §4.4).
//!
//! - `pick`: above the stock pose at the clearance height, descend, grasp, lift;
//! - `move`: through the taught via points (joint-interpolated; the last leg a
//!   straight line with `linear`);
//! - `rotate`: the wrist turns the part in place;
//! - `place`: above the goal (or beside it, for side insertion), descend —
//!   the last 10 mm slowly `with compliance` —, release, retreat.
//!
//! The clearance height is computed from the solids present at that moment
//! (the table, the parts still in stock, the parts placed so far), so that a
//! re-ordered program stays clear; every motion of a carried part is checked
//! against them.

use super::error::KinError;
use super::profile::{Limits, Profile, min_time};
use super::{Motion, Segment, Trajectory, joint_limits, joint_motion};
use crate::base::{self, Dim};
use crate::geom::query::{Pieces, first_contact_pieces};
use crate::geom::{Scene, Stack, build};
use crate::kin::{self, IkError, ToolPose};
use crate::sema::model::{JointKind, Model, OpKind, Pose, RobotKind};
use crate::syntax::Span;

/// How far above the highest solid present the carried part (or the empty
/// gripper) travels, m.
pub const CLEARANCE: f64 = 0.02;
/// How far from the goal a side insertion starts, m.
pub const SIDE_APPROACH: f64 = 0.05;
/// The last stretch of a compliant insertion, m.
pub const COMPLIANT_STRETCH: f64 = 0.01;
/// The speed of a compliant insertion, as a fraction of the joint limits.
pub const COMPLIANT_SCALE: f64 = 0.25;
/// Poses closer than this to the cylindrical robot's axis (a2, m) are warned of.
pub const SINGULAR_REACH: f64 = 0.02;

/// The compiled program, and the warnings met on the way.
pub struct Compiled {
    pub trajectory: Trajectory,
    pub warnings: Vec<KinError>,
}

pub fn distance(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// Where the gripper holds a part, in the part's frame: the middle of its
/// footprint's box, at its top.
#[derive(Clone, Copy, Debug)]
struct Grasp {
    point: [f64; 3],
    /// How far the part hangs below the grasp point.
    hang: f64,
    /// The narrower side of its footprint's box.
    width: f64,
}

/// Where the gripper holds a part of this solid, in the part's frame: the
/// middle of its footprint's box, at its top.
pub fn grasp_point(local: &Stack) -> [f64; 3] {
    local.bounds().map_or([0.0; 3], |b| {
        [
            0.5 * (b.min[0] + b.max[0]),
            0.5 * (b.min[1] + b.max[1]),
            b.max[2],
        ]
    })
}

/// The pose of a part held at its grasp point `grasp` (part frame) by the tool at `tool`.
pub fn held_pose(grasp: [f64; 3], tool: &ToolPose) -> Pose {
    let (s, c) = tool.yaw.sin_cos();
    Pose {
        position: [
            tool.position[0] - (c * grasp[0] - s * grasp[1]),
            tool.position[1] - (s * grasp[0] + c * grasp[1]),
            tool.position[2] - grasp[2],
        ],
        yaw: tool.yaw,
    }
}

/// The longest cycle compiled, seconds (24 h).
pub const MAX_CYCLE: f64 = 86_400.0;

/// Lower a checked program whose scene is built.
pub fn lower(model: &Model, scene: &Scene) -> Result<Compiled, Vec<KinError>> {
    let local: Vec<Stack> = model
        .parts
        .iter()
        .map(|p| build::stack(&p.solid).unwrap_or_default())
        .collect();
    let grasps: Vec<Grasp> = local
        .iter()
        .map(|s| {
            let b = s.bounds().unwrap_or(crate::geom::stack::Aabb {
                min: [0.0; 3],
                max: [0.0; 3],
            });
            Grasp {
                point: grasp_point(s),
                hang: b.max[2] - b.min[2],
                width: (b.max[0] - b.min[0]).min(b.max[1] - b.min[1]),
            }
        })
        .collect();
    let present: Vec<Option<Stack>> = model
        .parts
        .iter()
        .zip(&local)
        .map(|(p, s)| Some(build::placed(s, &p.stock)))
        .collect();
    let pieces: Vec<Pieces> = local.iter().map(Pieces::new).collect();
    let mut l = Lowerer {
        model,
        scene,
        pieces: &pieces,
        grasps: &grasps,
        present,
        limits: joint_limits(&model.robot, 1.0),
        q: model.robot.home.clone(),
        closed: false,
        carried: None,
        segments: Vec::new(),
        errors: Vec::new(),
        warnings: Vec::new(),
        task: String::new(),
        obstacles: None,
        warned_at: None,
        elapsed: 0.0,
    };
    for task in &model.program.tasks {
        l.task = task.label.clone();
        let part = task.part.0;
        for op in &task.ops {
            // One diagnostic: after a failed step, the rest would be guesswork.
            if l.operation(part, &op.kind, op.span).is_none() || l.too_long(op.span).is_none() {
                break;
            }
        }
        if !l.errors.is_empty() {
            break;
        }
    }
    if l.errors.is_empty() {
        l.task = "home".into();
        let home = model.robot.home.clone();
        l.joint_to(home, "return home".into());
        l.too_long(model.program.span);
    }
    if !l.errors.is_empty() {
        return Err(l.errors);
    }
    Ok(Compiled {
        trajectory: Trajectory {
            robot: model.robot.clone(),
            segments: l.segments,
        },
        warnings: l.warnings,
    })
}

struct Lowerer<'a> {
    model: &'a Model,
    scene: &'a Scene,
    /// Each part in its own frame, cut into convex pieces for motion checks.
    pieces: &'a [Pieces],
    grasps: &'a [Grasp],
    /// Each part where it is now: in stock, or placed; `None` while carried.
    present: Vec<Option<Stack>>,
    limits: Vec<Limits>,
    q: Vec<f64>,
    closed: bool,
    /// The part in the gripper and its yaw.
    carried: Option<(usize, f64)>,
    segments: Vec<Segment>,
    errors: Vec<KinError>,
    warnings: Vec<KinError>,
    task: String,
    /// The pieces of what is present, cut once until a part leaves or arrives.
    obstacles: Option<Vec<(String, Pieces)>>,
    /// The operation last warned of being near a singularity.
    warned_at: Option<u32>,
    /// The duration of the segments so far, seconds.
    elapsed: f64,
}

impl Lowerer<'_> {
    fn name(&self, part: usize) -> &str {
        &self.model.parts[part].name
    }

    /// The tool pose that holds `part` at `pose`.
    fn tool_for(&self, part: usize, pose: &Pose) -> ToolPose {
        let g = self.grasps[part].point;
        let (s, c) = pose.yaw.sin_cos();
        ToolPose {
            position: [
                pose.position[0] + c * g[0] - s * g[1],
                pose.position[1] + s * g[0] + c * g[1],
                pose.position[2] + g[2],
            ],
            yaw: pose.yaw,
        }
    }

    /// The part's pose when the tool is at `tool`.
    fn part_at(&self, part: usize, tool: &ToolPose) -> Pose {
        held_pose(self.grasps[part].point, tool)
    }

    /// The height the tool travels at: above everything present, with the
    /// carried part's full height below it.
    fn travel_height(&self) -> f64 {
        let top = self
            .present
            .iter()
            .flatten()
            .chain(std::iter::once(&self.scene.table))
            .filter_map(|s| s.bounds())
            .map(|b| b.max[2])
            .fold(f64::NEG_INFINITY, f64::max);
        let hang = self.carried.map_or(0.0, |(p, _)| self.grasps[p].hang);
        top + hang + CLEARANCE
    }

    fn tool_now(&self) -> ToolPose {
        kin::tool_pose(&self.model.robot, &self.q)
    }

    /// Lower one operation; `None` once a step has failed (reported).
    fn operation(&mut self, part: usize, op: &OpKind, span: Span) -> Option<()> {
        let name = self.name(part).to_string();
        match op {
            OpKind::Pick => {
                let stock = self.model.parts[part].stock;
                let opening = self.model.gripper.opening.1;
                if self.grasps[part].width > opening + 1e-12 {
                    self.errors.push(KinError::TooWide {
                        part: name,
                        width: mm(self.grasps[part].width),
                        opening: mm(opening),
                        span,
                    });
                    return None;
                }
                let grasp = self.tool_for(part, &stock);
                let step = |s: &str| format!("pick {name}: {s}");
                let high = self.travel_height().max(grasp.position[2]);
                self.joint_to_pose(lifted(grasp, high), step("approach"), span)?;
                self.linear_to(grasp, step("descend"), span, 1.0)?;
                self.closed = true;
                self.dwell(self.model.gripper.actuation, step("grasp"));
                self.present[part] = None;
                self.obstacles = None;
                self.carried = Some((part, stock.yaw));
                let high = self.travel_height().max(grasp.position[2]);
                self.linear_to(lifted(grasp, high), step("lift"), span, 1.0)?;
            }
            OpKind::Move { via, to, linear } => {
                let yaw = self.carried.map_or(to.yaw, |(_, y)| y);
                let step = format!("move {name}");
                for p in via {
                    let tool = self.tool_for(part, &Pose { position: *p, yaw });
                    self.joint_to_pose(tool, format!("{step}: via"), span)?;
                }
                let tool = self.tool_for(part, to);
                if *linear {
                    self.linear_to(tool, step, span, 1.0)?;
                } else {
                    self.joint_to_pose(tool, step, span)?;
                }
            }
            OpKind::Rotate { angle, axis } => {
                if axis.dim != Dim::Z {
                    self.errors.push(KinError::Tilt {
                        part: name,
                        axis: axis.to_string(),
                        span,
                    });
                    return None;
                }
                let now = self.tool_now();
                let turn = if axis.negative { -angle } else { *angle };
                let yaw = now.yaw + turn;
                if let Some((p, y)) = &mut self.carried
                    && *p == part
                {
                    *y += turn;
                }
                self.joint_to_pose(ToolPose { yaw, ..now }, format!("rotate {name}"), span)?;
            }
            OpKind::Place {
                at,
                along,
                compliance,
                ..
            } => {
                if along.dim == Dim::Z && !along.negative {
                    self.errors.push(KinError::FromBelow { part: name, span });
                    return None;
                }
                let goal = self.tool_for(part, at);
                let step = |s: &str| format!("place {name}: {s}");
                let scale = if *compliance { COMPLIANT_SCALE } else { 1.0 };
                let back = along.vector().map(|v| -v);
                let start = if along.dim == Dim::Z {
                    goal
                } else {
                    ToolPose {
                        position: [0, 1, 2].map(|k| goal.position[k] + back[k] * SIDE_APPROACH),
                        ..goal
                    }
                };
                let high = self.travel_height().max(start.position[2]);
                self.joint_to_pose(lifted(start, high), step("approach"), span)?;
                if along.dim == Dim::Z {
                    if *compliance {
                        let stretch = lifted(goal, goal.position[2] + COMPLIANT_STRETCH);
                        self.linear_to(stretch, step("descend"), span, 1.0)?;
                    }
                    self.linear_to(goal, step("insert"), span, scale)?;
                } else {
                    self.linear_to(start, step("descend"), span, 1.0)?;
                    self.linear_to(goal, step("insert"), span, scale)?;
                }
                self.closed = false;
                self.dwell(self.model.gripper.actuation, step("release"));
                self.carried = None;
                self.present[part] = Some(self.scene.parts[part].clone());
                self.obstacles = None;
                if along.dim != Dim::Z {
                    self.linear_to(start, step("withdraw"), span, 1.0)?;
                }
                let now = self.tool_now();
                let high = self.travel_height().max(now.position[2]);
                self.linear_to(lifted(now, high), step("retreat"), span, 1.0)?;
            }
        }
        Some(())
    }

    /// Joint values for a tool pose, near the current ones, or a diagnostic.
    fn solve(&mut self, target: &ToolPose, step: &str, span: Span) -> Option<Vec<f64>> {
        let near = self.q.clone();
        self.solve_near(target, &near, step, span)
    }

    /// Joint values for a tool pose, the solution nearest `near`, or a diagnostic.
    fn solve_near(
        &mut self,
        target: &ToolPose,
        near: &[f64],
        step: &str,
        span: Span,
    ) -> Option<Vec<f64>> {
        let robot = &self.model.robot;
        match kin::inverse(robot, target, near) {
            Ok(q) => {
                // Warned once an operation (the samples of a line would repeat it).
                if let RobotKind::Cylindrical { .. } = robot.kind
                    && q[1].abs() < SINGULAR_REACH
                    && self.warned_at != Some(span.start)
                {
                    self.warned_at = Some(span.start);
                    self.warnings.push(KinError::NearSingularity {
                        step: step.to_string(),
                        joint: robot.joints[1].name.clone(),
                        value: format!("{} mm", mm(q[1])),
                        span,
                    });
                }
                Some(q)
            }
            Err(IkError::OutOfRange { joint, value }) => {
                let j = &robot.joints[joint];
                self.errors.push(KinError::OutOfRange {
                    step: step.to_string(),
                    joint: j.name.clone(),
                    value: joint_value(j.kind, value),
                    range: j.range_text(),
                    span,
                    help: format!(
                        "the pose at ({}) mm is outside what `{}` can reach; move it, or widen the joint's range if the robot allows",
                        target.position.map(mm).join(", "),
                        j.name
                    ),
                });
                None
            }
            Err(IkError::Unreachable { residual }) => {
                self.errors.push(KinError::Unreachable {
                    step: step.to_string(),
                    why: format!(
                        "the inverse kinematics does not converge (residual {residual:.3e})"
                    ),
                    span,
                });
                None
            }
            Err(IkError::NoRoll { needed, reached }) => {
                self.errors.push(KinError::NoWristRoll {
                    step: step.to_string(),
                    needed: deg(needed),
                    reached: deg(reached),
                    span,
                });
                None
            }
            Err(IkError::OnAxis) => {
                self.errors.push(KinError::Unreachable {
                    step: step.to_string(),
                    why: "the tool point is on the robot's axis, where the base angle is undefined"
                        .into(),
                    span,
                });
                None
            }
        }
    }

    fn joint_to_pose(&mut self, target: ToolPose, step: String, span: Span) -> Option<()> {
        let q = self.solve(&target, &step, span)?;
        self.joint_to(q, step);
        self.check_path(span)
    }

    fn joint_to(&mut self, q: Vec<f64>, step: String) {
        let (motion, duration) = joint_motion(&self.q, &q, &self.limits);
        self.push(motion, q, duration, step);
    }

    fn dwell(&mut self, duration: f64, step: String) {
        let q = self.q.clone();
        self.push(Motion::Dwell, q, duration, step);
    }

    /// A cycle over [`MAX_CYCLE`] is refused at the operation that passes it:
    /// the samples of a trajectory are bounded by its duration.
    fn too_long(&mut self, span: Span) -> Option<()> {
        if self.elapsed <= MAX_CYCLE {
            return Some(());
        }
        let step = self
            .segments
            .last()
            .map_or(String::new(), |s| s.step.clone());
        self.errors.push(KinError::CycleTooLong {
            step,
            limit: "24 h (86 400 s)",
            span,
            elapsed: format!("{:.0} s", self.elapsed),
        });
        None
    }

    fn push(&mut self, motion: Motion, to: Vec<f64>, duration: f64, step: String) {
        self.elapsed += duration;
        self.segments.push(Segment {
            motion,
            from: std::mem::replace(&mut self.q, to.clone()),
            to,
            duration,
            closed: self.closed,
            task: self.task.clone(),
            step,
        });
    }

    /// A straight line of the tool to `target`, as fast as the joints allow
    /// along it (their limits scaled by `scale`).
    fn linear_to(&mut self, target: ToolPose, step: String, span: Span, scale: f64) -> Option<()> {
        let from = self.tool_now();
        let length = distance(&from.position, &target.position);
        if length < 1e-12 {
            return Some(());
        }
        // Joint derivatives along the line, sampled every millimetre.
        let n = ((length / 1e-3).ceil() as usize).clamp(8, 2000);
        let mut qs: Vec<Vec<f64>> = Vec::with_capacity(n + 1);
        for i in 0..=n {
            let f = i as f64 / n as f64;
            let p =
                [0, 1, 2].map(|k| from.position[k] + f * (target.position[k] - from.position[k]));
            let pose = ToolPose {
                position: p,
                yaw: target.yaw,
            };
            let near = qs.last().cloned().unwrap_or_else(|| self.q.clone());
            qs.push(self.solve_near(&pose, &near, &step, span)?);
        }
        let du = length / n as f64;
        let limits = joint_limits(&self.model.robot, scale);
        let (mut dq, mut ddq) = (vec![0.0f64; limits.len()], vec![0.0f64; limits.len()]);
        for i in 0..n {
            for k in 0..limits.len() {
                dq[k] = dq[k].max(((qs[i + 1][k] - qs[i][k]) / du).abs());
                if i > 0 {
                    ddq[k] = ddq[k]
                        .max(((qs[i + 1][k] - 2.0 * qs[i][k] + qs[i - 1][k]) / (du * du)).abs());
                }
            }
        }
        let mut v = f64::INFINITY;
        let mut j = f64::INFINITY;
        for (k, l) in limits.iter().enumerate() {
            if dq[k] > 1e-12 {
                v = v.min(0.95 * l.v / dq[k]);
                if let Some(jm) = l.j {
                    j = j.min(0.9 * jm / dq[k]);
                }
            }
        }
        // Curvature eats into the acceleration budget: a_j ≥ |q''| v² + |q'| a.
        let a = loop {
            let mut a = f64::INFINITY;
            for (k, l) in limits.iter().enumerate() {
                if dq[k] > 1e-12 {
                    a = a.min((0.95 * l.a - ddq[k] * v * v) / dq[k]);
                }
            }
            if a > 0.0 || !v.is_finite() {
                break a;
            }
            v *= 0.5;
        };
        let path = Limits {
            v: if v.is_finite() { v } else { 1.0 },
            a: if a.is_finite() && a > 0.0 { a } else { 1.0 },
            j: j.is_finite().then_some(j),
        };
        let duration = min_time(length, &path);
        let profile = Profile::new(length, duration, &path);
        let q = qs.pop().unwrap_or_else(|| self.q.clone());
        self.push(
            Motion::Linear {
                from: from.position,
                to: target.position,
                yaw: target.yaw,
                profile,
            },
            q,
            duration,
            step,
        );
        self.check_path(span)
    }

    /// The carried part must not meet any solid present along the last segment.
    fn check_path(&mut self, span: Span) -> Option<()> {
        let Some((part, _)) = self.carried else {
            return Some(());
        };
        let Some(index) = self.segments.len().checked_sub(1) else {
            return Some(());
        };
        let trajectory = Trajectory {
            robot: self.model.robot.clone(),
            segments: vec![self.segments[index].clone()],
        };
        let duration = self.segments[index].duration;
        let samples = ((duration * 50.0).ceil() as usize).clamp(2, 200);
        let obstacles = self.obstacles();
        let carried = &self.pieces[part];
        let mut previous: Option<Pose> = None;
        for i in 0..=samples {
            let t = duration * i as f64 / samples as f64;
            let (q, _, _) = trajectory.state(0, t);
            let tool = kin::tool_pose(&self.model.robot, &q);
            let pose = self.part_at(part, &tool);
            // From the last sample to this one as a straight piece (at the
            // last sample's yaw); the pose here as it is.
            let from = previous.unwrap_or(pose);
            previous = Some(pose);
            // Broad phase: the box swept from the last sample to this one.
            let (Some(a), Some(b)) = (
                carried.placed_bounds(from.yaw, from.position),
                carried.placed_bounds(pose.yaw, pose.position),
            ) else {
                continue;
            };
            let swept = crate::geom::stack::Aabb {
                min: [0, 1, 2].map(|k| a.min[k].min(b.min[k])),
                max: [0, 1, 2].map(|k| a.max[k].max(b.max[k])),
            };
            let near: Vec<&(String, Pieces)> = obstacles
                .iter()
                .filter(|(_, o)| {
                    o.bounds().is_some_and(|ob| {
                        (0..3).all(|k| swept.min[k] < ob.max[k] && ob.min[k] < swept.max[k])
                    })
                })
                .collect();
            if near.is_empty() {
                continue;
            }
            let moving = carried.placed(from.yaw, from.position);
            let here = carried.placed(pose.yaw, pose.position);
            let motion = [0, 1, 2].map(|k| pose.position[k] - from.position[k]);
            for (other, solid) in near {
                if first_contact_pieces(&moving, solid, motion).is_some()
                    || first_contact_pieces(&here, solid, [0.0; 3]).is_some()
                {
                    let step = self.segments[index].step.clone();
                    self.errors.push(KinError::Collision {
                        carried: self.name(part).to_string(),
                        other: other.clone(),
                        step,
                        span,
                        at: format!("near ({}) mm", pose.position.map(mm).join(", ")),
                        help: "the path of the carried part crosses a solid already there; add a `via` point above it, or change the order".into(),
                    });
                    return None;
                }
            }
        }
        Some(())
    }

    /// The solids the carried part must miss: the table and every part present.
    fn obstacles(&mut self) -> Vec<(String, Pieces)> {
        if self.obstacles.is_none() {
            let solids = std::iter::once((self.model.table.name.clone(), &self.scene.table)).chain(
                self.present
                    .iter()
                    .enumerate()
                    .filter_map(|(i, s)| s.as_ref().map(|s| (self.model.parts[i].name.clone(), s))),
            );
            self.obstacles = Some(
                solids
                    .map(|(name, stack)| (name, Pieces::new(stack)))
                    .collect(),
            );
        }
        self.obstacles.clone().unwrap_or_default()
    }
}

fn lifted(pose: ToolPose, z: f64) -> ToolPose {
    ToolPose {
        position: [pose.position[0], pose.position[1], z],
        ..pose
    }
}

fn mm(metres: f64) -> String {
    base::mm(metres, 3)
}

fn deg(radians: f64) -> String {
    base::deg(radians, 3)
}

fn joint_value(kind: JointKind, value: f64) -> String {
    match kind {
        JointKind::Revolute => deg(value),
        JointKind::Prismatic => format!("{} mm", mm(value)),
    }
}
