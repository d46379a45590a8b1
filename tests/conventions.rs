//! Command-line conventions: diagnostics on stderr and data on stdout, both spellings of each
//! separation model, symbols named in words in the summary, computed numbers to the digits
//! they have.

mod common;
use common::{bin, stderr, stdout};

#[test]
fn run_warnings_go_to_stderr_and_the_summary_alone_to_stdout() {
    let r = bin()
        .args(["run", "--modes", "2", "--snapshots", "0,0.3"])
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(0), "{}", stderr(&r));
    assert!(stderr(&r).contains("note: --snapshots has no effect"));
    assert!(!stdout(&r).contains("note: --snapshots"));
    assert!(stdout(&r).contains("termination: fully wetted"));
}

#[test]
fn both_spellings_of_each_separation_model_are_accepted() {
    let summary = |sep: &str| {
        let r = bin()
            .args(["run", "--modes", "2", "--separation", sep])
            .output()
            .unwrap();
        assert_eq!(r.status.code(), Some(0), "{sep}: {}", stderr(&r));
        stdout(&r)
    };
    assert_eq!(summary("brillouin-villat"), summary("brillouin_villat"));
    assert_eq!(summary("trailing-edge"), summary("trailing_edge"));
    // In a sweep file, the CLI's spelling reads as the file's own.
    let parse = |sep: &str| {
        let text = format!(
            r#"{{"name": "s", "plate": "paper-steel", "modes": 2, "u_m_s": 24.0,
            "separation": "{sep}", "alpha_deg": {{"from": 8.0, "to": 10.0, "count": 2}},
            "v_m_s": {{"from": 5.0, "to": 6.0, "count": 2}}}}"#
        );
        plate_impact::sweep::spec::parse(&text, "s.json")
            .unwrap()
            .file
            .separation
    };
    assert_eq!(parse("brillouin-villat"), parse("brillouin_villat"));
    assert_eq!(
        parse("trailing-edge"),
        plate_impact::Separation::TrailingEdge
    );
}

#[test]
fn the_summary_names_its_symbols_and_prints_a_computed_rigidity_to_six_digits() {
    let r = bin()
        .args([
            "run",
            "--material",
            "steel",
            "--thickness-m",
            "0.045",
            "--t-max",
            "0.05",
        ])
        .output()
        .unwrap();
    let text = stdout(&r);
    // D = E h^3 / (12 (1 - nu^2)) = 210e9 * 0.045^3 / 10.92 = 1752403.846...: six digits.
    assert!(
        text.contains("flexural rigidity D = 1.7524e6 N m"),
        "{text}"
    );
    for words in [
        "plate mass mu = ",
        "stiffness gamma = ",
        "gravity kappa = ",
        "descent v0 = V/(alpha U) = ",
    ] {
        assert!(text.contains(words), "{words}: {text}");
    }
    let help = stdout(&bin().args(["run", "--help"]).output().unwrap());
    assert!(!help.contains("issue 1"), "{help}");
}
