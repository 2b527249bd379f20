//! The metrics of a design's vehicle ([`Evaluator`]): the road metrics on one road or several,
//! and `mean_dci` with Stevens parameters.

use super::RoadMetric;
use super::{RoadSettings, Step, road_rms_each, road_rms_tangents};
use ride_core::Error;
use ride_core::Result;
use ride_core::metrics::{Metric, Quantity};
use ride_core::pipeline::{Settings, predict_patterns};
use ride_core::vehicle::Vehicle;
use ride_psycho::stevens::{Motion, StevensModel};

/// Computes metrics of a design's vehicle.
#[derive(Debug, Clone)]
pub struct Evaluator {
    /// The random road of the road metrics.
    pub road: RoadSettings,
    /// Stevens parameters and prediction settings for `mean_dci`, if given.
    pub stevens: Option<(StevensModel, Settings)>,
}

/// The grid `mean_dci` averages the predicted DCI over: 1–15 Hz in 0.25 Hz steps (57
/// frequencies), heave input, at the pipeline's default velocity.
pub const MEAN_DCI_GRID: (f64, f64, usize) = (1.0, 15.0, 57);

impl Evaluator {
    /// Road metrics on `road`, and `mean_dci` with `stevens` on [`MEAN_DCI_GRID`].
    ///
    /// # Errors
    /// None for the fixed grid; the grid's check is kept as a guard.
    pub fn new(road: RoadSettings, stevens: Option<StevensModel>) -> Result<Self> {
        let (lo, hi, n) = MEAN_DCI_GRID;
        let settings = || -> Result<Settings> {
            Ok(Settings::new(ride_core::grid::FrequencyGrid::new(
                lo,
                hi,
                n,
                ride_core::grid::Spacing::Linear,
            )?))
        };
        let stevens = match stevens {
            Some(m) => Some((m, settings()?)),
            None => None,
        };
        Ok(Self { road, stevens })
    }

    /// Checks that every name is a metric this evaluator can compute for `v`.
    ///
    /// # Errors
    /// As [`Evaluator::evaluate`].
    pub fn check(&self, v: &Vehicle, metrics: &[Metric]) -> Result<()> {
        self.evaluate(v, metrics).map(|_| ())
    }

    /// The metrics `names` of vehicle `v`.
    ///
    /// # Errors
    /// [`Error::Unsupported`] for `mean_dci` without Stevens parameters;
    /// [`Error::UnknownName`] for a corner the model does not have; any error of the road
    /// response or the prediction.
    pub fn evaluate(&self, v: &Vehicle, metrics: &[Metric]) -> Result<Vec<f64>> {
        let mut each = self.evaluate_on(v, metrics, std::slice::from_ref(&self.road))?;
        each.pop().ok_or_else(|| Error::NotFinite { what: "a metric".into() })
    }

    /// The metrics `names` of vehicle `v` on each road of `roads` (the design's decomposition
    /// is shared: [`crate::road_rms_each`]); `mean_dci` does not depend on the road.
    ///
    /// # Errors
    /// As [`Evaluator::evaluate`].
    pub fn evaluate_on(
        &self,
        v: &Vehicle,
        metrics: &[Metric],
        roads: &[RoadSettings],
    ) -> Result<Vec<Vec<f64>>> {
        let rms = if metrics.iter().any(|m| m.quantity.is_road()) {
            let stems = ride_core::metrics::channel_stems(metrics);
            road_rms_each(v, roads, Some(&stems))?
        } else {
            vec![]
        };
        let mut dci = None;
        let mut value = |m: &Metric, road: Option<&crate::RoadRms>| match m.quantity {
            Quantity::MeanDci => {
                if let Some(d) = dci {
                    return Ok(d);
                }
                let (model, s) = self.stevens.as_ref().ok_or_else(|| Error::Unsupported {
                    what: format!("metric `{m}`"),
                    needs: "Stevens parameters",
                    key: "metric",
                })?;
                let d = predict_patterns(v, &[Motion::Heave], model, s)?.remove(0).mean_dci();
                dci = Some(d);
                Ok(d)
            }
            _ => match road {
                Some(r) => m.of_rms(r),
                None => Err(Error::unknown("metric", &m.to_string(), Vec::<String>::new())),
            },
        };
        (0..roads.len()).map(|k| metrics.iter().map(|m| value(m, rms.get(k))).collect()).collect()
    }

    /// The road metrics `metrics` of `v` on each road of `roads` (`[road][metric]`), and their
    /// derivatives along each parameter of `steps` (`[parameter][road][metric]`), by
    /// [`road_rms_tangents`]; `None` for a metric that is not a road metric or where that
    /// method does not apply.
    ///
    /// # Errors
    /// As [`Evaluator::evaluate`].
    pub fn slopes_on(
        &self,
        v: &Vehicle,
        steps: &[Step<'_>],
        metrics: &[Metric],
        roads: &[RoadSettings],
    ) -> Result<Option<Slopes>> {
        if !metrics.iter().all(|m| m.quantity.is_road()) {
            return Ok(None);
        }
        let stems = ride_core::metrics::channel_stems(metrics);
        let Some((values, tangents)) = road_rms_tangents(v, steps, roads, Some(&stems))? else {
            return Ok(None);
        };
        let rows = |r: &crate::RoadRms| -> Result<Vec<f64>> {
            metrics.iter().map(|m| m.of_rms(r)).collect()
        };
        let each = values.iter().map(rows).collect::<Result<Vec<_>>>()?;
        let mut slopes = Vec::with_capacity(tangents.len());
        for per_road in &tangents {
            let mut rows = Vec::with_capacity(per_road.len());
            for (value, dr) in values.iter().zip(per_road) {
                rows.push(
                    metrics
                        .iter()
                        .map(|m| m.slope_of_rms(value, dr))
                        .collect::<Result<Vec<_>>>()?,
                );
            }
            slopes.push(rows);
        }
        Ok(Some((each, slopes)))
    }
}

/// Metric values `[road][metric]` and their derivatives `[parameter][road][metric]`
/// ([`Evaluator::slopes_on`]).
pub type Slopes = (Vec<Vec<f64>>, Vec<Vec<Vec<f64>>>);
