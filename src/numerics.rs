//! Numerical settings, all in one place with their reasons (docs/numerics.md).

use crate::error::{check_closed, check_count, InputError};
use crate::params::Separation;
use serde::{Deserialize, Serialize};

/// Numerical settings of a run. Every default gives a converged answer: the convergence study
/// (`examples/convergence.rs`, README) compares the defaults with a 100 times tighter
/// tolerance on cases of every class.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Numerics {
    /// Local error tolerance of the error-controlled stepper (docs/numerics.md, "Error
    /// control"): relative to max(1, |y|) for t, c and the rigid modes, to the run's own
    /// curvature scale for the elastic modes, and to the run's force scale for the force.
    /// 2e-6 puts every reported number of the convergence study within 0.5 % (t_end within
    /// 1e-4) of the run at 2e-8; the error falls like tolerance^(3/4).
    pub tolerance: f64,
    /// Fixed time step in units of L/U, for convergence studies: the same integrator at steps
    /// of dt in t (`None`, the default: error control at `tolerance`). The stiff structural
    /// part is integrated exactly, so any dt is stable; dt sets the accuracy (the error falls
    /// like dt^3 for the elastic modes, like dt^2 at most through the wake). A step is
    /// shortened only where its local error estimate exceeds 1e-3, the loosest tolerance
    /// (`solver::control::FIXED_GUARD`), where dt does not resolve the run at all, so that no
    /// class depends on dt.
    pub dt: Option<f64>,
    /// Largest time simulated, L/U, in [1e-4, 100]; a run with no event by then ends
    /// `time_limit`.
    pub t_max: f64,
    /// Gauss-Legendre points in theta for the reference modal integrals (128 is ample,
    /// model.md 3.2); the table itself is sampled by its own rule (docs/numerics.md).
    pub quadrature: usize,
    /// Sine terms n = 1..N_c in the bilinear form and the pressure; `None` = automatic:
    /// ceil(lambda_max) + 16 (at least 16). The coefficients C_n of psi_k^(d) on (0, c) fall to
    /// round-off (3e-13) past n ~ lambda_max + 12 (examples/spectral_decay.rs): 34 terms for 7
    /// modes, where model.md 3.2 used 48, and 49 for 12 modes, where 48 would truncate.
    pub sine_terms: Option<usize>,
    /// Points along the wetted length where the pressure minimum is sought each step.
    pub pressure_points: usize,
    /// Points along the plate where the bending stress maximum is sought each step.
    pub stress_points: usize,
    /// Largest number of steps of an error-controlled run before it is declared `failed` (a
    /// guard against a runaway step-size reduction, counting rejected attempts; the paper's
    /// case takes 309 at the default tolerance, about 1 000 at 2e-8). A fixed-step run may take
    /// 1.25 t_max / dt + 1000.
    pub max_steps: usize,
}

impl Default for Numerics {
    fn default() -> Self {
        Self {
            tolerance: Self::TOLERANCE,
            dt: None,
            t_max: 3.0,
            quadrature: 128,
            sine_terms: None,
            pressure_points: 64,
            stress_points: 101,
            max_steps: 50_000,
        }
    }
}

impl Numerics {
    /// The default tolerance (see [`Numerics::tolerance`]).
    pub const TOLERANCE: f64 = 2e-6;
    /// Tightest and loosest tolerance accepted: below 1e-9 the table's round-off (1e-13
    /// relative) and the error estimate meet; above 1e-3 no reported digit would be earned.
    pub const TOLERANCE_RANGE: (f64, f64) = (1e-9, 1e-3);
    /// Loosest tolerance accepted with the Brillouin-Villat separation ([`Numerics::validate_for`]):
    /// the default.
    pub const BV_TOLERANCE_MAX: f64 = 2e-6;
    /// Longest fixed step accepted with the Brillouin-Villat separation: at 1e-3 the elastic
    /// paper case reverses at 0.17741 as at the default tolerance; at 1e-2 at 0.221 (the step
    /// jumps over the reversal, exit 0 before this bound).
    pub const BV_DT_MAX: f64 = 1e-3;
    /// Shortest and longest fixed step accepted: dt = 1e-7 already takes ~5e6 steps for the
    /// paper's case (hours); beyond 0.01 the start of the run is not resolved.
    pub const DT_RANGE: (f64, f64) = (1e-7, 0.01);
    /// Shortest and longest t_max accepted: the first point of a run lies at t_max / 2 or
    /// before (`solver::start`), and at least at c = 1e-6, t = 1e-6 / c_dot(0), at most 7.3e-6
    /// (c_dot(0) is at least 0.1375, its value as V -> 0), so a time limit from 1e-4 falls
    /// after it; before that the run is the self-similar start, whose end no event marks.
    pub const T_MAX_RANGE: (f64, f64) = (1e-4, 100.0);

    /// The number of sine terms used: the given one, or the automatic choice for the highest
    /// wavenumber lambda_max.
    pub fn sine_terms_for(&self, lambda_max: f64) -> usize {
        self.sine_terms
            .unwrap_or_else(|| (lambda_max.ceil() as usize + 16).max(16))
    }

    /// The bound on the number of steps of a run: `max_steps` under error control; with a
    /// fixed step, room for t_max / dt steps and the shortened steps around failed attempts.
    pub fn step_bound(&self) -> usize {
        match self.dt {
            Some(dt) => self
                .max_steps
                .max((1.25 * self.t_max / dt).ceil() as usize + 1000),
            None => self.max_steps,
        }
    }

    pub fn validate(&self) -> Result<(), InputError> {
        let (lo, hi) = Self::TOLERANCE_RANGE;
        check_closed("tolerance", self.tolerance, lo, hi)?;
        if let Some(dt) = self.dt {
            let (lo, hi) = Self::DT_RANGE;
            check_closed("dt", dt, lo, hi)?;
        }
        let (lo, hi) = Self::T_MAX_RANGE;
        check_closed("t_max", self.t_max, lo, hi)?;
        check_count("quadrature", self.quadrature, 16, 1024)?;
        if let Some(n) = self.sine_terms {
            check_count("sine_terms", n, 8, 256)?;
        }
        check_count("pressure_points", self.pressure_points, 8, 4096)?;
        check_count("stress_points", self.stress_points, 3, 4096)?;
        check_count("max_steps", self.max_steps, 100, 10_000_000)?;
        Ok(())
    }

    /// [`Numerics::validate`], and the tolerance the separation model resolves: the
    /// Brillouin-Villat rear point's reversal is a located event of the law
    /// (`crate::rear::brillouin_villat`), but an event on a derived quantity (its speed, from
    /// the accepted rear points), and on the second-order wake the steps are few: on an elastic
    /// map of the paper plate (alpha 3-13 deg x V 1-9 m/s, 54 cells) against tolerance 2e-8,
    /// the default keeps every class and t_end within 7e-4, while 5e-6 steps over two
    /// reversals (t_end 0.04 late) and 1e-5 over nine (docs/separation.md). So the bound is
    /// the default until the reversal is the start of a retreat (model-bv-retreat.md).
    pub fn validate_for(&self, separation: Separation) -> Result<(), InputError> {
        self.validate()?;
        if let (Separation::BrillouinVillat, Some(dt)) = (separation, self.dt) {
            check_closed("dt", dt, Self::DT_RANGE.0, Self::BV_DT_MAX).map_err(|e| InputError {
                allowed: format!(
                    "{} with separation brillouin_villat (longer steps jump over the rear point's reversal)",
                    e.allowed
                ),
                ..e
            })?;
        }
        if separation == Separation::BrillouinVillat && self.dt.is_none() {
            check_closed(
                "tolerance",
                self.tolerance,
                Self::TOLERANCE_RANGE.0,
                Self::BV_TOLERANCE_MAX,
            )
            .map_err(|e| InputError {
                allowed: format!(
                    "{} with separation brillouin_villat (looser tolerances do not resolve the rear point's reversal)",
                    e.allowed
                ),
                ..e
            })?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tolerance_and_dt_ranges_are_checked_by_name() {
        assert!(Numerics::default().validate().is_ok());
        for tol in [0.0, 1e-10, 2e-3, f64::NAN, -1e-6] {
            let n = Numerics {
                tolerance: tol,
                ..Numerics::default()
            };
            let e = n.validate().expect_err("out of range");
            assert_eq!(e.field, "tolerance", "{e}");
            assert_eq!(e.allowed, "must be in [1e-9, 0.001]");
        }
        for dt in [0.0, 1e-8, 0.02, f64::INFINITY] {
            let n = Numerics {
                dt: Some(dt),
                ..Numerics::default()
            };
            assert_eq!(n.validate().expect_err("out of range").field, "dt");
        }
    }

    #[test]
    fn a_fixed_step_has_room_for_its_steps() {
        let n = Numerics {
            dt: Some(1e-6),
            t_max: 1.0,
            ..Numerics::default()
        };
        assert!(n.step_bound() >= 1_250_000);
        assert_eq!(Numerics::default().step_bound(), 50_000);
    }
}
