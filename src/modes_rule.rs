//! `modes: "auto"`: the mode count chosen per run, and whether it is converged
//! (docs/convergence.md, "Mode count").
//!
//! - The start, a priori from the plate's dry frequencies: the smallest N >= [`AUTO_MIN`] whose
//!   highest mode has a dry frequency omega_{N-1} = lambda_{N-1}^2 sqrt(gamma/mu) of at least
//!   [`OMEGA_START`] (units U/L), capped at [`AUTO_MAX`]. A slower highest mode oscillates
//!   fewer than ~20-40 times over an impact of 0.3-0.6 L/U, far from quasi-static, and no
//!   count of the study passed with one (every passing run had omega_{N-1} >= 443): thinner
//!   plates start higher and save the solves that could not pass.
//! - The indicator, a posteriori and free (a monitor of every accepted step, in every run):
//!   the share of the last mode in the curvature, max_t lambda_{N-1}^2 |a_{N-1}| over
//!   max_t sum_{k>=2} lambda_k^2 |a_k| (psi_k'' is of order lambda_k^2 for every elastic k,
//!   so these are the modes' curvature scales). N is accepted, converged, when the share is at most
//!   [`SHARE_MAX`]; otherwise N + 1 is solved, up to [`AUTO_MAX`], and the last one is
//!   reported not converged.
//!
//! The bending stress of the model converges slowly in N (the pressure under the spray root
//! has an inverse square-root singularity, whose modal coefficients fall slowly), so the
//! threshold is set by the N against N + 4 calibration of `examples/modes_study.rs
//! --calibrate` (N = 7..12 on 34 cases, 204 runs): the 11 runs with a share at most 0.008 have
//! their class and their peak force, lowest pressure and bending stress within 0.86 % of N + 4
//! modes; the smallest share of a run off by more than 1 % is 0.0089 (the lowest pressure of
//! 20 mm steel at V 5.5 m/s, 12 modes, 3.99 % off).

use crate::error::InputError;
use crate::plate::Modes;
use serde::Serialize;

/// The fewest modes `auto` chooses: the paper's 7 (\[P\]; model.md 4.2).
pub const AUTO_MIN: usize = 7;
/// The most modes `auto` chooses, four below [`crate::params::MODES_MAX`] so that every choice
/// can be checked against N + 4.
pub const AUTO_MAX: usize = 12;
/// The a-priori start: dry frequency of the highest mode, units U/L, 128 pi (a period of at
/// most 1/64 of the time L/U the plate takes to travel its own length). The paper's plate
/// (omega_6 = 438) starts at 7 modes.
pub const OMEGA_START: f64 = 128.0 * std::f64::consts::PI;
/// The largest share of the last mode in the curvature of a converged mode count.
pub const SHARE_MAX: f64 = 0.008;

/// A mode count as given: a number, or `auto` (the CLI's `--modes`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeCount {
    Count(i64),
    Auto,
}

impl ModeCount {
    /// `auto` or an integer (its range is checked with the case's).
    pub fn parse(s: &str) -> Result<ModeCount, String> {
        if s == "auto" {
            return Ok(ModeCount::Auto);
        }
        s.parse::<i64>().map(ModeCount::Count).map_err(|_| {
            format!(
                "must be an integer in [2, {}] or `auto`",
                crate::params::MODES_MAX
            )
        })
    }
}

/// How `auto` chose the mode count of a run (the run JSON's `modes_auto`).
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct ModesChoice {
    /// The mode counts solved, in order; the last is the run's `case.modes`.
    pub tried: Vec<usize>,
    /// The share of the last mode in the curvature at the chosen N.
    pub last_mode_share: f64,
    /// Whether the share is at most [`SHARE_MAX`]: the class and the figures are then within
    /// 1 % of N + 4 modes on every case of the study (docs/convergence.md).
    pub modes_converged: bool,
}

/// The a-priori start of the search for a plate with groups mu and gamma.
pub fn start(mu: f64, gamma: f64) -> usize {
    (AUTO_MIN..AUTO_MAX)
        .find(|&n| crate::plate::modes::max_dry_frequency(n, mu, gamma) >= OMEGA_START)
        .unwrap_or(AUTO_MAX)
}

/// The curvature scales lambda_{N-1}^2 |a_{N-1}| of the last mode and sum_{k>=2}
/// lambda_k^2 |a_k| of all elastic modes at one state a (both 0 for a rigid plate); their
/// largest values over a run give its [`crate::solver::Solution::last_mode_share`].
pub fn curvature_scales(modes: &Modes, a: &[f64]) -> (f64, f64) {
    let n = modes.len().min(a.len());
    if n < 3 {
        return (0.0, 0.0);
    }
    let scale = |k: usize| modes.lambda(k).powi(2) * a[k].abs();
    (scale(n - 1), (2..n).map(scale).sum())
}

/// The mode-count search: `solve(n)` solves with n modes and gives its result with its
/// [`crate::solver::Solution::last_mode_share`] and whether the run has figures to converge
/// (false where it failed: a share of a failed run says nothing) (or the input error that
/// stops the search);
/// returns what the last solve returned with the choice. Each step adds one mode until the share passes or N reaches [`AUTO_MAX`].
pub fn choose<T>(
    mu: f64,
    gamma: f64,
    mut solve: impl FnMut(usize) -> Result<(T, f64, bool), InputError>,
) -> Result<(T, ModesChoice), InputError> {
    let mut tried = Vec::new();
    let mut n = start(mu, gamma);
    loop {
        let (out, share, usable) = solve(n)?;
        tried.push(n);
        let converged = usable && share <= SHARE_MAX;
        if converged || n >= AUTO_MAX {
            let choice = ModesChoice {
                tried,
                last_mode_share: share,
                modes_converged: converged,
            };
            return Ok((out, choice));
        }
        n += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Case;

    #[test]
    fn the_paper_plate_starts_at_seven_modes_and_thin_steel_at_the_cap() {
        // omega_6 = 20.42^2 sqrt(gamma/mu) = 438 >= 402 for the paper's plate (model.md 1.3);
        // 1 mm steel has sqrt(gamma/mu) 54 times smaller: omega_11 = 29.6 < 402.
        let g = Case::paper().groups();
        assert_eq!(start(g.mu, g.gamma), 7);
        let thin = (g.mu / 54.0, g.gamma / 54f64.powi(3));
        assert_eq!(start(thin.0, thin.1), AUTO_MAX);
    }

    #[test]
    fn the_curvature_scales_are_lambda_squared_times_the_amplitudes() {
        // Four modes: the last mode's scale lambda_3^2 |a_3| = 61.67 * 0.01, the total
        // lambda_2^2 * 0.1 + lambda_3^2 * 0.01 (the rigid modes do not bend).
        let m = Modes::new(4);
        let (l2, l3) = (m.lambda(2).powi(2), m.lambda(3).powi(2));
        let (last, total) = curvature_scales(&m, &[1.0, 2.0, -0.1, 0.01]);
        assert!((last - l3 * 0.01).abs() < 1e-15 && (total - (l2 * 0.1 + l3 * 0.01)).abs() < 1e-14);
        assert_eq!(curvature_scales(&Modes::new(2), &[1.0, 2.0]), (0.0, 0.0));
    }

    #[test]
    fn the_search_stops_at_the_first_converged_count_or_at_the_cap() {
        let g = Case::paper().groups();
        let shares = |n: usize| 0.05 * (7.0 / n as f64).powi(4);
        let (n, c) = choose(g.mu, g.gamma, |n| Ok((n, shares(n), true))).unwrap();
        // 0.05 (7/N)^4 <= 0.008 first at N = 12 (0.0058; N = 11: 0.0082).
        assert_eq!((n, c.tried.clone()), (12, (7..=12).collect::<Vec<_>>()));
        assert!(c.modes_converged);
        let (n, c) = choose(g.mu, g.gamma, |n| Ok((n, 0.5, true))).unwrap();
        assert_eq!(n, AUTO_MAX);
        assert!(!c.modes_converged);
    }
}
