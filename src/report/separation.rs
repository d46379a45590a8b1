//! What the run JSON reports of the separation point of the Brillouin-Villat variant (
//! model-bv.md): when it first leaves the trailing edge, how far it moves, and the wetted width
//! at the peak force. Lengths in units of L from the trailing edge, times in L/U (and s).

use super::digits::SeparationEarned;
use crate::params::{Case, Separation};
use crate::solver::SeparationSummary;
use serde::Serialize;

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct SeparationReport {
    /// The separation model ("brillouin_villat").
    pub model: Separation,
    /// The time the flow first leaves the trailing edge (P1(0) = 0 interpolated between accepted
    /// points); null if it never does.
    pub t_leave: Option<f64>,
    pub t_leave_s: Option<f64>,
    /// The largest separation point d over the run and its time.
    pub d_max: f64,
    pub t_d_max: f64,
    /// The wetted width c - d and d at the accepted point of the largest force.
    pub wetted_width_at_peak: f64,
    pub d_at_peak: f64,
    /// The largest |P1| (units of the pressure scale) at the separated accepted points: the
    /// Brillouin-Villat condition P1 = 0 holds to this.
    pub p1_max: f64,
}

impl SeparationReport {
    pub fn new(case: &Case, s: &SeparationSummary) -> Self {
        let time_s = case.scales().time_s;
        let t_leave = s.t_leave.is_finite().then_some(s.t_leave);
        Self {
            model: case.separation,
            t_leave,
            t_leave_s: t_leave.map(|t| t * time_s),
            d_max: s.d_max,
            t_d_max: s.t_d_max,
            wetted_width_at_peak: s.width_at_peak,
            d_at_peak: s.d_at_peak,
            p1_max: s.p1_max,
        }
    }

    /// The summary line: "separation (Brillouin-Villat): leaves the trailing edge at t = ...",
    /// to the digits of `e` (its times of the run's `t_end`).
    pub fn summary(&self, e: &SeparationEarned, t_end: f64) -> String {
        let Some(t) = self.t_leave else {
            return "separation (Brillouin-Villat): stays at the trailing edge throughout\n".into();
        };
        format!(
            "separation (Brillouin-Villat): leaves the trailing edge at t = {}; d max {} at t = {}; wetted width {} (d = {}) at peak force; |P1| <= {:.0e}\n",
            e.t_leave.show(t, t_end),
            e.d_max.show(self.d_max, 1.0),
            e.t_d_max.show(self.t_d_max, t_end),
            e.width.show(self.wetted_width_at_peak, 1.0),
            e.d_at_peak.show(self.d_at_peak, 1.0),
            self.p1_max
        )
    }
}
