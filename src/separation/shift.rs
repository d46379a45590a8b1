//! The dry modes seen from the rear point: psi_k(d + x) as a short sum of functions of x alone
//! with coefficients that depend on d (or c) alone; model-bv.md BV5 (the modal integrals on
//! (d, c)), docs/separation.md (the table).
//!
//! - k = 0: psi_0 = 1 (basis {1}).
//! - k = 1: psi_1(d + x) = sqrt3 (2d - 1) + 2 sqrt3 x (basis {1, x}).
//! - k >= 2: with psi_k(s) = ((1 + sigma)/2) e^(-lambda s) + (g/2) e^(lambda (s - 1)) +
//!   cos(lambda s) - sigma sin(lambda s), g = e^lambda (1 - sigma) (plate::modes, without
//!   cancellation), psi_k(d + x) = A e^(-lambda x) + B e^(lambda (x - l)) + C cos(lambda x) +
//!   D sin(lambda x) with A = ((1 + sigma)/2) e^(-lambda d), B = (g/2) e^(lambda (c - 1)) (since
//!   d + x - 1 = c - 1 + x - l), C = cos(lambda d) - sigma sin(lambda d) and
//!   D = -sin(lambda d) - sigma cos(lambda d).
//!
//! Every basis function is bounded by 1 on 0 <= x <= l and every coefficient by
//! e^(lambda (c_hi - 1)), so the sum has no cancellation. A derivative in s acts on the
//! coefficients only: (A, B, C, D) -> lambda (-A, B, D, -C), and (alpha_1, alpha_x) -> (alpha_x, 0).
//! So every modal integral on (d, c) is a sum over the bases of [coefficient(d, c)] x
//! [integral of a basis function over (0, l)], and a table needs one dimension for each.

use crate::plate::Modes;

/// A basis function of x = s - d on the wetted patch 0 < x < l.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Basis {
    /// 1.
    One,
    /// x.
    X,
    /// e^(-lambda x).
    Down(f64),
    /// e^(lambda (x - l)).
    Up(f64),
    /// cos(lambda x).
    Cos(f64),
    /// sin(lambda x).
    Sin(f64),
}

impl Basis {
    /// The basis function at x on a patch of width l.
    pub fn at(&self, x: f64, l: f64) -> f64 {
        match *self {
            Basis::One => 1.0,
            Basis::X => x,
            Basis::Down(lam) => (-lam * x).exp(),
            Basis::Up(lam) => (lam * (x - l)).exp(),
            Basis::Cos(lam) => (lam * x).cos(),
            Basis::Sin(lam) => (lam * x).sin(),
        }
    }
}

/// Where a coefficient is evaluated: at the rear point d or at the spray root c.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    Rear,
    Root,
}

/// Mode k's bases and the closed form of its coefficients.
#[derive(Debug, Clone)]
pub struct ModeShift {
    pub bases: Vec<Basis>,
    pub anchors: Vec<Anchor>,
    lambda: f64,
    sigma: f64,
    /// g = e^lambda (1 - sigma).
    growth: f64,
}

/// g = e^lambda (1 - sigma) without cancellation, the closed form of plate::modes.
fn growth(l: f64) -> f64 {
    let em = (-l).exp();
    (l.cos() - l.sin() - em) / ((1.0 - em * em) / 2.0 - l.sin() * em)
}

impl ModeShift {
    /// The representation of every mode of `modes`.
    pub fn all(modes: &Modes) -> Vec<ModeShift> {
        (0..modes.len())
            .map(|k| {
                let (lambda, sigma) = (modes.lambda(k), modes.sigma(k));
                let (bases, anchors) = match k {
                    0 => (vec![Basis::One], vec![Anchor::Rear]),
                    1 => (vec![Basis::One, Basis::X], vec![Anchor::Rear; 2]),
                    _ => (
                        vec![
                            Basis::Down(lambda),
                            Basis::Up(lambda),
                            Basis::Cos(lambda),
                            Basis::Sin(lambda),
                        ],
                        vec![Anchor::Rear, Anchor::Root, Anchor::Rear, Anchor::Rear],
                    ),
                };
                let growth = if k >= 2 { growth(lambda) } else { 0.0 };
                ModeShift {
                    bases,
                    anchors,
                    lambda,
                    sigma,
                    growth,
                }
            })
            .collect()
    }

    pub fn len(&self) -> usize {
        self.bases.len()
    }

    pub fn is_empty(&self) -> bool {
        self.bases.is_empty()
    }

    /// Coefficient b as a function of its anchor point s (d for `Rear`, c for `Root`): the
    /// function the table samples (build time only).
    pub fn coefficient(&self, b: usize, s: f64) -> f64 {
        let r3 = 3f64.sqrt();
        let (lam, sg) = (self.lambda, self.sigma);
        match self.bases[b] {
            Basis::One if self.bases.len() == 1 => 1.0,
            Basis::One => r3 * (2.0 * s - 1.0),
            Basis::X => 2.0 * r3,
            Basis::Down(_) => 0.5 * (1.0 + sg) * (-lam * s).exp(),
            Basis::Up(_) => 0.5 * self.growth * (lam * (s - 1.0)).exp(),
            Basis::Cos(_) => (lam * s).cos() - sg * (lam * s).sin(),
            Basis::Sin(_) => -(lam * s).sin() - sg * (lam * s).cos(),
        }
    }

    /// The coefficients of psi' from those of psi (`alpha` -> `out`, both of length len()).
    pub fn derive(&self, alpha: &[f64], out: &mut [f64]) {
        match self.bases.len() {
            1 => out[0] = 0.0,
            2 => {
                out[0] = alpha[1];
                out[1] = 0.0;
            }
            _ => {
                let lam = self.lambda;
                out[0] = -lam * alpha[0];
                out[1] = lam * alpha[1];
                out[2] = lam * alpha[3];
                out[3] = -lam * alpha[2];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The representation reproduces psi, psi', psi'' of plate::modes for every mode count
    /// allowed, on and a little beyond the plate (s up to 1.1): round-off of O(1) sums,
    /// scaled by lambda^m for the m-th derivative.
    #[test]
    fn shifted_sum_equals_the_mode_and_its_derivatives() {
        let modes = Modes::new(crate::params::MODES_MAX);
        let shifts = ModeShift::all(&modes);
        for (k, sh) in shifts.iter().enumerate() {
            let lam = modes.lambda(k).max(1.0);
            for &(d, c) in &[(0.0, 0.3), (0.2, 1.1), (0.55, 0.9), (0.0, 1.0), (0.9, 1.05)] {
                let l = c - d;
                let mut alpha: Vec<f64> = (0..sh.len())
                    .map(|b| {
                        let at = if sh.anchors[b] == Anchor::Rear { d } else { c };
                        sh.coefficient(b, at)
                    })
                    .collect();
                let mut next = alpha.clone();
                for m in 0..3 {
                    for x in [0.0, 0.3 * l, l] {
                        let sum: f64 = (0..sh.len()).map(|b| alpha[b] * sh.bases[b].at(x, l)).sum();
                        let exact = modes.eval(k, d + x)[m];
                        let tol = 2e-14 * lam.powi(m as i32) * (1.0 + exact.abs());
                        assert!(
                            (sum - exact).abs() < tol,
                            "k={k} m={m} d={d} c={c} x={x}: {sum} vs {exact}"
                        );
                    }
                    sh.derive(&alpha, &mut next);
                    std::mem::swap(&mut alpha, &mut next);
                }
            }
        }
    }
}
