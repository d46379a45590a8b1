//! Issue 13, the variant's figures and series: the pressure snapshots of a Brillouin-Villat run
//! lie on its wetted patch d < s < c (model-bv.md BV3, BV12), its energy series has the rear
//! point at t + d (BV8), and pressure.svg draws the patch only, its rear point marked.

mod common;

use common::{bin, stderr, validate_output};
use plate_impact::analysis::analyse;
use plate_impact::snapshots::{energy_series, ENERGY_SAMPLES};
use plate_impact::{Case, Numerics, Record, Separation};

fn case(modes: usize) -> Case {
    Case {
        modes,
        separation: Separation::BrillouinVillat,
        ..Case::paper()
    }
}

/// The snapshots at the default times (peak force, end) of the rigid and the elastic paper case.
/// The elastic plate's peak (0.118) comes before it leaves the trailing edge (0.1465): that
/// snapshot has d = 0 and p ~ P1 s^(1/2) with P1 >= 0 (BV6); its end (rear reversal at 0.1774)
/// is separated.
#[test]
fn pressure_snapshots_lie_on_the_patch_and_vanish_like_the_three_halves_power() {
    for modes in [2, 7] {
        let c = case(modes);
        let a = analyse(&c, &Numerics::default(), Record::Full, None).expect("valid case");
        let kpa = c.scales().pressure_pa / 1e3;
        let snaps = a
            .report
            .snapshots
            .as_ref()
            .expect("Record::Full has snapshots");
        assert_eq!(snaps.len(), 2, "{modes} modes: {:?}", a.skipped);
        for s in snaps {
            let d =
                s.d.expect("a variant's snapshot says where its patch starts");
            let l = s.c - d;
            assert!(
                d >= 0.0 && l > 0.0,
                "{modes} modes, t = {}: d {d}, c {}",
                s.t,
                s.c
            );
            // The grid: theta midpoints on (d, c), first point l sin^2(pi/1024) above d.
            assert!(s.s[0] > d && s.s[0] - d < 2e-5 * l, "{} vs d {d}", s.s[0]);
            assert!(s.s.windows(2).all(|w| w[0] < w[1]) && *s.s.last().unwrap() < s.c);
            // BV12: p >= -1e-6 of the pressure scale on the patch (the issue's bound).
            let p_min = s.p_kpa.iter().fold(f64::INFINITY, |m, p| m.min(*p)) / kpa;
            assert!(p_min >= -1e-6, "{modes} modes, t = {}: min p {p_min}", s.t);
            // p ~ P3 (s - d)^(3/2) at the rear point (P1 = 0): p/(s - d)^(3/2) at the points
            // 10..13 ((s - d)/l = 1.0e-3 .. 1.7e-3) varies by the next term, O((s - d)/l)
            // relative (3.8 (s - d)/l measured at recorded points: <= 0.7 %), plus P1/(P3 (s -
            // d)) where the state is interpolated between two steps (the peak time): P1 = O(h^2)
            // there, largest mid-step; on the second-order wake's 214 steps it is 60 % at the
            // first point ((s - d)/l = 9.4e-6) and falls like 1/(s - d), to <= 0.6 % here. 3 %
            // bounds both. (The first points, nearer d, resolve the interpolation, not the law.)
            // Attached (d = 0): p ~ P1 s^(1/2), P1 >= 0, the same test with the power 1/2.
            let power = if d > 0.0 { 1.5 } else { 0.5 };
            let ratio: Vec<f64> = (10..14)
                .map(|j| s.p_kpa[j] / kpa / (s.s[j] - d).powf(power))
                .collect();
            for r in &ratio {
                assert!(
                    *r > 0.0 && (r / ratio[3] - 1.0).abs() < 0.03,
                    "{modes}: {ratio:?}"
                );
            }
            // Positive towards the spray root, rising like (c - s)^(-1/2) as the base model's.
            let n = s.p_kpa.len();
            assert!(s.p_kpa[n - 1] > s.p_kpa[n - 2] && s.p_kpa[n - 2] > 0.0);
            let root = |j: usize| s.p_kpa[j] * (s.c - s.s[j]).sqrt();
            assert!((root(n - 1) / root(n - 2) - 1.0).abs() < 1e-2, "{modes}");
        }
    }
}

/// The rigid paper case's energy series (BV8): the fluid energy with the rear point at t + d;
/// the last sample is the solver's budget at the end, residual <= 1e-4 (the issue's bound;
/// 2.6e-5 at the default tolerance), and every sampled step balances to 1e-3 (the first-order
/// panels' error at the sampled steps; measured at most 2.8e-5).
#[test]
fn energy_series_of_the_rigid_paper_case_balances() {
    let c = case(2);
    let a = analyse(&c, &Numerics::default(), Record::Full, None).expect("valid case");
    let e = energy_series(&a.model, &a.solution, &c.scales(), ENERGY_SAMPLES);
    assert!(e.t.len() > ENERGY_SAMPLES / 2, "{} samples", e.t.len());
    let budget = &a.solution.energy;
    let kj = c.scales().energy_j_per_m / 1e3;
    let residual = |i: usize| {
        let input = e.plate[0] + e.towing[i];
        ((input - (e.jet[i] + e.fluid[i] + e.plate[i])) / input).abs()
    };
    let last = e.t.len() - 1;
    assert_eq!(e.t[last].to_bits(), budget.t.to_bits());
    assert!((e.fluid[last] - budget.fluid * kj).abs() <= 1e-12 * e.fluid[last]);
    assert!(residual(last) <= 1e-4, "end residual {}", residual(last));
    assert!((residual(last) - budget.residual_rel).abs() <= 1e-9);
    for i in 1..last {
        assert!(
            e.fluid[i] > 0.0 && residual(i) <= 1e-3,
            "t = {}: {}",
            e.t[i],
            residual(i)
        );
    }
}

/// Circles and polylines of an SVG: (cx, cy, r, fill, stroke) and (stroke, width, points).
type Circle = (f64, f64, f64, String, String);
type Poly = (String, String, Vec<(f64, f64)>);

fn attr(tag: &str, name: &str) -> String {
    let (tag, key) = (format!(" {tag}"), format!(" {name}=\""));
    let from = tag.find(&key).map(|i| i + key.len()).unwrap_or(tag.len());
    tag[from..].split('"').next().unwrap_or("").to_string()
}

fn shapes(svg: &str) -> (Vec<Circle>, Vec<Poly>) {
    let tags = |name: &str| -> Vec<String> {
        svg.split(&format!("<{name} "))
            .skip(1)
            .map(|t| t.split('>').next().unwrap_or("").to_string())
            .collect()
    };
    let num = |t: &str, k: &str| attr(t, k).parse::<f64>().unwrap_or(f64::NAN);
    let circles = tags("circle")
        .iter()
        .map(|t| {
            (
                num(t, "cx"),
                num(t, "cy"),
                num(t, "r"),
                attr(t, "fill"),
                attr(t, "stroke"),
            )
        })
        .collect();
    let polys = tags("polyline")
        .iter()
        .map(|t| {
            let pts = attr(t, "points")
                .split_whitespace()
                .filter_map(|p| p.split_once(','))
                .map(|(x, y)| (x.parse().unwrap(), y.parse().unwrap()))
                .collect();
            (attr(t, "stroke"), attr(t, "stroke-width"), pts)
        })
        .collect();
    (circles, polys)
}

/// pressure.svg of a rigid BV run: each snapshot's curve (thick, its colour) starts at its rear
/// point's hollow marker on p = 0 and has no sample at s < d; the JSON validates.
#[test]
fn pressure_figure_draws_the_patch_only() {
    let dir = tempfile::tempdir().unwrap();
    let out = bin()
        .current_dir(dir.path())
        .args(["run", "--modes", "2", "--separation", "brillouin-villat"])
        .args(["--json", "bv.json", "--plot", "figs"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(
        validate_output(&dir.path().join("bv.json")),
        Some("run.schema.json")
    );
    let svg = std::fs::read_to_string(dir.path().join("figs/pressure.svg")).unwrap();
    assert!(svg.contains("rear point s = d (separated: p ~ (s - d)^(3/2)"));
    assert!(svg.contains("wetted patch d &lt; s &lt; c") || svg.contains("wetted patch d < s < c"));
    let (circles, polys) = shapes(&svg);
    // The rear points: hollow, in a curve's colour (the legend's are black).
    let rears: Vec<&Circle> = circles
        .iter()
        .filter(|c| c.3 == "none" && c.4 != "#000000")
        .collect();
    assert_eq!(rears.len(), 2, "{circles:?}");
    for (cx, cy, _, _, colour) in rears {
        let curve: Vec<(f64, f64)> = polys
            .iter()
            // Thick, in its colour, not the legend's two-point swatch.
            .filter(|p| &p.0 == colour && p.1 == "8" && p.2.len() > 2)
            .flat_map(|p| p.2.iter().copied())
            .collect();
        assert!(curve.len() > 100, "{colour}: {} points", curve.len());
        // Pixels: the curve's first sample lies 1e-5 l above d, i.e. on the marker's pixel.
        let x_min = curve.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
        assert!(
            x_min >= cx - 1.0 && x_min <= cx + 2.0,
            "{colour}: {x_min} vs {cx}"
        );
        let start = curve.iter().find(|p| p.0 <= cx + 2.0).unwrap();
        assert!(
            (start.1 - cy).abs() <= 2.0,
            "{colour}: starts at {start:?}, p = 0 at {cy}"
        );
    }
}
