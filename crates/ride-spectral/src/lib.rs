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
//! [`road_response`] integrates the r.m.s. by the trapezoidal rule on a log-spaced grid over the
//! intersection of the requested band with the road's temporal band [V·n_min, V·n_max]; the
//! default of 4000 points changes the r.m.s. by less than 0.1 % when doubled (a test checks it),
//! and a test checks the quarter car against the exact (Lyapunov) r.m.s. on a white road
//! velocity. [`road_rms`], what sweeps, studies and optimisers reduce a design to, evaluates the
//! same r.m.s. in closed form where the road allows ([`exact`]): to 1e-14 of a
//! 10⁵-point Simpson quadrature, with no grid.

mod bands;
mod error;
mod evaluate;
mod evaluator;
pub mod exact;
pub mod linearise;
mod spec;
pub mod tangent;

pub use bands::{
    BandRating, check_rates_seat, rate_bands, third_octave_bands, third_octave_dci,
    third_octave_rms,
};
pub use error::SpectralError;
pub use evaluate::{MetricValue, RoadMetric, metrics_of_road, rms_metrics};
pub use evaluator::{Evaluator, MEAN_DCI_GRID};
pub use exact::{ChannelRms, RmsMethod, RoadRms, road_rms, road_rms_each, road_rms_of};
pub use ride_core::road::road_class;
pub use spec::RoadSpec;
pub use tangent::{Step, Tangents, road_rms_tangents};

use ride_core::Error;
use ride_core::Result;
use ride_core::grid::{FrequencyGrid, Spacing};
use ride_core::parallel::par_map_with;
use ride_core::vehicle::Vehicle;
use ride_model::{C64, MaxwellForm};
use ride_psycho::iso2631::{Weighting, weighted_rms_from_psd};
use ride_road::spectrum::{Iso8608, Tracks};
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
    pub unit: ride_model::SiUnit,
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

impl RandomRoad {
    /// The channel called `name`.
    pub fn channel(&self, name: &str) -> Option<&ChannelPsd> {
        self.channels.iter().find(|c| c.name == name)
    }

    /// Every road metric ([`metrics_of_road`]).
    ///
    /// # Errors
    /// As [`metrics_of_road`].
    pub fn metrics(&self) -> Result<BTreeMap<&'static str, MetricValue>> {
        metrics_of_road(self)
    }
}

/// The checked band of a run: the requested band within the road's at this speed, Hz.
fn band_limits(s: &RoadSettings) -> Result<(f64, f64)> {
    let (f_min, f_max) = (s.f_min, s.f_max);
    if !(f_min.is_finite() && f_max.is_finite()) || f_min >= f_max {
        return Err(Error::setting("band", format!("{f_min}–{f_max} Hz"), "f_min below f_max"));
    }
    let (lo, hi) = s.road.temporal_band(s.speed);
    let (a, b) = (f_min.max(lo), f_max.min(hi));
    if a >= b {
        return Err(Error::setting(
            "band",
            format!("{f_min}–{f_max} Hz"),
            format!("a band that meets the road's band {lo:.4}–{hi:.4} Hz at {} m/s", s.speed),
        ));
    }
    Ok((a, b))
}

/// The checked grid of a run: [`band_limits`] on the settings' points.
fn band(s: &RoadSettings) -> Result<FrequencyGrid> {
    let (a, b) = band_limits(s)?;
    FrequencyGrid::new(a, b, s.points, Spacing::Log)
}

/// The pole–residue receptance of the vehicle's declared DOFs (rows in its condensed system's
/// order), or `None` when the design's decomposition cannot be trusted or the model has no
/// first-order form.
fn modal_receptance(vehicle: &Vehicle) -> Option<ride_model::ModalReceptance> {
    let explicit = vehicle.system(MaxwellForm::Explicit).ok()?;
    // the explicit form lists the declared DOFs first, in the condensed form's order
    // (`System::dofs`), then its Maxwell nodes
    let dofs: Vec<usize> = (0..explicit.physical_dofs()).collect();
    ride_model::ModalReceptance::new(&explicit, &dofs).ok().flatten()
}

/// Every channel's PSD and r.m.s. on the road of `s`, for either model, each frequency solved
/// directly: every PSD value is as accurate as the solve.
///
/// # Errors
/// [`Error::InvalidSetting`] for a non-positive speed (`speed`) or a requested band that misses
/// the road's temporal band (`f_min`); [`Error::Model`] for a singular system.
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
    let tau = vehicle.rear_delay(s.speed)?;
    let grid = band(s)?;
    let chans = vehicle.channels()?;
    let sys = vehicle.system(MaxwellForm::Condensed)?;
    let modal = if form == Form::Modal { modal_receptance(vehicle) } else { None };
    let nw = vehicle.wheels().len();
    // a footprint tyre sees the road averaged over its contact patch (ride_model::contact)
    let footprint = vehicle.footprint_length();
    // the coherent tracks are the vehicle's track apart unless the model gives a width
    let tracks = s.tracks.with_width(vehicle.track());
    let row = |x: &ride_model::Matrix<C64>, f: f64| -> Vec<f64> {
        let w = 2.0 * PI * f;
        let gain = footprint.map_or(1.0, |l| ride_model::contact::footprint_gain(f / s.speed, l));
        let g = s.road.temporal_psd(f, s.speed) * gain * gain;
        chans
            .iter()
            .map(|c| {
                let mut t = [C64::new(0.0, 0.0); 4];
                c.per_inputs(w, x, &mut t);
                // each track drives its front wheel and, τ later, its rear one
                let (left, right) = vehicle.tracks_of(&t[..nw], w, tau);
                g * tracks.gain_at(f / s.speed, left, right)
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
        .ok_or_else(|| Error::unknown("channel", "seat_accel", out.iter().map(|c| &c.name)))?;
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
