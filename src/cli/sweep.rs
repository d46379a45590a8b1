//! `plate-impact sweep` and `plate-impact merge`: validated requests handed to the library's
//! driver ([`crate::sweep::driver`]), a progress bar on a terminal, and the summary lines.

use super::args::{parse_shard, thread_pool, MergeArgs, SweepArgs};
use super::error::CliError;
use crate::io::ensure_writable_dir;
use crate::sweep::driver::{self, Finished, MapWritten, Observer, Options};
use crate::sweep::plan::Refine;
use crate::sweep::shard::{self, ShardFile};
use crate::sweep::spec;
use crate::termination::Termination;
use std::path::Path;
use std::time::Instant;

/// A progress bar on stderr when it is a terminal (hidden otherwise), and the resume line.
struct Progress {
    bar: indicatif::ProgressBar,
}

impl Progress {
    fn new() -> Self {
        use std::io::IsTerminal;
        let bar = if std::io::stderr().is_terminal() {
            let pb = indicatif::ProgressBar::new(0);
            pb.set_style(
                indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} solves, eta {eta}")
                    .expect("valid template"),
            );
            pb
        } else {
            indicatif::ProgressBar::hidden()
        };
        Self { bar }
    }
}

impl Observer for Progress {
    fn resumed(&self, checkpoint: &Path, done: usize, mine: usize) {
        say!(
            "resuming {}: {} of {} cells already done",
            checkpoint.display(),
            done,
            mine
        );
    }

    fn solving(&self, cells: usize) {
        self.bar.set_length(cells as u64);
    }

    fn solved(&self) {
        self.bar.inc(1);
    }

    fn grid_done(&self) {
        self.bar.finish_and_clear();
    }
}

/// `plate-impact sweep`.
pub fn sweep(args: &SweepArgs) -> Result<i32, CliError> {
    let plan = spec::load(&args.file)?;
    for n in &plan.notes {
        say!("note: {n}");
    }
    let shard = parse_shard(args.shard.as_deref())?;
    let pool = thread_pool(args.threads)?;
    let options = Options {
        out_dir: args.out_dir.clone(),
        shard,
        resume: args.resume,
        refine: Refine::resolve(plan.refine, args.refine, plan.default_refine()),
        input: Some(args.file.clone()),
    };
    let started = Instant::now();
    let model = plan.model();
    let finished = pool.install(|| driver::execute(&plan, &model, &options, &Progress::new()))?;
    let threads = pool.current_num_threads();
    match finished {
        Finished::Map(map) => map_summary(&map, started, threads),
        Finished::Shard { file, path, stem } => {
            shard_summary(&file, &stem, &path, started, threads)
        }
    }
    Ok(0)
}

fn shard_summary(file: &ShardFile, stem: &str, path: &Path, started: Instant, threads: usize) {
    let failed = file
        .cells
        .iter()
        .filter(|c| c.cell.termination == Termination::Failed)
        .count();
    say!(
        "{stem}: {} of {} cells in {:.1} s on {} threads",
        file.cells.len(),
        file.total,
        started.elapsed().as_secs_f64(),
        threads
    );
    if failed > 0 {
        say!("numerical failures: {failed} cells (reasons in the JSON's `failure`)");
    }
    say!("wrote {}", path.display());
}

fn map_summary(map: &MapWritten, started: Instant, threads: usize) {
    let result = &map.result;
    let counts: Vec<String> = result
        .counts
        .iter()
        .map(|(t, n)| format!("{t} {n}"))
        .collect();
    say!(
        "{}: {} cells ({}) in {:.1} s on {} threads",
        result.name,
        result.cells.len(),
        counts.join(", "),
        started.elapsed().as_secs_f64(),
        threads
    );
    if let Some(d) = result.solves.dense_equivalent {
        say!(
            "refined {} boundaries with {} solves ({} in all; a dense grid at the tolerance needs {d})",
            result.boundaries.as_ref().map_or(0, |b| b.len()),
            result.solves.refine,
            result.solves.grid + result.solves.refine
        );
    }
    if let Some(n) = result.counts.get(&Termination::Failed) {
        say!("numerical failures: {n} cells (black on the map; reasons in the JSON's `failure`)");
    }
    let files: Vec<String> = map.files.iter().map(|p| p.display().to_string()).collect();
    say!("wrote {}", files.join(", "));
}

/// `plate-impact merge`.
pub fn merge(args: &MergeArgs) -> Result<i32, CliError> {
    let mut shards = Vec::new();
    for p in &args.shards {
        shards.push((p.display().to_string(), shard::read(p)?));
    }
    let merged = shard::merge(&shards)?;
    let pool = thread_pool(args.threads)?;
    ensure_writable_dir(&args.out_dir)?;
    let refine = Refine::resolve(merged.refine, args.refine, merged.plan.default_refine());
    let started = Instant::now();
    let model = merged.plan.model();
    let map = pool.install(|| {
        driver::complete_map(&merged.plan, &model, merged.cells, refine, &args.out_dir)
    })?;
    map_summary(&map, started, pool.current_num_threads());
    Ok(0)
}
