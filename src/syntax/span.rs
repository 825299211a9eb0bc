//! Byte spans into the source text.

use std::fmt;

/// A half-open byte range `start..end` into the source a node was parsed from.
///
/// Two spans are equal when they cover the same bytes. Two trees that differ
/// only in where they were written are the same program: compare them with
/// [`eq_ignoring_spans`] (the printer's round trip `parse(print(ast)) == ast`).
#[derive(Clone, Copy, Default)]
pub struct Span {
    pub start: u32,
    pub end: u32,
}

impl Span {
    /// The span of nodes the compiler makes rather than parses.
    pub const SYNTHETIC: Span = Span {
        start: u32::MAX,
        end: u32::MAX,
    };

    pub fn new(start: usize, end: usize) -> Span {
        Span {
            start: clamp(start),
            end: clamp(end),
        }
    }

    /// Whether this node was made by the compiler, not read from a file.
    pub fn is_synthetic(self) -> bool {
        self.start == u32::MAX
    }

    /// The smallest span covering both.
    pub fn to(self, other: Span) -> Span {
        if self.is_synthetic() {
            return other;
        }
        if other.is_synthetic() {
            return self;
        }
        Span {
            start: self.start.min(other.start),
            end: self.end.max(other.end),
        }
    }

    pub fn len(self) -> usize {
        (self.end - self.start) as usize
    }

    pub fn is_empty(self) -> bool {
        self.start == self.end
    }
}

thread_local! {
    /// Set while [`eq_ignoring_spans`] compares, on its thread only.
    static IGNORING: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

impl PartialEq for Span {
    fn eq(&self, other: &Span) -> bool {
        (self.start == other.start && self.end == other.end) || IGNORING.with(|i| i.get())
    }
}

impl Eq for Span {}

/// By the bytes covered, as equality outside [`eq_ignoring_spans`].
impl std::hash::Hash for Span {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        (self.start, self.end).hash(state);
    }
}

/// `a == b` with every span inside them taken as equal: whether two trees
/// are the same program, wherever their nodes were written. (Nothing is
/// hashed meanwhile, so `Span`'s hash, by its bytes, stays consistent.)
pub fn eq_ignoring_spans<T: PartialEq + ?Sized>(a: &T, b: &T) -> bool {
    struct Restore(bool);
    impl Drop for Restore {
        fn drop(&mut self) {
            IGNORING.with(|i| i.set(self.0));
        }
    }
    let _restore = Restore(IGNORING.with(|i| i.replace(true)));
    a == b
}

fn clamp(offset: usize) -> u32 {
    u32::try_from(offset).unwrap_or(u32::MAX - 1)
}

impl fmt::Debug for Span {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_synthetic() {
            write!(f, "synthetic")
        } else {
            write!(f, "{}..{}", self.start, self.end)
        }
    }
}

impl From<Span> for miette::SourceSpan {
    fn from(span: Span) -> miette::SourceSpan {
        if span.is_synthetic() {
            return (0, 0).into();
        }
        (span.start as usize, span.len()).into()
    }
}

impl From<pest::Span<'_>> for Span {
    fn from(span: pest::Span<'_>) -> Span {
        Span::new(span.start(), span.end())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spans_are_equal_by_their_bytes_unless_ignored() {
        let (a, b) = (Span::new(3, 7), Span::new(10, 14));
        assert_ne!(a, b);
        assert_eq!(a, Span::new(3, 7));
        assert!(eq_ignoring_spans(&(a, 1), &(b, 1)));
        assert!(!eq_ignoring_spans(&(a, 1), &(b, 2)));
        // Only for the comparison: afterwards spans are compared again.
        assert_ne!(a, b);
    }
}
