//! The inverse-kinematics pass: joint values for every step's target, and
//! along every straight line, each solution the one nearest the last.

use super::error::KinError;
use super::steps::{PathKind, Step};
use crate::kin::{self, Frame, IkError, solve as ksolve};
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
    /// ends, and the joint values at most every millimetre along it, both
    /// ends included, each solved from the one before (one branch throughout).
    Line {
        from: Frame,
        to: Frame,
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

/// How close to a singularity a straight line may pass (a sine, or metres).
pub const SINGULAR_TOLERANCE: f64 = 0.01;

/// The largest turn (rad) or slide (m) of a joint between two solutions a
/// millimetre apart on a line: beyond it the arm would whip round, a sign of
/// a singularity or a change of branch.
pub const MAX_NODE_STEP: f64 = 0.05;

/// Solve every step from the robot's home joint values.
pub fn solve(robot: &Robot, steps: &[Step]) -> Solved {
    solve_from(robot, steps, &robot.home)
}

/// Solve every step from the joint values `q`.
pub fn solve_from(robot: &Robot, steps: &[Step], q: &[f64]) -> Solved {
    let mut s = Solver {
        robot,
        q: q.to_vec(),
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
        let solution = match step.path {
            PathKind::Dwell { .. } => Solution::Joints(self.q.clone()),
            PathKind::Home => Solution::Joints(self.robot.home.clone()),
            PathKind::Joint => {
                let near = self.q.clone();
                Solution::Joints(self.solve(&step.target, &near, step)?)
            }
            PathKind::Linear { .. } => self.line(&step.target, step)?,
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

    /// The joint values at most every millimetre along the straight line
    /// from where the tool is to `target`, each from the one before.
    fn line(&mut self, target: &Frame, step: &Step) -> Result<Solution, Box<KinError>> {
        let from = kin::tool_frame(self.robot, &self.q);
        let length = (target.translation.vector - from.translation.vector).norm();
        if length < 1e-12 {
            return Ok(Solution::Stay);
        }
        let n = ((length / 1e-3).ceil() as usize).clamp(8, 2000);
        let mut joints: Vec<Vec<f64>> = Vec::with_capacity(n + 1);
        // The start too is solved (from the joints, so it is where they are,
        // to rounding): every point of the line is a solution of its pose.
        for i in 0..=n {
            let pose = along(&from, target, i as f64 / n as f64);
            let near = joints.last().unwrap_or(&self.q).clone();
            let q = self.solve(&pose, &near, step)?;
            // The thesis robot's closed form is continuous off its axis.
            if !matches!(self.robot.kind, RobotKind::Cylindrical { .. }) {
                self.keep_branch(&near, &q, &pose, step, length / n as f64)?;
            }
            joints.push(q);
        }
        Ok(Solution::Line {
            from,
            to: *target,
            joints,
        })
    }

    /// A line's next solution `q` after `near`: an error where the arm is
    /// singular there or would jump between branches.
    fn keep_branch(
        &self,
        near: &[f64],
        q: &[f64],
        pose: &Frame,
        step: &Step,
        spacing: f64,
    ) -> Result<(), Box<KinError>> {
        let largest = MAX_NODE_STEP * (spacing / 1e-3).max(1.0);
        use super::lower::mm;
        let robot = self.robot;
        let at = || {
            let p = pose.translation.vector;
            format!("near ({}, {}, {}) mm", mm(p[0]), mm(p[1]), mm(p[2]))
        };
        let jump = near
            .iter()
            .zip(q)
            .position(|(a, b)| (a - b).abs() > largest);
        // Near a singularity the joints race before the arm reaches it: a
        // jump there is the singularity's doing.
        let tolerance = SINGULAR_TOLERANCE * if jump.is_some() { 10.0 } else { 1.0 };
        if let Some(which) = ksolve::singularity(robot, q, tolerance) {
            return Err(Box::new(KinError::Singular {
                step: step.label.clone(),
                which: which.into(),
                at: at(),
                span: step.span,
                help: singular_help(which),
            }));
        }
        if let Some(k) = jump {
            return Err(Box::new(KinError::BranchJump {
                step: step.label.clone(),
                at: at(),
                joint: robot.joints[k].name.clone(),
                span: step.span,
                help: "along the line the joints would change branch (the arm whips round): move the line's ends, drop `linear`, or change the robot's base pose".into(),
            }));
        }
        Ok(())
    }

    /// Joint values for a tool frame, the solution nearest `near`, or a diagnostic.
    fn solve(
        &mut self,
        target: &Frame,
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

/// The tool frame a fraction `f` along the straight line from `a` to `b`:
/// the position interpolated, the orientation turned by the same fraction
/// about the one axis that takes `a`'s to `b`'s.
pub fn along(a: &Frame, b: &Frame, f: f64) -> Frame {
    let p = a.translation.vector + f * (b.translation.vector - a.translation.vector);
    let turn = crate::kin::chain::log((a.rotation.inverse() * b.rotation).matrix());
    // Ends a rounding apart keep the target's orientation exactly.
    let rotation = if turn.norm() < 1e-12 {
        b.rotation
    } else {
        a.rotation * nalgebra::Rotation3::new(turn * f)
    };
    Frame::from_parts(nalgebra::Translation3::from(p), rotation)
}

fn singular_help(which: &str) -> String {
    let why = match which {
        "wrist" => "the wrist's first and last axes line up (joint 5 near 0°)",
        "elbow" => "the arm is stretched out or folded flat (the elbow near 0° or 180°)",
        "shoulder" => "the wrist centre is over the base's axis",
        _ => "the arm loses a direction of motion there",
    };
    format!(
        "{why}, so a straight line through it would need infinite joint speed; move the line's ends, drop `linear` (a joint move near a singularity is fine), or move the robot's base"
    )
}

/// The diagnostic of a pose without a joint solution.
fn ik_error(robot: &Robot, e: IkError, target: &Frame, step: &str, span: Span) -> KinError {
    let p = target.translation.vector;
    let position = [p[0], p[1], p[2]];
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
                    position.map(mm).join(", "),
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
        IkError::Tilted => KinError::Unreachable {
            step,
            why: "the tool would tilt, and the cylindrical robot's gripper points straight down"
                .into(),
            span,
        },
        IkError::NotInConfig => KinError::Unreachable {
            step,
            why: "the robot reaches it, but not in the configuration its `config` chooses".into(),
            span,
        },
        IkError::OnAxis => KinError::Unreachable {
            step,
            why: "the tool point is on the robot's axis, where the base angle is undefined".into(),
            span,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagnostics::SourceFile;

    fn ur5e() -> Robot {
        let text = "units mm deg\npart P = box(10, 10, 10)\nworkcell C {\n  table T = box(1000, 1000, 10) @ translate(-500, -500, -10)\n  robot Arm ur5e { }\n  gripper G opening 0..50\n  stock P at (300, 0, 0)\n}\nprogram Pr on C {\n  A { pick P place P on T at (300, 100, 0) }\n}\n";
        crate::check(&SourceFile::new("t.asm", text))
            .model
            .expect("a model")
            .robot
    }

    fn step() -> Step {
        crate::traj::steps::Step {
            task: Some(0),
            op: Some(1),
            span: Span::new(0, 1),
            kind: crate::traj::steps::StepKind::Transfer,
            target: Frame::identity(),
            path: PathKind::Linear { scale: 1.0 },
            speed: 1.0,
            blend: 0.0,
            carried: None,
            gripper: None,
            jaws: 0.1,
            task_label: "A".into(),
            label: "move P".into(),
        }
    }

    #[test]
    fn a_jump_between_branches_away_from_singularities_is_e0312() {
        let robot = ur5e();
        let s = Solver {
            robot: &robot,
            q: robot.home.clone(),
            warnings: Vec::new(),
            warned_at: None,
        };
        let near = vec![0.1, -1.2, 1.4, -1.8, -1.4, 0.3];
        // Wrist 1 half a turn away between two points a millimetre apart.
        let mut q = near.clone();
        q[3] += std::f64::consts::PI;
        let pose = kin::forward(&robot, &q);
        let e = s
            .keep_branch(&near, &q, &pose, &step(), 1e-3)
            .expect_err("a jump");
        assert!(
            matches!(*e, KinError::BranchJump { ref joint, .. } if joint == "wrist1"),
            "{e:?}"
        );
        assert_eq!(
            miette::Diagnostic::code(&*e).map(|c| c.to_string()),
            Some("asmc::E0312".into())
        );
        // The same small step is fine; at the wrist singularity it is E0311.
        let mut small = near.clone();
        small[3] += 0.01;
        assert!(s.keep_branch(&near, &small, &pose, &step(), 1e-3).is_ok());
        let mut wrist = near.clone();
        wrist[4] = 0.001;
        let e = s
            .keep_branch(&near, &wrist, &pose, &step(), 1e-3)
            .expect_err("singular");
        assert!(
            matches!(*e, KinError::Singular { ref which, .. } if which == "wrist"),
            "{e:?}"
        );
    }
}
