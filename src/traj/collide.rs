//! The collision pass: along every segment that carries a part, the part
//! must not meet the table or any part present (in stock or placed) at
//! that moment.

use super::steps::{GripperEvent, PathKind};
use super::{Segment, Trajectory};
use crate::geom::Scene;
use crate::geom::query::{Pieces, first_contact_pieces};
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
    let mut c = Checker {
        scene,
        pieces: scene.shapes.iter().map(|s| Pieces::new(&s.local)).collect(),
        present: model
            .parts
            .iter()
            .zip(&scene.shapes)
            .map(|(p, s)| Some(build::placed(&s.local, &p.stock)))
            .collect(),
        obstacles: None,
    };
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
            Some(GripperEvent::Close(part)) => c.present[part.0] = None,
            Some(GripperEvent::Open(part)) => c.present[part.0] = Some(scene.parts[part.0].clone()),
            None => continue,
        }
        c.obstacles = None;
    }
    None
}

struct Checker<'a> {
    scene: &'a Scene,
    /// Each part in its own frame, cut into convex pieces.
    pieces: Vec<Pieces>,
    /// Each part where it is now: in stock, or placed; `None` while carried.
    present: Vec<Option<Stack>>,
    /// The pieces of what is present, cut once until a part leaves or arrives.
    obstacles: Option<Vec<(Obstacle, Pieces)>>,
}

impl Checker<'_> {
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
        self.obstacles();
        let obstacles = self.obstacles.as_deref().unwrap_or_default();
        let carried = &self.pieces[part.0];
        let mut previous: Option<Pose> = None;
        for i in 0..=samples {
            let t = duration * i as f64 / samples as f64;
            let (q, _, _) = one.state(0, t);
            let tool = kin::tool_pose(robot, &q);
            let pose = shape.held_at(tool.position, tool.yaw);
            // From the last sample to this one as a straight piece (at the
            // last sample's yaw); the pose here as it is.
            let from = previous.unwrap_or(pose);
            previous = Some(pose);
            // Broad phase: the box swept from the last sample to this one.
            let (Some(a), Some(b)) = (carried.placed_bounds(&from), carried.placed_bounds(&pose))
            else {
                continue;
            };
            let swept = crate::geom::stack::Aabb {
                min: [0, 1, 2].map(|k| a.min[k].min(b.min[k])),
                max: [0, 1, 2].map(|k| a.max[k].max(b.max[k])),
            };
            let mut near = obstacles.iter().filter(|(_, o)| {
                o.bounds().is_some_and(|ob| {
                    (0..3).all(|k| swept.min[k] < ob.max[k] && ob.min[k] < swept.max[k])
                })
            });
            let Some(first) = near.next() else {
                continue;
            };
            let moving = carried.placed(&from);
            let here = carried.placed(&pose);
            let motion = [0, 1, 2].map(|k| pose.position[k] - from.position[k]);
            for (other, solid) in std::iter::once(first).chain(near) {
                if first_contact_pieces(&moving, solid, motion).is_some()
                    || first_contact_pieces(&here, solid, [0.0; 3]).is_some()
                {
                    return Some((*other, pose.position));
                }
            }
        }
        None
    }

    /// Cut the solids the carried part must miss, if not cut since they changed.
    fn obstacles(&mut self) {
        if self.obstacles.is_some() {
            return;
        }
        let solids = std::iter::once((Obstacle::Table, &self.scene.table)).chain(
            self.present
                .iter()
                .enumerate()
                .filter_map(|(i, s)| s.as_ref().map(|s| (Obstacle::Part(PartId(i)), s))),
        );
        self.obstacles = Some(
            solids
                .map(|(other, stack)| (other, Pieces::new(stack)))
                .collect(),
        );
    }
}
