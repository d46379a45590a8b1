//! Everything a run needs that depends only on the number of modes and the numerics: the modes,
//! the theta quadrature, the Chebyshev table of modal integrals and the sampling grids. Built
//! once and shared by reference between all runs of a sweep.

use crate::error::{check_count, InputError};
use crate::fluid::modal::ModalTable;
use crate::fluid::pressure::PressureGrid;
use crate::fluid::quadrature::ThetaRule;
use crate::numerics::Numerics;
use crate::plate::Modes;

/// Upper end of the c range of the table: a little beyond 1 so that predictor stages and the
/// step that crosses c = 1 are evaluated on the same interpolant. Not much more: beyond s = 1
/// the analytic continuation of psi_k grows like e^{lambda_k (s - 1)} and would dominate the fit.
pub const C_HI: f64 = 1.1;

#[derive(Debug, Clone)]
pub struct Model {
    pub modes: Modes,
    pub rule: ThetaRule,
    pub table: ModalTable,
    /// Pressure sampling points in theta on the wetted length.
    pub pressure_grid: PressureGrid,
    /// s_j along the whole plate for the bending stress.
    pub stress_s: Vec<f64>,
    /// psi_k''(s_j), row-major j * n + k.
    pub stress_psi2: Vec<f64>,
    pub sine_terms: usize,
    pub quadrature: usize,
}

impl Model {
    /// The model for `n_modes` dry modes (2 = rigid plate, up to [`MODES_MAX`]) and the
    /// numerics' quadrature, sine terms and sampling grids, which are validated here.
    ///
    /// [`MODES_MAX`]: crate::params::MODES_MAX
    pub fn new(n_modes: usize, numerics: &Numerics) -> Result<Self, InputError> {
        check_count("modes", n_modes, 2, crate::params::MODES_MAX)?;
        numerics.validate()?;
        Ok(Self::build(n_modes, numerics))
    }

    fn build(n_modes: usize, numerics: &Numerics) -> Self {
        let modes = Modes::new(n_modes);
        let rule = ThetaRule::new(numerics.quadrature);
        let lmax = (0..n_modes).map(|k| modes.lambda(k)).fold(0.0, f64::max);
        // Chebyshev degree in c: the entries oscillate like cos(lambda c) on (0, C_HI); with
        // 30 + 1.05 lambda_max terms the interpolant matches direct quadrature to ~1e-13 for
        // every mode count allowed (examples/table_accuracy.rs, tests/properties.rs).
        let degree = 30 + (1.05 * lmax).ceil() as usize;
        let sine_terms = numerics.sine_terms_for(lmax);
        let table = ModalTable::build(&modes, &rule, sine_terms, C_HI, degree);
        let pressure_grid = PressureGrid::midpoints(numerics.pressure_points, sine_terms);
        let ns = numerics.stress_points;
        let stress_s: Vec<f64> = (0..ns).map(|j| j as f64 / (ns - 1) as f64).collect();
        let mut stress_psi2 = Vec::with_capacity(ns * n_modes);
        for s in &stress_s {
            for k in 0..n_modes {
                stress_psi2.push(modes.eval(k, *s)[2]);
            }
        }
        Self {
            modes,
            rule,
            table,
            pressure_grid,
            stress_s,
            stress_psi2,
            sine_terms,
            quadrature: numerics.quadrature,
        }
    }

    pub fn n_modes(&self) -> usize {
        self.modes.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_mode_counts_and_numerics_are_input_errors_not_panics() {
        let num = Numerics::default();
        for n in [0, 1, crate::params::MODES_MAX + 1] {
            let e = Model::new(n, &num).expect_err("out of range");
            assert_eq!(e.field, "modes", "{e}");
        }
        let bad = Numerics {
            quadrature: 3,
            ..Numerics::default()
        };
        assert_eq!(
            Model::new(2, &bad).expect_err("too few").field,
            "quadrature"
        );
        assert_eq!(Model::new(2, &num).expect("valid").n_modes(), 2);
    }
}
