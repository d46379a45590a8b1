//! The colour scale of a field map: the range of the converged values, linear or log, viridis;
//! or, for a ratio to a limit (`stress_to_yield`), a diverging scale with the limit 1 at its
//! neutral centre (blue below: safe; red above: yielding). Values beyond an end take the end's
//! colour: below the vapour pressure's floor, and outliers above Tukey's fence.

use super::palette::viridis;
use plotters::style::RGBColor;

/// The colour scale of a map.
#[derive(Debug, Clone, Copy)]
pub(super) struct Scale {
    pub lo: f64,
    pub hi: f64,
    pub log: bool,
    /// Values below take the colour of the floor (the vapour pressure: cavitation).
    pub floor: Option<f64>,
    /// Values above take the top colour (far outliers: [`Scale::fenced`]).
    pub clip: Option<f64>,
    /// The neutral centre of a diverging scale.
    pub centre: Option<f64>,
}

impl Scale {
    /// The range of the values that can be drawn (finite; positive on a log scale), widened
    /// when it is a single value.
    pub fn of(values: &[f64], log: bool) -> Self {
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
            clip: None,
            centre: None,
        }
    }

    /// The scale stopped at `floor` from below, when values fall under it.
    pub fn floored(self, floor: f64) -> Self {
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

    /// The scale stopped from above at Tukey's fence, Q3 + 1.5 (Q3 - Q1) of the values in the
    /// scale's own space (log on a log scale), when values lie beyond it: one spike (7108 kN/m
    /// where the next highest is 1754, the fence of that map 4765) once set the top colour.
    pub fn fenced(self, values: &[f64]) -> Self {
        let tr = |v: f64| if self.log { v.ln() } else { v };
        let mut v: Vec<f64> = values
            .iter()
            .filter(|v| v.is_finite() && (!self.log || **v > 0.0))
            .map(|v| tr(*v))
            .collect();
        if v.len() < 8 {
            return self;
        }
        v.sort_by(f64::total_cmp);
        let q = |p: f64| v[(p * (v.len() - 1) as f64).round() as usize];
        let fence = q(0.75) + 1.5 * (q(0.75) - q(0.25));
        let fence = if self.log { fence.exp() } else { fence };
        if fence < self.hi && fence > self.lo {
            Self {
                hi: fence,
                clip: Some(fence),
                ..self
            }
        } else {
            self
        }
    }

    /// A diverging scale with `centre` at its neutral middle: the range widened to hold it,
    /// each side as long as the other where one would be empty.
    pub fn diverging(self, centre: f64) -> Self {
        let (mut lo, mut hi) = (self.lo.min(centre), self.hi.max(centre));
        let tiny = 1e-9 * centre.abs().max(1.0);
        if hi - centre < tiny {
            hi = centre + (centre - lo).max(tiny);
        }
        if centre - lo < tiny {
            lo = centre - (hi - centre);
        }
        Self {
            lo,
            hi,
            log: false,
            centre: Some(centre),
            ..self
        }
    }

    /// Position of v on the scale, 0 at lo and 1 at hi, beyond them outside [0, 1] (None: not
    /// drawable on it); a diverging scale puts its centre at 0.5, each half linear.
    pub fn t(&self, v: f64) -> Option<f64> {
        match (self.log, self.centre) {
            _ if !v.is_finite() => None,
            (true, _) if v <= 0.0 => None,
            (true, _) => Some((v.ln() - self.lo.ln()) / (self.hi.ln() - self.lo.ln())),
            (false, Some(c)) if v >= c => Some(0.5 + 0.5 * (v - c) / (self.hi - c)),
            (false, Some(c)) => Some(0.5 - 0.5 * (c - v) / (c - self.lo)),
            (false, None) => Some((v - self.lo) / (self.hi - self.lo)),
        }
    }

    /// The colour at position t (clamped to [0, 1]).
    pub fn colour(&self, t: f64) -> RGBColor {
        match self.centre {
            None => viridis(t),
            Some(_) => super::palette::diverging(t),
        }
    }

    /// About five round values inside the range: 1-2-5 steps, or decades on a log scale; a
    /// diverging scale's centre always among them.
    pub fn ticks(&self) -> Vec<f64> {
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
        let mut out: Vec<f64> = (first..)
            .map(|k| k as f64 * step)
            .take_while(|v| *v <= self.hi + 1e-9 * step)
            .take(12)
            .collect();
        if let Some(c) = self.centre {
            if !out.iter().any(|v| (v - c).abs() < 1e-9 * step) {
                out.push(c);
                out.sort_by(f64::total_cmp);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scale(lo: f64, hi: f64) -> Scale {
        Scale {
            lo,
            hi,
            log: true,
            floor: None,
            clip: None,
            centre: None,
        }
    }

    #[test]
    fn a_log_colour_bar_has_at_most_8_labels() {
        let t = scale(1e-3, 1e15).ticks();
        assert_eq!(t.len(), 7, "{t:?}"); // every third decade: 1e-3, 1, ..., 1e15
        assert!(
            (t[1] - 1.0).abs() < 1e-12 && (t[6] / 1e15 - 1.0).abs() < 1e-12,
            "{t:?}"
        );
        assert_eq!(scale(1.0, 1e5).ticks().len(), 6); // six decades: all of them
    }

    #[test]
    fn a_diverging_scale_puts_its_centre_at_the_middle_whatever_the_range() {
        for (lo, hi) in [(0.03, 2.7), (0.1, 0.8), (1.5, 4.0)] {
            let s = Scale::of(&[lo, hi], false).diverging(1.0);
            // Exact arithmetic up to round-off of a few operations on numbers of order 1.
            assert!((s.t(1.0).unwrap() - 0.5).abs() < 1e-12, "{lo} {hi}");
            assert!(s.t(lo).unwrap() >= -1e-12 && s.t(hi).unwrap() <= 1.0 + 1e-12);
            assert!(
                s.ticks().iter().any(|v| (v - 1.0).abs() < 1e-12),
                "{:?}",
                s.ticks()
            );
        }
    }

    #[test]
    fn one_far_outlier_is_fenced_off_and_the_rest_keep_the_scale() {
        let mut v: Vec<f64> = (1..=40).map(|k| k as f64 * 25.0).collect();
        v.push(7108.0);
        let s = Scale::of(&v, true).fenced(&v);
        assert!(s.clip.is_some() && s.hi < 7108.0 && s.hi >= 1000.0, "{s:?}");
        let s = Scale::of(&v[..40], true).fenced(&v[..40]);
        assert!(s.clip.is_none(), "no outlier, no clip: {s:?}");
    }
}
