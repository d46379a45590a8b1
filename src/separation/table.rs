//! The modal integrals on (d, c) from one-dimensional tables, without mode evaluation at
//! evaluation time; model-bv.md BV5, docs/separation.md (design and measured accuracy).
//!
//! By [`super::shift`], psi_k^(m)(d + x) = sum_b (D^m alpha_k)_b(d, c) E_b(x; l): every modal integral
//! on (d, c) is a sum over bases of a coefficient (a function of d or c) times an integral of a
//! basis function over (0, l) (a function of l). Two kinds of Chebyshev table therefore suffice:
//!
//! - in l on (0, c_hi), for every basis b: P\[E_b\]/l, I\[E_b\]/l, Z\[E_b\], C2\[E_b\]/l^2 (C2 the weight
//!   of dI/dc), the sine coefficients C_n\[E_b\], and for every pair b <= b' the bilinear form
//!   B(E_b, E_b')/l^2 (so that m, n, r, q, w cost N^2 small products, not N^2 N_c);
//! - in s on (0, c_hi), for every coefficient alpha_kb, evaluated at d (or at c for e^(lambda(x-l))).
//!
//! The entries are entire functions of l and s; with 30 + 1.05 lambda_max terms (the rule of
//! the base table, for entries that oscillate like cos(2 lambda l)) the evaluated values match
//! [`super::patch::PatchValues::direct`] to ~1e-13 relative (`examples/patch_table_accuracy.rs`).

use super::patch::{PatchLayout, PatchValues, Vector};
use super::shift::{Anchor, Basis, ModeShift};
use crate::fluid::quadrature::ThetaRule;
use crate::plate::Modes;
use std::f64::consts::PI;

/// Which entries to evaluate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// Vectors and matrices (dynamics, P1, towing power).
    Core,
    /// Sine coefficients (pressure profile, flow potential).
    Spectral,
    All,
}

/// A Chebyshev series of `len` entries on (0, hi), degree-major: coef[j * len + e].
#[derive(Debug, Clone)]
struct Cheb {
    hi: f64,
    degree: usize,
    len: usize,
    coef: Vec<f64>,
}

impl Cheb {
    /// Interpolates `f` (which writes `len` entries at a point) at `degree` Chebyshev points.
    fn build(hi: f64, degree: usize, len: usize, mut f: impl FnMut(f64, &mut [f64])) -> Self {
        let mut samples = vec![0.0; degree * len];
        for m in 0..degree {
            let x = (PI * (m as f64 + 0.5) / degree as f64).cos();
            f(0.5 * hi * (1.0 + x), &mut samples[m * len..(m + 1) * len]);
        }
        let mut coef = vec![0.0; degree * len];
        for j in 0..degree {
            let norm = if j == 0 { 1.0 } else { 2.0 } / degree as f64;
            for m in 0..degree {
                let w = norm * (PI * j as f64 * (m as f64 + 0.5) / degree as f64).cos();
                let (dst, src) = (&mut coef[j * len..(j + 1) * len], &samples[m * len..]);
                for (d, s) in dst.iter_mut().zip(src) {
                    *d += w * s;
                }
            }
        }
        Self {
            hi,
            degree,
            len,
            coef,
        }
    }

    /// T_j at x, into `t` (length degree).
    fn basis(&self, x: f64, t: &mut [f64]) {
        let y = 2.0 * x / self.hi - 1.0;
        t[0] = 1.0;
        if self.degree > 1 {
            t[1] = y;
        }
        for j in 2..self.degree {
            t[j] = 2.0 * y * t[j - 1] - t[j - 2];
        }
    }

    /// Entries [from, to) with the basis values `t`, into `out`.
    fn eval(&self, t: &[f64], from: usize, to: usize, out: &mut [f64]) {
        out.fill(0.0);
        for (j, tj) in t.iter().enumerate() {
            let src = &self.coef[j * self.len + from..j * self.len + to];
            for (o, s) in out.iter_mut().zip(src) {
                *o += s * tj;
            }
        }
    }
}

/// The one-dimensional tables of one mode count and their scratch layout.
#[derive(Debug, Clone)]
pub struct PatchTable {
    pub layout: PatchLayout,
    pub c_hi: f64,
    shifts: Vec<ModeShift>,
    /// First global basis index of each mode.
    first: Vec<usize>,
    nb: usize,
    /// In l: 4 nb functionals, nb (nb + 1)/2 pair forms, nb nc sine coefficients.
    width: Cheb,
    /// In s: one coefficient per global basis.
    anchor: Cheb,
}

/// Scratch of an evaluation (no allocation at evaluation time).
#[derive(Debug, Clone)]
pub struct TableScratch {
    t_l: Vec<f64>,
    t_d: Vec<f64>,
    t_c: Vec<f64>,
    width: Vec<f64>,
    coef_c: Vec<f64>,
    /// alpha, D alpha, D^2 alpha per global basis.
    alpha: [Vec<f64>; 3],
    /// l^2 B(E_b, E_b'), all nb x nb.
    pairs: Vec<f64>,
}

impl PatchTable {
    /// Samples the tables of `modes` on (0, c_hi) with `degree` terms, by `rule`.
    pub fn build(modes: &Modes, rule: &ThetaRule, nc: usize, c_hi: f64, degree: usize) -> Self {
        let shifts = ModeShift::all(modes);
        let first: Vec<usize> = shifts
            .iter()
            .scan(0, |acc, s| {
                let f = *acc;
                *acc += s.len();
                Some(f)
            })
            .collect();
        let bases: Vec<Basis> = shifts.iter().flat_map(|s| s.bases.clone()).collect();
        let nb = bases.len();
        let len = 4 * nb + nb * (nb + 1) / 2 + nb * nc;
        let width = Cheb::build(c_hi, degree, len, |l, out| {
            width_entries(&bases, rule, nc, l, out)
        });
        let anchor = Cheb::build(c_hi, degree, nb, |s, out| {
            for (sh, f) in shifts.iter().zip(&first) {
                for b in 0..sh.len() {
                    out[f + b] = sh.coefficient(b, s);
                }
            }
        });
        Self {
            layout: PatchLayout { n: modes.len(), nc },
            c_hi,
            shifts,
            first,
            nb,
            width,
            anchor,
        }
    }

    /// Value holder and scratch sized for this table.
    pub fn values(&self) -> (PatchValues, TableScratch) {
        let deg = self.width.degree;
        let scratch = TableScratch {
            t_l: vec![0.0; deg],
            t_d: vec![0.0; deg],
            t_c: vec![0.0; deg],
            width: vec![0.0; self.width.len],
            coef_c: vec![0.0; self.nb],
            alpha: [vec![0.0; self.nb], vec![0.0; self.nb], vec![0.0; self.nb]],
            pairs: vec![0.0; self.nb * self.nb],
        };
        (PatchValues::zeros(self.layout), scratch)
    }

    fn pair_off(&self) -> usize {
        4 * self.nb
    }
    fn spec_off(&self) -> usize {
        4 * self.nb + self.nb * (self.nb + 1) / 2
    }

    /// Evaluates the chosen entries at (d, c), 0 <= d < c <= c_hi, into `out`.
    pub fn eval_into(
        &self,
        d: f64,
        c: f64,
        part: Part,
        out: &mut PatchValues,
        ws: &mut TableScratch,
    ) {
        let l = c - d;
        (out.d, out.c) = (d, c);
        self.width.basis(l, &mut ws.t_l);
        let (from, to) = match part {
            Part::Core => (0, self.spec_off()),
            Part::Spectral => (self.spec_off(), self.width.len),
            Part::All => (0, self.width.len),
        };
        self.width.eval(&ws.t_l, from, to, &mut ws.width[from..to]);
        self.coefficients(d, c, ws);
        if part != Part::Spectral {
            self.vectors(l, out, ws);
            self.matrices(l, out, ws);
        }
        if part != Part::Core {
            self.spectral(out, ws);
        }
    }

    /// alpha, D alpha, D^2 alpha of every mode at (d, c).
    fn coefficients(&self, d: f64, c: f64, ws: &mut TableScratch) {
        self.anchor.basis(d, &mut ws.t_d);
        self.anchor.basis(c, &mut ws.t_c);
        self.anchor.eval(&ws.t_d, 0, self.nb, &mut ws.alpha[0]);
        self.anchor.eval(&ws.t_c, 0, self.nb, &mut ws.coef_c);
        let [a0, a1, a2] = &mut ws.alpha;
        for (sh, f) in self.shifts.iter().zip(&self.first) {
            let r = *f..*f + sh.len();
            for b in 0..sh.len() {
                if sh.anchors[b] == Anchor::Root {
                    a0[f + b] = ws.coef_c[f + b];
                }
            }
            sh.derive(&a0[r.clone()], &mut a1[r.clone()]);
            sh.derive(&a1[r.clone()], &mut a2[r]);
        }
    }

    fn vectors(&self, l: f64, out: &mut PatchValues, ws: &TableScratch) {
        let lay = self.layout;
        let fun = |b: usize, i: usize| ws.width[4 * b + i];
        for (k, (sh, f)) in self.shifts.iter().zip(&self.first).enumerate() {
            let mut acc = [0.0; 7];
            for b in *f..*f + sh.len() {
                let (a0, a1, a2) = (ws.alpha[0][b], ws.alpha[1][b], ws.alpha[2][b]);
                acc[0] += a0 * fun(b, 0);
                acc[1] += a1 * fun(b, 0);
                acc[2] += a2 * fun(b, 0);
                acc[3] += a0 * fun(b, 1);
                acc[4] += a1 * fun(b, 1);
                acc[5] += a0 * fun(b, 2);
                acc[6] += a1 * fun(b, 3);
            }
            let (i, j) = (l * acc[3], l * acc[4]);
            let di_dc = i / l + l * acc[6];
            let vals = [
                (Vector::P, l * acc[0]),
                (Vector::PPrime, l * acc[1]),
                (Vector::PSecond, l * acc[2]),
                (Vector::I, i),
                (Vector::J, j),
                (Vector::DiDc, di_dc),
                (Vector::DiDd, j - di_dc),
                (Vector::Z, acc[5]),
            ];
            for (v, x) in vals {
                out.flat[lay.vec_off(v) + k] = x;
            }
        }
    }

    /// m, n, r, q, w = l^2 sum over the bases of modes j, k of (coefficients of psi_j^(p)) B(E, E')
    /// (coefficients of psi_k^(q)); the pair forms expanded into the full symmetric nb x nb
    /// matrix first, then per pair of modes three block products and five dots.
    fn matrices(&self, l: f64, out: &mut PatchValues, ws: &mut TableScratch) {
        let (n, nb, lay) = (self.layout.n, self.nb, self.layout);
        let mut idx = self.pair_off();
        for b in 0..nb {
            for bb in b..nb {
                let v = l * l * ws.width[idx];
                ws.pairs[b * nb + bb] = v;
                ws.pairs[bb * nb + b] = v;
                idx += 1;
            }
        }
        let [a0, a1, a2] = &ws.alpha;
        for k in 0..n {
            let (fk, nk) = (self.first[k], self.shifts[k].len());
            for j in 0..n {
                let (fj, nj) = (self.first[j], self.shifts[j].len());
                let mut vals = [0.0; 5];
                for b in fj..fj + nj {
                    let row = &ws.pairs[b * nb + fk..b * nb + fk + nk];
                    let mut u = [0.0; 3];
                    for (x, bb) in row.iter().zip(fk..fk + nk) {
                        u[0] += x * a0[bb];
                        u[1] += x * a1[bb];
                        u[2] += x * a2[bb];
                    }
                    vals[0] += a0[b] * u[0];
                    vals[1] += a0[b] * u[1];
                    vals[2] += a0[b] * u[2];
                    vals[3] += a1[b] * u[1];
                    vals[4] += a1[b] * u[2];
                }
                for (mi, v) in vals.iter().enumerate() {
                    out.flat[lay.mat_off(mi) + j + n * k] = *v;
                }
            }
        }
    }

    fn spectral(&self, out: &mut PatchValues, ws: &TableScratch) {
        let (nc, lay) = (self.layout.nc, self.layout);
        for (deriv, alpha) in ws.alpha.iter().enumerate() {
            for (k, (sh, f)) in self.shifts.iter().zip(&self.first).enumerate() {
                let o = lay.spec_off(deriv) + nc * k;
                let dst = &mut out.flat[o..o + nc];
                dst.fill(0.0);
                for (b, al) in alpha.iter().enumerate().skip(*f).take(sh.len()) {
                    let src = &ws.width[self.spec_off() + nc * b..self.spec_off() + nc * (b + 1)];
                    for (x, s) in dst.iter_mut().zip(src) {
                        *x += al * s;
                    }
                }
            }
        }
    }
}

/// The l-table entries at one width l: functionals, pair forms and sine coefficients of every
/// basis function, by the theta rule.
fn width_entries(bases: &[Basis], rule: &ThetaRule, nc: usize, l: f64, out: &mut [f64]) {
    let nb = bases.len();
    let mut spec = vec![0.0; nb * nc];
    let mut sin_n = vec![0.0; nc + 1];
    out.fill(0.0);
    for q in 0..rule.len() {
        let (wq, cq, sq) = (rule.weight[q], rule.cos[q], rule.sin[q]);
        let x = 0.5 * l * (1.0 - cq);
        sin_n[1] = rule.theta[q].sin();
        for m in 2..=nc {
            sin_n[m] = 2.0 * cq * sin_n[m - 1] - sin_n[m - 2];
        }
        for (b, e) in bases.iter().enumerate() {
            let f = e.at(x, l);
            out[4 * b] += 0.5 * (1.0 + cq) * wq * f;
            out[4 * b + 1] += 0.5 * (1.0 - cq) * wq * f;
            out[4 * b + 2] += wq * f;
            out[4 * b + 3] += 0.25 * (1.0 - cq) * (1.0 - cq) * wq * f;
            let v = (2.0 / PI) * wq * sq * f;
            for m in 1..=nc {
                spec[b * nc + m - 1] += v * sin_n[m];
            }
        }
    }
    let mut idx = 4 * nb;
    for b in 0..nb {
        for bb in b..nb {
            let s: f64 = (0..nc)
                .map(|m| spec[b * nc + m] * spec[bb * nc + m] / (m + 1) as f64)
                .sum();
            out[idx] = PI / 8.0 * s;
            idx += 1;
        }
    }
    out[idx..].copy_from_slice(&spec);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The table matches direct quadrature at scattered (d, c) for a rigid and a 7-mode plate:
    /// every entry within 1e-11 of the largest of its kind (measured ~1e-13,
    /// examples/patch_table_accuracy.rs).
    #[test]
    fn table_matches_direct_quadrature() {
        for n in [2usize, 7] {
            let modes = Modes::new(n);
            let rule = ThetaRule::new(128);
            let lmax = modes.lambda(n - 1);
            let deg = 30 + (1.05 * lmax).ceil() as usize;
            let nc = 34;
            let table = PatchTable::build(&modes, &rule, nc, 1.1, deg);
            let (mut v, mut ws) = table.values();
            for i in 0..12 {
                let c = 0.05 + 1.05 * (0.618 * i as f64).fract();
                let d = c * (0.377 * i as f64).fract();
                table.eval_into(d, c, Part::All, &mut v, &mut ws);
                let r = PatchValues::direct(&modes, &rule, nc, d, c);
                let (lay, x, y) = (table.layout, v.flat(), r.flat());
                let blocks = [
                    (0, lay.mat_off(0)),
                    (lay.mat_off(0), lay.core_len()),
                    (lay.core_len(), lay.len()),
                ];
                for (from, to) in blocks {
                    let scale = y[from..to].iter().fold(1e-300f64, |m, v| m.max(v.abs()));
                    for e in from..to {
                        let err = (x[e] - y[e]).abs() / scale;
                        assert!(err < 1e-11, "n={n} d={d} c={c} [{e}]: {} {}", x[e], y[e]);
                    }
                }
            }
        }
    }
}
