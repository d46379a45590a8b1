//! \[P\] Figure 2(d): gauge pressure along the plate at the snapshot times, lowest point of each
//! curve marked; the rigid run thin dashed. With the Brillouin-Villat variant (issue 13) each
//! curve covers its wetted patch d < s < c only (the dry part s < d carries no pressure and is
//! not drawn) and its rear point s = d is marked, hollow, on p = 0.

use super::style::*;
use super::{PlotError, RunPanel};
use crate::snapshots::PressureSnapshot;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Figure 2(d): pressure along the plate at the snapshot times; the rigid run thin dashed.
pub fn pressure(run: &RunPanel, rigid: Option<&RunPanel>) -> Result<String, PlotError> {
    const SIZE: (u32, u32) = (1100, 680);
    let r = run.report;
    let none = Vec::new();
    let el = r.snapshots.as_ref().unwrap_or(&none);
    let rg = rigid
        .and_then(|g| g.report.snapshots.as_ref())
        .unwrap_or(&none);
    let mut svg = String::new();
    {
        let root = canvas(&mut svg, SIZE);
        let area = titled(&root, &title(run, rigid, el), r)?;
        let (x_hi, yr) = frame(el, rg);
        let l = r.case.plate.length_m;
        let patch = el.iter().chain(rg.iter()).any(|s| s.d.is_some());
        let wetted = if patch {
            "wetted patch d < s < c (dry s < d)"
        } else {
            "wetted part 0 < s < c"
        };
        let mut ch = chart(
            &area,
            (0.0, x_hi),
            yr,
            &format!("s, distance from the trailing edge (units L = {l} m); {wetted}"),
            "gauge pressure p (kPa)",
            None,
        )?;
        hline(&mut ch, (0.0, x_hi), 0.0, BLACK, "p = 0 (atmospheric)")?;
        vapour_line(&mut ch, r, el.iter().chain(rg.iter()), x_hi)?;
        let groups = [
            (el, false, run.label()),
            (rg, true, rigid.map(|g| g.label()).unwrap_or_default()),
        ];
        for (snaps, dashed, who) in groups.iter() {
            for (i, s) in snaps.iter().enumerate() {
                // Colour by time, shared between elastic and rigid at the same time.
                let k = el
                    .iter()
                    .position(|e| (e.t - s.t).abs() < 1e-9)
                    .unwrap_or(el.len() + i);
                curve(&mut ch, s, PALETTE[k % PALETTE.len()], *dashed, who, yr)?;
            }
        }
        marker_legend(
            &mut ch,
            "lowest pressure of each curve (open: rigid)".into(),
            BLACK.filled(),
        )?;
        if patch {
            marker_legend(
                &mut ch,
                "rear point s = d (separated: p ~ (s - d)^(3/2); d = 0: at the trailing edge)"
                    .into(),
                BLACK.stroke_width(sw(2)),
            )?;
        }
        legend(&mut ch, SeriesLabelPosition::UpperLeft)?;
        let note = "p ~ (c - s)^(-1/2) at the spray root s = c: the peaks leave the frame";
        ch.draw_series(std::iter::once(Text::new(
            note,
            (0.99 * x_hi, yr.0 + 0.03 * (yr.1 - yr.0)),
            (FONT, px(14))
                .into_font()
                .color(&GREY)
                .pos(Pos::new(HPos::Right, VPos::Bottom)),
        )))
        .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(display_size(svg, SIZE))
}

/// The vapour pressure as a gauge pressure, drawn when a snapshot falls below it: below the
/// line the water would cavitate and the model's suction is not physical.
fn vapour_line<'a, 'b: 'a, 's>(
    ch: &mut Chart<'a, 'b>,
    r: &crate::report::RunReport,
    mut snaps: impl Iterator<Item = &'s PressureSnapshot>,
    x_hi: f64,
) -> Result<(), PlotError> {
    let c = &r.criteria;
    let pv = c.vapour_pressure_kpa - c.ambient_pressure_kpa;
    if !snaps.any(|s| s.p_kpa.iter().any(|p| *p < pv)) {
        return Ok(());
    }
    let label = format!(
        "vapour pressure, p = {pv:.0} kPa (p_amb {} kPa): cavitation below",
        c.ambient_pressure_kpa
    );
    hline(ch, (0.0, x_hi), pv, RGBColor(120, 0, 60), &label)
}

fn title(run: &RunPanel, rigid: Option<&RunPanel>, el: &[PressureSnapshot]) -> String {
    let times: Vec<String> = el.iter().map(|s| format!("{:.3}", s.t)).collect();
    let text = match rigid {
        Some(_) => format!(
            "Pressure along the plate at t = {}: elastic (thick), rigid (thin dashed)",
            times.join(", ")
        ),
        None => format!(
            "Pressure along the plate at t = {} ({})",
            times.join(", "),
            run.label()
        ),
    };
    format!("{}{text}", run.letter('d'))
}

/// The frame: the right end of s and the pressure range.
///
/// The square-root peak at the spray root is unbounded: the frame is set by the curves up to
/// 10 % of the wetted length from the root (so that the sub-atmospheric parts are legible), and
/// the peaks leave through the top.
fn frame(el: &[PressureSnapshot], rg: &[PressureSnapshot]) -> (f64, (f64, f64)) {
    let all = || el.iter().chain(rg.iter());
    let lo = all()
        .flat_map(|s| s.p_kpa.iter())
        .fold(0.0f64, |a, p| a.min(*p));
    let hi = all()
        .flat_map(|s| {
            s.s.iter()
                .zip(&s.p_kpa)
                .filter(move |(x, _)| match s.d {
                    // 10 % of the patch's width from the root.
                    Some(d) => **x <= s.c - 0.1 * (s.c - d),
                    None => **x <= 0.9 * s.c,
                })
                .map(|(_, p)| *p)
        })
        .fold(0.0f64, f64::max);
    let span = (hi - lo).max(1.0);
    let yr = (lo - 0.12 * span, hi + 0.5 * span);
    // The whole plate, unless every wetted part is short (early times, exit).
    let c_max = all().map(|s| s.c).fold(0.0f64, f64::max);
    let x_hi = if c_max < 0.5 {
        (1.1 * c_max).max(0.05)
    } else {
        1.0
    };
    (x_hi, yr)
}

/// One snapshot's curve with its legend entry and its lowest point marked (filled; open and
/// smaller for the dashed rigid curve).
fn curve<'a, 'b: 'a>(
    ch: &mut Chart<'a, 'b>,
    s: &PressureSnapshot,
    color: RGBColor,
    dashed: bool,
    who: &str,
    yr: (f64, f64),
) -> Result<(), PlotError> {
    let style = color.stroke_width(sw(if dashed { 2 } else { 4 }));
    let (j_min, p_min) =
        s.p_kpa.iter().enumerate().fold(
            (0, f64::INFINITY),
            |b, (j, p)| if *p < b.1 { (j, *p) } else { b },
        );
    let s_min = s.s.get(j_min).copied().unwrap_or(0.0);
    line(
        ch,
        &points(&s.s, &s.p_kpa),
        yr,
        style,
        dashed,
        Some(format!(
            "{who}, t = {:.3}, c = {:.3}: min {:.0} kPa at s = {:.2}",
            s.t, s.c, p_min, s_min
        )),
    )?;
    let (radius, mark) = if dashed {
        (4, color.stroke_width(sw(2)))
    } else {
        (6, color.filled())
    };
    marker(ch, (s_min, p_min), radius, mark)?;
    match s.d {
        Some(d) => marker(ch, (d, 0.0), radius + 3, color.stroke_width(sw(2))),
        None => Ok(()),
    }
}
