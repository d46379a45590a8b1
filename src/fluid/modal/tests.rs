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

#[test]
fn rigid_table_evaluates_the_polynomial_degrees_only() {
    // A rigid plate's entries are polynomials of degree <= 4 in c (psi_0 = 1, psi_1 linear;
    // model.md 5) and C_n[psi_k] vanishes for n > 2: past the first piece (which keeps every
    // core term, see terms::ABS_FLOOR) at most 5 terms per entry and 2 sine terms are evaluated,
    // and the values still agree with direct quadrature to round-off (1e-14 of the largest
    // entry at that c; 1.9e-15 measured, examples/table_accuracy.rs).
    let (pieces, degree) = crate::model::table_pieces(0.0);
    let modes = Modes::new(2);
    let rule = ThetaRule::new(128);
    let t = ModalTable::build_piecewise(&modes, 16, 1.1, pieces, degree).with_spectral_terms(10);
    let first = degree as f64 / pieces as f64;
    assert!(
        t.mean_terms(Part::Dynamics) <= first + 5.0,
        "{}",
        t.mean_terms(Part::Dynamics)
    );
    assert!(
        t.mean_terms(Part::Spectral) <= first + 2.0,
        "{}",
        t.mean_terms(Part::Spectral)
    );
    let mut v = t.values();
    for i in 0..40 {
        let c = 1.1 / pieces as f64 + 0.95 * (i as f64 * 0.618_034).fract();
        t.eval_into(c, Part::All, &mut v);
        assert!(
            v.sine_extent() <= 2,
            "c {c}: {} sine terms",
            v.sine_extent()
        );
        let d = ModalValues::direct(&modes, &rule, 16, c);
        let scale = d.flat().iter().fold(0.0f64, |m, x| m.max(x.abs()));
        for (a, b) in v.flat().iter().zip(d.flat()) {
            assert!((a - b).abs() <= 1e-14 * scale, "c {c}: {a} vs {b}");
        }
    }
}

/// The entry groups whose scale bounds the dropped tails: 5 vectors, 5 matrices, 3 blocks.
fn groups(l: &Layout) -> Vec<std::ops::Range<usize>> {
    let (n, nc) = (l.n, l.nc);
    let mut g: Vec<_> = (0..5).map(|v| l.vec_off(v)..l.vec_off(v) + n).collect();
    g.extend((0..5).map(|m| l.mat_off(m)..l.mat_off(m) + n * n));
    g.extend((0..3).map(|d| l.spec_off(d)..l.spec_off(d) + nc * n));
    g
}

#[test]
fn dropped_terms_move_no_entry_beyond_the_tail_bound() {
    // Against the table with every term: the change of each entry is at most TAIL_TOL times
    // its group's largest |value| on the piece (here over 9 points of the piece, so x 2 for
    // the samples' maximum in between), plus the round-off of two sums of <= 14 terms
    // (1e-15 of the same scale).
    for n in [2usize, 7] {
        let model = crate::model::Model::new(n, &crate::numerics::Numerics::default()).unwrap();
        let full = model.table.clone().with_tail_tolerance(0.0);
        let (pieces, _) = crate::model::table_pieces(model.modes.lambda(n - 1));
        let w = crate::model::C_HI / pieces as f64;
        let (mut v, mut f) = (model.table.values(), full.values());
        for p in 0..pieces {
            let mut scale = vec![0.0f64; v.flat().len()];
            for j in 0..9 {
                full.eval_into(w * (p as f64 + j as f64 / 8.0), Part::All, &mut f);
                for g in groups(&f.layout) {
                    let s = f.flat()[g.clone()]
                        .iter()
                        .fold(0.0f64, |m, x| m.max(x.abs()));
                    for e in g {
                        scale[e] = scale[e].max(s);
                    }
                }
            }
            let c = w * (p as f64 + 0.37);
            model.table.eval_into(c, Part::All, &mut v);
            full.eval_into(c, Part::All, &mut f);
            for (e, (a, b)) in v.flat().iter().zip(f.flat()).enumerate() {
                let bound = (2.0 * TAIL_TOL + 1e-15) * scale[e];
                assert!((a - b).abs() <= bound, "n {n} c {c} entry {e}: {a} vs {b}");
            }
        }
    }
}

#[test]
fn pressure_skips_only_sine_terms_at_round_off() {
    // The profile sums A_n sin(n theta) up to the table's sine extent on the piece; with all
    // N_c terms it must agree to round-off (1e-14 of the largest |p|), and for an elastic
    // plate at small c the extent is well below N_c (C_n[psi_k] falls like (z/2)^n / n! past
    // n ~ lambda_k c / 2).
    use crate::fluid::pressure::PressureGrid;
    for n in [2usize, 7] {
        let model = crate::model::Model::new(n, &crate::numerics::Numerics::default()).unwrap();
        let nc = model.sine_terms;
        let grid = PressureGrid::midpoints(64, nc);
        let a: Vec<f64> = (0..n).map(|k| 0.3 / (1.0 + k as f64)).collect();
        let (ad, add): (Vec<f64>, Vec<f64>) = (a.iter().map(|x| -2.0 * x).collect(), a.clone());
        let (mut an, mut p, mut q) = (vec![0.0; nc], vec![0.0; 64], vec![0.0; 64]);
        let mut v = model.table.values();
        for c in [0.03, 0.2, 0.5, 0.9, 1.05] {
            model.table.eval_into(c, Part::All, &mut v);
            grid.profile(&v, &a, &ad, &add, 0.4, &mut an, &mut p);
            let mut all = v.clone();
            all.sine_extent = nc;
            grid.profile(&all, &a, &ad, &add, 0.4, &mut an, &mut q);
            let scale = q.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            for (x, y) in p.iter().zip(&q) {
                assert!((x - y).abs() <= 1e-14 * scale, "n {n} c {c}: {x} vs {y}");
            }
            if n == 7 && c < 0.1 {
                assert!(v.sine_extent() < nc / 2, "{} of {nc}", v.sine_extent());
            }
        }
    }
}
