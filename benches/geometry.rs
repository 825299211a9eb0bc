//! Geometric reasoning at scale: N random parts on a table in a few layers.
//!
//! Reports, for 1 000 and 10 000 parts, the time to build the solids and to
//! find every pair whose footprints overlap, with the number of exact tests
//! the broad phase let through; and, side by side for 1 000 parts, the same
//! answer from exact tests on all pairs.
//!
//! Run with `cargo bench --bench geometry`.

use asmc::geom::build::circle_segments;
use asmc::geom::{Region, Scene, Stack};
use asmc::sema::model::Pose;
use std::time::Instant;

/// A small deterministic generator (xorshift), so that runs compare.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// `n` parts, boxes and cylinders 10–30 mm, in three layers of 10 mm, spread
/// over a square so that each part overlaps a few others in plan.
fn parts(n: usize, rng: &mut Rng) -> Vec<Stack> {
    let side = (n as f64 / 3.0).sqrt() * 0.03;
    (0..n)
        .map(|i| {
            let layer = (i % 3) as f64;
            let size = 0.01 + 0.02 * rng.next();
            let local = if rng.next() < 0.5 {
                Stack::prism(Region::rectangle(size, 0.01 + 0.02 * rng.next()), 0.0, 0.01)
            } else {
                let r = size / 2.0;
                Stack::prism(Region::disc(r, circle_segments(r)), 0.0, 0.01)
            };
            let pose = Pose {
                position: [side * rng.next(), side * rng.next(), 0.01 * layer],
                yaw: std::f64::consts::TAU * rng.next(),
            };
            local.rotated_z(pose.yaw).translated(pose.position)
        })
        .collect()
}

fn main() {
    println!("geometric reasoning: N parts in 3 layers, footprint pairs");
    println!(
        "{:>7} {:>10} {:>10} {:>12} {:>12} {:>12}",
        "parts", "build ms", "pairs ms", "exact tests", "overlaps", "all pairs"
    );
    let mut baseline = None;
    for n in [1_000usize, 10_000] {
        let mut rng = Rng(0x5eed_0000 + n as u64);
        let t0 = Instant::now();
        let scene = Scene::new(Stack::default(), parts(n, &mut rng));
        let build = t0.elapsed();
        let t1 = Instant::now();
        let overlaps = scene.overlapping_footprints();
        let pairs = t1.elapsed();
        println!(
            "{n:>7} {:>10.1} {:>10.1} {:>12} {:>12} {:>12}",
            build.as_secs_f64() * 1e3,
            pairs.as_secs_f64() * 1e3,
            scene.exact_tests(),
            overlaps.len(),
            n * (n - 1) / 2
        );
        if n == 1_000 {
            // The baseline: an exact test on every pair, no broad phase.
            let t2 = Instant::now();
            let mut found = 0;
            for i in 0..n {
                for j in i + 1..n {
                    let area = scene.footprints[i]
                        .intersection(&scene.footprints[j])
                        .area();
                    if area > asmc::geom::region::AREA_TOLERANCE {
                        found += 1;
                    }
                }
            }
            let all = t2.elapsed();
            assert_eq!(found, overlaps.len(), "broad phase and all pairs agree");
            baseline = Some((all, pairs));
        }
    }
    if let Some((all, broad)) = baseline {
        println!(
            "1000 parts, all pairs exact: {:.1} ms; with the broad phase: {:.1} ms; ratio {:.0}x",
            all.as_secs_f64() * 1e3,
            broad.as_secs_f64() * 1e3,
            all.as_secs_f64() / broad.as_secs_f64()
        );
    }
}
