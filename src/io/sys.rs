//! What the file-system safety needs from the operating system, with a
//! portable fallback where it has no equivalent.

use std::fs::File;
use std::path::Path;

/// Swap two entries atomically (`renameat2(RENAME_EXCHANGE)` on Linux,
/// `renameatx_np(RENAME_SWAP)` on macOS): there is no moment when either name
/// is missing. `Ok(false)` when the system or the file system cannot.
pub(crate) fn exchange(a: &Path, b: &Path) -> std::io::Result<bool> {
    #[cfg(any(target_os = "linux", target_os = "android", target_vendor = "apple"))]
    {
        use rustix::fs::{CWD, RenameFlags, renameat_with};
        use rustix::io::Errno;
        match renameat_with(CWD, a, CWD, b, RenameFlags::EXCHANGE) {
            Ok(()) => Ok(true),
            Err(Errno::INVAL | Errno::NOSYS | Errno::OPNOTSUPP) => Ok(false),
            Err(e) => Err(e.into()),
        }
    }
    #[cfg(not(any(target_os = "linux", target_os = "android", target_vendor = "apple")))]
    {
        let _ = (a, b);
        Ok(false)
    }
}

/// Take an exclusive advisory lock without waiting: `Ok(false)` when another
/// process holds it. (No locking where the system has no `flock`.)
pub(crate) fn try_lock(file: &File) -> std::io::Result<bool> {
    #[cfg(unix)]
    {
        use rustix::fs::{FlockOperation, flock};
        match flock(file, FlockOperation::NonBlockingLockExclusive) {
            Ok(()) => Ok(true),
            Err(rustix::io::Errno::WOULDBLOCK) => Ok(false),
            Err(e) => Err(e.into()),
        }
    }
    #[cfg(not(unix))]
    {
        let _ = file;
        Ok(true)
    }
}

/// Whether a process with this id is alive (or might be: where this cannot be
/// told, every process is taken to be alive, so nothing of it is removed).
pub(crate) fn alive(pid: u32) -> bool {
    #[cfg(unix)]
    {
        let Some(pid) = i32::try_from(pid)
            .ok()
            .and_then(rustix::process::Pid::from_raw)
        else {
            return false;
        };
        !matches!(
            rustix::process::test_kill_process(pid),
            Err(rustix::io::Errno::SRCH)
        )
    }
    #[cfg(not(unix))]
    {
        let _ = pid;
        true
    }
}

/// Open something that is not a regular file (a device, a FIFO) for writing,
/// without waiting for a reader: a FIFO nobody reads is `ENXIO`, reported as
/// `Ok(None)`.
pub(crate) fn open_for_writing(path: &Path) -> std::io::Result<Option<File>> {
    let mut options = std::fs::OpenOptions::new();
    options.write(true);
    #[cfg(unix)]
    {
        use rustix::fs::OFlags;
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(OFlags::NONBLOCK.bits() as i32);
        let file = match options.open(path) {
            Ok(file) => file,
            Err(e) if e.raw_os_error() == Some(rustix::io::Errno::NXIO.raw_os_error()) => {
                return Ok(None);
            }
            Err(e) => return Err(e),
        };
        // Written to as usual (waiting for a slow reader) once opened.
        let flags = rustix::fs::fcntl_getfl(&file)?;
        rustix::fs::fcntl_setfl(&file, flags - OFlags::NONBLOCK)?;
        Ok(Some(file))
    }
    #[cfg(not(unix))]
    {
        options.open(path).map(Some)
    }
}

/// Flush a file written into a temporary directory: where [`sync_tree`]
/// flushes the whole file system at once, nothing now (one `syncfs` instead of
/// a journal commit per file: 1 000 files took 5 s more, one by one).
pub(crate) fn sync_file(file: &File) -> std::io::Result<()> {
    if cfg!(any(target_os = "linux", target_os = "android")) {
        Ok(())
    } else {
        file.sync_all()
    }
}

/// Flush a temporary directory, its entries and (with [`sync_file`]) every
/// file written into it.
pub(crate) fn sync_tree(dir: &Path) -> std::io::Result<()> {
    #[cfg(any(target_os = "linux", target_os = "android"))]
    {
        rustix::fs::syncfs(File::open(dir)?)?;
    }
    sync_dir(dir)
}

/// Flush a directory's entries (a rename into it, a new file) to the disk.
pub(crate) fn sync_dir(dir: &Path) -> std::io::Result<()> {
    #[cfg(unix)]
    {
        File::open(dir)?.sync_all()
    }
    #[cfg(not(unix))]
    {
        let _ = dir;
        Ok(())
    }
}

/// Whether this process may write into `path` (beyond its mode bits: an
/// unprivileged user on another's file). Always true where it cannot be told.
pub(crate) fn may_write(path: &Path) -> bool {
    #[cfg(unix)]
    {
        rustix::fs::access(path, rustix::fs::Access::WRITE_OK).is_ok()
    }
    #[cfg(not(unix))]
    {
        let _ = path;
        true
    }
}

/// The number of hard links to a file (1 where it cannot be told).
pub(crate) fn links(meta: &std::fs::Metadata) -> u64 {
    #[cfg(unix)]
    {
        std::os::unix::fs::MetadataExt::nlink(meta)
    }
    #[cfg(not(unix))]
    {
        let _ = meta;
        1
    }
}

/// Give `file` the owner and group of `like`, as far as this process may
/// (best effort: an unprivileged user keeps their own).
pub(crate) fn copy_owner(file: &File, like: &std::fs::Metadata) {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if std::os::unix::fs::fchown(file, Some(like.uid()), Some(like.gid())).is_err() {
            let _ = std::os::unix::fs::fchown(file, None, Some(like.gid()));
        }
    }
    #[cfg(not(unix))]
    {
        let _ = (file, like);
    }
}

/// The same file: device and inode (never where it cannot be told).
pub(crate) fn same_file(a: &std::fs::Metadata, b: &std::fs::Metadata) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        a.dev() == b.dev() && a.ino() == b.ino()
    }
    #[cfg(not(unix))]
    {
        let _ = (a, b);
        false
    }
}
