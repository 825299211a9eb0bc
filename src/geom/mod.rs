//! Phase 3: geometry. Every solid of the checked model, in its final pose, as
//! a stack of vertical prisms; footprints, contacts, overlaps, sweeps; and
//! the parts in their stock poses (`stock.rs`).
//!
//! The representation and its limits are described in `docs/geometry.md`:
//! exact for boxes, extrusions and their Booleans, cylinders within
//! [`build::CHORD_TOLERANCE`], rotations about z by any angle and about x or y
//! by 180° only.

pub mod body;
pub mod broad;
pub mod build;
pub(crate) mod error;
pub mod form;
pub mod import;
pub mod mesh;
pub mod query;
pub mod region;
pub(crate) mod stack;
pub mod stl;
mod stock;

pub use error::GeomError;
pub use form::Form;
pub use region::Region;
pub use stack::Stack;

use crate::base;
use crate::sema::model::{Axis, Model, PartId, Pose, Solid, Support};
use crate::syntax::Span;
use stack::Aabb;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The assembled scene: the table and every part in its final pose, with
/// what lowering and the pictures need of each part (its own solid, its
/// grasp, its final pose), built once.
pub struct Scene {
    pub table: Stack,
    /// The table as the pair queries take it.
    pub(crate) table_form: Form,
    /// In the taught order, each in its final pose.
    pub parts: Vec<Form>,
    /// In the taught order: each part in its own frame.
    pub shapes: Vec<Shape>,
    pub footprints: Vec<Region>,
    bounds: Vec<Option<Aabb>>,
    exact_tests: AtomicUsize,
}

impl Scene {
    /// Build every solid; a table that is not prisms, a mesh that bounds no
    /// solid and an empty solid are diagnostics.
    pub fn build(model: &Model) -> Result<Scene, Vec<GeomError>> {
        let mut errors = Vec::new();
        let solid = |s, name: &str, span: Span, errors: &mut Vec<GeomError>| match build::form(s) {
            Ok(form) if form.is_empty() => {
                errors.push(GeomError::EmptySolid {
                    part: name.to_string(),
                    span,
                });
                Form::default()
            }
            Ok(form) => form,
            Err(e) => {
                errors.push(build_error(e, s, name, span));
                Form::default()
            }
        };
        let table = match solid(
            &model.table.solid,
            &model.table.name,
            model.table.span,
            &mut errors,
        ) {
            Form::Prisms(stack) => stack,
            Form::Body(_) => {
                errors.push(GeomError::TableNotPrisms {
                    part: model.table.name.clone(),
                    why: not_prisms(&model.table.solid),
                    span: model.table.span,
                });
                Stack::default()
            }
        };
        let shapes: Vec<Shape> = model
            .parts
            .iter()
            .enumerate()
            .map(|(i, p)| {
                Shape::new(
                    solid(&p.solid, &p.name, p.span, &mut errors),
                    final_pose(model, PartId(i)),
                )
            })
            .collect();
        if !errors.is_empty() {
            return Err(errors);
        }
        Ok(Scene::of_shapes(table, shapes))
    }

    /// A scene of already built solids, each its own frame (for tests and benchmarks).
    pub fn new(table: Stack, parts: Vec<Stack>) -> Scene {
        Scene::of_forms(table, parts.into_iter().map(Form::Prisms).collect())
    }

    /// A scene of already built forms, each its own frame (for tests).
    pub fn of_forms(table: Stack, parts: Vec<Form>) -> Scene {
        let at_origin = Pose::turn(0.0);
        let shapes = parts
            .into_iter()
            .map(|p| Shape::new(p, at_origin))
            .collect();
        Scene::of_shapes(table, shapes)
    }

    /// The scene of parts given in their own frames, each in its final pose.
    fn of_shapes(table: Stack, shapes: Vec<Shape>) -> Scene {
        let parts: Vec<Form> = shapes
            .iter()
            .map(|s| s.local.placed(&s.final_pose))
            .collect();
        let footprints = parts.iter().map(Form::footprint).collect();
        let bounds = parts.iter().map(Form::bounds).collect();
        Scene {
            table_form: Form::Prisms(table.clone()),
            table,
            parts,
            shapes,
            footprints,
            bounds,
            exact_tests: AtomicUsize::new(0),
        }
    }

    /// The planner's pair test: do the XY footprints of parts `i` and `j`
    /// overlap with positive area? Exact only where their boxes overlap.
    pub fn footprints_overlap(&self, i: PartId, j: PartId) -> bool {
        let (Some(a), Some(b)) = (self.bounds[i.0], self.bounds[j.0]) else {
            return false;
        };
        if !a.footprint().overlaps(&b.footprint()) {
            return false;
        }
        self.exact_tests.fetch_add(1, Ordering::Relaxed);
        query::footprints_overlap(&self.footprints[i.0], &self.footprints[j.0])
    }

    /// The planner's pair test by blocking: is either part, in its final
    /// pose, in the way of the other's insertion (`along_i`, `along_j`), the
    /// inserted part swept from beyond the assembly along its direction to its
    /// pose ([`query::blocks_insertion`])? Exact only where a part's swept box
    /// overlaps the other's box.
    pub fn blocking(&self, i: PartId, along_i: Axis, j: PartId, along_j: Axis) -> bool {
        let (Some(a), Some(b)) = (self.bounds[i.0], self.bounds[j.0]) else {
            return false;
        };
        let meets = |swept: Aabb, other: Aabb| {
            (0..3).all(|k| swept.min[k] < other.max[k] && other.min[k] < swept.max[k])
        };
        let (a_in_b, b_in_a) = (
            meets(sweep_box(a, along_i), b),
            meets(sweep_box(b, along_j), a),
        );
        if !a_in_b && !b_in_a {
            return false;
        }
        self.exact_tests.fetch_add(1, Ordering::Relaxed);
        (a_in_b && form::blocks_insertion(&self.parts[j.0], &self.parts[i.0], along_i))
            || (b_in_a && form::blocks_insertion(&self.parts[i.0], &self.parts[j.0], along_j))
    }

    /// The parts' boxes in a grid for the blocking rule's row queries: each
    /// part's footprint box grown, for a side insertion, back along its
    /// direction to the edge of everything (a part pushed in along +x may
    /// meet anything on its −x side).
    pub fn insertion_grid(&self, along: &[Axis]) -> broad::Grid {
        let all = (self.bounds.iter().flatten()).fold(None, |acc: Option<Aabb>, b| {
            Some(acc.map_or(*b, |a| a.union(b)))
        });
        let rects: Vec<region::Rect> = self
            .bounds
            .iter()
            .zip(along)
            .map(|(b, d)| match (b, all) {
                (Some(b), Some(all)) => {
                    let mut grown = *b;
                    let k = d.dim.index();
                    if k < 2 {
                        if d.negative {
                            grown.max[k] = all.max[k] + 1.0;
                        } else {
                            grown.min[k] = all.min[k] - 1.0;
                        }
                    }
                    grown.footprint()
                }
                _ => EMPTY_RECT,
            })
            .collect();
        broad::Grid::new(&rects)
    }

    /// The footprint boxes of the parts, in the taught order (an empty part's
    /// overlaps nothing).
    fn footprint_boxes(&self) -> Vec<region::Rect> {
        self.bounds
            .iter()
            .map(|b| b.map_or(EMPTY_RECT, |b| b.footprint()))
            .collect()
    }

    /// The parts' footprint boxes in a grid, for the planner's row by row
    /// queries of the parts whose footprints may overlap a part's.
    pub fn footprint_grid(&self) -> broad::Grid {
        broad::Grid::new(&self.footprint_boxes())
    }

    /// Every pair of parts whose footprints overlap, found through the broad phase.
    pub fn overlapping_footprints(&self) -> Vec<(PartId, PartId)> {
        broad::overlapping_pairs(&self.footprint_boxes())
            .into_iter()
            .map(|(i, j)| (PartId(i), PartId(j)))
            .filter(|&(i, j)| self.footprints_overlap(i, j))
            .collect()
    }

    /// How many exact (2D Boolean) pair tests have run.
    pub fn exact_tests(&self) -> usize {
        self.exact_tests.load(Ordering::Relaxed)
    }
}

/// The box a part's insertion sweeps: its box grown back along `along` (the
/// side it comes from) without end.
fn sweep_box(b: Aabb, along: Axis) -> Aabb {
    let mut out = b;
    let k = along.dim.index();
    if along.negative {
        out.max[k] = f64::INFINITY;
    } else {
        out.min[k] = f64::NEG_INFINITY;
    }
    out
}

const EMPTY_RECT: region::Rect = region::Rect {
    min: [f64::INFINITY; 2],
    max: [f64::NEG_INFINITY; 2],
};

/// A part in its own frame, as lowering and the pictures use it.
#[derive(Clone, Debug)]
pub struct Shape {
    /// The solid in the part's own frame.
    pub local: Form,
    /// Where the gripper holds it.
    pub grasp: Grasp,
    /// Where its task places it.
    pub final_pose: Pose,
}

/// Where the gripper holds a part, in the part's frame: the middle of its
/// footprint's box, at its top.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grasp {
    pub point: [f64; 3],
    /// How far the part hangs below the grasp point.
    pub hang: f64,
    /// The narrower side of its footprint's box.
    pub width: f64,
}

impl Shape {
    fn new(local: Form, final_pose: Pose) -> Shape {
        let b = local.bounds().unwrap_or(Aabb {
            min: [0.0; 3],
            max: [0.0; 3],
        });
        let grasp = Grasp {
            point: local.bounds().map_or([0.0; 3], |b| {
                [
                    0.5 * (b.min[0] + b.max[0]),
                    0.5 * (b.min[1] + b.max[1]),
                    b.max[2],
                ]
            }),
            hang: b.max[2] - b.min[2],
            width: (b.max[0] - b.min[0]).min(b.max[1] - b.min[1]),
        };
        Shape {
            local,
            grasp,
            final_pose,
        }
    }

    /// The pose of the part when the gripper holding it is at `tool` (its
    /// grasp point and yaw).
    pub fn held_at(&self, tool: [f64; 3], yaw: f64) -> Pose {
        Pose::holding(self.grasp.point, tool, yaw)
    }

    /// Where the gripper's grasp point is when the part is at `pose`.
    pub fn grasp_at(&self, pose: &Pose) -> [f64; 3] {
        pose.apply(self.grasp.point)
    }
}

/// The diagnostic of a solid that cannot be built.
fn build_error(e: build::BuildError, solid: &Solid, part: &str, span: Span) -> GeomError {
    use build::BuildError;
    let part = part.to_string();
    match e {
        BuildError::TooCostly => GeomError::TooCostly {
            part,
            primitives: build::primitives(solid),
            limit: build::MAX_BOOLEAN_VERTICES,
            span,
        },
        BuildError::Mesh(m) => {
            let (problem, file, span) = *m;
            mesh_error(problem, &file, part, span)
        }
        BuildError::BodyBoolean(op) => GeomError::BodyBoolean {
            part,
            operation: match op {
                base::BoolOp::Difference => "a difference",
                _ => "an intersection",
            },
            span,
        },
        BuildError::UnionOverlap(depth) => GeomError::UnionOverlap {
            part,
            depth: format!("{} mm", mm(depth)),
            span,
        },
    }
}

/// The diagnostic of a mesh that bounds no solid.
fn mesh_error(problem: import::MeshProblem, file: &str, part: String, span: Span) -> GeomError {
    use import::MeshProblem;
    let point = |p: [f64; 3]| format!("({}, {}, {})", mm(p[0]), mm(p[1]), mm(p[2]));
    let others = |n: usize, what: &str| match n {
        0 | 1 => String::new(),
        2 => format!(", and 1 other {what}"),
        n => format!(", and {} other {what}s", n - 1),
    };
    match problem {
        MeshProblem::TooLargeToDecompose { triangles } => GeomError::MeshTooLarge {
            part,
            file: printer_string(file),
            triangles,
            limit: import::MAX_DECOMPOSED,
            span,
        },
        MeshProblem::NotClosed { edges, a, b, faces } => {
            GeomError::MeshNotClosed {
                part,
                file: printer_string(file),
                measured: format!(
                    "the edge from {} to {} mm borders {faces} triangle{}{}",
                    point(a),
                    point(b),
                    if faces == 1 { "" } else { "s" },
                    others(edges, "such edge")
                ),
                label: format!("{edges} edge{} not shared by two triangles", if edges == 1 { "" } else { "s" }),
                span,
                help: "a solid's surface has no hole and no fin: every edge borders exactly two triangles; close the mesh (export the solid body, not a surface) in the CAD tool".into(),
            }
        }
        MeshProblem::Misoriented { edges, a, b, volume } => {
            let (measured, help) = if edges == 0 {
                (
                    format!("its triangles wind inward (a volume of {} mm³)", mm3(volume)),
                    "reverse the corners of every triangle so that each winds counter-clockwise seen from outside (most mesh tools: \"flip normals\")",
                )
            } else {
                (
                    format!(
                        "the two triangles on the edge from {} to {} mm run along it the same way{}",
                        point(a),
                        point(b),
                        others(edges, "such edge")
                    ),
                    "make every triangle wind counter-clockwise seen from outside (most mesh tools: \"recalculate normals outside\")",
                )
            };
            GeomError::MeshMisoriented {
                part,
                file: printer_string(file),
                measured,
                label: "triangles facing inward".into(),
                span,
                help: help.into(),
            }
        }
        MeshProblem::Degenerate { index, corners, count } => {
            GeomError::MeshDegenerate {
                part,
                file: printer_string(file),
                measured: format!(
                    "triangle {index} has corners {}, {} and {} mm{}",
                    point(corners[0]),
                    point(corners[1]),
                    point(corners[2]),
                    others(count, "triangle")
                ),
                label: format!("{count} triangle{} without area", if count == 1 { "" } else { "s" }),
                span,
                help: "remove the triangles whose corners are on one line or the same point (most mesh tools: \"merge by distance\", \"dissolve degenerate\")".into(),
            }
        }
    }
}

/// `"meshes/a.stl"`, as the file names it.
fn printer_string(file: &str) -> String {
    crate::syntax::printer::string(file)
}

/// Why a solid (the table's) is not prisms: its first turn off the
/// vertical, or its first mesh with slanted faces.
fn not_prisms(solid: &Solid) -> String {
    fn first(solid: &Solid) -> Option<String> {
        match solid {
            Solid::Rotate { solid, axis, angle } => first(solid).or_else(|| {
                (axis.dim != base::Dim::Z).then(|| {
                    format!(
                        "it is turned by {} deg about {}",
                        base::rounded(angle.to_degrees(), 6),
                        axis.dim.name()
                    )
                })
            }),
            Solid::Mesh(m) => Some(format!(
                "the mesh {} has faces neither horizontal nor vertical",
                printer_string(&m.file)
            )),
            Solid::Boolean { lhs, rhs, .. } => first(lhs).or_else(|| first(rhs)),
            Solid::Translate { solid, .. } => first(solid),
            _ => None,
        }
    }
    first(solid).unwrap_or_else(|| "it is turned off the vertical".into())
}

/// Where the task of part `id` places it.
fn final_pose(model: &Model, id: PartId) -> Pose {
    model
        .program
        .tasks
        .get(id.0)
        .map_or(model.part(id).stock, |t| t.placement.at)
}

/// Check every placement against the shapes: supports touch, nothing else is
/// leaned on unnamed, nothing floats, nothing interpenetrates; then every
/// stock pose: on the table, clear of the other stocks and of the assembly.
pub fn check(model: &Model) -> (Option<Scene>, Vec<GeomError>) {
    let scene = match Scene::build(model) {
        Ok(scene) => scene,
        Err(errors) => return (None, errors),
    };
    let mut errors = Vec::new();
    // The parts before each that may share a face or volume with it: boxes
    // that meet, heights widened by the tolerance (filtered exactly below).
    let widened: Vec<Option<([f64; 3], [f64; 3])>> = scene
        .bounds
        .iter()
        .map(|b| {
            b.map(|b| {
                let (mut lo, mut hi) = (b.min, b.max);
                lo[2] -= stack::Z_TOLERANCE;
                hi[2] += stack::Z_TOLERANCE;
                (lo, hi)
            })
        })
        .collect();
    let candidates = broad::meeting_before(&widened);
    for (i, task) in model.program.tasks.iter().enumerate() {
        let (span, claimed) = (task.placement.span, &task.placement.supports);
        let placing = Placing {
            part: &scene.parts[i],
            name: &model.parts[i].name,
            span,
        };
        let Some(bounds) = scene.bounds[i] else {
            continue;
        };
        let below_among =
            |parts: &mut dyn Iterator<Item = usize>| below(model, &scene, &bounds, parts);
        let below = below_among(&mut candidates[i].iter().copied());
        let before_overlaps = errors.len();
        for b in below.iter().filter(|b| b.in_z) {
            if let Some(overlap) = form::overlap(placing.part, b.stack) {
                errors.push(GeomError::Interpenetrating {
                    part: placing.name.clone(),
                    other: b.name.to_string(),
                    volume: overlap.text(),
                    span,
                });
            }
        }
        let touching: Vec<(Support, form::Contact)> = below
            .iter()
            .filter(|b| b.in_z)
            .filter_map(|b| form::contact(placing.part, b.stack).map(|c| (b.support, c)))
            .collect();
        // A part sunk into another does not rest on its top: that it floats,
        // or misses a support it names, would only repeat the overlap.
        let overlaps = errors.len() > before_overlaps;
        if touching.is_empty() {
            if !overlaps {
                // Measured against everything under it, not only what meets it.
                errors.push(floating(&placing, &below_among(&mut (0..i))));
            }
            continue;
        }
        claims(
            model,
            &scene,
            &placing,
            claimed,
            &touching,
            overlaps,
            &mut errors,
        );
    }
    errors.extend(stock::check(model, &scene));
    (Some(scene), errors)
}

/// The part being placed: its solid in its final pose, its name, the `place`.
struct Placing<'s> {
    part: &'s Form,
    name: &'s String,
    span: Span,
}

/// What is already there under a part, in plan: the table or a part placed before.
struct Below<'s> {
    support: Support,
    stack: &'s Form,
    name: &'s str,
    /// Whether its heights meet the part's (within the tolerance).
    in_z: bool,
}

/// The table and those of `parts` (placed before the part whose bounds are
/// `bounds`) whose footprints' bounds meet its own. Solids whose heights are apart (by more than the tolerance)
/// share no volume and no face: they are marked, and the exact tests skip
/// them, as a column of parts, each near all those under it in plan, would
/// test every pair. (A floating part is still measured against all of them.)
fn below<'s>(
    model: &'s Model,
    scene: &'s Scene,
    bounds: &Aabb,
    parts: &mut dyn Iterator<Item = usize>,
) -> Vec<Below<'s>> {
    let table_bounds = scene.table.bounds();
    let table = &scene.table_form;
    let near = |b: &Option<Aabb>| b.is_some_and(|b| b.footprint().meets(&bounds.footprint()));
    let z_meets = |b: Option<Aabb>| {
        b.is_some_and(|o| {
            o.min[2] <= bounds.max[2] + stack::Z_TOLERANCE
                && bounds.min[2] <= o.max[2] + stack::Z_TOLERANCE
        })
    };
    let mut below = Vec::new();
    if near(&table_bounds) {
        below.push(Below {
            support: Support::Table,
            stack: table,
            name: &model.table.name,
            in_z: z_meets(table_bounds),
        });
    }
    for j in parts {
        if near(&scene.bounds[j]) {
            below.push(Below {
                support: Support::Part(PartId(j)),
                stack: &scene.parts[j],
                name: &model.parts[j].name,
                in_z: z_meets(scene.bounds[j]),
            });
        }
    }
    below
}

/// A part that touches nothing: how far it is above the nearest thing under it.
fn floating(placing: &Placing<'_>, below: &[Below<'_>]) -> GeomError {
    let nearest = below
        .iter()
        .filter_map(|b| form::gap_below(placing.part, b.stack).map(|g| (g, b.name)))
        .min_by(|a, b| a.0.total_cmp(&b.0));
    let measured = match nearest {
        Some((gap, n)) => format!("it is {} mm above `{n}`", mm(gap)),
        None => "nothing is under it".to_string(),
    };
    GeomError::Floating {
        part: placing.name.clone(),
        measured,
        span: placing.span,
        help: "lower the `place` pose so that the part's bottom lies on the top of its supports"
            .into(),
    }
}

/// The supports the `place` claims against those the part touches (with the
/// area of contact): a claimed one not touched (unless the part `overlaps`
/// something, which says why), a touched one not claimed.
fn claims(
    model: &Model,
    scene: &Scene,
    placing: &Placing<'_>,
    claimed: &[Support],
    touching: &[(Support, form::Contact)],
    overlaps: bool,
    errors: &mut Vec<GeomError>,
) {
    let (part, name, span) = (placing.part, placing.name, placing.span);
    let support_name = |s: Support| match s {
        Support::Table => model.table.name.clone(),
        Support::Part(p) => model.parts[p.0].name.clone(),
    };
    let support_stack = |s: Support| match s {
        Support::Table => &scene.table_form,
        Support::Part(p) => &scene.parts[p.0],
    };
    for s in claimed {
        if overlaps || touching.iter().any(|(t, _)| t == s) {
            continue;
        }
        let other = support_stack(*s);
        let measured = match form::gap_below(part, other) {
            Some(gap) => format!("it is {} mm above it", mm(gap)),
            None if query::footprints_overlap(&part.footprint(), &other.footprint()) => {
                "it is not above it".to_string()
            }
            None => "their footprints do not overlap".to_string(),
        };
        errors.push(GeomError::SupportNotTouching {
            part: name.clone(),
            support: support_name(*s),
            measured,
            span,
            help: format!(
                "remove `{}` from the supports, or change the pose so that `{name}` rests on it",
                support_name(*s)
            ),
        });
    }
    for (t, contact) in touching {
        if !claimed.contains(t) {
            errors.push(GeomError::UnclaimedSupport {
                part: name.clone(),
                support: support_name(*t),
                area: contact.text(),
                span,
                help: format!("add it: `place {name} on …, {}`", support_name(*t)),
            });
        }
    }
}

fn mm(metres: f64) -> String {
    base::mm(metres, 4)
}

fn mm2(square_metres: f64) -> String {
    base::rounded(square_metres * 1e6, 2)
}

fn mm3(cubic_metres: f64) -> String {
    base::rounded(cubic_metres * 1e9, 2)
}
