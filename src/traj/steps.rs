//! The motion steps of a program (thesis §4.4): what the robot will do, as
//! tool poses, before any joint value is known.
//!
//! - `pick`: approach above the stock pose at the clearance height, descend,
//!   grasp, lift;
//! - `move`: through the taught via points (joint-interpolated; the last leg a
//!   straight line with `linear`);
//! - `rotate`: the wrist turns the part in place;
//! - `place`: approach above the goal (or beside it, for side insertion),
//!   descend, insert — the last 10 mm slowly `with compliance` —, release,
//!   withdraw (side insertion), retreat;
//! - then home.
//!
//! The clearance height is computed from the solids present at that moment
//! (the table, the parts still in stock, the parts placed so far), so that a
//! re-ordered program stays clear. Building the steps needs no kinematics:
//! [`super::lower()`] turns them into joint motion.

use super::error::KinError;
use crate::geom::Scene;
use crate::kin::{self, Frame, ToolPose};
use crate::sema::model::{Axis, Model, OpKind, PartId, Placement, Pose, Task};
use crate::syntax::Span;
use crate::syntax::ast::Dim;

/// How far above the highest solid present the carried part (or the empty
/// gripper) travels, m, over the cell's `clearance`.
pub const CLEARANCE: f64 = 0.02;
/// How far from the goal a side insertion starts, m.
pub const SIDE_APPROACH: f64 = 0.05;
/// The last stretch of a compliant insertion, m.
pub const COMPLIANT_STRETCH: f64 = 0.01;
/// The speed of a compliant insertion, as a fraction of the joint limits.
pub const COMPLIANT_SCALE: f64 = 0.25;

/// What a step does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepKind {
    /// To above (or beside) where the gripper works next, at the clearance height.
    Approach,
    /// Down to the part, or to where an insertion starts.
    Descend,
    /// The gripper closes.
    Grasp,
    /// Up from the stock to the clearance height.
    Lift,
    /// Through a taught via point.
    Via,
    /// To a `move`'s goal.
    Transfer,
    /// The wrist turns the part in place.
    Rotate,
    /// Into the goal along the insertion direction.
    Insert,
    /// The gripper opens.
    Release,
    /// Back out along the insertion direction (side insertion).
    Withdraw,
    /// Up from the placed part to the clearance height.
    Retreat,
    /// Back to the robot's home joint values.
    Home,
}

/// What a step's time is spent on, in the cycle report.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Activity {
    /// Free motion between stations: the approaches, vias, transfers,
    /// turns of the wrist and the return home.
    Travel,
    /// The straight descents to a grasp or to an insertion's start.
    Approach,
    /// The insertions.
    Insert,
    /// The straight lifts, withdrawals and retreats.
    Depart,
    /// The gripper closing and opening.
    Gripper,
}

impl Activity {
    pub const ALL: [Activity; 5] = [
        Activity::Travel,
        Activity::Approach,
        Activity::Insert,
        Activity::Depart,
        Activity::Gripper,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Activity::Travel => "travel",
            Activity::Approach => "approach",
            Activity::Insert => "insert",
            Activity::Depart => "depart",
            Activity::Gripper => "gripper",
        }
    }
}

impl StepKind {
    /// What the step's time is spent on.
    pub fn activity(self) -> Activity {
        match self {
            StepKind::Approach
            | StepKind::Via
            | StepKind::Transfer
            | StepKind::Rotate
            | StepKind::Home => Activity::Travel,
            StepKind::Descend => Activity::Approach,
            StepKind::Insert => Activity::Insert,
            StepKind::Lift | StepKind::Withdraw | StepKind::Retreat => Activity::Depart,
            StepKind::Grasp | StepKind::Release => Activity::Gripper,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            StepKind::Approach => "approach",
            StepKind::Descend => "descend",
            StepKind::Grasp => "grasp",
            StepKind::Lift => "lift",
            StepKind::Via => "via",
            StepKind::Transfer => "transfer",
            StepKind::Rotate => "rotate",
            StepKind::Insert => "insert",
            StepKind::Release => "release",
            StepKind::Withdraw => "withdraw",
            StepKind::Retreat => "retreat",
            StepKind::Home => "home",
        }
    }
}

/// How the tool gets to a step's target.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PathKind {
    /// Every joint along its own time-optimal profile, synchronized.
    Joint,
    /// The tool point along a straight line, the joints' limits scaled by `scale`.
    Linear { scale: f64 },
    /// Standing still for `seconds` (the gripper closing or opening).
    Dwell { seconds: f64 },
    /// A joint move to the robot's home joint values.
    Home,
}

/// What the gripper does at a step, to which part.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GripperEvent {
    /// It closes on the part: the part leaves its stock.
    Close(PartId),
    /// It opens: the part stays where it is placed.
    Open(PartId),
}

/// One motion step.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    /// The task (its index in the program) and the operation (its index in
    /// the task) the step belongs to; `None` for the return home.
    pub task: Option<usize>,
    pub op: Option<usize>,
    /// The operation's span (the program's for the return home).
    pub span: Span,
    pub kind: StepKind,
    /// Where the tool frame ends the step.
    pub target: Frame,
    pub path: PathKind,
    /// The fraction of the joints' limits the step keeps to (its operation's
    /// `speed`; 1 when none is written).
    pub speed: f64,
    /// The radius, m, within which the tool rounds the step's end instead of
    /// stopping there (a via point's `blend`); 0: it stops.
    pub blend: f64,
    /// The part in the gripper during the step.
    pub carried: Option<PartId>,
    pub gripper: Option<GripperEvent>,
    /// How far the jaws stand apart at the step's end, m: the carried part's
    /// width, or the gripper's full opening.
    pub jaws: f64,
    /// The task's label (`home` for the return home), as the trajectory files
    /// name it.
    pub task_label: String,
    /// The step as the trajectory files name it: `pick P1: approach`.
    pub label: String,
}

/// The steps of a program, up to the first operation that cannot be done.
pub struct Steps {
    pub steps: Vec<Step>,
    /// Why the operation after the last step cannot be done, if one cannot.
    pub failure: Option<KinError>,
}

/// The steps of a checked program whose scene is built.
pub fn plan(model: &Model, scene: &Scene) -> Steps {
    let mut steps = Vec::new();
    let mut placed = vec![false; model.parts.len()];
    let mut tool = kin::tool_pose(&model.robot, &model.robot.home);
    for (t, task) in model.program.tasks.iter().enumerate() {
        let mut b = Builder::new(model, scene, &placed, tool);
        let done = b.task(t, task);
        tool = b.tool;
        steps.append(&mut b.steps);
        if let Err(failure) = done {
            return Steps {
                steps,
                failure: Some(*failure),
            };
        }
        placed[task.part.0] = true;
    }
    steps.push(home(model));
    Steps {
        steps,
        failure: None,
    }
}

/// The steps of task `t` (its index in the program), `task` (the program's,
/// or one with operations left out), where the parts `placed` are placed,
/// the others in stock, and the tool is at `tool`: the steps up to the first
/// operation that cannot be done, and where they leave the tool.
pub fn task(
    model: &Model,
    scene: &Scene,
    placed: &[bool],
    tool: ToolPose,
    t: usize,
    task: &Task,
) -> (Steps, ToolPose) {
    let mut b = Builder::new(model, scene, placed, tool);
    let failure = b.task(t, task).err().map(|e| *e);
    (
        Steps {
            steps: b.steps,
            failure,
        },
        b.tool,
    )
}

/// The return home.
pub fn home(model: &Model) -> Step {
    Step {
        task: None,
        op: None,
        span: model.program.span,
        kind: StepKind::Home,
        target: kin::tool_pose(&model.robot, &model.robot.home).frame(),
        path: PathKind::Home,
        speed: 1.0,
        blend: 0.0,
        carried: None,
        gripper: None,
        jaws: model.gripper.opening.1,
        task_label: "home".into(),
        label: "return home".into(),
    }
}

struct Builder<'a> {
    model: &'a Model,
    scene: &'a Scene,
    /// The top of each part where it is now (in stock, or placed); none
    /// while carried (or for an empty solid).
    top: Tops,
    /// Where the last step leaves the tool.
    tool: ToolPose,
    /// The part in the gripper and its yaw.
    carried: Option<(usize, f64)>,
    steps: Vec<Step>,
    task: Option<usize>,
    op: Option<usize>,
    span: Span,
    /// The fraction of the limits the current operation keeps to.
    speed: f64,
    task_label: String,
}

impl<'a> Builder<'a> {
    /// A builder where the parts `placed` are placed, the others in stock,
    /// and the tool is at `tool`.
    fn new(model: &'a Model, scene: &'a Scene, placed: &[bool], tool: ToolPose) -> Builder<'a> {
        let tops: Vec<Option<f64>> = scene
            .shapes
            .iter()
            .zip(&model.parts)
            .enumerate()
            .map(|(p, (s, part))| {
                if placed[p] {
                    scene.parts[p].bounds().map(|b| b.max[2])
                } else {
                    s.local.bounds().map(|b| b.max[2] + part.stock.position[2])
                }
            })
            .collect();
        Builder {
            model,
            scene,
            top: Tops::new(&tops),
            tool,
            carried: None,
            steps: Vec::new(),
            task: None,
            op: None,
            span: model.program.span,
            speed: 1.0,
            task_label: String::new(),
        }
    }

    /// The steps of task `t`, up to its first operation that cannot be done.
    fn task(&mut self, t: usize, task: &Task) -> Result<(), Box<KinError>> {
        self.task = Some(t);
        self.task_label = task.label.clone();
        for (o, op) in task.ops.iter().enumerate() {
            self.op = Some(o);
            self.span = op.span;
            self.speed = op.speed;
            self.operation(task, &op.kind)?;
        }
        Ok(())
    }

    fn name(&self, part: usize) -> &str {
        &self.model.parts[part].name
    }

    /// The tool pose that holds `part` at `pose`.
    fn tool_for(&self, part: usize, pose: &Pose) -> ToolPose {
        ToolPose {
            position: self.scene.shapes[part].grasp_at(pose),
            yaw: pose.yaw,
        }
    }

    /// The height the tool travels at: above everything present, with the
    /// carried part's full height below it.
    fn travel_height(&self) -> f64 {
        let top = self
            .scene
            .table
            .bounds()
            .map_or(self.top.highest(), |b| b.max[2].max(self.top.highest()));
        let hang = self
            .carried
            .map_or(0.0, |(p, _)| self.scene.shapes[p].grasp.hang);
        top + hang + CLEARANCE + self.model.clearance
    }

    fn push(&mut self, kind: StepKind, target: ToolPose, path: PathKind, label: String) {
        self.push_event(kind, target, path, label, None);
    }

    fn push_event(
        &mut self,
        kind: StepKind,
        target: ToolPose,
        path: PathKind,
        label: String,
        gripper: Option<GripperEvent>,
    ) {
        self.tool = target;
        self.steps.push(Step {
            task: self.task,
            op: self.op,
            span: self.span,
            kind,
            target: target.frame(),
            path,
            speed: self.speed,
            blend: 0.0,
            carried: self.carried.map(|(p, _)| PartId(p)),
            gripper,
            jaws: self.carried.map_or(self.model.gripper.opening.1, |(p, _)| {
                self.scene.shapes[p].grasp.width
            }),
            task_label: self.task_label.clone(),
            label,
        });
    }

    /// The steps of one operation, or why it cannot be done.
    fn operation(&mut self, task: &Task, op: &OpKind) -> Result<(), Box<KinError>> {
        let part = task.part.0;
        match op {
            OpKind::Pick { approach, depart } => self.pick(part, *approach, *depart),
            OpKind::Move {
                via,
                to,
                linear,
                blend,
            } => {
                let blend = blend.unwrap_or(self.model.program.blend);
                self.transfer(part, via, to, *linear, blend);
                Ok(())
            }
            OpKind::Rotate { angle, axis } => self.rotate(part, *angle, *axis),
            OpKind::Place => self.place(part, &task.placement),
        }
    }

    /// Approach above the stock, descend, grasp, lift: straight down from and
    /// up to the travel height, or the `approach` and `depart` distances.
    fn pick(
        &mut self,
        part: usize,
        approach: Option<f64>,
        depart: Option<f64>,
    ) -> Result<(), Box<KinError>> {
        let name = self.name(part).to_string();
        let stock = self.model.parts[part].stock;
        let opening = self.model.gripper.opening.1;
        let width = self.scene.shapes[part].grasp.width;
        if width > opening + 1e-12 {
            return Err(Box::new(KinError::TooWide {
                part: name,
                width: super::lower::mm(width),
                opening: super::lower::mm(opening),
                span: self.span,
            }));
        }
        let grasp = self.tool_for(part, &stock);
        let step = |s: &str| format!("pick {name}: {s}");
        let high = match approach {
            Some(d) => grasp.position[2] + d,
            None => self.travel_height().max(grasp.position[2]),
        };
        self.push(
            StepKind::Approach,
            lifted(grasp, high),
            PathKind::Joint,
            step("approach"),
        );
        self.push(StepKind::Descend, grasp, LINE, step("descend"));
        self.top.set(part, None);
        self.carried = Some((part, stock.yaw));
        let dwell = PathKind::Dwell {
            seconds: self.model.gripper.actuation,
        };
        let close = Some(GripperEvent::Close(PartId(part)));
        self.push_event(StepKind::Grasp, grasp, dwell, step("grasp"), close);
        let high = match depart {
            Some(d) => grasp.position[2] + d,
            None => self.travel_height().max(grasp.position[2]),
        };
        self.push(StepKind::Lift, lifted(grasp, high), LINE, step("lift"));
        Ok(())
    }

    /// Through the via points (at the yaw the part is held at, each rounded
    /// within `blend`) to the goal.
    fn transfer(&mut self, part: usize, via: &[[f64; 3]], to: &Pose, linear: bool, blend: f64) {
        let yaw = self.carried.map_or(to.yaw, |(_, y)| y);
        let step = format!("move {}", self.name(part));
        for p in via {
            let tool = self.tool_for(part, &Pose { position: *p, yaw });
            self.push(StepKind::Via, tool, PathKind::Joint, format!("{step}: via"));
            if let Some(s) = self.steps.last_mut() {
                s.blend = blend;
            }
        }
        let tool = self.tool_for(part, to);
        let path = if linear { LINE } else { PathKind::Joint };
        self.push(StepKind::Transfer, tool, path, step);
    }

    /// The wrist turns in place; only turns about z keep the part upright.
    fn rotate(&mut self, part: usize, angle: f64, axis: Axis) -> Result<(), Box<KinError>> {
        let name = self.name(part).to_string();
        if axis.dim != Dim::Z {
            return Err(Box::new(KinError::Tilt {
                part: name,
                axis: axis.to_string(),
                span: self.span,
            }));
        }
        let turn = if axis.negative { -angle } else { angle };
        if let Some((p, y)) = &mut self.carried
            && *p == part
        {
            *y += turn;
        }
        let now = self.tool;
        let turned = ToolPose {
            yaw: now.yaw + turn,
            ..now
        };
        self.push(
            StepKind::Rotate,
            turned,
            PathKind::Joint,
            format!("rotate {name}"),
        );
        Ok(())
    }

    /// Approach above the goal (or the side start), descend, insert, release,
    /// withdraw (side insertion), retreat.
    fn place(&mut self, part: usize, placement: &Placement) -> Result<(), Box<KinError>> {
        let name = self.name(part).to_string();
        let (along, compliance) = (placement.along, placement.compliance);
        if along.dim == Dim::Z && !along.negative {
            return Err(Box::new(KinError::FromBelow {
                part: name,
                span: self.span,
            }));
        }
        let goal = self.tool_for(part, &placement.at);
        let step = |s: &str| format!("place {name}: {s}");
        let scale = if compliance { COMPLIANT_SCALE } else { 1.0 };
        let back = along.vector().map(|v| -v);
        let side = along.dim != Dim::Z;
        let start = if side {
            let d = placement.from.unwrap_or(SIDE_APPROACH);
            ToolPose {
                position: [0, 1, 2].map(|k| goal.position[k] + back[k] * d),
                ..goal
            }
        } else {
            goal
        };
        // From above: the straight insertion starts at the travel height, or
        // `from` above the goal, which the gripper reaches in free motion.
        let high = match placement.from {
            Some(d) if !side => goal.position[2] + d,
            _ => self.travel_height().max(start.position[2]),
        };
        self.push(
            StepKind::Approach,
            lifted(start, high),
            PathKind::Joint,
            step("approach"),
        );
        if side {
            self.push(StepKind::Descend, start, LINE, step("descend"));
        } else if compliance && high - goal.position[2] > COMPLIANT_STRETCH {
            let stretch = lifted(goal, goal.position[2] + COMPLIANT_STRETCH);
            self.push(StepKind::Descend, stretch, LINE, step("descend"));
        }
        let insert = PathKind::Linear { scale };
        self.push(StepKind::Insert, goal, insert, step("insert"));
        self.carried = None;
        let dwell = PathKind::Dwell {
            seconds: self.model.gripper.actuation,
        };
        let open = Some(GripperEvent::Open(PartId(part)));
        self.push_event(StepKind::Release, goal, dwell, step("release"), open);
        self.top
            .set(part, self.scene.parts[part].bounds().map(|b| b.max[2]));
        if side {
            self.push(StepKind::Withdraw, start, LINE, step("withdraw"));
        }
        let now = self.tool;
        let high = match placement.depart {
            Some(d) => now.position[2] + d,
            None => self.travel_height().max(now.position[2]),
        };
        self.push(StepKind::Retreat, lifted(now, high), LINE, step("retreat"));
        Ok(())
    }
}

/// A straight line at the joints' full limits.
const LINE: PathKind = PathKind::Linear { scale: 1.0 };

/// The tops of the parts, and the highest of them, kept as they change: a
/// tree of maxima over the parts (each change and the query O(log n)).
struct Tops {
    leaves: usize,
    tree: Vec<f64>,
}

impl Tops {
    fn new(tops: &[Option<f64>]) -> Tops {
        let leaves = tops.len().next_power_of_two();
        let mut t = Tops {
            leaves,
            tree: vec![f64::NEG_INFINITY; 2 * leaves],
        };
        for (i, top) in tops.iter().enumerate() {
            t.tree[leaves + i] = top.unwrap_or(f64::NEG_INFINITY);
        }
        for i in (1..leaves).rev() {
            t.tree[i] = t.tree[2 * i].max(t.tree[2 * i + 1]);
        }
        t
    }

    fn set(&mut self, part: usize, top: Option<f64>) {
        let mut i = self.leaves + part;
        self.tree[i] = top.unwrap_or(f64::NEG_INFINITY);
        while i > 1 {
            i /= 2;
            self.tree[i] = self.tree[2 * i].max(self.tree[2 * i + 1]);
        }
    }

    /// The highest top (−∞ for none).
    fn highest(&self) -> f64 {
        self.tree.get(1).copied().unwrap_or(f64::NEG_INFINITY)
    }
}

fn lifted(pose: ToolPose, z: f64) -> ToolPose {
    ToolPose {
        position: [pose.position[0], pose.position[1], z],
        ..pose
    }
}
