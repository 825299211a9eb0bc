//! The motion-step IR and the passes of lowering, each alone: the steps of
//! the five examples pinned (`asmc compile --emit steps`, text and JSON),
//! their shape, the steps without kinematics, collisions as data, and a
//! colliding taught `move` dropped by resequencing from that data.

use asmc::diagnostics::SourceFile;
use asmc::traj::KinError;
use asmc::traj::steps::{GripperEvent, PathKind, StepKind};

const EXAMPLES: [&str; 5] = ["sample4", "random8", "best7", "worst7", "pendulum"];

fn example(name: &str) -> SourceFile {
    let path = format!("{}/examples/{name}.asm", env!("CARGO_MANIFEST_DIR"));
    SourceFile::new(
        format!("examples/{name}.asm"),
        std::fs::read_to_string(&path).expect("readable"),
    )
}

fn pinned(name: &str, actual: &str) {
    let path = format!("{}/tests/golden/steps/{name}", env!("CARGO_MANIFEST_DIR"));
    if std::env::var_os("ASMC_BLESS").is_some() {
        std::fs::create_dir_all(format!("{}/tests/golden/steps", env!("CARGO_MANIFEST_DIR")))
            .expect("bless");
        std::fs::write(&path, actual).expect("bless");
    }
    let expected = std::fs::read_to_string(&path).expect("the golden (ASMC_BLESS=1 writes it)");
    for (i, (a, b)) in actual.lines().zip(expected.lines()).enumerate() {
        assert_eq!(a, b, "line {} of tests/golden/steps/{name}", i + 1);
    }
    assert_eq!(actual.lines().count(), expected.lines().count(), "{name}");
}

#[test]
fn the_steps_of_the_five_examples_are_pinned() {
    for name in EXAMPLES {
        let file = example(name);
        let (model, steps, warnings) = asmc::motion_steps(&file).expect("the examples check");
        assert!(warnings.is_empty());
        pinned(
            &format!("{name}.txt"),
            &asmc::emit::steps::text(&model, &steps, &file),
        );
        pinned(
            &format!("{name}.json"),
            &asmc::emit::steps::json(&model, &steps, &file),
        );
    }
}

#[test]
fn sample4_has_39_steps_each_task_picking_and_placing_its_part() {
    let (model, steps, _) = asmc::motion_steps(&example("sample4")).expect("checks");
    // 4 tasks of pick (4 steps), move (1), place (4 or 5), and the return home.
    assert_eq!(steps.len(), 39);
    let kinds: Vec<StepKind> = steps
        .iter()
        .filter(|s| s.task == Some(0))
        .map(|s| s.kind)
        .collect();
    use StepKind::*;
    assert_eq!(
        kinds,
        [
            Approach, Descend, Grasp, Lift, Transfer, Approach, Descend, Insert, Release, Retreat
        ]
    );
    // The gripper closes on each part once and lets it go once, in its own
    // task; the part is carried from the grasp to the insertion.
    for (t, task) in model.program.tasks.iter().enumerate() {
        let mine: Vec<_> = steps.iter().filter(|s| s.task == Some(t)).collect();
        let events: Vec<GripperEvent> = mine.iter().filter_map(|s| s.gripper).collect();
        assert_eq!(
            events,
            [
                GripperEvent::Close(task.part),
                GripperEvent::Open(task.part)
            ]
        );
        let carried: Vec<StepKind> = mine
            .iter()
            .filter(|s| s.carried == Some(task.part))
            .map(|s| s.kind)
            .collect();
        assert_eq!(carried.first(), Some(&Grasp));
        assert_eq!(carried.last(), Some(&Insert));
        assert!(
            mine.iter()
                .all(|s| s.carried.is_none_or(|p| p == task.part))
        );
    }
    let home = steps.last().expect("steps");
    assert_eq!(
        (home.kind, home.path, home.task),
        (Home, PathKind::Home, None)
    );
}

#[test]
fn every_segment_of_a_compiled_program_moves_one_step_in_order() {
    for name in EXAMPLES {
        let (_, trajectory, _) = asmc::compile(&example(name)).expect("compiles");
        let moved: Vec<usize> = trajectory.segments.iter().map(|s| s.step).collect();
        assert!(moved.windows(2).all(|w| w[0] < w[1]), "{name}");
        assert!(moved.iter().all(|&i| i < trajectory.steps.len()), "{name}");
        // A step without a segment is a straight line of no length.
        for (i, step) in trajectory.steps.iter().enumerate() {
            if !moved.contains(&i) {
                assert!(
                    matches!(step.path, PathKind::Linear { .. }),
                    "{name} step {i}"
                );
            }
        }
    }
}

/// sample4 with an arm that reaches out 320 mm at most.
fn out_of_reach() -> SourceFile {
    let text = example("sample4").text.replace(
        "joint a2 prismatic x range 100..700",
        "joint a2 prismatic x range 100..320",
    );
    SourceFile::new("short.asm", text)
}

#[test]
fn the_steps_need_no_kinematics() {
    let file = out_of_reach();
    assert_ne!(file.text, example("sample4").text, "the edit applies");
    // The steps are laid out as for the real arm, 39 of them …
    let (_, steps, _) = asmc::motion_steps(&file).expect("the steps need no inverse kinematics");
    let (_, full, _) = asmc::motion_steps(&example("sample4")).expect("checks");
    assert_eq!(steps.len(), 39);
    assert_eq!(steps, full);
    // … and the inverse kinematics then refuses the first pick, 425 mm out.
    let Err(errors) = asmc::compile(&file) else {
        panic!("out of reach, yet compiled");
    };
    assert_eq!(
        errors[0].code().map(|c| c.to_string()).as_deref(),
        Some("asmc::E0302")
    );
}

#[test]
fn a_collision_is_data_naming_its_task_operation_and_obstacle() {
    let path = format!(
        "{}/tests/ui/kin/collision_on_the_way.asm",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(path).expect("the golden input");
    let file = SourceFile::new("collision.asm", text);
    let checked = asmc::check(&file);
    let (model, scene) = (
        checked.model.expect("checks"),
        checked.scene.expect("scene"),
    );
    let Err(errors) = asmc::traj::lower(&model, &scene) else {
        panic!("no collision");
    };
    let [KinError::Collision { hit, .. }] = errors.as_slice() else {
        panic!("one collision: {errors:?}");
    };
    // AT2's second operation, the `move` (its via step), meets P1.
    assert_eq!((hit.task, hit.op), (1, 1));
    assert_eq!((hit.what.as_str(), hit.other.as_str()), ("P2", "P1"));
    let (_, steps, _) = asmc::motion_steps(&file).expect("steps");
    assert_eq!(steps[hit.step].kind, StepKind::Via);
}

/// The two-part cell of `tests/ui/kin/collision_on_the_way.asm` with two
/// independent parts: P2's taught `move` passes through where P1 ends.
/// Taught (P2 first) it is clear; in the order P1, P2 it collides.
fn detour() -> String {
    let path = format!(
        "{}/tests/ui/kin/collision_on_the_way.asm",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(path).expect("the golden input");
    let cell = &text[..text.find("program ").expect("a program")];
    format!(
        "{cell}program Detour on Cell {{
  AT1 \"P2 beside\" {{
    pick P2
    move P2 via (255, -15, 5) to (350, 150, 100)
    place P2 on Table at (350, 150, 0)
  }}

  AT2 \"P1 in the way\" {{
    pick P1
    place P1 on Table at (250, -20, 0)
  }}
}}
"
    )
}

#[test]
fn resequencing_drops_the_colliding_move_from_the_collision_data() {
    let text = detour();
    let file = SourceFile::new("detour.asm", text.as_str());
    let ast = asmc::syntax::parse(&text).expect("parses");
    let (_, plan, _) = asmc::plan(&file).expect("plans");
    assert_eq!(
        plan.sequence_count().map(|c| c.to_string()).as_deref(),
        Some("2")
    );
    let Ok(taught) = asmc::reseq::program(&ast, &plan, &[0, 1], "1") else {
        panic!("the taught order is clear");
    };
    assert!(taught.dropped.is_empty());
    let Ok(swapped) = asmc::reseq::program(&ast, &plan, &[1, 0], "2") else {
        panic!("the swapped order compiles once the move is dropped");
    };
    assert_eq!(
        swapped.dropped,
        ["move P2 via (255, -15, 5) to (350, 150, 100)"]
    );
    assert!(
        swapped
            .text
            .contains("// asmc: removed `move P2 via (255, -15, 5) to (350, 150, 100)`: `P2` hits `P1` during `move P2: via`"),
        "{}",
        swapped.text
    );
    // What is written checks and compiles as it stands.
    asmc::compile(&SourceFile::new("seq-2.asm", swapped.text)).expect("compiles");
}

#[test]
fn compile_emit_steps_prints_the_table_and_refuses_json_for_a_trajectory() {
    let asmc = env!("CARGO_BIN_EXE_asmc");
    let run = |args: &[&str]| {
        std::process::Command::new(asmc)
            .args(args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .expect("runs")
    };
    let out = run(&["compile", "examples/sample4.asm", "--emit", "steps"]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).expect("UTF-8");
    assert!(
        text.starts_with("Sample on Cell: 39 motion steps\n"),
        "{text}"
    );
    let out = run(&[
        "compile",
        "examples/sample4.asm",
        "--emit",
        "steps",
        "--format",
        "json",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(json["steps"].as_array().map(Vec::len), Some(39));
    // A trajectory's format is its file's: `--format json` alone is a usage error.
    let out = run(&["compile", "examples/sample4.asm", "--format", "json"]);
    assert_eq!(out.status.code(), Some(2));
}

/// docs/language.md §6.2, docs/compiling.md §9: a `move` target without a yaw
/// is reached at the yaw the part is held at (here 90°, its stock yaw), not
/// at yaw 0: the move does not turn the part.
#[test]
fn a_move_without_a_yaw_keeps_the_held_yaw() {
    let text = std::fs::read_to_string(format!(
        "{}/examples/sample4.asm",
        env!("CARGO_MANIFEST_DIR")
    ))
    .expect("readable")
    .replace(
        "stock P4 at (-120, 330, 0)",
        "stock P4 at (-120, 330, 0) yaw 90 deg",
    )
    .replace(
        "place P4 on P2 at (300, 50, 20)",
        "place P4 on P2 at (300, 50, 20) yaw 90 deg",
    );
    assert!(
        text.contains("move P4 to (300, 50, 100)\n"),
        "the move has no yaw"
    );
    let file = SourceFile::new("held-yaw.asm", text);
    let (_, steps, _) = asmc::motion_steps(&file).expect("checks");
    let moved = steps
        .iter()
        .find(|s| s.label == "move P4")
        .expect("the move's step");
    let yaw = asmc::kin::ToolPose::of_frame(&moved.target)
        .expect("upright")
        .yaw;
    assert!(
        (yaw.to_degrees() - 90.0).abs() < 1e-9,
        "`move P4` at yaw {} deg, the held yaw is 90 deg",
        yaw.to_degrees()
    );
}

/// The bar slid through the bracket's window: `pick Bar approach 30 mm
/// depart 40 mm`, `place … along -x from 130 mm depart 60 mm speed 50%`.
fn bar(speed: &str) -> SourceFile {
    let text = include_str!("ui/kin/bar_through_window.asm").replace(" speed 50%", speed);
    SourceFile::new("bar_through_window.asm", text)
}

#[test]
fn operation_parameters_shape_the_steps() {
    let (_, steps, _) = asmc::motion_steps(&bar(" speed 50%")).expect("checks");
    let at = |label: &str| {
        let step = steps
            .iter()
            .find(|s| s.label == label)
            .unwrap_or_else(|| panic!("{label}"));
        (step.target.translation.vector, step.speed)
    };
    let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
    let (grasp, _) = at("pick Bar: grasp");
    // Straight down the last 30 mm to the grasp, straight up 40 mm from it.
    assert!(close(at("pick Bar: approach").0.z - grasp.z, 0.03));
    assert!(close(at("pick Bar: lift").0.z - grasp.z, 0.04));
    // The insertion starts 130 mm from the goal along +x, and goes -x.
    let (start, speed) = at("place Bar: descend");
    let (goal, _) = at("place Bar: insert");
    assert!(close(start.x - goal.x, 0.13) && close(start.y, goal.y) && close(start.z, goal.z));
    // Backed out the way it came, then straight up 60 mm.
    let (withdrawn, _) = at("place Bar: withdraw");
    assert!(close(at("place Bar: retreat").0.z - withdrawn.z, 0.06));
    // Every step of the place keeps to half the limits; the pick to all.
    assert_eq!(speed, 0.5);
    assert_eq!(at("pick Bar: lift").1, 1.0);
}

#[test]
fn half_the_speed_takes_twice_the_time() {
    // Velocity, acceleration and jerk scaled by k, k², k³: the same motion
    // in 1/k the time, step for step.
    let time = |speed: &str, label: &str| {
        let file = bar(speed);
        let (model, scene, _) = asmc::checked_program(&file, "a test").expect("checks");
        let compiled = asmc::traj::lower(&model, &scene).expect("compiles");
        let t = &compiled.trajectory;
        t.segments
            .iter()
            .filter(|s| t.steps[s.step].label == label)
            .map(|s| s.duration)
            .sum::<f64>()
    };
    for label in [
        "place Bar: approach",
        "place Bar: insert",
        "place Bar: retreat",
    ] {
        let (full, half) = (time("", label), time(" speed 50%", label));
        assert!(
            full > 0.0 && (half - 2.0 * full).abs() < 1e-9 * full,
            "{label}: {full} {half}"
        );
    }
}
