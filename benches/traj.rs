//! Trajectory generation: microseconds per segment.
//!
//! Times the closed-form, synchronized, time-optimal rest-to-rest segment of
//! a 4-joint robot (trapezoids, then S-curves with a jerk limit) over many
//! random moves, and the whole compilation of the pendulum program.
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
    let path = format!("{}/examples/pendulum.asm", env!("CARGO_MANIFEST_DIR"));
    let file = SourceFile::new(
        "pendulum.asm",
        std::fs::read_to_string(path).expect("readable"),
    );
    let t = Instant::now();
    let (_, trajectory, _) = asmc::compile(&file).map_err(|d| d.len()).expect("compiles");
    let elapsed = t.elapsed().as_secs_f64();
    println!(
        "pendulum: check + lower + collision checks of {} segments in {:.1} ms ({:.0} µs per segment, cycle {:.3} s)",
        trajectory.segments.len(),
        elapsed * 1e3,
        elapsed / trajectory.segments.len() as f64 * 1e6,
        trajectory.duration()
    );
}
