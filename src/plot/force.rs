//! \[P\] Figure 2(c): force per metre span in time, peak marked; the rigid run (or the other
//! separation model's, issue 13) dashed.

use super::style::*;
use super::{PlotError, RunPanel};
use plotters::prelude::*;

/// Figure 2(c): force per metre span in time; the rigid run dashed.
pub fn force(run: &RunPanel, rigid: Option<&RunPanel>) -> Result<String, PlotError> {
    const SIZE: (u32, u32) = (1100, 620);
    let r = run.report;
    let mut svg = String::new();
    {
        let root = canvas(&mut svg, SIZE);
        let models = rigid.is_some_and(|g| g.report.case.separation != r.case.separation);
        let label = |p: &RunPanel| match (models, p.report.case.separation.is_trailing_edge()) {
            (true, true) => format!("{}, trailing-edge separation", p.label()),
            _ => p.label(),
        };
        let title = match rigid {
            Some(g) if models => format!(
                "Force per metre span: {} (solid) and {} (dashed)",
                label(run),
                label(g)
            ),
            Some(_) => format!(
                "Force per metre span: {} (solid) and rigid plate (dashed)",
                run.label()
            ),
            None => format!("Force per metre span ({})", run.label()),
        };
        let title = format!("{}{title}", run.letter('c'));
        let area = titled(&root, &title, r)?;
        let runs: Vec<(&RunPanel, bool)> = std::iter::once((run, false))
            .chain(rigid.map(|g| (g, true)))
            .collect();
        let series: Vec<Vec<(f64, f64)>> = runs
            .iter()
            .map(|(p, _)| match &p.report.series {
                Some(s) => points(&s.t, &s.force_kn_per_m),
                None => Vec::new(),
            })
            .collect();
        let (t_lo, t_hi) = min_max(series.iter().flatten().map(|p| &p.0));
        let (f_lo, f_hi) = min_max(series.iter().flatten().map(|p| &p.1));
        let xr = (t_lo.min(0.0), t_hi.max(1e-3));
        // Headroom for the legend above the curves.
        let span = (f_hi - f_lo.min(0.0)).max(1e-9);
        let yr = (f_lo.min(0.0) - 0.05 * span, f_hi + 0.2 * span);
        let mut ch = chart(
            &area,
            xr,
            yr,
            &format!("time t (units L/U = {:.4} s)", r.scales.time_s),
            "force F (kN per metre span)",
            None,
        )?;
        for (k, ((p, dashed), pts)) in runs.iter().zip(&series).enumerate() {
            let color = PALETTE[k.min(1)];
            let width = if *dashed { 2 } else { 3 };
            line(
                &mut ch,
                pts,
                yr,
                color.stroke_width(sw(width)),
                *dashed,
                Some(format!(
                    "{}: peak {:.1} kN/m at t = {:.4}; {} at t = {:.4}",
                    label(p),
                    p.report.peak_force_kn_per_m,
                    p.report.t_peak,
                    p.report.termination.words(),
                    p.report.t_end
                )),
            )?;
            marker(
                &mut ch,
                (p.report.t_peak, p.report.peak_force_kn_per_m),
                5,
                color.filled(),
            )?;
        }
        legend(&mut ch, SeriesLabelPosition::UpperLeft)?;
        root.present().map_err(err)?;
    }
    Ok(display_size(svg, SIZE))
}
