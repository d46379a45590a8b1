//! Quadrature on the wetted interval 0 < u < c through u = c (1 - cos theta) / 2; model.md 2.9.
//!
//! With this substitution the square-root weights of the modal integrals become smooth:
//! sqrt((c-u)/u) du = (c/2)(1 + cos theta) d theta, sqrt(u/(c-u)) du = (c/2)(1 - cos theta) d theta,
//! du / sqrt(u(c-u)) = d theta. Gauss-Legendre in theta on (0, pi) is then spectrally accurate.

use std::f64::consts::PI;

/// Gauss-Legendre nodes and weights on (-1, 1), by Newton on the Legendre recurrence.
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    gauss_legendre_into(&mut x, &mut w);
    (x, w)
}

/// [`gauss_legendre`] into x and w (of equal length n), without allocating.
pub fn gauss_legendre_into(x: &mut [f64], w: &mut [f64]) {
    let n = x.len();
    for i in 0..n.div_ceil(2) {
        let mut z = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, z);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * z * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            let pn = if n == 0 { 1.0 } else { p1 };
            let pnm1 = if n == 0 { 0.0 } else { p0 };
            dp = n as f64 * (z * pn - pnm1) / (z * z - 1.0);
            let dz = pn / dp;
            z -= dz;
            if dz.abs() < 1e-16 {
                break;
            }
        }
        x[i] = -z;
        x[n - 1 - i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
        w[n - 1 - i] = w[i];
    }
}

/// Gauss-Legendre rule in theta on (0, pi): nodes theta_q with weights, and their cosines.
#[derive(Debug, Clone)]
pub struct ThetaRule {
    pub theta: Vec<f64>,
    pub weight: Vec<f64>,
    pub cos: Vec<f64>,
    pub sin: Vec<f64>,
}

impl ThetaRule {
    pub fn new(n: usize) -> Self {
        let (x, w) = gauss_legendre(n);
        let theta: Vec<f64> = x.iter().map(|x| 0.5 * PI * (x + 1.0)).collect();
        let weight = w.iter().map(|w| 0.5 * PI * w).collect();
        let cos = theta.iter().map(|t| t.cos()).collect();
        let sin = theta.iter().map(|t| t.sin()).collect();
        Self {
            theta,
            weight,
            cos,
            sin,
        }
    }

    pub fn len(&self) -> usize {
        self.theta.len()
    }

    pub fn is_empty(&self) -> bool {
        self.theta.is_empty()
    }

    /// The point u = c (1 - cos theta_q) / 2 of the wetted interval.
    pub fn u(&self, q: usize, c: f64) -> f64 {
        0.5 * c * (1.0 - self.cos[q])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_polynomials_exactly() {
        // An n-point rule is exact to degree 2n-1 (round-off ~1e-15).
        let (x, w) = gauss_legendre(9);
        for deg in 0..18 {
            let q: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(deg)).sum();
            let exact = if deg % 2 == 1 {
                0.0
            } else {
                2.0 / (deg as f64 + 1.0)
            };
            assert!((q - exact).abs() < 1e-14, "degree {deg}: {q} vs {exact}");
        }
    }

    #[test]
    fn closed_form_weights_model_5() {
        // model.md 5: int sqrt((c-u)/u) du = int sqrt(u/(c-u)) du = pi c/2;
        // int sqrt((c-u)/u) u du = pi c^2/8; int sqrt(u/(c-u)) u du = 3 pi c^2/8.
        let r = ThetaRule::new(64);
        let c = 0.7;
        let mut s = [0.0; 4];
        for q in 0..r.len() {
            let u = r.u(q, c);
            let wp = 0.5 * c * (1.0 + r.cos[q]) * r.weight[q];
            let wm = 0.5 * c * (1.0 - r.cos[q]) * r.weight[q];
            s[0] += wp;
            s[1] += wm;
            s[2] += wp * u;
            s[3] += wm * u;
        }
        let e = [
            PI * c / 2.0,
            PI * c / 2.0,
            PI * c * c / 8.0,
            3.0 * PI * c * c / 8.0,
        ];
        for i in 0..4 {
            assert!((s[i] - e[i]).abs() < 1e-14);
        }
    }
}
