//! Everything a run needs that depends only on the number of modes and the numerics: the modes,
//! the theta quadrature, the Chebyshev table of modal integrals and the sampling grids. Built
//! once and shared by reference between all runs of a sweep.

use crate::error::{check_count, InputError};
use crate::fluid::modal::ModalTable;
use crate::fluid::pressure::PressureGrid;
use crate::fluid::quadrature::ThetaRule;
use crate::numerics::Numerics;
use crate::plate::Modes;
use crate::separation::table::PatchTable;
use std::sync::{Arc, Mutex, OnceLock};

/// Upper end of the c range of the table: a little beyond 1 so that predictor stages and the
/// step that crosses c = 1 are evaluated on the same interpolant. Not much more: beyond s = 1
/// the analytic continuation of psi_k grows like e^{lambda_k (s - 1)} and would dominate the fit.
pub const C_HI: f64 = 1.1;

/// Chebyshev degree per piece of the modal table.
pub const TABLE_DEGREE: usize = 14;

/// Chebyshev terms used for the spectral entries C_n[psi_k^(d)] (pressure, bulk energy): they
/// involve one mode, so on the same pieces their rho is half the core's (0.3) and 10 terms
/// leave 0.3^10 / 10! ~ 2e-12 (examples/table_accuracy.rs measures the whole table).
pub const TABLE_SPECTRAL_TERMS: usize = 10;

/// Pieces and degree of the modal table for the highest wavenumber lambda_max. The entries
/// oscillate in c at up to 2 lambda_max (the bilinear forms multiply two modes); on a piece of
/// width w the interpolation error of degree d is ~ rho^d / d! with rho = 2 lambda_max w / 4,
/// so rho = 0.6 and d = 14 would give ~1e-14 relative to the largest entry for every allowed
/// mode count (16 pieces for 7 modes, 31 for 12; examples/table_accuracy.rs,
/// tests/properties.rs). rho = 0.3 (32 pieces for 7 modes, 62 for 12) halves each piece, so the
/// table's term dropping keeps fewer terms per entry (~2 fewer of 14 for 7 modes at a tail
/// bound of 5e-15): 5 % of an elastic run's time for twice the table's memory (4 MB for 7
/// modes). At least
/// [`TABLE_MIN_PIECES`].
pub fn table_pieces(lambda_max: f64) -> (usize, usize) {
    let rho = 0.3;
    let pieces = (C_HI * 2.0 * lambda_max / (4.0 * rho)).ceil() as usize;
    (pieces.max(TABLE_MIN_PIECES), TABLE_DEGREE)
}

/// Fewest pieces of the modal table. The table drops the Chebyshev terms below its tail bound
/// relative to their piece's scale (`fluid::modal::TAIL_TOL`), except on the first piece, where the
/// entries vanish like c or c^2 and only an absolute 1e-16 may be dropped: a rigid plate's
/// entries, polynomials of degree <= 4 in c, then need ~4.4 of 14 terms on average over 16
/// pieces (every one of the 14 on a single piece). Memory: 16 x 14 x 126 entries (rigid).
pub const TABLE_MIN_PIECES: usize = 16;

/// Models kept by [`Model::shared`], the least recently used dropped first: a 12-mode model
/// holds ~35 MB, a 7-mode one ~8 MB.
pub const SHARED_MODELS: usize = 3;

/// What a model is built from (the mode count and the numerics it reads).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct ModelKey {
    n_modes: usize,
    quadrature: usize,
    sine_terms: Option<usize>,
    pressure_points: usize,
    stress_points: usize,
}

impl ModelKey {
    fn of(n_modes: usize, n: &Numerics) -> Self {
        Self {
            n_modes,
            quadrature: n.quadrature,
            sine_terms: n.sine_terms,
            pressure_points: n.pressure_points,
            stress_points: n.stress_points,
        }
    }
}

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
    /// The same by mode, k * n_s + j (for [`Model::curvature_into`]).
    stress_psi2_by_mode: Vec<f64>,
    pub sine_terms: usize,
    pub quadrature: usize,
    /// The modal integrals on the wetted patch (d, c) of the separation variant (issue 13),
    /// built on first use and then shared by every run of the model.
    patch: OnceLock<PatchTable>,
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

    /// The model for `n_modes` and `numerics` as [`Model::new`] builds it, shared with every
    /// other call in the process that asks for the same (the last [`SHARED_MODELS`] kept).
    ///
    /// A model depends on no physical parameter, only on the mode count and the numerics'
    /// quadrature, sine terms and sampling grids, and building one is most of a single run's
    /// cost (its table ~18 ms for 7 modes, the separation variant's patch table 0.1-1 s on
    /// first use): a loop of `simulate` calls, or of Python's `run()`, builds it once.
    pub fn shared(n_modes: usize, numerics: &Numerics) -> Result<Arc<Self>, InputError> {
        check_count("modes", n_modes, 2, crate::params::MODES_MAX)?;
        numerics.validate()?;
        let key = ModelKey::of(n_modes, numerics);
        static CACHE: Mutex<Vec<(ModelKey, Arc<Model>)>> = Mutex::new(Vec::new());
        // A panic while the lock was held leaves nothing half-written in the list.
        let mut cache = CACHE.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(i) = cache.iter().position(|(k, _)| *k == key) {
            let hit = cache.remove(i);
            let model = Arc::clone(&hit.1);
            cache.push(hit);
            return Ok(model);
        }
        let model = Arc::new(Self::build(n_modes, numerics));
        if cache.len() >= SHARED_MODELS {
            cache.remove(0);
        }
        cache.push((key, Arc::clone(&model)));
        Ok(model)
    }

    fn build(n_modes: usize, numerics: &Numerics) -> Self {
        let modes = Modes::new(n_modes);
        let rule = ThetaRule::new(numerics.quadrature);
        let lmax = (0..n_modes).map(|k| modes.lambda(k)).fold(0.0, f64::max);
        let sine_terms = numerics.sine_terms_for(lmax);
        let (pieces, degree) = table_pieces(lmax);
        let table = ModalTable::build_piecewise(&modes, sine_terms, C_HI, pieces, degree)
            .with_spectral_terms(TABLE_SPECTRAL_TERMS);
        let pressure_grid = PressureGrid::midpoints(numerics.pressure_points, sine_terms);
        let ns = numerics.stress_points;
        let stress_s: Vec<f64> = (0..ns).map(|j| j as f64 / (ns - 1) as f64).collect();
        let mut stress_psi2 = Vec::with_capacity(ns * n_modes);
        for s in &stress_s {
            for k in 0..n_modes {
                stress_psi2.push(modes.eval(k, *s)[2]);
            }
        }
        let mut stress_psi2_by_mode = vec![0.0; ns * n_modes];
        for j in 0..ns {
            for k in 0..n_modes {
                stress_psi2_by_mode[k * ns + j] = stress_psi2[j * n_modes + k];
            }
        }
        Self {
            modes,
            rule,
            table,
            pressure_grid,
            stress_s,
            stress_psi2,
            stress_psi2_by_mode,
            sine_terms,
            quadrature: numerics.quadrature,
            patch: OnceLock::new(),
        }
    }

    /// The patch table of the separation variant (built on the first call, ~0.1-1 s; then
    /// shared): 30 + 1.05 lambda_max Chebyshev terms in l and in s, the base table's rule for
    /// entries that oscillate like cos(2 lambda l) (docs/separation.md, ~1e-13 relative).
    pub fn patch_table(&self) -> &PatchTable {
        self.patch.get_or_init(|| {
            let lmax = (0..self.n_modes())
                .map(|k| self.modes.lambda(k))
                .fold(0.0, f64::max);
            let degree = 30 + (1.05 * lmax).ceil() as usize;
            PatchTable::build(&self.modes, &self.rule, self.sine_terms, C_HI, degree)
        })
    }

    pub fn n_modes(&self) -> usize {
        self.modes.len()
    }

    /// The curvature zeta_ss(s_j) = sum_k a_k psi_k''(s_j) at the stress points into `out`
    /// (length `stress_s.len()`): one contiguous axpy per mode, the same sums in the same order
    /// as a row-by-row dot product.
    pub fn curvature_into(&self, a: &[f64], out: &mut [f64]) {
        let ns = self.stress_s.len();
        out.fill(0.0);
        for (k, ak) in a.iter().enumerate() {
            let col = &self.stress_psi2_by_mode[k * ns..(k + 1) * ns];
            for (o, p) in out.iter_mut().zip(col) {
                *o += p * ak;
            }
        }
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
