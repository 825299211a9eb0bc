//! Mesh parts (`mesh("housing.stl")`): the triangles of an STL file checked
//! to bound a solid, then made the exactest form that holds them.
//!
//! - The checks: every edge borders exactly two triangles (closed), which
//!   wind opposite ways along it (consistently oriented), outward (a positive
//!   volume); no triangle without area. Corners are shared by their exact
//!   coordinates, as CAD exporters write them.
//! - A mesh whose faces are all horizontal or vertical (an upright bracket, a
//!   housing whose round walls are facets standing up) is sliced at its
//!   corners' heights into a stack of prisms: exact, and the same stack as
//!   the primitives it was made of.
//! - Any other is a [`Body`]: one convex polyhedron if the mesh is convex
//!   (a shaft lying down), else parry's convex decomposition (V-HACD), whose
//!   hulls may cover a concave corner more than the mesh does. Its footprint
//!   and volume come from the triangles, exactly, in both cases.

use super::body::Body;
use super::region::Region;
use super::stack::{Slab, Stack, Z_TOLERANCE};
use crate::sema::model::MeshSolid;
use parry3d_f64::math::Point;
use parry3d_f64::shape::SharedShape;
use std::collections::HashMap;

/// Why a mesh bounds no solid.
#[derive(Clone, Debug, PartialEq)]
pub enum MeshProblem {
    /// Edges that border one triangle, or more than two: `edges` of them,
    /// the first from `a` to `b` (m), bordering `faces`.
    NotClosed {
        edges: usize,
        a: [f64; 3],
        b: [f64; 3],
        faces: usize,
    },
    /// Two triangles that run along an edge the same way (`a` to `b`), or a
    /// mesh wound inward (a negative `volume`).
    Misoriented {
        edges: usize,
        a: [f64; 3],
        b: [f64; 3],
        volume: f64,
    },
    /// A triangle (the `index`-th of the file, from 1) without area.
    Degenerate {
        index: usize,
        corners: [[f64; 3]; 3],
        count: usize,
    },
    /// A mesh that must be decomposed (concave, with slanted faces) and has
    /// more than [`MAX_DECOMPOSED`] triangles.
    TooLargeToDecompose { triangles: usize },
}

/// The most triangles of a mesh given to the convex decomposition: its time
/// grows faster than the count (here 0.5 s for 384 triangles, 2.1 s for
/// 4 096, 12.6 s for 16 384). Prismatic and convex meshes have no such limit.
pub const MAX_DECOMPOSED: usize = 4096;

/// Decompositions already made, by the mesh's exact corners and triangles:
/// a program checked again (the language server, at every change) does not
/// decompose its meshes again.
static DECOMPOSED: std::sync::LazyLock<std::sync::Mutex<HashMap<u64, Vec<super::body::Piece>>>> =
    std::sync::LazyLock::new(Default::default);

/// How many decompositions are kept.
const KEPT: usize = 64;

/// A mesh read as triangles with shared corners.
pub struct Welded {
    pub points: Vec<[f64; 3]>,
    pub triangles: Vec<[u32; 3]>,
}

impl Welded {
    fn corners(&self, t: &[u32; 3]) -> [[f64; 3]; 3] {
        t.map(|i| self.points[i as usize])
    }

    /// The triangles with their corners.
    pub fn surface(&self) -> Vec<[[f64; 3]; 3]> {
        self.triangles.iter().map(|t| self.corners(t)).collect()
    }

    /// The volume it bounds (negative if wound inward).
    pub fn volume(&self) -> f64 {
        self.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = self.corners(t);
                dot(a, cross(b, c)) / 6.0
            })
            .sum()
    }
}

/// The mesh's corners shared by their exact coordinates, scaled to metres;
/// then every check. Triangles whose corners coincide are reported as
/// having no area, before the edges are looked at.
pub fn weld(solid: &MeshSolid) -> Result<Welded, MeshProblem> {
    let mut index: HashMap<[u32; 3], u32> = HashMap::new();
    let mut points = Vec::new();
    let mut triangles = Vec::with_capacity(solid.mesh.triangles.len());
    for t in &solid.mesh.triangles {
        let ids = t.map(|i| {
            // −0 and 0 are one coordinate.
            let p = solid.mesh.positions[i as usize].map(|c| c + 0.0);
            *index.entry(p.map(f32::to_bits)).or_insert_with(|| {
                points.push(p.map(|c| c as f64 * solid.scale));
                (points.len() - 1) as u32
            })
        });
        triangles.push(ids);
    }
    let welded = Welded { points, triangles };
    check(&welded)?;
    Ok(welded)
}

fn check(mesh: &Welded) -> Result<(), MeshProblem> {
    let size = bounds_size(&mesh.points);
    let degenerate: Vec<usize> = (mesh.triangles.iter().enumerate())
        .filter(|(_, t)| {
            let [a, b, c] = mesh.corners(t);
            norm(cross(sub(b, a), sub(c, a))) <= 1e-12 * size * size
        })
        .map(|(i, _)| i)
        .collect();
    if let Some(&first) = degenerate.first() {
        return Err(MeshProblem::Degenerate {
            index: first + 1,
            corners: mesh.corners(&mesh.triangles[first]),
            count: degenerate.len(),
        });
    }
    let mut directed: HashMap<(u32, u32), usize> = HashMap::new();
    for t in &mesh.triangles {
        for k in 0..3 {
            *directed.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
        }
    }
    // In edge order of the file, for a stable first report.
    let mut open: Vec<(u32, u32, usize)> = Vec::new();
    let mut twice: Vec<(u32, u32)> = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for t in &mesh.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            if !seen.insert((a.min(b), a.max(b))) {
                continue;
            }
            let forward = directed[&(a, b)];
            let backward = directed.get(&(b, a)).copied().unwrap_or(0);
            if forward + backward != 2 {
                open.push((a, b, forward + backward));
            } else if forward != 1 {
                twice.push((a, b));
            }
        }
    }
    let point = |i: u32| mesh.points[i as usize];
    if let Some(&(a, b, faces)) = open.first() {
        return Err(MeshProblem::NotClosed {
            edges: open.len(),
            a: point(a),
            b: point(b),
            faces,
        });
    }
    let volume = mesh.volume();
    if let Some(&(a, b)) = twice.first() {
        return Err(MeshProblem::Misoriented {
            edges: twice.len(),
            a: point(a),
            b: point(b),
            volume,
        });
    }
    if volume <= 0.0 {
        return Err(MeshProblem::Misoriented {
            edges: 0,
            a: [0.0; 3],
            b: [0.0; 3],
            volume,
        });
    }
    Ok(())
}

/// The form of a checked mesh: prisms if it has them, else a body.
pub fn form(mesh: &Welded) -> Result<super::Form, MeshProblem> {
    if let Some(stack) = sliced(mesh) {
        return Ok(super::Form::Prisms(stack));
    }
    let surface = mesh.surface();
    let volume = mesh.volume();
    if convex(mesh)
        && let Some(body) = Body::convex(surface.clone(), volume)
    {
        return Ok(super::Form::Body(body));
    }
    if mesh.triangles.len() > MAX_DECOMPOSED {
        return Err(MeshProblem::TooLargeToDecompose {
            triangles: mesh.triangles.len(),
        });
    }
    let key = {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        for p in &mesh.points {
            p.map(f64::to_bits).hash(&mut h);
        }
        mesh.triangles.hash(&mut h);
        h.finish()
    };
    let kept = DECOMPOSED.lock().ok().and_then(|d| d.get(&key).cloned());
    let pieces = kept.unwrap_or_else(|| {
        let pieces = decomposed(mesh);
        if let Ok(mut d) = DECOMPOSED.lock() {
            if d.len() >= KEPT {
                d.clear();
            }
            d.insert(key, pieces.clone());
        }
        pieces
    });
    Ok(super::Form::Body(Body::new(pieces, surface, volume)))
}

/// parry's convex decomposition (V-HACD) of a mesh, as pieces.
fn decomposed(mesh: &Welded) -> Vec<super::body::Piece> {
    let points: Vec<Point<f64>> = mesh.points.iter().map(|&p| p.into()).collect();
    let compound = SharedShape::convex_decomposition(&points, &mesh.triangles);
    match compound.as_compound() {
        Some(c) => c
            .shapes()
            .iter()
            .map(|(at, shape)| super::body::Piece {
                shape: shape.clone(),
                at: *at,
            })
            .collect(),
        None => vec![super::body::Piece {
            shape: compound.clone(),
            at: parry3d_f64::math::Isometry::identity(),
        }],
    }
}

/// The stack of a mesh whose every face is horizontal or vertical: between
/// two consecutive corner heights, the section is the same at every height;
/// its outline is where the vertical faces cross the middle height, each
/// crossing run so that the face's outside is on its right (outer rings
/// counter-clockwise, holes clockwise). `None` for a mesh with a slanted face.
fn sliced(mesh: &Welded) -> Option<Stack> {
    let mut vertical = Vec::new();
    for t in &mesh.triangles {
        let [a, b, c] = mesh.corners(t);
        let n = cross(sub(b, a), sub(c, a));
        let len = norm(n);
        if n[2].abs() <= 1e-12 * len {
            vertical.push(*t);
        } else if n[2].abs() < len * (1.0 - 1e-12) {
            return None;
        }
    }
    let mut heights: Vec<f64> = mesh.points.iter().map(|p| p[2]).collect();
    heights.sort_by(f64::total_cmp);
    heights.dedup_by(|b, a| *b - *a <= Z_TOLERANCE);
    let mut slabs: Vec<Slab> = Vec::new();
    for pair in heights.windows(2) {
        let (z0, z1) = (pair[0], pair[1]);
        let region = section(mesh, &vertical, 0.5 * (z0 + z1))?;
        if region.is_empty() {
            continue;
        }
        slabs.push(Slab { z0, z1, region });
    }
    Some(Stack { slabs })
}

/// The section at height `z` of the solid whose vertical faces are `faces`.
fn section(mesh: &Welded, faces: &[[u32; 3]], z: f64) -> Option<Region> {
    let point = |i: u32| mesh.points[i as usize];
    let key = |a: u32, b: u32| (a.min(b), a.max(b));
    // Each face crossing z: the crossing from one of its edges to the other,
    // run with the outside on the right.
    let mut next: HashMap<(u32, u32), (u32, u32)> = HashMap::new();
    let mut at: HashMap<(u32, u32), [f64; 2]> = HashMap::new();
    for t in faces {
        let crossing: Vec<(u32, u32)> = (0..3)
            .map(|k| (t[k], t[(k + 1) % 3]))
            .filter(|&(a, b)| (point(a)[2] - z) * (point(b)[2] - z) < 0.0)
            .collect();
        let [e0, e1] = crossing[..] else { continue };
        for &(a, b) in &[e0, e1] {
            let (p, q) = (point(a), point(b));
            let s = (z - p[2]) / (q[2] - p[2]);
            at.entry(key(a, b))
                .or_insert([p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])]);
        }
        let [a, b, c] = mesh.corners(t);
        let n = cross(sub(b, a), sub(c, a));
        let (k0, k1) = (key(e0.0, e0.1), key(e1.0, e1.1));
        let (p0, p1) = (at[&k0], at[&k1]);
        // Run along t = (−n.y, n.x): the outward normal on its right.
        let along = (p1[0] - p0[0]) * -n[1] + (p1[1] - p0[1]) * n[0];
        if along >= 0.0 {
            next.insert(k0, k1);
        } else {
            next.insert(k1, k0);
        }
    }
    let mut rings: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut seen = std::collections::HashSet::new();
    let mut starts: Vec<(u32, u32)> = next.keys().copied().collect();
    starts.sort_unstable();
    for start in starts {
        if seen.contains(&start) {
            continue;
        }
        let mut ring = Vec::new();
        let mut e = start;
        loop {
            if !seen.insert(e) {
                break;
            }
            ring.push(at[&e]);
            e = *next.get(&e)?;
        }
        if e != start {
            return None;
        }
        rings.push(simplified(ring));
    }
    // Larger rings first: an outer ring (positive) adds, a hole (negative)
    // takes away, an island in a hole adds back.
    rings.sort_by(|a, b| signed_area(b).abs().total_cmp(&signed_area(a).abs()));
    let mut region = Region::empty();
    for ring in rings.iter().filter(|r| r.len() >= 3) {
        let piece = Region::polygon(ring);
        region = if signed_area(ring) > 0.0 {
            region.union(&piece)
        } else {
            region.difference(&piece)
        };
    }
    Some(region)
}

/// A ring without its corners on a straight line (where a face's diagonal
/// crosses the height).
fn simplified(ring: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    let n = ring.len();
    if n < 4 {
        return ring;
    }
    (0..n)
        .filter(|&i| {
            let (a, b, c) = (ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]);
            let (u, v) = ([b[0] - a[0], b[1] - a[1]], [c[0] - b[0], c[1] - b[1]]);
            let cross = u[0] * v[1] - u[1] * v[0];
            let scale = u[0].hypot(u[1]) * v[0].hypot(v[1]);
            cross.abs() > 1e-12 * scale || u[0] * v[0] + u[1] * v[1] < 0.0
        })
        .map(|i| ring[i])
        .collect()
}

fn signed_area(ring: &[[f64; 2]]) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|i| {
            let (a, b) = (ring[i], ring[(i + 1) % n]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum::<f64>()
        / 2.0
}

/// Whether every corner lies on the inner side of every face's plane.
fn convex(mesh: &Welded) -> bool {
    let size = bounds_size(&mesh.points);
    mesh.triangles.iter().all(|t| {
        let [a, b, c] = mesh.corners(t);
        let n = cross(sub(b, a), sub(c, a));
        let len = norm(n);
        mesh.points
            .iter()
            .all(|&p| dot(sub(p, a), n) <= 1e-9 * size * len)
    })
}

fn bounds_size(points: &[[f64; 3]]) -> f64 {
    (0..3)
        .map(|k| {
            let (lo, hi) = points
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                    (lo.min(p[k]), hi.max(p[k]))
                });
            hi - lo
        })
        .fold(0.0, f64::max)
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}
