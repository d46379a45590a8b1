//! Accuracy of the Chebyshev modal table against direct quadrature, by degree.
use plate_impact::fluid::modal::{ModalTable, ModalValues, Part};
use plate_impact::fluid::quadrature::ThetaRule;
use plate_impact::plate::Modes;
fn main() {
    for n in [2usize, 5, 7, 9, 12] {
        let modes = Modes::new(n);
        let rule = ThetaRule::new(128);
        let lmax = modes.lambda(n - 1);
        for extra in [22usize, 26, 30] {
            let deg = extra + (lmax * 1.05).ceil() as usize;
            let t = ModalTable::build(&modes, &rule, 48, 1.1, deg);
            let mut v = t.values();
            let mut worst: f64 = 0.0;
            for i in 0..40 {
                let c = 0.02 + 1.08 * (i as f64 * 0.618).fract();
                t.eval_into(c, Part::All, &mut v);
                let d = ModalValues::direct(&modes, &rule, 48, c);
                let scale = d.flat().iter().fold(0.0f64, |m, x| m.max(x.abs()));
                let err = v
                    .flat()
                    .iter()
                    .zip(d.flat())
                    .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
                worst = worst.max(err / scale);
            }
            println!("n={n} deg={deg} worst rel err {worst:.2e}");
        }
    }
}
