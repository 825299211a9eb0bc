//! Solids the prisms cannot hold: a mesh with slanted faces, a solid turned
//! about x or y by an angle other than a half turn. Such a solid is a
//! [`Body`]: convex pieces, each a parry3d shape (a cuboid, a cylinder,
//! a convex polyhedron) whose union is the solid, for contacts, overlaps and
//! sweeps; and the triangles of its surface, for its footprint (the exact
//! union of their projections) and its pictures.
//!
//! Queries between bodies, or a body and prisms, are parry's exact
//! convex-convex ones (GJK and EPA) with [`BODY_TOLERANCE`]: closer than it
//! is touching, deeper than it is an overlap.

use super::Form;
use super::region::Region;
use super::stack::{Aabb, Stack};
use nalgebra::{Translation3, UnitQuaternion, Vector3};
use parry3d_f64::math::{Isometry, Point};
use parry3d_f64::query::{self, ShapeCastOptions};
use parry3d_f64::shape::{ConvexPolyhedron, SharedShape};
use std::sync::Arc;

/// Distances and depths (m, i.e. 0.1 µm) within which two bodies touch: a
/// gap below it is a contact, an overlap below it is none.
pub const BODY_TOLERANCE: f64 = 1e-7;

/// A convex piece of a body, placed in the body's frame.
#[derive(Clone)]
pub struct Piece {
    pub shape: SharedShape,
    pub at: Isometry<f64>,
}

impl std::fmt::Debug for Piece {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Piece").field("at", &self.at).finish()
    }
}

/// A solid as convex pieces and its surface, placed by `at`.
#[derive(Clone, Debug)]
pub struct Body {
    pieces: Arc<Vec<Piece>>,
    /// The surface's triangles in the body's own frame, wound outward.
    surface: Arc<Vec<[[f64; 3]; 3]>>,
    volume: f64,
    at: Isometry<f64>,
}

impl Body {
    /// A body of `pieces` whose surface is `surface`, of `volume`.
    pub fn new(pieces: Vec<Piece>, surface: Vec<[[f64; 3]; 3]>, volume: f64) -> Body {
        Body {
            pieces: Arc::new(pieces),
            surface: Arc::new(surface),
            volume,
            at: Isometry::identity(),
        }
    }

    /// The prisms of a stack as a body: each slab cut into convex prisms.
    pub fn of_stack(stack: &Stack) -> Body {
        let pieces = prisms(stack)
            .into_iter()
            .map(|shape| Piece {
                shape,
                at: Isometry::identity(),
            })
            .collect();
        Body::new(pieces, stack.surface(), stack.volume())
    }

    /// A box `[0, x] × [0, y] × [0, z]`.
    pub fn cuboid(size: [f64; 3]) -> Body {
        let half = size.map(|s| s / 2.0);
        let piece = Piece {
            shape: SharedShape::cuboid(half[0], half[1], half[2]),
            at: Isometry::translation(half[0], half[1], half[2]),
        };
        let stack = Stack::prism(Region::rectangle(size[0], size[1]), 0.0, size[2]);
        Body::new(vec![piece], stack.surface(), size.iter().product())
    }

    /// A cylinder about z, `z ∈ [0, height]`: parry's own (exact) cylinder,
    /// whose surface is the stack's polygon within the chord tolerance.
    pub fn cylinder(radius: f64, height: f64) -> Body {
        // parry's cylinder stands along y, centred on its origin.
        let at = Isometry::from_parts(
            Translation3::new(0.0, 0.0, height / 2.0),
            UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2),
        );
        let piece = Piece {
            shape: SharedShape::cylinder(height / 2.0, radius),
            at,
        };
        let n = super::build::circle_segments(radius);
        let stack = Stack::prism(Region::disc(radius, n), 0.0, height);
        let volume = std::f64::consts::PI * radius * radius * height;
        Body::new(vec![piece], stack.surface(), volume)
    }

    /// One convex piece: the hull of the surface's corners.
    pub fn convex(surface: Vec<[[f64; 3]; 3]>, volume: f64) -> Option<Body> {
        let points: Vec<Point<f64>> = surface.iter().flatten().map(|&p| p.into()).collect();
        let hull = ConvexPolyhedron::from_convex_hull(&points)?;
        let piece = Piece {
            shape: SharedShape::new(hull),
            at: Isometry::identity(),
        };
        Some(Body::new(vec![piece], surface, volume))
    }

    /// The union of two bodies (their pieces together).
    pub fn union(&self, other: &Body) -> Body {
        fn placed(b: &Body) -> impl Iterator<Item = Piece> + '_ {
            b.pieces.iter().map(|p| Piece {
                shape: p.shape.clone(),
                at: b.at * p.at,
            })
        }
        let pieces = placed(self).chain(placed(other)).collect();
        let surface = self.world_surface().chain(other.world_surface()).collect();
        Body::new(pieces, surface, self.volume + other.volume)
    }

    /// Moved by `by` (after its own placement).
    pub fn moved(&self, by: &Isometry<f64>) -> Body {
        Body {
            at: by * self.at,
            ..self.clone()
        }
    }

    pub fn volume(&self) -> f64 {
        self.volume
    }

    /// The pieces where they are.
    pub fn pieces(&self) -> impl Iterator<Item = (Isometry<f64>, &SharedShape)> + '_ {
        self.pieces.iter().map(|p| (self.at * p.at, &p.shape))
    }

    /// The surface's triangles where they are.
    pub fn world_surface(&self) -> impl Iterator<Item = [[f64; 3]; 3]> + '_ {
        self.surface.iter().map(|t| {
            t.map(|p| {
                let q = self.at * Point::from(p);
                [q.x, q.y, q.z]
            })
        })
    }

    pub fn bounds(&self) -> Option<Aabb> {
        self.pieces()
            .map(|(at, s)| {
                let b = s.compute_aabb(&at);
                Aabb {
                    min: b.mins.into(),
                    max: b.maxs.into(),
                }
            })
            .reduce(|a, b| a.union(&b))
    }

    /// The XY projection: the union of the projections of the surface's
    /// triangles that face up (every vertical line through the solid crosses
    /// one), merged pairwise so that n triangles cost n log n merges.
    pub fn footprint(&self) -> Region {
        let mut regions: Vec<Region> = self
            .world_surface()
            .filter_map(|[a, b, c]| {
                let cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
                (cross > 0.0).then(|| Region::polygon(&[[a[0], a[1]], [b[0], b[1]], [c[0], c[1]]]))
            })
            .collect();
        while regions.len() > 1 {
            regions = regions
                .chunks(2)
                .map(|pair| match pair {
                    [a, b] => a.union(b),
                    [a] => a.clone(),
                    _ => Region::empty(),
                })
                .collect();
        }
        regions.pop().unwrap_or_else(Region::empty)
    }
}

/// The convex prisms of a stack: a slab whose polygons are all convex,
/// without holes, is a prism per polygon (a disc, a box); any other is cut
/// into triangles × its interval.
pub fn prisms(stack: &Stack) -> Vec<SharedShape> {
    let mut out = Vec::new();
    let mut prism = |outline: &[[f64; 2]], z0: f64, z1: f64| {
        let points: Vec<Point<f64>> = [z0, z1]
            .iter()
            .flat_map(|&z| outline.iter().map(move |p| Point::new(p[0], p[1], z)))
            .collect();
        if let Some(hull) = ConvexPolyhedron::from_convex_hull(&points) {
            out.push(SharedShape::new(hull));
        }
    };
    for s in &stack.slabs {
        let outlines = s.region.polygons();
        if outlines
            .iter()
            .all(|o| o.holes.is_empty() && convex(&o.exterior))
        {
            for o in &outlines {
                prism(&o.exterior, s.z0, s.z1);
            }
        } else {
            for t in s.region.triangles() {
                prism(&t, s.z0, s.z1);
            }
        }
    }
    out
}

/// Whether a ring (closed or not) turns one way only.
fn convex(ring: &[[f64; 2]]) -> bool {
    let n = ring.len();
    let mut sign = 0.0f64;
    for i in 0..n {
        let (a, b, c) = (ring[i], ring[(i + 1) % n], ring[(i + 2) % n]);
        let cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
        if cross.abs() < 1e-15 {
            continue;
        }
        if sign == 0.0 {
            sign = cross.signum();
        } else if cross.signum() != sign {
            return false;
        }
    }
    true
}

/// The pieces of a solid where it is, as the pair queries take them.
fn pieces_of(s: &Form) -> Vec<(Isometry<f64>, SharedShape, Aabb)> {
    let with_bounds = |(at, shape): (Isometry<f64>, SharedShape)| {
        let b = shape.compute_aabb(&at);
        (
            at,
            shape,
            Aabb {
                min: b.mins.into(),
                max: b.maxs.into(),
            },
        )
    };
    match s {
        Form::Prisms(stack) => prisms(stack)
            .into_iter()
            .map(|shape| with_bounds((Isometry::identity(), shape)))
            .collect(),
        Form::Body(b) => b
            .pieces()
            .map(|(at, shape)| with_bounds((at, shape.clone())))
            .collect(),
    }
}

/// Whether two boxes meet, each grown by `margin`.
fn near(a: &Aabb, b: &Aabb, margin: f64) -> bool {
    (0..3).all(|k| a.min[k] - margin <= b.max[k] && b.min[k] - margin <= a.max[k])
}

/// Whether two convex pieces overlap deeper than [`BODY_TOLERANCE`]: they
/// still meet with the first moved by the tolerance along each axis and
/// each diagonal, either way (a boolean GJK test each, robust where faces
/// are flush; EPA's depths are not, between boxes sharing a face's plane).
fn penetrates(a: Placed<'_>, b: Placed<'_>) -> bool {
    let meets = |offset: Vector3<f64>| {
        let moved =
            Isometry::from_parts(Translation3::from(offset), UnitQuaternion::identity()) * a.0;
        query::intersection_test(&moved, a.1, b.0, b.1).unwrap_or(false)
    };
    let s = BODY_TOLERANCE;
    let d = BODY_TOLERANCE / 3f64.sqrt();
    let axes = (0..3).flat_map(|k| {
        [s, -s].map(|v| {
            let mut o = Vector3::zeros();
            o[k] = v;
            o
        })
    });
    let diagonals = (0..8).map(|m: u32| {
        Vector3::new(
            if m & 1 == 0 { d } else { -d },
            if m & 2 == 0 { d } else { -d },
            if m & 4 == 0 { d } else { -d },
        )
    });
    axes.chain(diagonals).all(meets)
}

/// The deepest overlap of two solids (m), if deeper than [`BODY_TOLERANCE`]
/// (`penetrates`); the depth is EPA's where it measures one, else the
/// tolerance.
pub fn overlap_depth(a: &Form, b: &Form) -> Option<f64> {
    let (pa, pb) = (pieces_of(a), pieces_of(b));
    let mut deepest: Option<f64> = None;
    for (ia, sa, ba) in &pa {
        for (ib, sb, _) in pb.iter().filter(|(_, _, bb)| near(ba, bb, 0.0)) {
            if !penetrates((ia, &**sa), (ib, &**sb)) {
                continue;
            }
            let depth = match query::contact(ia, &**sa, ib, &**sb, 0.0) {
                Ok(Some(c)) => (-c.dist).max(BODY_TOLERANCE),
                _ => BODY_TOLERANCE,
            };
            deepest = Some(deepest.map_or(depth, |d: f64| d.max(depth)));
        }
    }
    deepest
}

/// Whether two boxes overlap in plan by more than [`BODY_TOLERANCE`] both
/// ways: one piece over the other, not beside it (as faces of stacks must
/// share area, not an edge).
fn over(a: &Aabb, b: &Aabb) -> bool {
    (0..2).all(|k| a.min[k] + BODY_TOLERANCE < b.max[k] && b.min[k] + BODY_TOLERANCE < a.max[k])
}

/// Where `upper` rests on `lower`: two of their pieces, one over the other
/// (`over`), that do not overlap but would, deeper than the tolerance, if
/// the upper one sank by twice [`BODY_TOLERANCE`]: the lower one bears it
/// (its surface there faces up within 60° of vertical; a side contact, a
/// tight pin's wall, a touch at an edge beside it do not). The point given
/// is where parry finds them nearest.
pub fn resting_contact(upper: &Form, lower: &Form) -> Option<[f64; 3]> {
    let (pu, pl) = (pieces_of(upper), pieces_of(lower));
    for (il, sl, bl) in &pl {
        for (iu, su, bu) in pu
            .iter()
            .filter(|(_, _, bu)| near(bu, bl, BODY_TOLERANCE) && over(bu, bl))
        {
            let sunk = sunk(iu);
            if penetrates((&sunk, &**su), (il, &**sl)) && !penetrates((iu, &**su), (il, &**sl)) {
                return Some(match query::contact(il, &**sl, iu, &**su, BODY_TOLERANCE) {
                    Ok(Some(c)) => c.point1.into(),
                    _ => [0, 1, 2]
                        .map(|k| 0.5 * (bl.min[k].max(bu.min[k]) + bl.max[k].min(bu.max[k]))),
                });
            }
        }
    }
    None
}

/// A piece moved down by twice [`BODY_TOLERANCE`].
fn sunk(at: &Isometry<f64>) -> Isometry<f64> {
    Isometry::translation(0.0, 0.0, -2.0 * BODY_TOLERANCE) * at
}

/// How far `upper` would fall straight down before it meets `lower`, if
/// some piece of it is over one of `lower`'s (`over`).
pub fn gap_below(upper: &Form, lower: &Form) -> Option<f64> {
    let (pu, pl) = (pieces_of(upper), pieces_of(lower));
    let down = Vector3::new(0.0, 0.0, -1.0);
    let mut best: Option<f64> = None;
    for (iu, su, bu) in &pu {
        for (il, sl, bl) in &pl {
            let above = bl.min[2] >= bu.max[2] - BODY_TOLERANCE;
            if above || !over(bu, bl) || penetrates((iu, &**su), (il, &**sl)) {
                continue;
            }
            let options = ShapeCastOptions {
                max_time_of_impact: bu.max[2] - bl.min[2] + 1.0,
                target_distance: 0.0,
                stop_at_penetration: false,
                compute_impact_geometry_on_penetration: false,
            };
            // Touching and over it: a gap of nothing (the cast may not
            // report a contact it starts in).
            if penetrates((&sunk(iu), &**su), (il, &**sl)) {
                best = Some(0.0);
                continue;
            }
            let zero = Vector3::zeros();
            // A touch it starts in and moves away from is no gap (the
            // touch it would sink into was found above).
            if let Ok(Some(hit)) = query::cast_shapes(iu, &down, &**su, il, &zero, &**sl, options)
                && hit.time_of_impact > BODY_TOLERANCE
            {
                let t = hit.time_of_impact;
                best = Some(best.map_or(t, |b: f64| b.min(t)));
            }
        }
    }
    best
}

/// Whether `placed` is in the way of `inserted` arriving at its pose along
/// `motion` (a unit vector) from far away: for each pair of convex pieces,
/// the moving one, started beyond everything, is cast along the motion; if
/// it meets the other before its pose, the stretch of the motion over which
/// they meet is found (a cast from the other side), and they block if they
/// overlap deeper than [`BODY_TOLERANCE`] at its middle. (Their depth along
/// the stretch is concave, so the middle holds at least half the deepest:
/// a graze, a face slid along, a contact at the pose itself do not block.)
pub fn blocks_insertion(placed: &Form, inserted: &Form, motion: [f64; 3]) -> bool {
    let (pp, pi) = (pieces_of(placed), pieces_of(inserted));
    let d = Vector3::from(motion);
    for (im, sm, bm) in &pi {
        for (ip, sp, bp) in &pp {
            let reach = (0..3)
                .map(|k| bm.max[k].max(bp.max[k]) - bm.min[k].min(bp.min[k]))
                .sum::<f64>()
                + 1.0;
            if !swept_box_meets(bm, bp, motion, reach) {
                continue;
            }
            if piece_blocks((im, &**sm), (ip, &**sp), d, reach) {
                return true;
            }
        }
    }
    false
}

/// Whether the box of a piece, swept back along `-motion` by `reach`, meets `other`.
fn swept_box_meets(b: &Aabb, other: &Aabb, motion: [f64; 3], reach: f64) -> bool {
    let mut swept = *b;
    for (k, m) in motion.iter().enumerate() {
        let back = -m * reach;
        swept.min[k] = swept.min[k].min(swept.min[k] + back);
        swept.max[k] = swept.max[k].max(swept.max[k] + back);
    }
    (0..3).all(|k| swept.min[k] < other.max[k] && other.min[k] < swept.max[k])
}

type Placed<'a> = (&'a Isometry<f64>, &'a dyn parry3d_f64::shape::Shape);

fn piece_blocks(moving: Placed<'_>, fixed: Placed<'_>, d: Vector3<f64>, reach: f64) -> bool {
    let (at, shape) = moving;
    let (fixed_at, fixed_shape) = fixed;
    let zero = Vector3::zeros();
    let options = ShapeCastOptions {
        max_time_of_impact: reach,
        target_distance: 0.0,
        stop_at_penetration: true,
        compute_impact_geometry_on_penetration: false,
    };
    let from =
        |t: f64| Isometry::from_parts(Translation3::from(d * t), UnitQuaternion::identity()) * at;
    // In from beyond everything: the first touch, at `reach - t_in` before the pose.
    let start = from(-reach);
    let Ok(Some(entry)) =
        query::cast_shapes(&start, &d, shape, fixed_at, &zero, fixed_shape, options)
    else {
        return false;
    };
    let t_in = entry.time_of_impact - reach;
    if t_in >= -BODY_TOLERANCE {
        return false;
    }
    // Back from beyond the far side (which may be short of the pose): where
    // they part.
    let far = from(reach);
    let back = ShapeCastOptions {
        max_time_of_impact: 2.0 * reach,
        ..options
    };
    let t_out = match query::cast_shapes(&far, &(-d), shape, fixed_at, &zero, fixed_shape, back) {
        Ok(Some(exit)) => (reach - exit.time_of_impact).min(0.0),
        _ => 0.0,
    };
    let mid = from(0.5 * (t_in + t_out));
    penetrates((&mid, shape), (fixed_at, fixed_shape))
}
