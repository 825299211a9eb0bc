//! Planar regions: polygons with holes, in metres, and their Boolean operations.
//!
//! This is the one place that talks to the `geo` crate (whose Boolean
//! operations are robust in floating point); the rest of `geom` sees
//! [`Region`] only.

use geo::{
    Area, BooleanOps, BoundingRect, Coord, LineString, MultiPolygon, Polygon, Rotate, Translate,
    TriangulateEarcut,
};

/// Areas at or below this (m², i.e. 10⁻⁴ mm²) count as no area: two regions
/// that only touch along an edge or at a corner do not overlap.
pub const AREA_TOLERANCE: f64 = 1e-10;

/// A planar region: a union of polygons with holes.
#[derive(Clone, Debug)]
pub struct Region(MultiPolygon<f64>);

impl Default for Region {
    fn default() -> Region {
        Region::empty()
    }
}

/// An axis-aligned rectangle `[min, max]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    pub min: [f64; 2],
    pub max: [f64; 2],
}

impl Rect {
    /// Whether the interiors overlap (touching does not count).
    pub fn overlaps(&self, other: &Rect) -> bool {
        self.min[0] < other.max[0]
            && other.min[0] < self.max[0]
            && self.min[1] < other.max[1]
            && other.min[1] < self.max[1]
    }

    /// Whether the rectangles overlap or touch.
    pub fn meets(&self, other: &Rect) -> bool {
        self.min[0] <= other.max[0]
            && other.min[0] <= self.max[0]
            && self.min[1] <= other.max[1]
            && other.min[1] <= self.max[1]
    }

    pub fn union(&self, other: &Rect) -> Rect {
        Rect {
            min: [self.min[0].min(other.min[0]), self.min[1].min(other.min[1])],
            max: [self.max[0].max(other.max[0]), self.max[1].max(other.max[1])],
        }
    }
}

/// One polygon of a region: its outer ring and its holes, rings as closed point lists.
#[derive(Clone, Debug, PartialEq)]
pub struct Outline {
    pub exterior: Vec<[f64; 2]>,
    pub holes: Vec<Vec<[f64; 2]>>,
}

impl Region {
    pub fn empty() -> Region {
        Region(MultiPolygon::new(Vec::new()))
    }

    /// A simple polygon from its corners (either orientation).
    pub fn polygon(points: &[[f64; 2]]) -> Region {
        let ring: Vec<Coord<f64>> = points.iter().map(|p| Coord { x: p[0], y: p[1] }).collect();
        Region(MultiPolygon::new(vec![Polygon::new(
            LineString::new(ring),
            Vec::new(),
        )]))
    }

    /// The rectangle `[0, w] × [0, h]`.
    pub fn rectangle(w: f64, h: f64) -> Region {
        Region::polygon(&[[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]])
    }

    /// A disc about the origin as the inscribed regular polygon with `segments` corners.
    pub fn disc(radius: f64, segments: usize) -> Region {
        let points: Vec<[f64; 2]> = (0..segments)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / segments as f64;
                [radius * a.cos(), radius * a.sin()]
            })
            .collect();
        Region::polygon(&points)
    }

    /// The corners of every ring, holes included.
    pub fn vertex_count(&self) -> usize {
        self.0
            .0
            .iter()
            .map(|p| p.exterior().0.len() + p.interiors().iter().map(|r| r.0.len()).sum::<usize>())
            .sum()
    }

    pub fn is_empty(&self) -> bool {
        self.area() <= AREA_TOLERANCE
    }

    pub fn area(&self) -> f64 {
        self.0.unsigned_area()
    }

    /// Whether the two regions' boxes are apart, with a gap between them
    /// (regions that touch along an edge must be merged by the 2D engine):
    /// then the Booleans are exact without it and its snapping.
    fn apart(&self, other: &Region) -> bool {
        match (self.bounds(), other.bounds()) {
            (Some(a), Some(b)) => !a.meets(&b),
            _ => true,
        }
    }

    pub fn union(&self, other: &Region) -> Region {
        if self.0.0.is_empty() {
            return other.clone();
        }
        if other.0.0.is_empty() {
            return self.clone();
        }
        if self.apart(other) {
            let mut polygons = self.0.0.clone();
            polygons.extend(other.0.0.iter().cloned());
            return Region(MultiPolygon::new(polygons));
        }
        Region(self.0.union(&other.0))
    }

    pub fn intersection(&self, other: &Region) -> Region {
        if self.apart(other) {
            return Region::empty();
        }
        Region(self.0.intersection(&other.0))
    }

    pub fn difference(&self, other: &Region) -> Region {
        if self.0.0.is_empty() || self.apart(other) {
            return self.clone();
        }
        Region(self.0.difference(&other.0))
    }

    /// The area the two regions share.
    pub fn overlap_area(&self, other: &Region) -> f64 {
        match (self.bounds(), other.bounds()) {
            (Some(a), Some(b)) if a.overlaps(&b) => self.intersection(other).area(),
            _ => 0.0,
        }
    }

    /// Whether the regions share positive area (more than [`AREA_TOLERANCE`]).
    pub fn overlaps(&self, other: &Region) -> bool {
        self.overlap_area(other) > AREA_TOLERANCE
    }

    pub fn translated(&self, dx: f64, dy: f64) -> Region {
        Region(self.0.translate(dx, dy))
    }

    /// Turned by `angle` (radians, counter-clockwise) about the origin.
    pub fn rotated(&self, angle: f64) -> Region {
        if angle == 0.0 {
            return self.clone();
        }
        Region(
            self.0
                .rotate_around_point(angle.to_degrees(), geo::Point::new(0.0, 0.0)),
        )
    }

    /// Mirrored in the x axis (y → −y), as a turn by 180° about x does.
    pub fn mirrored_y(&self) -> Region {
        Region(geo::MapCoords::map_coords(&self.0, |c| Coord {
            x: c.x,
            y: -c.y,
        }))
    }

    /// Mirrored in the y axis (x → −x), as a turn by 180° about y does.
    pub fn mirrored_x(&self) -> Region {
        Region(geo::MapCoords::map_coords(&self.0, |c| Coord {
            x: -c.x,
            y: c.y,
        }))
    }

    pub fn bounds(&self) -> Option<Rect> {
        self.0.bounding_rect().map(|r| Rect {
            min: [r.min().x, r.min().y],
            max: [r.max().x, r.max().y],
        })
    }

    /// The polygons, for drawing and dumps.
    pub fn polygons(&self) -> Vec<Outline> {
        let ring = |l: &LineString<f64>| l.0.iter().map(|c| [c.x, c.y]).collect::<Vec<_>>();
        self.0
            .0
            .iter()
            .map(|p| Outline {
                exterior: ring(p.exterior()),
                holes: p.interiors().iter().map(ring).collect(),
            })
            .collect()
    }

    /// Triangles covering the region exactly (holes excluded), counter-clockwise.
    pub fn triangles(&self) -> Vec<[[f64; 2]; 3]> {
        let mut out = Vec::new();
        for polygon in &self.0.0 {
            for t in polygon.earcut_triangles() {
                let [a, b, c] = t.to_array().map(|c| [c.x, c.y]);
                let cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
                if cross.abs() <= 0.0 {
                    continue;
                }
                out.push(if cross > 0.0 { [a, b, c] } else { [a, c, b] });
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn touching_squares_do_not_overlap() {
        let a = Region::rectangle(1.0, 1.0);
        let right = a.translated(1.0, 0.0);
        let corner = a.translated(1.0, 1.0);
        assert_eq!(a.overlap_area(&right), 0.0);
        assert!(!a.overlaps(&corner));
        assert!(a.overlaps(&a.translated(0.5, 0.5)));
        assert!((a.overlap_area(&a.translated(0.5, 0.5)) - 0.25).abs() < 1e-12);
    }

    #[test]
    fn a_disc_inside_a_hole_does_not_overlap_the_ring() {
        let plate = Region::rectangle(0.04, 0.04);
        let hole = Region::disc(0.0041, 48).translated(0.02, 0.02);
        let ring = plate.difference(&hole);
        let pin = Region::disc(0.004, 48).translated(0.02, 0.02);
        assert!(!ring.overlaps(&pin));
        let shoulder = Region::disc(0.008, 48).translated(0.02, 0.02);
        assert!(ring.overlaps(&shoulder));
        // Areas from 2D Booleans agree to about 1e-9 relative (a snapped grid).
        assert!((ring.area() - (0.04 * 0.04 - hole.area())).abs() < 1e-11);
    }

    #[test]
    fn triangles_cover_a_holed_region() {
        let ring = Region::rectangle(2.0, 2.0)
            .difference(&Region::rectangle(1.0, 1.0).translated(0.5, 0.5));
        let area: f64 = ring
            .triangles()
            .iter()
            .map(|[a, b, c]| ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2.0)
            .sum();
        assert!((area - 3.0).abs() < 1e-12);
    }
}
