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
        #[label("touches `{support}` {area}")]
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

    #[error("the table `{part}` is not a stack of upright prisms: {why}")]
    #[diagnostic(
        code(asmc::E0205),
        help(
            "the table is boxes, cylinders, extrusions and their Booleans, turned about z by any angle or about x or y by a half turn; a part may be turned any way, the table may not"
        )
    )]
    TableNotPrisms {
        part: String,
        why: String,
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

    #[error("the mesh {file} of `{part}` is not closed: {measured}")]
    #[diagnostic(code(asmc::E0211))]
    MeshNotClosed {
        part: String,
        file: String,
        measured: String,
        #[label("{label}")]
        span: Span,
        label: String,
        #[help]
        help: String,
    },

    #[error("the mesh {file} of `{part}` is not consistently oriented: {measured}")]
    #[diagnostic(code(asmc::E0212))]
    MeshMisoriented {
        part: String,
        file: String,
        measured: String,
        #[label("{label}")]
        span: Span,
        label: String,
        #[help]
        help: String,
    },

    #[error("the mesh {file} of `{part}` has a triangle without area: {measured}")]
    #[diagnostic(code(asmc::E0213))]
    MeshDegenerate {
        part: String,
        file: String,
        measured: String,
        #[label("{label}")]
        span: Span,
        label: String,
        #[help]
        help: String,
    },

    #[error(
        "the solid of `{part}` takes {operation} of a mesh or turned solid, which cannot be built"
    )]
    #[diagnostic(
        code(asmc::E0214),
        help(
            "a mesh, or a solid turned about x or y off a half turn, can be moved, turned and joined to others (`+`); cut its holes in the CAD model, or cut the solid before turning it (`(box(…) - cylinder(…)) @ rotate(x: 90)`)"
        )
    )]
    BodyBoolean {
        part: String,
        operation: &'static str,
        #[label("in this solid")]
        span: Span,
    },

    #[error("the solids joined in `{part}` overlap by {depth}")]
    #[diagnostic(
        code(asmc::E0215),
        help(
            "a union with a mesh or a turned solid joins solids that meet face to face; move them apart until they only touch, or make them one mesh"
        )
    )]
    UnionOverlap {
        part: String,
        depth: String,
        #[label("in this union")]
        span: Span,
    },

    #[error(
        "the mesh {file} of `{part}` has {triangles} triangles, too many to decompose into convex pieces (at most {limit})"
    )]
    #[diagnostic(
        code(asmc::E0216),
        help(
            "a mesh that is concave and has slanted faces is decomposed for its contacts, and the decomposition's time grows faster than its triangles; decimate the mesh in the CAD tool, split it into convex parts joined with `+`, or model the part upright (a mesh whose faces are horizontal or vertical, or a convex one, has no such limit)"
        )
    )]
    MeshTooLarge {
        part: String,
        file: String,
        triangles: usize,
        limit: usize,
        #[label("{triangles} triangles")]
        span: Span,
    },
}
