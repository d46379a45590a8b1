//! Bulk kinetic energy of the flow with the rear point at a = t + d; model-bv.md BV8.
//!
//! E_f = (1/2) int phi phi_y dx on y = 0, computed directly (not from the power balance): phi
//! vanishes on y = 0 outside (0, b), b = t + c, so with x = b (1 - cos v)/2 the Dirichlet energy
//! is (pi/4) sum_n n phi_n^2, phi_n the sine coefficients of phi(v) (as model.md 2.11). phi is
//! known on all of (0, b):
//!
//! - on the wake 0 < x < a: phi~(x) = int_0^x g1 (the cells of [`MovingWake`]);
//! - on the patch a < x < b, sigma = x - a, theta its angle on (0, l): model.md 2.4 with the wake
//!   length a and the wetted width l, i.e. the sum of
//!   - sum_n (l/2n) C_n\[W\] sin(n theta) (the stream function),
//!   - (2/pi) phi~(a) arctan(sqrt(a (l - sigma))/sqrt(sigma (a + l))) (the wake's constant part),
//!   - and -(R/pi) int_0^sqrt(a) 2 (phi~(a - w^2) - phi~(a)) / (sqrt(l + w^2) (-(w^2 + sigma))) dw,
//!     R = sqrt(sigma (l - sigma)) (its remainder, Gauss-Legendre in w = sqrt(a - xi)).
//!
//! This is [`crate::fluid::energy::bulk_energy`] with the interval (d, c) in place of (0, c);
//! for d = 0 it is the same computation (tested). The two are still two (issue 27: the fast
//! one generalised to the rear point at t + d is what remains).

use super::patch::PatchValues;
use crate::fluid::energy::EnergyResolution;
use crate::fluid::quadrature::gauss_legendre;
use crate::fluid::wake::moving::MovingWake;
use std::f64::consts::PI;

/// The wake potential and its quadrature rule, shared by the points of one evaluation.
struct WakePotential<'w> {
    wake: &'w MovingWake,
    table: Vec<f64>,
    open_g1: f64,
    gl: (Vec<f64>, Vec<f64>),
}

impl WakePotential<'_> {
    fn at(&self, x: f64) -> f64 {
        self.wake.potential_from(&self.table, x, self.open_g1)
    }
}

/// Potential at sigma = x - a in (0, l) on the patch; `cw[n-1]` = C_n[W] on (d, c).
fn patch_potential(sigma: f64, a: f64, l: f64, cw: &[f64], wp: &WakePotential) -> f64 {
    let theta = (1.0 - 2.0 * sigma / l).clamp(-1.0, 1.0).acos();
    let mut phi: f64 = cw
        .iter()
        .enumerate()
        .map(|(i, cn)| {
            let n = (i + 1) as f64;
            l / (2.0 * n) * cn * (n * theta).sin()
        })
        .sum();
    if a > 0.0 {
        let pa = wp.at(a);
        let r = (sigma * (l - sigma)).sqrt();
        phi += 2.0 / PI * pa * ((a * (l - sigma)).sqrt() / (sigma * (a + l)).sqrt()).atan();
        let half = 0.5 * a.sqrt();
        let mut acc = 0.0;
        for (x, w) in wp.gl.0.iter().zip(&wp.gl.1) {
            let ww = half * (x + 1.0);
            let f = 2.0 * (wp.at(a - ww * ww) - pa) / ((l + ww * ww).sqrt() * (-(ww * ww + sigma)));
            acc += w * half * f;
        }
        phi -= r / PI * acc;
    }
    phi
}

/// E_f at time t with the rear point at t + d and the spray root at t + c (`vals` holds the
/// spectral entries at (d, c)); the wake is frozen up to t + d, or continued with the open
/// panel's `open_g1` if it ends before. Units rho alpha^2 U^2 L^2.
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
    let (d, c, l) = (vals.d, vals.c, vals.width());
    let (c0, c1) = (vals.spectral(0), vals.spectral(1));
    let cw: Vec<f64> = (0..vals.layout.nc)
        .map(|n| {
            (0..a.len())
                .map(|k| a_dot[k] * c0[(n, k)] - a[k] * c1[(n, k)])
                .sum()
        })
        .collect();
    let wp = WakePotential {
        wake,
        table: wake.potential_table(),
        open_g1,
        gl: gauss_legendre(res.wake_points),
    };
    let (rear, b) = (t + d, t + c);
    let m = res.points;
    let phi: Vec<f64> = (0..m)
        .map(|i| {
            let x = 0.5 * b * (1.0 - (PI * (i as f64 + 0.5) / m as f64).cos());
            if x < rear {
                wp.at(x)
            } else {
                patch_potential(x - rear, rear, l, &cw, &wp)
            }
        })
        .collect();
    dirichlet_energy(&phi)
}

/// (pi/4) sum_n n phi_n^2 with phi_n the sine coefficients of the midpoint samples `phi` on
/// (0, pi) (midpoint rule, n up to half the samples).
fn dirichlet_energy(phi: &[f64]) -> f64 {
    let m = phi.len();
    let mut sums = vec![0.0; m / 2 + 1];
    for (i, p) in phi.iter().enumerate() {
        let (s1, c1) = (PI * (i as f64 + 0.5) / m as f64).sin_cos();
        let (mut prev, mut cur) = (0.0, s1);
        for s in sums.iter_mut().skip(1) {
            *s += p * cur;
            (prev, cur) = (cur, 2.0 * c1 * cur - prev);
        }
    }
    let e: f64 = sums
        .iter()
        .enumerate()
        .skip(1)
        .map(|(n, s)| n as f64 * (2.0 * s / m as f64).powi(2))
        .sum();
    PI / 4.0 * e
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
        // The base's bulk energy (issue 9) prepares the wake remainder once per evaluation and
        // interleaves its sine recurrences, which rounds differently: 3e-12 relative measured.
        assert!((e - eb).abs() < 1e-11 * eb, "{e} vs {eb}");
    }
}
