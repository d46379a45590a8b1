//! The terminal streams. Standard output carries the summaries: a write error there (a full
//! disk behind `> log`) is remembered and turns the exit status into 2 at the end, with a
//! message; a closed pipe (`plate-impact sweep | head -1`) is not an error, the reader chose to
//! stop. Standard error carries messages, warnings and progress: a write error there is
//! ignored (there is nowhere left to report it), never a panic.

use std::io::Write as _;
use std::sync::Mutex;

/// The first error writing standard output, if any.
static STDOUT_ERROR: Mutex<Option<std::io::Error>> = Mutex::new(None);

fn remember(e: std::io::Error) {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        return;
    }
    let mut slot = STDOUT_ERROR.lock().unwrap_or_else(|p| p.into_inner());
    slot.get_or_insert(e);
}

/// Set when standard output carries data (`run --json -`): the summaries go to stderr then.
static DIVERTED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Sends what `say!` prints to standard error from now on, leaving standard output to data.
pub fn divert_to_stderr() {
    DIVERTED.store(true, std::sync::atomic::Ordering::Relaxed);
}

/// Writes data (a document asked for with `-`) to standard output; a write error there is
/// remembered as for [`out`], a closed pipe ends it quietly.
pub fn data(bytes: &[u8]) {
    let mut o = std::io::stdout().lock();
    if let Err(e) = o.write_all(bytes).and_then(|_| o.flush()) {
        remember(e);
    }
}

/// Writes text to standard output (what `say!` does; standard error once diverted).
pub fn out(text: std::fmt::Arguments) {
    if DIVERTED.load(std::sync::atomic::Ordering::Relaxed) {
        let mut e = std::io::stderr().lock();
        let _ = e.write_fmt(text);
        return;
    }
    let mut o = std::io::stdout().lock();
    if let Err(e) = o.write_fmt(text).and_then(|_| o.flush()) {
        remember(e);
    }
}

/// Writes a line to standard error; an error there is ignored.
pub fn err_line(text: std::fmt::Arguments) {
    let mut e = std::io::stderr().lock();
    let _ = e.write_fmt(text).and_then(|_| e.write_all(b"\n"));
}

/// Flushes standard output and returns the first error writing it, if there was one.
pub fn stdout_error() -> Option<std::io::Error> {
    if let Err(e) = std::io::stdout().flush() {
        remember(e);
    }
    STDOUT_ERROR
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .take()
}
