//! Writing one file: an output (`compile -o`) or a source rewritten in place
//! (`fmt --write`).

use super::debris::{self, Kind};
use super::{BOM, WriteError, sys};
use std::ffi::OsStr;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Write `contents` to `path` atomically: readers see the old file or the new
/// one, never a part of it.
///
/// A symbolic link is written through, to the file it names (created if
/// missing), as a shell's `>` does. A device or a FIFO (`-o /dev/null`) is
/// written to, not replaced; a FIFO that no process reads is an error, not a
/// wait. A file that is replaced keeps its mode and, as far as this process
/// may, its owner; a read-only file, or one with other hard links, is not
/// replaced. The new contents go into a temporary file beside the target,
/// created exclusively under an unpredictable name, synced, then renamed over
/// the target, and the directory synced.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), WriteError> {
    replace(path, |w| w.write_all(contents), None)
}

/// [`write_atomic`] for contents produced as they are written (a trajectory
/// of any length, in constant memory): `write` fills the temporary file
/// through a buffer; its failure (a full disk) leaves the target as it was.
pub fn write_atomic_with(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), WriteError> {
    replace(path, write, None)
}

/// Rewrite a source file that was read as `read` (by [`super::read_source`])
/// with `text`, as [`write_atomic`] does, refusing when the file no longer
/// holds `read`: an edit made meanwhile is never lost. A byte-order mark the
/// file starts with is kept. Only a regular file, or a link to one, is rewritten.
pub fn rewrite_source(path: &Path, read: &str, text: &str) -> Result<(), WriteError> {
    replace(path, |w| w.write_all(text.as_bytes()), Some(read))
}

fn replace(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
    read: Option<&str>,
) -> Result<(), WriteError> {
    if let Ok(meta) = std::fs::metadata(path)
        && !meta.is_file()
        && !meta.is_dir()
    {
        if read.is_some() {
            return Err(WriteError::because(path, "it is not a regular file"));
        }
        return write_through(path, write);
    }
    let real = resolve(path)?;
    let old = match std::fs::symlink_metadata(&real) {
        Ok(meta) => Some(meta),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
        Err(e) => return Err(WriteError::io(path, &e)),
    };
    if let Some(meta) = &old {
        if meta.is_dir() {
            return Err(WriteError::because(path, "it is a directory"));
        }
        if meta.permissions().readonly() || !sys::may_write(&real) {
            return Err(WriteError::ReadOnly {
                path: path.display().to_string(),
            });
        }
        let links = sys::links(meta);
        if links > 1 {
            return Err(WriteError::HardLinked {
                path: path.display().to_string(),
                links,
            });
        }
    }
    let (dir, name) = split(&real, path)?;
    debris::clean_stale(&dir, name);
    let bom = match read {
        Some(read) => unchanged(&real, path, read)?,
        None => false,
    };
    let temp = dir.join(debris::temp_name(name));
    let live = debris::track(temp.clone(), Kind::Tree);
    let result = create_new(&temp)
        .map_err(|e| match e.kind() {
            std::io::ErrorKind::NotFound => {
                WriteError::because(path, "its directory does not exist")
            }
            _ => WriteError::io(path, &e),
        })
        .and_then(|mut file| {
            let written = (|| {
                let mut buffered = std::io::BufWriter::new(&mut file);
                if bom {
                    buffered.write_all(BOM)?;
                }
                write(&mut buffered)?;
                buffered.flush()?;
                drop(buffered);
                if let Some(meta) = &old {
                    file.set_permissions(meta.permissions())?;
                    sys::copy_owner(&file, meta);
                }
                file.sync_all()
            })();
            written.map_err(|e| WriteError::io(path, &e))
        })
        .and_then(|()| match read {
            Some(read) => unchanged(&real, path, read).map(|_| ()),
            None => Ok(()),
        })
        .and_then(|()| std::fs::rename(&temp, &real).map_err(|e| WriteError::io(path, &e)))
        .and_then(|()| sys::sync_dir(&dir).map_err(|e| WriteError::io(path, &e)));
    if result.is_err() {
        let _ = std::fs::remove_file(&temp);
    }
    drop(live);
    result
}

/// Whether the file still holds `read` (after a byte-order mark, which is
/// reported): if not, it changed since it was read.
fn unchanged(real: &Path, shown: &Path, read: &str) -> Result<bool, WriteError> {
    let changed = || WriteError::Changed {
        path: shown.display().to_string(),
    };
    let now = match std::fs::read(real) {
        Ok(now) => now,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Err(changed()),
        Err(e) => return Err(WriteError::io(shown, &e)),
    };
    let bom = now.starts_with(BOM);
    let body = if bom { &now[BOM.len()..] } else { &now[..] };
    if body == read.as_bytes() {
        Ok(bom)
    } else {
        Err(changed())
    }
}

/// Write to what is not a regular file: a device, a FIFO with a reader.
fn write_through(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), WriteError> {
    match sys::open_for_writing(path) {
        Ok(Some(file)) => {
            let mut buffered = std::io::BufWriter::new(file);
            write(&mut buffered)
                .and_then(|()| buffered.flush())
                .map_err(|e| WriteError::io(path, &e))
        }
        Ok(None) => Err(WriteError::NoReader {
            path: path.display().to_string(),
        }),
        Err(e) => Err(WriteError::io(path, &e)),
    }
}

/// Create a file that did not exist: `O_CREAT | O_EXCL`, which never follows
/// a link planted at its name.
pub(crate) fn create_new(path: &Path) -> std::io::Result<std::fs::File> {
    std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(path)
}

/// Where writing `path` lands: its symbolic links followed to the name they
/// lead to, which may not exist yet.
pub(crate) fn resolve(path: &Path) -> Result<PathBuf, WriteError> {
    let mut at = match (path.parent(), path.file_name()) {
        (Some(dir), Some(name)) => dir.join(name),
        _ => path.to_path_buf(),
    };
    for _ in 0..40 {
        match std::fs::symlink_metadata(&at) {
            Ok(meta) if meta.file_type().is_symlink() => {
                let link = std::fs::read_link(&at).map_err(|e| WriteError::io(path, &e))?;
                at = match at.parent() {
                    Some(dir) if link.is_relative() => dir.join(link),
                    _ => link,
                };
            }
            Ok(_) => return Ok(at),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(at),
            Err(e) => return Err(WriteError::io(path, &e)),
        }
    }
    Err(WriteError::because(
        path,
        "too many levels of symbolic links",
    ))
}

/// A target's directory (`.` for a bare name) and name.
pub(crate) fn split<'a>(real: &'a Path, shown: &Path) -> Result<(PathBuf, &'a OsStr), WriteError> {
    let name = real
        .file_name()
        .ok_or_else(|| WriteError::because(shown, "the path names no file"))?;
    let dir = match real.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    Ok((dir, name))
}
