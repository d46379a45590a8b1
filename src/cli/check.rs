//! `plate-impact check` (a sweep file's expectations, exit 1 if any fails) and
//! `plate-impact plot` (a map's SVGs redrawn from its JSON, once the JSON is found consistent).

use super::args::{CheckArgs, PlotArgs};
use super::design::parse_values;
use super::error::CliError;
use super::pool::thread_pool;
use super::progress::Progress;
use super::sweep::load_sweep;
use crate::io::{check_not_input, read_regular_file, write_all_atomic};
use crate::sweep::check::{self as ck, CheckLine};
use crate::sweep::fields::{Field, MapSpec, CLASS_MAP};
use crate::sweep::result::SweepResult;
use std::path::{Path, PathBuf};

/// `plate-impact check`.
pub fn check(args: &CheckArgs) -> Result<i32, CliError> {
    let (plan, _) = load_sweep(&args.file)?;
    if plan.expect.is_empty() {
        return Err(CliError::Input(format!(
            "{}: field `expect`: empty or missing; nothing to check",
            args.file.display()
        )));
    }
    let pool = thread_pool(args.threads)?;
    let model = plan.model();
    let tol = plan.refine.unwrap_or(plan.default_refine()).tolerance;
    let progress = Progress::new(&plan.file.name, args.quiet);
    progress.start("check", "expectations", plan.expect.len());
    let lines: Vec<CheckLine> = pool.install(|| {
        plan.expect
            .iter()
            .map(|e| {
                let line = ck::evaluate(&plan, &model, e, tol);
                progress.tick();
                line
            })
            .collect()
    });
    progress.end();
    let failed = lines.iter().filter(|l| !l.ok).count();
    for l in &lines {
        say!("{}", l.text);
    }
    say!(
        "{}: {} passed, {} failed",
        plan.file.name,
        lines.len() - failed,
        failed
    );
    Ok(if failed > 0 { 1 } else { 0 })
}

/// The map `--field` asks for, with `--log` and `--contour`: `None` for the class map.
fn asked_map(args: &PlotArgs, r: &SweepResult) -> Result<Option<MapSpec>, CliError> {
    let name = args.field.as_deref().unwrap_or(CLASS_MAP);
    let contours = match &args.contour {
        Some(text) => parse_values(text, "--contour")?,
        None => Vec::new(),
    };
    if name == CLASS_MAP {
        if args.log || !contours.is_empty() {
            return Err(CliError::Input(
                "--log and --contour: the class map (--field termination, the default) takes neither".into(),
            ));
        }
        return Ok(None);
    }
    let field = Field::from_name(name).ok_or_else(|| {
        CliError::Input(format!(
            "--field = {name}: must be one of {}",
            Field::map_names()
        ))
    })?;
    let has_yield = r.criteria.yield_stress_pa.is_some();
    field
        .unavailable(has_yield, r.plate.is_none(), r.modes, args.log)
        .map_err(|why| CliError::Input(format!("--field = {name}: {why}")))?;
    if let Some(c) = contours.iter().find(|c| args.log && **c <= 0.0) {
        return Err(CliError::Input(format!(
            "--contour = {c}: must be > 0 on a log scale"
        )));
    }
    Ok(Some(MapSpec {
        field,
        log: args.log,
        contours,
    }))
}

/// Reads the sweep result at `path`: a regular file (a FIFO would hang), a map document of
/// this build's layout (an earlier one is named by its `format_version` before its fields are
/// read), and the map its own spec defines ([`crate::sweep::verify`]).
pub(super) fn read_result(path: &Path) -> Result<SweepResult, CliError> {
    let text = read_regular_file(path)?;
    let name = path.display().to_string();
    let not_result =
        |e: serde_json::Error| CliError::Input(format!("{name}: not a sweep result: {e}"));
    let value: serde_json::Value = serde_json::from_str(&text).map_err(not_result)?;
    if let Some(kind) = not_a_result(&value) {
        return Err(CliError::Input(format!("{name}: {kind}")));
    }
    if let Some(found) = crate::provenance::other_layout(&value) {
        return Err(CliError::Input(format!(
            "{name}: field `format_version`: written by {found}; this build reads format_version {} (run its sweep again to redraw it)",
            crate::provenance::FORMAT_VERSION
        )));
    }
    let result = SweepResult::from_json(&text).map_err(not_result)?;
    crate::sweep::verify::verify(&result, &name)?;
    Ok(result)
}

/// What a document given to `plot` is when it is no map: a shard (once "unknown field `i`") or
/// a sweep file (once "written by an earlier version of plate-impact").
fn not_a_result(v: &serde_json::Value) -> Option<&'static str> {
    let has = |k: &str| v.get(k).is_some();
    if has("shard") && has("cells") {
        Some("a shard file, not a sweep result: merge the shards first (plate-impact merge DIR/<name>.shard-*-of-N.json), then plot DIR/<name>.json")
    } else if !has("cells") && !has("format_version") && has("plate") && has("modes") {
        Some("a sweep file, not a sweep result: run it (plate-impact sweep FILE), then plot DIR/<name>.json")
    } else {
        None
    }
}

/// `plate-impact plot`: every map of the result, or the one `--field` names, written
/// all-or-none beside it. Refuses a file that is not a regular file, a result that contradicts
/// itself, and an SVG path that is the input itself (`plot r.svg`).
pub fn plot(args: &PlotArgs) -> Result<i32, CliError> {
    args.figures.check()?;
    let result = read_result(&args.file)?;
    let stem = args.file.with_extension("");
    let beside = |m: Option<&MapSpec>| -> PathBuf {
        match m {
            None => args.file.with_extension("svg"),
            Some(m) => PathBuf::from(format!("{}.{}.svg", stem.display(), m.field.name())),
        }
    };
    let explicit = args.field.is_some() || args.log || args.contour.is_some();
    let asked = match explicit {
        true => vec![asked_map(args, &result)?],
        false => std::iter::once(None)
            .chain(result.maps.iter().cloned().map(Some))
            .collect(),
    };
    let paths: Vec<PathBuf> = asked.iter().map(|m| beside(m.as_ref())).collect();
    let pngs = args.figures.png_paths(&paths);
    let refs: Vec<&Path> = paths.iter().chain(&pngs).map(|p| p.as_path()).collect();
    check_not_input(&args.file, &refs).map_err(|e| {
        CliError::Input(format!(
            "{e}; plot reads a map's JSON (DIR/<name>.json) and writes its SVGs beside it"
        ))
    })?;
    for p in &refs {
        crate::io::ensure_regular_output(p)?;
    }
    let options = crate::plot::map::MapOptions {
        labels: args.labels,
    };
    let mut files = Vec::new();
    for (path, m) in paths.iter().zip(&asked) {
        let svg = match m {
            None => crate::plot::map::regime_map_with(&result, options)?,
            Some(m) => crate::plot::field_map::field_map_svg(&result, m)?,
        };
        files.push((path.clone(), svg.into_bytes()));
    }
    args.figures.add_pngs(&mut files)?;
    write_all_atomic(&super::png::as_refs(&files))?;
    for (p, _) in &files {
        say!("wrote {}", p.display());
    }
    Ok(0)
}
