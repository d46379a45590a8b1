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

/// The frozen wake: panel j ends at xi[j], reached by the rear point at time t[j].
#[derive(Debug, Clone, Default)]
pub struct PanelWake {
    pub xi: Vec<f64>,
    pub t: Vec<f64>,
    pub g1: Vec<f64>,
    pub g2: Vec<f64>,
    /// beta_j = (t_j - t_{j-1})/(xi_j - xi_{j-1}) = 1/(1 + d_dot_j), kept from `push`.
    beta: Vec<f64>,
}

impl PanelWake {
    pub fn with_capacity(n: usize) -> Self {
        Self {
            xi: Vec::with_capacity(n),
            t: Vec::with_capacity(n),
            g1: Vec::with_capacity(n),
            g2: Vec::with_capacity(n),
            beta: Vec::with_capacity(n),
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
        self.beta.push((t - t0) / (xi - xi0));
        self.xi.push(xi);
        self.t.push(t);
        self.g1.push(g1);
        self.g2.push(g2);
    }

    /// Drops the panels beyond the first `n`.
    pub fn truncate(&mut self, n: usize) {
        self.xi.truncate(n);
        self.t.truncate(n);
        self.g1.truncate(n);
        self.g2.truncate(n);
        self.beta.truncate(n);
    }

    /// beta_j = 1/(1 + d_dot_j) of each panel.
    pub fn beta(&self) -> &[f64] {
        &self.beta
    }

    /// The wake integrals at time t with the rear point at a = t + d (beyond the frozen wake's
    /// end) and wetted width l > 0: one pass, no allocation.
    pub fn sums(&self, t: f64, a: f64, l: f64) -> PanelSums {
        let mut s = PanelSums::default();
        let (mut xi_prev, mut t_prev) = (0.0, 0.0);
        let mut k_prev = core_kernels(a, l);
        for j in 0..self.xi.len() {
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
        let mut acc = 0.0;
        let mut left = 0.0;
        self.xi
            .iter()
            .zip(&self.g1)
            .map(|(x, g)| {
                acc += g * (x - left);
                left = *x;
                acc
            })
            .collect()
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
mod tests {
    use super::*;
    use crate::fluid::wake::Wake;

    /// A wake whose rear point stayed at the trailing edge: xi_j = t_j.
    fn attached(n: usize) -> (PanelWake, Wake) {
        let (mut p, mut w) = (PanelWake::default(), Wake::default());
        for j in 1..=n {
            let t = 0.013 * j as f64 + 1e-4 * (j * j) as f64; // up to 0.68
            let (g1, g2) = ((0.7 * t).sin() - 1.3, 0.4 * t - 0.1 * t * t);
            p.push(t, t, g1, g2);
            w.push(t, g1, g2);
        }
        (p, w)
    }

    #[test]
    fn attached_wake_reproduces_the_base_sums() {
        // d = 0: beta = 1 and alpha = 0 exactly, the same kernels in the same order; a
        // relative 1e-14 leaves room for a reordered base sum (issue 9's by-parts sums).
        let (p, w) = attached(40);
        let (t, c) = (0.71, 0.47);
        let (s, b) = (p.sums(t, t, c), w.sums(t, c));
        let pairs = [
            (s.kutta, b.kutta),
            (s.wagner10, b.wagner10),
            (s.wagner11, b.wagner11),
            (s.q, b.q),
            (s.e, b.e),
        ];
        for (i, (x, y)) in pairs.iter().enumerate() {
            assert!((x - y).abs() <= 1e-14 * y.abs(), "sum {i}: {x} vs {y}");
        }
        // The base's open-cell weights use `ln_fast` (within 4 ulp of f64::ln, issue 9); the
        // weights are differences K(delta) - K(0) of O(1) antiderivatives, so their round-off
        // is absolute: 1.1e-16 measured on 0.0102 (K4), 1e-15 allowed.
        for (i, j) in [(1, 0), (2, 1), (3, 2), (4, 3), (5, 4), (6, 5)] {
            let (x, y) = (s.open[i], b.open[j]);
            assert!(
                (x - y).abs() <= 1e-14 * y.abs() + 1e-15,
                "open {j}: {x} vs {y}"
            );
        }
        assert!((s.open_beta - 1.0).abs() < 1e-15);
    }

    /// The sums equal direct quadrature of (12') over a wake whose rear point moved at
    /// varying speed: each panel by Gauss-Legendre in sqrt(u - u_j) (smooth), 24 points.
    #[test]
    fn moving_rear_point_sums_equal_quadrature() {
        use crate::fluid::quadrature::gauss_legendre;
        let mut p = PanelWake::default();
        let (mut xi, mut tt) = (0.0, 0.0);
        for j in 0..30 {
            tt += 0.01;
            xi += 0.01 * (1.0 + 0.8 * (0.3 * j as f64).sin()); // 1 + d_dot in (0.2, 1.8)
            p.push(xi, tt, (0.5 * xi).cos(), 0.2 - xi * xi);
        }
        let (t, d, c) = (tt + 0.004, xi - tt + 0.003, 0.9);
        let (a, l) = (t + d, c - d);
        let s = p.sums(t, a, l);
        let (x, w) = gauss_legendre(24);
        let mut q = [0.0; 6];
        let (mut x0, mut t0) = (0.0, 0.0);
        for j in 0..p.len() {
            let (x1, t1) = (p.xi[j], p.t[j]);
            // u from a - x1 to a - x0; substitute u = u1 + v^2.
            let (u1, u0) = (a - x1, a - x0);
            let vmax = (u0 - u1).sqrt();
            for (xq, wq) in x.iter().zip(&w) {
                let v = 0.5 * vmax * (xq + 1.0);
                let u = u1 + v * v;
                let dxi = 0.5 * vmax * wq * 2.0 * v;
                let tau = t0 + (a - u - x0) * (t1 - t0) / (x1 - x0);
                let phix = (t - tau) * p.g1[j] + p.g2[j];
                let (wa, wb) = (((u + l) / u).sqrt(), (u / (u + l)).sqrt());
                let (wc, w0) = (u.sqrt() * (u + l).powf(-1.5), 1.0 / (u * (u + l)).sqrt());
                let g1 = p.g1[j];
                for (qi, f) in
                    q.iter_mut()
                        .zip([wa * g1, wa * phix, wb * phix, wb * g1, wc * phix, w0 * phix])
                {
                    *qi += f * dxi;
                }
            }
            (x0, t0) = (x1, t1);
        }
        let got = [s.kutta, s.wagner10, s.wagner11, s.q, s.e, s.s0];
        for i in 0..6 {
            // Quadrature of a smooth integrand on 30 panels: round-off ~1e-14.
            assert!(
                (got[i] - q[i]).abs() < 1e-12 * q[i].abs().max(1.0),
                "{i}: {} vs {}",
                got[i],
                q[i]
            );
        }
        assert!((s.open_beta - 0.004 / (a - xi)).abs() < 1e-15);
    }

    #[test]
    fn potential_is_running_integral_in_xi() {
        let mut p = PanelWake::default();
        p.push(0.1, 0.05, 2.0, 0.0);
        p.push(0.3, 0.1, -1.0, 0.0);
        let tab = p.potential_table();
        assert!((p.potential_from(&tab, 0.05, 0.0) - 0.1).abs() < 1e-15);
        assert!((p.potential_from(&tab, 0.2, 0.0) - 0.1).abs() < 1e-15);
        assert!((p.potential_from(&tab, 0.4, 3.0) - 0.3).abs() < 1e-15);
    }
}
