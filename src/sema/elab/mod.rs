//! Elaboration: the language as written → the core that the checks read.
//!
//! A workcell written in several blocks of one name (a shared cell
//! included, then the program's stocks) is made one, its members in order.
//! Constants and expressions are evaluated with their dimensions
//! ([`eval`]), patterns made the unions of their copies ([`patterns`]), and
//! poses written in frames taken to the world ([`frames`]).
//! The file as written is kept for the printer (`fmt`, `resequence` print
//! what the user wrote); the rest of `sema` reads the elaborated copy, in
//! which every quantity is a literal in the file's units and every pose is
//! in the world's frame. A value that cannot be computed is reported once,
//! where it is written, and reads as NaN, which no later check reports again.

mod chain;
mod eval;
mod frames;
mod patterns;
mod walk;

use super::error::SemaError;
use super::units::Units;
use crate::syntax::ast::{File, Item, Quantity};

/// The file with its workcell blocks joined, its constants, expressions,
/// patterns and frames resolved.
pub(super) fn elaborate(file: &File, units: &Units, errors: &mut Vec<SemaError>) -> File {
    let consts = file.items.iter().filter_map(|item| match item {
        Item::Const(c) => Some(c),
        _ => None,
    });
    let mut evaluator = eval::Evaluator::new(consts.clone(), units, errors);
    // Every constant is evaluated, used or not, so that each reports its
    // problems, once.
    for decl in consts {
        evaluator.declared(decl, errors);
    }

    let mut core = file.clone();
    continue_workcells(&mut core);
    walk::quantities(&mut core, &mut |q: &mut Quantity| {
        if q.expr.is_some() {
            let span = q.span;
            *q = evaluator
                .quantity(q, errors)
                .and_then(|v| evaluator.as_quantity(v, span, errors))
                .unwrap_or_else(|| Quantity::literal(f64::NAN, None, span));
        }
    });
    walk::csgs(&mut core, &mut |csg| patterns::expand(csg, errors));
    let mut frames = frames::Frames::new(&core, &evaluator.canon);
    walk::poses(&mut core, &mut |pose, use_| {
        frames.apply(pose, use_, errors)
    });
    walk::directions(&mut core, &mut |direction| frames.turn(direction, errors));
    core
}

/// Join the blocks of a workcell written more than once under one name into
/// the first.
fn continue_workcells(file: &mut File) {
    let mut first: Vec<(String, usize)> = Vec::new();
    let mut items = Vec::with_capacity(file.items.len());
    for item in std::mem::take(&mut file.items) {
        let Item::Workcell(w) = item else {
            items.push(item);
            continue;
        };
        match first.iter().find(|(name, _)| *name == w.name.name) {
            Some(&(_, at)) => {
                if let Item::Workcell(target) = &mut items[at] {
                    target.members.extend(w.members);
                }
            }
            None => {
                first.push((w.name.name.clone(), items.len()));
                items.push(Item::Workcell(w));
            }
        }
    }
    file.items = items;
}
