//! A field map: one continuous field of the cells as a heatmap on viridis (linear or log), with
//! a labelled colour bar, the class boundaries (refined where present) over it, optional
//! contour lines, cavitating cells hatched and failed cells marked apart (grey with a cross).

use super::contour;
use super::frame::{self, esc, legend_row, swatch, tick_text, Frame};
use super::palette::{hex, viridis};
use super::PlotError;
use crate::error::show;
use crate::sweep::fields::{Field, MapSpec};
use crate::sweep::result::SweepResult;
use plotters::style::RGBColor;
use std::fmt::Write as _;

/// Fill of a cell with no value (a failed cell).
const NO_VALUE: RGBColor = RGBColor(217, 217, 217);
/// Fill of a value at or below 0 on a log scale.
const OFF_SCALE: RGBColor = RGBColor(247, 247, 247);
/// Fill of a value that is not converged (a wetting jump's end spike, [`Field::converged`]).
const UNCONVERGED: RGBColor = RGBColor(150, 150, 150);
const BAR: (f64, f64) = (22.0, 300.0);

/// The colour scale of a map: the range of its values, linear or log; values below a `floor`
/// take the colour of the floor.
#[derive(Debug, Clone, Copy)]
struct Scale {
    lo: f64,
    hi: f64,
    log: bool,
    floor: Option<f64>,
}

impl Scale {
    /// The range of the values that can be drawn (finite; positive on a log scale), widened
    /// when it is a single value.
    fn of(values: &[f64], log: bool) -> Self {
        let (mut lo, mut hi) = values
            .iter()
            .filter(|v| v.is_finite() && (!log || **v > 0.0))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(*v), b.max(*v))
            });
        if !lo.is_finite() {
            (lo, hi) = if log { (1.0, 10.0) } else { (0.0, 1.0) };
        }
        if hi - lo <= 1e-12 * hi.abs().max(lo.abs()) {
            (lo, hi) = if log {
                (lo / 2.0, hi * 2.0)
            } else {
                (
                    lo - 0.5 * lo.abs().max(1e-12),
                    hi + 0.5 * hi.abs().max(1e-12),
                )
            };
        }
        Self {
            lo,
            hi,
            log,
            floor: None,
        }
    }

    /// The scale stopped at `floor` from below, when values fall under it.
    fn floored(self, floor: f64) -> Self {
        if self.lo < floor && floor < self.hi {
            Self {
                lo: floor,
                floor: Some(floor),
                ..self
            }
        } else {
            self
        }
    }

    /// Position of v on the scale, 0 at lo and 1 at hi (None: not drawable on it).
    fn t(&self, v: f64) -> Option<f64> {
        match self.log {
            _ if !v.is_finite() => None,
            true if v <= 0.0 => None,
            true => Some((v.ln() - self.lo.ln()) / (self.hi.ln() - self.lo.ln())),
            false => Some((v - self.lo) / (self.hi - self.lo)),
        }
    }

    /// About five round values inside the range: 1-2-5 steps, or decades on a log scale.
    fn ticks(&self) -> Vec<f64> {
        if self.log {
            let (a, b) = (
                self.lo.log10().ceil() as i32,
                self.hi.log10().floor() as i32,
            );
            // At most 8 labels on the bar: every decade, or every second, third, ... (a log map
            // of a rigidity from 1e-3 to 1e15 N m once put 19 labels on 300 pixels).
            let every = ((b - a + 1).max(0) as usize).div_ceil(8).max(1);
            let decades: Vec<f64> = (a..=b).step_by(every).map(|k| 10f64.powi(k)).collect();
            if decades.len() >= 2 {
                return decades;
            }
            let lin = Scale {
                log: false,
                ..*self
            };
            return lin.ticks().into_iter().filter(|v| *v > 0.0).collect();
        }
        let raw = (self.hi - self.lo) / 5.0;
        let mag = 10f64.powf(raw.log10().floor());
        let step = mag
            * [1.0, 2.0, 5.0, 10.0]
                .into_iter()
                .find(|m| raw / mag <= m * 1.5)
                .unwrap_or(10.0);
        let first = (self.lo / step).ceil() as i64;
        (first..)
            .map(|k| k as f64 * step)
            .take_while(|v| *v <= self.hi + 1e-9 * step)
            .take(12)
            .collect()
    }
}

/// The field map of `spec` as an SVG document.
pub fn field_map_svg(r: &SweepResult, spec: &MapSpec) -> Result<String, PlotError> {
    let field = spec.field;
    let values: Vec<f64> = r.cells.iter().map(|c| value(field, c)).collect();
    let mut scale = Scale::of(&values, spec.log);
    if field == Field::MinPressureKpa {
        // Below the vapour pressure the model's suction is not physical (cavitation): the
        // colours stop there, so that the unphysical extremes do not flatten the rest.
        let c = &r.criteria;
        scale = scale.floored(c.vapour_pressure_kpa - c.ambient_pressure_kpa);
    }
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
            Some(t) => hex(viridis(t)),
            None if !field.converged(c) && !is_failed(c) => hex(UNCONVERGED),
            None if v.is_finite() => hex(OFF_SCALE),
            None => hex(NO_VALUE),
        }
    }));
    layers.push_str(&marks(r, &f));
    layers.push_str(&frame::boundaries(r, &f, true));
    layers.push_str(&contours(r, &f, spec, &scale));
    layers.push_str(&colour_bar(&f, &scale, field.words()));
    layers.push_str(&legend(r, &f, spec, &values));
    Ok(frame::finish(svg, &layers))
}

/// The value a map draws: the field's, NaN where it is not converged and for a failed cell
/// (whose numbers, where it has them, are those of a run stopped part way: drawn in colour they
/// once set the scale and the contours, beside a legend saying "failed: no value").
fn value(field: Field, c: &crate::sweep::cell::Cell) -> f64 {
    if field.converged(c) && !is_failed(c) {
        field.of(c)
    } else {
        f64::NAN
    }
}

fn is_failed(c: &crate::sweep::cell::Cell) -> bool {
    c.termination == crate::termination::Termination::Failed
}

/// The hatch of cavitating cells: white and black diagonals, visible on any colour.
const HATCH: &str = "<defs><pattern id=\"cavitation\" width=\"7\" height=\"7\" patternUnits=\"userSpaceOnUse\" patternTransform=\"rotate(45)\"><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"7\" stroke=\"#ffffff\" stroke-width=\"3\"/><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"7\" stroke=\"#000000\" stroke-width=\"1.2\"/></pattern></defs>\n";

/// Cavitating cells hatched (with their region outlined) and failed cells crossed.
fn marks(r: &SweepResult, f: &Frame) -> String {
    let mut out = String::from("<g id=\"marks\" pointer-events=\"none\">\n");
    let mut crosses = Vec::new();
    for i in 0..r.grid.x.len() {
        for j in 0..r.grid.y.len() {
            let c = r.cell(i, j);
            let [x, y, w, h] = f.cell(r, i, j);
            if c.cavitation == Some(true) {
                let _ = writeln!(out, "<rect x=\"{x:.2}\" y=\"{y:.2}\" width=\"{w:.2}\" height=\"{h:.2}\" fill=\"url(#cavitation)\"/>");
            }
            if c.termination == crate::termination::Termination::Failed {
                crosses.push([(x + 0.2 * w, y + 0.2 * h), (x + 0.8 * w, y + 0.8 * h)]);
                crosses.push([(x + 0.2 * w, y + 0.8 * h), (x + 0.8 * w, y + 0.2 * h)]);
            }
        }
    }
    let outline = frame::segments_d(&frame::edges(r, f, |a, b| {
        (a.cavitation == Some(true)) != (b.cavitation == Some(true))
    }));
    let _ = writeln!(out, "<path d=\"{outline}\" fill=\"none\" stroke=\"#ffffff\" stroke-width=\"2\" stroke-dasharray=\"5,3\"/>");
    let _ = writeln!(
        out,
        "<path d=\"{}\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1.2\"/>",
        frame::segments_d(&crosses)
    );
    out.push_str("</g>\n");
    out
}

/// Contour lines at the map's levels, dashed over a white halo, each labelled with its value.
fn contours(r: &SweepResult, f: &Frame, spec: &MapSpec, scale: &Scale) -> String {
    let (xs, ys) = (&r.grid.x.values, &r.grid.y.values);
    // On a log scale the field is interpolated in log, as the colours are.
    let tr = |v: f64| {
        if scale.log {
            if v > 0.0 {
                v.ln()
            } else {
                f64::NAN
            }
        } else {
            v
        }
    };
    let z: Vec<Vec<f64>> = (0..xs.len())
        .map(|i| {
            (0..ys.len())
                .map(|j| tr(value(spec.field, r.cell(i, j))))
                .collect()
        })
        .collect();
    let mut out = String::from("<g id=\"contours\" fill=\"none\" pointer-events=\"none\">\n");
    for level in &spec.contours {
        let segs: Vec<[(f64, f64); 2]> = contour::segments(xs, ys, &z, tr(*level))
            .into_iter()
            .map(|[a, b]| [(f.px(a.0), f.py(a.1)), (f.px(b.0), f.py(b.1))])
            .collect();
        let d = frame::segments_d(&segs);
        let _ = writeln!(
            out,
            "<path d=\"{d}\" stroke=\"#ffffff\" stroke-width=\"4\"/>"
        );
        let _ = writeln!(
            out,
            "<path d=\"{d}\" stroke=\"#000000\" stroke-width=\"2\" stroke-dasharray=\"7,4\"/>"
        );
        if let Some([a, _]) = segs.get(segs.len() / 2) {
            out.push_str(&super::annotate::halo_text(
                a.0 + 4.0,
                a.1 - 4.0,
                13,
                "start",
                true,
                &show(*level),
            ));
        }
    }
    out.push_str("</g>\n");
    out
}

/// The colour bar beside the plot: the scale from its lowest value (bottom) to its highest, with
/// round values marked and the field named above it.
fn colour_bar(f: &Frame, scale: &Scale, words: &str) -> String {
    let (x, top) = (f.right() + 40.0, f.top() + 24.0);
    let (w, h) = BAR;
    let mut out = format!("<g id=\"colour-bar\"><text x=\"{:.1}\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"13\">{}</text>\n", x - 16.0, top - 10.0, esc(words));
    let strips = 128;
    for k in 0..strips {
        let t = (k as f64 + 0.5) / strips as f64;
        let y = top + h * (1.0 - (k + 1) as f64 / strips as f64);
        let _ = writeln!(out, "<rect x=\"{x:.1}\" y=\"{y:.2}\" width=\"{w}\" height=\"{:.2}\" fill=\"{}\" shape-rendering=\"crispEdges\"/>", h / strips as f64 + 0.3, hex(viridis(t)));
    }
    let _ = writeln!(out, "<rect x=\"{x:.1}\" y=\"{top:.1}\" width=\"{w}\" height=\"{h}\" fill=\"none\" stroke=\"#000000\" stroke-width=\"0.8\"/>");
    if let Some(f) = scale.floor {
        let label = format!("<= {}: cavitation", frame::sig(f, 5));
        let _ = writeln!(
            out,
            "<text x=\"{:.1}\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"12\">{}</text>",
            x,
            top + h + 16.0,
            esc(&label)
        );
    }
    let ticks = scale.ticks();
    let step = if ticks.len() > 1 {
        ticks[1] - ticks[0]
    } else {
        scale.hi - scale.lo
    };
    for v in ticks {
        let Some(t) = scale.t(v) else { continue };
        let y = top + h * (1.0 - t);
        let label = if scale.log {
            frame::sig(v, 2)
        } else {
            tick_text(v, step)
        };
        let _ = writeln!(out, "<path d=\"M{:.1} {y:.2}H{:.1}\" stroke=\"#000000\"/><text x=\"{:.1}\" y=\"{:.2}\" font-family=\"sans-serif\" font-size=\"12\">{}</text>", x + w, x + w + 5.0, x + w + 8.0, y + 4.0, esc(&label));
    }
    out.push_str("</g>\n");
    out
}

/// Legend below the colour bar: failed cells, off-scale cells, cavitation, boundaries and
/// contours.
fn legend(r: &SweepResult, f: &Frame, spec: &MapSpec, values: &[f64]) -> String {
    let x = f.right() + 40.0;
    let mut y = f.top() + 24.0 + BAR.1 + 34.0;
    let mut out = String::from("<g id=\"legend\">\n");
    let mut row = |swatch: &str, words: String| {
        out.push_str(&legend_row(x, y, swatch, &words));
        y += 24.0;
    };
    let failed = r
        .counts
        .get(&crate::termination::Termination::Failed)
        .copied()
        .unwrap_or(0);
    let cross = "<path d=\"M4 3L18 13M4 13L18 3\" stroke=\"#000000\" stroke-width=\"1.2\"/>";
    row(
        &format!("{}{cross}", swatch(NO_VALUE)),
        format!("failed: no value ({failed})"),
    );
    let unconverged = r
        .cells
        .iter()
        .filter(|c| !spec.field.converged(c) && !is_failed(c))
        .count();
    if unconverged > 0 {
        row(
            &swatch(UNCONVERGED),
            format!("end spike ({unconverged}) of or"),
        );
        row("", "near a wetting jump".into());
        row("", "is not converged".into());
    }
    if spec.log && values.iter().any(|v| v.is_finite() && *v <= 0.0) {
        row(&swatch(OFF_SCALE), "<= 0: off the log scale".into());
    }
    let cav = r
        .cells
        .iter()
        .filter(|c| c.cavitation == Some(true))
        .count();
    let hatch = "<rect width=\"22\" height=\"16\" fill=\"url(#cavitation)\" stroke=\"#000000\" stroke-width=\"0.7\"/>";
    row(hatch, format!("cavitation ({cav} cells):"));
    row(
        "",
        format!("p_amb + p_min < {} kPa", r.criteria.vapour_pressure_kpa),
    );
    row(
        "<path d=\"M0 8H22\" stroke=\"#000000\" stroke-width=\"1\"/>",
        "class boundary (grid)".into(),
    );
    if r.boundaries.is_some() {
        row(
            "<path d=\"M0 8H22\" stroke=\"#000000\" stroke-width=\"2\"/>",
            "class boundary (refined)".into(),
        );
    }
    for c in &spec.contours {
        row(
            "<path d=\"M0 8H22\" stroke=\"#000000\" stroke-width=\"2\" stroke-dasharray=\"7,4\"/>",
            format!("contour at {}", show(*c)),
        );
    }
    out.push_str("</g>\n");
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_log_colour_bar_has_at_most_8_labels() {
        let scale = |lo: f64, hi: f64| super::Scale {
            lo,
            hi,
            log: true,
            floor: None,
        };
        let t = scale(1e-3, 1e15).ticks();
        assert_eq!(t.len(), 7, "{t:?}"); // every third decade: 1e-3, 1, ..., 1e15
        assert!(
            (t[1] - 1.0).abs() < 1e-12 && (t[6] / 1e15 - 1.0).abs() < 1e-12,
            "{t:?}"
        );
        assert_eq!(scale(1.0, 1e5).ticks().len(), 6); // six decades: all of them
    }

    #[test]
    fn zero_on_an_axis_of_large_values_is_0() {
        // A rigidity axis from 1e14 had its tick at 0 labelled "0e0".
        let t = super::tick_text;
        assert_eq!(
            [t(0.0, 2e14), t(4e14, 2e14), t(0.0, 0.5)],
            ["0", "4e14", "0.0"]
        );
    }
}
