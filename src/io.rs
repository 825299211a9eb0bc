//! Reading sources and writing outputs: the only file-system access of the library.
//!
//! Outputs are written atomically: to a temporary file beside the target,
//! then renamed over it, so an error never leaves a half-written file.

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

/// Read a source file, or standard input for `-`.
///
/// On failure, returns the error and the file to show it against (the text
/// read so far, lossily decoded, or empty).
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
    let bytes = bytes.map_err(|e| {
        (
            SourceFile::new(name, ""),
            InputError::Unreadable {
                path: name.to_string(),
                reason: reason(&e),
            },
        )
    })?;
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

fn reason(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file".to_string(),
        std::io::ErrorKind::PermissionDenied => "permission denied".to_string(),
        _ => e.to_string(),
    }
}

/// Write `contents` to `path` atomically: readers see the old file or the new
/// one, never a part of it.
pub fn write_atomic(path: &Path, contents: &[u8]) -> std::io::Result<()> {
    // A device or a pipe (`-o /dev/null`, `-o /dev/stdout`) is written to, not
    // replaced: renaming over it would turn it into a regular file.
    if let Ok(meta) = std::fs::metadata(path)
        && !meta.is_file()
    {
        if meta.is_dir() {
            return Err(std::io::Error::other("it is a directory"));
        }
        return std::fs::OpenOptions::new()
            .write(true)
            .open(path)
            .and_then(|mut f| std::io::Write::write_all(&mut f, contents));
    }
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let file_name = path
        .file_name()
        .ok_or_else(|| std::io::Error::other("the path names no file"))?;
    let tmp = dir.join(format!(
        ".{}.asmc-{}.tmp",
        file_name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        std::io::Write::write_all(&mut f, contents)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// Write a directory of files as a whole: into a temporary directory beside
/// it, then renamed into place, so that an interrupted run leaves no half
/// set. An existing directory is replaced only if every file in it is one
/// `replaceable` accepts (an earlier run's output), never a user's other files.
pub fn write_dir_atomic<T: AsRef<[u8]>>(
    dir: &Path,
    files: &[(String, T)],
    replaceable: impl Fn(&str) -> bool,
) -> std::io::Result<()> {
    if let Ok(entries) = std::fs::read_dir(dir) {
        for entry in entries.flatten() {
            let name = entry.file_name().to_string_lossy().to_string();
            if !replaceable(&name) {
                return Err(std::io::Error::other(format!(
                    "it holds `{name}`, which this command did not write; choose a new directory"
                )));
            }
        }
    }
    let parent = match dir.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let name = dir
        .file_name()
        .ok_or_else(|| std::io::Error::other("the path names no directory"))?
        .to_string_lossy()
        .to_string();
    let tmp = parent.join(format!(".{name}.asmc-{}.tmp", std::process::id()));
    let old = parent.join(format!(".{name}.asmc-{}.old", std::process::id()));
    if dir.exists() && !dir.is_dir() {
        return Err(std::io::Error::other("it exists and is not a directory"));
    }
    let result = (|| {
        let _ = std::fs::remove_dir_all(&tmp);
        std::fs::create_dir_all(&tmp)?;
        for (file, text) in files {
            std::fs::write(tmp.join(file), text)?;
        }
        if dir.exists() {
            std::fs::rename(dir, &old)?;
        }
        std::fs::rename(&tmp, dir)?;
        let _ = std::fs::remove_dir_all(&old);
        Ok(())
    })();
    if result.is_err() {
        let _ = std::fs::remove_dir_all(&tmp);
        if !dir.exists() && old.exists() {
            let _ = std::fs::rename(&old, dir);
        }
    }
    result
}
