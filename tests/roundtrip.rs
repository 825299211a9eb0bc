//! The printer's laws: `parse(print(ast)) == ast` (spans aside) for every
//! example and for generated trees, and `fmt` is idempotent.

use asmc::syntax::ast::*;
use asmc::syntax::{eq_ignoring_spans, parse, print};
use proptest::prelude::*;

const EXAMPLES: [&str; 5] = [
    "sample4.asm",
    "random8.asm",
    "best7.asm",
    "worst7.asm",
    "pendulum.asm",
];

fn example(name: &str) -> String {
    let path = format!("{}/examples/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[test]
fn examples_are_canonical_and_round_trip() {
    for name in EXAMPLES {
        let text = example(name);
        let ast = parse(&text).unwrap_or_else(|e| panic!("{name}: {e:?}"));
        let printed = print(&ast);
        assert_eq!(printed, text, "{name} is not in canonical form");
        let again = parse(&printed).expect("reparses");
        assert!(
            eq_ignoring_spans(&again, &ast),
            "{name}: {again:#?}\nis not\n{ast:#?}"
        );
    }
}

#[test]
fn examples_keep_every_comment() {
    for name in EXAMPLES {
        let text = example(name);
        let comments = text
            .lines()
            .filter(|l| l.trim_start().starts_with("//"))
            .count();
        let printed = print(&parse(&text).expect("parses"));
        let kept = printed
            .lines()
            .filter(|l| l.trim_start().starts_with("//"))
            .count();
        assert_eq!(kept, comments, "{name}");
    }
}

#[test]
fn pendulum_has_nine_parts_and_nine_tasks() {
    let ast = parse(&example("pendulum.asm")).expect("parses");
    let parts = ast
        .items
        .iter()
        .filter(|i| matches!(i, Item::Part(_)))
        .count();
    let tasks: usize = ast
        .items
        .iter()
        .map(|i| match i {
            Item::Program(p) => p.tasks.len(),
            _ => 0,
        })
        .sum();
    assert_eq!(parts, 9);
    assert_eq!(tasks, 9);
}

#[test]
fn messy_layout_formats_to_canonical_and_is_idempotent() {
    let messy = "units   mm\tdeg\n\
        part A=box( 1,2 ,3)// a box\n\
        /* lead */ part B = (A + box(1,1,1)) @ translate(1,0,0) & A - A\n\
        program P on C { T1 \"a \\\"q\\\"\" { pick A move A via (1,2,3),(4,5,6) to (7,8,9) yaw 90 deg linear\n\
        place A on B, C at (0,0,0) along -x with compliance } }\n";
    let once = print(&parse(messy).expect("parses"));
    let expected = "units mm deg\n\
        \n\
        part A = box(1, 2, 3) // a box\n\
        /* lead */\n\
        part B = (A + box(1, 1, 1)) @ translate(1, 0, 0) & A - A\n\
        \n\
        program P on C {\n\
        \x20 T1 \"a \\\"q\\\"\" {\n\
        \x20   pick A\n\
        \x20   move A via (1, 2, 3), (4, 5, 6) to (7, 8, 9) yaw 90 deg linear\n\
        \x20   place A on B, C at (0, 0, 0) along -x with compliance\n\
        \x20 }\n\
        }\n";
    assert_eq!(once, expected);
    assert_eq!(print(&parse(&once).expect("reparses")), once);
}

#[test]
fn precedence_survives_printing() {
    // `&` binds tighter than `-`; `@` binds tightest; `-` is left-associative.
    let ast = parse("part X = A - B & C @ translate(1, 2, 3) - (D - E)").expect("parses");
    let Item::Part(part) = &ast.items[0] else {
        panic!("a part")
    };
    let CsgKind::Boolean { op, lhs, rhs } = &part.body.kind else {
        panic!("a boolean")
    };
    assert_eq!(*op, BoolOp::Difference);
    assert!(matches!(
        &rhs.kind,
        CsgKind::Boolean {
            op: BoolOp::Difference,
            ..
        }
    ));
    let CsgKind::Boolean { op, rhs: inner, .. } = &lhs.kind else {
        panic!("a boolean")
    };
    assert_eq!(*op, BoolOp::Difference);
    assert!(matches!(
        &inner.kind,
        CsgKind::Boolean {
            op: BoolOp::Intersection,
            ..
        }
    ));
    assert_eq!(
        print(&ast),
        "part X = A - B & C @ translate(1, 2, 3) - (D - E)\n"
    );
}

// ───────────────────────── generated trees ─────────────────────────

const S: Span = Span::SYNTHETIC;

fn name() -> BoxedStrategy<Ident> {
    // Upper-case initials never collide with the (lower-case) keywords.
    "[A-Z][A-Za-z0-9_]{0,5}"
        .prop_map(|name| Ident { name, span: S })
        .boxed()
}

fn unit() -> BoxedStrategy<Option<Unit>> {
    let base = prop_oneof![
        Just(BaseUnit::Millimetre),
        Just(BaseUnit::Centimetre),
        Just(BaseUnit::Metre),
        Just(BaseUnit::Degree),
        Just(BaseUnit::Radian),
        Just(BaseUnit::Second),
        Just(BaseUnit::Millisecond),
    ];
    prop::option::of((base, 0u8..4).prop_map(|(base, per_second)| Unit { base, per_second }))
        .boxed()
}

fn number() -> BoxedStrategy<f64> {
    prop_oneof![
        (-2000i32..2000).prop_map(f64::from),
        (-100_000i32..100_000).prop_map(|v| f64::from(v) / 1000.0),
        any::<f64>().prop_filter("finite", |v| v.is_finite()),
    ]
    .boxed()
}

/// An arithmetic expression of numbers, constants and calls, as deep as 4.
fn expr() -> BoxedStrategy<Expr> {
    let leaf = prop_oneof![
        (number(), unit()).prop_map(|(value, unit)| ExprKind::Number { value, unit }),
        name().prop_map(ExprKind::Name),
    ]
    .prop_map(|kind| Expr { kind, span: S });
    leaf.prop_recursive(4, 16, 3, |inner| {
        let op = prop_oneof![
            Just(ArithOp::Add),
            Just(ArithOp::Sub),
            Just(ArithOp::Mul),
            Just(ArithOp::Div)
        ];
        prop_oneof![
            inner.clone().prop_map(|e| ExprKind::Neg(Box::new(e))),
            (op, inner.clone(), inner.clone()).prop_map(|(op, lhs, rhs)| ExprKind::Binary {
                op,
                lhs: Box::new(lhs),
                rhs: Box::new(rhs),
            }),
            (name(), prop::collection::vec(inner, 1..3))
                .prop_map(|(function, args)| ExprKind::Call { function, args }),
        ]
        .prop_map(|kind| Expr { kind, span: S })
    })
    .boxed()
}

/// A literal, or (one time in four) an expression, as the parser keeps it.
fn quantity() -> BoxedStrategy<Quantity> {
    prop_oneof![
        3 => (number(), unit()).prop_map(|(value, unit)| Quantity::literal(value, unit, S)),
        1 => expr().prop_map(|e| match e.kind {
            ExprKind::Number { value, unit } => Quantity::literal(value, unit, S),
            _ => Quantity {
                value: 0.0,
                unit: None,
                span: S,
                expr: Some(std::sync::Arc::new(e)),
            },
        }),
    ]
    .boxed()
}

fn point3() -> BoxedStrategy<Point3> {
    [quantity(), quantity(), quantity()]
        .prop_map(|coords| Point3 { coords, span: S })
        .boxed()
}

fn pose() -> BoxedStrategy<Pose> {
    (
        point3(),
        prop::option::of(quantity()),
        prop::option::of(name()),
    )
        .prop_map(|(position, yaw, frame)| Pose {
            position,
            yaw,
            frame,
            span: S,
        })
        .boxed()
}

fn axis() -> BoxedStrategy<Axis> {
    (
        prop_oneof![Just(Dim::X), Just(Dim::Y), Just(Dim::Z)],
        any::<bool>(),
    )
        .prop_map(|(dim, negative)| Axis {
            dim,
            negative,
            span: S,
        })
        .boxed()
}

fn range() -> BoxedStrategy<Range> {
    (quantity(), quantity())
        .prop_map(|(lo, hi)| Range { lo, hi, span: S })
        .boxed()
}

fn comment_text() -> BoxedStrategy<String> {
    prop_oneof![
        "[ -~]{0,12}".prop_map(|t| format!("//{t}")),
        "[ -)+-~]{0,12}".prop_map(|t| format!("/*{t}*/")),
    ]
    .prop_map(|t| t.trim_end().to_string())
    .boxed()
}

fn comments() -> BoxedStrategy<Comments> {
    let comment = || comment_text().prop_map(|text| Comment { text, span: S });
    let leading = prop::collection::vec(comment(), 0..2);
    // On one line: block comments, then at most one line comment, last.
    let trailing = (
        prop::collection::vec("[ -)+-~]{0,8}".prop_map(|t| format!("/*{t}*/")), 0..2),
        prop::option::of("[ -~]{0,8}".prop_map(|t| format!("//{t}"))),
    )
        .prop_map(|(blocks, line)| {
            blocks
                .into_iter()
                .chain(line)
                .map(|t| Comment {
                    text: t.trim_end().to_string(),
                    span: S,
                })
                .collect()
        });
    prop_oneof![
        3 => Just(Comments::default()),
        1 => (leading, trailing).prop_map(|(leading, trailing)| Comments { leading, trailing }),
    ]
    .boxed()
}

fn primitive() -> BoxedStrategy<Primitive> {
    prop_oneof![
        [quantity(), quantity(), quantity()].prop_map(|size| PrimitiveKind::Box { size }),
        (quantity(), quantity())
            .prop_map(|(radius, height)| PrimitiveKind::Cylinder { radius, height }),
        (
            prop::collection::vec(
                [quantity(), quantity()].prop_map(|coords| Point2 { coords, span: S }),
                1..5
            ),
            quantity()
        )
            .prop_map(|(points, height)| PrimitiveKind::Prism {
                polygon: Polygon { points, span: S },
                height,
            }),
    ]
    .prop_map(|kind| Primitive { kind, span: S })
    .boxed()
}

fn csg() -> BoxedStrategy<Csg> {
    let leaf = prop_oneof![
        primitive().prop_map(CsgKind::Primitive),
        name().prop_map(CsgKind::Ref),
    ]
    .prop_map(|kind| Csg { kind, span: S });
    leaf.prop_recursive(4, 24, 2, |inner| {
        let op = prop_oneof![
            Just(BoolOp::Union),
            Just(BoolOp::Difference),
            Just(BoolOp::Intersection)
        ];
        let transform = prop_oneof![
            point3().prop_map(TransformKind::Translate),
            (axis(), quantity()).prop_map(|(axis, angle)| TransformKind::Rotate { axis, angle }),
        ]
        .prop_map(|kind| Transform { kind, span: S });
        prop_oneof![
            (op, inner.clone(), inner.clone()).prop_map(|(op, lhs, rhs)| CsgKind::Boolean {
                op,
                lhs: Box::new(lhs),
                rhs: Box::new(rhs),
            }),
            (inner.clone(), transform).prop_map(|(solid, transform)| CsgKind::Transformed {
                solid: Box::new(solid),
                transform,
            }),
            (
                inner,
                quantity(),
                prop_oneof![
                    point3().prop_map(|step| PatternKind::Linear { step }),
                    quantity().prop_map(|radius| PatternKind::Polar { radius }),
                ]
            )
                .prop_map(|(solid, count, kind)| CsgKind::Pattern(Pattern {
                    kind,
                    solid: Box::new(solid),
                    count,
                })),
        ]
        .prop_map(|kind| Csg { kind, span: S })
    })
    .boxed()
}

fn joint() -> BoxedStrategy<Joint> {
    let prop = prop_oneof![
        range().prop_map(JointProp::Range),
        (
            prop_oneof![
                Just(LimitKind::Velocity),
                Just(LimitKind::Acceleration),
                Just(LimitKind::Jerk)
            ],
            quantity()
        )
            .prop_map(|(kind, value)| JointProp::Limit {
                kind,
                value,
                span: S
            }),
        (
            prop_oneof![
                Just("a"),
                Just("alpha"),
                Just("d"),
                Just("theta"),
                Just("zero")
            ],
            quantity()
        )
            .prop_map(|(name, value)| JointProp::Param {
                name: Ident {
                    name: name.to_string(),
                    span: S
                },
                value
            }),
    ];
    let axis = prop_oneof![
        axis().prop_map(JointAxis::Axis),
        point3().prop_map(JointAxis::Vector)
    ];
    let origin = prop::option::of((point3(), prop::option::of(point3())));
    (
        name(),
        prop::option::of(prop_oneof![
            Just(JointKind::Revolute),
            Just(JointKind::Prismatic)
        ]),
        prop::option::of(axis),
        origin,
        prop::collection::vec(prop, 0..4),
    )
        .prop_map(|(name, kind, axis, origin, mut props)| {
            // Without a kind a joint is a list of limits, at least one.
            if kind.is_none() && props.is_empty() {
                props.push(JointProp::Range(Range {
                    lo: Quantity::literal(0.0, None, S),
                    hi: Quantity::literal(1.0, None, S),
                    span: S,
                }));
            }
            let with_kind = kind.is_some();
            Joint {
                name,
                kind: kind.map(|k| (k, S)),
                axis: if with_kind { axis } else { None },
                offset: origin
                    .as_ref()
                    .filter(|_| with_kind)
                    .map(|(p, _)| p.clone()),
                rpy: origin.and_then(|(_, r)| r).filter(|_| with_kind),
                props,
            }
        })
        .boxed()
}

fn robot() -> BoxedStrategy<Robot> {
    let limit = prop_oneof![
        Just(LimitKind::Velocity),
        Just(LimitKind::Acceleration),
        Just(LimitKind::Jerk)
    ];
    let member = prop_oneof![
        joint().prop_map(RobotMemberKind::Joint),
        (point3(), prop::option::of(point3()))
            .prop_map(|(at, rpy)| RobotMemberKind::Tool { at, rpy }),
        prop_oneof![
            name().prop_map(|n| n.name),
            "[ -~]{0,12}".prop_map(|s: String| s)
        ]
        .prop_map(|value| RobotMemberKind::Tip(StringLit { value, span: S })),
        prop::collection::vec((name(), name()), 1..3).prop_map(RobotMemberKind::Config),
    ];
    let member = (member, comments()).prop_map(|(kind, comments)| RobotMember {
        kind,
        span: S,
        comments,
    });
    let param =
        ((name(), quantity()), comments()).prop_map(|((name, value), comments)| RobotMember {
            kind: RobotMemberKind::Param { name, value },
            span: S,
            comments,
        });
    let default =
        ((limit, quantity()), comments()).prop_map(|((kind, value), comments)| RobotMember {
            kind: RobotMemberKind::Limit {
                kind,
                value,
                span: S,
            },
            span: S,
            comments,
        });
    let kind = prop_oneof![
        Just(RobotKind::Cylindrical),
        Just(RobotKind::Serial),
        prop::option::of(name()).prop_map(RobotKind::Dh),
        "[ -~]{0,12}".prop_map(|value| RobotKind::Urdf(StringLit { value, span: S })),
        name().prop_map(RobotKind::Library),
    ];
    (
        name(),
        kind,
        prop::option::of(pose()),
        prop::collection::vec(param, 0..2),
        prop::collection::vec(default, 0..2),
        prop::collection::vec(member, 0..4),
        inner_comments(),
    )
        .prop_map(
            |(name, kind, base, params, defaults, members, inner_comments)| Robot {
                name,
                kind,
                kind_span: S,
                base,
                // The dimensions come first, then the limits for every joint.
                members: params.into_iter().chain(defaults).chain(members).collect(),
                inner_comments,
            },
        )
        .boxed()
}

fn inner_comments() -> BoxedStrategy<Vec<Comment>> {
    prop::collection::vec(
        comment_text().prop_map(|text| Comment { text, span: S }),
        0..2,
    )
    .boxed()
}

fn member() -> BoxedStrategy<Member> {
    let gripper_prop = prop_oneof![
        range().prop_map(GripperProp::Opening),
        quantity().prop_map(GripperProp::Actuation),
        point3().prop_map(GripperProp::Body),
        point3().prop_map(GripperProp::Fingers),
        quantity().prop_map(GripperProp::Reach),
    ];
    let kind = prop_oneof![
        (name(), csg()).prop_map(|(name, body)| MemberKind::Table { name, body }),
        robot().prop_map(MemberKind::Robot),
        (name(), prop::collection::vec(gripper_prop, 0..3))
            .prop_map(|(name, props)| MemberKind::Gripper { name, props }),
        (name(), pose()).prop_map(|(part, pose)| MemberKind::Stock { part, pose }),
        prop::collection::vec(
            (name(), quantity()).prop_map(|(joint, value)| JointValue {
                joint,
                value,
                span: S
            }),
            1..4
        )
        .prop_map(|values| MemberKind::Home { values }),
        quantity().prop_map(|value| MemberKind::Clearance { value }),
    ];
    (kind, comments())
        .prop_map(|(kind, comments)| Member {
            kind,
            span: S,
            comments,
        })
        .boxed()
}

fn operation() -> BoxedStrategy<Operation> {
    let q = || prop::option::of(quantity());
    let direction = (
        prop_oneof![
            axis().prop_map(JointAxis::Axis),
            point3().prop_map(JointAxis::Vector)
        ],
        prop::option::of(name()),
    )
        .prop_map(|(dir, frame)| {
            Box::new(Direction {
                dir,
                frame,
                span: S,
            })
        });
    let kind = prop_oneof![
        (name(), q(), q(), q()).prop_map(|(part, approach, depart, speed)| OpKind::Pick {
            part,
            approach,
            depart,
            speed
        }),
        (
            name(),
            prop::collection::vec(point3(), 0..3),
            pose(),
            any::<bool>(),
            q(),
            q()
        )
            .prop_map(|(part, via, to, linear, blend, speed)| OpKind::Move {
                part,
                via,
                to,
                linear,
                blend,
                speed
            }),
        (name(), quantity(), axis(), q()).prop_map(|(part, angle, axis, speed)| OpKind::Rotate {
            part,
            angle,
            axis,
            speed
        }),
        (
            (name(), prop::collection::vec(name(), 1..4), pose()),
            (prop::option::of(direction), q(), any::<bool>(), q(), q())
        )
            .prop_map(
                |((part, supports, at), (along, from, compliance, depart, speed))| {
                    OpKind::Place {
                        part,
                        supports,
                        at,
                        along,
                        from,
                        compliance,
                        depart,
                        speed,
                    }
                }
            ),
    ];
    (kind, comments())
        .prop_map(|(kind, comments)| Operation {
            kind,
            span: S,
            comments,
        })
        .boxed()
}

fn task() -> BoxedStrategy<Task> {
    (
        name(),
        prop::option::of("[ -~\n\t]{0,16}".prop_map(|value| StringLit { value, span: S })),
        prop::collection::vec(operation(), 0..4),
        inner_comments(),
        comments(),
    )
        .prop_map(|(label, description, ops, inner_comments, comments)| Task {
            label,
            description,
            ops,
            inner_comments,
            span: S,
            comments,
        })
        .boxed()
}

fn item() -> BoxedStrategy<Item> {
    prop_oneof![
        (name(), quantity(), comments()).prop_map(|(name, value, comments)| Item::Const(
            ConstDecl {
                name,
                value,
                span: S,
                comments
            }
        )),
        (name(), pose(), comments()).prop_map(|(name, pose, comments)| Item::Frame(FrameDecl {
            name,
            pose,
            span: S,
            comments
        })),
        (name(), csg(), comments()).prop_map(|(name, body, comments)| Item::Solid(SolidDecl {
            name,
            body,
            span: S,
            comments
        })),
        (name(), csg(), comments()).prop_map(|(name, body, comments)| Item::Part(PartDecl {
            name,
            body,
            span: S,
            comments
        })),
        (
            name(),
            prop::collection::vec(member(), 0..5),
            inner_comments(),
            comments()
        )
            .prop_map(|(name, members, inner_comments, comments)| {
                Item::Workcell(Workcell {
                    name,
                    members,
                    inner_comments,
                    span: S,
                    comments,
                })
            }),
        (
            name(),
            name(),
            prop::option::of(quantity()),
            prop::collection::vec(task(), 0..4),
            inner_comments(),
            comments()
        )
            .prop_map(|(name, cell, blend, tasks, inner_comments, comments)| {
                Item::Program(Program {
                    name,
                    cell,
                    blend,
                    tasks,
                    inner_comments,
                    span: S,
                    comments,
                })
            }),
    ]
    .boxed()
}

fn file() -> BoxedStrategy<File> {
    let units = (prop::collection::vec(unit(), 1..3), comments()).prop_map(|(units, comments)| {
        let units: Vec<UnitName> = units
            .into_iter()
            .flatten()
            .map(|unit| UnitName { unit, span: S })
            .collect();
        (!units.is_empty()).then_some(UnitsDecl {
            units,
            span: S,
            comments,
        })
    });
    (units, prop::collection::vec(item(), 0..5), inner_comments())
        .prop_map(|(units, items, trailing_comments)| File {
            units,
            items,
            trailing_comments,
        })
        .boxed()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn parse_print_is_identity(ast in file()) {
        let text = print(&ast);
        let reparsed = parse(&text).map_err(|e| TestCaseError::fail(format!("{e:?}\n{text}")))?;
        prop_assert!(
            eq_ignoring_spans(&reparsed, &ast),
            "printed:\n{}\nreparsed: {:#?}\ngenerated: {:#?}", text, reparsed, ast
        );
        prop_assert_eq!(print(&reparsed), text);
    }
}
