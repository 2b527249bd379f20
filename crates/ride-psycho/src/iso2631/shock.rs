//! Vibration containing multiple shocks: ISO 2631-5:2018, vertical axis (clause 5 and Annex C).
//!
//! The chain from a seat's vertical acceleration a_z(t) to the probability of an adverse health
//! effect on the lumbar spine:
//!
//! 1. **Spinal response** (clause 5.2, Formulae 1 and 2): A_z = F⁻¹\[H · F\[a_z\]\] with the
//!    seat-to-spine transfer function, in s = jω (rad/s),
//!    H(s) = (1 + 2ζ₁s/ω₁ + s²/ω₁²) / Π_k (1 + 2ζ_k s/ω_k + s²/ω_k²), one complex zero
//!    (ω₁, ζ₁) = (34, 0.35) and six complex poles (31, 0.21), (230, 0.88), (260, 0.80),
//!    (320, 0.40), (380, 0.75), (420, 0.65). H(0) = 1.
//! 2. **Peaks** (clause 5.3): the largest value of A_z between two consecutive zero crossings,
//!    positive peaks only.
//! 3. **Acceleration dose** (Formula 3): D_z = 1.07 (Σ A_z,i⁶)^⅙, m/s²; the daily dose
//!    (Formula 4) D_zd = D_z (t_d/t_m)^⅙ for a record of t_m seconds standing for t_d a day.
//! 4. **Compressive dose** (Formula C.1): S_d = m_z D_zd, MPa, with m_z = 0.029 MPa·s²/m
//!    (male) or 0.025 (female).
//! 5. **Risk factor** (Formulae C.3 and C.4):
//!    R = [Σ_{i=0}^{n−1} (S_d N^⅙ / (S_u,i − S_stat))⁶]^⅙ over n years of N days, with the
//!    ultimate strength S_u,i = 6.75 − S_age (b + i) MPa at age b + i (S_age = 0.052 MPa a year
//!    male, 0.039 female) and the static stress S_stat = 9.81 m_z.
//! 6. **Probability** (Formula C.5, Table C.1): P = 1 − exp(−(R/α)^β), (α, β) = (1.613, 2.799)
//!    male, (0.959, 3.709) female.
//!
//! The year index i runs from 0, the first year at the starting age b: it reproduces Annex C's
//! male example (R = 1.22) to 1e-4, where i from 1 gives 1.233. The constants are those of the
//! standard as public implementations reproduce it (`docs/model.md`, "ISO 2631-5").
//!
//! Formula 2 is applied two ways, which agree to the difference of their interpolations
//! (tested):
//! - [`spinal_response`], for a whole record, exactly in the frequency domain: the record is
//!   padded with 4 s of zeros (the slowest pole, 31 rad/s at ζ = 0.21, decays by e⁻¹⁹ in that
//!   time) so that the discrete transform gives the linear, not the circular, response. It
//!   takes the record as band-limited, as a measured, anti-aliased one is.
//! - [`StreamingShock`], sample by sample, keeping only the peaks: H in partial fractions
//!   Σ r_k/(s − p_k) over its twelve poles, each mode discretised exactly for an input linear
//!   between samples (y ← e^{ph} y + γ₀ u_n + γ₁ (u_{n+1} − u_n), γ₀ = (e^{ph} − 1)/p,
//!   γ₁ = (e^{ph} − 1 − ph)/(p²h)). A simulation, whose samples are its whole output, uses it.
//!
//! The record must be conditioned as the standard assumes: H(0) = 1 passes a mean straight
//! through, so a DC-coupled accelerometer's 1 g has to be removed first. The horizontal axes, which the 2018
//! edition neglects, and Annex D's digital filter are not implemented.

use crate::{PsychoError, Result};
use num_complex::Complex64 as C64;
use rustfft::FftPlanner;
use serde::Serialize;

/// The lowest sampling rate the spinal response is computed at, Hz: its Nyquist frequency is
/// the 80 Hz top of the ISO 2631 range.
pub const MIN_FS_HZ: f64 = 160.0;

/// Zeros appended to the record before the transform, s (module docs).
const PAD_S: f64 = 4.0;

/// The transfer function's zero (ω₁ rad/s, ζ₁) (Formula 1).
const ZERO: (f64, f64) = (34.0, 0.35);

/// The transfer function's poles (ω_k rad/s, ζ_k) (Formula 1).
const POLES: [(f64, f64); 6] =
    [(31.0, 0.21), (230.0, 0.88), (260.0, 0.80), (320.0, 0.40), (380.0, 0.75), (420.0, 0.65)];

/// The sex a risk is assessed for: it sets m_z, the strength's fall with age and the Weibull
/// coefficients (Annex C).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Sex {
    /// The 82 kg male of Annex C.
    Male,
    /// The female of Annex C.
    Female,
}

impl std::str::FromStr for Sex {
    type Err = PsychoError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "male" => Ok(Self::Male),
            "female" => Ok(Self::Female),
            _ => Err(PsychoError::UnknownName {
                kind: "sex",
                name: s.into(),
                known: vec!["male".into(), "female".into()],
            }),
        }
    }
}

impl Sex {
    /// m_z, the compressive stress per unit of daily dose, MPa·s²/m (Formula C.2).
    pub fn m_z(self) -> f64 {
        match self {
            Self::Male => 0.029,
            Self::Female => 0.025,
        }
    }

    /// S_age, the fall of the ultimate strength a year of age, MPa (Formula C.4).
    pub fn strength_loss_per_year(self) -> f64 {
        match self {
            Self::Male => 0.052,
            Self::Female => 0.039,
        }
    }

    /// The Weibull (α, β) of the probability (Table C.1).
    pub fn weibull(self) -> (f64, f64) {
        match self {
            Self::Male => (1.613, 2.799),
            Self::Female => (0.959, 3.709),
        }
    }

    /// The R at which the probability is 10 %, 50 % and 90 %, from the Weibull
    /// (R_p = α (−ln(1 − p))^{1/β}; Table C.2 prints them rounded).
    pub fn risk_levels(self) -> [f64; 3] {
        let (alpha, beta) = self.weibull();
        [0.1, 0.5, 0.9].map(|p: f64| alpha * (-(1.0 - p).ln()).powf(1.0 / beta))
    }
}

/// Who is exposed, and for how long (Annex C).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Exposure {
    /// The sex assessed.
    pub sex: Sex,
    /// b, the age at which the exposure starts, years.
    pub start_age_years: f64,
    /// n, the years of exposure.
    pub years: u32,
    /// N, the days of exposure a year.
    pub days_per_year: f64,
    /// t_d, the daily exposure the record stands for, s; `None` takes the record as the day's
    /// whole exposure (D_zd = D_z).
    pub daily_exposure_s: Option<f64>,
}

impl Default for Exposure {
    /// Annex C's example: a male starting at 20, for 20 years of 120 days, the record being
    /// the day's exposure.
    fn default() -> Self {
        Self {
            sex: Sex::Male,
            start_age_years: 20.0,
            years: 20,
            days_per_year: 120.0,
            daily_exposure_s: None,
        }
    }
}

impl Exposure {
    /// Checks every field, and that the spine keeps a strength above its static stress over
    /// the whole exposure (Formula C.4 has S_u − S_stat > 0 only up to an age of about 124
    /// male, 166 female).
    ///
    /// # Errors
    /// [`PsychoError::Setting`] naming the field, its value and what was expected.
    pub fn check(&self) -> Result<()> {
        let bad = |key: &'static str, what: &str, v: f64, expected: &str| {
            Err(PsychoError::Setting { key, message: format!("{what} = {v}: expected {expected}") })
        };
        if !(self.start_age_years.is_finite() && self.start_age_years >= 0.0) {
            return bad("start_age", "age at the start", self.start_age_years, "≥ 0 years");
        }
        if self.years == 0 {
            return bad("years", "years of exposure", 0.0, "at least 1");
        }
        if !(self.days_per_year.is_finite() && self.days_per_year > 0.0)
            || self.days_per_year > 366.0
        {
            return bad("days_per_year", "days a year", self.days_per_year, "0 < N ≤ 366");
        }
        if let Some(t) = self.daily_exposure_s
            && !(t.is_finite() && t > 0.0 && t <= 86_400.0)
        {
            return bad("daily_exposure", "daily exposure", t, "0 < t ≤ 86400 s");
        }
        let last_age = self.start_age_years + f64::from(self.years - 1);
        if self.margin(last_age) <= 0.0 {
            return Err(PsychoError::Setting {
                key: "exposure_span",
                message: format!(
                    "an exposure up to the age of {last_age} years: the spine's ultimate \
                     strength 6.75 − {} × age MPa is then no larger than its static stress \
                     {:.4} MPa (ISO 2631-5 Formula C.4)",
                    self.sex.strength_loss_per_year(),
                    self.static_stress()
                ),
            });
        }
        Ok(())
    }

    /// S_stat = 9.81 m/s² × m_z, MPa.
    pub fn static_stress(&self) -> f64 {
        9.81 * self.sex.m_z()
    }

    /// S_u − S_stat at an age, MPa.
    fn margin(&self, age: f64) -> f64 {
        6.75 - self.sex.strength_loss_per_year() * age - self.static_stress()
    }
}

/// The seat-to-spine transfer function H at `f_hz` (Formula 1; module docs).
pub fn spine_transfer(f_hz: f64) -> C64 {
    let s = C64::new(0.0, 2.0 * std::f64::consts::PI * f_hz);
    let factor = |(w, zeta): (f64, f64)| 1.0 + 2.0 * zeta * s / w + s * s / (w * w);
    POLES.iter().fold(factor(ZERO), |h, p| h / factor(*p))
}

/// The spinal response A_z(t), m/s², of a seat's vertical acceleration `x` (m/s²) sampled at
/// `fs` Hz (Formula 2, exactly in the frequency domain; module docs).
///
/// # Errors
/// [`PsychoError::Invalid`] for an empty record, a non-finite sample or `fs` below
/// [`MIN_FS_HZ`].
pub fn spinal_response(x: &[f64], fs: f64) -> Result<Vec<f64>> {
    super::check_series(x)?;
    if !(fs.is_finite() && fs >= MIN_FS_HZ) {
        return Err(PsychoError::Invalid(format!(
            "sampled at {fs} Hz: the ISO 2631-5 spinal response needs at least {MIN_FS_HZ} Hz"
        )));
    }
    let len = (x.len() + (PAD_S * fs).ceil() as usize).next_power_of_two();
    let mut buf: Vec<C64> = x.iter().map(|v| C64::new(*v, 0.0)).collect();
    buf.resize(len, C64::new(0.0, 0.0));
    let mut planner = FftPlanner::new();
    planner.plan_fft_forward(len).process(&mut buf);
    for (k, b) in buf.iter_mut().enumerate() {
        // bins above len/2 are the negative frequencies, where H is the conjugate
        let h = spine_transfer(k.min(len - k) as f64 * fs / len as f64);
        *b *= if k <= len / 2 { h } else { h.conj() };
    }
    planner.plan_fft_inverse(len).process(&mut buf);
    let out: Vec<f64> = buf[..x.len()].iter().map(|c| c.re / len as f64).collect();
    // a record near f64::MAX overflows the transform: its NaN response would have no peaks
    if out.iter().any(|v| !v.is_finite()) {
        return Err(overflow(x.iter().fold(0.0, |m: f64, v| m.max(v.abs()))));
    }
    Ok(out)
}

/// The error of a record whose spinal response overflows.
fn overflow(largest: f64) -> PsychoError {
    PsychoError::Invalid(format!(
        "the spinal response of a record reaching {largest:e} m/s² overflows: expected a record in m/s²"
    ))
}

/// The positive peaks A_z,i of a response: the largest value between two consecutive zero
/// crossings, for each run of positive values (clause 5.3).
pub fn response_peaks(response: &[f64]) -> Vec<f64> {
    let mut peaks = vec![];
    let mut run: Option<f64> = None;
    for v in response {
        if *v > 0.0 {
            run = Some(run.map_or(*v, |m| m.max(*v)));
        } else if let Some(m) = run.take() {
            peaks.push(m);
        }
    }
    peaks.extend(run);
    peaks
}

/// D_z = 1.07 (Σ A_z,i⁶)^⅙, m/s² (Formula 3); 0 without peaks.
pub fn acceleration_dose(peaks: &[f64]) -> f64 {
    // scaled by the largest peak so that the sixth powers neither overflow nor underflow
    let top = peaks.iter().fold(0.0, |m: f64, p| m.max(p.abs()));
    if top == 0.0 {
        return 0.0;
    }
    1.07 * top * peaks.iter().map(|p| (p / top).powi(6)).sum::<f64>().powf(1.0 / 6.0)
}

/// R (Formulae C.3 and C.4) of a daily compressive dose `s_d` (MPa) over `e`'s years.
///
/// # Errors
/// [`PsychoError::Invalid`] for an exposure [`Exposure::check`] refuses.
pub fn risk_factor(s_d: f64, e: &Exposure) -> Result<f64> {
    e.check()?;
    let load = s_d * e.days_per_year.powf(1.0 / 6.0);
    let terms = (0..e.years).map(|i| load / e.margin(e.start_age_years + f64::from(i)));
    // (Σ tᵢ⁶)^⅙ as top·(Σ (tᵢ/top)⁶)^⅙: a dose whose sixth power overflows still has a finite R
    let top = terms.clone().fold(0.0, f64::max);
    if top == 0.0 {
        return Ok(0.0);
    }
    Ok(top * terms.map(|t| (t / top).powi(6)).sum::<f64>().powf(1.0 / 6.0))
}

/// P = 1 − exp(−(R/α)^β), the probability of an adverse health effect (Formula C.5).
pub fn probability(r: f64, sex: Sex) -> f64 {
    let (alpha, beta) = sex.weibull();
    1.0 - (-(r.max(0.0) / alpha).powf(beta)).exp()
}

/// One mode of H's partial fractions, discretised for a step h (module docs).
#[derive(Debug, Clone)]
struct Mode {
    /// The residue r_k.
    r: C64,
    /// e^{ph}.
    a: C64,
    /// γ₀.
    g0: C64,
    /// γ₁.
    g1: C64,
    /// The mode's state y.
    y: C64,
}

/// The six poles of H in the upper half-plane, and their residues: the other six are their
/// conjugates.
fn modes() -> Vec<(C64, C64)> {
    let pair = |(w, z): (f64, f64)| {
        let p = C64::new(-z * w, w * (1.0 - z * z).sqrt());
        [p, p.conj()]
    };
    let all: Vec<C64> = POLES.iter().flat_map(|p| pair(*p)).collect();
    let gain: f64 = POLES.iter().map(|(w, _)| w * w).product();
    let (w1, z1) = ZERO;
    let numerator = |s: C64| 1.0 + 2.0 * z1 * s / w1 + s * s / (w1 * w1);
    all.iter()
        .step_by(2)
        .enumerate()
        .map(|(k, p)| {
            let others: C64 =
                all.iter().enumerate().filter(|(j, _)| *j != 2 * k).map(|(_, q)| p - q).product();
            (*p, numerator(*p) * gain / others)
        })
        .collect()
}

/// The spinal response and its peaks, computed sample by sample (module docs): the memory is
/// that of the peaks, a few a second, not of the record.
#[derive(Debug, Clone)]
pub struct StreamingShock {
    fs: f64,
    modes: Vec<Mode>,
    last: Option<f64>,
    samples: usize,
    /// The current run of positive response, and its largest value.
    run: Option<f64>,
    peaks: Vec<f64>,
    /// The largest |sample|, m/s².
    largest: f64,
    /// Whether the response has overflowed.
    overflowed: bool,
}

impl StreamingShock {
    /// A response at rest, for samples at `fs` Hz.
    ///
    /// # Errors
    /// [`PsychoError::Invalid`] for `fs` below [`MIN_FS_HZ`].
    pub fn new(fs: f64) -> Result<Self> {
        if !(fs.is_finite() && fs >= MIN_FS_HZ) {
            return Err(PsychoError::Invalid(format!(
                "sampled at {fs} Hz: the ISO 2631-5 spinal response needs at least {MIN_FS_HZ} Hz"
            )));
        }
        let h = 1.0 / fs;
        let modes = modes()
            .into_iter()
            .map(|(p, r)| {
                let a = (p * h).exp();
                Mode { r, a, g0: (a - 1.0) / p, g1: (a - 1.0 - p * h) / (p * p * h), y: C64::ZERO }
            })
            .collect();
        Ok(Self {
            fs,
            modes,
            last: None,
            samples: 0,
            run: None,
            peaks: vec![],
            largest: 0.0,
            overflowed: false,
        })
    }

    /// Adds the next sample of the seat's vertical acceleration, m/s², and returns the spinal
    /// response A_z at it, m/s². The record starts from rest: zero before its first sample.
    pub fn push(&mut self, u: f64) -> f64 {
        // the first sample: the modes start at rest, and a held jump over no time moves none
        if let Some(prev) = self.last {
            for m in &mut self.modes {
                m.y = m.a * m.y + m.g0 * prev + m.g1 * (u - prev);
            }
        }
        self.last = Some(u);
        self.samples += 1;
        let a: f64 = 2.0 * self.modes.iter().map(|m| (m.r * m.y).re).sum::<f64>();
        self.overflowed |= !a.is_finite();
        self.largest = self.largest.max(u.abs());
        if a > 0.0 {
            self.run = Some(self.run.map_or(a, |m| m.max(a)));
        } else if let Some(m) = self.run.take() {
            self.peaks.push(m);
        }
        a
    }

    /// The assessment of the samples added, for the exposure `e`.
    ///
    /// # Errors
    /// [`PsychoError::Invalid`] for fewer than 2 samples, a non-finite peak (a non-finite
    /// sample), or an exposure [`Exposure::check`] refuses.
    pub fn finish(mut self, e: &Exposure) -> Result<ShockAssessment> {
        self.peaks.extend(self.run.take());
        if let Some(v) = self.peaks.iter().find(|v| !v.is_finite()) {
            return Err(PsychoError::Invalid(format!("a spinal response peak of {v}")));
        }
        if self.overflowed {
            return Err(overflow(self.largest));
        }
        chain(e, measured("a spinal response", self.samples, self.fs)?, &self.peaks)
    }
}

/// The assessment from the record's dose on (Formulae 4, C.1, C.3, C.5).
fn chain(e: &Exposure, measured_s: f64, peaks: &[f64]) -> Result<ShockAssessment> {
    let peak_max = peaks.iter().fold(0.0, |m: f64, p| m.max(*p));
    let d_z = acceleration_dose(peaks);
    let d_zd = e.daily_exposure_s.map_or(d_z, |t| d_z * (t / measured_s).powf(1.0 / 6.0));
    let s_d = e.sex.m_z() * d_zd;
    let r = risk_factor(s_d, e)?;
    if let Some(v) = [d_zd, s_d, r].into_iter().find(|v| !v.is_finite()) {
        return Err(PsychoError::Invalid(format!(
            "a dose of {v} from a spinal response peak of {peak_max:e} m/s²: expected a record in m/s²"
        )));
    }
    Ok(ShockAssessment {
        exposure: *e,
        measured_s,
        peaks: peaks.iter().filter(|p| **p >= 0.01 * peak_max).count(),
        peak_max,
        d_z,
        d_zd,
        s_d,
        r,
        probability: probability(r, e.sex),
        risk_levels: e.sex.risk_levels(),
    })
}

/// The ISO 2631-5 assessment of a record (module docs).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShockAssessment {
    /// Who and how long.
    pub exposure: Exposure,
    /// t_m, the record's length, s: from its first sample to its last, (N − 1)/fs.
    pub measured_s: f64,
    /// The number of positive response peaks of at least 1 % of the largest: each smaller one
    /// adds less than 1e-12 of the largest's sixth power to the dose (all enter D_z), and the
    /// smallest runs of a response decaying to rest are its numerical noise.
    pub peaks: usize,
    /// The largest of them, m/s².
    pub peak_max: f64,
    /// D_z, the acceleration dose of the record, m/s².
    pub d_z: f64,
    /// D_zd, the daily dose, m/s².
    pub d_zd: f64,
    /// S_d, the daily compressive dose, MPa.
    pub s_d: f64,
    /// R, the risk factor.
    pub r: f64,
    /// P, the probability of an adverse health effect, 0–1.
    pub probability: f64,
    /// The R of a 10 %, 50 % and 90 % probability for this sex (Table C.2).
    pub risk_levels: [f64; 3],
}

/// The assessment (module docs) of a seat's vertical acceleration `x` (m/s², conditioned:
/// zero mean) sampled at `fs` Hz, for the exposure `e`.
///
/// # Errors
/// [`PsychoError::Invalid`] as [`spinal_response`] and [`Exposure::check`].
pub fn assess(x: &[f64], fs: f64, e: &Exposure) -> Result<ShockAssessment> {
    e.check()?;
    let peaks = response_peaks(&spinal_response(x, fs)?);
    chain(e, measured("a record", x.len(), fs)?, &peaks)
}

/// The measured duration of `n` samples at `fs` Hz, s: the span from the first sample to the
/// last, (n − 1)/fs, so that a 4 s run sampled at both ends (4001 samples at 1 kHz) measures
/// 4 s, not 4.001.
///
/// # Errors
/// [`PsychoError::Invalid`] naming `what` for fewer than 2 samples, which span no time.
fn measured(what: &str, n: usize, fs: f64) -> Result<f64> {
    if n < 2 {
        return Err(PsychoError::Invalid(format!(
            "{what} of {n} samples: at least 2, to span a time"
        )));
    }
    Ok((n - 1) as f64 / fs)
}

#[cfg(test)]
#[allow(clippy::float_cmp)]
mod tests;
