//! A request to stop a sweep, settable from anywhere: a signal handler of the command line, a
//! Ctrl-C handler of the Python package, another thread. The driver looks at it before each
//! cell and each boundary bisection: what is in flight finishes, the checkpoint is flushed, and
//! [`super::driver::execute`] returns [`super::driver::SweepError::Interrupted`]. No signal code
//! lives here.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// A shared stop flag; clones share it. The default is a flag nobody sets.
#[derive(Debug, Clone, Default)]
pub struct Cancel(Arc<AtomicBool>);

impl Cancel {
    pub fn new() -> Self {
        Self::default()
    }

    /// Asks the sweep to stop.
    pub fn cancel(&self) {
        self.0.store(true, Ordering::SeqCst);
    }

    pub fn is_cancelled(&self) -> bool {
        self.0.load(Ordering::SeqCst)
    }

    /// The flag itself, for a signal handler to set (e.g. `signal_hook::flag::register`).
    pub fn flag(&self) -> Arc<AtomicBool> {
        self.0.clone()
    }
}

/// Two handles are equal when they share one flag.
impl PartialEq for Cancel {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}
