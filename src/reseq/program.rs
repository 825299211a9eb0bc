//! One re-ordered program: the taught tasks in a new order, printed,
//! checked and compiled, a colliding taught `move` dropped.

use crate::diagnostics::{BoxedDiagnostic, SourceFile};
use crate::plan::Plan;
use crate::syntax::ast::{Comment, File, Item, OpKind, Span};
use crate::syntax::{print, printer};
use crate::traj::KinError;

/// One re-programmed program.
#[derive(Clone, Debug)]
pub struct Program {
    /// The canonical text, headed by its sequence number, order and cycle time.
    pub text: String,
    /// The cycle time of the compiled program, seconds.
    pub cycle: f64,
    /// The taught `move`s dropped because they would collide in this order.
    pub dropped: Vec<String>,
}

/// A re-ordered program that does not compile: its text and why.
pub struct Failure {
    pub text: String,
    pub diagnostics: Vec<BoxedDiagnostic>,
}

/// The taught program with its tasks in `order` (taught indices), checked and
/// compiled; `number` is its sequence number, for the header. A taught
/// `move` that collides in this order is compiled as a path planned around
/// the obstacle, and the header says so; where no path is found, the move is
/// dropped (the collision names its task and operation) and the program
/// compiled again.
pub fn program(ast: &File, plan: &Plan, order: &[usize], number: &str) -> Result<Program, Failure> {
    let mut file = reordered(ast, order);
    let mut dropped = Vec::new();
    loop {
        let text = print(&file);
        let source = SourceFile::new(format!("sequence {number}"), text.clone());
        let failure = |diagnostics| Failure {
            text: text.clone(),
            diagnostics,
        };
        let (model, scene, mut diagnostics) =
            crate::checked_program(&source, "a re-programmed sequence").map_err(failure)?;
        match crate::traj::lower(&model, &scene) {
            Ok(compiled) => {
                let cycle = compiled.trajectory.duration();
                let planned: Vec<String> = compiled
                    .detours
                    .iter()
                    .map(|d| {
                        format!(
                            "`{}` would meet `{}` (`{}`); compiled as a path around it, {} waypoints",
                            compiled.trajectory.steps[d.step].label,
                            d.hit.other,
                            d.hit.what,
                            d.waypoints.len()
                        )
                    })
                    .collect();
                let header = header(plan, order, number, cycle, &dropped, &planned);
                let mut with_header = file.clone();
                prepend_comments(&mut with_header, header);
                return Ok(Program {
                    text: print(&with_header),
                    cycle,
                    dropped,
                });
            }
            Err(errors) => {
                // A collision on a taught move: drop the move, say so, retry.
                let removed = errors.iter().find_map(|e| match e {
                    KinError::Collision { hit, .. } => {
                        remove_move(&mut file, hit.task, hit.op, &e.to_string())
                    }
                    _ => None,
                });
                match removed {
                    Some(removed) => dropped.push(removed),
                    None => {
                        diagnostics.extend(crate::diagnostics::boxed(errors));
                        return Err(failure(diagnostics));
                    }
                }
            }
        }
    }
}

/// The program of `ast` with its tasks in `order`.
pub fn reordered(ast: &File, order: &[usize]) -> File {
    let mut file = ast.clone();
    for item in &mut file.items {
        if let Item::Program(p) = item {
            let tasks = std::mem::take(&mut p.tasks);
            p.tasks = order
                .iter()
                .filter_map(|&i| tasks.get(i).cloned())
                .collect();
        }
    }
    file
}

fn header(
    plan: &Plan,
    order: &[usize],
    number: &str,
    cycle: f64,
    dropped: &[String],
    planned: &[String],
) -> Vec<String> {
    let mut lines = vec![
        format!("// SeqNo : {number} {}", plan.sequence_text(order)),
        format!("// Cycle time: {} s", crate::base::rounded(cycle, 3)),
        "// Re-programmed by asmc resequence from the taught program.".to_string(),
    ];
    for d in dropped {
        lines.push(format!("// Dropped, it would collide in this order: {d}"));
    }
    for p in planned {
        lines.push(format!("// Planned around, in this order: {p}"));
    }
    lines
}

/// Put comment lines at the head of the file.
fn prepend_comments(file: &mut File, lines: Vec<String>) {
    let comments: Vec<Comment> = lines
        .into_iter()
        .map(|text| Comment {
            text,
            span: Span::SYNTHETIC,
        })
        .collect();
    let leading = match (&mut file.units, file.items.first_mut()) {
        (Some(units), _) => &mut units.comments.leading,
        (None, Some(Item::Part(p))) => &mut p.comments.leading,
        (None, Some(Item::Solid(s))) => &mut s.comments.leading,
        (None, Some(Item::Workcell(w))) => &mut w.comments.leading,
        (None, Some(Item::Program(p))) => &mut p.comments.leading,
        (None, None) => &mut file.trailing_comments,
    };
    // The taught program's own header comments come after ours.
    let own = std::mem::take(leading);
    leading.extend(comments);
    leading.extend(
        own.into_iter()
            .filter(|c| !c.text.starts_with("// SeqNo :")),
    );
}

/// Remove a `move` (only a move may go: the other operations are the task),
/// leaving a comment in its place; the removed operation's text.
fn remove_move(file: &mut File, task: usize, op: usize, note: &str) -> Option<String> {
    for item in &mut file.items {
        if let Item::Program(p) = item {
            let t = p.tasks.get_mut(task)?;
            if !matches!(t.ops.get(op)?.kind, OpKind::Move { .. }) {
                return None;
            }
            let removed = t.ops.remove(op);
            let text = printer::operation(&removed.kind);
            let comment = Comment {
                text: format!("// asmc: removed `{text}`: {note}"),
                span: Span::SYNTHETIC,
            };
            match t.ops.get_mut(op) {
                Some(next) => next.comments.leading.insert(0, comment),
                None => t.inner_comments.insert(0, comment),
            }
            return Some(text);
        }
    }
    None
}

/// The thesis' rule of §6.2.4: larger parts first (by volume), ties by the
/// taught order, among the parts whose predecessors are placed.
pub fn larger_first(plan: &Plan, volumes: &[f64]) -> Vec<usize> {
    let n = plan.parts.len();
    let mut placed = vec![false; n];
    let mut order = Vec::with_capacity(n);
    for _ in 0..n {
        let next = (0..n)
            .filter(|&x| !placed[x] && plan.poset.preds[x].iter().all(|&p| placed[p]))
            .max_by(|&a, &b| volumes[a].total_cmp(&volumes[b]).then(b.cmp(&a)));
        let Some(x) = next else { break };
        placed[x] = true;
        order.push(x);
    }
    order
}
