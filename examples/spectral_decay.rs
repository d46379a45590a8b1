//! How fast the sine coefficients C_n of psi_k, psi_k', psi_k'' decay with n (7 modes, c = 1):
//! the pressure needs only the terms above round-off.
use plate_impact::fluid::modal::ModalValues;
use plate_impact::fluid::quadrature::ThetaRule;
use plate_impact::plate::Modes;
fn main() {
    let modes = Modes::new(12);
    let rule = ThetaRule::new(128);
    let v = ModalValues::direct(&modes, &rule, 80, 1.0);
    for n in [1usize, 16, 32, 40, 44, 48, 52, 56, 64, 79] {
        let m: f64 = (0..3)
            .flat_map(|d| (0..12).map(move |k| (d, k)))
            .map(|(d, k)| v.spectral(d)[(n, k)].abs())
            .fold(0.0, f64::max);
        println!("n = {:2}: max |C_n| = {m:.3e}", n + 1);
    }
}
