//! ISO 2631-1 frequency weightings from the analog transfer functions of ISO 8041-1, and the
//! metrics built on them.
//!
//! Each weighting is the product of four stages in s = j2πf (ISO 8041-1:2017 clause 5,
//! Table 3; ISO 2631-1:1997 Annex A):
//!
//! | stage | transfer function |
//! |---|---|
//! | high-pass band limit | H_h = s² / (s² + ω₁ s/Q₁ + ω₁²), Q₁ = 1/√2 |
//! | low-pass band limit | H_l = ω₂² / (s² + ω₂ s/Q₂ + ω₂²), Q₂ = 1/√2 |
//! | acceleration-velocity transition | H_t = (1 + s/ω₃) / (1 + s/(Q₄ω₄) + s²/ω₄²) |
//! | upward step | H_s = (s² + ω₅ s/Q₅ + ω₅²)/(s² + ω₆ s/Q₆ + ω₆²) |
//!
//! times a gain K. A stage whose frequency is given as ∞ is 1 (H_t reduces to its denominator
//! when only f₃ is infinite).
//!
//! | curve | use | f₁ | f₂ | f₃ | f₄ | Q₄ | f₅ | Q₅ | f₆ | Q₆ | K |
//! |---|---|---|---|---|---|---|---|---|---|---|---|
//! | Wk | z seat, vertical | 0.4 | 100 | 12.5 | 12.5 | 0.63 | 2.37 | 0.91 | 3.35 | 0.91 | 1 |
//! | Wd | x, y seat | 0.4 | 100 | 2.0 | 2.0 | 0.63 | ∞ | | ∞ | | 1 |
//! | Wf | motion sickness | 0.08 | 0.63 | ∞ | 0.25 | 0.86 | 0.0625 | 0.80 | 0.1 | 0.80 | 1 |
//! | Wc | seat back x | 0.4 | 100 | 8.0 | 8.0 | 0.63 | ∞ | | ∞ | | 1 |
//! | We | rotations | 0.4 | 100 | 1.0 | 1.0 | 0.63 | ∞ | | ∞ | | 1 |
//! | Wj | head, recumbent | 0.4 | 100 | ∞ | ∞ | | 3.75 | 0.91 | 5.32 | 0.91 | 1 |
//! | Wb | vertical, railway (ISO 2631-4, BS 6841) | 0.4 | 100 | 16 | 16 | 0.55 | 2.5 | 0.9 | 4.0 | 0.95 | 1.024 |
//!
//! Wk, Wd and We are checked against ISO 8041-1 Annex B to 1e-3 relative; Wb, Wc, Wf and Wj
//! against their asymptotes only (no table ships with the toolkit).

mod digital;
mod evaluation;
pub mod health;
pub mod shock;

use evaluation::check_series;
pub use evaluation::{
    Evaluation, Integration, MAX_WINDOW_SAMPLES, ShockFlags, StreamingEvaluation, crest_factor,
    evaluate, running_rms, vdv,
};

use crate::{PsychoError, Result};
use num_complex::Complex64 as C64;
use std::f64::consts::{FRAC_1_SQRT_2, PI};

/// An ISO 2631 frequency weighting.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
pub enum Weighting {
    /// Vertical (z) acceleration, seated or standing: comfort and health.
    Wk,
    /// Horizontal (x, y) acceleration.
    Wd,
    /// Motion sickness, vertical.
    Wf,
    /// Seat-back x acceleration.
    Wc,
    /// Rotational acceleration (roll, pitch, yaw), rad/s².
    We,
    /// Vertical head vibration, recumbent.
    Wj,
    /// Vertical acceleration, railway vehicles (ISO 2631-4).
    Wb,
}

/// The parameters of one weighting, frequencies in Hz (`f64::INFINITY` for an absent stage).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameters {
    /// High-pass band-limit corner, Hz.
    pub f1: f64,
    /// Low-pass band-limit corner, Hz.
    pub f2: f64,
    /// Transition numerator corner, Hz.
    pub f3: f64,
    /// Transition denominator corner, Hz.
    pub f4: f64,
    /// Transition quality factor.
    pub q4: f64,
    /// Upward-step numerator corner, Hz.
    pub f5: f64,
    /// Upward-step numerator quality factor.
    pub q5: f64,
    /// Upward-step denominator corner, Hz.
    pub f6: f64,
    /// Upward-step denominator quality factor.
    pub q6: f64,
    /// Gain.
    pub k: f64,
}

const INF: f64 = f64::INFINITY;

impl std::str::FromStr for Weighting {
    type Err = crate::PsychoError;
    /// Parses `Wk`, `wk`, …; the error lists every curve.
    fn from_str(s: &str) -> Result<Self> {
        Self::ALL.into_iter().find(|w| w.name().eq_ignore_ascii_case(s)).ok_or_else(|| {
            crate::PsychoError::UnknownName {
                kind: "curve",
                name: s.into(),
                known: Self::ALL.iter().map(|w| w.name().to_string()).collect(),
            }
        })
    }
}

impl Weighting {
    /// All seven.
    pub const ALL: [Weighting; 7] = [
        Weighting::Wk,
        Weighting::Wd,
        Weighting::Wf,
        Weighting::Wc,
        Weighting::We,
        Weighting::Wj,
        Weighting::Wb,
    ];

    /// `Wk`, `Wd`, …
    pub fn name(self) -> &'static str {
        match self {
            Weighting::Wk => "Wk",
            Weighting::Wd => "Wd",
            Weighting::Wf => "Wf",
            Weighting::Wc => "Wc",
            Weighting::We => "We",
            Weighting::Wj => "Wj",
            Weighting::Wb => "Wb",
        }
    }

    /// The ISO 8041-1 parameters (table in the module docs).
    pub fn parameters(self) -> Parameters {
        let p = |f1, f2, f3, f4, q4, f5, q5, f6, q6, k| Parameters {
            f1,
            f2,
            f3,
            f4,
            q4,
            f5,
            q5,
            f6,
            q6,
            k,
        };
        match self {
            Weighting::Wk => p(0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91, 1.0),
            Weighting::Wd => p(0.4, 100.0, 2.0, 2.0, 0.63, INF, 1.0, INF, 1.0, 1.0),
            Weighting::Wf => p(0.08, 0.63, INF, 0.25, 0.86, 0.0625, 0.80, 0.1, 0.80, 1.0),
            Weighting::Wc => p(0.4, 100.0, 8.0, 8.0, 0.63, INF, 1.0, INF, 1.0, 1.0),
            Weighting::We => p(0.4, 100.0, 1.0, 1.0, 0.63, INF, 1.0, INF, 1.0, 1.0),
            Weighting::Wj => p(0.4, 100.0, INF, INF, 1.0, 3.75, 0.91, 5.32, 0.91, 1.0),
            Weighting::Wb => p(0.4, 100.0, 16.0, 16.0, 0.55, 2.5, 0.9, 4.0, 0.95, 1.024),
        }
    }

    /// The band-limiting stages H_h·H_l at `freq_hz`.
    pub fn band_limit(self, freq_hz: f64) -> C64 {
        let p = self.parameters();
        let s = C64::new(0.0, 2.0 * PI * freq_hz);
        high_pass(s, p.f1) * low_pass(s, p.f2)
    }

    /// The complex weighting W(j2πf) at `freq_hz`.
    pub fn response(self, freq_hz: f64) -> C64 {
        self.transfer(C64::new(0.0, 2.0 * PI * freq_hz))
    }

    /// The analog transfer function W(s) at any complex `s`, rad/s.
    pub fn transfer(self, s: C64) -> C64 {
        let p = self.parameters();
        p.k * self.stages(p).iter().map(|st| st.at(s)).product::<C64>()
    }

    /// The weighting's stages, each a numerator over a monic quadratic (module docs).
    fn stages(self, p: Parameters) -> Vec<Stage> {
        let w = |f: f64| 2.0 * PI * f;
        let mut out = vec![Stage { num: [0.0, 0.0, 1.0], wc: w(p.f1), q: FRAC_1_SQRT_2 }];
        if p.f2.is_finite() {
            out.push(Stage { num: [w(p.f2).powi(2), 0.0, 0.0], wc: w(p.f2), q: FRAC_1_SQRT_2 });
        }
        if p.f4.is_finite() {
            // (1 + s/ω₃)/(1 + s/(Q₄ω₄) + s²/ω₄²) = ω₄²(1 + s/ω₃)/(s² + ω₄ s/Q₄ + ω₄²)
            let w4 = w(p.f4);
            let c1 = if p.f3.is_finite() { w4 * w4 / w(p.f3) } else { 0.0 };
            out.push(Stage { num: [w4 * w4, c1, 0.0], wc: w4, q: p.q4 });
        }
        if p.f5.is_finite() {
            let w5 = w(p.f5);
            out.push(Stage { num: [w5 * w5, w5 / p.q5, 1.0], wc: w(p.f6), q: p.q6 });
        }
        out
    }

    /// W(s) = Σ_m σ_m/(s − μ_m): the weighting's poles μ_m (each stage's two, in the left
    /// half-plane) and their residues σ_m. Every weighting has a low-pass stage, so W is
    /// strictly proper and has no polynomial part; a test checks the sum against
    /// [`Weighting::response`].
    pub fn pole_residue(self) -> (Vec<C64>, Vec<C64>) {
        let p = self.parameters();
        let stages = self.stages(p);
        let mut poles = Vec::new();
        let mut residues = Vec::new();
        for (i, st) in stages.iter().enumerate() {
            let (r1, r2) = st.roots();
            for (mu, other) in [(r1, r2), (r2, r1)] {
                let rest: C64 = stages
                    .iter()
                    .enumerate()
                    .filter(|(j, _)| *j != i)
                    .map(|(_, o)| o.at(mu))
                    .product();
                poles.push(mu);
                residues.push(p.k * rest * st.numerator(mu) / (mu - other));
            }
        }
        (poles, residues)
    }

    /// |W(f)|.
    pub fn magnitude(self, freq_hz: f64) -> f64 {
        self.response(freq_hz).norm()
    }

    /// arg W(f), degrees in (−180, 180]: the sum of each stage's phase, each from real
    /// arithmetic, so that it stays right where |W| underflows (at 1e-170 Hz the high-pass gives
    /// 180°, though |W| is 0 in f64).
    pub fn phase_deg(self, freq_hz: f64) -> f64 {
        let p = self.parameters();
        let w = 2.0 * PI * freq_hz;
        // arg(s² + s·ωc/q + ωc²) at s = jω
        let quad = |fc: f64, q: f64| {
            let wc = 2.0 * PI * fc;
            (w * wc / q).atan2(wc * wc - w * w)
        };
        let mut phase = PI - quad(p.f1, FRAC_1_SQRT_2);
        if p.f2.is_finite() {
            phase -= quad(p.f2, FRAC_1_SQRT_2);
        }
        if p.f4.is_finite() {
            if p.f3.is_finite() {
                phase += (w / (2.0 * PI * p.f3)).atan();
            }
            phase -= quad(p.f4, p.q4);
        }
        if p.f5.is_finite() {
            phase += quad(p.f5, p.q5) - quad(p.f6, p.q6);
        }
        // into (−180°, 180°]
        let mut deg = phase.to_degrees() % 360.0;
        if deg > 180.0 {
            deg -= 360.0;
        } else if deg <= -180.0 {
            deg += 360.0;
        }
        deg
    }
}

/// One stage: (n₀ + n₁s + n₂s²)/(s² + ω_c s/Q + ω_c²).
struct Stage {
    num: [f64; 3],
    wc: f64,
    q: f64,
}

impl Stage {
    fn numerator(&self, s: C64) -> C64 {
        self.num[0] + s * (self.num[1] + s * self.num[2])
    }

    fn at(&self, s: C64) -> C64 {
        self.numerator(s) / (s * s + s * (self.wc / self.q) + self.wc * self.wc)
    }

    /// The denominator's roots ω_c(−1/(2Q) ± √(1/(4Q²) − 1)).
    fn roots(&self) -> (C64, C64) {
        let h = 1.0 / (2.0 * self.q);
        let d = C64::new(h * h - 1.0, 0.0).sqrt();
        (self.wc * (-h + d), self.wc * (-h - d))
    }
}

fn high_pass(s: C64, f1: f64) -> C64 {
    let w1 = 2.0 * PI * f1;
    s * s / (s * s + s * w1 / FRAC_1_SQRT_2 + w1 * w1)
}

fn low_pass(s: C64, f2: f64) -> C64 {
    if f2.is_infinite() {
        return C64::new(1.0, 0.0);
    }
    let w2 = 2.0 * PI * f2;
    C64::new(w2 * w2, 0.0) / (s * s + s * w2 / FRAC_1_SQRT_2 + w2 * w2)
}

/// Weighted r.m.s. a_w = √(∫ |W(f)|² S(f) df) of a one-sided acceleration PSD S (m²/s⁴/Hz)
/// given on increasing frequencies, by the trapezoidal rule.
///
/// # Errors
/// [`PsychoError::Invalid`] for mismatched lengths, fewer than two points, non-increasing
/// frequencies or a negative or non-finite PSD value.
pub fn weighted_rms_from_psd(w: Option<Weighting>, freqs: &[f64], psd: &[f64]) -> Result<f64> {
    if freqs.len() != psd.len() || freqs.len() < 2 {
        return Err(PsychoError::Invalid(format!(
            "{} frequencies for {} PSD values: need equal lengths ≥ 2",
            freqs.len(),
            psd.len()
        )));
    }
    if freqs.iter().any(|f| !f.is_finite()) || freqs.windows(2).any(|p| p[1] <= p[0]) {
        return Err(PsychoError::Invalid(
            "frequencies must be finite and strictly increasing".into(),
        ));
    }
    if let Some(v) = psd.iter().find(|v| !(v.is_finite() && **v >= 0.0)) {
        return Err(PsychoError::Invalid(format!("PSD value {v}: expected finite and ≥ 0")));
    }
    let g = |i: usize| w.map_or(1.0, |w| w.magnitude(freqs[i]).powi(2)) * psd[i];
    let mut sum = 0.0;
    for i in 1..freqs.len() {
        sum += 0.5 * (g(i) + g(i - 1)) * (freqs[i] - freqs[i - 1]);
    }
    Ok(sum.sqrt())
}

/// Weighted r.m.s. from one-third-octave band r.m.s. values: a_w = √(Σ (W_i a_i)²), with W_i the
/// weighting at each band centre (ISO 2631-1 eq. 1).
///
/// # Errors
/// [`PsychoError::Invalid`] for mismatched lengths or a non-finite or negative value.
pub fn weighted_rms_from_bands(w: Weighting, centres_hz: &[f64], band_rms: &[f64]) -> Result<f64> {
    if centres_hz.len() != band_rms.len() || centres_hz.is_empty() {
        return Err(PsychoError::Invalid("need one r.m.s. value per band centre".into()));
    }
    if let Some(v) = band_rms.iter().chain(centres_hz).find(|v| !(v.is_finite() && **v >= 0.0)) {
        return Err(PsychoError::Invalid(format!("value {v}: expected finite and ≥ 0")));
    }
    Ok(centres_hz
        .iter()
        .zip(band_rms)
        .map(|(f, a)| (w.magnitude(*f) * a).powi(2))
        .sum::<f64>()
        .sqrt())
}

/// Vibration total value √(Σ (k_i a_wi)²) over axes given as (multiplier k, weighted r.m.s.)
/// (ISO 2631-1 eq. 9; for a seated person's comfort, k = 1 for x, y, z at the seat).
///
/// # Errors
/// [`PsychoError::Invalid`] for a non-finite or negative value.
pub fn vibration_total_value(axes: &[(f64, f64)]) -> Result<f64> {
    if let Some((k, a)) =
        axes.iter().find(|(k, a)| !(k.is_finite() && a.is_finite() && *k >= 0.0 && *a >= 0.0))
    {
        return Err(PsychoError::Invalid(format!(
            "axis (k = {k}, a_w = {a}): expected finite values ≥ 0"
        )));
    }
    Ok(axes.iter().map(|(k, a)| (k * a).powi(2)).sum::<f64>().sqrt())
}

/// The lowest sampling rate a record is weighted at, Hz: the digital weightings hold ±0.1 dB up
/// to min(80 Hz, fs/2.5), so 200 Hz covers Wk, Wd and the other curves' 80 Hz band edge. The
/// time domain's largest step is its reciprocal (5 ms).
pub const MIN_RATE_HZ: f64 = 200.0;

/// Checks that a record sampled at `fs` Hz can be weighted ([`MIN_RATE_HZ`]).
///
/// # Errors
/// [`PsychoError::Setting`] (`rate`) below it, or for a rate that is not finite.
pub fn check_rate(fs: f64) -> Result<()> {
    if fs.is_finite() && fs >= MIN_RATE_HZ {
        return Ok(());
    }
    Err(PsychoError::Setting {
        key: "rate",
        message: format!(
            "sampled at {fs} Hz: at least {MIN_RATE_HZ} Hz is needed for the ISO 2631-1 weightings"
        ),
    })
}

/// Applies a weighting to a time series sampled at `fs` Hz by the digital cascade of
/// [`WeightingFilter`]: within ±0.1 dB of the analog magnitude up to min(80 Hz, fs/2.5) (a test
/// checks every curve's one-third-octave centres at 200, 250, 400, 500 Hz and 1 kHz).
///
/// # Errors
/// As [`vdv`], and fs ≤ 0.
pub fn weight_time_series(w: Weighting, samples: &[f64], fs: f64) -> Result<Vec<f64>> {
    check_series(samples)?;
    let mut f = WeightingFilter::new(w, fs)?;
    Ok(samples.iter().map(|v| f.push(*v)).collect())
}

/// The digital weighting of [`weight_time_series`] as a stream: one sample in, one out. Its
/// biquads are designed for the rate (`digital`: the bilinear transform, refined on the
/// log-magnitude error).
#[derive(Debug, Clone)]
pub struct WeightingFilter {
    gain: f64,
    fs: f64,
    /// Normalised biquads [b0, b1, b2, a1, a2] and their states [x1, x2, y1, y2].
    stages: Vec<([f64; 5], [f64; 4])>,
}

impl WeightingFilter {
    /// The filter of `w` at sampling rate `fs` Hz.
    ///
    /// # Errors
    /// [`PsychoError::Invalid`] unless fs is finite and > 0.
    pub fn new(w: Weighting, fs: f64) -> Result<Self> {
        if !(fs.is_finite() && fs > 0.0) {
            return Err(PsychoError::Invalid(format!("fs = {fs} Hz: expected > 0")));
        }
        let d = digital::design(w, fs);
        Ok(Self { gain: d.gain, fs, stages: d.stages.into_iter().map(|s| (s, [0.0; 4])).collect() })
    }

    /// The filter's complex response at `freq_hz`, H(e^{j2πf/fs}).
    pub fn response(&self, freq_hz: f64) -> C64 {
        let d =
            digital::Design { gain: self.gain, stages: self.stages.iter().map(|s| s.0).collect() };
        digital::response(&d, freq_hz, self.fs)
    }

    /// Filters one sample.
    pub fn push(&mut self, x: f64) -> f64 {
        let mut v = x * self.gain;
        for ([b0, b1, b2, a1, a2], st) in self.stages.iter_mut() {
            let [x1, x2, y1, y2] = *st;
            let y = *b0 * v + *b1 * x1 + *b2 * x2 - *a1 * y1 - *a2 * y2;
            *st = [v, x1, y, y1];
            v = y;
        }
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rate_floor_is_200_hz_inclusive() {
        // MIN_RATE_HZ: the digital weightings' ±0.1 dB reach 80 Hz at fs/2.5 = 80 Hz
        assert!(check_rate(200.0).is_ok() && check_rate(1000.0).is_ok());
        for bad in [199.9, 0.0, f64::NAN, f64::INFINITY] {
            let e = check_rate(bad).unwrap_err();
            assert_eq!(e.setting_key(), Some("rate"));
            assert!(e.to_string().contains("at least 200 Hz"), "{e}");
        }
    }

    #[test]
    fn the_pole_residue_form_is_the_weighting() {
        for w in Weighting::ALL {
            let (poles, res) = w.pole_residue();
            for f in [0.05, 0.4, 1.0, 3.3, 12.5, 80.0, 400.0] {
                let s = C64::new(0.0, 2.0 * PI * f);
                let sum: C64 = poles.iter().zip(&res).map(|(p, r)| r / (s - p)).sum();
                let want = w.response(f);
                // relative to |W| and, where |W| is far below its peak of about 1, absolute
                let err = (sum - want).norm();
                assert!(err < 1e-12 * want.norm() + 1e-13, "{w:?} {f}: {err:e}");
                assert!(poles.iter().all(|p| p.re < 0.0), "{w:?}: a pole off the left half-plane");
            }
        }
    }
}
