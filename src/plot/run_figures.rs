//! SVG figures of one impact, after [P] Figure 2(b)-(d): plate motion, force, pressure, and the
//! energy budget with the bending stress (`run --plot DIR`).
//!
//! Input is finished results only: the [`RunReport`] (force series and pressure snapshots, as in
//! the JSON) and the [`FigureData`] of the same run (plate shapes, energies, stress). Each figure
//! is rendered to a string ([`render`]) and written whole by [`write_all`].

use crate::output::write_atomic;
use crate::report::RunReport;
use crate::snapshots::FigureData;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::{Path, PathBuf};

/// One run to draw: its report and its figure data.
#[derive(Debug, Clone, Copy)]
pub struct RunPanel<'a> {
    pub report: &'a RunReport,
    pub data: &'a FigureData,
}

impl RunPanel<'_> {
    /// "elastic, 7 modes" or "rigid, 2 modes".
    pub fn label(&self) -> String {
        let m = self.report.case.modes;
        if m == 2 {
            "rigid, 2 modes".into()
        } else {
            format!("elastic, {m} modes")
        }
    }
}

/// The file names written, in order.
pub const FILES: [&str; 4] = ["motion.svg", "force.svg", "pressure.svg", "energy.svg"];

type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;
type Area<'b> = DrawingArea<SVGBackend<'b>, Shift>;

const FONT: &str = "sans-serif";
/// Supersampling: everything is drawn K times larger and the SVG is displayed at 1/K (its
/// viewBox keeps the drawing size), because plotters rounds coordinates to whole pixels and
/// straight lines would show steps at display size.
const K: i32 = 2;

/// A display size in pixels, in drawing units.
fn px(n: i32) -> i32 {
    n * K
}

/// Stroke width for a display width in pixels.
fn sw(n: i32) -> u32 {
    (n * K) as u32
}

/// A new SVG drawing of display size (w, h) into `buf`.
fn canvas(buf: &mut String, (w, h): (u32, u32)) -> Area<'_> {
    SVGBackend::with_string(buf, (w * K as u32, h * K as u32)).into_drawing_area()
}

/// Sets the displayed width and height of a finished drawing back to the display size.
fn display_size(svg: String, (w, h): (u32, u32)) -> String {
    let (dw, dh) = (w * K as u32, h * K as u32);
    svg.replacen(
        &format!("<svg width=\"{dw}\" height=\"{dh}\""),
        &format!("<svg width=\"{w}\" height=\"{h}\""),
        1,
    )
}

/// Tick labels with as many decimals as the tick spacing of a range of `span` needs.
fn ticks(span: f64) -> impl Fn(&f64) -> String {
    let step = (span / 8.0).abs().max(1e-12);
    let d = (-step.log10().floor()).clamp(0.0, 6.0) as usize;
    move |v: &f64| {
        let v = if v.abs() < 1e-9 * span.abs() { 0.0 } else { *v };
        format!("{v:.d$}")
    }
}

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];
const GREY: RGBColor = RGBColor(110, 110, 110);

fn err<E: std::fmt::Display>(e: E) -> String {
    format!("plotting: {e}")
}

/// The case in one line, for the second title line of every figure.
fn case_line(r: &RunReport) -> String {
    let c = &r.case;
    format!(
        "plate L = {} m, h = {} m, rho_S = {} kg/m3, D = {} kN m; U = {} m/s, alpha = {} deg, V = {} m/s",
        c.plate.length_m,
        c.plate.thickness_m,
        c.plate.density_kg_m3,
        c.plate.rigidity_n_m / 1e3,
        c.u_m_s,
        c.alpha_deg,
        c.v_m_s
    )
}

/// White background, a bold title and the case line; returns the area below them.
fn titled<'b>(root: &Area<'b>, title: &str, r: &RunReport) -> Result<Area<'b>, String> {
    root.fill(&WHITE).map_err(err)?;
    let a = root
        .margin(px(8), px(4), px(8), px(12))
        .titled(title, (FONT, px(22)).into_font().style(FontStyle::Bold))
        .map_err(err)?;
    let below = a
        .titled(&case_line(r), (FONT, px(15)).into_font().color(&GREY))
        .map_err(err)?;
    Ok(below.margin(px(6), 0, 0, 0))
}

/// A chart with axis titles, ticks and a light grid.
fn chart<'a, 'b>(
    area: &'a Area<'b>,
    x: (f64, f64),
    y: (f64, f64),
    x_desc: &str,
    y_desc: &str,
    caption: Option<&str>,
) -> Result<Chart<'a, 'b>, String> {
    let mut b = ChartBuilder::on(area);
    b.margin(px(18))
        .x_label_area_size(px(52))
        .y_label_area_size(px(72));
    if let Some(c) = caption {
        b.caption(c, (FONT, px(17)));
    }
    let mut ch = b.build_cartesian_2d(x.0..x.1, y.0..y.1).map_err(err)?;
    let (fx, fy) = (ticks(x.1 - x.0), ticks(y.1 - y.0));
    ch.configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .axis_desc_style((FONT, px(17)))
        .label_style((FONT, px(14)))
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .axis_style(BLACK.stroke_width(sw(1)))
        .light_line_style(RGBColor(238, 238, 238).stroke_width(sw(1)))
        .bold_line_style(RGBColor(215, 215, 215).stroke_width(sw(1)))
        .set_all_tick_mark_size(px(5))
        .x_labels(10)
        .y_labels(8)
        .draw()
        .map_err(err)?;
    Ok(ch)
}

fn legend<'a, 'b: 'a>(ch: &mut Chart<'a, 'b>, pos: SeriesLabelPosition) -> Result<(), String> {
    ch.configure_series_labels()
        .position(pos)
        .margin(px(12))
        .legend_area_size(px(36))
        .background_style(WHITE.mix(0.9))
        .border_style(RGBColor(160, 160, 160).stroke_width(sw(1)))
        .label_font((FONT, px(15)))
        .draw()
        .map_err(err)
}

/// Range [lo, hi] of the values with a relative margin; a degenerate range is widened.
fn padded(lo: f64, hi: f64, frac: f64) -> (f64, f64) {
    let (lo, hi) = if lo.is_finite() && hi.is_finite() {
        (lo, hi)
    } else {
        (0.0, 1.0)
    };
    let span = (hi - lo).max(1e-9 * hi.abs().max(1.0));
    (lo - frac * span, hi + frac * span)
}

fn min_max<'a>(v: impl IntoIterator<Item = &'a f64>) -> (f64, f64) {
    v.into_iter()
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(*x), b.max(*x))
        })
}

/// Splits a polyline into the pieces inside lo <= y <= hi, ending each piece on the boundary
/// (plotters does not clip lines to the plotting area).
fn clip_y(points: &[(f64, f64)], lo: f64, hi: f64) -> Vec<Vec<(f64, f64)>> {
    let inside = |y: f64| (lo..=hi).contains(&y);
    let cross = |p: (f64, f64), q: (f64, f64)| {
        let yb = if p.1 > hi || q.1 > hi { hi } else { lo };
        let w = (yb - p.1) / (q.1 - p.1);
        (p.0 + w * (q.0 - p.0), yb)
    };
    let mut out = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    for (i, &p) in points.iter().enumerate() {
        if inside(p.1) {
            if cur.is_empty() && i > 0 && !inside(points[i - 1].1) {
                cur.push(cross(points[i - 1], p));
            }
            cur.push(p);
        } else if !cur.is_empty() {
            cur.push(cross(points[i - 1], p));
            out.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// A line drawn solid or dashed, clipped to the chart's y range, with a legend entry.
fn line<'a, 'b: 'a>(
    ch: &mut Chart<'a, 'b>,
    points: &[(f64, f64)],
    y: (f64, f64),
    style: ShapeStyle,
    dashed: bool,
    label: Option<String>,
) -> Result<(), String> {
    let pieces = clip_y(points, y.0, y.1);
    for (k, piece) in pieces.iter().enumerate() {
        let anno = if dashed {
            ch.draw_series(DashedLineSeries::new(
                piece.iter().copied(),
                px(8),
                px(5),
                style,
            ))
            .map_err(err)?
        } else {
            ch.draw_series(LineSeries::new(piece.iter().copied(), style))
                .map_err(err)?
        };
        if k == 0 {
            if let Some(l) = &label {
                anno.label(l.clone());
                if dashed {
                    anno.legend(move |(x, y)| {
                        DashedPathElement::new(vec![(x, y), (x + px(28), y)], px(8), px(5), style)
                    });
                } else {
                    anno.legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + px(28), y)], style)
                    });
                }
            }
        }
    }
    Ok(())
}

/// A horizontal reference line across the chart at height `y0`.
fn hline<'a, 'b: 'a>(
    ch: &mut Chart<'a, 'b>,
    x: (f64, f64),
    y0: f64,
    color: RGBColor,
    label: &str,
) -> Result<(), String> {
    let style = color.stroke_width(sw(1));
    ch.draw_series(DashedLineSeries::new(
        vec![(x.0, y0), (x.1, y0)],
        px(4),
        px(4),
        style,
    ))
    .map_err(err)?
    .label(label)
    .legend(move |(a, b)| {
        DashedPathElement::new(vec![(a, b), (a + px(28), b)], px(4), px(4), style)
    });
    Ok(())
}

/// A marker (filled circle of display radius `r`) at one point.
fn marker<'a, 'b: 'a>(
    ch: &mut Chart<'a, 'b>,
    at: (f64, f64),
    r: i32,
    style: ShapeStyle,
) -> Result<(), String> {
    ch.draw_series(std::iter::once(Circle::new(at, px(r), style)))
        .map_err(err)?;
    Ok(())
}

/// A legend entry with a marker only (for points drawn separately).
fn marker_legend<'a, 'b: 'a>(
    ch: &mut Chart<'a, 'b>,
    label: String,
    style: ShapeStyle,
) -> Result<(), String> {
    ch.draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
        .map_err(err)?
        .label(label)
        .legend(move |(x, y)| Circle::new((x + px(14), y), px(6), style));
    Ok(())
}

/// Figure 2(b): the plate in the fluid frame at the chosen times, contact points marked.
pub fn motion(run: &RunPanel) -> Result<String, String> {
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
                "(b) Plate position and contact point x = t + c at t = {} ({})",
                times.join(", "),
                run.label()
            ),
            r,
        )?;
        let (x_lo, x_hi) = min_max(shapes.iter().flat_map(|s| s.x.iter()));
        let (z_lo, z_hi) = min_max(shapes.iter().flat_map(|s| s.zeta.iter()));
        // Room on the right for the legend: the plate sinks as it moves right, so the upper
        // right corner beyond the last trailing edge + L stays empty.
        let (x_lo, x_hi) = (x_lo.min(0.0), x_hi.max(1.0));
        let xr = (x_lo - 0.03 * (x_hi - x_lo), x_hi + 0.42 * (x_hi - x_lo));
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
        hline(&mut ch, xr, 0.0, GREY, "undisturbed water level, zeta = 0")?;
        for (i, s) in shapes.iter().enumerate() {
            let color = PALETTE[i % PALETTE.len()];
            let pts: Vec<(f64, f64)> = s.x.iter().copied().zip(s.zeta.iter().copied()).collect();
            line(
                &mut ch,
                &pts,
                yr,
                color.stroke_width(sw(3)),
                false,
                Some(format!("t = {:.2}, c = {:.3}", s.t, s.c)),
            )?;
            marker(&mut ch, (s.contact_x, s.contact_zeta), 6, color.filled())?;
        }
        marker_legend(
            &mut ch,
            "contact point x = t + c (spray root)".into(),
            BLACK.filled(),
        )?;
        legend(&mut ch, SeriesLabelPosition::UpperRight)?;
        root.present().map_err(err)?;
    }
    Ok(display_size(svg, SIZE))
}

/// Figure 2(c): force per metre span in time; the rigid run dashed.
pub fn force(run: &RunPanel, rigid: Option<&RunPanel>) -> Result<String, String> {
    const SIZE: (u32, u32) = (1100, 620);
    let r = run.report;
    let mut svg = String::new();
    {
        let root = canvas(&mut svg, SIZE);
        let title = match rigid {
            Some(_) => format!(
                "(c) Force per metre span: {} (solid) and rigid plate (dashed)",
                run.label()
            ),
            None => format!("(c) Force per metre span ({})", run.label()),
        };
        let area = titled(&root, &title, r)?;
        let runs: Vec<(&RunPanel, bool)> = std::iter::once((run, false))
            .chain(rigid.map(|g| (g, true)))
            .collect();
        let series: Vec<Vec<(f64, f64)>> = runs
            .iter()
            .map(|(p, _)| match &p.report.series {
                Some(s) => {
                    s.t.iter()
                        .copied()
                        .zip(s.force_kn_per_m.iter().copied())
                        .collect()
                }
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
            let color = if k == 0 { PALETTE[0] } else { PALETTE[3] };
            let width = if *dashed { 2 } else { 3 };
            line(
                &mut ch,
                pts,
                yr,
                color.stroke_width(sw(width)),
                *dashed,
                Some(format!(
                    "{}: peak {:.1} kN/m at t = {:.4}; {} at t = {:.4}",
                    p.label(),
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

/// Figure 2(d): pressure along the plate at the snapshot times; the rigid run thin dashed.
pub fn pressure(run: &RunPanel, rigid: Option<&RunPanel>) -> Result<String, String> {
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
        let times: Vec<String> = el.iter().map(|s| format!("{:.3}", s.t)).collect();
        let title = match rigid {
            Some(_) => format!(
                "(d) Pressure along the plate at t = {}: elastic (thick), rigid (thin dashed)",
                times.join(", ")
            ),
            None => format!(
                "(d) Pressure along the plate at t = {} ({})",
                times.join(", "),
                run.label()
            ),
        };
        let area = titled(&root, &title, r)?;
        // The square-root peak at the spray root is unbounded: the frame is set by the curves
        // up to 10 % of the wetted length from the root (so that the sub-atmospheric parts are
        // legible), and the peaks leave through the top.
        let all = || el.iter().chain(rg.iter());
        let lo = all()
            .flat_map(|s| s.p_kpa.iter())
            .fold(0.0f64, |a, p| a.min(*p));
        let hi = all()
            .flat_map(|s| {
                s.s.iter()
                    .zip(&s.p_kpa)
                    .filter(move |(x, _)| **x <= 0.9 * s.c)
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
        let l = r.case.plate.length_m;
        let mut ch = chart(
            &area,
            (0.0, x_hi),
            yr,
            &format!("s, distance from the trailing edge (units L = {l} m); wetted part 0 < s < c"),
            "gauge pressure p (kPa)",
            None,
        )?;
        hline(&mut ch, (0.0, x_hi), 0.0, BLACK, "p = 0 (atmospheric)")?;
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
                let color = PALETTE[k % PALETTE.len()];
                let style = color.stroke_width(sw(if *dashed { 2 } else { 4 }));
                let pts: Vec<(f64, f64)> =
                    s.s.iter().copied().zip(s.p_kpa.iter().copied()).collect();
                let (j_min, p_min) =
                    s.p_kpa
                        .iter()
                        .enumerate()
                        .fold(
                            (0, f64::INFINITY),
                            |b, (j, p)| if *p < b.1 { (j, *p) } else { b },
                        );
                let s_min = s.s.get(j_min).copied().unwrap_or(0.0);
                line(
                    &mut ch,
                    &pts,
                    yr,
                    style,
                    *dashed,
                    Some(format!(
                        "{who}, t = {:.3}, c = {:.3}: min {:.0} kPa at s = {:.2}",
                        s.t, s.c, p_min, s_min
                    )),
                )?;
                let (radius, mark) = if *dashed {
                    (4, color.stroke_width(sw(2)))
                } else {
                    (6, color.filled())
                };
                marker(&mut ch, (s_min, p_min), radius, mark)?;
            }
        }
        marker_legend(
            &mut ch,
            "lowest pressure of each curve (open: rigid)".into(),
            BLACK.filled(),
        )?;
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

/// Energies in time (left) and the bending stress along the plate at its largest (right).
pub fn energy(run: &RunPanel) -> Result<String, String> {
    const SIZE: (u32, u32) = (1500, 660);
    let r = run.report;
    let e = &run.data.energy;
    let mut svg = String::new();
    {
        let root = canvas(&mut svg, SIZE);
        let area = titled(
            &root,
            &format!(
                "Energy budget and bending stress ({}): plate + towing work = jet + fluid + plate",
                run.label()
            ),
            r,
        )?;
        let (left, right) = area.split_horizontally(px(800));
        // Left: energies.
        let curves: [(&str, &Vec<f64>, RGBColor); 4] = [
            (
                "plate energy (kinetic + elastic + gravity)",
                &e.plate,
                PALETTE[0],
            ),
            ("towing work (keeps U constant)", &e.towing, PALETTE[1]),
            ("jet energy (cumulative flux)", &e.jet, PALETTE[3]),
            ("bulk fluid kinetic energy", &e.fluid, PALETTE[2]),
        ];
        let balance: Vec<f64> = (0..e.t.len())
            .map(|i| e.jet[i] + e.fluid[i] + e.plate[i] - e.towing[i])
            .collect();
        let (y_lo, y_hi) = min_max(curves.iter().flat_map(|c| c.1.iter()).chain(&balance));
        let (t_lo, t_hi) = min_max(e.t.iter());
        // Headroom for the five-line legend above the curves.
        let span = (y_hi - y_lo.min(0.0)).max(1e-9);
        let yr = (y_lo.min(0.0) - 0.04 * span, y_hi + 0.5 * span);
        let mut ch = chart(
            &left,
            (t_lo.min(0.0), t_hi.max(1e-3)),
            yr,
            &format!("time t (units L/U = {:.4} s)", r.scales.time_s),
            "energy (kJ per metre span)",
            Some("energies against time"),
        )?;
        for (label, v, color) in curves.iter() {
            let pts: Vec<(f64, f64)> = e.t.iter().copied().zip(v.iter().copied()).collect();
            line(
                &mut ch,
                &pts,
                yr,
                color.stroke_width(sw(3)),
                false,
                Some(label.to_string()),
            )?;
        }
        let pts: Vec<(f64, f64)> = e.t.iter().copied().zip(balance.iter().copied()).collect();
        line(
            &mut ch,
            &pts,
            yr,
            GREY.stroke_width(sw(2)),
            true,
            Some(format!(
                "jet + fluid + plate - towing (conserved; residual {:.1e} at the end)",
                r.energy.budget.residual_rel
            )),
        )?;
        legend(&mut ch, SeriesLabelPosition::UpperLeft)?;

        // Right: bending stress.
        let x_desc = format!(
            "s, distance from the trailing edge (units L = {} m)",
            r.case.plate.length_m
        );
        match &run.data.stress {
            Some(st) => {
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
                    &right,
                    (0.0, 1.0),
                    yr,
                    &x_desc,
                    "bending stress at the wetted face (MPa, tension > 0)",
                    Some(&format!(
                        "bending stress along the plate at t = {:.4} ({:.2} ms), its largest",
                        st.t,
                        st.t * r.scales.time_s * 1e3
                    )),
                )?;
                hline(&mut ch, (0.0, 1.0), 0.0, BLACK, "zero stress")?;
                let pts: Vec<(f64, f64)> =
                    st.s.iter()
                        .copied()
                        .zip(st.stress_mpa.iter().copied())
                        .collect();
                line(
                    &mut ch,
                    &pts,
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
                legend(&mut ch, pos)?;
            }
            None => {
                let mut ch = chart(
                    &right,
                    (0.0, 1.0),
                    (-1.0, 1.0),
                    &x_desc,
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
                legend(&mut ch, SeriesLabelPosition::UpperLeft)?;
            }
        }
        root.present().map_err(err)?;
    }
    Ok(display_size(svg, SIZE))
}

/// All figures as (file name, SVG text), in the order of [`FILES`].
pub fn render(
    run: &RunPanel,
    rigid: Option<&RunPanel>,
) -> Result<Vec<(&'static str, String)>, String> {
    Ok(vec![
        (FILES[0], motion(run)?),
        (FILES[1], force(run, rigid)?),
        (FILES[2], pressure(run, rigid)?),
        (FILES[3], energy(run)?),
    ])
}

/// Renders every figure, then writes each file atomically into `dir` (which must exist).
pub fn write_all(
    dir: &Path,
    run: &RunPanel,
    rigid: Option<&RunPanel>,
) -> Result<Vec<PathBuf>, String> {
    let figures = render(run, rigid)?;
    let mut paths = Vec::with_capacity(figures.len());
    for (name, svg) in figures {
        let p = dir.join(name);
        write_atomic(&p, svg.as_bytes()).map_err(|e| format!("--plot {}: {e}", p.display()))?;
        paths.push(p);
    }
    Ok(paths)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clip_y_ends_pieces_on_the_frame() {
        // Up through the top, back down, and out through the bottom.
        let pts = [(0.0, 0.0), (1.0, 2.0), (2.0, 0.0), (3.0, -2.0)];
        let pieces = clip_y(&pts, -1.0, 1.0);
        assert_eq!(pieces.len(), 2);
        assert_eq!(pieces[0], vec![(0.0, 0.0), (0.5, 1.0)]);
        assert_eq!(pieces[1], vec![(1.5, 1.0), (2.0, 0.0), (2.5, -1.0)]);
        assert!(clip_y(&[(0.0, 5.0), (1.0, 6.0)], -1.0, 1.0).is_empty());
    }

    #[test]
    fn tick_labels_follow_the_spacing() {
        assert_eq!(ticks(500.0)(&400.0), "400");
        assert_eq!(ticks(0.5)(&0.45), "0.45");
        assert_eq!(ticks(1.2)(&-0.2), "-0.2");
        assert_eq!(ticks(100.0)(&-1e-13), "0");
    }
}
