//! `merge`: the map of merged shards written as a single sweep would.

use super::*;

/// Writes the map of merged shards into `out_dir` as a single sweep would, holding
/// `DIR/<name>.lock` meanwhile: a merge never writes over the result of a sweep that is
/// running there, nor a sweep over a merge.
pub fn merge_map(
    merged: Merged,
    model: &Model,
    refinement: Option<Refine>,
    out_dir: &Path,
    (cancel, draw, observer): (&Cancel, DrawMaps, &dyn Observer),
) -> Result<MapWritten, SweepError> {
    let name = merged.plan.file.name.clone();
    io::ensure_writable_dir(out_dir)?;
    io::check_name_length(&lock_path(out_dir, &name))?;
    io::refuse_special(&lock_path(out_dir, &name))?;
    for path in result_paths(out_dir, &merged.plan) {
        io::ensure_regular_output(&path)?;
    }
    let lock = lock(out_dir, &name, observer)?;
    let ctx = Context {
        cancel,
        lock: lock.probe(),
        draw,
        observer,
    };
    complete_map(&merged.plan, model, merged.cells, refinement, out_dir, &ctx)
}
