//! The frozen wake behind a moving rear point; model-bv.md BV2 (12'), BV4, BV5, BV10.
//!
//! Panel j spans [xi_{j-1}, xi_j] (xi_{-1} = 0), where xi_j = t_j + d_j is where the rear point
//! was at the time level t_j; it carries g1 = phi~' and g2 = Phi_x(x, 0, tau(x)), constant on the
//! panel. The passage time tau(xi) is linear on the panel, so at time t, with the rear point at
//! a = t + d and u = a - xi,
//!
//! t - tau(xi) = alpha_j + beta_j u,  beta_j = (t_j - t_{j-1}) / (xi_j - xi_{j-1}) = 1/(1 + d_dot_j),
//! alpha_j = t - t_{j-1} - (a - xi_{j-1}) beta_j,
//!
//! and (12') reads Phi_x = (alpha_j + beta_j u) g1 + g2. Every wake integral is then a sum of the
//! closed-form kernels of [`super::kernels`] (l = c - d):
//!
//! - (9') int w_A g1 = sum g1 dK1;
//! - (10') int w_A Phi_x = sum g1 (alpha dK1 + beta dK3) + g2 dK1;
//! - (11') int w_B Phi_x = sum g1 (alpha dK2 + beta dK6) + g2 dK2;
//! - Q = int w_B g1 = sum g1 dK2; E = int w_C Phi_x = sum g1 (alpha dK4 + beta dK5) + g2 dK4;
//! - S0 = int w_0 Phi_x = sum g1 (alpha dK0 + beta dK2) + g2 dK0 (the T_d identity of BV4).
//!
//! For d = 0 (every xi_j = t_j) beta = 1 and alpha = 0 exactly, and the sums are those of
//! [`crate::fluid::wake::Wake::sums`].
//!
//! [`PanelWake::sums`] takes the old panels by parts from the multipole blocks of
//! [`super::far`] (O(log n) blocks, truncation <= 1.4e-13 of each block's scale) and the newest
//! (under one leaf of [`super::far::LEAF`] panels, and the leaves too near the rear point)
//! exactly; [`PanelWake::sums_exact`] is the O(n) reference.

use super::far::{self, SetSums, SETS};
use super::kernels::{core_kernels, k, CORE_KERNELS};

/// Wake integrals at (t, a, l) over the frozen panels, and the weights of the open panel.
#[derive(Debug, Clone, Copy, Default)]
pub struct PanelSums {
    /// Left side of (9'): int sqrt((u + l)/u) g1.
    pub kutta: f64,
    /// Left side of (10'): int sqrt((u + l)/u) Phi_x.
    pub wagner10: f64,
    /// Left side of (11'): int sqrt(u/(u + l)) Phi_x.
    pub wagner11: f64,
    /// Q = int sqrt(u/(u + l)) g1 (BV5).
    pub q: f64,
    /// E = int u^(1/2) (u + l)^(-3/2) Phi_x (BV4).
    pub e: f64,
    /// S0 = int Phi_x / sqrt(u (u + l)) (BV4: T_d = S0/2 + sum a_k dI_k/dd).
    pub s0: f64,
    /// Open-panel weights K(u_end) - K(0), u_end = a - (end of the frozen wake).
    pub open: [f64; CORE_KERNELS],
    /// beta of the open panel, (t - t_end)/(a - xi_end) (its alpha is 0).
    pub open_beta: f64,
}

impl PanelSums {
    /// Adds a panel with values g1, g2, passage-time coefficients alpha, beta and kernel
    /// differences dk.
    #[inline]
    fn add(&mut self, g1: f64, g2: f64, alpha: f64, beta: f64, dk: &[f64; CORE_KERNELS]) {
        self.kutta += g1 * dk[k::K1];
        self.wagner10 += g1 * (alpha * dk[k::K1] + beta * dk[k::K3]) + g2 * dk[k::K1];
        self.wagner11 += g1 * (alpha * dk[k::K2] + beta * dk[k::K6]) + g2 * dk[k::K2];
        self.q += g1 * dk[k::K2];
        self.e += g1 * (alpha * dk[k::K4] + beta * dk[k::K5]) + g2 * dk[k::K4];
        self.s0 += g1 * (alpha * dk[k::K0] + beta * dk[k::K2]) + g2 * dk[k::K0];
    }

    /// Adds the set sums of [`super::far`] (`acc[set][kernel]`, sets A = g1, C = g1 beta,
    /// D = g1 gamma, G = g2 against K0..K4) at rear point offset d: g1 alpha = t (A - C) -
    /// d C + D, K5 = K2 - l K4, K6 = K3 - l K2.
    fn add_sets(&mut self, acc: &SetSums, t: f64, d: f64, l: f64) {
        let [a, c, dd, g] = acc;
        let alpha: [f64; far::KS] = std::array::from_fn(|i| t * (a[i] - c[i]) - d * c[i] + dd[i]);
        self.kutta += a[1];
        self.q += a[2];
        self.wagner10 += alpha[1] + c[3] + g[1];
        self.wagner11 += alpha[2] + (c[3] - l * c[2]) + g[2];
        self.e += alpha[4] + (c[2] - l * c[4]) + g[4];
        self.s0 += alpha[0] + c[2] + g[0];
    }

    /// Includes the open panel with values g1, g2.
    pub fn close_open_panel(&mut self, g1: f64, g2: f64) {
        let (w, beta) = (self.open, self.open_beta);
        self.add(g1, g2, 0.0, beta, &w);
    }

    /// Solves the open panel from (9') and (10') with right sides `r9` = sum (a_dot_k P_k -
    /// a_k P'_k) and `r10` = sum a_k P_k, includes it, and returns (g1, g2).
    pub fn solve_open_panel(&mut self, r9: f64, r10: f64) -> (f64, f64) {
        let w = self.open;
        let g1 = (r9 - self.kutta) / w[k::K1];
        let g2 = (r10 - self.wagner10 - g1 * self.open_beta * w[k::K3]) / w[k::K1];
        self.close_open_panel(g1, g2);
        (g1, g2)
    }
}

/// The frozen wake: panel j ends at xi\[j\], reached by the rear point at time t\[j\].
#[derive(Debug, Clone, Default)]
pub struct PanelWake {
    pub xi: Vec<f64>,
    pub t: Vec<f64>,
    pub g1: Vec<f64>,
    pub g2: Vec<f64>,
    /// beta_j = (t_j - t_{j-1})/(xi_j - xi_{j-1}) = 1/(1 + d_dot_j), kept from `push`.
    beta: Vec<f64>,
    /// Left end X_j = xi_{j-1} of each panel (X_0 = 0): the by-parts boundaries.
    xb: Vec<f64>,
    /// The fixed coefficients (g1, g1 beta, g1 gamma, g2) of each panel, gamma_j =
    /// xi_{j-1} beta_j - t_{j-1} ([`super::far`]), and their by-parts weights c_j - c_{j-1}.
    coef: Vec<[f64; SETS]>,
    dc: Vec<[f64; SETS]>,
    /// Multipole blocks of the boundaries.
    tree: far::Tree,
}

impl PanelWake {
    pub fn with_capacity(n: usize) -> Self {
        Self {
            xi: Vec::with_capacity(n),
            t: Vec::with_capacity(n),
            g1: Vec::with_capacity(n),
            g2: Vec::with_capacity(n),
            beta: Vec::with_capacity(n),
            xb: Vec::with_capacity(n),
            coef: Vec::with_capacity(n),
            dc: Vec::with_capacity(n),
            tree: far::Tree::with_capacity(n),
        }
    }

    pub fn len(&self) -> usize {
        self.xi.len()
    }

    pub fn is_empty(&self) -> bool {
        self.xi.is_empty()
    }

    /// (xi, t) at the end of the frozen wake ((0, 0) when empty).
    pub fn end(&self) -> (f64, f64) {
        match (self.xi.last(), self.t.last()) {
            (Some(x), Some(t)) => (*x, *t),
            _ => (0.0, 0.0),
        }
    }

    /// Freezes a panel [end, xi] reached at time t, with values g1, g2. The rear point must
    /// have moved forward: xi > end (1 + d_dot > 0), t > end time.
    pub fn push(&mut self, xi: f64, t: f64, g1: f64, g2: f64) {
        let (xi0, t0) = self.end();
        debug_assert!(xi > xi0 && t > t0);
        let beta = (t - t0) / (xi - xi0);
        self.beta.push(beta);
        self.xi.push(xi);
        self.t.push(t);
        self.g1.push(g1);
        self.g2.push(g2);
        let c = [g1, g1 * beta, g1 * (xi0 * beta - t0), g2];
        let prev = self.coef.last().copied().unwrap_or([0.0; SETS]);
        self.xb.push(xi0);
        self.coef.push(c);
        self.dc.push(std::array::from_fn(|s| c[s] - prev[s]));
        self.tree.extend(self.xb.len(), &self.xb, &self.dc);
    }

    /// Drops the panels beyond the first `n`.
    pub fn truncate(&mut self, n: usize) {
        self.xi.truncate(n);
        self.t.truncate(n);
        self.g1.truncate(n);
        self.g2.truncate(n);
        self.beta.truncate(n);
        self.xb.truncate(n);
        self.coef.truncate(n);
        self.dc.truncate(n);
        self.tree.truncate(n);
    }

    /// beta_j = 1/(1 + d_dot_j) of each panel.
    pub fn beta(&self) -> &[f64] {
        &self.beta
    }

    /// The wake integrals at time t with the rear point at a = t + d (beyond the frozen wake's
    /// end) and wetted width l > 0, no allocation: the panels of the tree's complete leaves by
    /// parts from [`super::far`], the rest exactly; O(log n) blocks per evaluation.
    pub fn sums(&self, t: f64, a: f64, l: f64) -> PanelSums {
        let mut acc: SetSums = [[0.0; far::KS]; SETS];
        let mut exact = |lo: usize, hi: usize, acc: &mut SetSums| self.by_parts(lo, hi, a, l, acc);
        self.tree.visit(a, l, &mut acc, &mut exact);
        self.finish(acc, self.tree.leaves() * far::LEAF, t, a, l)
    }

    /// The same sums panel by panel, O(n) logarithms (the reference for [`PanelWake::sums`]).
    pub fn sums_exact(&self, t: f64, a: f64, l: f64) -> PanelSums {
        self.finish([[0.0; far::KS]; SETS], 0, t, a, l)
    }

    /// Adds sum_i dc_i K(a - X_i) over the boundaries lo..hi to `acc`.
    fn by_parts(&self, lo: usize, hi: usize, a: f64, l: f64, acc: &mut SetSums) {
        for (x, dc) in self.xb[lo..hi].iter().zip(&self.dc[lo..hi]) {
            let kx = core_kernels(a - x, l);
            for (row, c) in acc.iter_mut().zip(dc) {
                for (v, kk) in row.iter_mut().zip(&kx) {
                    *v += c * kk;
                }
            }
        }
    }

    /// The sums from `acc`, the by-parts sums over the boundaries 0..m (panels 0..m-1 plus
    /// c_{m-1} K(a - X_m)), and the panels m.. exactly.
    fn finish(&self, mut acc: SetSums, m: usize, t: f64, a: f64, l: f64) -> PanelSums {
        let (mut xi_prev, mut t_prev) = if m == 0 {
            (0.0, 0.0)
        } else {
            (self.xi[m - 1], self.t[m - 1])
        };
        let mut k_prev = core_kernels(a - xi_prev, l);
        let mut s = PanelSums::default();
        if m > 0 {
            for (row, c) in acc.iter_mut().zip(&self.coef[m - 1]) {
                for (v, kk) in row.iter_mut().zip(&k_prev) {
                    *v -= c * kk;
                }
            }
            s.add_sets(&acc, t, a - t, l);
        }
        for j in m..self.xi.len() {
            let (xi, tj) = (self.xi[j], self.t[j]);
            let kj = core_kernels(a - xi, l);
            let mut dk = [0.0; CORE_KERNELS];
            for (d, (p, q)) in dk.iter_mut().zip(k_prev.iter().zip(&kj)) {
                *d = p - q;
            }
            let beta = self.beta[j];
            let alpha = t - t_prev - (a - xi_prev) * beta;
            s.add(self.g1[j], self.g2[j], alpha, beta, &dk);
            k_prev = kj;
            (xi_prev, t_prev) = (xi, tj);
        }
        let k0 = core_kernels(0.0, l);
        for (o, (p, z)) in s.open.iter_mut().zip(k_prev.iter().zip(&k0)) {
            *o = p - z;
        }
        s.open_beta = (t - t_prev) / (a - xi_prev);
        s
    }

    /// phi~ at the panel ends: the running integral of g1 in xi.
    pub fn potential_table(&self) -> Vec<f64> {
        crate::fluid::wake::running_integral(&self.xi, &self.g1)
    }

    /// phi~(x) from the table of [`PanelWake::potential_table`]; beyond the wake's end the
    /// last panel's g1 is continued (the open panel, for callers that pass it in `open_g1`).
    pub fn potential_from(&self, table: &[f64], x: f64, open_g1: f64) -> f64 {
        let i = self.xi.partition_point(|&r| r < x);
        if i >= self.xi.len() {
            let (end, _) = self.end();
            return table.last().copied().unwrap_or(0.0) + open_g1 * (x - end).max(0.0);
        }
        let (left, base) = if i == 0 {
            (0.0, 0.0)
        } else {
            (self.xi[i - 1], table[i - 1])
        };
        base + self.g1[i] * (x - left).max(0.0)
    }
}

#[cfg(test)]
mod tests;
