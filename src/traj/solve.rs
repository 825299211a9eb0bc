//! The inverse-kinematics pass: joint values for every step's target, and
//! along every straight line, each solution the one nearest the last.

use super::error::KinError;
use super::steps::{PathKind, Step};
use crate::kin::{self, IkError, ToolPose};
use crate::sema::model::{Robot, RobotKind};
use crate::syntax::Span;

/// Poses closer than this to the cylindrical robot's axis (a2, m) are warned of.
pub const SINGULAR_REACH: f64 = 0.02;

/// The joint values of one step.
#[derive(Clone, Debug, PartialEq)]
pub enum Solution {
    /// A joint move or a dwell: the joint values at the step's end.
    Joints(Vec<f64>),
    /// A straight line: where the tool starts (where the joints leave it) and
    /// ends, and the joint values every millimetre along it, both ends included.
    Line {
        from: ToolPose,
        to: ToolPose,
        joints: Vec<Vec<f64>>,
    },
    /// A straight line of no length: no motion.
    Stay,
}

/// The solutions of the steps, up to the first that has none.
pub struct Solved {
    pub solutions: Vec<Solution>,
    /// Why the step after the last solution has none, if one has none.
    pub failure: Option<KinError>,
    pub warnings: Vec<KinError>,
}

/// Solve every step from the robot's home joint values.
pub fn solve(robot: &Robot, steps: &[Step]) -> Solved {
    let mut s = Solver {
        robot,
        q: robot.home.clone(),
        warnings: Vec::new(),
        warned_at: None,
    };
    let mut solutions = Vec::with_capacity(steps.len());
    for step in steps {
        match s.step(step) {
            Ok(solution) => solutions.push(solution),
            Err(failure) => {
                return Solved {
                    solutions,
                    failure: Some(*failure),
                    warnings: s.warnings,
                };
            }
        }
    }
    Solved {
        solutions,
        failure: None,
        warnings: s.warnings,
    }
}

struct Solver<'a> {
    robot: &'a Robot,
    /// The joint values the last step ends at.
    q: Vec<f64>,
    warnings: Vec<KinError>,
    /// The operation last warned of being near a singularity.
    warned_at: Option<u32>,
}

impl Solver<'_> {
    fn step(&mut self, step: &Step) -> Result<Solution, Box<KinError>> {
        let target = ToolPose::upright(&step.target).ok_or_else(|| {
            Box::new(KinError::Unreachable {
                step: step.label.clone(),
                why: "the tool would tilt, and the robot carries parts upright".into(),
                span: step.span,
            })
        })?;
        let solution = match step.path {
            PathKind::Dwell { .. } => Solution::Joints(self.q.clone()),
            PathKind::Home => Solution::Joints(self.robot.home.clone()),
            PathKind::Joint => {
                let near = self.q.clone();
                Solution::Joints(self.solve(&target, &near, step)?)
            }
            PathKind::Linear { .. } => self.line(target, step)?,
        };
        match &solution {
            Solution::Joints(q) => self.q.clone_from(q),
            Solution::Line { joints, .. } => {
                if let Some(q) = joints.last() {
                    self.q.clone_from(q);
                }
            }
            Solution::Stay => {}
        }
        Ok(solution)
    }

    /// The joint values every millimetre along the straight line from where
    /// the tool is to `target`.
    fn line(&mut self, target: ToolPose, step: &Step) -> Result<Solution, Box<KinError>> {
        let from = kin::tool_pose(self.robot, &self.q);
        let length = super::lower::distance(&from.position, &target.position);
        if length < 1e-12 {
            return Ok(Solution::Stay);
        }
        let n = ((length / 1e-3).ceil() as usize).clamp(8, 2000);
        let mut joints: Vec<Vec<f64>> = Vec::with_capacity(n + 1);
        for i in 0..=n {
            let f = i as f64 / n as f64;
            let p =
                [0, 1, 2].map(|k| from.position[k] + f * (target.position[k] - from.position[k]));
            let pose = ToolPose {
                position: p,
                yaw: target.yaw,
            };
            let near = joints.last().cloned().unwrap_or_else(|| self.q.clone());
            joints.push(self.solve(&pose, &near, step)?);
        }
        Ok(Solution::Line {
            from,
            to: target,
            joints,
        })
    }

    /// Joint values for a tool pose, the solution nearest `near`, or a diagnostic.
    fn solve(
        &mut self,
        target: &ToolPose,
        near: &[f64],
        step: &Step,
    ) -> Result<Vec<f64>, Box<KinError>> {
        let robot = self.robot;
        let span = step.span;
        match kin::inverse(robot, target, near) {
            Ok(q) => {
                // Warned once an operation (the samples of a line would repeat it).
                if let RobotKind::Cylindrical { .. } = robot.kind
                    && q[1].abs() < SINGULAR_REACH
                    && self.warned_at != Some(span.start)
                {
                    self.warned_at = Some(span.start);
                    self.warnings.push(KinError::NearSingularity {
                        step: step.label.clone(),
                        joint: robot.joints[1].name.clone(),
                        value: format!("{} mm", super::lower::mm(q[1])),
                        span,
                    });
                }
                Ok(q)
            }
            Err(e) => Err(Box::new(ik_error(robot, e, target, &step.label, span))),
        }
    }
}

/// The diagnostic of a pose without a joint solution.
fn ik_error(robot: &Robot, e: IkError, target: &ToolPose, step: &str, span: Span) -> KinError {
    use super::lower::{deg, joint_value, mm};
    let step = step.to_string();
    match e {
        IkError::OutOfRange { joint, value } => {
            let j = &robot.joints[joint];
            KinError::OutOfRange {
                step,
                joint: j.name.clone(),
                value: joint_value(j.kind, value),
                range: j.range_text(),
                span,
                help: format!(
                    "the pose at ({}) mm is outside what `{}` can reach; move it, or widen the joint's range if the robot allows",
                    target.position.map(mm).join(", "),
                    j.name
                ),
            }
        }
        IkError::Unreachable { residual } => KinError::Unreachable {
            step,
            why: format!("the inverse kinematics does not converge (residual {residual:.3e})"),
            span,
        },
        IkError::NoRoll { needed, reached } => KinError::NoWristRoll {
            step,
            needed: deg(needed),
            reached: deg(reached),
            span,
        },
        IkError::OnAxis => KinError::Unreachable {
            step,
            why: "the tool point is on the robot's axis, where the base angle is undefined".into(),
            span,
        },
    }
}
