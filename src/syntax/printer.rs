//! The canonical printer: one layout for `asmc fmt` and every emitted program.
//!
//! Layout: two-space indentation; one statement per line; a blank line between
//! top-level items, except between consecutive `include`s, `const`s, `frame`s, `part`s or
//! `solid`s; a blank line between tasks. Numbers are printed in their shortest
//! exact form, a unit after a space (`90 deg/s`). Expressions are printed as
//! written, constants by name; parentheses appear in arithmetic and CSG
//! expressions only where precedence needs them. `parse(print(ast)) == ast`.

use super::ast::*;
use crate::base::number;
use std::fmt::Write;

/// Print a file in canonical form.
pub fn print(file: &File) -> String {
    let mut p = Printer::default();
    p.file(file);
    p.out
}

/// Print one CSG expression (used by diagnostics and dumps).
pub fn print_csg(csg: &Csg) -> String {
    let mut s = String::new();
    csg_into(&mut s, csg, 0);
    s
}

/// Print a quantity as written: `value [unit]`, or its expression.
pub fn quantity(q: &Quantity) -> String {
    match &q.expr {
        Some(e) => expr(e),
        None => literal(q.value, q.unit),
    }
}

fn literal(value: f64, unit: Option<Unit>) -> String {
    match unit {
        Some(unit) => format!("{} {unit}", number(value)),
        None => number(value),
    }
}

/// Print an expression, with parentheses only where precedence needs them.
pub fn expr(e: &Expr) -> String {
    let mut s = String::new();
    expr_into(&mut s, e);
    s
}

fn expr_into(s: &mut String, e: &Expr) {
    // Whether `e` must be parenthesised as an operand binding at `at`
    // (operators of lower precedence, or equal on the right of a left-
    // associative one).
    let binds_looser =
        |e: &Expr, at: u8| matches!(&e.kind, ExprKind::Binary { op, .. } if op.precedence() < at);
    let operand = |s: &mut String, e: &Expr, parens: bool| {
        if parens {
            s.push('(');
        }
        expr_into(s, e);
        if parens {
            s.push(')');
        }
    };
    match &e.kind {
        ExprKind::Number { value, unit } => s.push_str(&literal(*value, *unit)),
        ExprKind::Name(name) => s.push_str(&name.name),
        ExprKind::Neg(inner) => {
            s.push('-');
            // `-5` would read back as the literal; `-(5)` is the negation.
            let parens = matches!(
                inner.kind,
                ExprKind::Number { .. } | ExprKind::Binary { .. }
            );
            operand(s, inner, parens);
        }
        ExprKind::Binary { op, lhs, rhs } => {
            let at = op.precedence();
            operand(s, lhs, binds_looser(lhs, at));
            write!(s, " {} ", op.symbol()).ok();
            operand(s, rhs, binds_looser(rhs, at + 1));
        }
        ExprKind::Call { function, args } => {
            s.push_str(&function.name);
            s.push('(');
            for (i, arg) in args.iter().enumerate() {
                if i > 0 {
                    s.push_str(", ");
                }
                expr_into(s, arg);
            }
            s.push(')');
        }
    }
}

#[derive(Default)]
struct Printer {
    out: String,
    indent: usize,
}

impl Printer {
    fn line(&mut self, text: &str) {
        for _ in 0..self.indent {
            self.out.push_str("  ");
        }
        self.out.push_str(text);
        self.out.push('\n');
    }

    fn blank(&mut self) {
        if !self.out.is_empty() && !self.out.ends_with("\n\n") {
            self.out.push('\n');
        }
    }

    fn comments(&mut self, comments: &[Comment]) {
        for c in comments {
            self.line(&c.text);
        }
    }

    /// A statement: its leading comments, its text, its trailing comments.
    fn statement(&mut self, comments: &Comments, text: &str) {
        self.comments(&comments.leading);
        let mut text = text.to_string();
        for c in &comments.trailing {
            text.push(' ');
            text.push_str(&c.text);
        }
        self.line(&text);
    }

    /// A block statement: `head {`, the body, `}` with trailing comments.
    fn block(
        &mut self,
        comments: &Comments,
        head: &str,
        inner_comments: &[Comment],
        is_empty: bool,
        body: impl FnOnce(&mut Printer),
    ) {
        if is_empty && inner_comments.is_empty() {
            return self.statement(comments, &format!("{head} {{}}"));
        }
        self.comments(&comments.leading);
        self.line(&format!("{head} {{"));
        self.indent += 1;
        body(self);
        self.comments(inner_comments);
        self.indent -= 1;
        self.statement(
            &Comments {
                leading: Vec::new(),
                trailing: comments.trailing.clone(),
            },
            "}",
        );
    }

    fn file(&mut self, file: &File) {
        if let Some(units) = &file.units {
            let names: Vec<String> = units.units.iter().map(|u| u.unit.to_string()).collect();
            self.statement(&units.comments, &format!("units {}", names.join(" ")));
        }
        let mut previous: Option<&Item> = None;
        for item in &file.items {
            let tight = matches!(
                (previous, item),
                (Some(Item::Part(_)), Item::Part(_))
                    | (Some(Item::Solid(_)), Item::Solid(_))
                    | (Some(Item::Include(_)), Item::Include(_))
                    | (Some(Item::Const(_)), Item::Const(_))
                    | (Some(Item::Frame(_)), Item::Frame(_))
            );
            if !tight {
                self.blank();
            }
            self.item(item);
            previous = Some(item);
        }
        if !file.trailing_comments.is_empty() {
            self.blank();
            self.comments(&file.trailing_comments);
        }
    }

    fn item(&mut self, item: &Item) {
        match item {
            Item::Include(i) => {
                self.statement(&i.comments, &format!("include {}", string(&i.path.value)))
            }
            Item::Const(c) => self.statement(
                &c.comments,
                &format!("const {} = {}", c.name.name, quantity(&c.value)),
            ),
            Item::Frame(f) => self.statement(
                &f.comments,
                &format!("frame {} at {}", f.name.name, pose(&f.pose)),
            ),
            Item::Solid(s) => self.statement(
                &s.comments,
                &format!("solid {} = {}", s.name.name, print_csg(&s.body)),
            ),
            Item::Part(p) => self.statement(
                &p.comments,
                &format!("part {} = {}", p.name.name, print_csg(&p.body)),
            ),
            Item::Workcell(w) => self.block(
                &w.comments,
                &format!("workcell {}", w.name.name),
                &w.inner_comments,
                w.members.is_empty(),
                |p| {
                    for m in &w.members {
                        p.member(m);
                    }
                },
            ),
            Item::Program(prog) => self.block(
                &prog.comments,
                &{
                    let mut head = format!("program {} on {}", prog.name.name, prog.cell.name);
                    distance(&mut head, "blend", &prog.blend);
                    head
                },
                &prog.inner_comments,
                prog.tasks.is_empty(),
                |p| {
                    for (i, task) in prog.tasks.iter().enumerate() {
                        if i > 0 {
                            p.blank();
                        }
                        p.task(task);
                    }
                },
            ),
        }
    }

    fn member(&mut self, m: &Member) {
        match &m.kind {
            MemberKind::Table { name, body } => self.statement(
                &m.comments,
                &format!("table {} = {}", name.name, print_csg(body)),
            ),
            MemberKind::Robot(robot) => {
                let mut head = format!("robot {} {}", robot.name.name, robot.kind.keyword());
                if let Some(base) = &robot.base {
                    write!(head, " at {}", pose(base)).ok();
                }
                self.block(
                    &m.comments,
                    &head,
                    &robot.inner_comments,
                    robot.members.is_empty(),
                    |p| {
                        for rm in &robot.members {
                            p.statement(&rm.comments, &robot_member(&rm.kind));
                        }
                    },
                );
            }
            MemberKind::Gripper { name, props } => {
                let mut text = format!("gripper {}", name.name);
                for prop in props {
                    match prop {
                        GripperProp::Opening(r) => write!(text, " opening {}", range(r)),
                        GripperProp::Actuation(q) => write!(text, " actuation {}", quantity(q)),
                        GripperProp::Body(p) => write!(text, " body {}", point3(p)),
                        GripperProp::Fingers(p) => write!(text, " fingers {}", point3(p)),
                        GripperProp::Reach(q) => write!(text, " reach {}", quantity(q)),
                    }
                    .ok();
                }
                self.statement(&m.comments, &text);
            }
            MemberKind::Clearance { value } => {
                self.statement(&m.comments, &format!("clearance {}", quantity(value)))
            }
            MemberKind::Stock { part, pose: at } => {
                self.statement(&m.comments, &format!("stock {} at {}", part.name, pose(at)))
            }
            MemberKind::Home { values } => {
                let values: Vec<String> = values
                    .iter()
                    .map(|v| format!("{} {}", v.joint.name, quantity(&v.value)))
                    .collect();
                self.statement(&m.comments, &format!("home {}", values.join(", ")));
            }
        }
    }

    fn task(&mut self, task: &Task) {
        let mut head = task.label.name.clone();
        if let Some(d) = &task.description {
            write!(head, " {}", string(&d.value)).ok();
        }
        self.block(
            &task.comments,
            &head,
            &task.inner_comments,
            task.ops.is_empty(),
            |p| {
                for op in &task.ops {
                    p.statement(&op.comments, &operation(&op.kind));
                }
            },
        );
    }
}

fn robot_member(kind: &RobotMemberKind) -> String {
    match kind {
        RobotMemberKind::Param { name, value } => format!("{} {}", name.name, quantity(value)),
        RobotMemberKind::Limit { kind, value, .. } => {
            format!("{} {}", kind.keyword(), quantity(value))
        }
        RobotMemberKind::Tool { at, rpy } => {
            let mut text = format!("tool {}", point3(at));
            if let Some(r) = rpy {
                write!(text, " rpy {}", point3(r)).ok();
            }
            text
        }
        RobotMemberKind::Tip(link) => {
            let plain = link
                .value
                .chars()
                .next()
                .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
                && link
                    .value
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_')
                && !super::grammar::is_keyword(&link.value);
            if plain {
                format!("tip {}", link.value)
            } else {
                format!("tip {}", string(&link.value))
            }
        }
        RobotMemberKind::Config(pairs) => {
            let mut text = "config".to_string();
            for (group, choice) in pairs {
                write!(text, " {} {}", group.name, choice.name).ok();
            }
            text
        }
        RobotMemberKind::Joint(j) => joint(j),
    }
}

fn joint(j: &Joint) -> String {
    let mut text = format!("joint {}", j.name.name);
    if let Some((kind, _)) = j.kind {
        write!(text, " {}", kind.keyword()).ok();
    }
    match &j.axis {
        Some(JointAxis::Axis(a)) => write!(text, " {a}").ok(),
        Some(JointAxis::Vector(v)) => write!(text, " {}", point3(v)).ok(),
        None => None,
    };
    if let Some(offset) = &j.offset {
        write!(text, " at {}", point3(offset)).ok();
        if let Some(r) = &j.rpy {
            write!(text, " rpy {}", point3(r)).ok();
        }
    }
    for prop in &j.props {
        match prop {
            JointProp::Range(r) => write!(text, " range {}", range(r)),
            JointProp::Limit { kind, value, .. } => {
                write!(text, " {} {}", kind.keyword(), quantity(value))
            }
            JointProp::Param { name, value } => write!(text, " {} {}", name.name, quantity(value)),
        }
        .ok();
    }
    text
}

/// Print one operation (ERATO) on one line.
pub fn operation(op: &OpKind) -> String {
    let mut text = match op {
        OpKind::Pick {
            part,
            approach,
            depart,
            ..
        } => {
            let mut text = format!("pick {}", part.name);
            distance(&mut text, "approach", approach);
            distance(&mut text, "depart", depart);
            text
        }
        OpKind::Move {
            part,
            via,
            to,
            linear,
            blend,
            ..
        } => {
            let mut text = format!("move {}", part.name);
            if !via.is_empty() {
                let points: Vec<String> = via.iter().map(point3).collect();
                write!(text, " via {}", points.join(", ")).ok();
            }
            write!(text, " to {}", pose(to)).ok();
            if *linear {
                text.push_str(" linear");
            }
            distance(&mut text, "blend", blend);
            text
        }
        OpKind::Rotate {
            part, angle, axis, ..
        } => {
            format!("rotate {} by {} about {axis}", part.name, quantity(angle))
        }
        OpKind::Place {
            part,
            supports,
            at,
            along,
            from,
            compliance,
            depart,
            ..
        } => {
            let names: Vec<&str> = supports.iter().map(|s| s.name.as_str()).collect();
            let mut text = format!(
                "place {} on {} at {}",
                part.name,
                names.join(", "),
                pose(at)
            );
            if let Some(along) = along {
                write!(text, " along {}", direction(along)).ok();
            }
            distance(&mut text, "from", from);
            if *compliance {
                text.push_str(" with compliance");
            }
            distance(&mut text, "depart", depart);
            text
        }
    };
    if let Some(speed) = op.speed() {
        write!(text, " speed {}%", quantity(speed)).ok();
    }
    text
}

/// ` keyword d`, when `d` is written.
fn distance(text: &mut String, keyword: &str, d: &Option<Quantity>) {
    if let Some(d) = d {
        write!(text, " {keyword} {}", quantity(d)).ok();
    }
}

/// `-x`, `(0, -1, 0)`, `-x in Housing`.
pub fn direction(d: &Direction) -> String {
    let mut s = match &d.dir {
        JointAxis::Axis(a) => a.to_string(),
        JointAxis::Vector(p) => point3(p),
    };
    if let Some(frame) = &d.frame {
        write!(s, " in {}", frame.name).ok();
    }
    s
}

fn csg_into(out: &mut String, csg: &Csg, context: u8) {
    match &csg.kind {
        CsgKind::Primitive(p) => out.push_str(&primitive(p)),
        CsgKind::Mesh(m) => {
            write!(out, "mesh({}", string(&m.file.value)).ok();
            if let Some((unit, _)) = &m.unit {
                write!(out, ", {unit}").ok();
            }
            out.push(')');
        }
        CsgKind::Ref(name) => out.push_str(&name.name),
        CsgKind::Boolean { op, lhs, rhs } => {
            let prec = op.precedence();
            let parens = prec < context;
            if parens {
                out.push('(');
            }
            csg_into(out, lhs, prec);
            write!(out, " {} ", op.symbol()).ok();
            csg_into(out, rhs, prec + 1);
            if parens {
                out.push(')');
            }
        }
        CsgKind::Transformed { solid, transform } => {
            csg_into(out, solid, u8::MAX);
            write!(out, " @ {}", transform_text(transform)).ok();
        }
        CsgKind::Pattern(p) => {
            write!(out, "{}(", p.kind.keyword()).ok();
            csg_into(out, &p.solid, 0);
            write!(out, ", n: {}", quantity(&p.count)).ok();
            match &p.kind {
                PatternKind::Linear { step } => write!(out, ", step: {})", point3(step)),
                PatternKind::Polar { radius } => write!(out, ", r: {})", quantity(radius)),
            }
            .ok();
        }
    }
}

fn primitive(p: &Primitive) -> String {
    match &p.kind {
        PrimitiveKind::Box { size } => format!(
            "box({}, {}, {})",
            quantity(&size[0]),
            quantity(&size[1]),
            quantity(&size[2])
        ),
        PrimitiveKind::Cylinder { radius, height } => {
            format!("cylinder(r: {}, h: {})", quantity(radius), quantity(height))
        }
        PrimitiveKind::Prism { polygon, height } => {
            let points: Vec<String> = polygon.points.iter().map(point2).collect();
            format!("prism([{}], h: {})", points.join(", "), quantity(height))
        }
    }
}

fn transform_text(t: &Transform) -> String {
    match &t.kind {
        TransformKind::Translate(p) => format!(
            "translate({}, {}, {})",
            quantity(&p.coords[0]),
            quantity(&p.coords[1]),
            quantity(&p.coords[2])
        ),
        TransformKind::Rotate { axis, angle } => format!("rotate({axis}: {})", quantity(angle)),
    }
}

pub fn point3(p: &Point3) -> String {
    format!(
        "({}, {}, {})",
        quantity(&p.coords[0]),
        quantity(&p.coords[1]),
        quantity(&p.coords[2])
    )
}

fn point2(p: &Point2) -> String {
    format!("({}, {})", quantity(&p.coords[0]), quantity(&p.coords[1]))
}

pub fn pose(p: &Pose) -> String {
    let mut s = point3(&p.position);
    if let Some(yaw) = &p.yaw {
        write!(s, " yaw {}", quantity(yaw)).ok();
    }
    if let Some(frame) = &p.frame {
        write!(s, " in {}", frame.name).ok();
    }
    s
}

fn range(r: &Range) -> String {
    format!("{}..{}", quantity(&r.lo), quantity(&r.hi))
}

pub(crate) fn string(value: &str) -> String {
    let mut s = String::with_capacity(value.len() + 2);
    s.push('"');
    for c in value.chars() {
        match c {
            '"' => s.push_str("\\\""),
            '\\' => s.push_str("\\\\"),
            '\n' => s.push_str("\\n"),
            '\t' => s.push_str("\\t"),
            c => s.push(c),
        }
    }
    s.push('"');
    s
}
