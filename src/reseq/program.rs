//! One re-ordered program: the taught tasks in a new order, printed,
//! checked and compiled, a colliding taught `move` dropped.

use crate::diagnostics::{BoxedDiagnostic, SourceFile};
use crate::geom::Scene;
use crate::plan::Plan;
use crate::sema::Model;
use crate::sema::model::{OpKind as ModelOp, Task};
use crate::syntax::ast::{Comment, File, Item, OpKind, Span};
use crate::syntax::{print, printer};
use crate::traj::KinError;
use crate::traj::lower::{Cell, Failed, Lowering};
use std::collections::HashMap;
use std::path::Path;
use std::sync::{Arc, Mutex};

/// One re-programmed program.
#[derive(Clone, Debug)]
pub struct Program {
    /// The canonical text, headed by its sequence number, order and cycle time.
    pub text: String,
    /// The cycle time of the compiled program, seconds.
    pub cycle: f64,
    /// The cycle time as the sum of the times of the tasks and of the
    /// return home, each in whole picoseconds: exact and additive in any
    /// order, as the exact optimiser needs.
    pub picos: u64,
    /// The taught `move`s dropped because they would collide in this order.
    pub dropped: Vec<String>,
}

/// A re-ordered program that does not compile: its text (with the files it
/// includes, to show the diagnostics in) and why.
pub struct Failure {
    pub source: SourceFile,
    pub diagnostics: Vec<BoxedDiagnostic>,
}

/// The taught program with its tasks in `order` (taught indices), checked and
/// compiled; `number` is its sequence number, for the header. A taught
/// `move` that collides in this order is compiled as a path planned around
/// the obstacle, and the header says so; where no path is found, the move is
/// dropped (the collision names its task and operation) and the program
/// compiled again.
pub fn program(ast: &File, plan: &Plan, order: &[usize], number: &str) -> Result<Program, Failure> {
    program_in(ast, plan, order, number, Path::new(""))
}

/// [`program`], for a program written in `dir`: its `include`s are read
/// from there.
pub fn program_in(
    ast: &File,
    plan: &Plan,
    order: &[usize],
    number: &str,
    dir: &Path,
) -> Result<Program, Failure> {
    let mut file = reordered(ast, order);
    let mut dropped = Vec::new();
    loop {
        let text = print(&file);
        let name = dir.join(format!("sequence {number}")).display().to_string();
        let source = SourceFile::new(name, text.clone());
        let failure = |diagnostics| Failure {
            source: source.clone(),
            diagnostics,
        };
        let (model, scene, mut diagnostics) =
            crate::checked_program(&source, "a re-programmed sequence").map_err(failure)?;
        match crate::traj::lower(&model, &scene) {
            Ok(compiled) => {
                let cycle = compiled.trajectory.duration();
                let planned = planned(&compiled.trajectory.steps, &compiled.detours);
                let header = header(plan, order, number, cycle, &dropped, &planned);
                let mut with_header = file.clone();
                prepend_comments(&mut with_header, header);
                let picos = task_picos(&compiled.trajectory);
                return Ok(Program {
                    text: print(&with_header),
                    cycle,
                    picos,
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

/// Re-programming with the taught program checked once: each re-ordered
/// program is the taught tasks lowered one at a time from the cell the task
/// before leaves ([`Lowering::task`]), and a task lowered from a cell is
/// remembered, so that the programs that reach the same cell before a task
/// (the same parts placed, the arm where the same task left it) share its
/// motion. Equal to re-printing, re-checking and compiling each program
/// ([`program`]), which is what a program that fails still goes through, for
/// its diagnostics.
pub struct Reprogrammer<'a> {
    ast: &'a File,
    /// Where the programs are written (their `include`s are read from there).
    dir: std::path::PathBuf,
    plan: &'a Plan,
    model: &'a Model,
    lowering: Lowering<'a>,
    memo: Mutex<HashMap<Key, Option<Arc<Run>>>>,
    /// How many task motions were lowered (not found remembered).
    lowered: std::sync::atomic::AtomicUsize,
}

/// The memory the remembered task motions may take, by estimate (a key and
/// an end cell hold a bit and a flag per part, a few hundred bytes besides):
/// past it the memory is cleared and filled again.
const MEMO_BYTES: usize = 256 << 20;

/// What a task's motion depends on: the task (`None`: the return home), the
/// parts placed, the joint values and the tool pose it starts from, and (for
/// the return home, whose gripper leaves the last part) the task before.
#[derive(Clone, PartialEq, Eq, Hash)]
struct Key {
    task: Option<usize>,
    /// The parts placed, 64 a word.
    placed: Vec<u64>,
    end: End,
}

impl Key {
    fn new(task: Option<usize>, cell: &Cell) -> Key {
        let mut end = End::of(cell);
        // Only the return home depends on the task before.
        if task.is_some() {
            end.last = None;
        }
        Key {
            task,
            placed: cell
                .placed
                .chunks(64)
                .map(|c| c.iter().rev().fold(0u64, |w, &p| w << 1 | u64::from(p)))
                .collect(),
            end,
        }
    }
}

/// Where a task leaves the cell besides the parts placed: the task, and
/// the joint values and tool pose it ends at, as bits, so that states
/// compare exactly (the memory's keys, the optimiser's states).
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct End {
    pub last: Option<usize>,
    q: Vec<u64>,
    tool: [u64; 4],
}

impl End {
    pub fn of(cell: &Cell) -> End {
        let p = cell.tool.position;
        End {
            last: cell.last,
            q: cell.q.iter().map(|x| x.to_bits()).collect(),
            tool: [p[0], p[1], p[2], cell.tool.yaw].map(f64::to_bits),
        }
    }

    /// The cell of this state with the tasks `done` (by taught index).
    pub fn cell(&self, model: &Model, done: impl Fn(usize) -> bool) -> Cell {
        let mut placed = vec![false; model.parts.len()];
        for (t, task) in model.program.tasks.iter().enumerate() {
            placed[task.part.0] = done(t);
        }
        let [x, y, z, yaw] = self.tool.map(f64::from_bits);
        Cell {
            placed,
            q: self.q.iter().map(|&b| f64::from_bits(b)).collect(),
            tool: crate::kin::ToolPose {
                position: [x, y, z],
                yaw,
            },
            last: self.last,
        }
    }
}

/// A task done from a cell: its time, the cell it leaves, the taught
/// `move`s dropped (their index at the time, and why), the paths planned.
#[derive(Clone, Debug)]
pub struct Run {
    /// The time, s, and in whole picoseconds.
    pub seconds: f64,
    pub picos: u64,
    pub end: Cell,
    pub dropped: Vec<(usize, String)>,
    pub planned: Vec<String>,
}

impl<'a> Reprogrammer<'a> {
    /// `model` and `scene` are the taught program's, `ast` its syntax.
    pub fn new(ast: &'a File, plan: &'a Plan, model: &'a Model, scene: &'a Scene) -> Self {
        Reprogrammer {
            ast,
            dir: std::path::PathBuf::new(),
            plan,
            model,
            lowering: Lowering::new(model, scene),
            memo: Mutex::new(HashMap::new()),
            lowered: Default::default(),
        }
    }

    /// The re-programmer of programs written in `dir`: the paths of the
    /// `ast`'s `include`s are relative to it ([`crate::include::rebase`]).
    pub fn in_dir(self, dir: &Path) -> Self {
        Reprogrammer {
            dir: dir.to_path_buf(),
            ..self
        }
    }

    pub fn model(&self) -> &'a Model {
        self.model
    }

    pub fn plan(&self) -> &'a Plan {
        self.plan
    }

    /// How many task motions were lowered so far (each once from a cell).
    pub fn lowerings(&self) -> usize {
        self.lowered.load(std::sync::atomic::Ordering::Relaxed)
    }

    /// The program of the tasks in `order`; `number` its sequence number.
    pub fn program(&self, order: &[usize], number: &str) -> Result<Program, Failure> {
        let Some(runs) = self.runs(order) else {
            // It fails: its own check and compile say why, where.
            return program_in(self.ast, self.plan, order, number, &self.dir);
        };
        let cycle: f64 = runs.iter().map(|r| r.seconds).sum();
        let picos = runs.iter().map(|r| r.picos).sum();
        let mut file = reordered(self.ast, order);
        let mut dropped = Vec::new();
        let mut planned = Vec::new();
        for (position, run) in runs.iter().enumerate() {
            for (op, note) in &run.dropped {
                dropped.extend(remove_move(&mut file, position, *op, note));
            }
            planned.extend(run.planned.iter().cloned());
        }
        let header = header(self.plan, order, number, cycle, &dropped, &planned);
        prepend_comments(&mut file, header);
        Ok(Program {
            text: print(&file),
            cycle,
            picos,
            dropped,
        })
    }

    /// The runs of the tasks in `order` and of the return home, each from
    /// where the one before leaves the cell; `None` if one fails.
    pub fn runs(&self, order: &[usize]) -> Option<Vec<Arc<Run>>> {
        let mut cell = Cell::start(self.model);
        let mut runs = Vec::with_capacity(order.len() + 1);
        for task in order.iter().map(|&t| Some(t)).chain([None]) {
            let run = self.run(task, &cell)?;
            cell = run.end.clone();
            runs.push(run);
        }
        Some(runs)
    }

    /// Task `task` (`None`: the return home) from `cell`, remembered.
    pub fn run(&self, task: Option<usize>, cell: &Cell) -> Option<Arc<Run>> {
        let key = Key::new(task, cell);
        if let Some(run) = self.lock().get(&key) {
            return run.clone();
        }
        self.lowered
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let run = self.lowered(task, cell).map(Arc::new);
        let mut memo = self.lock();
        let entry = 9 * self.model.parts.len() / 8 + 512;
        if memo.len() >= (MEMO_BYTES / entry).max(1_000) {
            memo.clear();
        }
        memo.insert(key, run.clone());
        run
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, HashMap<Key, Option<Arc<Run>>>> {
        self.memo.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// Lower a task from a cell; a taught `move` that collides is dropped
    /// and the task lowered again, as [`program`] does.
    fn lowered(&self, task: Option<usize>, cell: &Cell) -> Option<Run> {
        let Some(t) = task else {
            let piece = self.lowering.home(cell, true);
            return piece.failure.is_none().then(|| Run {
                seconds: piece.duration,
                picos: picos(piece.duration),
                planned: planned(&piece.steps, &piece.detours),
                end: piece.end,
                dropped: Vec::new(),
            });
        };
        let mut taught: Task = self.model.program.tasks[t].clone();
        let mut dropped = Vec::new();
        loop {
            let piece = self.lowering.task(cell, t, &taught, true);
            let Some((_, failure)) = piece.failure else {
                return Some(Run {
                    seconds: piece.duration,
                    picos: picos(piece.duration),
                    planned: planned(&piece.steps, &piece.detours),
                    end: piece.end,
                    dropped,
                });
            };
            let Failed::Collision(hit, _) = &failure else {
                return None;
            };
            let op = hit.op;
            if !matches!(taught.ops.get(op)?.kind, ModelOp::Move { .. }) {
                return None;
            }
            let trajectory = crate::traj::Trajectory {
                robot: self.lowering.robot(),
                steps: piece.steps,
                segments: Vec::new(),
            };
            dropped.push((op, failure.into_error(&trajectory, 0, 0.0).to_string()));
            taught.ops.remove(op);
        }
    }
}

/// The sum of the times of a program's tasks (and of its return home),
/// each in whole picoseconds, as [`Reprogrammer::program`] adds them.
fn task_picos(trajectory: &crate::traj::Trajectory) -> u64 {
    let mut times: Vec<(Option<usize>, f64)> = Vec::new();
    for s in &trajectory.segments {
        let task = trajectory.step_of(s).task;
        match times.last_mut() {
            Some((t, d)) if *t == task => *d += s.duration,
            _ => times.push((task, s.duration)),
        }
    }
    times.iter().map(|(_, d)| picos(*d)).sum()
}

/// Seconds as whole picoseconds (a cycle of 24 h is 8.64·10¹⁶ of them).
pub fn picos(seconds: f64) -> u64 {
    (seconds * 1e12).round() as u64
}

/// What programs are ranked by: the cycle time in whole microseconds, so
/// that programs the same but for the rounding of their sums (the
/// pendulum's spacers in any order) are equally fast, and the one of the
/// smaller SeqNo goes first.
pub fn rank(picos: u64) -> u64 {
    picos.saturating_add(500_000) / 1_000_000
}

/// The header's line for each path planned around an obstacle (`detours`
/// of `steps`).
fn planned(
    steps: &[crate::traj::steps::Step],
    detours: &[crate::traj::lower::Detour],
) -> Vec<String> {
    detours
        .iter()
        .map(|d| {
            format!(
                "`{}` would meet `{}` (`{}`); compiled as a path around it, {} waypoints",
                steps[d.step].label,
                d.hit.other,
                d.hit.what,
                d.waypoints.len()
            )
        })
        .collect()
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
        (None, Some(item)) => &mut item.comments_mut().leading,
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
