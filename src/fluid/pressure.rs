//! Pressure on the wetted part 0 < s < c, model.md 2.7 (the "explicit pressure formula" of [P]).
//!
//! p(s, t) = p_0(s, t) - beta H sqrt(s / (c - s)),  beta = (1 + c_dot) / (pi c),
//!
//! where H = sum (a_dot_k I_k - a_k J_k) + Q (model.md 2.5) and the bounded part
//! p_0 = -(c/2) sum_{n>=1} (A_n / n) sin(n theta), s = c (1 - cos theta)/2, with
//! A_n = C_n[A] = sum_k (a_ddot_k C_n[psi_k] - 2 a_dot_k C_n[psi_k'] + a_k C_n[psi_k'']),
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
    /// sin(n theta_j), row j, n = 1..nc.
    sin_n: Vec<f64>,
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
        let mut sin_n = Vec::with_capacity(theta.len() * nc);
        for t in theta {
            for n in 1..=nc {
                sin_n.push((n as f64 * t).sin());
            }
        }
        Self {
            s_over_c: theta.iter().map(|t| 0.5 * (1.0 - t.cos())).collect(),
            tan_half: theta.iter().map(|t| (0.5 * t).tan()).collect(),
            theta: theta.to_vec(),
            nc,
            sin_n,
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
        let c = vals.c;
        let (c0, c1, c2) = (vals.spectral(0), vals.spectral(1), vals.spectral(2));
        for (n, an) in an.iter_mut().enumerate().take(self.nc) {
            let mut s = 0.0;
            for k in 0..a.len() {
                s += a_ddot[k] * c0[(n, k)] - 2.0 * a_dot[k] * c1[(n, k)] + a[k] * c2[(n, k)];
            }
            *an = s / (n + 1) as f64;
        }
        for (j, o) in out.iter_mut().enumerate() {
            let row = &self.sin_n[j * self.nc..(j + 1) * self.nc];
            let p0: f64 = row.iter().zip(an.iter()).map(|(s, a)| s * a).sum();
            *o = -0.5 * c * p0 - beta_h * self.tan_half[j];
        }
    }
}
