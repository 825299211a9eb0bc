//! Patterns: `linear(S, n: 4, step: (40, 0, 0))` and `polar(S, n: 6, r: 40)`
//! made the union of their copies, in the solid's own units.
//!
//! Copy `k` (from 0) of a linear pattern is the solid moved by `k` steps; of a
//! polar one, the solid moved `r` along x and turned by `k · 360°/n` about z.
//! The first copy is the solid itself (or moved by `r`), exactly. The union
//! is balanced, so that a pattern of a thousand copies is ten levels deep.

use crate::sema::error::SemaError;
use crate::sema::solids::MAX_EXPANDED_NODES;
use crate::syntax::Span;
use crate::syntax::ast::{
    Axis, BaseUnit, BoolOp, Csg, CsgKind, Dim, PatternKind, Point3, Quantity, Transform,
    TransformKind, Unit,
};
use crate::syntax::printer;

/// The most copies a pattern makes.
pub const MAX_COPIES: usize = 1_000;

/// Expand every pattern in `csg`, innermost first.
pub(super) fn expand(csg: &mut Csg, errors: &mut Vec<SemaError>) {
    match &mut csg.kind {
        CsgKind::Primitive(_) | CsgKind::Ref(_) | CsgKind::Mesh(_) => {}
        CsgKind::Boolean { lhs, rhs, .. } => {
            expand(lhs, errors);
            expand(rhs, errors);
        }
        CsgKind::Transformed { solid, .. } => expand(solid, errors),
        CsgKind::Pattern(p) => {
            expand(&mut p.solid, errors);
            let span = csg.span;
            // A pattern past the size of a solid is refused before it is built.
            let n = count(&p.count, errors).filter(|&n| {
                let total = nodes(&p.solid).saturating_mul(n as u64 + 2);
                let fits = total <= MAX_EXPANDED_NODES;
                if !fits {
                    errors.push(SemaError::SolidTooLarge {
                        nodes: total,
                        limit: MAX_EXPANDED_NODES,
                        span,
                    });
                }
                fits
            });
            let copies = match n {
                Some(n) => (0..n)
                    .map(|k| copy(&p.solid, &p.kind, k, n, span))
                    .collect(),
                // Reported: the solid once stands for the pattern.
                None => vec![(*p.solid).clone()],
            };
            *csg = union(copies, span);
        }
    }
}

/// The nodes of a tree as written (a named solid counts one).
fn nodes(c: &Csg) -> u64 {
    match &c.kind {
        CsgKind::Primitive(_) | CsgKind::Ref(_) | CsgKind::Mesh(_) => 1,
        CsgKind::Boolean { lhs, rhs, .. } => 1 + nodes(lhs) + nodes(rhs),
        CsgKind::Transformed { solid, .. } => 1 + nodes(solid),
        CsgKind::Pattern(p) => 1 + nodes(&p.solid),
    }
}

/// `n`: a whole number of copies, 1 to [`MAX_COPIES`].
fn count(q: &Quantity, errors: &mut Vec<SemaError>) -> Option<usize> {
    if q.value.is_nan() {
        return None;
    }
    if let Some(unit) = q.unit {
        errors.push(SemaError::WrongDimension {
            expected: "a number of copies".into(),
            found: format!("a quantity in `{unit}`"),
            span: q.span,
            help: "`n` counts the copies: a bare whole number, e.g. `n: 6`".into(),
        });
        return None;
    }
    let whole = q.value.fract() == 0.0 && (1.0..=MAX_COPIES as f64).contains(&q.value);
    if !whole {
        errors.push(SemaError::OutOfRange {
            what: "a pattern's number of copies".into(),
            bound: "a whole number from 1 to 1000",
            value: printer::quantity(q),
            span: q.span,
            help: "`n` counts the copies, the first of them the solid itself".into(),
        });
        return None;
    }
    Some(q.value as usize)
}

/// Copy `k` of `n`.
fn copy(solid: &Csg, kind: &PatternKind, k: usize, n: usize, span: Span) -> Csg {
    let placed = |solid: Csg, kind: TransformKind| Csg {
        kind: CsgKind::Transformed {
            solid: Box::new(solid),
            transform: Transform { kind, span },
        },
        span,
    };
    match kind {
        PatternKind::Linear { .. } if k == 0 => solid.clone(),
        PatternKind::Linear { step } => {
            let moved = Point3 {
                coords: step
                    .coords
                    .each_ref()
                    .map(|q| Quantity::literal(q.value * k as f64, q.unit, q.span)),
                span,
            };
            placed(solid.clone(), TransformKind::Translate(moved))
        }
        PatternKind::Polar { radius } => {
            let zero = || Quantity::literal(0.0, None, span);
            let out = Point3 {
                coords: [radius.clone(), zero(), zero()],
                span,
            };
            let moved = placed(solid.clone(), TransformKind::Translate(out));
            if k == 0 {
                return moved;
            }
            let degrees = Unit {
                base: BaseUnit::Degree,
                per_second: 0,
            };
            let angle = Quantity::literal(360.0 * k as f64 / n as f64, Some(degrees), span);
            let axis = Axis {
                dim: Dim::Z,
                negative: false,
                span,
            };
            placed(moved, TransformKind::Rotate { axis, angle })
        }
    }
}

/// The union of the copies (at least one), as a balanced tree.
fn union(mut copies: Vec<Csg>, span: Span) -> Csg {
    while copies.len() > 1 {
        let mut paired = Vec::with_capacity(copies.len().div_ceil(2));
        let mut rest = copies.into_iter();
        while let Some(lhs) = rest.next() {
            paired.push(match rest.next() {
                Some(rhs) => Csg {
                    kind: CsgKind::Boolean {
                        op: BoolOp::Union,
                        lhs: Box::new(lhs),
                        rhs: Box::new(rhs),
                    },
                    span,
                },
                None => lhs,
            });
        }
        copies = paired;
    }
    copies.pop().unwrap_or(Csg {
        kind: CsgKind::Ref(crate::syntax::ast::Ident {
            name: String::new(),
            span,
        }),
        span,
    })
}

#[cfg(test)]
mod tests {
    use crate::syntax::{eq_ignoring_spans, parse};

    /// The model of a file with the one part `P` (no program: the parts'
    /// solids alone).
    fn solid(part: &str) -> crate::sema::model::Solid {
        let text = format!("units mm deg\nsolid H = cylinder(r: 4, h: 10)\npart P = {part}\n");
        let ast = parse(&text).expect("parses");
        let mut errors = Vec::new();
        let units = crate::sema::units::Units::from_decl(ast.units.as_ref(), &mut errors);
        let core = super::super::elaborate(&ast, &units, &mut errors);
        assert!(errors.is_empty(), "{errors:?}");
        let crate::syntax::ast::Item::Part(p) = &core.items[1] else {
            panic!("the part")
        };
        let printed = crate::syntax::printer::print_csg(&p.body);
        let reparsed = parse(&format!("part P = {printed}\n")).expect("reparses");
        let crate::syntax::ast::Item::Part(q) = &reparsed.items[0] else {
            panic!("the part")
        };
        // The elaborated tree is one the language can write.
        assert!(eq_ignoring_spans(&p.body, &q.body), "{printed}");
        let mut resolver = crate::sema::solids::Solids::new(
            [(
                "H",
                ast.items
                    .iter()
                    .find_map(|i| match i {
                        crate::syntax::ast::Item::Solid(s) => Some(s),
                        _ => None,
                    })
                    .expect("H"),
            )]
            .into_iter()
            .collect(),
            vec!["P"],
            &units,
            None,
        );
        resolver.resolve(&p.body, &mut errors).expect("resolves")
    }

    #[test]
    fn a_polar_pattern_is_its_copies_on_the_circle() {
        let pattern = solid("polar(H, n: 4, r: 40)");
        let written = solid(
            "H @ translate(40, 0, 0) + H @ translate(40, 0, 0) @ rotate(z: 90 deg) + (H @ translate(40, 0, 0) @ rotate(z: 180 deg) + H @ translate(40, 0, 0) @ rotate(z: 270 deg))",
        );
        assert!(eq_ignoring_spans(&pattern, &written));
    }

    #[test]
    fn a_linear_pattern_steps_from_the_solid_itself() {
        let pattern = solid("linear(H, n: 3, step: (25, 0, 5 mm))");
        let written = solid("H + H @ translate(25, 0, 5 mm) + H @ translate(50, 0, 10 mm)");
        assert!(eq_ignoring_spans(&pattern, &written));
    }
}
