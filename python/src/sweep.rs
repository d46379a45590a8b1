//! `plate_impact.sweep`, `plate_impact.sweep_shard` and `plate_impact.merge`: the library's
//! sweep driver (`plate_impact::sweep::driver`: the rayon map, the refinement and the assembly
//! the CLI uses) on a pool of `threads`, the GIL released, Ctrl-C setting the driver's stop
//! flag ([`crate::interrupt`]).

use crate::errors::{bad, SweepError as PySweepError};
use crate::inputs::Int;
use crate::interrupt::interruptible;
use crate::map::Sweep;
use crate::spec;
use plate_impact::plot::map::figures;
use plate_impact::sweep::cancel::Cancel;
use plate_impact::sweep::driver::{self, Finished, Options, Quiet, SweepError};
use plate_impact::sweep::plan::Refine;
use plate_impact::sweep::shard::{self, Shard};
use pyo3::exceptions::{PyKeyboardInterrupt, PyOSError};
use pyo3::prelude::*;
use std::path::PathBuf;

/// A rayon pool of `threads` (None: one per core, as the CLI without `--threads`).
fn pool(py: Python<'_>, threads: Option<Int>) -> PyResult<rayon::ThreadPool> {
    let mut b = rayon::ThreadPoolBuilder::new();
    if let Some(n) = Int::opt(threads, "threads")? {
        if !(1..=1024).contains(&n) {
            return Err(bad(py, "threads", n, "must be an integer in [1, 1024]"));
        }
        b = b.num_threads(n as usize);
    }
    b.build()
        .map_err(|e| PyOSError::new_err(format!("threads: cannot start the pool: {e}")))
}

/// The driver's error as a Python exception.
fn sweep_error(e: SweepError) -> PyErr {
    match e {
        SweepError::Io(e) => PyOSError::new_err(e.to_string()),
        SweepError::CheckpointExists { .. } => PySweepError::new_err(format!(
            "{e}: pass resume=True to finish it or fresh=True to start over"
        )),
        SweepError::Interrupted { .. } => {
            PyKeyboardInterrupt::new_err(format!("{e}; sweep again with resume=True"))
        }
        SweepError::Cancelled => PyKeyboardInterrupt::new_err(e.to_string()),
        e => PySweepError::new_err(e.to_string()),
    }
}

/// The outcome of work run by [`interruptible`]: a signal handler's exception wins (with the
/// driver's account of what was saved, if it has one), else the driver's result.
fn settle<T>(out: Result<T, SweepError>, raised: Option<PyErr>) -> PyResult<T> {
    match (raised, out) {
        (Some(_), Err(e @ SweepError::Interrupted { .. })) => Err(sweep_error(e)),
        (Some(r), _) => Err(r),
        (None, out) => out.map_err(sweep_error),
    }
}

/// The options of a sweep that writes files into `out_dir`.
fn options(
    py: Python<'_>,
    out_dir: Option<PathBuf>,
    (resume, fresh): (bool, bool),
    input: Option<PathBuf>,
    cancel: &Cancel,
) -> PyResult<Option<Options>> {
    if resume && fresh {
        return Err(bad(
            py,
            "fresh",
            "True",
            "not with resume=True (choose one)",
        ));
    }
    let Some(out_dir) = out_dir else {
        if resume || fresh {
            let which = if resume { "resume" } else { "fresh" };
            return Err(bad(
                py,
                which,
                "True",
                "needs out_dir (a sweep in memory has no checkpoint)",
            ));
        }
        return Ok(None);
    };
    Ok(Some(Options {
        out_dir,
        resume,
        fresh,
        input,
        cancel: cancel.clone(),
        ..Options::default()
    }))
}

/// Runs a sweep and returns its map, a `Sweep`.
///
/// - `spec`: a dict with the fields of a sweep file (validated as a file is), a path to a
///   sweep file, or the name of a shipped sweep (`"fig2a-rigid"`, `"ci-small"`, ...).
/// - `threads`: worker threads (None: one per core). The result is the same for any count.
/// - `refine`: bisect each change of class along the second axis (the CLI's `--refine`: the
///   file's `refine`, else 0.005 m/s along V, a twentieth of the spacing along another axis).
/// - `out_dir`: also write the CLI's files there (`<name>.json`, the SVG maps, `<name>.csv`),
///   with its checkpoint and lock; `resume` / `fresh` as the CLI's `--resume` / `--fresh`.
///   Without it nothing is written.
///
/// Bad specs raise `plate_impact.SpecError` (a ValueError naming the file, the field, the value
/// and the allowed range). Ctrl-C (KeyboardInterrupt) stops the sweep after the cells in flight;
/// with `out_dir` the finished cells stay in its checkpoint for `resume=True`. The GIL is
/// released while solving.
#[pyfunction]
#[pyo3(signature = (spec, threads = None, refine = false, *, out_dir = None, resume = false, fresh = false))]
pub fn sweep(
    py: Python<'_>,
    spec: &Bound<'_, PyAny>,
    threads: Option<Int>,
    refine: bool,
    out_dir: Option<PathBuf>,
    resume: bool,
    fresh: bool,
) -> PyResult<Sweep> {
    let (plan, input) = spec::load(py, spec)?;
    let pool = pool(py, threads)?;
    let cancel = Cancel::new();
    let options = options(py, out_dir, (resume, fresh), input, &cancel)?;
    let refinement = Refine::resolve(plan.refine, refine, plan.default_refine());
    let model = plan.model();
    let (out, raised) = interruptible(py, &cancel, || {
        pool.install(|| match &options {
            None => driver::compute(&plan, &model, refinement, &cancel, &Quiet)
                .map(|r| Sweep::new(r, Vec::new())),
            Some(o) => {
                let o = Options {
                    refine: refinement,
                    ..o.clone()
                };
                match driver::execute(&plan, &model, &o, (figures, &Quiet))? {
                    Finished::Map(m) => Ok(Sweep::new(m.result, m.files)),
                    Finished::Shard { .. } => unreachable!("no shard asked for"),
                }
            }
        })
    });
    settle(out, raised)
}

/// Computes shard `shard` ("K/N", 1 <= K <= N) of a sweep into `out_dir` as the CLI's
/// `sweep --shard K/N` does, and returns the path of the shard file
/// (`<out_dir>/<name>.shard-K-of-N.json`). `plate_impact.merge` (or the CLI's `merge`) joins
/// the N shards into the map one sweep would have made, to the last digit.
#[pyfunction]
#[pyo3(signature = (spec, shard, out_dir, *, threads = None, resume = false, fresh = false))]
pub fn sweep_shard(
    py: Python<'_>,
    spec: &Bound<'_, PyAny>,
    shard: &str,
    out_dir: PathBuf,
    threads: Option<Int>,
    resume: bool,
    fresh: bool,
) -> PyResult<PathBuf> {
    let (plan, input) = spec::load(py, spec)?;
    let shard: Shard = shard
        .parse()
        .map_err(|e| crate::errors::input_error(py, &e))?;
    let pool = pool(py, threads)?;
    let cancel = Cancel::new();
    let options = options(py, Some(out_dir), (resume, fresh), input, &cancel)?;
    let options = Options {
        shard: Some(shard),
        refine: plan.refine,
        ..options.expect("out_dir given")
    };
    let model = plan.model();
    let (out, raised) = interruptible(py, &cancel, || {
        pool.install(|| driver::execute(&plan, &model, &options, (figures, &Quiet)))
    });
    match settle(out, raised)? {
        Finished::Shard { path, .. } => Ok(path),
        Finished::Map(_) => unreachable!("a shard was asked for"),
    }
}

/// Merges the shard files of one sweep (`sweep_shard` or the CLI's `sweep --shard`) into its
/// map, a `Sweep`, equal to the one a single sweep makes. `refine` as for `sweep` (the shards'
/// refinement, else the default); with `out_dir` the CLI's files are written there too.
#[pyfunction]
#[pyo3(signature = (shards, *, out_dir = None, refine = false, threads = None))]
pub fn merge(
    py: Python<'_>,
    shards: Vec<PathBuf>,
    out_dir: Option<PathBuf>,
    refine: bool,
    threads: Option<Int>,
) -> PyResult<Sweep> {
    let mut files = Vec::new();
    for p in &shards {
        let f = shard::read(p).map_err(|e| PySweepError::new_err(e.to_string()))?;
        files.push((p.display().to_string(), f));
    }
    let merged = shard::merge(&files).map_err(|e| PySweepError::new_err(e.to_string()))?;
    let pool = pool(py, threads)?;
    let refinement = Refine::resolve(merged.refine, refine, merged.plan.default_refine());
    let model = merged.plan.model();
    let cancel = Cancel::new();
    let (out, raised) = interruptible(py, &cancel, || {
        pool.install(|| match &out_dir {
            None => {
                let observed = (&cancel, &Quiet as &dyn driver::Observer);
                driver::assemble(&merged.plan, &model, merged.cells, refinement, observed)
                    .map(|r| Sweep::new(r, Vec::new()))
            }
            Some(d) => driver::merge_map(merged, &model, refinement, d, (&cancel, figures, &Quiet))
                .map(|m| Sweep::new(m.result, m.files)),
        })
    });
    settle(out, raised)
}
