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

fn main() {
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
