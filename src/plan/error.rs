//! Planning diagnostics (`asmc::E04xx`).

use crate::syntax::Span;
use miette::Diagnostic;
use thiserror::Error;

#[derive(Clone, Debug, Diagnostic, Error, PartialEq)]
pub enum PlanError {
    #[error("the taught order is not feasible: `{earlier}` is in the way of `{later}`")]
    #[diagnostic(code(asmc::E0401))]
    TaughtOrderInfeasible {
        earlier: String,
        later: String,
        #[label("`{later}` cannot reach its pose along {along}: `{earlier}` is placed already")]
        span: Span,
        along: String,
        #[help]
        help: String,
    },

    #[error("interlocked parts: {cycle}")]
    #[diagnostic(
        code(asmc::E0402),
        help(
            "each part blocks the other's insertion, so neither can go first; change an insertion direction (`along`) or split a part"
        )
    )]
    Interlocked {
        cycle: String,
        #[label("placed here")]
        span: Span,
        #[label("and here")]
        other: Span,
    },

    #[error(
        "the feasible sequences are not counted: a group of {parts} connected parts has more than {limit} partial assemblies of one size"
    )]
    #[diagnostic(
        code(asmc::W0403),
        severity(Warning),
        help(
            "the precedence order is too loose to count exactly; the plan goes on without the count: list a window with `--sequences --limit N`, or re-program with `resequence --limit N` (no `--skip`, which needs the count)"
        )
    )]
    TooManyDownsets {
        parts: usize,
        limit: usize,
        #[label("in this program")]
        span: Span,
    },

    #[error("the program has {parts} parts; the planner takes at most {limit}")]
    #[diagnostic(
        code(asmc::E0404),
        help(
            "the intersection and precedence matrices have a cell for every pair of parts ({parts} × {parts}); plan sub-assemblies of at most {limit} parts in files of their own"
        )
    )]
    TooManyParts {
        parts: usize,
        limit: usize,
        #[label("{parts} tasks")]
        span: Span,
    },

    #[error(
        "the precedence constraints do not fit: {entries} entries for the last {rows} parts, the planner keeps at most {limit}"
    )]
    #[diagnostic(
        code(asmc::E0405),
        help(
            "the planner stores, for each part, the later parts it must precede as runs of consecutive tasks; parts in the same place taught in turn with others (two towers taught a part of each at a time) break these runs apart: teach each stack's parts one after the other, or plan sub-assemblies in files of their own"
        )
    )]
    TooManyPrecedences {
        entries: usize,
        rows: usize,
        limit: usize,
        #[label("in this program")]
        span: Span,
    },
}
