//! Lowering: a checked program to joint motion, as passes over its motion
//! steps (thesis §4.4), each a function that can be tested alone:
//!
//! 1. [`steps::plan`]: the model and the scene → the steps (tool poses, no kinematics);
//! 2. [`solve::solve`]: the steps → joint values (inverse kinematics);
//! 3. [`time`]: the joint values → segments, each time-optimal under the joints' limits;
//! 4. [`cycle_bound`]: the cycle must stay under [`MAX_CYCLE`];
//! 5. [`collide::check`]: nothing that moves may meet anything (continuously,
//!    with the cell's clearance in free motion).
//!
//! Each pass stops at its first failure; the diagnostic is the failure that
//! comes first in the program, whichever pass found it, so that it reads as
//! if the robot had run the program to that point.

use super::collide::{self, Collision};
use super::error::KinError;
use super::path::{JointPath, TimedPath, distance};
use super::profile::Limits;
use super::rrt::NoPath;
use super::solve::{self, Solution};
use super::steps::{self, PathKind, Step, StepKind};
use super::timing;
use super::{Leg, Line, Motion, Segment, Trajectory, joint_limits, joint_motion};
use crate::base::{self, JointKind};
use crate::geom::Scene;
use crate::kin::ToolPose;
use crate::sema::model::{Model, Robot, Task};

/// The compiled program, and the warnings met on the way.
pub struct Compiled {
    pub trajectory: Trajectory,
    pub warnings: Vec<KinError>,
    /// The steps whose default path collided, and the paths planned around.
    pub detours: Vec<Detour>,
    /// The nearest the robot and what it carries came to anything, per task.
    pub nearest: Vec<collide::Nearest>,
}

/// A joint move planned around an obstacle.
#[derive(Clone, Debug, PartialEq)]
pub struct Detour {
    /// The step (its index in the trajectory's steps), and what its default
    /// path met.
    pub step: usize,
    pub hit: Collision,
    /// The planned path's waypoints, both ends included.
    pub waypoints: Vec<Vec<f64>>,
    /// The time the step takes now, and took on its default path, s.
    pub duration: f64,
    pub default_duration: f64,
    /// Whether its corners are rounded (false: it stops at each waypoint,
    /// where the rounded path met something).
    pub rounded: bool,
}

/// How much of each leg of a planned path its corners are rounded over (of
/// the shorter leg at the corner, joint space).
pub const DETOUR_ROUNDING: f64 = 0.25;

/// The longest cycle compiled, seconds (24 h).
pub const MAX_CYCLE: f64 = 86_400.0;

/// Lower a checked program whose scene is built.
pub fn lower(model: &Model, scene: &Scene) -> Result<Compiled, Vec<KinError>> {
    let l = lowered(model, scene);
    match l.failure {
        // The warnings met on the way are worth knowing too.
        Some(e) => Err(l.warnings.into_iter().chain([e]).collect()),
        None => Ok(Compiled {
            trajectory: l.trajectory,
            warnings: l.warnings,
            detours: l.detours,
            nearest: l.nearest,
        }),
    }
}

/// The trajectory of a program whose first failure is a collision, and the
/// collision: what the pictures mark. `None` when the program compiles, or
/// fails for another reason first.
pub fn collided(model: &Model, scene: &Scene) -> Option<(Trajectory, Collision)> {
    let l = lowered(model, scene);
    match l.failure {
        Some(KinError::Collision { hit, .. }) => Some((l.trajectory, hit)),
        _ => None,
    }
}

/// A program lowered as far as it goes: the trajectory, its first failure
/// (in program order, whichever pass found it), and what came with it.
struct Lowered {
    trajectory: Trajectory,
    failure: Option<KinError>,
    warnings: Vec<KinError>,
    detours: Vec<Detour>,
    nearest: Vec<collide::Nearest>,
}

/// The program lowered one task at a time, each from where the one before
/// leaves the cell ([`Lowering::task`]), then home; the pieces joined.
fn lowered(model: &Model, scene: &Scene) -> Lowered {
    let lowering = Lowering::new(model, scene);
    let mut cell = Cell::start(model);
    let mut trajectory = Trajectory {
        robot: lowering.robot.clone(),
        steps: Vec::new(),
        segments: Vec::new(),
    };
    let mut warnings: Vec<KinError> = lowering.unchecked();
    let (mut detours, mut nearest) = (Vec::new(), Vec::new());
    // The first failure, at its step, and the steps solved before it.
    let mut failure = None;
    let mut solved = 0;
    let tasks = &model.program.tasks;
    for t in 0..=tasks.len() {
        // After a collision the rest is still solved and timed (its
        // warnings are worth knowing, the pictures show it), not checked.
        let check = failure.is_none();
        let piece = match tasks.get(t) {
            Some(task) => lowering.task(&cell, t, task, check),
            None => lowering.home(&cell, check),
        };
        let (steps, time) = (trajectory.steps.len(), trajectory.duration());
        solved = steps + piece.solved;
        warnings.extend(piece.warnings);
        nearest.extend(piece.nearest);
        detours.extend(piece.detours.into_iter().map(|mut d| {
            d.step += steps;
            d.hit.step += steps;
            d.hit.time += time;
            d
        }));
        trajectory.steps.extend(piece.steps);
        trajectory
            .segments
            .extend(piece.segments.into_iter().map(|mut s| {
                s.step += steps;
                s
            }));
        if let Some((at, f)) = piece.failure {
            let stops = matches!(f, Failed::Kin(_));
            let e = f.into_error(&trajectory, steps, time);
            failure = failure.or(Some((steps + at, e)));
            if stops {
                break;
            }
        }
        cell = piece.end;
    }
    let mut failures: Vec<((usize, u8), KinError)> = Vec::new();
    if let Some((at, e)) = failure {
        failures.push(((at, 1), e));
    }
    if let Some((at, e)) = cycle_bound(&trajectory, solved) {
        failures.push(((at, 0), e));
    }
    Lowered {
        trajectory,
        failure: failures
            .into_iter()
            .min_by_key(|(at, _)| *at)
            .map(|(_, e)| e),
        warnings,
        detours,
        nearest,
    }
}

/// Where the cell is when a task starts: the parts placed (the others in
/// stock), the joint values and the tool pose the task before left, and
/// that task. What a task's motion depends on: a task lowered from equal
/// cells moves the same.
#[derive(Clone, Debug, PartialEq)]
pub struct Cell {
    pub placed: Vec<bool>,
    pub q: Vec<f64>,
    pub tool: ToolPose,
    pub last: Option<usize>,
}

impl Cell {
    /// The cell a program starts in: every part in stock, the robot at home.
    pub fn start(model: &Model) -> Cell {
        Cell {
            placed: vec![false; model.parts.len()],
            q: model.robot.home.clone(),
            tool: crate::kin::tool_pose(&model.robot, &model.robot.home),
            last: None,
        }
    }
}

/// The lowering of a program's tasks one at a time, in any order: what
/// every task shares (the bodies the collision checks use) built once.
pub struct Lowering<'a> {
    model: &'a Model,
    scene: &'a Scene,
    world: collide::World<'a>,
    robot: std::sync::Arc<Robot>,
}

/// One task lowered from a cell (or the return home): its steps, their
/// segments (the steps numbered from 0, the times from the task's start),
/// and the cell it leaves, or its first failure.
pub struct Piece {
    pub steps: Vec<Step>,
    pub segments: Vec<Segment>,
    /// How many of the steps have joint values.
    pub solved: usize,
    /// The first failure (in step order, whichever pass found it), at its step.
    pub failure: Option<(usize, Failed)>,
    pub warnings: Vec<KinError>,
    pub detours: Vec<Detour>,
    pub nearest: Vec<collide::Nearest>,
    /// Where the task leaves the cell (as far as it goes, after a failure).
    pub end: Cell,
    /// The time the task takes, s.
    pub duration: f64,
}

/// Why a piece fails.
pub enum Failed {
    /// A step cannot be done (no solution, a part too wide, …).
    Kin(KinError),
    /// Something meets something, and no path was found around it (why, where looked for).
    Collision(Collision, Option<NoPath>),
}

impl Failed {
    /// The diagnostic, in a trajectory where the piece's steps start at
    /// `steps` and its time at `time`.
    pub fn into_error(self, trajectory: &Trajectory, steps: usize, time: f64) -> KinError {
        match self {
            Failed::Kin(e) => e,
            Failed::Collision(mut hit, why) => {
                hit.step += steps;
                hit.time += time;
                collision_error(trajectory, hit, why)
            }
        }
    }
}

impl<'a> Lowering<'a> {
    pub fn new(model: &'a Model, scene: &'a Scene) -> Lowering<'a> {
        Lowering {
            model,
            scene,
            world: collide::World::new(model, scene),
            robot: std::sync::Arc::new(model.robot.clone()),
        }
    }

    /// The robot, shared by the pieces' trajectories.
    pub fn robot(&self) -> std::sync::Arc<Robot> {
        self.robot.clone()
    }

    /// The links whose collision mesh could not be read (W0313).
    pub fn unchecked(&self) -> Vec<KinError> {
        self.world
            .unread
            .iter()
            .map(|(link, why)| KinError::MeshNotChecked {
                link: link.clone(),
                why: why.clone(),
                span: self.model.robot.span,
            })
            .collect()
    }

    /// Task `t` of the program (`task`: its own, or one with operations
    /// left out) lowered from `cell`; its collisions are looked for if `check`.
    pub fn task(&self, cell: &Cell, t: usize, task: &Task, check: bool) -> Piece {
        let (steps, tool) = steps::task(self.model, self.scene, &cell.placed, cell.tool, t, task);
        let mut end = cell.clone();
        end.placed[task.part.0] = true;
        end.tool = tool;
        end.last = Some(t);
        self.piece(cell, steps, end, check)
    }

    /// The return home from `cell`.
    pub fn home(&self, cell: &Cell, check: bool) -> Piece {
        let steps = steps::Steps {
            steps: vec![steps::home(self.model)],
            failure: None,
        };
        let mut end = cell.clone();
        end.tool = crate::kin::tool_pose(&self.model.robot, &self.model.robot.home);
        self.piece(cell, steps, end, check)
    }

    /// The passes over a piece's steps: solve, time, clear (if `check`).
    fn piece(&self, cell: &Cell, planned: steps::Steps, mut end: Cell, check: bool) -> Piece {
        let robot = &self.model.robot;
        let solved = solve::solve_from(robot, &planned.steps, &cell.q);
        let segments = time_from(robot, &planned.steps, &solved.solutions, &cell.q);
        let mut trajectory = Trajectory {
            robot: self.robot.clone(),
            steps: planned.steps,
            segments,
        };
        let n = solved.solutions.len();
        let mut failures: Vec<((usize, u8), Failed)> = Vec::new();
        if let Some(e) = planned.failure {
            failures.push(((trajectory.steps.len(), 1), Failed::Kin(e)));
        }
        if let Some(e) = solved.failure {
            failures.push(((n, 1), Failed::Kin(e)));
        }
        let start = collide::Start {
            placed: cell.placed.clone(),
            last: cell.last,
        };
        let (cleared, detours) = if check {
            self.clear(&mut trajectory, &start)
        } else {
            let unchecked = Cleared {
                failure: None,
                nearest: Vec::new(),
            };
            (unchecked, Vec::new())
        };
        if let Some((at, f)) = cleared.failure {
            failures.push(((at, 1), f));
        }
        let failure = failures
            .into_iter()
            .min_by_key(|(at, _)| *at)
            .map(|((at, _), f)| (at, f));
        if let Some(s) = trajectory.segments.last() {
            end.q.clone_from(&s.to);
        }
        Piece {
            duration: trajectory.duration(),
            solved: n,
            failure,
            warnings: solved.warnings,
            detours,
            nearest: cleared.nearest,
            end,
            steps: trajectory.steps,
            segments: trajectory.segments,
        }
    }

    /// Check the trajectory for collisions; where a joint move collides,
    /// plan a path around and check again, until the trajectory is clear or
    /// a collision has no way around (a straight line, or none found within
    /// the planner's budget).
    fn clear(&self, trajectory: &mut Trajectory, start: &collide::Start) -> (Cleared, Vec<Detour>) {
        let model = self.model;
        let mut detours: Vec<Detour> = Vec::new();
        loop {
            let report = self.world.check(trajectory, model.clearance, start);
            let Some(hit) = report.collision else {
                let cleared = Cleared {
                    failure: None,
                    nearest: report.nearest,
                };
                return (cleared, detours);
            };
            let step = &trajectory.steps[hit.step];
            let index = trajectory.segments.iter().position(|s| s.step == hit.step);
            let detoured = detours.iter().position(|d| d.step == hit.step);
            // A planned path whose rounded corners meet something keeps
            // them sharp, stopping at each waypoint as it was planned.
            if let (Some(k), Some(i)) = (detoured, index)
                && detours[k].rounded
            {
                let limits = joint_limits(&model.robot, step.speed);
                let legs: Vec<Leg> = detours[k]
                    .waypoints
                    .windows(2)
                    .map(|w| Leg::new(&w[0], &w[1], &limits))
                    .collect();
                let segment = &mut trajectory.segments[i];
                segment.duration = legs.iter().map(|l| l.profile.duration()).sum();
                segment.motion = Motion::Planned(legs);
                detours[k].duration = segment.duration;
                detours[k].rounded = false;
                continue;
            }
            // A stretch of a blended path does not start or end at rest: no
            // detour can replace it alone.
            let blended =
                index.is_some_and(|i| matches!(trajectory.segments[i].motion, Motion::Path { .. }));
            let plannable = matches!(step.path, PathKind::Joint | PathKind::Home)
                && !blended
                && detoured.is_none();
            let outcome = match index {
                Some(i) if plannable => Some(
                    self.world
                        .detour(trajectory, i, model.clearance, start)
                        .map(|w| (i, w)),
                ),
                _ => None,
            };
            match outcome {
                Some(Ok((i, waypoints))) => {
                    // The planned path's corners rounded, the whole path
                    // timed as one: checked again like any other motion.
                    let limits = joint_limits(&model.robot, step.speed);
                    let timed =
                        TimedPath::new(JointPath::rounded(&waypoints, DETOUR_ROUNDING), &limits);
                    let segment = &mut trajectory.segments[i];
                    let default_duration = segment.duration;
                    segment.duration = timed.duration();
                    segment.motion = Motion::Path {
                        timed: std::sync::Arc::new(timed),
                        start: 0.0,
                    };
                    detours.push(Detour {
                        step: hit.step,
                        duration: segment.duration,
                        default_duration,
                        hit,
                        waypoints,
                        rounded: true,
                    });
                }
                found => {
                    let (why, hit) = match found {
                        Some(Err(no)) => (Some(no.why), no.blocked.map_or(hit, |e| *e)),
                        _ => (None, hit),
                    };
                    let cleared = Cleared {
                        failure: Some((hit.step, Failed::Collision(hit, why))),
                        nearest: report.nearest,
                    };
                    return (cleared, detours);
                }
            }
        }
    }
}

/// What the collision pass leaves: the first collision no path was found
/// around (at its step), and the nearest approach per task.
struct Cleared {
    failure: Option<(usize, Failed)>,
    nearest: Vec<collide::Nearest>,
}

/// The segments of the solved steps: joint moves and dwells time-optimal
/// under the joints' limits, straight lines as fast as the joints allow along
/// them. A line of no length is no segment.
pub fn time(robot: &Robot, steps: &[Step], solutions: &[Solution]) -> Vec<Segment> {
    time_from(robot, steps, solutions, &robot.home)
}

/// The segments of steps solved from the joint values `q`.
pub fn time_from(robot: &Robot, steps: &[Step], solutions: &[Solution], q: &[f64]) -> Vec<Segment> {
    let full = joint_limits(robot, 1.0);
    let mut q = q.to_vec();
    let mut segments = Vec::with_capacity(solutions.len());
    let mut index = 0;
    while index < solutions.len() {
        if let Some(run) = blended_run(steps, solutions, index) {
            let limits = joint_limits(robot, steps[index].speed);
            let blended = blend(
                robot,
                &steps[run.clone()],
                &solutions[run.clone()],
                &q,
                &limits,
            );
            for (k, mut segment) in blended.into_iter().enumerate() {
                segment.step = run.start + k;
                q.clone_from(&segment.to);
                segments.push(segment);
            }
            index = run.end;
            continue;
        }
        let (step, solution) = (&steps[index], &solutions[index]);
        let closed = step.carried.is_some();
        let (motion, to, duration) = match (solution, step.path) {
            (Solution::Stay, _) => {
                index += 1;
                continue;
            }
            (Solution::Joints(to), PathKind::Dwell { seconds }) => {
                (Motion::Dwell, to.clone(), seconds)
            }
            (Solution::Joints(to), _) => {
                let scaled;
                let limits = if step.speed == 1.0 {
                    &full
                } else {
                    scaled = joint_limits(robot, step.speed);
                    &scaled
                };
                let (motion, duration) = joint_motion(&q, to, limits);
                (motion, to.clone(), duration)
            }
            (Solution::Line { from, to, joints }, path) => {
                let scale = step.speed
                    * match path {
                        PathKind::Linear { scale } => scale,
                        _ => 1.0,
                    };
                let length = (to.translation.vector - from.translation.vector).norm();
                let nodes = timing::Nodes::new(joints, length);
                let timing = timing::time(&nodes, &nodes.grid(length), &joint_limits(robot, scale));
                let duration = timing.duration();
                let motion = Motion::Linear(Box::new(Line {
                    from: *from,
                    to: *to,
                    timing,
                    nodes: joints.clone(),
                }));
                let end = joints.last().cloned().unwrap_or_else(|| q.clone());
                (motion, end, duration)
            }
        };
        segments.push(Segment {
            motion,
            from: std::mem::replace(&mut q, to.clone()),
            to,
            duration,
            closed,
            step: index,
        });
        index += 1;
    }
    segments
}

/// The steps from `index` that one blended path moves: via points rounded
/// (a `blend` radius), all joint moves of one operation, and the step after
/// the last of them if it is a joint move too (its end the path's end);
/// `None` when the step at `index` starts no such run.
fn blended_run(
    steps: &[Step],
    solutions: &[Solution],
    index: usize,
) -> Option<std::ops::Range<usize>> {
    let joint = |i: usize| {
        matches!(steps[i].path, PathKind::Joint)
            && matches!(solutions.get(i), Some(Solution::Joints(_)))
            && (steps[i].task, steps[i].op) == (steps[index].task, steps[index].op)
    };
    let rounded = |i: usize| joint(i) && steps[i].kind == StepKind::Via && steps[i].blend > 0.0;
    if !rounded(index) {
        return None;
    }
    let mut end = index;
    while end < solutions.len() && rounded(end) {
        end += 1;
    }
    // Otherwise (a `linear` goal) the last via is where the path stops.
    if end < solutions.len() && joint(end) {
        end += 1;
    }
    (end - index >= 2).then_some(index..end)
}

/// The segments of a run of joint moves through rounded via points, from
/// the joint values `q`: one path, each corner rounded so that the tool
/// passes within the via's `blend` radius of it, timed as a whole; each
/// step's segment ends where the path passes its via (the middle of the
/// blend).
fn blend(
    robot: &Robot,
    steps: &[Step],
    solutions: &[Solution],
    q: &[f64],
    limits: &[Limits],
) -> Vec<Segment> {
    let mut points = vec![q.to_vec()];
    points.extend(solutions.iter().filter_map(|s| match s {
        Solution::Joints(q) => Some(q.clone()),
        _ => None,
    }));
    let deltas: Vec<f64> = (1..points.len() - 1)
        .map(|i| {
            let radius = steps[i - 1].blend;
            corner_cut(robot, &points[i - 1], &points[i], &points[i + 1], radius)
        })
        .collect();
    let path = JointPath::new(&points, &deltas);
    let marks = path.marks().to_vec();
    let timed = std::sync::Arc::new(TimedPath::new(path, limits));
    let total = timed.duration();
    let mut out = Vec::with_capacity(steps.len());
    let (mut t0, mut from) = (0.0, q.to_vec());
    for (k, step) in steps.iter().enumerate() {
        let last = k + 1 == steps.len();
        // A waypoint repeating the one before was dropped: the step takes no time.
        let t1 = match marks.get(k) {
            Some(&m) if !last => timed.time_at(m).clamp(t0, total),
            _ => total,
        };
        let to = if last {
            points[points.len() - 1].clone()
        } else {
            timed.positions(t1)
        };
        out.push(Segment {
            motion: Motion::Path {
                timed: timed.clone(),
                start: t0,
            },
            from: std::mem::replace(&mut from, to.clone()),
            to,
            duration: t1 - t0,
            closed: step.carried.is_some(),
            step: 0,
        });
        t0 = t1;
    }
    out
}

/// How far along each leg (in joint space) the corner at `via`, between
/// `before` and `after`, is cut so that the tool's point stays within
/// `radius` of where it is at the via: the largest cut, at most half of
/// either leg, whose blend passes that check at 17 points along it.
fn corner_cut(robot: &Robot, before: &[f64], via: &[f64], after: &[f64], radius: f64) -> f64 {
    let at_via = crate::kin::tool_frame(robot, via).translation.vector;
    let most = 0.5 * distance(before, via).min(distance(via, after));
    let within = |delta: f64| {
        let path = JointPath::new(&[before.to_vec(), via.to_vec(), after.to_vec()], &[delta]);
        let mid = path.marks()[0];
        (0..=16).all(|i| {
            let s = mid - delta + 2.0 * delta * f64::from(i) / 16.0;
            let p = crate::kin::tool_frame(robot, &path.at(s))
                .translation
                .vector;
            (p - at_via).norm() <= radius
        })
    };
    if most <= 0.0 || within(most) {
        return most.max(0.0);
    }
    let (mut lo, mut hi) = (0.0, most);
    for _ in 0..30 {
        let mid = 0.5 * (lo + hi);
        if within(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// The first operation at whose end the cycle passes [`MAX_CYCLE`], among the
/// first `solved` steps: the index of the step after it, and the diagnostic
/// at the operation. The samples of a trajectory are bounded by its duration.
pub fn cycle_bound(trajectory: &Trajectory, solved: usize) -> Option<(usize, KinError)> {
    let steps = &trajectory.steps;
    let mut elapsed = 0.0;
    let mut last_label: Option<&str> = None;
    let mut segments = trajectory.segments.iter().peekable();
    for (index, step) in steps.iter().enumerate().take(solved) {
        if let Some(segment) = segments.next_if(|s| s.step == index) {
            elapsed += segment.duration;
            last_label = Some(&step.label);
        }
        let ends_op = steps
            .get(index + 1)
            .is_none_or(|next| (next.task, next.op) != (step.task, step.op));
        if ends_op && elapsed > MAX_CYCLE {
            return Some((
                index + 1,
                KinError::CycleTooLong {
                    step: last_label.unwrap_or_default().to_string(),
                    limit: "24 h (86 400 s)",
                    span: step.span,
                    elapsed: format!("{elapsed:.0} s"),
                },
            ));
        }
    }
    None
}

/// The diagnostic of a collision; `no_path` says why no path was found
/// around it, where one was looked for.
fn collision_error(trajectory: &Trajectory, hit: Collision, no_path: Option<NoPath>) -> KinError {
    let step = &trajectory.steps[hit.step];
    let own = format!("{}/", trajectory.robot.name);
    let help = match no_path {
        // The robot against itself: its joint values are to blame.
        Some(NoPath::StartBlocked | NoPath::GoalBlocked) if hit.other.starts_with(&own) => "the robot folds into itself there; choose another `home`, or hold the arm to another `config`".into(),
        Some(NoPath::Budget { iterations, checks }) => format!(
            "no path around it was found in {iterations} tries ({checks} checks); add a `via` point around it, or change the order"
        ),
        Some(NoPath::StartBlocked) => "where the move starts the robot already touches it (or comes within the cell's clearance); move what it touches, or change the order".into(),
        Some(NoPath::GoalBlocked) => "where the move ends the robot would touch it (or come within the cell's clearance); move the goal, or change the order".into(),
        _ if matches!(step.path, PathKind::Linear { .. }) => "a straight line cannot go around it; give the parts room, move the stock or the goal, or change the order".into(),
        _ if blended(trajectory, hit.step) => "the path rounds its via points (`blend`) and the rounding crosses it; use a smaller `blend`, or add a via around it".into(),
        _ => "the path crosses a solid already there; add a `via` point around it, or change the order".into(),
    };
    KinError::Collision {
        what: hit.what.clone(),
        other: hit.other.clone(),
        step: step.label.clone(),
        span: step.span,
        at: format!(
            "at {} s, near ({}) mm",
            crate::base::rounded(hit.time, 3),
            hit.at.map(mm).join(", ")
        ),
        help,
        hit,
    }
}

/// Whether step `step` is moved by a stretch of a blended path.
fn blended(trajectory: &Trajectory, step: usize) -> bool {
    trajectory
        .segments
        .iter()
        .any(|s| s.step == step && matches!(s.motion, Motion::Path { .. }))
}

pub(crate) fn mm(metres: f64) -> String {
    base::mm(metres, 3)
}

pub(crate) fn deg(radians: f64) -> String {
    base::deg(radians, 3)
}

pub(crate) fn joint_value(kind: JointKind, value: f64) -> String {
    match kind {
        JointKind::Revolute => deg(value),
        JointKind::Prismatic => format!("{} mm", mm(value)),
    }
}
