use plate_impact::{solve, Case, Model, Numerics, Record};
fn main() {
    let case = Case::paper();
    let mut num = Numerics::default();
    let args: Vec<String> = std::env::args().collect();
    let mut case = case;
    if args.len() > 1 { case.modes = args[1].parse().unwrap(); }
    if args.len() > 2 { num.dt = Some(args[2].parse().unwrap()); }
    let t0 = std::time::Instant::now();
    let model = Model::new(case.modes, &num);
    let t1 = std::time::Instant::now();
    let s = solve(case.groups(), &model, &num, Record::Summary);
    let t2 = std::time::Instant::now();
    let sc = case.scales();
    println!("{:?} t_end={} peak={} kN at {} c={} cdot0={} steps={} dt={}", s.termination, s.t_end, s.peak.force*sc.force_n_per_m/1e3, s.peak.t, s.peak.c, s.c_dot_initial, s.steps, s.dt);
    println!("energy {:?}", s.energy);
    println!("minp {:?} kPa={} maxk {:?} MPa={} wagner {}", s.min_pressure, s.min_pressure.value*sc.pressure_pa/1e3, s.max_curvature, s.max_curvature.value*sc.stress_pa/1e6, s.wagner_residual_max);
    println!("model {:?} solve {:?} {:?}", t1-t0, t2-t1, s.failure);
}
