//! The wake integrals cell by cell, the O(n) reference of [`Wake::sums`].

use super::{kernels, open_weights, second_kernels, Wake, WakeSums};

impl Wake {
    /// The wake integrals cell by cell with `f64::ln` (the reference that [`Wake::sums`] is
    /// tested against): on [a, b] with values G_a, G_b and slope s, int G k = G_a K(t - a) -
    /// G_b K(t - b) + s (KK(t - a) - KK(t - b)); the open cell's share of the last node is G_n
    /// (K(delta) - K(0) - B).
    pub fn sums_direct(&self, t: f64, c: f64) -> WakeSums {
        let mut s = WakeSums::default();
        let (mut k_a, mut kk_a) = (kernels(t, c), second_kernels(t, c));
        for i in 0..self.len() {
            let (ga, gb) = (self.node(i), self.node(i + 1));
            let u = t - self.xi[i];
            let (k_b, kk_b) = (kernels(u, c), second_kernels(u, c));
            let (mut w1, mut w2) = ([0.0; 6], [0.0; 6]);
            for j in 0..6 {
                let dkk = kk_a[j] - kk_b[j];
                w1[j] = self.s1[i] * dkk;
                w2[j] = self.s2[i] * dkk;
            }
            s.add(1.0, &w1, 1.0, &w2);
            s.add(ga.0, &k_a, ga.1, &k_a);
            s.add(-gb.0, &k_b, -gb.1, &k_b);
            (k_a, kk_a) = (k_b, kk_b);
        }
        let delta = t - self.end();
        let k0 = kernels(0.0, c);
        let b = if delta > 0.0 {
            open_weights(delta, c)
        } else {
            [0.0; 6]
        };
        if self.is_empty() {
            for j in 0..6 {
                s.open[j] = k_a[j] - k0[j];
            }
        } else {
            let gn = self.node(self.len());
            let mut a = [0.0; 6];
            for j in 0..6 {
                a[j] = k_a[j] - k0[j] - b[j];
            }
            s.add(gn.0, &a, gn.1, &a);
            s.open = b;
        }
        s.open2 = b;
        s
    }
}
