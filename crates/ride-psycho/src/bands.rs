//! One-third-octave bands of an acceleration PSD and their Stevens ratings: the bands' r.m.s.
//! values (centres 10^(k/10) Hz) and the DCI each one predicts, never extrapolated. Random-road
//! responses and time-domain records are both rated this way.

use crate::stevens::{Motion, Prediction, StevensModel, StimulusUnit};
use crate::{PsychoError, Result};

/// The r.m.s. in each one-third-octave band whose centre 10^(k/10) Hz lies in [lo, hi] and
/// whose edges lie inside `band`, of the one-sided PSD `psd` given at increasing `freqs` (Hz):
/// (centre Hz, r.m.s.).
pub fn third_octave_bands(
    freqs: &[f64],
    psd: &[f64],
    band: (f64, f64),
    lo: f64,
    hi: f64,
) -> Vec<(f64, f64)> {
    let (fa, fb) = band;
    if freqs.len() < 2 {
        return vec![];
    }
    (-20..=30)
        .map(|k| 10f64.powf(k as f64 / 10.0))
        .filter(|c| *c >= lo * (1.0 - 1e-9) && *c <= hi * (1.0 + 1e-9))
        .filter_map(|c| {
            let (e1, e2) = (c * 10f64.powf(-0.05), c * 10f64.powf(0.05));
            if e1 < fa || e2 > fb {
                return None;
            }
            // trapezoid over the grid points in the band, with interpolated end points
            let interp = |f: f64| {
                let k = freqs.partition_point(|x| *x < f).clamp(1, freqs.len() - 1);
                let (x0, x1) = (freqs[k - 1], freqs[k]);
                let (y0, y1) = (psd[k - 1], psd[k]);
                y0 + (y1 - y0) * (f - x0) / (x1 - x0)
            };
            let mut xs = vec![e1];
            xs.extend(freqs.iter().copied().filter(|f| *f > e1 && *f < e2));
            xs.push(e2);
            let s: f64 =
                xs.windows(2).map(|w| 0.5 * (interp(w[0]) + interp(w[1])) * (w[1] - w[0])).sum();
            Some((c, s.sqrt()))
        })
        .collect()
}

/// The Stevens rating of one one-third-octave band of a seat acceleration.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct BandRating {
    /// Centre frequency, Hz.
    pub centre_hz: f64,
    /// The band's r.m.s. seat acceleration, m/s².
    pub accel_rms: f64,
    /// The predicted DCI, where the model covers the band.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dci: Option<Prediction>,
    /// Why there is no prediction (a band outside the fitted frequencies), where there is none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

/// Checks that `model` rates a translational acceleration (m/s²), as the seat's vertical
/// acceleration is: parameters fitted on rotational ratings (rad/s²) cannot rate it.
///
/// # Errors
/// [`PsychoError::Setting`] (`stevens`) for parameters of unit rad/s².
pub fn check_rates_seat(model: &StevensModel) -> Result<()> {
    if model.unit() != StimulusUnit::Translational {
        return Err(PsychoError::Setting {
            key: "stevens",
            message: format!(
                "stevens = parameters in {}: expected parameters fitted on translational \
                 ratings (unit = m/s2): the one-third-octave bands rate the seat's vertical \
                 acceleration, m/s²",
                model.unit()
            ),
        });
    }
    Ok(())
}

/// Rates one-third-octave band r.m.s. values (centre Hz, r.m.s. m/s²) with the Stevens
/// parameters of `motion`, in the stimulus measure they declare, never extrapolating.
///
/// # Errors
/// As [`check_rates_seat`].
pub fn rate_bands(
    bands: Vec<(f64, f64)>,
    model: &StevensModel,
    motion: Motion,
) -> Result<Vec<BandRating>> {
    check_rates_seat(model)?;
    Ok(bands
        .into_iter()
        .map(|(centre_hz, accel_rms)| {
            match model.predict(motion, centre_hz, model.stimulus().of_rms(accel_rms), false) {
                Ok(p) => BandRating { centre_hz, accel_rms, dci: Some(p), error: None },
                Err(e) => {
                    BandRating { centre_hz, accel_rms, dci: None, error: Some(e.to_string()) }
                }
            }
        })
        .collect())
}
