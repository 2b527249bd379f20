//! One-factor parameter sweeps of a vehicle file.

use rayon::prelude::*;
use ride_core::Error;
use ride_core::Result;
use ride_core::grid::FrequencyGrid;
use ride_core::response::{Peak, peak};
use ride_core::vehicle::{Override, VehicleDoc};

/// The largest number of values a range may hold.
pub const MAX_VALUES: usize = 100_000;

/// A parameter range `KEY=START:STOP:STEP` (inclusive of STOP when it falls on the grid).
#[derive(Debug, Clone, PartialEq)]
pub struct ParamRange {
    /// Dotted key path.
    pub key: String,
    /// The values, ascending.
    pub values: Vec<f64>,
}

impl ParamRange {
    /// Parses `KEY=START:STOP:STEP`.
    ///
    /// # Errors
    /// [`Error::Override`] when the form is wrong, a number does not parse, STEP ≤ 0 or
    /// START > STOP, or the range has more than [`MAX_VALUES`] values.
    pub fn parse(spec: &str) -> Result<Self> {
        let bad = |m: &str| Error::Override { spec: spec.into(), message: m.into() };
        let (key, range) =
            spec.split_once('=').ok_or_else(|| bad("expected KEY=START:STOP:STEP"))?;
        let nums: Vec<&str> = range.split(':').collect();
        if nums.len() != 3 {
            return Err(bad("expected KEY=START:STOP:STEP"));
        }
        let mut v = [0.0; 3];
        for (slot, s) in v.iter_mut().zip(&nums) {
            *slot = s.trim().parse::<f64>().map_err(|_| bad(&format!("`{s}` is not a number")))?;
            if !slot.is_finite() {
                return Err(bad(&format!("`{s}` is not finite")));
            }
        }
        let [start, stop, step] = v;
        if step <= 0.0 || start > stop {
            return Err(bad("expected START ≤ STOP and STEP > 0"));
        }
        // count in floating point first: (STOP − START)/STEP may overflow any integer
        let count = ((stop - start) / step + 1e-9).floor() + 1.0;
        if !(count.is_finite() && count <= MAX_VALUES as f64) {
            return Err(bad(&format!(
                "(STOP − START)/STEP + 1 = {count:.3e} values: at most {MAX_VALUES}"
            )));
        }
        let n = count as usize;
        Ok(Self { key: key.trim().into(), values: ride_core::grid::decimal_steps(start, step, n) })
    }
}

/// The peak of one output DOF for each value of a parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    /// The parameter value.
    pub value: f64,
    /// The peak in the band.
    pub peak: Peak,
}

/// For each value of `range`, the peak magnitude of `output` for the named input over `grid`.
/// Runs in parallel over the values.
///
/// # Errors
/// Any error of building a variant (the first key path that does not exist, a value out of
/// range) or of solving it.
pub fn sweep_peak(
    doc: &VehicleDoc,
    range: &ParamRange,
    input: &str,
    output: &str,
    grid: &FrequencyGrid,
) -> Result<Vec<SweepPoint>> {
    sweep_peak_with_progress(doc, range, input, output, grid, &|| {})
}

/// As [`sweep_peak`], calling `tick` once per finished value (from any thread), for a progress
/// display.
///
/// # Errors
/// As [`sweep_peak`].
pub fn sweep_peak_with_progress(
    doc: &VehicleDoc,
    range: &ParamRange,
    input: &str,
    output: &str,
    grid: &FrequencyGrid,
    tick: &(dyn Fn() + Sync),
) -> Result<Vec<SweepPoint>> {
    // check the path once, up front, so that a typo is one clear error
    let mut probe = doc.clone();
    probe.set(&Override::number(&range.key, range.values[0]))?;
    probe.build()?;
    range
        .values
        .par_iter()
        .map(|&value| {
            let mut d = doc.clone();
            d.set(&Override::number(&range.key, value))?;
            let v = d.build()?;
            let p = v.input(input)?;
            let point = SweepPoint { value, peak: peak(&v, &p, output, grid)? };
            tick();
            Ok(point)
        })
        .collect()
}

/// For each value of `range`, the metric `metric` of the design ([`ride_spectral::Evaluator`]:
/// a random-road metric, or `mean_dci`). Runs in parallel over the values.
///
/// # Errors
/// Any error of building a variant or computing the metric (an unknown metric is reported on
/// the first value).
pub fn sweep_metric(
    doc: &VehicleDoc,
    range: &ParamRange,
    evaluator: &ride_spectral::Evaluator,
    metric: ride_core::metrics::Metric,
) -> Result<Vec<(f64, f64)>> {
    sweep_metric_with_progress(doc, range, evaluator, metric, &|| {})
}

/// As [`sweep_metric`], calling `tick` once per finished value.
///
/// # Errors
/// As [`sweep_metric`].
pub fn sweep_metric_with_progress(
    doc: &VehicleDoc,
    range: &ParamRange,
    evaluator: &ride_spectral::Evaluator,
    metric: ride_core::metrics::Metric,
    tick: &(dyn Fn() + Sync),
) -> Result<Vec<(f64, f64)>> {
    let design = |value: f64| -> Result<f64> {
        let mut d = doc.clone();
        d.set(&Override::number(&range.key, value))?;
        Ok(evaluator.evaluate(&d.build()?, &[metric])?[0])
    };
    design(range.values[0])?;
    range
        .values
        .par_iter()
        .map(|&v| {
            let m = design(v)?;
            tick();
            Ok((v, m))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_range_whose_count_overflows_is_an_error_not_a_panic() {
        // regression: 0:1e30:1 overflowed the value count and panicked (exit 101)
        for spec in ["suspension.damping=0:1e30:1", "k=1:2:1e-300", "k=0:1e308:1e-308"] {
            let e = ParamRange::parse(spec).unwrap_err().to_string();
            assert!(e.contains("at most 100000"), "{spec}: {e}");
        }
        let r = ParamRange::parse("k=500:600:50").unwrap();
        assert_eq!(r.values, [500.0, 550.0, 600.0]);
    }
}
