//! Sampled trajectories as CSV and as ROS `trajectory_msgs/JointTrajectory` JSON.
//!
//! The writers take the validated [`Samples`] of a trajectory and nothing
//! else: a sample that breaks a joint's limits stops the writer with
//! [`validate::refused`] (the violation is [`Samples::refusal`]), and the
//! atomic file writer then leaves no file ([`crate::io::write_atomic_with`]).

use crate::traj::steps::GripperEvent;
use crate::traj::{KinError, Sample, Samples, Trajectory, validate};
use serde::Serialize;
use std::fmt::Write;

/// Units of a joint's position and its derivatives.
fn units(trajectory: &Trajectory, k: usize) -> (&'static str, &'static str, &'static str) {
    match trajectory.robot.joints[k].unit() {
        "rad" => ("rad", "rad/s", "rad/s2"),
        _ => ("m", "m/s", "m/s2"),
    }
}

/// A CSV field, quoted where it must be.
fn field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// The next sample, or the writer's error when the validator refused it.
fn checked(sample: Result<Sample, Box<KinError>>) -> std::io::Result<Sample> {
    sample.map_err(|_| validate::refused())
}

/// CSV: a header naming each column with its unit, one row per sample,
/// written as the samples come (a file of any length in constant memory).
pub fn write_csv<W: std::io::Write + ?Sized>(
    out: &mut W,
    samples: &mut Samples<'_>,
    derivatives: bool,
) -> std::io::Result<()> {
    let trajectory = samples.trajectory();
    let joints = &trajectory.robot.joints;
    let mut line = String::from("time [s]");
    for (k, j) in joints.iter().enumerate() {
        write!(line, ",{} [{}]", j.name, units(trajectory, k).0).ok();
    }
    if derivatives {
        for (k, j) in joints.iter().enumerate() {
            write!(line, ",{} velocity [{}]", j.name, units(trajectory, k).1).ok();
        }
        for (k, j) in joints.iter().enumerate() {
            write!(
                line,
                ",{} acceleration [{}]",
                j.name,
                units(trajectory, k).2
            )
            .ok();
        }
    }
    line.push_str(",gripper,task,operation\n");
    out.write_all(line.as_bytes())?;
    for s in samples {
        let s = checked(s)?;
        line.clear();
        write!(line, "{:.6}", s.time).ok();
        let mut columns: Vec<&f64> = s.positions.iter().collect();
        if derivatives {
            columns.extend(&s.velocities);
            columns.extend(&s.accelerations);
        }
        for v in columns {
            // No "-0.000000000": the sign of a rounded zero is noise.
            let text = format!("{v:.9}");
            let text = if text
                .trim_start_matches('-')
                .chars()
                .all(|c| c == '0' || c == '.')
            {
                text.trim_start_matches('-').to_string()
            } else {
                text
            };
            write!(line, ",{text}").ok();
        }
        writeln!(
            line,
            ",{},{},{}",
            if s.closed { "closed" } else { "open" },
            field(&s.task),
            field(&s.step)
        )
        .ok();
        out.write_all(line.as_bytes())?;
    }
    Ok(())
}

/// The whole CSV at `rate` Hz as text (see [`write_csv`]), or the violation
/// that refuses it.
pub fn csv(trajectory: &Trajectory, rate: f64, derivatives: bool) -> Result<String, Box<KinError>> {
    let mut out = Vec::new();
    let mut samples = trajectory.samples(rate);
    if write_csv(&mut out, &mut samples, derivatives).is_err() {
        return Err(Box::new(refusal(&samples)));
    }
    Ok(String::from_utf8(out).expect("the CSV is UTF-8"))
}

/// The violation that stopped a writer into memory (which fails no other way).
fn refusal(samples: &Samples<'_>) -> KinError {
    samples
        .refusal()
        .cloned()
        .expect("writing to memory fails only when the samples are refused")
}

/// `builtin_interfaces/Duration`.
#[derive(Debug, Serialize, PartialEq)]
pub struct Duration {
    pub sec: i32,
    pub nanosec: u32,
}

/// `std_msgs/Header`: the stamp left at zero (a controller stamps the goal
/// when it sends it), the frame the robot's base.
#[derive(Debug, Serialize, PartialEq)]
pub struct Header {
    pub stamp: Duration,
    pub frame_id: String,
}

/// `trajectory_msgs/JointTrajectoryPoint`.
#[derive(Debug, Serialize)]
pub struct Point {
    pub positions: Vec<f64>,
    pub velocities: Vec<f64>,
    pub accelerations: Vec<f64>,
    pub time_from_start: Duration,
}

/// `trajectory_msgs/JointTrajectory`.
#[derive(Debug, Serialize)]
pub struct JointTrajectory {
    pub header: Header,
    pub joint_names: Vec<String>,
    pub points: Vec<Point>,
}

/// `control_msgs/GripperCommand`: the jaws' opening, m, and the most force
/// to use (0: the gripper's own setting).
#[derive(Debug, Serialize, PartialEq)]
pub struct GripperCommand {
    pub position: f64,
    pub max_effort: f64,
}

/// A goal for a `control_msgs/action/GripperCommand` server, and when to
/// send it (from the trajectory's start): the jaws close on a part at the
/// start of its grasp dwell, and open at the start of its release dwell.
#[derive(Debug, Serialize, PartialEq)]
pub struct GripperGoal {
    pub time_from_start: Duration,
    pub command: GripperCommand,
    /// `close` or `open`.
    pub event: &'static str,
    /// The part grasped or released.
    pub part: String,
}

/// The whole program for a controller: the joint trajectory of a
/// `control_msgs/action/FollowJointTrajectory` goal, and the gripper's goals
/// along it (see docs/compiling.md, section 8).
#[derive(Debug, Serialize)]
pub struct RosProgram {
    /// `asmc/ros/1`: the layout of this document.
    pub format: &'static str,
    pub joint_trajectory: JointTrajectory,
    pub gripper_commands: Vec<GripperGoal>,
}

/// The layout of [`RosProgram`].
pub const ROS_FORMAT: &str = "asmc/ros/1";

pub fn duration(seconds: f64) -> Duration {
    let total = (seconds * 1e9).round() as i64;
    Duration {
        sec: (total / 1_000_000_000) as i32,
        nanosec: (total % 1_000_000_000) as u32,
    }
}

fn point(s: &Sample) -> Point {
    Point {
        positions: s.positions.clone(),
        velocities: s.velocities.clone(),
        accelerations: s.accelerations.clone(),
        time_from_start: duration(s.time),
    }
}

fn joint_names(trajectory: &Trajectory) -> Vec<String> {
    trajectory
        .robot
        .joints
        .iter()
        .map(|j| j.name.clone())
        .collect()
}

fn header(trajectory: &Trajectory) -> Header {
    Header {
        stamp: duration(0.0),
        frame_id: trajectory.robot.base_frame.clone(),
    }
}

/// The gripper's goals of a trajectory, in time order; `parts` are the
/// parts' names, by id.
pub fn gripper_goals(trajectory: &Trajectory, parts: &[String]) -> Vec<GripperGoal> {
    let mut out = Vec::new();
    let mut time = 0.0;
    for segment in &trajectory.segments {
        let step = trajectory.step_of(segment);
        if let Some(event) = step.gripper {
            let (event, id) = match event {
                GripperEvent::Close(p) => ("close", p),
                GripperEvent::Open(p) => ("open", p),
            };
            out.push(GripperGoal {
                time_from_start: duration(time),
                command: GripperCommand {
                    position: step.jaws,
                    max_effort: 0.0,
                },
                event,
                part: parts.get(id.0).cloned().unwrap_or_default(),
            });
        }
        time += segment.duration;
    }
    out
}

/// The program at `rate` Hz, or the violation that refuses it.
pub fn ros(
    trajectory: &Trajectory,
    rate: f64,
    parts: &[String],
) -> Result<RosProgram, Box<KinError>> {
    Ok(RosProgram {
        format: ROS_FORMAT,
        joint_trajectory: JointTrajectory {
            header: header(trajectory),
            joint_names: joint_names(trajectory),
            points: trajectory.sample(rate)?.iter().map(point).collect(),
        },
        gripper_commands: gripper_goals(trajectory, parts),
    })
}

/// The program as compact JSON and a newline, written point by point as
/// the samples come: the same bytes as serializing [`ros`] whole.
pub fn write_ros<W: std::io::Write + ?Sized>(
    out: &mut W,
    samples: &mut Samples<'_>,
    parts: &[String],
) -> std::io::Result<()> {
    let trajectory = samples.trajectory();
    out.write_all(b"{\"format\":")?;
    serde_json::to_writer(&mut *out, ROS_FORMAT)?;
    out.write_all(b",\"joint_trajectory\":{\"header\":")?;
    serde_json::to_writer(&mut *out, &header(trajectory))?;
    out.write_all(b",\"joint_names\":")?;
    serde_json::to_writer(&mut *out, &joint_names(trajectory))?;
    out.write_all(b",\"points\":[")?;
    for (i, s) in samples.enumerate() {
        let s = checked(s)?;
        if i > 0 {
            out.write_all(b",")?;
        }
        serde_json::to_writer(&mut *out, &point(&s))?;
    }
    out.write_all(b"]},\"gripper_commands\":")?;
    serde_json::to_writer(&mut *out, &gripper_goals(trajectory, parts))?;
    out.write_all(b"}\n")
}
