//! Properties of the building blocks: modes, modal integrals, added mass, kernels, steady
//! planing (model.md 1.4, 2.8, 5); and, with proptest, identities that must hold for any
//! admissible input (wake antiderivatives, sweep axes, shards).

use nalgebra::DVector;
use plate_impact::dynamics::{Rates, System, Workspace};
use plate_impact::fluid::modal::{ModalTable, ModalValues, Part};
use plate_impact::fluid::pressure::PressureGrid;
use plate_impact::fluid::quadrature::{gauss_legendre, ThetaRule};
use plate_impact::fluid::wake::{kernels, Wake};
use plate_impact::params::Groups;
use plate_impact::plate::Modes;
use plate_impact::sweep::shard::Shard;
use plate_impact::sweep::spec::Axis;
use plate_impact::{Model, Numerics};
use proptest::prelude::*;
use std::f64::consts::PI;

#[test]
fn modes_are_orthonormal() {
    // 200-point Gauss-Legendre integrates psi_j psi_k (lambda <= 33) to round-off; model.md
    // quotes 3e-8 for its own check, we hold 1e-12.
    let modes = Modes::new(12);
    let (x, w) = gauss_legendre(200);
    for j in 0..12 {
        for k in 0..12 {
            let s: f64 = x
                .iter()
                .zip(&w)
                .map(|(x, w)| {
                    0.5 * w * modes.eval(j, 0.5 * (x + 1.0))[0] * modes.eval(k, 0.5 * (x + 1.0))[0]
                })
                .sum();
            let e = if j == k { 1.0 } else { 0.0 };
            assert!((s - e).abs() < 1e-12, "<psi_{j}, psi_{k}> = {s}");
        }
    }
}

#[test]
fn modes_satisfy_free_free_ends() {
    // psi'' = psi''' = 0 at s = 0, 1 ([P] eq. (7)); values scale like lambda^2, lambda^3, so the
    // round-off bound is ~1e-13 lambda^3.
    let modes = Modes::new(12);
    for k in 0..12 {
        let l = modes.lambda(k).max(1.0);
        for s in [0.0, 1.0] {
            let d = modes.eval(k, s);
            assert!(d[2].abs() < 1e-12 * l.powi(3), "psi_{k}''({s}) = {}", d[2]);
            assert!(d[3].abs() < 1e-12 * l.powi(4), "psi_{k}'''({s}) = {}", d[3]);
        }
        if k >= 2 {
            // model.md 1.4: psi_k(0) = 2, psi_k(1) = 2 (-1)^k.
            assert!((modes.eval(k, 0.0)[0] - 2.0).abs() < 1e-12);
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            assert!((modes.eval(k, 1.0)[0] - 2.0 * sign).abs() < 1e-10);
        }
    }
}

#[test]
fn modal_integrals_closed_forms_and_means() {
    // model.md 1.4: int psi_k = delta_k0 and int s psi_k = (1/2, 1/(2 sqrt3), 0, ...): at c = 1,
    // I_k - P_k = int (2u - 1) psi_k ... checked instead through the u-weights at c = 1:
    // P_k + I_k = int_0^1 psi_k / sqrt(u(1-u)) (c/2)(2) ... simpler: the direct integrals of the
    // rigid modes have closed forms (model.md 5).
    let modes = Modes::new(7);
    let rule = ThetaRule::new(128);
    for &c in &[0.05, 0.4, 1.0] {
        let v = ModalValues::direct(&modes, &rule, 48, c);
        assert!((v.p()[0] - PI * c / 2.0).abs() < 1e-14);
        assert!((v.i()[0] - PI * c / 2.0).abs() < 1e-14);
        assert!((v.added_mass()[(0, 0)] - PI * c * c / 8.0).abs() < 1e-14);
        // dI/dc against a central difference of I (step 1e-5: error ~1e-9).
        let h = 1e-5;
        let vp = ModalValues::direct(&modes, &rule, 48, c + h);
        let vm = ModalValues::direct(&modes, &rule, 48, c - h);
        for k in 0..7 {
            let fd = (vp.i()[k] - vm.i()[k]) / (2.0 * h);
            assert!(
                (fd - v.di_dc()[k]).abs() < 1e-7 * (1.0 + fd.abs()),
                "dI_{k}/dc"
            );
        }
    }
}

#[test]
fn added_mass_is_symmetric_positive_definite() {
    let modes = Modes::new(9);
    let rule = ThetaRule::new(128);
    for &c in &[0.01, 0.2, 0.5, 0.9, 1.0] {
        let v = ModalValues::direct(&modes, &rule, 48, c);
        let m = v.added_mass().clone_owned();
        let asym = (&m - m.transpose()).amax();
        assert!(asym < 1e-14 * m.amax(), "asymmetry {asym}");
        // m = B_c(psi_j, psi_k) is a Gram matrix of a positive form: positive semi-definite, and
        // on a short wetted length the modes are nearly dependent there, so its smallest
        // eigenvalues sit at round-off (1e-15 of the largest). M = mu 1 + m is then definite.
        let eig = m.clone().symmetric_eigen().eigenvalues;
        assert!(
            eig.min() > -1e-14 * eig.max(),
            "c = {c}: smallest eigenvalue {}",
            eig.min()
        );
        let mu = 0.176625;
        let mass = m + nalgebra::DMatrix::<f64>::identity(9, 9) * mu;
        assert!(mass.clone().cholesky().is_some());
        assert!(mass.symmetric_eigen().eigenvalues.min() >= mu * (1.0 - 1e-12));
        if c == 1.0 {
            // Fully wetted, the modes are orthonormal on (0, c): definite in its own right.
            assert!(
                eig.min() > 1e-10 * eig.max(),
                "c = {c}: {} of {}",
                eig.min(),
                eig.max()
            );
        }
        // q = B(psi', psi') symmetric too.
        let q = v.q().clone_owned();
        assert!((&q - q.transpose()).amax() < 1e-12 * q.amax().max(1.0));
    }
}

#[test]
fn chebyshev_table_matches_direct_quadrature() {
    // The table replaces direct quadrature in the time loop; it must agree to near round-off
    // over the range of c a run visits (degree rule in model.rs; 1e-11 leaves margin over the
    // ~1e-13 seen in examples/table_accuracy.rs).
    for n in [2usize, 7, 12] {
        let model = Model::new(n, &Numerics::default()).expect("valid model");
        let mut v = model.table.values();
        for i in 0..25 {
            let c = 0.02 + 1.06 * ((i as f64) * 0.618_034).fract();
            model.table.eval_into(c, Part::All, &mut v);
            let d = ModalValues::direct(&model.modes, &model.rule, model.sine_terms, c);
            let scale = d.flat().iter().fold(0.0f64, |m, x| m.max(x.abs()));
            for (a, b) in v.flat().iter().zip(d.flat()) {
                assert!(
                    (a - b).abs() < 1e-11 * scale,
                    "n = {n}, c = {c}: {a} vs {b}"
                );
            }
        }
        let _ = ModalTable::build(&model.modes, &model.rule, 8, 1.1, 8);
    }
}

#[test]
fn bounded_pressure_matches_rigid_closed_form() {
    // model.md 5: for a rigid plate the bounded part of p is
    // -sqrt(s(c-s)) [a0'' - sqrt3 a1'' - 4 sqrt3 a1' + (sqrt3/2)(2s + c) a1''].
    let model = Model::new(2, &Numerics::default()).expect("valid model");
    let c = 0.63;
    let mut v = model.table.values();
    model.table.eval_into(c, Part::All, &mut v);
    let grid = PressureGrid::at_fractions(&[0.05, 0.3, 0.5, 0.77, 0.95], model.sine_terms);
    let (a, ad, add) = ([0.1, 0.2], [-0.7, 0.3], [1.9, -0.8]);
    let mut an = vec![0.0; model.sine_terms];
    let mut p = vec![0.0; grid.len()];
    grid.profile(&v, &a, &ad, &add, 0.0, &mut an, &mut p);
    let r3 = 3f64.sqrt();
    for (j, sc) in grid.s_over_c.iter().enumerate() {
        let s = sc * c;
        let e = -(s * (c - s)).sqrt()
            * (add[0] - r3 * add[1] - 4.0 * r3 * ad[1] + 0.5 * r3 * (2.0 * s + c) * add[1]);
        assert!((p[j] - e).abs() < 1e-12, "s = {s}: {} vs {e}", p[j]);
    }
    // The singular part: beta H sqrt(s/(c-s)) enters with a minus sign.
    grid.profile(&v, &[0.0; 2], &[0.0; 2], &[0.0; 2], 2.0, &mut an, &mut p);
    for (j, sc) in grid.s_over_c.iter().enumerate() {
        assert!((p[j] + 2.0 * (sc / (1.0 - sc)).sqrt()).abs() < 1e-12);
    }
}

#[test]
fn steady_planing_limit_model_5() {
    // A rigid plate held still with slope sigma0 = 2 sqrt3 a1 = 1 and c = 0.5: the force tends
    // to (pi/2) sigma0 c with the deficit of model.md 5 (ratio 0.758, 0.937, 0.970 at t = 1, 5,
    // 10). The piecewise-constant wake at dt = 0.005 reproduces the printed 3 digits to 2e-3.
    let model = Model::new(2, &Numerics::default()).expect("valid model");
    let groups = Groups {
        mu: 1.0,
        gamma: 0.0,
        kappa: 0.0,
        v0: 1.0,
        damping_ratio: 0.0,
    };
    let sys = System::new(&model, groups);
    let mut ws = Workspace::new(&model);
    let mut r = Rates::zeros(2);
    let c = 0.5;
    let a = DVector::from_vec(vec![0.0, 1.0 / (2.0 * 3f64.sqrt())]);
    let ad = DVector::zeros(2);
    let mut wake = Wake::default();
    let dt = 0.005;
    let checks = [(1.0, 0.758), (5.0, 0.937), (10.0, 0.970)];
    let mut next = 0;
    let mut i = 1;
    while next < checks.len() {
        let t = i as f64 * dt;
        sys.evaluate(t, c, &a, &ad, &wake, &mut ws, &mut r).unwrap();
        wake.push(t, r.g1_open, r.g2_open);
        if (t - checks[next].0).abs() < 1e-9 {
            // F = -beta H I_0 with c_dot = 0: -H/2; ratio to (pi/2) sigma0 c.
            let ratio = (-r.h / 2.0) / (PI / 2.0 * c);
            assert!(
                (ratio - checks[next].1).abs() < 2e-3,
                "t = {t}: ratio {ratio}"
            );
            // Q -> -sigma0 pi c / 2 from above in magnitude: same ratio for Q.
            next += 1;
        }
        i += 1;
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Each wake antiderivative K1..K6 differentiates to its integrand (model.md 3.2).
    /// Central differences with a relative step 1e-6: error ~1e-8 relative.
    #[test]
    fn wake_kernels_are_antiderivatives(u in 1e-3f64..5.0, d in 1e-3f64..1.2) {
        let h = 1e-6 * u;
        let (kp, km) = (kernels(u + h, d), kernels(u - h, d));
        let f = [
            ((u + d) / u).sqrt(),
            (u / (u + d)).sqrt(),
            (u * (u + d)).sqrt(),
            u.sqrt() * (u + d).powf(-1.5),
            u.powf(1.5) * (u + d).powf(-1.5),
            u.powf(1.5) * (u + d).powf(-0.5),
        ];
        for i in 0..6 {
            let fd = (kp[i] - km[i]) / (2.0 * h);
            prop_assert!((fd - f[i]).abs() <= 1e-6 * f[i].abs().max(1.0), "K{}", i + 1);
        }
    }

    /// An axis has `count` increasing points from `from` to `to` inclusive.
    #[test]
    fn axis_is_inclusive_and_increasing(from in 0.1f64..10.0, span in 0.0f64..10.0, count in 2usize..200) {
        let a = Axis { from, to: from + span, count };
        let v = a.values();
        prop_assert_eq!(v.len(), count);
        prop_assert_eq!(v[0], from);
        prop_assert_eq!(v[count - 1], from + span);
        prop_assert!(v.windows(2).all(|w| w[1] >= w[0]));
    }

    /// The N shards of a grid cover every cell exactly once.
    #[test]
    fn shards_partition_the_grid(n in 1usize..40, total in 0usize..500) {
        for i in 0..total {
            let owners = (1..=n).filter(|k| Shard { k: *k, n }.owns(i)).count();
            prop_assert_eq!(owners, 1);
        }
    }
}
