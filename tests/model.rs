//! The checked model of each example: taught order, SI units, resolved tasks.

use asmc::base::Dim;
use asmc::sema::model::{PartId, RobotKind, Support};
use asmc::sema::{Model, analyse};
use std::f64::consts::PI;

fn model(name: &str) -> Model {
    let path = format!("{}/examples/{name}.asm", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("example is readable");
    let ast = asmc::syntax::parse(&text).expect("example parses");
    let analysis = analyse(&ast);
    assert!(
        analysis.diagnostics.is_empty(),
        "{name}: {:?}",
        analysis.diagnostics
    );
    analysis.model.expect("a model")
}

fn names(m: &Model) -> Vec<&str> {
    m.parts.iter().map(|p| p.name.as_str()).collect()
}

#[test]
fn pendulum_taught_order_is_the_thesis_order() {
    let m = model("pendulum");
    assert_eq!(
        names(&m),
        [
            "Splate1", "Spacer1", "Spacer2", "Spacer3", "Spacer4", "Shaft", "Spiece", "Lever",
            "Splate2"
        ]
    );
    for (i, task) in m.program.tasks.iter().enumerate() {
        assert_eq!(task.part, PartId(i), "task {} places part {i}", task.label);
    }
    assert_eq!(
        m.program.tasks[6].description.as_deref(),
        Some("Insertion of Spiece into Spacer1 and Spacer2.")
    );
}

#[test]
fn units_are_converted_to_si() {
    let m = model("pendulum");
    assert_eq!(m.robot.kind, RobotKind::Cylindrical { d1: 0.6 });
    let theta1 = &m.robot.joints[0];
    assert!((theta1.range.0 + 170.0 * PI / 180.0).abs() < 1e-12);
    assert!((theta1.vmax - PI / 2.0).abs() < 1e-12);
    let a2 = &m.robot.joints[1];
    assert!((a2.range.1 - 0.7).abs() < 1e-12);
    assert!((a2.amax - 0.8).abs() < 1e-12);
    assert_eq!(m.robot.home, vec![0.0, 0.3, 0.0, 0.0]);
    assert!((m.gripper.actuation - 0.2).abs() < 1e-12);
    assert!((m.gripper.opening.1 - 0.13).abs() < 1e-12);
    let lever = m.part(m.part_named("Lever").expect("Lever"));
    assert!((lever.stock.yaw - PI / 2.0).abs() < 1e-12);
}

#[test]
fn supports_resolve_to_parts_in_taught_order() {
    let m = model("sample4");
    let place = |task: usize| m.program.tasks[task].placement.supports.clone();
    assert_eq!(place(0), vec![Support::Table]);
    assert_eq!(
        place(2),
        vec![Support::Part(PartId(0)), Support::Part(PartId(1))]
    );
    assert_eq!(place(3), vec![Support::Part(PartId(1))]);
}

#[test]
fn every_example_checks_clean() {
    for (name, parts) in [
        ("sample4", 4),
        ("random8", 8),
        ("best7", 7),
        ("worst7", 7),
        ("pendulum", 9),
    ] {
        assert_eq!(model(name).parts.len(), parts, "{name}");
    }
}

#[test]
fn the_parametric_examples_are_the_numeric_ones() {
    // Constants, expressions, frames and an included cell elaborate to
    // exactly the numbers of the numeric originals: the same model, to the
    // last bit, for each of the five.
    for name in ["sample4", "random8", "best7", "worst7", "pendulum"] {
        let numeric = model(name);
        let path = format!(
            "{}/examples/{name}-parametric.asm",
            env!("CARGO_MANIFEST_DIR")
        );
        let text = std::fs::read_to_string(&path).expect("example is readable");
        // Through the driver, which reads the cell it includes.
        let checked = asmc::check(&asmc::diagnostics::SourceFile::new(path, text));
        assert!(
            checked.diagnostics.is_empty(),
            "{name}: {} diagnostics",
            checked.diagnostics.len()
        );
        let parametric = checked.model.expect("a model");
        assert!(
            asmc::syntax::eq_ignoring_spans(&numeric, &parametric),
            "{name}"
        );
    }
}

/// The model of a source text that must check clean.
fn model_of(text: &str) -> Model {
    let ast = asmc::syntax::parse(text).expect("parses");
    let analysis = analyse(&ast);
    assert!(
        analysis.diagnostics.is_empty(),
        "{:?}",
        analysis.diagnostics
    );
    analysis.model.expect("a model")
}

#[test]
fn poses_in_turned_frames_turn_with_them() {
    // Fixture is turned by 90°; P2 is written in P1's frame, P3 in P2's: each
    // child's position turns with its parent and its yaw adds to the parent's.
    let text = std::fs::read_to_string(format!(
        "{}/tests/ui/sema/frame_in_placed_parts.asm",
        env!("CARGO_MANIFEST_DIR")
    ))
    .expect("readable");
    let m = model_of(&text);
    let at = |name: &str| {
        let id = m.part_named(name).expect("a part");
        let task = m
            .program
            .tasks
            .iter()
            .find(|t| t.part == id)
            .expect("placed");
        (task.placement.at.position, task.placement.at.yaw)
    };
    let close = |a: [f64; 3], b: [f64; 3]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12);
    let (p1, yaw1) = at("P1");
    assert!(close(p1, [0.25, -0.02, 0.0]) && (yaw1 - PI / 2.0).abs() < 1e-12);
    let (p2, yaw2) = at("P2");
    assert!(close(p2, [0.25, -0.02, 0.02]) && (yaw2 - PI / 2.0).abs() < 1e-12);
    // (20, 20) in P2, turned by 90°, is (-20, 20) from P2's origin.
    let (p3, yaw3) = at("P3");
    assert!(
        close(p3, [0.23, 0.0, 0.03]) && (yaw3 - PI).abs() < 1e-12,
        "{p3:?} {yaw3}"
    );
}

#[test]
fn a_direction_in_a_turned_frame_turns_with_it() {
    // P1 is turned by 90°: its -x is the world's -y, and (0, 1, 0) in it the
    // world's -x.
    let text = std::fs::read_to_string(format!(
        "{}/tests/ui/sema/frame_in_placed_parts.asm",
        env!("CARGO_MANIFEST_DIR")
    ))
    .expect("readable");
    for (written, dim, negative) in [
        ("-x in P1", Dim::Y, true),
        ("(0, 1, 0) in P1", Dim::X, true),
        ("-x", Dim::X, true),
    ] {
        let text = text.replace(
            "place P2 on P1 at (0, 0, 20) in P1",
            &format!("place P2 on P1 at (0, 0, 20) in P1 along {written}"),
        );
        let m = model_of(&text);
        let id = m.part_named("P2").expect("P2");
        let task = m
            .program
            .tasks
            .iter()
            .find(|t| t.part == id)
            .expect("placed");
        assert_eq!(
            (task.placement.along.dim, task.placement.along.negative),
            (dim, negative),
            "{written}"
        );
    }
}
