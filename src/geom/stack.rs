//! Solids as stacks of vertical prisms: a region × a z-interval, slab by slab.
//!
//! Union, difference and intersection are exact slab by slab (2D Booleans on
//! each interval between the two stacks' breakpoints); footprints, top and
//! bottom faces, and top-down sweeps follow directly.

use super::region::{AREA_TOLERANCE, Rect, Region};
use crate::base::BoolOp;

/// Heights closer than this (m, i.e. 1 nm) are the same height: faces at
/// 0.002 + 0.008 and at 0.01 touch.
pub const Z_TOLERANCE: f64 = 1e-9;

/// One vertical prism of a stack.
#[derive(Clone, Debug)]
pub struct Slab {
    pub z0: f64,
    pub z1: f64,
    pub region: Region,
}

/// A solid: slabs sorted by height, disjoint, each of positive thickness and area.
#[derive(Clone, Debug, Default)]
pub struct Stack {
    pub slabs: Vec<Slab>,
}

/// An axis-aligned box `[min, max]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    pub min: [f64; 3],
    pub max: [f64; 3],
}

impl Aabb {
    /// The smallest box holding both.
    pub fn union(&self, other: &Aabb) -> Aabb {
        Aabb {
            min: [0, 1, 2].map(|i| self.min[i].min(other.min[i])),
            max: [0, 1, 2].map(|i| self.max[i].max(other.max[i])),
        }
    }

    pub fn footprint(&self) -> Rect {
        Rect {
            min: [self.min[0], self.min[1]],
            max: [self.max[0], self.max[1]],
        }
    }
}

impl Stack {
    /// The prism `region × [z0, z1]`.
    pub fn prism(region: Region, z0: f64, z1: f64) -> Stack {
        if z1 - z0 <= Z_TOLERANCE || region.is_empty() {
            return Stack::default();
        }
        Stack {
            slabs: vec![Slab { z0, z1, region }],
        }
    }

    pub fn is_empty(&self) -> bool {
        self.slabs.is_empty()
    }

    /// The corners of every slab's region.
    pub fn vertex_count(&self) -> usize {
        self.slabs.iter().map(|s| s.region.vertex_count()).sum()
    }

    /// The slab containing height `z` strictly inside, if any.
    fn slab_at(&self, z: f64) -> Option<usize> {
        let i = self.slabs.partition_point(|s| s.z1 <= z);
        self.slabs.get(i).filter(|s| s.z0 < z).map(|_| i)
    }

    /// The regularized Boolean operation, slab by slab.
    pub fn boolean(&self, other: &Stack, op: BoolOp) -> Stack {
        let mut breaks: Vec<f64> = self
            .slabs
            .iter()
            .chain(&other.slabs)
            .flat_map(|s| [s.z0, s.z1])
            .collect();
        breaks.sort_by(f64::total_cmp);
        breaks.dedup_by(|b, a| *b - *a <= Z_TOLERANCE);
        let mut slabs: Vec<Slab> = Vec::new();
        let mut previous: Option<(Option<usize>, Option<usize>)> = None;
        for pair in breaks.windows(2) {
            let (z0, z1) = (pair[0], pair[1]);
            let mid = 0.5 * (z0 + z1);
            let sources = (self.slab_at(mid), other.slab_at(mid));
            // The same two source slabs give the same region: extend the last slab.
            if previous == Some(sources)
                && let Some(last) = slabs.last_mut()
                && (last.z1 - z0).abs() <= Z_TOLERANCE
            {
                last.z1 = z1;
                continue;
            }
            previous = Some(sources);
            let a = sources.0.map(|i| &self.slabs[i].region);
            let b = sources.1.map(|i| &other.slabs[i].region);
            let region = match (op, a, b) {
                (BoolOp::Union, Some(a), Some(b)) => a.union(b),
                (BoolOp::Union, Some(r), None) | (BoolOp::Union, None, Some(r)) => r.clone(),
                (BoolOp::Difference, Some(a), Some(b)) => a.difference(b),
                (BoolOp::Difference, Some(a), None) => a.clone(),
                (BoolOp::Intersection, Some(a), Some(b)) => a.intersection(b),
                _ => continue,
            };
            if region.is_empty() {
                previous = None;
                continue;
            }
            slabs.push(Slab { z0, z1, region });
        }
        Stack { slabs }
    }

    pub fn translated(&self, offset: [f64; 3]) -> Stack {
        Stack {
            slabs: self
                .slabs
                .iter()
                .map(|s| Slab {
                    z0: s.z0 + offset[2],
                    z1: s.z1 + offset[2],
                    region: s.region.translated(offset[0], offset[1]),
                })
                .collect(),
        }
    }

    /// Turned by `angle` (radians) about the z axis.
    pub fn rotated_z(&self, angle: f64) -> Stack {
        self.map_regions(|r| r.rotated(angle))
    }

    /// Turned by 180° about the x axis: (x, y, z) → (x, −y, −z).
    pub fn flipped_about_x(&self) -> Stack {
        self.flipped(Region::mirrored_y)
    }

    /// Turned by 180° about the y axis: (x, y, z) → (−x, y, −z).
    pub fn flipped_about_y(&self) -> Stack {
        self.flipped(Region::mirrored_x)
    }

    fn flipped(&self, mirror: impl Fn(&Region) -> Region) -> Stack {
        Stack {
            slabs: self
                .slabs
                .iter()
                .rev()
                .map(|s| Slab {
                    z0: -s.z1,
                    z1: -s.z0,
                    region: mirror(&s.region),
                })
                .collect(),
        }
    }

    fn map_regions(&self, f: impl Fn(&Region) -> Region) -> Stack {
        Stack {
            slabs: self
                .slabs
                .iter()
                .map(|s| Slab {
                    z0: s.z0,
                    z1: s.z1,
                    region: f(&s.region),
                })
                .collect(),
        }
    }

    /// The XY projection: the union of every slab's region.
    pub fn footprint(&self) -> Region {
        self.slabs
            .iter()
            .fold(Region::empty(), |acc, s| acc.union(&s.region))
    }

    pub fn volume(&self) -> f64 {
        self.slabs
            .iter()
            .map(|s| s.region.area() * (s.z1 - s.z0))
            .sum()
    }

    pub fn bounds(&self) -> Option<Aabb> {
        let mut out: Option<Aabb> = None;
        for s in &self.slabs {
            let Some(r) = s.region.bounds() else { continue };
            let b = Aabb {
                min: [r.min[0], r.min[1], s.z0],
                max: [r.max[0], r.max[1], s.z1],
            };
            out = Some(out.map_or(b, |o| o.union(&b)));
        }
        out
    }

    /// The triangles of its surface, each wound counter-clockwise seen from
    /// outside: every slab's top and bottom, and its walls.
    pub fn surface(&self) -> Vec<[[f64; 3]; 3]> {
        let mut out = Vec::new();
        for slab in &self.slabs {
            let (z0, z1) = (slab.z0, slab.z1);
            for [a, b, c] in slab.region.triangles() {
                out.push([[a[0], a[1], z1], [b[0], b[1], z1], [c[0], c[1], z1]]);
                out.push([[a[0], a[1], z0], [c[0], c[1], z0], [b[0], b[1], z0]]);
            }
            for outline in slab.region.polygons() {
                for ring in std::iter::once(&outline.exterior).chain(&outline.holes) {
                    for w in ring.windows(2) {
                        let (a, b) = (w[0], w[1]);
                        let q = [
                            [a[0], a[1], z0],
                            [b[0], b[1], z0],
                            [b[0], b[1], z1],
                            [a[0], a[1], z1],
                        ];
                        out.push([q[0], q[1], q[2]]);
                        out.push([q[0], q[2], q[3]]);
                    }
                }
            }
        }
        out
    }

    /// Faces looking down: at each slab's bottom, the part of its region not
    /// resting on the slab directly below it.
    pub fn bottom_faces(&self) -> Vec<(f64, Region)> {
        self.faces(true)
    }

    /// Faces looking up: at each slab's top, the part of its region not
    /// covered by the slab directly above it.
    pub fn top_faces(&self) -> Vec<(f64, Region)> {
        self.faces(false)
    }

    fn faces(&self, bottom: bool) -> Vec<(f64, Region)> {
        let n = self.slabs.len();
        (0..n)
            .filter_map(|i| {
                let s = &self.slabs[i];
                let (z, neighbour) = if bottom {
                    (
                        s.z0,
                        i.checked_sub(1)
                            .map(|j| &self.slabs[j])
                            .filter(|b| (b.z1 - s.z0).abs() <= Z_TOLERANCE),
                    )
                } else {
                    (
                        s.z1,
                        self.slabs
                            .get(i + 1)
                            .filter(|a| (a.z0 - s.z1).abs() <= Z_TOLERANCE),
                    )
                };
                let face = match neighbour {
                    Some(nb) => s.region.difference(&nb.region),
                    None => s.region.clone(),
                };
                (face.area() > AREA_TOLERANCE).then_some((z, face))
            })
            .collect()
    }
}
