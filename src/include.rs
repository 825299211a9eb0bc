//! Includes: a program read from several files.
//!
//! `include "cells/cranfield.asm"` stands for the items of that file (its
//! path relative to the including file's directory), which may include
//! others. Each file is read once however often it is included (a diamond
//! of includes declares its items once); a file that includes itself,
//! directly or not, is an error (E0031). An included file reads its numbers
//! in the including file's units: it may repeat the same `units` line, so
//! that it can be checked alone, but not declare others (E0032).
//!
//! The texts are laid end to end in one offset space: the main file from 0,
//! each included file after the ones read before it ([`Included::base`]), so
//! that a span tells both the file and the place, and a diagnostic is shown
//! in the file it points into. The tree the checks read has every `include`
//! replaced by the included items; the printer keeps the `include` as
//! written (`fmt`, `resequence`).

use crate::diagnostics::{Included, SourceFile};
use crate::syntax::ast::{
    Csg, CsgKind, File, Item, MemberKind, MeshRef, PartDecl, Robot, RobotKind, SolidDecl,
    StringLit, UnitsDecl,
};
use crate::syntax::{SyntaxError, parse_at};
use std::path::{Path, PathBuf};

/// `ast` (the tree of `file`) with each `include` replaced by the included
/// file's items; the files read are recorded in `file`, for diagnostics.
pub fn expand(file: &SourceFile, ast: &File) -> Result<File, Vec<SyntaxError>> {
    if !ast.items.iter().any(|i| matches!(i, Item::Include(_))) {
        return Ok(ast.clone());
    }
    let dir = Path::new(&file.name)
        .parent()
        .map_or_else(PathBuf::new, Path::to_path_buf);
    let mut reader = Reader {
        next_base: file.text.len() + 1,
        read: Vec::new(),
        seen: Vec::new(),
        stack: Vec::new(),
        errors: Vec::new(),
        units: ast.units.as_ref(),
    };
    // The main file is being read: including it again is a cycle.
    if let Ok(main) = std::fs::canonicalize(&file.name) {
        reader.stack.push((main.clone(), file.name.clone()));
        reader.seen.push(main);
    }
    let mut items = Vec::new();
    reader.splice(&ast.items, &dir, false, &mut items);
    let Reader { read, errors, .. } = reader;
    file.set_included(read);
    if !errors.is_empty() {
        return Err(errors);
    }
    Ok(File {
        units: ast.units.clone(),
        items,
        trailing_comments: Vec::new(),
    })
}

struct Reader<'a> {
    /// Where the next file read starts in the offset space.
    next_base: usize,
    read: Vec<Included>,
    /// The files read, by canonical path: each is read once.
    seen: Vec<PathBuf>,
    /// The files being read, outermost first, and how each is shown.
    stack: Vec<(PathBuf, String)>,
    errors: Vec<SyntaxError>,
    /// The main file's `units` line.
    units: Option<&'a UnitsDecl>,
}

impl Reader<'_> {
    /// Push `items` onto `out`, each `include` replaced by the items of the
    /// file it names (relative to `dir`).
    /// `included`: whether the items are an included file's.
    fn splice(&mut self, items: &[Item], dir: &Path, included: bool, out: &mut Vec<Item>) {
        for item in items {
            let Item::Include(include) = item else {
                let mut item = item.clone();
                if included {
                    files_from(&mut item, dir);
                }
                out.push(item);
                continue;
            };
            let written = &include.path.value;
            let span = include.path.span;
            let path = dir.join(written);
            let unreadable = |reason: String| SyntaxError::IncludeUnreadable {
                path: written.clone(),
                reason,
                span,
            };
            let canonical = match std::fs::canonicalize(&path) {
                Ok(c) => c,
                Err(e) => {
                    self.errors.push(unreadable(crate::io::reason(&e)));
                    continue;
                }
            };
            let shown = path.display().to_string();
            if let Some(at) = self.stack.iter().position(|(p, _)| *p == canonical) {
                let chain: Vec<&str> = self.stack[at..]
                    .iter()
                    .map(|(_, s)| s.as_str())
                    .chain([shown.as_str()])
                    .collect();
                self.errors.push(SyntaxError::IncludeCycle {
                    path: written.clone(),
                    span,
                    help: format!(
                        "the includes go round: {}; move what both need into a third file that includes neither",
                        chain.join(" → ")
                    ),
                });
                continue;
            }
            if self.seen.contains(&canonical) {
                continue;
            }
            self.seen.push(canonical.clone());
            let text = match read(&canonical, self.next_base) {
                Ok(text) => text,
                Err(reason) => {
                    self.errors.push(unreadable(reason));
                    continue;
                }
            };
            let base = self.next_base;
            self.next_base += text.len() + 1;
            let parsed = parse_at(&text, base);
            self.read.push(Included {
                base,
                file: SourceFile::new(shown.clone(), text),
            });
            let included = match parsed {
                Ok(ast) => ast,
                Err(errors) => {
                    self.errors.extend(errors);
                    continue;
                }
            };
            if let Some(units) = &included.units
                && !self.units.is_some_and(|main| same_units(main, units))
            {
                self.errors.push(SyntaxError::IncludedUnits {
                    span: units.span,
                    including: self.units.map_or(span, |u| u.span),
                });
            }
            let inner = path.parent().map_or_else(PathBuf::new, Path::to_path_buf);
            self.stack.push((canonical, shown));
            self.splice(&included.items, &inner, true, out);
            self.stack.pop();
        }
    }
}

/// The files an included item names (a robot's URDF, a part's mesh),
/// relative to the included file's directory `dir`, made absolute: the
/// checks read them from the main file's.
fn files_from(item: &mut Item, dir: &Path) {
    let absolute = |file: &mut StringLit| {
        if let Ok(path) = std::fs::canonicalize(dir.join(&file.value)) {
            file.value = path.display().to_string();
        }
    };
    match item {
        Item::Solid(SolidDecl { body, .. }) | Item::Part(PartDecl { body, .. }) => {
            meshes_in(body, &mut |m| absolute(&mut m.file));
            return;
        }
        Item::Workcell(_) => {}
        _ => return,
    }
    let Item::Workcell(w) = item else { return };
    for m in &mut w.members {
        if let MemberKind::Table { body, .. } = &mut m.kind {
            meshes_in(body, &mut |m| absolute(&mut m.file));
        }
        if let MemberKind::Robot(Robot {
            kind: RobotKind::Urdf(file),
            ..
        }) = &mut m.kind
            && let Ok(path) = std::fs::canonicalize(dir.join(&file.value))
        {
            file.value = path.display().to_string();
        }
    }
}

/// Every `mesh(…)` in a solid.
fn meshes_in(csg: &mut Csg, f: &mut dyn FnMut(&mut MeshRef)) {
    match &mut csg.kind {
        CsgKind::Mesh(m) => f(m),
        CsgKind::Boolean { lhs, rhs, .. } => {
            meshes_in(lhs, f);
            meshes_in(rhs, f);
        }
        CsgKind::Transformed { solid, .. } => meshes_in(solid, f),
        CsgKind::Pattern(p) => meshes_in(&mut p.solid, f),
        CsgKind::Primitive(_) | CsgKind::Ref(_) => {}
    }
}

/// The most bytes one included file may have.
pub const MAX_FILE_BYTES: u64 = 64 * 1024 * 1024;

/// The most bytes all the files of a program may have together: their
/// offsets are spans' 32 bits.
const MAX_TOTAL_BYTES: usize = 1 << 31;

/// The text of an included file that starts at offset `base`, or why not:
/// only a regular file is opened (a FIFO or a device would block or never
/// end), and its size is bounded before and while it is read.
fn read(path: &Path, base: usize) -> Result<String, String> {
    use crate::io::Unread;
    let bytes = crate::io::read_bounded(path, MAX_FILE_BYTES).map_err(|e| match e {
        Unread::Io(e) => crate::io::reason(&e),
        Unread::NotRegular => "it is not a regular file".into(),
        Unread::TooLarge(bytes) => format!("it is {bytes} bytes, over the limit of 64 MiB"),
    })?;
    if base + bytes.len() > MAX_TOTAL_BYTES {
        return Err("the program's files together are over 2 GiB".into());
    }
    let mut text = String::from_utf8(bytes).map_err(|_| "it is not UTF-8 text".to_string())?;
    if text.starts_with('\u{feff}') {
        text.drain(..'\u{feff}'.len_utf8());
    }
    Ok(text)
}

fn same_units(a: &UnitsDecl, b: &UnitsDecl) -> bool {
    let set = |d: &UnitsDecl| {
        let mut units: Vec<String> = d.units.iter().map(|u| u.unit.to_string()).collect();
        units.sort();
        units
    };
    set(a) == set(b)
}

/// Rewrite the paths of `ast`'s `include`s, written relative to `from`, as
/// paths relative to `to`, for the file to be written there (a re-ordered
/// program in its output directory). A path that cannot be resolved is left
/// as written (reading the program there reports it); one on another root
/// than `to` (another drive) becomes absolute.
pub fn rebase(ast: &mut File, from: &Path, to: &Path) {
    // The directory may not exist yet: its parent does.
    let to = std::fs::canonicalize(to).or_else(|e| match (to.parent(), to.file_name()) {
        (Some(parent), Some(name)) => {
            let parent = if parent.as_os_str().is_empty() {
                Path::new(".")
            } else {
                parent
            };
            std::fs::canonicalize(parent).map(|p| p.join(name))
        }
        _ => Err(e),
    });
    let Ok(to) = to else {
        return;
    };
    for item in &mut ast.items {
        let Item::Include(include) = item else {
            continue;
        };
        let Ok(target) = std::fs::canonicalize(from.join(&include.path.value)) else {
            continue;
        };
        include.path.value = relative(&target, &to).display().to_string();
    }
}

/// `target` as a path from the directory `base` (both absolute).
fn relative(target: &Path, base: &Path) -> PathBuf {
    let (t, b): (Vec<_>, Vec<_>) = (target.components().collect(), base.components().collect());
    let common = t.iter().zip(&b).take_while(|(x, y)| x == y).count();
    if common == 0 {
        return target.to_path_buf();
    }
    let mut path: PathBuf = std::iter::repeat_n("..", b.len() - common).collect();
    path.extend(&t[common..]);
    path
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_paths_climb_to_the_common_directory() {
        let rel = |t: &str, b: &str| relative(Path::new(t), Path::new(b)).display().to_string();
        assert_eq!(
            rel("/w/examples/cells/c.asm", "/w/out"),
            "../examples/cells/c.asm"
        );
        assert_eq!(rel("/w/examples/cells/c.asm", "/w/examples"), "cells/c.asm");
        assert_eq!(rel("/w/c.asm", "/w/a/b"), "../../c.asm");
    }
}
