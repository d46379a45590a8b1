//! The engineering units the figures show (the documents keep SI): a plate's thickness in mm,
//! Young's modulus in GPa, its flexural rigidity in kN m. Only what is printed changes: the
//! drawing's coordinates stay the documents' values.

use crate::sweep::input::Input;

/// The factor from the input's SI value to the value shown, and the axis title with its unit.
pub(super) fn axis(input: Input) -> (f64, &'static str) {
    match input {
        Input::ThicknessM => (1e3, "plate thickness h (mm)"),
        Input::YoungsModulusPa => (1e-9, "Young's modulus E (GPa)"),
        Input::RigidityNM => (1e-3, "flexural rigidity D (kN m)"),
        other => (1.0, other.title()),
    }
}

/// "h = 54 mm", "E = 210 GPa", "D = 2860 kN m", else the input's own words ("alpha = 8.6
/// deg"): the value to 6 significant digits in the unit shown.
pub(super) fn describe(input: Input, si: f64) -> String {
    let unit = match input {
        Input::ThicknessM => "mm",
        Input::YoungsModulusPa => "GPa",
        Input::RigidityNM => "kN m",
        Input::LengthM => "m",
        _ => return input.describe(si),
    };
    format!("{} = {} {unit}", input.symbol(), number(si * axis(input).0))
}

/// A value to 6 significant digits, without trailing zeros ("54", "0.0125", "2860").
pub(super) fn number(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let digits = (5 - v.abs().log10().floor() as i32).clamp(0, 12) as usize;
    let text = format!("{v:.digits$}");
    match text.contains('.') {
        true => text.trim_end_matches('0').trim_end_matches('.').to_string(),
        false => text,
    }
}

/// A number to `n` significant digits (the hover text: the JSON holds every digit).
pub(super) fn sig(x: f64, n: usize) -> String {
    if !x.is_finite() {
        return "none".into();
    }
    if x == 0.0 {
        return "0".into();
    }
    let e = x.abs().log10().floor() as i32;
    if !(-4..6).contains(&e) {
        return format!("{:.*e}", n.saturating_sub(1), x);
    }
    let d = (n as i32 - 1 - e).max(0) as usize;
    format!("{x:.d$}")
}

/// A tick label at `v` for ticks `step` apart: fixed decimals as fine as the step, or powers
/// of ten for large or small values (Young's modulus in Pa, rigidity in N m).
pub(super) fn tick_text(v: f64, step: f64) -> String {
    let step = step.abs().max(f64::MIN_POSITIVE);
    let m = v.abs().max(step);
    if !(1e-3..1e5).contains(&m) {
        if v.abs() < 1e-9 * step {
            return "0".into(); // not "0e0" (a rigidity axis from 1e14)
        }
        let digits = (m.log10().floor() - step.log10().floor()).clamp(0.0, 6.0) as usize;
        format!("{:.*e}", digits, v)
    } else {
        let d = (-step.log10().floor()).clamp(0.0, 6.0) as usize;
        let v = if v.abs() < 1e-9 * step { 0.0 } else { v };
        format!("{v:.d$}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plate_inputs_are_shown_in_mm_gpa_and_kn_m() {
        assert_eq!(describe(Input::ThicknessM, 0.054), "h = 54 mm");
        assert_eq!(describe(Input::ThicknessM, 0.0125), "h = 12.5 mm");
        assert_eq!(describe(Input::YoungsModulusPa, 2.1e11), "E = 210 GPa");
        assert_eq!(describe(Input::RigidityNM, 2.86e6), "D = 2860 kN m");
        assert_eq!(describe(Input::AlphaDeg, 8.6), "alpha = 8.6 deg");
        assert_eq!(axis(Input::ThicknessM).1, "plate thickness h (mm)");
    }

    #[test]
    fn zero_on_an_axis_of_large_values_is_0() {
        // A rigidity axis from 1e14 had its tick at 0 labelled "0e0".
        let t = tick_text;
        assert_eq!(
            [t(0.0, 2e14), t(4e14, 2e14), t(0.0, 0.5)],
            ["0", "4e14", "0.0"]
        );
    }
}
