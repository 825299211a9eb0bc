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

/// A program of `n` free boxes in a ring on the table: n! sequences. The
/// boxes stand 350 mm from the centre and wait in stock 250 mm further out,
/// the rings (and the table) widened past 76 boxes so that neither the
/// places nor the stocks overlap (each box has 24 mm of the ring's arc).
#[allow(dead_code)]
pub fn free_parts(n: usize) -> String {
    let arc = 300f64.to_radians();
    let placed = (24.0 * n as f64 / arc).max(350.0);
    let stocked = placed + 250.0;
    let half = (stocked + 40.0).max(800.0).ceil();
    let mut parts = String::new();
    let mut stocks = String::new();
    let mut tasks = String::new();
    for i in 0..n {
        let a = (-150.0 + 300.0 * i as f64 / n as f64).to_radians();
        let (px, py) = (placed * a.cos() - 8.0, placed * a.sin() - 8.0);
        let (sx, sy) = (stocked * a.cos() - 8.0, stocked * a.sin() - 8.0);
        parts.push_str(&format!("part P{i} = box(16, 16, 16)\n"));
        stocks.push_str(&format!("  stock P{i} at ({sx:.1}, {sy:.1}, 0)\n"));
        tasks.push_str(&format!(
            "  T{i} {{\n    pick P{i}\n    place P{i} on Table at ({px:.1}, {py:.1}, 0)\n  }}\n"
        ));
    }
    format!(
        "units mm deg\n\n{parts}\nworkcell Cell {{\n  table Table = box({side}, {side}, 20) @ translate(-{half}, -{half}, -20)\n  robot Arm cylindrical {{\n    d1 600\n    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2\n    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2\n    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2\n    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2\n  }}\n  gripper Grip opening 0..130 actuation 0.2 s\n{stocks}  home theta1 0, a2 300, d3 0, roll 0\n}}\n\nprogram Free on Cell {{\n{tasks}}}\n",
        side = 2.0 * half
    )
}

/// A brick wall of `n` bricks (40 × 16 × 10 mm) in running bond, rows of
/// ten and nine: each brick of a row above on the two below it (the end
/// ones on one), row 0 on the table; in stock on a grid the thesis robot
/// reaches, and past 219 bricks in rows along the table's far edges
/// (y beyond ±400 mm), out of its reach: a wall that large is for planning,
/// not compiling. Every brick has its own stock spot, up to 1 211 bricks.
#[allow(dead_code)]
pub fn brick_wall(n: usize) -> String {
    let mut slots: Vec<(i32, i32)> = Vec::new();
    for r in 0..17 {
        for c in 0..10 {
            let (x, y) = (-160 - 50 * c, -330 + 40 * r);
            if f64::from(y + 8).atan2(f64::from(x + 20)).to_degrees().abs() < 160.0 {
                slots.push((x, y));
            }
        }
    }
    for (y0, dy) in [(120, 40), (-136, -40)] {
        for r in 0..6 {
            for c in 0..10 {
                let (x, y): (i32, i32) = (150 + 50 * c, y0 + dy * r);
                let far = if dy > 0 { y + 16 } else { y };
                if (x + 40).pow(2) + far.pow(2) < 690 * 690 {
                    slots.push((x, y));
                }
            }
        }
    }
    // Past the reachable slots: rows of 31 on the table's two far strips.
    for y0 in [400, -416] {
        for r in 0..16 {
            for c in 0..31 {
                let y = if y0 > 0 { y0 + 24 * r } else { y0 - 24 * r };
                slots.push((-790 + 50 * c, y));
            }
        }
    }
    assert!(
        n <= slots.len(),
        "a wall of {n} bricks needs more than the {} stock spots",
        slots.len()
    );
    let (mut parts, mut stocks, mut tasks) = (String::new(), String::new(), String::new());
    let name = |row: usize, k: usize| format!("B{row}_{k}");
    let mut i = 0;
    let mut row = 0;
    while i < n {
        let bricks = if row % 2 == 0 { 10 } else { 9 };
        for k in 0..bricks {
            if i == n {
                break;
            }
            let x = 200 + 40 * k + if row % 2 == 0 { 0 } else { 20 };
            let (sx, sy) = slots[i];
            parts.push_str(&format!("part {} = box(40, 16, 10)\n", name(row, k)));
            stocks.push_str(&format!("  stock {} at ({sx}, {sy}, 0)\n", name(row, k)));
            let below: Vec<String> = match row {
                0 => vec!["Table".into()],
                _ if row % 2 == 1 => vec![name(row - 1, k), name(row - 1, k + 1)],
                // A row of ten on the nine below: the end bricks on one.
                _ => (k.saturating_sub(1)..=k.min(8))
                    .map(|j| name(row - 1, j))
                    .collect(),
            };
            tasks.push_str(&format!(
                "  T{i} {{\n    pick {0}\n    place {0} on {1} at ({x}, -8, {2})\n  }}\n",
                name(row, k),
                below.join(", "),
                10 * row
            ));
            i += 1;
        }
        row += 1;
    }
    format!(
        "units mm deg\n\n{parts}\nworkcell Cell {{\n  table Table = box(1600, 1600, 20) @ translate(-800, -800, -20)\n  robot Arm cylindrical {{\n    d1 600\n    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2\n    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2\n    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2\n    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2\n  }}\n  gripper Grip opening 0..130 actuation 0.2 s\n{stocks}  home theta1 0, a2 300, d3 0, roll 0\n}}\n\nprogram Wall on Cell {{\n{tasks}}}\n"
    )
}
