//! Progress on stderr, for the grid, the refinement, `check` and `merge`: an indicatif bar on a
//! terminal; else (a batch log) a plain line at most every 10 % or every 30 s with the count,
//! the rate and the estimated time left; nothing with `-q/--quiet`. Also the observer's other
//! news: the resume line (stdout) and the warning of a file system without locks.

use crate::sweep::driver::Observer;
use std::path::Path;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Longest silence between two plain lines while work goes on.
const LINE_EVERY: Duration = Duration::from_secs(30);

#[derive(Debug, Clone, Copy, PartialEq)]
enum Mode {
    Bar,
    Lines,
    Quiet,
}

/// One stage being counted.
struct Stage {
    what: &'static str,
    unit: &'static str,
    total: usize,
    done: usize,
    started: Instant,
    last_line: Instant,
    last_tenth: usize,
    bar: Option<indicatif::ProgressBar>,
}

/// The progress of one command (named `name` in its lines).
pub struct Progress {
    name: String,
    mode: Mode,
    stage: Mutex<Option<Stage>>,
    /// Cells a resume found in the checkpoint (solved in an earlier run), for the summary.
    resumed: std::sync::atomic::AtomicUsize,
}

/// "12 s", "4 min", "2.5 h".
fn duration(secs: f64) -> String {
    if secs < 120.0 {
        format!("{secs:.0} s")
    } else if secs < 7200.0 {
        format!("{:.0} min", secs / 60.0)
    } else {
        format!("{:.1} h", secs / 3600.0)
    }
}

impl Stage {
    /// The plain line: "fig2a-rigid grid: 548 of 5472 cells (10 %), 410 cells/s, about 12 s left".
    fn line(&self, name: &str) -> String {
        let secs = self.started.elapsed().as_secs_f64();
        let rate = self.done as f64 / secs.max(1e-9);
        let left = match self.done {
            d if d >= self.total => "done".to_string(),
            0 => "time left unknown".to_string(),
            d => format!("about {} left", duration((self.total - d) as f64 / rate)),
        };
        format!(
            "{name} {}: {} of {} {} ({} %), {rate:.1} {}/s, {left}",
            self.what,
            self.done,
            self.total,
            self.unit,
            100 * self.done / self.total.max(1),
            self.unit
        )
    }
}

impl Progress {
    /// Cells a resume took from the checkpoint (0 without one).
    pub fn resumed_cells(&self) -> usize {
        self.resumed.load(std::sync::atomic::Ordering::Relaxed)
    }

    pub fn new(name: &str, quiet: bool) -> Self {
        use std::io::IsTerminal;
        let mode = match (quiet, std::io::stderr().is_terminal()) {
            (true, _) => Mode::Quiet,
            (false, true) => Mode::Bar,
            (false, false) => Mode::Lines,
        };
        Self {
            name: name.to_string(),
            mode,
            stage: Mutex::new(None),
            resumed: std::sync::atomic::AtomicUsize::new(0),
        }
    }

    /// Starts counting `total` `unit`s of the stage `what`.
    pub fn start(&self, what: &'static str, unit: &'static str, total: usize) {
        let bar = (self.mode == Mode::Bar && total > 0).then(|| {
            let pb = indicatif::ProgressBar::new(total as u64);
            let template = format!("{what} {{bar:40}} {{pos}}/{{len}} {unit}, eta {{eta}}");
            if let Ok(style) = indicatif::ProgressStyle::with_template(&template) {
                pb.set_style(style);
            }
            pb
        });
        let now = Instant::now();
        let mut slot = self.stage.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(old) = slot.take().and_then(|s| s.bar) {
            old.finish_and_clear();
        }
        *slot = Some(Stage {
            what,
            unit,
            total,
            done: 0,
            started: now,
            last_line: now,
            last_tenth: 0,
            bar,
        });
    }

    /// One more unit done.
    pub fn tick(&self) {
        let mut slot = self.stage.lock().unwrap_or_else(|p| p.into_inner());
        let Some(s) = slot.as_mut() else { return };
        s.done += 1;
        if let Some(bar) = &s.bar {
            bar.inc(1);
        }
        if self.mode != Mode::Lines {
            return;
        }
        let tenth = 10 * s.done / s.total.max(1);
        if tenth > s.last_tenth || s.last_line.elapsed() >= LINE_EVERY {
            s.last_tenth = tenth;
            s.last_line = Instant::now();
            tell!("{}", s.line(&self.name));
        }
    }

    /// The stage is over: the bar is cleared.
    pub fn end(&self) {
        let mut slot = self.stage.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(bar) = slot.take().and_then(|s| s.bar) {
            bar.finish_and_clear();
        }
    }
}

impl Observer for Progress {
    fn resumed(&self, checkpoint: &Path, done: usize, mine: usize) {
        self.resumed
            .store(done, std::sync::atomic::Ordering::Relaxed);
        if self.mode == Mode::Quiet {
            return;
        }
        say!(
            "resuming {}: {} of {} cells already done",
            checkpoint.display(),
            done,
            mine
        );
    }

    fn nothing_to_resume(&self, checkpoint: &Path) {
        // Said under --quiet too: like a warning, it reports what the user did not expect.
        say!(
            "no checkpoint {} to resume: solving every cell",
            checkpoint.display()
        );
    }

    fn solving(&self, cells: usize) {
        self.start("grid", "cells", cells);
    }

    fn solved(&self) {
        self.tick();
    }

    fn grid_done(&self) {
        self.end();
    }

    fn refining(&self, boundaries: usize) {
        // Brackets (a change of class between neighbouring cells), not boundaries: one bracket
        // may hold a third class and give two (the summary counts boundaries).
        self.start("refinement", "brackets", boundaries);
    }

    fn refined(&self) {
        self.tick();
    }

    fn unlocked(&self, lock: &Path, why: &std::io::Error) {
        tell!(
            "warning: {}: this file system has no file locks ({why}); going on unlocked: make \
             sure no other sweep writes the same name into this directory",
            lock.display()
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_plain_line_gives_count_share_rate_and_time_left() {
        let t0 = Instant::now() - Duration::from_secs(10);
        let s = Stage {
            what: "grid",
            unit: "cells",
            total: 1000,
            done: 100,
            started: t0,
            last_line: t0,
            last_tenth: 0,
            bar: None,
        };
        let line = s.line("m");
        // 100 cells in 10 s: 10 cells/s, 900 left: 90 s.
        assert!(
            line.starts_with("m grid: 100 of 1000 cells (10 %), 10.0 cells/s, about 9"),
            "{line}"
        );
        assert!(line.ends_with(" s left"), "{line}");
        assert_eq!(duration(3600.0 * 2.5), "2.5 h");
        assert_eq!(duration(600.0), "10 min");
    }
}
