//! The per-variant summary of a study's output, as `ride study --summary` writes it and
//! `ride.Study.run` returns it.

use super::monte_carlo::{MetricStats, MonteCarlo};
use super::{StudyOutput, VariantResult};
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// The unit of a vehicle-file key.
pub const KEY_UNIT: &str = "SI, the vehicle file's unit (docs/model.md)";

/// A variant in the summary: its result without the per-frequency curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VariantSummary {
    /// Its name.
    pub name: String,
    /// Its overrides, `key=value`.
    pub overrides: Vec<String>,
    /// Largest raw DCI.
    pub peak_dci: f64,
    /// Frequency-averaged raw DCI.
    pub mean_dci: f64,
    /// Frequency ranges [from, to] (Hz) where its raw DCI is below the baseline's.
    pub better_than_baseline_hz: Vec<[f64; 2]>,
    /// The study's random-road metrics, by name.
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub metrics: BTreeMap<String, f64>,
}

impl From<&VariantResult> for VariantSummary {
    fn from(r: &VariantResult) -> Self {
        Self {
            name: r.name.clone(),
            overrides: r.overrides.clone(),
            peak_dci: r.peak_dci,
            mean_dci: r.mean_dci,
            better_than_baseline_hz: r.better_than_baseline_hz.clone(),
            metrics: r.metrics.clone(),
        }
    }
}

/// A tolerance study's part of the summary.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MonteCarloSummary {
    /// The plan: samples, seed, and each key's nominal value, distribution and absolute spread.
    #[serde(flatten)]
    pub plan: MonteCarlo,
    /// Each metric's statistics over the samples.
    pub statistics: BTreeMap<String, MetricStats>,
}

/// The summary of a study's output.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// The study file.
    pub study: PathBuf,
    /// The input pattern.
    pub input: String,
    /// The fitted-parameter file.
    pub stevens: PathBuf,
    /// Each variant (a tolerance study's baseline).
    pub variants: Vec<VariantSummary>,
    /// A tolerance study's plan and statistics.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub monte_carlo: Option<MonteCarloSummary>,
    /// The unit of each value.
    pub units: BTreeMap<String, String>,
}

impl StudyOutput {
    /// The summary of a complete output (a whole run or a merge).
    pub fn summary(&self) -> Summary {
        let mut units: BTreeMap<String, String> = [
            ("peak_dci", ride_core::metrics::DCI_SCALE),
            ("mean_dci", ride_core::metrics::DCI_SCALE),
            ("better_than_baseline_hz", "Hz"),
            ("overrides", KEY_UNIT),
        ]
        .into_iter()
        .map(|(k, u)| (k.to_string(), u.to_string()))
        .collect();
        for m in &self.info.metrics {
            let unit =
                ride_core::metrics::unit_of(m).unwrap_or_else(|| super::time_domain::unit(m));
            units.insert(format!("metrics.{m}"), unit.into());
        }
        let monte_carlo = self.info.monte_carlo.as_ref().map(|plan| {
            units.insert("monte_carlo.tolerances.nominal".into(), KEY_UNIT.into());
            units.insert("monte_carlo.tolerances.spread".into(), KEY_UNIT.into());
            units.insert(
                "monte_carlo.statistics".into(),
                "each metric's unit; src and r2 are 1".into(),
            );
            MonteCarloSummary {
                plan: plan.clone(),
                statistics: self.statistics().unwrap_or_default(),
            }
        });
        Summary {
            study: self.info.study.clone(),
            input: self.info.input.clone(),
            stevens: self.info.stevens.clone(),
            variants: self.variants.iter().map(VariantSummary::from).collect(),
            monte_carlo,
            units,
        }
    }
}
