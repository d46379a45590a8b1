//! The snapshots and energies of a Brillouin-Villat run (issue 13, model-bv.md BV3, BV8): the
//! pressure on the wetted patch d < s < c only (the dry part s < d carries none and is not
//! sampled) and the bulk fluid energy with the rear point at t + d, from the run's history and
//! its frozen moving wake, as [`super`] does for the base model.

use super::{StateAt, SNAPSHOT_POINTS};
use crate::fluid::energy::EnergyResolution;
use crate::fluid::pressure::PressureGrid;
use crate::fluid::wake::moving::MovingWake;
use crate::model::Model;
use crate::separation::energy::bulk_energy;
use crate::separation::rear::sine_coefficients;
use crate::separation::table::Part;
use crate::solver::History;

/// The pressure on the patch of `st` (nondimensional) at the theta midpoints of
/// [`SNAPSHOT_POINTS`], s = d + l (1 - cos theta)/2: returns (s, p). The first point lies
/// l sin^2(pi/1024) ~ 1e-5 l above d, the last as far below c.
pub(super) fn patch_pressure(model: &Model, st: &StateAt) -> (Vec<f64>, Vec<f64>) {
    let table = model.patch_table();
    let (mut vals, mut scratch) = table.values();
    table.eval_into(st.d, st.c, Part::Spectral, &mut vals, &mut scratch);
    let grid = PressureGrid::midpoints(SNAPSHOT_POINTS, model.sine_terms);
    let mut an = vec![0.0; model.sine_terms];
    sine_coefficients(&vals, &st.a, &st.a_dot, &st.a_ddot, &mut an);
    let l = st.c - st.d;
    let mut p = vec![0.0; grid.len()];
    // C_b = -beta H (the base model's singular coefficient, as the flow's own profile); C_a = 0
    // where (9') holds (TE and BV).
    grid.sine_series(l, &an, -st.beta_h, &mut p);
    let s = grid.s_over_c.iter().map(|f| st.d + l * f).collect();
    (s, p)
}

/// Whether step i of `h` is an accepted point whose wake ends at its own rear point: its panel
/// count's last node is at (t_i + d_i, t_i) (not the interpolated end point, whose open
/// panel was never frozen).
pub(super) fn accepted(h: &History, wake: &MovingWake, i: usize) -> bool {
    let n = h.wake_len[i];
    let tol = 1e-12 * h.t[i].max(1.0);
    n > 0
        && n <= wake.len()
        && (wake.times()[n - 1] - h.t[i]).abs() <= tol
        && (wake.xi()[n - 1] - (h.t[i] + h.d[i])).abs() <= tol
}

/// The bulk fluid energy at step i (BV8) with the cells frozen up to it (units rho alpha^2
/// U^2 L^2).
pub(super) fn fluid_energy(model: &Model, h: &History, wake: &MovingWake, i: usize) -> f64 {
    let table = model.patch_table();
    let (mut vals, mut scratch) = table.values();
    table.eval_into(h.d[i], h.c[i], Part::Spectral, &mut vals, &mut scratch);
    let mut w = wake.clone();
    w.truncate(h.wake_len[i]);
    // The wake ends at the rear point t_i + d_i: no open cell.
    bulk_energy(
        &vals,
        &w,
        0.0,
        h.t[i],
        h.a_at(i),
        h.a_dot_at(i),
        EnergyResolution::default(),
    )
}
