//! A field map: one continuous field of the cells as a heatmap (viridis, linear or log; a ratio
//! to a limit on a diverging scale centred on 1, `super::scale`), with a labelled colour bar,
//! the class boundaries (refined where present) over it, contour lines (for `stress_to_yield`
//! always the one at 1, where the stress reaches yield), cavitating cells hatched, failed,
//! unconverged and clipped cells marked apart, and the sweep file's marks.

use super::annotate;
use super::contour;
use super::field_legend::{colour_bar, legend, Levels};
use super::frame::{self, Frame};
use super::palette::hex;
use super::scale::Scale;
use super::PlotError;
use crate::sweep::cell::Cell;
use crate::sweep::fields::{Field, MapSpec};
use crate::sweep::result::SweepResult;
use crate::termination::Termination;
use plotters::style::RGBColor;
use std::fmt::Write as _;

/// Fill of a cell with no value (a failed cell).
pub(super) const NO_VALUE: RGBColor = RGBColor(217, 217, 217);
/// Fill of a value at or below 0 on a log scale.
pub(super) const OFF_SCALE: RGBColor = RGBColor(247, 247, 247);
/// Fill of a value that is not converged (a wetting jump's end spike, [`Field::converged`]).
pub(super) const UNCONVERGED: RGBColor = RGBColor(150, 150, 150);

/// The field map of `spec` as an SVG document.
pub fn field_map_svg(r: &SweepResult, spec: &MapSpec) -> Result<String, PlotError> {
    let field = spec.field;
    let values: Vec<f64> = r.cells.iter().map(|c| value(field, c)).collect();
    let scale = scale_of(r, spec, &values);
    let log = if spec.log { " (log scale)" } else { "" };
    let title = format!(
        "{}{log} over {} and {}",
        field.words(),
        r.axes[0].symbol(),
        r.axes[1].symbol()
    );
    let (svg, f) = frame::axes(r, &title)?;
    let mut layers = String::from(HATCH);
    layers.push_str(&frame::cells(r, &f, |c| {
        let v = value(field, c);
        match scale.t(v) {
            Some(t) => hex(scale.colour(t)),
            None if !field.converged(c) && !is_failed(c) => hex(UNCONVERGED),
            None if v.is_finite() => hex(OFF_SCALE),
            None => hex(NO_VALUE),
        }
    }));
    layers.push_str(&marks(r, &f, spec, &scale));
    layers.push_str(&frame::boundaries(r, &f, true));
    let levels = Levels::of(spec);
    layers.push_str(&contours(r, &f, spec, &scale, &levels));
    layers.push_str(&annotate::marks(r, &f));
    layers.push_str(&colour_bar(&f, &scale, field));
    layers.push_str(&legend(r, &f, spec, &values, &scale, &levels));
    Ok(frame::finish(svg, &layers))
}

/// The scale of a map: the range of the converged values; the lowest pressure stopped at the
/// vapour pressure, the fields with end spikes (peak force, lowest pressure) at Tukey's fence,
/// and the ratio to yield diverging about 1.
fn scale_of(r: &SweepResult, spec: &MapSpec, values: &[f64]) -> Scale {
    let mut scale = Scale::of(values, spec.log);
    if matches!(spec.field, Field::PeakForceKnPerM | Field::MinPressureKpa) {
        scale = scale.fenced(values);
    }
    if spec.field == Field::MinPressureKpa {
        // Below the vapour pressure the model's suction is not physical (cavitation): the
        // colours stop there, so that the unphysical extremes do not flatten the rest.
        let c = &r.criteria;
        scale = scale.floored(c.vapour_pressure_kpa - c.ambient_pressure_kpa);
    }
    if spec.field == Field::StressToYield && !spec.log {
        scale = scale.diverging(1.0);
    }
    scale
}

/// The value a map draws: the field's, NaN where it is not converged and for a failed cell
/// (whose numbers, where it has them, are those of a run stopped part way: drawn in colour they
/// once set the scale and the contours, beside a legend saying "failed: no value").
pub(super) fn value(field: Field, c: &Cell) -> f64 {
    if field.converged(c) && !is_failed(c) {
        field.of(c)
    } else {
        f64::NAN
    }
}

pub(super) fn is_failed(c: &Cell) -> bool {
    c.termination == Termination::Failed
}

/// The hatch of cavitating cells: white and black diagonals, visible on any colour.
const HATCH: &str = "<defs><pattern id=\"cavitation\" width=\"7\" height=\"7\" patternUnits=\"userSpaceOnUse\" patternTransform=\"rotate(45)\"><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"7\" stroke=\"#ffffff\" stroke-width=\"3\"/><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"7\" stroke=\"#000000\" stroke-width=\"1.2\"/></pattern></defs>\n";

/// The swatch of a clipped cell: a white-ringed black triangle pointing up.
pub(super) const CLIPPED: &str =
    "<path d=\"M11 2L17 13H5Z\" fill=\"#000000\" stroke=\"#ffffff\" stroke-width=\"1.2\"/>";

/// Cavitating cells hatched, failed cells crossed, and cells above a clipped scale marked by
/// a triangle.
fn marks(r: &SweepResult, f: &Frame, spec: &MapSpec, scale: &Scale) -> String {
    let mut out = String::from("<g id=\"marks\" pointer-events=\"none\">\n");
    let mut crosses = Vec::new();
    for i in 0..r.grid.x.len() {
        for j in 0..r.grid.y.len() {
            let c = r.cell(i, j);
            let [x, y, w, h] = f.cell(r, i, j);
            if c.cavitation == Some(true) {
                let _ = writeln!(out, "<rect x=\"{x:.2}\" y=\"{y:.2}\" width=\"{w:.2}\" height=\"{h:.2}\" fill=\"url(#cavitation)\"/>");
            }
            if is_failed(c) {
                crosses.push([(x + 0.2 * w, y + 0.2 * h), (x + 0.8 * w, y + 0.8 * h)]);
                crosses.push([(x + 0.2 * w, y + 0.8 * h), (x + 0.8 * w, y + 0.2 * h)]);
            }
            if scale.clip.is_some_and(|top| value(spec.field, c) > top) {
                let s = (0.35 * w.min(h)).clamp(3.0, 8.0);
                let (cx, cy) = (x + 0.5 * w, y + 0.5 * h);
                let _ = writeln!(out, "<path d=\"M{cx:.2} {:.2}L{:.2} {:.2}H{:.2}Z\" fill=\"#000000\" stroke=\"#ffffff\" stroke-width=\"1.2\"/>", cy - s, cx + s, cy + 0.7 * s, cx - s);
            }
        }
    }
    let _ = writeln!(
        out,
        "<path d=\"{}\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1.2\"/>",
        frame::segments_d(&crosses)
    );
    out.push_str("</g>\n");
    out
}

/// Contour lines at the map's levels over a white halo, each labelled with its value; the
/// limit of a ratio (1) in a style of its own.
fn contours(r: &SweepResult, f: &Frame, spec: &MapSpec, scale: &Scale, levels: &Levels) -> String {
    let (xs, ys) = (&r.grid.x.values, &r.grid.y.values);
    // On a log scale the field is interpolated in log, as the colours are.
    let tr = |v: f64| match (scale.log, v > 0.0) {
        (true, true) => v.ln(),
        (true, false) => f64::NAN,
        (false, _) => v,
    };
    let z: Vec<Vec<f64>> = (0..xs.len())
        .map(|i| {
            (0..ys.len())
                .map(|j| tr(value(spec.field, r.cell(i, j))))
                .collect()
        })
        .collect();
    let mut out = String::from("<g id=\"contours\" fill=\"none\" pointer-events=\"none\">\n");
    for (level, style) in levels.styled() {
        let segs: Vec<[(f64, f64); 2]> = contour::segments(xs, ys, &z, tr(level))
            .into_iter()
            .map(|[a, b]| [(f.px(a.0), f.py(a.1)), (f.px(b.0), f.py(b.1))])
            .collect();
        let d = frame::segments_d(&segs);
        let _ = writeln!(
            out,
            "<path d=\"{d}\" stroke=\"#ffffff\" stroke-width=\"5\"/>"
        );
        let _ = writeln!(out, "<path class=\"contour\" d=\"{d}\" {style}/>");
        if let Some([a, _]) = segs.get(segs.len() / 2) {
            let text = crate::error::show(level);
            out.push_str(&annotate::halo_text(
                a.0 + 4.0,
                a.1 - 4.0,
                13,
                "start",
                true,
                &text,
            ));
        }
    }
    out.push_str("</g>\n");
    out
}
