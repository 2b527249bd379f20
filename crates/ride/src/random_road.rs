//! Seat response to an ISO 8608 random road: the one-sided PSD of seat vertical acceleration
//! built from the four single-wheel responses, with the wheelbase delay.
//!
//! With H_w the seat bounce receptance to a unit displacement at wheel w, τ = wheelbase/V and
//! G(f) the temporal road PSD of one track:
//!
//! - independent tracks: S_a(f) = (2πf)⁴·G(f)·(|H_fl + H_rl·e^(−j2πfτ)|² + |H_fr + H_rr·e^(−j2πfτ)|²);
//! - identical tracks: S_a(f) = (2πf)⁴·G(f)·|H_fl + H_fr + (H_rl + H_rr)·e^(−j2πfτ)|²;
//! - tracks with correlation coefficient ρ: S_a = (2πf)⁴·G·(|H_L|² + |H_R|² + 2ρ·Re(H_L·H_R*)),
//!   with H_L = H_fl + H_rl·e^(−j2πfτ) and H_R = H_fr + H_rr·e^(−j2πfτ), which gives the two
//!   bounds above at ρ = 0 and 1.
//!
//! The r.m.s. are integrated by the trapezoidal rule on a log-spaced grid over the intersection
//! of the requested band with the road's temporal band [V·n_min, V·n_max]; the default of 4000
//! points changes the r.m.s. by less than 0.1 % when doubled (a test checks it).

use crate::grid::{FrequencyGrid, Spacing};
use crate::response::{par_map_freqs, physical_dof};
use crate::vehicle::Vehicle;
use crate::{Error, Result};
use ride_model::{C64, MaxwellForm};
use ride_psycho::iso2631::{Weighting, weighted_rms_from_psd};
use ride_psycho::stevens::{Motion, Prediction, StevensModel};
use ride_road::spectrum::{Iso8608, Tracks, wheelbase_delay};
use std::f64::consts::PI;

/// Default number of log-spaced frequencies.
pub const DEFAULT_POINTS: usize = 4000;

/// The result of a random-road run.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RandomRoad {
    /// Frequencies, Hz (log-spaced over the effective band).
    pub freq_hz: Vec<f64>,
    /// Temporal road displacement PSD of one track, m²/Hz.
    pub road_psd: Vec<f64>,
    /// Seat vertical acceleration PSD, (m/s²)²/Hz.
    pub seat_accel_psd: Vec<f64>,
    /// Unweighted seat acceleration r.m.s. over the band, m/s².
    pub seat_accel_rms: f64,
    /// ISO 2631-1 Wk-weighted seat acceleration r.m.s., m/s².
    pub seat_accel_rms_wk: f64,
    /// The effective band, Hz.
    pub band_hz: (f64, f64),
}

/// Seat vertical acceleration PSD of a full vehicle at `speed` (m/s) on `road`.
///
/// # Errors
/// [`Error::Settings`] for a quarter car, a non-positive speed, or a requested band that misses
/// the road's temporal band; [`Error::Model`] for a singular system.
pub fn seat_response(
    vehicle: &Vehicle,
    road: &Iso8608,
    speed: f64,
    tracks: Tracks,
    f_min: f64,
    f_max: f64,
    points: usize,
) -> Result<RandomRoad> {
    let fv = vehicle.as_full_vehicle("random-road")?;
    let tau = wheelbase_delay(
        fv.params().geometry.cg_to_front_axle + fv.params().geometry.cg_to_rear_axle,
        speed,
    )?;
    let (lo, hi) = road.temporal_band(speed);
    let (a, b) = (f_min.max(lo), f_max.min(hi));
    if !(f_min.is_finite() && f_max.is_finite()) || f_min >= f_max {
        return Err(Error::Settings(format!(
            "f_min = {f_min} Hz must be below f_max = {f_max} Hz"
        )));
    }
    if a >= b {
        return Err(Error::Settings(format!(
            "the band {f_min}–{f_max} Hz misses the road's band {lo:.4}–{hi:.4} Hz at {speed} m/s"
        )));
    }
    let grid = FrequencyGrid::new(a, b, points, Spacing::Log)?;
    let sys = vehicle.system(MaxwellForm::Condensed)?;
    let seat = physical_dof(&sys, "seat_bounce")?;
    let psd = par_map_freqs(&sys, grid.freqs(), |h, f| {
        let w = 2.0 * PI * f;
        let x = h.receptance(w)?;
        let hw: [C64; 4] = std::array::from_fn(|k| x[(seat, k)]);
        let d = C64::from_polar(1.0, -w * tau);
        // wheel order FL, RL, RR, FR; each track drives its front wheel and, τ later, its rear one
        let gain = tracks.gain(hw[0] + hw[1] * d, hw[3] + hw[2] * d);
        Ok(w.powi(4) * road.temporal_psd(f, speed) * gain)
    })?;
    let freqs = grid.freqs().to_vec();
    let road_psd: Vec<f64> = freqs.iter().map(|f| road.temporal_psd(*f, speed)).collect();
    let rms = weighted_rms_from_psd(None, &freqs, &psd)?;
    let rms_wk = weighted_rms_from_psd(Some(Weighting::Wk), &freqs, &psd)?;
    Ok(RandomRoad {
        freq_hz: freqs,
        road_psd,
        seat_accel_psd: psd,
        seat_accel_rms: rms,
        seat_accel_rms_wk: rms_wk,
        band_hz: (a, b),
    })
}

/// The r.m.s. of the PSD in each one-third-octave band whose centre 10^(k/10) Hz lies in
/// [lo, hi] and whose edges lie inside the computed band: (centre Hz, r.m.s. m/s²).
pub fn third_octave_rms(r: &RandomRoad, lo: f64, hi: f64) -> Vec<(f64, f64)> {
    let (fa, fb) = r.band_hz;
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
                let k = r.freq_hz.partition_point(|x| *x < f).clamp(1, r.freq_hz.len() - 1);
                let (x0, x1) = (r.freq_hz[k - 1], r.freq_hz[k]);
                let (y0, y1) = (r.seat_accel_psd[k - 1], r.seat_accel_psd[k]);
                y0 + (y1 - y0) * (f - x0) / (x1 - x0)
            };
            let mut xs = vec![e1];
            xs.extend(r.freq_hz.iter().copied().filter(|f| *f > e1 && *f < e2));
            xs.push(e2);
            let s: f64 =
                xs.windows(2).map(|w| 0.5 * (interp(w[0]) + interp(w[1])) * (w[1] - w[0])).sum();
            Some((c, s.sqrt()))
        })
        .collect()
}

/// The Stevens rating of one one-third-octave band of a random-road response.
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

/// Rates each one-third-octave band of `r` between `lo` and `hi` Hz ([`third_octave_rms`]) with
/// the Stevens parameters of `motion`, in the stimulus measure they declare (a band's amplitude
/// is √2 times its r.m.s.), never extrapolating: a band the model does not cover carries the
/// reason instead of a number.
pub fn third_octave_dci(
    r: &RandomRoad,
    model: &StevensModel,
    motion: Motion,
    lo: f64,
    hi: f64,
) -> Vec<BandRating> {
    third_octave_rms(r, lo, hi)
        .into_iter()
        .map(|(centre_hz, accel_rms)| {
            match model.predict(motion, centre_hz, model.stimulus().of_rms(accel_rms), false) {
                Ok(p) => BandRating { centre_hz, accel_rms, dci: Some(p), error: None },
                Err(e) => {
                    BandRating { centre_hz, accel_rms, dci: None, error: Some(e.to_string()) }
                }
            }
        })
        .collect()
}
