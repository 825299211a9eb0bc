//! Kinematics and trajectories: fk(ik(p)) = p, limits at every sample,
//! durations equal to the closed-form minimum, the CSV of sample4 pinned.

use asmc::diagnostics::SourceFile;
use asmc::kin::{self, IkError, ToolPose};
use asmc::sema::model::{Model, Robot};
use asmc::traj::profile::{Limits, min_time};
use asmc::traj::{Motion, Trajectory};
use proptest::prelude::*;

mod common;

fn source(name: &str) -> SourceFile {
    let path = format!("{}/examples/{name}.asm", env!("CARGO_MANIFEST_DIR"));
    SourceFile::new(
        format!("examples/{name}.asm"),
        std::fs::read_to_string(&path).expect("readable"),
    )
}

fn compiled(name: &str) -> (Model, Trajectory) {
    match asmc::compile(&source(name)) {
        Ok((model, trajectory, warnings)) => {
            assert!(warnings.is_empty(), "{name}: warnings");
            (model, trajectory)
        }
        Err(d) => panic!("{name}: {} diagnostics", d.len()),
    }
}

use common::EXAMPLES;

#[test]
fn no_sample_exceeds_a_limit() {
    for name in EXAMPLES {
        let (model, trajectory) = compiled(name);
        let samples = trajectory.sample(100.0).expect("validated");
        assert!(
            samples.windows(2).all(|w| w[1].time > w[0].time),
            "{name}: times increase"
        );
        assert!((samples.last().expect("samples").time - trajectory.duration()).abs() < 1e-12);
        for s in &samples {
            for (k, joint) in model.robot.joints.iter().enumerate() {
                let (q, v, a) = (s.positions[k], s.velocities[k], s.accelerations[k]);
                assert!(
                    q >= joint.range.0 - 1e-9 && q <= joint.range.1 + 1e-9,
                    "{name} t={}: {} = {q} outside {:?}",
                    s.time,
                    joint.name,
                    joint.range
                );
                assert!(
                    v.abs() <= joint.vmax * (1.0 + 1e-6),
                    "{name} t={} {}: v {v}",
                    s.time,
                    joint.name
                );
                assert!(
                    a.abs() <= joint.amax * (1.0 + 1e-6),
                    "{name} t={} {}: a {a}",
                    s.time,
                    joint.name
                );
            }
        }
    }
}

#[test]
fn joint_segments_last_exactly_the_closed_form_minimum() {
    for name in EXAMPLES {
        let (model, trajectory) = compiled(name);
        for segment in &trajectory.segments {
            if let Motion::Joint { .. } = segment.motion {
                let minimum = model
                    .robot
                    .joints
                    .iter()
                    .enumerate()
                    .map(|(k, j)| {
                        let limits = Limits {
                            v: j.vmax,
                            a: j.amax,
                            j: j.jmax,
                        };
                        min_time((segment.to[k] - segment.from[k]).abs(), &limits)
                    })
                    .fold(0.0, f64::max);
                assert!(
                    (segment.duration - minimum).abs() < 1e-9,
                    "{name} {}",
                    trajectory.step_of(segment).label
                );
                // Every joint arrives, at rest, at the end.
                let (q, v, _) = trajectory_state_at_end(&trajectory, segment);
                for k in 0..q.len() {
                    assert!(
                        (q[k] - segment.to[k]).abs() < 1e-9 && v[k].abs() < 1e-9,
                        "{name} {}",
                        trajectory.step_of(segment).label
                    );
                }
            }
        }
    }
}

fn trajectory_state_at_end(
    t: &Trajectory,
    segment: &asmc::traj::Segment,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let i = t
        .segments
        .iter()
        .position(|s| std::ptr::eq(s, segment))
        .expect("a segment of t");
    t.state(i, segment.duration)
}

#[test]
fn the_gripper_holds_each_part_from_grasp_to_release() {
    let (_, trajectory) = compiled("sample4");
    let closed: Vec<&str> = trajectory
        .segments
        .iter()
        .filter(|s| s.closed)
        .map(|s| trajectory.step_of(s).label.as_str())
        .collect();
    assert!(closed.iter().any(|s| s.starts_with("pick P1: lift")));
    assert!(closed.iter().any(|s| s.starts_with("place P4: insert")));
    assert!(
        !closed
            .iter()
            .any(|s| s.contains("retreat") || s.contains("approach") && s.starts_with("pick"))
    );
    // Four tasks and the return home.
    let tasks: Vec<String> = trajectory
        .task_times()
        .into_iter()
        .map(|(t, _)| t)
        .collect();
    assert_eq!(tasks, ["AT1", "AT2", "AT3", "AT4", "home"]);
}

#[test]
fn sample4_csv_is_pinned() {
    let (_, trajectory) = compiled("sample4");
    let csv = asmc::emit::trajectory::csv(&trajectory, 10.0, true).expect("validated");
    let path = format!("{}/tests/golden/sample4.csv", env!("CARGO_MANIFEST_DIR"));
    if std::env::var_os("ASMC_BLESS").is_some() {
        std::fs::write(&path, &csv).expect("bless");
    }
    let pinned = std::fs::read_to_string(&path).expect("the golden CSV (ASMC_BLESS=1 writes it)");
    // Report the first line that differs, not the whole file.
    for (i, (a, b)) in csv.lines().zip(pinned.lines()).enumerate() {
        assert_eq!(a, b, "line {} of tests/golden/sample4.csv", i + 1);
    }
    assert_eq!(csv.lines().count(), pinned.lines().count());
    assert!(
        csv.starts_with("time [s],theta1 [rad],a2 [m],d3 [m],roll [rad],theta1 velocity [rad/s]")
    );
}

#[test]
fn ros_json_has_strictly_increasing_times_in_si() {
    let (model, trajectory) = compiled("pendulum");
    let names: Vec<String> = model.parts.iter().map(|p| p.name.clone()).collect();
    let ros = asmc::emit::trajectory::ros(&trajectory, 50.0, &names).expect("validated");
    let ros = ros.joint_trajectory;
    assert_eq!(ros.joint_names, ["theta1", "a2", "d3", "roll"]);
    assert_eq!(ros.header.frame_id, "base_link");
    let times: Vec<(i32, u32)> = ros
        .points
        .iter()
        .map(|p| (p.time_from_start.sec, p.time_from_start.nanosec))
        .collect();
    assert!(times.windows(2).all(|w| w[1] > w[0]));
    assert!(times.iter().all(|(_, ns)| *ns < 1_000_000_000));
}

/// The ROS program of sample4: the trajectory's header names the robot's
/// base, and the gripper's goals close on each part (to its width) at the
/// start of its grasp dwell and open (to the full 130 mm) at the start of
/// its release, in the taught order; the streamed bytes equal the document.
#[test]
fn the_ros_program_carries_the_gripper_goals() {
    use asmc::emit::trajectory::{self, ROS_FORMAT};
    let (model, t) = compiled("sample4");
    let names: Vec<String> = model.parts.iter().map(|p| p.name.clone()).collect();
    let ros = trajectory::ros(&t, 100.0, &names).expect("validated");
    assert_eq!(ros.format, ROS_FORMAT);
    let goals = &ros.gripper_commands;
    assert_eq!(goals.len(), 8);
    let widths = [0.04, 0.04, 0.04, 0.03];
    for (k, pair) in goals.chunks(2).enumerate() {
        assert_eq!((pair[0].event, pair[1].event), ("close", "open"));
        assert_eq!(pair[0].part, names[k]);
        assert_eq!(pair[1].part, names[k]);
        assert!((pair[0].command.position - widths[k]).abs() < 1e-9);
        assert!((pair[1].command.position - 0.13).abs() < 1e-12);
    }
    // Each goal at the start of its dwell: the grasp of P1 starts after its
    // approach and descent.
    let mut start = 0.0;
    let mut dwells = Vec::new();
    for s in &t.segments {
        if t.step_of(s).gripper.is_some() {
            dwells.push(trajectory::duration(start));
        }
        start += s.duration;
    }
    let sent: Vec<_> = goals.iter().map(|g| &g.time_from_start).collect();
    assert_eq!(sent, dwells.iter().collect::<Vec<_>>());
    let mut bytes = Vec::new();
    trajectory::write_ros(&mut bytes, &mut t.samples(100.0), &names).expect("written");
    let whole = serde_json::to_string(&ros).expect("JSON") + "\n";
    assert_eq!(String::from_utf8(bytes).expect("UTF-8"), whole);
}

/// The pendulum's robot, checked once.
fn robot() -> Robot {
    static ROBOT: std::sync::OnceLock<Robot> = std::sync::OnceLock::new();
    ROBOT
        .get_or_init(|| {
            asmc::check(&source("pendulum"))
                .model
                .expect("a model")
                .robot
        })
        .clone()
}

fn close(a: &ToolPose, b: &ToolPose) -> bool {
    (0..3).all(|k| (a.position[k] - b.position[k]).abs() < 1e-9)
        && kin::wrap(a.yaw - b.yaw).abs() < 1e-9
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn fk_of_ik_is_the_pose_for_the_cylindrical_robot(r in 0.12f64..0.68, angle in -2.9f64..2.9, z in 0.03f64..0.55, yaw in -3.0f64..3.0) {
        let robot = robot();
        let target = ToolPose { position: [r * angle.cos(), r * angle.sin(), z], yaw };
        let q = kin::inverse(&robot, &target.frame(), &robot.home).map_err(|e| TestCaseError::fail(format!("{e:?}")))?;
        prop_assert!(close(&kin::tool_pose(&robot, &q), &target));
    }

    #[test]
    fn beyond_the_reach_is_a_joint_out_of_range(r in 0.72f64..2.0, angle in -2.9f64..2.9) {
        let robot = robot();
        let target = ToolPose { position: [r * angle.cos(), r * angle.sin(), 0.1], yaw: 0.0 };
        let result = kin::inverse(&robot, &target.frame(), &robot.home);
        prop_assert!(matches!(result, Err(IkError::OutOfRange { joint: 1, .. })), "{:?}", result);
    }
}

#[test]
fn fk_of_ik_for_a_serial_arm() {
    let text = "units mm deg\npart P = box(10, 10, 10)\nworkcell C {\n  table T = box(1000, 1000, 10) @ translate(-500, -500, -10)\n  robot Scara serial {\n    joint j1 revolute z at (0, 0, 400) range -150..150 deg vmax 180 deg/s amax 360 deg/s2\n    joint j2 revolute z at (250, 0, 0) range -140..140 deg vmax 180 deg/s amax 360 deg/s2\n    joint j3 prismatic -z at (200, 0, 0) range 0..380 vmax 500 mm/s amax 1000 mm/s2\n    joint j4 revolute z range -180..180 deg vmax 360 deg/s amax 720 deg/s2\n    tool (0, 0, 0) rpy (180, 0, 0)\n  }\n  gripper G opening 0..50\n  stock P at (300, 0, 0)\n}\nprogram Pr on C {\n  A { pick P place P on T at (250, 100, 0) }\n}\n";
    let checked = asmc::check(&SourceFile::new("scara.asm", text));
    let robot = checked.model.expect("a model").robot;
    for (x, y, z, yaw) in [
        (0.3, 0.1, 0.2, 0.3),
        (0.1, 0.35, 0.05, -1.0),
        (-0.2, 0.25, 0.3, 2.0),
    ] {
        let target = ToolPose {
            position: [x, y, z],
            yaw,
        };
        let q = kin::inverse(&robot, &target.frame(), &[0.1, 0.5, 0.1, 0.0]).expect("reachable");
        assert!(close(&kin::tool_pose(&robot, &q), &target), "{x} {y} {z}");
    }
    let far = ToolPose {
        position: [0.6, 0.0, 0.2],
        yaw: 0.0,
    };
    assert!(matches!(
        kin::inverse(&robot, &far.frame(), &[0.0; 4]),
        Err(IkError::Unreachable { .. })
    ));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(100))]

    #[test]
    fn the_closed_form_tool_pose_is_the_matrix_product(theta in -2.9f64..2.9, a2 in 0.1f64..0.7, d3 in 0.0f64..0.6, roll in -3.1f64..3.1) {
        let robot = robot();
        let q = [theta, a2, d3, roll];
        let t = kin::forward(&robot, &q);
        let fast = kin::tool_pose(&robot, &q);
        let (p, r) = (t.translation.vector, t.rotation.matrix());
        let slow = ToolPose { position: [p[0], p[1], p[2]], yaw: r[(1, 0)].atan2(r[(0, 0)]) };
        prop_assert!(close(&fast, &slow));
    }
}

/// docs/compiling.md §8.1: the gripper column is the state the gripper ends
/// the step in: `closed` in the grasp dwell, `open` in the release dwell.
#[test]
fn the_gripper_column_reads_closed_in_the_grasp_dwell_and_open_in_the_release_dwell() {
    let (_, trajectory) = compiled("sample4");
    let csv = asmc::emit::trajectory::csv(&trajectory, 100.0, false).expect("validated");
    // time, 4 joints, gripper, task, operation.
    let gripper_in = |operation: &str| -> Vec<String> {
        csv.lines()
            .skip(1)
            .map(|row| row.split(',').collect::<Vec<_>>())
            .filter(|f| f[7] == operation)
            .map(|f| f[5].to_string())
            .collect()
    };
    // The 0.2 s dwells at 100 Hz: 20 rows each.
    assert_eq!(gripper_in("pick P1: grasp"), vec!["closed"; 20]);
    assert_eq!(gripper_in("place P1: release"), vec!["open"; 20]);
    assert!(gripper_in("pick P1: descend").iter().all(|g| g == "open"));
    assert!(gripper_in("pick P1: lift").iter().all(|g| g == "closed"));
    assert!(gripper_in("place P1: insert").iter().all(|g| g == "closed"));
    assert!(gripper_in("place P1: retreat").iter().all(|g| g == "open"));
}

/// Every sample of every shipped example passes the validator (range, the
/// step per sample, v, a, the mean accelerations from the positions), at
/// 1 kHz, 100 Hz and an odd 37 Hz, whose last interval is short: sample4 at
/// 100 Hz is 3 063 samples.
#[test]
fn every_sample_of_every_example_passes_the_validator() {
    for name in EXAMPLES {
        let (_, trajectory) = compiled(name);
        for rate in [1000.0, 100.0, 37.0] {
            match trajectory.validate(rate) {
                Ok(count) => assert_eq!(count, trajectory.sample_count(rate), "{name} {rate} Hz"),
                Err(e) => panic!("{name} at {rate} Hz: {e}"),
            }
        }
    }
    assert_eq!(compiled("sample4").1.sample_count(100.0), 3040);
}
