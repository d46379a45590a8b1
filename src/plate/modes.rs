//! Orthonormal dry modes psi_k(s) of the free-free Euler beam on 0 < s < 1, \[P\] eqs. (6)-(8);
//! model.md 1.4.
//!
//! - Rigid modes: psi_0 = 1 (heave), psi_1 = sqrt(3) (2s - 1) (pitch).
//! - Elastic modes, k >= 2: psi_k = cosh(l s) + cos(l s) - sigma_k [sinh(l s) + sin(l s)] with
//!   l = lambda_k the k-th root of cos(l) cosh(l) = 1 (lambda_k ~ (k - 1/2) pi) and
//!   sigma_k = (cosh l - cos l) / (sinh l - sin l).
//!
//! All modes satisfy int_0^1 psi_j psi_k ds = delta_jk and the free-end conditions
//! psi'' = psi''' = 0 at s = 0 and s = 1. For large l the combinations cosh - sigma sinh and
//! sinh - sigma cosh cancel catastrophically; they are evaluated here through
//! e^{l} (1 - sigma), which has a closed form without cancellation (model.md 1.4, caution).

use std::f64::consts::PI;

/// The first `n` dry modes, with their wavenumbers precomputed once.
#[derive(Debug, Clone)]
pub struct Modes {
    /// lambda_k: 0 for the rigid modes, the roots of cos(l) cosh(l) = 1 for k >= 2.
    lambda: Vec<f64>,
    /// sigma_k for k >= 2 (unused, 0, for the rigid modes).
    sigma: Vec<f64>,
    /// e^{lambda_k} (1 - sigma_k), the cancellation-free part of the growing exponential.
    growth: Vec<f64>,
}

/// Root k >= 2 of cos(l) cosh(l) = 1, by Newton from (k - 1/2) pi on cos(l) - 1/cosh(l).
pub fn free_free_root(k: usize) -> f64 {
    assert!(k >= 2, "elastic modes start at k = 2");
    let mut l = (k as f64 - 0.5) * PI;
    for _ in 0..50 {
        let f = l.cos() - 1.0 / l.cosh();
        let df = -l.sin() + l.tanh() / l.cosh();
        let step = f / df;
        l -= step;
        if step.abs() < 1e-15 * l {
            break;
        }
    }
    l
}

impl Modes {
    /// The modes k = 0 .. n-1 (n = 2: rigid plate).
    pub fn new(n: usize) -> Self {
        let mut lambda = vec![0.0; n];
        let mut sigma = vec![0.0; n];
        let mut growth = vec![0.0; n];
        for k in 2..n {
            let l = free_free_root(k);
            let em = (-l).exp();
            // sinh l - sin l = e^l [ (1 - e^{-2l})/2 - sin(l) e^{-l} ];
            // (sinh l - sin l) - (cosh l - cos l) = cos l - sin l - e^{-l}.
            let g = (l.cos() - l.sin() - em) / ((1.0 - em * em) / 2.0 - l.sin() * em);
            lambda[k] = l;
            growth[k] = g;
            sigma[k] = 1.0 - g * em;
        }
        Self {
            lambda,
            sigma,
            growth,
        }
    }

    /// Number of modes.
    pub fn len(&self) -> usize {
        self.lambda.len()
    }

    /// Always false: a plate has at least its two rigid modes.
    pub fn is_empty(&self) -> bool {
        self.lambda.is_empty()
    }

    /// lambda_k (0 for the rigid modes).
    pub fn lambda(&self, k: usize) -> f64 {
        self.lambda[k]
    }

    /// sigma_k (0 for the rigid modes).
    pub fn sigma(&self, k: usize) -> f64 {
        self.sigma[k]
    }

    /// [psi_k, psi_k', psi_k'', psi_k'''] at s (derivatives in s).
    pub fn eval(&self, k: usize, s: f64) -> [f64; 4] {
        match k {
            0 => [1.0, 0.0, 0.0, 0.0],
            1 => {
                let r3 = 3f64.sqrt();
                [r3 * (2.0 * s - 1.0), 2.0 * r3, 0.0, 0.0]
            }
            _ => {
                let l = self.lambda[k];
                let sg = self.sigma[k];
                let x = l * s;
                let em = (-x).exp();
                let ep = (x - l).exp() * self.growth[k]; // e^x (1 - sigma)
                let c_minus = 0.5 * (em * (1.0 + sg) + ep); // cosh x - sigma sinh x
                let s_minus = 0.5 * (ep - em * (1.0 + sg)); // sinh x - sigma cosh x
                let (sx, cx) = x.sin_cos();
                [
                    c_minus + cx - sg * sx,
                    l * (s_minus - sx - sg * cx),
                    l * l * (c_minus - cx + sg * sx),
                    l * l * l * (s_minus + sx + sg * cx),
                ]
            }
        }
    }
}

/// Largest dry natural frequency sqrt(gamma/mu) lambda_max^2 of the first `n` modes
/// (nondimensional, units U/L; 0 for the rigid plate, n = 2): the stiffness the exponential
/// integrator takes exactly (it set the stability limit of the explicit step before issue 9).
pub fn max_dry_frequency(n: usize, mu: f64, gamma: f64) -> f64 {
    if n < 3 {
        return 0.0;
    }
    let l = free_free_root(n - 1);
    l * l * (gamma / mu).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_match_model_table() {
        // model.md 1.4 table, printed to 7-8 digits.
        let expect = [
            4.7300407, 7.8532046, 10.9956078, 14.1371655, 17.2787597, 20.4203522,
        ];
        for (i, e) in expect.iter().enumerate() {
            assert!((free_free_root(i + 2) - e).abs() < 1e-6);
        }
        let m = Modes::new(7);
        assert!((m.sigma(2) - 0.9825022).abs() < 1e-7);
        assert!((m.sigma(3) - 1.0007773).abs() < 1e-7);
    }
}
