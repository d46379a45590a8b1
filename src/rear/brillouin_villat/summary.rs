//! What a run with the Brillouin-Villat law reports of its rear point ([`SeparationSummary`]),
//! tracked over its accepted points.

use crate::solver::point::Point;

/// What a run with the Brillouin-Villat variant reports of its separation point, from its
/// accepted points (nondimensional).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeparationSummary {
    /// The time the flow first leaves the trailing edge: P1(0) interpolated linearly to 0
    /// between the last attached point and the first separated one (NaN if it never leaves).
    pub t_leave: f64,
    /// The largest d and its time.
    pub d_max: f64,
    pub t_d_max: f64,
    /// The wetted width l = c - d and d at the accepted point of the largest force.
    pub width_at_peak: f64,
    pub d_at_peak: f64,
    /// The largest |P1| at the separated accepted points (0 to the root's tolerance).
    pub p1_max: f64,
}

/// The running [`SeparationSummary`] of a run.
#[derive(Debug, Clone, Copy)]
pub(super) struct Track {
    s: SeparationSummary,
    force: f64,
    /// (t, P1(0)) of the last attached point.
    attached: Option<(f64, f64)>,
}

impl Track {
    pub(super) fn new() -> Self {
        Self {
            s: SeparationSummary {
                t_leave: f64::NAN,
                d_max: 0.0,
                t_d_max: 0.0,
                width_at_peak: f64::NAN,
                d_at_peak: f64::NAN,
                p1_max: 0.0,
            },
            force: f64::NEG_INFINITY,
            attached: None,
        }
    }

    /// Observes the accepted point p with force `force`.
    pub(super) fn observe(&mut self, p: &Point, force: f64) {
        let (r, s) = (p.rear, &mut self.s);
        if force > self.force {
            (self.force, s.width_at_peak, s.d_at_peak) = (force, p.width(), r.d);
        }
        if r.d > s.d_max {
            (s.d_max, s.t_d_max) = (r.d, p.y.t);
        }
        if r.attached {
            self.attached = Some((p.y.t, r.p1));
            return;
        }
        s.p1_max = s.p1_max.max(r.p1.abs());
        if s.t_leave.is_nan() {
            s.t_leave = match self.attached {
                Some((t0, g0)) if r.p1_edge < 0.0 && g0 >= 0.0 => {
                    t0 + (p.y.t - t0) * g0 / (g0 - r.p1_edge)
                }
                Some((t0, _)) => t0,
                None => p.y.t,
            };
        }
    }

    pub(super) fn summary(&self) -> SeparationSummary {
        self.s
    }
}
