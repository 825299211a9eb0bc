//! The manifest an output directory carries, `.asmc-manifest`: which command
//! wrote it and every file it wrote, with its size and SHA-256. It is what
//! proves that a directory holds nothing but an earlier run's output, before
//! anything in it is removed.
//!
//! ```text
//! asmc manifest 1 resequence
//! 2c26b46b68ffc68ff99b453c1d30413413422d706483bfa0f98a5e886266e7ae 3 index.txt
//! ```

use super::WriteError;
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::path::Path;

/// The manifest's name inside the directory (a dot-file: `ls DIR` lists only
/// the outputs).
pub(crate) const NAME: &str = ".asmc-manifest";

const HEADER: &str = "asmc manifest 1";

/// The largest manifest read: a hostile one cannot exhaust the memory.
const LIMIT: u64 = 64 << 20;

/// One file written: its size and SHA-256.
#[derive(Clone, PartialEq, Debug)]
pub(crate) struct Entry {
    pub size: u64,
    pub hash: [u8; 32],
}

impl Entry {
    pub(crate) fn of(bytes: &[u8]) -> Entry {
        Entry {
            size: bytes.len() as u64,
            hash: Sha256::digest(bytes).into(),
        }
    }
}

/// The manifest's text: the owner, then the files by name (so that it does not
/// depend on the order they were written in).
pub(crate) fn text(owner: &str, files: &BTreeMap<String, Entry>) -> String {
    let mut out = format!("{HEADER} {owner}\n");
    for (name, entry) in files {
        for byte in entry.hash {
            out.push_str(&format!("{byte:02x}"));
        }
        out.push_str(&format!(" {} {name}\n", entry.size));
    }
    out
}

/// Read a manifest's text back: its owner and files, or `None` when it is not one.
fn parse(text: &str) -> Option<(String, BTreeMap<String, Entry>)> {
    let mut lines = text.lines();
    let owner = lines.next()?.strip_prefix(HEADER)?.strip_prefix(' ')?;
    let mut files = BTreeMap::new();
    for line in lines {
        let mut fields = line.splitn(3, ' ');
        let (hex, size, name) = (fields.next()?, fields.next()?, fields.next()?);
        if hex.len() != 64 {
            return None;
        }
        let mut hash = [0u8; 32];
        for (i, byte) in hash.iter_mut().enumerate() {
            *byte = u8::from_str_radix(hex.get(2 * i..2 * i + 2)?, 16).ok()?;
        }
        let size = size.parse().ok()?;
        files.insert(name.to_string(), Entry { size, hash });
    }
    Some((owner.to_string(), files))
}

/// Check that the directory `dir` may be replaced by a run of `owner`: it is
/// empty, or every entry in it is a regular file that its manifest lists,
/// written by `owner`, of the same size and hash. The first entry (by name)
/// that is not is named in the error.
pub(crate) fn check(dir: &Path, shown: &Path, owner: &str) -> Result<(), WriteError> {
    let shown_dir = shown.display().to_string();
    let mut names: Vec<std::ffi::OsString> = std::fs::read_dir(dir)
        .map_err(|e| WriteError::io(shown, &e))?
        .map(|e| e.map(|e| e.file_name()))
        .collect::<Result<_, _>>()
        .map_err(|e| WriteError::io(shown, &e))?;
    names.sort();
    let foreign = |entry: &str, why: &str| WriteError::Foreign {
        dir: shown_dir.clone(),
        entry: entry.to_string(),
        why: why.to_string(),
    };
    let manifest_path = dir.join(NAME);
    let (other, files) = match std::fs::symlink_metadata(&manifest_path) {
        Err(_) => {
            return match names.first() {
                None => Ok(()),
                Some(first) => Err(WriteError::Unrecorded {
                    dir: shown_dir.clone(),
                    entry: first.to_string_lossy().into_owned(),
                }),
            };
        }
        Ok(m) if !m.is_file() => return Err(foreign(NAME, "which is not a manifest asmc wrote")),
        Ok(m) if m.len() > LIMIT => {
            return Err(foreign(NAME, "which is not a manifest asmc wrote"));
        }
        Ok(_) => {
            let text = std::fs::read_to_string(&manifest_path)
                .map_err(|e| WriteError::io(&manifest_path, &e))?;
            parse(&text).ok_or_else(|| foreign(NAME, "which is not a manifest asmc wrote"))?
        }
    };
    if other != owner {
        return Err(WriteError::OtherOwner {
            dir: shown_dir.clone(),
            owner: owner.to_string(),
            other,
        });
    }
    for name in &names {
        let Some(text) = name.to_str() else {
            return Err(foreign(&name.to_string_lossy(), "which asmc did not write"));
        };
        if text == NAME {
            continue;
        }
        let path = dir.join(name);
        let meta = std::fs::symlink_metadata(&path).map_err(|e| WriteError::io(&path, &e))?;
        let kind = meta.file_type();
        if kind.is_symlink() {
            return Err(foreign(text, "a symbolic link, which asmc never writes"));
        }
        if kind.is_dir() {
            return Err(foreign(
                &format!("{text}/"),
                "a directory, which asmc never writes",
            ));
        }
        if !kind.is_file() {
            return Err(foreign(text, "which is not a regular file"));
        }
        let Some(entry) = files.get(text) else {
            return Err(foreign(
                text,
                &format!("which `asmc {owner}` did not write"),
            ));
        };
        if meta.len() != entry.size {
            return Err(foreign(text, "changed since asmc wrote it"));
        }
        let bytes = std::fs::read(&path).map_err(|e| WriteError::io(&path, &e))?;
        if Entry::of(&bytes) != *entry {
            return Err(foreign(text, "changed since asmc wrote it"));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_manifest_reads_back_as_written() {
        let mut files = BTreeMap::new();
        files.insert("seq 1.asm".to_string(), Entry::of(b"abc"));
        files.insert("index.txt".to_string(), Entry::of(b""));
        let text = text("resequence", &files);
        assert_eq!(
            text.lines().nth(1),
            Some("e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855 0 index.txt")
        );
        assert_eq!(parse(&text), Some(("resequence".to_string(), files)));
        assert_eq!(parse("asmc manifest 1 render\nxyz 3 a\n"), None);
        assert_eq!(parse("something else\n"), None);
    }
}
