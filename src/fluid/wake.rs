//! The frozen wake 0 < x < t and its kernel integrals: Kutta, [P] eq. (9); Wagner, [P] eqs.
//! (10)-(12); model.md 2.3, 2.5, 2.6, 3.2.
//!
//! The wake functions g1 = phi~_x(x) and g2 = Phi_x(x, 0, x) are piecewise constant on cells
//! [xi_{i-1}, xi_i] whose ends are the time levels. With u = t - xi and d = c every kernel
//! integral over a cell is closed-form (model.md 3.2, with l = ln(sqrt u + sqrt(u + d))):
//!
//! | name | integrand            | antiderivative                          |
//! |------|----------------------|-----------------------------------------|
//! | K1   | sqrt((u+d)/u)        | sqrt(u(u+d)) + d l                      |
//! | K2   | sqrt(u/(u+d))        | sqrt(u(u+d)) - d l                      |
//! | K3   | sqrt(u(u+d))         | ((2u+d)/4) sqrt(u(u+d)) - (d^2/4) l     |
//! | K4   | u^1/2 (u+d)^-3/2     | -2 sqrt(u/(u+d)) + 2 l                  |
//! | K5   | u^3/2 (u+d)^-3/2     | K2 - d K4                               |
//! | K6   | u^3/2 (u+d)^-1/2     | K3 - d K2                               |
//!
//! Over the wake, (9) is sum g1 dK1; (10) is sum (g1 dK3 + g2 dK1) since Phi_x = (t-xi) g1 + g2
//! by (12); (11) is sum (g1 dK6 + g2 dK2); the wake integral Q of (13) is sum g1 dK2; and
//! E of model.md 2.6 is sum (g1 dK5 + g2 dK4).

/// The six antiderivatives at u >= 0 for d = c > 0.
#[inline]
pub fn kernels(u: f64, d: f64) -> [f64; 6] {
    let su = u.sqrt();
    let sd = (u + d).sqrt();
    let root = su * sd;
    let l = (su + sd).ln();
    let k1 = root + d * l;
    let k2 = root - d * l;
    let k3 = 0.25 * (2.0 * u + d) * root - 0.25 * d * d * l;
    let k4 = -2.0 * su / sd + 2.0 * l;
    let k5 = k2 - d * k4;
    let k6 = k3 - d * k2;
    [k1, k2, k3, k4, k5, k6]
}

/// Wake integrals at (t, c) over the frozen cells, plus the weights of the open cell [xi_n, t].
#[derive(Debug, Clone, Copy, Default)]
pub struct WakeSums {
    /// Left side of (9): int sqrt((t+c-xi)/(t-xi)) g1.
    pub kutta: f64,
    /// Left side of (10): int sqrt((t+c-xi)/(t-xi)) Phi_x.
    pub wagner10: f64,
    /// Left side of (11): int sqrt((t-xi)/(t+c-xi)) Phi_x.
    pub wagner11: f64,
    /// Q = int sqrt((t-xi)/(t+c-xi)) g1, the wake integral of (13).
    pub q: f64,
    /// E = int (t-xi)^1/2 (t+c-xi)^-3/2 Phi_x (model.md 2.6).
    pub e: f64,
    /// Open-cell weights K(delta) - K(0), delta = t - xi_n, for K1..K6.
    pub open: [f64; 6],
}

impl WakeSums {
    /// Adds a cell with values g1, g2 and kernel weights dk.
    #[inline]
    fn add(&mut self, g1: f64, g2: f64, dk: &[f64; 6]) {
        self.kutta += g1 * dk[0];
        self.wagner10 += g1 * dk[2] + g2 * dk[0];
        self.wagner11 += g1 * dk[5] + g2 * dk[1];
        self.q += g1 * dk[1];
        self.e += g1 * dk[4] + g2 * dk[3];
    }

    /// Includes the open cell with values g1, g2.
    pub fn close_open_cell(&mut self, g1: f64, g2: f64) {
        let w = self.open;
        self.add(g1, g2, &w);
    }
}

/// Piecewise-constant wake: cell i spans [xi_{i-1}, xi_i] with xi_0 = 0.
#[derive(Debug, Clone, Default)]
pub struct Wake {
    /// Right ends xi_i of the cells (the time levels).
    pub xi: Vec<f64>,
    /// g1 = phi~_x on each cell.
    pub g1: Vec<f64>,
    /// g2 = Phi_x(x, 0, x) on each cell.
    pub g2: Vec<f64>,
}

impl Wake {
    pub fn with_capacity(n: usize) -> Self {
        Self {
            xi: Vec::with_capacity(n),
            g1: Vec::with_capacity(n),
            g2: Vec::with_capacity(n),
        }
    }

    /// End of the frozen wake (0 when empty).
    pub fn end(&self) -> f64 {
        self.xi.last().copied().unwrap_or(0.0)
    }

    pub fn len(&self) -> usize {
        self.xi.len()
    }

    pub fn is_empty(&self) -> bool {
        self.xi.is_empty()
    }

    /// Freezes a new cell [end, xi] with values g1, g2.
    pub fn push(&mut self, xi: f64, g1: f64, g2: f64) {
        self.xi.push(xi);
        self.g1.push(g1);
        self.g2.push(g2);
    }

    /// Drops cells beyond the first `n`.
    pub fn truncate(&mut self, n: usize) {
        self.xi.truncate(n);
        self.g1.truncate(n);
        self.g2.truncate(n);
    }

    /// The wake integrals at time t >= end() and wetted length c > 0 (one pass, no allocation).
    pub fn sums(&self, t: f64, c: f64) -> WakeSums {
        let mut s = WakeSums::default();
        let mut k_prev = kernels(t, c);
        for i in 0..self.xi.len() {
            let k = kernels(t - self.xi[i], c);
            let dk = [
                k_prev[0] - k[0],
                k_prev[1] - k[1],
                k_prev[2] - k[2],
                k_prev[3] - k[3],
                k_prev[4] - k[4],
                k_prev[5] - k[5],
            ];
            s.add(self.g1[i], self.g2[i], &dk);
            k_prev = k;
        }
        let k0 = kernels(0.0, c);
        for (o, (kp, k0)) in s.open.iter_mut().zip(k_prev.iter().zip(k0.iter())) {
            *o = kp - k0;
        }
        s
    }

    /// phi~ at the cell ends: the running integral of g1 (for post-processing).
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

    /// phi~(x) from the table of [`Wake::potential_table`], by binary search.
    pub fn potential_from(&self, table: &[f64], x: f64) -> f64 {
        let i = self.xi.partition_point(|&r| r < x);
        if i >= self.xi.len() {
            return table.last().copied().unwrap_or(0.0);
        }
        let (left, base) = if i == 0 {
            (0.0, 0.0)
        } else {
            (self.xi[i - 1], table[i - 1])
        };
        base + self.g1[i] * (x - left).max(0.0)
    }

    /// phi~(x) = int_0^x g1, the wake potential of [P] eq. (4) (for post-processing).
    pub fn potential(&self, x: f64) -> f64 {
        let mut acc = 0.0;
        let mut left = 0.0;
        for i in 0..self.xi.len() {
            let right = self.xi[i];
            if x <= right {
                return acc + self.g1[i] * (x - left).max(0.0);
            }
            acc += self.g1[i] * (right - left);
            left = right;
        }
        acc
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // The antiderivatives K1..K6 are checked against their integrands in tests/props.rs.

    #[test]
    fn potential_is_running_integral() {
        let mut w = Wake::default();
        w.push(0.1, 2.0, 0.0);
        w.push(0.3, -1.0, 0.0);
        assert!((w.potential(0.05) - 0.1).abs() < 1e-15);
        assert!((w.potential(0.2) - (0.2 - 0.1)).abs() < 1e-15);
        assert!((w.potential(0.3) - (0.2 - 0.2)).abs() < 1e-15);
    }
}
