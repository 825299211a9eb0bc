//! Reading sources and writing outputs: the only file-system access of the library.
//!
//! Outputs are written atomically: into a temporary entry beside the target,
//! created exclusively (a link planted at its name is never followed), synced,
//! then renamed over the target, so an error or a kill never leaves a
//! half-written output. A directory is replaced only when its manifest proves
//! that it holds nothing but an earlier run's output of the same command
//! ([`OutputDir`]); a file is written through a symbolic link, keeps its mode,
//! and is not replaced when it is read-only or has other hard links
//! ([`write_atomic`], [`rewrite_source`]). Temporary entries are removed on
//! SIGINT, SIGTERM and SIGHUP, and those of a killed run by the next run into
//! the same target.

mod debris;
mod dir;
mod error;
mod file;
mod manifest;
mod sys;

pub use dir::{OutputDir, write_dir_atomic};
pub use error::WriteError;
pub use file::{rewrite_source, write_atomic, write_atomic_with};

use crate::diagnostics::SourceFile;
use crate::syntax::Span;
use miette::Diagnostic;
use std::path::Path;
use thiserror::Error;

/// A source that cannot be read as text.
#[derive(Debug, Diagnostic, Error)]
pub enum InputError {
    #[error("the source is not valid UTF-8")]
    #[diagnostic(
        code(asmc::E0007),
        help("`.asm` files are UTF-8 text; re-save the file as UTF-8")
    )]
    NotUtf8 {
        #[label("invalid byte here")]
        span: Span,
    },

    #[error("cannot read `{path}`: {reason}")]
    #[diagnostic(
        code(asmc::E0008),
        help("check the path; `-` reads the program from standard input")
    )]
    Unreadable { path: String, reason: String },
}

/// The UTF-8 byte-order mark some editors put at the start of a file.
const BOM: &[u8] = b"\xEF\xBB\xBF";

/// Read a source file, or standard input for `-`.
///
/// A leading byte-order mark is skipped: the file is checked and shown as
/// the text after it, so spans are offsets into that text. On failure,
/// returns the error and the file to show it against (the text read so far,
/// lossily decoded, or empty).
pub fn read_source(path: &str) -> Result<SourceFile, (SourceFile, InputError)> {
    let name = if path == "-" { "<stdin>" } else { path };
    let bytes = if path == "-" {
        let mut buf = Vec::new();
        std::io::Read::read_to_end(&mut std::io::stdin(), &mut buf).map(|_| buf)
    } else if Path::new(path).is_dir() {
        Err(std::io::Error::other("it is a directory"))
    } else {
        std::fs::read(path)
    };
    let mut bytes = bytes.map_err(|e| {
        (
            SourceFile::new(name, ""),
            InputError::Unreadable {
                path: name.to_string(),
                reason: reason(&e),
            },
        )
    })?;
    if bytes.starts_with(BOM) {
        bytes.drain(..BOM.len());
    }
    match String::from_utf8(bytes) {
        Ok(text) => Ok(SourceFile::new(name, text)),
        Err(e) => {
            let at = e.utf8_error().valid_up_to();
            let lossy = String::from_utf8_lossy(e.as_bytes()).into_owned();
            let span = Span::new(at, at + 1);
            Err((SourceFile::new(name, lossy), InputError::NotUtf8 { span }))
        }
    }
}

/// Why [`read_bounded`] read nothing.
#[derive(Debug)]
pub(crate) enum Unread {
    Io(std::io::Error),
    /// A FIFO, a device or a directory.
    NotRegular,
    /// Over the limit: its size in bytes (as far as it was read).
    TooLarge(u64),
}

/// The bytes of a regular file of at most `limit` bytes. A FIFO or a device
/// (`/dev/stdin`, `/dev/zero`) would block or never end: only a regular file
/// is opened; and the size is bounded before the read and during it (a file
/// may grow meanwhile).
pub(crate) fn read_bounded(path: &Path, limit: u64) -> Result<Vec<u8>, Unread> {
    use std::io::Read;
    // Before opening: opening a FIFO blocks until it has a writer.
    if !std::fs::metadata(path).map_err(Unread::Io)?.is_file() {
        return Err(Unread::NotRegular);
    }
    let file = std::fs::File::open(path).map_err(Unread::Io)?;
    let size = file.metadata().map_err(Unread::Io)?.len();
    if size > limit {
        return Err(Unread::TooLarge(size));
    }
    let mut bytes = Vec::with_capacity(size as usize);
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(Unread::Io)?;
    if bytes.len() as u64 > limit {
        return Err(Unread::TooLarge(bytes.len() as u64));
    }
    Ok(bytes)
}

pub(crate) fn reason(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file".to_string(),
        std::io::ErrorKind::PermissionDenied => "permission denied".to_string(),
        std::io::ErrorKind::StorageFull => "no space left on the device".to_string(),
        std::io::ErrorKind::ReadOnlyFilesystem => "the file system is read-only".to_string(),
        _ => e.to_string(),
    }
}
