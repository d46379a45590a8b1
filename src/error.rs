//! Input values outside their allowed range, with the checks that produce them. Where a value
//! came from (a flag, a field of a file) is added by the caller.

#![deny(clippy::float_cmp)]

use thiserror::Error;

/// An input value outside its allowed range. `field` is the canonical name (`length_m`,
/// `alpha_deg`, ...); callers add where it came from (a flag or a field of a file).
#[derive(Debug, Clone, Error, PartialEq)]
#[error("{field} = {value}: {allowed}")]
pub struct InputError {
    pub field: String,
    pub value: String,
    pub allowed: String,
}

impl InputError {
    pub fn new(field: impl Into<String>, value: impl ToString, allowed: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }
}

/// A value as written in a message: every digit, in powers of ten when it is very small or very
/// large (1e-300, not three hundred zeros).
pub fn number(x: f64) -> String {
    if x != 0.0 && x.is_finite() && !(1e-4..1e15).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        x.to_string()
    }
}

/// Checks lo < x <= hi (open below) for a finite x.
pub fn check_open_closed(field: &str, x: f64, lo: f64, hi: f64) -> Result<(), InputError> {
    if x.is_finite() && x > lo && x <= hi {
        Ok(())
    } else {
        Err(InputError::new(
            field,
            number(x),
            format!("must be in ({lo}, {hi}]"),
        ))
    }
}

/// Checks lo <= x <= hi for a finite x.
pub fn check_closed(field: &str, x: f64, lo: f64, hi: f64) -> Result<(), InputError> {
    if x.is_finite() && x >= lo && x <= hi {
        Ok(())
    } else {
        Err(InputError::new(
            field,
            number(x),
            format!("must be in [{lo}, {hi}]"),
        ))
    }
}

/// Checks an integer lo <= n <= hi.
pub fn check_count(field: &str, n: usize, lo: usize, hi: usize) -> Result<(), InputError> {
    if (lo..=hi).contains(&n) {
        Ok(())
    } else {
        Err(InputError::new(
            field,
            n,
            format!("must be an integer in [{lo}, {hi}]"),
        ))
    }
}
