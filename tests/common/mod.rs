//! Programs generated for the tests of more than one file.

/// The shipped examples: the thesis' five and the two robot examples.
#[allow(dead_code)]
pub const EXAMPLES: [&str; 7] = [
    "sample4",
    "random8",
    "best7",
    "worst7",
    "pendulum",
    "ur5e-pendulum",
    "scara-sample4",
];

/// A program of `n` free boxes in a ring on the table: n! sequences.
#[allow(dead_code)]
pub fn free_parts(n: usize) -> String {
    let mut parts = String::new();
    let mut stocks = String::new();
    let mut tasks = String::new();
    for i in 0..n {
        let a = (-150.0 + 300.0 * i as f64 / n as f64).to_radians();
        let (px, py) = (350.0 * a.cos() - 8.0, 350.0 * a.sin() - 8.0);
        let (sx, sy) = (600.0 * a.cos() - 8.0, 600.0 * a.sin() - 8.0);
        parts.push_str(&format!("part P{i} = box(16, 16, 16)\n"));
        stocks.push_str(&format!("  stock P{i} at ({sx:.1}, {sy:.1}, 0)\n"));
        tasks.push_str(&format!(
            "  T{i} {{\n    pick P{i}\n    place P{i} on Table at ({px:.1}, {py:.1}, 0)\n  }}\n"
        ));
    }
    format!(
        "units mm deg\n\n{parts}\nworkcell Cell {{\n  table Table = box(1600, 1600, 20) @ translate(-800, -800, -20)\n  robot Arm cylindrical {{\n    d1 600\n    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2\n    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2\n    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2\n    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2\n  }}\n  gripper Grip opening 0..130 actuation 0.2 s\n{stocks}  home theta1 0, a2 300, d3 0, roll 0\n}}\n\nprogram Free on Cell {{\n{tasks}}}\n"
    )
}
