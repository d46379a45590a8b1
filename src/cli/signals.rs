//! SIGINT and SIGTERM for `sweep` and `merge` (`signal-hook`): the first signal sets the
//! driver's [`Cancel`] flag, so that the cells in flight finish, the checkpoint is flushed and
//! the command ends with 130 (SIGINT) or 143 (SIGTERM) after saying how many cells are saved; a
//! second signal ends the process at once with the same status. The library knows nothing of
//! signals: it only reads the flag.
//!
//! Whatever the program is waiting on when the first signal comes (a cell that takes minutes,
//! a blocked system call, a lock on a slow file system), it ends within [`GRACE`] plus a
//! poll: a watchdog thread sees the flag, gives the clean stop [`GRACE`] to finish, then ends
//! the process with the signal's status itself. It never ends it in the middle of writing a
//! result ([`crate::io::commit_guard`]); the cells finished before the signal are in the
//! checkpoint already (each line is flushed when written).

use super::error::CliError;
use crate::sweep::cancel::Cancel;
use signal_hook::consts::{SIGINT, SIGTERM};
use signal_hook::flag;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Duration;

/// How long the clean stop may take after the first signal before the watchdog ends the
/// process: the documented bound is 1 s (README, issue 25), less the poll and the exit.
pub const GRACE: Duration = Duration::from_millis(600);

/// How often the watchdog looks at the flag.
const POLL: Duration = Duration::from_millis(20);

/// The stop flag the handlers set, and which signal came.
pub struct Signals {
    pub cancel: Cancel,
    status: Arc<AtomicUsize>,
}

/// Exit status after a signal: 128 + its number, as a shell reports a process it killed.
const STATUS: [(i32, i32); 2] = [(SIGINT, 130), (SIGTERM, 143)];

impl Signals {
    /// Installs the handlers and the watchdog; `forced` is what the watchdog says when it ends
    /// the process itself (where the finished cells are).
    pub fn install(forced: String) -> Result<Self, CliError> {
        let cancel = Cancel::new();
        let status = Arc::new(AtomicUsize::new(0));
        let fail = |e: std::io::Error| CliError::Io(format!("cannot install signal handlers: {e}"));
        for (sig, code) in STATUS {
            // Registered first, so it sees the flag as the previous signal left it: set means
            // this is the second signal.
            flag::register_conditional_shutdown(sig, code, cancel.flag()).map_err(fail)?;
            flag::register_usize(sig, status.clone(), code as usize).map_err(fail)?;
            flag::register(sig, cancel.flag()).map_err(fail)?;
        }
        let signals = Self { cancel, status };
        signals.watchdog(forced);
        Ok(signals)
    }

    /// Ends the process [`GRACE`] after the first signal if the clean stop has not ended it.
    fn watchdog(&self, forced: String) {
        let (cancel, status) = (self.cancel.clone(), self.status.clone());
        std::thread::spawn(move || {
            while !cancel.is_cancelled() {
                std::thread::sleep(POLL);
            }
            std::thread::sleep(GRACE);
            let _writing = crate::io::commit_guard();
            let code = match status.load(Ordering::SeqCst) {
                0 => 130,
                s => s as i32,
            };
            let name = if code == 143 { "SIGTERM" } else { "SIGINT" };
            tell!("interrupted by {name}: {forced}");
            std::process::exit(code);
        });
    }

    /// 130 or 143 for the signal that came (130 if the flag was set otherwise).
    pub fn exit_status(&self) -> i32 {
        match self.status.load(Ordering::SeqCst) {
            0 => 130,
            s => s as i32,
        }
    }

    /// The name of the signal that came.
    pub fn name(&self) -> &'static str {
        match self.exit_status() {
            143 => "SIGTERM",
            _ => "SIGINT",
        }
    }
}
