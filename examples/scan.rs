//! Quick scan of classes and run times over (alpha, V), for exploring.
use plate_impact::{solve, Case, Model, Numerics, Record};
use rayon::prelude::*;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let modes: usize = args.get(1).map_or(2, |s| s.parse().unwrap());
    let num = Numerics::default();
    let model = Model::new(modes, &num);
    let alphas: Vec<f64> = (0..8).map(|i| 2.0 + 2.0 * i as f64).collect();
    let vs: Vec<f64> = (0..10).map(|i| 0.5 + 1.05 * i as f64).collect();
    let t0 = std::time::Instant::now();
    let rows: Vec<Vec<(String, f64, f64)>> = alphas
        .par_iter()
        .map(|&a| {
            vs.iter()
                .map(|&v| {
                    let mut c = Case::paper();
                    c.modes = modes;
                    c.alpha_deg = a;
                    c.v_m_s = v;
                    let t = std::time::Instant::now();
                    let s = solve(c.groups(), &model, &num, Record::Regime);
                    (
                        format!(
                            "{}{}",
                            s.termination.name().chars().next().unwrap(),
                            if s.termination.name() == "contact_reversal" {
                                "r"
                            } else {
                                ""
                            }
                        ),
                        s.t_end,
                        t.elapsed().as_secs_f64() * 1e3,
                    )
                })
                .collect()
        })
        .collect();
    println!("total {:?}", t0.elapsed());
    print!("V\\a  ");
    for a in &alphas {
        print!("{a:>16}");
    }
    println!();
    for (j, v) in vs.iter().enumerate() {
        print!("{v:5.2}");
        for row in &rows {
            let (c, t, ms) = &row[j];
            print!("{:>3} {:5.3} {:5.0}ms", c, t, ms);
        }
        println!();
    }
}
