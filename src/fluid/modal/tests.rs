use super::*;

#[test]
fn sampler_matches_direct_quadrature() {
    // The midpoint-rule sampler against the 128-point Gauss-Legendre reference, every entry,
    // relative to the largest (round-off: both ~1e-15).
    for n in [2usize, 5, 7, 9, 12] {
        let modes = Modes::new(n);
        let rule = ThetaRule::new(128);
        let lmax = modes.lambda(n - 1);
        let nc = (lmax.ceil() as usize + 16).max(16);
        let mut s = Sampler::new(&modes, nc, 1.1);
        let mut flat = vec![0.0; Layout { n, nc }.len()];
        for c in [1e-4, 0.03, 0.4, 0.77, 1.0, 1.1] {
            s.sample(&modes, c, &mut flat);
            let d = ModalValues::direct(&modes, &rule, nc, c);
            let scale = d.flat().iter().fold(0.0f64, |m, x| m.max(x.abs()));
            for (a, b) in flat.iter().zip(d.flat()) {
                assert!((a - b).abs() <= 1e-13 * scale, "n {n} c {c}: {a} vs {b}");
            }
        }
    }
}

#[test]
fn rigid_closed_forms() {
    // model.md 5: m_00 = pi c^2/8, P_0 = I_0 = pi c/2; psi_1 = sqrt3(2u-1).
    let modes = Modes::new(2);
    let rule = ThetaRule::new(64);
    let c = 0.6;
    let v = ModalValues::direct(&modes, &rule, 24, c);
    let r3 = 3f64.sqrt();
    assert!((v.added_mass()[(0, 0)] - PI * c * c / 8.0).abs() < 1e-14);
    assert!((v.p()[0] - PI * c / 2.0).abs() < 1e-14);
    assert!((v.i()[0] - PI * c / 2.0).abs() < 1e-14);
    // P_1 = sqrt3 (2 pi c^2/8 - pi c/2), I_1 = sqrt3 (2*3 pi c^2/8 - pi c/2)
    assert!((v.p()[1] - r3 * (PI * c * c / 4.0 - PI * c / 2.0)).abs() < 1e-14);
    assert!((v.i()[1] - r3 * (3.0 * PI * c * c / 4.0 - PI * c / 2.0)).abs() < 1e-14);
    assert!((v.j()[1] - 2.0 * r3 * PI * c / 2.0).abs() < 1e-14);
}
