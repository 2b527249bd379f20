//! Frequency grids.

use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// Spacing of a frequency grid between two limits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Spacing {
    /// Equal steps in Hz (the default).
    #[default]
    Linear,
    /// Equal ratios.
    Log,
}

/// The largest grid accepted, so that a typo cannot exhaust memory.
pub const MAX_POINTS: usize = 1_000_000;

/// The most frequency solves one run does unless told otherwise (variants × frequencies): about
/// 4 minutes of the full vehicle on one core, so that a typo cannot hang a machine.
pub const MAX_WORK: f64 = 2e8;

/// Checks that `variants × points` solves stay within `max`.
///
/// # Errors
/// [`Error::Settings`] naming the product and the limit; `how_to_raise` says how to allow more.
pub fn check_work(
    what: &str,
    variants: usize,
    points: usize,
    max: f64,
    how_to_raise: &str,
) -> Result<()> {
    let work = variants as f64 * points as f64;
    if work > max {
        return Err(Error::Settings(format!(
            "{what}: {variants} variants × {points} frequencies = {work:.3e} solves, over the limit \
             of {max:.3e} ({how_to_raise})"
        )));
    }
    Ok(())
}

/// A checked, strictly increasing list of positive frequencies, Hz.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyGrid(Vec<f64>);

impl FrequencyGrid {
    /// `points` frequencies from `f_min` to `f_max` inclusive.
    ///
    /// # Errors
    /// [`Error::Settings`] unless 0 < f_min < f_max (both finite) and points ≥ 2.
    pub fn new(f_min: f64, f_max: f64, points: usize, spacing: Spacing) -> Result<Self> {
        if !(f_min.is_finite() && f_max.is_finite() && f_min > 0.0) {
            return Err(Error::Settings(format!(
                "f_min = {f_min}, f_max = {f_max}: expected finite frequencies > 0 Hz"
            )));
        }
        if f_min >= f_max {
            return Err(Error::Settings(format!(
                "f_min = {f_min} Hz must be below f_max = {f_max} Hz"
            )));
        }
        if !(2..=MAX_POINTS).contains(&points) {
            return Err(Error::Settings(format!(
                "points = {points}: expected 2 to {MAX_POINTS} points"
            )));
        }
        let t = |i: usize| i as f64 / (points - 1) as f64;
        let v = match spacing {
            Spacing::Linear => (0..points).map(|i| f_min + (f_max - f_min) * t(i)).collect(),
            Spacing::Log => (0..points).map(|i| f_min * (f_max / f_min).powf(t(i))).collect(),
        };
        Ok(Self(v))
    }

    /// An explicit list of frequencies.
    ///
    /// # Errors
    /// [`Error::Settings`] if the list is empty, or holds a frequency that is not finite and
    /// positive, or is not strictly increasing.
    pub fn from_list(freqs: Vec<f64>) -> Result<Self> {
        if freqs.is_empty() {
            return Err(Error::Settings("frequency list: expected at least one frequency".into()));
        }
        if let Some(f) = freqs.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
            return Err(Error::Settings(format!(
                "frequency list: {f} is not a finite frequency > 0 Hz"
            )));
        }
        if freqs.windows(2).any(|w| w[1] <= w[0]) {
            return Err(Error::Settings(
                "frequency list: frequencies must be strictly increasing".into(),
            ));
        }
        Ok(Self(freqs))
    }

    /// The frequencies, Hz.
    pub fn freqs(&self) -> &[f64] {
        &self.0
    }
    /// Lowest frequency, Hz.
    pub fn min(&self) -> f64 {
        self.0[0]
    }
    /// Highest frequency, Hz.
    pub fn max(&self) -> f64 {
        self.0[self.0.len() - 1]
    }
}
