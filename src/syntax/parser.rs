//! pest → typed AST, in one pass: one function per grammar rule.
//!
//! No pest pair leaves `syntax`: the pest parser and its rules are in
//! `grammar.rs`, the walk over a pair's children in `children.rs`. A tree the
//! grammar cannot produce is a [`SyntaxError::Malformed`], never a panic.

use super::args::{ArgValue, PrimitiveArgs};
use super::ast::*;
use super::children::{Children, kids, unexpected};
use super::comments::CommentQueue;
use super::error::SyntaxError;
use super::grammar::{AsmParser, PRATT, Rule};
use super::limits::{self, MAX_CSG_DEPTH, MAX_EXPR_DEPTH};
use pest::Parser;
use pest::iterators::Pair;
use std::cell::RefCell;

/// Parse a whole file. Returns every syntax diagnostic found.
pub fn parse(source: &str) -> std::result::Result<File, Vec<SyntaxError>> {
    parse_at(source, 0)
}

/// Parse a file whose text starts at offset `base` of the sources a program
/// is read from (an included file's), so that its spans, and its errors',
/// are offsets into those sources. Comments keep offsets into `source`.
pub fn parse_at(source: &str, base: usize) -> std::result::Result<File, Vec<SyntaxError>> {
    // A new file: a new budget for "did you mean".
    crate::suggest::reset_budget();
    if let Some(err) = limits::check_nesting(source) {
        return Err(vec![err.shifted(base)]);
    }
    // pest's detailed errors (every token tried at the furthest position) cost
    // an allocation per token attempt, about 20 µs a CSG term: parse without
    // them (pest's default), and again with them only to describe an error.
    let pairs = match AsmParser::parse(Rule::file, source) {
        Ok(pairs) => pairs,
        Err(_) => return Err(vec![detailed_error(source).shifted(base)]),
    };
    let comments = CommentQueue::collect(pairs.clone().flatten(), source);
    let builder = Builder {
        source,
        base,
        comments: RefCell::new(comments),
        errors: RefCell::new(Vec::new()),
    };
    let file = pairs
        .into_iter()
        .next()
        .ok_or_else(|| SyntaxError::malformed("empty parse", Span::new(0, 0)))
        .and_then(|pair| builder.file(pair));
    let mut errors = builder.errors.into_inner();
    match file {
        Ok(file) if errors.is_empty() => Ok(file),
        Ok(_) => Err(errors),
        Err(err) => {
            errors.push(err);
            Err(errors)
        }
    }
}

type Result<T> = std::result::Result<T, SyntaxError>;

/// The syntax error of a file that does not parse, with every expected token.
///
/// The detail switch is process-wide: the lock keeps it on for the whole of
/// this parse however many threads report errors at once. A parse elsewhere
/// that starts meanwhile only runs slower; its result is the same.
fn detailed_error(source: &str) -> SyntaxError {
    static DETAIL: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _guard = DETAIL
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    pest::set_error_detail(true);
    let result = AsmParser::parse(Rule::file, source).map(|_| ());
    pest::set_error_detail(false);
    match result {
        Err(err) => SyntaxError::from_pest(&err, source),
        Ok(()) => SyntaxError::malformed("a parse that failed passed again", Span::new(0, 0)),
    }
}

struct Builder<'s> {
    source: &'s str,
    /// Where `source` starts in the sources of the program (0 but for an
    /// included file): added to every span.
    base: usize,
    comments: RefCell<CommentQueue>,
    /// Problems that do not stop the walk (bad arguments, huge numbers).
    errors: RefCell<Vec<SyntaxError>>,
}

impl Builder<'_> {
    /// The span of a pair without the whitespace and comments pest leaves at
    /// its end (a rule ending in a repetition swallows the trivia after it).
    fn span(&self, pair: &Pair<'_, Rule>) -> Span {
        let start = pair.as_span().start();
        let mut end = pair.as_span().end();
        loop {
            let trimmed = self.source[start..end].trim_end().len() + start;
            end = match self.comments.borrow().ending_at(trimmed) {
                Some(comment_start) if comment_start >= start => comment_start,
                _ => break Span::new(self.base + start, self.base + trimmed),
            };
        }
    }

    fn push_error(&self, err: SyntaxError) {
        self.errors.borrow_mut().push(err);
    }

    /// Comments before a statement starting at `span.start`.
    fn leading(&self, span: Span) -> Vec<Comment> {
        self.comments.borrow_mut().before(span.start)
    }

    /// The comments of a statement: those before it (`leading`), and those
    /// inside it or after it on its last line. A `//` comment inside a
    /// statement runs to the end of its line, so it moves before the statement.
    fn attach(&self, mut leading: Vec<Comment>, span: Span) -> Comments {
        let mut inside = self.comments.borrow_mut().trailing(span.end);
        let last = inside.pop();
        let (line, mut trailing): (Vec<_>, Vec<_>) = inside.into_iter().partition(Comment::is_line);
        leading.extend(line);
        trailing.extend(last);
        Comments { leading, trailing }
    }

    /// Comments before the closing brace of a block ending at `span.end`.
    fn inner(&self, span: Span) -> Vec<Comment> {
        self.comments
            .borrow_mut()
            .before(span.end.saturating_sub(1))
    }

    fn file(&self, pair: Pair<'_, Rule>) -> Result<File> {
        let mut units = None;
        let mut items = Vec::new();
        for child in kids(pair) {
            match child.as_rule() {
                Rule::units_decl => units = Some(self.units_decl(child)?),
                Rule::include_decl => items.push(Item::Include(self.include_decl(child)?)),
                Rule::const_decl => items.push(Item::Const(self.const_decl(child)?)),
                Rule::frame_decl => items.push(Item::Frame(self.frame_decl(child)?)),
                Rule::solid_decl => items.push(Item::Solid(self.solid_decl(child)?)),
                Rule::part_decl => items.push(Item::Part(self.part_decl(child)?)),
                Rule::workcell => items.push(Item::Workcell(self.workcell(child)?)),
                Rule::program => items.push(Item::Program(self.program(child)?)),
                _ => return Err(unexpected(&child, "a file")),
            }
        }
        let trailing_comments = self.comments.borrow_mut().rest();
        Ok(File {
            units,
            items,
            trailing_comments,
        })
    }

    fn units_decl(&self, pair: Pair<'_, Rule>) -> Result<UnitsDecl> {
        let span = self.span(&pair);
        let leading = self.leading(span);
        let units = kids(pair)
            .map(|p| {
                let span = self.span(&p);
                self.unit(p).map(|unit| UnitName { unit, span })
            })
            .collect::<Result<_>>()?;
        let comments = self.attach(leading, span);
        Ok(UnitsDecl {
            units,
            span,
            comments,
        })
    }

    fn include_decl(&self, pair: Pair<'_, Rule>) -> Result<IncludeDecl> {
        let span = self.span(&pair);
        let leading = self.leading(span);
        let path = self.string(kids(pair).expect(Rule::string)?)?;
        let comments = self.attach(leading, span);
        Ok(IncludeDecl {
            path,
            span,
            comments,
        })
    }

    fn const_decl(&self, pair: Pair<'_, Rule>) -> Result<ConstDecl> {
        let span = self.span(&pair);
        let leading = self.leading(span);
        let mut k = kids(pair);
        let name = self.ident(k.expect(Rule::ident)?);
        let value = self.quantity(k.expect(Rule::quantity)?)?;
        let comments = self.attach(leading, span);
        Ok(ConstDecl {
            name,
            value,
            span,
            comments,
        })
    }

    fn frame_decl(&self, pair: Pair<'_, Rule>) -> Result<FrameDecl> {
        let span = self.span(&pair);
        let leading = self.leading(span);
        let mut k = kids(pair);
        let name = self.ident(k.expect(Rule::ident)?);
        let pose = self.pose(k.expect(Rule::pose)?)?;
        let comments = self.attach(leading, span);
        Ok(FrameDecl {
            name,
            pose,
            span,
            comments,
        })
    }

    fn solid_decl(&self, pair: Pair<'_, Rule>) -> Result<SolidDecl> {
        let span = self.span(&pair);
        let leading = self.leading(span);
        let mut k = kids(pair);
        let name = self.ident(k.expect(Rule::ident)?);
        let body = self.csg(k.expect(Rule::csg)?)?;
        let comments = self.attach(leading, span);
        Ok(SolidDecl {
            name,
            body,
            span,
            comments,
        })
    }

    fn part_decl(&self, pair: Pair<'_, Rule>) -> Result<PartDecl> {
        let span = self.span(&pair);
        let leading = self.leading(span);
        let mut k = kids(pair);
        let name = self.ident(k.expect(Rule::ident)?);
        let body = self.csg(k.expect(Rule::csg)?)?;
        let comments = self.attach(leading, span);
        Ok(PartDecl {
            name,
            body,
            span,
            comments,
        })
    }

    // ─────────────────────────── workcell ───────────────────────────

    fn workcell(&self, pair: Pair<'_, Rule>) -> Result<Workcell> {
        let span = self.span(&pair);
        let leading = self.leading(span);
        let mut k = kids(pair);
        let name = self.ident(k.expect(Rule::ident)?);
        let members = k.map(|m| self.member(m)).collect::<Result<_>>()?;
        let inner_comments = self.inner(span);
        let comments = self.attach(leading, span);
        Ok(Workcell {
            name,
            members,
            inner_comments,
            span,
            comments,
        })
    }

    fn member(&self, pair: Pair<'_, Rule>) -> Result<Member> {
        let span = self.span(&pair);
        let leading = self.leading(span);
        let rule = pair.as_rule();
        let mut k = kids(pair.clone());
        let kind = match rule {
            Rule::table_decl => MemberKind::Table {
                name: self.ident(k.expect(Rule::ident)?),
                body: self.csg(k.expect(Rule::csg)?)?,
            },
            Rule::robot_decl => MemberKind::Robot(self.robot(k, span)?),
            Rule::gripper_decl => {
                let name = self.ident(k.expect(Rule::ident)?);
                let props = k
                    .map(|p| match p.as_rule() {
                        Rule::opening_prop => Ok(GripperProp::Opening(
                            self.range(kids(p).expect(Rule::range)?)?,
                        )),
                        Rule::actuation_prop => Ok(GripperProp::Actuation(
                            self.quantity(kids(p).expect(Rule::quantity)?)?,
                        )),
                        Rule::body_prop => Ok(GripperProp::Body(
                            self.point3(kids(p).expect(Rule::point3)?)?,
                        )),
                        Rule::fingers_prop => Ok(GripperProp::Fingers(
                            self.point3(kids(p).expect(Rule::point3)?)?,
                        )),
                        Rule::reach_prop => Ok(GripperProp::Reach(
                            self.quantity(kids(p).expect(Rule::quantity)?)?,
                        )),
                        _ => Err(unexpected(&p, "a gripper")),
                    })
                    .collect::<Result<_>>()?;
                MemberKind::Gripper { name, props }
            }
            Rule::clearance_decl => MemberKind::Clearance {
                value: self.quantity(k.expect(Rule::quantity)?)?,
            },
            Rule::stock_decl => MemberKind::Stock {
                part: self.ident(k.expect(Rule::ident)?),
                pose: self.pose(k.expect(Rule::pose)?)?,
            },
            Rule::home_decl => MemberKind::Home {
                values: k.map(|v| self.joint_value(v)).collect::<Result<_>>()?,
            },
            _ => return Err(unexpected(&pair, "a workcell")),
        };
        let comments = self.attach(leading, span);
        Ok(Member {
            kind,
            span,
            comments,
        })
    }

    fn joint_value(&self, pair: Pair<'_, Rule>) -> Result<JointValue> {
        let span = self.span(&pair);
        let mut k = kids(pair);
        Ok(JointValue {
            joint: self.ident(k.expect(Rule::ident)?),
            value: self.quantity(k.expect(Rule::quantity)?)?,
            span,
        })
    }

    fn robot(&self, mut k: Children<'_>, span: Span) -> Result<Robot> {
        let name = self.ident(k.expect(Rule::ident)?);
        let kind_pair = k.expect(Rule::robot_kind)?;
        let kind_span = self.span(&kind_pair);
        let kind = self.robot_kind(kind_pair)?;
        let base = k.optional(Rule::pose).map(|p| self.pose(p)).transpose()?;
        let members = k.map(|m| self.robot_member(m)).collect::<Result<_>>()?;
        let inner_comments = self.inner(span);
        Ok(Robot {
            name,
            kind,
            kind_span,
            base,
            members,
            inner_comments,
        })
    }

    fn robot_kind(&self, pair: Pair<'_, Rule>) -> Result<RobotKind> {
        let text = pair.as_str();
        let mut k = kids(pair.clone());
        Ok(if let Some(dh) = k.optional(Rule::dh_kind) {
            RobotKind::Dh(kids(dh).optional(Rule::ident).map(|i| self.ident(i)))
        } else if let Some(urdf) = k.optional(Rule::urdf_kind) {
            RobotKind::Urdf(self.string(kids(urdf).expect(Rule::string)?)?)
        } else if let Some(name) = k.optional(Rule::ident) {
            RobotKind::Library(self.ident(name))
        } else {
            match text {
                "cylindrical" => RobotKind::Cylindrical,
                "serial" => RobotKind::Serial,
                _ => return Err(unexpected(&pair, "a robot kind")),
            }
        })
    }

    fn robot_member(&self, pair: Pair<'_, Rule>) -> Result<RobotMember> {
        let span = self.span(&pair);
        let leading = self.leading(span);
        let rule = pair.as_rule();
        let mut k = kids(pair.clone());
        let kind = match rule {
            Rule::robot_param => RobotMemberKind::Param {
                name: self.ident(k.expect(Rule::ident)?),
                value: self.quantity(k.expect(Rule::quantity)?)?,
            },
            Rule::robot_limit => {
                let (kind, value) = self.limit(k)?;
                RobotMemberKind::Limit { kind, value, span }
            }
            Rule::tool_decl => RobotMemberKind::Tool {
                at: self.point3(k.expect(Rule::point3)?)?,
                rpy: self.rpy(&mut k)?,
            },
            Rule::tip_decl => RobotMemberKind::Tip(match k.optional(Rule::ident) {
                Some(i) => StringLit {
                    value: i.as_str().to_string(),
                    span: self.span(&i),
                },
                None => self.string(k.expect(Rule::string)?)?,
            }),
            Rule::config_decl => {
                let mut pairs = Vec::new();
                while let Some(group) = k.optional(Rule::ident) {
                    let choice = self.ident(k.expect(Rule::ident)?);
                    pairs.push((self.ident(group), choice));
                }
                RobotMemberKind::Config(pairs)
            }
            Rule::joint_decl => RobotMemberKind::Joint(self.joint(k)?),
            _ => return Err(unexpected(&pair, "a robot")),
        };
        let comments = self.attach(leading, span);
        Ok(RobotMember {
            kind,
            span,
            comments,
        })
    }

    /// `rpy (r, p, y)`, if next.
    fn rpy(&self, k: &mut Children<'_>) -> Result<Option<Point3>> {
        k.optional(Rule::rpy)
            .map(|r| self.point3(kids(r).expect(Rule::point3)?))
            .transpose()
    }

    /// `vmax 90 deg/s`: which limit, and its value.
    fn limit(&self, mut k: Children<'_>) -> Result<(LimitKind, Quantity)> {
        let kind_pair = k.expect(Rule::limit_kind)?;
        let kind = match kind_pair.as_str() {
            "vmax" => LimitKind::Velocity,
            "amax" => LimitKind::Acceleration,
            "jmax" => LimitKind::Jerk,
            _ => return Err(unexpected(&kind_pair, "a limit")),
        };
        Ok((kind, self.quantity(k.expect(Rule::quantity)?)?))
    }

    fn joint(&self, mut k: Children<'_>) -> Result<Joint> {
        let name = self.ident(k.expect(Rule::ident)?);
        let kind = match k.optional(Rule::joint_kind) {
            Some(p) => Some((
                match p.as_str() {
                    "revolute" => JointKind::Revolute,
                    "prismatic" => JointKind::Prismatic,
                    _ => return Err(unexpected(&p, "a joint kind")),
                },
                self.span(&p),
            )),
            None => None,
        };
        let axis = match k.optional(Rule::joint_axis) {
            Some(a) => {
                let mut ak = kids(a);
                Some(match ak.optional(Rule::axis) {
                    Some(axis) => JointAxis::Axis(self.axis(axis)?),
                    None => JointAxis::Vector(self.point3(ak.expect(Rule::point3)?)?),
                })
            }
            None => None,
        };
        let (offset, rpy) = match k.optional(Rule::joint_origin) {
            Some(o) => {
                let mut ok = kids(o);
                let at = self.point3(ok.expect(Rule::point3)?)?;
                (Some(at), self.rpy(&mut ok)?)
            }
            None => (None, None),
        };
        let props = k
            .map(|p| match p.as_rule() {
                Rule::range_prop => Ok(JointProp::Range(self.range(kids(p).expect(Rule::range)?)?)),
                Rule::limit_prop => {
                    let span = self.span(&p);
                    let (kind, value) = self.limit(kids(p))?;
                    Ok(JointProp::Limit { kind, value, span })
                }
                Rule::joint_param => {
                    let mut pk = kids(p);
                    Ok(JointProp::Param {
                        name: self.ident(pk.expect(Rule::param_name)?),
                        value: self.quantity(pk.expect(Rule::quantity)?)?,
                    })
                }
                _ => Err(unexpected(&p, "a joint")),
            })
            .collect::<Result<_>>()?;
        Ok(Joint {
            name,
            kind,
            axis,
            offset,
            rpy,
            props,
        })
    }

    // ─────────────────────────── program ───────────────────────────

    fn program(&self, pair: Pair<'_, Rule>) -> Result<Program> {
        let span = self.span(&pair);
        let leading = self.leading(span);
        let mut k = kids(pair);
        let name = self.ident(k.expect(Rule::ident)?);
        let cell = self.ident(k.expect(Rule::ident)?);
        let blend = match k.optional(Rule::blend) {
            Some(b) => Some(self.quantity(kids(b).expect(Rule::quantity)?)?),
            None => None,
        };
        let tasks = k.map(|t| self.task(t)).collect::<Result<_>>()?;
        let inner_comments = self.inner(span);
        let comments = self.attach(leading, span);
        Ok(Program {
            name,
            cell,
            blend,
            tasks,
            inner_comments,
            span,
            comments,
        })
    }

    fn task(&self, pair: Pair<'_, Rule>) -> Result<Task> {
        let span = self.span(&pair);
        let leading = self.leading(span);
        let mut k = kids(pair);
        let label = self.ident(k.expect(Rule::ident)?);
        let description = k
            .optional(Rule::string)
            .map(|s| self.string(s))
            .transpose()?;
        let ops = k.map(|o| self.operation(o)).collect::<Result<_>>()?;
        let inner_comments = self.inner(span);
        let comments = self.attach(leading, span);
        Ok(Task {
            label,
            description,
            ops,
            inner_comments,
            span,
            comments,
        })
    }

    fn operation(&self, pair: Pair<'_, Rule>) -> Result<Operation> {
        let span = self.span(&pair);
        let leading = self.leading(span);
        let rule = pair.as_rule();
        let mut k = kids(pair.clone());
        let part = self.ident(k.expect(Rule::ident)?);
        // An operation's optional parameters, in the grammar's order.
        let param = |k: &mut Children<'_>, rule: Rule| -> Result<Option<Quantity>> {
            match k.optional(rule) {
                Some(p) => Ok(Some(self.quantity(kids(p).expect(Rule::quantity)?)?)),
                None => Ok(None),
            }
        };
        let kind = match rule {
            Rule::pick_op => OpKind::Pick {
                part,
                approach: param(&mut k, Rule::approach)?,
                depart: param(&mut k, Rule::depart)?,
                speed: param(&mut k, Rule::speed)?,
            },
            Rule::move_op => {
                let via = match k.optional(Rule::via) {
                    Some(v) => kids(v).map(|p| self.point3(p)).collect::<Result<_>>()?,
                    None => Vec::new(),
                };
                let to = self.pose(k.expect(Rule::pose)?)?;
                let linear = k.optional(Rule::linear).is_some();
                OpKind::Move {
                    part,
                    via,
                    to,
                    linear,
                    blend: param(&mut k, Rule::blend)?,
                    speed: param(&mut k, Rule::speed)?,
                }
            }
            Rule::rotate_op => OpKind::Rotate {
                part,
                angle: self.quantity(k.expect(Rule::quantity)?)?,
                axis: self.axis(k.expect(Rule::axis)?)?,
                speed: param(&mut k, Rule::speed)?,
            },
            Rule::place_op => {
                let supports = kids(k.expect(Rule::ident_list)?)
                    .map(|p| self.ident(p))
                    .collect();
                let at = self.pose(k.expect(Rule::pose)?)?;
                let along = k
                    .optional(Rule::along)
                    .map(|a| self.direction(a).map(Box::new))
                    .transpose()?;
                OpKind::Place {
                    part,
                    supports,
                    at,
                    along,
                    from: param(&mut k, Rule::from)?,
                    compliance: k.optional(Rule::compliance).is_some(),
                    depart: param(&mut k, Rule::depart)?,
                    speed: param(&mut k, Rule::speed)?,
                }
            }
            _ => return Err(unexpected(&pair, "a task")),
        };
        let comments = self.attach(leading, span);
        Ok(Operation {
            kind,
            span,
            comments,
        })
    }

    // ─────────────────────────── CSG ───────────────────────────

    fn csg(&self, pair: Pair<'_, Rule>) -> Result<Csg> {
        self.csg_deep(pair).map(|(csg, _)| csg)
    }

    /// An expression and the depth of its tree (a primary is 1). Building stops
    /// at the first operator or placement that would make the tree deeper than
    /// [`MAX_CSG_DEPTH`], so no deeper tree is ever built, walked or dropped.
    fn csg_deep(&self, pair: Pair<'_, Rule>) -> Result<(Csg, usize)> {
        let too_deep = |at: &Pair<'_, Rule>| SyntaxError::ExpressionTooDeep {
            limit: MAX_CSG_DEPTH,
            span: self.span(at),
        };
        let terms = pair.into_inner().filter(|p| p.as_rule() != Rule::COMMENT);
        PRATT
            .map_primary(|p| self.csg_primary(p))
            .map_infix(|lhs, op, rhs| {
                let ((lhs, l), (rhs, r)) = (lhs?, rhs?);
                let depth = 1 + l.max(r);
                if depth > MAX_CSG_DEPTH {
                    return Err(too_deep(&op));
                }
                let op = match op.as_rule() {
                    Rule::union_op => BoolOp::Union,
                    Rule::difference_op => BoolOp::Difference,
                    Rule::intersection_op => BoolOp::Intersection,
                    _ => return Err(unexpected(&op, "an expression")),
                };
                let csg = Csg {
                    span: lhs.span.to(rhs.span),
                    kind: CsgKind::Boolean {
                        op,
                        lhs: Box::new(lhs),
                        rhs: Box::new(rhs),
                    },
                };
                Ok((csg, depth))
            })
            .map_postfix(|solid, placement| {
                let (solid, depth) = solid?;
                if depth + 1 > MAX_CSG_DEPTH {
                    return Err(too_deep(&placement));
                }
                let span = solid.span.to(self.span(&placement));
                let transform = self.transform(
                    kids(placement)
                        .next()
                        .ok_or_else(|| SyntaxError::malformed("empty placement", span))?,
                )?;
                let csg = Csg {
                    span,
                    kind: CsgKind::Transformed {
                        solid: Box::new(solid),
                        transform,
                    },
                };
                Ok((csg, depth + 1))
            })
            .parse(terms)
    }

    fn csg_primary(&self, pair: Pair<'_, Rule>) -> Result<(Csg, usize)> {
        let span = self.span(&pair);
        match pair.as_rule() {
            Rule::primitive => Ok((
                Csg {
                    kind: CsgKind::Primitive(self.primitive(pair)?),
                    span,
                },
                1,
            )),
            Rule::ident => Ok((
                Csg {
                    kind: CsgKind::Ref(self.ident(pair)),
                    span,
                },
                1,
            )),
            Rule::csg => self.csg_deep(pair),
            Rule::pattern => self.pattern(pair),
            Rule::mesh => {
                let mut k = kids(pair);
                let file = self.string(k.expect(Rule::string)?)?;
                let unit = match k.optional(Rule::unit) {
                    Some(u) => {
                        let at = self.span(&u);
                        Some((self.unit(u)?, at))
                    }
                    None => None,
                };
                let kind = CsgKind::Mesh(MeshRef { file, unit });
                Ok((Csg { kind, span }, 1))
            }
            _ => Err(unexpected(&pair, "an expression")),
        }
    }

    fn primitive(&self, pair: Pair<'_, Rule>) -> Result<Primitive> {
        let span = self.span(&pair);
        let mut k = kids(pair);
        let name = k.expect(Rule::primitive_name)?;
        let name_span = self.span(&name);
        let args = self.arguments(k)?;
        let args = PrimitiveArgs {
            primitive_span: name_span,
            call_span: span,
            args,
        };
        let kind = match name.as_str() {
            "box" => args.into_box(),
            "cylinder" => args.into_cylinder(),
            "prism" => args.into_prism(),
            _ => return Err(unexpected(&name, "a primitive")),
        };
        let kind = kind.unwrap_or_else(|errors| {
            self.errors.borrow_mut().extend(errors);
            PrimitiveKind::Box {
                size: std::array::from_fn(|_| Quantity::literal(0.0, None, span)),
            }
        });
        Ok(Primitive { kind, span })
    }

    /// The arguments of a call: each's label, if any, value and span.
    fn arguments(&self, k: Children<'_>) -> Result<Vec<(Option<Ident>, ArgValue, Span)>> {
        let mut args = Vec::new();
        for arg in k {
            let arg_span = self.span(&arg);
            let mut ak = kids(arg);
            let label = ak.optional(Rule::ident).map(|p| self.ident(p));
            let value = match ak.next() {
                Some(v) if v.as_rule() == Rule::polygon => ArgValue::Polygon(self.polygon(v)?),
                Some(v) if v.as_rule() == Rule::point3 => ArgValue::Point(self.point3(v)?),
                Some(v) if v.as_rule() == Rule::quantity => ArgValue::Quantity(self.quantity(v)?),
                Some(v) => return Err(unexpected(&v, "an argument")),
                None => return Err(SyntaxError::malformed("empty argument", arg_span)),
            };
            args.push((label, value, arg_span));
        }
        Ok(args)
    }

    /// `linear(S, n: 4, step: (40, 0, 0))`: the pattern, a level deeper than
    /// its solid.
    fn pattern(&self, pair: Pair<'_, Rule>) -> Result<(Csg, usize)> {
        let span = self.span(&pair);
        let mut k = kids(pair);
        let name = k.expect(Rule::pattern_name)?;
        let name_span = self.span(&name);
        let (solid, depth) = self.csg_deep(k.expect(Rule::csg)?)?;
        if depth + 1 > MAX_CSG_DEPTH {
            return Err(SyntaxError::ExpressionTooDeep {
                limit: MAX_CSG_DEPTH,
                span,
            });
        }
        let args = PrimitiveArgs {
            primitive_span: name_span,
            call_span: span,
            args: self.arguments(k)?,
        };
        let (count, kind) = args
            .into_pattern(name.as_str() == "linear")
            .unwrap_or_else(|errors| {
                self.errors.borrow_mut().extend(errors);
                (
                    Quantity::literal(1.0, None, span),
                    PatternKind::Polar {
                        radius: Quantity::literal(0.0, None, span),
                    },
                )
            });
        let pattern = Pattern {
            kind,
            solid: Box::new(solid),
            count,
        };
        Ok((
            Csg {
                kind: CsgKind::Pattern(pattern),
                span,
            },
            depth + 1,
        ))
    }

    fn polygon(&self, pair: Pair<'_, Rule>) -> Result<Polygon> {
        let span = self.span(&pair);
        let points = kids(pair).map(|p| self.point2(p)).collect::<Result<_>>()?;
        Ok(Polygon { points, span })
    }

    fn transform(&self, pair: Pair<'_, Rule>) -> Result<Transform> {
        let span = self.span(&pair);
        let rule = pair.as_rule();
        let mut k = kids(pair.clone());
        let kind = match rule {
            Rule::translate => TransformKind::Translate(Point3 {
                coords: [
                    self.quantity(k.expect(Rule::quantity)?)?,
                    self.quantity(k.expect(Rule::quantity)?)?,
                    self.quantity(k.expect(Rule::quantity)?)?,
                ],
                span,
            }),
            Rule::rotate => TransformKind::Rotate {
                axis: self.axis(k.expect(Rule::axis)?)?,
                angle: self.quantity(k.expect(Rule::quantity)?)?,
            },
            _ => return Err(unexpected(&pair, "a transform")),
        };
        Ok(Transform { kind, span })
    }

    // ─────────────────────────── values ───────────────────────────

    /// `along -x`, `along (0, -1, 0) in F`.
    fn direction(&self, pair: Pair<'_, Rule>) -> Result<Direction> {
        let span = self.span(&pair);
        let mut k = kids(pair);
        let dir = match k.optional(Rule::axis) {
            Some(a) => JointAxis::Axis(self.axis(a)?),
            None => JointAxis::Vector(self.point3(k.expect(Rule::point3)?)?),
        };
        let frame = k.optional(Rule::ident).map(|i| self.ident(i));
        Ok(Direction { dir, frame, span })
    }

    fn pose(&self, pair: Pair<'_, Rule>) -> Result<Pose> {
        let span = self.span(&pair);
        let mut k = kids(pair);
        let position = self.point3(k.expect(Rule::point3)?)?;
        let yaw = k
            .optional(Rule::quantity)
            .map(|q| self.quantity(q))
            .transpose()?;
        let frame = k.optional(Rule::ident).map(|i| self.ident(i));
        Ok(Pose {
            position,
            yaw,
            frame,
            span,
        })
    }

    fn point3(&self, pair: Pair<'_, Rule>) -> Result<Point3> {
        let span = self.span(&pair);
        let mut k = kids(pair);
        Ok(Point3 {
            coords: [
                self.quantity(k.expect(Rule::quantity)?)?,
                self.quantity(k.expect(Rule::quantity)?)?,
                self.quantity(k.expect(Rule::quantity)?)?,
            ],
            span,
        })
    }

    fn point2(&self, pair: Pair<'_, Rule>) -> Result<Point2> {
        let span = self.span(&pair);
        let mut k = kids(pair);
        Ok(Point2 {
            coords: [
                self.quantity(k.expect(Rule::quantity)?)?,
                self.quantity(k.expect(Rule::quantity)?)?,
            ],
            span,
        })
    }

    fn range(&self, pair: Pair<'_, Rule>) -> Result<Range> {
        let span = self.span(&pair);
        let mut k = kids(pair);
        Ok(Range {
            lo: self.quantity(k.expect(Rule::quantity)?)?,
            hi: self.quantity(k.expect(Rule::quantity)?)?,
            span,
        })
    }

    /// A quantity: a literal stays a literal; anything else is kept as an
    /// expression, to be evaluated by `sema`.
    fn quantity(&self, pair: Pair<'_, Rule>) -> Result<Quantity> {
        let span = self.span(&pair);
        let (expr, _) = self.expr(kids(pair).expect(Rule::sum)?)?;
        Ok(match expr.kind {
            ExprKind::Number { value, unit } => Quantity::literal(value, unit, span),
            _ => Quantity {
                value: 0.0,
                unit: None,
                span,
                expr: Some(std::sync::Arc::new(expr)),
            },
        })
    }

    /// An expression (a `sum`, a `product` or a factor) and its depth (a
    /// number or a name is 1). Building stops at the first operation that
    /// would make it deeper than [`MAX_EXPR_DEPTH`].
    fn expr(&self, pair: Pair<'_, Rule>) -> Result<(Expr, usize)> {
        let span = self.span(&pair);
        let deeper = |depth: usize, at: Span| {
            if depth > MAX_EXPR_DEPTH {
                Err(SyntaxError::ArithmeticTooDeep {
                    limit: MAX_EXPR_DEPTH,
                    span: at,
                })
            } else {
                Ok(depth)
            }
        };
        let rule = pair.as_rule();
        let mut k = kids(pair.clone());
        let (kind, depth) = match rule {
            Rule::sum | Rule::product => {
                let first = k
                    .next()
                    .ok_or_else(|| SyntaxError::malformed("an empty expression", span))?;
                let (mut lhs, mut depth) = self.expr(first)?;
                while let Some(op_pair) = k.next() {
                    let op = match op_pair.as_str() {
                        "+" => ArithOp::Add,
                        "-" => ArithOp::Sub,
                        "*" => ArithOp::Mul,
                        "/" => ArithOp::Div,
                        _ => return Err(unexpected(&op_pair, "an expression")),
                    };
                    let rhs = k.next().ok_or_else(|| {
                        SyntaxError::malformed("an operator without a right side", span)
                    })?;
                    let (rhs, r) = self.expr(rhs)?;
                    depth = deeper(1 + depth.max(r), self.span(&op_pair))?;
                    lhs = Expr {
                        span: lhs.span.to(rhs.span),
                        kind: ExprKind::Binary {
                            op,
                            lhs: Box::new(lhs),
                            rhs: Box::new(rhs),
                        },
                    };
                }
                return Ok((lhs, depth));
            }
            Rule::literal => {
                let number = k.expect(Rule::number)?;
                let value = self.number(&number);
                let unit = k.optional(Rule::unit).map(|u| self.unit(u)).transpose()?;
                (ExprKind::Number { value, unit }, 1)
            }
            Rule::negation => {
                let inner = k
                    .next()
                    .ok_or_else(|| SyntaxError::malformed("a `-` without a term", span))?;
                let (inner, depth) = self.expr(inner)?;
                (ExprKind::Neg(Box::new(inner)), deeper(depth + 1, span)?)
            }
            Rule::call => {
                let function = self.ident(k.expect(Rule::ident)?);
                let mut depth = 1;
                let mut args = Vec::new();
                for arg in k {
                    let (arg, d) = self.expr(arg)?;
                    depth = deeper(depth.max(d + 1), span)?;
                    args.push(arg);
                }
                (ExprKind::Call { function, args }, depth)
            }
            Rule::ident => (ExprKind::Name(self.ident(pair)), 1),
            _ => return Err(unexpected(&pair, "an expression")),
        };
        Ok((Expr { kind, span }, depth))
    }

    fn number(&self, pair: &Pair<'_, Rule>) -> f64 {
        let text = pair.as_str();
        match text.parse::<f64>() {
            Ok(v) if v.is_finite() => v,
            _ => {
                self.push_error(SyntaxError::NumberOutOfRange {
                    text: text.to_string(),
                    span: self.span(pair),
                });
                0.0
            }
        }
    }

    fn unit(&self, pair: Pair<'_, Rule>) -> Result<Unit> {
        let (base, rate) = pair.as_str().split_once('/').unwrap_or((pair.as_str(), ""));
        let Some(base) = BaseUnit::from_symbol(base) else {
            return Err(unexpected(&pair, "a unit"));
        };
        let per_second = match rate {
            "" => 0,
            "s" => 1,
            "s2" | "s^2" => 2,
            "s3" | "s^3" => 3,
            _ => return Err(unexpected(&pair, "a unit")),
        };
        Ok(Unit { base, per_second })
    }

    fn axis(&self, pair: Pair<'_, Rule>) -> Result<Axis> {
        let span = self.span(&pair);
        let text = pair.as_str();
        let negative = text.starts_with('-');
        let dim = match text.trim_start_matches(['+', '-']) {
            "x" => Dim::X,
            "y" => Dim::Y,
            "z" => Dim::Z,
            _ => return Err(unexpected(&pair, "an axis")),
        };
        Ok(Axis {
            dim,
            negative,
            span,
        })
    }

    fn string(&self, pair: Pair<'_, Rule>) -> Result<StringLit> {
        let span = self.span(&pair);
        let body = kids(pair).expect(Rule::string_body)?;
        let mut value = String::with_capacity(body.as_str().len());
        let mut chars = body.as_str().chars();
        while let Some(c) = chars.next() {
            if c != '\\' {
                value.push(c);
                continue;
            }
            match chars.next() {
                Some('n') => value.push('\n'),
                Some('t') => value.push('\t'),
                Some(other) => value.push(other),
                None => return Err(unexpected(&body, "a string")),
            }
        }
        Ok(StringLit { value, span })
    }

    fn ident(&self, pair: Pair<'_, Rule>) -> Ident {
        Ident {
            name: pair.as_str().to_string(),
            span: self.span(&pair),
        }
    }
}
