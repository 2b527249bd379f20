//! Each feature crate's own error wraps the core vocabulary transparently: a core error reads
//! the same and keeps its setting key through every layer, so that a face maps it to its own
//! input (a flag, a keyword) whichever layer returned it.

use ride::{Error, OptimizeError, SpectralError, StudyError, TimeError};

fn core_errors() -> Vec<Error> {
    vec![
        Error::setting("speed", -1, "a finite value > 0 m/s"),
        Error::unknown("metric", "x", ["a", "b"]),
        Error::Override { spec: "a=1".into(), message: "no key `a`".into() },
        Error::File { path: "v.toml".into(), message: "speed: expected a number".into() },
    ]
}

#[test]
fn a_core_error_reads_the_same_and_keeps_its_key_through_every_layer() {
    for make in 0..core_errors().len() {
        let e = || core_errors().swap_remove(make);
        let (text, key) = (e().to_string(), e().setting_key());
        let time = TimeError::from(e());
        assert_eq!((time.to_string(), time.setting_key()), (text.clone(), key));
        let spectral = SpectralError::from(e());
        assert_eq!((spectral.to_string(), spectral.setting_key()), (text.clone(), key));
        let optimize = OptimizeError::from(e());
        assert_eq!((optimize.to_string(), optimize.setting_key()), (text.clone(), key));
        let study = StudyError::from(TimeError::from(e()));
        assert_eq!((study.to_string(), study.setting_key()), (text.clone(), key));
        let study = StudyError::from(e());
        assert_eq!((study.to_string(), study.setting_key()), (text, key));
    }
}

#[test]
fn a_layers_own_failure_names_no_setting_and_says_what_failed() {
    let e = TimeError::NoConvergence { time_s: 0.5, laws: "bump_stop_fl".into() };
    assert_eq!(e.setting_key(), None);
    assert!(e.to_string().contains("(bump_stop_fl) did not converge within the step at 0.5 s"));
    let e = SpectralError::NotSettled { iterations: 100, change: 1e-3, tolerance: 1e-8 };
    assert_eq!(e.setting_key(), None);
    assert!(e.to_string().contains("no fixed point in 100 iterations"), "{e}");
    assert!(e.to_string().contains("moved by 1.00e-3 relative, tolerance 1e-8"), "{e}");
    let e = OptimizeError::NoDesign { problem: "no design could be evaluated", detail: "x".into() };
    assert_eq!(
        (e.to_string().as_str(), e.setting_key()),
        ("no design could be evaluated: x", None)
    );
}
