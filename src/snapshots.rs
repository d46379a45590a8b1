//! Post-processing of a recorded run (`Record::Full`): pressure snapshots for the JSON and the
//! figures, plate shapes, the energy budget in time and the bending stress along the plate.
//!
//! Everything here runs after the solve, from the [`History`] and the frozen wake (the base
//! model's cells, or the variant's moving wake: `snapshots/patch.rs`); nothing is evaluated inside
//! the time loop. A state between two recorded steps is interpolated linearly in time (c, d, a,
//! a_dot, a_ddot, beta H and the force); the steps are error-controlled
//! (`Numerics::tolerance`), so the interpolation error is second order in the step.
//!
//! Units: s and x in L, t in L/U, zeta in alpha L (deflection y' = alpha L zeta), pressure in kPa,
//! energies in kJ per metre span, stresses in MPa (via [`Scales`]).

use crate::fluid::modal::Part;
use crate::fluid::pressure::PressureGrid;
use crate::model::Model;
use crate::params::Scales;
use crate::solver::{History, Solution};
use serde::Serialize;

mod energy;
mod patch;

pub use energy::{energy_series, EnergySeries};

/// The times of \[P\] Figure 2(b) (plate and contact point positions).
pub const PAPER_MOTION_TIMES: [f64; 6] = [0.0, 0.10, 0.19, 0.29, 0.39, 0.48];

/// Points of a pressure snapshot on 0 < s < c: theta midpoints, s = c (1 - cos theta)/2, which
/// cluster at both ends. With 256 the last point is at c - s = c sin^2(pi/1024) ~ 1e-5 c, so the
/// (c - s)^(-1/2) rise at the spray root is drawn over three decades of c - s.
pub const SNAPSHOT_POINTS: usize = 256;

/// Points along the whole plate for its shape and bending stress.
pub const PLATE_POINTS: usize = 201;

/// Sample times of the energy series (bulk fluid energy costs a few ms each).
pub const ENERGY_SAMPLES: usize = 80;

/// The pressure along the wetted part at one time (the `snapshots` of the run JSON).
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct PressureSnapshot {
    /// Time, units L/U.
    pub t: f64,
    /// Wetted length, units L.
    pub c: f64,
    /// The rear separation point d, units L (Brillouin-Villat runs only; absent at the
    /// trailing edge model): the curve covers the wetted patch d < s < c only, its first s just
    /// above d; the dry part 0 < s < d carries no pressure and is not sampled.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub d: Option<f64>,
    /// Plate coordinate, units L, 0 = trailing edge, increasing to the spray root at s = c
    /// (from d with the Brillouin-Villat variant).
    pub s: Vec<f64>,
    /// Gauge pressure at each s, kPa.
    pub p_kpa: Vec<f64>,
}

/// A requested time that was not used, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct Skipped {
    pub t: f64,
    pub why: String,
}

/// The recorded state at time t, interpolated linearly between the two steps around it.
#[derive(Debug, Clone)]
pub struct StateAt {
    pub t: f64,
    pub c: f64,
    /// The rear point (0 at the trailing edge).
    pub d: f64,
    pub force: f64,
    pub a: Vec<f64>,
    pub a_dot: Vec<f64>,
    pub a_ddot: Vec<f64>,
    pub beta_h: f64,
}

/// The recorded state at `t`, or `None` if t is outside [0, last recorded time].
pub fn state_at(h: &History, t: f64) -> Option<StateAt> {
    let last = *h.t.last()?;
    if !(0.0..=last).contains(&t) {
        return None;
    }
    // First step strictly after t; the pair (i, j) brackets t.
    let j = h.t.partition_point(|&x| x <= t).min(h.len() - 1);
    let i = j.saturating_sub(1);
    let span = h.t[j] - h.t[i];
    let w = if span > 0.0 {
        ((t - h.t[i]) / span).clamp(0.0, 1.0)
    } else {
        1.0
    };
    let lerp = |u: f64, v: f64| u + w * (v - u);
    let mix = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(u, v)| lerp(*u, *v)).collect();
    Some(StateAt {
        t,
        c: lerp(h.c[i], h.c[j]),
        d: lerp(h.d[i], h.d[j]),
        force: lerp(h.force[i], h.force[j]),
        a: mix(h.a_at(i), h.a_at(j)),
        a_dot: mix(h.a_dot_at(i), h.a_dot_at(j)),
        a_ddot: mix(h.a_ddot_at(i), h.a_ddot_at(j)),
        beta_h: lerp(h.beta_h[i], h.beta_h[j]),
    })
}

/// Pressure snapshots at `times` (nondimensional), with the times that could not be used:
/// times after the end of the run are dropped (not moved to the end, which would mislabel the
/// curve), and so are times with no wetted part (t = 0, where c = 0).
pub fn pressure_snapshots(
    model: &Model,
    solution: &Solution,
    scales: &Scales,
    times: &[f64],
) -> (Vec<PressureSnapshot>, Vec<Skipped>) {
    let mut taken = Vec::new();
    let mut skipped = Vec::new();
    let Some(h) = solution.history.as_ref() else {
        return (taken, skipped);
    };
    let t_last = h.t.last().copied().unwrap_or(0.0);
    let grid = PressureGrid::midpoints(SNAPSHOT_POINTS, model.sine_terms);
    let mut vals = model.table.values();
    let mut an = vec![0.0; model.sine_terms];
    let mut p = vec![0.0; grid.len()];
    let kpa = scales.pressure_pa / 1e3;
    for &t in times {
        let Some(st) = state_at(h, t) else {
            skipped.push(Skipped {
                t,
                why: format!("after the end of the run (t_end = {t_last:.4})"),
            });
            continue;
        };
        if st.c <= 0.0 {
            skipped.push(Skipped {
                t,
                why: "no wetted part (c = 0)".into(),
            });
            continue;
        }
        if solution.separation.is_some() {
            let (s, p) = patch::patch_pressure(model, &st);
            taken.push(PressureSnapshot {
                t,
                c: st.c,
                d: Some(st.d),
                s,
                p_kpa: p.iter().map(|v| v * kpa).collect(),
            });
            continue;
        }
        model.table.eval_into(st.c, Part::Spectral, &mut vals);
        grid.profile(
            &vals, &st.a, &st.a_dot, &st.a_ddot, st.beta_h, &mut an, &mut p,
        );
        taken.push(PressureSnapshot {
            t,
            c: st.c,
            d: None,
            s: grid.s_over_c.iter().map(|f| f * st.c).collect(),
            p_kpa: p.iter().map(|v| v * kpa).collect(),
        });
    }
    (taken, skipped)
}

/// The plate in the fluid frame at one time: x = t + s, height zeta (units alpha L).
#[derive(Debug, Clone)]
pub struct PlateShape {
    pub t: f64,
    pub c: f64,
    pub x: Vec<f64>,
    pub zeta: Vec<f64>,
    /// The contact point x = t + c and the plate height there.
    pub contact_x: f64,
    pub contact_zeta: f64,
}

/// zeta(s) = sum a_k psi_k^(d)(s) for derivative order d (0 shape, 2 curvature).
fn modal_sum(model: &Model, a: &[f64], s: f64, d: usize) -> f64 {
    a.iter()
        .enumerate()
        .map(|(k, ak)| ak * model.modes.eval(k, s)[d])
        .sum()
}

/// Times clipped to the run: a time after the end is replaced by the end (once), so the last
/// shape drawn is the final one. Returns the times used, sorted, without repeats.
pub fn clip_to_run(times: &[f64], t_end: f64) -> Vec<f64> {
    let mut out: Vec<f64> = times.iter().map(|t| t.min(t_end)).collect();
    out.sort_by(f64::total_cmp);
    out.dedup_by(|a, b| (*a - *b).abs() <= 1e-9);
    out
}

/// The plate shape at each of `times` (already clipped to the run).
pub fn plate_shapes(model: &Model, h: &History, times: &[f64]) -> Vec<PlateShape> {
    times
        .iter()
        .filter_map(|&t| state_at(h, t))
        .map(|st| {
            let s: Vec<f64> = (0..PLATE_POINTS)
                .map(|j| j as f64 / (PLATE_POINTS - 1) as f64)
                .collect();
            PlateShape {
                t: st.t,
                c: st.c,
                x: s.iter().map(|s| st.t + s).collect(),
                zeta: s.iter().map(|s| modal_sum(model, &st.a, *s, 0)).collect(),
                contact_x: st.t + st.c,
                contact_zeta: modal_sum(model, &st.a, st.c.min(1.0), 0),
            }
        })
        .collect()
}

/// Bending stress along the plate at the time of its largest value.
#[derive(Debug, Clone)]
pub struct StressProfile {
    /// Time of the largest |stress| over the run, L/U.
    pub t: f64,
    pub s: Vec<f64>,
    /// 6 D alpha zeta_ss / (h^2 L) at each s, MPa: the stress at the wetted (lower) face,
    /// tension positive.
    pub stress_mpa: Vec<f64>,
    /// The largest |stress| over the run and where it was (s), from the solver's monitor.
    pub max_mpa: f64,
    pub max_s: f64,
}

/// The stress profile at the time of maximum bending; `None` for a rigid plate (two modes,
/// zeta_ss = 0) or a run without history.
pub fn bending_profile(
    model: &Model,
    solution: &Solution,
    scales: &Scales,
) -> Option<StressProfile> {
    let h = solution.history.as_ref()?;
    let mk = solution.max_curvature;
    if model.n_modes() <= 2 || mk.value <= 0.0 {
        return None;
    }
    let st = state_at(h, mk.t)?;
    let mpa = scales.stress_pa / 1e6;
    let s: Vec<f64> = (0..PLATE_POINTS)
        .map(|j| j as f64 / (PLATE_POINTS - 1) as f64)
        .collect();
    Some(StressProfile {
        t: mk.t,
        stress_mpa: s
            .iter()
            .map(|s| modal_sum(model, &st.a, *s, 2) * mpa)
            .collect(),
        s,
        max_mpa: mk.value * mpa,
        max_s: mk.s,
    })
}

/// What the figures of one run need besides the report: shapes, energies and bending.
#[derive(Debug, Clone)]
pub struct FigureData {
    pub shapes: Vec<PlateShape>,
    pub energy: EnergySeries,
    pub stress: Option<StressProfile>,
}

/// Shapes at `motion_times` (clipped to the run), the energy series and the stress profile.
pub fn figure_data(
    model: &Model,
    solution: &Solution,
    scales: &Scales,
    motion_times: &[f64],
) -> FigureData {
    let shapes = match solution.history.as_ref() {
        Some(h) if !h.is_empty() => {
            let end = *h.t.last().unwrap_or(&0.0);
            plate_shapes(model, h, &clip_to_run(motion_times, end))
        }
        _ => Vec::new(),
    };
    FigureData {
        shapes,
        energy: energy_series(model, solution, scales, ENERGY_SAMPLES),
        stress: bending_profile(model, solution, scales),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn history() -> History {
        // Two modes, three steps: t = 0, 0.1, 0.3.
        History {
            n_modes: 2,
            t: vec![0.0, 0.1, 0.3],
            c: vec![0.0, 0.2, 0.4],
            d: vec![0.0; 3],
            force: vec![0.0, 1.0, 3.0],
            a: vec![0.5, 0.3, 0.4, 0.2, 0.2, 0.0],
            a_dot: vec![0.0; 6],
            a_ddot: vec![0.0; 6],
            beta_h: vec![0.0, 1.0, 2.0],
            ..Default::default()
        }
    }

    #[test]
    fn state_is_interpolated_linearly_and_bounded_by_the_record() {
        let h = history();
        let st = state_at(&h, 0.2).unwrap();
        assert!((st.c - 0.3).abs() < 1e-15);
        assert!((st.force - 2.0).abs() < 1e-15);
        assert!((st.a[0] - 0.3).abs() < 1e-15 && (st.a[1] - 0.1).abs() < 1e-15);
        // The record's own points come back exactly (the interpolation weight is 0 or 1).
        assert_eq!(state_at(&h, 0.3).unwrap().c.to_bits(), 0.4f64.to_bits());
        assert_eq!(state_at(&h, 0.0).unwrap().c.to_bits(), 0.0f64.to_bits());
        assert!(state_at(&h, 0.30001).is_none());
        assert!(state_at(&h, -0.1).is_none());
    }

    #[test]
    fn motion_times_are_clipped_to_the_run() {
        assert_eq!(
            clip_to_run(&PAPER_MOTION_TIMES, 0.3),
            vec![0.0, 0.1, 0.19, 0.29, 0.3]
        );
        assert_eq!(clip_to_run(&[0.5, 0.1, 0.4], 0.45), vec![0.1, 0.4, 0.45]);
    }
}
