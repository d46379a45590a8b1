//! Colours of the maps: the classes in the Okabe-Ito set, chosen to stay apart under every
//! common colour-vision deficiency (`cvd.rs` and its test), and the continuous fields on
//! viridis, a perceptually uniform scale that reads the same under deuteranopia and in grey.
//!
//! References: M. Okabe and K. Ito, "Color Universal Design (CUD): how to make figures and
//! presentations that are friendly to colorblind people" (2002, jfly.uni-koeln.de/color/);
//! viridis by S. van der Walt, N. Smith and E. Firing for matplotlib 2.0 (2015), tabulated at
//! 256 entries in d3-scale-chromatic and in the `colorous` crate used here.

use crate::termination::Termination;
use plotters::style::RGBColor;

/// The eight Okabe-Ito colours, one per class: the seven of the base model and the class that
/// the separation model (issue 13, `rear_reversal`) adds. Every pair stays at least
/// CIEDE2000 10 apart under simulated protanopia, deuteranopia and tritanopia.
pub const CLASS_PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),   // blue: fully wetted (region A)
    RGBColor(230, 159, 0),   // orange: zero angle (B)
    RGBColor(0, 158, 115),   // bluish green: exit (C)
    RGBColor(213, 94, 0),    // vermillion: contact reversal
    RGBColor(204, 121, 167), // reddish purple: wetting jump
    RGBColor(240, 228, 66),  // yellow: time limit
    RGBColor(0, 0, 0),       // black: failed, never a regime
    RGBColor(86, 180, 233),  // sky blue: rear reversal (separation model, issue 13)
];

/// The colours of the curves of a run's figures, in the order they are used: the same
/// Okabe-Ito set as the classes, without yellow (too light for a line on white), ordered so
/// that neighbours in a legend differ most (blue, vermillion, bluish green, reddish purple,
/// orange, sky blue, black), and a dark blue eighth. Every pair stays at least CIEDE2000 10
/// apart under simulated protanopia, deuteranopia and tritanopia (`tests/figures_style.rs`).
pub const SERIES_PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
    RGBColor(0, 60, 100),
];

/// The colour of a class.
pub fn class_colour(t: Termination) -> RGBColor {
    let k = match t {
        Termination::FullyWetted => 0,
        Termination::ZeroAngle => 1,
        Termination::Exit => 2,
        Termination::ContactReversal => 3,
        Termination::WettingJump => 4,
        Termination::TimeLimit => 5,
        Termination::Failed => 6,
        Termination::RearReversal => 7,
    };
    CLASS_PALETTE[k]
}

/// The viridis colour at t in [0, 1] (clamped), one of its 256 tabulated entries.
pub fn viridis(t: f64) -> RGBColor {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let c = colorous::VIRIDIS.eval_rational((t * 255.0).round() as usize, 256);
    RGBColor(c.r, c.g, c.b)
}

/// The diverging colour at t in [0, 1] (clamped): ColorBrewer's RdBu reversed, blue (#053061)
/// at 0 through its neutral #f7f7f7 at 0.5 to red (#67001f) at 1. Blue and red stay apart for
/// every dichromat, and the centre is the lightest colour of the scale.
pub fn diverging(t: f64) -> RGBColor {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.5
    };
    let c = colorous::RED_BLUE.eval_continuous(1.0 - t);
    RGBColor(c.r, c.g, c.b)
}

/// "#rrggbb".
pub fn hex(c: RGBColor) -> String {
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viridis_ends_are_the_published_ones() {
        // matplotlib's viridis: #440154 at 0, #fde725 at 1 (_cm_listed.py, first and last rows).
        assert_eq!(hex(viridis(0.0)), "#440154");
        assert_eq!(hex(viridis(1.0)), "#fde725");
        assert_eq!(hex(viridis(f64::NAN)), "#440154");
    }

    #[test]
    fn every_class_has_its_own_colour() {
        let mut seen: Vec<String> = Termination::ALL
            .iter()
            .map(|t| hex(class_colour(*t)))
            .collect();
        seen.sort();
        seen.dedup();
        assert_eq!(seen.len(), Termination::ALL.len());
    }
}
