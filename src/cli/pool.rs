//! The worker pool of a sweep, a check or a merge: `--threads`, else `RAYON_NUM_THREADS`
//! (checked here: rayon would start any number of threads it says), else all cores.

use super::error::CliError;

/// Most worker threads: `--threads` and `RAYON_NUM_THREADS` alike.
const THREADS_MAX: usize = 1024;

/// The worker pool of `--threads N` (default: `RAYON_NUM_THREADS` if set, which rayon would
/// read unchecked, else all cores).
pub fn thread_pool(threads: Option<usize>) -> Result<rayon::ThreadPool, CliError> {
    let mut b = rayon::ThreadPoolBuilder::new();
    let range = 1..=THREADS_MAX;
    if let Some(n) = threads {
        if !range.contains(&n) {
            return Err(CliError::Input(format!(
                "--threads = {n}: must be an integer in [1, {THREADS_MAX}]"
            )));
        }
        b = b.num_threads(n);
    } else if let Ok(v) = std::env::var("RAYON_NUM_THREADS") {
        match v.trim().parse::<usize>() {
            // 0: rayon's own meaning, all cores.
            Ok(0) => {}
            Ok(n) if range.contains(&n) => b = b.num_threads(n),
            _ => {
                return Err(CliError::Input(format!(
                    "environment variable RAYON_NUM_THREADS = {v:?}: must be an integer in [0, \
                     {THREADS_MAX}] (0: all cores; or unset it, or give --threads)"
                )))
            }
        }
    }
    b.build()
        .map_err(|e| CliError::Input(format!("--threads: cannot start the pool: {e}")))
}
