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

/// The largest grid held in memory, so that a typo cannot exhaust it.
pub const MAX_POINTS: usize = 1_000_000;

/// The largest grid generated block by block ([`FrequencyGrid::blocks`]), for results that are
/// streamed: memory then stays flat, and the work cap ([`MAX_WORK`]) is what bounds the run.
pub const MAX_STREAMED_POINTS: usize = 1_000_000_000;

/// The most frequency solves one run does unless told otherwise (variants × frequencies): about
/// 4 minutes of the full vehicle on one core, so that a typo cannot hang a machine.
pub const MAX_WORK: f64 = 2e8;

/// Checks that `variants × points` solves stay within `max`.
///
/// # Errors
/// [`Error::TooMuchWork`] naming the product and the limit; `how_to_raise` says how to allow more.
pub fn check_work(
    what: &str,
    variants: usize,
    points: usize,
    max: f64,
    how_to_raise: &'static str,
) -> Result<()> {
    if variants as f64 * points as f64 > max {
        return Err(Error::TooMuchWork { what: what.into(), variants, points, max, how_to_raise });
    }
    Ok(())
}

impl Spacing {
    /// Frequency `i` of `points` from `f_min` to `f_max` inclusive, Hz.
    fn at(self, f_min: f64, f_max: f64, points: usize, i: usize) -> f64 {
        let t = i as f64 / (points - 1) as f64;
        match self {
            Spacing::Linear => match decimal_linear(f_min, f_max, points) {
                Some((a, s, scale)) => (a + i as f64 * s) / scale,
                None => f_min + (f_max - f_min) * t,
            },
            Spacing::Log => f_min * (f_max / f_min).powf(t),
        }
    }
}

/// `x` as an integer count of 10⁻ᵏ, where that is exact: the integer X with X/10ᵏ the double `x`
/// (so `x` is a decimal of at most k places as typed).
fn as_decimal(x: f64, scale: f64) -> Option<f64> {
    let n = (x * scale).round();
    (n.abs() < 9e15 && (n / scale).to_bits() == x.to_bits()).then_some(n)
}

/// The linear grid from `lo` to `hi` on `points` points as integers of 10⁻ᵏ, (A, S, 10ᵏ), where
/// both ends and the step are decimals of at most 9 places: point i is then (A + i·S)/10ᵏ, the
/// double nearest the exact decimal, so that a grid of 0.1 Hz steps prints 2.4, not
/// 2.4000000000000004.
fn decimal_linear(lo: f64, hi: f64, points: usize) -> Option<(f64, f64, f64)> {
    let intervals = (points.checked_sub(1)? as f64).max(1.0);
    (0..=9).find_map(|k| {
        let scale = 10f64.powi(k);
        let (a, b) = (as_decimal(lo, scale)?, as_decimal(hi, scale)?);
        let s = (b - a) / intervals;
        (s.fract() == 0.0 && b.abs() < 9e15).then_some((a, s, scale))
    })
}

/// `n` values `start` + i·`step`: where both are decimals of at most 9 places, each is the double
/// nearest the exact decimal (the arithmetic of the linear [`FrequencyGrid`]), else the plain
/// products.
pub fn decimal_steps(start: f64, step: f64, n: usize) -> Vec<f64> {
    let exact = (0..=9).find_map(|k| {
        let scale = 10f64.powi(k);
        let (a, s) = (as_decimal(start, scale)?, as_decimal(step, scale)?);
        (s != 0.0 && (a.abs() + s.abs() * n as f64) < 9e15).then_some((a, s, scale))
    });
    match exact {
        Some((a, s, scale)) => (0..n).map(|i| (a + i as f64 * s) / scale).collect(),
        None => (0..n).map(|i| start + i as f64 * step).collect(),
    }
}

/// 0 < f_min < f_max, both finite, and 2 ≤ points ≤ `max`.
fn check_limits(f_min: f64, f_max: f64, points: usize, max: usize) -> Result<()> {
    if !(f_min.is_finite() && f_min > 0.0) {
        return Err(Error::setting("f_min", f_min, "a finite frequency > 0 Hz"));
    }
    if !f_max.is_finite() {
        return Err(Error::setting("f_max", f_max, "a finite frequency > 0 Hz"));
    }
    if f_max <= f_min {
        return Err(Error::setting("band", format!("{f_min}–{f_max} Hz"), "f_min below f_max"));
    }
    if !(2..=max).contains(&points) {
        return Err(Error::setting("points", points, format!("2 to {max} points")));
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
    /// [`Error::InvalidSetting`] unless 0 < f_min < f_max (both finite) and points ≥ 2.
    pub fn new(f_min: f64, f_max: f64, points: usize, spacing: Spacing) -> Result<Self> {
        check_limits(f_min, f_max, points, MAX_POINTS)?;
        Ok(Self((0..points).map(|i| spacing.at(f_min, f_max, points, i)).collect()))
    }

    /// The grid of [`FrequencyGrid::new`], frequency for frequency the same bits, as consecutive
    /// blocks of at most `block` frequencies generated one at a time: up to
    /// [`MAX_STREAMED_POINTS`], for a result that is written out block by block.
    ///
    /// # Errors
    /// As [`FrequencyGrid::new`], with [`MAX_STREAMED_POINTS`] as the limit, or `block` = 0.
    pub fn blocks(
        f_min: f64,
        f_max: f64,
        points: usize,
        spacing: Spacing,
        block: usize,
    ) -> Result<impl Iterator<Item = FrequencyGrid>> {
        check_limits(f_min, f_max, points, MAX_STREAMED_POINTS)?;
        if block == 0 {
            return Err(Error::setting("block", 0, "at least one frequency"));
        }
        Ok((0..points).step_by(block).map(move |start| {
            let end = (start + block).min(points);
            Self((start..end).map(|i| spacing.at(f_min, f_max, points, i)).collect())
        }))
    }

    /// An explicit list of frequencies.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] if the list is empty, or holds a frequency that is not finite and
    /// positive, or is not strictly increasing.
    pub fn from_list(freqs: Vec<f64>) -> Result<Self> {
        if freqs.is_empty() {
            return Err(Error::setting("frequencies", "[]", "at least one frequency"));
        }
        if freqs.len() > MAX_POINTS {
            return Err(Error::setting(
                "frequencies",
                format!("{} frequencies", freqs.len()),
                format!("at most {MAX_POINTS} held in memory (split the list)"),
            ));
        }
        if let Some(f) = freqs.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
            return Err(Error::setting("frequencies", f, "finite frequencies > 0 Hz"));
        }
        if let Some(pair) = freqs.windows(2).find(|w| w[1] <= w[0]) {
            return Err(Error::setting(
                "frequencies",
                format!("{}, {}", pair[0], pair[1]),
                "strictly increasing frequencies",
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

#[cfg(test)]
mod tests {
    #[test]
    #[allow(clippy::float_cmp)]
    fn grids_of_decimals_are_the_decimals() {
        // 0.5–30 Hz in 0.1 Hz steps: every point is the double nearest its decimal
        let g = FrequencyGrid::new(0.5, 30.0, 296, Spacing::Linear).unwrap();
        for (i, f) in g.freqs().iter().enumerate() {
            let want: f64 = format!("{}.{}", (5 + i) / 10, (5 + i) % 10).parse().unwrap();
            assert_eq!(*f, want, "point {i}");
        }
        // 1–15 Hz on 57 points is 0.25 Hz steps; 0.3 steps from 1.2
        let g = FrequencyGrid::new(1.0, 15.0, 57, Spacing::Linear).unwrap();
        assert_eq!((g.freqs()[5], g.freqs()[56]), (2.25, 15.0));
        assert_eq!(decimal_steps(1.2, 0.3, 4), vec![1.2, 1.5, 1.8, 2.1]);
        // a step that is no short decimal keeps the plain formula, ends included
        let g = FrequencyGrid::new(1.0, 2.0, 4, Spacing::Linear).unwrap();
        assert_eq!(g.freqs(), &[1.0, 1.0 + 1.0 / 3.0, 1.0 + 2.0 / 3.0, 2.0]);
        assert_eq!(decimal_steps(0.0, std::f64::consts::PI, 3)[2], 2.0 * std::f64::consts::PI);
    }

    use super::*;

    #[test]
    fn blocks_are_the_grid_bit_for_bit() {
        for spacing in [Spacing::Linear, Spacing::Log] {
            let whole = FrequencyGrid::new(0.3, 47.0, 1001, spacing).unwrap();
            for block in [1, 7, 1000, 1001, 5000] {
                let joined: Vec<f64> = FrequencyGrid::blocks(0.3, 47.0, 1001, spacing, block)
                    .unwrap()
                    .flat_map(|b| b.freqs().to_vec())
                    .collect();
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&joined), bits(whole.freqs()), "{spacing:?}, block {block}");
            }
        }
    }

    #[test]
    fn blocks_go_beyond_the_in_memory_limit_but_not_without_bounds() {
        assert!(FrequencyGrid::new(1.0, 2.0, MAX_POINTS + 1, Spacing::Linear).is_err());
        let many: Vec<f64> = (1..=MAX_POINTS + 1).map(|i| i as f64).collect();
        assert!(FrequencyGrid::from_list(many).unwrap_err().to_string().contains("at most"));
        let mut b = FrequencyGrid::blocks(1.0, 2.0, 10 * MAX_POINTS, Spacing::Linear, 4).unwrap();
        assert_eq!(b.next().map(|g| g.freqs().len()), Some(4));
        assert!(FrequencyGrid::blocks(1.0, 2.0, MAX_STREAMED_POINTS + 1, Spacing::Log, 4).is_err());
        assert!(FrequencyGrid::blocks(1.0, 2.0, 10, Spacing::Log, 0).is_err());
        assert!(FrequencyGrid::blocks(2.0, 1.0, 10, Spacing::Log, 4).is_err());
    }
}
