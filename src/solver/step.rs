//! One attempted step of the exponential predictor-corrector (docs/numerics.md, "Time
//! stepping"): the structural oscillator M a'' + K a is propagated exactly for a mass matrix
//! frozen over the step, everything else (hydrodynamics, gravity, the rest of M(c)) enters as a
//! forcing polynomial in s (`adams`).
//!
//! From point n (previous points n-1, n-2, step ratio r = sigma / sigma_prev):
//! - operator: M_bar and tau_bar extrapolated to the step's midpoint from n-1 and n;
//! - predictor: the forcing extrapolated by the quadratic through n-2, n-1, n (third order;
//!   the line through n-1, n for the first steps), y* = E(sigma) y_n + ...;
//! - corrector: the forcing by the quadratic through n-1, n and * (the line through n and *);
//! - t and c by the same pair; Milne's factor times corrector - predictor estimates the error.

#![allow(clippy::needless_range_loop)] // modal vectors indexed in lockstep

use super::adams::Stencil;
use super::oscillator::{phi_functions, Modal, Oscillator};
use super::point::Point;
use crate::params::MODES_MAX;
use nalgebra::DVector;

/// Modes that turn by more than this many radians over a step (theta = tau omega sigma) take the
/// line, not the quadratic, for their forcing: sampled 1.6 periods apart or more it is aliased
/// (the other modes' vibration through M(c)), and a quadratic through three aliased samples
/// extrapolates with twice a line's gain. D = 1e10 N m: p_min 0.25 % from the tight run with the
/// bound, 0.93 % without (docs/numerics.md, "Fifth speed session").
pub const QUADRATIC_THETA: f64 = 10.0;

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
    fns: [[f64; 5]; MODES_MAX],
    /// The attempt's stencil, and per mode whether its forcing is quadratic.
    stencil: Stencil,
    quadratic: [bool; MODES_MAX],
    /// Modal a, a_dot and forcing at point n, a_dot and forcing at n-1, in the attempt's
    /// basis; tau and dc/ds at n-1.
    q0: Modal,
    v0: Modal,
    gp0: Modal,
    vm: Modal,
    gpm: Modal,
    taum: f64,
    dcm: f64,
    /// The predictor's modal velocity, the corrector's at the predicted point (it is not
    /// taken back from a_dot: that round trip only adds rounding).
    vs: Modal,
    /// Corrector minus predictor of a and a_dot (not yet times the stencil's Milne factor, `Stencil::milne`).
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
            fns: [[0.0; 5]; MODES_MAX],
            stencil: Stencil::new(1.0, 1.0, None),
            quadratic: [false; MODES_MAX],
            q0: [0.0; MODES_MAX],
            v0: [0.0; MODES_MAX],
            gp0: [0.0; MODES_MAX],
            vm: [0.0; MODES_MAX],
            gpm: [0.0; MODES_MAX],
            taum: 0.0,
            dcm: 0.0,
            vs: [0.0; MODES_MAX],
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

    /// The attempt's stencil (its Milne factor, [`Stencil::milne`]).
    pub(crate) fn stencil(&self) -> &Stencil {
        &self.stencil
    }

    /// The exponent of the step rule for the attempt's order (`Stencil::exponent`).
    pub fn exponent(&self) -> f64 {
        self.stencil.exponent()
    }

    /// The attempt's decomposition becomes the next warm start (the step was accepted).
    pub fn accept(&mut self) {
        std::mem::swap(&mut self.osc_prev, &mut self.osc);
    }

    /// The predictor of a step of length sigma from p0 (previous point pm, previous step
    /// sigma_prev; for third order the point before, pmm, and the step from it): writes t, c,
    /// a, a_dot of `st` (not evaluated).
    pub fn predict(
        &mut self,
        p0: &Point,
        pm: &Point,
        pmm: Option<(&Point, f64)>,
        sigma: f64,
        sigma_prev: f64,
        st: &mut Point,
    ) -> Result<(), AttemptError> {
        self.stencil = Stencil::new(sigma, sigma_prev, pmm.map(|b| b.1));
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked above).
            return unsafe { self.predict_avx2(p0, pm, pmm, sigma, sigma_prev, st) };
        }
        crate::with_modes!(
            self.n,
            Self::predict_fixed(self, p0, pm, pmm, sigma, sigma_prev, st)
        )
    }

    /// [`Integrator::predict`] compiled for AVX2 (no FMA: bit-identical).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn predict_avx2(
        &mut self,
        p0: &Point,
        pm: &Point,
        pmm: Option<(&Point, f64)>,
        sigma: f64,
        sigma_prev: f64,
        st: &mut Point,
    ) -> Result<(), AttemptError> {
        crate::with_modes!(
            self.n,
            Self::predict_fixed(self, p0, pm, pmm, sigma, sigma_prev, st)
        )
    }

    /// [`Integrator::predict`] for N = n modes.
    #[inline(always)]
    fn predict_fixed<const N: usize>(
        &mut self,
        p0: &Point,
        pm: &Point,
        pmm: Option<(&Point, f64)>,
        sigma: f64,
        sigma_prev: f64,
        st: &mut Point,
    ) -> Result<(), AttemptError> {
        let r = sigma / sigma_prev;
        let hr = 0.5 * r;
        let taup = p0.tau + hr * (p0.tau - pm.tau);
        self.tau_bar = taup;
        self.build_operator::<N>(p0, pm, hr)?;
        let fit = self.stencil;
        // At second order pmm is absent and its entries (zero here) are not read.
        let (tmm, dcmm) = pmm.map_or((0.0, 0.0), |(q, _)| (q.tau, q.dc));
        (self.taum, self.dcm) = (pm.tau, pm.dc);
        st.y.t = p0.y.t + sigma * Stencil::mean(p0.tau, fit.extrapolated(p0.tau, pm.tau, tmm));
        st.y.c = p0.y.c + sigma * Stencil::mean(p0.dc, fit.extrapolated(p0.dc, pm.dc, dcmm));
        let mut m = [[0.0; MODES_MAX]; 7];
        self.modal::<N>(p0.y.a.as_slice(), &mut m[0]);
        self.modal::<N>(p0.y.a_dot.as_slice(), &mut m[1]);
        self.modal::<N>(pm.y.a_dot.as_slice(), &mut m[2]);
        self.modal_forcing::<N>(p0, taup, &mut m[3]);
        self.modal_forcing::<N>(pm, taup, &mut m[4]);
        if let Some((q, _)) = pmm {
            self.modal::<N>(q.y.a_dot.as_slice(), &mut m[5]);
            self.modal_forcing::<N>(q, taup, &mut m[6]);
        }
        let [q0, v0, vm, gp0, gpm, vmm, gpmm] = m;
        (self.q0, self.v0, self.gp0, self.vm, self.gpm) = (q0, v0, gp0, vm, gpm);
        let (mut q1, mut p1) = ([0.0; MODES_MAX], [0.0; MODES_MAX]);
        for j in 0..N {
            let theta = taup * self.osc.omega[j] * sigma;
            self.fns[j] = phi_functions(theta);
            let quadratic = theta.abs() <= QUADRATIC_THETA;
            self.quadratic[j] = quadratic;
            let gq = [p0.tau, pm.tau, tmm].map(|t| t - taup);
            let (gq0, gqm, gqmm) = (gq[0] * v0[j], gq[1] * vm[j], gq[2] * vmm[j]);
            let (fq, fp) = if quadratic {
                (
                    fit.extrapolated(gq0, gqm, gqmm),
                    fit.extrapolated(gp0[j], gpm[j], gpmm[j]),
                )
            } else {
                (
                    fit.extrapolated_line(gq0, gqm),
                    fit.extrapolated_line(gp0[j], gpm[j]),
                )
            };
            (q1[j], p1[j]) = self.propagate(j, sigma, gq0, fq, fp);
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
    /// mode j, from (q0, v0), with G = G0 + b x + c x^2 in x = s / sigma: Gq from gq0 by
    /// fq = (b, c), Gp from the attempt's gp0 by fp. With the phi-functions of theta
    /// (phi_k(z) = int_0^1 e^((1-x) z) x^(k-1) / (k-1)! dx), each power x^k contributes
    /// k! sigma phi_(k+1)(sigma A) of its coefficient.
    #[inline(always)]
    fn propagate(
        &self,
        j: usize,
        sigma: f64,
        gq0: f64,
        fq: (f64, f64),
        fp: (f64, f64),
    ) -> (f64, f64) {
        let [cth, f1, f2, f3, f4] = self.fns[j];
        let tb = self.tau_bar;
        let w = self.osc.omega[j];
        let w2 = tb * w * w;
        let (q0, v0, gp0) = (self.q0[j], self.v0[j], self.gp0[j]);
        let ((dgq, g2q), (dgp, g2p)) = (fq, fp);
        let s2 = sigma * sigma;
        let q1 = cth * q0
            + tb * sigma * f1 * v0
            + sigma * f1 * gq0
            + tb * s2 * f2 * gp0
            + sigma * f2 * dgq
            + tb * s2 * f3 * dgp
            + 2.0 * (sigma * f3 * g2q + tb * s2 * f4 * g2p);
        let p1 = -w2 * sigma * f1 * q0 + cth * v0 - w2 * s2 * f2 * gq0 + sigma * f1 * gp0
            - w2 * s2 * f3 * dgq
            + sigma * f2 * dgp
            + 2.0 * (sigma * f3 * g2p - w2 * s2 * f4 * g2q);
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
        let (tb, fit) = (self.tau_bar, self.stencil);
        let (ft, fc) = (
            fit.interpolated(self.taum, p0.tau, st.tau),
            fit.interpolated(self.dcm, p0.dc, st.dc),
        );
        out.y.t = p0.y.t + sigma * Stencil::mean(p0.tau, ft);
        out.y.c = p0.y.c + sigma * Stencil::mean(p0.dc, fc);
        let mut gps = [0.0; MODES_MAX];
        self.modal_forcing::<N>(st, tb, &mut gps);
        let (mut q1, mut p1) = ([0.0; MODES_MAX], [0.0; MODES_MAX]);
        for j in 0..N {
            let gq0 = (p0.tau - tb) * self.v0[j];
            let gqm = (self.taum - tb) * self.vm[j];
            let gqs = (st.tau - tb) * self.vs[j];
            let (fq, fp) = if self.quadratic[j] {
                (
                    fit.interpolated(gqm, gq0, gqs),
                    fit.interpolated(self.gpm[j], self.gp0[j], gps[j]),
                )
            } else {
                ((gqs - gq0, 0.0), (gps[j] - self.gp0[j], 0.0))
            };
            (q1[j], p1[j]) = self.propagate(j, sigma, gq0, fq, fp);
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
mod tests;
