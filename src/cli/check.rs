//! `plate-impact check` (a sweep file's expectations, exit 1 if any fails) and
//! `plate-impact plot` (a map's SVGs redrawn from its JSON).

use super::args::{thread_pool, CheckArgs, PlotArgs};
use super::design::parse_values;
use super::error::CliError;
use crate::io::{read_text, write_all_atomic};
use crate::sweep::check::{self as ck, CheckLine};
use crate::sweep::fields::{Field, MapSpec, CLASS_MAP};
use crate::sweep::result::SweepResult;
use crate::sweep::spec;
use std::path::{Path, PathBuf};

/// `plate-impact check`.
pub fn check(args: &CheckArgs) -> Result<i32, CliError> {
    let plan = spec::load(&args.file)?;
    for n in &plan.notes {
        say!("note: {n}");
    }
    if plan.expect.is_empty() {
        return Err(CliError::Input(format!(
            "{}: field `expect`: empty or missing; nothing to check",
            args.file.display()
        )));
    }
    let pool = thread_pool(args.threads)?;
    let model = plan.model();
    let tol = plan.refine.unwrap_or(plan.default_refine()).tolerance;
    let lines: Vec<CheckLine> = pool.install(|| {
        plan.expect
            .iter()
            .map(|e| ck::evaluate(&plan, &model, e, tol))
            .collect()
    });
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

/// `plate-impact plot`: every map of the result, or the one `--field` names.
pub fn plot(args: &PlotArgs) -> Result<i32, CliError> {
    let text = read_text(&args.file)?;
    let result: SweepResult = serde_json::from_str(&text).map_err(|e| {
        let hint = match e.to_string().contains("missing field") {
            true => " (a result of an earlier version lacks the fields of the design maps: run its sweep again)",
            false => "",
        };
        CliError::Input(format!("{}: not a sweep result: {e}{hint}", args.file.display()))
    })?;
    result
        .consistent()
        .map_err(|e| CliError::Input(format!("{}: {e}", args.file.display())))?;
    let stem = args.file.with_extension("");
    let beside = |m: Option<&MapSpec>| -> PathBuf {
        match m {
            None => args.file.with_extension("svg"),
            Some(m) => PathBuf::from(format!("{}.{}.svg", stem.display(), m.field.name())),
        }
    };
    let mut out: Vec<(PathBuf, String)> = Vec::new();
    let explicit = args.field.is_some() || args.log || args.contour.is_some();
    if explicit {
        let m = asked_map(args, &result)?;
        let svg = match &m {
            None => crate::plot::map::regime_map_svg(&result)?,
            Some(m) => crate::plot::field_map::field_map_svg(&result, m)?,
        };
        out.push((beside(m.as_ref()), svg));
    } else {
        let svgs = crate::plot::map::all_maps(&result)?;
        let specs = std::iter::once(None).chain(result.maps.iter().map(Some));
        out.extend(specs.map(beside).zip(svgs));
    }
    let pairs: Vec<(&Path, &[u8])> = out
        .iter()
        .map(|(p, s)| (p.as_path(), s.as_bytes()))
        .collect();
    write_all_atomic(&pairs)?;
    for (p, _) in &out {
        say!("wrote {}", p.display());
    }
    Ok(0)
}
