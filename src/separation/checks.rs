//! Cross-module checks of the variant (model-bv.md BV12 items 3, 4 and 1 at one stage): the
//! pressure with a moving rear point against a brute-force -phi_t of the potential, the T_d
//! identity of BV4, and d = 0 of the stage evaluation against the base model's.

use super::patch::PatchValues;
use super::rear::{pressure_at, sine_coefficients, spray_strength};
use crate::fluid::quadrature::{gauss_legendre, ThetaRule};
use crate::fluid::wake::moving::MovingWake;
use crate::plate::Modes;
use std::f64::consts::PI;

/// Synthetic data of BV12 item 3: modal amplitudes, spray root and rear point as cubics in
/// tau = t - t0, and a frozen wake potential phi~(x) = sin(2x) - 0.4 x^2 + kappa x.
#[derive(Clone, Copy)]
struct Synthetic {
    t0: f64,
    /// a_k and its first three derivatives at t0.
    a: [[f64; 4]; 3],
    c: [f64; 3],
    d: [f64; 3],
    kappa: f64,
}

impl Synthetic {
    fn taylor(p: &[f64], tau: f64) -> f64 {
        let mut s = 0.0;
        let mut f = 1.0;
        for (m, x) in p.iter().enumerate() {
            if m > 0 {
                f *= tau / m as f64;
            }
            s += x * f;
        }
        s
    }
    fn phi_wake(&self, x: f64) -> f64 {
        (2.0 * x).sin() - 0.4 * x * x + self.kappa * x
    }
    fn g1(&self, x: f64) -> f64 {
        2.0 * (2.0 * x).cos() - 0.8 * x + self.kappa
    }

    /// phi(x, t) on the patch by model.md 2.4 with the rear point at a(t): the stream-function
    /// term by Gauss-Legendre in v (its difference quotient is smooth), the wake term in
    /// w = sqrt(a - xi) on panels graded towards the near-singularity at w ~ sqrt(x - a).
    fn potential(&self, modes: &Modes, x: f64, t: f64) -> f64 {
        let tau = t - self.t0;
        let (a, b) = (
            t + Self::taylor(&self.d, tau),
            t + Self::taylor(&self.c, tau),
        );
        let l = b - a;
        let amp: Vec<(f64, f64)> = self
            .a
            .iter()
            .map(|p| (Self::taylor(p, tau), Self::taylor(&p[1..], tau)))
            .collect();
        // Stream function up to a constant: -int W = -sum (a_dot_k Psi_k - a_k psi_k).
        let stream = |xi: f64| -> f64 {
            let s = xi - t;
            amp.iter()
                .enumerate()
                .map(|(k, (ak, adk))| {
                    let e = modes.eval(k, s);
                    let big = match k {
                        0 => s,
                        1 => 3f64.sqrt() * (s * s - s),
                        _ => e[3] / modes.lambda(k).powi(4),
                    };
                    -(adk * big - ak * e[0])
                })
                .sum()
        };
        let (gx, gw) = gauss_legendre(240);
        let psi_x = stream(x);
        let mut plate = 0.0;
        for (xq, wq) in gx.iter().zip(&gw) {
            let v = 0.5 * PI * (xq + 1.0);
            let xi = a + 0.5 * l * (1.0 - v.cos());
            plate += 0.5 * PI * wq * (stream(xi) - psi_x) / (xi - x);
        }
        let (sig, root) = (x - a, (x - a).sqrt());
        let (lx, lw) = gauss_legendre(40);
        let mut wake = 0.0;
        let (mut w0, mut w1) = (0.0, root.min(a.sqrt()));
        while w0 < a.sqrt() {
            for (xq, wq) in lx.iter().zip(&lw) {
                let w = w0 + 0.5 * (w1 - w0) * (xq + 1.0);
                let f = 2.0 * self.phi_wake(a - w * w) / ((l + w * w).sqrt() * -(w * w + sig));
                wake += 0.5 * (w1 - w0) * wq * f;
            }
            (w0, w1) = (w1, (3.0 * w1).min(a.sqrt()));
        }
        -((x - a) * (b - x)).sqrt() / PI * (plate + wake)
    }

    /// The modal values at (d, c) and the amplitudes a, a_dot, a_ddot at t0.
    fn patch(&self, modes: &Modes, nc: usize) -> (PatchValues, [Vec<f64>; 3]) {
        let v = PatchValues::direct(modes, &ThetaRule::new(128), nc, self.d[0], self.c[0]);
        let col = |m: usize| -> Vec<f64> { self.a.iter().map(|p| p[m]).collect() };
        (v, [col(0), col(1), col(2)])
    }

    /// (H, Res9) at t0: the wake integrals of (9') and Q in w = sqrt(a - xi), smooth, 80 points.
    fn strengths(&self, v: &PatchValues, amp: &[Vec<f64>; 3]) -> (f64, f64) {
        let (l, a_pt) = (v.width(), self.t0 + self.d[0]);
        let (x, w) = gauss_legendre(80);
        let (mut kutta, mut q) = (0.0, 0.0);
        let half = 0.5 * a_pt.sqrt();
        for (xq, wq) in x.iter().zip(&w) {
            let ww = half * (xq + 1.0);
            let g = self.g1(a_pt - ww * ww);
            kutta += half * wq * 2.0 * (l + ww * ww).sqrt() * g;
            q += half * wq * 2.0 * ww * ww / (l + ww * ww).sqrt() * g;
        }
        let dot = |x: &[f64], y: &[f64]| -> f64 { x.iter().zip(y).map(|(x, y)| x * y).sum() };
        let res9 = kutta - (dot(v.p(), &amp[1]) - dot(v.p_prime(), &amp[0]));
        (spray_strength(v, &amp[0], &amp[1], q), res9)
    }

    /// The BV5 pressure at theta on the patch at t0: p0 + C_b tan(theta/2) + C_a cot(theta/2).
    fn formula(&self, modes: &Modes, theta: f64) -> f64 {
        let nc = 40;
        let (v, amp) = self.patch(modes, nc);
        let l = v.width();
        let (h, res9) = self.strengths(&v, &amp);
        let (c_b, c_a) = (
            -(1.0 + self.c[1]) * h / (PI * l),
            -(1.0 + self.d[1]) * res9 / (PI * l),
        );
        let mut an = vec![0.0; nc];
        sine_coefficients(&v, &amp[0], &amp[1], &amp[2], &mut an);
        let sn: Vec<f64> = (1..=nc).map(|m| (m as f64 * theta).sin()).collect();
        pressure_at(l, &an, &sn, theta, c_b, c_a)
    }

    /// -phi_t at fixed x by the fourth-order central difference with step dt.
    fn brute(&self, modes: &Modes, x: f64, dt: f64) -> f64 {
        let f = |j: f64| self.potential(modes, x, self.t0 + j * dt);
        -(f(-2.0) - 8.0 * f(-1.0) + 8.0 * f(1.0) - f(2.0)) / (12.0 * dt)
    }

    /// The kappa that makes (9') hold at t0.
    fn kutta_kappa(&mut self, modes: &Modes) -> f64 {
        self.kappa = 0.0;
        let r0 = self.res9(modes);
        self.kappa = 1.0;
        let r1 = self.res9(modes);
        -r0 / (r1 - r0)
    }

    fn res9(&self, modes: &Modes) -> f64 {
        let (v, amp) = self.patch(modes, 24);
        self.strengths(&v, &amp).1
    }
}

/// BV12 item 3: the pressure of BV5 against the brute-force -phi_t of the potential with a
/// moving rear point, for 1 + d_dot = 1.7 and 0.3 with (9') holding at t0, and 1 + d_dot = -0.5
/// with (9') violated (the C_a term). The fourth-order differences with steps 5e-4 and 2.5e-4
/// differ from the formula by 4.5e-7 and 2.8e-8 at worst (near the spray root), falling like
/// dt^4; their Richardson combination agrees to ~1e-10 (model-bv.md BV5 reports 2e-5 for its
/// prototype). The quadratures are converged to ~1e-13.
#[test]
fn pressure_with_a_moving_rear_point_matches_brute_force() {
    let modes = Modes::new(3);
    let base = Synthetic {
        t0: 0.3,
        a: [
            [0.2, -0.8, 1.1, 0.5],
            [0.15, -0.35, 0.6, -0.4],
            [0.004, 0.03, -0.9, 2.0],
        ],
        c: [0.7, 1.4, 0.8],
        d: [0.2, 0.7, -0.5],
        kappa: 0.0,
    };
    let mut worst: f64 = 0.0;
    for (one_plus_d_dot, kutta) in [(1.7, true), (0.3, true), (-0.5, false)] {
        let mut s = Synthetic {
            d: [base.d[0], one_plus_d_dot - 1.0, base.d[2]],
            ..base
        };
        s.kappa = if kutta { s.kutta_kappa(&modes) } else { 0.3 };
        let (d, c) = (s.d[0], s.c[0]);
        for theta in [0.6, 1.0, 1.5, 2.0, 2.5] {
            let x = s.t0 + d + 0.5 * (c - d) * (1.0 - f64::cos(theta));
            // Richardson on the fourth-order differences with steps 5e-4 and 2.5e-4.
            let (b1, b2) = (s.brute(&modes, x, 5e-4), s.brute(&modes, x, 2.5e-4));
            let (p, pb) = (s.formula(&modes, theta), (16.0 * b2 - b1) / 15.0);
            worst = worst.max((p - pb).abs());
            let what = format!("1+d_dot={one_plus_d_dot} theta={theta}: {p} vs {pb}");
            assert!((p - pb).abs() < 1e-8 * p.abs().max(1.0), "{what}");
        }
    }
    eprintln!("pressure vs brute force: worst difference {worst:.1e}");
}

/// A wake whose rear point moved at varying speed, ending at xi = 0.29 at t = 0.3.
fn moving_wake() -> MovingWake {
    let mut w = MovingWake::default();
    let (mut xi, mut t) = (0.0, 0.0);
    for j in 0..30 {
        t += 0.01;
        xi += 0.01 * (1.0 + 0.6 * (0.4 * j as f64).cos()) * 0.29 / 0.3145;
        w.push(t, xi - t, -3.0 + (3.0 * xi).sin(), -0.2 + 0.5 * xi);
    }
    w
}

/// The sums at (t, d, l) with the open cell continuing the last node's values (so that the
/// wake as a function of xi does not depend on d: Phi_x = (t - xi) g1 + g3 there too).
fn sums_continued(
    wake: &MovingWake,
    t: f64,
    d: f64,
    l: f64,
) -> crate::fluid::wake::moving::MovingSums {
    let ((g1, g3), _) = wake.last_node().expect("nodes");
    let mut s = wake.sums(t, d, l);
    s.cells.close_open_cell(g1, g3);
    s
}

/// BV4 (BV12 item 4): T_d = S0/2 + sum a_k dI_k/dd vanishes identically when (10') and (11')
/// hold, so d_dot drops out of the c equation. Amplitudes chosen to satisfy both exactly for a
/// wake with a moving rear point; T_d is then round-off (terms ~0.1-1).
#[test]
fn t_d_vanishes_when_10_and_11_hold() {
    let modes = Modes::new(2);
    let rule = ThetaRule::new(128);
    let wake = moving_wake();
    let (t, d, c) = (0.305, 0.29 - 0.305 + 0.004, 0.62);
    let l = c - d;
    let v = PatchValues::direct(&modes, &rule, 24, d, c);
    let mut s = wake.sums(t, d, l);
    s.cells.close_open_cell(-2.9, -0.05);
    // a . P = wagner10 and a . I = -wagner11.
    let (p, i) = (v.p(), v.i());
    let (w10, w11, s0) = (s.wagner10(), s.wagner11(), s.s0());
    let det = p[0] * i[1] - p[1] * i[0];
    let a = [
        (w10 * i[1] + w11 * p[1]) / det,
        (-w11 * p[0] - w10 * i[0]) / det,
    ];
    let t_d = 0.5 * s0 + a[0] * v.di_dd()[0] + a[1] * v.di_dd()[1];
    let scale = (0.5 * s0).abs() + (a[0] * v.di_dd()[0]).abs() + (a[1] * v.di_dd()[1]).abs();
    assert!(
        t_d.abs() < 1e-13 * scale,
        "T_d = {t_d} against terms of {scale}"
    );
}

/// T_d is the d-derivative of (11') at fixed t, c and frozen wake (the kernel's dependence on
/// the rear point a = t + d only; the open cell continues the last node, so the wake does not
/// move with d): central differences, step 1e-6 (error ~1e-10).
#[test]
fn t_d_is_the_rear_derivative_of_11() {
    let modes = Modes::new(3);
    let rule = ThetaRule::new(128);
    let wake = moving_wake();
    let (t, c) = (0.305, 0.62);
    let a = [0.12, 0.1, 0.003];
    let f = |d: f64| -> f64 {
        let v = PatchValues::direct(&modes, &rule, 24, d, c);
        let s = sums_continued(&wake, t, d, c - d);
        s.wagner11() + a.iter().zip(v.i()).map(|(a, i)| a * i).sum::<f64>()
    };
    let (d, h) = (0.02, 1e-6);
    let v = PatchValues::direct(&modes, &rule, 24, d, c);
    let s = sums_continued(&wake, t, d, c - d);
    let t_d = 0.5 * s.s0() + a.iter().zip(v.di_dd()).map(|(a, i)| a * i).sum::<f64>();
    let fd = (f(d + h) - f(d - h)) / (2.0 * h);
    assert!(
        (fd - t_d).abs() < 1e-8 * t_d.abs().max(1.0),
        "{fd} vs {t_d}"
    );
}

/// BV12 item 1 at one stage: with d = 0 the variant's evaluation on the moving wake is the base
/// model's (`dynamics::System::evaluate`) on the same cells, to the accuracy of the two tables
/// (~1e-13 each): the wake sums are the same numbers.
#[test]
fn attached_stage_is_the_base_evaluation() {
    use super::stage::{BvRates, BvSystem};
    use super::table::PatchTable;
    use crate::dynamics::{Rates, System, Workspace};
    use crate::fluid::wake::Wake;
    use crate::model::{Model, C_HI};
    use nalgebra::DVector;
    for n in [2usize, 7] {
        let model = Model::new(n, &crate::Numerics::default()).unwrap();
        let deg = 30 + (1.05 * model.modes.lambda(n - 1)).ceil() as usize;
        let table = PatchTable::build(&model.modes, &model.rule, model.sine_terms, C_HI, deg);
        let groups = crate::Case::paper().groups();
        let (sys, bv) = (
            System::new(&model, groups),
            BvSystem::new(&table, &model.modes, groups),
        );
        // The same nodes at the time levels (d = 0): xi_j = t_j.
        let (mut w, mut pw) = (Wake::default(), MovingWake::default());
        for j in 1..=50 {
            let x = 0.005 * j as f64;
            let (g1, g2) = (-3.0 + (3.0 * x).sin(), -0.2 + 0.5 * x);
            w.push(x, g1, g2);
            pw.push(x, 0.0, g1, g2);
        }
        let mut a = DVector::zeros(n);
        let mut ad = DVector::zeros(n);
        for k in 0..n {
            a[k] = [0.2, 0.18, -0.004, 0.001][k.min(3)] / (1 + k / 3) as f64;
            ad[k] = [-1.1, -0.3, 0.05, -0.02][k.min(3)];
        }
        let (t, c) = (0.253, 0.41);
        let (mut ws, mut r) = (Workspace::new(&model), Rates::zeros(n));
        sys.evaluate(t, c, &a, &ad, &w, &mut ws, &mut r).unwrap();
        let (mut bws, mut br) = (bv.workspace(), BvRates::zeros(n));
        bv.evaluate(t, c, 0.0, &a, &ad, &pw, &mut bws, &mut br)
            .unwrap();
        let br = &br.base;
        let pairs = [
            (br.c_dot, r.c_dot),
            (br.h, r.h),
            (br.force, r.force),
            (br.wagner_residual, r.wagner_residual),
        ];
        // 1e-11: the wake sums are bit-identical; the two tables (the c-only one and the (d, c)
        // patch table) agree to ~1e-13 each, amplified by the solves.
        for (i, (x, y)) in pairs.iter().enumerate() {
            assert!(
                (x - y).abs() < 1e-11 * y.abs().max(1.0),
                "n={n} quantity {i}: {x} vs {y}"
            );
        }
        for k in 0..n {
            assert!(
                (br.a_ddot[k] - r.a_ddot[k]).abs() < 1e-11 * r.a_ddot.amax(),
                "n={n} a_ddot[{k}]"
            );
        }
    }
}

/// The stage refuses what it cannot evaluate, with the values: a patch outside 0 <= d < c <=
/// c_hi, a rear point not beyond the frozen wake (the newest panel would have 1 + d_dot <= 0).
#[test]
fn stage_refuses_impossible_patches() {
    use super::stage::{BvRates, BvSystem, StageError};
    use super::table::PatchTable;
    use crate::model::{Model, C_HI};
    use nalgebra::DVector;
    let model = Model::new(2, &crate::Numerics::default()).unwrap();
    let table = PatchTable::build(&model.modes, &model.rule, model.sine_terms, C_HI, 30);
    let bv = BvSystem::new(&table, &model.modes, crate::Case::paper().groups());
    let (mut ws, mut r) = (bv.workspace(), BvRates::zeros(2));
    let (a, ad) = (
        DVector::from_vec(vec![0.2, 0.18]),
        DVector::from_vec(vec![-1.1, -0.3]),
    );
    let mut wake = MovingWake::default();
    wake.push(0.25, 0.05, 0.1, 0.0);
    let mut eval = |t: f64, c: f64, d: f64| bv.evaluate(t, c, d, &a, &ad, &wake, &mut ws, &mut r);
    for (c, d) in [
        (0.4, 0.4),
        (0.4, 0.5),
        (0.4, -1e-3),
        (1.2, 0.1),
        (0.4, f64::NAN),
    ] {
        let e = eval(0.26, c, d).unwrap_err();
        assert!(
            matches!(e, StageError::PatchOutOfRange { .. }),
            "c {c} d {d}: {e:?}"
        );
    }
    // Rear point at t + d = 0.29 <= 0.3, the end of the frozen wake.
    let e = eval(0.26, 0.4, 0.03).unwrap_err();
    let behind = matches!(e, StageError::RearBehindWake { a, wake_end }
        if (a - 0.29).abs() < 1e-15 && (wake_end - 0.3).abs() < 1e-15);
    assert!(behind, "{e:?}");
    assert!(eval(0.26, 0.4, 0.05).is_ok());
}
