//! Whole-file writes, all-or-none: each regular file is written to a temporary file beside it
//! (`tempfile`), synced, and renamed over the target (`NamedTempFile::persist`), then the
//! directory is synced. Several files are replaced together: every temporary file is written
//! first; then each old file is kept as a hard link until all renames have succeeded, and a
//! failed rename (or a failed write to a device) puts the old files back (on a file system
//! without hard links an old file cannot be kept, and a failure after its rename leaves the new
//! one). On failure no result file and no temporary file remain.
//!
//! A rename replaces only a regular file (or creates a new one): a character device such as
//! `/dev/null` or a FIFO is written straight, before the regular files are touched and outside
//! the commit guard (a stalled reader cannot hold off a signal's stop), and a write error
//! there (`/dev/full`) is an error like any other, with every regular file left as it was. A symbolic link is followed: its
//! target is replaced (or created, for a dangling link), the link kept.

use super::{parent_dir, IoError};
use std::io::Write;
use std::path::{Path, PathBuf};
use tempfile::{NamedTempFile, TempPath};

/// Where the bytes of one output go.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Target {
    /// A regular file (existing or new), by its real path: temporary file and rename.
    Regular(PathBuf),
    /// A character device or FIFO: written straight.
    Stream(PathBuf),
}

/// The path a write to `path` replaces or creates: `path` itself, or the file its chain of
/// symbolic links ends at, whether that exists or not (a dangling link creates its target, as
/// `>` in a shell does; the link is kept either way).
pub(crate) fn follow_links(path: &Path) -> Result<PathBuf, IoError> {
    const MAX_HOPS: usize = 40; // Linux's MAXSYMLINKS
    let mut p = path.to_path_buf();
    for _ in 0..MAX_HOPS {
        let is_link = std::fs::symlink_metadata(&p).is_ok_and(|m| m.file_type().is_symlink());
        if !is_link {
            return Ok(p);
        }
        let to = std::fs::read_link(&p).map_err(|source| IoError::Write {
            path: path.into(),
            source,
        })?;
        p = parent_dir(&p).join(to);
    }
    Err(IoError::Write {
        path: path.into(),
        source: std::io::Error::other("too many levels of symbolic links"),
    })
}

/// Classifies `path` without writing: a directory, a block device or a socket is refused.
pub(super) fn target_of(path: &Path) -> Result<Target, IoError> {
    let meta = match std::fs::metadata(path) {
        Ok(m) => m,
        Err(_) => return Ok(Target::Regular(follow_links(path)?)),
    };
    if meta.is_dir() {
        return Err(IoError::IsDir { path: path.into() });
    }
    if meta.is_file() {
        let link = std::fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink());
        let real = match link {
            true => std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf()),
            false => path.to_path_buf(),
        };
        return Ok(Target::Regular(real));
    }
    if is_stream(&meta) {
        return Ok(Target::Stream(path.to_path_buf()));
    }
    Err(IoError::Special { path: path.into() })
}

#[cfg(unix)]
fn is_stream(meta: &std::fs::Metadata) -> bool {
    use std::os::unix::fs::FileTypeExt;
    let t = meta.file_type();
    t.is_char_device() || t.is_fifo()
}

#[cfg(not(unix))]
fn is_stream(_: &std::fs::Metadata) -> bool {
    false
}

/// The temporary files of this crate: `.plate-impact-XXXXXX.tmp`, short whatever the target's
/// name, created with the permissions a new file gets (0666 less the umask, not tempfile's
/// 0600).
pub(super) fn temp_builder() -> tempfile::Builder<'static, 'static> {
    let mut b = tempfile::Builder::new();
    b.prefix(".plate-impact-").suffix(".tmp");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        b.permissions(std::fs::Permissions::from_mode(0o666));
    }
    b
}

/// Held while files are written and renamed into place, so that a process ended from another
/// thread (the command line's signal watchdog) never leaves half of a set of files replaced.
static COMMIT: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Waits until no write of this crate is under way and keeps others from starting while the
/// guard lives (take it before ending the process from another thread).
pub fn commit_guard() -> std::sync::MutexGuard<'static, ()> {
    COMMIT.lock().unwrap_or_else(|p| p.into_inner())
}

/// Writes `bytes` to `path` whole or not at all.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), IoError> {
    write_all_atomic(&[(path, bytes)])
}

/// Writes several files so that either all of them are replaced or none is (see the module
/// documentation). Used for a result's JSON and SVG, and for all outputs of one `run`.
pub fn write_all_atomic(files: &[(&Path, &[u8])]) -> Result<(), IoError> {
    let failed = |path: &Path| {
        let path = path.to_path_buf();
        move |source| IoError::Write { path, source }
    };
    let targets = files
        .iter()
        .map(|(p, _)| target_of(p))
        .collect::<Result<Vec<_>, _>>()?;
    // Streams (devices, FIFOs) first and outside the commit guard: they cannot be taken back,
    // and a reader that stops reading must not hold off a signal's stop. A stream that fails
    // leaves every regular file as it was.
    for ((path, bytes), t) in files.iter().zip(&targets) {
        if let Target::Stream(p) = t {
            write_stream(p, bytes).map_err(failed(path))?;
        }
    }
    let _writing = commit_guard();
    let mut temps = Vec::new();
    for ((path, bytes), t) in files.iter().zip(&targets) {
        if let Target::Regular(real) = t {
            temps.push((write_temp(real, bytes).map_err(failed(path))?, real, *path));
        }
    }
    let mut placed: Vec<Placed> = Vec::new();
    for (temp, real, path) in temps {
        match place(temp, real) {
            Ok(p) => placed.push(p),
            Err(e) => {
                undo(placed);
                return Err(failed(path)(e));
            }
        }
    }
    for p in placed {
        sync_dir(&parent_dir(&p.path));
    }
    Ok(())
}

/// Writes and syncs a temporary file beside `real` (removed again if anything fails).
fn write_temp(real: &Path, bytes: &[u8]) -> std::io::Result<NamedTempFile> {
    let mut tmp = temp_builder().tempfile_in(parent_dir(real))?;
    tmp.write_all(bytes)?;
    tmp.as_file().sync_all()?;
    Ok(tmp)
}

/// A file renamed into place, with the old file's content kept (as a hard link) until all
/// files of the write are in place.
struct Placed {
    path: PathBuf,
    old: Option<TempPath>,
}

/// Keeps the old file at `real` (a hard link, or a copy where the file system makes no link),
/// then renames `temp` over it. If the old file cannot be kept, it is not replaced: an undo
/// must never remove a file the write did not create.
fn place(temp: NamedTempFile, real: &Path) -> std::io::Result<Placed> {
    let old = match real.exists() {
        true => Some(keep_old(real)?),
        false => None,
    };
    temp.persist(real).map_err(|e| e.error)?;
    Ok(Placed {
        path: real.to_path_buf(),
        old,
    })
}

/// The old file at `real` kept beside it: a hard link, else a copy (FAT, some network and
/// FUSE file systems, or no free inode for the link).
fn keep_old(real: &Path) -> std::io::Result<TempPath> {
    let dir = parent_dir(real);
    if let Ok(link) = temp_builder().make_in(&dir, |p| std::fs::hard_link(real, p)) {
        return Ok(link.into_temp_path());
    }
    let copy = temp_builder().tempfile_in(&dir)?;
    std::fs::copy(real, copy.path())?;
    Ok(copy.into_temp_path())
}

/// Puts back what `placed` replaced: the old file where there was one, else nothing.
fn undo(placed: Vec<Placed>) {
    for p in placed.into_iter().rev() {
        match p.old {
            Some(old) => {
                let _ = old.persist(&p.path);
            }
            None => {
                let _ = std::fs::remove_file(&p.path);
            }
        }
    }
}

/// Writes straight to a character device or FIFO. The open does not block: a FIFO without a
/// reader is an error (ENXIO), not a hang.
fn write_stream(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut opts = std::fs::OpenOptions::new();
    opts.write(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        opts.custom_flags(libc::O_NONBLOCK);
    }
    let mut f = opts.open(path)?;
    #[cfg(unix)]
    super::policy::blocking(&f)?;
    f.write_all(bytes)?;
    f.flush()
}

/// Makes a rename durable. Best effort: some file systems refuse to sync a directory, and the
/// rename has happened by then.
fn sync_dir(dir: &Path) {
    if let Ok(d) = std::fs::File::open(dir) {
        let _ = d.sync_all();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn a_pair_is_written_whole_or_not_at_all() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b) = (dir.path().join("a.json"), dir.path().join("b.svg"));
        std::fs::create_dir(&b).unwrap();
        let err = write_all_atomic(&[(&a, b"1"), (&b, b"2")]).unwrap_err();
        assert!(matches!(err, IoError::IsDir { .. }), "{err}");
        assert_eq!(
            names(dir.path()),
            vec!["b.svg"],
            "temporary files left behind"
        );
    }

    #[test]
    fn a_failed_device_write_puts_the_renamed_files_back() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b) = (dir.path().join("a.json"), dir.path().join("b.json"));
        std::fs::write(&a, "old a").unwrap();
        let full = Path::new("/dev/full");
        if !full.exists() {
            return; // not Linux
        }
        let err = write_all_atomic(&[(&a, b"new a"), (&b, b"new b"), (full, b"x")]).unwrap_err();
        assert!(matches!(err, IoError::Write { .. }), "{err}");
        assert_eq!(std::fs::read_to_string(&a).unwrap(), "old a");
        assert_eq!(names(dir.path()), vec!["a.json"]);
    }

    #[test]
    fn a_character_device_is_written_straight_not_replaced() {
        let null = Path::new("/dev/null");
        if !null.exists() {
            return;
        }
        write_atomic(null, b"discarded").unwrap();
        use std::os::unix::fs::FileTypeExt;
        assert!(std::fs::metadata(null)
            .unwrap()
            .file_type()
            .is_char_device());
    }

    #[test]
    fn a_symlink_keeps_pointing_at_the_replaced_target() {
        let dir = tempfile::tempdir().unwrap();
        let (real, link) = (dir.path().join("real.json"), dir.path().join("link.json"));
        std::fs::write(&real, "old").unwrap();
        std::os::unix::fs::symlink(&real, &link).unwrap();
        write_atomic(&link, b"new").unwrap();
        assert!(std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(std::fs::read_to_string(&real).unwrap(), "new");
    }

    #[test]
    fn a_dangling_symlink_creates_its_target_and_stays_a_link() {
        // `run --json link` once replaced a link that `sweep` wrote through (issue 25).
        let dir = tempfile::tempdir().unwrap();
        let link = dir.path().join("link.json");
        std::os::unix::fs::symlink("sub/real.json", &link).unwrap();
        std::fs::create_dir(dir.path().join("sub")).unwrap();
        write_atomic(&link, b"new").unwrap();
        assert!(std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        let real = dir.path().join("sub/real.json");
        assert_eq!(std::fs::read_to_string(real).unwrap(), "new");
    }

    #[test]
    fn new_files_get_the_usual_permissions_not_0600() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("r.json");
        write_atomic(&p, b"{}").unwrap();
        let mode = std::fs::metadata(&p).unwrap().permissions().mode() & 0o777;
        // 0666 less the umask, as `>` in a shell gives; tempfile alone would give 0600.
        let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
        let Some(umask) = status
            .lines()
            .find_map(|l| l.strip_prefix("Umask:"))
            .and_then(|u| u32::from_str_radix(u.trim(), 8).ok())
        else {
            return; // no /proc: not Linux
        };
        assert_eq!(mode, 0o666 & !umask, "mode {mode:o}, umask {umask:o}");
    }
}
