//! Invariants on generated valid programs: random columns of boxes on the
//! table, each box on the table or on the one below it. Every generated
//! program checks clean and prints canonically; its counted number of
//! sequences equals the enumerated one, each a linear extension, none twice;
//! every re-programmed order checks and compiles within the joint limits.

use asmc::diagnostics::SourceFile;
use asmc::plan::enumerate::Extensions;
use proptest::prelude::*;

const CELL: &str = "workcell Cell {
  table Table = box(1200, 1200, 20) @ translate(-600, -600, -20)
  robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2
    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2
    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2
    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2
  }
  gripper Grip opening 0..130 actuation 0.2 s
";

/// A program of boxes `(width, depth, height, column)`, taught in order.
fn program(boxes: &[(u32, u32, u32, usize)]) -> String {
    let mut text = String::from("units mm deg\n\n");
    for (i, (w, d, h, _)) in boxes.iter().enumerate() {
        text.push_str(&format!("part P{i} = box({w}, {d}, {h})\n"));
    }
    text.push('\n');
    text.push_str(CELL);
    for i in 0..boxes.len() {
        text.push_str(&format!(
            "  stock P{i} at ({}, 300, 0)\n",
            -300 + 60 * i as i32
        ));
    }
    text.push_str("}\n\nprogram Generated on Cell {\n");
    let mut top = [0u32; 3];
    let mut last: [Option<usize>; 3] = [None; 3];
    for (i, (_, _, h, c)) in boxes.iter().enumerate() {
        let support = last[*c].map_or("Table".to_string(), |j| format!("P{j}"));
        let x = 200 + 70 * *c as u32;
        text.push_str(&format!(
            "  T{i} {{\n    pick P{i}\n    place P{i} on {support} at ({x}, -20, {})\n  }}\n",
            top[*c]
        ));
        top[*c] += h;
        last[*c] = Some(i);
    }
    text.push_str("}\n");
    text
}

fn boxes() -> impl Strategy<Value = Vec<(u32, u32, u32, usize)>> {
    prop::collection::vec((20u32..=40, 20u32..=40, 10u32..=40, 0usize..3), 2..=6)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn generated_programs_keep_every_invariant(b in boxes()) {
        let text = program(&b);
        let file = SourceFile::new("generated.asm", text.clone());
        let checked = asmc::check(&file);
        prop_assert!(checked.diagnostics.is_empty(), "{} diagnostics on\n{text}", checked.diagnostics.len());
        let ast = asmc::syntax::parse(&text).expect("parses");
        let printed = asmc::syntax::print(&ast);
        prop_assert_eq!(asmc::syntax::print(&asmc::syntax::parse(&printed).expect("reparses")), printed.clone());

        let Ok((_, plan, _)) = asmc::plan(&file) else { return Err(TestCaseError::fail("plans")) };
        let mut walk = Extensions::<u128>::new(&plan.poset);
        let mut seen = std::collections::BTreeSet::new();
        while let Some(order) = walk.next_sequence() {
            prop_assert!(plan.poset.is_linear_extension(order));
            prop_assert!(seen.insert(order.to_vec()), "a sequence twice");
        }
        prop_assert_eq!(plan.sequence_count().map(|c| c.to_string()), Some(seen.len().to_string()));

        for order in seen.iter().take(6) {
            let p = match asmc::reseq::program(&ast, &plan, order, "1") {
                Ok(p) => p,
                // The robot's own bodies may not fit in an order the parts
                // allow: the gripper's body beside a part placed earlier.
                Err(f) if f.diagnostics.iter().all(|d| {
                    d.code().is_some_and(|c| c.to_string() == "asmc::E0304")
                        && !d.to_string().starts_with("`P")
                }) => continue,
                Err(_) => return Err(TestCaseError::fail(format!("{order:?} does not compile:\n{text}"))),
            };
            let Ok((model, trajectory, _)) = asmc::compile(&SourceFile::new("re.asm", p.text)) else {
                return Err(TestCaseError::fail("the emitted program compiles"));
            };
            let Ok(samples) = trajectory.sample(50.0) else {
                return Err(TestCaseError::fail(format!("{order:?}: the validator refuses the samples")));
            };
            for s in samples {
                for (k, j) in model.robot.joints.iter().enumerate() {
                    prop_assert!(s.velocities[k].abs() <= j.vmax * (1.0 + 1e-6));
                    prop_assert!(s.accelerations[k].abs() <= j.amax * (1.0 + 1e-6));
                    prop_assert!(s.positions[k] >= j.range.0 - 1e-9 && s.positions[k] <= j.range.1 + 1e-9);
                }
            }
        }
    }
}
