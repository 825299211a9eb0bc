//! CSG expressions → [`Solid`] trees in SI units, named solids expanded.

use super::error::SemaError;
use super::model::{Axis, MeshSolid, Solid};
use super::units::{Kind, Units};
use crate::geom::stl::StlError;
use crate::suggest;
use crate::syntax::Span;
use crate::syntax::ast::{
    Csg, CsgKind, MeshRef, Point2, PrimitiveKind, Quantity, SolidDecl, TransformKind,
};
use crate::syntax::printer;
use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The most nodes (primitives, Booleans, placements) a solid may have with its
/// named solids expanded, each use counted: the size of the tree the geometry
/// would build were nothing shared. A board cut by 5 000 placed holes has
/// 15 001 nodes and must pass; doubling a named solid 24 times reaches 2²⁴.
pub const MAX_EXPANDED_NODES: u64 = 100_000;

/// The longest chain of named solids being resolved at once (`S2 = S1`,
/// `S1 = S0`, …), which the resolution recurses through.
pub const MAX_NAME_DEPTH: usize = 32_768;

/// Resolves CSG expressions against the file's named solids.
pub struct Solids<'a> {
    decls: HashMap<&'a str, &'a SolidDecl>,
    /// Parts' names, to say "a part, not a solid" instead of "undefined".
    part_names: Vec<&'a str>,
    state: HashMap<&'a str, State>,
    used: HashSet<&'a str>,
    /// Off while checking unused declarations: their references do not make
    /// a solid used.
    marking: bool,
    units: &'a Units,
    /// Where the files the solids name are found.
    dir: Option<&'a Path>,
    /// The meshes read, by path and scale.
    meshes: HashMap<(PathBuf, u64), Arc<MeshSolid>>,
}

/// What to do about an STL file that cannot be read.
fn mesh_help(e: &StlError) -> String {
    match e {
        StlError::Read(_) => {
            "check the path: it is relative to the `.asm` file that names it".into()
        }
        StlError::TooLarge(_) | StlError::TooManyTriangles(_) => {
            "simplify the mesh in the CAD tool (a coarser tessellation) before exporting it".into()
        }
        _ => "export the part again as STL (binary or ASCII) from the CAD tool".into(),
    }
}

#[derive(Clone)]
enum State {
    InProgress,
    Done(Option<Resolved>),
}

/// A resolved expression: its tree, shared, and its expanded size.
#[derive(Clone)]
struct Resolved {
    solid: Arc<Solid>,
    /// Nodes with named solids expanded, at most [`MAX_EXPANDED_NODES`].
    nodes: u64,
}

impl Resolved {
    fn new(solid: Solid, nodes: u64) -> Resolved {
        Resolved {
            solid: Arc::new(solid),
            nodes,
        }
    }
}

impl<'a> Solids<'a> {
    pub fn new(
        decls: HashMap<&'a str, &'a SolidDecl>,
        part_names: Vec<&'a str>,
        units: &'a Units,
        dir: Option<&'a Path>,
    ) -> Solids<'a> {
        Solids {
            dir,
            meshes: HashMap::new(),
            decls,
            part_names,
            state: HashMap::new(),
            used: HashSet::new(),
            marking: true,
            units,
        }
    }

    /// Whether some expression refers to the named solid.
    pub fn is_used(&self, name: &str) -> bool {
        self.used.contains(name)
    }

    /// Check a `solid` declaration, used or not.
    pub fn check_decl(&mut self, decl: &'a SolidDecl, errors: &mut Vec<SemaError>) {
        let name = decl.name.name.as_str();
        if self.state.contains_key(name) {
            return;
        }
        self.state.insert(name, State::InProgress);
        self.marking = false;
        let solid = self.resolve_in(&decl.body, &mut vec![name], errors);
        self.marking = true;
        self.state.insert(name, State::Done(solid));
    }

    /// Resolve an expression; `None` when it has errors (already reported).
    pub fn resolve(&mut self, csg: &'a Csg, errors: &mut Vec<SemaError>) -> Option<Solid> {
        let resolved = self.resolve_in(csg, &mut Vec::new(), errors)?;
        // The root alone is copied; its operands stay shared.
        Some(Arc::unwrap_or_clone(resolved.solid))
    }

    fn resolve_in(
        &mut self,
        csg: &'a Csg,
        stack: &mut Vec<&'a str>,
        errors: &mut Vec<SemaError>,
    ) -> Option<Resolved> {
        match &csg.kind {
            CsgKind::Primitive(p) => self
                .primitive(&p.kind, errors)
                .map(|solid| Resolved::new(solid, 1)),
            CsgKind::Ref(name) => self.reference(&name.name, name.span, stack, errors),
            CsgKind::Mesh(m) => self
                .mesh(m, csg.span, errors)
                .map(|mesh| Resolved::new(Solid::Mesh(mesh), 1)),
            // Elaboration has made every pattern the union of its copies.
            CsgKind::Pattern(_) => None,
            CsgKind::Boolean { op, lhs, rhs } => {
                let lhs = self.resolve_in(lhs, stack, errors);
                let rhs = self.resolve_in(rhs, stack, errors);
                let (lhs, rhs) = (lhs?, rhs?);
                let nodes = self.bounded(1 + lhs.nodes + rhs.nodes, csg.span, errors)?;
                let solid = Solid::Boolean {
                    op: *op,
                    lhs: lhs.solid,
                    rhs: rhs.solid,
                };
                Some(Resolved::new(solid, nodes))
            }
            CsgKind::Transformed { solid, transform } => {
                let inner = self.resolve_in(solid, stack, errors);
                let transformed = match &transform.kind {
                    TransformKind::Translate(p) => {
                        // An inner solid with errors stops here, before the offset's
                        // units are checked (as the angle's are, below, for a turn).
                        let inner = inner?;
                        let offset = p
                            .coords
                            .each_ref()
                            .map(|q| self.units.si(q, Kind::LENGTH, errors));
                        let nodes = self.bounded(1 + inner.nodes, csg.span, errors)?;
                        let solid = Solid::Translate {
                            solid: inner.solid,
                            offset,
                        };
                        Resolved::new(solid, nodes)
                    }
                    TransformKind::Rotate { axis, angle } => {
                        let angle = self.units.si(angle, Kind::ANGLE, errors);
                        let inner = inner?;
                        let nodes = self.bounded(1 + inner.nodes, csg.span, errors)?;
                        let solid = Solid::Rotate {
                            angle,
                            solid: inner.solid,
                            axis: Axis {
                                dim: axis.dim,
                                negative: axis.negative,
                            },
                        };
                        Resolved::new(solid, nodes)
                    }
                };
                Some(transformed)
            }
        }
    }

    /// `nodes` if within [`MAX_EXPANDED_NODES`]; else E0167 on the expression
    /// that first goes beyond it (inner ones were within: one error).
    fn bounded(&self, nodes: u64, span: Span, errors: &mut Vec<SemaError>) -> Option<u64> {
        if nodes <= MAX_EXPANDED_NODES {
            return Some(nodes);
        }
        errors.push(SemaError::SolidTooLarge {
            nodes,
            limit: MAX_EXPANDED_NODES,
            span,
        });
        None
    }

    fn reference(
        &mut self,
        name: &'a str,
        span: Span,
        stack: &mut Vec<&'a str>,
        errors: &mut Vec<SemaError>,
    ) -> Option<Resolved> {
        let Some(decl) = self.decls.get(name).copied() else {
            if self.part_names.contains(&name) {
                errors.push(SemaError::WrongKind {
                    name: name.to_string(),
                    found: "part",
                    expected: "solid",
                    span,
                    help: format!(
                        "a part is placed once; to reuse its shape, declare it as `solid {name}Shape = …` and use that in both"
                    ),
                });
            } else {
                let help = match suggest::closest(name, self.decls.keys().copied()) {
                    Some(s) => format!("did you mean `{s}`?"),
                    None => "declare it first: `solid Name = box(…)`".to_string(),
                };
                errors.push(SemaError::Undefined {
                    kind: "solid",
                    name: name.to_string(),
                    span,
                    help,
                });
            }
            return None;
        };
        if self.marking {
            self.used.insert(&decl.name.name);
        }
        if let Some(at) = stack.iter().position(|s| *s == name) {
            let mut cycle: Vec<&str> = stack[at..].to_vec();
            cycle.push(name);
            errors.push(SemaError::RecursiveSolid {
                name: name.to_string(),
                cycle: cycle.join(" → "),
                span,
            });
            return None;
        }
        match self.state.get(name) {
            Some(State::Done(solid)) => return solid.clone(),
            Some(State::InProgress) => return None,
            None => {}
        }
        if stack.len() >= MAX_NAME_DEPTH {
            errors.push(SemaError::SolidChainTooLong {
                name: stack[0].to_string(),
                limit: MAX_NAME_DEPTH,
                span,
            });
            return None;
        }
        self.state.insert(&decl.name.name, State::InProgress);
        stack.push(name);
        let solid = self.resolve_in(&decl.body, stack, errors);
        stack.pop();
        self.state
            .insert(&decl.name.name, State::Done(solid.clone()));
        solid
    }

    fn primitive(&self, kind: &PrimitiveKind, errors: &mut Vec<SemaError>) -> Option<Solid> {
        let before = errors.len();
        let solid = match kind {
            PrimitiveKind::Box { size } => {
                let names = ["the size along x", "the size along y", "the size along z"];
                let mut si = [0.0; 3];
                for i in 0..3 {
                    si[i] = self.positive(&size[i], names[i], errors);
                }
                Solid::Box { size: si }
            }
            PrimitiveKind::Cylinder { radius, height } => Solid::Cylinder {
                radius: self.positive(radius, "the radius", errors),
                height: self.positive(height, "the height", errors),
            },
            PrimitiveKind::Prism { polygon, height } => {
                let points: Vec<[f64; 2]> = polygon
                    .points
                    .iter()
                    .map(|p| {
                        p.coords
                            .each_ref()
                            .map(|q| self.units.si(q, Kind::LENGTH, errors))
                    })
                    .collect();
                let height = self.positive(height, "the height", errors);
                let polygon = check_polygon(points, &polygon.points, polygon.span, errors)?;
                Solid::Prism { polygon, height }
            }
        };
        (errors.len() == before).then_some(solid)
    }

    /// The mesh of `mesh("FILE" [, UNIT])`, read once however many parts use
    /// the file in the same unit.
    fn mesh(
        &mut self,
        m: &MeshRef,
        span: Span,
        errors: &mut Vec<SemaError>,
    ) -> Option<Arc<MeshSolid>> {
        let unit = m.unit.map(|(u, _)| u);
        let at = m.unit.map_or(m.file.span, |(_, s)| s);
        let before = errors.len();
        let scale = self
            .units
            .si(&Quantity::literal(1.0, unit, at), Kind::LENGTH, errors);
        if errors.len() > before {
            return None;
        }
        let path = match self.dir {
            Some(dir) => dir.join(&m.file.value),
            None => PathBuf::from(&m.file.value),
        };
        let key = (path.clone(), scale.to_bits());
        if let Some(done) = self.meshes.get(&key) {
            return Some(done.clone());
        }
        match crate::geom::stl::read(&path) {
            Ok(mesh) => {
                let solid = Arc::new(MeshSolid {
                    file: m.file.value.clone(),
                    mesh,
                    scale,
                    span,
                });
                self.meshes.insert(key, solid.clone());
                Some(solid)
            }
            Err(e) => {
                errors.push(SemaError::BadMesh {
                    file: printer::string(&m.file.value),
                    problem: e.to_string(),
                    span: m.file.span,
                    help: mesh_help(&e),
                });
                None
            }
        }
    }

    /// A length that must be positive, in metres.
    fn positive(&self, q: &Quantity, what: &str, errors: &mut Vec<SemaError>) -> f64 {
        let before = errors.len();
        let v = self.units.si(q, Kind::LENGTH, errors);
        // A kilometre bounds every workcell; beyond it floats lose the
        // millimetre and the 2D Booleans lose their meaning.
        if errors.len() == before && v > 1e3 {
            errors.push(SemaError::OutOfRange {
                what: what.to_string(),
                bound: "at most 1 km",
                value: printer::quantity(q),
                span: q.span,
                help: "sizes are those of parts in a workcell; check the number and its unit"
                    .into(),
            });
        }
        if errors.len() == before && v <= 0.0 {
            errors.push(SemaError::OutOfRange {
                what: what.to_string(),
                bound: "positive",
                value: printer::quantity(q),
                span: q.span,
                help: "sizes, radii and heights are greater than zero; to move a solid, use `@ translate(…)`".into(),
            });
        }
        v
    }
}

/// A simple polygon with positive area, returned counter-clockwise.
fn check_polygon(
    mut points: Vec<[f64; 2]>,
    written: &[Point2],
    span: Span,
    errors: &mut Vec<SemaError>,
) -> Option<Vec<[f64; 2]>> {
    let help = "a prism's polygon lists at least three corners in order around its boundary, e.g. `[(0, 0), (40, 0), (0, 30)]`";
    if points.len() < 3 {
        errors.push(SemaError::BadPolygon {
            problem: format!(
                "has {} corner{}",
                points.len(),
                if points.len() == 1 { "" } else { "s" }
            ),
            span,
            help: help.into(),
        });
        return None;
    }
    let n = points.len();
    if let Some(j) = repeated_corner(&points) {
        errors.push(SemaError::BadPolygon {
            problem: "repeats a corner".into(),
            span: written[j].span,
            help: help.into(),
        });
        return None;
    }
    if let Some(j) = crossing_edge(&points) {
        errors.push(SemaError::BadPolygon {
            problem: "crosses itself".into(),
            span: written[j].span,
            help: help.into(),
        });
        return None;
    }
    let area2: f64 = (0..n)
        .map(|i| {
            let (p, q) = (points[i], points[(i + 1) % n]);
            p[0] * q[1] - q[0] * p[1]
        })
        .sum();
    if area2 == 0.0 {
        errors.push(SemaError::BadPolygon {
            problem: "has no area".into(),
            span,
            help: help.into(),
        });
        return None;
    }
    if area2 < 0.0 {
        points.reverse();
    }
    Some(points)
}

/// The second corner of the first repeated pair `(i, j)`, `i < j`, in the
/// order of `i` then `j`: by sorting, O(n log n).
fn repeated_corner(points: &[[f64; 2]]) -> Option<usize> {
    let mut order: Vec<usize> = (0..points.len()).collect();
    let key = |i: usize| (points[i][0], points[i][1]);
    order.sort_by(|&a, &b| {
        let (ka, kb) = (key(a), key(b));
        ka.0.total_cmp(&kb.0)
            .then(ka.1.total_cmp(&kb.1))
            .then(a.cmp(&b))
    });
    // Equal points are adjacent, by index within a run: the run's first two.
    order
        .chunk_by(|&a, &b| points[a] == points[b])
        .filter(|run| run.len() > 1)
        .map(|run| (run[0], run[1]))
        .min()
        .map(|(_, j)| j)
}

/// One edge of a polygon, by the index of its first corner.
#[derive(Clone)]
struct Edge {
    index: usize,
    line: geo::Line<f64>,
}

impl geo::algorithm::sweep::Cross for Edge {
    type Scalar = f64;

    fn line(&self) -> geo::Line<f64> {
        self.line
    }
}

/// The later of two edges that are not neighbours and share a point (touching
/// counts), if any: a sweep over the edges (`geo`'s Bentley–Ottmann variant),
/// O((n + m) log n) where m is the number of edge pairs overlapping along x.
fn crossing_edge(points: &[[f64; 2]]) -> Option<usize> {
    let n = points.len();
    let edges = (0..n).map(|i| {
        let (a, b) = (points[i], points[(i + 1) % n]);
        Edge {
            index: i,
            line: geo::Line::new(
                geo::Coord { x: a[0], y: a[1] },
                geo::Coord { x: b[0], y: b[1] },
            ),
        }
    });
    geo::algorithm::sweep::Intersections::from_iter(edges)
        .map(|(e, f, _)| (e.index.min(f.index), e.index.max(f.index)))
        // Adjacent edges share a corner; that is not a crossing.
        .find(|&(i, j)| j != i + 1 && !(i == 0 && j == n - 1))
        .map(|(_, j)| j)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Vec<[f64; 2]> {
        vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]
    }

    #[test]
    fn a_bow_tie_crosses_at_its_third_edge() {
        // Edges 0 (0,0)-(2,2) and 2 (2,0)-(0,2) cross; edges 1 and 3 are vertical.
        let bow = vec![[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]];
        assert_eq!(crossing_edge(&bow), Some(2));
        assert_eq!(crossing_edge(&square()), None);
    }

    #[test]
    fn a_corner_on_another_edge_counts_as_crossing() {
        // The fifth corner (1, 0) touches the first edge (0,0)-(2,0).
        let touching = vec![
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 2.0],
            [1.5, 1.0],
            [1.0, 0.0],
            [0.0, 2.0],
        ];
        assert!(crossing_edge(&touching).is_some());
    }

    #[test]
    fn the_first_repeated_pair_is_reported_at_its_second_corner() {
        let mut points = square();
        points.extend([[2.0, 2.0], [0.0, 0.0]]);
        // (0, 5) comes before (2, 4): corner 0 repeats first.
        assert_eq!(repeated_corner(&points), Some(5));
        assert_eq!(repeated_corner(&square()), None);
    }

    #[test]
    fn a_hundred_thousand_corners_on_a_circle_are_simple() {
        let n = 100_000;
        let circle: Vec<[f64; 2]> = (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                [a.cos(), a.sin()]
            })
            .collect();
        assert_eq!(repeated_corner(&circle), None);
        assert_eq!(crossing_edge(&circle), None);
    }
}
