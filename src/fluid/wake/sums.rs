//! The wake integrals of one evaluation ([`WakeSums`]).

#[cfg(doc)]
use super::open_weights;

/// Wake integrals at (t, c): the known part (frozen nodes and the open cell's share of the
/// last node), plus the weights of the open cell's new node values.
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
    /// int (t-xi)^1/2 (t+c-xi)^-3/2 g1: the part of E that a rear point off the trailing edge
    /// shifts (Phi_x = u g1 + g3 - d g1 there, [`super::moving`]).
    pub e_g1: f64,
    /// Weights of the new node value of g1 for K1..K6: B of [`open_weights`] (on the first
    /// cell, where g1 is constant, K(t) - K(0)).
    pub open: [f64; 6],
    /// The same for g2 (always B: g2 is linear on the first cell too, from g2(0) = 0).
    pub open2: [f64; 6],
}

impl WakeSums {
    /// Adds g1 against kernel weights w1 and g2 against w2.
    #[inline]
    pub(super) fn add(&mut self, g1: f64, w1: &[f64; 6], g2: f64, w2: &[f64; 6]) {
        self.kutta += g1 * w1[0];
        self.wagner10 += g1 * w1[2] + g2 * w2[0];
        self.wagner11 += g1 * w1[5] + g2 * w2[1];
        self.q += g1 * w1[1];
        self.e += g1 * w1[4] + g2 * w2[3];
        self.e_g1 += g1 * w1[3];
    }

    /// The five sums as [kutta, wagner10, wagner11, q, e].
    pub fn values(&self) -> [f64; 5] {
        [self.kutta, self.wagner10, self.wagner11, self.q, self.e]
    }

    /// Includes the open cell's new node values g1, g2.
    pub fn close_open_cell(&mut self, g1: f64, g2: f64) {
        let (w1, w2) = (self.open, self.open2);
        self.add(g1, &w1, g2, &w2);
    }
}
