//! Parametric studies: named variants, one-factor sweeps and full-factorial grids of any numeric
//! vehicle parameter, each predicted through the pipeline and summarised.
//!
//! A study file (TOML):
//!
//! ```toml
//! [study]
//! vehicle = "../vehicles/full-vehicle.toml"    # relative to the study file
//! stevens = "../stevens/synthetic-params.csv"   # fitted-parameter file
//! input = "heave"                               # heave, pitch or roll
//! velocity = 0.05                               # m/s (optional, default 0.05)
//! f_min = 1.0                                   # Hz
//! f_max = 15.0                                  # Hz
//! points = 281
//! metrics = ["suspension_travel_rms.max", "tyre_load_ratio.max"]   # optional, with [study.road]
//!
//! [study.road]                                  # random-road metrics per variant (optional)
//! class = "C"                                   # ISO 8608 class
//! speed = 20.0                                  # m/s
//!
//! [[variant]]                                   # the first variant is the baseline
//! name = "baseline"
//!
//! [[variant]]
//! name = "soft_seat"
//! scale = { "seat.mount_stiffness" = 0.2 }      # multiply the file's value
//! set = { "seat.mount_damping" = 525.0 }        # or set it
//!
//! [[factor]]                                    # one factor: a sweep; several: every combination
//! key = "front.damping"
//! values = [2000.0, 3000.0, 4000.0]
//! ```
//!
//! Every variant gets its DCI and acceleration curves and three summary measures: the peak DCI,
//! the frequency-averaged DCI, and the frequencies where it beats (is below) the baseline. Both
//! views matter: the paper's point is that the average hides resonances.

use crate::grid::{FrequencyGrid, Spacing};
use crate::metrics::Metric;
use crate::pipeline::{Curve, Settings, predict_patterns};
use crate::random_road::{RoadSettings, RoadSpec};
use crate::vehicle::{Override, VehicleDoc};
use crate::{Error, Result};
use rayon::prelude::*;
use ride_psycho::stevens::{Motion, StevensModel};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct StudyHeader {
    vehicle: PathBuf,
    stevens: PathBuf,
    #[serde(default = "default_input")]
    input: String,
    #[serde(default = "default_velocity")]
    velocity: f64,
    f_min: f64,
    f_max: f64,
    points: usize,
    #[serde(default)]
    extrapolate: bool,
    /// Random-road metrics to report per variant (`ride::metrics`).
    #[serde(default)]
    metrics: Vec<String>,
    /// The road of those metrics.
    #[serde(default)]
    road: Option<RoadSpec>,
}

fn default_input() -> String {
    "heave".into()
}
fn default_velocity() -> f64 {
    crate::pipeline::DEFAULT_VELOCITY
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct VariantSpec {
    name: String,
    #[serde(default)]
    set: BTreeMap<String, f64>,
    #[serde(default)]
    scale: BTreeMap<String, f64>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct FactorSpec {
    key: String,
    values: Vec<f64>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct StudyFile {
    study: StudyHeader,
    #[serde(default)]
    variant: Vec<VariantSpec>,
    #[serde(default)]
    factor: Vec<FactorSpec>,
}

/// A checked study: the base vehicle document, the perception model and the variants.
#[derive(Debug, Clone)]
pub struct Study {
    /// The base vehicle file.
    pub vehicle: VehicleDoc,
    /// The fitted-parameter file it uses.
    pub stevens_path: PathBuf,
    /// The perception model.
    pub stevens: StevensModel,
    /// The input pattern.
    pub input: Motion,
    /// Prediction settings.
    pub settings: Settings,
    /// (name, overrides), baseline first.
    pub variants: Vec<(String, Vec<Override>)>,
    /// Random-road metrics reported per variant, and the road they are computed on.
    pub metrics: Option<(Vec<Metric>, RoadSettings)>,
}

/// A variant's result.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct VariantResult {
    /// Its name.
    pub name: String,
    /// The overrides that define it, `key=value`.
    pub overrides: Vec<String>,
    /// DCI and acceleration per frequency.
    pub curve: Curve,
    /// Largest raw DCI.
    pub peak_dci: f64,
    /// Frequency-averaged raw DCI.
    pub mean_dci: f64,
    /// Frequency ranges [from, to] (Hz) where its raw DCI is below the baseline's.
    pub better_than_baseline_hz: Vec<[f64; 2]>,
    /// The study's random-road metrics, by name.
    pub metrics: BTreeMap<String, f64>,
}

fn study_err(path: &Path, m: impl Into<String>) -> Error {
    Error::File { path: path.into(), message: m.into() }
}

impl Study {
    /// Reads and checks a study file: every key, every parameter path (each variant is built
    /// once), the Stevens file and the grid.
    ///
    /// # Errors
    /// [`Error::File`] naming the study file and key for an unknown or missing key or a bad
    /// value, and any error of the files it names.
    pub fn read(path: &Path) -> Result<Self> {
        let f = parse_file(path)?;
        let dir = path.parent().unwrap_or(Path::new("."));
        let vehicle = VehicleDoc::read(&dir.join(&f.study.vehicle))?;
        let stevens_path = dir.join(&f.study.stevens);
        let stevens = crate::perception::read_model(&stevens_path)?;
        let input: Motion =
            f.study.input.parse().map_err(|e| study_err(path, format!("study.input: {e}")))?;
        let grid =
            FrequencyGrid::new(f.study.f_min, f.study.f_max, f.study.points, Spacing::Linear)
                .map_err(|e| study_err(path, format!("study: {e}")))?;
        if !(f.study.velocity.is_finite() && f.study.velocity > 0.0) {
            return Err(study_err(
                path,
                format!("study.velocity = {}: expected a finite value > 0 m/s", f.study.velocity),
            ));
        }
        let settings = Settings {
            velocity: f.study.velocity,
            extrapolate: f.study.extrapolate,
            ..Settings::new(grid)
        };
        let metrics = road_metrics(path, &f.study)?;
        let mut variants = named_variants(path, &f.variant, &vehicle)?;
        let base = variants[0].1.clone();
        variants.extend(factorial(path, &f.factor, &base)?);
        check_variants(path, &vehicle, &variants)?;
        let st = Self { vehicle, stevens_path, stevens, input, settings, variants, metrics };
        if let Some((names, road)) = &st.metrics {
            // every metric name is checked on the baseline before the run
            let r = crate::random_road::road_metrics(&st.vehicle.build()?, road)
                .map_err(|e| study_err(path, format!("study.road: {e}")))?;
            for n in names {
                n.of_road(&r).map_err(|e| study_err(path, format!("study.metrics: {e}")))?;
            }
        }
        Ok(st)
    }

    /// Runs every variant, in parallel over variants (and over frequencies inside each), calling
    /// `progress` once per finished variant.
    ///
    /// # Errors
    /// Any error of a variant's prediction.
    pub fn run(&self, progress: &(dyn Fn() + Sync)) -> Result<Vec<VariantResult>> {
        #[allow(clippy::type_complexity)]
        let curves: Vec<(String, Vec<String>, Curve, BTreeMap<String, f64>)> = self
            .variants
            .par_iter()
            .map(|(name, o)| {
                let mut d = self.vehicle.clone();
                for x in o {
                    d.set(x)?;
                }
                let v = d.build()?;
                let c =
                    predict_patterns(&v, &[self.input], &self.stevens, &self.settings)?.remove(0);
                let mut m = BTreeMap::new();
                if let Some((names, road)) = &self.metrics {
                    let r = crate::random_road::road_metrics(&v, road)?;
                    for n in names {
                        m.insert(n.to_string(), n.of_road(&r)?);
                    }
                }
                progress();
                Ok((
                    name.clone(),
                    o.iter().map(|x| format!("{}={}", x.key, x.value)).collect(),
                    c,
                    m,
                ))
            })
            .collect::<Result<_>>()?;
        let base = curves[0].2.clone();
        Ok(curves
            .into_iter()
            .map(|(name, overrides, curve, metrics)| {
                let better = better_bands(&curve, &base);
                VariantResult {
                    peak_dci: curve.peak_dci(),
                    mean_dci: curve.mean_dci(),
                    better_than_baseline_hz: better,
                    name,
                    overrides,
                    curve,
                    metrics,
                }
            })
            .collect())
    }
}

/// Reads and deserialises a study file, naming the key of any error.
fn parse_file(path: &Path) -> Result<StudyFile> {
    let text = crate::read_text(path)?;
    let table: toml::Table =
        toml::from_str(&text).map_err(|e| study_err(path, crate::toml_error(&text, &e)))?;
    serde_path_to_error::deserialize(toml::Value::Table(table)).map_err(|e| {
        let p = e.path().to_string();
        let inner = e.into_inner().to_string();
        study_err(path, format!("key `{p}`: {}", inner.lines().next().unwrap_or("")))
    })
}

/// The `[[variant]]` tables as overrides, baseline first (a plain baseline if there are none).
fn named_variants(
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
fn factorial(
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
fn check_variants(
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

/// The metrics of `[study]` and their road, checked.
fn road_metrics(path: &Path, h: &StudyHeader) -> Result<Option<(Vec<Metric>, RoadSettings)>> {
    match (&h.road, h.metrics.is_empty()) {
        (None, true) => Ok(None),
        (None, false) => {
            Err(study_err(path, "study.metrics needs a [study.road] table (class, speed)"))
        }
        (Some(_), true) => {
            Err(study_err(path, "[study.road] without study.metrics: name the metrics to report"))
        }
        (Some(r), false) => {
            let road = r.check().map_err(|e| study_err(path, format!("study.road.{e}")))?;
            let metrics = h
                .metrics
                .iter()
                .map(|m| m.parse().map_err(|e| study_err(path, format!("study.metrics: {e}"))))
                .collect::<Result<_>>()?;
            Ok(Some((metrics, road)))
        }
    }
}

/// The most variants a study may hold (named variants plus factor combinations).
pub const MAX_VARIANTS: usize = 10_000;

/// Frequency ranges where `c` has a lower raw DCI than `base` (same grid).
fn better_bands(c: &Curve, base: &Curve) -> Vec<[f64; 2]> {
    let mut out = vec![];
    let mut start: Option<f64> = None;
    let mut last = 0.0;
    for (p, b) in c.points.iter().zip(&base.points) {
        let better = p.dci.raw < b.dci.raw * (1.0 - 1e-12);
        match (better, start) {
            (true, None) => start = Some(p.freq_hz),
            (false, Some(s)) => {
                out.push([s, last]);
                start = None;
            }
            _ => {}
        }
        last = p.freq_hz;
    }
    if let Some(s) = start {
        out.push([s, last]);
    }
    out
}
