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

/// One line of the sequence list: `SeqNo : 1 Table => Splate1 => …`
/// (what [`SequenceLines`] writes, formatted).
#[cfg(test)]
fn sequence_line(plan: &Plan, number: &str, order: &[usize]) -> String {
    format!("SeqNo : {number} {}", plan.sequence_text(order))
}

/// The lines of the sequence list, numbered from a first SeqNo, as fast as
/// they can be copied out: the names' bytes prepared once, the line kept
/// from one sequence to the next (consecutive sequences share most of their
/// prefix: only the names after the first change are copied again), the
/// number counted up in its decimal digits, and the lines gathered into
/// large writes. A big-integer to-string and a format a line were nine
/// tenths of listing them.
pub struct SequenceLines {
    /// `SeqNo : ` and the digits of the next number.
    digits: Vec<u8>,
    /// ` Table => Name => …` of the last sequence, where ` Table` ends and
    /// where each name ends.
    body: Vec<u8>,
    table: usize,
    ends: Vec<usize>,
    last: Vec<usize>,
    /// ` => Name` for each part.
    names: Vec<Vec<u8>>,
    /// Lines not written yet.
    out: Vec<u8>,
}

impl SequenceLines {
    const HEAD: &'static [u8] = b"SeqNo : ";
    /// The bytes gathered before a write.
    const CHUNK: usize = 1 << 16;

    pub fn new(plan: &Plan, first: &num_bigint::BigUint) -> SequenceLines {
        let mut digits = Self::HEAD.to_vec();
        digits.extend_from_slice(first.to_string().as_bytes());
        let body = format!(" {}", plan.table).into_bytes();
        SequenceLines {
            digits,
            table: body.len(),
            body,
            ends: Vec::new(),
            last: Vec::new(),
            names: plan
                .parts
                .iter()
                .map(|p| format!(" => {p}").into_bytes())
                .collect(),
            out: Vec::with_capacity(Self::CHUNK + 4096),
        }
    }

    /// Add the line of `order` and count on; written out in chunks.
    pub fn write(&mut self, w: &mut dyn std::io::Write, order: &[usize]) -> std::io::Result<()> {
        let same = order
            .iter()
            .zip(&self.last)
            .take_while(|(a, b)| a == b)
            .count();
        let keep = match same {
            0 => self.table,
            _ => self.ends[same - 1],
        };
        self.body.truncate(keep);
        self.ends.truncate(same);
        self.last.truncate(same);
        for &x in &order[same..] {
            self.body.extend_from_slice(&self.names[x]);
            self.ends.push(self.body.len());
            self.last.push(x);
        }
        self.out.extend_from_slice(&self.digits);
        self.out.extend_from_slice(&self.body);
        self.out.push(b'\n');
        self.count_on();
        if self.out.len() >= Self::CHUNK {
            self.flush(w)?;
        }
        Ok(())
    }

    /// Write out the lines gathered; call once at the end.
    pub fn flush(&mut self, w: &mut dyn std::io::Write) -> std::io::Result<()> {
        w.write_all(&self.out)?;
        self.out.clear();
        Ok(())
    }

    /// The next number, in place: trailing nines roll over to zeros.
    fn count_on(&mut self) {
        let head = Self::HEAD.len();
        for d in self.digits[head..].iter_mut().rev() {
            if *d == b'9' {
                *d = b'0';
            } else {
                *d += 1;
                return;
            }
        }
        self.digits.insert(head, b'1');
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::Poset;

    #[test]
    fn sequence_lines_count_on_in_their_digits() {
        let plan = Plan {
            parts: vec!["A".into(), "B".into()],
            table: "Table".into(),
            matrices: crate::plan::Matrices::deduce_among(
                2,
                false,
                |_, _| None,
                |_, _| false,
                crate::plan::matrices::STORE_LIMIT,
            )
            .expect("small"),
            poset: Poset::new(2, &[]),
            counts: None,
        };
        for first in [1u32, 8, 98, 999, 12_345] {
            let mut lines = SequenceLines::new(&plan, &first.into());
            let mut out = Vec::new();
            for k in 0..3 {
                let order = if k == 1 { [0, 1] } else { [1, 0] };
                lines.write(&mut out, &order).expect("in memory");
                lines.flush(&mut out).expect("in memory");
                let expected = sequence_line(&plan, &(first + k).to_string(), &order);
                assert!(String::from_utf8_lossy(&out).ends_with(&format!("{expected}\n")));
            }
        }
        // 9 → 10, 99 → 100 roll over.
        let mut lines = SequenceLines::new(&plan, &99u32.into());
        let mut out = Vec::new();
        lines.write(&mut out, &[0, 1]).expect("in memory");
        lines.write(&mut out, &[0, 1]).expect("in memory");
        lines.flush(&mut out).expect("in memory");
        assert_eq!(
            String::from_utf8_lossy(&out),
            "SeqNo : 99 Table => A => B\nSeqNo : 100 Table => A => B\n"
        );
    }
}
