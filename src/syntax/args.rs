//! The arguments of a primitive call, matched to its parameters.
//!
//! The grammar accepts any list of positional and named arguments, so that a
//! misspelt or missing argument gets a precise diagnostic here rather than a
//! bare "expected …" from the parser.

use super::ast::{Ident, PatternKind, Point3, Polygon, PrimitiveKind, Quantity, Span};
use super::error::SyntaxError;
use crate::suggest;

pub(crate) enum ArgValue {
    Quantity(Quantity),
    Polygon(Polygon),
    Point(Point3),
}

pub(crate) struct PrimitiveArgs {
    pub primitive_span: Span,
    pub call_span: Span,
    pub args: Vec<(Option<Ident>, ArgValue, Span)>,
}

/// What a parameter holds.
#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Length,
    Polygon,
    Point,
}

struct Param {
    name: &'static str,
    what: &'static str,
    kind: Kind,
}

const BOX: &[Param] = &[
    Param {
        name: "x",
        what: "size along x",
        kind: Kind::Length,
    },
    Param {
        name: "y",
        what: "size along y",
        kind: Kind::Length,
    },
    Param {
        name: "z",
        what: "size along z",
        kind: Kind::Length,
    },
];

const CYLINDER: &[Param] = &[
    Param {
        name: "r",
        what: "radius `r`",
        kind: Kind::Length,
    },
    Param {
        name: "h",
        what: "height `h`",
        kind: Kind::Length,
    },
];

const PRISM: &[Param] = &[
    Param {
        name: "points",
        what: "polygon",
        kind: Kind::Polygon,
    },
    Param {
        name: "h",
        what: "height `h`",
        kind: Kind::Length,
    },
];

const LINEAR: &[Param] = &[
    Param {
        name: "n",
        what: "number of copies `n`",
        kind: Kind::Length,
    },
    Param {
        name: "step",
        what: "step between copies",
        kind: Kind::Point,
    },
];

const POLAR: &[Param] = &[
    Param {
        name: "n",
        what: "number of copies `n`",
        kind: Kind::Length,
    },
    Param {
        name: "r",
        what: "radius `r`",
        kind: Kind::Length,
    },
];

fn usage(primitive: &str) -> &'static str {
    match primitive {
        "linear" => {
            "write `linear(SOLID, n: copies, step: (x, y, z))`, e.g. `linear(Hole, n: 4, step: (40, 0, 0))`"
        }
        "polar" => "write `polar(SOLID, n: copies, r: radius)`, e.g. `polar(Hole, n: 6, r: 40)`",
        "box" => "write `box(x, y, z)`, e.g. `box(40, 40, 20)`",
        "cylinder" => "write `cylinder(r: radius, h: height)`, e.g. `cylinder(r: 5, h: 10)`",
        _ => {
            "write `prism([(x, y), …], h: height)`, e.g. `prism([(0, 0), (40, 0), (0, 30)], h: 10)`"
        }
    }
}

fn expected(primitive: &str) -> &'static str {
    match primitive {
        "box" => "three sizes",
        "cylinder" => "a radius `r` and a height `h`",
        "linear" => "a number of copies `n` and a `step`",
        "polar" => "a number of copies `n` and a radius `r`",
        _ => "a polygon and a height `h`",
    }
}

impl PrimitiveArgs {
    pub fn into_box(self) -> Result<PrimitiveKind, Vec<SyntaxError>> {
        let [x, y, z] = self.bind("box", BOX)?;
        Ok(PrimitiveKind::Box {
            size: [x.quantity(), y.quantity(), z.quantity()],
        })
    }

    pub fn into_cylinder(self) -> Result<PrimitiveKind, Vec<SyntaxError>> {
        let [r, h] = self.bind("cylinder", CYLINDER)?;
        Ok(PrimitiveKind::Cylinder {
            radius: r.quantity(),
            height: h.quantity(),
        })
    }

    pub fn into_prism(self) -> Result<PrimitiveKind, Vec<SyntaxError>> {
        let [points, h] = self.bind("prism", PRISM)?;
        Ok(PrimitiveKind::Prism {
            polygon: points.polygon(),
            height: h.quantity(),
        })
    }

    /// A pattern's count and kind (its solid is not an argument here).
    pub fn into_pattern(self, linear: bool) -> Result<(Quantity, PatternKind), Vec<SyntaxError>> {
        if linear {
            let [n, step] = self.bind("linear", LINEAR)?;
            Ok((n.quantity(), PatternKind::Linear { step: step.point() }))
        } else {
            let [n, r] = self.bind("polar", POLAR)?;
            Ok((
                n.quantity(),
                PatternKind::Polar {
                    radius: r.quantity(),
                },
            ))
        }
    }

    /// Match positional arguments in order and named ones by name.
    fn bind<const N: usize>(
        self,
        primitive: &'static str,
        params: &[Param],
    ) -> Result<[ArgValue; N], Vec<SyntaxError>> {
        let mut slots: Vec<Option<(ArgValue, Span)>> = (0..N).map(|_| None).collect();
        let mut errors = Vec::new();
        // A misspelt name or a value of the wrong kind is the likely cause of
        // a missing argument: report it, not the absence as well.
        let mut explained = false;
        let mut next_positional = 0;
        for (label, value, span) in self.args {
            let index = match &label {
                Some(label) => match params.iter().position(|p| p.name == label.name) {
                    Some(i) => i,
                    None => {
                        let names = params.iter().map(|p| p.name);
                        let help = match suggest::closest(&label.name, names) {
                            Some(s) => format!("did you mean `{s}`? {}", usage(primitive)),
                            None => usage(primitive).to_string(),
                        };
                        errors.push(SyntaxError::UnknownArgument {
                            primitive,
                            name: label.name.clone(),
                            span: label.span,
                            help,
                        });
                        explained = true;
                        continue;
                    }
                },
                None => {
                    next_positional += 1;
                    next_positional - 1
                }
            };
            let Some(param) = params.get(index) else {
                errors.push(SyntaxError::UnexpectedArgument {
                    primitive,
                    expected: expected(primitive),
                    span,
                    help: usage(primitive).to_string(),
                });
                continue;
            };
            let kind = match value {
                ArgValue::Quantity(_) => Kind::Length,
                ArgValue::Polygon(_) => Kind::Polygon,
                ArgValue::Point(_) => Kind::Point,
            };
            if kind != param.kind {
                errors.push(SyntaxError::UnexpectedArgument {
                    primitive,
                    expected: expected(primitive),
                    span,
                    help: format!("the {} goes here; {}", param.what, usage(primitive)),
                });
                explained = true;
                continue;
            }
            if let Some((_, first)) = &slots[index] {
                errors.push(SyntaxError::DuplicateArgument {
                    name: param.name.to_string(),
                    span,
                    first: *first,
                });
                continue;
            }
            slots[index] = Some((value, span));
        }
        for (slot, param) in slots.iter().zip(params) {
            if slot.is_none() && !explained {
                errors.push(SyntaxError::MissingArgument {
                    primitive,
                    what: param.what,
                    span: self.primitive_span.to(self.call_span),
                    help: usage(primitive).to_string(),
                });
            }
        }
        if !errors.is_empty() {
            return Err(errors);
        }
        let values: Vec<ArgValue> = slots.into_iter().flatten().map(|(v, _)| v).collect();
        values
            .try_into()
            .map_err(|_| vec![SyntaxError::malformed("argument count", self.call_span)])
    }
}

impl ArgValue {
    fn quantity(self) -> Quantity {
        match self {
            ArgValue::Quantity(q) => q,
            ArgValue::Polygon(p) => Quantity::literal(0.0, None, p.span),
            ArgValue::Point(p) => Quantity::literal(0.0, None, p.span),
        }
    }

    fn point(self) -> Point3 {
        match self {
            ArgValue::Point(p) => p,
            ArgValue::Quantity(q) => Point3 {
                coords: std::array::from_fn(|_| Quantity::literal(0.0, None, q.span)),
                span: q.span,
            },
            ArgValue::Polygon(p) => Point3 {
                coords: std::array::from_fn(|_| Quantity::literal(0.0, None, p.span)),
                span: p.span,
            },
        }
    }

    fn polygon(self) -> Polygon {
        match self {
            ArgValue::Polygon(p) => p,
            ArgValue::Quantity(q) => Polygon {
                points: Vec::new(),
                span: q.span,
            },
            ArgValue::Point(p) => Polygon {
                points: Vec::new(),
                span: p.span,
            },
        }
    }
}
