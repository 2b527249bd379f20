//! A study's time-domain metrics: each variant or sample driven over one road profile, in
//! constant memory, and reduced to values of the run's summary.
//!
//! A metric is a dotted path into the summary `ride simulate --format json` prints:
//! `seat_accel.a_w`, `seat_accel.vdv`, `suspension_travel_max_abs.fl`,
//! `wheel_lift.fl.time_lifted_s`, `iso2631_5.s_ed`. A last segment `max` over a table of
//! corners takes its largest value (`tyre_force_max_abs.max`, `wheel_lift.max.fraction`).

use ride_core::Error;
use ride_core::Result;
use ride_core::vehicle::Vehicle;
use ride_model::SiUnit;
use ride_time::{Profile, SimSettings, SimSummary, Summary, prepare, stream};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// `[study.simulate]` as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SimulateSpec {
    /// The road profile (CSV, as `ride simulate --profile` reads), relative to the study file.
    profile: PathBuf,
    /// Speed, m/s.
    speed: f64,
    /// Time step, s.
    #[serde(default = "default_dt")]
    dt: f64,
    /// Duration, s (default: until the rear axle leaves the profile).
    duration: Option<f64>,
    /// Keep the bilateral linear tyre.
    #[serde(default)]
    linear_tyre: bool,
    /// The metrics, paths into the run's summary.
    metrics: Vec<String>,
}

fn default_dt() -> f64 {
    SimSettings::DEFAULT_DT
}

/// A study's time-domain run, checked.
#[derive(Debug, Clone)]
pub struct TimeDomain {
    /// The road profile.
    pub profile: Profile,
    /// The profile's file.
    pub profile_path: PathBuf,
    /// Speed, step, duration and tyre.
    pub settings: SimSettings,
    /// The metrics reported, paths into the summary (module docs).
    pub metrics: Vec<String>,
}

impl TimeDomain {
    /// Reads the profile and checks the settings and every metric on `baseline`'s run.
    pub(super) fn new(study: &Path, spec: &SimulateSpec, baseline: &Vehicle) -> Result<Self> {
        let dir = study.parent().unwrap_or(Path::new("."));
        let profile_path = dir.join(&spec.profile);
        let profile = ride_time::read_profile(&profile_path)?;
        let settings = SimSettings {
            linear_tyre: spec.linear_tyre,
            ..SimSettings::new(spec.speed, spec.dt, spec.duration)
        };
        if spec.metrics.is_empty() {
            return Err(Error::File {
                path: study.into(),
                message: "study.simulate.metrics is empty: name the summary values to report"
                    .into(),
            });
        }
        let td = Self { profile, profile_path, settings, metrics: spec.metrics.clone() };
        let s = td.summary(baseline).map_err(|e| Error::File {
            path: study.into(),
            message: format!("study.simulate: {e}"),
        })?;
        let v = summary_value(&s)?;
        for m in &td.metrics {
            lookup(&v, m).map_err(|e| Error::File {
                path: study.into(),
                message: format!("study.simulate.metrics: {e}"),
            })?;
        }
        Ok(td)
    }

    /// The run's summary for `vehicle`, streamed in constant memory.
    fn summary(&self, vehicle: &Vehicle) -> ride_time::Result<SimSummary> {
        let run = prepare(vehicle, &self.profile, &self.settings)?;
        let mut sum = Summary::new(run.channels(), run.dt(), false)?;
        stream(&run, &mut |t, _, c| {
            sum.push(t, c);
            Ok(())
        })?;
        Ok(sum.finish(None)?)
    }

    /// The metrics of `vehicle`'s run, by name.
    pub(super) fn metrics(&self, vehicle: &Vehicle) -> crate::Outcome<Vec<(String, f64)>> {
        let v = summary_value(&self.summary(vehicle)?)?;
        self.metrics
            .iter()
            .map(|m| {
                let x = lookup(&v, m).map_err(|_| {
                    Error::setting("study.simulate.metrics", m, "a number of every run's summary")
                })?;
                Ok((m.clone(), x))
            })
            .collect()
    }
}

/// The summary as a tree of values, as it serialises.
fn summary_value(s: &SimSummary) -> Result<toml::Value> {
    toml::Value::try_from(s).map_err(|e| {
        Error::setting("study.simulate", "the run's summary", format!("a readable summary ({e})"))
    })
}

/// The number at dotted `path`, `max` taking the largest of a table's numbers (or of a field
/// across a table of tables, when a segment follows).
fn lookup(v: &toml::Value, path: &str) -> std::result::Result<f64, String> {
    let parts: Vec<&str> = path.split('.').collect();
    at(v, &parts).ok_or_else(|| {
        let keys = |t: &toml::Value| {
            t.as_table().map(|t| t.keys().cloned().collect::<Vec<_>>().join(", ")).unwrap_or_default()
        };
        format!(
            "`{path}` is not a number of the run's summary (the JSON summary of a simulation); its top-level keys are {}",
            keys(v)
        )
    })
}

fn at(v: &toml::Value, parts: &[&str]) -> Option<f64> {
    let Some((first, rest)) = parts.split_first() else {
        return match v {
            toml::Value::Float(f) => Some(*f),
            toml::Value::Integer(i) => Some(*i as f64),
            _ => None,
        };
    };
    let t = v.as_table()?;
    match t.get(*first) {
        Some(next) => at(next, rest),
        None if *first == "max" => {
            let vals: Vec<f64> = t.values().map(|x| at(x, rest)).collect::<Option<_>>()?;
            vals.into_iter().reduce(f64::max)
        }
        None => None,
    }
}

/// The unit of a time-domain metric, from its path.
pub fn unit(path: &str) -> &'static str {
    let last = path.rsplit('.').next().unwrap_or(path);
    match last {
        "vdv" => SiUnit::MetrePerSecondToOnePointSevenFive.symbol(),
        "msdv" => SiUnit::MetrePerSecondToOnePointFive.symbol(),
        "crest_factor" | "fraction" | "events" => SiUnit::One.symbol(),
        "s_d" | "s_ed" | "r" => "MPa (ISO 2631-5)",
        l if l.ends_with("_s") => SiUnit::Second.symbol(),
        _ if path.starts_with("seat_effective") => SiUnit::Percent.symbol(),
        _ if path.contains("accel") || path.starts_with("iso2631_5") => {
            SiUnit::MetrePerSecondSquared.symbol()
        }
        _ if path.starts_with("suspension_travel") => SiUnit::Metre.symbol(),
        _ if path.contains("force") => SiUnit::Newton.symbol(),
        _ => "see docs/model.md",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_reach_numbers_and_max_takes_the_largest() {
        let v: toml::Value = toml::from_str(
            "[seat_accel]\na_w = 1.5\n[travel]\nfl = 0.02\nrr = 0.03\n[lift.fl]\nt = 1.0\n[lift.rr]\nt = 2.0\n",
        )
        .unwrap();
        assert_eq!(lookup(&v, "seat_accel.a_w"), Ok(1.5));
        assert_eq!(lookup(&v, "travel.max"), Ok(0.03));
        assert_eq!(lookup(&v, "lift.max.t"), Ok(2.0));
        assert!(
            lookup(&v, "seat_accel")
                .unwrap_err()
                .contains("top-level keys are lift, seat_accel, travel")
        );
        assert!(lookup(&v, "seat_accel.peak").is_err());
        assert_eq!(unit("seat_accel.vdv"), "m/s^1.75");
        assert_eq!(unit("wheel_lift.fl.time_lifted_s"), "s");
        assert_eq!(unit("tyre_force_max_abs.max"), "N");
    }
}
