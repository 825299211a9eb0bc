//! The validator fed broken profiles: each refusal, with its joint and time.

use super::*;
use crate::diagnostics::SourceFile;
use crate::traj::profile::Limits;
use crate::traj::{Motion, Segment, joint_limits, joint_motion};

/// The sample4 program, its source and its compiled trajectory.
pub(crate) fn sample4() -> (SourceFile, Trajectory) {
    let file = SourceFile::new(
        "examples/sample4.asm",
        include_str!("../../examples/sample4.asm"),
    );
    let (_, trajectory, _) = crate::compile(&file).expect("sample4 compiles");
    (file, trajectory)
}

/// sample4's robot (θ1: vmax π/2 rad/s, amax π rad/s², range ±170°) with
/// `segments` of its steps instead of its own.
fn with(segments: Vec<Segment>) -> Trajectory {
    let (_, mut trajectory) = sample4();
    trajectory.segments = segments;
    trajectory
}

fn home() -> Vec<f64> {
    sample4().1.robot.home.clone()
}

fn dwell(q: Vec<f64>, duration: f64, step: usize) -> Segment {
    Segment {
        motion: Motion::Dwell,
        from: q.clone(),
        to: q,
        duration,
        closed: false,
        step,
    }
}

/// θ1 turned by `by` rad in one joint move, under θ1 limits `theta1`.
fn turn(by: f64, theta1: Limits, step: usize) -> Segment {
    let from = home();
    let mut to = from.clone();
    to[0] += by;
    let mut limits = joint_limits(&sample4().1.robot, 1.0);
    limits[0] = theta1;
    let (motion, duration) = joint_motion(&from, &to, &limits);
    Segment {
        motion,
        from,
        to,
        duration,
        closed: false,
        step,
    }
}

/// The first refusal at `rate` Hz.
fn refusal(trajectory: &Trajectory, rate: f64) -> KinError {
    *trajectory.validate(rate).expect_err("refused")
}

/// A trajectory whose second segment starts 1 rad away from where the first
/// ends: a jump between two samples, as an inverse-kinematics branch flip makes.
pub(crate) fn jumping() -> Trajectory {
    let mut turned = home();
    turned[0] += 1.0;
    with(vec![dwell(home(), 0.5, 0), dwell(turned, 0.5, 1)])
}

#[test]
fn a_jump_of_a_joint_between_two_samples_is_refused() {
    // 1 rad in 10 ms; vmax allows 0.015708 rad.
    match refusal(&jumping(), 100.0) {
        KinError::SampleJump {
            joint,
            value,
            limit,
            time,
            step,
            ..
        } => {
            assert_eq!(joint, "theta1");
            assert_eq!(value, "1.000000 rad");
            assert_eq!(limit, "0.015708 rad");
            assert_eq!(time, "0.500000 s");
            assert_eq!(step, "pick P1: descend");
        }
        other => panic!("not a jump: {other:?}"),
    }
}

#[test]
fn a_velocity_above_vmax_is_refused() {
    // θ1 timed at twice its vmax: v = amax·t passes vmax after 0.5 s, at the
    // sample of 0.51 s.
    let vmax = std::f64::consts::FRAC_PI_2;
    let fast = Limits {
        v: 2.0 * vmax,
        a: 2.0 * vmax,
        j: None,
    };
    match refusal(&with(vec![turn(2.0, fast, 0)]), 100.0) {
        KinError::SampleVelocity {
            joint,
            value,
            limit,
            time,
            ..
        } => {
            assert_eq!(joint, "theta1");
            assert_eq!(value, "1.602212 rad/s");
            assert_eq!(limit, "1.570796 rad/s");
            assert_eq!(time, "0.510000 s");
        }
        other => panic!("not a velocity: {other:?}"),
    }
}

#[test]
fn an_acceleration_above_amax_is_refused() {
    // θ1 accelerating at twice its amax from the first sample.
    let vmax = std::f64::consts::FRAC_PI_2;
    let hard = Limits {
        v: vmax,
        a: 4.0 * vmax,
        j: None,
    };
    match refusal(&with(vec![turn(1.0, hard, 0)]), 100.0) {
        KinError::SampleAcceleration {
            joint,
            value,
            how,
            limit,
            time,
            ..
        } => {
            assert_eq!(joint, "theta1");
            assert_eq!(value, "6.283185 rad/s2");
            assert_eq!(how, "reported");
            assert_eq!(limit, "3.141593 rad/s2");
            assert_eq!(time, "0.000000 s");
        }
        other => panic!("not an acceleration: {other:?}"),
    }
}

/// Hand-made samples of θ1 at `times`, at positions `q(t)`, reporting no
/// velocity or acceleration: what the finite differences alone must catch.
fn check_positions(
    trajectory: &Trajectory,
    times: &[f64],
    q: impl Fn(f64) -> f64,
) -> Result<(), Box<KinError>> {
    let mut validator = Validator::new(trajectory);
    let n = trajectory.robot.joints.len();
    for &t in times {
        let mut positions = trajectory.robot.home.clone();
        positions[0] = q(t);
        validator.check(&Sample {
            time: t,
            positions,
            velocities: vec![0.0; n],
            accelerations: vec![0.0; n],
            closed: false,
            task: "AT1".into(),
            step: "pick P1: approach".into(),
            segment: 0,
        })?;
    }
    Ok(())
}

#[test]
fn the_mean_acceleration_from_positions_is_bounded_for_uneven_spacing() {
    let trajectory = sample4().1;
    let amax = std::f64::consts::PI;
    // Exactly at amax, with an interval of 1 µs after ones of 10 ms (the
    // end of a cycle): the divided difference is exactly amax, and passes.
    let uneven = [0.0, 0.01, 0.02, 0.020001];
    check_positions(&trajectory, &uneven, |t| amax * t * t / 2.0).expect("q'' = amax passes");
    // 1 % above it fails, on the first sample that has two intervals before it.
    let e = check_positions(&trajectory, &uneven, |t| 1.01 * amax * t * t / 2.0)
        .expect_err("q'' = 1.01 amax is refused");
    match *e {
        KinError::SampleAcceleration {
            joint,
            value,
            how,
            time,
            ..
        } => {
            assert_eq!(joint, "theta1");
            assert_eq!(value, "3.173009 rad/s2");
            assert_eq!(how, "mean over the two sample intervals before it");
            assert_eq!(time, "0.020000 s");
        }
        other => panic!("not an acceleration: {other:?}"),
    }
}

#[test]
fn a_jerk_above_jmax_is_refused_for_a_joint_that_has_one() {
    let mut trajectory = sample4().1;
    std::sync::Arc::make_mut(&mut trajectory.robot).joints[0].jmax = Some(10.0);
    let times = [0.0, 0.01, 0.02, 0.03, 0.0300001];
    // q''' = jmax exactly passes, at even and uneven spacing.
    check_positions(&trajectory, &times, |t| 10.0 * t.powi(3) / 6.0).expect("q''' = jmax passes");
    // Twice jmax fails at the first sample with three intervals before it.
    let e = check_positions(&trajectory, &times, |t| 20.0 * t.powi(3) / 6.0)
        .expect_err("q''' = 2 jmax is refused");
    match *e {
        KinError::SampleJerk {
            joint,
            value,
            limit,
            time,
            ..
        } => {
            assert_eq!(joint, "theta1");
            assert_eq!(value, "20.000000 rad/s3");
            assert_eq!(limit, "10.000000 rad/s3");
            assert_eq!(time, "0.030000 s");
        }
        other => panic!("not a jerk: {other:?}"),
    }
    // Without a jmax, the same motion passes.
    std::sync::Arc::make_mut(&mut trajectory.robot).joints[0].jmax = None;
    check_positions(&trajectory, &times, |t| 20.0 * t.powi(3) / 6.0).expect("no jmax, no check");
}

#[test]
fn a_position_out_of_range_is_refused() {
    // θ1 1° past its range of ±170°.
    let mut q = home();
    q[0] = 171f64.to_radians();
    match refusal(&with(vec![dwell(q, 0.2, 2)]), 100.0) {
        KinError::SampleOutOfRange {
            joint,
            value,
            range,
            time,
            step,
            ..
        } => {
            assert_eq!(joint, "theta1");
            assert_eq!(value, "2.984513 rad");
            assert_eq!(range, "-2.967060 rad..2.967060 rad");
            assert_eq!(time, "0.000000 s");
            assert_eq!(step, "pick P1: grasp");
        }
        other => panic!("not a range: {other:?}"),
    }
}

#[test]
fn a_nan_is_refused() {
    let mut q = home();
    q[1] = f64::NAN;
    match refusal(&with(vec![dwell(q, 0.2, 0)]), 100.0) {
        KinError::SampleNotFinite {
            joint,
            quantity,
            value,
            time,
            ..
        } => {
            assert_eq!(joint, "a2");
            assert_eq!(quantity, "position");
            assert_eq!(value, "NaN");
            assert_eq!(time, "0.000000 s");
        }
        other => panic!("not a NaN: {other:?}"),
    }
}

#[test]
fn the_samples_end_at_the_refusal_and_nothing_collects_them() {
    let trajectory = jumping();
    // 50 samples pass (0 to 0.49 s), the 51st is the refusal, then nothing.
    let items: Vec<_> = trajectory.samples(100.0).collect();
    assert_eq!(items.len(), 51);
    assert!(items[..50].iter().all(Result::is_ok));
    assert!(items[50].is_err());
    assert!(trajectory.sample(100.0).is_err());
    assert!(crate::emit::trajectory::csv(&trajectory, 100.0, false).is_err());
    assert!(crate::emit::trajectory::ros(&trajectory, 100.0, &[]).is_err());
    assert!(crate::emit::render::joints_svg(&trajectory).is_err());
}

/// The rendered text of E0322 (no `.asm` produces one once the inverse
/// kinematics is right, so it is pinned here rather than as a golden).
#[test]
fn the_jump_diagnostic_reads() {
    let (file, _) = sample4();
    let e = refusal(&jumping(), 100.0);
    let text = crate::diagnostics::render(
        &file,
        &crate::diagnostics::boxed(vec![e]),
        crate::diagnostics::Style::default(),
    );
    // The joint, the step, the time, the value and the limit; the operation's span; the help.
    let expected = r#"asmc::E0322

  × joint `theta1` moves 1.000000 rad in one sample (0.010000 s) at t = 0.500000 s (`pick P1:
  │ descend`), more than its vmax 1.570796 rad/s allows (0.015708 rad)
    ╭─[examples/sample4.asm:33:5]
 32 │   AT1 "Fixing of P1 to Table" {
 33 │     pick P1
    ·     ───┬───
    ·        ╰── sampled at t = 0.500000 s
 34 │     move P1 to (200, -20, 80)
    ╰────
  help: a jump between two samples is a switch between inverse-kinematics solutions (an elbow or a
        wrist flipping), and no trajectory is written; move the poses away from where the arm
        changes configuration, or add `via` points
"#;
    assert_eq!(text, expected);
}

#[test]
fn a_sample_at_the_same_time_as_the_one_before_is_refused() {
    // Times that do not increase would divide by zero: the NaN fails the check.
    let trajectory = sample4().1;
    let e = check_positions(&trajectory, &[0.0, 0.01, 0.01], |t| t).expect_err("refused");
    assert!(
        matches!(*e, KinError::SampleAcceleration { ref value, .. } if value == "NaN rad/s2"),
        "{e:?}"
    );
}
