//! The plan as text in the thesis' layout, and as JSON.

use super::Plan;
use serde::Serialize;
use std::fmt::Write;

/// A matrix as the thesis prints it: a header of names, one row per name.
pub fn matrix_text(plan: &Plan, title: &str, m: &[Vec<i8>]) -> String {
    let names: Vec<&str> = (0..m.len()).map(|i| plan.name(i)).collect();
    let width = names
        .iter()
        .map(|n| n.len())
        .max()
        .unwrap_or(0)
        .max(title.len())
        .max(3);
    let mut out = String::new();
    write!(out, "{title:<width$}").ok();
    for n in &names {
        write!(out, " {n:>width$}").ok();
    }
    out.push('\n');
    for (i, row) in m.iter().enumerate() {
        write!(out, "{:<width$}", names[i]).ok();
        for v in row {
            write!(out, " {v:>width$}").ok();
        }
        out.push('\n');
    }
    out
}

/// Above this many parts the report gives the matrices' size instead of their
/// cells (a thousand parts make a million cells), unless they are asked for.
pub const MATRIX_PARTS: usize = 40;

/// Whether the report shows the matrices' cells.
pub fn shows_matrices(plan: &Plan, asked: bool) -> bool {
    asked || plan.parts.len() <= MATRIX_PARTS
}

/// The report of `asmc plan`: IM, CM (their cells if `matrices`, see
/// [`shows_matrices`]), the constraint graph, the figures.
pub fn text(plan: &Plan, matrices: bool) -> String {
    let mut out = String::new();
    if shows_matrices(plan, matrices) {
        out.push_str(&matrix_text(plan, "IM", &plan.matrices.im));
        out.push('\n');
        out.push_str(&matrix_text(plan, "CM", &plan.matrices.cm));
    } else {
        let size = plan.parts.len() + 1;
        writeln!(
            out,
            "IM and CM: {size} × {size} cells each, not shown for more than {MATRIX_PARTS} parts (`--matrices` shows them)"
        )
        .ok();
    }
    out.push('\n');
    out.push_str("Constraint graph:\n");
    for (a, b) in plan.constraints() {
        writeln!(out, "  {a} -> {b}").ok();
    }
    writeln!(
        out,
        "\nGeometric checks: {}",
        plan.matrices.geometric_checks
    )
    .ok();
    match plan.sequence_count() {
        Some(count) => writeln!(out, "Feasible sequences: {count}").ok(),
        None => writeln!(out, "Feasible sequences: too many to count (W0403)").ok(),
    };
    out
}

/// One line of the sequence list: `SeqNo : 1 Table => Splate1 => …`.
pub fn sequence_line(plan: &Plan, number: &str, order: &[usize]) -> String {
    format!("SeqNo : {number} {}", plan.sequence_text(order))
}

/// The plan for tools.
#[derive(Debug, Serialize)]
pub struct JsonPlan<'a> {
    pub parts: &'a [String],
    pub table: &'a str,
    /// `null` above [`MATRIX_PARTS`] parts unless asked for.
    pub im: Option<&'a [Vec<i8>]>,
    pub cm: Option<&'a [Vec<i8>]>,
    pub geometric_checks: usize,
    /// A decimal string: counts outgrow every fixed-width integer; `null`
    /// where the order is too loose to count (W0403).
    pub feasible_sequences: Option<String>,
    pub downsets: Option<String>,
    pub constraints: Vec<[&'a str; 2]>,
}

pub fn json(plan: &Plan, matrices: bool) -> JsonPlan<'_> {
    let shown = shows_matrices(plan, matrices);
    JsonPlan {
        parts: &plan.parts,
        table: &plan.table,
        im: shown.then_some(plan.matrices.im.as_slice()),
        cm: shown.then_some(plan.matrices.cm.as_slice()),
        geometric_checks: plan.matrices.geometric_checks,
        feasible_sequences: plan.counts.as_ref().map(|c| c.sequences.to_string()),
        downsets: plan.counts.as_ref().map(|c| c.downsets.to_string()),
        constraints: plan
            .constraints()
            .into_iter()
            .map(|(a, b)| [a, b])
            .collect(),
    }
}
