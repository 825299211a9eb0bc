//! Writing a directory of outputs as a whole (`resequence`, `render`), file by
//! file as they are made, replacing an earlier run's output only.

use super::debris::{self, Kind, Live, Lock};
use super::file::{create_new, resolve, split};
use super::manifest::{self, Entry};
use super::{WriteError, sys};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Component, Path, PathBuf};

/// A directory being written: a temporary directory beside the target,
/// filled file by file with [`OutputDir::add`], which [`OutputDir::commit`]
/// puts in the target's place. Dropped without a commit, it is removed and
/// the target is untouched.
///
/// The target is replaced only when it is absent, empty, or holds exactly an
/// earlier output of the same command: regular files that its manifest
/// (`.asmc-manifest`, written with every output) lists with their sizes and
/// hashes. This is checked by [`OutputDir::create`], before any work, and
/// again by [`OutputDir::commit`]. A lock beside the target makes a second
/// run into it fail cleanly ([`WriteError::Busy`]).
pub struct OutputDir {
    /// The directory to replace, symbolic links followed; `shown` as the user wrote it.
    target: PathBuf,
    shown: PathBuf,
    owner: String,
    /// The temporary directory, `.NAME.asmc-PID.RANDOM.tmp` beside the target.
    temp: PathBuf,
    files: BTreeMap<String, Entry>,
    committed: bool,
    _temp_live: Live,
    // Dropped in this order: the lock file, then the directories made for it.
    _lock: Lock,
    parents: Parents,
}

impl OutputDir {
    /// Start writing `target` for the command `owner` (`"resequence"`,
    /// `"render"`): refuses now, before any work, a target that may not be
    /// replaced. Missing directories on the way to it are made (and removed
    /// again if nothing is committed); `..` after one of them is taken
    /// literally, so `-o x/../y` makes no `x`.
    pub fn create(target: &Path, owner: &str) -> Result<OutputDir, WriteError> {
        let shown = target.to_path_buf();
        let resolved = resolve(target)?;
        let (dir, name) = split(&resolved, target)?;
        let name = name.to_os_string();
        if name == ".." || name == "." {
            return Err(WriteError::because(target, "the path names no directory"));
        }
        let (dir, parents) = Parents::make(&dir, target)?;
        let target = dir.join(&name);
        let lock = Lock::take(&dir, &name, &shown)?;
        debris::clean_stale(&dir, &name);
        replaceable(&target, &shown, owner)?;
        let (temp, temp_live) = temp_dir(&dir, &name, &shown)?;
        Ok(OutputDir {
            target,
            shown,
            owner: owner.to_string(),
            temp,
            files: BTreeMap::new(),
            committed: false,
            _temp_live: temp_live,
            _lock: lock,
            parents,
        })
    }

    /// Write one file of the output, and record it in the manifest. `name` is
    /// a plain file name (no `/`, not a dot-file), given once.
    pub fn add(&mut self, name: &str, bytes: &[u8]) -> Result<(), WriteError> {
        let plain = !name.is_empty()
            && !name.starts_with('.')
            && !name.contains(['/', '\\', '\n', '\r', '\0']);
        if !plain || self.files.contains_key(name) {
            return Err(WriteError::because(
                &self.shown.join(name),
                "not a plain file name, or written twice",
            ));
        }
        let path = self.temp.join(name);
        let written = create_new(&path).and_then(|mut file| {
            file.write_all(bytes)?;
            sys::sync_file(&file)
        });
        written.map_err(|e| WriteError::io(&self.shown.join(name), &e))?;
        self.files.insert(name.to_string(), Entry::of(bytes));
        Ok(())
    }

    /// Write the manifest, sync, check the target again, and put the new
    /// directory in its place: swapped with the old one atomically where the
    /// system can (no moment without a target), else renamed in two steps;
    /// then the old one is removed.
    pub fn commit(mut self) -> Result<(), WriteError> {
        let manifest_path = self.temp.join(manifest::NAME);
        let text = manifest::text(&self.owner, &self.files);
        let written = create_new(&manifest_path)
            .and_then(|mut file| {
                file.write_all(text.as_bytes())?;
                file.sync_all()
            })
            .and_then(|()| sys::sync_tree(&self.temp));
        written.map_err(|e| WriteError::io(&self.shown, &e))?;
        replaceable(&self.target, &self.shown, &self.owner)?;
        let (dir, name) = split(&self.target, &self.shown)?;
        let (dir, name) = (dir, name.to_os_string());
        let exists = std::fs::symlink_metadata(&self.target).is_ok();
        let fail = |e: std::io::Error| WriteError::io(&self.shown, &e);
        // Where the old directory is, once replaced.
        let old: Option<PathBuf> = debris::critical(|| {
            if !exists {
                return std::fs::rename(&self.temp, &self.target).map(|()| None);
            }
            if sys::exchange(&self.temp, &self.target)? {
                return Ok(Some(self.temp.clone()));
            }
            let old = dir.join(debris::old_name(&name));
            std::fs::rename(&self.target, &old)?;
            if let Err(e) = std::fs::rename(&self.temp, &self.target) {
                let _ = std::fs::rename(&old, &self.target);
                return Err(e);
            }
            Ok(Some(old))
        })
        .map_err(fail)?;
        self.committed = true;
        self.parents.keep();
        let synced = sys::sync_dir(&dir).map_err(fail);
        if let Some(old) = old {
            let _live = debris::track(old.clone(), Kind::Tree);
            std::fs::remove_dir_all(&old).map_err(|e| WriteError::Unwritable {
                path: self.shown.display().to_string(),
                reason: format!(
                    "it is written, but its earlier copy, moved to `{}`, cannot be removed: {}",
                    old.display(),
                    super::reason(&e)
                ),
            })?;
        }
        synced
    }
}

impl Drop for OutputDir {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.temp);
        }
    }
}

/// Write `files` into the directory `dir` as a whole, for the command `owner`:
/// [`OutputDir::create`], [`OutputDir::add`] for each, [`OutputDir::commit`].
pub fn write_dir_atomic<T: AsRef<[u8]>>(
    dir: &Path,
    files: &[(String, T)],
    owner: &str,
) -> Result<(), WriteError> {
    let mut out = OutputDir::create(dir, owner)?;
    for (name, bytes) in files {
        out.add(name, bytes.as_ref())?;
    }
    out.commit()
}

/// Whether `target` may be replaced by a run of `owner`: absent, or a
/// writable directory holding only an earlier output of `owner`.
fn replaceable(target: &Path, shown: &Path, owner: &str) -> Result<(), WriteError> {
    match std::fs::symlink_metadata(target) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(WriteError::io(shown, &e)),
        Ok(meta) if !meta.is_dir() => Err(WriteError::because(
            shown,
            "it exists and is not a directory",
        )),
        Ok(meta) => {
            if meta.permissions().readonly() || !sys::may_write(target) {
                return Err(WriteError::ReadOnly {
                    path: shown.display().to_string(),
                });
            }
            manifest::check(target, shown, owner)
        }
    }
}

/// Make the temporary directory, under a fresh name (made exclusively: a
/// planted entry of that name makes it try another).
fn temp_dir(
    dir: &Path,
    name: &std::ffi::OsStr,
    shown: &Path,
) -> Result<(PathBuf, Live), WriteError> {
    let mut last = None;
    for _ in 0..8 {
        let temp = dir.join(debris::temp_name(name));
        let live = debris::track(temp.clone(), Kind::Tree);
        match std::fs::create_dir(&temp) {
            Ok(()) => return Ok((temp, live)),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => last = Some(e),
            Err(e) => return Err(WriteError::io(shown, &e)),
        }
    }
    Err(WriteError::io(
        shown,
        &last.unwrap_or_else(|| std::io::Error::other("no fresh name")),
    ))
}

/// The directories made on the way to a target, removed again (while empty)
/// unless the output is committed.
struct Parents {
    made: Vec<(PathBuf, Live)>,
}

impl Parents {
    /// Make the directories missing on the way to `dir`. Returns `dir` with
    /// `.` left out and `..` after a directory that had to be made taken
    /// lexically (a directory just made holds no links, so `new/..` is
    /// exactly where `new` was made).
    fn make(dir: &Path, shown: &Path) -> Result<(PathBuf, Parents), WriteError> {
        let mut at = PathBuf::new();
        // The last components of `at` that do not exist yet, as paths.
        let mut missing: Vec<PathBuf> = Vec::new();
        for component in dir.components() {
            match component {
                Component::CurDir => {}
                Component::ParentDir if missing.last() == Some(&at) => {
                    missing.pop();
                    at.pop();
                }
                _ => {
                    at.push(component);
                    if !missing.is_empty() || std::fs::symlink_metadata(&at).is_err() {
                        missing.push(at.clone());
                    }
                }
            }
        }
        let mut parents = Parents { made: Vec::new() };
        for path in missing {
            let live = debris::track(path.clone(), Kind::EmptyDir);
            match std::fs::create_dir(&path) {
                Ok(()) => parents.made.push((path, live)),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {}
                Err(e) => return Err(WriteError::io(shown, &e)),
            }
        }
        if at.as_os_str().is_empty() {
            at.push(".");
        }
        Ok((at, parents))
    }

    fn keep(&mut self) {
        self.made.clear();
    }
}

impl Drop for Parents {
    fn drop(&mut self) {
        for (path, _) in self.made.drain(..).rev() {
            let _ = std::fs::remove_dir(&path);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_output_dir_can_be_handed_to_a_writer_thread() {
        fn send<T: Send>() {}
        send::<OutputDir>();
    }

    #[test]
    fn dot_dot_after_a_directory_to_make_is_taken_lexically() {
        let tmp = std::env::temp_dir().join(format!("asmc-parents-{}", std::process::id()));
        std::fs::create_dir_all(&tmp).expect("scratch");
        let (dir, parents) = Parents::make(&tmp.join("x/../y/./z"), &tmp).expect("made");
        assert_eq!(dir, tmp.join("y/z"));
        assert!(tmp.join("y/z").is_dir() && !tmp.join("x").exists());
        drop(parents);
        assert!(!tmp.join("y").exists(), "removed again, not committed");
        std::fs::remove_dir_all(&tmp).expect("clean up");
    }
}
