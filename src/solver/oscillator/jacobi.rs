//! Cyclic Jacobi for the small symmetric eigenproblems of the oscillator (`super`), at fixed
//! size N (the mode count), with the product that composes its rotations with a warm start.

#![allow(clippy::needless_range_loop)] // small dense kernels indexed in lockstep

/// Sweeps allowed (a cold start of a 12 x 12 takes ~8).
const JACOBI_SWEEPS: usize = 50;

/// c = a b for N x N column-major matrices.
#[inline(always)]
pub(super) fn mat_mul<const N: usize>(a: &[f64], b: &[f64], c: &mut [f64]) {
    let (a, b, c) = (&a[..N * N], &b[..N * N], &mut c[..N * N]);
    for j in 0..N {
        let cj = &mut c[N * j..N * j + N];
        cj.fill(0.0);
        for l in 0..N {
            let blj = b[l + N * j];
            for (ci, ai) in cj.iter_mut().zip(&a[N * l..N * l + N]) {
                *ci += ai * blj;
            }
        }
    }
}

/// Eigen-decomposition of the symmetric N x N matrix `a` (column-major; its upper triangle is
/// read, the lower one is left stale) by cyclic Jacobi: eigenvalues left on the diagonal of `a`,
/// eigenvectors in the columns of `v`; it stops when the squared off-diagonal mass is at most
/// `off_bound` times the squared diagonal (the [`super::Oscillator`]'s bound).
#[inline(always)]
pub(super) fn jacobi_eigen<const N: usize>(a: &mut [f64], v: &mut [f64], off_bound: f64) {
    let (a, v) = (&mut a[..N * N], &mut v[..N * N]);
    v.fill(0.0);
    for i in 0..N {
        v[i + N * i] = 1.0;
    }
    let pairs = (N * N.saturating_sub(1) / 2).max(1) as f64;
    for _ in 0..JACOBI_SWEEPS {
        let (mut off, mut diag) = (0.0, 0.0);
        for j in 0..N {
            diag += a[j + N * j] * a[j + N * j];
            for i in 0..j {
                off += a[i + N * j] * a[i + N * j];
            }
        }
        if off <= off_bound * diag {
            break;
        }
        // Entries whose square is below the stopping bound shared over all n (n - 1)/2 of them
        // are left (they cannot keep the sum above the bound): in a warm start most couplings
        // of the low modes are that small after one sweep.
        let skip = off_bound * diag / pairs;
        for p in 0..N {
            for q in p + 1..N {
                let apq = a[p + N * q];
                if apq * apq > skip {
                    rotate::<N>(a, v, p, q);
                }
            }
        }
    }
}

/// One Jacobi rotation annihilating a[p, q] (p < q) of the upper triangle of `a`, applied to
/// the columns of `v`.
#[inline(always)]
fn rotate<const N: usize>(a: &mut [f64], v: &mut [f64], p: usize, q: usize) {
    let apq = a[p + N * q];
    if apq.abs() <= 1e-300 {
        return;
    }
    let (app, aqq) = (a[p + N * p], a[q + N * q]);
    // t = tan of the angle, the smaller root of t^2 + 2 theta t = 1 with theta = d / (2 a_pq):
    // t = 2 a_pq / (d + sign(d) sqrt(d^2 + 4 a_pq^2)), one division instead of two (the
    // rotations are a chain of square roots and divisions: ~half of the oscillator's build).
    let d = aqq - app;
    let r = (d * d + 4.0 * apq * apq).sqrt();
    let t = 2.0 * apq / (d + r.copysign(d));
    // cos = 1 / sqrt(1 + t^2); in a warm start t is tiny, where the series is exact to
    // 5 t^6 / 16 < 1e-25 (no square root or division).
    let t2 = t * t;
    let c = if t2 < 1e-8 {
        1.0 - t2 * (0.5 - 0.375 * t2)
    } else {
        1.0 / (t2 + 1.0).sqrt()
    };
    let s = t * c;
    // a stays symmetric: columns p and q rotated whole (contiguous, so the loop vectorises),
    // rows p and q copied from them, then the 2 x 2 block in closed form (t is the root of
    // t^2 + 2 theta t = 1, so a[p, q] becomes 0).
    rotate_columns::<N>(a, p, q, c, s);
    for k in 0..N {
        a[p + N * k] = a[k + N * p];
        a[q + N * k] = a[k + N * q];
    }
    a[p + N * p] = app - t * apq;
    a[q + N * q] = aqq + t * apq;
    a[p + N * q] = 0.0;
    a[q + N * p] = 0.0;
    rotate_columns::<N>(v, p, q, c, s);
}

/// Columns (p, q) of the N x N `x` (p < q) become (c x_p - s x_q, s x_p + c x_q).
#[inline(always)]
fn rotate_columns<const N: usize>(x: &mut [f64], p: usize, q: usize, c: f64, s: f64) {
    let (lo, hi) = x[..N * N].split_at_mut(N * q);
    let (xp, xq) = (&mut lo[N * p..N * p + N], &mut hi[..N]);
    for (xp, xq) in xp.iter_mut().zip(xq.iter_mut()) {
        let (kp, kq) = (*xp, *xq);
        *xp = c * kp - s * kq;
        *xq = s * kp + c * kq;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A = V diag(a_jj) V^T with V orthogonal, to round-off of the largest eigenvalue.
    fn check<const N: usize>(a0: &[f64]) {
        let (mut a, mut v) = (a0.to_vec(), vec![0.0; N * N]);
        jacobi_eigen::<N>(&mut a, &mut v, 1e-30);
        let scale = (0..N).map(|j| a[j + N * j].abs()).fold(0.0, f64::max);
        for i in 0..N {
            for j in 0..N {
                let vtv: f64 = (0..N).map(|k| v[k + N * i] * v[k + N * j]).sum();
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((vtv - want).abs() < 1e-14, "V^T V [{i}, {j}] = {vtv}");
                let r: f64 = (0..N)
                    .map(|k| v[i + N * k] * a[k + N * k] * v[j + N * k])
                    .sum();
                assert!((r - a0[i + N * j]).abs() < 1e-14 * scale, "A [{i}, {j}]");
            }
        }
    }

    #[test]
    fn rotations_diagonalise_equal_diagonals_and_tiny_couplings() {
        // Equal diagonal entries (d = 0, a 45-degree rotation) with couplings of both signs, and
        // a nearly diagonal matrix whose rotations take the cosine's series (t^2 < 1e-8), as in
        // a warm start.
        check::<3>(&[2.0, 0.5, -0.3, 0.5, 2.0, 0.7, -0.3, 0.7, 2.0]);
        check::<3>(&[1.0, 3e-6, -2e-6, 3e-6, 4.0, 1e-7, -2e-6, 1e-7, 9.0]);
        check::<2>(&[5.0, -1e-9, -1e-9, 5.0]);
    }
}
