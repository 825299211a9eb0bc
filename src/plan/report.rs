//! The plan as text in the thesis' layout, and as JSON.

use super::Plan;
use serde::Serialize;
use std::fmt::Write;

/// Which of the two matrices.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Which {
    Im,
    Cm,
}

impl Which {
    fn row(self, plan: &Plan, i: usize) -> super::matrices::Row<'_> {
        match self {
            Which::Im => plan.matrices.im_row(i),
            Which::Cm => plan.matrices.cm_row(i),
        }
    }
}

/// A matrix as the thesis prints it: a header of names, one row per name,
/// written row by row (10⁵ parts make 10¹⁰ cells: they are never held).
pub fn write_matrix(
    w: &mut dyn std::io::Write,
    plan: &Plan,
    title: &str,
    which: Which,
) -> std::io::Result<()> {
    let size = plan.matrices.parts() + 1;
    let width = (0..size)
        .map(|i| plan.name(i).len())
        .max()
        .unwrap_or(0)
        .max(title.len())
        .max(3);
    let mut line = String::new();
    write!(line, "{title:<width$}").ok();
    for i in 0..size {
        write!(line, " {:>width$}", plan.name(i)).ok();
    }
    line.push('\n');
    w.write_all(line.as_bytes())?;
    for i in 0..size {
        line.clear();
        write!(line, "{:<width$}", plan.name(i)).ok();
        for v in which.row(plan, i) {
            write!(line, " {v:>width$}").ok();
        }
        line.push('\n');
        w.write_all(line.as_bytes())?;
    }
    Ok(())
}

/// Above this many parts the report gives the matrices' size instead of their
/// cells (a thousand parts make a million cells), unless they are asked for.
pub const MATRIX_PARTS: usize = 40;

/// Whether the report shows the matrices' cells.
pub fn shows_matrices(plan: &Plan, asked: bool) -> bool {
    asked || plan.parts.len() <= MATRIX_PARTS
}

/// The report of `asmc plan`: IM, CM (their cells if `matrices`, see
/// [`shows_matrices`]), the constraint graph, the figures; written as it is
/// made, the cells of the matrices a row at a time.
pub fn write_text(w: &mut dyn std::io::Write, plan: &Plan, matrices: bool) -> std::io::Result<()> {
    if shows_matrices(plan, matrices) {
        write_matrix(w, plan, "IM", Which::Im)?;
        writeln!(w)?;
        write_matrix(w, plan, "CM", Which::Cm)?;
    } else {
        let size = plan.parts.len() + 1;
        writeln!(
            w,
            "IM and CM: {size} × {size} cells each, not shown for more than {MATRIX_PARTS} parts (`--matrices` shows them)"
        )?;
    }
    let mut out = String::new();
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
    w.write_all(out.as_bytes())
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
    /// `null` above [`MATRIX_PARTS`] parts unless asked for; serialized row
    /// by row, never held.
    pub im: Option<JsonMatrix<'a>>,
    pub cm: Option<JsonMatrix<'a>>,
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
        im: shown.then_some(JsonMatrix(plan, Which::Im)),
        cm: shown.then_some(JsonMatrix(plan, Which::Cm)),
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

/// A matrix as JSON: an array of rows of integers, each made as it is written.
#[derive(Debug)]
pub struct JsonMatrix<'a>(&'a Plan, Which);

impl Serialize for JsonMatrix<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeSeq;
        let JsonMatrix(plan, which) = *self;
        let size = plan.matrices.parts() + 1;
        let mut rows = s.serialize_seq(Some(size))?;
        for i in 0..size {
            rows.serialize_element(&JsonRow(plan, which, i))?;
        }
        rows.end()
    }
}

struct JsonRow<'a>(&'a Plan, Which, usize);

impl Serialize for JsonRow<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let JsonRow(plan, which, i) = *self;
        s.collect_seq(which.row(plan, i))
    }
}
