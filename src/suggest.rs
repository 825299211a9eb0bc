//! "Did you mean …?" by edit distance, within a bounded amount of work.
//!
//! The work is bounded three ways, none of which changes a suggestion a person
//! would get: a name longer than [`MAX_NAME_CHARS`] gets none (nobody mistypes
//! a name that long); a candidate whose length differs from the name's by more
//! than the distance allowed is skipped unseen (the distance is at least the
//! difference); and the edit-distance cells computed while reading one file are
//! limited to [`BUDGET_CELLS`] (reset by [`reset_budget`], which
//! `syntax::parse` calls), after which no more suggestions are made — a file
//! with thousands of misspelt names among thousands of declared ones gets its
//! first suggestions, not minutes of them.

use std::cell::Cell;

/// The longest name (in characters) a suggestion is looked for.
pub const MAX_NAME_CHARS: usize = 64;

/// Edit-distance cells computed per file, about a fifth of a second.
pub const BUDGET_CELLS: u64 = 20_000_000;

thread_local! {
    static BUDGET: Cell<u64> = const { Cell::new(BUDGET_CELLS) };
}

/// Restore the whole budget, for a new file.
pub fn reset_budget() {
    BUDGET.with(|b| b.set(BUDGET_CELLS));
}

/// Take `cells` from the budget; false (and nothing taken) when it has fewer.
fn spend(cells: u64) -> bool {
    BUDGET.with(|b| {
        let left = b.get();
        b.set(left.saturating_sub(cells));
        left >= cells
    })
}

/// The candidate closest to `name`, if it is close enough to be a likely typo.
pub fn closest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let count = name.chars().count();
    if count > MAX_NAME_CHARS {
        return None;
    }
    let limit = (count / 3).max(1);
    let name: Vec<char> = name.to_lowercase().chars().collect();
    let mut lowered: Vec<char> = Vec::new();
    let mut best: Option<(usize, &str)> = None;
    for candidate in candidates {
        // A candidate far longer than the name is rejected by its length alone.
        if candidate.len() > 4 * (MAX_NAME_CHARS + limit) {
            continue;
        }
        lowered.clear();
        lowered.extend(candidate.chars().flat_map(char::to_lowercase));
        if lowered.len().abs_diff(name.len()) > limit {
            continue;
        }
        let cells = ((name.len() + 1) * (lowered.len() + 1)) as u64;
        if !spend(cells) {
            // Out of budget: a partial search could suggest the wrong name.
            return None;
        }
        let d = bounded_distance(&name, &lowered, limit);
        if d <= limit && best.is_none_or(|(bd, bc)| d < bd || (d == bd && candidate < bc)) {
            best = Some((d, candidate));
        }
    }
    best.map(|(_, c)| c)
}

/// The optimal string alignment distance of `a` and `b` (Levenshtein's, with
/// a swap of two adjacent characters costing one edit: `Blot1` is one edit
/// from `Bolt1`) if it is at most `limit`, else some number above `limit`:
/// the rows stop once every cell of two rows in a row exceeds it (a later cell
/// comes from the row above, or from the one before it by a swap).
fn bounded_distance(a: &[char], b: &[char], limit: usize) -> usize {
    let mut before: Vec<usize> = vec![usize::MAX; b.len() + 1];
    let mut above: Vec<usize> = (0..=b.len()).collect();
    let mut row: Vec<usize> = vec![0; b.len() + 1];
    let mut smallest_above = 0;
    for (i, ca) in a.iter().enumerate() {
        row[0] = i + 1;
        let mut smallest = row[0];
        for (j, cb) in b.iter().enumerate() {
            let mut d = if ca == cb {
                above[j]
            } else {
                1 + above[j].min(above[j + 1]).min(row[j])
            };
            if i > 0 && j > 0 && *ca == b[j - 1] && a[i - 1] == *cb {
                d = d.min(before[j - 1].saturating_add(1));
            }
            row[j + 1] = d;
            smallest = smallest.min(d);
        }
        if smallest > limit && smallest_above > limit {
            return smallest;
        }
        smallest_above = smallest;
        std::mem::swap(&mut before, &mut above);
        std::mem::swap(&mut above, &mut row);
    }
    above[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The optimal string alignment distance over chars.
    fn distance(a: &str, b: &str) -> usize {
        let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
        bounded_distance(&a, &b, usize::MAX)
    }

    #[test]
    fn distances() {
        assert_eq!(distance("kitten", "sitting"), 3);
        assert_eq!(distance("", "abc"), 3);
        assert_eq!(distance("Spacer1", "Spacer1"), 0);
        // A swap of neighbours is one edit, not two.
        assert_eq!(distance("Blot1", "Bolt1"), 1);
        assert_eq!(distance("ab", "ba"), 1);
        // Optimal string alignment edits no substring twice: `ca` → `abc` is 3.
        assert_eq!(distance("ca", "abc"), 3);
    }

    #[test]
    fn suggests_the_nearest_close_name() {
        assert_eq!(
            closest("Spacr1", ["Spacer1", "Spacer2", "Shaft"]),
            Some("Spacer1")
        );
        assert_eq!(closest("radius", ["r", "h"]), None);
        assert_eq!(closest("hieght", ["r", "height"]), Some("height"));
        // Five characters allow one edit: a swap is one.
        assert_eq!(closest("Blot1", ["Bolt1", "Bolt2", "Nut1"]), Some("Bolt1"));
        assert_eq!(closest("Tabel", ["Table", "Cell"]), Some("Table"));
    }

    #[test]
    fn the_bounded_distance_is_exact_up_to_the_limit() {
        let chars = |s: &str| s.chars().collect::<Vec<_>>();
        for (a, b) in [
            ("kitten", "sitting"),
            ("Spacr1", "Spacer1"),
            ("abc", ""),
            ("ab", "ba"),
            ("Blot1", "Bolt1"),
            ("abcdef", "badcfe"),
            ("ca", "abc"),
        ] {
            let d = distance(a, b);
            for limit in 0..6 {
                let bounded = bounded_distance(&chars(a), &chars(b), limit);
                assert!(
                    if d <= limit {
                        bounded == d
                    } else {
                        bounded > limit
                    },
                    "{a} {b} {limit}"
                );
            }
        }
    }

    #[test]
    fn a_name_longer_than_64_characters_gets_no_suggestion() {
        let long = "Q".repeat(65);
        assert_eq!(closest(&long, [&long[1..]]), None);
        assert_eq!(closest(&long[1..], [&long[2..]]), Some(&long[2..]));
    }

    #[test]
    fn suggestions_stop_when_the_budget_is_spent() {
        reset_budget();
        let names: Vec<String> = (0..10_000).map(|i| format!("Solid{i}")).collect();
        // 10 000 candidates of 6 to 9 characters cost about 900 000 cells a query.
        let mut answered = 0;
        for _ in 0..200 {
            if closest("Solid42x", names.iter().map(String::as_str)).is_some() {
                answered += 1;
            }
        }
        assert!(answered > 0 && answered < 200, "{answered} of 200 answered");
        reset_budget();
        assert_eq!(
            closest("Solid42x", names.iter().map(String::as_str)),
            Some("Solid42")
        );
    }
}
