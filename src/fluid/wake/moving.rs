//! The wake behind a rear point that moves, on the cells of [`Wake`]: model-bv.md BV2 (12'),
//! BV4, BV10, second order in the step like the trailing edge's wake.
//!
//! The rear point is at x = a = t + d and the wetted width is l = c - d. Node j of the wake is
//! where the rear point was at the time level t_j, xi_j = t_j + d_j. Between nodes the passage
//! time tau(xi) (when the rear point passed xi) is linear, tau = xi - delta(xi) with delta the
//! linear interpolant of the d_j. With u = a - xi the distance behind the rear point, the wake
//! relation (12') Phi_x = (t - tau) g1 + g2 reads
//!
//!   Phi_x = (u - d + delta) g1 + g2 = u g1 + g3 - d g1,   g3 = g2 + delta g1,
//!
//! so with g1 and g3 the node values of the piecewise-linear [`Wake`] (g3 = g2 at the trailing
//! edge, where delta = 0), every wake integral of BV2 and BV4 is one of [`Wake::sums`] at
//! (a, l) shifted by d:
//!
//! - (9') int w_A g1 = kutta;
//! - (10') int w_A Phi_x = wagner10 - d kutta;
//! - (11') int w_B Phi_x = wagner11 - d q;
//! - Q = int w_B g1 = q; E = int w_C Phi_x = e - d e_g1;
//! - S0 = int w_0 Phi_x = ((10') - (11'))/l, since w_0 = (w_A - w_B)/l.
//!
//! g3 interpolated linearly on a cell is second order like g1 and g2 (delta g1 is quadratic
//! there; its interpolation error is O(h^2) like theirs). At d = 0 every sum is the trailing
//! edge's bit for bit (x - 0 * y = x), so the base model is this wake with the rear point held
//! at 0.

use super::{Wake, WakeSums};

/// The wake integrals of one evaluation with the rear point at t + d (the open cell's share
/// included once [`MovingSums::solve_open_cell`] has run).
#[derive(Debug, Clone, Copy, Default)]
pub struct MovingSums {
    /// The sums of [`Wake::sums`] at (a, l) in g1, g3.
    pub cells: WakeSums,
    /// The rear point d and the wetted width l of the evaluation.
    pub d: f64,
    pub l: f64,
    /// 1/(1 + d_dot) of the open cell [wake end, t + d]: its time over its length.
    pub open_beta: f64,
}

impl MovingSums {
    /// Left side of (9').
    pub fn kutta(&self) -> f64 {
        self.cells.kutta
    }

    /// Left side of (10').
    pub fn wagner10(&self) -> f64 {
        self.cells.wagner10 - self.d * self.cells.kutta
    }

    /// Left side of (11').
    pub fn wagner11(&self) -> f64 {
        self.cells.wagner11 - self.d * self.cells.q
    }

    /// Q of BV4, BV5.
    pub fn q(&self) -> f64 {
        self.cells.q
    }

    /// E of BV4.
    pub fn e(&self) -> f64 {
        self.cells.e - self.d * self.cells.e_g1
    }

    /// S0 of BV4 (T_d = S0/2 + sum a_k dI_k/dd).
    pub fn s0(&self) -> f64 {
        (self.wagner10() - self.wagner11()) / self.l
    }

    /// Solves the open cell's new node from (9') and (10') with right sides `r9` = sum (a_dot_k
    /// P_k - a_k P'_k) and `r10` = sum a_k P_k, includes it, and returns (g1, g3): (10') is
    /// wagner10 - d kutta = r10 with kutta = r9 by (9').
    pub fn solve_open_cell(&mut self, r9: f64, r10: f64) -> (f64, f64) {
        let s = &mut self.cells;
        let (w, w2) = (s.open, s.open2);
        let g1 = (r9 - s.kutta) / w[0];
        let g3 = (r10 + self.d * r9 - s.wagner10 - g1 * w[2]) / w2[0];
        s.close_open_cell(g1, g3);
        (g1, g3)
    }
}

/// The frozen wake behind a moving rear point: the cells of [`Wake`] in g1, g3 at the nodes
/// xi_j = t_j + d_j, and the time levels t_j.
#[derive(Debug, Clone, Default)]
pub struct MovingWake {
    cells: Wake,
    times: Vec<f64>,
}

impl MovingWake {
    pub fn with_capacity(n: usize) -> Self {
        Self {
            cells: Wake::with_capacity(n),
            times: Vec::with_capacity(n),
        }
    }

    pub fn len(&self) -> usize {
        self.times.len()
    }

    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// (xi, t) at the end of the frozen wake ((0, 0) when empty).
    pub fn end(&self) -> (f64, f64) {
        (self.cells.end(), self.times.last().copied().unwrap_or(0.0))
    }

    /// The cells in g1, g3 (a [`Wake`] whose node values are g1 and g3).
    pub fn cells(&self) -> &Wake {
        &self.cells
    }

    /// The node positions xi_j.
    pub fn xi(&self) -> &[f64] {
        &self.cells.xi
    }

    /// The time levels t_j.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// Freezes the node reached at time t with the rear point at d, with values g1 and g3 (the
    /// open cell's solution, [`MovingSums::solve_open_cell`]). The rear point must have moved
    /// on: t + d beyond the wake's end.
    pub fn push(&mut self, t: f64, d: f64, g1: f64, g3: f64) {
        debug_assert!(t + d > self.cells.end() && t > self.end().1);
        self.cells.push(t + d, g1, g3);
        self.times.push(t);
    }

    /// Drops the nodes beyond the first `n`.
    pub fn truncate(&mut self, n: usize) {
        self.cells.truncate(n);
        self.times.truncate(n);
    }

    /// The wake integrals at time t with the rear point at d (t + d beyond the frozen end) and
    /// wetted width l > 0; O(log n), no allocation.
    pub fn sums(&self, t: f64, d: f64, l: f64) -> MovingSums {
        let a = t + d;
        let (xi_end, t_end) = self.end();
        MovingSums {
            cells: self.cells.sums_moving(a, l),
            d,
            l,
            open_beta: (t - t_end) / (a - xi_end),
        }
    }

    /// The same sums node by node (the O(n) reference).
    pub fn sums_exact(&self, t: f64, d: f64, l: f64) -> MovingSums {
        MovingSums {
            cells: self.cells.sums_exact(t + d, l),
            ..self.sums(t, d, l)
        }
    }

    /// The newest node's g1, g3 and the slopes of its cell, None when empty.
    pub fn last_node(&self) -> Option<((f64, f64), (f64, f64))> {
        self.cells.last_node()
    }

    /// phi~ at the nodes: the running integral of g1 in xi.
    pub fn potential_table(&self) -> Vec<f64> {
        self.cells.potential_table()
    }

    /// phi~(x) from the table of [`MovingWake::potential_table`]; beyond the wake's end the
    /// open cell's g1, `open_g1`, is continued (constant: the open cell's mean, to first
    /// order, for callers between a frozen end and the rear point).
    pub fn potential_from(&self, table: &[f64], x: f64, open_g1: f64) -> f64 {
        let end = self.cells.end();
        let phi = self.cells.potential_from(table, x.min(end));
        phi + open_g1 * (x - end).max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fluid::quadrature::gauss_legendre;

    /// A wake whose rear point moved at varying speed (d from 0 up to 0.1 and back to 0.06),
    /// ending at t = 0.3, with smooth node values.
    fn wake() -> MovingWake {
        let mut w = MovingWake::default();
        for j in 1..=30 {
            let t = 0.01 * j as f64;
            let d = 0.1 * (std::f64::consts::PI * t / 0.4).sin().powi(2);
            w.push(t, d, -3.0 + (3.0 * t).sin(), -0.2 + 0.5 * t + d);
        }
        w
    }

    /// g1, g3 at xi: the first cell g1 constant and g3 linear from 0, then linear between
    /// nodes, then the open cell linear to (x1, x3) at a.
    fn values(w: &MovingWake, xi: f64, a: f64, (x1, x3): (f64, f64)) -> (f64, f64) {
        let (x, c) = (w.xi(), w.cells());
        let lerp = |x0: f64, x1_: f64, y0: f64, y1: f64| y0 + (y1 - y0) * (xi - x0) / (x1_ - x0);
        if xi <= x[0] {
            return (c.g1[0], c.g2[0] * xi / x[0]);
        }
        let n = x.len();
        if xi >= x[n - 1] {
            return (
                lerp(x[n - 1], a, c.g1[n - 1], x1),
                lerp(x[n - 1], a, c.g2[n - 1], x3),
            );
        }
        let i = x.partition_point(|&v| v < xi);
        (
            lerp(x[i - 1], x[i], c.g1[i - 1], c.g1[i]),
            lerp(x[i - 1], x[i], c.g2[i - 1], c.g2[i]),
        )
    }

    /// The integrals of BV2/BV4 by brute force: over 0 < xi < a with u = a - xi = w^2, on
    /// panels between the nodes (smooth there), Gauss-Legendre of 24 points, with (12') as
    /// Phi_x = (t - tau) g1 + g2 = (t - xi) g1 + g3 (tau = xi - delta, g3 = g2 + delta g1).
    /// Returns (9'), (10'), (11'), Q, E, S0.
    fn brute(w: &MovingWake, t: f64, d: f64, l: f64, open: (f64, f64)) -> [f64; 6] {
        let a = t + d;
        let (gx, gw) = gauss_legendre(24);
        // w from 0 (the rear point) through the nodes, newest first, to sqrt(a) (xi = 0).
        let mut ends: Vec<f64> = w.xi().iter().rev().map(|x| (a - x).sqrt()).collect();
        ends.push(a.sqrt());
        ends.insert(0, 0.0);
        let mut s = [0.0; 6];
        for p in ends.windows(2) {
            let (lo, hi) = (p[0], p[1]);
            for (x, q) in gx.iter().zip(&gw) {
                let wv = 0.5 * (lo + hi) + 0.5 * (hi - lo) * x;
                let (u, jac) = (wv * wv, q * 0.5 * (hi - lo));
                let xi = a - u;
                let (g1, g3) = values(w, xi, a, open);
                let phi = (t - xi) * g1 + g3;
                // Each weight times dxi = 2 w dw, smooth in w.
                let wa = 2.0 * (u + l).sqrt();
                let wb = 2.0 * u / (u + l).sqrt();
                let wc = 2.0 * u / ((u + l) * (u + l).sqrt());
                let w0 = 2.0 / (u + l).sqrt();
                let k = [wa * g1, wa * phi, wb * phi, wb * g1, wc * phi, w0 * phi];
                for (s, k) in s.iter_mut().zip(k) {
                    *s += jac * k;
                }
            }
        }
        s
    }

    /// (9'), (10'), (11'), Q, E and S0 of the moving wake's sums, shifted by d from the cells'
    /// (the signs and factors of module docs), against brute-force quadrature of (12') with
    /// the rear point off the trailing edge: to 1e-11 of the largest (the closed forms and the
    /// 24-point rule are both converged to round-off; a wrong sign of a d term is O(d) = O(0.1)).
    #[test]
    fn moving_sums_equal_quadrature_of_the_wake_relation() {
        let w = wake();
        let (xi_end, t_end) = w.end();
        for (t, d, l) in [
            (t_end + 0.004, xi_end - t_end + 0.003, 0.4),
            (0.31, 0.05, 0.7),
        ] {
            let open = (-2.8, 0.07);
            let mut s = w.sums(t, d, l);
            s.cells.close_open_cell(open.0, open.1);
            let got = [s.kutta(), s.wagner10(), s.wagner11(), s.q(), s.e(), s.s0()];
            let want = brute(&w, t, d, l, open);
            let scale = want.iter().fold(1.0f64, |m, v| m.max(v.abs()));
            for (i, (g, b)) in got.iter().zip(&want).enumerate() {
                assert!(
                    (g - b).abs() <= 1e-11 * scale,
                    "sum {i} at t {t}, d {d}: {g} vs {b}"
                );
            }
        }
    }
}
