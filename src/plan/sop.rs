//! TSPLIB sequential ordering problems (SOP): an asymmetric travelling
//! salesman path with precedence constraints — the problem of choosing the
//! assembly sequence with the least total transfer cost. Used to test and
//! benchmark the planner on public instances.

use super::poset::Poset;

/// A sequential ordering problem.
#[derive(Clone, Debug)]
pub struct Sop {
    pub name: String,
    /// `cost[i][j]`: the cost of doing `j` right after `i`.
    pub cost: Vec<Vec<i64>>,
    /// `j` before `i` wherever the matrix holds −1 at row `i`, column `j`.
    pub poset: Poset,
}

/// The largest weight read (2⁴⁰): a sum over a million nodes stays far inside
/// the optimiser's 64-bit costs.
pub const MAX_WEIGHT: i64 = 1 << 40;

/// Why a file is not an SOP instance.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SopError(pub String);

impl Sop {
    /// Parse the TSPLIB text; a line holding the dimension right after
    /// `EDGE_WEIGHT_SECTION`, as some copies have, is accepted.
    pub fn parse(text: &str) -> Result<Sop, SopError> {
        let mut name = String::new();
        let mut dimension = None;
        let mut lines = text.lines();
        for line in lines.by_ref() {
            let line = line.trim();
            if let Some((key, value)) = line.split_once(':') {
                match key.trim() {
                    "NAME" => name = value.trim().to_string(),
                    "DIMENSION" => dimension = value.trim().parse::<usize>().ok(),
                    _ => {}
                }
            }
            if line.starts_with("EDGE_WEIGHT_SECTION") {
                break;
            }
        }
        let n = dimension.ok_or_else(|| SopError("no DIMENSION".into()))?;
        if n == 0 {
            return Err(SopError("DIMENSION is 0: there are no nodes".into()));
        }
        // The weights must all be in the text: its length bounds what is reserved.
        let cells = n
            .checked_mul(n)
            .filter(|&c| c <= text.len())
            .ok_or_else(|| {
                SopError(format!(
                    "DIMENSION {n} needs {n} × {n} weights, more than the file holds"
                ))
            })?;
        let mut numbers: Vec<i64> = Vec::with_capacity(cells + 1);
        for token in lines.flat_map(str::split_whitespace) {
            if token == "EOF" {
                break;
            }
            numbers.push(
                token
                    .parse()
                    .map_err(|_| SopError(format!("`{token}` is not a number")))?,
            );
        }
        if numbers.len() == n * n + 1 && numbers[0] == n as i64 {
            numbers.remove(0);
        }
        if numbers.len() != n * n {
            return Err(SopError(format!(
                "expected {} weights, found {}",
                n * n,
                numbers.len()
            )));
        }
        if let Some(w) = numbers.iter().find(|&&w| !(-1..=MAX_WEIGHT).contains(&w)) {
            return Err(SopError(format!(
                "a weight of {w}: weights are 0 to {MAX_WEIGHT}, and −1 for “after”"
            )));
        }
        let cost: Vec<Vec<i64>> = numbers.chunks(n).map(<[i64]>::to_vec).collect();
        let mut constraints = Vec::new();
        for (i, row) in cost.iter().enumerate() {
            for (j, &c) in row.iter().enumerate() {
                if c == -1 && i != j {
                    constraints.push((j, i));
                }
            }
        }
        Ok(Sop {
            name,
            poset: Poset::new(n, &constraints),
            cost,
        })
    }
}
