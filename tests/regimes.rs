//! Classification at the edges of the regimes: the wetting jump of model.md 2.6 must be
//! caught as such, under error control and at any fixed step, and never be reported as exit
//! or reversal.

use plate_impact::{solve, Case, Model, Numerics, Record, Termination};

fn class(alpha: f64, v: f64, dt: Option<f64>) -> (Termination, f64) {
    let mut case = Case::paper();
    case.alpha_deg = alpha;
    case.v_m_s = v;
    let num = Numerics {
        dt,
        ..Numerics::default()
    };
    let model = Model::new(7, &num).expect("valid model");
    let s = solve(case.groups(), &model, &num, Record::Regime);
    (s.termination, s.t_end)
}

#[test]
fn predictor_crossing_the_bracket_zero_is_a_wetting_jump_not_an_exit() {
    // Review finding B1: at these points the old predictor stepped past the bracket's zero,
    // the corrector averaged through 1 + c_dot -> -infinity, c moved backwards below the exit
    // threshold and the run was reported as `exit` with a force of 11617 kN/m. The jump is now
    // a regular root in the arc length: a wetting jump at the same time under error control
    // and at fixed steps of 5e-4 and 2.5e-4.
    for (a, v) in [(2.0, 8.7), (5.5, 8.7), (2.0, 6.0)] {
        let mut times = Vec::new();
        for dt in [None, Some(5e-4), Some(2.5e-4)] {
            let (c, t) = class(a, v, dt);
            assert_eq!(c, Termination::WettingJump, "alpha {a}, V {v}, dt {dt:?}");
            times.push(t);
        }
        // The jump time agrees to 1e-5 (fixed steps: second order, 1e-6 at 5e-4 for these).
        let spread = times.iter().cloned().fold(f64::MIN, f64::max)
            - times.iter().cloned().fold(f64::MAX, f64::min);
        assert!(spread < 1e-5, "alpha {a}, V {v}: t_end {times:?}");
        // The peak is the singular spike before the jump: not converged, and said so.
        let mut case = Case::paper();
        case.alpha_deg = a;
        case.v_m_s = v;
        let num = Numerics::default();
        let model = Model::new(7, &num).expect("valid model");
        let s = solve(case.groups(), &model, &num, Record::Regime);
        assert!(!s.peak.converged, "alpha {a}, V {v}");
    }
}

#[test]
fn band_above_zero_angle_is_robust_to_the_step() {
    // alpha = 10 deg: zero angle up to V ~ 5.25, a thin wetting-jump band, then fully wetted
    // from V ~ 5.6 (README, elastic map). The class must not depend on the numerics.
    for (v, expect) in [
        (5.0, Termination::ZeroAngle),
        (5.4, Termination::WettingJump),
        (6.0, Termination::FullyWetted),
    ] {
        for dt in [None, Some(2.5e-4)] {
            assert_eq!(class(10.0, v, dt).0, expect, "V {v}, dt {dt:?}");
        }
    }
}
