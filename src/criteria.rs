//! Design criteria applied to a run's extremes: the largest bending stress against the yield
//! stress, and the lowest pressure against the vapour pressure of water. Where the ambient
//! pressure plus the lowest gauge pressure of the model (\[P\] section 4, model.md 2.7) falls below
//! the vapour pressure, the linearised model's suction is not physical: the water would cavitate
//! or the plate ventilate.

#![deny(clippy::float_cmp)]

use crate::error::{check_closed, check_open_closed, InputError};
use crate::termination::Termination;
use serde::{Deserialize, Serialize};

/// Standard atmosphere at sea level, kPa.
pub const AMBIENT_PRESSURE_KPA: f64 = 101.325;
/// Vapour pressure of water at 20 C, kPa (2.339 kPa, IAPWS-95; printed to the digits used).
pub const VAPOUR_PRESSURE_KPA: f64 = 2.34;

/// The yield stresses taken, Pa: 1 MPa (below any structural material: lead yields at about
/// 5 MPa) to 100 GPa. A yield stress of 1e-300 Pa was once taken and gave a `stress_to_yield`
/// of 1e305, printed with 300 digits.
pub const YIELD_STRESS_PA: (f64, f64) = (1e6, 1e11);

/// Checks a yield stress against [`YIELD_STRESS_PA`] (field `yield_stress_pa`).
pub fn check_yield_stress(y: f64) -> Result<(), InputError> {
    check_closed("yield_stress_pa", y, YIELD_STRESS_PA.0, YIELD_STRESS_PA.1)
}

/// The limits a run is judged against.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Criteria {
    /// Yield stress of the plate, Pa; unknown for a plate given by its rigidity alone.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yield_stress_pa: Option<f64>,
    /// Absolute pressure of the undisturbed surface, kPa.
    pub ambient_pressure_kpa: f64,
    /// Pressure below which the water cavitates, kPa.
    pub vapour_pressure_kpa: f64,
}

impl Default for Criteria {
    fn default() -> Self {
        Self {
            yield_stress_pa: None,
            ambient_pressure_kpa: AMBIENT_PRESSURE_KPA,
            vapour_pressure_kpa: VAPOUR_PRESSURE_KPA,
        }
    }
}

impl Criteria {
    /// Every limit in its range (canonical field names): ambient in (0, 1e5] kPa, vapour in
    /// [0, ambient), yield in [1e6, 1e11] Pa.
    pub fn validate(&self) -> Result<(), InputError> {
        check_open_closed("ambient_pressure_kpa", self.ambient_pressure_kpa, 0.0, 1e5)?;
        check_closed("vapour_pressure_kpa", self.vapour_pressure_kpa, 0.0, 1e5)?;
        if self.vapour_pressure_kpa >= self.ambient_pressure_kpa {
            return Err(InputError::new(
                "vapour_pressure_kpa",
                self.vapour_pressure_kpa,
                format!(
                    "must be below ambient_pressure_kpa = {} (water boiling at rest)",
                    crate::error::show(self.ambient_pressure_kpa)
                ),
            ));
        }
        if let Some(y) = self.yield_stress_pa {
            check_yield_stress(y)?;
        }
        Ok(())
    }

    /// Largest bending stress over the yield stress; `None` when the yield stress is unknown,
    /// NaN when the stress is: a failed run, or a rigid plate (`elastic` false), which does
    /// not bend in the model, so that its zero stress is no verdict on the real plate.
    pub fn stress_to_yield(&self, max_bending_stress_mpa: f64, elastic: bool) -> Option<f64> {
        self.yield_stress_pa.map(|y| match elastic {
            true => max_bending_stress_mpa * 1e6 / y,
            false => f64::NAN,
        })
    }

    /// Whether the lowest absolute pressure, ambient + gauge minimum, falls below the vapour
    /// pressure of a run that ended in `class`; `None` when that minimum is not known: a failed
    /// run, or a wetting jump, whose lowest pressure is the end spike of model.md 2.6 (not
    /// converged in the time step: -138, -134 and -192 kPa at dt = 5.9e-4, 2.5e-4 and 1.25e-4
    /// for a 40 mm steel plate at V = 8 m/s).
    pub fn cavitation(&self, min_pressure_kpa: f64, class: Termination) -> Option<bool> {
        let known = min_pressure_kpa.is_finite()
            && !matches!(class, Termination::Failed | Termination::WettingJump);
        known.then_some(self.ambient_pressure_kpa + min_pressure_kpa < self.vapour_pressure_kpa)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cavitation_is_ambient_plus_gauge_below_vapour() {
        let c = Criteria::default();
        let wet = Termination::FullyWetted;
        // The paper's elastic case reaches -127.8 kPa gauge (absolute -26.5 kPa): cavitates;
        // its rigid run -68.2 kPa (absolute 33.1 kPa): does not.
        assert_eq!(c.cavitation(-127.8, wet), Some(true));
        assert_eq!(c.cavitation(-68.2, wet), Some(false));
        // The threshold itself: -(101.325 - 2.34) = -98.985 kPa gauge.
        assert_eq!(c.cavitation(-98.98, wet), Some(false));
        assert_eq!(c.cavitation(-98.99, wet), Some(true));
        assert_eq!(c.cavitation(f64::NAN, wet), None);
        // No verdict from a failed run or from a wetting jump's unconverged end spike.
        assert_eq!(c.cavitation(-500.0, Termination::WettingJump), None);
        assert_eq!(c.cavitation(-500.0, Termination::Failed), None);
    }

    #[test]
    fn stress_to_yield_needs_a_yield_stress() {
        let c = Criteria::default();
        assert_eq!(c.stress_to_yield(160.0, true), None);
        let c = Criteria {
            yield_stress_pa: Some(320e6),
            ..c
        };
        assert!((c.stress_to_yield(160.0, true).unwrap() - 0.5).abs() < 1e-15);
        assert!(c.stress_to_yield(f64::NAN, true).unwrap().is_nan());
        // A rigid plate's zero stress is no verdict.
        assert!(c.stress_to_yield(0.0, false).unwrap().is_nan());
    }

    #[test]
    fn limits_out_of_range_are_named() {
        let bad = Criteria {
            vapour_pressure_kpa: 200.0,
            ..Criteria::default()
        };
        assert_eq!(bad.validate().unwrap_err().field, "vapour_pressure_kpa");
        let bad = Criteria {
            ambient_pressure_kpa: 0.0,
            ..Criteria::default()
        };
        assert_eq!(bad.validate().unwrap_err().field, "ambient_pressure_kpa");
        // A yield stress no material has: 1 Pa would make every plate yield a million times.
        for y in [1e-300, 1.0, 999e3, 2e11] {
            let bad = Criteria {
                yield_stress_pa: Some(y),
                ..Criteria::default()
            };
            let e = bad.validate().unwrap_err();
            assert_eq!(e.field, "yield_stress_pa", "{y}");
            assert!(
                e.allowed.contains("[1000000, 100000000000]"),
                "{}",
                e.allowed
            );
        }
        let ok = Criteria {
            yield_stress_pa: Some(1e6),
            ..Criteria::default()
        };
        assert!(ok.validate().is_ok());
    }
}
