//! The names being resolved, each through the next (constants, frames): the
//! chain's length bounded, a cycle found in constant time per name.

use crate::sema::error::SemaError;
use crate::syntax::Span;
use std::collections::HashSet;

/// The longest chain of names, each defined through the next: every link is
/// a level of recursion (of under 2 KB; the phases have 512 MB).
pub(super) const MAX_CHAIN: usize = 32_768;

/// The names of one kind being resolved, innermost last.
pub(super) struct Chain {
    kind: &'static str,
    stack: Vec<String>,
    /// The stack as a set: it is searched only for a name on it (a cycle),
    /// so that a long chain is not quadratic.
    active: HashSet<String>,
}

impl Chain {
    pub fn new(kind: &'static str) -> Chain {
        Chain {
            kind,
            stack: Vec::new(),
            active: HashSet::new(),
        }
    }

    /// Start resolving `name`, used at `span`; or, past [`MAX_CHAIN`] (E0109)
    /// or for a name being resolved (E0106, with the cycle), the names that
    /// fail with it: the cycle's, none for a chain too long.
    pub fn enter(
        &mut self,
        name: &str,
        span: Span,
        errors: &mut Vec<SemaError>,
    ) -> Result<(), Vec<String>> {
        if self.stack.len() >= MAX_CHAIN {
            errors.push(SemaError::ChainTooLong {
                kind: self.kind,
                name: name.to_string(),
                limit: MAX_CHAIN,
                span,
            });
            return Err(Vec::new());
        }
        if self.active.contains(name) {
            let at = self.stack.iter().position(|s| s == name).unwrap_or(0);
            let cycle = self.stack[at..].to_vec();
            let path: Vec<&str> = cycle.iter().map(String::as_str).collect();
            errors.push(SemaError::cycle(self.kind, name, &path, span));
            return Err(cycle);
        }
        self.stack.push(name.to_string());
        self.active.insert(name.to_string());
        Ok(())
    }

    /// Done resolving the innermost name.
    pub fn leave(&mut self) {
        if let Some(name) = self.stack.pop() {
            self.active.remove(&name);
        }
    }
}
