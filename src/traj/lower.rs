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
use super::profile::{Limits, Profile, min_time};
use super::rrt::NoPath;
use super::solve::{self, Solution};
use super::steps::{self, PathKind, Step};
use super::{Leg, Line, Motion, Segment, Trajectory, joint_limits, joint_motion};
use crate::base::{self, JointKind};
use crate::geom::Scene;
use crate::sema::model::{Model, Robot};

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
}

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

fn lowered(model: &Model, scene: &Scene) -> Lowered {
    let planned = steps::plan(model, scene);
    let solved = solve::solve(&model.robot, &planned.steps);
    let segments = time(&model.robot, &planned.steps, &solved.solutions);
    let mut trajectory = Trajectory {
        robot: model.robot.clone(),
        steps: planned.steps,
        segments,
    };
    // The failures, each where it happens: (step index, and at one index a
    // cycle passed at the end of the operation before comes first).
    let solved_steps = solved.solutions.len();
    let mut failures: Vec<((usize, u8), KinError)> = Vec::new();
    if let Some(e) = planned.failure {
        failures.push(((trajectory.steps.len(), 1), e));
    }
    if let Some(e) = solved.failure {
        failures.push(((solved_steps, 1), e));
    }
    if let Some((at, e)) = cycle_bound(&trajectory, solved_steps) {
        failures.push(((at, 0), e));
    }
    let (report, detours) = clear(model, scene, &mut trajectory);
    if let Some(e) = report.failure {
        failures.push(((e.0, 1), e.1));
    }
    let mut warnings = report.unchecked;
    warnings.extend(solved.warnings);
    Lowered {
        trajectory,
        failure: failures
            .into_iter()
            .min_by_key(|(at, _)| *at)
            .map(|(_, e)| e),
        warnings,
        detours,
        nearest: report.nearest,
    }
}

/// What the collision pass leaves: the first collision no path was found
/// around (its step and diagnostic), the nearest approach per task, and the
/// link meshes it could not check (W0313).
struct Cleared {
    failure: Option<(usize, KinError)>,
    nearest: Vec<collide::Nearest>,
    unchecked: Vec<KinError>,
}

/// Check the trajectory for collisions; where a joint move collides, plan a
/// path around and check again, until the trajectory is clear or a
/// collision has no way around (a straight line, or none found within the
/// planner's budget).
fn clear(model: &Model, scene: &Scene, trajectory: &mut Trajectory) -> (Cleared, Vec<Detour>) {
    let mut detours: Vec<Detour> = Vec::new();
    loop {
        let report = collide::check(model, scene, trajectory, model.clearance);
        let unchecked = report
            .unread
            .iter()
            .map(|(link, why)| KinError::MeshNotChecked {
                link: link.clone(),
                why: why.clone(),
                span: model.robot.span,
            })
            .collect();
        let Some(hit) = report.collision else {
            let cleared = Cleared {
                failure: None,
                nearest: report.nearest,
                unchecked,
            };
            return (cleared, detours);
        };
        let step = &trajectory.steps[hit.step];
        let index = trajectory.segments.iter().position(|s| s.step == hit.step);
        let plannable = matches!(step.path, PathKind::Joint | PathKind::Home)
            && !detours.iter().any(|d| d.step == hit.step);
        let outcome = match index {
            Some(i) if plannable => {
                Some(collide::detour(model, scene, trajectory, i, model.clearance).map(|w| (i, w)))
            }
            _ => None,
        };
        match outcome {
            Some(Ok((i, waypoints))) => {
                let limits = joint_limits(&model.robot, 1.0);
                let legs: Vec<Leg> = waypoints
                    .windows(2)
                    .map(|w| Leg::new(&w[0], &w[1], &limits))
                    .collect();
                let segment = &mut trajectory.segments[i];
                let default_duration = segment.duration;
                segment.duration = legs.iter().map(|l| l.profile.duration()).sum();
                segment.motion = Motion::Planned(legs);
                detours.push(Detour {
                    step: hit.step,
                    duration: segment.duration,
                    default_duration,
                    hit,
                    waypoints,
                });
            }
            found => {
                let (why, hit) = match found {
                    Some(Err(no)) => (Some(no.why), no.blocked.map_or(hit, |e| *e)),
                    _ => (None, hit),
                };
                let at = hit.step;
                let cleared = Cleared {
                    failure: Some((at, collision_error(trajectory, hit, why))),
                    nearest: report.nearest,
                    unchecked,
                };
                return (cleared, detours);
            }
        }
    }
}

/// The segments of the solved steps: joint moves and dwells time-optimal
/// under the joints' limits, straight lines as fast as the joints allow along
/// them. A line of no length is no segment.
pub fn time(robot: &Robot, steps: &[Step], solutions: &[Solution]) -> Vec<Segment> {
    let limits = joint_limits(robot, 1.0);
    let mut q = robot.home.clone();
    let mut segments = Vec::with_capacity(solutions.len());
    for (index, (step, solution)) in steps.iter().zip(solutions).enumerate() {
        let closed = step.carried.is_some();
        let (motion, to, duration) = match (solution, step.path) {
            (Solution::Stay, _) => continue,
            (Solution::Joints(to), PathKind::Dwell { seconds }) => {
                (Motion::Dwell, to.clone(), seconds)
            }
            (Solution::Joints(to), _) => {
                let (motion, duration) = joint_motion(&q, to, &limits);
                (motion, to.clone(), duration)
            }
            (Solution::Line { from, to, joints }, path) => {
                let scale = match path {
                    PathKind::Linear { scale } => scale,
                    _ => 1.0,
                };
                let length = (to.translation.vector - from.translation.vector).norm();
                let path_limits = line_limits(&joint_limits(robot, scale), joints, length);
                let duration = min_time(length, &path_limits);
                let motion = Motion::Linear(Box::new(Line {
                    from: *from,
                    to: *to,
                    profile: Profile::new(length, duration, &path_limits),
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
    }
    segments
}

/// The limits of the distance travelled along a line whose joint values
/// every `length / (joints.len() − 1)` are `joints`: the joints' limits over
/// the largest joint derivatives along it.
fn line_limits(limits: &[Limits], joints: &[Vec<f64>], length: f64) -> Limits {
    let n = joints.len().saturating_sub(1).max(1);
    let du = length / n as f64;
    let (mut dq, mut ddq) = (vec![0.0f64; limits.len()], vec![0.0f64; limits.len()]);
    for i in 0..joints.len().saturating_sub(1) {
        for k in 0..limits.len() {
            dq[k] = dq[k].max(((joints[i + 1][k] - joints[i][k]) / du).abs());
            if i > 0 {
                ddq[k] = ddq[k].max(
                    ((joints[i + 1][k] - 2.0 * joints[i][k] + joints[i - 1][k]) / (du * du)).abs(),
                );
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
    Limits {
        v: if v.is_finite() { v } else { 1.0 },
        a: if a.is_finite() && a > 0.0 { a } else { 1.0 },
        j: j.is_finite().then_some(j),
    }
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
