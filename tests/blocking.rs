//! The planner's blocking rule (docs/planning.md, section 4.3): a part in the
//! way of another's insertion, swept along its direction, must come after it.
//! For parts inserted from above it equals the thesis' footprint rule, matrix
//! for matrix; for a side insertion it also finds what stands beside the part
//! in plan, in the way of the push.

use asmc::diagnostics::SourceFile;
use asmc::plan::{self, Rule};
use proptest::prelude::*;

const CELL: &str = "workcell Cell {
  table Table = box(1600, 1600, 20) @ translate(-800, -800, -20)
  robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2
    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2
    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2
    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2
  }
  gripper Grip opening 0..130 actuation 0.2 s
";

/// The model and scene of a program that must check clean.
fn checked(text: &str) -> (asmc::sema::Model, asmc::geom::Scene) {
    let c = asmc::check(&SourceFile::new("blocking.asm", text));
    assert!(
        c.diagnostics.is_empty(),
        "{:?}\n{text}",
        c.diagnostics
            .iter()
            .map(|d| d.to_string())
            .collect::<Vec<_>>()
    );
    (c.model.expect("a model"), c.scene.expect("a scene"))
}

/// Boxes `(x, y, width, depth, height)` dropped on the table in order, each
/// coming to rest on the highest of what is under it (the table, or every
/// box below whose top it reaches): a valid scene of top-down insertions
/// whose footprints overlap in every way.
fn dropped(boxes: &[(u32, u32, u32, u32, u32)]) -> String {
    let mut text = String::from("units mm deg\n\n");
    for (i, (_, _, w, d, h)) in boxes.iter().enumerate() {
        text.push_str(&format!("part P{i} = box({w}, {d}, {h})\n"));
    }
    text.push('\n');
    text.push_str(CELL);
    for i in 0..boxes.len() {
        text.push_str(&format!(
            "  stock P{i} at ({}, 600, 0)\n",
            -700 + 100 * i as i32
        ));
    }
    text.push_str("}\n\nprogram Dropped on Cell {\n");
    let mut tops: Vec<u32> = Vec::new();
    for (i, &(x, y, w, d, h)) in boxes.iter().enumerate() {
        let under: Vec<usize> = (0..i)
            .filter(|&j| {
                let (xj, yj, wj, dj, _) = boxes[j];
                x < xj + wj && xj < x + w && y < yj + dj && yj < y + d
            })
            .collect();
        let z = under.iter().map(|&j| tops[j]).max().unwrap_or(0);
        let supports: Vec<String> = under
            .iter()
            .filter(|&&j| tops[j] == z)
            .map(|j| format!("P{j}"))
            .collect();
        let on = if supports.is_empty() {
            "Table".to_string()
        } else {
            supports.join(", ")
        };
        text.push_str(&format!(
            "  T{i} {{\n    pick P{i}\n    place P{i} on {on} at ({}, {}, {z})\n  }}\n",
            100 + x,
            y as i32 - 200
        ));
        tops.push(z + h);
    }
    text.push_str("}\n");
    text
}

fn boxes() -> impl Strategy<Value = Vec<(u32, u32, u32, u32, u32)>> {
    // Corners on a 10 mm grid in a 200 mm square, so that footprints overlap,
    // touch edge to edge, or miss.
    prop::collection::vec(
        (0u32..20, 0u32..20, 2u32..=8, 2u32..=8, 1u32..=4)
            .prop_map(|(x, y, w, d, h)| (10 * x, 10 * y, 10 * w, 10 * d, 10 * h)),
        2..=12,
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// Top-down, the two rules relate the same pairs: IM, CM and the count
    /// of geometric checks are equal.
    #[test]
    fn top_down_the_blocking_rule_is_the_footprint_rule(b in boxes()) {
        let text = dropped(&b);
        let (model, scene) = checked(&text);
        let by = |rule| match plan::plan_by(&model, &scene, rule) {
            Ok((p, _)) => p,
            Err(e) => panic!("{rule:?}: {} errors\n{text}", e.len()),
        };
        let (footprints, blocking) = (by(Rule::Footprints), by(Rule::Blocking));
        prop_assert_eq!(&footprints.matrices, &blocking.matrices, "{}", text);
        prop_assert_eq!(footprints.sequence_count(), blocking.sequence_count());
    }
}

/// A block with a slot open to −x, a pin pushed into it along +x, and a wall
/// 95 mm before the slot, beside the pin in plan (their footprints do not
/// overlap) but in the way of the push: taught in `order`.
fn slot(order: [&str; 3]) -> String {
    let task = |name: &str| match name {
        "Block" => "  TB {\n    pick Block\n    place Block on Table at (200, -20, 0)\n  }\n",
        "Pin" => "  TP {\n    pick Pin\n    place Pin on Block at (205, -10, 10) along +x\n  }\n",
        _ => "  TW {\n    pick Wall\n    place Wall on Table at (100, -30, 0)\n  }\n",
    };
    let mut text = String::from(
        "units mm deg\n\npart Block = box(60, 40, 40) - box(40, 20, 20) @ translate(0, 10, 10)\npart Pin = box(30, 20, 20)\npart Wall = box(10, 60, 60)\n\n",
    );
    text.push_str(CELL);
    text.push_str("  stock Block at (-400, 300, 0)\n  stock Pin at (-300, 300, 0)\n  stock Wall at (-200, 300, 0)\n}\n\nprogram Slot on Cell {\n");
    for name in order {
        text.push_str(task(name));
    }
    text.push_str("}\n");
    text
}

#[test]
fn a_wall_in_the_way_of_a_side_insertion_must_come_after_it() {
    let (model, scene) = checked(&slot(["Block", "Pin", "Wall"]));
    let (blocking, _) = plan::plan_by(&model, &scene, Rule::Blocking).expect("plans");
    let (footprints, _) = plan::plan_by(&model, &scene, Rule::Footprints).expect("plans");
    // Block → Pin (the pin stands in the block's slot), Pin → Wall (the wall
    // is in the way of the push; Table → Wall follows): one sequence. The footprints see only
    // Block → Pin: the wall could come anywhere, three sequences.
    let named = |p: &plan::Plan| {
        p.constraints()
            .into_iter()
            .map(|(a, b)| format!("{a} -> {b}"))
            .collect::<Vec<_>>()
    };
    assert_eq!(
        named(&blocking),
        ["Table -> Block", "Block -> Pin", "Pin -> Wall"]
    );
    assert_eq!(
        named(&footprints),
        ["Table -> Block", "Table -> Wall", "Block -> Pin"]
    );
    assert_eq!(
        blocking.sequence_count().map(|c| c.to_string()),
        Some("1".into())
    );
    assert_eq!(
        footprints.sequence_count().map(|c| c.to_string()),
        Some("3".into())
    );
}

#[test]
fn teaching_the_wall_before_the_pin_is_e0401() {
    let text = slot(["Block", "Wall", "Pin"]);
    let (model, scene) = checked(&text);
    let errors = match plan::plan_by(&model, &scene, Rule::Blocking) {
        Ok(_) => panic!("the wall blocks the pin's push"),
        Err(e) => e,
    };
    let codes: Vec<String> = errors
        .iter()
        .map(|e| {
            let d: &dyn miette::Diagnostic = e;
            d.code().map(|c| c.to_string()).unwrap_or_default()
        })
        .collect();
    assert_eq!(codes, ["asmc::E0401"]);
    assert!(errors[0].to_string().contains("Wall"), "{}", errors[0]);
    // The thesis' rule does not see it.
    assert!(plan::plan_by(&model, &scene, Rule::Footprints).is_ok());
}
