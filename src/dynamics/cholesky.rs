//! Allocation-free Cholesky factorisation and solve of the small mass matrices of (13).

/// Cholesky factorisation in place of the symmetric positive definite n x n matrix `a`
/// (column-major; the lower triangle is read and overwritten by L, the upper one is left).
/// False if a pivot is not positive. For the small mass matrices of (13) (n <= 12) this is a
/// few hundred flops and allocates nothing.
pub fn cholesky_in_place(n: usize, a: &mut [f64]) -> bool {
    debug_assert!(a.len() >= n * n);
    for j in 0..n {
        let mut d = a[j + n * j];
        for k in 0..j {
            d -= a[j + n * k] * a[j + n * k];
        }
        // Not positive, or NaN.
        if d.is_nan() || d <= 0.0 {
            return false;
        }
        let d = d.sqrt();
        a[j + n * j] = d;
        for i in j + 1..n {
            let mut s = a[i + n * j];
            for k in 0..j {
                s -= a[i + n * k] * a[j + n * k];
            }
            a[i + n * j] = s / d;
        }
    }
    true
}

/// Solves L L^T x = b in place, L from [`cholesky_in_place`].
pub fn cholesky_solve(n: usize, l: &[f64], b: &mut [f64]) {
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i + n * k] * b[k];
        }
        b[i] = s / l[i + n * i];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in i + 1..n {
            s -= l[k + n * i] * b[k];
        }
        b[i] = s / l[i + n * i];
    }
}
