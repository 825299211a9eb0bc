//! The collision pass: along every segment, every body that moves (the
//! robot's links, its gripper, the part it carries) must keep clear of the
//! table, of every part present at that moment (in stock or placed) and of
//! the robot's other links, by the cell's clearance in free motion.
//!
//! The check is continuous, by conservative advancement: at a time `t` the
//! distance `d` of each pair is measured (parry3d; the distance of their
//! boxes or hulls, never more, where they are far), and no point of a body can move faster than `Σ reach_j · v_j`
//! ([`bodies::Body::speed`]) with `v_j` the fastest joint `j` goes in the
//! segment; so nothing can meet before `t + (d − margin) / (V_a + V_b)`, the
//! next time measured. A pair closer than [`TOUCH`] (beyond the margin) is a
//! collision. No wall is thin enough to be passed between two measurements.
//!
//! Allowed contacts are few: the gripper with the part of its task (from
//! the pick's descent to the place's retreat), the carried part with what
//! it touches in its stock pose (while grasped and lifted) and in its goal
//! (while it descends to the insertion and is inserted), a link with its
//! neighbours, the base with the table.

pub mod bodies;
pub mod shapes;

use super::rrt;
use super::steps::{GripperEvent, Step, StepKind};
use super::{Motion, Segment, Trajectory};
use crate::geom::Scene;
use crate::sema::model::{GripperShape, Model};
use bodies::{Body, Frames, Jaws, OPEN_GAP, Placed};
use nalgebra::Vector3;
use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::math::Isometry;
use parry3d_f64::query;
use parry3d_f64::shape::SharedShape;

/// Two bodies closer than this (1 µm) touch.
pub const TOUCH: f64 = 1e-6;
/// Beyond this (50 mm) the distance of two boxes stands for their bodies'.
const FAR: f64 = 0.05;
/// Beyond this (10 mm) the distance of two hulls stands for their bodies'.
const NEAR: f64 = 0.01;
/// The most distance measurements along one segment.
const MAX_MEASUREMENTS: usize = 200_000;

/// A collision, as data: which step, what meets what, when and where.
#[derive(Clone, Debug, PartialEq)]
pub struct Collision {
    /// The index of the step (in [`Trajectory::steps`]).
    pub step: usize,
    /// Its task and operation (indices in the program and the task).
    pub task: usize,
    pub op: usize,
    /// What moves into what: a link (`Arm/elbow`), the gripper
    /// (`Grip/finger 1`), a part's name; the other may be the table.
    pub what: String,
    pub other: String,
    /// When, from the start of the cycle, s.
    pub time: f64,
    /// Where they meet, m: the middle of their nearest (or deepest) points.
    pub at: [f64; 3],
}

impl Collision {
    /// The collision a sweep found during step `index`.
    fn at(index: usize, step: &Step, (what, other, time, at): Hit) -> Collision {
        Collision {
            step: index,
            task: step.task.unwrap_or(0),
            op: step.op.unwrap_or(0),
            what,
            other,
            time,
            at,
        }
    }
}

/// The nearest two bodies came in one task (or the return home).
#[derive(Clone, Debug, PartialEq)]
pub struct Nearest {
    pub task: Option<usize>,
    /// Their distance, m (allowed contacts are not counted).
    pub distance: f64,
    pub what: String,
    pub other: String,
}

/// What the pass found: the first collision, if any, and for each task the
/// nearest approach up to it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Report {
    pub collision: Option<Collision>,
    pub nearest: Vec<Nearest>,
    /// The links whose collision mesh could not be read (and why): each
    /// is checked as a bar.
    pub unread: Vec<(String, String)>,
}

/// A collision found by a sweep: what, the other, when (from the cycle's
/// start), near where.
type Hit = (String, String, f64, [f64; 3]);

/// A motion the pass sweeps: joint values over `[0, duration]`, and a bound
/// of each joint's speed.
enum Sweep<'a> {
    /// A segment of the trajectory (its index).
    Segment(usize, &'a Segment),
    /// A straight joint-space move from one set of joint values to another,
    /// over a time of 1 (the planner's legs).
    Straight(&'a [f64], &'a [f64]),
    /// Joint values held.
    Still(&'a [f64]),
}

impl Sweep<'_> {
    fn duration(&self) -> f64 {
        match self {
            Sweep::Segment(_, s) => s.duration,
            Sweep::Straight(..) => 1.0,
            Sweep::Still(_) => 0.0,
        }
    }

    fn at(&self, checker: &Checker<'_, '_>, t: f64) -> Vec<f64> {
        match self {
            Sweep::Segment(i, _) => checker.trajectory.positions(*i, t),
            Sweep::Straight(a, b) => a.iter().zip(*b).map(|(a, b)| a + t * (b - a)).collect(),
            Sweep::Still(q) => q.to_vec(),
        }
    }

    fn speeds(&self, checker: &Checker<'_, '_>) -> Vec<f64> {
        match self {
            Sweep::Segment(_, s) => checker.speeds(s),
            Sweep::Straight(a, b) => a.iter().zip(*b).map(|(a, b)| (b - a).abs()).collect(),
            Sweep::Still(q) => vec![0.0; q.len()],
        }
    }
}

/// Check the trajectory in time order, up to its first collision;
/// `clearance` is the distance kept in free motion (approach, via,
/// transfer, rotate, home).
pub fn check(model: &Model, scene: &Scene, trajectory: &Trajectory, clearance: f64) -> Report {
    World::new(model, scene).check(trajectory, clearance, &Start::program(model))
}

/// A second look, by samples alone: every `1 / rate` s of the trajectory,
/// the robot held still there; the first sample where anything touches (no
/// clearance), if any. The continuous [`check`] finds all these and more:
/// this is what tests hold it against.
pub fn first_touch_sampled(
    model: &Model,
    scene: &Scene,
    trajectory: &Trajectory,
    rate: f64,
) -> Option<Collision> {
    let world = World::new(model, scene);
    let mut c = Checker::new(&world, trajectory, &Start::program(model));
    let mut segments = trajectory.segments.iter().enumerate().peekable();
    let mut start = 0.0;
    let step_time = 1.0 / rate;
    for (index, step) in trajectory.steps.iter().enumerate() {
        while let Some((i, segment)) = segments.next_if(|(_, s)| s.step == index) {
            let mut k = (start / step_time).ceil() as u64;
            loop {
                let t = k as f64 * step_time - start;
                if t > segment.duration {
                    break;
                }
                let q = trajectory.positions(i, t.max(0.0));
                let still = Sweep::Still(&q);
                if let Some(hit) = c.sweep(step, segment.closed, &still, 0.0, start + t, None) {
                    return Some(Collision::at(index, step, hit));
                }
                k += 1;
            }
            start += segment.duration;
        }
        c.apply(step);
    }
    None
}

/// The planner's budget for one step.
pub const BUDGET: rrt::Budget = rrt::Budget {
    iterations: 2_000,
    step: 0.25,
    shortcuts: 60,
    checks: 3_000,
};

/// A path around what the joint move of segment `index` meets, from its
/// start to its end: the waypoints (both ends included), or why none was
/// found within [`BUDGET`]. Deterministic: the seed is the move's ends'.
pub fn detour(
    model: &Model,
    scene: &Scene,
    trajectory: &Trajectory,
    index: usize,
    clearance: f64,
) -> Result<Vec<Vec<f64>>, NoDetour> {
    World::new(model, scene).detour(trajectory, index, clearance, &Start::program(model))
}

/// The planner's seed for a move: from its ends alone, so that the same move
/// is planned the same way wherever it comes in a program (FNV-1a of their bits).
fn seed(from: &[f64], to: &[f64]) -> u64 {
    from.iter().chain(to).fold(0xcbf2_9ce4_8422_2325, |h, x| {
        x.to_bits()
            .to_le_bytes()
            .iter()
            .fold(h, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3))
    })
}

/// Why no path was found around a collision: the planner's answer, and
/// where an end of the move is blocked, what blocks it there.
#[derive(Clone, Debug, PartialEq)]
pub struct NoDetour {
    pub why: rrt::NoPath,
    pub blocked: Option<Box<Collision>>,
}

/// The robot's joint space as the planner sees it during one step.
struct Space<'a, 'b> {
    checker: &'b Checker<'b, 'a>,
    step: &'b Step,
    closed: bool,
    margin: f64,
}

impl rrt::Space for Space<'_, '_> {
    fn dims(&self) -> usize {
        self.checker.model.robot.joints.len()
    }

    fn range(&self, j: usize) -> (f64, f64) {
        self.checker.model.robot.joints[j].range
    }

    fn weight(&self, j: usize) -> f64 {
        1.0 / self.checker.model.robot.joints[j].vmax
    }

    fn free(&mut self, q: &[f64]) -> bool {
        let motion = Sweep::Still(q);
        (self.checker)
            .sweep(self.step, self.closed, &motion, self.margin, 0.0, None)
            .is_none()
    }

    fn free_motion(&mut self, a: &[f64], b: &[f64]) -> bool {
        let motion = Sweep::Straight(a, b);
        (self.checker)
            .sweep(self.step, self.closed, &motion, self.margin, 0.0, None)
            .is_none()
    }
}

/// Whether a step moves through free space (the margin applies), rather
/// than into or out of contact.
fn free_motion(step: &Step) -> bool {
    matches!(
        step.kind,
        StepKind::Approach | StepKind::Via | StepKind::Transfer | StepKind::Rotate | StepKind::Home
    )
}

/// Where a part is.
#[derive(Clone, Copy, PartialEq)]
enum State {
    InStock,
    Carried,
    Placed,
}

/// What a moving body may meet: the table, or a part where it is.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Obstacle {
    Table,
    Part(usize),
}

/// A moving body's role in the allowed contacts.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Role {
    Link(usize),
    Gripper,
    Carried,
}

/// What every check of one program shares, built once: the shapes of the
/// table and the parts, the robot's link bodies, the gripper's shape.
pub struct World<'a> {
    model: &'a Model,
    scene: &'a Scene,
    table: Option<shapes::Solid>,
    /// Each part in its own frame.
    parts: Vec<Option<shapes::Solid>>,
    /// The robot's links, and their ranks (in the order of the links that
    /// have bodies: consecutive ranks are neighbours).
    links: Vec<Body>,
    ranks: Vec<usize>,
    last_rank: usize,
    /// Whether the bodies of a rank are a slide (a bar along a sliding
    /// joint). Links with only slides between them are neighbours: a stroke
    /// of zero brings them level (the thesis robot's gripper at d3 = 0 is at
    /// its arm, at a2 = 0 at its column), and the robot's own design keeps
    /// them apart.
    slides: Vec<bool>,
    /// The links whose collision mesh could not be read, and why.
    pub unread: Vec<(String, String)>,
    /// The gripper's shape, its body fitted to the parts.
    gripper: GripperShape,
}

impl<'a> World<'a> {
    pub fn new(model: &'a Model, scene: &'a Scene) -> World<'a> {
        let gripper = gripper_shape(model, scene);
        let (links, unread) = bodies::links(&model.robot, &gripper);
        let mut distinct: Vec<usize> = links.iter().map(|b| b.link).collect();
        distinct.sort_unstable();
        distinct.dedup();
        let ranks: Vec<usize> = links
            .iter()
            .map(|b| distinct.partition_point(|&l| l < b.link))
            .collect();
        let mut slides = vec![false; distinct.len() + 1];
        for (b, &r) in links.iter().zip(&ranks) {
            slides[r] = b.slide;
        }
        World {
            model,
            scene,
            table: shapes::stack_solid(&scene.table),
            parts: scene
                .shapes
                .iter()
                .map(|s| shapes::solid(&s.local))
                .collect(),
            last_rank: distinct.len().saturating_sub(1),
            slides,
            unread,
            links,
            ranks,
            gripper,
        }
    }

    /// Check `trajectory` (a whole program, or the steps of some tasks of
    /// it) from where `start` leaves the parts; see [`check`].
    pub fn check(&self, trajectory: &Trajectory, clearance: f64, start: &Start) -> Report {
        let mut c = Checker::new(self, trajectory, start);
        let mut report = Report {
            unread: self.unread.clone(),
            ..Report::default()
        };
        let mut segments = trajectory.segments.iter().enumerate().peekable();
        let mut time = 0.0;
        for (index, step) in trajectory.steps.iter().enumerate() {
            while let Some((i, segment)) = segments.next_if(|(_, s)| s.step == index) {
                let margin = if free_motion(step) { clearance } else { 0.0 };
                let motion = Sweep::Segment(i, segment);
                let hit = c.sweep(
                    step,
                    segment.closed,
                    &motion,
                    margin,
                    time,
                    Some(&mut report.nearest),
                );
                time += segment.duration;
                if let Some(hit) = hit {
                    report.collision = Some(Collision::at(index, step, hit));
                    return report;
                }
            }
            c.apply(step);
        }
        report
    }

    /// A path around what the joint move of segment `index` meets; see [`detour`].
    pub fn detour(
        &self,
        trajectory: &Trajectory,
        index: usize,
        clearance: f64,
        start: &Start,
    ) -> Result<Vec<Vec<f64>>, NoDetour> {
        let mut c = Checker::new(self, trajectory, start);
        let segment = &trajectory.segments[index];
        for step in &trajectory.steps[..segment.step] {
            c.apply(step);
        }
        let step = &trajectory.steps[segment.step];
        let margin = if free_motion(step) { clearance } else { 0.0 };
        let mut space = Space {
            checker: &c,
            step,
            closed: segment.closed,
            margin,
        };
        rrt::plan(
            &mut space,
            &segment.from,
            &segment.to,
            &BUDGET,
            seed(&segment.from, &segment.to),
        )
        .map(|p| p.waypoints)
        .map_err(|no| {
            // Where an end is blocked, what blocks it is the collision to name.
            let (q, t) = match no {
                rrt::NoPath::StartBlocked => (&segment.from, 0.0),
                rrt::NoPath::GoalBlocked => (&segment.to, segment.duration),
                _ => {
                    return NoDetour {
                        why: no,
                        blocked: None,
                    };
                }
            };
            let time: f64 = trajectory.segments[..index]
                .iter()
                .map(|s| s.duration)
                .sum();
            let still = Sweep::Still(q);
            let hit = c
                .sweep(step, segment.closed, &still, margin, time + t, None)
                .map(|hit| Box::new(Collision::at(segment.step, step, hit)));
            NoDetour {
                why: no,
                blocked: hit,
            }
        })
    }
}

/// Where the parts are when a checked stretch of motion starts: `placed`
/// (the others in stock), and the task done last (whose part the gripper
/// leaves on the way home).
#[derive(Clone, Debug, PartialEq)]
pub struct Start {
    pub placed: Vec<bool>,
    pub last: Option<usize>,
}

impl Start {
    /// The start of a program: every part in stock.
    pub fn program(model: &Model) -> Start {
        Start {
            placed: vec![false; model.parts.len()],
            last: model.program.tasks.len().checked_sub(1),
        }
    }
}

/// One check's view of the world: where each part is now.
struct Checker<'w, 'a> {
    world: &'w World<'a>,
    trajectory: &'w Trajectory,
    state: Vec<State>,
    /// The task done last, whose part the gripper may touch on the way home.
    last: Option<usize>,
    /// What stands now, placed: the table and the parts not carried (kept
    /// as the parts move, not rebuilt for every sweep).
    standing: Vec<(Obstacle, Placed)>,
}

impl<'w, 'a> std::ops::Deref for Checker<'w, 'a> {
    type Target = World<'a>;
    fn deref(&self) -> &World<'a> {
        self.world
    }
}

impl<'w, 'a> Checker<'w, 'a> {
    fn new(world: &'w World<'a>, trajectory: &'w Trajectory, start: &Start) -> Checker<'w, 'a> {
        let state = start
            .placed
            .iter()
            .map(|&p| if p { State::Placed } else { State::InStock })
            .collect();
        let mut c = Checker {
            world,
            trajectory,
            state,
            last: start.last,
            standing: Vec::new(),
        };
        c.standing = c.obstacles();
        c
    }

    /// The parts where a step leaves them.
    fn apply(&mut self, step: &Step) {
        let (part, state) = match step.gripper {
            Some(GripperEvent::Close(part)) => (part, State::Carried),
            Some(GripperEvent::Open(part)) => (part, State::Placed),
            None => return,
        };
        self.state[part.0] = state;
        self.standing = self.obstacles();
    }

    /// The pose of part `p` where it is (not while carried).
    fn part_pose(&self, p: usize) -> Option<Isometry<f64>> {
        match self.state[p] {
            State::InStock => Some(shapes::pose_iso(&self.model.parts[p].stock)),
            State::Placed => Some(shapes::pose_iso(&self.scene.shapes[p].final_pose)),
            State::Carried => None,
        }
    }

    fn obstacle_name(&self, o: Obstacle) -> String {
        match o {
            Obstacle::Table => self.model.table.name.clone(),
            Obstacle::Part(p) => self.model.parts[p].name.clone(),
        }
    }

    fn task_part(&self, step: &Step) -> Option<usize> {
        let task = step.task.or(self.last)?;
        self.model.program.tasks.get(task).map(|t| t.part.0)
    }

    /// The gripper (its jaws `closed` or open) and the carried part in a step.
    fn tool_bodies(&self, step: &Step, closed: bool) -> Vec<(Body, Role)> {
        let robot = &self.model.robot;
        let shape = &self.gripper;
        let jaws = jaws_of(self.model, self.scene, shape, self.task_part(step), closed);
        // The gripper is bolted to the last link: it counts as that link.
        let link = self.links.iter().map(|b| b.link).max().unwrap_or(0);
        let mut out: Vec<(Body, Role)> =
            bodies::gripper(robot, &self.model.gripper.name, shape, jaws, link)
                .into_iter()
                .map(|b| (b, Role::Gripper))
                .collect();
        if let Some(p) = step.carried
            && let Some(solid) = &self.parts[p.0]
        {
            let mut body = bodies::rigid(
                robot,
                &self.model.parts[p.0].name,
                bodies::Mount::Tool,
                held(&self.scene.shapes[p.0].grasp.point),
                solid.shape.clone(),
                link,
            );
            if let bodies::Form::Rigid { hull, .. } = &mut body.form {
                *hull = Some(solid.hull.clone());
            }
            out.push((body, Role::Carried));
        }
        out
    }

    /// Sweep a motion of a step from its start; the first collision (what,
    /// other, time from the cycle's start, where). The nearest approach is
    /// kept in `nearest`, where given.
    fn sweep(
        &self,
        step: &Step,
        closed: bool,
        motion: &Sweep,
        margin: f64,
        start: f64,
        mut nearest: Option<&mut Vec<Nearest>>,
    ) -> Option<Hit> {
        let speeds = motion.speeds(self);
        let tool = self.tool_bodies(step, closed);
        // The carried part first, then the gripper, then the links: where
        // several meet something at once, the one named is the one a
        // programmer thinks of first.
        let movers: Vec<(&Body, Role)> = tool
            .iter()
            .rev()
            .map(|(b, r)| (b, *r))
            .chain(
                self.links
                    .iter()
                    .zip(&self.ranks)
                    .map(|(b, &r)| (b, Role::Link(r))),
            )
            .collect();
        let body_speeds: Vec<f64> = movers.iter().map(|(b, _)| b.speed(&speeds)).collect();
        let robot = &self.model.robot;
        let duration = motion.duration();
        // Broad phase: a body can get no farther from where it starts than
        // its speed bound times the motion's duration; what stands beyond
        // that (and the margin) from every body cannot be met.
        let start_frames = Frames::new(robot, &motion.at(self, 0.0));
        let start_boxes: Vec<Aabb> = movers
            .iter()
            .zip(&body_speeds)
            .map(|((b, _), v)| {
                b.placed(&start_frames)
                    .aabb
                    .loosened(v * duration + margin + TOUCH)
            })
            .collect();
        let obstacles: Vec<&(Obstacle, Placed)> = self
            .standing
            .iter()
            .filter(|(_, o)| start_boxes.iter().any(|b| b.intersects(&o.aabb)))
            .collect();
        // The pairs of a moving body and an obstacle that are checked.
        let pairs: Vec<(usize, usize)> = (0..movers.len())
            .flat_map(|m| (0..obstacles.len()).map(move |o| (m, o)))
            .filter(|&(m, o)| start_boxes[m].intersects(&obstacles[o].1.aabb))
            .filter(|&(m, o)| self.checked(step, movers[m].1, obstacles[o].0))
            .collect();
        let mut t = 0.0;
        for _ in 0..MAX_MEASUREMENTS {
            let q = motion.at(self, t);
            let frames = Frames::new(robot, &q);
            let placed: Vec<Placed> = movers.iter().map(|(b, _)| b.placed(&frames)).collect();
            let mut dt = f64::INFINITY;
            let mut closest: Option<(f64, String, String)> = None;
            let mut note = |d: f64, what: &dyn Fn() -> (String, String)| {
                if closest.as_ref().is_none_or(|c| d < c.0) {
                    let (a, b) = what();
                    closest = Some((d, a, b));
                }
            };
            // Moving bodies against what stands.
            for &(m, o) in &pairs {
                let (obstacle, standing) = &obstacles[o];
                let p = &placed[m];
                let d = distance(p, standing);
                note(d, &|| {
                    (movers[m].0.name.clone(), self.obstacle_name(*obstacle))
                });
                if d - margin <= TOUCH {
                    let at = contact_point(p, standing);
                    return Some((
                        movers[m].0.name.clone(),
                        self.obstacle_name(*obstacle),
                        start + t,
                        at,
                    ));
                }
                if body_speeds[m] > 0.0 {
                    dt = dt.min((d - margin) / body_speeds[m]);
                }
            }
            // Moving bodies against each other.
            for a in 0..movers.len() {
                for b in a + 1..movers.len() {
                    if !self.self_checked(movers[a].1, movers[b].1) {
                        continue;
                    }
                    let d = distance(&placed[a], &placed[b]);
                    note(d, &|| (movers[a].0.name.clone(), movers[b].0.name.clone()));
                    if d - margin <= TOUCH {
                        let at = contact_point(&placed[a], &placed[b]);
                        return Some((
                            movers[a].0.name.clone(),
                            movers[b].0.name.clone(),
                            start + t,
                            at,
                        ));
                    }
                    let v = body_speeds[a] + body_speeds[b];
                    if v > 0.0 {
                        dt = dt.min((d - margin) / v);
                    }
                }
            }
            if let (Some((d, what, other)), Some(nearest)) = (closest, nearest.as_deref_mut()) {
                record(nearest, step.task, d, what, other);
            }
            if t >= duration {
                return None;
            }
            t = (t + dt).min(duration);
        }
        // Grazing for longer than the measurements allow: not certified clear.
        Some((
            "the robot".into(),
            "what is near it".into(),
            start + t,
            [0.0; 3],
        ))
    }

    /// What stands during a step: the table and the parts not carried, with
    /// their poses.
    fn obstacles(&self) -> Vec<(Obstacle, Placed)> {
        let placed =
            |s: &shapes::Solid, pose| Placed::new(pose, s.shape.clone(), Some(s.hull.clone()));
        let mut out = Vec::new();
        if let Some(t) = &self.table {
            out.push((Obstacle::Table, placed(t, Isometry::identity())));
        }
        for (p, solid) in self.parts.iter().enumerate() {
            if let (Some(solid), Some(pose)) = (solid, self.part_pose(p)) {
                out.push((Obstacle::Part(p), placed(solid, pose)));
            }
        }
        out
    }

    /// Whether a moving body is checked against an obstacle during a step.
    fn checked(&self, step: &Step, role: Role, o: Obstacle) -> bool {
        match (role, o) {
            // The base stands on the table.
            (Role::Link(0), Obstacle::Table) => false,
            (Role::Gripper, Obstacle::Part(p)) => {
                step.kind == StepKind::Approach || self.task_part(step) != Some(p)
            }
            (Role::Carried, o) => !self.touching(step, o),
            _ => true,
        }
    }

    /// Whether the carried part touches `o` where the step starts or ends
    /// its contact: in its stock pose while grasped and lifted, in its goal
    /// while inserted, where a descent ends (a side insertion's start, on
    /// what the part slides along). A descent into what the part only meets
    /// in its goal is checked: it comes down beside the goal, not into it.
    fn touching(&self, step: &Step, o: Obstacle) -> bool {
        let Some(p) = step.carried else {
            return false;
        };
        let pose = match step.kind {
            StepKind::Grasp | StepKind::Lift => shapes::pose_iso(&self.model.parts[p.0].stock),
            StepKind::Insert => shapes::pose_iso(&self.scene.shapes[p.0].final_pose),
            StepKind::Descend => {
                let t = &step.target;
                let tool = Isometry::from_parts(
                    t.translation,
                    nalgebra::UnitQuaternion::from_rotation_matrix(&t.rotation),
                );
                tool * held(&self.scene.shapes[p.0].grasp.point)
            }
            _ => return false,
        };
        let (Some(solid), Some((other, at))) = (&self.parts[p.0], self.standing(o)) else {
            return false;
        };
        query::distance(&pose, &*solid.shape, &at, &*other.shape).is_ok_and(|d| d <= TOUCH)
    }

    fn standing(&self, o: Obstacle) -> Option<(&shapes::Solid, Isometry<f64>)> {
        match o {
            Obstacle::Table => self.table.as_ref().map(|t| (t, Isometry::identity())),
            Obstacle::Part(p) => self.parts[p].as_ref().zip(self.part_pose(p)),
        }
    }

    /// Whether two moving bodies are checked against each other.
    fn self_checked(&self, a: Role, b: Role) -> bool {
        let neighbours = |a: usize, b: usize| {
            let (lo, hi) = (a.min(b), a.max(b));
            hi - lo <= 2 || (lo + 1..hi).all(|r| self.slides[r])
        };
        match (a, b) {
            (Role::Link(a), Role::Link(b)) => !neighbours(a, b),
            (Role::Link(l), Role::Gripper) | (Role::Gripper, Role::Link(l)) => {
                !neighbours(l, self.last_rank)
            }
            (Role::Link(_), Role::Carried) | (Role::Carried, Role::Link(_)) => true,
            _ => false,
        }
    }

    /// The fastest each joint goes during a segment.
    fn speeds(&self, segment: &Segment) -> Vec<f64> {
        let joints = &self.model.robot.joints;
        match &segment.motion {
            Motion::Dwell => vec![0.0; joints.len()],
            Motion::Planned(legs) => (0..joints.len())
                .map(|k| {
                    legs.iter()
                        .map(|l| l.profile.peak_speed() * (l.to[k] - l.from[k]).abs())
                        .fold(0.0, f64::max)
                })
                .collect(),
            Motion::Joint { profiles } => profiles.iter().map(|p| p.peak_speed()).collect(),
            Motion::Path { timed, start } => timed
                .peak_speeds(*start, start + segment.duration)
                .iter()
                .zip(joints)
                .map(|(v, j)| v.min(j.vmax))
                .collect(),
            // Along a line: the steepest rate of each joint between the
            // line's nodes (at most 1 mm apart), with half again for what
            // lies between them, times the line's top speed; never above
            // the joint's limit, which the validator holds every sample to.
            Motion::Linear(line) => {
                let n = line.nodes.len().saturating_sub(1).max(1);
                let du = line.length() / n as f64;
                let top = line.timing.peak_speed();
                (0..joints.len())
                    .map(|k| {
                        let rate = line
                            .nodes
                            .windows(2)
                            .map(|w| (w[1][k] - w[0][k]).abs() / du.max(1e-12))
                            .fold(0.0, f64::max);
                        (1.5 * rate * top).min(joints[k].vmax)
                    })
                    .collect()
            }
        }
    }
}

/// The gripper's shape, its body fitted to the widest part grasped where
/// the program gives none.
pub fn gripper_shape(model: &Model, scene: &Scene) -> GripperShape {
    let widest = scene
        .shapes
        .iter()
        .map(|s| s.grasp.width)
        .fold(0.0, f64::max);
    model
        .gripper
        .shape
        .fitted_to(widest + 2.0 * OPEN_GAP, model.gripper.opening.1)
}

/// The part of a step's task (the last task's for the return home).
fn task_part(model: &Model, step: &Step) -> Option<usize> {
    let tasks = &model.program.tasks;
    step.task
        .map_or(tasks.last(), |t| tasks.get(t))
        .map(|t| t.part.0)
}

/// How the gripper's jaws stand in a step: closed on the task's part, or
/// open a little wider ([`OPEN_GAP`] each side, at most the opening), across
/// its narrower side; the fingertips reach at most half its height down.
pub fn jaws(model: &Model, scene: &Scene, shape: &GripperShape, step: &Step, closed: bool) -> Jaws {
    jaws_of(model, scene, shape, task_part(model, step), closed)
}

/// The jaws on `part` (none: open as wide as they go).
fn jaws_of(
    model: &Model,
    scene: &Scene,
    shape: &GripperShape,
    part: Option<usize>,
    closed: bool,
) -> Jaws {
    let opening = model.gripper.opening.1;
    match part {
        None => Jaws {
            gap: opening,
            along_x: true,
            reach: shape.reach,
        },
        Some(p) => {
            let s = &scene.shapes[p];
            let along_x = s
                .local
                .bounds()
                .is_none_or(|b| b.max[0] - b.min[0] <= b.max[1] - b.min[1]);
            let open = (s.grasp.width + 2.0 * OPEN_GAP).min(opening);
            Jaws {
                gap: if closed {
                    s.grasp.width
                } else {
                    open.max(s.grasp.width)
                },
                along_x,
                reach: shape.reach.min(s.grasp.hang / 2.0),
            }
        }
    }
}

/// The pose of a carried part in the tool frame: the tool's z points down
/// into the part, its grasp point at the tool point.
fn held(grasp: &[f64; 3]) -> Isometry<f64> {
    // The tool frame is Rot(z, yaw)·Rot(x, π) of the part's frame at its
    // grasp point: the part is Rot(x, π)⁻¹ of the tool, shifted by −grasp.
    let flip = Isometry::rotation(Vector3::x() * std::f64::consts::PI);
    flip * Isometry::translation(-grasp[0], -grasp[1], -grasp[2])
}

/// The distance of two placed bodies, or a lower bound of it where they are
/// not near: their boxes' distance beyond [`FAR`], their hulls' beyond
/// [`NEAR`]; else parry's exact one.
fn distance(a: &Placed, b: &Placed) -> f64 {
    let gap = (0..3)
        .map(|k| {
            (a.aabb.mins[k] - b.aabb.maxs[k])
                .max(b.aabb.mins[k] - a.aabb.maxs[k])
                .max(0.0)
        })
        .map(|g| g * g)
        .sum::<f64>()
        .sqrt();
    if gap > FAR {
        return gap;
    }
    let exact = |sa: &SharedShape, sb: &SharedShape| {
        query::distance(&a.pose, &**sa, &b.pose, &**sb).unwrap_or(gap)
    };
    if a.hull.is_some() || b.hull.is_some() {
        let hulls = exact(
            a.hull.as_ref().unwrap_or(&a.shape),
            b.hull.as_ref().unwrap_or(&b.shape),
        );
        if hulls > NEAR {
            return hulls;
        }
    }
    exact(&a.shape, &b.shape)
}

/// Where two bodies meet: the middle of their nearest points (or deepest,
/// where they overlap), else of the box their boxes share.
fn contact_point(a: &Placed, b: &Placed) -> [f64; 3] {
    match query::contact(&a.pose, &*a.shape, &b.pose, &*b.shape, 1e-3) {
        Ok(Some(c)) => [0, 1, 2].map(|k| 0.5 * (c.point1[k] + c.point2[k])),
        _ => middle(&a.aabb, &b.aabb),
    }
}

/// The middle of the box two boxes share.
fn middle(a: &Aabb, b: &Aabb) -> [f64; 3] {
    [0, 1, 2].map(|k| 0.5 * (a.mins[k].max(b.mins[k]) + a.maxs[k].min(b.maxs[k])))
}

fn record(nearest: &mut Vec<Nearest>, task: Option<usize>, d: f64, what: String, other: String) {
    match nearest.last_mut() {
        Some(n) if n.task == task => {
            if d < n.distance {
                *n = Nearest {
                    task,
                    distance: d,
                    what,
                    other,
                };
            }
        }
        _ => nearest.push(Nearest {
            task,
            distance: d,
            what,
            other,
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The checker of a shipped example and its compiled trajectory.
    fn example(name: &str) -> (Model, Scene, Trajectory) {
        let path = format!("{}/examples/{name}.asm", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(path).expect("readable");
        let source = crate::SourceFile::new(name, text);
        let Ok((model, scene, _)) = crate::checked_program(&source, "a test") else {
            panic!("{name} checks");
        };
        let Ok(compiled) = super::super::lower(&model, &scene) else {
            panic!("{name} compiles");
        };
        (model, scene, compiled.trajectory)
    }

    #[test]
    fn a_wrist_folded_onto_the_base_is_a_self_collision() {
        // The UR5e's upper arm straight up (shoulder −90°), the elbow folded
        // 160° and wrist 2 at 180° turn the wrist, and the gripper on it,
        // back into the base's column.
        let (model, scene, trajectory) = example("ur5e-pendulum");
        let world = World::new(&model, &scene);
        let c = Checker::new(&world, &trajectory, &Start::program(&model));
        let q = [0.0, -90.0f64, 160.0, 0.0, 180.0, 0.0].map(f64::to_radians);
        let hit = c.sweep(
            &trajectory.steps[0],
            false,
            &Sweep::Still(&q),
            0.0,
            0.0,
            None,
        );
        let (what, other, _, _) = hit.expect("a self-collision");
        // The gripper on the wrist is the first body the check names.
        assert_eq!((what.as_str(), other.as_str()), ("Grip/body", "Arm/base"));
        // At home the arm is clear of itself.
        let home = model.robot.home.clone();
        let free = c.sweep(
            &trajectory.steps[0],
            false,
            &Sweep::Still(&home),
            0.0,
            0.0,
            None,
        );
        assert_eq!(free, None);
    }

    #[test]
    fn neighbours_are_within_two_links_or_joined_by_slides() {
        // The thesis robot: column, arm (a slide), quill (a slide), and the
        // gripper on the quill: no pair of them is checked.
        let (model, scene, trajectory) = example("sample4");
        let world = World::new(&model, &scene);
        let c = Checker::new(&world, &trajectory, &Start::program(&model));
        assert_eq!(c.ranks, [0, 1, 2]);
        assert_eq!(c.slides[..3], [false, true, true]);
        assert!(!c.self_checked(Role::Link(0), Role::Gripper));
        // The UR5e: the base's column and the wrist's links are three apart.
        let (model, scene, trajectory) = example("ur5e-pendulum");
        let world = World::new(&model, &scene);
        let c = Checker::new(&world, &trajectory, &Start::program(&model));
        assert!(c.self_checked(Role::Link(0), Role::Link(3)));
        assert!(!c.self_checked(Role::Link(2), Role::Link(4)));
        assert!(c.self_checked(Role::Link(2), Role::Gripper));
        assert!(!c.self_checked(Role::Link(3), Role::Gripper));
    }

    #[test]
    fn a_held_part_hangs_below_the_tool() {
        // A part whose grasp point is (10, 20, 30) mm: at the tool point the
        // grasp point; 30 mm down the tool's z, the part's origin's height.
        let h = held(&[0.01, 0.02, 0.03]);
        let g = h * parry3d_f64::math::Point::new(0.01, 0.02, 0.03);
        assert!(g.coords.norm() < 1e-15);
        let origin = h * parry3d_f64::math::Point::origin();
        assert!((origin.z - 0.03).abs() < 1e-15);
    }
}
