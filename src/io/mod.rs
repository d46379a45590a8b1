//! Files at the boundary: whole-file writes, all-or-none (`atomic`: a temporary file in the
//! same directory, synced, then renamed; a crash never leaves a half-written result), probes
//! that an output can be written before any work starts, the read of a regular file, and an
//! exclusive lock file (`lock`).
//!
//! Errors are typed and name the path; they know nothing of the command line, which adds the
//! flag a path came from (`crate::cli`).

#![deny(clippy::float_cmp)]

mod atomic;
mod lock;
mod policy;

pub use atomic::{commit_guard, write_all_atomic, write_atomic};
pub use lock::{LockFile, LockProbe};
pub use policy::{open_regular, refuse_special, remove_regular, OpenError, OutputKey};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// A file that could not be read, probed, written or locked.
#[derive(Debug, Error)]
pub enum IoError {
    #[error("{}: cannot read: {source}", path.display())]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{}: cannot read: not a regular file", path.display())]
    NotRegular { path: PathBuf },
    /// A lock, checkpoint or result path that exists and is not a regular file: refused
    /// before it is opened, never replaced or removed (docs/files.md).
    #[error("{}: is a {kind}, not a regular file: refusing to open, replace or remove it", path.display())]
    NotRegularFile { path: PathBuf, kind: &'static str },
    #[error("output directory {}: cannot create: {source}", dir.display())]
    CreateDir {
        dir: PathBuf,
        source: std::io::Error,
    },
    #[error("output directory {}: not writable: {source}", dir.display())]
    DirNotWritable {
        dir: PathBuf,
        source: std::io::Error,
    },
    /// The directory a file would be written into does not exist.
    #[error("{}: directory {} does not exist", path.display(), dir.display())]
    NoDir { path: PathBuf, dir: PathBuf },
    #[error("{}: directory not writable: {source}", path.display())]
    FileDirNotWritable {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{}: is a directory", path.display())]
    IsDir { path: PathBuf },
    /// Neither a regular file, nor a character device or FIFO that could be written straight.
    #[error("{}: not a regular file, character device or FIFO: refusing to write there", path.display())]
    Special { path: PathBuf },
    /// A file name longer than the file system takes (found before any work, not at the end).
    #[error("{}: file name too long ({bytes} bytes; at most {max})", path.display())]
    NameTooLong {
        path: PathBuf,
        bytes: usize,
        max: usize,
    },
    #[error("{}: {source}", path.display())]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
    /// An output path is the input file itself.
    #[error("{}: the output would overwrite the input file", path.display())]
    OverwritesInput { path: PathBuf },
    #[error("{}: cannot create lock: {source}", path.display())]
    LockCreate {
        path: PathBuf,
        source: std::io::Error,
    },
    /// Another process holds the lock.
    #[error("{}: locked by another process", path.display())]
    Locked { path: PathBuf },
    #[error("{}: cannot lock: {source}", path.display())]
    Lock {
        path: PathBuf,
        source: std::io::Error,
    },
    /// The locked file is no longer at its path: it, or its directory, was deleted or replaced
    /// while the lock was held, so another process may be writing there now.
    #[error("{}: the lock file was deleted or replaced while this process held it (was the output directory removed?); stopping without writing there", path.display())]
    LockLost { path: PathBuf },
}

impl IoError {
    /// The file or directory the error is about.
    pub fn path(&self) -> &Path {
        match self {
            IoError::Read { path, .. }
            | IoError::NotRegular { path }
            | IoError::NotRegularFile { path, .. }
            | IoError::NoDir { path, .. }
            | IoError::FileDirNotWritable { path, .. }
            | IoError::IsDir { path }
            | IoError::Special { path }
            | IoError::NameTooLong { path, .. }
            | IoError::Write { path, .. }
            | IoError::OverwritesInput { path }
            | IoError::LockCreate { path, .. }
            | IoError::Locked { path }
            | IoError::Lock { path, .. }
            | IoError::LockLost { path } => path,
            IoError::CreateDir { dir, .. } | IoError::DirNotWritable { dir, .. } => dir,
        }
    }
}

/// Longest file name (one path component) in bytes on the file systems we write to (ext4, XFS,
/// tmpfs, Lustre, NFS, APFS all have NAME_MAX = 255).
pub const NAME_MAX_BYTES: usize = 255;

/// Refuses a file name longer than [`NAME_MAX_BYTES`], so that a sweep fails before it solves
/// rather than when it writes its result.
pub fn check_name_length(path: &Path) -> Result<(), IoError> {
    let bytes = path.file_name().map_or(0, |n| n.as_encoded_bytes().len());
    if bytes > NAME_MAX_BYTES {
        return Err(IoError::NameTooLong {
            path: path.into(),
            bytes,
            max: NAME_MAX_BYTES,
        });
    }
    Ok(())
}

/// The directory `path` is in ("." for a bare file name).
pub fn parent_dir(path: &Path) -> PathBuf {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Reads a regular file (not a directory, FIFO or device: a FIFO would block) as text; the
/// open itself does not block ([`open_regular`]).
pub fn read_regular_file(path: &Path) -> Result<String, IoError> {
    let not_file = std::fs::metadata(path)
        .map(|m| !m.is_file())
        .unwrap_or(false);
    if not_file {
        return Err(IoError::NotRegular { path: path.into() });
    }
    let read = |source| IoError::Read {
        path: path.into(),
        source,
    };
    let mut f =
        open_regular(path, std::fs::OpenOptions::new().read(true)).map_err(|e| match e {
            OpenError::Special(_) => IoError::NotRegular { path: path.into() },
            OpenError::Io(e) => read(e),
        })?;
    let mut text = String::new();
    std::io::Read::read_to_string(&mut f, &mut text).map_err(read)?;
    Ok(text)
}

/// Reads a regular file as bytes, refusing anything else without blocking on it.
pub fn read_regular_bytes(path: &Path) -> std::io::Result<Vec<u8>> {
    let mut f =
        open_regular(path, std::fs::OpenOptions::new().read(true)).map_err(|e| e.into_io(path))?;
    let mut bytes = Vec::new();
    std::io::Read::read_to_end(&mut f, &mut bytes)?;
    Ok(bytes)
}

/// Checks that `path` can be a result file of a sweep, a merge or `plot`: writable as
/// [`ensure_writable_file`] checks, and not a stream (a device or FIFO is refused, not
/// written: only regular files are created or replaced there).
pub fn ensure_regular_output(path: &Path) -> Result<(), IoError> {
    refuse_special(path)?;
    ensure_writable_file(path)
}

/// Reads a file as text.
pub fn read_text(path: &Path) -> Result<String, IoError> {
    std::fs::read_to_string(path).map_err(|source| IoError::Read {
        path: path.into(),
        source,
    })
}

/// Creates an empty temporary file in `dir`, as a write would, and removes it again.
fn probe(dir: &Path) -> std::io::Result<()> {
    atomic::temp_builder().tempfile_in(dir).map(drop)
}

/// Checks that `dir` exists (creating it if needed) and can be written, before any work.
pub fn ensure_writable_dir(dir: &Path) -> Result<(), IoError> {
    std::fs::create_dir_all(dir).map_err(|source| IoError::CreateDir {
        dir: dir.into(),
        source,
    })?;
    probe(dir).map_err(|source| IoError::DirNotWritable {
        dir: dir.into(),
        source,
    })
}

/// Checks that the file `path` could be written: a name the file system takes, its directory
/// exists and is writable, and it is not a directory or another special file.
pub fn ensure_writable_file(path: &Path) -> Result<(), IoError> {
    check_name_length(path)?;
    let dir = parent_dir(&atomic::follow_links(path)?);
    if !dir.is_dir() {
        return Err(IoError::NoDir {
            path: path.into(),
            dir,
        });
    }
    atomic::target_of(path)?;
    probe(&dir).map_err(|source| IoError::FileDirNotWritable {
        path: path.into(),
        source,
    })
}

/// Refuses to write over the input file itself: an output at the input's path, or a symbolic
/// link to it (a write follows a link and replaces its target, `atomic`).
pub fn check_not_input(input: &Path, outputs: &[&Path]) -> Result<(), IoError> {
    let Ok(inp) = input.canonicalize() else {
        return Ok(());
    };
    for o in outputs {
        // An existing output resolves through its links to the file a write replaces; a new
        // one is its directory's real path and its name.
        let real = o.canonicalize().ok().or_else(|| {
            let d = parent_dir(o).canonicalize().ok()?;
            Some(d.join(o.file_name()?))
        });
        if real.as_deref() == Some(inp.as_path()) {
            return Err(IoError::OverwritesInput { path: o.into() });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_directory_is_not_a_regular_file() {
        let dir = tempfile::tempdir().unwrap();
        let e = read_regular_file(dir.path()).unwrap_err();
        assert_eq!(
            e.to_string(),
            format!("{}: cannot read: not a regular file", dir.path().display())
        );
    }

    #[test]
    fn a_symbolic_link_to_the_input_is_the_input() {
        // A sweep file linked as DIR/<name>.json once had the result written over it.
        let dir = tempfile::tempdir().unwrap();
        let (input, link) = (dir.path().join("src.json"), dir.path().join("k.json"));
        std::fs::write(&input, "{}").unwrap();
        std::os::unix::fs::symlink("src.json", &link).unwrap();
        let other = dir.path().join("k.svg");
        let e = check_not_input(&input, &[&other, &link]).unwrap_err();
        assert!(
            matches!(e, IoError::OverwritesInput { ref path } if path == &link),
            "{e}"
        );
        assert!(check_not_input(&input, &[&other]).is_ok());
        // A dangling link is no input.
        std::os::unix::fs::symlink("gone.json", &other).unwrap();
        assert!(check_not_input(&input, &[&other]).is_ok());
    }

    #[test]
    fn a_file_name_longer_than_the_filesystem_allows_is_refused_by_length() {
        let long = "x".repeat(NAME_MAX_BYTES + 1);
        let e = check_name_length(Path::new(&long)).unwrap_err();
        assert!(
            e.to_string().contains("file name too long (256 bytes"),
            "{e}"
        );
        assert!(check_name_length(Path::new(&"x".repeat(NAME_MAX_BYTES))).is_ok());
    }
}
