//! Trajectory generation: microseconds per segment.
//!
//! Times the closed-form, synchronized, time-optimal rest-to-rest segment of
//! a 4-joint robot (trapezoids, then S-curves with a jerk limit) over many
//! random moves, and the whole compilation of the pendulum program.
//!
//! Then inverse kinematics per pose, closed form (UR5e, IRB 120) and
//! numeric (the SCARA), through `kin::inverse` with its choice of turns and
//! branch, and the compilation of the UR5e pendulum.
//!
//! Then the collision pass alone on the examples, and a lowering whose
//! joint move is planned around a wall.
//!
//! Then the time-optimal parameterisation of one path (the cylindrical
//! robot's straight line 40 mm from its axis, 600 mm long) on grids of 100
//! and 1 000 intervals: TOPP-RA alone, and with the dense check of every
//! limit that the compiler runs before it takes a timing.
//!
//! Run with `cargo bench --bench traj`.

use asmc::diagnostics::SourceFile;
use asmc::traj::joint_motion;
use asmc::traj::profile::Limits;
use std::time::Instant;

fn main() {
    let mut seed = 0x1234_5678_9abc_def0u64;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let moves: Vec<(Vec<f64>, Vec<f64>)> = (0..100_000)
        .map(|_| {
            (
                (0..4).map(|_| next() * 2.0 - 1.0).collect(),
                (0..4).map(|_| next() * 2.0 - 1.0).collect(),
            )
        })
        .collect();
    for (label, jerk) in [("trapezoid", None), ("S-curve", Some(20.0))] {
        let limits = vec![
            Limits {
                v: 1.5,
                a: 3.0,
                j: jerk
            };
            4
        ];
        let t = Instant::now();
        let mut total = 0.0;
        for (from, to) in &moves {
            total += joint_motion(from, to, &limits).1;
        }
        let elapsed = t.elapsed().as_secs_f64();
        println!(
            "{label}: {} segments of 4 joints in {:.1} ms: {:.3} µs per segment (total motion {:.0} s)",
            moves.len(),
            elapsed * 1e3,
            elapsed / moves.len() as f64 * 1e6,
            total
        );
    }
    for example in ["pendulum", "ur5e-pendulum"] {
        let path = format!("{}/examples/{example}.asm", env!("CARGO_MANIFEST_DIR"));
        let file = SourceFile::new(
            format!("{example}.asm"),
            std::fs::read_to_string(path).expect("readable"),
        );
        let t = Instant::now();
        let (_, trajectory, _) = asmc::compile(&file).map_err(|d| d.len()).expect("compiles");
        let elapsed = t.elapsed().as_secs_f64();
        println!(
            "{example}: check + lower + collision checks of {} segments in {:.1} ms ({:.0} µs per segment, cycle {:.3} s)",
            trajectory.segments.len(),
            elapsed * 1e3,
            elapsed / trajectory.segments.len() as f64 * 1e6,
            trajectory.duration()
        );
    }
    parameterisation();
    collisions();
    inverse_kinematics(&mut next);
    closed_forms(&mut next);
}

/// TOPP-RA on grids of 100 and 1 000 intervals (the best of 20 runs).
fn parameterisation() {
    use asmc::traj::timing::{self, Shape, Side};
    use asmc::traj::topp::{GridPoint, Law};
    // θ1, a2, d3, roll along the line x = 40 mm, y from −300 to 300 mm.
    let q = |s: f64| {
        let y = s - 0.3;
        let theta = y.atan2(0.04);
        vec![theta, (0.04f64 * 0.04 + y * y).sqrt(), 0.5, -theta]
    };
    let deg = std::f64::consts::PI / 180.0;
    let limits = [
        Limits {
            v: 90.0 * deg,
            a: 180.0 * deg,
            j: None,
        },
        Limits {
            v: 0.4,
            a: 0.8,
            j: None,
        },
        Limits {
            v: 0.3,
            a: 0.6,
            j: None,
        },
        Limits {
            v: 180.0 * deg,
            a: 360.0 * deg,
            j: None,
        },
    ];
    for n in [100usize, 1000] {
        let nodes: Vec<Vec<f64>> = (0..=2000).map(|i| q(0.6 * i as f64 / 2000.0)).collect();
        let shape = timing::Nodes::new(&nodes, 0.6);
        let points = timing::even(0.6, n);
        let grid: Vec<GridPoint> = points
            .iter()
            .map(|&s| {
                let d = shape.derivatives(s, Side::Right);
                GridPoint::smooth(s, d.d1, d.d2)
            })
            .collect();
        let best = |f: &mut dyn FnMut() -> f64| {
            let mut fastest = f64::INFINITY;
            let mut value = 0.0;
            for _ in 0..20 {
                let t = Instant::now();
                value = f();
                fastest = fastest.min(t.elapsed().as_secs_f64());
            }
            (fastest, value)
        };
        let (bare, duration) = best(&mut || Law::new(&grid, &limits).expect("a law").duration());
        let (checked, _) = best(&mut || {
            timing::fastest(&shape, &points, &limits)
                .expect("a timing")
                .duration()
        });
        println!(
            "TOPP-RA, {n} intervals: {:.1} µs alone, {:.1} µs with the check (the line in {duration:.4} s)",
            bare * 1e6,
            checked * 1e6
        );
    }
}

/// The collision pass alone, over every segment of each example (the best
/// of five runs), and the planner's detour of the wall golden.
fn collisions() {
    for example in [
        "examples/pendulum",
        "examples/ur5e-pendulum",
        "examples/scara-sample4",
        "tests/ui/kin/detour_around_wall",
    ] {
        let path = format!("{}/{example}.asm", env!("CARGO_MANIFEST_DIR"));
        let file = SourceFile::new(example, std::fs::read_to_string(path).expect("readable"));
        let (model, scene, _) = asmc::checked_program(&file, "a benchmark").expect("checks");
        let compiled = asmc::traj::lower(&model, &scene)
            .map_err(|e| e.len())
            .expect("compiles");
        let trajectory = &compiled.trajectory;
        let best = (0..5)
            .map(|_| {
                let t = Instant::now();
                let report =
                    asmc::traj::collide::check(&model, &scene, trajectory, model.clearance);
                assert!(report.collision.is_none());
                t.elapsed().as_secs_f64()
            })
            .fold(f64::INFINITY, f64::min);
        let t = Instant::now();
        let lowered = asmc::traj::lower(&model, &scene)
            .map_err(|e| e.len())
            .expect("compiles");
        let lowering = t.elapsed().as_secs_f64();
        println!(
            "{example}: collision checks of {} segments in {:.1} ms ({:.0} µs per segment); lowering with them {:.1} ms, {} detours",
            trajectory.segments.len(),
            best * 1e3,
            best / trajectory.segments.len() as f64 * 1e6,
            lowering * 1e3,
            lowered.detours.len()
        );
    }
}

/// Microseconds per `kin::inverse` of random reachable poses, from a nearby
/// configuration (as along a path) and from a random one (as a joint move).
fn inverse_kinematics(next: &mut impl FnMut() -> f64) {
    for name in ["ur5e", "irb120", "ls6_602"] {
        let Some(robot) = robot_of(name) else {
            continue;
        };
        let inside = |next: &mut dyn FnMut() -> f64| -> Vec<f64> {
            robot
                .joints
                .iter()
                .map(|j| j.range.0.max(-6.0) + next() * (j.range.1.min(6.0) - j.range.0.max(-6.0)))
                .collect()
        };
        let poses: Vec<(Vec<f64>, asmc::kin::Frame, Vec<f64>)> = (0..2000)
            .map(|_| {
                let q = inside(next);
                let far = inside(next);
                (q.clone(), asmc::kin::forward(&robot, &q), far)
            })
            .collect();
        for (label, nearby) in [("from nearby", true), ("from afar", false)] {
            let t = Instant::now();
            let mut solved = 0;
            for (q, target, far) in &poses {
                let near: Vec<f64> = if nearby {
                    q.iter().map(|v| v + 0.01).collect()
                } else {
                    far.clone()
                };
                solved += usize::from(asmc::kin::inverse(&robot, target, &near).is_ok());
            }
            let elapsed = t.elapsed().as_secs_f64();
            println!(
                "{name} IK {label}: {:.2} µs per pose ({solved} of {} solved)",
                elapsed / poses.len() as f64 * 1e6,
                poses.len()
            );
        }
    }
}

/// Microseconds per closed-form solve alone (`ur::inverse`, `opw::inverse`:
/// every solution, before the choice of turns and branch).
fn closed_forms(next: &mut impl FnMut() -> f64) {
    use asmc::kin::{opw, ur};
    let qs: Vec<[f64; 6]> = (0..20_000)
        .map(|_| std::array::from_fn(|_| (next() - 0.5) * 6.0))
        .collect();
    let poses: Vec<_> = qs.iter().map(|q| ur::forward(&ur::UR5E, q)).collect();
    let t = Instant::now();
    let found: usize = poses
        .iter()
        .zip(&qs)
        .map(|(p, q)| ur::inverse(&ur::UR5E, p, q).len())
        .sum();
    let ur_time = t.elapsed().as_secs_f64() / poses.len() as f64 * 1e6;
    let poses: Vec<_> = qs.iter().map(|q| opw::forward(&opw::IRB120, q)).collect();
    let t = Instant::now();
    let found_opw: usize = poses
        .iter()
        .zip(&qs)
        .map(|(p, q)| opw::inverse(&opw::IRB120, p, q).len())
        .sum();
    let opw_time = t.elapsed().as_secs_f64() / poses.len() as f64 * 1e6;
    println!(
        "closed forms alone: UR5e {ur_time:.2} µs per pose ({:.2} solutions), IRB 120 {opw_time:.2} µs ({:.2} solutions)",
        found as f64 / qs.len() as f64,
        found_opw as f64 / qs.len() as f64
    );
}

/// A library robot, through a whole program (a workcell alone has no model).
fn robot_of(name: &str) -> Option<asmc::sema::model::Robot> {
    let text = format!(
        "units mm deg\npart P = box(10, 10, 10)\nworkcell C {{\n  table T = box(1000, 1000, 10) @ translate(-500, -500, -10)\n  robot Arm {name} {{ tool (0, 0, 100) }}\n  gripper G opening 0..50\n  stock P at (300, 0, 0)\n}}\nprogram Pr on C {{\n  A {{ pick P place P on T at (300, 100, 0) }}\n}}\n"
    );
    asmc::check(&SourceFile::new("bench.asm", text))
        .model
        .map(|m| m.robot)
}
