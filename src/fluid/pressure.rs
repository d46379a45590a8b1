//! Pressure on the wetted part 0 < s < c, model.md 2.7 (the "explicit pressure formula" of \[P\]).
//!
//! p(s, t) = p_0(s, t) - beta H sqrt(s / (c - s)),  beta = (1 + c_dot) / (pi c),
//!
//! where H = sum (a_dot_k I_k - a_k J_k) + Q (model.md 2.5) and the bounded part
//! p_0 = -(c/2) sum_{n>=1} (A_n / n) sin(n theta), s = c (1 - cos theta)/2, with
//! A_n = C_n\[A\] = sum_k (a_ddot_k C_n\[psi_k\] - 2 a_dot_k C_n[psi_k'] + a_k C_n[psi_k'']),
//! the sine coefficients of A = zeta_tt - 2 zeta_st + zeta_ss. Nondimensional (scale alpha rho U^2).

use super::modal::ModalValues;
use std::f64::consts::PI;

/// Fixed points theta_j of (0, pi) where the pressure is sampled, with sin(n theta_j) and
/// tan(theta_j / 2) = sqrt(s/(c-s)) precomputed.
#[derive(Debug, Clone)]
pub struct PressureGrid {
    pub theta: Vec<f64>,
    /// s / c = (1 - cos theta)/2 at each point.
    pub s_over_c: Vec<f64>,
    nc: usize,
    /// sin(n theta_j), stored by n: row n-1 holds sin(n theta_j) for all j (so that the
    /// profile is a sequence of contiguous axpy over the points).
    sin_t: Vec<f64>,
    tan_half: Vec<f64>,
}

impl PressureGrid {
    /// `points` midpoints theta_j = pi (j + 1/2) / points.
    pub fn midpoints(points: usize, nc: usize) -> Self {
        let theta: Vec<f64> = (0..points)
            .map(|j| PI * (j as f64 + 0.5) / points as f64)
            .collect();
        Self::at(&theta, nc)
    }

    /// Points at s/c = sc_j in (0, 1).
    pub fn at_fractions(sc: &[f64], nc: usize) -> Self {
        let theta: Vec<f64> = sc.iter().map(|f| (1.0 - 2.0 * f).acos()).collect();
        Self::at(&theta, nc)
    }

    fn at(theta: &[f64], nc: usize) -> Self {
        let mut sin_t = Vec::with_capacity(theta.len() * nc);
        for n in 1..=nc {
            for t in theta {
                sin_t.push((n as f64 * t).sin());
            }
        }
        Self {
            s_over_c: theta.iter().map(|t| 0.5 * (1.0 - t.cos())).collect(),
            tan_half: theta.iter().map(|t| (0.5 * t).tan()).collect(),
            theta: theta.to_vec(),
            nc,
            sin_t,
        }
    }

    pub fn len(&self) -> usize {
        self.theta.len()
    }

    pub fn is_empty(&self) -> bool {
        self.theta.is_empty()
    }

    /// Writes p at every grid point into `out`, using `an` (length nc) as scratch.
    /// `vals` must hold the spectral entries at c; `beta_h` = beta H.
    #[allow(clippy::too_many_arguments)]
    pub fn profile(
        &self,
        vals: &ModalValues,
        a: &[f64],
        a_dot: &[f64],
        a_ddot: &[f64],
        beta_h: f64,
        an: &mut [f64],
        out: &mut [f64],
    ) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked above).
            return unsafe { self.profile_avx2(vals, a, a_dot, a_ddot, beta_h, an, out) };
        }
        self.profile_base(vals, a, a_dot, a_ddot, beta_h, an, out)
    }

    /// [`PressureGrid::profile_base`] compiled for AVX2 (no FMA: bit-identical results).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[allow(clippy::too_many_arguments)]
    unsafe fn profile_avx2(
        &self,
        vals: &ModalValues,
        a: &[f64],
        a_dot: &[f64],
        a_ddot: &[f64],
        beta_h: f64,
        an: &mut [f64],
        out: &mut [f64],
    ) {
        self.profile_base(vals, a, a_dot, a_ddot, beta_h, an, out)
    }

    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn profile_base(
        &self,
        vals: &ModalValues,
        a: &[f64],
        a_dot: &[f64],
        a_ddot: &[f64],
        beta_h: f64,
        an: &mut [f64],
        out: &mut [f64],
    ) {
        let c = vals.c;
        // Past the table's sine extent every C_n is zero to round-off, so are the A_n.
        let nc = self.nc.min(vals.sine_extent());
        let (c0, c1, c2) = (vals.spectral(0), vals.spectral(1), vals.spectral(2));
        // A_n = sum_k (a_ddot_k C_n[psi_k] - 2 a_dot_k C_n[psi_k'] + a_k C_n[psi_k'']), mode by
        // mode over contiguous columns; then divided by n.
        let an = &mut an[..nc];
        an.fill(0.0);
        for k in 0..a.len() {
            let (x0, x1, x2) = (a_ddot[k], -2.0 * a_dot[k], a[k]);
            let (col0, col1, col2) = (c0.column(k), c1.column(k), c2.column(k));
            for (n, v) in an.iter_mut().enumerate() {
                *v += x0 * col0[n] + x1 * col1[n] + x2 * col2[n];
            }
        }
        for (n, v) in an.iter_mut().enumerate() {
            *v /= (n + 1) as f64;
        }
        self.sine_series(c, an, -beta_h, out);
    }

    /// p(theta_j) = -(l/2) sum_n (A_n/n) sin(n theta_j) + C_b tan(theta_j/2) at every grid
    /// point into `out`, from `an` = A_n/n (as many terms as are used, at most the grid's): the
    /// bounded part and the spray root's singular term on a wetted part of width l, at
    /// s = d + l (1 - cos theta)/2 (model.md 2.7 with l = c and C_b = -beta H; model-bv.md BV3
    /// with C_a = 0, where (9') holds). One axpy per n over the points.
    #[inline(always)]
    pub fn sine_series(&self, l: f64, an: &[f64], c_b: f64, out: &mut [f64]) {
        debug_assert!(an.len() <= self.nc && out.len() == self.len());
        out.fill(0.0);
        let m = out.len();
        for (n, v) in an.iter().enumerate() {
            let row = &self.sin_t[n * m..(n + 1) * m];
            for (o, s) in out.iter_mut().zip(row) {
                *o += s * v;
            }
        }
        for (j, o) in out.iter_mut().enumerate() {
            *o = -0.5 * l * *o + c_b * self.tan_half[j];
        }
    }
}
