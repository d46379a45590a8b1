//! \[P\] Figure 2(b): the plate in the fluid frame at chosen times, contact points marked; with
//! the separation variant (issue 13) the rear point and the wetted patch d..c too.

use super::style::*;
use super::{PlotError, RunPanel};
use crate::report::RunReport;
use crate::snapshots::PlateShape;
use plotters::prelude::*;

/// Figure 2(b): the plate in the fluid frame at the chosen times, contact points marked.
pub fn motion(run: &RunPanel) -> Result<String, PlotError> {
    const SIZE: (u32, u32) = (1100, 620);
    let r = run.report;
    let shapes = &run.data.shapes;
    let mut svg = String::new();
    {
        let root = canvas(&mut svg, SIZE);
        let times: Vec<String> = shapes.iter().map(|s| format!("{:.2}", s.t)).collect();
        let area = titled(
            &root,
            &format!(
                "{}Plate position and contact point x = t + c at t = {} ({})",
                run.letter('b'),
                times.join(", "),
                run.label()
            ),
            r,
        )?;
        let (x_lo, x_hi) = min_max(shapes.iter().flat_map(|s| s.x.iter()));
        let (z_lo, z_hi) = min_max(shapes.iter().flat_map(|s| s.zeta.iter()));
        // The axis ends at the data (3 % beyond); the legend stands beside the plot.
        let (x_lo, x_hi) = (x_lo.min(0.0), x_hi.max(1.0));
        let xr = (x_lo - 0.03 * (x_hi - x_lo), x_hi + 0.03 * (x_hi - x_lo));
        let (area, side) = area.split_horizontally(px(SIZE.0 as i32 - 330));
        let mut key = key_chart(&side)?;
        let yr = padded(z_lo.min(0.0), z_hi.max(0.1), 0.06);
        let l = r.case.plate.length_m;
        let al = r.case.alpha_deg.to_radians() * l;
        let mut ch = chart(
            &area,
            xr,
            yr,
            &format!("x = t + s, position in the fluid frame (units L = {l} m)"),
            &format!("plate height zeta (units alpha L = {al:.3} m)"),
            None,
        )?;
        let level = GREY.stroke_width(sw(1));
        line(&mut ch, &[(xr.0, 0.0), (xr.1, 0.0)], yr, level, true, None)?;
        key_line(
            &mut key,
            level,
            true,
            "undisturbed water level, zeta = 0".into(),
        )?;
        for (i, s) in shapes.iter().enumerate() {
            let color = PALETTE[i % PALETTE.len()];
            line(
                &mut ch,
                &points(&s.x, &s.zeta),
                yr,
                color.stroke_width(sw(3)),
                false,
                None,
            )?;
            let label = format!("t = {:.2}, c = {:.3}", s.t, s.c);
            key_line(&mut key, color.stroke_width(sw(3)), false, label)?;
            marker(&mut ch, (s.contact_x, s.contact_zeta), 6, color.filled())?;
            if let Some(d) = rear_point(r, s.t) {
                wetted_patch(&mut ch, s, d, yr, color)?;
            }
        }
        marker_legend(
            &mut key,
            "contact point x = t + c (spray root)".into(),
            BLACK.filled(),
        )?;
        if r.separation.is_some() {
            marker_legend(
                &mut key,
                "rear point x = t + d (separation); wetted patch d..c thick".into(),
                BLACK.stroke_width(sw(2)),
            )?;
        }
        legend(&mut key, SeriesLabelPosition::UpperLeft)?;
        root.present().map_err(err)?;
    }
    Ok(display_size(svg, SIZE))
}

/// The separation point d at time t, interpolated linearly in the recorded series (runs of the
/// Brillouin-Villat variant only, issue 13).
fn rear_point(r: &RunReport, t: f64) -> Option<f64> {
    let s = r.series.as_ref()?;
    let d = s.d.as_ref()?;
    let i =
        s.t.partition_point(|&x| x < t)
            .min(s.t.len().checked_sub(1)?);
    if i == 0 || s.t[i] <= t {
        return d.get(i).copied();
    }
    let w = (t - s.t[i - 1]) / (s.t[i] - s.t[i - 1]);
    Some(d[i - 1] + w * (d[i] - d[i - 1]))
}

/// The wetted patch d < s < c of the shape, thick, and its rear point x = t + d, hollow.
fn wetted_patch<'a, 'b: 'a>(
    ch: &mut Chart<'a, 'b>,
    s: &PlateShape,
    d: f64,
    yr: (f64, f64),
    color: RGBColor,
) -> Result<(), PlotError> {
    let patch: Vec<(f64, f64)> =
        s.x.iter()
            .zip(&s.zeta)
            .filter(|(x, _)| (d..=s.c).contains(&(**x - s.t)))
            .map(|(x, z)| (*x, *z))
            .collect();
    line(ch, &patch, yr, color.stroke_width(sw(7)), false, None)?;
    let k = s.x.partition_point(|x| x - s.t < d).min(s.x.len() - 1);
    marker(ch, (s.t + d, s.zeta[k]), 6, color.stroke_width(sw(2)))
}
