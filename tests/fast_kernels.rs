//! The fast building blocks of issue 9 against their references: the split evaluation against
//! `System::evaluate`, the small Cholesky against nalgebra, the piecewise modal table near
//! c = 0, the by-parts wake sums on a graded (error-controlled) wake, and the bulk energy at its
//! default resolution against a fine one.

use nalgebra::{DMatrix, DVector};
use plate_impact::dynamics::{cholesky_in_place, cholesky_solve, Rates, Split, System, Workspace};
use plate_impact::fluid::energy::{bulk_energy, EnergyResolution};
use plate_impact::fluid::modal::{ModalValues, Part};
use plate_impact::fluid::wake::Wake;
use plate_impact::{solve, Case, Model, Numerics, Record};
use std::f64::consts::PI;

fn paper_model(n: usize) -> (Case, Model) {
    let mut case = Case::paper();
    case.modes = n;
    (
        case,
        Model::new(n, &Numerics::default()).expect("valid model"),
    )
}

/// A wake like an error-controlled run leaves: cells growing geometrically from 1e-5, with
/// smooth values.
fn graded_wake(t_end: f64) -> Wake {
    let mut w = Wake::default();
    let (mut t, mut h) = (0.0, 1e-5);
    while t + h < t_end {
        t += h;
        w.push(t, -3.0 + 2.0 * t * t, -0.2 + t);
        h = (1.3 * h).min(3e-3);
    }
    w
}

#[test]
fn split_evaluation_reproduces_evaluate() {
    // M a_ddot = r0 - beta H I - gamma lambda^4 a with 1 + c_dot = -H/B must give evaluate's
    // a_ddot and c_dot to round-off (both solve the same 7 x 7 system).
    let (case, model) = paper_model(7);
    let sys = System::new(&model, case.groups());
    let mut ws = Workspace::new(&model);
    let wake = graded_wake(0.3);
    let a = DVector::from_fn(7, |k, _| 0.4 / (1.0 + k as f64).powi(3));
    let ad = DVector::from_fn(7, |k, _| -1.2 / (1.0 + k as f64).powi(2));
    let (t, c) = (0.3004, 0.44);
    let mut r = Rates::zeros(7);
    sys.evaluate(t, c, &a, &ad, &wake, &mut ws, &mut r).unwrap();
    let mut sp = Split::zeros(7);
    sys.evaluate_split(t, c, &a, &ad, &wake, &mut ws, &mut sp)
        .unwrap();
    let opc = -sp.h / sp.bracket;
    assert!((opc - 1.0 - r.c_dot).abs() < 1e-13 * opc.abs());
    let beta = opc / (PI * c);
    let mut rhs: Vec<f64> = (0..7)
        .map(|k| sp.r0[k] - beta * sp.h * sp.i[k] - sys.stiffness[k] * a[k])
        .collect();
    let m = sp.mass.clone();
    let x = m.cholesky().unwrap().solve(&DVector::from_vec(rhs.clone()));
    let mut l = sp.mass.as_slice().to_vec();
    assert!(cholesky_in_place(7, &mut l));
    cholesky_solve(7, &l, &mut rhs);
    for k in 0..7 {
        let scale = r.a_ddot.amax();
        assert!((x[k] - r.a_ddot[k]).abs() < 1e-12 * scale, "mode {k}");
        assert!((rhs[k] - r.a_ddot[k]).abs() < 1e-12 * scale, "mode {k}");
    }
    assert_eq!(sp.g1_open, r.g1_open);
    assert_eq!(sp.g2_open, r.g2_open);
}

#[test]
fn cholesky_rejects_an_indefinite_matrix() {
    let mut a = DMatrix::<f64>::identity(3, 3);
    a[(2, 2)] = -1e-3;
    assert!(!cholesky_in_place(3, a.as_mut_slice()));
}

#[test]
fn piecewise_table_is_accurate_at_small_c() {
    // Near c = 0 the entries vanish like c (vectors) and c^2 (matrices); the table must hold
    // them to ~1e-13 of the largest entry at that c, not just of the largest overall, down to
    // c = 1e-4 (the exit threshold is 1e-3 of the run's largest c).
    for n in [2usize, 7, 12] {
        let (_, model) = paper_model(n);
        let mut v = model.table.values();
        for c in [1e-4, 1e-3, 1e-2] {
            model.table.eval_into(c, Part::All, &mut v);
            let d = ModalValues::direct(&model.modes, &model.rule, model.sine_terms, c);
            let core = Part::Dynamics.range(&d.layout);
            let scale = d.flat()[core.clone()]
                .iter()
                .fold(0.0f64, |m, x| m.max(x.abs()));
            for (a, b) in v.flat()[core.clone()].iter().zip(&d.flat()[core]) {
                // Round-off of the Chebyshev sums (1e-16 of the largest coefficient, O(1))
                // relative to entries of size c: 1e-16 / c.
                assert!(
                    (a - b).abs() <= 1e-13 * scale + 5e-16,
                    "n {n} c {c}: {a} vs {b} (scale {scale})"
                );
            }
        }
    }
}

#[test]
fn wake_sums_on_a_graded_wake_match_the_direct_sums() {
    // ~1100 cells from 1e-5 to 3e-3 long; the by-parts sums against the cell differences with
    // f64::ln. The reference is the less exact one: each cell's KK(t - a) - KK(t - b) is a
    // difference of values ~ u^3/6 ~ 4 over a cell of 1e-5 (eps 4 / 1e-5 ~ 1e-10 of the cell's
    // share), so 1e-10 relative (8e-12 measured).
    let w = graded_wake(2.9);
    assert!(w.len() > 900);
    for (dt, c) in [(1e-6, 0.01), (1e-3, 0.6), (3e-3, 1.09)] {
        let t = w.end() + dt;
        let (a, b) = (w.sums(t, c), w.sums_direct(t, c));
        for (x, y) in [
            (a.kutta, b.kutta),
            (a.wagner10, b.wagner10),
            (a.wagner11, b.wagner11),
            (a.q, b.q),
            (a.e, b.e),
        ] {
            assert!((x - y).abs() <= 1e-10 * (1.0 + y.abs()), "{x} vs {y}");
        }
    }
}

#[test]
fn bulk_energy_default_resolution_is_converged() {
    // At the end of the paper's elastic run (c = 1) the default (256 x 64) agrees with
    // 4096 x 256 to 6.7e-7 relative (512 x 64: 1.2e-6; 3e-6 allowed); examples/energy_accuracy.rs
    // measures 5e-8 against 16384 x 384 just before the end. The energy residual it enters is
    // held to 1e-4.
    let (case, model) = paper_model(7);
    let s = solve(case.groups(), &model, &Numerics::default(), Record::Full);
    let h = s.history.unwrap();
    let wake = s.wake.unwrap();
    let i = (0..h.len())
        .rev()
        .find(|&i| h.wake_len[i] == wake.len())
        .unwrap();
    let mut vals = model.table.values();
    model.table.eval_into(h.c[i], Part::Spectral, &mut vals);
    let e = |res| bulk_energy(&vals, &wake, h.t[i], h.a_at(i), h.a_dot_at(i), res);
    let (d, fine) = (
        e(EnergyResolution::default()),
        e(EnergyResolution {
            points: 4096,
            wake_points: 256,
        }),
    );
    assert!((d / fine - 1.0).abs() < 3e-6, "{d} vs {fine}");
    // model.md 4.2: 0.067 at the end (3 digits).
    assert!((d - 0.067).abs() < 1e-3);
}
