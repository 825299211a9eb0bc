//! The geometry engine on the thesis' examples and on crafted solids.
//!
//! Each example's parts must overlap in plan exactly where the thesis'
//! intersection matrix (IM) says a geometric check found an intersection
//! (1) or none (0); cells the thesis deduced (−1) are not geometric checks.

use asmc::geom::build::{self, circle_segments};
use asmc::geom::query::{self, blocks_insertion, contact_area, first_contact, overlap_volume};
use asmc::geom::{Region, Scene, Stack};
use asmc::sema::model::{Axis, Model, PartId};
use asmc::syntax::ast::Dim;

fn model(name: &str) -> Model {
    let path = format!("{}/examples/{name}.asm", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("example is readable");
    let checked = asmc::check(&asmc::diagnostics::SourceFile::new(path, text));
    assert!(
        checked.diagnostics.is_empty(),
        "{name}: {} diagnostics",
        checked.diagnostics.len()
    );
    checked.model.expect("a model")
}

/// The upper triangle of an IM over the parts (the table row left out),
/// row i listing the cells (i, i+1), …, (i, n).
fn assert_im(name: &str, im: &[&[i32]]) {
    let m = model(name);
    let scene = Scene::build(&m).expect("the scene builds");
    let n = m.parts.len();
    assert_eq!(im.len(), n - 1, "{name}: rows");
    for (i, row) in im.iter().enumerate() {
        assert_eq!(row.len(), n - 1 - i, "{name}: row {}", i + 1);
        for (k, &cell) in row.iter().enumerate() {
            let j = i + 1 + k;
            if cell < 0 {
                continue;
            }
            let overlap = scene.footprints_overlap(PartId(i), PartId(j));
            assert_eq!(
                i32::from(overlap),
                cell,
                "{name}: IM({}, {}) = {cell} between {} and {}",
                i + 1,
                j + 1,
                m.parts[i].name,
                m.parts[j].name
            );
        }
    }
}

#[test]
fn sample4_footprints_match_figure_5_3() {
    assert_im("sample4", &[&[0, 1, 0], &[1, 1], &[0]]);
}

#[test]
fn random8_footprints_match_figure_6_5() {
    assert_im(
        "random8",
        &[
            &[0, 0, 0, 0, 0, 1, -1],
            &[0, 0, 0, 1, -1, -1],
            &[0, 1, -1, -1, -1],
            &[1, -1, -1, -1],
            &[1, -1, -1],
            &[1, -1],
            &[1],
        ],
    );
}

#[test]
fn best7_is_a_stack_each_on_the_one_before() {
    assert_im(
        "best7",
        &[
            &[1, -1, -1, -1, -1, -1],
            &[1, -1, -1, -1, -1],
            &[1, -1, -1, -1],
            &[1, -1, -1],
            &[1, -1],
            &[1],
        ],
    );
}

#[test]
fn worst7_parts_are_disjoint_in_plan() {
    assert_im(
        "worst7",
        &[
            &[0, 0, 0, 0, 0, 0],
            &[0, 0, 0, 0, 0],
            &[0, 0, 0, 0],
            &[0, 0, 0],
            &[0, 0],
            &[0],
        ],
    );
}

#[test]
fn pendulum_footprints_match_figure_6_10() {
    assert_im(
        "pendulum",
        &[
            &[1, 1, 1, 1, 1, -1, -1, -1],
            &[0, 0, 0, 0, 1, 0, -1],
            &[0, 0, 0, 1, 0, -1],
            &[0, 0, 0, 0, 1],
            &[0, 0, 0, 1],
            &[0, 1, -1],
            &[0, 1],
            &[1],
        ],
    );
}

#[test]
fn broad_phase_skips_disjoint_boxes() {
    // worst7: seven parts in a row, boxes disjoint: no exact test at all.
    let scene = Scene::build(&model("worst7")).expect("builds");
    assert!(scene.overlapping_footprints().is_empty());
    assert_eq!(scene.exact_tests(), 0);
    // pendulum: of 36 pairs the broad phase keeps 18 for exact tests, and
    // all 18 overlap: Splate1 and Splate2 with everything, Spiece with
    // Spacer1 and Spacer2, the Lever with the Shaft.
    let scene = Scene::build(&model("pendulum")).expect("builds");
    let pairs = scene.overlapping_footprints();
    assert_eq!(pairs.len(), 18);
    assert_eq!(scene.exact_tests(), 18);
}

// ───────────────────────────── solids ─────────────────────────────

const MM: f64 = 1e-3;

fn rect(x: f64, y: f64) -> Region {
    Region::rectangle(x * MM, y * MM)
}

fn boxed(x: f64, y: f64, z: f64) -> Stack {
    Stack::prism(rect(x, y), 0.0, z * MM)
}

/// Areas come from 2D Booleans on a snapped grid: equal to about 1e-9 relative.
const AREA: f64 = 1e-11;

fn close(a: f64, b: f64, tolerance: f64) -> bool {
    (a - b).abs() <= tolerance
}

#[test]
fn box_volume_footprint_and_faces() {
    let b = boxed(40.0, 30.0, 20.0);
    assert!(close(b.volume(), 24e-6, 1e-18));
    assert!(close(b.footprint().area(), 1.2e-3, 1e-15));
    assert_eq!(b.bottom_faces().len(), 1);
    assert_eq!(b.top_faces().len(), 1);
}

#[test]
fn cylinder_polygon_is_within_the_chord_tolerance() {
    for radius in [0.004, 0.015, 0.3] {
        let n = circle_segments(radius);
        assert_eq!(n % 4, 0);
        let sagitta = radius * (1.0 - (std::f64::consts::PI / n as f64).cos());
        assert!(sagitta <= build::CHORD_TOLERANCE, "r = {radius}: {sagitta}");
    }
    assert_eq!(circle_segments(0.004), 48);
    assert_eq!(circle_segments(0.5), 500);
}

#[test]
fn a_through_hole_cuts_the_footprint_and_a_blind_hole_does_not() {
    let plate = boxed(40.0, 40.0, 10.0);
    let hole = Stack::prism(
        Region::disc(5.0 * MM, 48).translated(20.0 * MM, 20.0 * MM),
        0.0,
        10.0 * MM,
    );
    let blind = hole.translated([0.0, 0.0, 5.0 * MM]);
    let through = plate.boolean(&hole, asmc::syntax::ast::BoolOp::Difference);
    let pocket = plate.boolean(&blind, asmc::syntax::ast::BoolOp::Difference);
    let disc = Region::disc(5.0 * MM, 48).area();
    assert!(close(through.footprint().area(), 1.6e-3 - disc, AREA));
    assert!(close(pocket.footprint().area(), 1.6e-3, AREA));
    // The pocket's floor is a face looking up, 5 mm above the plate's bottom.
    let tops = pocket.top_faces();
    assert_eq!(tops.len(), 2);
    assert!(close(tops[0].0, 5.0 * MM, 1e-12));
    assert!(close(tops[0].1.area(), disc, AREA));
    assert!(close(
        through.volume(),
        (1.6e-3 - disc) * 10.0 * MM,
        AREA * 10.0 * MM
    ));
}

#[test]
fn a_pin_inside_a_hole_does_not_overlap_the_holed_part() {
    let plate = boxed(40.0, 40.0, 10.0).boolean(
        &Stack::prism(Region::disc(4.1 * MM, 48).translated(0.02, 0.02), 0.0, 0.01),
        asmc::syntax::ast::BoolOp::Difference,
    );
    let pin = Stack::prism(
        Region::disc(4.0 * MM, 48).translated(0.02, 0.02),
        0.002,
        0.03,
    );
    assert!(!query::footprints_overlap(
        &plate.footprint(),
        &pin.footprint()
    ));
    assert_eq!(overlap_volume(&plate, &pin), 0.0);
    // A shoulder wider than the hole rests on the plate's top face.
    let shoulder = Stack::prism(
        Region::disc(8.0 * MM, 48).translated(0.02, 0.02),
        0.01,
        0.05,
    );
    let spacer = pin.boolean(&shoulder, asmc::syntax::ast::BoolOp::Union);
    let ring = Region::disc(8.0 * MM, 48)
        .difference(&Region::disc(4.1 * MM, 48))
        .area();
    assert!(close(contact_area(&spacer, &plate), ring, AREA));
}

#[test]
fn touching_neighbours_neither_overlap_nor_support_each_other() {
    let a = boxed(40.0, 40.0, 20.0);
    let b = a.translated([40.0 * MM, 0.0, 0.0]);
    assert!(!query::footprints_overlap(&a.footprint(), &b.footprint()));
    assert_eq!(overlap_volume(&a, &b), 0.0);
    assert_eq!(contact_area(&a, &b), 0.0);
    // On top of each other: a contact of the full face, 1600 mm².
    let c = a.translated([0.0, 0.0, 20.0 * MM]);
    assert!(close(contact_area(&c, &a), 1.6e-3, AREA));
    assert_eq!(
        query::gap_below(&c.translated([0.0, 0.0, 2.0 * MM]), &a).map(|g| (g * 1e6).round()),
        Some(2000.0)
    );
}

#[test]
fn rotated_parts() {
    // A 40 × 10 bar turned 90° about z spans y, not x.
    let bar = boxed(40.0, 10.0, 10.0).rotated_z(std::f64::consts::FRAC_PI_2);
    let r = bar.footprint().bounds().expect("bounds");
    assert!(close(r.min[0], -10.0 * MM, 1e-12) && close(r.max[1], 40.0 * MM, 1e-12));
    // Turned 180° about x it hangs below z = 0, mirrored in y.
    let flipped = boxed(40.0, 10.0, 5.0).flipped_about_x();
    let b = flipped.bounds().expect("bounds");
    assert!(close(b.min[2], -5.0 * MM, 1e-12) && close(b.max[2], 0.0, 1e-12));
    assert!(close(b.min[1], -10.0 * MM, 1e-12));
}

#[test]
fn top_down_and_side_insertion_blocking() {
    let base = boxed(100.0, 40.0, 10.0);
    let lid = boxed(40.0, 40.0, 10.0).translated([0.0, 0.0, 10.0 * MM]);
    let down = Axis {
        dim: Dim::Z,
        negative: true,
    };
    // The base is below the lid: it does not block the lid coming down ...
    assert!(!blocks_insertion(&base, &lid, down));
    // ... but the lid blocks the base from coming down after it.
    assert!(blocks_insertion(&lid, &base, down));
    // A post beside the lid blocks it sliding in along -x from +x, not along +x from -x.
    let post = boxed(10.0, 40.0, 30.0).translated([60.0 * MM, 0.0, 0.0]);
    let from_plus_x = Axis {
        dim: Dim::X,
        negative: true,
    };
    let from_minus_x = Axis {
        dim: Dim::X,
        negative: false,
    };
    assert!(blocks_insertion(&post, &lid, from_plus_x));
    assert!(!blocks_insertion(&post, &lid, from_minus_x));
}

#[test]
fn first_contact_along_a_path() {
    let wall = boxed(10.0, 100.0, 50.0).translated([100.0 * MM, 0.0, 0.0]);
    let part = boxed(20.0, 20.0, 20.0).translated([0.0, 40.0 * MM, 10.0 * MM]);
    // Moving 200 mm along +x, the part touches the wall after 80 mm: t = 0.4.
    let t = first_contact(&part, &wall, [0.2, 0.0, 0.0]).expect("hits the wall");
    assert!(close(t, 0.4, 1e-6), "{t}");
    // Lifted over it (z from 60 mm), the same motion is free.
    let high = part.translated([0.0, 0.0, 50.0 * MM]);
    assert_eq!(first_contact(&high, &wall, [0.2, 0.0, 0.0]), None);
    // Sliding along the wall's face, touching only, is free.
    let beside = boxed(20.0, 20.0, 20.0).translated([80.0 * MM, 100.0 * MM, 0.0]);
    assert_eq!(first_contact(&beside, &wall, [0.0, 0.0, 0.1]), None);
}
