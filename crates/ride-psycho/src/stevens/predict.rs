//! Prediction: the smooth p(f), χ(f), and the rated DCI with its flags.

use super::*;

/// Flags of a prediction. Each says why the value needs care; none changes it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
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
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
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
pub(super) fn interp(x: &[f64], y: &[f64], v: f64) -> f64 {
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
pub(super) fn poly_fit(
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
