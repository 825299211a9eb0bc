//! Walking pest pairs: the children of a pair that carry meaning, taken in
//! order, with a "malformed tree" error when the grammar and the builder
//! disagree.

use super::error::SyntaxError;
use super::grammar::{Rule, is_trivia};
use super::span::Span;
use pest::iterators::{Pair, Pairs};

type Result<T> = std::result::Result<T, SyntaxError>;

/// The children of a pair that carry meaning: comments and keywords dropped.
pub(crate) fn kids(pair: Pair<'_, Rule>) -> Children<'_> {
    Children {
        span: pair.as_span().into(),
        rule: pair.as_rule(),
        inner: pair.into_inner(),
    }
}

pub(crate) struct Children<'i> {
    span: Span,
    rule: Rule,
    inner: Pairs<'i, Rule>,
}

impl<'i> Iterator for Children<'i> {
    type Item = Pair<'i, Rule>;

    fn next(&mut self) -> Option<Pair<'i, Rule>> {
        self.inner.by_ref().find(|p| !is_trivia(p.as_rule()))
    }
}

impl<'i> Children<'i> {
    /// The next child, which must follow the rule `rule`.
    pub(crate) fn expect(&mut self, rule: Rule) -> Result<Pair<'i, Rule>> {
        match self.next() {
            Some(p) if p.as_rule() == rule => Ok(p),
            Some(p) => Err(SyntaxError::malformed(
                format!(
                    "{:?} where {:?} was expected in {:?}",
                    p.as_rule(),
                    rule,
                    self.rule
                ),
                p.as_span().into(),
            )),
            None => Err(SyntaxError::malformed(
                format!("missing {:?} in {:?}", rule, self.rule),
                self.span,
            )),
        }
    }

    /// The next child if it follows the rule `rule`.
    pub(crate) fn optional(&mut self, rule: Rule) -> Option<Pair<'i, Rule>> {
        let mut peek = self.inner.clone();
        let next = peek.find(|p| !is_trivia(p.as_rule()))?;
        if next.as_rule() == rule {
            self.inner = peek;
            Some(next)
        } else {
            None
        }
    }
}

pub(crate) fn unexpected(pair: &Pair<'_, Rule>, context: &str) -> SyntaxError {
    SyntaxError::malformed(
        format!("unexpected {:?} in {context}", pair.as_rule()),
        pair.as_span().into(),
    )
}
