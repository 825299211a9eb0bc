//! Bounds on the shape of the text, checked so that no phase's recursion can
//! exhaust the stack, however the file is written.
//!
//! The parser (pest) recurses once per open bracket, and every later phase
//! (names, geometry, the printer) recurses once per level of a CSG tree. Both
//! depths are bounded here with a diagnostic: bracket nesting before pest runs
//! ([`check_nesting`], E0020), the depth of a CSG tree while it is built
//! ([`MAX_CSG_DEPTH`], E0021), the depth of an arithmetic expression
//! ([`MAX_EXPR_DEPTH`], E0022).

use super::error::SyntaxError;
use super::span::Span;

/// The most brackets (`(`, `[`, `{`) open at once. A program nests three or
/// four, and 20 000 must work (`tests/cli.rs`); the phases run on a 512 MB
/// stack, and each level costs the parser and the phases after it under 3 KB
/// (300 000 levels overflowed it), so 32 768 levels use under 100 MB.
pub const MAX_NESTING: usize = 32_768;

/// The deepest CSG tree an expression may build: Booleans and placements
/// along its longest branch (a chain `a - b - c` is as deep as it is long; a
/// board cut by 5 000 holes, which must work, is 5 001 deep). Each level costs
/// every phase that walks the tree well under 3 KB of the 512 MB stack.
pub const MAX_CSG_DEPTH: usize = 32_768;

/// The deepest arithmetic expression (`a + b * c`): operators and function
/// calls along its longest branch. A formula is a few deep; a thousand terms
/// in one sum is a generated file, which can name its pieces with `const`.
pub const MAX_EXPR_DEPTH: usize = 1_024;

/// E0020 at the first bracket that opens beyond [`MAX_NESTING`], if any.
///
/// Brackets inside comments and strings do not count, as in the grammar: a
/// string ends at its closing quote or at the end of its line.
pub fn check_nesting(source: &str) -> Option<SyntaxError> {
    let mut depth = 0usize;
    for (i, bracket) in brackets(source) {
        match bracket {
            b'(' | b'[' | b'{' => {
                depth += 1;
                if depth > MAX_NESTING {
                    return Some(SyntaxError::NestingTooDeep {
                        limit: MAX_NESTING,
                        span: Span::new(i, i + 1),
                    });
                }
            }
            _ => depth = depth.saturating_sub(1),
        }
    }
    None
}

/// The brackets of `source` (`(`, `)`, `[`, `]`, `{`, `}`) with their byte
/// offsets, outside comments and strings, as in the grammar: a string ends at
/// its closing quote or at the end of its line.
pub(super) fn brackets(source: &str) -> impl Iterator<Item = (usize, u8)> + '_ {
    let bytes = source.as_bytes();
    let mut i = 0;
    std::iter::from_fn(move || {
        while i < bytes.len() {
            let at = i;
            match bytes[i] {
                b'(' | b')' | b'[' | b']' | b'{' | b'}' => {
                    i += 1;
                    return Some((at, bytes[at]));
                }
                b'/' if bytes.get(i + 1) == Some(&b'/') => {
                    i = find(bytes, i + 2, b"\n").unwrap_or(bytes.len());
                    continue;
                }
                b'/' if bytes.get(i + 1) == Some(&b'*') => {
                    i = find(bytes, i + 2, b"*/").map_or(bytes.len(), |end| end + 2);
                    continue;
                }
                b'"' => {
                    i += 1;
                    while i < bytes.len() && !matches!(bytes[i], b'"' | b'\n' | b'\r') {
                        i += if bytes[i] == b'\\' { 2 } else { 1 };
                    }
                }
                _ => {}
            }
            i += 1;
        }
        None
    })
}

/// The first position at or after `from` where `needle` starts.
fn find(bytes: &[u8], from: usize, needle: &[u8]) -> Option<usize> {
    bytes
        .get(from..)?
        .windows(needle.len())
        .position(|w| w == needle)
        .map(|at| from + at)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn nested(depth: usize) -> String {
        format!(
            "part P = {}box(1, 1, 1){}",
            "(".repeat(depth),
            ")".repeat(depth)
        )
    }

    #[test]
    fn nesting_up_to_the_limit_passes_and_one_more_fails() {
        assert_eq!(check_nesting(&nested(MAX_NESTING - 1)), None);
        // With `box(`, 32 768 parentheses around it open one level more, in `box(`.
        let err = check_nesting(&nested(MAX_NESTING)).expect("257 levels");
        let at = "part P = ".len() + MAX_NESTING + "box".len();
        assert_eq!(
            err,
            SyntaxError::NestingTooDeep {
                limit: MAX_NESTING,
                span: Span::new(at, at + 1)
            }
        );
    }

    #[test]
    fn brackets_in_comments_and_strings_do_not_count() {
        let open = "(".repeat(MAX_NESTING + 1);
        for text in [
            format!("// {open}\npart P = box(1, 1, 1)"),
            format!("/* {open} */ part P = box(1, 1, 1)"),
            format!("program X on C {{ T \"{open}\\\"{open}\" {{ }} }}"),
        ] {
            assert_eq!(check_nesting(&text), None, "{text}");
        }
    }
}
