//! Phase 3: geometry. Every solid of the checked model, in its final pose, as
//! a stack of vertical prisms; footprints, contacts, overlaps, sweeps.
//!
//! The representation and its limits are described in `docs/geometry.md`:
//! exact for boxes, extrusions and their Booleans, cylinders within
//! [`build::CHORD_TOLERANCE`], rotations about z by any angle and about x or y
//! by 180° only.

pub mod broad;
pub mod build;
pub mod error;
pub mod query;
pub mod region;
pub mod stack;

pub use error::GeomError;
pub use region::Region;
pub use stack::Stack;

use crate::sema::model::{Model, OpKind, PartId, Support};
use crate::syntax::Span;
use crate::syntax::printer;
use stack::Aabb;
use std::cell::Cell;

/// The assembled scene: the table and every part in its final pose.
pub struct Scene {
    pub table: Stack,
    /// In the taught order.
    pub parts: Vec<Stack>,
    pub footprints: Vec<Region>,
    bounds: Vec<Option<Aabb>>,
    exact_tests: Cell<usize>,
}

impl Scene {
    /// Build every solid; unsupported rotations and empty solids are diagnostics.
    pub fn build(model: &Model) -> Result<Scene, Vec<GeomError>> {
        let mut errors = Vec::new();
        let solid = |s, name: &str, span: Span, errors: &mut Vec<GeomError>| match build::stack(s) {
            Ok(stack) if stack.is_empty() => {
                errors.push(GeomError::EmptySolid {
                    part: name.to_string(),
                    span,
                });
                Stack::default()
            }
            Ok(stack) => stack,
            Err(build::BuildError::TooCostly) => {
                errors.push(GeomError::TooCostly {
                    part: name.to_string(),
                    primitives: build::primitives(s),
                    limit: build::MAX_BOOLEAN_VERTICES,
                    span,
                });
                Stack::default()
            }
            Err(build::BuildError::Unsupported(u)) => {
                errors.push(GeomError::UnsupportedRotation {
                    part: name.to_string(),
                    angle: format!(
                        "{} deg",
                        printer::number((u.angle.to_degrees() * 1e6).round() / 1e6)
                    ),
                    axis: u.dim.name(),
                    span,
                });
                Stack::default()
            }
        };
        let table = solid(
            &model.table.solid,
            &model.table.name,
            model.table.span,
            &mut errors,
        );
        let parts: Vec<Stack> = model
            .parts
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let local = solid(&p.solid, &p.name, p.span, &mut errors);
                build::placed(&local, &final_pose(model, PartId(i)))
            })
            .collect();
        if !errors.is_empty() {
            return Err(errors);
        }
        Ok(Scene::new(table, parts))
    }

    /// A scene of already built solids (for tests and benchmarks).
    pub fn new(table: Stack, parts: Vec<Stack>) -> Scene {
        let footprints = parts.iter().map(Stack::footprint).collect();
        let bounds = parts.iter().map(Stack::bounds).collect();
        Scene {
            table,
            parts,
            footprints,
            bounds,
            exact_tests: Cell::new(0),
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
        self.exact_tests.set(self.exact_tests.get() + 1);
        query::footprints_overlap(&self.footprints[i.0], &self.footprints[j.0])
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
        self.exact_tests.get()
    }
}

const EMPTY_RECT: region::Rect = region::Rect {
    min: [f64::INFINITY; 2],
    max: [f64::NEG_INFINITY; 2],
};

/// Where the task of part `id` places it.
fn final_pose(model: &Model, id: PartId) -> crate::sema::model::Pose {
    model.program.tasks[id.0]
        .ops
        .iter()
        .find_map(|op| match &op.kind {
            OpKind::Place { at, .. } => Some(*at),
            _ => None,
        })
        .unwrap_or(model.part(id).stock)
}

/// Check every placement against the shapes: supports touch, nothing else is
/// leaned on unnamed, nothing floats, nothing interpenetrates.
pub fn check(model: &Model) -> (Option<Scene>, Vec<GeomError>) {
    let scene = match Scene::build(model) {
        Ok(scene) => scene,
        Err(errors) => return (None, errors),
    };
    let mut errors = Vec::new();
    let table_bounds = scene.table.bounds();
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
        let Some((span, claimed)) = task.ops.iter().find_map(|op| match &op.kind {
            OpKind::Place { supports, .. } => Some((op.span, supports.clone())),
            _ => None,
        }) else {
            continue;
        };
        let part = &scene.parts[i];
        let name = &model.parts[i].name;
        let Some(bounds) = scene.bounds[i] else {
            continue;
        };
        // What is already there, in plan: the table and the parts placed before.
        let near = |b: &Option<Aabb>| b.is_some_and(|b| b.footprint().meets(&bounds.footprint()));
        // Those near in height come from the grid; all of them only for a
        // part that floats (its message names the nearest face below).
        let below_among = |parts: &mut dyn Iterator<Item = usize>| {
            let mut below: Vec<(Support, &Stack, &str)> = Vec::new();
            if near(&table_bounds) {
                below.push((Support::Table, &scene.table, &model.table.name));
            }
            for j in parts {
                if near(&scene.bounds[j]) {
                    below.push((
                        Support::Part(PartId(j)),
                        &scene.parts[j],
                        &model.parts[j].name,
                    ));
                }
            }
            below
        };
        let below = below_among(&mut candidates[i].iter().copied());
        // Solids whose heights are apart (by more than the tolerance) share no
        // volume and no face: the exact tests are skipped for them, as a column
        // of parts, each near all those under it in plan, would test every pair.
        // (A floating part is still measured against all of `below`.)
        let z_meets = |b: Option<Aabb>| {
            b.is_some_and(|o| {
                o.min[2] <= bounds.max[2] + stack::Z_TOLERANCE
                    && bounds.min[2] <= o.max[2] + stack::Z_TOLERANCE
            })
        };
        let touches_in_z: Vec<bool> = below
            .iter()
            .map(|(s, _, _)| match s {
                Support::Table => z_meets(table_bounds),
                Support::Part(p) => z_meets(scene.bounds[p.0]),
            })
            .collect();
        let near_in_z = || {
            below
                .iter()
                .zip(&touches_in_z)
                .filter(|(_, z)| **z)
                .map(|(b, _)| b)
        };
        for (_, other, other_name) in near_in_z() {
            let volume = query::overlap_volume(part, other);
            if volume > query::VOLUME_TOLERANCE {
                errors.push(GeomError::Interpenetrating {
                    part: name.clone(),
                    other: other_name.to_string(),
                    volume: format!("{} mm³", mm3(volume)),
                    span,
                });
            }
        }
        let touching: Vec<(Support, f64)> = near_in_z()
            .map(|(s, other, _)| (*s, query::contact_area(part, other)))
            .filter(|(_, area)| *area > region::AREA_TOLERANCE)
            .collect();
        let support_name = |s: Support| match s {
            Support::Table => model.table.name.clone(),
            Support::Part(p) => model.parts[p.0].name.clone(),
        };
        let support_stack = |s: Support| match s {
            Support::Table => &scene.table,
            Support::Part(p) => &scene.parts[p.0],
        };
        if touching.is_empty() {
            let all_below = below_among(&mut (0..i));
            let nearest = all_below
                .iter()
                .filter_map(|(_, other, n)| query::gap_below(part, other).map(|g| (g, n)))
                .min_by(|a, b| a.0.total_cmp(&b.0));
            let measured = match nearest {
                Some((gap, n)) => format!("it is {} mm above `{n}`", mm(gap)),
                None => "nothing is under it".to_string(),
            };
            errors.push(GeomError::Floating {
                part: name.clone(),
                measured,
                span,
                help: "lower the `place` pose so that the part's bottom lies on the top of its supports".into(),
            });
            continue;
        }
        for s in &claimed {
            if touching.iter().any(|(t, _)| t == s) {
                continue;
            }
            let other = support_stack(*s);
            let measured = match query::gap_below(part, other) {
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
        for (t, area) in &touching {
            if !claimed.contains(t) {
                errors.push(GeomError::UnclaimedSupport {
                    part: name.clone(),
                    support: support_name(*t),
                    area: format!("{} mm²", mm2(*area)),
                    span,
                    help: format!("add it: `place {name} on …, {}`", support_name(*t)),
                });
            }
        }
    }
    (Some(scene), errors)
}

fn mm(metres: f64) -> String {
    printer::number((metres * 1e3 * 1e4).round() / 1e4)
}

fn mm2(square_metres: f64) -> String {
    printer::number((square_metres * 1e6 * 1e2).round() / 1e2)
}

fn mm3(cubic_metres: f64) -> String {
    printer::number((cubic_metres * 1e9 * 1e2).round() / 1e2)
}
