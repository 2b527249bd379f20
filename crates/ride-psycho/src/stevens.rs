//! Stevens power law `DCI = p·a^χ`: fitting, summary statistics, the smooth p(f), prediction,
//! and the ratings and parameters CSV formats.
//!
//! ## Stimulus convention
//! The acceleration `a` of eq. (1) is an r.m.s. value or an amplitude, as the ratings were
//! collected: the files declare it ([`StimulusMeasure`], column `stimulus`, `rms` where absent,
//! the way ISO 2631-1 expresses vibration). A prediction rates the stimulus in the declared
//! measure; for a harmonic the amplitude is √2 times the r.m.s.
//!
//! The files also declare what kind of acceleration was rated ([`StimulusUnit`], column `unit`:
//! `m/s2`, translational, where absent; or `rad/s2`, rotational). A law fitted on one kind rates
//! only that kind: the pipeline refuses a rotational stimulus with translational parameters, and
//! weights each kind with its own ISO 2631-1 curve (Wk for vertical, We for rotational motion).
//!
//! ## Fitting (eqs. 2–4)
//! For each (motion, frequency) group the log-linear model `ln DCI = ln p + χ ln a` is fitted
//! ([`IntervalMethod`]):
//!
//! - **pooled (`ols`)**, without a `subject` column: Householder QR of A = [1, ln a]
//!   ([`ride_solver::least_squares`]); standard errors from σ̂²·(AᵀA)⁻¹ with σ̂² = RSS/(n − 2);
//!   Student's t with n − 2 degrees of freedom.
//! - **random subject intercept (`subject_random_intercept`)**, when every rating names its
//!   subject and there are at least two: `ln DCI = ln p + u_s + χ ln a + e`, with a subject's
//!   scale factor u_s shared by all their ratings. χ is the within-subject estimator (each
//!   subject's ratings centred on the subject's means), with t on N − G − 1 degrees of freedom
//!   for N ratings of G subjects; ln p is the mean over subjects of ȳ_s − χ̂·x̄_s, with variance
//!   s_d²/G + x̄²·var(χ̂) and t on G − 1 degrees of freedom. Pooling such ratings as independent
//!   understates the uncertainty of p (a test shows the coverage of both intervals).
//!
//! The interval of p is exp of the interval of ln p. R² is that of the log-linear fit.
//!
//! ## Smooth p(f) (Figure 5)
//! `ln p` is fitted, per motion, by a least-squares polynomial of degree 5 (fewer when there are
//! fewer than seven frequencies) in `ln f`: smooth, positive by construction, and following the
//! human-body resonances without wiggling between the fitted points.
//!
//! ## Prediction
//! χ(f) is interpolated linearly between fitted frequencies; p(f) is the smooth curve. Outside
//! the fitted frequencies (only with extrapolation asked for) both are held at the nearest end's
//! value: the quintic is never run beyond its data.
//! `DCI = p(f)·a^χ(f)` is returned raw, rounded to the nearest integer of Table 5's scale, and with
//! flags: below 1, above 5, acceleration outside the fitted range, frequency outside the fitted
//! range. A frequency outside the fitted range is an error unless extrapolation is asked for.

use crate::stats::t_quantile;
use crate::{PsychoError, Result};
use ride_solver::{Matrix, least_squares};
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt;

/// The input pattern a rating belongs to (docs/model.md reading R11).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Motion {
    /// All wheels in phase.
    Heave,
    /// Front and rear out of phase.
    Pitch,
    /// Left and right out of phase.
    Roll,
}

impl Motion {
    /// All three, in order.
    pub const ALL: [Motion; 3] = [Motion::Heave, Motion::Pitch, Motion::Roll];

    /// `heave`, `pitch` or `roll`.
    pub fn name(self) -> &'static str {
        match self {
            Motion::Heave => "heave",
            Motion::Pitch => "pitch",
            Motion::Roll => "roll",
        }
    }
}

impl std::str::FromStr for Motion {
    type Err = PsychoError;
    /// Parses `heave`, `pitch` or `roll`; the error lists them.
    fn from_str(s: &str) -> Result<Self> {
        Self::ALL.into_iter().find(|m| m.name() == s).ok_or_else(|| PsychoError::UnknownName {
            kind: "motion",
            name: s.into(),
            known: Self::ALL.iter().map(|m| m.name().to_string()).collect(),
        })
    }
}

impl fmt::Display for Motion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Whether the acceleration of the ratings is an r.m.s. value or an amplitude.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum StimulusMeasure {
    /// Root mean square, m/s² (the default, as ISO 2631-1 expresses vibration).
    #[default]
    Rms,
    /// Amplitude (peak of a harmonic), m/s².
    Amplitude,
}

impl StimulusMeasure {
    /// `rms` or `amplitude`.
    pub fn name(self) -> &'static str {
        match self {
            StimulusMeasure::Rms => "rms",
            StimulusMeasure::Amplitude => "amplitude",
        }
    }
    /// The measure called `s`.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "rms" => Some(Self::Rms),
            "amplitude" => Some(Self::Amplitude),
            _ => None,
        }
    }
    /// The stimulus in this measure of a harmonic of amplitude `amplitude`.
    pub fn of_harmonic(self, amplitude: f64) -> f64 {
        match self {
            StimulusMeasure::Rms => amplitude / std::f64::consts::SQRT_2,
            StimulusMeasure::Amplitude => amplitude,
        }
    }
    /// The stimulus in this measure of a narrow-band signal of r.m.s. `rms` (its amplitude is
    /// √2·rms).
    pub fn of_rms(self, rms: f64) -> f64 {
        match self {
            StimulusMeasure::Rms => rms,
            StimulusMeasure::Amplitude => rms * std::f64::consts::SQRT_2,
        }
    }
}

impl fmt::Display for StimulusMeasure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// What kind of acceleration the ratings were given for: translational (m/s²) or rotational
/// (rad/s²).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub enum StimulusUnit {
    /// Translational acceleration, m/s² (the default; the paper's seat vertical acceleration).
    #[default]
    #[serde(rename = "m/s2")]
    Translational,
    /// Rotational acceleration, rad/s² (for example seat pitch or roll).
    #[serde(rename = "rad/s2")]
    Rotational,
}

impl StimulusUnit {
    /// `m/s2` or `rad/s2`, as the files write it.
    pub fn name(self) -> &'static str {
        match self {
            StimulusUnit::Translational => "m/s2",
            StimulusUnit::Rotational => "rad/s2",
        }
    }
    /// The unit called `s` (`m/s2`, `m/s^2` or `m/s²`; `rad/s2`, `rad/s^2` or `rad/s²`).
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "m/s2" | "m/s^2" | "m/s²" => Some(Self::Translational),
            "rad/s2" | "rad/s^2" | "rad/s²" => Some(Self::Rotational),
            _ => None,
        }
    }
}

impl fmt::Display for StimulusUnit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// How the 95 % intervals of a fit were computed (module docs, "Fitting").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum IntervalMethod {
    /// Pooled least squares: the ratings are treated as independent.
    #[default]
    Ols,
    /// A random intercept per subject: within-subject χ, subject-level ln p.
    SubjectRandomIntercept,
}

impl IntervalMethod {
    /// `ols` or `subject_random_intercept`.
    pub fn name(self) -> &'static str {
        match self {
            IntervalMethod::Ols => "ols",
            IntervalMethod::SubjectRandomIntercept => "subject_random_intercept",
        }
    }
    /// The method called `s`.
    pub fn parse(s: &str) -> Option<Self> {
        [Self::Ols, Self::SubjectRandomIntercept].into_iter().find(|m| m.name() == s)
    }
}

/// One rating: a discomfort index given at one acceleration and frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct Rating {
    /// Line of the file it came from (for error messages).
    pub row: usize,
    /// Input pattern.
    pub motion: Motion,
    /// Frequency, Hz.
    pub freq_hz: f64,
    /// Acceleration stimulus, in the measure `stimulus` and the unit `unit` (m/s² or rad/s²).
    pub accel: f64,
    /// Discomfort index (Table 5 scale).
    pub dci: f64,
    /// Who rated it, if the data set says.
    pub subject: Option<String>,
    /// Whether `accel` is an r.m.s. value or an amplitude.
    pub stimulus: StimulusMeasure,
    /// Whether `accel` is translational (m/s²) or rotational (rad/s²).
    pub unit: StimulusUnit,
}

impl Rating {
    /// A rating of an anonymous subject, with an r.m.s. stimulus.
    pub fn new(row: usize, motion: Motion, freq_hz: f64, accel: f64, dci: f64) -> Self {
        Self {
            row,
            motion,
            freq_hz,
            accel,
            dci,
            subject: None,
            stimulus: StimulusMeasure::Rms,
            unit: StimulusUnit::Translational,
        }
    }
}

/// A CSV reader over `text` (fields trimmed) and its header row.
fn open_csv(text: &str) -> Result<(csv::Reader<&[u8]>, csv::StringRecord)> {
    let mut rdr = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(text.as_bytes());
    let headers = rdr
        .headers()
        .map_err(|e| PsychoError::File(format!("cannot read the header: {e}")))?
        .clone();
    Ok((rdr, headers))
}

/// The finite number in column `c` of a CSV record, or an error naming the row and column.
fn cell_number(rec: &csv::StringRecord, c: usize, name: &str, row: usize) -> Result<f64> {
    let s = rec.get(c).unwrap_or("");
    let v: f64 = s.parse().map_err(|_| PsychoError::Row {
        row,
        message: format!("{name} = `{s}` is not a number"),
    })?;
    if !v.is_finite() {
        return Err(PsychoError::Row {
            row,
            message: format!("{name} = {v}: expected a finite value"),
        });
    }
    Ok(v)
}

/// The motion in column `c` of a CSV record, or an error naming the row.
fn cell_motion(rec: &csv::StringRecord, c: usize, row: usize) -> Result<Motion> {
    let m = rec.get(c).unwrap_or("");
    m.parse::<Motion>().map_err(|_| PsychoError::Row {
        row,
        message: format!("motion = `{m}`: expected heave, pitch or roll"),
    })
}

/// The optional `stimulus` column.
fn stimulus_column(headers: &csv::StringRecord) -> Option<usize> {
    headers.iter().position(|h| h == "stimulus")
}

/// The stimulus measure of a record (`rms` where the column is absent).
fn cell_stimulus(rec: &csv::StringRecord, c: Option<usize>, row: usize) -> Result<StimulusMeasure> {
    let Some(c) = c else { return Ok(StimulusMeasure::Rms) };
    let v = rec.get(c).unwrap_or("");
    StimulusMeasure::parse(v).ok_or_else(|| PsychoError::Row {
        row,
        message: format!("stimulus = `{v}`: expected rms or amplitude"),
    })
}

/// The stimulus unit of a record (`m/s2` where the column is absent).
fn cell_unit(rec: &csv::StringRecord, c: Option<usize>, row: usize) -> Result<StimulusUnit> {
    let Some(c) = c else { return Ok(StimulusUnit::Translational) };
    let v = rec.get(c).unwrap_or("");
    StimulusUnit::parse(v).ok_or_else(|| PsychoError::Row {
        row,
        message: format!("unit = `{v}`: expected m/s2 (translational) or rad/s2 (rotational)"),
    })
}

/// One value of column `key` for a whole file: mixing r.m.s. and amplitudes, or translational
/// and rotational accelerations, is an error.
fn one_per_file<T: Copy + PartialEq + Default + fmt::Display>(
    key: &str,
    rows: impl Iterator<Item = (usize, T)>,
) -> Result<T> {
    let mut first: Option<T> = None;
    for (row, m) in rows {
        match first {
            None => first = Some(m),
            Some(f) if f != m => {
                return Err(PsychoError::Row {
                    row,
                    message: format!("{key} = {m}, but earlier rows say {f}: one file, one {key}"),
                });
            }
            _ => {}
        }
    }
    Ok(first.unwrap_or_default())
}

/// Parses a ratings CSV: header required, columns `motion,freq_hz,accel,dci` in any order; an
/// optional `subject` column (every rating's subject, for the random-intercept intervals) and an
/// optional `stimulus` column (`rms` or `amplitude`, one value for the whole file; `rms` where
/// absent) and an optional `unit` column (`m/s2` or `rad/s2`, one value for the whole file;
/// `m/s2` where absent); other columns are ignored.
///
/// # Errors
/// [`PsychoError::File`] for an empty file or a missing column, [`PsychoError::Row`] for
/// non-numeric text, an unknown motion, or a value that is not finite and positive.
pub fn parse_ratings(text: &str) -> Result<Vec<Rating>> {
    let (mut rdr, headers) = open_csv(text)?;
    if headers.is_empty() || (headers.len() == 1 && headers[0].is_empty()) {
        return Err(PsychoError::File(
            "the file is empty: expected a header motion,freq_hz,accel,dci".into(),
        ));
    }
    let col = |name: &str| {
        headers.iter().position(|h| h == name).ok_or_else(|| {
            PsychoError::File(format!(
                "missing column `{name}` (the header has: {})",
                headers.iter().collect::<Vec<_>>().join(", ")
            ))
        })
    };
    let (cm, cf, ca, cd) = (col("motion")?, col("freq_hz")?, col("accel")?, col("dci")?);
    let (cs, cst) = (headers.iter().position(|h| h == "subject"), stimulus_column(&headers));
    let cu = headers.iter().position(|h| h == "unit");
    let mut out = vec![];
    for (i, rec) in rdr.records().enumerate() {
        let row = i + 2;
        let rec = rec.map_err(|e| PsychoError::Row { row, message: e.to_string() })?;
        let get = |c: usize, name: &str| -> Result<f64> {
            let v = cell_number(&rec, c, name, row)?;
            if v <= 0.0 {
                return Err(PsychoError::Row {
                    row,
                    message: format!("{name} = {v}: expected a finite value > 0"),
                });
            }
            Ok(v)
        };
        let motion = cell_motion(&rec, cm, row)?;
        let subject = match cs.map(|c| rec.get(c).unwrap_or("")) {
            Some("") => {
                return Err(PsychoError::Row {
                    row,
                    message: "subject is empty: name the subject of every rating".into(),
                });
            }
            other => other.map(str::to_string),
        };
        out.push(Rating {
            row,
            motion,
            freq_hz: get(cf, "freq_hz")?,
            accel: get(ca, "accel")?,
            dci: get(cd, "dci")?,
            subject,
            stimulus: cell_stimulus(&rec, cst, row)?,
            unit: cell_unit(&rec, cu, row)?,
        });
    }
    if out.is_empty() {
        return Err(PsychoError::File("the file has a header but no ratings".into()));
    }
    one_per_file("stimulus", out.iter().map(|r| (r.row, r.stimulus)))?;
    one_per_file("unit", out.iter().map(|r| (r.row, r.unit)))?;
    Ok(out)
}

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

/// Column names of the fitted-parameter file, in order.
pub const PARAMS_COLUMNS: [&str; 17] = [
    "motion",
    "freq_hz",
    "p",
    "chi",
    "r2",
    "n",
    "se_ln_p",
    "se_chi",
    "chi_ci95_lo",
    "chi_ci95_hi",
    "p_ci95_lo",
    "p_ci95_hi",
    "accel_min",
    "accel_max",
    "stimulus",
    "unit",
    "ci_method",
];

/// Writes fitted parameters as CSV (columns [`PARAMS_COLUMNS`]), numbers at full precision.
pub fn params_to_csv(fits: &[StevensFit]) -> String {
    let mut w = csv::Writer::from_writer(vec![]);
    // writing to memory cannot fail; a failure would only drop the rows after it
    let _ = w.write_record(PARAMS_COLUMNS);
    for f in fits {
        let mut rec = vec![f.motion.to_string()];
        rec.extend(f.values().iter().map(|x| fmt10(*x)));
        rec.extend(f.labels().map(str::to_string));
        let _ = w.write_record(&rec);
    }
    String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default()
}

impl StevensFit {
    /// The text columns of [`PARAMS_COLUMNS`] after the numbers: `stimulus`, `unit` and
    /// `ci_method`, in that order.
    pub fn labels(&self) -> [&'static str; 3] {
        [self.stimulus.name(), self.unit.name(), self.ci_method.name()]
    }

    /// The numeric columns of [`PARAMS_COLUMNS`] (all but `motion`, `stimulus`, `unit` and
    /// `ci_method`), in that order.
    pub fn values(&self) -> [f64; 13] {
        [
            self.freq_hz,
            self.p,
            self.chi,
            self.r2,
            self.n as f64,
            self.se_ln_p,
            self.se_chi,
            self.chi_ci95_lo,
            self.chi_ci95_hi,
            self.p_ci95_lo,
            self.p_ci95_hi,
            self.accel_min,
            self.accel_max,
        ]
    }
}

/// The shortest decimal that reads back to the same f64 (full precision); an empty cell for an
/// unknown value (the R² or acceleration range of hand-written parameters), which
/// [`parse_params`] reads back as unknown.
fn fmt10(v: f64) -> String {
    if v.is_finite() { format!("{v}") } else { String::new() }
}

/// Parses a fitted-parameter file. Required columns: `motion,freq_hz,p,chi`; `r2`, `n` and the
/// uncertainty and range columns are read when present (a hand-written file may give p and χ
/// only; its acceleration range is then unknown and never flagged).
///
/// # Errors
/// [`PsychoError::File`] for an empty file or a missing column, [`PsychoError::Row`] for a bad
/// value or a repeated (motion, frequency).
pub fn parse_params(text: &str) -> Result<Vec<StevensFit>> {
    let (mut rdr, headers) = open_csv(text)?;
    let col = |name: &str| headers.iter().position(|h| h == name);
    let need = |name: &str| {
        col(name).ok_or_else(|| {
            PsychoError::File(format!(
                "missing column `{name}` (expected at least motion,freq_hz,p,chi)"
            ))
        })
    };
    let (cm, cf, cp, cc) = (need("motion")?, need("freq_hz")?, need("p")?, need("chi")?);
    let (cst, cmeth, cu) = (stimulus_column(&headers), col("ci_method"), col("unit"));
    let mut out: Vec<StevensFit> = vec![];
    for (i, rec) in rdr.records().enumerate() {
        let row = i + 2;
        let rec = rec.map_err(|e| PsychoError::Row { row, message: e.to_string() })?;
        let num = |c: usize, name: &str| cell_number(&rec, c, name, row);
        // an absent column or an empty cell (an unknown value: a hand-written file's R² or
        // range, written back by `params_to_csv`) takes the default
        let opt = |name: &str, default: f64| -> Result<f64> {
            match col(name) {
                Some(c) if !rec.get(c).unwrap_or("").is_empty() => num(c, name),
                _ => Ok(default),
            }
        };
        let motion = cell_motion(&rec, cm, row)?;
        let (freq_hz, p, chi) = (num(cf, "freq_hz")?, num(cp, "p")?, num(cc, "chi")?);
        if freq_hz <= 0.0 || p <= 0.0 {
            return Err(PsychoError::Row {
                row,
                message: format!("freq_hz = {freq_hz}, p = {p}: expected both > 0"),
            });
        }
        let n = opt("n", 0.0)?;
        let (accel_min, accel_max) = (opt("accel_min", 0.0)?, opt("accel_max", f64::INFINITY)?);
        check_fit_values(row, chi, n, accel_min, accel_max)?;
        out.push(StevensFit {
            motion,
            freq_hz,
            p,
            chi,
            r2: opt("r2", f64::NAN)?,
            n: n as usize,
            se_ln_p: opt("se_ln_p", 0.0)?,
            se_chi: opt("se_chi", 0.0)?,
            chi_ci95_lo: opt("chi_ci95_lo", chi)?,
            chi_ci95_hi: opt("chi_ci95_hi", chi)?,
            p_ci95_lo: opt("p_ci95_lo", p)?,
            p_ci95_hi: opt("p_ci95_hi", p)?,
            accel_min,
            accel_max,
            stimulus: cell_stimulus(&rec, cst, row)?,
            unit: cell_unit(&rec, cu, row)?,
            ci_method: match cmeth.map(|c| rec.get(c).unwrap_or("")) {
                None => IntervalMethod::Ols,
                Some(v) => IntervalMethod::parse(v).ok_or_else(|| PsychoError::Row {
                    row,
                    message: format!("ci_method = `{v}`: expected ols or subject_random_intercept"),
                })?,
            },
        });
    }
    if out.is_empty() {
        return Err(PsychoError::File("the parameters file has no rows".into()));
    }
    one_per_file("stimulus", out.iter().enumerate().map(|(k, f)| (k + 2, f.stimulus)))?;
    one_per_file("unit", out.iter().enumerate().map(|(k, f)| (k + 2, f.unit)))?;
    check_repeats(&out)?;
    Ok(out)
}

/// Values no fit can give: χ outside (0, [`CHI_MAX`]], a fractional or negative n, or an
/// acceleration range that is negative or reversed.
fn check_fit_values(row: usize, chi: f64, n: f64, accel_min: f64, accel_max: f64) -> Result<()> {
    let bad = |message: String| Err(PsychoError::Row { row, message });
    if !(chi > 0.0 && chi <= CHI_MAX) {
        return bad(format!(
            "chi = {chi}: expected 0 < chi ≤ {CHI_MAX} (Stevens exponents of vibration \
             discomfort lie near 0.3–1.5)"
        ));
    }
    if n < 0.0 || n.fract() != 0.0 {
        return bad(format!("n = {n}: expected a whole number of ratings ≥ 0"));
    }
    if !(accel_min >= 0.0 && accel_min <= accel_max) {
        return bad(format!(
            "accel_min = {accel_min}, accel_max = {accel_max}: expected 0 ≤ accel_min ≤ accel_max"
        ));
    }
    Ok(())
}

/// A repeated (motion, frequency), found by sorting: O(n log n); row k of `out` is line k + 2.
fn check_repeats(out: &[StevensFit]) -> Result<()> {
    let mut order: Vec<usize> = (0..out.len()).collect();
    order.sort_by(|&a, &b| {
        out[a].motion.cmp(&out[b].motion).then(out[a].freq_hz.total_cmp(&out[b].freq_hz))
    });
    for w in order.windows(2) {
        let (a, b) = (&out[w[0]], &out[w[1]]);
        if a.motion == b.motion && same_frequency(a.freq_hz, b.freq_hz) {
            return Err(PsychoError::Row {
                row: w[0].max(w[1]) + 2,
                message: format!("{} at {} Hz appears twice", b.motion, b.freq_hz),
            });
        }
    }
    Ok(())
}

/// Flags of a prediction. Each says why the value needs care; none changes it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct Flags {
    /// The raw DCI is below 1, the bottom of Table 5's scale.
    pub below_scale: bool,
    /// The raw DCI is above 5, the top of Table 5's scale.
    pub above_scale: bool,
    /// The acceleration is outside the range of the fitted ratings at this frequency.
    pub accel_outside_fit: bool,
    /// The frequency is outside the fitted frequencies (only with extrapolation allowed).
    pub freq_outside_fit: bool,
}

impl Flags {
    /// `;`-separated names of the raised flags, empty if none.
    pub fn to_text(self) -> String {
        let mut v = vec![];
        if self.below_scale {
            v.push("below_scale");
        }
        if self.above_scale {
            v.push("above_scale");
        }
        if self.accel_outside_fit {
            v.push("accel_outside_fit");
        }
        if self.freq_outside_fit {
            v.push("freq_outside_fit");
        }
        v.join(";")
    }
}

/// A predicted discomfort index.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Prediction {
    /// p(f)·a^χ(f).
    pub raw: f64,
    /// `raw` rounded to the nearest integer (Table 5's scale), not clipped.
    pub rounded: f64,
    /// Why the value needs care.
    pub flags: Flags,
    /// The constant used, p(f).
    pub p: f64,
    /// The exponent used, χ(f).
    pub chi: f64,
}

#[derive(Debug, Clone, PartialEq)]
struct MotionModel {
    freqs: Vec<f64>,
    chi: Vec<f64>,
    accel_min: Vec<f64>,
    accel_max: Vec<f64>,
    /// Coefficients of ln p as a polynomial in ln f, lowest order first.
    ln_p_poly: Vec<f64>,
}

/// Stevens parameters as a function of frequency, per motion: the model predictions use.
#[derive(Debug, Clone, PartialEq)]
pub struct StevensModel {
    motions: BTreeMap<Motion, MotionModel>,
    stimulus: StimulusMeasure,
    unit: StimulusUnit,
}

/// Degree of the smooth ln p(ln f) polynomial.
pub const SMOOTH_DEGREE: usize = 5;

impl StevensModel {
    /// Builds the model from fitted (or hand-written) parameters.
    ///
    /// # Errors
    /// [`PsychoError::File`] if no parameters are given, or the smooth fit of p fails.
    pub fn new(fits: &[StevensFit]) -> Result<Self> {
        if fits.is_empty() {
            return Err(PsychoError::File("no Stevens parameters".into()));
        }
        let stimulus = one_per_file("stimulus", fits.iter().map(|f| (0, f.stimulus)))
            .map_err(|_| PsychoError::File("the fits mix r.m.s. and amplitude stimuli".into()))?;
        let unit = one_per_file("unit", fits.iter().map(|f| (0, f.unit))).map_err(|_| {
            PsychoError::File("the fits mix translational and rotational stimuli".into())
        })?;
        let mut motions = BTreeMap::new();
        for m in Motion::ALL {
            let mut f: Vec<&StevensFit> = fits.iter().filter(|x| x.motion == m).collect();
            if f.is_empty() {
                continue;
            }
            f.sort_by(|a, b| a.freq_hz.total_cmp(&b.freq_hz));
            let lf: Vec<f64> = f.iter().map(|x| x.freq_hz.ln()).collect();
            let lp: Vec<f64> = f.iter().map(|x| x.p.ln()).collect();
            let deg = SMOOTH_DEGREE.min(f.len().saturating_sub(2)).min(f.len() - 1);
            let ln_p_poly = poly_fit(&lf, &lp, deg)
                .map_err(|e| PsychoError::File(format!("smooth p(f) for {m}: {e}")))?;
            motions.insert(
                m,
                MotionModel {
                    freqs: f.iter().map(|x| x.freq_hz).collect(),
                    chi: f.iter().map(|x| x.chi).collect(),
                    accel_min: f.iter().map(|x| x.accel_min).collect(),
                    accel_max: f.iter().map(|x| x.accel_max).collect(),
                    ln_p_poly,
                },
            );
        }
        Ok(Self { motions, stimulus, unit })
    }

    /// Whether the model rates r.m.s. values or amplitudes.
    pub fn stimulus(&self) -> StimulusMeasure {
        self.stimulus
    }

    /// Whether the model rates translational (m/s²) or rotational (rad/s²) acceleration.
    pub fn unit(&self) -> StimulusUnit {
        self.unit
    }

    /// The smooth constant p(f).
    pub fn p_smooth(&self, m: Motion, freq_hz: f64) -> Option<f64> {
        let mm = self.motions.get(&m)?;
        let x = freq_hz.ln();
        Some(mm.ln_p_poly.iter().rev().fold(0.0, |acc, c| acc * x + c).exp())
    }

    /// The exponent χ(f), linear between fitted frequencies (constant beyond the ends).
    pub fn chi(&self, m: Motion, freq_hz: f64) -> Option<f64> {
        let mm = self.motions.get(&m)?;
        Some(interp(&mm.freqs, &mm.chi, freq_hz))
    }

    /// Predicts the discomfort index for motion `m` at `freq_hz` and acceleration `accel` (m/s²,
    /// in the model's [`StevensModel::stimulus`] measure).
    ///
    /// # Errors
    /// [`PsychoError::OutOfRange`] when the model has no parameters for `m`, when `accel` is not
    /// finite and ≥ 0, or when `freq_hz` lies outside the fitted range and `extrapolate` is
    /// false.
    pub fn predict(
        &self,
        m: Motion,
        freq_hz: f64,
        accel: f64,
        extrapolate: bool,
    ) -> Result<Prediction> {
        let mm = self
            .motions
            .get(&m)
            .ok_or_else(|| PsychoError::OutOfRange(format!("no Stevens parameters for {m}")))?;
        // a = 0 (no stimulus, e.g. the pitch part of a pure heave input) predicts DCI = 0, flagged
        if !(accel.is_finite() && accel >= 0.0) {
            return Err(PsychoError::OutOfRange(format!(
                "acceleration {accel} m/s² at {freq_hz} Hz ({m}): expected a finite value ≥ 0"
            )));
        }
        let (lo, hi) = (mm.freqs[0], mm.freqs[mm.freqs.len() - 1]);
        let outside = freq_hz < lo * (1.0 - 1e-12) || freq_hz > hi * (1.0 + 1e-12);
        if outside && !extrapolate {
            return Err(PsychoError::Extrapolation { motion: m.to_string(), freq_hz, lo, hi });
        }
        // beyond the fitted frequencies p is held at the end value, like χ
        let p = self.p_smooth(m, freq_hz.clamp(lo, hi)).unwrap_or(f64::NAN);
        let chi = interp(&mm.freqs, &mm.chi, freq_hz);
        let raw = p * accel.powf(chi);
        if !raw.is_finite() {
            // e.g. a = 0 with a hand-written χ ≤ 0: no number to report
            return Err(PsychoError::OutOfRange(format!(
                "{m} at {freq_hz} Hz: p·a^χ = {p}·{accel}^{chi} is not finite"
            )));
        }
        let amin = interp(&mm.freqs, &mm.accel_min, freq_hz);
        let amax = interp(&mm.freqs, &mm.accel_max, freq_hz);
        let flags = Flags {
            below_scale: raw < 1.0,
            above_scale: raw > 5.0,
            accel_outside_fit: accel < amin || accel > amax,
            freq_outside_fit: outside,
        };
        Ok(Prediction { raw, rounded: raw.round(), flags, p, chi })
    }
}

/// Piecewise-linear interpolation, constant beyond the ends.
fn interp(x: &[f64], y: &[f64], v: f64) -> f64 {
    if v <= x[0] {
        return y[0];
    }
    if v >= x[x.len() - 1] {
        return y[y.len() - 1];
    }
    let k = x.partition_point(|a| *a <= v);
    let (x0, x1, y0, y1) = (x[k - 1], x[k], y[k - 1], y[k]);
    if !y0.is_finite() || !y1.is_finite() {
        return if v - x0 < x1 - v { y0 } else { y1 };
    }
    y0 + (y1 - y0) * (v - x0) / (x1 - x0)
}

/// Least-squares polynomial of degree `deg` through (x, y), by QR on a scaled Vandermonde matrix.
fn poly_fit(
    x: &[f64],
    y: &[f64],
    deg: usize,
) -> std::result::Result<Vec<f64>, ride_solver::SolveError> {
    // centre and scale x for conditioning, then expand back to powers of x
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let half = x.iter().map(|v| (v - mean).abs()).fold(0.0, f64::max).max(1e-12);
    let u: Vec<f64> = x.iter().map(|v| (v - mean) / half).collect();
    let a = Matrix::from_fn(n, deg + 1, |i, j| u[i].powi(j as i32));
    let c = least_squares(&a, y)?.x;
    // p(x) = Σ c_j ((x − mean)/half)^j, expanded by the binomial theorem
    let mut out = vec![0.0; deg + 1];
    for (j, cj) in c.iter().enumerate() {
        for (k, o) in out.iter_mut().enumerate().take(j + 1) {
            let binom = (0..k).fold(1.0, |b, i| b * (j - i) as f64 / (i + 1) as f64);
            *o += cj * binom * (-mean).powi((j - k) as i32) / half.powi(j as i32);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn poly_fit_recovers_a_cubic() {
        let x: Vec<f64> = (0..10).map(|i| 0.2 * i as f64).collect();
        let y: Vec<f64> = x.iter().map(|v| 1.0 - 2.0 * v + 0.5 * v * v + 0.1 * v * v * v).collect();
        let c = poly_fit(&x, &y, 3).unwrap();
        for (a, b) in c.iter().zip([1.0, -2.0, 0.5, 0.1]) {
            assert!((a - b).abs() < 1e-10, "{c:?}");
        }
    }

    /// Issue 14, class 7 (garbage accepted): values no fit can give are refused with the range.
    #[test]
    fn parameter_files_with_impossible_values_are_refused() {
        let head = "motion,freq_hz,p,chi,n,accel_min,accel_max\n";
        for (row, needle) in [
            ("heave,2,1.5,-50,10,0.1,1", "chi = -50: expected 0 < chi ≤ 5"),
            ("heave,2,1.5,0,10,0.1,1", "chi = 0"),
            ("heave,2,1.5,0.5,-7,0.1,1", "n = -7: expected a whole number"),
            ("heave,2,1.5,0.5,2.5,0.1,1", "n = 2.5"),
            ("heave,2,1.5,0.5,10,2,1", "accel_min = 2, accel_max = 1"),
            ("heave,2,1.5,0.5,10,-1,1", "accel_min = -1"),
        ] {
            let e = parse_params(&format!("{head}{row}\n")).unwrap_err().to_string();
            assert!(e.contains(needle) && e.contains("row 2"), "{row}: {e}");
        }
        assert!(parse_params(&format!("{head}heave,2,1.5,0.5,10,0.1,1\n")).is_ok());
    }

    #[test]
    fn the_unit_column_is_one_per_file_and_round_trips() {
        let fits = parse_params(
            "motion,freq_hz,p,chi,unit\npitch,2,1.5,0.5,rad/s²\npitch,4,1.5,0.5,rad/s2\n",
        )
        .unwrap();
        assert!(fits.iter().all(|f| f.unit == StimulusUnit::Rotational));
        // written and read back: the same file (R² of hand-written parameters is unknown: NaN,
        // an empty cell, which no `==` on the structs can compare)
        let text = params_to_csv(&fits);
        assert_eq!(params_to_csv(&parse_params(&text).unwrap()), text);
        assert!(text.contains(",rad/s2,"), "{text}");
        assert_eq!(StevensModel::new(&fits).unwrap().unit(), StimulusUnit::Rotational);
        let e = parse_params(
            "motion,freq_hz,p,chi,unit\npitch,2,1.5,0.5,rad/s2\npitch,4,1.5,0.5,m/s2\n",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("unit = m/s2, but earlier rows say rad/s2"), "{e}");
        let e = parse_params("motion,freq_hz,p,chi,unit\npitch,2,1.5,0.5,deg/s2\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("unit = `deg/s2`: expected m/s2"), "{e}");
        let r = parse_ratings("motion,freq_hz,accel,dci,unit\nroll,2,0.5,2,rad/s2\n").unwrap();
        assert_eq!(r[0].unit, StimulusUnit::Rotational);
    }

    #[test]
    fn interp_is_linear_inside_and_constant_outside() {
        let (x, y) = ([1.0, 2.0, 4.0], [0.0, 1.0, 3.0]);
        assert!((interp(&x, &y, 3.0) - 2.0).abs() < 1e-15);
        assert!((interp(&x, &y, 0.5) - 0.0).abs() < 1e-15);
        assert!((interp(&x, &y, 9.0) - 3.0).abs() < 1e-15);
    }
}
