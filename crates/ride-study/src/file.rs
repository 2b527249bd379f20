//! Reading a study file: its tables as written, and their checks into variants, metrics and a
//! tolerance plan.

use super::{Distribution, MAX_VARIANTS, MonteCarlo, Tolerance, study_err, time_domain};
use ride_core::Result;
use ride_core::metrics::Metric;
use ride_core::vehicle::{Override, VehicleDoc, as_number};
use ride_spectral::RoadMetric;
use ride_spectral::{RoadSettings, RoadSpec};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct StudyHeader {
    pub(super) vehicle: PathBuf,
    pub(super) stevens: PathBuf,
    #[serde(default = "default_input")]
    pub(super) input: String,
    #[serde(default = "default_velocity")]
    pub(super) velocity: f64,
    pub(super) f_min: f64,
    pub(super) f_max: f64,
    pub(super) points: usize,
    #[serde(default)]
    pub(super) extrapolate: bool,
    /// Random-road metrics to report per variant (`ride::metrics`).
    #[serde(default)]
    pub(super) metrics: Vec<String>,
    /// The road of those metrics.
    #[serde(default)]
    pub(super) road: Option<RoadSpec>,
    /// Several named roads instead (`[[study.condition]]`: `name` and a road's keys).
    #[serde(default)]
    pub(super) condition: Vec<toml::Table>,
    /// A tolerance study's sampling.
    #[serde(default)]
    pub(super) monte_carlo: Option<MonteCarloSpec>,
    /// A tolerance study's keys.
    #[serde(default)]
    pub(super) tolerance: Vec<ToleranceSpec>,
    /// Time-domain metrics per variant or sample.
    #[serde(default)]
    pub(super) simulate: Option<time_domain::SimulateSpec>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct MonteCarloSpec {
    pub(super) samples: usize,
    pub(super) seed: u64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ToleranceSpec {
    pub(super) key: String,
    pub(super) distribution: String,
    pub(super) sd: Option<f64>,
    pub(super) range: Option<f64>,
    #[serde(default = "default_relative")]
    pub(super) relative: bool,
}

pub(super) fn default_relative() -> bool {
    true
}

pub(super) fn default_input() -> String {
    "heave".into()
}
pub(super) fn default_velocity() -> f64 {
    ride_core::pipeline::DEFAULT_VELOCITY
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct VariantSpec {
    pub(super) name: String,
    #[serde(default)]
    pub(super) set: BTreeMap<String, f64>,
    #[serde(default)]
    pub(super) scale: BTreeMap<String, f64>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct FactorSpec {
    pub(super) key: String,
    pub(super) values: Vec<f64>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct StudyFile {
    pub(super) study: StudyHeader,
    #[serde(default)]
    pub(super) variant: Vec<VariantSpec>,
    #[serde(default)]
    pub(super) factor: Vec<FactorSpec>,
}

/// Refuses a metric named twice, or, in a tolerance study, named as the DCI every sample
/// reports.
pub(super) fn check_metric_names(path: &Path, names: &[String], tolerance: bool) -> Result<()> {
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            return Err(study_err(path, format!("metric `{n}` is named twice")));
        }
        if tolerance && (n == "peak_dci" || n == "mean_dci") {
            return Err(study_err(
                path,
                format!(
                    "study.metrics: `{n}` is also the name of the study grid's DCI each sample reports; leave it out"
                ),
            ));
        }
    }
    Ok(())
}

/// The most samples a tolerance study may draw.
pub const MAX_SAMPLES: usize = 1_000_000;

/// The tolerance plan of `[study.monte_carlo]` and `[[study.tolerance]]`, checked, with each
/// key's nominal value taken from the baseline.
pub(super) fn monte_carlo_plan(
    path: &Path,
    f: &StudyFile,
    vehicle: &VehicleDoc,
    base: &[Override],
) -> Result<Option<MonteCarlo>> {
    let h = &f.study;
    let Some(spec) = &h.monte_carlo else {
        if h.tolerance.is_empty() {
            return Ok(None);
        }
        return Err(study_err(
            path,
            "[[study.tolerance]] without [study.monte_carlo]: give its samples and seed",
        ));
    };
    if h.tolerance.is_empty() {
        return Err(study_err(path, "[study.monte_carlo] needs at least one [[study.tolerance]]"));
    }
    if !f.factor.is_empty() || f.variant.len() > 1 {
        return Err(study_err(
            path,
            "a tolerance study samples around one baseline: it takes at most one [[variant]] and no [[factor]]",
        ));
    }
    if !(2..=MAX_SAMPLES).contains(&spec.samples) {
        return Err(study_err(
            path,
            format!("study.monte_carlo.samples = {}: expected 2 to {MAX_SAMPLES}", spec.samples),
        ));
    }
    let mut tolerances = vec![];
    for (i, t) in h.tolerance.iter().enumerate() {
        let at = format!("study.tolerance[{i}] (key `{}`)", t.key);
        if h.tolerance[..i].iter().any(|u| u.key == t.key) {
            return Err(study_err(path, format!("{at}: the key is toleranced twice")));
        }
        let d: Distribution = t
            .distribution
            .parse()
            .map_err(|e| study_err(path, format!("{at}: distribution {e}")))?;
        let tol =
            tolerance(t, d, vehicle, base).map_err(|e| study_err(path, format!("{at}: {e}")))?;
        tolerances.push(tol);
    }
    Ok(Some(MonteCarlo { samples: spec.samples, seed: spec.seed, tolerances }))
}

/// One tolerance, its nominal value the baseline's: a number, or a table's points scaled by
/// one factor.
fn tolerance(
    t: &ToleranceSpec,
    d: Distribution,
    vehicle: &VehicleDoc,
    base: &[Override],
) -> std::result::Result<Tolerance, String> {
    let set = base.iter().rev().find(|o| o.key == t.key).and_then(|o| as_number(&o.value));
    let number = set.or_else(|| vehicle.number(&t.key));
    if let Some(nominal) = number {
        return Tolerance::new(&t.key, nominal, d, t.sd, t.range, t.relative);
    }
    let Some(points) = vehicle.number_list(&t.key) else {
        return Err(format!(
            "{} holds no number (or table of numbers) there",
            vehicle.path().display()
        ));
    };
    if !t.relative {
        return Err(
            "a table's points are scaled by one factor: give a relative tolerance (relative = true)"
                .into(),
        );
    }
    Tolerance::scaling(&t.key, points, d, t.sd, t.range)
}

/// Reads and deserialises a study file, naming the key of any error.
pub(super) fn parse_file(path: &Path) -> Result<(String, StudyFile)> {
    let text = ride_core::read_text(path)?;
    let table: toml::Table =
        toml::from_str(&text).map_err(|e| study_err(path, ride_core::toml_error(&text, &e)))?;
    let f = serde_path_to_error::deserialize(toml::Value::Table(table)).map_err(|e| {
        let p = e.path().to_string();
        let inner = e.into_inner().to_string();
        study_err(path, format!("key `{p}`: {}", inner.lines().next().unwrap_or("")))
    })?;
    Ok((text, f))
}

/// The `[[variant]]` tables as overrides, baseline first (a plain baseline if there are none).
pub(super) fn named_variants(
    path: &Path,
    specs: &[VariantSpec],
    vehicle: &VehicleDoc,
) -> Result<Vec<(String, Vec<Override>)>> {
    let mut variants = vec![];
    for v in specs {
        if v.name.trim().is_empty() {
            return Err(study_err(path, "variant name `` is empty: give every variant a name"));
        }
        let mut o: Vec<Override> = v.set.iter().map(|(k, x)| Override::number(k, *x)).collect();
        for (k, s) in &v.scale {
            let base = vehicle.number(k).ok_or_else(|| {
                study_err(
                    path,
                    format!(
                        "variant `{}`: scale of `{k}`, which {} does not hold as a number",
                        v.name,
                        vehicle.path().display()
                    ),
                )
            })?;
            o.push(Override::number(k, base * s));
        }
        variants.push((v.name.clone(), o));
    }
    if variants.is_empty() {
        variants.push(("baseline".into(), vec![]));
    }
    Ok(variants)
}

/// Every combination of the `[[factor]]` values, each on top of the baseline's overrides and
/// named `key=value,key=value`. At most [`MAX_VARIANTS`] combinations.
pub(super) fn factorial(
    path: &Path,
    factors: &[FactorSpec],
    base: &[Override],
) -> Result<Vec<(String, Vec<Override>)>> {
    if factors.is_empty() {
        return Ok(vec![]);
    }
    let mut count = 1.0_f64;
    for fac in factors {
        if fac.values.is_empty() {
            return Err(study_err(path, format!("factor `{}` has no values", fac.key)));
        }
        count *= fac.values.len() as f64;
    }
    if count > MAX_VARIANTS as f64 {
        return Err(study_err(
            path,
            format!("the factors make {count:.0} combinations: at most {MAX_VARIANTS}"),
        ));
    }
    let mut combos: Vec<Vec<(String, f64)>> = vec![vec![]];
    for fac in factors {
        combos = combos
            .into_iter()
            .flat_map(|c| {
                fac.values.iter().map(move |v| {
                    let mut c = c.clone();
                    c.push((fac.key.clone(), *v));
                    c
                })
            })
            .collect();
    }
    Ok(combos
        .into_iter()
        .map(|c| {
            let name = c.iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>().join(",");
            let mut o = base.to_vec();
            o.extend(c.into_iter().map(|(k, v)| Override::number(&k, v)));
            (name, o)
        })
        .collect())
}

/// Checks that variant names are unique and that every variant builds.
pub(super) fn check_variants(
    path: &Path,
    vehicle: &VehicleDoc,
    variants: &[(String, Vec<Override>)],
) -> Result<()> {
    let mut seen = std::collections::BTreeSet::new();
    for (name, o) in variants {
        if !seen.insert(name.as_str()) {
            return Err(study_err(path, format!("variant name `{name}` is used twice")));
        }
        let mut d = vehicle.clone();
        for x in o {
            d.set(x).map_err(|e| study_err(path, format!("variant `{name}`: {e}")))?;
        }
        d.build().map_err(|e| study_err(path, format!("variant `{name}`: {e}")))?;
    }
    Ok(())
}

/// The metrics of `[study]` and their roads, checked: `[study.road]` (names as they are) or
/// `[[study.condition]]` tables (each metric reported as `METRIC@NAME`).
pub(super) fn road_metrics(path: &Path, h: &StudyHeader) -> Result<Option<RoadMetrics>> {
    let roads: Vec<(Option<String>, RoadSettings)> = match (&h.road, h.condition.is_empty()) {
        (Some(_), false) => {
            return Err(study_err(
                path,
                "give [study.road] or [[study.condition]] tables, not both",
            ));
        }
        (Some(r), true) => {
            vec![(None, r.check().map_err(|e| study_err(path, format!("study.road.{e}")))?)]
        }
        (None, _) => h
            .condition
            .iter()
            .enumerate()
            .map(|(i, t)| condition(path, i, t))
            .collect::<Result<_>>()?,
    };
    match (roads.is_empty(), h.metrics.is_empty()) {
        (true, true) => Ok(None),
        (true, false) => Err(study_err(
            path,
            "study.metrics needs a [study.road] table (class, speed) or [[study.condition]] tables",
        )),
        (false, true) => {
            Err(study_err(path, "[study.road] without study.metrics: name the metrics to report"))
        }
        (false, false) => {
            let metrics = h
                .metrics
                .iter()
                .map(|m| m.parse().map_err(|e| study_err(path, format!("study.metrics: {e}"))))
                .collect::<Result<_>>()?;
            Ok(Some(RoadMetrics { metrics, roads }))
        }
    }
}

/// `[[study.condition]]` table `i`: its `name` (once, without `@`) and its road.
fn condition(path: &Path, i: usize, t: &toml::Table) -> Result<(Option<String>, RoadSettings)> {
    let at = format!("study.condition[{i}]");
    let mut t = t.clone();
    let name = match t.remove("name") {
        Some(toml::Value::String(n)) if !n.is_empty() && !n.contains('@') => n,
        _ => return Err(study_err(path, format!("{at}.name: a non-empty name without `@`"))),
    };
    let spec: RoadSpec = toml::Value::Table(t)
        .try_into()
        .map_err(|e| study_err(path, format!("{at}: {}", e.message())))?;
    let road = spec.check().map_err(|e| study_err(path, format!("{at}.{e}")))?;
    Ok((Some(name), road))
}

/// The random-road metrics of a study and the roads they are computed on.
#[derive(Debug, Clone)]
pub struct RoadMetrics {
    /// The metrics.
    pub metrics: Vec<Metric>,
    /// The roads: `[study.road]` alone (no name), or each `[[study.condition]]` by name.
    pub roads: Vec<(Option<String>, RoadSettings)>,
}

impl RoadMetrics {
    /// The reported names: each metric, or `METRIC@CONDITION` for each condition.
    pub fn names(&self) -> Vec<String> {
        self.roads
            .iter()
            .flat_map(|(c, _)| {
                self.metrics.iter().map(move |m| match c {
                    Some(c) => format!("{m}@{c}"),
                    None => m.to_string(),
                })
            })
            .collect()
    }

    /// Every reported metric of `v` by name; the design's decomposition is shared by the roads.
    ///
    /// # Errors
    /// As [`ride_spectral::road_rms_each`] and [`Metric::of_rms`].
    pub fn evaluate(&self, v: &ride_core::vehicle::Vehicle) -> Result<Vec<(String, f64)>> {
        let stems = ride_core::metrics::channel_stems(&self.metrics);
        let roads: Vec<RoadSettings> = self.roads.iter().map(|r| r.1.clone()).collect();
        let each = ride_spectral::road_rms_each(v, &roads, Some(&stems))?;
        let mut out = vec![];
        for (name, r) in self.names().chunks(self.metrics.len().max(1)).zip(&each) {
            for (n, m) in name.iter().zip(&self.metrics) {
                out.push((n.clone(), m.of_rms(r)?));
            }
        }
        Ok(out)
    }
}
