//! SIGINT and SIGTERM for `sweep` and `merge` (`signal-hook`): the first signal sets the
//! driver's [`Cancel`] flag, so that the cells in flight finish, the checkpoint is flushed and
//! the command ends with 130 (SIGINT) or 143 (SIGTERM) after saying how many cells are saved; a
//! second signal ends the process at once with the same status. The library knows nothing of
//! signals: it only reads the flag.

use super::error::CliError;
use crate::sweep::cancel::Cancel;
use signal_hook::consts::{SIGINT, SIGTERM};
use signal_hook::flag;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// The stop flag the handlers set, and which signal came.
pub struct Signals {
    pub cancel: Cancel,
    status: Arc<AtomicUsize>,
}

/// Exit status after a signal: 128 + its number, as a shell reports a process it killed.
const STATUS: [(i32, i32); 2] = [(SIGINT, 130), (SIGTERM, 143)];

impl Signals {
    /// Installs the handlers.
    pub fn install() -> Result<Self, CliError> {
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
        Ok(Self { cancel, status })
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
