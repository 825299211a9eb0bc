//! Time-optimal straight lines: the compiled timing of a line against an
//! independent reference on the same path, and every sample within the
//! joints' limits at 1 kHz.
//!
//! The reference is Bobrow's forward–backward integration (Bobrow, Dubowsky
//! and Gibson 1985) on a grid of 20 000 intervals: the path q(s) solved by
//! inverse kinematics at every grid point, its derivatives by central
//! differences, the maximum velocity curve at each point by bisection (the
//! largest ṡ² for which some s̈ keeps every joint within its limits), then
//! the fastest acceleration forward from rest and the hardest braking
//! backward from rest, the profile their minimum under the curve. Clamping
//! to the curve makes it a little optimistic, so the compiled time must lie
//! between 0.995 and 1.01 of it.

use asmc::diagnostics::SourceFile;
use asmc::kin::{self, Frame, ToolPose};
use asmc::sema::model::{Model, Robot};
use asmc::traj::profile::Limits;
use asmc::traj::solve::{self, Solution};
use asmc::traj::steps::{PathKind, Step, StepKind};
use asmc::traj::timing::{self, Timing};
use asmc::traj::{Motion, Trajectory, joint_limits, lower};

/// The model of a one-part program in a cell whose robot is `robot` (its
/// declaration and its `home`).
fn model(robot: &str, home: &str) -> Model {
    let text = format!(
        "units mm deg
part P = box(10, 10, 10)
workcell C {{
  table T = box(1200, 1200, 20) @ translate(-600, -600, -20)
  {robot}
  gripper G opening 0..130 actuation 0.2 s
  stock P at (300, 0, 0)
  {home}
}}
program X on C {{ A {{ pick P
 place P on T at (350, 100, 0) }} }}
"
    );
    let checked = asmc::check(&SourceFile::new("line.asm", text));
    assert!(
        checked.diagnostics.is_empty(),
        "{:?}",
        checked.diagnostics.len()
    );
    checked.model.expect("a model")
}

fn step(kind: StepKind, target: ToolPose, path: PathKind) -> Step {
    Step {
        task: Some(0),
        op: Some(0),
        span: asmc::syntax::Span::new(0, 1),
        kind,
        target: target.frame(),
        path,
        speed: 1.0,
        blend: 0.0,
        carried: None,
        gripper: None,
        jaws: 0.1,
        task_label: "A".into(),
        label: "line".into(),
    }
}

/// The straight line from `a` to `b` compiled for the robot from its home:
/// a joint move to `a`, then the line; the trajectory, and the line's path
/// (where the tool starts and ends, and the joint values it starts at).
fn line(m: &Model, a: [f64; 3], b: [f64; 3]) -> (Trajectory, Frame, Frame, Vec<f64>) {
    let robot = &m.robot;
    let pose = |p: [f64; 3]| ToolPose {
        position: p,
        yaw: 0.0,
    };
    let steps = vec![
        step(StepKind::Approach, pose(a), PathKind::Joint),
        step(StepKind::Transfer, pose(b), PathKind::Linear { scale: 1.0 }),
    ];
    let solved = solve::solve(robot, &steps);
    assert!(solved.failure.is_none(), "{:?}", solved.failure);
    let Solution::Line { from, to, joints } = &solved.solutions[1] else {
        panic!("a line")
    };
    let start = joints[0].clone();
    let (from, to) = (*from, *to);
    let segments = lower::time(robot, &steps, &solved.solutions);
    let trajectory = Trajectory {
        robot: std::sync::Arc::new(robot.clone()),
        steps,
        segments,
    };
    (trajectory, from, to, start)
}

/// The line's timing in the trajectory.
fn timing_of(t: &Trajectory) -> &Timing {
    match &t.segments[1].motion {
        Motion::Linear(l) => &l.timing,
        other => panic!("not a line: {other:?}"),
    }
}

/// Bobrow's forward–backward integration on `n` intervals (see the module).
fn reference(robot: &Robot, from: &Frame, to: &Frame, start: &[f64], n: usize) -> f64 {
    let limits = joint_limits(robot, 1.0);
    let length = (to.translation.vector - from.translation.vector).norm();
    let h = length / n as f64;
    let mut q: Vec<Vec<f64>> = Vec::with_capacity(n + 1);
    let mut seed = start.to_vec();
    for i in 0..=n {
        let f = i as f64 / n as f64;
        let qi = kin::inverse(robot, &solve::along(from, to, f), &seed).expect("on the path");
        seed.clone_from(&qi);
        q.push(qi);
    }
    let joints = limits.len();
    let d1 = |i: usize, k: usize| {
        let (a, b) = (i.saturating_sub(1), (i + 1).min(n));
        (q[b][k] - q[a][k]) / ((b - a) as f64 * h)
    };
    let d2 = |i: usize, k: usize| {
        let i = i.clamp(1, n - 1);
        (q[i + 1][k] - 2.0 * q[i][k] + q[i - 1][k]) / (h * h)
    };
    // The range of s̈ that keeps every joint's acceleration within its limit at (i, x).
    let range = |i: usize, x: f64| {
        let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
        for (k, l) in limits.iter().enumerate().take(joints) {
            let (p, pp) = (d1(i, k), d2(i, k));
            if p.abs() < 1e-12 {
                if (pp * x).abs() > l.a {
                    return (1.0, -1.0);
                }
                continue;
            }
            let (a, b) = ((-l.a - pp * x) / p, (l.a - pp * x) / p);
            lo = lo.max(a.min(b));
            hi = hi.min(a.max(b));
        }
        (lo, hi)
    };
    let mvc: Vec<f64> = (0..=n)
        .map(|i| {
            let mut top = f64::INFINITY;
            for (k, l) in limits.iter().enumerate() {
                let p = d1(i, k).abs();
                if p > 1e-12 {
                    top = top.min((l.v / p).powi(2));
                }
            }
            let (mut lo, mut hi) = (0.0, top.min(1e6));
            if range(i, hi).0 <= range(i, hi).1 {
                return hi;
            }
            for _ in 0..80 {
                let mid = 0.5 * (lo + hi);
                let (a, b) = range(i, mid);
                if a <= b {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            lo
        })
        .collect();
    let mut fwd = vec![0.0; n + 1];
    for i in 0..n {
        let u = range(i, fwd[i]).1.max(0.0);
        fwd[i + 1] = (fwd[i] + 2.0 * h * u).min(mvc[i + 1]);
    }
    let mut bwd = vec![0.0; n + 1];
    for i in (0..n).rev() {
        let u = range(i + 1, bwd[i + 1]).0.min(0.0);
        bwd[i] = (bwd[i + 1] - 2.0 * h * u).min(mvc[i]);
    }
    let x: Vec<f64> = (0..=n).map(|i| fwd[i].min(bwd[i])).collect();
    (0..n)
        .map(|i| 2.0 * h / (x[i].sqrt() + x[i + 1].sqrt()))
        .sum()
}

/// The line's old timing: the whole line under the bound of its worst point.
fn bounded(t: &Trajectory) -> f64 {
    let Motion::Linear(l) = &t.segments[1].motion else {
        panic!("a line")
    };
    let length = l.length();
    let nodes = timing::Nodes::new(&l.nodes, length);
    timing::bounded(&nodes, &nodes.grid(length), &joint_limits(&t.robot, 1.0)).duration()
}

/// The line's time against the reference, and every sample at 1 kHz checked.
fn assert_optimal(name: &str, m: &Model, a: [f64; 3], b: [f64; 3]) -> (f64, f64) {
    let (t, from, to, start) = line(m, a, b);
    let timing = timing_of(&t);
    assert_eq!(timing.method(), "topp-ra", "{name}");
    let ours = timing.duration();
    let best = reference(&m.robot, &from, &to, &start, 20_000);
    let ratio = ours / best;
    println!(
        "{name}: {ours:.4} s, reference {best:.4} s (×{ratio:.4}), bounded {:.4} s",
        bounded(&t)
    );
    assert!(
        (0.995..=1.01).contains(&ratio),
        "{name}: {ours} s against the reference's {best} s"
    );
    let samples = t.validate(1000.0).expect("every sample within the limits");
    assert!(samples > 0);
    (ours, bounded(&t))
}

const CYLINDRICAL: &str = "robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2
    joint a2 prismatic x range 20..700 vmax 400 mm/s amax 800 mm/s2
    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2
    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2
  }";

#[test]
fn a_line_40_mm_from_the_cylindrical_robots_axis() {
    let m = model(CYLINDRICAL, "home theta1 0, a2 300, d3 0, roll 0");
    let (ours, old) = assert_optimal(
        "cylindrical, 40 mm from the axis",
        &m,
        [0.04, -0.3, 0.1],
        [0.04, 0.3, 0.1],
    );
    // θ1 turns 180° − 2·atan(40/300) in the line: the old bound ran the whole
    // line at the speed the closest point allows.
    assert!(ours < 0.5 * old, "{ours} s against {old} s");
}

#[test]
fn a_scara_line() {
    let m = model(
        "robot Arm ls6_602 { tool (0, 0, 180) }",
        "home j1 0, j2 90 deg, j3 0, j4 0",
    );
    let (ours, old) = assert_optimal("scara", &m, [0.35, -0.25, 0.1], [0.25, 0.35, 0.1]);
    assert!(ours < old, "{ours} s against {old} s");
}

#[test]
fn a_six_axis_line_near_the_wrist_singularity() {
    // The IRB 120's q5 passes 5° (its sine 0.09, over the 0.01 refused) at
    // (300, 0, 100) mm, tool down.
    let m = model("robot Arm irb120 { }", "");
    let (_, from, to, start) = line(&m, [0.3, -0.15, 0.1], [0.3, 0.15, 0.1]);
    let wrist = (0..=100)
        .map(|i| {
            let f = f64::from(i) / 100.0;
            let q = kin::inverse(&m.robot, &solve::along(&from, &to, f), &start).unwrap();
            q[4].sin().abs()
        })
        .fold(f64::INFINITY, f64::min);
    assert!(wrist > 0.01 && wrist < 0.15, "|sin q5| down to {wrist}");
    assert_optimal(
        "irb120, near the wrist",
        &m,
        [0.3, -0.15, 0.1],
        [0.3, 0.15, 0.1],
    );
}

#[test]
fn a_jerk_limited_line_holds_every_limit() {
    let jerky = CYLINDRICAL
        .replace("amax 180 deg/s2", "amax 180 deg/s2 jmax 900 deg/s3")
        .replace("amax 800 mm/s2", "amax 800 mm/s2 jmax 4000 mm/s3")
        .replace("amax 600 mm/s2", "amax 600 mm/s2 jmax 3000 mm/s3")
        .replace("amax 360 deg/s2", "amax 360 deg/s2 jmax 1800 deg/s3");
    let m = model(&jerky, "home theta1 0, a2 300, d3 0, roll 0");
    // The smoothed optimal law beats the worst point's bound far from the
    // axis (2.06 s against 3.15 s) and 40 mm from it (9.19 s against 11.13 s,
    // where the window that holds the jerk averages the faster stretches
    // into the slow one, and the margins come down until it holds).
    for (a, b) in [
        ([0.3, -0.2, 0.1], [0.3, 0.2, 0.1]),
        ([0.04, -0.3, 0.1], [0.04, 0.3, 0.1]),
    ] {
        let (t, ..) = line(&m, a, b);
        let timing = timing_of(&t);
        let (ours, old) = (timing.duration(), bounded(&t));
        println!(
            "jerk-limited {a:?}: {ours:.4} s ({}), bounded {old:.4} s",
            timing.method()
        );
        assert_eq!(timing.method(), "topp-ra+fir");
        assert!(ours <= old, "{ours} s against {old} s");
        t.validate(1000.0).expect("every sample within the limits");
        t.validate(250.0).expect("and at 250 Hz");
    }
}

#[test]
fn the_grid_check_refuses_what_breaks_a_limit() {
    // A law computed for limits twice the joints' breaks them: the check says by how much.
    let m = model(CYLINDRICAL, "home theta1 0, a2 300, d3 0, roll 0");
    let (t, ..) = line(&m, [0.2, -0.3, 0.1], [0.2, 0.3, 0.1]);
    let Motion::Linear(l) = &t.segments[1].motion else {
        panic!()
    };
    let length = l.length();
    let nodes = timing::Nodes::new(&l.nodes, length);
    let grid = nodes.grid(length);
    let limits = joint_limits(&t.robot, 1.0);
    let doubled: Vec<Limits> = limits.iter().map(|l| l.scaled(2.0)).collect();
    let fast = timing::fastest(&nodes, &grid, &doubled).expect("a timing");
    let worst = timing::check(&nodes, &fast, &limits, grid.len());
    assert!(worst.v > 1.9 || worst.a > 3.9, "{worst:?}");
    let right = timing::fastest(&nodes, &grid, &limits).expect("a timing");
    let worst = timing::check(&nodes, &right, &limits, grid.len());
    assert!(worst.v <= 1.0 && worst.a <= 1.0, "{worst:?}");
    // Twice the limits: the same path in half the time.
    assert!((fast.duration() * 2.0 / right.duration() - 1.0).abs() < 0.01);
}
