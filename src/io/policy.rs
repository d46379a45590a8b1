//! The path policy of every command and of the Python package (docs/files.md):
//!
//! - only regular files (and their temporary siblings) are created, replaced or removed; a
//!   lock, checkpoint or result path that exists and is not a regular file (a device, FIFO,
//!   socket or directory) is refused at once, before anything is opened, and every open of such
//!   a path is non-blocking (`O_NONBLOCK`), its type checked on the open descriptor, so a FIFO
//!   put there meanwhile cannot block the program either;
//! - a symbolic link is followed, by every command alike: the file it points to is read,
//!   replaced or locked, the link kept;
//! - two outputs are the same file when they resolve to the same name in the same directory
//!   (device and inode of the directory), whatever their spelling ([`OutputKey`]).
//!
//! `run`'s `--json` and `--csv` may also name `-` (standard output) or a stream that exists
//! (a character device such as `/dev/null`, or a FIFO with a reader): written straight, never
//! replaced.

use super::IoError;
use std::ffi::OsString;
use std::fs::{File, Metadata, OpenOptions};
use std::path::{Component, Path, PathBuf};

/// The kind of a file that is not a regular one, for messages.
pub fn special_kind(meta: &Metadata) -> Option<&'static str> {
    let t = meta.file_type();
    if t.is_file() {
        return None;
    }
    if t.is_dir() {
        return Some("directory");
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return Some("FIFO");
        }
        if t.is_char_device() {
            return Some("character device");
        }
        if t.is_block_device() {
            return Some("block device");
        }
        if t.is_socket() {
            return Some("socket");
        }
    }
    Some("special file")
}

/// Refuses a path that exists (through its links) and is not a regular file; a path that does
/// not exist, or a dangling link, is fine (a new file is created there, or the link's target).
pub fn refuse_special(path: &Path) -> Result<(), IoError> {
    match std::fs::metadata(path).ok().as_ref().and_then(special_kind) {
        Some(kind) => Err(IoError::NotRegularFile {
            path: path.into(),
            kind,
        }),
        None => Ok(()),
    }
}

/// Opens `path` with `options` without blocking (a FIFO cannot hold the open) and refuses what
/// is not a regular file once opened (a FIFO or device put there after [`refuse_special`]).
pub fn open_regular(path: &Path, options: &mut OpenOptions) -> Result<File, OpenError> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NONBLOCK);
    }
    let file = options.open(path).map_err(OpenError::Io)?;
    let meta = file.metadata().map_err(OpenError::Io)?;
    if let Some(kind) = special_kind(&meta) {
        return Err(OpenError::Special(kind));
    }
    #[cfg(unix)]
    blocking(&file).map_err(OpenError::Io)?;
    Ok(file)
}

/// Why [`open_regular`] failed.
#[derive(Debug)]
pub enum OpenError {
    Io(std::io::Error),
    Special(&'static str),
}

impl OpenError {
    /// The error as an [`IoError`] about `path`, an I/O failure worded by `io`.
    pub fn at(self, path: &Path, io: impl FnOnce(std::io::Error) -> IoError) -> IoError {
        match self {
            OpenError::Io(e) => io(e),
            OpenError::Special(kind) => IoError::NotRegularFile {
                path: path.into(),
                kind,
            },
        }
    }

    /// The error as a `std::io::Error` (for callers with their own error type).
    pub fn into_io(self, path: &Path) -> std::io::Error {
        match self {
            OpenError::Io(e) => e,
            OpenError::Special(kind) => std::io::Error::other(format!(
                "{}: is a {kind}, not a regular file",
                path.display()
            )),
        }
    }
}

/// Clears `O_NONBLOCK` on an open descriptor, so that reads and writes behave as usual.
#[cfg(unix)]
pub(super) fn blocking(file: &File) -> std::io::Result<()> {
    use std::os::fd::AsRawFd;
    let fd = file.as_raw_fd();
    // SAFETY: fcntl on a descriptor we own, with integer arguments only.
    let flags = unsafe { libc::fcntl(fd, libc::F_GETFL) };
    if flags < 0 || unsafe { libc::fcntl(fd, libc::F_SETFL, flags & !libc::O_NONBLOCK) } < 0 {
        return Err(std::io::Error::last_os_error());
    }
    Ok(())
}

/// Removes `path` if it is a regular file or a link (never a device, FIFO or directory that
/// something else put there); a path already gone is fine.
pub fn remove_regular(path: &Path) {
    let ours = std::fs::symlink_metadata(path)
        .is_ok_and(|m| m.file_type().is_file() || m.file_type().is_symlink());
    if ours {
        let _ = std::fs::remove_file(path);
    }
}

/// The identity of an output: the deepest existing directory at or above the path it resolves
/// to (device and inode) and the names below it (a file's name; a directory that does not
/// exist yet adds its own). A link to a file resolves to the file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OutputKey {
    dir: (u64, u64),
    rest: Vec<OsString>,
}

impl OutputKey {
    pub fn of(path: &Path) -> Option<Self> {
        let path = super::atomic::follow_links(path).unwrap_or_else(|_| path.to_path_buf());
        let real = std::fs::canonicalize(&path).unwrap_or_else(|_| lexical(&path));
        let mut rest = Vec::new();
        let mut dir = real.clone();
        loop {
            if let Some(id) = dir_identity(&dir) {
                rest.reverse();
                return Some(Self { dir: id, rest });
            }
            rest.push(dir.file_name()?.to_os_string());
            dir = match dir.parent() {
                Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
                _ => PathBuf::from("."),
            };
        }
    }

    /// The key of the directory that would hold this output (for `--json` inside `--plot`).
    pub fn parent(&self) -> Option<Self> {
        let mut rest = self.rest.clone();
        rest.pop()?;
        Some(Self {
            dir: self.dir,
            rest,
        })
    }
}

/// Device and inode of an existing directory.
fn dir_identity(dir: &Path) -> Option<(u64, u64)> {
    let m = std::fs::metadata(dir).ok().filter(|m| m.is_dir())?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        Some((m.dev(), m.ino()))
    }
    #[cfg(not(unix))]
    {
        let _ = m;
        Some((0, 0))
    }
}

/// `path` made absolute from the current directory, `.` dropped and `..` applied to the
/// components that do not exist (the existing part is resolved by `canonicalize` first).
fn lexical(path: &Path) -> PathBuf {
    let existing = path
        .ancestors()
        .skip(1)
        .find(|a| !a.as_os_str().is_empty() && a.exists());
    let (base, tail) = match existing {
        Some(a) => (
            std::fs::canonicalize(a).unwrap_or_else(|_| a.to_path_buf()),
            path.strip_prefix(a).unwrap_or(path),
        ),
        None => (std::env::current_dir().unwrap_or_default(), path),
    };
    let mut out = base;
    for c in tail.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outputs_spelt_differently_are_one_file() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        std::fs::create_dir(d.join("d")).unwrap();
        let key = |p: &str| OutputKey::of(&d.join(p)).unwrap();
        assert_eq!(key("d/a.json"), key("./d/a.json"));
        assert_eq!(key("d/a.json"), key("d/../d/a.json"));
        assert_ne!(key("d/a.json"), key("d/b.json"));
        // A directory not there yet: its names are part of the key.
        assert_eq!(key("new/x.json"), key("./new/./x.json"));
        assert_eq!(key("new/x.json").parent().unwrap(), key("new"));
        // A link resolves to its target.
        std::fs::write(d.join("d/t.json"), "").unwrap();
        std::os::unix::fs::symlink("d/t.json", d.join("l.json")).unwrap();
        assert_eq!(key("l.json"), key("d/t.json"));
    }

    #[test]
    fn a_fifo_is_refused_and_never_opened_blocking() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("f.lock");
        let c = std::ffi::CString::new(p.as_os_str().as_encoded_bytes()).unwrap();
        // SAFETY: a C string we own.
        assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o644) }, 0);
        let e = refuse_special(&p).unwrap_err();
        assert!(e.to_string().contains("is a FIFO"), "{e}");
        // Opened for reading without a writer: a blocking open would hang here.
        let r = open_regular(&p, OpenOptions::new().read(true));
        assert!(matches!(r, Err(OpenError::Special("FIFO"))), "{r:?}");
        remove_regular(&p);
        assert!(p.exists(), "a FIFO was removed");
    }
}
