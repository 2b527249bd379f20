//! Tolerance (Monte Carlo) studies: seeded samples of vehicle keys around the baseline, and the
//! statistics of each metric over them.
//!
//! Sample `i` draws from its own ChaCha8 stream (`seed`, stream `i`), so a sample's values depend
//! only on the seed and its index: the same whatever the thread count or the shard that runs it.
//! Standard normals come from the Box–Muller transform of two uniforms drawn per key, whatever
//! the key's distribution.
//!
//! Sensitivities are standardised regression coefficients (SRC; Saltelli et al., *Global
//! Sensitivity Analysis: The Primer*, Wiley 2008, §1.2.5): the least-squares slopes of the
//! metric on the sampled keys, each scaled by the key's sample standard deviation over the
//! metric's. With the fit's R² near 1 the metric is close to linear over the tolerances and
//! SRC² is the share of its variance each key explains.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The distribution of a toleranced key.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Distribution {
    /// Normal with mean the nominal value and standard deviation `sd`.
    Normal,
    /// Uniform over nominal ± `range`.
    Uniform,
    /// Lognormal with mean the nominal value and standard deviation `sd`: always of the
    /// nominal's sign, never zero.
    Lognormal,
}

impl std::str::FromStr for Distribution {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "normal" => Ok(Self::Normal),
            "uniform" => Ok(Self::Uniform),
            "lognormal" => Ok(Self::Lognormal),
            _ => Err(format!("`{s}`: expected normal, uniform or lognormal")),
        }
    }
}

/// One toleranced key, checked.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Tolerance {
    /// The vehicle key (dotted path).
    pub key: String,
    /// Its nominal (baseline) value, in the key's unit.
    pub nominal: f64,
    /// Its distribution.
    pub distribution: Distribution,
    /// The absolute spread in the key's unit: the standard deviation (normal, lognormal) or the
    /// half-width (uniform).
    pub spread: f64,
    /// For a key holding a table's points (`front.damper.force`): their nominal values, each
    /// multiplied by the sampled value, a factor of nominal 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub points: Option<Vec<f64>>,
}

impl Tolerance {
    /// Checks a tolerance given as `sd` or `range`, relative to the nominal value (a fraction)
    /// or absolute (in the key's unit).
    ///
    /// # Errors
    /// A message naming the field and what was expected.
    pub fn new(
        key: &str,
        nominal: f64,
        distribution: Distribution,
        sd: Option<f64>,
        range: Option<f64>,
        relative: bool,
    ) -> Result<Self, String> {
        let (name, value) = match (distribution, sd, range) {
            (Distribution::Uniform, None, Some(r)) => ("range", r),
            (Distribution::Uniform, _, _) => {
                return Err("a uniform tolerance takes `range` (the half-width), not `sd`".into());
            }
            (_, Some(s), None) => ("sd", s),
            (_, _, _) => {
                return Err(
                    "a normal or lognormal tolerance takes `sd` (the standard deviation), not `range`"
                        .into(),
                );
            }
        };
        if !(value.is_finite() && value > 0.0) {
            return Err(format!("{name} = {value}: expected a finite value > 0"));
        }
        if distribution == Distribution::Lognormal && nominal == 0.0 {
            return Err("a lognormal tolerance needs a non-zero nominal value".into());
        }
        if relative && nominal == 0.0 {
            return Err(format!(
                "a relative {name} of a key whose nominal value is 0 is 0: give `relative = false` and an absolute {name}"
            ));
        }
        let spread = if relative { value * nominal.abs() } else { value };
        Ok(Self { key: key.into(), nominal, distribution, spread, points: None })
    }

    /// A tolerance of a key holding a table's points (`front.damper.force`): one factor of
    /// nominal 1, drawn as [`Tolerance::new`] draws a relative tolerance, scales every point.
    ///
    /// # Errors
    /// As [`Tolerance::new`].
    pub fn scaling(
        key: &str,
        points: Vec<f64>,
        distribution: Distribution,
        sd: Option<f64>,
        range: Option<f64>,
    ) -> Result<Self, String> {
        let t = Self::new(key, 1.0, distribution, sd, range, true)?;
        Ok(Self { points: Some(points), ..t })
    }

    /// The override that sets sample value `v` of this key.
    pub fn set(&self, v: f64) -> ride_core::vehicle::Override {
        match &self.points {
            Some(p) => ride_core::vehicle::Override::numbers(
                &self.key,
                &p.iter().map(|x| x * v).collect::<Vec<_>>(),
            ),
            None => ride_core::vehicle::Override::number(&self.key, v),
        }
    }

    /// The value for the uniforms `u1` in (0, 1] and `u2` in [0, 1).
    fn value(&self, u1: f64, u2: f64) -> f64 {
        let z = || (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
        match self.distribution {
            Distribution::Normal => self.nominal + self.spread * z(),
            Distribution::Uniform => self.nominal + self.spread * (2.0 * u1 - 1.0),
            Distribution::Lognormal => {
                let cv = self.spread / self.nominal.abs();
                let s2 = cv.mul_add(cv, 1.0).ln();
                self.nominal * (s2.sqrt() * z() - 0.5 * s2).exp()
            }
        }
    }
}

/// The sampling plan of a tolerance study.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MonteCarlo {
    /// Number of samples.
    pub samples: usize,
    /// The seed.
    pub seed: u64,
    /// The toleranced keys, in the study file's order.
    pub tolerances: Vec<Tolerance>,
}

impl MonteCarlo {
    /// The values of sample `index` (0-based), one per tolerance.
    pub fn sample(&self, index: usize) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        rng.set_stream(index as u64);
        self.tolerances
            .iter()
            .map(|t| {
                let u1 = 1.0 - rng.random::<f64>();
                let u2 = rng.random::<f64>();
                t.value(u1, u2)
            })
            .collect()
    }
}

/// The statistics of one metric over the samples.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MetricStats {
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation (n − 1).
    pub sd: f64,
    /// Smallest value.
    pub min: f64,
    /// 5th percentile (linear interpolation between order statistics, numpy's default).
    pub p5: f64,
    /// Median.
    pub p50: f64,
    /// 95th percentile.
    pub p95: f64,
    /// Largest value.
    pub max: f64,
    /// Standardised regression coefficient per key; absent when the metric does not vary or
    /// there are too few samples for the regression (samples ≤ keys + 1).
    pub src: Option<BTreeMap<String, f64>>,
    /// R² of the linear fit behind `src`: near 1, the SRCs describe the metric.
    pub r2: Option<f64>,
}

/// The `p` quantile (0–1) of sorted values, interpolated linearly between order statistics.
pub fn quantile(sorted: &[f64], p: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * p;
    let (lo, frac) = (h.floor() as usize, h - h.floor());
    match sorted.get(lo + 1) {
        Some(hi) => sorted[lo] + frac * (hi - sorted[lo]),
        None => sorted[lo],
    }
}

/// Mean and sample standard deviation.
fn mean_sd(x: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let ss: f64 = x.iter().map(|v| (v - mean) * (v - mean)).sum();
    (mean, if x.len() > 1 { (ss / (n - 1.0)).sqrt() } else { 0.0 })
}

/// The statistics of `y` (one value per sample, at least one) over the key values `x` (one row
/// per sample, one column per key in `keys`).
pub fn stats(keys: &[String], x: &[Vec<f64>], y: &[f64]) -> MetricStats {
    let (mean, sd) = mean_sd(y);
    let mut sorted = y.to_vec();
    sorted.sort_by(f64::total_cmp);
    let (src, r2) = match regression(x, y, keys.len()) {
        Some((b, r2)) => (Some(keys.iter().cloned().zip(b).collect()), Some(r2)),
        None => (None, None),
    };
    MetricStats {
        mean,
        sd,
        min: sorted[0],
        p5: quantile(&sorted, 0.05),
        p50: quantile(&sorted, 0.5),
        p95: quantile(&sorted, 0.95),
        max: sorted[sorted.len() - 1],
        src,
        r2,
    }
}

/// Standardised regression coefficients of `y` on the `k` columns of `x`, and the fit's R²: the
/// least-squares fit of the standardised variables by Householder QR
/// ([`ride_solver::least_squares`]), never by the normal equations, whose condition is the
/// square of the design's. `None` when the keys are collinear (a diagonal entry of R below
/// [`COLLINEAR`]) or y does not vary.
fn regression(x: &[Vec<f64>], y: &[f64], k: usize) -> Option<(Vec<f64>, f64)> {
    let n = y.len();
    if k == 0 || n <= k + 1 {
        return None;
    }
    let (my, sy) = mean_sd(y);
    // the standardised columns of the keys
    let mut z: Vec<Vec<f64>> = Vec::with_capacity(k);
    for j in 0..k {
        let col: Vec<f64> = x.iter().map(|r| r[j]).collect();
        let (m, s) = mean_sd(&col);
        if s.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return None;
        }
        z.push(col.iter().map(|v| (v - m) / s).collect());
    }
    if sy.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return None;
    }
    // scaled by 1/√(n−1), every column and the response have unit norm: ZᵀZ is the keys'
    // correlation matrix, and ‖zy‖² = 1, so R² = 1 − RSS
    let scale = 1.0 / ((n - 1) as f64).sqrt();
    let a = ride_solver::Matrix::from_fn(n, k, |i, j| z[j][i] * scale);
    let zy: Vec<f64> = y.iter().map(|v| (v - my) / sy * scale).collect();
    let fit = ride_solver::least_squares(&a, &zy).ok()?;
    if (0..k).any(|i| fit.r[(i, i)].abs() <= COLLINEAR) {
        return None;
    }
    Some((fit.x, 1.0 - fit.rss))
}

/// The smallest |R_ii| of the standardised design that counts as independent keys: a key whose
/// part not explained by the others has a norm below this (of 1) is taken as collinear.
const COLLINEAR: f64 = 1e-6;

#[cfg(test)]
mod tests {
    #![allow(clippy::float_cmp)]
    use super::*;

    fn plan(tolerances: Vec<Tolerance>, samples: usize) -> MonteCarlo {
        MonteCarlo { samples, seed: 7, tolerances }
    }

    fn draw(mc: &MonteCarlo) -> Vec<Vec<f64>> {
        (0..mc.samples).map(|i| mc.sample(i)).collect()
    }

    // Standard normal quantile z_0.95 (Abramowitz and Stegun, Table 26.5).
    const Z95: f64 = 1.644_853_626_951_472_2;

    #[test]
    fn a_sample_depends_only_on_the_seed_and_its_index() {
        let t = Tolerance::new("k", 10.0, Distribution::Normal, Some(0.1), None, true).unwrap();
        let mc = plan(vec![t.clone(), t], 10);
        assert_eq!(mc.sample(3), mc.sample(3));
        assert_ne!(mc.sample(3), mc.sample(4));
        let other = MonteCarlo { seed: 8, ..mc.clone() };
        assert_ne!(mc.sample(3), other.sample(3));
    }

    #[test]
    fn percentiles_of_1e5_samples_converge_to_each_distribution() {
        // a linear metric y = 3·x1 − 2·x2 of two normal keys is normal with
        // mean 3·10 − 2·5 = 20 and sd √(9·0.5² + 4·0.2²) = √2.41
        let n = 100_000;
        let x1 = Tolerance::new("a", 10.0, Distribution::Normal, Some(0.5), None, false).unwrap();
        let x2 = Tolerance::new("b", 5.0, Distribution::Normal, Some(0.04), None, true).unwrap();
        let mc = plan(vec![x1, x2], n);
        let x = draw(&mc);
        let y: Vec<f64> = x.iter().map(|r| 3.0 * r[0] - 2.0 * r[1]).collect();
        let keys = vec!["a".to_string(), "b".to_string()];
        let s = stats(&keys, &x, &y);
        let sd = 2.41_f64.sqrt();
        for (got, want) in [(s.p5, 20.0 - Z95 * sd), (s.p50, 20.0), (s.p95, 20.0 + Z95 * sd)] {
            assert!((got - want).abs() < 0.01 * want.abs(), "{got} against {want}");
            // and within 2 % of the sd (≈ 3 standard errors of a 5 % quantile at 1e5)
            assert!((got - want).abs() < 0.02 * sd, "{got} against {want}");
        }
        assert!((s.sd - sd).abs() < 0.01 * sd, "{}", s.sd);
        // the analytic SRCs of a linear metric: a_i·σ_i/σ_y
        let src = s.src.unwrap();
        assert!((src["a"] - 3.0 * 0.5 / sd).abs() < 0.01, "{src:?}");
        assert!((src["b"] + 2.0 * 0.2 / sd).abs() < 0.01, "{src:?}");
        assert!((s.r2.unwrap() - 1.0).abs() < 1e-9);
    }

    #[test]
    fn uniform_and_lognormal_quantiles_match_their_closed_forms() {
        let n = 100_000;
        let u = Tolerance::new("u", 2.0, Distribution::Uniform, None, Some(0.25), true).unwrap();
        let l = Tolerance::new("l", 4.0, Distribution::Lognormal, Some(0.3), None, true).unwrap();
        let x = draw(&plan(vec![u, l], n));
        let col = |j: usize| {
            let mut c: Vec<f64> = x.iter().map(|r| r[j]).collect();
            c.sort_by(f64::total_cmp);
            c
        };
        let (cu, cl) = (col(0), col(1));
        // uniform on 2 ± 0.5: the p quantile is 1.5 + p
        for p in [0.05, 0.5, 0.95] {
            let got = quantile(&cu, p);
            assert!((got - (1.5 + p)).abs() < 0.01 * (1.5 + p), "{p}: {got}");
        }
        // lognormal with mean 4 and cv 0.3: ln x ~ N(ln 4 − s²/2, s²), s² = ln(1.09)
        let s2 = 1.09_f64.ln();
        let mu = 4.0_f64.ln() - 0.5 * s2;
        for (p, z) in [(0.05, -Z95), (0.5, 0.0), (0.95, Z95)] {
            let want = (mu + s2.sqrt() * z).exp();
            let got = quantile(&cl, p);
            assert!((got - want).abs() < 0.01 * want, "{p}: {got} against {want}");
        }
        let (m, sd) = mean_sd(&cl);
        assert!((m - 4.0).abs() < 0.01 * 4.0 && (sd - 1.2).abs() < 0.02 * 1.2, "{m} {sd}");
    }

    #[test]
    fn quantile_interpolates_as_numpy_does() {
        // numpy.percentile([1, 2, 3, 4], [5, 50, 95]) = [1.15, 2.5, 3.85]
        let v = [1.0, 2.0, 3.0, 4.0];
        for (p, want) in [(0.05, 1.15), (0.5, 2.5), (0.95, 3.85)] {
            assert!((quantile(&v, p) - want).abs() < 1e-12);
        }
        assert_eq!(quantile(&[5.0], 0.95), 5.0);
    }

    #[test]
    fn a_constant_metric_or_too_few_samples_has_no_sensitivities() {
        let keys = vec!["a".to_string()];
        let x = vec![vec![1.0], vec![2.0], vec![3.0]];
        assert!(stats(&keys, &x, &[1.0, 1.0, 1.0]).src.is_none());
        assert!(stats(&keys, &x[..2], &[1.0, 2.0]).src.is_none());
        assert!(stats(&keys, &x, &[1.0, 2.0, 3.5]).src.is_some());
    }

    #[test]
    fn bad_tolerances_are_refused_with_the_field() {
        let t = |d, sd, range, rel| Tolerance::new("k", 10.0, d, sd, range, rel);
        assert!(t(Distribution::Uniform, Some(0.1), None, true).unwrap_err().contains("range"));
        assert!(t(Distribution::Normal, None, Some(0.1), true).unwrap_err().contains("`sd`"));
        assert!(t(Distribution::Normal, Some(-0.1), None, true).unwrap_err().contains("sd = -0.1"));
        assert!(t(Distribution::Normal, Some(f64::NAN), None, true).is_err());
        let zero = Tolerance::new("k", 0.0, Distribution::Normal, Some(0.1), None, true);
        assert!(zero.unwrap_err().contains("relative = false"));
        assert!(Tolerance::new("k", 0.0, Distribution::Normal, Some(0.1), None, false).is_ok());
        assert!("gamma".parse::<Distribution>().unwrap_err().contains("normal, uniform"));
    }

    #[test]
    fn nearly_collinear_keys_keep_their_sensitivities() {
        // y = 2·x1 − 3·x2 exactly, with x2 = x1 + 1e-5·cos i: the keys' correlation is within
        // ~1e-10 of 1. The Cholesky solve of the normal equations this replaced is off by
        // 6.4e-6 relative here, numpy's lstsq (QR) by 2.8e-12 (an independent numpy check of
        // the same data). Closed form: SRC_j = b_j·sd(x_j)/sd(y), R² = 1.
        let n = 200;
        let x: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                let t = i as f64;
                let x1 = (0.37 * t).sin() + 0.01 * t;
                vec![x1, x1 + 1e-5 * (1.3 * t).cos()]
            })
            .collect();
        let y: Vec<f64> = x.iter().map(|r| 2.0 * r[0] - 3.0 * r[1]).collect();
        let (b, r2) = regression(&x, &y, 2).unwrap();
        let sd = |j: usize| mean_sd(&x.iter().map(|r| r[j]).collect::<Vec<_>>()).1;
        let sy = mean_sd(&y).1;
        for (j, bj) in [2.0, -3.0].into_iter().enumerate() {
            let want = bj * sd(j) / sy;
            assert!((b[j] - want).abs() <= 1e-8 * want.abs(), "SRC {j}: {} vs {want}", b[j]);
        }
        assert!((r2 - 1.0).abs() < 1e-9, "R² = {r2}");
    }

    #[test]
    fn exactly_collinear_keys_have_no_sensitivities() {
        let keys = vec!["a".to_string(), "b".to_string()];
        let x: Vec<Vec<f64>> = (0..20).map(|i| vec![i as f64, 2.0 * i as f64 + 1.0]).collect();
        let y: Vec<f64> = (0..20).map(|i| (i as f64).sin()).collect();
        assert!(stats(&keys, &x, &y).src.is_none());
    }
}
