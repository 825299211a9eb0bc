//! Triangle meshes made for the robot's links: boxes, cylinders, spheres and
//! capsules (URDF's primitives, and the bars a robot without geometry is
//! drawn with), placed by a frame and merged. Like the parts' meshes, they
//! have positions and indices only (no normals); every triangle winds
//! counter-clockwise seen from outside.

use crate::kin::Frame;
use nalgebra::{Point3, Rotation3, Translation3, Unit, Vector3};

/// Segments around a cylinder, a sphere or a capsule.
pub const SEGMENTS: usize = 20;
/// Rings from a pole to the equator of a sphere or a capsule's end.
const RINGS: usize = 5;

/// A triangle mesh, in metres.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub positions: Vec<[f32; 3]>,
    pub triangles: Vec<[u32; 3]>,
}

impl Mesh {
    pub fn is_empty(&self) -> bool {
        self.triangles.is_empty()
    }

    /// `other` placed by `frame`, added to this mesh.
    pub fn add(&mut self, other: &Mesh, frame: &Frame) {
        let base = self.positions.len() as u32;
        self.positions.extend(other.positions.iter().map(|p| {
            let q = frame * Point3::new(p[0] as f64, p[1] as f64, p[2] as f64);
            [q.x as f32, q.y as f32, q.z as f32]
        }));
        self.triangles
            .extend(other.triangles.iter().map(|t| t.map(|i| i + base)));
    }

    /// Scaled along x, y and z (a URDF mesh's `scale`); a mirroring scale
    /// (an odd number of negative factors) keeps the triangles wound outward.
    pub fn scale(&mut self, scale: [f64; 3]) {
        for p in &mut self.positions {
            for (c, s) in p.iter_mut().zip(scale) {
                *c = (*c as f64 * s) as f32;
            }
        }
        if scale.iter().product::<f64>() < 0.0 {
            for t in &mut self.triangles {
                t.swap(1, 2);
            }
        }
    }

    /// Positions and indices as the flat arrays of a glTF primitive.
    pub fn flat(&self) -> (Vec<f32>, Vec<u32>) {
        (
            self.positions.iter().flatten().copied().collect(),
            self.triangles.iter().flatten().copied().collect(),
        )
    }

    /// A box of `size`, centred on the origin (URDF's `box`).
    pub fn cuboid(size: [f64; 3]) -> Mesh {
        let positions = (0..8)
            .map(|i| {
                let corner = |bit: usize, s: f64| if i & bit == 0 { -s / 2.0 } else { s / 2.0 };
                [
                    corner(1, size[0]) as f32,
                    corner(2, size[1]) as f32,
                    corner(4, size[2]) as f32,
                ]
            })
            .collect();
        // Corner i is at x = bit 0, y = bit 1, z = bit 2; each face's quad
        // counter-clockwise seen from outside: −z, +z, −y, +y, −x, +x.
        let quads = [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ];
        let triangles = quads
            .iter()
            .flat_map(|[a, b, c, d]| [[*a, *b, *c], [*a, *c, *d]])
            .collect();
        Mesh {
            positions,
            triangles,
        }
    }

    /// A cylinder along z, centred on the origin (URDF's `cylinder`).
    pub fn cylinder(radius: f64, length: f64) -> Mesh {
        let h = length / 2.0;
        lathe(&[(0.0, -h), (radius, -h), (radius, h), (0.0, h)])
    }

    /// A sphere centred on the origin.
    pub fn sphere(radius: f64) -> Mesh {
        Mesh::capsule(radius, 0.0)
    }

    /// A capsule along z, `length` between the centres of its end caps,
    /// centred on the origin (URDF 1.2's `capsule`).
    pub fn capsule(radius: f64, length: f64) -> Mesh {
        let h = length / 2.0;
        let mut profile = Vec::with_capacity(2 * RINGS + 2);
        for k in 0..=RINGS {
            let a = std::f64::consts::FRAC_PI_2 * k as f64 / RINGS as f64;
            profile.push((radius * a.sin(), -h - radius * a.cos()));
        }
        for k in (0..=RINGS).rev() {
            let a = std::f64::consts::FRAC_PI_2 * k as f64 / RINGS as f64;
            profile.push((radius * a.sin(), h + radius * a.cos()));
        }
        if length <= 0.0 {
            // A sphere: the two equators are one ring.
            profile.remove(RINGS + 1);
        }
        lathe(&profile)
    }

    /// A capsule of `radius` from `from` to `to` (a link drawn as a bar),
    /// or a sphere where the two points meet.
    pub fn bar(from: Vector3<f64>, to: Vector3<f64>, radius: f64) -> Mesh {
        let d = to - from;
        let mut out = Mesh::default();
        out.add(
            &Mesh::capsule(radius, d.norm()),
            &Frame::from_parts(Translation3::from((from + to) / 2.0), along(d)),
        );
        out
    }

    /// A cylinder of `radius` from `from` to `to` (flat ends).
    pub fn rod(from: Vector3<f64>, to: Vector3<f64>, radius: f64) -> Mesh {
        let d = to - from;
        let mut out = Mesh::default();
        out.add(
            &Mesh::cylinder(radius, d.norm()),
            &Frame::from_parts(Translation3::from((from + to) / 2.0), along(d)),
        );
        out
    }
}

/// A rotation taking z to the direction of `d` (the identity for a zero `d`).
pub fn along(d: Vector3<f64>) -> Rotation3<f64> {
    let Some(d) = Unit::try_new(d, 1e-12) else {
        return Rotation3::identity();
    };
    Rotation3::rotation_between(&Vector3::z(), &d).unwrap_or_else(|| {
        // Straight down: a half turn about x.
        Rotation3::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
    })
}

/// The surface of revolution about z of a profile of `(radius, z)` points
/// taken from the bottom up; a point of radius 0 is a pole (one vertex).
fn lathe(profile: &[(f64, f64)]) -> Mesh {
    let mut mesh = Mesh::default();
    // The first vertex of each ring and whether it is a pole.
    let mut rings: Vec<(u32, bool)> = Vec::with_capacity(profile.len());
    for &(r, z) in profile {
        rings.push((mesh.positions.len() as u32, r == 0.0));
        if r == 0.0 {
            mesh.positions.push([0.0, 0.0, z as f32]);
            continue;
        }
        for j in 0..SEGMENTS {
            let phi = std::f64::consts::TAU * j as f64 / SEGMENTS as f64;
            let (s, c) = phi.sin_cos();
            mesh.positions
                .push([(r * c) as f32, (r * s) as f32, z as f32]);
        }
    }
    let at = |(first, pole): (u32, bool), j: usize| {
        if pole {
            first
        } else {
            first + (j % SEGMENTS) as u32
        }
    };
    for w in rings.windows(2) {
        let (a, b) = (w[0], w[1]);
        for j in 0..SEGMENTS {
            let (a0, a1, b0, b1) = (at(a, j), at(a, j + 1), at(b, j), at(b, j + 1));
            if !a.1 {
                mesh.triangles.push([a0, a1, b1]);
            }
            if !b.1 {
                mesh.triangles.push([a0, b1, b0]);
            }
        }
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The volume enclosed, by the divergence theorem: positive when every
    /// triangle winds outward.
    fn volume(m: &Mesh) -> f64 {
        m.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| {
                    let p = m.positions[i as usize];
                    Vector3::new(p[0] as f64, p[1] as f64, p[2] as f64)
                });
                a.dot(&b.cross(&c)) / 6.0
            })
            .sum()
    }

    #[test]
    fn primitives_are_closed_outward_and_of_their_volume() {
        // A 1 × 2 × 3 box: 8 corners, 12 triangles, volume 6.
        let b = Mesh::cuboid([1.0, 2.0, 3.0]);
        assert_eq!((b.positions.len(), b.triangles.len()), (8, 12));
        assert!((volume(&b) - 6.0).abs() < 1e-6);
        // A 20-gon prism of radius 1 and length 2: 2 · 20 sides + 2 · 20 cap triangles,
        // volume 2 · (20/2) sin(2π/20) = 6.180.
        let c = Mesh::cylinder(1.0, 2.0);
        assert_eq!(c.triangles.len(), 80);
        let prism = 2.0 * 10.0 * (std::f64::consts::TAU / 20.0).sin();
        assert!((volume(&c) - prism).abs() < 1e-5, "{}", volume(&c));
        // A sphere and a capsule: inside their true volume, within 6 %.
        let s = volume(&Mesh::sphere(1.0));
        let ball = 4.0 / 3.0 * std::f64::consts::PI;
        assert!(s < ball && s > 0.94 * ball, "{s}");
        let k = volume(&Mesh::capsule(1.0, 2.0));
        let capsule = ball + std::f64::consts::PI * 2.0;
        assert!(k < capsule && k > 0.94 * capsule, "{k}");
    }

    #[test]
    fn scaling_keeps_triangles_outward() {
        // A unit cube scaled by (2, 3, 4): volume 24; mirrored in x: still +24.
        for (scale, v) in [
            ([2.0, 3.0, 4.0], 24.0),
            ([-2.0, 3.0, 4.0], 24.0),
            ([-1.0, -1.0, 1.0], 1.0),
        ] {
            let mut m = Mesh::cuboid([1.0, 1.0, 1.0]);
            m.scale(scale);
            assert!((volume(&m) - v).abs() < 1e-6, "{scale:?}: {}", volume(&m));
        }
    }

    #[test]
    fn a_bar_runs_between_its_points() {
        for to in [
            Vector3::new(0.3, 0.0, 0.0),
            Vector3::new(0.0, 0.0, -0.4),
            Vector3::new(0.1, 0.2, 0.3),
        ] {
            let from = Vector3::new(0.05, -0.02, 0.01);
            let m = Mesh::bar(from, to, 0.01);
            // Every vertex within the radius of the segment.
            for p in &m.positions {
                let p = Vector3::new(p[0] as f64, p[1] as f64, p[2] as f64);
                let d = to - from;
                let t = ((p - from).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
                let gap = (p - (from + d * t)).norm();
                assert!((gap - 0.01).abs() < 1e-6, "{gap}");
            }
            assert!(volume(&m) > 0.0);
        }
    }
}
