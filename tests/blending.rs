//! Blended via points: a `move` through three vias with `blend 20 mm` does
//! not stop at them, passes each within 20 mm, keeps every limit at 1 kHz,
//! and takes less time than the same move stopping at every via; the
//! collision checks see the rounded path.

use asmc::diagnostics::SourceFile;
use asmc::kin;
use asmc::sema::model::Model;
use asmc::traj::steps::StepKind;
use asmc::traj::{Motion, Trajectory};

const VIAS: &str =
    "move P1 via (-60, 345, 150), (175, 300, 150), (330, 120, 150) to (200, -20, 80)";

/// sample4 with AT1's move through three vias, `blend` written after it.
fn program(blend: &str) -> SourceFile {
    let path = format!("{}/examples/sample4.asm", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(path).expect("readable");
    let text = text.replace("move P1 to (200, -20, 80)", &format!("{VIAS}{blend}"));
    SourceFile::new("examples/blended.asm", text)
}

fn compiled(blend: &str) -> (Model, Trajectory) {
    match asmc::compile(&program(blend)) {
        Ok((model, trajectory, _)) => (model, trajectory),
        Err(d) => panic!("{blend}: {} diagnostics", d.len()),
    }
}

/// The trajectory of a program that must compile.
fn trajectory(file: &SourceFile) -> Trajectory {
    match asmc::compile(file) {
        Ok((_, t, _)) => t,
        Err(d) => panic!("{}: {} diagnostics", file.name, d.len()),
    }
}

/// The tool point at joint values `q`.
fn tool(model: &Model, q: &[f64]) -> nalgebra::Vector3<f64> {
    kin::tool_frame(&model.robot, q).translation.vector
}

#[test]
fn a_blended_move_passes_its_vias_without_stopping() {
    let (model, blended) = compiled(" blend 20 mm");
    let (_, stopping) = compiled("");
    let (a, b) = (blended.duration(), stopping.duration());
    println!("cycle: {a:.3} s blended, {b:.3} s stopping at each via");
    // AT1 alone: three stops fewer.
    let at1 = |t: &Trajectory| t.task_times()[0].1;
    println!(
        "AT1: {:.3} s blended, {:.3} s stopping",
        at1(&blended),
        at1(&stopping)
    );
    assert!(at1(&blended) < at1(&stopping) - 0.3, "{a} s against {b} s");
    blended
        .validate(1000.0)
        .expect("every sample within the limits");

    let vias: Vec<usize> = blended
        .segments
        .iter()
        .enumerate()
        .filter(|(_, s)| blended.step_of(s).kind == StepKind::Via)
        .map(|(i, _)| i)
        .collect();
    assert_eq!(vias.len(), 3);
    let mut start = 0.0;
    let starts: Vec<f64> = blended
        .segments
        .iter()
        .map(|s| {
            let t = start;
            start += s.duration;
            t
        })
        .collect();
    let samples = blended.sample(1000.0).expect("validated");
    for &i in &vias {
        let segment = &blended.segments[i];
        assert!(matches!(segment.motion, Motion::Path { .. }));
        // Where the step ends (the middle of the blend) the joints still move.
        let end = starts[i] + segment.duration;
        let (_, v, _) = blended.state(i + 1, 0.0);
        let speed = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!(speed > 0.05, "via {i}: the joints at {speed} at {end} s");
        // The tool passes within 20 mm of the via's point, and where the step
        // ends it is within them.
        let via = blended.step_of(segment).target.translation.vector;
        assert!((tool(&model, &segment.to) - via).norm() <= 0.020 + 1e-9);
        let nearest = samples
            .iter()
            .map(|s| (tool(&model, &s.positions) - via).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(nearest <= 0.020, "via {i}: {nearest} m");
        assert!(nearest > 1e-4, "via {i}: the corner is rounded, not met");
    }
    // Stopping, the joints are at rest at every via.
    for (i, s) in stopping.segments.iter().enumerate() {
        if stopping.step_of(s).kind == StepKind::Via {
            let (_, v, _) = stopping.state(i, s.duration);
            assert!(v.iter().all(|x| x.abs() < 1e-9));
        }
    }
}

#[test]
fn a_program_default_blends_every_move_and_a_move_can_stop() {
    let default = |text: &str| {
        text.replace(
            "program Sample on Cell {",
            "program Sample on Cell blend 20 mm {",
        )
    };
    let by_default = SourceFile::new("examples/blended.asm", default(&program("").text));
    let t = trajectory(&by_default);
    let own = trajectory(&program(" blend 20 mm"));
    assert_eq!(t.duration(), own.duration());
    // `blend 0 mm` on the move stops at its vias whatever the default.
    let stops = SourceFile::new(
        "examples/blended.asm",
        default(&program(" blend 0 mm").text),
    );
    let t = trajectory(&stops);
    let (_, stopping) = compiled("");
    assert_eq!(t.duration(), stopping.duration());
}

/// sample4 with a 240 mm block standing where P1's move climbs over it:
/// up from 50 mm at 90° to 300 mm at 60° (over the block), down to 50 mm at
/// 30°, all 400 mm from the robot's axis; `blend` on that move.
fn over_the_block(blend: &str) -> SourceFile {
    let path = format!("{}/examples/sample4.asm", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(path)
        .expect("readable")
        .replace(
            "part P4 = cylinder(r: 15, h: 30)",
            "part P4 = cylinder(r: 15, h: 30)\npart Block = box(40, 40, 240)",
        )
        .replace(
            "stock P4 at (-120, 330, 0)",
            "stock P4 at (-120, 330, 0)\n  stock Block at (-300, -300, 0)",
        )
        .replace(
            "program Sample on Cell {",
            "program Sample on Cell {\n  AT0 {\n    pick Block\n    move Block to (180, 326.4, 260)\n    place Block on Table at (180, 326.4, 0)\n  }\n",
        )
        .replace(
            "move P1 to (200, -20, 80)",
            &format!("move P1 via (-20, 380, 50), (180, 326.4, 300), (326.4, 180, 50) to (200, -20, 80){blend}"),
        );
    SourceFile::new("examples/blocked.asm", text)
}

#[test]
fn the_collision_checks_see_the_rounded_corner() {
    // Stopping at the top, or rounding it within 5 mm, P1 clears the block.
    for blend in ["", " blend 5 mm"] {
        if let Err(d) = asmc::compile(&over_the_block(blend)) {
            panic!(
                "{blend}: {:?}",
                d.iter().map(|d| d.to_string()).collect::<Vec<_>>()
            );
        }
    }
    // Rounded within 200 mm, the path cuts under the top, into the block.
    let errors = match asmc::compile(&over_the_block(" blend 200 mm")) {
        Ok(_) => panic!("the rounded corner cuts into the block"),
        Err(d) => d,
    };
    let collision = errors
        .iter()
        .find(|d| d.code().is_some_and(|c| c.to_string() == "asmc::E0304"))
        .unwrap_or_else(|| {
            panic!(
                "{:?}",
                errors.iter().map(|d| d.to_string()).collect::<Vec<_>>()
            )
        });
    let text = format!("{collision} {:?}", collision.help().map(|h| h.to_string()));
    assert!(text.contains("Block") && text.contains("blend"), "{text}");
}

/// The shipped pendulum taught through two vias a move: rounded within
/// 20 mm, the cycle is 77.273 s; stopping at every via (`blend 0 mm`),
/// 83.383 s. Every sample of both within the limits at 1 kHz.
#[test]
fn the_pendulum_through_vias_is_six_seconds_faster_blended() {
    let path = format!("{}/examples/pendulum-vias.asm", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(path).expect("readable");
    let blended = trajectory(&SourceFile::new("examples/pendulum-vias.asm", text.clone()));
    let stopping = trajectory(&SourceFile::new(
        "examples/pendulum-vias.asm",
        text.replace("blend 20 mm {", "blend 0 mm {"),
    ));
    assert_eq!(format!("{:.3}", blended.duration()), "77.273");
    assert_eq!(format!("{:.3}", stopping.duration()), "83.383");
    blended.validate(1000.0).expect("within the limits");
    stopping.validate(1000.0).expect("within the limits");
}
