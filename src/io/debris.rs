//! Temporary entries: their names, their removal on a signal, the removal of
//! those a killed run left, and the lock that serialises runs into a target.
//!
//! Every temporary entry beside a target `NAME` is named
//! `.NAME.asmc-PID.RANDOM.tmp` (a file or a directory) or `.NAME.asmc-PID.old`
//! (the replaced directory, where it cannot be swapped atomically), so a later
//! run can tell its own naming from a user's files and the process that made it.

use super::{WriteError, sys};
use std::ffi::{OsStr, OsString};
use std::fs::File;
use std::hash::{BuildHasher, Hasher};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, MutexGuard, Once, PoisonError};

/// A fresh temporary name beside the target `name`: unpredictable, so that
/// nothing can be planted there in advance (it is created exclusively anyway).
pub(crate) fn temp_name(name: &OsStr) -> OsString {
    let random = std::collections::hash_map::RandomState::new()
        .build_hasher()
        .finish();
    let mut temp = OsString::from(".");
    temp.push(name);
    temp.push(format!(".asmc-{}.{random:016x}.tmp", std::process::id()));
    temp
}

/// The name the replaced directory takes where it cannot be swapped.
pub(crate) fn old_name(name: &OsStr) -> OsString {
    let mut old = OsString::from(".");
    old.push(name);
    old.push(format!(".asmc-{}.old", std::process::id()));
    old
}

/// The lock file beside the target `name`.
fn lock_name(name: &OsStr) -> OsString {
    let mut lock = OsString::from(".");
    lock.push(name);
    lock.push(".asmc.lock");
    lock
}

/// If `entry` is a temporary entry of ours for the target `name`, the process
/// that made it and whether it is a replaced old directory.
fn ours(entry: &OsStr, name: &OsStr) -> Option<(u32, bool)> {
    let entry = entry.to_str()?;
    let rest = entry
        .strip_prefix('.')?
        .strip_prefix(name.to_str()?)?
        .strip_prefix(".asmc-")?;
    let (pid, kind) = rest.split_once('.')?;
    if pid.is_empty() || !pid.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    let pid: u32 = pid.parse().ok()?;
    let temp = kind == "tmp"
        || kind.strip_suffix(".tmp").is_some_and(|r| {
            !r.is_empty() && r.len() <= 16 && r.bytes().all(|b| b.is_ascii_hexdigit())
        });
    match (temp, kind == "old") {
        (true, _) => Some((pid, false)),
        (_, true) => Some((pid, true)),
        _ => None,
    }
}

/// Remove the temporary entries a dead run left beside `target` (its `.tmp`
/// files and directories, its `.old` directories). An `.old` directory left
/// by a run killed between its two renames, with `target` missing, is put
/// back first: it is the only copy of the earlier output.
pub(crate) fn clean_stale(dir: &Path, name: &OsStr) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let me = std::process::id();
    let target = dir.join(name);
    let mut found: Vec<(OsString, bool)> = entries
        .flatten()
        .filter_map(|e| {
            let entry = e.file_name();
            let (pid, old) = ours(&entry, name)?;
            (pid != me && !sys::alive(pid)).then_some((entry, old))
        })
        .collect();
    found.sort();
    for (entry, old) in found {
        let path = dir.join(&entry);
        if old
            && std::fs::symlink_metadata(&target).is_err()
            && std::fs::symlink_metadata(&path).is_ok_and(|m| m.is_dir())
            && std::fs::rename(&path, &target).is_ok()
        {
            continue;
        }
        remove(&path, Kind::Tree);
    }
}

/// What a live temporary entry is, for its removal.
#[derive(Clone, Copy, PartialEq)]
pub(crate) enum Kind {
    /// A file, or a directory with everything below it.
    Tree,
    /// A directory made for the target's path, removed only while empty.
    EmptyDir,
}

fn remove(path: &Path, kind: Kind) {
    match std::fs::symlink_metadata(path) {
        Ok(m) if m.is_dir() && kind == Kind::Tree => {
            // Another thread may still be adding files (a signal's cleanup):
            // once the directory itself is gone, nothing more can be.
            for _ in 0..100 {
                match std::fs::remove_dir_all(path) {
                    Err(e) if e.kind() != std::io::ErrorKind::NotFound => continue,
                    _ => break,
                }
            }
        }
        Ok(m) if m.is_dir() => {
            let _ = std::fs::remove_dir(path);
        }
        Ok(_) => {
            let _ = std::fs::remove_file(path);
        }
        Err(_) => {}
    }
}

/// The temporary entries this process has made and not yet committed or
/// removed, in the order made: what a signal removes before the process exits.
static LIVE: Mutex<Vec<(u64, PathBuf, Kind)>> = Mutex::new(Vec::new());
static NEXT: AtomicU64 = AtomicU64::new(0);
#[cfg(unix)]
static HANDLER: Once = Once::new();

/// A temporary entry registered for removal on a signal, until dropped.
pub(crate) struct Live(u64);

/// Register `path` for removal on SIGINT, SIGTERM or SIGHUP.
pub(crate) fn track(path: PathBuf, kind: Kind) -> Live {
    install_handler();
    let id = NEXT.fetch_add(1, Ordering::Relaxed);
    live().push((id, path, kind));
    Live(id)
}

impl Drop for Live {
    fn drop(&mut self) {
        live().retain(|(id, _, _)| *id != self.0);
    }
}

fn live() -> MutexGuard<'static, Vec<(u64, PathBuf, Kind)>> {
    LIVE.lock().unwrap_or_else(PoisonError::into_inner)
}

/// Hold off the signal cleanup while renames that must not be cut in two are
/// made (no [`Live`] may be made or dropped meanwhile).
pub(crate) fn critical<R>(f: impl FnOnce() -> R) -> R {
    let _held = live();
    f()
}

/// On the first temporary entry, a thread that waits for SIGINT, SIGTERM or
/// SIGHUP, removes every live entry and exits with 128 + the signal's number
/// (130, 143, 129), as the shell reports a process the signal ended.
fn install_handler() {
    #[cfg(unix)]
    HANDLER.call_once(|| {
        use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
        let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP]) else {
            return;
        };
        let _ = std::thread::Builder::new()
            .name("asmc-signals".into())
            .spawn(move || {
                if let Some(signal) = signals.forever().next() {
                    let held = live();
                    for (_, path, kind) in held.iter().rev() {
                        remove(path, *kind);
                    }
                    std::process::exit(128 + signal);
                }
            });
    });
}

/// An exclusive lock on the target's lock file `.NAME.asmc.lock`, removed
/// when released: a second run into the same target fails cleanly instead of
/// racing the first.
pub(crate) struct Lock {
    path: PathBuf,
    _file: File,
    _live: Live,
}

impl Lock {
    pub(crate) fn take(dir: &Path, name: &OsStr, shown: &Path) -> Result<Lock, WriteError> {
        let path = dir.join(lock_name(name));
        for _ in 0..16 {
            let mut options = std::fs::OpenOptions::new();
            options.read(true).write(true).create(true).truncate(false);
            #[cfg(unix)]
            {
                use std::os::unix::fs::OpenOptionsExt;
                options.custom_flags(rustix::fs::OFlags::NOFOLLOW.bits() as i32);
            }
            let file = options.open(&path).map_err(|e| WriteError::io(&path, &e))?;
            if !sys::try_lock(&file).map_err(|e| WriteError::io(&path, &e))? {
                return Err(WriteError::Busy {
                    path: shown.display().to_string(),
                });
            }
            // The holder before us may have removed the file it locked: ours
            // is the lock only if the name still leads to the file locked.
            let same = match (file.metadata(), std::fs::symlink_metadata(&path)) {
                (Ok(a), Ok(b)) => sys::same_file(&a, &b),
                _ => false,
            };
            if same || cfg!(not(unix)) {
                let live = track(path.clone(), Kind::Tree);
                return Ok(Lock {
                    path,
                    _file: file,
                    _live: live,
                });
            }
        }
        Err(WriteError::Busy {
            path: shown.display().to_string(),
        })
    }
}

impl Drop for Lock {
    fn drop(&mut self) {
        // Removed while still held, so that a run waiting on it retries.
        let _ = std::fs::remove_file(&self.path);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn our_naming_is_told_from_other_names() {
        let name = OsStr::new("out");
        assert_eq!(
            ours(OsStr::new(".out.asmc-42.0123abcd.tmp"), name),
            Some((42, false))
        );
        assert_eq!(
            ours(OsStr::new(".out.asmc-42.tmp"), name),
            Some((42, false))
        );
        assert_eq!(ours(OsStr::new(".out.asmc-42.old"), name), Some((42, true)));
        assert_eq!(ours(OsStr::new(".out.asmc.lock"), name), None);
        assert_eq!(ours(OsStr::new(".out.asmc-42.notes"), name), None);
        assert_eq!(ours(OsStr::new(".out.asmc-x.tmp"), name), None);
        // The debris of the target `out.asmc-5` is not that of `out`.
        assert_eq!(
            ours(OsStr::new(".out.asmc-5.asmc-7.0123abcd.tmp"), name),
            None
        );
        let fresh = temp_name(name);
        assert_eq!(ours(&fresh, name), Some((std::process::id(), false)));
        assert_eq!(
            ours(&old_name(name), name),
            Some((std::process::id(), true))
        );
    }
}
