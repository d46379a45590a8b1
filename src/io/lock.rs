//! An exclusive lock on a file (`flock` through `File::try_lock`), without the race of a lock
//! file that is deleted while held: after locking, the locked file must still be the one at the
//! path (same device and inode), else another holder removed it meanwhile and we try again. So
//! the file can be removed on release. A file system without locks (ENOSYS, ENOTSUP: some
//! Lustre and NFS mounts) gives an unlocked [`LockFile`] whose [`LockFile::unsupported`] says
//! why; the caller warns and goes on.
//!
//! [`LockProbe`] tells, from any thread, whether the path still names the locked file: a lock
//! whose file (or whose directory) was deleted and recreated protects nothing any more.

use super::IoError;
use std::path::{Path, PathBuf};

/// Attempts at locking a file that other processes keep replacing.
const ATTEMPTS: usize = 100;

/// An exclusive lock on a file for as long as this value lives; the file is removed on drop
/// (if it is still ours). A second process asking for it fails at once ([`IoError::Locked`])
/// instead of waiting.
#[derive(Debug)]
pub struct LockFile {
    probe: LockProbe,
    unsupported: Option<std::io::Error>,
    _file: std::fs::File,
}

/// The identity of a locked file, to check that its path still names it.
#[derive(Debug, Clone)]
pub struct LockProbe {
    path: PathBuf,
    id: Option<(u64, u64)>,
}

impl LockProbe {
    /// Whether the path still names the locked file (always true where identities are unknown).
    pub fn holds(&self) -> bool {
        match self.id {
            Some(id) => identity(&self.path) == Some(id),
            None => true,
        }
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// [`IoError::LockLost`] if the path no longer names the locked file.
    pub fn check(&self) -> Result<(), IoError> {
        match self.holds() {
            true => Ok(()),
            false => Err(IoError::LockLost {
                path: self.path.clone(),
            }),
        }
    }
}

#[cfg(unix)]
fn identity(path: &Path) -> Option<(u64, u64)> {
    use std::os::unix::fs::MetadataExt;
    std::fs::metadata(path).ok().map(|m| (m.dev(), m.ino()))
}

#[cfg(unix)]
fn file_identity(f: &std::fs::File) -> Option<(u64, u64)> {
    use std::os::unix::fs::MetadataExt;
    f.metadata().ok().map(|m| (m.dev(), m.ino()))
}

#[cfg(not(unix))]
fn identity(_: &Path) -> Option<(u64, u64)> {
    None
}

#[cfg(not(unix))]
fn file_identity(_: &std::fs::File) -> Option<(u64, u64)> {
    None
}

/// Whether a lock error means that the file system has no locks at all.
pub(crate) fn is_unsupported(e: &std::io::Error) -> bool {
    const ENOSYS: i32 = 38;
    const EOPNOTSUPP: i32 = 95; // also ENOTSUP on Linux
    e.kind() == std::io::ErrorKind::Unsupported
        || (cfg!(target_os = "linux") && matches!(e.raw_os_error(), Some(ENOSYS | EOPNOTSUPP)))
}

impl LockFile {
    pub fn acquire(path: &Path) -> Result<Self, IoError> {
        // A device, FIFO or directory there is refused, not opened (a FIFO would block the
        // open) and not removed on release.
        super::refuse_special(path)?;
        for _ in 0..ATTEMPTS {
            let mut options = std::fs::OpenOptions::new();
            options.create(true).truncate(false).write(true);
            let file = super::open_regular(path, &mut options).map_err(|e| {
                e.at(path, |source| IoError::LockCreate {
                    path: path.into(),
                    source,
                })
            })?;
            let unsupported = match file.try_lock() {
                Ok(()) => None,
                Err(std::fs::TryLockError::WouldBlock) => {
                    return Err(IoError::Locked { path: path.into() })
                }
                Err(std::fs::TryLockError::Error(e)) if is_unsupported(&e) => Some(e),
                Err(std::fs::TryLockError::Error(source)) => {
                    return Err(IoError::Lock {
                        path: path.into(),
                        source,
                    })
                }
            };
            let id = file_identity(&file);
            // The holder before us may have removed the file between our open and our lock:
            // then we hold a lock on an orphan, and must lock the file now at the path.
            if id.is_none() || identity(path) == id {
                return Ok(Self {
                    probe: LockProbe {
                        path: path.into(),
                        id,
                    },
                    unsupported,
                    _file: file,
                });
            }
        }
        Err(IoError::Lock {
            path: path.into(),
            source: std::io::Error::other("the lock file kept being replaced"),
        })
    }

    /// Why this lock is not a lock (the file system has none), if so.
    pub fn unsupported(&self) -> Option<&std::io::Error> {
        self.unsupported.as_ref()
    }

    pub fn probe(&self) -> LockProbe {
        self.probe.clone()
    }
}

impl Drop for LockFile {
    fn drop(&mut self) {
        // Removed while still locked, and only if it is ours: a lock file that replaced ours
        // (its directory deleted and recreated) belongs to another process.
        if self.probe.holds() {
            super::remove_regular(&self.probe.path);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_lock_is_refused_and_the_file_removed_on_drop() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("x.lock");
        let first = LockFile::acquire(&p).unwrap();
        assert!(first.unsupported().is_none());
        assert!(matches!(LockFile::acquire(&p), Err(IoError::Locked { .. })));
        drop(first);
        assert!(!p.exists());
        let again = LockFile::acquire(&p).unwrap();
        assert!(again.probe().holds());
    }

    #[test]
    fn a_lock_whose_file_was_replaced_no_longer_holds_and_leaves_the_new_file() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("x.lock");
        let first = LockFile::acquire(&p).unwrap();
        let probe = first.probe();
        // Someone removes the lock file (or the whole directory) and a second process locks a
        // new one at the same path.
        std::fs::remove_file(&p).unwrap();
        let second = LockFile::acquire(&p).unwrap();
        assert!(!probe.holds());
        assert!(matches!(probe.check(), Err(IoError::LockLost { .. })));
        drop(first);
        assert!(
            p.exists(),
            "the first holder removed the second's lock file"
        );
        assert!(second.probe().holds());
    }

    #[test]
    fn enosys_and_enotsup_mean_no_locks_here() {
        for errno in [38, 95] {
            assert!(is_unsupported(&std::io::Error::from_raw_os_error(errno)));
        }
        assert!(!is_unsupported(&std::io::Error::from_raw_os_error(13))); // EACCES
    }
}
