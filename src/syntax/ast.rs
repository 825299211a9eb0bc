//! The typed syntax tree of a `.asm` file.
//!
//! Every node carries the [`Span`] it was read from; values are kept as
//! written (a number and its optional unit), so that the printer can give the
//! file back and `sema` can report against what the user wrote. Statements
//! (items, workcell members, joints, tasks, operations) carry the comments
//! written before and after them, so comments travel with the statement when a
//! program is re-ordered.

pub use super::span::Span;
/// The ground floor's types that the tree uses, re-exported for its readers.
pub use crate::base::{BoolOp, Dim, JointKind};

/// A whole file.
#[derive(Clone, Debug, PartialEq)]
pub struct File {
    pub units: Option<UnitsDecl>,
    pub items: Vec<Item>,
    /// Comments after the last item.
    pub trailing_comments: Vec<Comment>,
}

/// A comment, with its delimiters (`// …` or `/* … */`).
#[derive(Clone, Debug, PartialEq)]
pub struct Comment {
    pub text: String,
    pub span: Span,
}

/// The comments attached to a statement.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Comments {
    /// Comments on the lines before the statement.
    pub leading: Vec<Comment>,
    /// Comments on the statement's own line, or inside it.
    pub trailing: Vec<Comment>,
}

/// A name as written.
#[derive(Clone, Debug, PartialEq)]
pub struct Ident {
    pub name: String,
    pub span: Span,
}

/// `units mm deg`.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitsDecl {
    pub units: Vec<UnitName>,
    pub span: Span,
    pub comments: Comments,
}

/// A unit as written, with its span.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitName {
    pub unit: Unit,
    pub span: Span,
}

/// A top-level declaration.
#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    Include(IncludeDecl),
    Const(ConstDecl),
    Frame(FrameDecl),
    Solid(SolidDecl),
    Part(PartDecl),
    Workcell(Workcell),
    Program(Program),
}

impl Item {
    /// The comments attached to the item.
    pub fn comments_mut(&mut self) -> &mut Comments {
        match self {
            Item::Include(i) => &mut i.comments,
            Item::Const(c) => &mut c.comments,
            Item::Frame(f) => &mut f.comments,
            Item::Solid(s) => &mut s.comments,
            Item::Part(p) => &mut p.comments,
            Item::Workcell(w) => &mut w.comments,
            Item::Program(p) => &mut p.comments,
        }
    }
}

/// `include "FILE"`.
#[derive(Clone, Debug, PartialEq)]
pub struct IncludeDecl {
    /// The path as written, relative to the including file's directory.
    pub path: StringLit,
    pub span: Span,
    pub comments: Comments,
}

/// `const name = value`.
#[derive(Clone, Debug, PartialEq)]
pub struct ConstDecl {
    pub name: Ident,
    pub value: Quantity,
    pub span: Span,
    pub comments: Comments,
}

/// `frame Name at pose`.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameDecl {
    pub name: Ident,
    pub pose: Pose,
    pub span: Span,
    pub comments: Comments,
}

/// `solid Name = csg`.
#[derive(Clone, Debug, PartialEq)]
pub struct SolidDecl {
    pub name: Ident,
    pub body: Csg,
    pub span: Span,
    pub comments: Comments,
}

/// `part Name = csg`.
#[derive(Clone, Debug, PartialEq)]
pub struct PartDecl {
    pub name: Ident,
    pub body: Csg,
    pub span: Span,
    pub comments: Comments,
}

// ───────────────────────────── CSG ─────────────────────────────

/// A CSG expression.
#[derive(Clone, Debug, PartialEq)]
pub struct Csg {
    pub kind: CsgKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum CsgKind {
    Primitive(Primitive),
    /// A named solid (or, wrongly, some other name: `sema` says which).
    Ref(Ident),
    Boolean {
        op: BoolOp,
        lhs: Box<Csg>,
        rhs: Box<Csg>,
    },
    Transformed {
        solid: Box<Csg>,
        transform: Transform,
    },
    /// `linear(S, n: 4, step: (40, 0, 0))`, `polar(S, n: 6, r: 40)`.
    Pattern(Pattern),
    /// `mesh("FILE.stl" [, UNIT])`: a solid read from an STL file.
    Mesh(MeshRef),
}

/// `mesh("meshes/housing.stl", mm)`: the file (relative to the `.asm` file
/// that names it) and the unit of its coordinates (else the program's length
/// unit).
#[derive(Clone, Debug, PartialEq)]
pub struct MeshRef {
    pub file: StringLit,
    pub unit: Option<(Unit, Span)>,
}

/// Copies of a solid: the union of `count` of them, placed by the pattern.
#[derive(Clone, Debug, PartialEq)]
pub struct Pattern {
    pub kind: PatternKind,
    pub solid: Box<Csg>,
    /// `n`: how many copies (the first in the solid's own place).
    pub count: Quantity,
}

#[derive(Clone, Debug, PartialEq)]
pub enum PatternKind {
    /// Each copy `step` from the one before.
    Linear { step: Point3 },
    /// On a circle of radius `radius` about z, a turn of 360°/n apart, the
    /// first on +x.
    Polar { radius: Quantity },
}

impl PatternKind {
    pub fn keyword(&self) -> &'static str {
        match self {
            PatternKind::Linear { .. } => "linear",
            PatternKind::Polar { .. } => "polar",
        }
    }
}

/// A primitive solid, in its own frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Primitive {
    pub kind: PrimitiveKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum PrimitiveKind {
    /// `box(x, y, z)`: the box `[0, x] × [0, y] × [0, z]`.
    Box { size: [Quantity; 3] },
    /// `cylinder(r: r, h: h)`: a disc of radius `r` about the z axis, `z ∈ [0, h]`.
    Cylinder { radius: Quantity, height: Quantity },
    /// `prism([(x, y), …], h: h)`: the polygon extruded over `z ∈ [0, h]`.
    Prism { polygon: Polygon, height: Quantity },
}

/// A polygon's vertices, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Polygon {
    pub points: Vec<Point2>,
    pub span: Span,
}

/// A rigid transform applied to a solid.
#[derive(Clone, Debug, PartialEq)]
pub struct Transform {
    pub kind: TransformKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum TransformKind {
    Translate(Point3),
    Rotate { axis: Axis, angle: Quantity },
}

// ─────────────────────────── workcell ───────────────────────────

/// `workcell Name { … }`.
#[derive(Clone, Debug, PartialEq)]
pub struct Workcell {
    pub name: Ident,
    pub members: Vec<Member>,
    /// Comments before the closing brace.
    pub inner_comments: Vec<Comment>,
    pub span: Span,
    pub comments: Comments,
}

/// A statement of a workcell.
#[derive(Clone, Debug, PartialEq)]
pub struct Member {
    pub kind: MemberKind,
    pub span: Span,
    pub comments: Comments,
}

#[derive(Clone, Debug, PartialEq)]
pub enum MemberKind {
    /// `table Name = csg`.
    Table {
        name: Ident,
        body: Csg,
    },
    Robot(Robot),
    /// `gripper Name opening lo..hi actuation t`.
    Gripper {
        name: Ident,
        props: Vec<GripperProp>,
    },
    /// `stock Part at pose`.
    Stock {
        part: Ident,
        pose: Pose,
    },
    /// `home j v, …`.
    Home {
        values: Vec<JointValue>,
    },
    /// `clearance 5 mm`.
    Clearance {
        value: Quantity,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub enum GripperProp {
    Opening(Range),
    Actuation(Quantity),
    /// `body (w, d, h)`.
    Body(Point3),
    /// `fingers (t, w, l)`.
    Fingers(Point3),
    /// `reach r`.
    Reach(Quantity),
}

/// `j v` in a `home` list.
#[derive(Clone, Debug, PartialEq)]
pub struct JointValue {
    pub joint: Ident,
    pub value: Quantity,
    pub span: Span,
}

/// `robot Name kind [at pose] { … }`.
#[derive(Clone, Debug, PartialEq)]
pub struct Robot {
    pub name: Ident,
    pub kind: RobotKind,
    pub kind_span: Span,
    pub base: Option<Pose>,
    pub members: Vec<RobotMember>,
    pub inner_comments: Vec<Comment>,
}

/// The kinematic model a robot is written in.
#[derive(Clone, Debug, PartialEq)]
pub enum RobotKind {
    Cylindrical,
    Serial,
    /// `dh [standard | modified]`: the convention's name as written, if any.
    Dh(Option<Ident>),
    /// `urdf "FILE"`.
    Urdf(StringLit),
    /// A robot of the library, by name.
    Library(Ident),
}

impl RobotKind {
    /// How the kind is written, for messages.
    pub fn keyword(&self) -> String {
        match self {
            RobotKind::Cylindrical => "cylindrical".into(),
            RobotKind::Serial => "serial".into(),
            RobotKind::Dh(None) => "dh".into(),
            RobotKind::Dh(Some(c)) => format!("dh {}", c.name),
            RobotKind::Urdf(file) => {
                format!("urdf {}", crate::syntax::printer::string(&file.value))
            }
            RobotKind::Library(name) => name.name.clone(),
        }
    }
}

/// A statement of a robot block.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotMember {
    pub kind: RobotMemberKind,
    pub span: Span,
    pub comments: Comments,
}

#[derive(Clone, Debug, PartialEq)]
pub enum RobotMemberKind {
    /// `d1 600`.
    Param {
        name: Ident,
        value: Quantity,
    },
    Joint(Joint),
    /// `tool (x, y, z) [rpy (r, p, y)]`.
    Tool {
        at: Point3,
        rpy: Option<Point3>,
    },
    /// `tip LINK`: the URDF link the chain ends at (a name or a string).
    Tip(StringLit),
    /// `config shoulder right elbow up`: pairs of a joint group and its choice.
    Config(Vec<(Ident, Ident)>),
    /// `amax 180 deg/s2`: a limit for every joint that gives none.
    Limit {
        kind: LimitKind,
        value: Quantity,
        span: Span,
    },
}

/// `joint name [kind] [axis] [at origin [rpy angles]] props…`.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    pub name: Ident,
    /// `revolute` or `prismatic` and its span (none for a URDF or library
    /// robot's joint, which only changes limits).
    pub kind: Option<(JointKind, Span)>,
    pub axis: Option<JointAxis>,
    pub offset: Option<Point3>,
    pub rpy: Option<Point3>,
    pub props: Vec<JointProp>,
}

/// A joint's axis: a coordinate axis or a direction.
#[derive(Clone, Debug, PartialEq)]
pub enum JointAxis {
    Axis(Axis),
    Vector(Point3),
}

impl JointAxis {
    pub fn span(&self) -> Span {
        match self {
            JointAxis::Axis(a) => a.span,
            JointAxis::Vector(p) => p.span,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum JointProp {
    Range(Range),
    /// `a 425`, `zero 90 deg`: a named parameter.
    Param {
        name: Ident,
        value: Quantity,
    },
    Limit {
        kind: LimitKind,
        value: Quantity,
        span: Span,
    },
}

/// Which derivative of a joint's motion a limit bounds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LimitKind {
    Velocity,
    Acceleration,
    Jerk,
}

impl LimitKind {
    pub fn keyword(self) -> &'static str {
        match self {
            LimitKind::Velocity => "vmax",
            LimitKind::Acceleration => "amax",
            LimitKind::Jerk => "jmax",
        }
    }
}

// ─────────────────────────── program ───────────────────────────

/// `program Name on Cell { tasks }`.
#[derive(Clone, Debug, PartialEq)]
pub struct Program {
    pub name: Ident,
    pub cell: Ident,
    /// `blend r` on the header: the radius every `move` rounds its via
    /// points within, unless it says otherwise.
    pub blend: Option<Quantity>,
    pub tasks: Vec<Task>,
    pub inner_comments: Vec<Comment>,
    pub span: Span,
    pub comments: Comments,
}

/// `Label "description" { operations }` — an assembly task (AT).
#[derive(Clone, Debug, PartialEq)]
pub struct Task {
    pub label: Ident,
    pub description: Option<StringLit>,
    pub ops: Vec<Operation>,
    pub inner_comments: Vec<Comment>,
    pub span: Span,
    pub comments: Comments,
}

/// A string literal, unescaped.
#[derive(Clone, Debug, PartialEq)]
pub struct StringLit {
    pub value: String,
    pub span: Span,
}

/// An elementary robot task operation (ERATO).
#[derive(Clone, Debug, PartialEq)]
pub struct Operation {
    pub kind: OpKind,
    pub span: Span,
    pub comments: Comments,
}

#[derive(Clone, Debug, PartialEq)]
pub enum OpKind {
    /// `pick P [approach d] [depart d] [speed s%]`.
    Pick {
        part: Ident,
        approach: Option<Quantity>,
        depart: Option<Quantity>,
        speed: Option<Quantity>,
    },
    /// `move P [via a, b] to pose [linear] [blend r] [speed s%]`.
    Move {
        part: Ident,
        via: Vec<Point3>,
        to: Pose,
        linear: bool,
        blend: Option<Quantity>,
        speed: Option<Quantity>,
    },
    /// `rotate P by angle about axis [speed s%]`.
    Rotate {
        part: Ident,
        angle: Quantity,
        axis: Axis,
        speed: Option<Quantity>,
    },
    /// `place P on S, … at pose [along dir] [from d] [with compliance]
    /// [depart d] [speed s%]`.
    Place {
        part: Ident,
        supports: Vec<Ident>,
        at: Pose,
        along: Option<Box<Direction>>,
        from: Option<Quantity>,
        compliance: bool,
        depart: Option<Quantity>,
        speed: Option<Quantity>,
    },
}

/// An insertion direction: an axis or a vector, in the world or in a frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Direction {
    pub dir: JointAxis,
    /// The frame it is written in (`in F`); the world's when `None`. Once
    /// `sema` has elaborated the file, every direction is in the world's.
    pub frame: Option<Ident>,
    pub span: Span,
}

impl OpKind {
    /// The `speed s%` written on the operation, if any.
    pub fn speed(&self) -> Option<&Quantity> {
        match self {
            OpKind::Pick { speed, .. }
            | OpKind::Move { speed, .. }
            | OpKind::Rotate { speed, .. }
            | OpKind::Place { speed, .. } => speed.as_ref(),
        }
    }

    /// The part the operation acts on.
    pub fn part(&self) -> &Ident {
        match self {
            OpKind::Pick { part, .. }
            | OpKind::Move { part, .. }
            | OpKind::Rotate { part, .. }
            | OpKind::Place { part, .. } => part,
        }
    }

    pub fn keyword(&self) -> &'static str {
        match self {
            OpKind::Pick { .. } => "pick",
            OpKind::Move { .. } => "move",
            OpKind::Rotate { .. } => "rotate",
            OpKind::Place { .. } => "place",
        }
    }
}

// ─────────────────────────── values ───────────────────────────

/// A number and the unit written after it, if any — or an expression.
///
/// A literal is its `value` and `unit` (`expr` is `None`). An expression
/// (`2 * pitch + 5 mm`) is kept as written in `expr`; its `value` and `unit`
/// are `0` and none as parsed, and the expression's value once `sema` has
/// elaborated the file (a number in the unit shown, or a bare number).
#[derive(Clone, Debug, PartialEq)]
pub struct Quantity {
    pub value: f64,
    pub unit: Option<Unit>,
    pub span: Span,
    pub expr: Option<std::sync::Arc<Expr>>,
}

impl Quantity {
    /// A literal number with an optional unit.
    pub fn literal(value: f64, unit: Option<Unit>, span: Span) -> Quantity {
        Quantity {
            value,
            unit,
            span,
            expr: None,
        }
    }
}

/// An arithmetic expression as written.
#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    /// `40 mm`, `0.5`.
    Number { value: f64, unit: Option<Unit> },
    /// A constant (or `pi`).
    Name(Ident),
    /// `-x`.
    Neg(Box<Expr>),
    Binary {
        op: ArithOp,
        lhs: Box<Expr>,
        rhs: Box<Expr>,
    },
    /// `sqrt(x)`, `atan2(y, x)`.
    Call { function: Ident, args: Vec<Expr> },
}

/// The arithmetic operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArithOp {
    Add,
    Sub,
    Mul,
    Div,
}

impl ArithOp {
    pub fn symbol(self) -> &'static str {
        match self {
            ArithOp::Add => "+",
            ArithOp::Sub => "-",
            ArithOp::Mul => "*",
            ArithOp::Div => "/",
        }
    }

    /// How tightly the operator binds: `*` and `/` before `+` and `-`.
    pub fn precedence(self) -> u8 {
        match self {
            ArithOp::Add | ArithOp::Sub => 1,
            ArithOp::Mul | ArithOp::Div => 2,
        }
    }
}

/// A unit: a base unit, optionally per second, squared or cubed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Unit {
    pub base: BaseUnit,
    /// 0 for `mm`, 1 for `mm/s`, 2 for `mm/s2`, 3 for `mm/s3`.
    pub per_second: u8,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BaseUnit {
    Millimetre,
    Centimetre,
    Metre,
    Degree,
    Radian,
    Second,
    Millisecond,
}

impl BaseUnit {
    pub const ALL: [BaseUnit; 7] = [
        BaseUnit::Millimetre,
        BaseUnit::Centimetre,
        BaseUnit::Metre,
        BaseUnit::Degree,
        BaseUnit::Radian,
        BaseUnit::Second,
        BaseUnit::Millisecond,
    ];

    /// The unit written `symbol` (`mm`, `deg`, …).
    pub fn from_symbol(symbol: &str) -> Option<BaseUnit> {
        BaseUnit::ALL.into_iter().find(|b| b.symbol() == symbol)
    }

    pub fn symbol(self) -> &'static str {
        match self {
            BaseUnit::Millimetre => "mm",
            BaseUnit::Centimetre => "cm",
            BaseUnit::Metre => "m",
            BaseUnit::Degree => "deg",
            BaseUnit::Radian => "rad",
            BaseUnit::Second => "s",
            BaseUnit::Millisecond => "ms",
        }
    }
}

impl std::fmt::Display for Unit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.base.symbol())?;
        match self.per_second {
            0 => Ok(()),
            1 => f.write_str("/s"),
            n => write!(f, "/s{n}"),
        }
    }
}

/// `lo..hi`.
#[derive(Clone, Debug, PartialEq)]
pub struct Range {
    pub lo: Quantity,
    pub hi: Quantity,
    pub span: Span,
}

/// `(x, y, z)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Point3 {
    pub coords: [Quantity; 3],
    pub span: Span,
}

/// `(x, y)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Point2 {
    pub coords: [Quantity; 2],
    pub span: Span,
}

/// `(x, y, z) [yaw a] [in F]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Pose {
    pub position: Point3,
    pub yaw: Option<Quantity>,
    /// The frame the pose is written in (`in F`); the world's when `None`.
    /// Once `sema` has elaborated the file, every pose is in the world's.
    pub frame: Option<Ident>,
    pub span: Span,
}

/// A coordinate axis with a sense: `x`, `-y`, `+z`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Axis {
    pub dim: Dim,
    /// `-x` rather than `x` (or `+x`, which means the same).
    pub negative: bool,
    pub span: Span,
}

impl std::fmt::Display for Axis {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.negative {
            f.write_str("-")?;
        }
        f.write_str(self.dim.name())
    }
}
