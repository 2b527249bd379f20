//! What a run accumulates sample by sample, in constant memory, and the summary it gives: the
//! same for every face (the CLI's `simulate --format json`, Python's `Vehicle.simulate`).
//!
//! - per channel, the largest |value|: suspension travel and dynamic tyre force per corner;
//! - the seat and body vertical accelerations: r.m.s. and peak of the unweighted signal, and the
//!   ISO 2631-1 evaluation with Wk (a_w, crest factor, MTVV, VDV; `ride_psycho::iso2631`);
//! - the first wheel lift: the first sample at which a tyre's total force (static load plus the
//!   dynamic force) would pull, where the linear tyre is no longer valid;
//! - optionally the seat record, for the Stevens rating of its one-third-octave bands
//!   ([`band_dci`]).

use crate::Result;
use crate::random_road::BandRating;
use ride_model::{Channel, Quantity};
use ride_psycho::iso2631::{Integration, StreamingEvaluation, Weighting};
use ride_psycho::stevens::{Motion, StevensModel};
use serde::Serialize;
use std::collections::BTreeMap;

/// ISO 2631-1 values of one acceleration channel (m/s², VDV m/s^1.75).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Accel {
    /// Unweighted r.m.s., m/s².
    pub rms: f64,
    /// Unweighted peak |a|, m/s².
    pub peak: f64,
    /// Wk-weighted r.m.s. a_w, m/s².
    pub a_w: f64,
    /// Weighted peak over a_w.
    pub crest_factor: f64,
    /// Maximum transient vibration value (1 s running r.m.s.), m/s².
    pub mtvv: f64,
    /// Vibration dose value, m/s^1.75.
    pub vdv: f64,
}

/// Where the total tyre force would first go negative.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Lift {
    /// The corner (`fl` …, or `wheel` for the quarter car).
    pub corner: String,
    /// When, s.
    pub time_s: f64,
    /// What it means.
    pub note: &'static str,
}

/// The summary of a run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimSummary {
    /// Time of the last sample, s.
    pub duration_s: f64,
    /// Time step, s.
    pub dt_s: f64,
    /// The seat's vertical acceleration.
    pub seat_accel: Option<Accel>,
    /// The body's vertical acceleration.
    pub body_accel: Option<Accel>,
    /// Largest |suspension travel| per corner (`max` for the quarter car), m.
    pub suspension_travel_max_abs: BTreeMap<String, f64>,
    /// Largest |dynamic tyre force| per corner (`max` for the quarter car), N.
    pub tyre_force_max_abs: BTreeMap<String, f64>,
    /// The first wheel lift, if any.
    pub wheel_lift: Option<Lift>,
    /// The heave DCI of each one-third-octave band (1–15 Hz) of the seat acceleration, with
    /// Stevens parameters.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dci_third_octave_heave: Option<Vec<BandRating>>,
    /// The units of the values.
    pub units: BTreeMap<&'static str, &'static str>,
}

/// One acceleration channel's accumulators: its index, the ISO 2631-1 evaluation, Σa² and
/// max|a|.
type AccelSums = (usize, StreamingEvaluation, f64, f64);

/// What a run accumulates, sample by sample (module docs).
#[derive(Debug)]
pub struct Summary {
    channels: Vec<Channel>,
    max_abs: Vec<f64>,
    seat: Option<AccelSums>,
    body: Option<AccelSums>,
    lift: Option<(usize, f64)>,
    seat_record: Option<Vec<f64>>,
    samples: usize,
    last_t: f64,
    dt: f64,
}

impl Summary {
    /// An empty summary of a run with these `channels` and step `dt` (s); `keep_seat` keeps
    /// the seat acceleration for [`Summary::finish`]'s band DCI.
    ///
    /// # Errors
    /// [`crate::Error::Psycho`] for a step the ISO 2631-1 weightings cannot filter at.
    pub fn new(channels: &[Channel], dt: f64, keep_seat: bool) -> Result<Self> {
        let eval = |q: Quantity| -> Result<Option<AccelSums>> {
            match channels.iter().position(|c| c.quantity == q) {
                Some(i) => {
                    let e = StreamingEvaluation::new(
                        Weighting::Wk,
                        1.0 / dt,
                        1.0,
                        Integration::Linear,
                    )?;
                    Ok(Some((i, e, 0.0, 0.0)))
                }
                None => Ok(None),
            }
        };
        Ok(Self {
            max_abs: vec![0.0; channels.len()],
            seat: eval(Quantity::SeatAccel)?,
            body: eval(Quantity::BodyAccel)?,
            lift: None,
            seat_record: keep_seat.then(Vec::new),
            samples: 0,
            last_t: 0.0,
            dt,
            channels: channels.to_vec(),
        })
    }

    /// Adds the sample at time `t` (s) of the channels `c` (in the order given to
    /// [`Summary::new`]).
    pub fn push(&mut self, t: f64, c: &[f64]) {
        for (m, v) in self.max_abs.iter_mut().zip(c) {
            *m = m.max(v.abs());
        }
        for acc in [&mut self.seat, &mut self.body].into_iter().flatten() {
            let v = c[acc.0];
            acc.1.push(v);
            acc.2 += v * v;
            acc.3 = acc.3.max(v.abs());
        }
        if self.lift.is_none()
            && let Some(k) = self.channels.iter().zip(c).position(|(ch, v)| {
                ch.quantity == Quantity::TyreForce && ch.static_value.is_some_and(|s| s + v < 0.0)
            })
        {
            self.lift = Some((k, t));
        }
        if let (Some(rec), Some(seat)) = (self.seat_record.as_mut(), &self.seat) {
            rec.push(c[seat.0]);
        }
        self.samples += 1;
        self.last_t = t;
    }

    /// How many samples have been added.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// The summary, with the band DCI of the seat acceleration if `stevens` is given and the
    /// seat record was kept.
    ///
    /// # Errors
    /// [`crate::Error::Psycho`] if the ISO 2631-1 evaluation of an acceleration fails (an
    /// all-zero signal), or the seat acceleration's PSD cannot be estimated.
    pub fn finish(self, stevens: Option<&StevensModel>) -> Result<SimSummary> {
        let n = self.samples;
        let by_corner = |q: Quantity| -> BTreeMap<String, f64> {
            self.channels
                .iter()
                .zip(&self.max_abs)
                .filter(|(c, _)| c.quantity == q)
                .map(|(c, m)| (c.corner.unwrap_or("max").to_string(), *m))
                .collect()
        };
        let dci = match (stevens, &self.seat_record) {
            (Some(model), Some(rec)) => Some(band_dci(rec, self.dt, model)?),
            _ => None,
        };
        Ok(SimSummary {
            duration_s: self.last_t,
            dt_s: self.dt,
            suspension_travel_max_abs: by_corner(Quantity::SuspensionTravel),
            tyre_force_max_abs: by_corner(Quantity::TyreForce),
            wheel_lift: self.lift.map(|(k, t)| Lift {
                corner: self.channels[k].corner.unwrap_or("wheel").into(),
                time_s: t,
                note: "the tyre would leave the road: the linear model is not valid past this time",
            }),
            dci_third_octave_heave: dci,
            seat_accel: accel(self.seat, n)?,
            body_accel: accel(self.body, n)?,
            units: [
                ("accel", "m/s²"),
                ("vdv", "m/s^1.75"),
                ("suspension_travel", "m"),
                ("tyre_force", "N"),
            ]
            .into(),
        })
    }
}

fn accel(a: Option<AccelSums>, n: usize) -> Result<Option<Accel>> {
    let Some((_, e, sum, peak)) = a else { return Ok(None) };
    let e = e.finish()?;
    Ok(Some(Accel {
        rms: (sum / n as f64).sqrt(),
        peak,
        a_w: e.a_w,
        crest_factor: e.crest_factor,
        mtvv: e.mtvv,
        vdv: e.vdv,
    }))
}

/// The heave DCI of each one-third-octave band (1–15 Hz) of a seat acceleration record sampled
/// every `dt` s: its Welch PSD (segments of a power of two samples, up to 16 s), the bands' r.m.s.
/// ([`crate::random_road::third_octave_bands`]) and their ratings, never extrapolated.
///
/// # Errors
/// [`crate::Error::Road`] if the record is too short for a PSD.
pub fn band_dci(seat: &[f64], dt: f64, model: &StevensModel) -> Result<Vec<BandRating>> {
    let fs = 1.0 / dt;
    let mut segment = 8usize;
    while segment * 2 <= seat.len() && (segment * 2) as f64 <= 16.0 * fs {
        segment *= 2;
    }
    let (f, psd) = ride_road::profile::welch(seat, dt, segment)?;
    let band = (f.get(1).copied().unwrap_or(f64::INFINITY), f.last().copied().unwrap_or(0.0));
    let bands = crate::random_road::third_octave_bands(&f, &psd, band, 1.0, 15.0);
    Ok(crate::random_road::rate_bands(bands, model, Motion::Heave))
}
