//! Geometry diagnostics (`asmc::E02xx`): placements and stock poses that the
//! shapes contradict.

use crate::syntax::Span;
use miette::Diagnostic;
use thiserror::Error;

#[derive(Clone, Debug, Diagnostic, Error, PartialEq)]
pub enum GeomError {
    #[error("`{part}` is placed on `{support}`, but does not touch it: {measured}")]
    #[diagnostic(code(asmc::E0201))]
    SupportNotTouching {
        part: String,
        support: String,
        measured: String,
        #[label("`{support}` is not under `{part}` here")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("`{part}` also rests on `{support}`, which the `place` does not name")]
    #[diagnostic(code(asmc::E0202))]
    UnclaimedSupport {
        part: String,
        support: String,
        area: String,
        #[label("touches `{support}` over {area}")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("`{part}` rests on nothing: {measured}")]
    #[diagnostic(code(asmc::E0203))]
    Floating {
        part: String,
        measured: String,
        #[label("no face of `{part}` touches what is under it")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("`{part}` and `{other}` overlap by {volume} in their final poses")]
    #[diagnostic(
        code(asmc::E0204),
        help("two solids cannot share space: move one of them, or make room with a hole (`-`)")
    )]
    Interpenetrating {
        part: String,
        other: String,
        volume: String,
        #[label("`{part}` placed into `{other}`")]
        span: Span,
    },

    #[error("`{part}` is turned by {angle} about {axis}, which the geometry cannot represent")]
    #[diagnostic(
        code(asmc::E0205),
        help(
            "solids are stacks of vertical prisms: rotate about z by any angle, about x or y only by 180°; model the part upright instead"
        )
    )]
    UnsupportedRotation {
        part: String,
        angle: String,
        axis: &'static str,
        #[label("in this solid")]
        span: Span,
    },

    #[error("the solid of `{part}` is empty")]
    #[diagnostic(
        code(asmc::E0206),
        help("a difference or intersection removed everything; check the operands' positions")
    )]
    EmptySolid {
        part: String,
        #[label("no volume")]
        span: Span,
    },

    #[error(
        "the solid of `{part}` is too costly to build: its 2D Booleans pass over {limit} vertices"
    )]
    #[diagnostic(
        code(asmc::E0207),
        help(
            "each Boolean passes over the corners of both operands: a long chain of holes passes over the ones before it again and again; this part has {primitives} primitives; simplify it, or combine the holes first (`box(…) - (h1 + h2 + …)`)"
        )
    )]
    TooCostly {
        part: String,
        primitives: u64,
        limit: u64,
        #[label("{primitives} primitives")]
        span: Span,
    },

    #[error("the stock of `{part}` overlaps {other} by {volume}")]
    #[diagnostic(code(asmc::E0208))]
    StockOverlap {
        part: String,
        /// What it overlaps: ``the stock of `P1` ``, ``where `P1` is placed``, ``the table `Table` ``.
        other: String,
        volume: String,
        #[label("`{part}` waits here")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("the stock of `{part}` floats: its bottom is {gap} above `{table}`")]
    #[diagnostic(code(asmc::E0209))]
    StockFloats {
        part: String,
        table: String,
        gap: String,
        #[label("`{part}` waits here")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("the stock of `{part}` is off `{table}`: {measured}")]
    #[diagnostic(code(asmc::E0210))]
    StockOffTable {
        part: String,
        table: String,
        measured: String,
        #[label("`{part}` waits here")]
        span: Span,
        #[help]
        help: String,
    },
}
