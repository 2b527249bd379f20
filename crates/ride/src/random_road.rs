//! Response to an ISO 8608 random road: the one-sided PSD and r.m.s. of every output channel
//! (seat and body acceleration, suspension travel, dynamic tyre force; `ride_model::channels`),
//! built from the single-wheel responses, with the wheelbase delay.
//!
//! With T_w a channel's receptance to a unit displacement at wheel w, τ = wheelbase/V and G(f)
//! the temporal road PSD of one track:
//!
//! - independent tracks: S(f) = G(f)·(|T_fl + T_rl·e^(−j2πfτ)|² + |T_fr + T_rr·e^(−j2πfτ)|²);
//! - identical tracks: S(f) = G(f)·|T_fl + T_fr + (T_rl + T_rr)·e^(−j2πfτ)|²;
//! - tracks with correlation coefficient ρ: S = G·(|T_L|² + |T_R|² + 2ρ·Re(T_L·T_R*)), with
//!   T_L = T_fl + T_rl·e^(−j2πfτ) and T_R = T_fr + T_rr·e^(−j2πfτ), which gives the two bounds
//!   above at ρ = 0 and 1;
//! - the quarter car: S(f) = G(f)·|T|², one track.
//!
//! The r.m.s. are integrated by the trapezoidal rule on a log-spaced grid over the intersection
//! of the requested band with the road's temporal band [V·n_min, V·n_max]; the default of 4000
//! points changes the r.m.s. by less than 0.1 % when doubled (a test checks it), and a test
//! checks the quarter car against the exact (Lyapunov) r.m.s. on a white road velocity.

use crate::grid::{FrequencyGrid, Spacing};
use crate::response::par_map_with;
use crate::vehicle::Vehicle;
use crate::{Error, Result};
use ride_model::{C64, Channel, MaxwellForm};
use ride_psycho::iso2631::{Weighting, weighted_rms_from_psd};
use ride_psycho::stevens::{Motion, Prediction, StevensModel};
use ride_road::spectrum::{Iso8608, Tracks, wheelbase_delay};
use serde::Serialize;
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// Default number of log-spaced frequencies.
pub const DEFAULT_POINTS: usize = 4000;

/// A random road and how to integrate over it.
#[derive(Debug, Clone, PartialEq)]
pub struct RoadSettings {
    /// The road's spectrum.
    pub road: Iso8608,
    /// Speed, m/s.
    pub speed: f64,
    /// How the left and right tracks relate (the full vehicle).
    pub tracks: Tracks,
    /// Lowest frequency, Hz (the band is also limited to the road's band at this speed).
    pub f_min: f64,
    /// Highest frequency, Hz.
    pub f_max: f64,
    /// Number of log-spaced frequencies.
    pub points: usize,
}

impl RoadSettings {
    /// `road` at `speed` on independent tracks, 0.5–80 Hz, [`DEFAULT_POINTS`].
    pub fn new(road: Iso8608, speed: f64) -> Self {
        Self {
            road,
            speed,
            tracks: Tracks::Independent,
            f_min: 0.5,
            f_max: 80.0,
            points: DEFAULT_POINTS,
        }
    }
}

/// One channel's PSD and r.m.s. on the road.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChannelPsd {
    /// The channel's name.
    pub name: String,
    /// Its unit (the PSD's is its square per Hz).
    pub unit: &'static str,
    /// One-sided PSD per frequency, unit²/Hz.
    pub psd: Vec<f64>,
    /// R.m.s. over the band, unit.
    pub rms: f64,
    /// The channel's static value (a tyre's static load, N), where it has one.
    pub static_value: Option<f64>,
}

/// The result of a random-road run.
#[derive(Debug, Clone, PartialEq, Serialize)]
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
    /// Every output channel.
    pub channels: Vec<ChannelPsd>,
}

/// A road-holding or comfort metric: one number, or one per corner of the full vehicle.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Metric {
    /// One value.
    Value(f64),
    /// One value per corner (`fl`, `rl`, `rr`, `fr`).
    Corners(BTreeMap<String, f64>),
}

/// The metric names of [`RandomRoad::metrics`]; a full-vehicle corner metric is also read as
/// `NAME.fl` … and `NAME.max`.
pub const METRICS: [&str; 6] = [
    "seat_accel_rms",
    "seat_accel_rms_wk",
    "body_accel_rms",
    "suspension_travel_rms",
    "tyre_force_rms",
    "tyre_load_ratio",
];

/// The unit of a metric of [`METRICS`], also read as `NAME.fl` … `NAME.max`: `m/s²`, `m`, `N`, or
/// `1` for the tyre load ratio (dynamic tyre force r.m.s. over the static wheel load).
pub fn metric_unit(name: &str) -> Option<&'static str> {
    let base = name.split_once('.').map_or(name, |(b, _)| b);
    Some(match base {
        "seat_accel_rms" | "seat_accel_rms_wk" | "body_accel_rms" => "m/s²",
        "suspension_travel_rms" => "m",
        "tyre_force_rms" => "N",
        "tyre_load_ratio" => "1",
        _ => return None,
    })
}

impl RandomRoad {
    /// The channel called `name`.
    pub fn channel(&self, name: &str) -> Option<&ChannelPsd> {
        self.channels.iter().find(|c| c.name == name)
    }

    /// Every metric of [`METRICS`]: r.m.s. of the seat (unweighted and Wk) and body
    /// accelerations (m/s²), of the suspension travel (m) and the dynamic tyre force (N), and
    /// the tyre load ratio (dynamic tyre force r.m.s. over the static load).
    pub fn metrics(&self) -> BTreeMap<&'static str, Metric> {
        let one = |n: &str| self.channel(n).map_or(f64::NAN, |c| c.rms);
        let corner = |prefix: &str, f: &dyn Fn(&ChannelPsd) -> f64| -> Metric {
            if let Some(c) = self.channel(prefix) {
                return Metric::Value(f(c));
            }
            Metric::Corners(
                ["fl", "rl", "rr", "fr"]
                    .iter()
                    .filter_map(|k| {
                        self.channel(&format!("{prefix}_{k}")).map(|c| (k.to_string(), f(c)))
                    })
                    .collect(),
            )
        };
        let ratio = |c: &ChannelPsd| c.static_value.map_or(f64::NAN, |s| c.rms / s);
        BTreeMap::from([
            ("seat_accel_rms", Metric::Value(self.seat_accel_rms)),
            ("seat_accel_rms_wk", Metric::Value(self.seat_accel_rms_wk)),
            ("body_accel_rms", Metric::Value(one("body_accel"))),
            ("suspension_travel_rms", corner("suspension_travel", &|c| c.rms)),
            ("tyre_force_rms", corner("tyre_force", &|c| c.rms)),
            ("tyre_load_ratio", corner("tyre_force", &ratio)),
        ])
    }

    /// One metric by name: a [`METRICS`] name, and for a corner metric of the full vehicle
    /// `NAME.fl` (`.rl`, `.rr`, `.fr`) or `NAME.max`, the worst corner.
    ///
    /// # Errors
    /// [`Error::Settings`] for an unknown name, listing the valid ones.
    pub fn metric(&self, name: &str) -> Result<f64> {
        let (base, corner) = name.split_once('.').map_or((name, None), |(b, c)| (b, Some(c)));
        let m = self.metrics();
        let unknown = || {
            Error::Settings(format!(
                "metric `{name}`: expected one of {} (a corner metric of the full vehicle as NAME.fl, .rl, .rr, .fr or .max)",
                METRICS.join(", ")
            ))
        };
        match (m.get(base).ok_or_else(unknown)?, corner) {
            (Metric::Value(v), None) => Ok(*v),
            (Metric::Corners(c), Some("max")) => {
                Ok(c.values().copied().fold(f64::NEG_INFINITY, f64::max))
            }
            (Metric::Corners(c), Some(k)) => c.get(k).copied().ok_or_else(unknown),
            _ => Err(unknown()),
        }
    }
}

/// The checked band of a run: the requested band within the road's at this speed.
fn band(s: &RoadSettings) -> Result<FrequencyGrid> {
    let (f_min, f_max) = (s.f_min, s.f_max);
    if !(f_min.is_finite() && f_max.is_finite()) || f_min >= f_max {
        return Err(Error::Settings(format!(
            "f_min = {f_min} Hz must be below f_max = {f_max} Hz"
        )));
    }
    let (lo, hi) = s.road.temporal_band(s.speed);
    let (a, b) = (f_min.max(lo), f_max.min(hi));
    if a >= b {
        return Err(Error::Settings(format!(
            "the band {f_min}–{f_max} Hz misses the road's band {lo:.4}–{hi:.4} Hz at {} m/s",
            s.speed
        )));
    }
    FrequencyGrid::new(a, b, s.points, Spacing::Log)
}

/// The pole–residue receptance of `sys`'s physical DOFs (rows in `sys`'s order), or `None`
/// when the design's decomposition cannot be trusted or the model has no first-order form.
fn modal_receptance(
    vehicle: &Vehicle,
    sys: &ride_model::System,
) -> Option<ride_model::ModalReceptance> {
    let explicit = vehicle.system(MaxwellForm::Explicit).ok()?;
    let dofs: Option<Vec<usize>> =
        sys.dofs()[..sys.physical_dofs()].iter().map(|d| explicit.dof_index(&d.name)).collect();
    ride_model::ModalReceptance::new(&explicit, &dofs?).ok().flatten()
}

/// The vehicle's output channels.
///
/// # Errors
/// [`Error::Model`] if the full vehicle's static equilibrium cannot be solved.
pub fn channels(v: &Vehicle) -> Result<Vec<Channel>> {
    Ok(match v {
        Vehicle::QuarterCar(q) => q.channels(),
        Vehicle::FullVehicle(f) => f.channels()?,
    })
}

/// Every channel's PSD and r.m.s. on the road of `s`, for either model, each frequency solved
/// directly: every PSD value is as accurate as the solve.
///
/// # Errors
/// [`Error::Road`] for a non-positive speed; [`Error::Settings`] for a requested band that
/// misses the road's temporal band; [`Error::Model`] for a singular system.
pub fn road_response(vehicle: &Vehicle, s: &RoadSettings) -> Result<RandomRoad> {
    road_response_in(vehicle, s, Form::Direct)
}

/// As [`road_response`], for the r.m.s. values and metrics that sweeps, studies and optimisers
/// reduce a design to: the receptance comes from the design's pole–residue form
/// ([`ride_model::ModalReceptance`], one eigen-decomposition, then O(states) a frequency) where
/// it can be trusted, and from the direct solve where not. The r.m.s. agree with
/// [`road_response`]'s to 1e-10 relative (tested); a PSD value far below its peak is only good to
/// about 1e-13 of that peak.
///
/// # Errors
/// As [`road_response`].
pub fn road_metrics(vehicle: &Vehicle, s: &RoadSettings) -> Result<RandomRoad> {
    road_response_in(vehicle, s, Form::Modal)
}

/// How the receptance is evaluated per frequency.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Form {
    Direct,
    Modal,
}

fn road_response_in(vehicle: &Vehicle, s: &RoadSettings, form: Form) -> Result<RandomRoad> {
    let tau = match vehicle {
        Vehicle::FullVehicle(fv) => {
            let g = &fv.params().geometry;
            wheelbase_delay(g.cg_to_front_axle + g.cg_to_rear_axle, s.speed)?
        }
        Vehicle::QuarterCar(_) => wheelbase_delay(1.0, s.speed)?,
    };
    let grid = band(s)?;
    let chans = channels(vehicle)?;
    let sys = vehicle.system(MaxwellForm::Condensed)?;
    let modal = if form == Form::Modal { modal_receptance(vehicle, &sys) } else { None };
    let four = sys.road_inputs().len() == 4;
    let row = |x: &ride_model::Matrix<C64>, f: f64| -> Vec<f64> {
        let w = 2.0 * PI * f;
        let g = s.road.temporal_psd(f, s.speed);
        let d = C64::from_polar(1.0, -w * tau);
        chans
            .iter()
            .map(|c| {
                let mut t = [C64::new(0.0, 0.0); 4];
                c.per_inputs(w, x, &mut t);
                // wheel order FL, RL, RR, FR; each track drives its front wheel and, τ later,
                // its rear one
                let gain = if four {
                    s.tracks.gain(t[0] + t[1] * d, t[3] + t[2] * d)
                } else {
                    t[0].norm_sqr()
                };
                g * gain
            })
            .collect()
    };
    let init = || (modal.clone(), ride_model::Harmonic::new(&sys));
    let rows = par_map_with(grid.freqs(), init, |(m, h), f| {
        let w = 2.0 * PI * f;
        if let Some(m) = m {
            let x = m.receptance(w);
            if x.data().iter().all(|z| z.re.is_finite() && z.im.is_finite()) {
                return Ok(row(x, f));
            }
        }
        Ok(row(h.receptance(w)?, f))
    })?;
    let freqs = grid.freqs().to_vec();
    let mut out = Vec::with_capacity(chans.len());
    for (k, c) in chans.iter().enumerate() {
        let psd: Vec<f64> = rows.iter().map(|r| r[k]).collect();
        let rms = weighted_rms_from_psd(None, &freqs, &psd)?;
        out.push(ChannelPsd {
            name: c.name.clone(),
            unit: c.unit,
            psd,
            rms,
            static_value: c.static_value,
        });
    }
    let seat = out
        .iter()
        .find(|c| c.name == "seat_accel")
        .ok_or_else(|| Error::Settings("the model has no seat_accel channel".into()))?;
    Ok(RandomRoad {
        road_psd: freqs.iter().map(|f| s.road.temporal_psd(*f, s.speed)).collect(),
        seat_accel_psd: seat.psd.clone(),
        seat_accel_rms: seat.rms,
        seat_accel_rms_wk: weighted_rms_from_psd(Some(Weighting::Wk), &freqs, &seat.psd)?,
        band_hz: (grid.min(), grid.max()),
        freq_hz: freqs,
        channels: out,
    })
}

/// The r.m.s. of the PSD in each one-third-octave band whose centre 10^(k/10) Hz lies in
/// [lo, hi] and whose edges lie inside the computed band: (centre Hz, r.m.s. m/s²).
pub fn third_octave_rms(r: &RandomRoad, lo: f64, hi: f64) -> Vec<(f64, f64)> {
    third_octave_bands(&r.freq_hz, &r.seat_accel_psd, r.band_hz, lo, hi)
}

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
    rate_bands(third_octave_rms(r, lo, hi), model, motion)
}

/// Rates one-third-octave band r.m.s. values (centre Hz, r.m.s. m/s²) with the Stevens
/// parameters of `motion`, in the stimulus measure they declare, never extrapolating.
pub fn rate_bands(bands: Vec<(f64, f64)>, model: &StevensModel, motion: Motion) -> Vec<BandRating> {
    bands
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_metric_has_a_unit() {
        for m in METRICS {
            assert!(metric_unit(m).is_some(), "{m}");
        }
        assert_eq!(metric_unit("suspension_travel_rms.max"), Some("m"));
        assert_eq!(metric_unit("tyre_force_rms.fl"), Some("N"));
        assert_eq!(metric_unit("nope"), None);
    }
}
