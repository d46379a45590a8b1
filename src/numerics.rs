//! Numerical settings, all in one place with their reasons (model.md 3.2).

use crate::error::{check_count, check_open_closed, InputError};
use serde::{Deserialize, Serialize};

/// Numerical settings of a run. Every default gives a converged answer for the paper's case
/// (see `tests/convergence.rs` and the README).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Numerics {
    /// Time step in units of L/U; `None` = automatic: min(1e-3, 0.25 / omega_max), omega_max
    /// the highest dry natural frequency sqrt(gamma/mu) lambda_max^2. Heun is weakly unstable on
    /// the imaginary axis (model.md 3.2: dt = 2e-3 blows up with 7 modes); omega dt <= 0.25
    /// keeps the growth of the top mode negligible over a run. Convergence (README): the rigid
    /// plate's boundaries move by < 0.001 m/s from dt = 1e-3 to 2.5e-4; the paper's elastic case
    /// (dt = 5.9e-4) has its peak within 0.1 % of the dt -> 0 value 432.7 kN/m.
    pub dt: Option<f64>,
    /// Largest time simulated, L/U; a run with no event by then ends `time_limit`.
    pub t_max: f64,
    /// Gauss-Legendre points in theta for the modal integrals (128 is ample, model.md 3.2).
    pub quadrature: usize,
    /// Sine terms n = 1..N_c in the bilinear form and the pressure; `None` = automatic:
    /// ceil(lambda_max) + 16 (at least 16). The coefficients C_n of psi_k^(d) on (0, c) fall to
    /// round-off (3e-13) past n ~ lambda_max + 12 (examples/spectral_decay.rs): 34 terms for 7
    /// modes, where model.md 3.2 used 48, and 49 for 12 modes, where 48 would truncate.
    pub sine_terms: Option<usize>,
    /// Largest change of c in one step: the step shrinks where c_dot is large, so that the
    /// contact point is followed through its rapid advance.
    pub max_dc: f64,
    /// c at or below which the plate has left the water (model.md 3.2: 1e-4).
    pub c_exit: f64,
    /// 1 + c_dot at or above which the contact point is taken to jump (the wetting jump):
    /// the bracket of model.md 2.6 has practically vanished.
    pub jump_speed: f64,
    /// Points along the wetted length where the pressure minimum is sought each step.
    pub pressure_points: usize,
    /// Points along the plate where the bending stress maximum is sought each step.
    pub stress_points: usize,
    /// Largest number of time steps before a run is declared `failed` (a guard against a
    /// runaway step-size reduction; a paper-case run takes about 1000).
    pub max_steps: usize,
}

impl Default for Numerics {
    fn default() -> Self {
        Self {
            dt: None,
            t_max: 3.0,
            quadrature: 128,
            sine_terms: None,
            max_dc: 0.01,
            c_exit: 1e-4,
            jump_speed: 200.0,
            pressure_points: 64,
            stress_points: 101,
            max_steps: 40_000,
        }
    }
}

impl Numerics {
    /// The number of sine terms used: the given one, or the automatic choice for the highest
    /// wavenumber lambda_max.
    pub fn sine_terms_for(&self, lambda_max: f64) -> usize {
        self.sine_terms
            .unwrap_or_else(|| (lambda_max.ceil() as usize + 16).max(16))
    }

    /// The time step used: the given one, or the automatic choice for this stiffness.
    pub fn step(&self, omega_max: f64) -> f64 {
        self.dt.unwrap_or_else(|| {
            if omega_max > 0.0 {
                (0.25 / omega_max).min(1e-3)
            } else {
                1e-3
            }
        })
    }

    /// Largest omega_max dt accepted for a given time step: Heun's amplification on the
    /// imaginary axis is sqrt(1 + (omega dt)^4 / 4) per step, so beyond ~0.5 the top mode grows
    /// by orders of magnitude over a run (the paper's case at dt = 2e-3, omega dt = 0.85, ends
    /// in a spurious class with an energy error of 870 %).
    pub const MAX_OMEGA_DT: f64 = 0.5;

    /// Checks a given time step against the plate's highest dry frequency omega_max.
    pub fn check_stability(&self, omega_max: f64) -> Result<(), InputError> {
        if let Some(dt) = self.dt {
            if omega_max * dt > Self::MAX_OMEGA_DT {
                return Err(InputError::new(
                    "dt",
                    dt,
                    format!(
                        "too long for this plate's stiffest mode: omega_max dt = {:.3} must be <= {} \
                         (dt <= {:.3e}; or leave dt to the automatic choice)",
                        omega_max * dt,
                        Self::MAX_OMEGA_DT,
                        Self::MAX_OMEGA_DT / omega_max
                    ),
                ));
            }
        }
        Ok(())
    }

    pub fn validate(&self) -> Result<(), InputError> {
        if let Some(dt) = self.dt {
            check_open_closed("dt", dt, 0.0, 0.01)?;
        }
        check_open_closed("t_max", self.t_max, 0.0, 100.0)?;
        check_count("quadrature", self.quadrature, 16, 1024)?;
        if let Some(n) = self.sine_terms {
            check_count("sine_terms", n, 8, 256)?;
        }
        check_open_closed("max_dc", self.max_dc, 0.0, 0.1)?;
        check_open_closed("c_exit", self.c_exit, 0.0, 0.01)?;
        check_open_closed("jump_speed", self.jump_speed, 10.0, 1e6)?;
        check_count("pressure_points", self.pressure_points, 8, 4096)?;
        check_count("stress_points", self.stress_points, 3, 4096)?;
        check_count("max_steps", self.max_steps, 1, 1_000_000)?;
        Ok(())
    }
}
