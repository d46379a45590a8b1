//! What a sweep tells its caller while it runs ([`Observer`]): the driver reports each stage
//! through it and prints nothing itself.

use std::path::Path;

/// What a sweep tells its caller while it runs. [`Observer::solved`] is called from the
/// worker threads.
pub trait Observer: Sync {
    /// Resuming from `checkpoint`, which holds `done` of this run's `mine` cells.
    fn resumed(&self, _checkpoint: &Path, _done: usize, _mine: usize) {}
    /// Asked to resume, but there is no `checkpoint`: every cell is solved.
    fn nothing_to_resume(&self, _checkpoint: &Path) {}
    /// `cells` solves are about to start.
    fn solving(&self, _cells: usize) {}
    /// One cell is solved.
    fn solved(&self) {}
    /// The grid is solved (refinement may follow).
    fn grid_done(&self) {}
    /// `boundaries` changes of class are about to be bisected.
    fn refining(&self, _boundaries: usize) {}
    /// One boundary is refined (called from the worker threads).
    fn refined(&self) {}
    /// The lock file could not be locked because the file system has no locks (`why`); the
    /// sweep goes on without one.
    fn unlocked(&self, _lock: &Path, _why: &std::io::Error) {}
}

/// An observer that wants to hear nothing.
pub struct Quiet;

impl Observer for Quiet {}
