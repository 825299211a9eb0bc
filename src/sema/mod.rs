//! Phase 2: the syntax tree → a checked [`Model`], with every problem found.
//!
//! Names are resolved, units converted to SI, values and the workcell checked,
//! and the program's task rules followed op by op (what the gripper holds,
//! what each part rests on). All problems are reported at once, each with a
//! stable code (`asmc::E01xx`, warnings `asmc::W01xx`).

mod chains;
mod elab;
pub(crate) mod error;
mod library;
pub mod model;
mod params;
mod program;
mod robot;
mod solids;
pub(crate) mod units;
mod urdf;
mod workcell;

pub use error::SemaError;
pub use model::Model;

use crate::suggest;
use crate::syntax::Span;
use crate::syntax::ast::{File, Item, PartDecl, Program, SolidDecl, Workcell};
use model::Part;
use std::collections::HashMap;

/// What checking a file gives: the model, when the file has a program and no
/// errors, and every diagnostic (errors and warnings).
pub struct Analysis {
    pub model: Option<Model>,
    pub diagnostics: Vec<SemaError>,
}

impl Analysis {
    pub fn has_errors(&self) -> bool {
        self.diagnostics.iter().any(|d| !d.is_warning())
    }
}

impl SemaError {
    /// E0106 for `name` used in its own definition, through `path` (the
    /// names from the first of the cycle back to `name`).
    pub(crate) fn cycle(kind: &'static str, name: &str, path: &[&str], span: Span) -> SemaError {
        let help = if path.len() <= 1 {
            format!("`{name}` cannot be defined through itself; define it without `{name}`")
        } else {
            let mut names = path.to_vec();
            names.push(name);
            format!(
                "the cycle is {}; define one of them without the others",
                names.join(" → ")
            )
        };
        SemaError::Cycle {
            kind,
            name: name.to_string(),
            span,
            help,
        }
    }

    pub fn is_warning(&self) -> bool {
        matches!(self, SemaError::UnusedSolid { .. })
    }
}

/// Check a parsed file.
pub fn analyse(file: &File) -> Analysis {
    analyse_in(file, None)
}

/// Check a parsed file that lives in `dir` (where the files it names, such
/// as a robot's URDF, are found; the working directory when `None`).
pub fn analyse_in(file: &File, dir: Option<&std::path::Path>) -> Analysis {
    let mut errors = Vec::new();
    let units = units::Units::from_decl(file.units.as_ref(), &mut errors);
    let core = elab::elaborate(file, &units, &mut errors);
    let file = &core;

    let Declared {
        solids,
        parts,
        names: declared,
        workcell,
        program,
    } = declarations(file, &mut errors);

    let part_names = program::PartNames {
        index: parts
            .iter()
            .enumerate()
            .map(|(i, p)| (p.name.name.as_str(), i))
            .collect(),
        names: parts.iter().map(|p| p.name.name.as_str()).collect(),
        spans: parts.iter().map(|p| p.name.span).collect(),
    };
    let mut resolver = solids::Solids::new(solids.clone(), part_names.names.clone(), &units, dir);
    let shapes: Vec<_> = parts
        .iter()
        .map(|p| resolver.resolve(&p.body, &mut errors))
        .collect();

    let cell = workcell.map(|w| {
        workcell::check(
            w,
            &units,
            &mut resolver,
            &part_names.names,
            dir,
            &mut errors,
        )
    });
    if let Some(table) = workcell.and_then(table_name)
        && let Some(&first) = declared.get(table.name.as_str())
    {
        errors.push(SemaError::Duplicate {
            kind: "name",
            name: table.name.clone(),
            span: table.span,
            first,
        });
    }

    let mut sorted: Vec<&SolidDecl> = solids.values().copied().collect();
    sorted.sort_by_key(|s| s.span.start);
    for decl in sorted {
        resolver.check_decl(decl, &mut errors);
        if !resolver.is_used(&decl.name.name) {
            errors.push(SemaError::UnusedSolid {
                name: decl.name.name.clone(),
                span: decl.name.span,
            });
        }
    }

    let checked = program.map(|prog| {
        check_cell_name(prog, cell.as_ref(), &mut errors);
        let cx = program::Context {
            units: &units,
            parts: &part_names,
            table: cell
                .as_ref()
                .and_then(|c| c.table.as_ref())
                .map(|t| t.name.as_str()),
            stocks: cell.as_ref().map(|c| &c.stocks),
            robot: cell.as_ref().and_then(|c| c.robot.as_ref()),
        };
        program::check(prog, &cx, &mut errors)
    });
    if program.is_some() && workcell.is_none() {
        let span = program.map_or(Span::SYNTHETIC, |p| p.cell.span);
        errors.push(SemaError::MissingItem {
            what: "workcell",
            span,
            help: "a program runs in a workcell: declare `workcell Cell { table … robot … gripper … }`".into(),
        });
    }

    let failed = errors.iter().any(|e| !e.is_warning());
    let model = match (failed, cell, checked, program) {
        (false, Some(cell), Some(checked), Some(prog)) => {
            assemble(&part_names, &parts, &shapes, cell, checked, prog)
        }
        _ => None,
    };
    errors.sort_by_key(first_offset);
    units.one_missing_unit_per_dimension(&mut errors);
    Analysis {
        model,
        diagnostics: errors,
    }
}

/// The items of a file, and the names they declare (parts and solids share
/// one namespace): duplicates and second workcells or programs reported.
struct Declared<'f> {
    solids: HashMap<&'f str, &'f SolidDecl>,
    parts: Vec<&'f PartDecl>,
    names: HashMap<&'f str, Span>,
    workcell: Option<&'f Workcell>,
    program: Option<&'f Program>,
}

fn declarations<'f>(file: &'f File, errors: &mut Vec<SemaError>) -> Declared<'f> {
    let mut solids: HashMap<&str, &SolidDecl> = HashMap::new();
    let mut parts: Vec<&PartDecl> = Vec::new();
    let mut declared: HashMap<&str, Span> = HashMap::new();
    let mut workcell: Option<&Workcell> = None;
    let mut program: Option<&Program> = None;
    for item in &file.items {
        let name = match item {
            Item::Solid(s) => &s.name,
            Item::Part(p) => &p.name,
            Item::Frame(f) => &f.name,
            // Constants have their own names, checked by `elab`; the driver
            // puts an included file's items in the place of its `include`.
            Item::Const(_) | Item::Include(_) => continue,
            Item::Workcell(w) => {
                match workcell {
                    Some(first) => errors.push(SemaError::SecondItem {
                        what: "workcell",
                        span: w.name.span,
                        first: first.name.span,
                    }),
                    None => workcell = Some(w),
                }
                continue;
            }
            Item::Program(p) => {
                match program {
                    Some(first) => errors.push(SemaError::SecondItem {
                        what: "program",
                        span: p.name.span,
                        first: first.name.span,
                    }),
                    None => program = Some(p),
                }
                continue;
            }
        };
        if let Some(&first) = declared.get(name.name.as_str()) {
            errors.push(SemaError::Duplicate {
                kind: match item {
                    Item::Part(_) => "part",
                    Item::Frame(_) => "frame",
                    _ => "solid",
                },
                name: name.name.clone(),
                span: name.span,
                first,
            });
            // A part named like an earlier solid is still a part, so that the
            // program's references to it do not each report it missing.
            if let Item::Part(p) = item
                && !parts.iter().any(|q| q.name.name == p.name.name)
            {
                solids.remove(p.name.name.as_str());
                parts.push(p);
            }
            continue;
        }
        declared.insert(&name.name, name.span);
        match item {
            Item::Solid(s) => {
                solids.insert(&s.name.name, s);
            }
            Item::Part(p) => parts.push(p),
            _ => {}
        }
    }

    Declared {
        solids,
        parts,
        names: declared,
        workcell,
        program,
    }
}

/// The model of a clean file: the parts in the taught order, with their
/// solids and stocks, and the workcell; `None` if a piece is missing.
fn assemble(
    part_names: &program::PartNames<'_>,
    parts: &[&PartDecl],
    shapes: &[Option<model::Solid>],
    cell: workcell::Cell<'_>,
    checked: program::Checked,
    prog: &Program,
) -> Option<Model> {
    let mut ordered = Vec::new();
    for &i in &checked.order {
        ordered.push(Part {
            name: part_names.names[i].to_string(),
            solid: shapes[i].clone()?,
            stock: *cell.stocks.get(part_names.names[i])?,
            stock_span: *cell.stock_spans.get(part_names.names[i])?,
            span: parts[i].span,
        });
    }
    Some(Model {
        parts: ordered,
        table: cell.table?,
        robot: cell.robot?,
        gripper: cell.gripper?,
        program: model::Program {
            name: prog.name.name.clone(),
            cell: prog.cell.name.clone(),
            blend: checked.blend,
            tasks: checked.tasks,
            span: prog.span,
            head: prog.name.span.to(prog.cell.span),
        },
        clearance: cell.clearance,
    })
}

/// The name of the workcell's (first) table.
fn table_name(w: &Workcell) -> Option<&crate::syntax::ast::Ident> {
    w.members.iter().find_map(|m| match &m.kind {
        crate::syntax::ast::MemberKind::Table { name, .. } => Some(name),
        _ => None,
    })
}

fn check_cell_name(
    program: &Program,
    cell: Option<&workcell::Cell<'_>>,
    errors: &mut Vec<SemaError>,
) {
    let Some(cell) = cell else { return };
    if program.cell.name != cell.name {
        let help = match suggest::closest(&program.cell.name, [cell.name]) {
            Some(s) => format!("did you mean `{s}`?"),
            None => format!("the workcell of this file is `{}`", cell.name),
        };
        errors.push(SemaError::Undefined {
            kind: "workcell",
            name: program.cell.name.clone(),
            span: program.cell.span,
            help,
        });
    }
}

/// Diagnostics are shown in source order.
fn first_offset(e: &SemaError) -> u32 {
    use miette::Diagnostic;
    e.labels()
        .and_then(|mut l| l.next())
        .map_or(u32::MAX, |l| l.offset() as u32)
}
