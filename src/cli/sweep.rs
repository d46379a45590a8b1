//! `plate-impact sweep` and `plate-impact merge`: validated requests handed to the library's
//! driver ([`crate::sweep::driver`]), progress on stderr, signals turned into the driver's stop
//! flag, and the summary lines.

use super::args::{MergeArgs, SweepArgs};
use super::error::CliError;
use super::pool::thread_pool;
use super::progress::Progress;
use super::shard::parse_shard;
use super::signals::Signals;
use crate::plot::map::figures;
use crate::sweep::driver::{self, Finished, MapWritten, Options, SweepError};
use crate::sweep::plan::{Refine, SweepPlan};
use crate::sweep::shard::{self, ShardFile};
use crate::sweep::shipped;
use crate::sweep::spec;
use crate::termination::Termination;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The sweep `arg` names: the file at that path if there is one, else the shipped sweep of that
/// name. Returns the plan and the file no output may overwrite (for a shipped sweep, its source
/// `sweeps/<name>.json`, in case this is the source tree). What validation passed over (a
/// byte-order mark) is said on stdout.
pub fn load_sweep(arg: &Path) -> Result<(SweepPlan, Option<PathBuf>), CliError> {
    let (plan, input) = if std::fs::symlink_metadata(arg).is_ok() {
        (spec::load(arg)?, arg.to_path_buf())
    } else {
        let name = arg.to_string_lossy();
        let Some(s) = shipped::find(&name) else {
            return Err(CliError::Input(format!(
                "{name}: no such file, and no shipped sweep of that name (`plate-impact sweeps` lists: {})",
                shipped::SHIPPED.map(|s| s.name).join(", ")
            )));
        };
        let plan = spec::parse(s.text, &format!("{} (shipped)", s.name))?;
        (plan, PathBuf::from(s.source))
    };
    for n in &plan.notes {
        say!("note: {n}");
    }
    Ok((plan, Some(input)))
}

/// What the command line says when the driver was stopped or refused a checkpoint; `None` for
/// any other error.
fn stopped(e: &SweepError, signals: &Signals) -> Option<(String, i32)> {
    match e {
        SweepError::Interrupted {
            checkpoint,
            saved,
            total,
        } => Some((
            format!(
                "interrupted by {}: {saved} of {total} cells saved in {}; rerun with --resume",
                signals.name(),
                checkpoint.display()
            ),
            signals.exit_status(),
        )),
        SweepError::Cancelled => Some((
            format!("interrupted by {}: {e}", signals.name()),
            signals.exit_status(),
        )),
        _ => None,
    }
}

/// `plate-impact sweep`.
pub fn sweep(args: &SweepArgs) -> Result<i32, CliError> {
    args.figures.check()?;
    let (plan, input) = load_sweep(&args.file)?;
    let shard = parse_shard(args.shard.as_deref())?;
    let pool = thread_pool(args.threads)?;
    let stem = shard.map_or(plan.file.name.clone(), |s| s.stem(&plan.file.name));
    let ckpt = crate::sweep::checkpoint::checkpoint_path(&args.out_dir, &stem);
    let signals = Signals::install(format!(
        "stopped while waiting; the cells finished are saved in {}; rerun with --resume",
        ckpt.display()
    ))?;
    let options = Options {
        out_dir: args.out_dir.clone(),
        shard,
        resume: args.resume,
        fresh: args.fresh,
        refine: Refine::resolve(plan.refine, args.refine, plan.default_refine()),
        input,
        cancel: signals.cancel.clone(),
    };
    if shard.is_none() {
        let results = driver::result_paths(&args.out_dir, &plan);
        super::png::preflight(&args.figures, &results)?;
    }
    let started = Instant::now();
    let model = plan.model();
    let progress = Progress::new(&plan.file.name, args.quiet);
    let finished = pool.install(|| driver::execute(&plan, &model, &options, (figures, &progress)));
    progress.end();
    let threads = pool.current_num_threads();
    match finished {
        Ok(Finished::Map(map)) => {
            map_summary(&map, started, threads, progress.resumed_cells());
            super::png::pngs_of_written(&args.figures, &map.files)?;
        }
        Ok(Finished::Shard { file, path, stem }) => {
            shard_summary(&file, &stem, &path, started, threads)
        }
        Err(e) => {
            if let Some((text, code)) = stopped(&e, &signals) {
                tell!("{text}");
                return Ok(code);
            }
            return Err(e.into());
        }
    }
    Ok(0)
}

fn shard_summary(file: &ShardFile, stem: &str, path: &Path, started: Instant, threads: usize) {
    let failed = file
        .cells
        .iter()
        .filter(|c| c.indexed.cell.termination == Termination::Failed)
        .count();
    say!(
        "{stem}: {} of {} cells in {:.1} s on {}",
        file.cells.len(),
        file.total,
        started.elapsed().as_secs_f64(),
        counted(threads, "thread")
    );
    if failed > 0 {
        say!("numerical failures: {failed} cells (reasons in the JSON's `failure`)");
    }
    say!("wrote {}", path.display());
}

fn map_summary(map: &MapWritten, started: Instant, threads: usize, resumed: usize) {
    let result = &map.result;
    let counts: Vec<String> = result
        .counts
        .iter()
        .map(|(t, n)| format!("{t} {n}"))
        .collect();
    // A resume's time is this run's: the cells from the checkpoint took theirs before.
    let earlier = match resumed {
        0 => String::new(),
        n => format!(" ({n} of them from the checkpoint, solved earlier)"),
    };
    say!(
        "{}: {} cells ({}) in {:.1} s on {}{earlier}",
        result.name,
        result.cells.len(),
        counts.join(", "),
        started.elapsed().as_secs_f64(),
        counted(threads, "thread")
    );
    if let Some(d) = result.solves.dense_equivalent {
        say!(
            "refined {} with {} solves ({} in all; a dense grid at the tolerance needs {d})",
            counted(
                result.boundaries.as_ref().map_or(0, |b| b.len()),
                "boundary"
            ),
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
    let signals = Signals::install("stopped while waiting; nothing written".into())?;
    let refine = Refine::resolve(merged.refine, args.refine, merged.plan.default_refine());
    let started = Instant::now();
    let model = merged.plan.model();
    let progress = Progress::new(&merged.plan.file.name, args.quiet);
    let observed = (
        &signals.cancel,
        figures as driver::DrawMaps,
        &progress as &dyn driver::Observer,
    );
    let map = pool.install(|| driver::merge_map(merged, &model, refine, &args.out_dir, observed));
    progress.end();
    match map {
        Ok(map) => map_summary(&map, started, pool.current_num_threads(), 0),
        Err(e) => {
            if let Some((text, code)) = stopped(&e, &signals) {
                tell!("{text}");
                return Ok(code);
            }
            return Err(e.into());
        }
    }
    Ok(0)
}

/// "1 thread", "2 threads", "1 boundary", "150 boundaries".
fn counted(n: usize, word: &str) -> String {
    match (n, word.strip_suffix('y')) {
        (1, _) => format!("1 {word}"),
        (_, Some(stem)) => format!("{n} {stem}ies"),
        (_, None) => format!("{n} {word}s"),
    }
}
