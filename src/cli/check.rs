//! `plate-impact check` (a sweep file's expectations, exit 1 if any fails) and
//! `plate-impact plot` (a map's SVG redrawn from its JSON, once the JSON is found consistent).

use super::args::{thread_pool, CheckArgs, PlotArgs};
use super::error::CliError;
use super::progress::Progress;
use super::sweep::load_sweep;
use crate::io::{check_not_input, read_regular_file, write_atomic};
use crate::sweep::check::{self as ck, CheckLine};
use crate::sweep::result::SweepResult;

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
    let tol = plan.refine.unwrap_or_default().tolerance_m_s;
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

/// `plate-impact plot`: refuses a file that is not a regular file (a FIFO would hang), a result
/// that contradicts itself, and an SVG path that is the input itself (`plot r.svg`).
pub fn plot(args: &PlotArgs) -> Result<i32, CliError> {
    let out = args.file.with_extension("svg");
    check_not_input(&args.file, &[out.as_path()])?;
    let text = read_regular_file(&args.file)?;
    let name = args.file.display().to_string();
    let result: SweepResult = serde_json::from_str(&text)
        .map_err(|e| CliError::Input(format!("{name}: not a sweep result: {e}")))?;
    crate::sweep::verify::verify(&result, &name)?;
    let svg = crate::plot::map::regime_map_svg(&result)?;
    write_atomic(&out, svg.as_bytes())?;
    say!("wrote {}", out.display());
    Ok(0)
}
