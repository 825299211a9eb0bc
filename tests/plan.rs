//! The planner on the thesis' examples: every figure the thesis gives.

use asmc::diagnostics::SourceFile;
use asmc::geom::broad::Grid;
use asmc::geom::region::Rect;
use asmc::plan::enumerate::Extensions;
use asmc::plan::{Plan, Poset};
use num_bigint::BigUint;

fn plan(name: &str) -> Plan {
    let path = format!("{}/examples/{name}.asm", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("example is readable");
    match asmc::plan(&SourceFile::new(path, text)) {
        Ok((_, plan, warnings)) => {
            assert!(warnings.is_empty(), "{name}: warnings");
            plan
        }
        Err(d) => panic!("{name}: {} diagnostics", d.len()),
    }
}

fn sequences(plan: &Plan) -> Vec<String> {
    let mut walk = Extensions::<u128>::new(&plan.poset);
    let mut out = Vec::new();
    while let Some(order) = walk.next_sequence() {
        out.push(format!(
            "SeqNo : {} {}",
            out.len() + 1,
            plan.sequence_text(order)
        ));
    }
    out
}

/// IM as rows of cells, read through its row iterators; each cell also read
/// by itself must agree.
fn im_rows(p: &asmc::plan::Plan) -> Vec<Vec<i8>> {
    let m = &p.matrices;
    let rows: Vec<Vec<i8>> = (0..=m.parts()).map(|i| m.im_row(i).collect()).collect();
    for (i, row) in rows.iter().enumerate() {
        for (j, &v) in row.iter().enumerate() {
            assert_eq!(m.im(i, j), v, "IM({i}, {j})");
        }
    }
    rows
}

/// CM as rows, as [`im_rows`].
fn cm_rows(p: &asmc::plan::Plan) -> Vec<Vec<i8>> {
    let m = &p.matrices;
    let rows: Vec<Vec<i8>> = (0..=m.parts()).map(|i| m.cm_row(i).collect()).collect();
    for (i, row) in rows.iter().enumerate() {
        for (j, &v) in row.iter().enumerate() {
            assert_eq!(m.cm(i, j), v, "CM({i}, {j})");
        }
    }
    rows
}

#[test]
fn sample4_matches_figure_5_3() {
    let p = plan("sample4");
    assert_eq!(
        im_rows(&p),
        vec![
            vec![-9, -1, -1, -1, -1],
            vec![-9, -9, 0, 1, 0],
            vec![-9, -9, -9, 1, 1],
            vec![-9, -9, -9, -9, 0],
            vec![-9, -9, -9, -9, -9],
        ]
    );
    assert_eq!(
        cm_rows(&p),
        vec![
            vec![-9, 3, 3, 2, 2],
            vec![-9, -9, 0, 3, 0],
            vec![-9, -9, -9, 3, 3],
            vec![-9, -9, -9, -9, 0],
            vec![-9, -9, -9, -9, -9],
        ]
    );
    assert_eq!(p.matrices.geometric_checks, 6);
    assert_eq!(p.sequence_count(), Some(&BigUint::from(5u32)));
    assert_eq!(
        p.constraints(),
        vec![
            ("Table", "P1"),
            ("Table", "P2"),
            ("P1", "P3"),
            ("P2", "P3"),
            ("P2", "P4")
        ]
    );
}

#[test]
fn random8_matches_figure_6_5() {
    let p = plan("random8");
    let im: Vec<Vec<i8>> = vec![
        vec![-9, -1, -1, -1, -1, -1, -1, -1, -1],
        vec![-9, -9, 0, 0, 0, 0, 0, 1, -1],
        vec![-9, -9, -9, 0, 0, 0, 1, -1, -1],
        vec![-9, -9, -9, -9, 0, 1, -1, -1, -1],
        vec![-9, -9, -9, -9, -9, 1, -1, -1, -1],
        vec![-9, -9, -9, -9, -9, -9, 1, -1, -1],
        vec![-9, -9, -9, -9, -9, -9, -9, 1, -1],
        vec![-9, -9, -9, -9, -9, -9, -9, -9, 1],
        vec![-9, -9, -9, -9, -9, -9, -9, -9, -9],
    ];
    let cm: Vec<Vec<i8>> = vec![
        vec![-9, 3, 3, 3, 3, 2, 2, 2, 2],
        vec![-9, -9, 0, 0, 0, 0, 0, 3, 2],
        vec![-9, -9, -9, 0, 0, 0, 3, 2, 2],
        vec![-9, -9, -9, -9, 0, 3, 2, 2, 2],
        vec![-9, -9, -9, -9, -9, 3, 2, 2, 2],
        vec![-9, -9, -9, -9, -9, -9, 3, 2, 2],
        vec![-9, -9, -9, -9, -9, -9, -9, 3, 2],
        vec![-9, -9, -9, -9, -9, -9, -9, -9, 3],
        vec![-9, -9, -9, -9, -9, -9, -9, -9, -9],
    ];
    assert_eq!(im_rows(&p), im);
    assert_eq!(cm_rows(&p), cm);
    assert_eq!(p.matrices.geometric_checks, 16);
    assert_eq!(p.sequence_count(), Some(&BigUint::from(48u32)));
}

#[test]
fn best7_is_one_sequence_after_six_checks() {
    // The thesis reports 7 checks for its best case; Algorithm 5.2 as stated
    // checks only the n − 1 = 6 neighbouring pairs of a chain, deducing every
    // other pair (the thesis' 7 likely counts the table–P1 relation too).
    let p = plan("best7");
    assert_eq!(p.matrices.geometric_checks, 6);
    assert_eq!(p.sequence_count(), Some(&BigUint::from(1u32)));
    assert_eq!(sequences(&p).len(), 1);
}

#[test]
fn worst7_is_every_order_after_twenty_one_checks() {
    let p = plan("worst7");
    assert_eq!(p.matrices.geometric_checks, 21);
    assert_eq!(p.sequence_count(), Some(&BigUint::from(5040u32)));
    assert_eq!(sequences(&p).len(), 5040);
}

#[test]
fn pendulum_matches_figure_6_10() {
    let p = plan("pendulum");
    let im: Vec<Vec<i8>> = vec![
        vec![-9, -9, -9, -9, -9, -9, -9, -9, -9, -9],
        vec![-9, -9, 1, 1, 1, 1, 1, -1, -1, -1],
        vec![-9, -9, -9, 0, 0, 0, 0, 1, 0, -1],
        vec![-9, -9, -9, -9, 0, 0, 0, 1, 0, -1],
        vec![-9, -9, -9, -9, -9, 0, 0, 0, 0, 1],
        vec![-9, -9, -9, -9, -9, -9, 0, 0, 0, 1],
        vec![-9, -9, -9, -9, -9, -9, -9, 0, 1, -1],
        vec![-9, -9, -9, -9, -9, -9, -9, -9, 0, 1],
        vec![-9, -9, -9, -9, -9, -9, -9, -9, -9, 1],
        vec![-9, -9, -9, -9, -9, -9, -9, -9, -9, -9],
    ];
    let cm: Vec<Vec<i8>> = vec![
        vec![-9, 3, 2, 2, 2, 2, 2, 2, 2, 2],
        vec![-9, -9, 3, 3, 3, 3, 3, 2, 2, 2],
        vec![-9, -9, -9, 0, 0, 0, 0, 3, 0, 2],
        vec![-9, -9, -9, -9, 0, 0, 0, 3, 0, 2],
        vec![-9, -9, -9, -9, -9, 0, 0, 0, 0, 3],
        vec![-9, -9, -9, -9, -9, -9, 0, 0, 0, 3],
        vec![-9, -9, -9, -9, -9, -9, -9, 0, 3, 2],
        vec![-9, -9, -9, -9, -9, -9, -9, -9, 0, 3],
        vec![-9, -9, -9, -9, -9, -9, -9, -9, -9, 3],
        vec![-9, -9, -9, -9, -9, -9, -9, -9, -9, -9],
    ];
    assert_eq!(im_rows(&p), im);
    assert_eq!(cm_rows(&p), cm);
    assert_eq!(p.matrices.geometric_checks, 30);
    assert_eq!(p.sequence_count(), Some(&BigUint::from(840u32)));
}

#[test]
fn pendulum_sequences_match_appendix_a2() {
    let p = plan("pendulum");
    let all = sequences(&p);
    assert_eq!(all.len(), 840);
    let path = format!(
        "{}/tests/data/pendulum_appendix_a2.txt",
        env!("CARGO_MANIFEST_DIR")
    );
    let appendix = std::fs::read_to_string(path).expect("the appendix is readable");
    let lines: Vec<&str> = appendix.lines().collect();
    assert_eq!(lines.len(), 41, "SeqNo 1–20 and 820–840");
    assert_eq!(&all[..20], &lines[..20]);
    assert_eq!(&all[819..], &lines[20..]);
}

#[test]
fn skipping_lands_on_the_same_sequences_as_walking() {
    let p = plan("pendulum");
    let all = sequences(&p);
    for k in [0u32, 1, 19, 500, 819, 839, 840] {
        let mut walk = Extensions::<u128>::starting_at(&p.poset, &BigUint::from(k)).unwrap();
        let first = walk.next_sequence().map(|o| p.sequence_text(o));
        let expected = all
            .get(k as usize)
            .map(|l| l.splitn(4, ' ').nth(3).unwrap_or("").to_string());
        assert_eq!(first, expected, "skip {k}");
    }
}

/// The `k`-th (0-based) permutation of `0..n` in lexicographic order, by the
/// factorial number system: the sequences of `n` independent parts.
fn unrank_permutation(n: usize, mut k: BigUint) -> Vec<usize> {
    let mut items: Vec<usize> = (0..n).collect();
    let mut out = Vec::new();
    for i in (1..=n).rev() {
        let f: BigUint = (1..i as u32).map(BigUint::from).product();
        let q = &k / &f;
        k %= &f;
        let q: usize = q.try_into().expect("a small index");
        out.push(items.remove(q));
    }
    out
}

#[test]
fn skipping_into_many_independent_parts_costs_what_counting_does() {
    // 200 independent parts: 200! sequences (375 digits). Skipping used to
    // memoise completions over the 2^200 downsets; it counts by multinomials now.
    let poset = Poset::new(200, &[]);
    let first = Extensions::<asmc::plan::poset::Wide>::starting_at(&poset, &BigUint::ZERO)
        .unwrap()
        .next_sequence()
        .map(<[usize]>::to_vec);
    assert_eq!(first, Some((0..200).collect::<Vec<_>>()));
    // 30 parts, far into their 30! = 265252859812191058636308480000000 orders.
    let poset = Poset::new(30, &[]);
    let k: BigUint = "123456789012345678901234567890".parse().unwrap();
    let mut walk = Extensions::<u128>::starting_at(&poset, &k).unwrap();
    let found = walk.next_sequence().map(<[usize]>::to_vec);
    let expected = unrank_permutation(30, k.clone());
    assert_eq!(found.as_deref(), Some(expected.as_slice()));
    assert_eq!(asmc::plan::enumerate::rank(&poset, &expected), Ok(Some(k)));
    // Past the last sequence: nothing, at once.
    let factorial: BigUint = (1..=30u32).map(BigUint::from).product();
    let mut past = Extensions::<u128>::starting_at(&poset, &factorial).unwrap();
    assert_eq!(past.next_sequence(), None);
}

#[test]
fn the_thesis_larger_first_order_is_feasible() {
    // §6.2.4: Table ⇒ Splate1 ⇒ Shaft ⇒ Lever ⇒ Spacer1 ⇒ Spacer2 ⇒ Spiece ⇒ Spacer3 ⇒ Spacer4 ⇒ Splate2.
    let p = plan("pendulum");
    let names = [
        "Splate1", "Shaft", "Lever", "Spacer1", "Spacer2", "Spiece", "Spacer3", "Spacer4",
        "Splate2",
    ];
    let order: Vec<usize> = names
        .iter()
        .map(|n| p.parts.iter().position(|q| q == n).expect("a part"))
        .collect();
    assert!(p.poset.is_linear_extension(&order));
    assert!(
        sequences(&p)
            .iter()
            .any(|l| l.ends_with(&p.sequence_text(&order)))
    );
}

#[test]
fn counting_combines_independent_groups_by_a_multinomial() {
    // Two chains of 3 and an isolated part: 7! / (3! 3! 1!) = 140 orders.
    let poset = Poset::new(7, &[(0, 1), (1, 2), (3, 4), (4, 5)]);
    let counts = asmc::plan::count::count(&poset).expect("small");
    assert_eq!(counts.sequences, BigUint::from(140u32));
    assert_eq!(counts.downsets, BigUint::from(4u32 * 4 * 2));
    let mut walk = Extensions::<u128>::new(&poset);
    assert_eq!(walk.count_remaining(), 140);
}

#[test]
fn declaration_order_does_not_change_the_plan() {
    // Parts are numbered by the taught order, whatever order they are declared in.
    let path = format!("{}/examples/sample4.asm", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("readable");
    let p1 = text
        .lines()
        .find(|l| l.starts_with("part P1"))
        .expect("P1")
        .to_string();
    let moved = text.replacen(&format!("{p1}\n"), "", 1).replacen(
        "part P4 = cylinder(r: 15, h: 30)\n",
        &format!("part P4 = cylinder(r: 15, h: 30)\n{p1}\n"),
        1,
    );
    assert_ne!(moved, text);
    let (_, p, _) = asmc::plan(&SourceFile::new("moved.asm", moved))
        .unwrap_or_else(|d| panic!("{} diagnostics", d.len()));
    let original = plan("sample4");
    assert_eq!(p.parts, original.parts);
    assert_eq!(p.matrices, original.matrices);
    assert_eq!(p.sequence_count(), Some(&BigUint::from(5u32)));
}

/// Algorithm 5.2 on `rects` as footprints: candidates from the grid, the pair
/// test their overlap. The matrices and how many pairs were tested.
fn deduce_footprints(rects: &[Rect]) -> (asmc::plan::Matrices, usize) {
    let grid = Grid::new(rects);
    let mut row: Option<(usize, asmc::geom::broad::RowCursor)> = None;
    let tested = std::cell::Cell::new(0);
    let m = asmc::plan::Matrices::deduce_among(
        rects.len(),
        true,
        |i, from| {
            if row.as_ref().is_none_or(|(r, _)| *r != i) {
                row = Some((i, grid.row(i)));
            }
            row.as_mut().and_then(|(_, c)| c.next_at_least(from))
        },
        |i, j| {
            tested.set(tested.get() + 1);
            rects[i].overlaps(&rects[j])
        },
        asmc::plan::matrices::STORE_LIMIT,
    )
    .expect("within the store limit");
    (m, tested.get())
}

#[test]
fn a_tower_of_100_000_footprints_is_99_999_checks() {
    // Each part over all those before it in plan: row j tests j + 1 only, and jumps over the
    // rest (deduced through j + 1) without a box test. Dense, the matrices were 2 · 10¹⁰ bytes.
    let rects = vec![
        Rect {
            min: [0.0, 0.0],
            max: [0.02, 0.02],
        };
        100_000
    ];
    let (m, tested) = deduce_footprints(&rects);
    assert_eq!(m.geometric_checks, 99_999);
    assert_eq!(tested, 99_999);
    assert_eq!(m.direct_constraints().len(), 100_000);
    assert_eq!(m.cm(1, 100_000), 2);
    assert_eq!(m.cm(0, 2), 2);
}

#[test]
fn a_grid_of_100_000_free_footprints_is_every_pair_counted_none_tested() {
    // No two overlap: the thesis checks every pair, 100 000 · 99 999 / 2; none is a candidate.
    let rects: Vec<Rect> = (0..100_000)
        .map(|i| {
            let (x, y) = ((i % 317) as f64 * 0.003, (i / 317) as f64 * 0.003);
            Rect {
                min: [x, y],
                max: [x + 0.002, y + 0.002],
            }
        })
        .collect();
    let (m, tested) = deduce_footprints(&rects);
    assert_eq!(m.geometric_checks, 4_999_950_000);
    assert_eq!(tested, 0);
    assert_eq!(m.direct_constraints().len(), 100_000);
    assert_eq!(m.im_row(5).filter(|&c| c == 0).count(), 99_995);
}
