//! The toolkit the figures of one run share: a supersampled SVG canvas, the title block, charts
//! with tick labels as fine as their spacing, legends, clipped lines, reference lines, markers,
//! the palette and the fonts.

use super::PlotError;
use crate::report::RunReport;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

pub(super) type Chart<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;
pub(super) type Area<'b> = DrawingArea<SVGBackend<'b>, Shift>;

pub(super) const FONT: &str = "sans-serif";
/// Supersampling: everything is drawn K times larger and the SVG is displayed at 1/K (its
/// viewBox keeps the drawing size), because plotters rounds coordinates to whole pixels and
/// straight lines would show steps at display size.
pub(super) const K: i32 = 2;

/// A display size in pixels, in drawing units.
pub(super) fn px(n: i32) -> i32 {
    n * K
}

/// Stroke width for a display width in pixels.
pub(super) fn sw(n: i32) -> u32 {
    (n * K) as u32
}

/// A new SVG drawing of display size (w, h) into `buf`.
pub(super) fn canvas(buf: &mut String, (w, h): (u32, u32)) -> Area<'_> {
    SVGBackend::with_string(buf, (w * K as u32, h * K as u32)).into_drawing_area()
}

/// Sets the displayed width and height of a finished drawing back to the display size.
pub(super) fn display_size(svg: String, (w, h): (u32, u32)) -> String {
    let (dw, dh) = (w * K as u32, h * K as u32);
    svg.replacen(
        &format!("<svg width=\"{dw}\" height=\"{dh}\""),
        &format!("<svg width=\"{w}\" height=\"{h}\""),
        1,
    )
}

/// Tick labels with as many decimals as the tick spacing of a range of `span` needs.
pub(super) fn ticks(span: f64) -> impl Fn(&f64) -> String {
    let step = (span / 8.0).abs().max(1e-12);
    let d = (-step.log10().floor()).clamp(0.0, 6.0) as usize;
    move |v: &f64| {
        let v = if v.abs() < 1e-9 * span.abs() { 0.0 } else { *v };
        format!("{v:.d$}")
    }
}

/// The series colours: the maps' Okabe-Ito set ([`super::palette::SERIES_PALETTE`]).
pub(super) const PALETTE: [RGBColor; 8] = super::palette::SERIES_PALETTE;
pub(super) const GREY: RGBColor = RGBColor(110, 110, 110);

/// A drawing error of plotters, as a [`PlotError`].
pub(super) fn err<E: std::fmt::Display>(e: E) -> PlotError {
    PlotError::figure(e)
}

/// The case in one line, for the second title line of every figure.
pub(super) fn case_line(r: &RunReport) -> String {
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
pub(super) fn titled<'b>(
    root: &Area<'b>,
    title: &str,
    r: &RunReport,
) -> Result<Area<'b>, PlotError> {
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
pub(super) fn chart<'a, 'b>(
    area: &'a Area<'b>,
    x: (f64, f64),
    y: (f64, f64),
    x_desc: &str,
    y_desc: &str,
    caption: Option<&str>,
) -> Result<Chart<'a, 'b>, PlotError> {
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

pub(super) fn legend<'a, 'b: 'a>(
    ch: &mut Chart<'a, 'b>,
    pos: SeriesLabelPosition,
) -> Result<(), PlotError> {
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

/// A chart without axes on `area`, to hold a legend beside a plot (plotters clips a legend to
/// its chart's plotting area), its top aligned with the plot's.
pub(super) fn key_chart<'a, 'b>(area: &'a Area<'b>) -> Result<Chart<'a, 'b>, PlotError> {
    ChartBuilder::on(area)
        .margin_top(px(18))
        .build_cartesian_2d(0.0..1.0, 0.0..1.0)
        .map_err(err)
}

/// A legend entry of a line (solid or dashed) on a key chart.
pub(super) fn key_line<'a, 'b: 'a>(
    key: &mut Chart<'a, 'b>,
    style: ShapeStyle,
    dashed: bool,
    label: String,
) -> Result<(), PlotError> {
    let anno = key
        .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())
        .map_err(err)?;
    anno.label(label);
    match dashed {
        true => anno.legend(move |(x, y)| {
            DashedPathElement::new(vec![(x, y), (x + px(28), y)], px(4), px(4), style)
        }),
        false => anno.legend(move |(x, y)| PathElement::new(vec![(x, y), (x + px(28), y)], style)),
    };
    Ok(())
}

/// The points (x_i, y_i) of two series of values.
pub(super) fn points(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    x.iter().copied().zip(y.iter().copied()).collect()
}

/// Range [lo, hi] of the values with a relative margin; a degenerate range is widened.
pub(super) fn padded(lo: f64, hi: f64, frac: f64) -> (f64, f64) {
    let (lo, hi) = if lo.is_finite() && hi.is_finite() {
        (lo, hi)
    } else {
        (0.0, 1.0)
    };
    let span = (hi - lo).max(1e-9 * hi.abs().max(1.0));
    (lo - frac * span, hi + frac * span)
}

pub(super) fn min_max<'a>(v: impl IntoIterator<Item = &'a f64>) -> (f64, f64) {
    v.into_iter()
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(*x), b.max(*x))
        })
}

/// Splits a polyline into the pieces inside lo <= y <= hi, ending each piece on the boundary
/// (plotters does not clip lines to the plotting area).
pub(super) fn clip_y(points: &[(f64, f64)], lo: f64, hi: f64) -> Vec<Vec<(f64, f64)>> {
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
pub(super) fn line<'a, 'b: 'a>(
    ch: &mut Chart<'a, 'b>,
    points: &[(f64, f64)],
    y: (f64, f64),
    style: ShapeStyle,
    dashed: bool,
    label: Option<String>,
) -> Result<(), PlotError> {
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
pub(super) fn hline<'a, 'b: 'a>(
    ch: &mut Chart<'a, 'b>,
    x: (f64, f64),
    y0: f64,
    color: RGBColor,
    label: &str,
) -> Result<(), PlotError> {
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
pub(super) fn marker<'a, 'b: 'a>(
    ch: &mut Chart<'a, 'b>,
    at: (f64, f64),
    r: i32,
    style: ShapeStyle,
) -> Result<(), PlotError> {
    ch.draw_series(std::iter::once(Circle::new(at, px(r), style)))
        .map_err(err)?;
    Ok(())
}

/// A legend entry with a marker only (for points drawn separately).
pub(super) fn marker_legend<'a, 'b: 'a>(
    ch: &mut Chart<'a, 'b>,
    label: String,
    style: ShapeStyle,
) -> Result<(), PlotError> {
    ch.draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
        .map_err(err)?
        .label(label)
        .legend(move |(x, y)| Circle::new((x + px(14), y), px(6), style));
    Ok(())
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
