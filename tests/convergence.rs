//! Convergence: observed order of the time stepping, and the peak force settling with the
//! number of modes (model.md 4.2).

use plate_impact::{solve, Case, Model, Numerics, Record};

fn state_at(modes: usize, dt: f64, t: f64) -> (f64, Vec<f64>) {
    let mut case = Case::paper();
    case.modes = modes;
    let num = Numerics {
        dt: Some(dt),
        t_max: t,
        ..Numerics::default()
    };
    let model = Model::new(modes, &num).expect("valid model");
    let s = solve(case.groups(), &model, &num, Record::Full);
    let h = s.history.unwrap();
    let i = h.len() - 1;
    assert!((h.t[i] - t).abs() < 1e-9, "ended at {}", h.t[i]);
    (h.c[i], h.a_at(i).to_vec())
}

#[test]
fn heun_is_second_order() {
    // Rigid plate, state at t = 0.3 for dt = 2e-3, 1e-3, 5e-4: successive differences shrink
    // by 2^p with p ~ 2 for modified Euler; [1.7, 2.4] allows for the O(dt^2) start.
    let dts = [2e-3, 1e-3, 5e-4];
    let s: Vec<_> = dts.iter().map(|dt| state_at(2, *dt, 0.3)).collect();
    let d = |i: usize| {
        let dc = s[i].0 - s[i + 1].0;
        let da: f64 = s[i]
            .1
            .iter()
            .zip(&s[i + 1].1)
            .map(|(a, b)| (a - b).powi(2))
            .sum();
        (dc * dc + da).sqrt()
    };
    let p = (d(0) / d(1)).log2();
    eprintln!("observed order {p}");
    assert!((1.7..=2.4).contains(&p), "observed order {p}");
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
        let p = solve(c.groups(), &model, &num, Record::Summary).peak.force * kn;
        // 1 % covers the printed digits and dt = 5e-4 versus model.md's 2.5e-4.
        assert!((p / e - 1.0).abs() < 0.01, "N = {n}: {p} vs {e}");
        peaks.push(p);
    }
    // Settled: from 6 modes on the peak moves by less than 1 %.
    for w in peaks[3..].windows(2) {
        assert!((w[1] / w[0] - 1.0).abs() < 0.01);
    }
}

#[test]
fn an_unstable_step_is_a_failure_not_a_regime() {
    // dt = 2e-3 puts the top mode at omega dt = 0.85, where Heun blows up (model.md 3.2). The
    // command line refuses it (omega_max dt <= 0.5); called directly, the solver's energy guard
    // (E_p <= E_p(0) + towing work, model.md 2.11) must report a failure, never a class.
    let case = Case::paper();
    let num = Numerics {
        dt: Some(2e-3),
        ..Numerics::default()
    };
    assert!(num.check_stability(case.omega_max()).is_err());
    let model = Model::new(7, &num).expect("valid model");
    let s = solve(case.groups(), &model, &num, Record::Summary);
    assert_eq!(
        s.termination,
        plate_impact::Termination::Failed,
        "{:?}",
        s.failure
    );
    let failure = s.failure.expect("a failure");
    assert!(
        matches!(
            failure.kind,
            plate_impact::solver::FailureKind::Instability { .. }
        ),
        "{failure}"
    );
    // The text the JSON carries says what and when.
    assert!(failure.to_string().starts_with("numerical instability"));
}
