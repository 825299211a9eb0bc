//! The diagnostics of writing outputs (codes E0009–E0017): no source span, a help each.

use miette::Diagnostic;
use thiserror::Error;

/// An output that could not be written, or that asmc refused to replace.
#[derive(Debug, Diagnostic, Error)]
pub enum WriteError {
    #[error("cannot write `{path}`: {reason}")]
    #[diagnostic(
        code(asmc::E0009),
        help("check the path, that its directory exists, and the permissions")
    )]
    Unwritable { path: String, reason: String },

    #[error("`{dir}` holds `{entry}`, {why}")]
    #[diagnostic(
        code(asmc::E0010),
        help(
            "asmc replaces a directory only when it holds nothing but its own earlier output: move `{entry}` out of it, or choose another directory"
        )
    )]
    Foreign {
        dir: String,
        entry: String,
        why: String,
    },

    #[error("`{dir}` holds `{entry}` but no record that asmc wrote it")]
    #[diagnostic(
        code(asmc::E0011),
        help(
            "it may be the output of an older asmc, which kept no manifest: look at it and remove it yourself (`rm -r {dir}`), or choose another directory"
        )
    )]
    Unrecorded { dir: String, entry: String },

    #[error("`{dir}` is the output of `asmc {other}`, not of `asmc {owner}`")]
    #[diagnostic(code(asmc::E0012), help("choose another directory"))]
    OtherOwner {
        dir: String,
        owner: String,
        other: String,
    },

    #[error("`{path}` is read-only")]
    #[diagnostic(
        code(asmc::E0013),
        help("nothing was written; make it writable (`chmod u+w {path}`) if it is to be replaced")
    )]
    ReadOnly { path: String },

    #[error("`{path}` changed since asmc read it")]
    #[diagnostic(
        code(asmc::E0014),
        help("nothing was written, the other change is kept; run the command again")
    )]
    Changed { path: String },

    #[error("`{path}` has {links} hard links")]
    #[diagnostic(
        code(asmc::E0015),
        help(
            "replacing it would detach it from its other names; write the output elsewhere and copy it over the file (`cat NEW > {path}`)"
        )
    )]
    HardLinked { path: String, links: u64 },

    #[error("another asmc is writing `{path}`")]
    #[diagnostic(
        code(asmc::E0016),
        help("nothing was written; wait for the other run to finish, or choose another output")
    )]
    Busy { path: String },

    #[error("no process reads the FIFO `{path}`")]
    #[diagnostic(
        code(asmc::E0017),
        help("start its reader first (for example `cat {path} &`), then asmc")
    )]
    NoReader { path: String },
}

impl WriteError {
    /// An I/O failure on `path`.
    pub(crate) fn io(path: &std::path::Path, e: &std::io::Error) -> WriteError {
        WriteError::Unwritable {
            path: path.display().to_string(),
            reason: super::reason(e),
        }
    }

    /// Another failure on `path`, said in words.
    pub(crate) fn because(path: &std::path::Path, reason: &str) -> WriteError {
        WriteError::Unwritable {
            path: path.display().to_string(),
            reason: reason.to_string(),
        }
    }
}
