//! The digits of the run summary ("every reported number converged at the default
//! settings"): each figure is printed to the digits the default tolerance has earned, and no
//! further. The JSON keeps full precision; only the text is rounded.
//!
//! The rule. A printed digit is earned when the default run and a run 100 times tighter
//! (tolerance 2e-8) print the same digits or differ by at most one unit in the last place. Each
//! figure has an error [`Bound`]: the worst difference between those two runs measured over the
//! study's cases, rounded up to one significant figure. The figure is printed to the decade at
//! or above its bound ([`Bound::place`]): the measured difference is then below one unit of the
//! last digit, which guarantees the two runs print within one unit, with between 1 and 10 times
//! the worst difference to spare.
//!
//! The measurement: `cargo run --release --example digits` runs the 18 cases of
//! `examples/convergence.rs` with the trailing edge of \[P\] and with the Brillouin-Villat
//! variant, and eleven plates of other stiffness (eight of them stiff), and prints each figure's worst difference
//! against its bound in the table the run uses: [`TRAILING_EDGE`], [`STIFF`] for a stiff
//! elastic plate ([`STIFF_GAMMA`]) at the trailing edge, [`BRILLOUIN_VILLAT`], or
//! [`REAR_REVERSAL`] for a variant's run that ends in a rear reversal, whose end converges
//! more slowly. It fails if a bound is exceeded.
//! The figures below: 2026-12-15, the third-order stepper (branch speed12); those of main at
//! 96833a9 (second order) in brackets. When the solver changes, rerun it and update the bounds.
//!
//! What a bound is relative to follows what the error scales with: loads relative to
//! themselves; times relative to the run's duration t_end (rho_S = 1 kg/m3 ends at t = 0.009
//! with t_end converged to 1.1e-7, the paper's case at 0.48 to 2.4e-5); positions along the
//! plate in units of L; the energy budget relative to the energy put in (plate_initial +
//! towing), one place for all its terms, which add up; the lowest pressure relative to itself,
//! with a floor of a fraction of the pressure scale alpha rho U^2 for a minimum near zero (the
//! variant's patch has no suction: its minimum is zero to round-off).
//!
//! Not bounded here, printed as before (the groups and c_dot(0) in exponent form outside [1e-4,
//! 1e6)): the inputs and the groups mu, gamma, kappa, v0 (exact); c_dot(0) (the self-similar
//! root, before the first step: identical at both tolerances in every case); the steps, the residuals and |P1| (diagnostics of the numerics, which a tighter
//! tolerance is meant to change). The force and lowest pressure of a wetting jump are singular
//! (model.md 2.6): they print to the same rule, flagged as not converged, and are left out of
//! the measurement with their times and places.

use crate::params::Separation;
use crate::termination::Termination;

/// An error bound of a printed figure x: `rel |x|` or `of_scale` times a scale given with the
/// figure (the run's t_end for a time, 1 for a position, the pressure scale, the energy put
/// in), whichever is larger.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bound {
    pub rel: f64,
    pub of_scale: f64,
}

impl Bound {
    /// A bound relative to the figure.
    pub const fn relative(rel: f64) -> Self {
        Self { rel, of_scale: 0.0 }
    }

    /// A bound relative to a scale given with the figure.
    pub const fn of_scale(of_scale: f64) -> Self {
        Self { rel: 0.0, of_scale }
    }

    /// The exponent of the last digit printed of `x`: the decade at or above the bound, or
    /// None if the bound is zero or not finite (then `x` is zero or not a number).
    pub fn place(self, x: f64, scale: f64) -> Option<i32> {
        let b = (self.rel * x.abs()).max(self.of_scale * scale.abs());
        // A hair below the decade so that a bound of exactly 1e-3 gives the place 1e-3.
        (b.is_finite() && b > 0.0).then(|| (b.log10() - 1e-9).ceil() as i32)
    }

    /// `x` to the digits this bound earns (see [`at_place`]).
    pub fn show(self, x: f64, scale: f64) -> String {
        match self.place(x, scale) {
            Some(p) => at_place(x, p),
            None if x.is_finite() => "0".to_string(),
            None => format!("{x}"),
        }
    }
}

/// The places printed in fixed notation: a last digit from units down to 1e-6. Above units an
/// integer would show zeros that are not digits (43 270 to the hundreds is 4.33e4), and below
/// 1e-6 the leading zeros hide the digits; those print in exponent form.
const FIXED: std::ops::RangeInclusive<i32> = -6..=0;

/// `x` rounded to the digit of 10^place: fixed notation (`-127`, `0.4818`) for a place in
/// `FIXED`, exponent form with as many digits (`1.216e6`, `3.427e-5`) otherwise.
pub fn at_place(x: f64, place: i32) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if FIXED.contains(&place) {
        return format!("{x:.*}", (-place) as usize);
    }
    let unit = 10f64.powi(place);
    let rounded = (x / unit).round() * unit;
    if rounded.abs() < 0.5 * unit || !rounded.is_finite() {
        return "0".to_string();
    }
    let exponent = rounded.abs().log10().floor() as i32;
    format!("{rounded:.*e}", (exponent - place).max(0) as usize)
}

/// The bounds of the figures of the run summary, measured for one separation model and, for
/// the variant, for the runs that end in a rear reversal and the others.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Earned {
    /// t_end (and t_end in seconds, and the energy budget's time), of t_end.
    pub t_end: Bound,
    /// The time of the peak force, of t_end, and c there.
    pub t_peak: Bound,
    pub c_at_peak: Bound,
    /// The peak force; the same for every force printed.
    pub force: Bound,
    pub impulse: Bound,
    /// The lowest pressure (also the absolute pressure of the cavitation line): relative, with
    /// `of_scale` of the pressure scale; its time, of t_end, and place.
    pub pressure: Bound,
    pub pressure_t: Bound,
    pub pressure_s: Bound,
    /// The largest bending stress (also its ratio to the yield stress), its time and place.
    pub stress: Bound,
    pub stress_t: Bound,
    pub stress_s: Bound,
    /// Every term of the energy budget, of the energy put in.
    pub energy: Bound,
    /// The separation line (Brillouin-Villat runs only).
    pub separation: SeparationEarned,
}

/// The separation line of a Brillouin-Villat run: the time the flow leaves the trailing edge
/// (of t_end), d max and its time (of t_end), the wetted width at the peak and d there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeparationEarned {
    pub t_leave: Bound,
    pub d_max: Bound,
    pub t_d_max: Bound,
    pub width: Bound,
    pub d_at_peak: Bound,
}

/// The trailing edge of \[P\], over the 17 of the 18 cases whose plate is not stiff (D = 1e10 N m
/// takes [`STIFF`]) and the plates of D = 1e7, 3e7, 6e7 N m of `examples/digits.rs`;
/// third-order stepper, 2026-12-15, the second-order one's figures over the 18 in brackets where
/// they differ. Worst default-vs-tight differences: t_end 8.4e-6 of t_end (rigid 14 deg 1 m/s)
/// [4.81e-5, paper elastic]; t_peak 7.5e-4 of t_end (12 modes 16 deg 0.5 m/s, a flat peak:
/// 0.21726 vs 0.21766 [4.37e-4]); c at the peak 7.0e-4 (10 deg 6 m/s [3.3e-4, D = 1e10 N m]);
/// force 3.3e-4 (D = 3e7 N m; the paper's elastic 432.61 vs 432.72 kN/m, so four figures are
/// not earned [4.39e-4, rho_S = 1 kg/m3]); impulse 3.9e-5 (rigid 8.6 deg 4 m/s [9.8e-5]);
/// lowest pressure 2.9e-3 (12 modes 16 deg 0.5 m/s, a positive minimum at the trailing edge,
/// 0.975 kPa [2.64e-3, aluminium U 40]; the paper's elastic -126.92 vs -127.21; a floor of 3e-6
/// of the scale for a minimum near zero), its time 3.7e-3 of t_end (the same case: that flat
/// minimum moves along the run [2.9e-4]) and place 1.4e-3 (D = 3e7 N m [8.3e-4, D = 1e10 N m;
/// the study's cases alone 2.5e-4]); stress 3.6e-4 (2 deg 8.7 m/s [4.6e-4]), its time 9.7e-3 of
/// t_end and place 4.0e-3 (12 modes 16 deg 0.5 m/s, a flat maximum: t = 0.1494 vs 0.1546
/// [3.95e-3 and 1.6e-3]); energy 1.9e-5 of the energy put in (2 deg 6 m/s [1.06e-4]).
pub const TRAILING_EDGE: Earned = Earned {
    t_end: Bound::of_scale(5e-5),
    t_peak: Bound::of_scale(8e-4),
    c_at_peak: Bound::of_scale(7e-4),
    force: Bound::relative(4e-4),
    impulse: Bound::relative(1e-4),
    pressure: Bound {
        rel: 3e-3,
        of_scale: 3e-6,
    },
    pressure_t: Bound::of_scale(4e-3),
    pressure_s: Bound::of_scale(2e-3),
    stress: Bound::relative(4e-4),
    stress_t: Bound::of_scale(1e-2),
    stress_s: Bound::of_scale(5e-3),
    energy: Bound::of_scale(2e-4),
    // No separation line: the variant's bounds, unused.
    separation: SEPARATION,
};

/// An elastic plate with gamma = D / (rho L^3 U^2) at or above this is stiff for the summary:
/// its lowest pressure, and less its bending stress, converge erratically with the tolerance
/// (docs/numerics.md, "Convergence", "Stiff plates"; the paper's plate has gamma = 0.36). Its
/// figures take [`STIFF`].
pub const STIFF_GAMMA: f64 = 10.0;

/// The trailing edge for a stiff elastic plate (gamma >= [`STIFF_GAMMA`]), over the eight
/// stiff plates of `examples/digits.rs` (D from 1e8 to 1e12 N m, 7 modes, the paper's impact
/// and two others) and the study's D = 1e10 N m; each bound at least the trailing edge's.
/// Worst differences (2026-12-15, third-order stepper): force 9.6e-4 (D = 1e11 N m); t_peak
/// 1.2e-2 of t_end and c there 2.6e-2 (D = 3e9 N m: two near-equal maxima of the force, which
/// carries the stiff modes' noise); the lowest pressure 7.2e-3, its time 2.0e-2 of t_end and
/// place 4.6e-2 (D = 1e9 N m: s = 0.566 vs 0.611); stress 4.3e-3 and its place 5.7e-3 (D =
/// 1e11 N m: 113.9 vs 113.4 MPa); t_end 5.9e-7 of t_end, the impulse 9.6e-7 and the energy
/// 1.6e-5 converge as for any plate.
pub const STIFF: Earned = Earned {
    t_peak: Bound::of_scale(2e-2),
    c_at_peak: Bound::of_scale(3e-2),
    force: Bound::relative(1e-3),
    pressure: Bound {
        rel: 8e-3,
        of_scale: 3e-6,
    },
    pressure_t: Bound::of_scale(2e-2),
    pressure_s: Bound::of_scale(6e-2),
    stress: Bound::relative(5e-3),
    stress_s: Bound::of_scale(6e-3),
    ..TRAILING_EDGE
};

/// The Brillouin-Villat variant, over the 8 of the 18 cases that do not end in a rear
/// reversal; each bound at least the trailing edge's. Its own worst differences (2026-12-15,
/// third-order stepper; second-order in brackets): t_end 1.2e-4 of t_end (aluminium U 40 6 deg
/// 3 m/s [1.06e-4]); impulse 2.0e-4 (12 modes 16 deg 0.5 m/s [1.9e-4]); the lowest pressure,
/// zero (no suction), 6.9e-6 of the scale (rigid 12 deg 2 m/s: -8e-4 vs -2e-5 kPa) and its
/// time 3.7e-3 of t_end (the same: the time of a zero minimum is round-off); the time the flow
/// leaves the trailing edge 2.9e-5 of t_end (rigid 12 deg 2 m/s [1.24e-5]), d max 1.0e-5
/// (rigid 8.6 deg 4 m/s [6.2e-6]), its time 3.2e-3 of t_end (rigid 10 deg 3 m/s, a flat
/// maximum [2.26e-3]), the wetted width at the peak 3.9e-4 (rigid 12 deg 3.5 m/s [3.2e-4]), d
/// there 7.7e-4 (paper rigid [2.6e-4]: d interpolated to the peak's time within a step).
pub const BRILLOUIN_VILLAT: Earned = Earned {
    t_end: Bound::of_scale(2e-4),
    impulse: Bound::relative(3e-4),
    pressure: Bound {
        rel: 3e-3,
        of_scale: 7e-6,
    },
    pressure_t: Bound::of_scale(4e-3),
    separation: SEPARATION,
    ..TRAILING_EDGE
};

/// The separation line of the variant's runs that do not end in a rear reversal.
const SEPARATION: SeparationEarned = SeparationEarned {
    t_leave: Bound::of_scale(3e-5),
    d_max: Bound::of_scale(2e-5),
    t_d_max: Bound::of_scale(4e-3),
    // The second-order wake (issue 27) takes 214 steps for the rigid paper case where the
    // panels took 599, and the rear point runs at 1 + d_dot ~ 16 near the peak: d and the
    // width there are read between steps, 3.1e-3 and 9.7e-4 off at the default against 2e-8.
    width: Bound::of_scale(1.5e-3),
    d_at_peak: Bound::of_scale(4e-3),
};

/// A Brillouin-Villat run that ends in a rear reversal (10 of the 18 cases) converges more
/// slowly at its end; each bound at least the variant's. Worst differences (2026-12-15,
/// third-order stepper; second-order in brackets): t_end 3.8e-3 of t_end (rho_S = 1 kg/m3
/// [3.67e-3, D = 1e10 N m, a reversal 3e-4 after the flow leaves the trailing edge: 0.10089 vs
/// 0.10052]); force 3.6e-4 (rho_S = 1 kg/m3); t_peak 5.5e-4 of t_end (paper elastic [6.2e-4]);
/// impulse 4.4e-3 (D = 1e10 N m);
/// the lowest pressure 1.2e-5 of the scale (2 deg 6 m/s [2.99e-5]) and its time 5.2e-3 of t_end
/// (D = 1e10 N m); stress 4.1e-4 (D = 1e10 N m [2.41e-3, 2 deg 8.7 m/s]); energy 1.03e-3 of
/// the energy put in (D = 1e10 N m); the time the flow leaves the trailing edge 3.5e-4 of t_end
/// (D = 1e10 N m [1.13e-3]), d max 1.1e-4 and its time 2.2e-3 of t_end (the same [1.5e-4,
/// 3.92e-3]), the wetted width at the peak 8.3e-4 (10 deg 6 m/s [3.9e-4]).
pub const REAR_REVERSAL: Earned = Earned {
    t_end: Bound::of_scale(4e-3),
    t_peak: Bound::of_scale(8e-4),
    force: Bound::relative(4e-4),
    impulse: Bound::relative(5e-3),
    pressure: Bound {
        rel: 3e-3,
        of_scale: 3e-5,
    },
    pressure_t: Bound::of_scale(6e-3),
    stress: Bound::relative(3e-3),
    energy: Bound::of_scale(2e-3),
    separation: SeparationEarned {
        t_leave: Bound::of_scale(2e-3),
        d_max: Bound::of_scale(2e-4),
        t_d_max: Bound::of_scale(4e-3),
        width: Bound::of_scale(1.5e-3),
        ..SEPARATION
    },
    ..BRILLOUIN_VILLAT
};

impl Earned {
    /// The bounds of a run with this separation model and ending, of a stiff elastic plate
    /// ([`STIFF_GAMMA`]) or not.
    pub fn of(separation: Separation, termination: Termination, stiff: bool) -> &'static Earned {
        match (separation.is_trailing_edge(), termination) {
            (true, _) if stiff => &STIFF,
            (true, _) => &TRAILING_EDGE,
            (false, Termination::RearReversal) => &REAR_REVERSAL,
            (false, _) => &BRILLOUIN_VILLAT,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_place_is_the_decade_at_or_above_the_bound() {
        let t = Bound::of_scale(5e-5);
        // The paper's t_end: 5e-5 x 0.4818 = 2.4e-5, so the fourth decimal.
        assert_eq!(t.place(0.4818, 0.4818), Some(-4));
        assert_eq!(t.show(0.481840, 0.481840), "0.4818");
        // A bound of exactly a decade keeps that decade (no round-off into the next one).
        assert_eq!(Bound::of_scale(1e-3).place(0.5, 1.0), Some(-3));
        assert_eq!(Bound::of_scale(1.0001e-3).place(0.5, 1.0), Some(-2));
        // Relative or of the scale, whichever is larger.
        let p = TRAILING_EDGE.pressure;
        assert_eq!(p.show(-126.95, 86.46), "-127");
        assert_eq!(p.show(0.2737, 167.55), "0.274");
        // The variant's zero minimum: to the floor of the scale.
        assert_eq!(BRILLOUIN_VILLAT.pressure.show(0.000362, 86.46), "0.000");
        assert_eq!(REAR_REVERSAL.pressure.show(0.000362, 86.46), "0.00");
    }

    #[test]
    fn loads_print_to_the_figures_their_relative_bound_earns() {
        let f = TRAILING_EDGE.force;
        assert_eq!(f.show(432.62, 0.0), "433");
        assert_eq!(f.show(144.31, 0.0), "144.3");
        assert_eq!(f.show(1.3612, 0.0), "1.361");
        // No zeros standing for digits: 43 270 to the hundreds is 4.33e4.
        assert_eq!(f.show(43270.4, 0.0), "4.33e4");
        assert_eq!(f.show(1215948.2, 0.0), "1.216e6");
        // A rigid plate's stress is exactly zero; a failed run's figures may not be numbers.
        assert_eq!(TRAILING_EDGE.stress.show(0.0, 0.0), "0");
        assert_eq!(f.show(f64::NAN, 0.0), "NaN");
        assert_eq!(f.show(f64::INFINITY, 0.0), "inf");
    }

    #[test]
    fn tiny_and_huge_figures_print_in_exponent_form() {
        assert_eq!(at_place(3.427e-5, -8), "3.427e-5");
        assert_eq!(at_place(-0.0062, -7), "-6.2000e-3");
        assert_eq!(at_place(1.5e14, 11), "1.500e14");
        // Rounding up to the next decade keeps the place: 99 960 to the hundreds is 1.000e5.
        assert_eq!(at_place(99960.0, 2), "1.000e5");
        // Below half a unit of the place: zero, not a digit the place cannot hold.
        assert_eq!(at_place(3.0, 1), "0");
        assert_eq!(at_place(7.0, 1), "1e1");
        // A tiny input's figures stay short (V = 1e-300: a force near 1e-300).
        let s = TRAILING_EDGE.force.show(2.2e-300, 0.0);
        assert_eq!(s, "2.200e-300");
        assert_eq!(at_place(0.4818, 0), "0");
        assert_eq!(at_place(-0.0001, -3), "-0.000");
    }

    #[test]
    fn each_table_is_at_least_as_loose_as_the_one_it_extends() {
        let pairs = |a: &Earned, b: &Earned| {
            let (sa, sb) = (a.separation, b.separation);
            [
                (a.t_end, b.t_end),
                (a.t_peak, b.t_peak),
                (a.c_at_peak, b.c_at_peak),
                (a.force, b.force),
                (a.impulse, b.impulse),
                (a.pressure, b.pressure),
                (a.pressure_t, b.pressure_t),
                (a.pressure_s, b.pressure_s),
                (a.stress, b.stress),
                (a.stress_t, b.stress_t),
                (a.stress_s, b.stress_s),
                (a.energy, b.energy),
                (sa.t_leave, sb.t_leave),
                (sa.d_max, sb.d_max),
                (sa.t_d_max, sb.t_d_max),
                (sa.width, sb.width),
                (sa.d_at_peak, sb.d_at_peak),
            ]
        };
        for (a, b) in [
            (&TRAILING_EDGE, &BRILLOUIN_VILLAT),
            (&BRILLOUIN_VILLAT, &REAR_REVERSAL),
            (&TRAILING_EDGE, &STIFF),
        ] {
            for (x, y) in pairs(a, b) {
                assert!(y.rel >= x.rel && y.of_scale >= x.of_scale, "{x:?} {y:?}");
            }
        }
        let of = Earned::of;
        assert_eq!(
            of(Separation::TrailingEdge, Termination::FullyWetted, false),
            &TRAILING_EDGE
        );
        assert_eq!(
            of(Separation::TrailingEdge, Termination::FullyWetted, true),
            &STIFF
        );
        assert_eq!(
            of(Separation::BrillouinVillat, Termination::Exit, false),
            &BRILLOUIN_VILLAT
        );
        let rr = of(Separation::BrillouinVillat, Termination::RearReversal, true);
        assert_eq!(rr, &REAR_REVERSAL);
    }
}
