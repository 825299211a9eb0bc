//! Exact queries between placed solids: contact, overlap, blocking, first contact.

use super::region::{AREA_TOLERANCE, Region};
use super::stack::{Stack, Z_TOLERANCE};
use crate::base::Dim;
use crate::sema::model::{Axis, Pose};

/// Volumes at or below this (m³, i.e. 10⁻³ mm³) count as no overlap.
pub const VOLUME_TOLERANCE: f64 = 1e-12;

/// The area over which `upper`'s downward faces lie on `lower`'s upward faces.
pub fn contact_area(upper: &Stack, lower: &Stack) -> f64 {
    let tops = lower.top_faces();
    let mut area = 0.0;
    for (z, bottom) in upper.bottom_faces() {
        for (zt, top) in &tops {
            if (z - zt).abs() <= Z_TOLERANCE {
                area += bottom.overlap_area(top);
            }
        }
    }
    area
}

/// The volume two solids share.
pub fn overlap_volume(a: &Stack, b: &Stack) -> f64 {
    let mut volume = 0.0;
    for sa in &a.slabs {
        for sb in &b.slabs {
            let dz = sa.z1.min(sb.z1) - sa.z0.max(sb.z0);
            if dz > Z_TOLERANCE {
                volume += sa.region.overlap_area(&sb.region) * dz;
            }
        }
    }
    volume
}

/// The smallest vertical gap between a face of `upper` looking down and a face
/// of `lower` looking up, below it, where the two overlap in plan.
pub fn gap_below(upper: &Stack, lower: &Stack) -> Option<f64> {
    let tops = lower.top_faces();
    let mut best: Option<f64> = None;
    for (z, bottom) in upper.bottom_faces() {
        for (zt, top) in &tops {
            let gap = z - zt;
            if gap >= -Z_TOLERANCE && bottom.overlaps(top) {
                best = Some(best.map_or(gap, |b: f64| b.min(gap)));
            }
        }
    }
    best.map(|g| g.max(0.0))
}

/// Whether `placed` is in the way of `inserted` arriving at its pose by a
/// straight motion along `motion` from far away: does it meet the volume the
/// inserted solid sweeps?
pub fn blocks_insertion(placed: &Stack, inserted: &Stack, motion: Axis) -> bool {
    match motion.dim {
        Dim::Z => placed.slabs.iter().any(|p| {
            inserted.slabs.iter().any(|s| {
                // Coming down (−z), the part swept everything above its slabs.
                let in_path = if motion.negative {
                    p.z1 > s.z0 + Z_TOLERANCE
                } else {
                    p.z0 < s.z1 - Z_TOLERANCE
                };
                in_path && p.region.overlaps(&s.region)
            })
        }),
        dim => {
            let (Some(a), Some(b)) = (placed.bounds(), inserted.bounds()) else {
                return false;
            };
            let reach = (0..3)
                .map(|i| a.max[i].max(b.max[i]) - a.min[i].min(b.min[i]))
                .sum::<f64>()
                + 1.0;
            let mut back = [0.0; 2];
            back[dim.index()] = if motion.negative { reach } else { -reach };
            placed.slabs.iter().any(|p| {
                inserted.slabs.iter().any(|s| {
                    let dz = p.z1.min(s.z1) - p.z0.max(s.z0);
                    dz > Z_TOLERANCE && swept_overlaps(&p.region, &s.region, back)
                })
            })
        }
    }
}

/// How deep two convex polygons must overlap, m, to share area.
const DEPTH_TOLERANCE: f64 = 1e-9;

/// Whether `moving`, swept by `offset` (the Minkowski sum with a segment),
/// shares area with `placed`: each of its triangles swept is the convex hull
/// of the triangle and its translate, tested against each triangle of
/// `placed` by separating axes (no Boolean operation on polygons).
fn swept_overlaps(placed: &Region, moving: &Region, offset: [f64; 2]) -> bool {
    let fixed = placed.triangles();
    moving.triangles().iter().any(|t| {
        let mut points: Vec<[f64; 2]> = t.to_vec();
        points.extend(t.iter().map(|p| [p[0] + offset[0], p[1] + offset[1]]));
        let hull = convex_hull(points);
        fixed.iter().any(|f| convex_overlap(&hull, f))
    })
}

/// Whether two convex polygons (vertices in order) overlap deeper than
/// [`DEPTH_TOLERANCE`] along every axis normal to an edge of either.
fn convex_overlap(a: &[[f64; 2]], b: &[[f64; 2]]) -> bool {
    if a.len() < 3 || b.len() < 3 {
        return false;
    }
    let separated = |poly: &[[f64; 2]]| {
        (0..poly.len()).any(|i| {
            let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
            let n = [q[1] - p[1], p[0] - q[0]];
            let len = n[0].hypot(n[1]);
            if len == 0.0 {
                return false;
            }
            let project = |v: &[[f64; 2]]| {
                v.iter()
                    .map(|c| (c[0] * n[0] + c[1] * n[1]) / len)
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), d| {
                        (lo.min(d), hi.max(d))
                    })
            };
            let ((a0, a1), (b0, b1)) = (project(a), project(b));
            a1.min(b1) - a0.max(b0) <= DEPTH_TOLERANCE
        })
    };
    !separated(a) && !separated(b)
}

fn convex_hull(mut points: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    points.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    points.dedup();
    if points.len() < 3 {
        return points;
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(2 * points.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(points.iter())
        } else {
            Box::new(points.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

/// A convex piece of a stack: a triangle × a z-interval.
#[derive(Clone, Copy, Debug)]
struct Piece {
    triangle: [[f64; 2]; 3],
    z: [f64; 2],
}

/// A stack cut into convex pieces once, for repeated motion queries.
#[derive(Clone, Debug, Default)]
pub struct Pieces {
    pieces: Vec<Piece>,
    bounds: Option<super::stack::Aabb>,
}

impl Pieces {
    pub fn new(stack: &Stack) -> Pieces {
        let pieces = stack
            .slabs
            .iter()
            .flat_map(|s| {
                s.region.triangles().into_iter().map(move |triangle| Piece {
                    triangle,
                    z: [s.z0, s.z1],
                })
            })
            .collect();
        Pieces {
            pieces,
            bounds: stack.bounds(),
        }
    }

    pub fn bounds(&self) -> Option<super::stack::Aabb> {
        self.bounds
    }

    /// A box holding the pieces at `pose` (the moved corners of their box:
    /// cheap, and never too small).
    pub fn placed_bounds(&self, pose: &Pose) -> Option<super::stack::Aabb> {
        let b = self.bounds?;
        let corners = [
            [b.min[0], b.min[1]],
            [b.max[0], b.min[1]],
            [b.min[0], b.max[1]],
            [b.max[0], b.max[1]],
        ]
        .map(|p| pose.apply_xy(p));
        let xs = corners.map(|p| p[0]);
        let ys = corners.map(|p| p[1]);
        let offset = pose.position;
        let lo = |v: [f64; 4]| v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = |v: [f64; 4]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Some(super::stack::Aabb {
            min: [lo(xs), lo(ys), b.min[2] + offset[2]],
            max: [hi(xs), hi(ys), b.max[2] + offset[2]],
        })
    }

    /// The same pieces at `pose`.
    pub fn placed(&self, pose: &Pose) -> Pieces {
        let map = |p: [f64; 2]| pose.apply_xy(p);
        let offset = pose.position;
        let pieces: Vec<Piece> = self
            .pieces
            .iter()
            .map(|p| Piece {
                triangle: p.triangle.map(map),
                z: [p.z[0] + offset[2], p.z[1] + offset[2]],
            })
            .collect();
        let bounds = pieces
            .iter()
            .fold(None, |acc: Option<super::stack::Aabb>, p| {
                let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
                for v in p.triangle {
                    lo = [lo[0].min(v[0]), lo[1].min(v[1]), p.z[0]];
                    hi = [hi[0].max(v[0]), hi[1].max(v[1]), p.z[1]];
                }
                Some(match acc {
                    None => super::stack::Aabb { min: lo, max: hi },
                    Some(a) => super::stack::Aabb {
                        min: [0, 1, 2].map(|i| a.min[i].min(lo[i])),
                        max: [0, 1, 2].map(|i| a.max[i].max(hi[i])),
                    },
                })
            });
        Pieces { pieces, bounds }
    }
}

/// The first fraction `t ∈ [0, 1]` of the straight motion `moving + t·motion`
/// at which it shares volume with `fixed` (0 if it does from the start), or
/// `None` if the whole motion is free. Touching is not contact.
pub fn first_contact(moving: &Stack, fixed: &Stack, motion: [f64; 3]) -> Option<f64> {
    first_contact_pieces(&Pieces::new(moving), &Pieces::new(fixed), motion)
}

/// [`first_contact`] on solids already cut into pieces.
pub fn first_contact_pieces(moving: &Pieces, fixed: &Pieces, motion: [f64; 3]) -> Option<f64> {
    let (Some(a), Some(b)) = (moving.bounds, fixed.bounds) else {
        return None;
    };
    // Broad test on the box swept by the moving solid.
    let swept_min = [0, 1, 2].map(|i| a.min[i] + motion[i].min(0.0));
    let swept_max = [0, 1, 2].map(|i| a.max[i] + motion[i].max(0.0));
    if (0..3).any(|i| swept_max[i] <= b.min[i] || b.max[i] <= swept_min[i]) {
        return None;
    }
    // Each piece's box (swept, for the moving ones): only pairs whose boxes
    // overlap need the exact test.
    let boxed = |p: &Piece, motion: [f64; 3]| {
        let xs = p.triangle.map(|v| v[0]);
        let ys = p.triangle.map(|v| v[1]);
        let lo = [
            xs[0].min(xs[1]).min(xs[2]),
            ys[0].min(ys[1]).min(ys[2]),
            p.z[0],
        ];
        let hi = [
            xs[0].max(xs[1]).max(xs[2]),
            ys[0].max(ys[1]).max(ys[2]),
            p.z[1],
        ];
        (
            [0, 1, 2].map(|i| lo[i] + motion[i].min(0.0)),
            [0, 1, 2].map(|i| hi[i] + motion[i].max(0.0)),
        )
    };
    let fixed_boxes: Vec<_> = fixed.pieces.iter().map(|f| boxed(f, [0.0; 3])).collect();
    let mut first: Option<f64> = None;
    for m in &moving.pieces {
        let (lo, hi) = boxed(m, motion);
        for (f, (flo, fhi)) in fixed.pieces.iter().zip(&fixed_boxes) {
            if (0..3).any(|i| hi[i] <= flo[i] || fhi[i] <= lo[i]) {
                continue;
            }
            if let Some(t) = piece_contact(m, f, motion)
                && first.is_none_or(|best| t < best)
            {
                first = Some(t);
            }
        }
    }
    first
}

/// Swept separating-axis test of two convex pieces.
fn piece_contact(m: &Piece, f: &Piece, v: [f64; 3]) -> Option<f64> {
    const EPS: f64 = 1e-9;
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    // Overlap along an axis: m_min + s·t < f_max − ε and m_max + s·t > f_min + ε.
    let mut axis = |m_min: f64, m_max: f64, f_min: f64, f_max: f64, s: f64| -> bool {
        let (upper, lower) = (f_max - EPS - m_min, f_min + EPS - m_max);
        if s.abs() < 1e-15 {
            return upper > 0.0 && lower < 0.0;
        }
        let (t1, t2) = (upper / s, lower / s);
        let (enter, exit) = if s > 0.0 { (t2, t1) } else { (t1, t2) };
        lo = lo.max(enter);
        hi = hi.min(exit);
        lo < hi
    };
    if !axis(m.z[0], m.z[1], f.z[0], f.z[1], v[2]) {
        return None;
    }
    for tri in [&m.triangle, &f.triangle] {
        for i in 0..3 {
            let (p, q) = (tri[i], tri[(i + 1) % 3]);
            let n = [q[1] - p[1], p[0] - q[0]];
            let project = |t: &[[f64; 2]; 3]| {
                let d = t.map(|c| c[0] * n[0] + c[1] * n[1]);
                (d[0].min(d[1]).min(d[2]), d[0].max(d[1]).max(d[2]))
            };
            let (m_min, m_max) = project(&m.triangle);
            let (f_min, f_max) = project(&f.triangle);
            let len = n[0].hypot(n[1]);
            if len == 0.0 {
                continue;
            }
            let s = (v[0] * n[0] + v[1] * n[1]) / len;
            if !axis(m_min / len, m_max / len, f_min / len, f_max / len, s) {
                return None;
            }
        }
    }
    (hi > 0.0 && lo < 1.0 && hi - lo > 1e-12).then(|| lo.max(0.0))
}

/// Whether two footprints overlap with positive area (the planner's pair test).
pub fn footprints_overlap(a: &Region, b: &Region) -> bool {
    a.overlap_area(b) > AREA_TOLERANCE
}
