//! A maximum over the accepted points, located by the parabola through the largest sample and
//! its neighbours in the run's arc length x (the stepper's own variable, measured as the chord
//! of the spray-root path (t, t + c)), with the time and the third component (c at the force
//! peak, s at a pressure or stress extremum) interpolated by the same parabola; and the error of
//! that location, the cubic term through the next sample on either side (issue 22: a spike
//! narrower than the step is not located by three samples, and says so).

use super::parabola_vertex;

/// One sample of a tracked value.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Sample {
    /// Arc length of the run at the sample.
    x: f64,
    t: f64,
    v: f64,
    /// The third component (c or s).
    s: f64,
    /// The spray-root speed 1 + c_dot at the sample.
    speed: f64,
}

/// A located maximum: time, value, third component and the estimated error of the value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Located {
    pub t: f64,
    pub v: f64,
    pub s: f64,
    /// |cubic - parabola| at the vertex (0 for a maximum at either end of the run, which is a
    /// sample; NaN if there is no fourth sample to tell).
    pub error: f64,
    /// The spray-root speed 1 + c_dot at the largest sample.
    pub speed: f64,
}

/// The samples around the largest one.
#[derive(Debug, Clone, Copy, Default)]
pub struct Track {
    best: Option<Sample>,
    /// The two samples before the largest (nearest first), and the two after.
    before: [Option<Sample>; 2],
    after: [Option<Sample>; 2],
    /// The last two samples (newest first).
    last: [Option<Sample>; 2],
}

impl Track {
    /// Takes the value v at arc length x, time t (with its third component s) and spray-root
    /// speed 1 + c_dot; non-finite values are skipped.
    pub fn sample(&mut self, x: f64, t: f64, v: f64, s: f64, speed: f64) {
        if !v.is_finite() {
            return;
        }
        let new = Sample { x, t, v, s, speed };
        if self.best.is_none_or(|b| v > b.v) {
            self.before = self.last;
            self.after = [None; 2];
            self.best = Some(new);
        } else if self.after[0].is_none() {
            self.after[0] = Some(new);
        } else if self.after[1].is_none() {
            self.after[1] = Some(new);
        }
        self.last = [Some(new), self.last[0]];
    }

    /// Whether the largest sample is the last one (still rising at the end).
    pub fn at_end(&self) -> bool {
        self.best.is_some() && self.after[0].is_none()
    }

    /// The located maximum; NaN if nothing was sampled.
    pub fn value(&self) -> Located {
        let Some(b) = self.best else {
            return Located {
                t: f64::NAN,
                v: f64::NAN,
                s: f64::NAN,
                error: f64::NAN,
                speed: f64::NAN,
            };
        };
        let (Some(p0), Some(p2)) = (self.before[0], self.after[0]) else {
            // A maximum at the first or the last sample: the sample itself.
            let (t, v, s, speed) = (b.t, b.v, b.s, b.speed);
            return Located {
                t,
                v,
                s,
                error: 0.0,
                speed,
            };
        };
        let (xv, v) = parabola_vertex(p0.x, p0.v, b.x, b.v, p2.x, p2.v);
        // The fourth sample on the vertex's side (else the other): the cubic through the four
        // refines the vertex, and its difference from the parabola there is the error estimate.
        let (near, far) = if xv > b.x {
            (self.after[1], self.before[1])
        } else {
            (self.before[1], self.after[1])
        };
        let Some(q) = near.or(far) else {
            let w = lagrange(&[p0.x, b.x, p2.x], xv);
            let at = |f: fn(&Sample) -> f64| w[0] * f(&p0) + w[1] * f(&b) + w[2] * f(&p2);
            let (t, s) = (at(|q| q.t), at(|q| q.s));
            let speed = b.speed;
            return Located {
                t,
                v,
                s,
                error: f64::NAN,
                speed,
            };
        };
        let pts = [p0, b, p2, q];
        let xs = pts.map(|q| q.x);
        let cubic = Newton::through(&pts);
        let xc = cubic.maximum(xv, p0.x, p2.x);
        // Never below the largest sample: where the cubic dips under it (a fourth point from
        // an unresolved vibration), the parabola's vertex, which is at least b.v, stands.
        let (xc, vc) = match cubic.value(xc) {
            vc if vc >= b.v => (xc, vc),
            _ => (xv, v),
        };
        let w = lagrange(&xs, xc);
        let at = |f: fn(&Sample) -> f64| (0..4).map(|i| w[i] * f(&pts[i])).sum::<f64>();
        // The error of the value reported: the cubic against the parabola, at both vertices.
        let error = (cubic.value(xv) - v).abs().max((vc - v).abs());
        Located {
            t: at(|q| q.t),
            v: vc,
            s: at(|q| q.s),
            error,
            speed: b.speed,
        }
    }
}

/// The cubic through four samples in Newton's form.
struct Newton {
    x: [f64; 3],
    d: [f64; 4],
}

impl Newton {
    fn through(q: &[Sample; 4]) -> Self {
        let dd = |a: &Sample, b: &Sample| (b.v - a.v) / (b.x - a.x);
        let (d01, d12, d23) = (dd(&q[0], &q[1]), dd(&q[1], &q[2]), dd(&q[2], &q[3]));
        let (d012, d123) = (
            (d12 - d01) / (q[2].x - q[0].x),
            (d23 - d12) / (q[3].x - q[1].x),
        );
        let d0123 = (d123 - d012) / (q[3].x - q[0].x);
        Self {
            x: [q[0].x, q[1].x, q[2].x],
            d: [q[0].v, d01, d012, d0123],
        }
    }

    /// Value, first and second derivative at x.
    fn eval(&self, x: f64) -> (f64, f64, f64) {
        let (u0, u1, u2) = (x - self.x[0], x - self.x[1], x - self.x[2]);
        let [a, b, c, d] = self.d;
        let v = a + u0 * (b + u1 * (c + u2 * d));
        let d1 = b + c * (u0 + u1) + d * (u0 * u1 + u0 * u2 + u1 * u2);
        let d2 = 2.0 * c + 2.0 * d * (u0 + u1 + u2);
        (v, d1, d2)
    }

    fn value(&self, x: f64) -> f64 {
        self.eval(x).0
    }

    /// The maximum near x0 by Newton's method on the derivative, kept in [lo, hi] (or the
    /// sides' order swapped); x0 itself where the cubic is not concave there.
    fn maximum(&self, x0: f64, lo: f64, hi: f64) -> f64 {
        let (lo, hi) = (lo.min(hi), lo.max(hi));
        let mut x = x0;
        for _ in 0..4 {
            let (_, d1, d2) = self.eval(x);
            if d2.is_nan() || d2 >= 0.0 {
                return x0;
            }
            x = (x - d1 / d2).clamp(lo, hi);
        }
        if self.value(x) >= self.value(x0) {
            x
        } else {
            x0
        }
    }
}

/// The Lagrange weights of the polynomial through the nodes xs at x.
fn lagrange<const N: usize>(xs: &[f64; N], x: f64) -> [f64; N] {
    let mut w = [1.0; N];
    for i in 0..N {
        for j in 0..N {
            if i != j {
                w[i] *= (x - xs[j]) / (xs[i] - xs[j]);
            }
        }
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn peak_of_a_sampled_parabola_is_its_vertex() {
        // F = 2 - (t - 0.43)^2 / 0.01 sampled every 0.02: the vertex lies between samples, and a
        // parabola through three samples of a parabola is exact (to round-off), as is its
        // cubic term (zero).
        let mut p = Track::default();
        let f = |t: f64| 2.0 - (t - 0.43) * (t - 0.43) / 0.01;
        for i in 0..40 {
            let t = 0.02 * i as f64;
            p.sample(t, t, f(t), t, 1.0);
        }
        let l = p.value();
        assert!((l.t - 0.43).abs() < 1e-12 && (l.v - 2.0).abs() < 1e-12);
        assert!((l.s - 0.43).abs() < 1e-12 && l.error < 1e-12, "{l:?}");
        assert!(!p.at_end());
    }

    #[test]
    fn a_maximum_at_the_last_sample_is_not_extrapolated() {
        // Still rising at the end (a wetting-jump spike): the last sample is the maximum.
        let mut p = Track::default();
        for i in 0..10 {
            let t = 0.1 * i as f64;
            p.sample(t, t, t * t, 0.5, 1.0);
        }
        let l = p.value();
        assert!((l.t - 0.9).abs() < 1e-15 && (l.v - 0.81).abs() < 1e-15 && p.at_end());
    }

    #[test]
    fn a_spike_between_two_samples_has_a_large_error() {
        // A Lorentzian of half-width 1e-3 sampled every 0.01, its top between two samples: the
        // parabola misses it (0.07 of its height), and the cubic term flags it: 3.6 % of the
        // located value, far above the 1e-3 a converged extremum may have
        // (`monitors::LOCATED_REL`). Only refined steps find such a spike's height
        // (`control::extremes`).
        let f = |x: f64| 1.0 / (1.0 + ((x - 0.5037) / 1e-3).powi(2));
        let mut p = Track::default();
        for i in 0..100 {
            let x = 0.01 * i as f64;
            p.sample(x, x, f(x), 0.0, 1.0);
        }
        let l = p.value();
        assert!(
            l.v < 0.2 && l.error > 10.0 * crate::solver::monitors::LOCATED_REL * l.v,
            "{l:?}"
        );
    }

    #[test]
    fn the_located_maximum_is_never_below_the_largest_sample() {
        // Uneven steps (ratios 1/25 to 4, as rejections leave them) over a peak with a
        // vibration the steps do not resolve: the cubic through four samples can dip below the
        // largest one (0.8 % of such sets before the guard, a review's count); the value
        // reported may not. A fixed linear congruential sequence keeps the test repeatable.
        let mut seed = 12345_u64;
        let mut uniform = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..5000 {
            let mut p = Track::default();
            let (mut x, mut largest) = (0.0, f64::NEG_INFINITY);
            let phase = uniform() * 6.0;
            for _ in 0..12 {
                x += 0.01 * (1.0 / 25.0 + uniform() * 4.0);
                let v = 1.0 / (1.0 + ((x - 0.06) / 0.02).powi(2)) + 0.3 * (x * 900.0 + phase).sin();
                largest = largest.max(v);
                p.sample(x, x, v, 0.0, 1.0);
            }
            let l = p.value();
            assert!(l.v >= largest, "{} below the largest sample {largest}", l.v);
        }
    }
}
