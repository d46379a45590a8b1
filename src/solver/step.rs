//! One attempted step of the exponential predictor-corrector (docs/numerics.md, "Exponential
//! integrator"): the structural oscillator M a'' + K a is propagated exactly for a mass matrix
//! frozen over the step, everything else (hydrodynamics, gravity, the rest of M(c)) enters as a
//! forcing linear in s.
//!
//! From point n (previous point n-1, step ratio r = sigma / sigma_prev):
//! - operator: M_bar and tau_bar extrapolated to the step's midpoint from n-1 and n;
//! - predictor: the forcing extrapolated linearly (AB2), y* = E(sigma) y_n + ...;
//! - corrector: the forcing linear between n and * (ETD2, the exponential trapezoid);
//! - t and c by the same pair (AB2, trapezoid);
//! - the difference corrector - predictor times r / (3 (1 + r)) estimates the corrector's local
//!   error (Milne's device for the AB2/trapezoid pair with variable steps).

#![allow(clippy::needless_range_loop)] // modal vectors indexed in lockstep

use super::oscillator::{phi_functions, Modal, Oscillator};
use super::point::Point;
use crate::params::MODES_MAX;
use nalgebra::DVector;

/// The state y = (c, a, a_dot) at time t: wetted length, modal amplitudes and velocities.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    pub t: f64,
    pub c: f64,
    pub a: DVector<f64>,
    pub a_dot: DVector<f64>,
}

/// Why an attempt could not be made.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AttemptError {
    /// The extrapolated mass matrix is not positive definite.
    Operator,
    /// The predicted wetted length is not positive.
    Length,
}

/// The integrator between steps: the oscillators of the last accepted step and of the
/// current attempt, and the predictor's modal quantities that the corrector reuses.
#[derive(Debug, Clone)]
pub struct Integrator {
    n: usize,
    /// gamma lambda_k^4.
    stiffness: Vec<f64>,
    rigid: bool,
    osc_prev: Oscillator,
    osc: Oscillator,
    /// The operator's tau_bar and the phi-functions of each mode for the attempt.
    tau_bar: f64,
    fns: [[f64; 4]; MODES_MAX],
    /// Modal a, a_dot and forcing at point n, in the attempt's basis.
    q0: Modal,
    v0: Modal,
    gp0: Modal,
    /// The predictor's modal velocity, the corrector's at the predicted point (it is not
    /// taken back from a_dot: that round trip only adds rounding).
    vs: Modal,
    /// Milne factor r / (3 (1 + r)) of the attempt.
    pub milne: f64,
    /// Corrector minus predictor of a and a_dot (not yet times `milne`).
    pub ea: DVector<f64>,
    pub ev: DVector<f64>,
}

impl Integrator {
    pub fn new(stiffness: &[f64]) -> Self {
        let n = stiffness.len();
        Self {
            n,
            stiffness: stiffness.to_vec(),
            rigid: stiffness.iter().all(|k| k.abs() <= 0.0),
            osc_prev: Oscillator::identity(n),
            osc: Oscillator::identity(n),
            tau_bar: 0.0,
            fns: [[0.0; 4]; MODES_MAX],
            q0: [0.0; MODES_MAX],
            v0: [0.0; MODES_MAX],
            gp0: [0.0; MODES_MAX],
            vs: [0.0; MODES_MAX],
            milne: 1.0,
            ea: DVector::zeros(n),
            ev: DVector::zeros(n),
        }
    }

    /// Decompositions to a relative residual `rel` ([`Oscillator::to_accuracy`]).
    pub fn decomposed_to(mut self, rel: f64) -> Self {
        (self.osc, self.osc_prev) = (self.osc.to_accuracy(rel), self.osc_prev.to_accuracy(rel));
        self
    }

    /// Decomposes the first point's mass matrix (cold), the warm start of the first step.
    pub fn start(&mut self, p: &Point) -> bool {
        self.rigid
            || self
                .osc_prev
                .build(p.sp.mass.as_slice(), &self.stiffness, None)
    }

    /// The attempt's decomposition becomes the next warm start (the step was accepted).
    pub fn accept(&mut self) {
        std::mem::swap(&mut self.osc_prev, &mut self.osc);
    }

    /// The predictor of a step of length sigma from p0 (previous point pm, previous step
    /// sigma_prev): writes t, c, a, a_dot of `st` (not evaluated).
    pub fn predict(
        &mut self,
        p0: &Point,
        pm: &Point,
        sigma: f64,
        sigma_prev: f64,
        st: &mut Point,
    ) -> Result<(), AttemptError> {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked above).
            return unsafe { self.predict_avx2(p0, pm, sigma, sigma_prev, st) };
        }
        crate::with_modes!(
            self.n,
            Self::predict_fixed(self, p0, pm, sigma, sigma_prev, st)
        )
    }

    /// [`Integrator::predict`] compiled for AVX2 (no FMA: bit-identical).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn predict_avx2(
        &mut self,
        p0: &Point,
        pm: &Point,
        sigma: f64,
        sigma_prev: f64,
        st: &mut Point,
    ) -> Result<(), AttemptError> {
        crate::with_modes!(
            self.n,
            Self::predict_fixed(self, p0, pm, sigma, sigma_prev, st)
        )
    }

    /// [`Integrator::predict`] for N = n modes.
    #[inline(always)]
    fn predict_fixed<const N: usize>(
        &mut self,
        p0: &Point,
        pm: &Point,
        sigma: f64,
        sigma_prev: f64,
        st: &mut Point,
    ) -> Result<(), AttemptError> {
        let r = sigma / sigma_prev;
        self.milne = r / (3.0 * (1.0 + r));
        let hr = 0.5 * r;
        let taup = p0.tau + hr * (p0.tau - pm.tau);
        self.tau_bar = taup;
        self.build_operator::<N>(p0, pm, hr)?;
        st.y.t = p0.y.t + sigma * taup;
        st.y.c = p0.y.c + sigma * (p0.dc + hr * (p0.dc - pm.dc));
        let mut m = [[0.0; MODES_MAX]; 5];
        self.modal::<N>(p0.y.a.as_slice(), &mut m[0]);
        self.modal::<N>(p0.y.a_dot.as_slice(), &mut m[1]);
        self.modal::<N>(pm.y.a_dot.as_slice(), &mut m[2]);
        self.modal_forcing::<N>(p0, taup, &mut m[3]);
        self.modal_forcing::<N>(pm, taup, &mut m[4]);
        let [q0, v0, vm, gp0, gpm] = m;
        (self.q0, self.v0, self.gp0) = (q0, v0, gp0);
        let (mut q1, mut p1) = ([0.0; MODES_MAX], [0.0; MODES_MAX]);
        for j in 0..N {
            let w = self.osc.omega[j];
            self.fns[j] = phi_functions(taup * w * sigma);
            let gq0 = (p0.tau - taup) * self.v0[j];
            let gqm = (pm.tau - taup) * vm[j];
            let dgq = r * (gq0 - gqm);
            let dgp = r * (self.gp0[j] - gpm[j]);
            (q1[j], p1[j]) = self.propagate(j, sigma, gq0, dgq, dgp);
        }
        self.vs = p1;
        self.physical::<N>(&q1, st.y.a.as_mut_slice());
        self.physical::<N>(&p1, st.y.a_dot.as_mut_slice());
        if st.y.c > 0.0 {
            Ok(())
        } else {
            Err(AttemptError::Length)
        }
    }

    /// M_bar = M_n + (r/2)(M_n - M_{n-1}) decomposed, warm from the last step; if the
    /// extrapolation is not positive definite, M_n itself, cold.
    #[inline(always)]
    fn build_operator<const N: usize>(
        &mut self,
        p0: &Point,
        pm: &Point,
        hr: f64,
    ) -> Result<(), AttemptError> {
        if self.rigid {
            return Ok(());
        }
        let mut mbar = [0.0; MODES_MAX * MODES_MAX];
        let (m0, m1) = (
            &p0.sp.mass.as_slice()[..N * N],
            &pm.sp.mass.as_slice()[..N * N],
        );
        for i in 0..N * N {
            mbar[i] = m0[i] + hr * (m0[i] - m1[i]);
        }
        let (k, osc) = (&self.stiffness, &mut self.osc);
        if osc.build_fixed::<N>(&mbar[..N * N], k, Some(&self.osc_prev))
            || osc.build_fixed::<N>(m0, k, None)
        {
            Ok(())
        } else {
            Err(AttemptError::Operator)
        }
    }

    /// The exact solution over sigma of q' = tau_bar p + Gq, p' = -tau_bar omega^2 q + Gp for
    /// mode j, with G linear in s from (Gq0, Gp0) by (dGq, dGp), from (q0, v0).
    #[inline(always)]
    fn propagate(&self, j: usize, sigma: f64, gq0: f64, dgq: f64, dgp: f64) -> (f64, f64) {
        let [cth, f1, f2, f3] = self.fns[j];
        let tb = self.tau_bar;
        let w = self.osc.omega[j];
        let w2 = tb * w * w;
        let (q0, v0, gp0) = (self.q0[j], self.v0[j], self.gp0[j]);
        let s2 = sigma * sigma;
        let q1 = cth * q0
            + tb * sigma * f1 * v0
            + sigma * f1 * gq0
            + tb * s2 * f2 * gp0
            + sigma * f2 * dgq
            + tb * s2 * f3 * dgp;
        let p1 = -w2 * sigma * f1 * q0 + cth * v0 - w2 * s2 * f2 * gq0 + sigma * f1 * gp0
            - w2 * s2 * f3 * dgq
            + sigma * f2 * dgp;
        (q1, p1)
    }

    /// q = U^T L^T x; for a rigid plate (L = U = 1) a copy.
    #[inline(always)]
    fn modal<const N: usize>(&self, x: &[f64], q: &mut Modal) {
        if self.rigid {
            q[..N].copy_from_slice(&x[..N]);
        } else {
            self.osc.to_modal::<N>(x, q);
        }
    }

    /// x = L^-T U q; for a rigid plate a copy.
    #[inline(always)]
    fn physical<const N: usize>(&self, q: &Modal, x: &mut [f64]) {
        if self.rigid {
            x[..N].copy_from_slice(&q[..N]);
        } else {
            self.osc.to_physical::<N>(q, x);
        }
    }

    /// The modal forcing at point p for the operator's tau: U^T (L^T dv + tau L^-1 K a); for a
    /// rigid plate (K = 0) dv itself.
    #[inline(always)]
    fn modal_forcing<const N: usize>(&self, p: &Point, tau: f64, out: &mut Modal) {
        let (dv, a) = (p.dv.as_slice(), p.y.a.as_slice());
        if self.rigid {
            out[..N].copy_from_slice(&dv[..N]);
        } else {
            self.osc.forcing::<N>(dv, a, &self.stiffness, tau, out);
        }
    }

    /// The corrector from p0 with the evaluated predictor st: writes t, c, a, a_dot of `out`
    /// (not evaluated) and the differences `ea`, `ev` to the predictor.
    pub fn correct(&mut self, p0: &Point, st: &Point, sigma: f64, out: &mut Point) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked above).
            return unsafe { self.correct_avx2(p0, st, sigma, out) };
        }
        crate::with_modes!(self.n, Self::correct_fixed(self, p0, st, sigma, out))
    }

    /// [`Integrator::correct`] compiled for AVX2 (no FMA: bit-identical).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn correct_avx2(&mut self, p0: &Point, st: &Point, sigma: f64, out: &mut Point) {
        crate::with_modes!(self.n, Self::correct_fixed(self, p0, st, sigma, out))
    }

    /// [`Integrator::correct`] for N = n modes.
    #[inline(always)]
    fn correct_fixed<const N: usize>(
        &mut self,
        p0: &Point,
        st: &Point,
        sigma: f64,
        out: &mut Point,
    ) {
        let tb = self.tau_bar;
        out.y.t = p0.y.t + 0.5 * sigma * (p0.tau + st.tau);
        out.y.c = p0.y.c + 0.5 * sigma * (p0.dc + st.dc);
        let mut gps = [0.0; MODES_MAX];
        self.modal_forcing::<N>(st, tb, &mut gps);
        let (mut q1, mut p1) = ([0.0; MODES_MAX], [0.0; MODES_MAX]);
        for j in 0..N {
            let gq0 = (p0.tau - tb) * self.v0[j];
            let dgq = (st.tau - tb) * self.vs[j] - gq0;
            let dgp = gps[j] - self.gp0[j];
            (q1[j], p1[j]) = self.propagate(j, sigma, gq0, dgq, dgp);
        }
        self.physical::<N>(&q1, out.y.a.as_mut_slice());
        self.physical::<N>(&p1, out.y.a_dot.as_mut_slice());
        for i in 0..N {
            self.ea[i] = out.y.a[i] - st.y.a[i];
            self.ev[i] = out.y.a_dot[i] - st.y.a_dot[i];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A point of the free oscillator mu a'' + k a = 0 (one elastic mode beside two rigid
    /// ones), tau = 1, with its exact derivatives.
    fn point(t: f64, k: &[f64], mu: f64, w: f64) -> Point {
        let mut p = Point::new(3);
        p.y.t = t;
        p.y.c = 0.5;
        p.tau = 1.0;
        p.y.a[2] = (w * t).cos();
        p.y.a_dot[2] = -w * (w * t).sin();
        // Rigid modes in free flight under a constant acceleration -1.
        p.y.a[0] = 1.0 - 0.5 * t * t;
        p.y.a_dot[0] = -t;
        p.dv[0] = -1.0;
        p.dv[2] = -k[2] / mu * p.y.a[2];
        p.sp.mass.fill_diagonal(mu);
        p
    }

    #[test]
    fn free_oscillation_is_propagated_exactly_at_any_omega_h() {
        // omega sigma = 40: far beyond any explicit method's stability, the phase is exact.
        let mu = 0.2;
        let w = 400.0;
        let k = [0.0, 0.0, mu * w * w];
        let mut int = Integrator::new(&k);
        let (pm, p0) = (point(0.0, &k, mu, w), point(0.1, &k, mu, w));
        assert!(int.start(&p0));
        let sigma = 0.1;
        let mut st = Point::new(3);
        int.predict(&p0, &pm, sigma, 0.1, &mut st).expect("attempt");
        let exact = point(0.2, &k, mu, w);
        assert!((st.y.t - 0.2).abs() < 1e-15);
        for (x, e) in [(st.y.a[2], exact.y.a[2]), (st.y.a[0], exact.y.a[0])] {
            assert!((x - e).abs() < 1e-12, "predictor {x} vs {e}");
        }
        // The corrector with the exact forcing at the predicted point: exact too, and the
        // error estimate vanishes.
        let st = exact.clone();
        let mut out = Point::new(3);
        int.correct(&p0, &st, sigma, &mut out);
        assert!((out.y.a[2] - exact.y.a[2]).abs() < 1e-12);
        assert!((out.y.a_dot[2] - exact.y.a_dot[2]).abs() < 1e-9 * w);
        assert!(int.ea.amax() < 1e-12 && (int.milne - 1.0 / 6.0).abs() < 1e-15);
    }

    #[test]
    fn a_rigid_plate_needs_no_decomposition_and_falls_freely() {
        // K = 0: the transforms are copies. Free flight under the constant acceleration -1 of
        // mode 0 is quadratic in t, which AB2 and the trapezoid integrate exactly (round-off,
        // 1e-15), predictor and corrector alike, with a step twice the last (r = 2).
        let k = [0.0, 0.0, 0.0];
        let mut int = Integrator::new(&k);
        let rest = |t: f64| {
            let mut p = point(t, &k, 0.2, 1.0);
            p.y.a[2] = 0.0;
            p.y.a_dot[2] = 0.0;
            p.dv[2] = 0.0;
            p
        };
        let (pm, p0) = (rest(0.0), rest(0.1));
        assert!(int.start(&p0));
        let mut st = Point::new(3);
        int.predict(&p0, &pm, 0.2, 0.1, &mut st).expect("attempt");
        let exact = rest(0.3);
        assert!((st.y.a[0] - exact.y.a[0]).abs() < 1e-15);
        assert!((st.y.a_dot[0] - exact.y.a_dot[0]).abs() < 1e-15);
        let mut out = Point::new(3);
        int.correct(&p0, &exact, 0.2, &mut out);
        assert!((out.y.a[0] - exact.y.a[0]).abs() < 1e-15);
        assert!((out.y.a_dot[0] - exact.y.a_dot[0]).abs() < 1e-15);
        assert!(out.y.a[2].abs() <= 0.0 && int.ea.amax() < 1e-15);
    }
}
