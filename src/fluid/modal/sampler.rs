//! The modal entries at any c by the midpoint rule in theta ([`Sampler`]), for building the
//! table.

use super::Layout;
use crate::plate::Modes;
use std::f64::consts::PI;

/// Margin of the sampler's point count (see [`Sampler`]).
const M_SQRT: f64 = 5.0;
const M_EXTRA: f64 = 12.0;

/// The modal entries at any c by the midpoint rule in theta, for building the table.
///
/// Every integrand is an even, 2 pi-periodic function of theta (a function of cos theta times
/// 1 +- cos theta or sin theta sin m theta), so the M-point midpoint rule on (0, pi) is exact
/// for its Fourier modes below 2M and converges geometrically beyond: psi_k(c (1 - cos theta)/2)
/// has Fourier (Bessel) coefficients that fall like (z/2)^m / m! past m ~ z = lambda_k c / 2.
/// M = (N_c + 1 + m_z) / 2 with m_z = z_max + 5 sqrt(z_max) + 12 leaves the first aliased
/// mode at round-off for every allowed mode count (`sampler_matches_direct_quadrature`;
/// z_max + 4 sqrt(z_max) + 10 still does, z_max + 2 sqrt(z_max) + 6 gives 4e-8). The sines sin(m theta_q) are tabulated once; the
/// coefficients C_m and the bilinear forms are then small dense products.
#[derive(Debug, Clone)]
pub struct Sampler {
    layout: Layout,
    /// Midpoints theta_q and cos theta_q.
    cos: Vec<f64>,
    /// (2/pi)(pi/M) sin(theta_q) sin(m theta_q), row q, column m-1.
    sin_w: Vec<f64>,
    /// Scratch: psi_k^(d)(u_q), row q, column d * n + k.
    psi: Vec<f64>,
    /// Scratch: C_m[psi_k^(d)], row m-1, column d * n + k; the same scaled by pi c^2/(8 m);
    /// and both transposed.
    spec: Vec<f64>,
    specw: Vec<f64>,
    spec_t: Vec<f64>,
    specw_t: Vec<f64>,
}

impl Sampler {
    pub fn new(modes: &Modes, nc: usize, c_hi: f64) -> Self {
        let n = modes.len();
        let lmax = (0..n).map(|k| modes.lambda(k)).fold(0.0, f64::max);
        let z = 0.5 * lmax * c_hi;
        let m_z = z + M_SQRT * z.sqrt() + M_EXTRA;
        let m = ((nc as f64 + 1.0 + m_z) / 2.0).ceil() as usize;
        let theta: Vec<f64> = (0..m).map(|q| PI * (q as f64 + 0.5) / m as f64).collect();
        let mut sin_w = vec![0.0; m * nc];
        for (q, th) in theta.iter().enumerate() {
            for j in 0..nc {
                sin_w[q * nc + j] = 2.0 / m as f64 * th.sin() * ((j + 1) as f64 * th).sin();
            }
        }
        Self {
            layout: Layout { n, nc },
            cos: theta.iter().map(|t| t.cos()).collect(),
            sin_w,
            psi: vec![0.0; m * 3 * n],
            spec: vec![0.0; nc * 3 * n],
            specw: vec![0.0; nc * 3 * n],
            spec_t: vec![0.0; nc * 3 * n],
            specw_t: vec![0.0; nc * 3 * n],
        }
    }

    /// Number of quadrature points M.
    pub fn points(&self) -> usize {
        self.cos.len()
    }

    /// All entries at c into `flat` (layout order).
    pub fn sample(&mut self, modes: &Modes, c: f64, flat: &mut [f64]) {
        let Layout { n, nc } = self.layout;
        let m = self.cos.len();
        let w = PI / m as f64;
        flat.fill(0.0);
        for q in 0..m {
            let cq = self.cos[q];
            let u = 0.5 * c * (1.0 - cq);
            let (wp, wm) = (0.5 * c * (1.0 + cq) * w, 0.5 * c * (1.0 - cq) * w);
            for k in 0..n {
                let p = modes.eval(k, u);
                flat[k] += wp * p[0];
                flat[n + k] += wp * p[1];
                flat[2 * n + k] += wm * p[0];
                flat[3 * n + k] += wm * p[1];
                flat[4 * n + k] += 0.5 * w * p[0];
                for (d, pd) in p.iter().take(3).enumerate() {
                    self.psi[q * 3 * n + d * n + k] = *pd;
                }
            }
        }
        for k in 0..n {
            flat[4 * n + k] += flat[3 * n + k];
        }
        // C_m = sum_q sin_w[q, m] psi[q, :]: one rank-one update of the nc x 3n block per q.
        self.spec.fill(0.0);
        let cols = 3 * n;
        for (prow, srow_w) in self.psi.chunks_exact(cols).zip(self.sin_w.chunks_exact(nc)) {
            for (srow, sw) in self.spec.chunks_exact_mut(cols).zip(srow_w) {
                for (s, p) in srow.iter_mut().zip(prow) {
                    *s += sw * p;
                }
            }
        }
        // Bilinear forms (pi c^2 / 8) sum_m C_m[f] C_m[g] / m: scale the rows by 1/m once, then
        // each matrix entry is a dot product over m of two columns of the transposed block.
        let scale = PI * c * c / 8.0;
        for (jm, row) in self.spec.chunks_exact(cols).enumerate() {
            let f = scale / (jm + 1) as f64;
            for (w, r) in self.specw[jm * cols..(jm + 1) * cols].iter_mut().zip(row) {
                *w = f * r;
            }
        }
        // Transposes: spec_t[col][m].
        for (jm, (row, roww)) in self
            .spec
            .chunks_exact(cols)
            .zip(self.specw.chunks_exact(cols))
            .enumerate()
        {
            for col in 0..cols {
                self.spec_t[col * nc + jm] = row[col];
                self.specw_t[col * nc + jm] = roww[col];
            }
        }
        let pairs = [(0usize, 0usize), (0, 1), (0, 2), (1, 1), (1, 2)];
        let base = 5 * n;
        for (mi, (df, dg)) in pairs.iter().enumerate() {
            let o = base + mi * n * n;
            for kk in 0..n {
                let g = &self.specw_t[(dg * n + kk) * nc..(dg * n + kk + 1) * nc];
                for j in 0..n {
                    let f = &self.spec_t[(df * n + j) * nc..(df * n + j + 1) * nc];
                    flat[o + j + n * kk] = f.iter().zip(g).map(|(a, b)| a * b).sum::<f64>();
                }
            }
        }
        // Spectral block: C_m[psi_k^(d)] at spec_off(d) + (m-1) + nc k.
        let so = self.layout.core_len();
        for d in 0..3 {
            for k in 0..n {
                for jm in 0..nc {
                    flat[so + d * nc * n + jm + nc * k] = self.spec[jm * cols + d * n + k];
                }
            }
        }
    }
}
