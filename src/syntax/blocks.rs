//! The block a file that does not parse leaves open: a `{` whose `}` is missing.
//!
//! A missing `}` in the middle of a file makes the parser fail where the next
//! item starts (the next task, `program` after the workcell), which says
//! nothing of the block that is not closed. When the file has more `{` than
//! `}` and the parser wanted a `}`, the innermost block open where it failed is
//! the one the user forgot to close, provided the token it stopped at is
//! indented no deeper than that block's first line: a token further in is a
//! mistake inside the block, not the start of what comes after it.

use super::limits::brackets;
use super::span::Span;

/// A block that is opened and never closed.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Unclosed {
    /// What the block is, in words: "task `AT1`", "workcell `Cell`".
    pub what: String,
    /// Its header, from its first word to its `{`.
    pub header: Span,
    /// How many more `{` than `}` the file has (at least 1).
    pub missing: usize,
}

/// The block left open at `offset`, where the parser failed wanting a `}`.
pub(super) fn unclosed_at(source: &str, offset: usize) -> Option<Unclosed> {
    let mut balance = 0isize;
    let mut open: Vec<usize> = Vec::new();
    for (at, bracket) in brackets(source) {
        match bracket {
            b'{' => {
                balance += 1;
                if at < offset {
                    open.push(at);
                }
            }
            b'}' => {
                balance -= 1;
                if at < offset {
                    open.pop();
                }
            }
            _ => {}
        }
    }
    let brace = *open.last()?;
    if balance <= 0 {
        return None;
    }
    let line_start = source[..brace].rfind('\n').map_or(0, |n| n + 1);
    let header = &source[line_start..brace];
    let indent = header.len() - header.trim_start().len();
    if offset < source.len() && column(source, offset) > indent {
        return None;
    }
    let first = line_start + indent;
    Some(Unclosed {
        what: describe(header.trim()),
        header: Span::new(first, brace + 1),
        missing: balance.unsigned_abs(),
    })
}

/// The byte column of `offset` in its line.
fn column(source: &str, offset: usize) -> usize {
    offset - source[..offset].rfind('\n').map_or(0, |n| n + 1)
}

/// "task `AT1`" for `AT1 "…"`, "workcell `Cell`" for `workcell Cell`.
fn describe(header: &str) -> String {
    let mut words = header
        .split(|c: char| !(c.is_alphanumeric() || c == '_'))
        .filter(|w| !w.is_empty());
    match (words.next(), words.next()) {
        (Some(kind @ ("workcell" | "program" | "robot")), Some(name)) => format!("{kind} `{name}`"),
        (Some(label), _) if !header.starts_with(['"', '(']) => format!("task `{label}`"),
        _ => "a block".to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CELL: &str = "workcell Cell {\n  table T = box(1, 1, 1)\n}\n";

    fn what(source: &str, at: &str) -> Option<String> {
        let offset = source.find(at).expect("the token is in the source");
        unclosed_at(source, offset).map(|u| u.what)
    }

    #[test]
    fn a_task_left_open_is_found_at_the_next_task() {
        let source = format!(
            "{CELL}program P on Cell {{\n  AT1 \"{{ in a string\" {{\n    pick P1\n  AT2 {{\n    pick P2\n  }}\n}}\n"
        );
        assert_eq!(what(&source, "AT2").as_deref(), Some("task `AT1`"));
        let u = unclosed_at(&source, source.find("AT2").unwrap()).unwrap();
        let header = &source[u.header.start as usize..u.header.end as usize];
        assert_eq!(header, "AT1 \"{ in a string\" {");
    }

    #[test]
    fn a_workcell_left_open_is_found_at_the_program() {
        let source = "workcell Cell {\n  robot R serial {\n  }\nprogram P on Cell {\n}\n";
        assert_eq!(what(source, "program").as_deref(), Some("workcell `Cell`"));
        assert_eq!(
            unclosed_at(source, source.len()).map(|u| u.what).as_deref(),
            Some("workcell `Cell`")
        );
    }

    #[test]
    fn a_mistake_inside_a_block_or_balanced_braces_are_not_an_unclosed_block() {
        // `plase` is deeper in than its task's first line.
        let source = format!("{CELL}program P on Cell {{\n  AT1 {{\n    plase P1\n  }}\n");
        assert_eq!(what(&source, "plase"), None);
        // Balanced braces: the mistake is elsewhere.
        let source = format!("{CELL}program P on Cell {{\n  AT1 {{\n  AT2 }}\n}}\n");
        assert_eq!(what(&source, "AT2"), None);
    }
}
