use super::*;

fn pencil(n: usize) -> (Vec<f64>, Vec<f64>) {
    // A symmetric positive definite mass with coupling, and a spread of stiffnesses.
    let mut m = vec![0.0; n * n];
    for j in 0..n {
        for i in 0..n {
            m[i + n * j] = 0.1 / (1.0 + (i as f64 - j as f64).abs());
        }
        m[j + n * j] += 0.2 + 0.01 * j as f64;
    }
    let k = (0..n).map(|i| (i * i * i) as f64 * 10.0).collect();
    (m, k)
}

#[test]
fn modes_diagonalise_the_pencil() {
    // At the paper's 7 modes and at both ends of the range of mode counts.
    check_pencil::<2>();
    check_pencil::<7>();
    check_pencil::<12>();
}

/// K phi = omega^2 M phi for phi = L^-T u_j: checked to round-off (1e-10 relative to the
/// largest stiffness), cold and warm started; to_modal inverts to_physical.
fn check_pencil<const N: usize>() {
    let n = N;
    let (m, k) = pencil(n);
    let k_max = k.iter().fold(0.0f64, |a, &b| a.max(b));
    let mut o = Oscillator::identity(n);
    assert!(o.build(&m, &k, None));
    let cold = o.clone();
    assert!(o.build(&m, &k, Some(&cold)));
    for osc in [&cold, &o] {
        for j in 0..n {
            let mut q = [0.0; MODES_MAX];
            q[j] = 1.0;
            let mut phi = vec![0.0; n];
            osc.to_physical::<N>(&q, &mut phi);
            let w2 = osc.omega[j] * osc.omega[j];
            for i in 0..n {
                let mphi: f64 = (0..n).map(|l| m[i + n * l] * phi[l]).sum();
                let r = k[i] * phi[i] - w2 * mphi;
                assert!(r.abs() < 1e-10 * k_max, "n {n} mode {j} row {i}: {r}");
            }
        }
    }
    let x: Vec<f64> = (0..n).map(|i| (i as f64).sin() + 0.3).collect();
    let mut q = [0.0; MODES_MAX];
    o.to_modal::<N>(&x, &mut q);
    let mut back = vec![0.0; n];
    o.to_physical::<N>(&q, &mut back);
    for i in 0..n {
        assert!((back[i] - x[i]).abs() < 1e-13, "n {n} {i}");
    }
}

#[test]
fn phi_functions_are_continuous_at_the_series_switch() {
    for th in [0.0099999, 0.0100001] {
        let a = phi_functions(th);
        let (s, c) = th.sin_cos();
        let exact = [c, s / th, (1.0 - c) / (th * th), (th - s) / (th * th * th)];
        for i in 0..4 {
            // The direct forms lose ~1e-12 to cancellation at theta = 1e-2.
            assert!(
                (a[i] - exact[i]).abs() < 1e-9,
                "{i}: {} vs {}",
                a[i],
                exact[i]
            );
        }
    }
    // phi_4 at its own switch, 0.5: the series just below against the closed form there,
    // which cancels 1 against cos theta to ~eps / (theta^4 / 24) = 4e-14 relative.
    let th: f64 = 0.4999999;
    let closed = (0.5 * th * th - 1.0 + th.cos()) / th.powi(4);
    let series = phi_functions(th)[4];
    assert!((series - closed).abs() < 1e-14, "{series} vs {closed}");
    // phi_4 = (1/2 - phi_2) / theta^2 (both sums of their series), at theta = 3 where
    // nothing cancels, and 1/24 at 0.
    let f = phi_functions(3.0);
    assert!((f[4] - (0.5 - f[2]) / 9.0).abs() < 1e-15);
    assert!((phi_functions(0.0)[4] - 1.0 / 24.0).abs() < 1e-17);
}
