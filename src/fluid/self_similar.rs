//! The self-similar start at t -> 0, model.md 2.10.
//!
//! For small t the plate keeps its initial velocity and the flow is self-similar: c = lambda t,
//! g1 = A_s, g2 = B_s x. With sigma = (t - xi)/t the wake integrals of \[P\] eqs. (9)-(11) reduce
//! to integrals over 0 < sigma < 1 (the kernels of [`super::wake::kernels`] with d = lambda):
//!
//! - (9):  A_s J1(lambda) = -(1 + v0) pi lambda / 2, J1 = int sqrt((lambda+sigma)/sigma);
//! - (10): int sqrt((lambda+sigma)/sigma) [sigma A_s + (1-sigma) B_s] = pi lambda^2/8 - pi v0 lambda/2;
//! - (11): int sqrt(sigma/(lambda+sigma)) [sigma A_s + (1-sigma) B_s] = -3 pi lambda^2/8 + pi v0 lambda/2.
//!
//! (9) and (10) give A_s and B_s for a trial lambda; (11) is then one equation for lambda, with a
//! unique root for each v0 > 0, found by bisection.

use super::wake::kernels;
use std::f64::consts::PI;

/// The self-similar solution: c_dot(0) = lambda, g1 = a_s, g2 = b_s x.
#[derive(Debug, Clone, Copy)]
pub struct SelfSimilar {
    pub lambda: f64,
    pub a_s: f64,
    pub b_s: f64,
}

/// (A_s, B_s, residual of (11)) for a trial lambda.
fn residual(v0: f64, lambda: f64) -> (f64, f64, f64) {
    let k1 = kernels(1.0, lambda);
    let k0 = kernels(0.0, lambda);
    let d = |i: usize| k1[i] - k0[i];
    // int sqrt((l+s)/s) = K1; int s sqrt((l+s)/s) = K3; int sqrt(s/(l+s)) = K2; int s sqrt(s/(l+s)) = K6.
    let (j1, j3, j2, j6) = (d(0), d(2), d(1), d(5));
    let a_s = -(1.0 + v0) * PI * lambda / 2.0 / j1;
    let b_s = (PI * lambda * lambda / 8.0 - PI * v0 * lambda / 2.0 - j3 * a_s) / (j1 - j3);
    let r = j6 * a_s + (j2 - j6) * b_s + 3.0 * PI * lambda * lambda / 8.0 - PI * v0 * lambda / 2.0;
    (a_s, b_s, r)
}

impl SelfSimilar {
    /// Solves for lambda by bisection on (0, 10 (1 + v0)); None if (11) has no sign change
    /// there (never seen for v0 > 0: lambda -> 0.138 as v0 -> 0, the pitch alone wets).
    pub fn solve(v0: f64) -> Option<Self> {
        let f = |l: f64| residual(v0, l).2;
        let (mut lo, mut hi) = (1e-9, 10.0 * (1.0 + v0));
        let flo = f(lo);
        let product = flo * f(hi);
        if product.is_nan() || product >= 0.0 {
            return None;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if (f(mid) > 0.0) == (flo > 0.0) {
                lo = mid;
            } else {
                hi = mid;
            }
            if hi - lo < 1e-15 * hi {
                break;
            }
        }
        let lambda = 0.5 * (lo + hi);
        let (a_s, b_s, _) = residual(v0, lambda);
        Some(Self { lambda, a_s, b_s })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn model_table_2_10() {
        // model.md 2.10 table, printed to 4-6 digits.
        let rows = [
            (0.5, 0.8933, -0.9570, 0.2797),
            (1.0, 1.5750, -1.7962, 0.1482),
            (1.665575, 2.47068, -3.09318, -0.20974),
            (2.0, 2.9190, -3.8176, -0.4476),
            (3.0, 4.2565, -6.2450, -1.3404),
        ];
        for (v0, l, a, b) in rows {
            let s = SelfSimilar::solve(v0).unwrap();
            assert!((s.lambda - l).abs() < 6e-5, "v0={v0}: {}", s.lambda);
            assert!((s.a_s - a).abs() < 6e-5, "v0={v0}: {}", s.a_s);
            assert!((s.b_s - b).abs() < 6e-5, "v0={v0}: {}", s.b_s);
        }
    }
}
