//! Sampled trajectories as CSV and as ROS `trajectory_msgs/JointTrajectory` JSON.

use crate::traj::{Sample, Trajectory};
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

/// CSV: a header naming each column with its unit, one row per sample.
pub fn csv(trajectory: &Trajectory, samples: &[Sample], derivatives: bool) -> String {
    let joints = &trajectory.robot.joints;
    let mut out = String::from("time [s]");
    for (k, j) in joints.iter().enumerate() {
        write!(out, ",{} [{}]", j.name, units(trajectory, k).0).ok();
    }
    if derivatives {
        for (k, j) in joints.iter().enumerate() {
            write!(out, ",{} velocity [{}]", j.name, units(trajectory, k).1).ok();
        }
        for (k, j) in joints.iter().enumerate() {
            write!(out, ",{} acceleration [{}]", j.name, units(trajectory, k).2).ok();
        }
    }
    out.push_str(",gripper,task,operation\n");
    for s in samples {
        write!(out, "{:.6}", s.time).ok();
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
            write!(out, ",{text}").ok();
        }
        writeln!(
            out,
            ",{},{},{}",
            if s.closed { "closed" } else { "open" },
            field(&s.task),
            field(&s.step)
        )
        .ok();
    }
    out
}

/// `builtin_interfaces/Duration`.
#[derive(Debug, Serialize, PartialEq)]
pub struct Duration {
    pub sec: i32,
    pub nanosec: u32,
}

/// `trajectory_msgs/JointTrajectoryPoint`.
#[derive(Debug, Serialize)]
pub struct Point {
    pub positions: Vec<f64>,
    pub velocities: Vec<f64>,
    pub accelerations: Vec<f64>,
    pub time_from_start: Duration,
}

/// `trajectory_msgs/JointTrajectory` (the header left empty).
#[derive(Debug, Serialize)]
pub struct JointTrajectory {
    pub joint_names: Vec<String>,
    pub points: Vec<Point>,
}

pub fn duration(seconds: f64) -> Duration {
    let total = (seconds * 1e9).round() as i64;
    Duration {
        sec: (total / 1_000_000_000) as i32,
        nanosec: (total % 1_000_000_000) as u32,
    }
}

pub fn ros(trajectory: &Trajectory, samples: &[Sample]) -> JointTrajectory {
    JointTrajectory {
        joint_names: trajectory
            .robot
            .joints
            .iter()
            .map(|j| j.name.clone())
            .collect(),
        points: samples
            .iter()
            .map(|s| Point {
                positions: s.positions.clone(),
                velocities: s.velocities.clone(),
                accelerations: s.accelerations.clone(),
                time_from_start: duration(s.time),
            })
            .collect(),
    }
}
