//! The loads the monitors read at an evaluated point of the Brillouin-Villat law: the towing
//! power, the pressure along the patch and the bulk energy (model-bv.md BV5, BV8; C_a = 0).

use super::BrillouinVillat;
use crate::fluid::energy::EnergyResolution;
use crate::separation::energy::bulk_energy;
use crate::separation::rear::sine_coefficients;
use crate::separation::table::Part;
use crate::solver::point::Point;
use crate::solver::step::State;

impl BrillouinVillat<'_> {
    /// dt/ds P_tow = sum_k a_k tau G_k, tau G_k = -(n^T dv)_k + tau (2 q a_dot - w a)_k - tau
    /// beta H J_k (BV8, C_a = 0), on the patch of p.
    pub(super) fn towing(&mut self, p: &Point) -> f64 {
        let (a, a_dot, tau) = (p.y.a.as_slice(), p.y.a_dot.as_slice(), p.tau);
        self.entries_at(p.rear.d, p.y.c, Part::Core);
        let v = &self.ws.vals;
        let (nm, qm, wm) = (v.n(), v.q(), v.w());
        let bh = p.tb * p.sp.h;
        let mut power = 0.0;
        for k in 0..a.len() {
            let mut gk = -bh * v.j()[k];
            for j in 0..a.len() {
                gk +=
                    -nm[(j, k)] * p.dv[j] + tau * (2.0 * qm[(k, j)] * a_dot[j] - wm[(k, j)] * a[j]);
            }
            power += a[k] * gk;
        }
        power
    }

    /// The pressure at the model's grid in theta on the patch, s = d + l (1 - cos theta)/2
    /// (BV3, C_b = -beta H, C_a = 0).
    pub(super) fn pressure(&mut self, p: &Point, out: &mut [f64]) {
        self.entries_at(p.rear.d, p.y.c, Part::Spectral);
        for (o, d) in self.acc.iter_mut().zip(p.dv.iter()) {
            *o = d / p.tau;
        }
        let (a, a_dot) = (p.y.a.as_slice(), p.y.a_dot.as_slice());
        sine_coefficients(&self.ws.vals, a, a_dot, &self.acc, &mut self.an);
        self.grid.sine_series(p.width(), &self.an, -p.beta_h(), out);
    }

    /// The bulk energy with the rear point of the last frozen node (BV8).
    pub(super) fn energy(&mut self, y: &State) -> f64 {
        let d = if self.last.t.to_bits() == y.t.to_bits() {
            self.last.d
        } else {
            (self.wake.end().0 - y.t).max(0.0)
        };
        self.entries_at(d, y.c, Part::Spectral);
        let open_g1 = self.wake.last_node().map_or(0.0, |((g1, _), _)| g1);
        bulk_energy(
            &self.ws.vals,
            &self.wake,
            open_g1,
            y.t,
            y.a.as_slice(),
            y.a_dot.as_slice(),
            EnergyResolution::default(),
        )
    }
}
