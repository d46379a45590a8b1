//! The energy budget in time (left: plate, towing work, jet, bulk fluid and the conserved sum)
//! and the bending stress along the plate at its largest (right).

use super::style::*;
use super::{PlotError, RunPanel};
use crate::report::RunReport;
use crate::snapshots::StressProfile;
use plotters::prelude::*;

/// Energies in time (left) and the bending stress along the plate at its largest (right).
pub fn energy(run: &RunPanel) -> Result<String, PlotError> {
    const SIZE: (u32, u32) = (1500, 660);
    let r = run.report;
    let mut svg = String::new();
    {
        let root = canvas(&mut svg, SIZE);
        let damping = match run.data.energy.damped() {
            true => " + damping",
            false => "",
        };
        let area = titled(
            &root,
            &format!(
                "Energy budget and bending stress ({}): plate + towing work = jet + fluid + plate{damping}",
                run.label()
            ),
            r,
        )?;
        let (left, right) = area.split_horizontally(px(800));
        energies(&left, run)?;
        let x_desc = format!(
            "s, distance from the trailing edge (units L = {} m)",
            r.case.plate.length_m
        );
        match &run.data.stress {
            Some(st) => stress(&right, r, st, &x_desc)?,
            None => no_stress(&right, &x_desc)?,
        }
        root.present().map_err(err)?;
    }
    Ok(display_size(svg, SIZE))
}

/// The energies against time, with the conserved combination dashed.
fn energies(area: &Area<'_>, run: &RunPanel) -> Result<(), PlotError> {
    let (r, e) = (run.report, &run.data.energy);
    if e.t.is_empty() {
        return no_energies(area);
    }
    let mut curves: Vec<(&str, &Vec<f64>, RGBColor)> = vec![
        (
            "plate energy (kinetic + elastic + gravity)",
            &e.plate,
            PALETTE[0],
        ),
        ("towing work (keeps U constant)", &e.towing, PALETTE[1]),
        ("jet energy (cumulative flux)", &e.jet, PALETTE[3]),
        ("bulk fluid kinetic energy", &e.fluid, PALETTE[2]),
    ];
    let damped = e.damped();
    if damped {
        // model-bv-retreat.md R6: the structural damping's work leaves the plate.
        curves.push((
            "structural damping (cumulative work)",
            &e.dissipated,
            PALETTE[5],
        ));
    }
    let balance: Vec<f64> = (0..e.t.len())
        .map(|i| match damped {
            true => e.jet[i] + e.fluid[i] + e.plate[i] + e.dissipated[i] - e.towing[i],
            false => e.jet[i] + e.fluid[i] + e.plate[i] - e.towing[i],
        })
        .collect();
    let conserved = match damped {
        true => "jet + fluid + plate + damping - towing",
        false => "jet + fluid + plate - towing",
    };
    let (y_lo, y_hi) = min_max(curves.iter().flat_map(|c| c.1.iter()).chain(&balance));
    let (t_lo, t_hi) = min_max(e.t.iter());
    // Headroom for the five-line legend above the curves.
    let span = (y_hi - y_lo.min(0.0)).max(1e-9);
    let yr = (y_lo.min(0.0) - 0.04 * span, y_hi + 0.5 * span);
    let mut ch = chart(
        area,
        (t_lo.min(0.0), t_hi.max(1e-3)),
        yr,
        &format!("time t (units L/U = {:.4} s)", r.scales.time_s),
        "energy (kJ per metre span)",
        Some("energies against time"),
    )?;
    for (label, v, color) in curves.iter() {
        line(
            &mut ch,
            &points(&e.t, v),
            yr,
            color.stroke_width(sw(3)),
            false,
            Some(label.to_string()),
        )?;
    }
    line(
        &mut ch,
        &points(&e.t, &balance),
        yr,
        GREY.stroke_width(sw(2)),
        true,
        Some(format!(
            "{conserved} (conserved; residual {:.1e} at the end)",
            r.energy.budget.residual_rel
        )),
    )?;
    legend(&mut ch, SeriesLabelPosition::UpperLeft)
}

/// The bending stress along the plate at the time of its largest value, that point marked.
fn stress(
    area: &Area<'_>,
    r: &RunReport,
    st: &StressProfile,
    x_desc: &str,
) -> Result<(), PlotError> {
    let (s_lo, s_hi) = min_max(st.stress_mpa.iter());
    let (s_lo, s_hi) = (s_lo.min(0.0), s_hi.max(0.0));
    let span = (s_hi - s_lo).max(1e-9);
    // The legend goes on the side of the larger excursion, beyond it.
    let down = -s_lo >= s_hi;
    let yr = if down {
        (s_lo - 0.4 * span, s_hi + 0.08 * span)
    } else {
        (s_lo - 0.08 * span, s_hi + 0.4 * span)
    };
    let mut ch = chart(
        area,
        (0.0, 1.0),
        yr,
        x_desc,
        "bending stress at the wetted face (MPa, tension > 0)",
        Some(&format!(
            "bending stress along the plate at t = {:.4} ({:.2} ms), its largest",
            st.t,
            st.t * r.scales.time_s * 1e3
        )),
    )?;
    hline(&mut ch, (0.0, 1.0), 0.0, BLACK, "zero stress")?;
    line(
        &mut ch,
        &points(&st.s, &st.stress_mpa),
        yr,
        PALETTE[4].stroke_width(sw(3)),
        false,
        Some("6 D alpha zeta_ss / (h^2 L) (plate, plane strain)".into()),
    )?;
    let j =
        st.s.iter()
            .enumerate()
            .min_by(|a, b| (a.1 - st.max_s).abs().total_cmp(&(b.1 - st.max_s).abs()))
            .map_or(0, |(j, _)| j);
    marker(&mut ch, (st.s[j], st.stress_mpa[j]), 6, PALETTE[3].filled())?;
    marker_legend(
        &mut ch,
        format!(
            "max |stress| {:.0} MPa at s = {:.2}, t = {:.4}",
            st.max_mpa, st.max_s, st.t
        ),
        PALETTE[3].filled(),
    )?;
    let pos = if down {
        SeriesLabelPosition::LowerLeft
    } else {
        SeriesLabelPosition::UpperLeft
    };
    legend(&mut ch, pos)
}

/// The rigid plate does not bend: an empty frame that says so.
fn no_stress(area: &Area<'_>, x_desc: &str) -> Result<(), PlotError> {
    let mut ch = chart(
        area,
        (0.0, 1.0),
        (-1.0, 1.0),
        x_desc,
        "bending stress (MPa)",
        Some("bending stress along the plate"),
    )?;
    hline(
        &mut ch,
        (0.0, 1.0),
        0.0,
        PALETTE[4],
        "rigid plate: no bending",
    )?;
    legend(&mut ch, SeriesLabelPosition::UpperLeft)
}

/// An empty energy panel: the series is not computed for this run (the separation variant of
/// issue 13 keeps its panel wake, which the series' bulk energy does not yet read); the end
/// budget is in the JSON.
fn no_energies(area: &Area<'_>) -> Result<(), PlotError> {
    let mut ch = chart(
        area,
        (0.0, 1.0),
        (-1.0, 1.0),
        "time t",
        "energy",
        Some("energies against time"),
    )?;
    hline(
        &mut ch,
        (0.0, 1.0),
        0.0,
        PALETTE[4],
        "not computed for this run (the budget at the end is in the JSON)",
    )?;
    legend(&mut ch, SeriesLabelPosition::UpperLeft)
}
