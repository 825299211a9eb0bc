//! Planner throughput, each beside a simple baseline run in the same process.
//!
//! - Enumeration, counted only, of ESC12's 11 975 040 feasible orders: the
//!   streaming walker against a plain recursive enumerator.
//! - Exact counting of ft53.4 (154 690 downsets) and ESC25 (3 538 946
//!   downsets), and of square grids, whose lattices do not come apart (a
//!   10 × 10 grid has 184 756 downsets, 12 × 12 has 2 704 156): the counter
//!   against a memoised recursion keyed by `Vec<bool>` with big-integer
//!   counts (the straightforward dynamic program), side by side where the
//!   baseline finishes in seconds. Grid counts are checked against the
//!   hook length formula.
//!
//! - The geometric pair tests of the planner on grids of towers (1 000 and
//!   10 000 parts): the thesis' footprint rule against the blocking rule,
//!   which sweeps every side insertion along its direction across its row.
//!
//! Run with `cargo bench --bench plan`.

use asmc::plan::Poset;
use asmc::plan::count::count;
use asmc::plan::enumerate::Extensions;
use asmc::plan::sop::Sop;
use num_bigint::BigUint;
use std::collections::HashMap;
use std::time::Instant;

fn sop(name: &str) -> Sop {
    let path = format!("{}/tests/data/sop/{name}.sop", env!("CARGO_MANIFEST_DIR"));
    Sop::parse(&std::fs::read_to_string(path).expect("readable")).expect("an SOP instance")
}

/// The baseline enumerator: recursion, a `Vec<bool>` of placed elements, and
/// a scan of every predecessor list at every step.
fn recursive_count(poset: &Poset, placed: &mut Vec<bool>, depth: usize) -> u64 {
    if depth == poset.len() {
        return 1;
    }
    let mut n = 0;
    for x in 0..poset.len() {
        if !placed[x] && poset.preds[x].iter().all(|&p| placed[p]) {
            placed[x] = true;
            n += recursive_count(poset, placed, depth + 1);
            placed[x] = false;
        }
    }
    n
}

/// The baseline counter: completions of each downset, memoised by its membership vector.
fn memo_count(
    poset: &Poset,
    placed: &mut Vec<bool>,
    memo: &mut HashMap<Vec<bool>, BigUint>,
) -> BigUint {
    if placed.iter().all(|&p| p) {
        return BigUint::from(1u32);
    }
    if let Some(c) = memo.get(placed) {
        return c.clone();
    }
    let mut total = BigUint::from(0u32);
    for x in 0..poset.len() {
        if !placed[x] && poset.preds[x].iter().all(|&p| placed[p]) {
            placed[x] = true;
            total += memo_count(poset, placed, memo);
            placed[x] = false;
        }
    }
    memo.insert(placed.clone(), total.clone());
    total
}

/// A `g` × `g` grid of towers 100 mm apart, each a base and a top on it; the
/// top of every other tower is pushed in along −x, so that its sweep crosses
/// the rest of its row, where every top taught after it must come after it.
/// `top` is the tops' solid: `box(40, 40, 20)`, or the same box as a
/// parry3d body (laid down by a quarter turn about x).
fn towers(g: usize, top: &str) -> String {
    let side = 200 * g + 400;
    let mut text = format!("units mm deg\n\nsolid Base = box(60, 60, 20)\nsolid Top = {top}\n");
    let mut parts = String::new();
    let mut stocks = String::new();
    let mut tasks = String::new();
    for r in 0..g {
        for c in 0..g {
            let (x, y) = (100 * c, 100 * r);
            let k = r * g + c;
            parts.push_str(&format!("part B{k} = Base\npart T{k} = Top\n"));
            for (name, dx) in [("B", 0), ("T", 100 * g + 200)] {
                stocks.push_str(&format!("  stock {name}{k} at ({}, {y}, 0)\n", x + dx));
            }
            let along = if k % 2 == 1 { " along -x" } else { "" };
            tasks.push_str(&format!(
                "  P{k} {{\n    pick B{k}\n    place B{k} on Table at ({x}, {y}, 0)\n  }}\n  Q{k} {{\n    pick T{k}\n    place T{k} on B{k} at ({}, {}, 20){along}\n  }}\n",
                x + 10,
                y + 10
            ));
        }
    }
    text.push_str(&parts);
    text.push_str(&format!(
        "\nworkcell Cell {{\n  table Table = box({side}, {side}, 20) @ translate(-100, -100, -20)\n  robot Arm cylindrical {{\n    d1 600\n    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2\n    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2\n    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2\n  }}\n  gripper Grip opening 0..130 actuation 0.2 s\n{stocks}}}\n\nprogram Towers on Cell {{\n{tasks}}}\n"
    ));
    text
}

const PRISM_TOP: &str = "box(40, 40, 20)";
const BODY_TOP: &str = "box(40, 20, 40) @ rotate(x: 90) @ translate(0, 40, 0)";

/// The planner's pair tests (IM and CM, no counting) under both rules, side
/// by side (the best of 3), on tops that are prisms and on tops that are
/// bodies (parry3d's queries against the bases' prisms).
fn blocking() {
    use asmc::plan::{Rule, matrices_by};
    for (g, top, what) in [
        (22usize, PRISM_TOP, "prisms"),
        (71, PRISM_TOP, "prisms"),
        (22, BODY_TOP, "body tops"),
        (71, BODY_TOP, "body tops"),
    ] {
        let text = towers(g, top);
        let checked = asmc::check(&asmc::diagnostics::SourceFile::new("towers.asm", text));
        assert!(
            checked.diagnostics.is_empty(),
            "{} diagnostics: {}",
            checked.diagnostics.len(),
            checked
                .diagnostics
                .first()
                .map(|d| d.to_string())
                .unwrap_or_default()
        );
        let (model, scene) = (
            checked.model.expect("a model"),
            checked.scene.expect("a scene"),
        );
        let mut line = format!("{} parts ({what}):", model.parts.len());
        for rule in [Rule::Footprints, Rule::Blocking] {
            let mut best = f64::INFINITY;
            let mut constraints = 0;
            let before = scene.exact_tests();
            for _ in 0..3 {
                let t = Instant::now();
                let m = matrices_by(&model, &scene, rule)
                    .map_err(|e| e.len())
                    .expect("related");
                best = best.min(t.elapsed().as_secs_f64());
                constraints = m.direct_constraints().len();
            }
            let exact = (scene.exact_tests() - before) / 3;
            line.push_str(&format!(
                " {rule:?} {:.1} ms ({exact} exact tests, {constraints} constraints);",
                best * 1e3
            ));
        }
        println!("{}", line.trim_end_matches(';'));
    }
}

fn main() {
    blocking();
    let esc12 = sop("ESC12");
    let t = Instant::now();
    let walked = Extensions::<u128>::new(&esc12.poset).count_remaining();
    let ours = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let baseline = recursive_count(&esc12.poset, &mut vec![false; esc12.poset.len()], 0);
    let plain = t.elapsed().as_secs_f64();
    assert_eq!(walked, baseline);
    println!(
        "enumeration, counted only, ESC12 ({walked} sequences): {:.2} s = {:.1} M sequences/s; recursive baseline {:.2} s = {:.1} M/s; ratio {:.1}x",
        ours,
        walked as f64 / ours / 1e6,
        plain,
        baseline as f64 / plain / 1e6,
        plain / ours
    );

    for side in [10usize, 12] {
        // (i, j) before (i + 1, j) and (i, j + 1).
        let mut constraints = Vec::new();
        for i in 0..side {
            for j in 0..side {
                if i + 1 < side {
                    constraints.push((i * side + j, (i + 1) * side + j));
                }
                if j + 1 < side {
                    constraints.push((i * side + j, i * side + j + 1));
                }
            }
        }
        let grid = Poset::new(side * side, &constraints);
        let t = Instant::now();
        let c = count(&grid).expect("countable");
        let ours = t.elapsed().as_secs_f64();
        // Hook length formula: (n²)! / Π (i + j + 1).
        let mut hooks = BigUint::from(1u32);
        for i in 0..side {
            for j in 0..side {
                hooks *= (side - i - 1) + (side - j - 1) + 1;
            }
        }
        let total: BigUint = (1..=(side * side) as u32)
            .map(BigUint::from)
            .product::<BigUint>()
            / hooks;
        assert_eq!(c.sequences, total);
        print!(
            "counting a {side} x {side} grid: {} downsets, {} sequences: {:.3} s",
            c.downsets, c.sequences, ours
        );
        if side == 10 {
            let t = Instant::now();
            let base = memo_count(&grid, &mut vec![false; grid.len()], &mut HashMap::new());
            let plain = t.elapsed().as_secs_f64();
            assert_eq!(base, c.sequences);
            print!(
                "; memoised-recursion baseline {plain:.3} s; ratio {:.1}x",
                plain / ours
            );
        }
        println!();
    }
    for name in ["ft53.4", "ESC25"] {
        let s = sop(name);
        let t = Instant::now();
        let c = count(&s.poset).expect("countable");
        let ours = t.elapsed().as_secs_f64();
        print!(
            "counting {name}: {} downsets, {} sequences: {:.3} s",
            c.downsets, c.sequences, ours
        );
        if name == "ft53.4" {
            let t = Instant::now();
            let base = memo_count(
                &s.poset,
                &mut vec![false; s.poset.len()],
                &mut HashMap::new(),
            );
            let plain = t.elapsed().as_secs_f64();
            assert_eq!(base, c.sequences);
            print!(
                "; memoised-recursion baseline {plain:.3} s; ratio {:.1}x",
                plain / ours
            );
        }
        println!();
    }
}
