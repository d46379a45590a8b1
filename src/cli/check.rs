//! `plate-impact check` (a sweep file's expectations, exit 1 if any fails) and
//! `plate-impact plot` (a map's SVG redrawn from its JSON).

use super::args::{thread_pool, CheckArgs, PlotArgs};
use super::error::CliError;
use crate::io::{read_text, write_atomic};
use crate::sweep::check::{self as ck, CheckLine};
use crate::sweep::result::SweepResult;
use crate::sweep::spec;

/// `plate-impact check`.
pub fn check(args: &CheckArgs) -> Result<i32, CliError> {
    let plan = spec::load(&args.file)?;
    if plan.expect.is_empty() {
        return Err(CliError::Input(format!(
            "{}: field `expect`: empty or missing; nothing to check",
            args.file.display()
        )));
    }
    let pool = thread_pool(args.threads)?;
    let model = plan.model();
    let tol = plan.refine.unwrap_or_default().tolerance_m_s;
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

/// `plate-impact plot`.
pub fn plot(args: &PlotArgs) -> Result<i32, CliError> {
    let text = read_text(&args.file)?;
    let result: SweepResult = serde_json::from_str(&text).map_err(|e| {
        CliError::Input(format!("{}: not a sweep result: {e}", args.file.display()))
    })?;
    if result.cells.len() != result.alpha_deg.len() * result.v_m_s.len() || result.cells.is_empty()
    {
        return Err(CliError::Input(format!(
            "{}: field `cells`: {} cells for a {} x {} grid",
            args.file.display(),
            result.cells.len(),
            result.alpha_deg.len(),
            result.v_m_s.len()
        )));
    }
    let svg = crate::plot::map::regime_map_svg(&result)?;
    let out = args.file.with_extension("svg");
    write_atomic(&out, svg.as_bytes())?;
    say!("wrote {}", out.display());
    Ok(0)
}
