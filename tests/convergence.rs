//! Convergence: observed order of the fixed-step integrator, the error-controlled runs settling
//! with the tolerance, stability far beyond the explicit method's limit, and the peak force
//! settling with the number of modes (model.md 4.2). The full study (every class, default
//! against 100 times tighter, fixed steps down to 1e-6) is `examples/convergence.rs`.

use plate_impact::{solve, Case, Model, Numerics, Record, Termination};

fn state_at(modes: usize, num: Numerics) -> (f64, Vec<f64>) {
    let mut case = Case::paper();
    case.modes = modes;
    let model = Model::new(modes, &num).expect("valid model");
    let s = solve(case.groups(), &model, &num, Record::Full);
    assert_eq!(s.termination, Termination::TimeLimit, "{:?}", s.failure);
    let h = s.history.unwrap();
    let i = h.len() - 1;
    // The last step lands on t_max (root-found, to 1e-13 of the step).
    assert!((h.t[i] - num.t_max).abs() < 1e-12, "ended at {}", h.t[i]);
    (h.c[i], h.a_at(i).to_vec())
}

fn distance(x: &(f64, Vec<f64>), y: &(f64, Vec<f64>)) -> f64 {
    let da: f64 = x.1.iter().zip(&y.1).map(|(a, b)| (a - b).powi(2)).sum();
    ((x.0 - y.0).powi(2) + da).sqrt()
}

#[test]
fn fixed_steps_converge_at_third_order_held_by_the_wake() {
    // State at t = 0.3 for dt = 2e-3, 1e-3, 5e-4, rigid and elastic: successive differences
    // shrink by 2^p. The integrator's pair is of third order; the piecewise-linear wake's
    // interpolation error (g'' dt^3 per cell) adds up to a second-order one, which holds the
    // rigid plate at p = 2.5 here, while the elastic modes' third-order error dominates the
    // elastic plate's (p = 3.8; 4.3 at 1e-3, 5e-4, 2.5e-4: not yet asymptotic). A second-order
    // pair gave p ~ 2 for both (docs/numerics.md, "Time stepping").
    for modes in [2usize, 7] {
        let s: Vec<_> = [2e-3, 1e-3, 5e-4]
            .iter()
            .map(|dt| {
                let num = Numerics {
                    dt: Some(*dt),
                    t_max: 0.3,
                    ..Numerics::default()
                };
                state_at(modes, num)
            })
            .collect();
        let p = (distance(&s[0], &s[1]) / distance(&s[1], &s[2])).log2();
        eprintln!("{modes} modes: observed order {p}");
        assert!(
            (2.3..=4.8).contains(&p),
            "{modes} modes: observed order {p}"
        );
    }
}

#[test]
fn error_control_converges_with_the_tolerance() {
    // Elastic state at t = 0.3 at tolerance 2e-5, 2e-6, 2e-7 against 2e-9: the error falls
    // with the tolerance (for a method of order p, like tol^(p/(p+1)) per decade: 4.6x at
    // second order, 5.6x at third); each decade must gain at least 2x, and the default must be
    // within 1e-4 of the reference.
    let at = |tol: f64| {
        state_at(
            7,
            Numerics {
                tolerance: tol,
                t_max: 0.3,
                ..Numerics::default()
            },
        )
    };
    let reference = at(2e-9);
    let e: Vec<f64> = [2e-5, 2e-6, 2e-7]
        .iter()
        .map(|t| distance(&at(*t), &reference))
        .collect();
    eprintln!("errors {e:?}");
    assert!(e[0] > 2.0 * e[1] && e[1] > 2.0 * e[2], "{e:?}");
    assert!(e[1] < 1e-4, "{e:?}");
}

#[test]
fn a_step_far_beyond_the_explicit_limit_is_stable() {
    // dt = 2e-3 puts the top mode at omega dt = 0.85, where the old explicit Heun blew up
    // (model.md 3.2); the stiff part is now integrated exactly: the paper's class, and the peak
    // within 1 % of 432.7 kN/m (at dt = 2e-3, 240 steps).
    let case = Case::paper();
    let num = Numerics {
        dt: Some(2e-3),
        ..Numerics::default()
    };
    let model = Model::new(7, &num).expect("valid model");
    let s = solve(case.groups(), &model, &num, Record::Summary);
    assert_eq!(s.termination, Termination::FullyWetted, "{:?}", s.failure);
    let kn = case.scales().force_n_per_m / 1e3;
    assert!(
        (s.peak.force * kn / 432.7 - 1.0).abs() < 0.01,
        "{}",
        s.peak.force * kn
    );
    assert!(s.energy.residual_rel < 1e-3, "{}", s.energy.residual_rel);
}

#[test]
fn peak_settles_with_modes() {
    // model.md 4.2: peak (kN/m) for N = 3..8 modes: 389, 425, 435, 433, 433, 431 (3 digits).
    let expect = [
        (3, 389.0),
        (4, 425.0),
        (5, 435.0),
        (6, 433.0),
        (7, 433.0),
        (8, 431.0),
    ];
    let case = Case::paper();
    let kn = case.scales().force_n_per_m / 1e3;
    let mut peaks = Vec::new();
    for (n, e) in expect {
        let mut c = case;
        c.modes = n;
        let num = Numerics::default();
        let model = Model::new(n, &num).expect("valid model");
        let p = solve(c.groups(), &model, &num, Record::Regime).peak.force * kn;
        // 1 % covers the printed digits of model.md (dt = 2.5e-4 there).
        assert!((p / e - 1.0).abs() < 0.01, "N = {n}: {p} vs {e}");
        peaks.push(p);
    }
    // Settled: from 6 modes on the peak moves by less than 1 %.
    for w in peaks[3..].windows(2) {
        assert!((w[1] / w[0] - 1.0).abs() < 0.01);
    }
}
