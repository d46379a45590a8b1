//! Bulk kinetic energy of the flow with the rear point at a = t + d; model-bv.md BV8.
//!
//! E_f = (1/2) int phi phi_y dx on y = 0, computed directly (not from the power balance), by
//! the trailing edge's computation ([`crate::fluid::energy::energy_of`], model.md 2.11) with the
//! patch (d, c) in place of (0, c): phi~ on the wake 0 < x < a (the cells of [`MovingWake`]),
//! on the patch the stream-function term of the C_n\[W\] on (d, c) and the wake's term with
//! the wake length a and the width l = c - d. For d = 0 it is the base model's energy (tested).

use super::patch::PatchValues;
use crate::fluid::energy::{energy_of, EnergyResolution};
use crate::fluid::wake::moving::MovingWake;

/// E_f at time t with the rear point at t + d and the spray root at t + c (`vals` holds the
/// spectral entries at (d, c)); the wake is frozen up to t + d, or continued with the open
/// cell's `open_g1` if it ends before. Units rho alpha^2 U^2 L^2.
#[allow(clippy::too_many_arguments)] // the state spelt out as in BV8
pub fn bulk_energy(
    vals: &PatchValues,
    wake: &MovingWake,
    open_g1: f64,
    t: f64,
    a: &[f64],
    a_dot: &[f64],
    res: EnergyResolution,
) -> f64 {
    let (d, l) = (vals.d, vals.width());
    let (c0, c1) = (vals.spectral(0), vals.spectral(1));
    let cw: Vec<f64> = (0..vals.layout.nc)
        .map(|n| {
            (0..a.len())
                .map(|k| a_dot[k] * c0[(n, k)] - a[k] * c1[(n, k)])
                .sum()
        })
        .collect();
    let table = wake.potential_table();
    let phi = |x: f64| wake.potential_from(&table, x, open_g1);
    energy_of(&cw, (t + d, l), &phi, res)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fluid::modal::ModalValues;
    use crate::fluid::quadrature::ThetaRule;
    use crate::fluid::wake::Wake;
    use crate::plate::Modes;

    /// d = 0 is the base model's bulk energy (same formulas, same resolution).
    #[test]
    fn attached_energy_equals_the_base_energy() {
        let modes = Modes::new(3);
        let rule = ThetaRule::new(128);
        let (t, c) = (0.3, 0.45);
        let (mut pw, mut w) = (MovingWake::default(), Wake::default());
        // The same nodes at the time levels (d = 0: xi_j = t_j, g3 = g2).
        for j in 1..=30 {
            let x = 0.01 * j as f64;
            let g1 = -2.0 + (3.0 * x).sin();
            pw.push(x, 0.0, g1, 0.1 * x);
            w.push(x, g1, 0.1 * x);
        }
        let (a, ad) = ([0.2, 0.18, 0.004], [-1.1, -0.3, 0.05]);
        let res = EnergyResolution::default();
        let v = super::super::patch::PatchValues::direct(&modes, &rule, 24, 0.0, c);
        let e = bulk_energy(&v, &pw, 0.0, t, &a, &ad, res);
        let base = ModalValues::direct(&modes, &rule, 24, c);
        let eb = crate::fluid::energy::bulk_energy(&base, &w, t, &a, &ad, res);
        // One computation: the same bits (the wake's potential is the same function at d = 0).
        assert_eq!(e.to_bits(), eb.to_bits(), "{e} vs {eb}");
    }
}
