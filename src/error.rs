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
    /// The value is written as [`Shown`]: a float as [`show`] writes it (1e300, not 301 digits).
    pub fn new(field: impl Into<String>, value: impl Shown, allowed: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            value: value.shown(),
            allowed: allowed.into(),
        }
    }
}

/// A float for a message: as Rust writes it (the shortest text that reads back to the same
/// value) between 1e-4 and 1e16, in exponent form outside (1e300, 2.5e-7), so that a huge or
/// tiny input never prints as hundreds of digits.
pub fn show(x: f64) -> String {
    let a = x.abs();
    if !x.is_finite() || a == 0.0 || (1e-4..1e16).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// An input value as an error message shows it.
pub trait Shown {
    fn shown(&self) -> String;
}

impl Shown for f64 {
    fn shown(&self) -> String {
        show(*self)
    }
}

impl Shown for str {
    fn shown(&self) -> String {
        self.to_string()
    }
}

impl Shown for String {
    fn shown(&self) -> String {
        self.clone()
    }
}

impl<T: Shown + ?Sized> Shown for &T {
    fn shown(&self) -> String {
        (**self).shown()
    }
}

macro_rules! shown_by_display {
    ($($t:ty),*) => {$(
        impl Shown for $t {
            fn shown(&self) -> String {
                self.to_string()
            }
        }
    )*};
}
shown_by_display!(usize, u32, u64, i32, i64);

/// Checks lo < x <= hi (open below) for a finite x.
pub fn check_open_closed(field: &str, x: f64, lo: f64, hi: f64) -> Result<(), InputError> {
    if x.is_finite() && x > lo && x <= hi {
        Ok(())
    } else {
        Err(InputError::new(
            field,
            x,
            format!("must be in ({}, {}]", show(lo), show(hi)),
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
            x,
            format!("must be in [{}, {}]", show(lo), show(hi)),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn huge_and_tiny_values_print_in_exponent_form() {
        let e = check_open_closed("u_m_s", 1e300, 0.0, 1e3).unwrap_err();
        assert_eq!(e.to_string(), "u_m_s = 1e300: must be in (0, 1000]");
        assert_eq!(show(1e-300), "1e-300");
        assert_eq!(show(-2.5e-7), "-2.5e-7");
        // Ordinary values as written, and every value reads back to itself.
        for (x, text) in [(0.005, "0.005"), (24.0, "24"), (8.6, "8.6"), (0.0, "0")] {
            assert_eq!(show(x), text);
        }
        for x in [1e300, 1e-300, 0.1 + 0.2, 1e16, 9.999e15, f64::MIN_POSITIVE] {
            assert_eq!(
                show(x).parse::<f64>().unwrap().to_bits(),
                x.to_bits(),
                "{x}"
            );
        }
        assert_eq!(show(f64::NAN), "NaN");
    }
}
