//! The collision pass: along every segment that carries a part, the part
//! must not meet the table or any part present (in stock or placed) at
//! that moment.

use super::steps::{GripperEvent, PathKind};
use super::{Segment, Trajectory};
use crate::geom::Scene;
use crate::geom::query::{Pieces, first_contact_pieces};
use crate::geom::stack::Aabb;
use crate::geom::{Stack, build};
use crate::kin;
use crate::sema::model::{Model, PartId, Pose};

/// What a carried part meets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Obstacle {
    Table,
    Part(PartId),
}

/// A collision, as data: which step, which part, what it meets and where.
#[derive(Clone, Debug, PartialEq)]
pub struct Collision {
    /// The index of the step (in [`Trajectory::steps`]).
    pub step: usize,
    /// Its task and operation (indices in the program and the task).
    pub task: usize,
    pub op: usize,
    pub carried: PartId,
    pub other: Obstacle,
    /// The carried part's position (its frame's origin) where it meets, m.
    pub at: [f64; 3],
}

/// The first collision along the segments, in time order, if any.
pub fn first_collision(model: &Model, scene: &Scene, trajectory: &Trajectory) -> Option<Collision> {
    let mut c = Checker::new(model, scene);
    let mut segments = trajectory.segments.iter().peekable();
    for (index, step) in trajectory.steps.iter().enumerate() {
        if let Some(segment) = segments.next_if(|s| s.step == index)
            && let Some(part) = step.carried
            && !matches!(step.path, PathKind::Dwell { .. })
            && let Some((other, at)) = c.along(trajectory, segment, part)
        {
            return Some(Collision {
                step: index,
                task: step.task.unwrap_or(0),
                op: step.op.unwrap_or(0),
                carried: part,
                other,
                at,
            });
        }
        match step.gripper {
            Some(GripperEvent::Close(part)) => c.state[part.0] = State::Carried,
            Some(GripperEvent::Open(part)) => c.state[part.0] = State::Placed,
            None => {}
        }
    }
    None
}

/// Where a part is.
#[derive(Clone, Copy, PartialEq)]
enum State {
    InStock,
    Carried,
    Placed,
}

/// A solid the carried part must miss, cut into convex pieces when first needed.
struct Solid {
    stack: Stack,
    bounds: Option<Aabb>,
    pieces: Option<Pieces>,
}

impl Solid {
    fn new(stack: Stack) -> Solid {
        Solid {
            bounds: stack.bounds(),
            stack,
            pieces: None,
        }
    }

    fn pieces(&mut self) -> &Pieces {
        self.pieces.get_or_insert_with(|| Pieces::new(&self.stack))
    }
}

struct Checker<'a> {
    scene: &'a Scene,
    /// Each part in its own frame, cut into convex pieces.
    pieces: Vec<Pieces>,
    state: Vec<State>,
    table: Solid,
    /// Each part in its stock pose, and in its final pose.
    in_stock: Vec<Solid>,
    placed: Vec<Solid>,
    /// Every part's two solids, `(min x, part, placed?)`, by their least x;
    /// and the widest of them in x: the solids whose boxes can meet a box
    /// are a window of this list.
    by_x: Vec<(f64, usize, bool)>,
    widest: f64,
}

fn meets(a: &Aabb, b: &Aabb) -> bool {
    (0..3).all(|k| a.min[k] < b.max[k] && b.min[k] < a.max[k])
}

impl<'a> Checker<'a> {
    fn new(model: &Model, scene: &'a Scene) -> Checker<'a> {
        Checker {
            scene,
            pieces: scene.shapes.iter().map(|s| Pieces::new(&s.local)).collect(),
            state: vec![State::InStock; model.parts.len()],
            table: Solid::new(scene.table.clone()),
            in_stock: model
                .parts
                .iter()
                .zip(&scene.shapes)
                .map(|(p, s)| Solid::new(build::placed(&s.local, &p.stock)))
                .collect(),
            placed: scene.parts.iter().cloned().map(Solid::new).collect(),
            by_x: Vec::new(),
            widest: 0.0,
        }
        .indexed()
    }

    fn indexed(mut self) -> Self {
        for (placed, solids) in [(false, &self.in_stock), (true, &self.placed)] {
            for (i, s) in solids.iter().enumerate() {
                if let Some(b) = s.bounds {
                    self.by_x.push((b.min[0], i, placed));
                    self.widest = self.widest.max(b.max[0] - b.min[0]);
                }
            }
        }
        self.by_x.sort_by(|a, b| a.0.total_cmp(&b.0));
        self
    }

    /// The solid of what is present, in the order they are tested: the
    /// table, then the parts in the taught order.
    fn solid(&mut self, other: Obstacle) -> &mut Solid {
        match other {
            Obstacle::Table => &mut self.table,
            Obstacle::Part(p) if self.state[p.0] == State::Placed => &mut self.placed[p.0],
            Obstacle::Part(p) => &mut self.in_stock[p.0],
        }
    }

    /// What is present and whose box meets `swept`, in testing order (the
    /// table, then the parts in the taught order).
    fn near(&self, swept: &Aabb) -> Vec<Obstacle> {
        let table = self.table.bounds.is_some_and(|b| meets(swept, &b));
        let first = self
            .by_x
            .partition_point(|e| e.0 <= swept.min[0] - self.widest);
        let mut parts: Vec<usize> = self.by_x[first..]
            .iter()
            .take_while(|e| e.0 < swept.max[0])
            .filter(|&&(_, i, placed)| {
                let solid = match (self.state[i], placed) {
                    (State::InStock, false) => &self.in_stock[i],
                    (State::Placed, true) => &self.placed[i],
                    _ => return false,
                };
                solid.bounds.is_some_and(|b| meets(swept, &b))
            })
            .map(|&(_, i, _)| i)
            .collect();
        parts.sort_unstable();
        let parts = parts.into_iter().map(|i| Obstacle::Part(PartId(i)));
        table
            .then_some(Obstacle::Table)
            .into_iter()
            .chain(parts)
            .collect()
    }

    /// What `part` meets first along `segment`, and where.
    fn along(
        &mut self,
        trajectory: &Trajectory,
        segment: &Segment,
        part: PartId,
    ) -> Option<(Obstacle, [f64; 3])> {
        let robot = &trajectory.robot;
        let one = Trajectory {
            robot: robot.clone(),
            steps: Vec::new(),
            segments: vec![segment.clone()],
        };
        let duration = segment.duration;
        let samples = ((duration * 50.0).ceil() as usize).clamp(2, 200);
        let shape = &self.scene.shapes[part.0];
        let poses: Vec<Pose> = (0..=samples)
            .map(|i| {
                let (q, _, _) = one.state(0, duration * i as f64 / samples as f64);
                let tool = kin::tool_pose(robot, &q);
                shape.held_at(tool.position, tool.yaw)
            })
            .collect();
        let carried = &self.pieces[part.0];
        // The boxes of the part from each sample to the next (at the first
        // sample, the pose itself); the obstacles near the whole segment.
        let swept: Vec<Option<Aabb>> = poses
            .iter()
            .enumerate()
            .map(|(i, pose)| {
                let from = &poses[i.saturating_sub(1)];
                let (a, b) = (carried.placed_bounds(from)?, carried.placed_bounds(pose)?);
                Some(Aabb {
                    min: [0, 1, 2].map(|k| a.min[k].min(b.min[k])),
                    max: [0, 1, 2].map(|k| a.max[k].max(b.max[k])),
                })
            })
            .collect();
        let whole = swept.iter().flatten().copied().reduce(|a, b| Aabb {
            min: [0, 1, 2].map(|k| a.min[k].min(b.min[k])),
            max: [0, 1, 2].map(|k| a.max[k].max(b.max[k])),
        })?;
        let candidates = self.near(&whole);
        if candidates.is_empty() {
            return None;
        }
        for (i, pose) in poses.iter().enumerate() {
            // From the last sample to this one as a straight piece (at the
            // last sample's yaw); the pose here as it is.
            let from = &poses[i.saturating_sub(1)];
            let Some(swept) = swept[i] else {
                continue;
            };
            let mut near = candidates
                .iter()
                .copied()
                .filter(|&o| self.solid(o).bounds.is_some_and(|b| meets(&swept, &b)))
                .peekable();
            if near.peek().is_none() {
                continue;
            }
            let near: Vec<Obstacle> = near.collect();
            let carried = &self.pieces[part.0];
            let moving = carried.placed(from);
            let here = carried.placed(pose);
            let motion = [0, 1, 2].map(|k| pose.position[k] - from.position[k]);
            for other in near {
                let solid = self.solid(other).pieces();
                if first_contact_pieces(&moving, solid, motion).is_some()
                    || first_contact_pieces(&here, solid, [0.0; 3]).is_some()
                {
                    return Some((other, pose.position));
                }
            }
        }
        None
    }
}
