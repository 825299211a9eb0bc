//! Laws of the geometry engine, checked against closed forms on random boxes.

use asmc::geom::broad::{Grid, meeting_before, overlapping_pairs};
use asmc::geom::query::{contact_area, footprints_overlap, overlap_volume};
use asmc::geom::region::Rect;
use asmc::geom::{Region, Stack};
use asmc::syntax::ast::BoolOp;
use proptest::prelude::*;

/// A box on a 1 mm grid: corner and size in mm, as metres.
#[derive(Clone, Copy, Debug)]
struct B {
    min: [f64; 3],
    size: [f64; 3],
}

fn boxes() -> impl Strategy<Value = B> {
    ([0i32..60, 0..60, 0..60], [1i32..40, 1..40, 1..40]).prop_map(|(min, size)| B {
        min: min.map(|v| f64::from(v) * 1e-3),
        size: size.map(|v| f64::from(v) * 1e-3),
    })
}

fn stack(b: B) -> Stack {
    Stack::prism(Region::rectangle(b.size[0], b.size[1]), 0.0, b.size[2]).translated(b.min)
}

/// The overlap of two boxes along axis i.
fn overlap(a: B, b: B, i: usize) -> f64 {
    ((a.min[i] + a.size[i]).min(b.min[i] + b.size[i]) - a.min[i].max(b.min[i])).max(0.0)
}

fn volume(b: B) -> f64 {
    b.size.iter().product()
}

/// The 2D Booleans agree with closed forms to about 1e-9 relative (a snapped
/// grid, as in tests/geometry.rs): volumes are compared to 1e-8 of their size.
fn tol(volume: f64) -> f64 {
    1e-8 * volume + 1e-15
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn footprints_overlap_iff_their_rectangles_share_area(a in boxes(), b in boxes()) {
        // On a 1 mm grid a real overlap is at least 1 mm²; float noise (a
        // corner at 0.013 + 0.001 = 0.014000000000000002) is far below the
        // area tolerance.
        let expected = overlap(a, b, 0) * overlap(a, b, 1) > asmc::geom::region::AREA_TOLERANCE;
        prop_assert_eq!(footprints_overlap(&stack(a).footprint(), &stack(b).footprint()), expected);
    }

    #[test]
    fn boolean_volumes_obey_inclusion_exclusion(a in boxes(), b in boxes()) {
        let (sa, sb) = (stack(a), stack(b));
        let common = overlap(a, b, 0) * overlap(a, b, 1) * overlap(a, b, 2);
        let whole = tol(volume(a) + volume(b));
        prop_assert!((overlap_volume(&sa, &sb) - common).abs() < whole);
        prop_assert!((sa.boolean(&sb, BoolOp::Intersection).volume() - common).abs() < whole);
        prop_assert!((sa.boolean(&sb, BoolOp::Union).volume() - (volume(a) + volume(b) - common)).abs() < whole);
        prop_assert!((sa.boolean(&sb, BoolOp::Difference).volume() - (volume(a) - common)).abs() < whole);
    }

    #[test]
    fn a_box_set_on_another_touches_over_their_common_rectangle(a in boxes(), b in boxes()) {
        // Put b exactly on top of a.
        let on_top = B { min: [b.min[0], b.min[1], a.min[2] + a.size[2]], ..b };
        let expected = overlap(a, on_top, 0) * overlap(a, on_top, 1);
        prop_assert!((contact_area(&stack(on_top), &stack(a)) - expected).abs() < 1e-11);
        prop_assert_eq!(overlap_volume(&stack(on_top), &stack(a)), 0.0);
    }

    #[test]
    fn turning_about_z_keeps_volume_and_footprint_area(a in boxes(), turn in 0.0f64..6.3) {
        let s = stack(a);
        let r = s.rotated_z(turn);
        prop_assert!((r.volume() - volume(a)).abs() < 1e-12 * volume(a).max(1e-9));
        prop_assert!((r.footprint().area() - s.footprint().area()).abs() < 1e-11);
    }

    #[test]
    fn broad_phase_finds_the_same_pairs_as_all_pairs(rects in prop::collection::vec(([0i32..100, 0..100], [1i32..30, 1..30]), 0..40)) {
        let rects: Vec<Rect> = rects
            .iter()
            .map(|(min, size)| Rect {
                min: min.map(f64::from),
                max: [f64::from(min[0] + size[0]), f64::from(min[1] + size[1])],
            })
            .collect();
        let mut brute = Vec::new();
        for i in 0..rects.len() {
            for j in i + 1..rects.len() {
                if rects[i].overlaps(&rects[j]) {
                    brute.push((i, j));
                }
            }
        }
        prop_assert_eq!(overlapping_pairs(&rects), brute);
    }

    /// The planner's grid gives, row by row in increasing order, the same pairs, with sizes
    /// from 1 to 80 (several size classes), jumps included.
    #[test]
    fn grid_rows_find_the_same_pairs_as_all_pairs(
        rects in prop::collection::vec(([0i32..100, 0..100], [1i32..80, 1..80]), 0..40),
        jump in 0usize..4,
    ) {
        let rects: Vec<Rect> = rects
            .iter()
            .map(|(min, size)| Rect {
                min: min.map(f64::from),
                max: [f64::from(min[0] + size[0]), f64::from(min[1] + size[1])],
            })
            .collect();
        let grid = Grid::new(&rects);
        for i in 0..rects.len() {
            // Ask from i + 1 + jump: the pairs from there on.
            let brute: Vec<usize> = (i + 1 + jump..rects.len()).filter(|&j| rects[i].overlaps(&rects[j])).collect();
            let mut row = grid.row(i);
            let mut got = Vec::new();
            let mut from = i + 1 + jump;
            while let Some(g) = row.next_at_least(from) {
                got.push(g);
                from = g + 1;
            }
            prop_assert_eq!(got, brute, "row {}", i);
        }
    }

    /// The check's grid gives, for each box, exactly the boxes before it that meet it
    /// (touching counts), in increasing order.
    #[test]
    fn meeting_before_finds_the_boxes_all_pairs_find(bs in prop::collection::vec(boxes(), 0..40)) {
        let boxes: Vec<Option<([f64; 3], [f64; 3])>> = bs
            .iter()
            .map(|b| Some((b.min, [0, 1, 2].map(|d| b.min[d] + b.size[d]))))
            .collect();
        let found = meeting_before(&boxes);
        for (i, b) in boxes.iter().enumerate() {
            let (lo, hi) = b.expect("present");
            let brute: Vec<usize> = (0..i)
                .filter(|&j| {
                    let (l, h) = boxes[j].expect("present");
                    (0..3).all(|d| l[d] <= hi[d] && lo[d] <= h[d])
                })
                .collect();
            prop_assert_eq!(&found[i], &brute, "box {}", i);
        }
    }
}
