//! Phase 4: sequence planning (thesis chapter 5).
//!
//! From the taught order and the geometry: the intersection matrix IM and the
//! precedence constraint matrix CM (Algorithm 5.2), the constraint graph, the
//! exact number of feasible sequences (counted over the downset lattice), and
//! the sequences themselves, streamed in lexicographic order of the taught
//! index (the order of the thesis' Appendix A).

pub mod best;
pub mod count;
pub mod enumerate;
pub(crate) mod error;
pub(crate) mod graph;
pub mod matrices;
pub mod poset;
pub(crate) mod report;
pub mod sop;

pub use error::PlanError;
pub use matrices::Matrices;
pub use poset::Poset;

use crate::geom::Scene;
use crate::sema::model::{Model, PartId, Support};
use crate::syntax::Span;
use count::Counts;

/// The most parts planned. The matrices are stored by their direct
/// constraints and closure ([`matrices::STORE_LIMIT`] entries at most); what
/// grows with the parts is the checked model and the scene: 100 000 free
/// parts plan in about 590 MB, so this many stay under 1 GB.
pub const MAX_PARTS: usize = 131_072;

/// The plan of a checked program.
#[derive(Clone, Debug)]
pub struct Plan {
    /// Part names in the taught order.
    pub parts: Vec<String>,
    pub table: String,
    pub matrices: Matrices,
    /// The precedence order on parts (0-based taught indices).
    pub poset: Poset,
    /// The exact counts, or `None` where the order is too loose to count
    /// (then [`plan`] warns with `W0403`, and the sequences can still be listed).
    pub counts: Option<Counts>,
}

impl Plan {
    /// The constraints `(before, after)` as names, the table included.
    pub fn constraints(&self) -> Vec<(&str, &str)> {
        self.matrices
            .direct_constraints()
            .into_iter()
            .map(|(i, j)| (self.name(i), self.name(j)))
            .collect()
    }

    /// The number of feasible sequences, if it could be counted.
    pub fn sequence_count(&self) -> Option<&num_bigint::BigUint> {
        self.counts.as_ref().map(|c| &c.sequences)
    }

    /// How many sequences come after the first `skip`, if they could be counted.
    pub fn sequences_after(&self, skip: &num_bigint::BigUint) -> Option<num_bigint::BigUint> {
        self.sequence_count().map(|total| {
            if skip < total {
                total - skip
            } else {
                num_bigint::BigUint::ZERO
            }
        })
    }

    /// The name of row `i` of the matrices: 0 is the table.
    pub fn name(&self, i: usize) -> &str {
        if i == 0 {
            &self.table
        } else {
            &self.parts[i - 1]
        }
    }

    /// A sequence in the thesis' notation: `Table => Splate1 => …`.
    pub fn sequence_text(&self, order: &[usize]) -> String {
        std::iter::once(self.table.as_str())
            .chain(order.iter().map(|&i| self.parts[i].as_str()))
            .collect::<Vec<_>>()
            .join(" => ")
    }
}

/// Which pairs of parts the planner's geometric check relates (the cells of
/// IM that read 1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    /// The thesis' rule (§5.2): their XY footprints overlap.
    Footprints,
    /// Either part, in its final pose, is in the way of the other's
    /// insertion, swept along its insertion direction (`along`, straight down
    /// by default) from beyond the assembly to its pose. For parts inserted
    /// from above it is the footprint rule; for a side insertion it also
    /// finds what stands beside the part in plan, in the way of the push.
    Blocking,
}

/// Plan a checked program whose scene is built: the plan and its warnings.
/// The pairs are related by [`Rule::Blocking`].
pub fn plan(model: &Model, scene: &Scene) -> Result<(Plan, Vec<PlanError>), Vec<PlanError>> {
    plan_by(model, scene, Rule::Blocking)
}

/// [`plan`] with the pairs related by `rule`.
pub fn plan_by(
    model: &Model,
    scene: &Scene,
    rule: Rule,
) -> Result<(Plan, Vec<PlanError>), Vec<PlanError>> {
    let n = model.parts.len();
    let matrices = matrices_by(model, scene, rule)?;
    let constraints: Vec<(usize, usize)> = matrices
        .direct_constraints()
        .into_iter()
        .filter(|&(i, _)| i > 0)
        .map(|(i, j)| (i - 1, j - 1))
        .collect();
    let errors = check_directions(model, scene, &constraints);
    if !errors.is_empty() {
        return Err(errors);
    }
    let poset = Poset::new(n, &constraints);
    let mut warnings = Vec::new();
    let counts = count::count(&poset)
        .map_err(|count::TooWide(parts)| {
            warnings.push(PlanError::TooManyDownsets {
                parts,
                limit: count::LEVEL_LIMIT,
                span: model.program.head,
            });
        })
        .ok();
    let plan = Plan {
        parts: model.parts.iter().map(|p| p.name.clone()).collect(),
        table: model.table.name.clone(),
        matrices,
        poset,
        counts,
    };
    Ok((plan, warnings))
}

/// IM and CM of a checked program (Algorithm 5.2), its pairs related by
/// `rule`: the planner's geometric checks, without the plan built on them.
pub fn matrices_by(model: &Model, scene: &Scene, rule: Rule) -> Result<Matrices, Vec<PlanError>> {
    let n = model.parts.len();
    if n > MAX_PARTS {
        return Err(vec![PlanError::TooManyParts {
            parts: n,
            limit: MAX_PARTS,
            span: model.program.head,
        }]);
    }
    // The thesis' IM has a table row of −1 (deduced) where several parts
    // stand on the table (Fig. 5.3, 6.5) and −9 (never applies) where the
    // assembly stands on one base part (Fig. 6.10).
    let on_table = model
        .program
        .tasks
        .iter()
        .filter(|t| t.placement.supports.contains(&Support::Table))
        .count();
    // Only parts whose boxes overlap can be related (under the blocking rule,
    // a side insertion's box grown along the way it comes): each row asks the
    // grid for them in the taught order, jumping over the parts deduced.
    let along: Vec<crate::sema::model::Axis> = model
        .program
        .tasks
        .iter()
        .map(|t| t.placement.along)
        .collect();
    let grid = match rule {
        Rule::Footprints => scene.footprint_grid(),
        Rule::Blocking => scene.insertion_grid(&along),
    };
    let mut row: Option<(usize, crate::geom::broad::RowCursor)> = None;
    let next_candidate = |i: usize, from: usize| {
        if row.as_ref().is_none_or(|(r, _)| *r != i) {
            row = Some((i, grid.row(i)));
        }
        row.as_mut()
            .and_then(|(_, cursor)| cursor.next_at_least(from))
    };
    let intersects = |i: usize, j: usize| match rule {
        Rule::Footprints => scene.footprints_overlap(PartId(i), PartId(j)),
        Rule::Blocking => scene.blocking(PartId(i), along[i], PartId(j), along[j]),
    };
    let matrices = Matrices::deduce_among(
        n,
        on_table > 1,
        next_candidate,
        intersects,
        matrices::STORE_LIMIT,
    )
    .map_err(|e| {
        vec![PlanError::TooManyPrecedences {
            entries: e.entries,
            rows: e.rows,
            limit: matrices::STORE_LIMIT,
            span: model.program.head,
        }]
    })?;
    Ok(matrices)
}

/// The place of part `i`: its span and insertion direction.
fn place_of(model: &Model, i: usize) -> (Span, crate::sema::model::Axis) {
    let placement = &model.program.tasks[i].placement;
    (placement.span, placement.along)
}

/// A constraint says the earlier part goes first; the geometry must agree:
/// the earlier part must not be in the way of the later one's insertion.
fn check_directions(
    model: &Model,
    scene: &Scene,
    constraints: &[(usize, usize)],
) -> Vec<PlanError> {
    let mut errors = Vec::new();
    for &(i, j) in constraints {
        let (span_j, along_j) = place_of(model, j);
        if !crate::geom::form::blocks_insertion(&scene.parts[i], &scene.parts[j], along_j) {
            continue;
        }
        let (span_i, along_i) = place_of(model, i);
        let (a, b) = (&model.parts[i].name, &model.parts[j].name);
        if crate::geom::form::blocks_insertion(&scene.parts[j], &scene.parts[i], along_i) {
            errors.push(PlanError::Interlocked {
                cycle: format!("`{a}` blocks `{b}` and `{b}` blocks `{a}`"),
                span: span_i,
                other: span_j,
            });
        } else {
            errors.push(PlanError::TaughtOrderInfeasible {
                earlier: a.clone(),
                later: b.clone(),
                span: span_j,
                along: along_j.to_string(),
                help: if along_j.dim == crate::syntax::ast::Dim::Z {
                    format!("teach `{b}` before `{a}`: the part below goes first")
                } else {
                    format!(
                        "teach `{b}` before `{a}`: a part pushed in along {along_j} goes before what stands in its way"
                    )
                },
            });
        }
    }
    errors
}
