//! The names of a file, from its parse tree: every declaration (a part, a
//! solid, a constant, a frame, the workcell, its table, robot, joints and
//! gripper, the program and its tasks) and every use of a declared name, with
//! their byte spans: what definition, references, rename, completion and
//! the outline need. Names are file-wide, one namespace: the checker refuses
//! two declarations of one name (but a workcell continued, `workcell Cell
//! { … }` again, which is the same workcell).

use crate::syntax::grammar::{AsmParser, Rule};
use pest::Parser;
use pest::iterators::Pair;

/// What a declaration declares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Constant,
    Frame,
    Solid,
    Part,
    Workcell,
    Table,
    Robot,
    Joint,
    Gripper,
    Program,
    Task,
}

impl Kind {
    pub fn word(self) -> &'static str {
        match self {
            Kind::Constant => "constant",
            Kind::Frame => "frame",
            Kind::Solid => "solid",
            Kind::Part => "part",
            Kind::Workcell => "workcell",
            Kind::Table => "table",
            Kind::Robot => "robot",
            Kind::Joint => "joint",
            Kind::Gripper => "gripper",
            Kind::Program => "program",
            Kind::Task => "task",
        }
    }

    /// The rule whose first name it declares.
    fn of(rule: Rule) -> Option<Kind> {
        Some(match rule {
            Rule::const_decl => Kind::Constant,
            Rule::frame_decl => Kind::Frame,
            Rule::solid_decl => Kind::Solid,
            Rule::part_decl => Kind::Part,
            Rule::workcell => Kind::Workcell,
            Rule::table_decl => Kind::Table,
            Rule::robot_decl => Kind::Robot,
            Rule::joint_decl => Kind::Joint,
            Rule::gripper_decl => Kind::Gripper,
            Rule::program => Kind::Program,
            Rule::task => Kind::Task,
            _ => return None,
        })
    }
}

/// A name where it is written.
#[derive(Clone, Debug, PartialEq)]
pub struct Occurrence {
    pub name: String,
    /// Byte offsets `[start, end)`.
    pub span: (usize, usize),
    /// `Some` where it is declared, with the span of the whole declaration.
    pub declares: Option<(Kind, (usize, usize))>,
}

/// Every name of a file that parses (`None` for one that does not), in
/// source order; uses of names the file does not declare (a robot's
/// dimension, a function, a joint of an included cell) are left out.
pub fn index(text: &str) -> Option<Vec<Occurrence>> {
    index_with(text, &std::collections::HashSet::new())
}

/// [`index`], keeping also the uses of the names in `elsewhere` (those the
/// files it includes declare).
pub fn index_with(
    text: &str,
    elsewhere: &std::collections::HashSet<String>,
) -> Option<Vec<Occurrence>> {
    let pairs = AsmParser::parse(Rule::file, text).ok()?;
    let mut all = Vec::new();
    for pair in pairs {
        walk(pair, &mut all);
    }
    let declared: std::collections::HashSet<String> = all
        .iter()
        .filter(|o| o.declares.is_some())
        .map(|o| o.name.clone())
        .collect();
    all.retain(|o| declared.contains(&o.name) || elsewhere.contains(&o.name));
    Some(all)
}

/// The files a text includes, as written (`include "cells/thesis.asm"`).
pub fn includes(text: &str) -> Vec<String> {
    let Ok(pairs) = AsmParser::parse(Rule::file, text) else {
        return Vec::new();
    };
    pairs
        .flatten()
        .filter(|p| p.as_rule() == Rule::include_decl)
        .filter_map(|p| {
            let string = p.into_inner().find(|c| c.as_rule() == Rule::string)?;
            let body = string.into_inner().next()?.as_str();
            Some(body.replace("\\\"", "\"").replace("\\\\", "\\"))
        })
        .collect()
}

fn walk(pair: Pair<'_, Rule>, out: &mut Vec<Occurrence>) {
    let kind = Kind::of(pair.as_rule());
    let whole = (pair.as_span().start(), pair.as_span().end());
    let mut first = true;
    for child in pair.into_inner() {
        if child.as_rule() == Rule::ident {
            let span = (child.as_span().start(), child.as_span().end());
            let declares = match kind {
                // (A continued workcell declares it again: definition goes
                // to the first.)
                Some(k) if first => Some((k, whole)),
                _ => None,
            };
            first = false;
            out.push(Occurrence {
                name: child.as_str().to_string(),
                span,
                declares,
            });
        } else {
            if !crate::syntax::grammar::is_trivia(child.as_rule()) {
                first = false;
            }
            walk(child, out);
        }
    }
}

/// The occurrence whose span holds `offset` (its end included: a cursor just
/// after a name is on it).
pub fn at(index: &[Occurrence], offset: usize) -> Option<&Occurrence> {
    index
        .iter()
        .find(|o| o.span.0 <= offset && offset <= o.span.1)
}

/// The declaration of `name` (the first, for a continued workcell).
pub fn declaration<'a>(index: &'a [Occurrence], name: &str) -> Option<&'a Occurrence> {
    index
        .iter()
        .find(|o| o.name == name && o.declares.is_some())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn declarations_and_uses() {
        let text = "units mm deg\npart P1 = box(1, 1, 1)\nsolid S = box(1, 1, 1)\npart P2 = S\n";
        let index = index(text).expect("parses");
        let names: Vec<(&str, bool)> = index
            .iter()
            .map(|o| (o.name.as_str(), o.declares.is_some()))
            .collect();
        assert_eq!(
            names,
            [("P1", true), ("S", true), ("P2", true), ("S", false)]
        );
        let s = text.find("S =").expect("S");
        assert_eq!(declaration(&index, "S").map(|o| o.span), Some((s, s + 1)));
        let used = text.rfind('S').expect("the use");
        assert_eq!(at(&index, used).map(|o| o.declares.is_none()), Some(true));
    }
}
