//! `modes: "auto"`: the mode count chosen per run, and whether it is converged
//! (docs/convergence.md, "Mode count").
//!
//! - The start, a priori from the plate's dry frequencies: the smallest N >= [`AUTO_MIN`] whose
//!   highest mode has a dry frequency omega_{N-1} = lambda_{N-1}^2 sqrt(gamma/mu) of at least
//!   [`OMEGA_START`] (units U/L), capped at [`AUTO_MAX`]. A mode that slow is no longer
//!   quasi-static during an impact of duration ~0.3-0.6 L/U, so thinner plates start higher
//!   and save the solves that could not pass.
//! - The indicator, a posteriori and free (the run's own modal history): the share of the
//!   last mode in the curvature, max_t lambda_{N-1}^2 |a_{N-1}| over
//!   max_t sum_{k>=2} lambda_k^2 |a_k| (|psi_k''| <= 2 lambda_k^2 for every k, so these are the
//!   modes' curvature scales). N is accepted, converged, when the share is at most
//!   [`SHARE_MAX`]; otherwise N + 1 is solved, up to [`AUTO_MAX`], and the last one is
//!   reported not converged.
//!
//! The bending stress of the model converges slowly in N (the pressure under the spray root
//! has an inverse square-root singularity, whose modal coefficients fall slowly), so the
//! threshold is set by the N against N + 4 study of `examples/modes_study.rs`: every run of it
//! with a share at most 0.008 has its class and its peak force, lowest pressure and bending
//! stress within 1 % of N + 4 modes; runs above 0.009 do not always (3.99 % in the lowest
//! pressure of 20 mm steel at V 5.5 m/s, 12 modes, share 0.0089).

use crate::error::InputError;
use crate::plate::modes::free_free_root;
use crate::solver::History;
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

/// The share of the last mode in the curvature over a recorded run (0 for a rigid plate).
pub fn last_mode_share(h: &History) -> f64 {
    let n = h.n_modes;
    if n < 3 {
        return 0.0;
    }
    let lam2: Vec<f64> = (0..n)
        .map(|k| {
            if k < 2 {
                0.0
            } else {
                free_free_root(k).powi(2)
            }
        })
        .collect();
    let (mut last, mut total) = (0.0f64, 0.0f64);
    for a in h.a.chunks_exact(n) {
        last = last.max(lam2[n - 1] * a[n - 1].abs());
        total = total.max((2..n).map(|k| lam2[k] * a[k].abs()).sum());
    }
    if total > 0.0 {
        last / total
    } else {
        0.0
    }
}

/// The mode-count search: `solve(n)` solves with n modes and gives its recorded history (or
/// the input error that stops the search); returns what the last solve returned with the
/// choice. Each step adds one mode until the share passes or N reaches [`AUTO_MAX`].
pub fn choose<T>(
    mu: f64,
    gamma: f64,
    mut solve: impl FnMut(usize) -> Result<(T, f64), InputError>,
) -> Result<(T, ModesChoice), InputError> {
    let mut tried = Vec::new();
    let mut n = start(mu, gamma);
    loop {
        let (out, share) = solve(n)?;
        tried.push(n);
        let converged = share <= SHARE_MAX;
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
    fn the_share_is_the_last_modes_curvature_over_the_total() {
        // Two steps of four modes: the last mode's curvature scale lambda_3^2 |a_3| is
        // 61.67 * 0.01 at the first, the total 22.37 * 0.1 + 61.67 * 0.01 there (larger than
        // at the second step, all zeros).
        let h = History {
            n_modes: 4,
            a: vec![1.0, 2.0, 0.1, 0.01, 0.0, 0.0, 0.0, 0.0],
            ..History::default()
        };
        let (l2, l3) = (free_free_root(2).powi(2), free_free_root(3).powi(2));
        let expect = l3 * 0.01 / (l2 * 0.1 + l3 * 0.01);
        assert!((last_mode_share(&h) - expect).abs() < 1e-15);
    }

    #[test]
    fn the_search_stops_at_the_first_converged_count_or_at_the_cap() {
        let g = Case::paper().groups();
        let shares = |n: usize| 0.05 * (7.0 / n as f64).powi(4);
        let (n, c) = choose(g.mu, g.gamma, |n| Ok((n, shares(n)))).unwrap();
        // 0.05 (7/N)^4 <= 0.008 first at N = 12 (0.0058; N = 11: 0.0082).
        assert_eq!((n, c.tried.clone()), (12, (7..=12).collect::<Vec<_>>()));
        assert!(c.modes_converged);
        let (n, c) = choose(g.mu, g.gamma, |n| Ok((n, 0.5))).unwrap();
        assert_eq!(n, AUTO_MAX);
        assert!(!c.modes_converged);
    }
}
