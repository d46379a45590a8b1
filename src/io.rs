//! Files at the boundary: whole-file writes through a temporary file in the same directory and a
//! rename (a crash never leaves a half-written result), probes that an output can be written
//! before any work starts, the read of a regular file, and an exclusive lock file.
//!
//! Errors are typed and name the path; they know nothing of the command line, which adds the
//! flag a path came from (`crate::cli`).

#![deny(clippy::float_cmp)]

use std::io::Write;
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
}

/// The directory `path` is in ("." for a bare file name).
pub fn parent_dir(path: &Path) -> PathBuf {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Reads a regular file (not a directory, FIFO or device) as text.
pub fn read_regular_file(path: &Path) -> Result<String, IoError> {
    let not_file = std::fs::metadata(path)
        .map(|m| !m.is_file())
        .unwrap_or(false);
    if not_file {
        return Err(IoError::NotRegular { path: path.into() });
    }
    read_text(path)
}

/// Reads a file as text.
pub fn read_text(path: &Path) -> Result<String, IoError> {
    std::fs::read_to_string(path).map_err(|source| IoError::Read {
        path: path.into(),
        source,
    })
}

/// Writes an empty probe file into `dir` and removes it again.
fn probe(dir: &Path) -> std::io::Result<()> {
    let probe = dir.join(format!(".write-probe-{}", std::process::id()));
    std::fs::write(&probe, b"")?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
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

/// Checks that the file `path` could be created (its directory exists and is writable).
pub fn ensure_writable_file(path: &Path) -> Result<(), IoError> {
    let dir = parent_dir(path);
    if !dir.is_dir() {
        return Err(IoError::NoDir {
            path: path.into(),
            dir,
        });
    }
    if path.is_dir() {
        return Err(IoError::IsDir { path: path.into() });
    }
    probe(&dir).map_err(|source| IoError::FileDirNotWritable {
        path: path.into(),
        source,
    })
}

/// Refuses to write over the input file itself.
pub fn check_not_input(input: &Path, outputs: &[&Path]) -> Result<(), IoError> {
    let Ok(inp) = input.canonicalize() else {
        return Ok(());
    };
    for o in outputs {
        if let (Ok(d), Some(n)) = (parent_dir(o).canonicalize(), o.file_name()) {
            if d.join(n) == inp {
                return Err(IoError::OverwritesInput { path: o.into() });
            }
        }
    }
    Ok(())
}

/// Writes `bytes` to `.NAME.tmp-PID` beside `path` and syncs it; returns the temporary path
/// (removed again on failure).
fn write_temp(path: &Path, bytes: &[u8]) -> std::io::Result<PathBuf> {
    let name = path
        .file_name()
        .ok_or_else(|| std::io::Error::new(std::io::ErrorKind::InvalidInput, "no file name"))?;
    let tmp = parent_dir(path).join(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()
    })();
    match result {
        Ok(()) => Ok(tmp),
        Err(e) => {
            let _ = std::fs::remove_file(&tmp);
            Err(e)
        }
    }
}

/// Writes `bytes` to `path` atomically (temporary file + rename).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), IoError> {
    let failed = |source| IoError::Write {
        path: path.into(),
        source,
    };
    let tmp = write_temp(path, bytes).map_err(failed)?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        failed(e)
    })
}

/// Writes several files so that either all of them are replaced or none is: every temporary
/// file is written and synced first, then all are renamed. Used for a result's JSON and SVG.
pub fn write_all_atomic(files: &[(&Path, &[u8])]) -> Result<(), IoError> {
    let mut temps = Vec::new();
    let cleanup = |temps: &[PathBuf]| {
        for t in temps {
            let _ = std::fs::remove_file(t);
        }
    };
    for (path, bytes) in files {
        if path.is_dir() {
            cleanup(&temps);
            return Err(IoError::IsDir {
                path: path.to_path_buf(),
            });
        }
        match write_temp(path, bytes) {
            Ok(t) => temps.push(t),
            Err(source) => {
                cleanup(&temps);
                return Err(IoError::Write {
                    path: path.to_path_buf(),
                    source,
                });
            }
        }
    }
    for (tmp, (path, _)) in temps.iter().zip(files) {
        if let Err(source) = std::fs::rename(tmp, path) {
            cleanup(&temps);
            return Err(IoError::Write {
                path: path.to_path_buf(),
                source,
            });
        }
    }
    Ok(())
}

/// An exclusive lock on a file for as long as this value lives; the file is removed on drop.
/// A second process asking for it fails at once ([`IoError::Locked`]) instead of waiting.
#[derive(Debug)]
pub struct LockFile {
    path: PathBuf,
    _file: std::fs::File,
}

impl LockFile {
    pub fn acquire(path: &Path) -> Result<Self, IoError> {
        let file = std::fs::OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(path)
            .map_err(|source| IoError::LockCreate {
                path: path.into(),
                source,
            })?;
        match file.try_lock() {
            Ok(()) => Ok(Self {
                path: path.into(),
                _file: file,
            }),
            Err(std::fs::TryLockError::WouldBlock) => Err(IoError::Locked { path: path.into() }),
            Err(std::fs::TryLockError::Error(source)) => Err(IoError::Lock {
                path: path.into(),
                source,
            }),
        }
    }
}

impl Drop for LockFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.path);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pair_is_written_whole_or_not_at_all() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b) = (dir.path().join("a.json"), dir.path().join("b.svg"));
        std::fs::create_dir(&b).unwrap();
        let err = write_all_atomic(&[(&a, b"1"), (&b, b"2")]).unwrap_err();
        assert!(matches!(err, IoError::IsDir { .. }), "{err}");
        assert!(!a.exists());
        let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(left.len(), 1, "temporary files left behind");
    }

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
    fn a_second_lock_is_refused_and_the_file_removed_on_drop() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("x.lock");
        let first = LockFile::acquire(&p).unwrap();
        assert!(matches!(LockFile::acquire(&p), Err(IoError::Locked { .. })));
        drop(first);
        assert!(!p.exists());
    }
}
