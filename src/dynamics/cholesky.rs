//! Allocation-free Cholesky factorisation and solve of the small mass matrices of (13), at
//! fixed sizes.
//!
//! The mode count is 2..=16 ([`crate::params::MODES_MAX`]); [`with_modes!`](crate::with_modes)
//! turns it into a compile-time constant once per call, so that the loops over modes of the
//! kernels here and in `solver::oscillator` unroll, lose their bounds checks and vectorise.

/// Calls `f::<N>(args)` with the run-time mode count `n` as the constant `N` (0..=16, that is
/// up to [`crate::params::MODES_MAX`]; larger counts are rejected at input and panic here).
#[doc(hidden)]
#[macro_export]
macro_rules! with_modes {
    ($n:expr, $($f:ident)::+ ( $($arg:expr),* $(,)? )) => {
        match $n {
            0 => $($f)::+::<0>($($arg),*),
            1 => $($f)::+::<1>($($arg),*),
            2 => $($f)::+::<2>($($arg),*),
            3 => $($f)::+::<3>($($arg),*),
            4 => $($f)::+::<4>($($arg),*),
            5 => $($f)::+::<5>($($arg),*),
            6 => $($f)::+::<6>($($arg),*),
            7 => $($f)::+::<7>($($arg),*),
            8 => $($f)::+::<8>($($arg),*),
            9 => $($f)::+::<9>($($arg),*),
            10 => $($f)::+::<10>($($arg),*),
            11 => $($f)::+::<11>($($arg),*),
            12 => $($f)::+::<12>($($arg),*),
            13 => $($f)::+::<13>($($arg),*),
            14 => $($f)::+::<14>($($arg),*),
            15 => $($f)::+::<15>($($arg),*),
            16 => $($f)::+::<16>($($arg),*),
            n => panic!("{n} modes: at most 16"),
        }
    };
}

// `with_modes!` lists the sizes up to MODES_MAX.
const _: () = assert!(crate::params::MODES_MAX == 16);

/// Cholesky factorisation in place of the symmetric positive definite n x n matrix `a`
/// (column-major; the lower triangle is read and overwritten by L, the upper one is left).
/// False if a pivot is not positive. For the small mass matrices of (13) (n <= 16) this is a
/// few hundred flops and allocates nothing.
pub fn cholesky_in_place(n: usize, a: &mut [f64]) -> bool {
    crate::with_modes!(n, cholesky_fixed(a))
}

/// [`cholesky_in_place`] for N x N, by columns: column j from row j down loses
/// a[j, k] a[i, k] for each k < j in turn (an axpy on contiguous columns, which vectorises), the
/// same operations in the same order as the textbook dot products, so the same rounding.
fn cholesky_fixed<const N: usize>(a: &mut [f64]) -> bool {
    let a = &mut a[..N * N];
    for j in 0..N {
        let (done, rest) = a.split_at_mut(N * j);
        let cj = &mut rest[j..N];
        for k in 0..j {
            let ljk = done[j + N * k];
            for (x, y) in cj.iter_mut().zip(&done[N * k + j..N * k + N]) {
                *x -= ljk * y;
            }
        }
        let d = cj[0];
        // Not positive, or NaN.
        if d.is_nan() || d <= 0.0 {
            return false;
        }
        let d = d.sqrt();
        cj[0] = d;
        // One division and N - j - 1 products instead of N - j - 1 divisions.
        let r = 1.0 / d;
        for x in &mut cj[1..] {
            *x *= r;
        }
    }
    true
}

/// Solves L L^T x = b in place, L from [`cholesky_in_place`].
pub fn cholesky_solve(n: usize, l: &[f64], b: &mut [f64]) {
    crate::with_modes!(n, solve_fixed(l, b))
}

/// The reciprocals 1 / L_ii of the pivots: N independent divisions, so that the two
/// substitutions, chains of dependent steps, multiply instead of dividing (a division's
/// latency is ~3 products').
#[inline(always)]
pub fn reciprocal_pivots<const N: usize>(l: &[f64], inv: &mut [f64]) {
    for i in 0..N {
        inv[i] = 1.0 / l[i + N * i];
    }
}

/// [`cholesky_solve`] for N x N: L y = b by columns (each b_i, once final, taken from the
/// rows below it in turn), then L^T x = y by rows, both times the reciprocal pivots.
fn solve_fixed<const N: usize>(l: &[f64], b: &mut [f64]) {
    let (l, b) = (&l[..N * N], &mut b[..N]);
    let mut inv = [0.0; crate::params::MODES_MAX];
    reciprocal_pivots::<N>(l, &mut inv);
    forward_fixed::<N>(l, &inv, b);
    for i in (0..N).rev() {
        let mut s = b[i];
        for k in i + 1..N {
            s -= l[k + N * i] * b[k];
        }
        b[i] = s * inv[i];
    }
}

/// L y = b in place for the N x N lower triangle L (column-major), by columns; `inv` the
/// reciprocal pivots.
fn forward_fixed<const N: usize>(l: &[f64], inv: &[f64], b: &mut [f64]) {
    let (l, b) = (&l[..N * N], &mut b[..N]);
    for i in 0..N {
        let (head, tail) = b.split_at_mut(i + 1);
        let bi = head[i] * inv[i];
        head[i] = bi;
        for (x, y) in tail.iter_mut().zip(&l[N * i + i + 1..N * i + N]) {
            *x -= y * bi;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The textbook forms at run-time size (dot products by rows; each division by a pivot
    /// a product with its reciprocal, as the kernels do), the reference of the
    /// fixed-size column forms.
    fn textbook(n: usize, a: &mut [f64], b: &mut [f64]) -> bool {
        for j in 0..n {
            let mut d = a[j + n * j];
            for k in 0..j {
                d -= a[j + n * k] * a[j + n * k];
            }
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
                a[i + n * j] = s * (1.0 / d);
            }
        }
        for i in 0..n {
            let mut s = b[i];
            for k in 0..i {
                s -= a[i + n * k] * b[k];
            }
            b[i] = s * (1.0 / a[i + n * i]);
        }
        for i in (0..n).rev() {
            let mut s = b[i];
            for k in i + 1..n {
                s -= a[k + n * i] * b[k];
            }
            b[i] = s * (1.0 / a[i + n * i]);
        }
        true
    }

    /// A coupled symmetric positive definite n x n matrix (diagonally dominant) and a
    /// right-hand side.
    fn system(n: usize) -> (Vec<f64>, Vec<f64>) {
        let mut m = vec![0.0; n * n];
        for j in 0..n {
            for i in 0..n {
                m[i + n * j] = 0.3 / (1.0 + (i as f64 - j as f64).abs()) + 0.01 * (i + j) as f64;
            }
            m[j + n * j] += 1.0 + 0.1 * j as f64;
        }
        let b = (0..n).map(|i| (1.7 * i as f64).sin() - 0.2).collect();
        (m, b)
    }

    #[test]
    fn fixed_sizes_round_as_the_textbook_forms() {
        // Bit for bit (the same operations in the same order), at every size the mode count
        // can take, so that a run does not depend on which kernel factored its mass matrix.
        for n in 1..=crate::params::MODES_MAX {
            let (m, b) = system(n);
            let (mut l, mut x) = (m.clone(), b.clone());
            let (mut lr, mut xr) = (m.clone(), b.clone());
            assert!(cholesky_in_place(n, &mut l) && textbook(n, &mut lr, &mut xr));
            cholesky_solve(n, &l, &mut x);
            for j in 0..n {
                for i in j..n {
                    assert_eq!(l[i + n * j].to_bits(), lr[i + n * j].to_bits(), "n {n} L");
                }
            }
            assert!(
                x.iter().zip(&xr).all(|(a, b)| a.to_bits() == b.to_bits()),
                "n {n}"
            );
            // And it solves M x = b: residual to round-off (1e-14 of |b| ~ 1, M well
            // conditioned by its dominant diagonal).
            for i in 0..n {
                let r: f64 = (0..n).map(|k| m[i + n * k] * x[k]).sum::<f64>() - b[i];
                assert!(r.abs() < 1e-14, "n {n} row {i}: {r}");
            }
        }
    }

    #[test]
    fn a_nan_or_indefinite_pivot_is_refused() {
        for n in 2..=crate::params::MODES_MAX {
            let (mut m, _) = system(n);
            m[(n - 1) + n * (n - 1)] = -5.0;
            assert!(!cholesky_in_place(n, &mut m), "indefinite, n {n}");
            let (mut m, _) = system(n);
            m[1] = f64::NAN;
            assert!(!cholesky_in_place(n, &mut m), "NaN, n {n}");
        }
    }
}
