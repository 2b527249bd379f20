//! Fitting the power law per (motion, frequency) group (eqs. 2–4), and the χ summary.

use super::*;

/// The fitted power law of one (motion, frequency) group.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StevensFit {
    /// Input pattern.
    pub motion: Motion,
    /// Frequency, Hz.
    pub freq_hz: f64,
    /// Constant p.
    pub p: f64,
    /// Exponent χ.
    pub chi: f64,
    /// R² of the log-linear fit.
    pub r2: f64,
    /// Number of ratings.
    pub n: usize,
    /// Standard error of ln p.
    pub se_ln_p: f64,
    /// Standard error of χ.
    pub se_chi: f64,
    /// 95 % interval of χ, lower end.
    pub chi_ci95_lo: f64,
    /// 95 % interval of χ, upper end.
    pub chi_ci95_hi: f64,
    /// 95 % interval of p, lower end.
    pub p_ci95_lo: f64,
    /// 95 % interval of p, upper end.
    pub p_ci95_hi: f64,
    /// Smallest acceleration in the group, in `unit` (m/s² or rad/s²).
    pub accel_min: f64,
    /// Largest acceleration in the group, in `unit`.
    pub accel_max: f64,
    /// Whether the accelerations are r.m.s. values or amplitudes.
    pub stimulus: StimulusMeasure,
    /// Whether the accelerations are translational (m/s²) or rotational (rad/s²).
    pub unit: StimulusUnit,
    /// How the intervals were computed.
    pub ci_method: IntervalMethod,
}

/// The largest exponent χ a parameters file may give: fitted exponents of vibration discomfort lie
/// near 0.3–1.5 (the paper's Table 6: 0.47–0.57), so a larger one is a typing error, not data.
pub const CHI_MAX: f64 = 5.0;

/// Frequencies closer than this (relative) belong to one group.
pub const FREQ_KEY_RTOL: f64 = 1e-9;

/// Fits the power law to every (motion, frequency) group, sorted by motion then frequency.
///
/// # Errors
/// [`PsychoError::Group`] for a group with fewer than 3 ratings or whose accelerations all
/// coincide (rank-deficient), naming the group and its first row; [`PsychoError::Row`] for a
/// non-positive or non-finite value; [`PsychoError::File`] for no ratings at all.
pub fn fit(ratings: &[Rating]) -> Result<Vec<StevensFit>> {
    if ratings.is_empty() {
        return Err(PsychoError::File("no ratings to fit".into()));
    }
    for r in ratings {
        for (name, v) in [("freq_hz", r.freq_hz), ("accel", r.accel), ("dci", r.dci)] {
            if !(v.is_finite() && v > 0.0) {
                // name the group and the row: the value is never fitted, skipped or turned into NaN
                return Err(PsychoError::Group {
                    motion: r.motion.to_string(),
                    freq_hz: r.freq_hz,
                    row: r.row,
                    message: format!("row {}: {name} = {v}: expected a finite value > 0", r.row),
                });
            }
        }
    }
    // sort by motion, then frequency, and group neighbours within the tolerance: O(n log n)
    let mut sorted: Vec<&Rating> = ratings.iter().collect();
    sorted.sort_by(|a, b| a.motion.cmp(&b.motion).then(a.freq_hz.total_cmp(&b.freq_hz)));
    let mut groups: Vec<Vec<&Rating>> = vec![];
    for r in sorted {
        match groups.last_mut() {
            Some(g) if g[0].motion == r.motion && same_frequency(g[0].freq_hz, r.freq_hz) => {
                g.push(r)
            }
            _ => groups.push(vec![r]),
        }
    }
    groups.iter().map(|g| fit_group(g)).collect()
}

/// Whether two frequencies are one, to [`FREQ_KEY_RTOL`] relative: the one rule by which
/// ratings are grouped and fits are matched across motions.
pub fn same_frequency(a: f64, b: f64) -> bool {
    (a - b).abs() <= FREQ_KEY_RTOL * a.abs().max(b.abs())
}

/// Fits arranged by frequency: the fitted frequencies ascending, and for each the fit of every
/// motion in [`Motion::ALL`] order (`None` where a motion was not fitted there).
#[derive(Debug, Clone, PartialEq)]
pub struct FitsByFrequency<'a> {
    /// One row per frequency (Hz), with the fit of heave, pitch and roll.
    pub rows: Vec<(f64, [Option<&'a StevensFit>; 3])>,
}

impl FitsByFrequency<'_> {
    /// Whether every motion that has any fit has one at every frequency.
    pub fn is_complete(&self) -> bool {
        let present: Vec<usize> =
            (0..3).filter(|&m| self.rows.iter().any(|(_, r)| r[m].is_some())).collect();
        self.rows.iter().all(|(_, r)| present.iter().all(|&m| r[m].is_some()))
    }
}

/// Pivots fits by frequency, matching frequencies with [`same_frequency`].
pub fn by_frequency(fits: &[StevensFit]) -> FitsByFrequency<'_> {
    let mut sorted: Vec<&StevensFit> = fits.iter().collect();
    sorted.sort_by(|a, b| a.freq_hz.total_cmp(&b.freq_hz));
    let mut rows: Vec<(f64, [Option<&StevensFit>; 3])> = vec![];
    for f in sorted {
        let m = Motion::ALL.iter().position(|x| *x == f.motion).unwrap_or(0);
        match rows.last_mut() {
            Some((freq, row)) if same_frequency(*freq, f.freq_hz) && row[m].is_none() => {
                row[m] = Some(f)
            }
            _ => {
                let mut row = [None; 3];
                row[m] = Some(f);
                rows.push((f.freq_hz, row));
            }
        }
    }
    FitsByFrequency { rows }
}

fn fit_group(g: &[&Rating]) -> Result<StevensFit> {
    let first = g[0];
    let err = |m: String| PsychoError::Group {
        motion: first.motion.to_string(),
        freq_hz: first.freq_hz,
        row: first.row,
        message: m,
    };
    let n = g.len();
    if n < 3 {
        return Err(err(format!(
            "{n} rating(s): at least 3 are needed to fit p and χ and estimate their errors"
        )));
    }
    let la: Vec<f64> = g.iter().map(|r| r.accel.ln()).collect();
    let ly: Vec<f64> = g.iter().map(|r| r.dci.ln()).collect();
    let spread = la.iter().fold(f64::NEG_INFINITY, |m, v| m.max(*v))
        - la.iter().fold(f64::INFINITY, |m, v| m.min(*v));
    if spread <= 1e-12 {
        return Err(err(format!(
            "all {n} accelerations are equal ({} m/s²): χ cannot be fitted",
            first.accel
        )));
    }
    let subjects = subject_groups(g);
    let est = match subjects {
        Some(s) if s.len() >= 2 => random_intercept(&la, &ly, &s).map_err(err)?,
        _ => pooled(&la, &ly).map_err(err)?,
    };
    let mean = ly.iter().sum::<f64>() / n as f64;
    let tss: f64 = ly.iter().map(|y| (y - mean).powi(2)).sum();
    let rss: f64 = la.iter().zip(&ly).map(|(x, y)| (y - est.ln_p - est.chi * x).powi(2)).sum();
    let r2 = if tss > 0.0 { 1.0 - rss / tss } else { 1.0 };
    let (lnp, chi) = (est.ln_p, est.chi);
    let (t_p, t_chi) = (t_quantile(0.975, est.df_ln_p)?, t_quantile(0.975, est.df_chi)?);
    // a fit on accelerations that barely differ (found by fuzzing: one subject's three ratings
    // within 1e-5 of each other) can give χ = −3e5 and p = e^(5e5) = inf: no law to report
    let p = lnp.exp();
    let finite = p.is_finite() && p > 0.0 && chi.is_finite();
    if !(finite && est.se_ln_p.is_finite() && est.se_chi.is_finite()) {
        return Err(err(format!(
            "the fit is degenerate (p = {p:e}, χ = {chi:e}): the accelerations (within each \
             subject, where subjects are named) span too little to determine χ"
        )));
    }
    Ok(StevensFit {
        motion: first.motion,
        freq_hz: first.freq_hz,
        p,
        chi,
        r2,
        n,
        se_ln_p: est.se_ln_p,
        se_chi: est.se_chi,
        chi_ci95_lo: chi - t_chi * est.se_chi,
        chi_ci95_hi: chi + t_chi * est.se_chi,
        p_ci95_lo: (lnp - t_p * est.se_ln_p).exp(),
        p_ci95_hi: (lnp + t_p * est.se_ln_p).exp(),
        accel_min: g.iter().map(|r| r.accel).fold(f64::INFINITY, f64::min),
        accel_max: g.iter().map(|r| r.accel).fold(f64::NEG_INFINITY, f64::max),
        stimulus: first.stimulus,
        unit: first.unit,
        ci_method: est.method,
    })
}

/// The estimates of one group, with the degrees of freedom of their t intervals.
struct Estimate {
    ln_p: f64,
    chi: f64,
    se_ln_p: f64,
    se_chi: f64,
    df_ln_p: f64,
    df_chi: f64,
    method: IntervalMethod,
}

/// The indices of each subject's ratings, if every rating names its subject.
fn subject_groups(g: &[&Rating]) -> Option<Vec<Vec<usize>>> {
    let mut by: BTreeMap<&str, Vec<usize>> = BTreeMap::new();
    for (i, r) in g.iter().enumerate() {
        by.entry(r.subject.as_deref()?).or_default().push(i);
    }
    Some(by.into_values().collect())
}

/// Pooled least squares by QR of [1, ln a].
fn pooled(la: &[f64], ly: &[f64]) -> std::result::Result<Estimate, String> {
    let n = la.len();
    let a = Matrix::from_fn(n, 2, |i, j| if j == 0 { 1.0 } else { la[i] });
    let ls = least_squares(&a, ly).map_err(|e| e.to_string())?;
    let dof = (n - 2) as f64;
    let s2 = ls.rss / dof;
    let cov = ls.unscaled_covariance();
    Ok(Estimate {
        ln_p: ls.x[0],
        chi: ls.x[1],
        se_ln_p: (s2 * cov[(0, 0)]).sqrt(),
        se_chi: (s2 * cov[(1, 1)]).sqrt(),
        df_ln_p: dof,
        df_chi: dof,
        method: IntervalMethod::Ols,
    })
}

/// The random-intercept estimator (module docs, "Fitting"): within-subject χ, subject-level ln p.
fn random_intercept(
    la: &[f64],
    ly: &[f64],
    subjects: &[Vec<usize>],
) -> std::result::Result<Estimate, String> {
    let (n, g) = (la.len(), subjects.len());
    if n < g + 2 {
        return Err(format!(
            "{n} ratings of {g} subjects: at least {} are needed for the within-subject fit",
            g + 2
        ));
    }
    let mean = |v: &[f64], idx: &[usize]| idx.iter().map(|&i| v[i]).sum::<f64>() / idx.len() as f64;
    let means: Vec<(f64, f64)> = subjects.iter().map(|s| (mean(la, s), mean(ly, s))).collect();
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (s, (mx, my)) in subjects.iter().zip(&means) {
        for &i in s {
            sxy += (la[i] - mx) * (ly[i] - my);
            sxx += (la[i] - mx).powi(2);
        }
    }
    if sxx <= 1e-24 {
        return Err(
            "every subject rated a single acceleration: χ cannot be fitted within subjects".into(),
        );
    }
    let chi = sxy / sxx;
    let mut rss = 0.0;
    for (s, (mx, my)) in subjects.iter().zip(&means) {
        for &i in s {
            rss += (ly[i] - my - chi * (la[i] - mx)).powi(2);
        }
    }
    let df_chi = (n - g - 1) as f64;
    let var_chi = rss / df_chi / sxx;
    let d: Vec<f64> = means.iter().map(|(mx, my)| my - chi * mx).collect();
    let ln_p = d.iter().sum::<f64>() / g as f64;
    let sd2 = d.iter().map(|x| (x - ln_p).powi(2)).sum::<f64>() / (g - 1) as f64;
    let xbar = means.iter().map(|m| m.0).sum::<f64>() / g as f64;
    Ok(Estimate {
        ln_p,
        chi,
        se_ln_p: (sd2 / g as f64 + xbar * xbar * var_chi).sqrt(),
        se_chi: var_chi.sqrt(),
        df_ln_p: (g - 1) as f64,
        df_chi,
        method: IntervalMethod::SubjectRandomIntercept,
    })
}

/// Mean, sample standard deviation, minimum and maximum of χ over frequency for one motion.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChiSummary {
    /// Input pattern.
    pub motion: Motion,
    /// Number of frequencies.
    pub frequencies: usize,
    /// Mean of χ.
    pub chi_mean: f64,
    /// Sample standard deviation of χ (n − 1).
    pub chi_sd: f64,
    /// Smallest χ.
    pub chi_min: f64,
    /// Largest χ.
    pub chi_max: f64,
}

/// Per-motion statistics of χ over frequency (the numbers section 3.1 quotes).
pub fn summarize(fits: &[StevensFit]) -> Vec<ChiSummary> {
    Motion::ALL
        .into_iter()
        .filter_map(|m| {
            let c: Vec<f64> = fits.iter().filter(|f| f.motion == m).map(|f| f.chi).collect();
            if c.is_empty() {
                return None;
            }
            let n = c.len() as f64;
            let mean = c.iter().sum::<f64>() / n;
            let sd = if c.len() > 1 {
                (c.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
            } else {
                0.0
            };
            Some(ChiSummary {
                motion: m,
                frequencies: c.len(),
                chi_mean: mean,
                chi_sd: sd,
                chi_min: c.iter().copied().fold(f64::INFINITY, f64::min),
                chi_max: c.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            })
        })
        .collect()
}
