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
//! # or several named roads instead, each metric reported as METRIC@NAME:
//! # [[study.condition]]
//! # name = "town"
//! # class = "C"
//! # speed = 12.0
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
//!
//! A tolerance study draws seeded samples of some keys around the baseline instead of listing
//! variants ([`monte_carlo`]):
//!
//! ```toml
//! [study.monte_carlo]
//! samples = 1000
//! seed = 1
//!
//! [[study.tolerance]]
//! key = "front.damping"
//! distribution = "normal"                       # normal, uniform or lognormal
//! sd = 0.05                                     # 5 % of the nominal value (relative = true)
//!
//! [[study.tolerance]]
//! key = "seat.mount_stiffness"
//! distribution = "uniform"
//! range = 0.2                                   # ± 20 %
//! ```
//!
//! Each sample gets the peak and mean DCI and the study's road metrics; the output reports each
//! metric's distribution and its sensitivity to each key. Any study runs whole or as the K-th of
//! N shards, which [`shard::merge`] puts back together.

mod error;
mod file;
pub mod monte_carlo;
pub mod shard;
pub mod summary;
pub mod sweep;
pub mod time_domain;

pub use error::{Outcome, StudyError};
pub use file::{MAX_SAMPLES, RoadMetrics};
use file::{
    check_metric_names, check_variants, factorial, monte_carlo_plan, named_variants, parse_file,
    road_metrics,
};
pub use monte_carlo::{Distribution, MetricStats, MonteCarlo, Tolerance};
pub use shard::{Shard, StudyInfo, StudyOutput, merge};
pub use summary::{KEY_UNIT, Summary};

use rayon::prelude::*;
use ride_core::Error;
use ride_core::Result;
use ride_core::grid::{FrequencyGrid, Spacing};
use ride_core::pipeline::{Curve, Settings, predict_patterns};
use ride_core::vehicle::{Override, VehicleDoc};
use ride_psycho::stevens::{Motion, StevensModel};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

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
    /// Random-road metrics reported per variant, and the roads they are computed on.
    pub metrics: Option<RoadMetrics>,
    /// The sampling of a tolerance study: its samples are drawn around the baseline (the only
    /// variant).
    pub monte_carlo: Option<MonteCarlo>,
    /// The time-domain run each variant or sample makes, for `[study.simulate]`.
    pub time_domain: Option<time_domain::TimeDomain>,
    /// What describes the study's output.
    pub info: StudyInfo,
}

/// A tolerance study's sample.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SampleResult {
    /// Its index, 0-based.
    pub index: usize,
    /// The value of each toleranced key, in the plan's order.
    pub values: Vec<f64>,
    /// `peak_dci`, `mean_dci` and the study's road metrics, by name.
    pub metrics: BTreeMap<String, f64>,
}

/// A variant's result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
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
        let (text, f) = parse_file(path)?;
        let dir = path.parent().unwrap_or(Path::new("."));
        let vehicle_path = dir.join(&f.study.vehicle);
        let vehicle = VehicleDoc::read(&vehicle_path)?;
        let stevens_path = dir.join(&f.study.stevens);
        let stevens = ride_core::perception::read_model(&stevens_path)?;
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
        let monte_carlo = monte_carlo_plan(path, &f, &vehicle, &base)?;
        let time_domain = match &f.study.simulate {
            Some(spec) => {
                let mut d = vehicle.clone();
                for x in &base {
                    d.set(x)?;
                }
                Some(time_domain::TimeDomain::new(path, spec, &d.build()?)?)
            }
            None => None,
        };
        let mut texts =
            vec![text, ride_core::read_text(&vehicle_path)?, ride_core::read_text(&stevens_path)?];
        if let Some(td) = &time_domain {
            texts.push(ride_core::read_text(&td.profile_path)?);
        }
        let mut metric_names: Vec<String> = metrics.iter().flat_map(RoadMetrics::names).collect();
        metric_names.extend(time_domain.iter().flat_map(|t| t.metrics.iter().cloned()));
        check_metric_names(path, &metric_names, monte_carlo.is_some())?;
        let info = StudyInfo {
            study: path.into(),
            input: input.to_string(),
            stevens: stevens_path.clone(),
            monte_carlo: monte_carlo.clone(),
            metrics: metric_names,
            variants: variants.len(),
            fingerprint: shard::fingerprint(&texts.iter().map(String::as_str).collect::<Vec<_>>()),
        };
        let st = Self {
            vehicle,
            stevens_path,
            stevens,
            input,
            settings,
            variants,
            metrics,
            monte_carlo,
            time_domain,
            info,
        };
        if let Some(rm) = &st.metrics {
            // every metric name is checked on the baseline before the run
            rm.evaluate(&st.vehicle.build()?)
                .map_err(|e| study_err(path, format!("study.metrics: {e}")))?;
        }
        Ok(st)
    }

    /// How many evaluations the whole study makes: its variants, and its samples.
    pub fn evaluations(&self) -> usize {
        self.variants.len() + self.monte_carlo.as_ref().map_or(0, |m| m.samples)
    }

    /// Runs one shard of the study ([`Shard::WHOLE`] for all of it): its slice of the variants,
    /// or of a tolerance study's samples, in parallel, calling `progress` once per finished
    /// evaluation. The baseline is computed in every shard of a variant study, as each variant
    /// is compared with it.
    ///
    /// # Errors
    /// Any error of a variant's or a sample's prediction; a sample's error names its values.
    pub fn run(&self, shard: Shard, progress: &(dyn Fn() + Sync)) -> Outcome<StudyOutput> {
        let mut out =
            StudyOutput { info: self.info.clone(), shard, variants: vec![], samples: vec![] };
        match &self.monte_carlo {
            None => out.variants = self.run_variants(shard.range(self.variants.len()), progress)?,
            Some(mc) => {
                if shard.index == 1 {
                    out.variants = self.run_variants(0..1, progress)?;
                }
                out.samples = shard
                    .range(mc.samples)
                    .into_par_iter()
                    .map(|i| {
                        let s = self.run_sample(mc, i);
                        progress();
                        s
                    })
                    .collect::<Result<_>>()?;
            }
        }
        Ok(out)
    }

    /// The variants with indices in `range`, compared with the baseline.
    fn run_variants(
        &self,
        range: std::ops::Range<usize>,
        progress: &(dyn Fn() + Sync),
    ) -> Outcome<Vec<VariantResult>> {
        let base = self.evaluate(&self.variants[0].1)?.0;
        let curves: Vec<_> = self.variants[range]
            .par_iter()
            .map(|(name, o)| {
                let (curve, metrics) = self.evaluate(o)?;
                progress();
                Ok((name, o, curve, metrics))
            })
            .collect::<Outcome<_>>()?;
        Ok(curves
            .into_iter()
            .map(|(name, o, curve, metrics)| VariantResult {
                peak_dci: curve.peak_dci(),
                mean_dci: curve.mean_dci(),
                better_than_baseline_hz: better_bands(&curve, &base),
                name: name.clone(),
                overrides: o.iter().map(|x| format!("{}={}", x.key, x.value)).collect(),
                curve,
                metrics,
            })
            .collect())
    }

    /// Sample `index` of a tolerance study: its values set on top of the baseline's overrides.
    fn run_sample(&self, mc: &MonteCarlo, index: usize) -> Result<SampleResult> {
        let values = mc.sample(index);
        let mut o = self.variants[0].1.clone();
        for (t, v) in mc.tolerances.iter().zip(&values) {
            o.retain(|x| x.key != t.key);
            o.push(t.set(*v));
        }
        let (curve, mut metrics) = self.evaluate(&o).map_err(|e| {
            let vals: Vec<String> = o.iter().map(|x| format!("{}={}", x.key, x.value)).collect();
            Error::Override {
                spec: format!("sample {index} ({})", vals.join(", ")),
                message: e.to_string(),
            }
        })?;
        metrics.insert("peak_dci".into(), curve.peak_dci());
        metrics.insert("mean_dci".into(), curve.mean_dci());
        Ok(SampleResult { index, values, metrics })
    }

    /// One design's DCI curve and road metrics.
    fn evaluate(&self, o: &[Override]) -> Outcome<(Curve, BTreeMap<String, f64>)> {
        let mut d = self.vehicle.clone();
        for x in o {
            d.set(x)?;
        }
        let v = d.build()?;
        let c = predict_patterns(&v, &[self.input], &self.stevens, &self.settings)?.remove(0);
        let mut m = BTreeMap::new();
        if let Some(rm) = &self.metrics {
            m.extend(rm.evaluate(&v)?);
        }
        if let Some(td) = &self.time_domain {
            m.extend(td.metrics(&v)?);
        }
        Ok((c, m))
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
