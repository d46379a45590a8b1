//! The request layer's shared checks: refusals that the command line, the Python package and
//! the sweep file make alike, in one place (a later issue moves the whole request here: a
//! `Case` from named SI inputs, material, criteria, numerics).

#![deny(clippy::float_cmp)]

use crate::error::InputError;

/// A fixed step (`dt`) and error control (`tolerance`) are two ways of choosing the step, not
/// settings to combine: given both, the tolerance would still shorten the fixed step where the
/// local error exceeds it (a fixed-step result of 422.13 kN/m instead of 430.03 once came out
/// of Python), so both together are refused, as the command line refuses `--dt` with
/// `--tolerance`.
pub fn fixed_step_or_tolerance(dt: Option<f64>, tolerance_given: bool) -> Result<(), InputError> {
    match (dt, tolerance_given) {
        (Some(dt), true) => Err(InputError::new(
            "dt",
            dt,
            "cannot be given with tolerance: a fixed step (dt) or error control (tolerance), not both",
        )),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dt_with_tolerance_is_refused_naming_dt() {
        let e = fixed_step_or_tolerance(Some(1e-4), true).unwrap_err();
        assert_eq!(e.field, "dt");
        assert!(e.allowed.contains("not both"), "{e}");
        assert!(fixed_step_or_tolerance(Some(1e-4), false).is_ok());
        assert!(fixed_step_or_tolerance(None, true).is_ok());
    }
}
