//! The request layer's shared parts: a `Case` from named SI inputs ([`NamedCase`]) and the
//! refusals that the command line, the Python package and the sweep file make alike, in one
//! place (material, criteria and numerics are still resolved by each front end: issue 27).

#![deny(clippy::float_cmp)]

use crate::error::InputError;
use crate::params::{Case, Environment, Plate, Separation};

/// One impact as the front ends name it: SI inputs, each plate input optional (the preset's
/// where absent), the trailing-edge separation and no damping (set on the case afterwards).
#[derive(Debug, Clone, Copy)]
pub struct NamedCase {
    /// The plate the absent plate inputs come from.
    pub preset: Plate,
    pub length_m: Option<f64>,
    pub thickness_m: Option<f64>,
    pub density_kg_m3: Option<f64>,
    pub rigidity_n_m: Option<f64>,
    pub u_m_s: f64,
    pub alpha_deg: f64,
    pub v_m_s: f64,
    pub water_density_kg_m3: f64,
    pub gravity_m_s2: f64,
    pub modes: usize,
}

impl NamedCase {
    /// The validated case ([`Case::validate`]: every input within its range, by its field
    /// name).
    pub fn case(&self) -> Result<Case, InputError> {
        let base = self.preset;
        let case = Case {
            plate: Plate {
                length_m: self.length_m.unwrap_or(base.length_m),
                thickness_m: self.thickness_m.unwrap_or(base.thickness_m),
                density_kg_m3: self.density_kg_m3.unwrap_or(base.density_kg_m3),
                rigidity_n_m: self.rigidity_n_m.unwrap_or(base.rigidity_n_m),
            },
            u_m_s: self.u_m_s,
            alpha_deg: self.alpha_deg,
            v_m_s: self.v_m_s,
            environment: Environment {
                water_density_kg_m3: self.water_density_kg_m3,
                gravity_m_s2: self.gravity_m_s2,
            },
            modes: self.modes,
            separation: Separation::TrailingEdge,
            damping_ratio: 0.0,
        };
        case.validate()?;
        Ok(case)
    }
}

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
