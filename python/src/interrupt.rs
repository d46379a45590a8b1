//! Ctrl-C during a long computation: the work runs on a scoped worker thread with the GIL
//! released while the calling thread wakes every [`POLL`] to run Python's signal handlers
//! (`Python::check_signals`). When a handler raises (KeyboardInterrupt from Ctrl-C), the
//! library's stop flag is set, the worker finishes what is in flight and is joined, and the
//! exception is handed back with the worker's result. Python runs signal handlers on the main
//! thread only: called from another thread, the work is not interruptible (as any Python code).

use plate_impact::sweep::cancel::Cancel;
use pyo3::prelude::*;
use std::sync::{Condvar, Mutex};
use std::time::Duration;

/// How often the calling thread looks for a signal: a Ctrl-C is acted on within this time
/// (plus the cells in flight), and the wake-ups cost nothing measurable.
const POLL: Duration = Duration::from_millis(50);

/// Runs `work` on a worker thread; returns its result and the exception a signal handler
/// raised meanwhile, if one did (then `cancel` was set while `work` ran).
pub fn interruptible<T: Send>(
    py: Python<'_>,
    cancel: &Cancel,
    work: impl FnOnce() -> T + Send,
) -> (T, Option<PyErr>) {
    // The worker says it is done through a flag and a condition variable (both Sync, as the
    // closure handed to `detach` must be), so the caller wakes at once, not at the next poll.
    let done = (Mutex::new(false), Condvar::new());
    std::thread::scope(|s| {
        let worker = s.spawn(|| {
            let out = work();
            *done.0.lock().unwrap_or_else(|e| e.into_inner()) = true;
            done.1.notify_all();
            out
        });
        let mut raised = None;
        loop {
            let finished = py.detach(|| {
                let guard = done.0.lock().unwrap_or_else(|e| e.into_inner());
                let (guard, _) = done
                    .1
                    .wait_timeout_while(guard, POLL, |d| !*d)
                    .unwrap_or_else(|e| e.into_inner());
                *guard
            });
            if finished || worker.is_finished() {
                break;
            }
            if let Err(e) = py.check_signals() {
                cancel.cancel();
                raised = Some(e);
                break;
            }
        }
        match py.detach(|| worker.join()) {
            Ok(out) => (out, raised),
            Err(panic) => std::panic::resume_unwind(panic),
        }
    })
}
