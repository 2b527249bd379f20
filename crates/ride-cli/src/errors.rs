//! The one table from a library error to the command-line flag it came from, and so to exit
//! code 2. The library names the setting an error is about in its own vocabulary
//! ([`ride::Error::setting_key`]: `speed`, `metric`, `override`, …); this module alone maps that
//! key, per command, to a flag. No command inspects an error's message.

/// A flag whose value cannot be used: printed like any error, but exit code 2.
#[derive(Debug)]
pub struct Usage(pub String);

impl std::fmt::Display for Usage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Usage {}

/// The usage error of `flag` with the library's reason.
pub fn usage(flag: &str, reason: impl std::fmt::Display) -> anyhow::Error {
    Usage(format!("{flag}: {reason}")).into()
}

/// (command, library key, flag): an error about `key` while `command` runs is a usage error of
/// `flag`. `*` is every command; the first row that matches wins. A key with no row stays an
/// input error (exit 1): an error about a file, a numerical failure, the work cap, or a name
/// whose valid set is the model's (a DOF, a stimulus, a calibration target's mode).
pub const FLAGS: &[(&str, &str, &str)] = &[
    ("sweep", "metric", "--reduce"),
    ("optimize", "metric", "--objective, --constraint"),
    ("pareto", "metric", "--objectives, --constraint"),
    ("sweep", "point", "--reduce"),
    ("optimize", "point", "--objective, --constraint"),
    ("pareto", "point", "--objectives, --constraint"),
    ("sweep", "override", "--param"),
    ("optimize", "override", "--free"),
    ("pareto", "override", "--free"),
    ("calibrate", "override", "--free"),
    ("*", "override", "--set"),
    ("*", "speed", "--speed"),
    ("*", "dt", "--dt"),
    ("*", "linearise_velocity", "--linearise-velocity"),
    ("simulate", "linear_tyre", "--linear-tyre"),
    ("*", "duration", "--duration"),
    ("*", "f_min", "--f-min"),
    ("*", "f_max", "--f-max"),
    ("*", "band", "--f-min, --f-max"),
    ("*", "points", "--points"),
    ("*", "frequencies", "--freqs"),
    ("*", "velocity", "--velocity"),
    ("*", "input", "--input"),
    ("*", "motion", "--input"),
    ("*", "channel", "--channels"),
    ("*", "target", "--target"),
    ("*", "free", "--free"),
    ("*", "designs", "--designs"),
    ("*", "constraint", "--constraint"),
    ("*", "condition", "--condition"),
    ("*", "weights", "--weights"),
    ("*", "aggregate", "--aggregate"),
    ("*", "method", "--method"),
    ("profile", "length", "--length"),
    ("profile", "dx", "--dx"),
    ("profile", "length/dx", "--length, --dx"),
    ("profile", "width", "--width"),
    ("profile", "height", "--height"),
    ("profile", "at", "--at"),
    ("profile", "amplitude", "--amplitude"),
    ("profile", "wavelength", "--wavelength"),
    ("profile", "wavelength/dx", "--wavelength, --dx"),
    ("profile", "track", "--track"),
    ("*", "class", "--class"),
    ("*", "gd_n0", "--gd-n0"),
    ("*", "waviness", "--waviness"),
    ("*", "n_min", "--n-min"),
    ("*", "n_max", "--n-max"),
    ("*", "spatial_band", "--n-min, --n-max"),
    ("*", "tracks", "--tracks"),
    ("*", "curve", "--curve"),
    ("*", "tau", "--tau"),
    ("*", "stevens", "--stevens"),
    ("*", "sex", "--sex"),
    ("*", "start_age", "--age-start"),
    ("*", "years", "--years"),
    ("*", "days_per_year", "--days-per-year"),
    ("*", "daily_exposure", "--daily-exposure-s"),
    ("*", "exposure_span", "--age-start, --years"),
];

/// The flag an error of the library is about, while `command` runs.
fn flag_of(command: &str, e: &anyhow::Error) -> Option<&'static str> {
    flag_of_key(command, setting_key(e)?)
}

/// The flag of the library key `key`, while `command` runs.
fn flag_of_key(command: &str, key: &str) -> Option<&'static str> {
    FLAGS.iter().find(|(c, k, _)| (*c == "*" || *c == command) && *k == key).map(|r| r.2)
}

/// The library setting `e` is about: each layer's error says it typed ([`ride::Error`], the
/// time domain's, the random road's, the optimiser's, a study's), and a perception-layer error
/// the CLI passes straight through (with context) says its own.
fn setting_key(e: &anyhow::Error) -> Option<&'static str> {
    use ride::{OptimizeError, SpectralError, StudyError, TimeError};
    if let Some(l) = e.downcast_ref::<ride::Error>() {
        return l.setting_key();
    }
    if let Some(l) = e.downcast_ref::<TimeError>() {
        return l.setting_key();
    }
    if let Some(l) = e.downcast_ref::<SpectralError>() {
        return l.setting_key();
    }
    if let Some(l) = e.downcast_ref::<OptimizeError>() {
        return l.setting_key();
    }
    if let Some(l) = e.downcast_ref::<StudyError>() {
        return l.setting_key();
    }
    e.downcast_ref::<ride_psycho::PsychoError>()?.setting_key()
}

/// `e` as a usage error of its flag where the table has one; unchanged otherwise (and when it
/// already is a usage error).
pub fn with_flag(command: &str, e: anyhow::Error) -> anyhow::Error {
    if e.chain().any(|c| c.downcast_ref::<Usage>().is_some()) {
        return e;
    }
    let flag = flag_of(command, &e);
    match flag {
        Some(flag) => Usage(format!("{flag}: {e:#}")).into(),
        None => e,
    }
}

/// Whether `e` is a Stevens prediction refused outside the fitted frequencies, where the
/// `--extrapolate` flag would predict (flagged).
pub fn needs_extrapolation(e: &ride::Error) -> bool {
    matches!(e, ride::Error::Rating { reason: ride_psycho::PsychoError::Extrapolation { .. }, .. })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_flag_follows_the_key_and_never_the_message() {
        // the same key with any message maps to the same flag; a message that mentions a
        // flag's setting but carries no key maps to none
        for expected in ["anything", "speed", "metric `x`"] {
            let e: anyhow::Error = ride::Error::setting("speed", -1, expected).into();
            assert_eq!(flag_of("simulate", &e), Some("--speed"));
        }
        let e: anyhow::Error = ride::Error::NotFinite { what: "speed = -1".into() }.into();
        assert_eq!(flag_of("simulate", &e), None);
        // per-command rows come before the general ones
        let metric: anyhow::Error = ride::Error::unknown("metric", "x", ["a"]).into();
        assert_eq!(flag_of("sweep", &metric), Some("--reduce"));
        assert_eq!(flag_of("optimize", &metric), Some("--objective, --constraint"));
        let o: anyhow::Error =
            ride::Error::Override { spec: "a=1".into(), message: "m".into() }.into();
        assert_eq!(flag_of("sweep", &o), Some("--param"));
        assert_eq!(flag_of("frf", &o), Some("--set"));
        // a layer's own error keeps the key of the core error it wraps, and its own failures
        // carry none
        let wrapped: anyhow::Error = ride::OptimizeError::from(ride::Error::Override {
            spec: "a=1".into(),
            message: "m".into(),
        })
        .into();
        assert_eq!(flag_of("optimize", &wrapped), Some("--free"));
        let time: anyhow::Error =
            ride::StudyError::from(ride::TimeError::from(ride::Error::setting("speed", 0, "> 0")))
                .into();
        assert_eq!(flag_of("simulate", &time), Some("--speed"));
        let own: anyhow::Error =
            ride::TimeError::Integration { time_s: 1.0, value: f64::NAN }.into();
        assert_eq!(flag_of("simulate", &own), None);
    }

    #[test]
    fn every_row_is_reachable() {
        // a row behind an earlier `*` row with the same key would never match
        for (i, (c, k, _)) in FLAGS.iter().enumerate() {
            let shadowed = FLAGS[..i].iter().any(|(c0, k0, _)| *c0 == "*" && k0 == k);
            assert!(!shadowed, "row {i} ({c}, {k}) is shadowed by an earlier `*` row");
        }
    }

    #[test]
    fn a_mapped_error_is_a_usage_error_naming_its_flag() {
        let e = with_flag("frf", ride::Error::setting("f_min", -1, "> 0 Hz").into());
        assert!(e.downcast_ref::<Usage>().is_some());
        assert!(e.to_string().starts_with("--f-min: f_min = -1"), "{e}");
        let file = ride::Error::File { path: "v.toml".into(), message: "speed".into() };
        assert!(with_flag("frf", file.into()).downcast_ref::<Usage>().is_none());
    }
}
