//! Whole-robot collision checks: what must be caught is caught (the
//! goldens under `tests/ui/kin/` show the diagnostics), what must pass
//! passes, a path planned around an obstacle is clear at every millisecond,
//! and the continuous check sees a wall that samples step over.

use asmc::diagnostics::SourceFile;
use asmc::traj::collide;
use asmc::traj::lower::Compiled;
use proptest::prelude::*;

mod common;

fn file(path: &str) -> SourceFile {
    let full = format!("{}/{path}", env!("CARGO_MANIFEST_DIR"));
    SourceFile::new(path, std::fs::read_to_string(&full).expect("readable"))
}

fn compiled(source: &SourceFile) -> (asmc::sema::Model, asmc::geom::Scene, Compiled) {
    let (model, scene, _) = asmc::checked_program(source, "a test").expect("checks");
    let Ok(compiled) = asmc::traj::lower(&model, &scene) else {
        panic!("{} does not compile", source.name);
    };
    (model, scene, compiled)
}

use common::EXAMPLES;

#[test]
fn the_examples_compile_without_detours_and_touch_nothing_at_100_hz() {
    for name in EXAMPLES {
        let source = file(&format!("examples/{name}.asm"));
        let (model, scene, c) = compiled(&source);
        assert_eq!(c.detours.len(), 0, "{name}");
        let touch = collide::first_touch_sampled(&model, &scene, &c.trajectory, 100.0);
        assert_eq!(touch, None, "{name}");
        // Every task reports how near it came; nothing is closer than 0.1 mm.
        assert_eq!(
            c.nearest.iter().filter(|n| n.task.is_some()).count(),
            model.program.tasks.len(),
            "{name}"
        );
        assert!(
            c.nearest.iter().all(|n| n.distance > collide::TOUCH),
            "{name}"
        );
    }
}

#[test]
fn a_move_through_a_wall_is_planned_over_it_and_clear_at_1_khz() {
    let source = file("tests/ui/kin/detour_around_wall.asm");
    let (model, scene, c) = compiled(&source);
    assert_eq!(c.detours.len(), 1);
    let d = &c.detours[0];
    assert_eq!(c.trajectory.steps[d.step].label, "move P: via");
    assert_eq!(
        (d.hit.what.as_str(), d.hit.other.as_str()),
        ("Grip/body", "Wall")
    );
    assert_eq!(d.waypoints.len(), 3);
    assert!(d.duration > d.default_duration);
    // Its corner rounded and the whole path timed as one: 1.973 s, where
    // stopping at the waypoint took 2.461 s (the collided default, 1.968 s).
    assert!(d.rounded);
    assert!(d.duration < 2.0, "{} s", d.duration);
    // The path in the trajectory is the planned one, and it is clear at
    // every millisecond, within every joint's limits.
    let segment = c
        .trajectory
        .segments
        .iter()
        .find(|s| s.step == d.step)
        .expect("the step moves");
    assert!(matches!(segment.motion, asmc::traj::Motion::Path { .. }));
    assert_eq!(
        collide::first_touch_sampled(&model, &scene, &c.trajectory, 1000.0),
        None
    );
    assert!(c.trajectory.validate(1000.0).is_ok());
}

#[test]
fn a_planned_path_is_the_same_every_time() {
    let source = file("tests/ui/kin/detour_around_wall.asm");
    let (_, _, a) = compiled(&source);
    let (_, _, b) = compiled(&source);
    assert_eq!(a.detours, b.detours);
}

#[test]
fn the_continuous_check_sees_a_thin_wall_that_samples_step_over() {
    let source = file("tests/ui/kin/thin_wall_at_full_speed.asm");
    let (model, scene, _) = asmc::checked_program(&source, "a test").expect("checks");
    let Err(errors) = asmc::traj::lower(&model, &scene) else {
        panic!("a part through a wall compiles");
    };
    let [asmc::traj::KinError::Collision { hit, .. }] = errors.as_slice() else {
        panic!("one collision: {errors:?}");
    };
    assert_eq!(hit.other, "Wall");
}

/// A cell of a wall and a part whose taught via point is anywhere around
/// it: whatever the compiler accepts touches nothing at any millisecond.
fn walled(wall_x: i32, via: (i32, i32, i32)) -> String {
    let text = std::fs::read_to_string(format!(
        "{}/tests/ui/kin/detour_around_wall.asm",
        env!("CARGO_MANIFEST_DIR")
    ))
    .expect("readable");
    text.replace(
        "place Wall on Table at (170, -100, 0)",
        &format!("place Wall on Table at ({wall_x}, -100, 0)"),
    )
    .replace(
        "move P via (110, -10, 30) to (110, -10, 10)",
        &format!(
            "move P via ({}, {}, {}) to (110, -10, 10)",
            via.0, via.1, via.2
        ),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(8))]

    #[test]
    fn what_compiles_touches_nothing(wall_x in 150i32..260, x in 60i32..300, y in -150i32..150, z in 10i32..200) {
        let source = SourceFile::new("walled.asm", walled(wall_x, (x, y, z)));
        let Ok((model, scene, _)) = asmc::checked_program(&source, "a test") else {
            return Ok(());
        };
        if let Ok(c) = asmc::traj::lower(&model, &scene) {
            prop_assert_eq!(collide::first_touch_sampled(&model, &scene, &c.trajectory, 1000.0), None);
        }
    }
}

#[test]
fn a_urdf_collision_mesh_is_its_convex_hull_and_an_unreadable_one_a_bar() {
    let source = file("tests/ui/kin/collision_mesh_not_read.asm");
    let (model, scene, _) = asmc::checked_program(&source, "a test").expect("checks");
    let shape = collide::gripper_shape(&model, &scene);
    let (links, unread) = collide::bodies::links(&model.robot, &shape);
    let unread: Vec<&str> = unread.iter().map(|(link, _)| link.as_str()).collect();
    assert_eq!(unread, ["upper_arm_link", "forearm_link"]);
    // The base's box, 150 × 150 × 90 mm, from its STL's hull.
    let base = links
        .iter()
        .find(|b| b.name == "base_link")
        .expect("the base's mesh");
    let frames = collide::bodies::Frames::new(&model.robot, &model.robot.home);
    let b = base.placed(&frames).aabb;
    let size = [0, 1, 2].map(|k| ((b.maxs[k] - b.mins[k]) * 1e3).round());
    assert_eq!(size, [150.0, 150.0, 90.0]);
    // The two links without a readable mesh are bars, named after their joints.
    assert!(links.iter().any(|b| b.name == "Arm/shoulder_lift_joint"));
}
