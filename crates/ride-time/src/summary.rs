//! What a run accumulates sample by sample, holding no record but the seat's ISO 2631-5 peaks
//! (a few a second) unless asked, and the summary it gives: the same for every face (the CLI's
//! `simulate --format json`, Python's `Vehicle.simulate`).
//!
//! - per channel, the largest |value|: suspension travel and dynamic tyre force per corner;
//! - the seat and body vertical accelerations: the unweighted r.m.s., and the ISO 2631-1
//!   evaluation with Wk as `iso2631 evaluate` gives it (a_w, weighted and unweighted peak, crest
//!   factor, MTVV, VDV, MSDV with Wf, the 6.3.3 flags; `ride_psycho::iso2631`);
//! - wheel lift per corner (events, time lifted, the first and the longest), from the tyre's
//!   contact channel; with the linear tyre (`--linear-tyre`), the samples at which its total
//!   force (static load plus the dynamic force) would pull, past which that model is not valid;
//! - stop contact per stop, the same way;
//! - the ISO 2631-5 multiple-shock assessment of the seat's vertical acceleration, streamed
//!   (`ride_psycho::iso2631::shock::StreamingShock`) for Annex C's default exposure (a male from
//!   20 for 20 years of 120 days, the run being the day's exposure: [`Exposure::default`]);
//! - optionally the seat record, for the Stevens rating of its one-third-octave bands
//!   ([`band_dci`]).

use ride_core::Result;
use ride_model::SiUnit;
use ride_model::{Channel, Quantity};
use ride_psycho::bands::BandRating;
use ride_psycho::iso2631::shock::{Exposure, ShockAssessment, StreamingShock};
use ride_psycho::iso2631::{Integration, StreamingEvaluation, Weighting};
use ride_psycho::stevens::{Motion, StevensModel};
use serde::Serialize;
use std::collections::BTreeMap;

/// ISO 2631-1 values of one acceleration channel (m/s², VDV m/s^1.75), as
/// `ride iso2631 evaluate` gives them.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Accel {
    /// Unweighted r.m.s., m/s².
    pub rms: f64,
    /// Wk-weighted r.m.s. a_w, m/s².
    pub a_w: f64,
    /// Wk-weighted peak |a_w(t)|, m/s².
    pub peak: f64,
    /// Unweighted peak |a|, m/s².
    pub peak_unweighted: f64,
    /// Weighted peak over a_w (0 for a zero signal).
    pub crest_factor: f64,
    /// Maximum transient vibration value (1 s running r.m.s.), m/s².
    pub mtvv: f64,
    /// Vibration dose value, m/s^1.75.
    pub vdv: f64,
    /// Motion sickness dose value, with Wf (ISO 2631-1 Annex D), m/s^1.5.
    pub msdv: f64,
    /// The ISO 2631-1 6.3.3 ratios.
    pub flags: ride_psycho::iso2631::ShockFlags,
}

/// A corner's wheel lift over a run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Lift {
    /// How many times the wheel left the road.
    pub events: usize,
    /// Time off the road, s.
    pub time_lifted_s: f64,
    /// Time off the road over the run's duration.
    pub fraction: f64,
    /// When it first left the road, s.
    pub first_s: Option<f64>,
    /// The longest time off the road, s.
    pub longest_s: f64,
    /// With the linear tyre: the tyre pulled on the road, and the model is not valid past
    /// `first_s`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<&'static str>,
}

/// A stop's contact over a run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StopContact {
    /// How many times the stop was struck.
    pub events: usize,
    /// Time in contact, s.
    pub time_in_contact_s: f64,
    /// Time in contact over the run's duration.
    pub fraction: f64,
    /// When it was first struck, s.
    pub first_s: Option<f64>,
    /// The longest contact, s.
    pub longest_s: f64,
    /// Its largest force, N.
    pub peak_force: f64,
}

/// Counts the episodes of a condition sample by sample: how many, how long, the first and
/// the longest (each sample stands for one step).
#[derive(Debug, Clone, Default)]
struct Episodes {
    events: usize,
    samples: usize,
    first: Option<f64>,
    run: usize,
    longest: usize,
}

impl Episodes {
    /// Time in the condition (s), its fraction of `duration` (s) and the longest episode (s),
    /// each sample standing for a step `dt` (s).
    fn times(&self, dt: f64, duration: f64) -> (f64, f64, f64) {
        let time = self.samples as f64 * dt;
        (time, time / duration, self.longest as f64 * dt)
    }

    fn push(&mut self, t: f64, on: bool) {
        if on {
            if self.run == 0 {
                self.events += 1;
                self.first.get_or_insert(t);
            }
            self.run += 1;
            self.samples += 1;
            self.longest = self.longest.max(self.run);
        } else {
            self.run = 0;
        }
    }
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
    /// The floor's: the body's vertical acceleration at the seat base.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub floor_accel: Option<Accel>,
    /// SEAT (ISO 10326-1): the seat's a_w over the floor's, both Wk, %; absent when the floor
    /// does not move.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seat_effective_amplitude_transmissibility: Option<f64>,
    /// Largest |suspension travel| per corner (`max` for the quarter car), m.
    pub suspension_travel_max_abs: BTreeMap<String, f64>,
    /// Largest |dynamic tyre force| per corner (`max` for the quarter car), N.
    pub tyre_force_max_abs: BTreeMap<String, f64>,
    /// Largest |damper tension| per corner with a damper curve (`max` for the quarter car), N.
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub damper_force_max_abs: BTreeMap<String, f64>,
    /// Wheel lift per corner (`wheel` for the quarter car).
    pub wheel_lift: BTreeMap<String, Lift>,
    /// Contact per stop (`bump_stop_fl`, …), for a model with stops.
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub stop_contact: BTreeMap<String, StopContact>,
    /// ISO 2631-5:2018 multiple shocks of the seat's vertical acceleration, for the exposure
    /// given in it (module docs).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub iso2631_5: Option<ShockAssessment>,
    /// The heave DCI of each one-third-octave band (1–15 Hz) of the seat acceleration, with
    /// Stevens parameters.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dci_third_octave_heave: Option<Vec<BandRating>>,
    /// The units of the values.
    pub units: BTreeMap<&'static str, &'static str>,
}

/// One acceleration channel's accumulators: its index, the ISO 2631-1 evaluation and Σa².
type AccelSums = (usize, StreamingEvaluation, f64);

/// What a run accumulates, sample by sample (module docs).
#[derive(Debug)]
pub struct Summary {
    channels: Vec<Channel>,
    max_abs: Vec<f64>,
    seat: Option<AccelSums>,
    body: Option<AccelSums>,
    floor: Option<AccelSums>,
    /// Per channel watched: the channel, and its episodes (lift or contact).
    episodes: Vec<(usize, Episodes)>,
    seat_record: Option<Vec<f64>>,
    /// The seat's spinal response (ISO 2631-5), and the exposure it is assessed for.
    shock: Option<(StreamingShock, Exposure)>,
    samples: usize,
    last_t: f64,
    dt: f64,
}

impl Summary {
    /// An empty summary of a run with these `channels` and step `dt` (s); `keep_seat` keeps
    /// the seat acceleration for [`Summary::finish`]'s band DCI.
    ///
    /// # Errors
    /// [`ride_core::Error::Psycho`] for a step the ISO 2631-1 weightings cannot filter at.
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
                    Ok(Some((i, e, 0.0)))
                }
                None => Ok(None),
            }
        };
        let seat = eval(Quantity::SeatAccel)?;
        let shock = match seat {
            Some(_) => Some((StreamingShock::new(1.0 / dt)?, Exposure::default())),
            None => None,
        };
        Ok(Self {
            max_abs: vec![0.0; channels.len()],
            seat,
            shock,
            body: eval(Quantity::BodyAccel)?,
            floor: eval(Quantity::FloorAccel)?,
            episodes: watched(channels).into_iter().map(|i| (i, Episodes::default())).collect(),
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
        for acc in [&mut self.seat, &mut self.body, &mut self.floor].into_iter().flatten() {
            let v = c[acc.0];
            acc.1.push(v);
            acc.2 += v * v;
        }
        for (i, e) in &mut self.episodes {
            let (ch, v) = (&self.channels[*i], c[*i]);
            let on = match ch.quantity {
                Quantity::Contact => v == 0.0,
                Quantity::TyreForce => ch.static_value.is_some_and(|s| s + v < 0.0),
                _ => v > 0.0,
            };
            e.push(t, on);
        }
        if let Some(seat) = &self.seat {
            if let Some(rec) = self.seat_record.as_mut() {
                rec.push(c[seat.0]);
            }
            if let Some((shock, _)) = self.shock.as_mut() {
                shock.push(c[seat.0]);
            }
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
    /// [`ride_core::Error::Psycho`] if the ISO 2631-1 evaluation of an acceleration fails (a run
    /// shorter than the 1 s running r.m.s.), or the seat acceleration's PSD cannot be estimated.
    pub fn finish(self, stevens: Option<&StevensModel>) -> Result<SimSummary> {
        let mut s = self.finish_values(stevens)?;
        if let (Some(seat), Some(floor)) = (&s.seat_accel, &s.floor_accel)
            && floor.a_w > 0.0
        {
            s.seat_effective_amplitude_transmissibility = Some(100.0 * seat.a_w / floor.a_w);
        }
        Ok(s)
    }

    fn finish_values(mut self, stevens: Option<&StevensModel>) -> Result<SimSummary> {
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
        let iso2631_5 = match self.shock.take() {
            Some((shock, e)) if n > 0 => Some(shock.finish(&e)?),
            _ => None,
        };
        Ok(SimSummary {
            iso2631_5,
            duration_s: self.last_t,
            dt_s: self.dt,
            suspension_travel_max_abs: by_corner(Quantity::SuspensionTravel),
            tyre_force_max_abs: by_corner(Quantity::TyreForce),
            damper_force_max_abs: by_corner(Quantity::DamperForce),
            wheel_lift: self.lifts(),
            stop_contact: self.stop_contacts(),
            dci_third_octave_heave: dci,
            seat_effective_amplitude_transmissibility: None,
            seat_accel: accel(self.seat, n)?,
            body_accel: accel(self.body, n)?,
            floor_accel: accel(self.floor, n)?,
            units: [
                ("accel", SiUnit::MetrePerSecondSquared.symbol()),
                ("vdv", SiUnit::MetrePerSecondToOnePointSevenFive.symbol()),
                ("msdv", SiUnit::MetrePerSecondToOnePointFive.symbol()),
                ("seat_effective_amplitude_transmissibility", SiUnit::Percent.symbol()),
                ("suspension_travel", SiUnit::Metre.symbol()),
                ("tyre_force", SiUnit::Newton.symbol()),
                ("damper_force", SiUnit::Newton.symbol()),
                ("stop_force", SiUnit::Newton.symbol()),
                ("iso2631_5.d_z", SiUnit::MetrePerSecondSquared.symbol()),
                ("iso2631_5.d_zd", SiUnit::MetrePerSecondSquared.symbol()),
                ("iso2631_5.s_d", SiUnit::Megapascal.symbol()),
                ("time", SiUnit::Second.symbol()),
            ]
            .into(),
        })
    }
}

/// The channels whose episodes a summary counts: each tyre's contact, or the linear tyre's
/// force where there is no contact channel; each stop's force.
fn watched(channels: &[Channel]) -> Vec<usize> {
    let has_contact = channels.iter().any(|c| c.quantity == Quantity::Contact);
    let lift = if has_contact { Quantity::Contact } else { Quantity::TyreForce };
    (0..channels.len())
        .filter(|&i| {
            let q = channels[i].quantity;
            q == lift || q == Quantity::BumpStopForce || q == Quantity::ReboundStopForce
        })
        .collect()
}

impl Summary {
    fn duration(&self) -> f64 {
        (self.samples as f64 * self.dt).max(f64::MIN_POSITIVE)
    }

    fn lifts(&self) -> BTreeMap<String, Lift> {
        let linear = !self.channels.iter().any(|c| c.quantity == Quantity::Contact);
        self.episodes
            .iter()
            .filter(|(i, _)| {
                matches!(self.channels[*i].quantity, Quantity::Contact | Quantity::TyreForce)
            })
            .map(|(i, e)| {
                let (time, fraction, longest) = e.times(self.dt, self.duration());
                let lift = Lift {
                    events: e.events,
                    time_lifted_s: time,
                    fraction,
                    first_s: e.first,
                    longest_s: longest,
                    note: (linear && e.events > 0).then_some(
                        "the linear tyre pulled on the road: the model is not valid past first_s",
                    ),
                };
                (self.channels[*i].corner.unwrap_or("wheel").to_string(), lift)
            })
            .collect()
    }

    fn stop_contacts(&self) -> BTreeMap<String, StopContact> {
        self.episodes
            .iter()
            .filter(|(i, _)| {
                matches!(
                    self.channels[*i].quantity,
                    Quantity::BumpStopForce | Quantity::ReboundStopForce
                )
            })
            .map(|(i, e)| {
                let ch = &self.channels[*i];
                let (time, fraction, longest) = e.times(self.dt, self.duration());
                let stop = StopContact {
                    events: e.events,
                    time_in_contact_s: time,
                    fraction,
                    first_s: e.first,
                    longest_s: longest,
                    peak_force: self.max_abs[*i],
                };
                (ch.name.trim_end_matches("_force").replace("_force_", "_"), stop)
            })
            .collect()
    }
}

fn accel(a: Option<AccelSums>, n: usize) -> Result<Option<Accel>> {
    let Some((_, e, sum)) = a else { return Ok(None) };
    let e = e.finish()?;
    Ok(Some(Accel {
        rms: (sum / n as f64).sqrt(),
        a_w: e.a_w,
        peak: e.peak,
        peak_unweighted: e.peak_unweighted,
        crest_factor: e.crest_factor,
        mtvv: e.mtvv,
        vdv: e.vdv,
        msdv: e.msdv,
        flags: e.flags,
    }))
}

/// The heave DCI of each one-third-octave band (1–15 Hz) of a seat acceleration record sampled
/// every `dt` s: its Welch PSD (segments of a power of two samples, up to 16 s), the bands' r.m.s.
/// (`ride_psycho::bands::third_octave_bands`) and their ratings, never extrapolated.
///
/// # Errors
/// [`ride_core::Error::Road`] if the record is too short for a PSD.
pub fn band_dci(seat: &[f64], dt: f64, model: &StevensModel) -> Result<Vec<BandRating>> {
    let fs = 1.0 / dt;
    let mut segment = 8usize;
    while segment * 2 <= seat.len() && (segment * 2) as f64 <= 16.0 * fs {
        segment *= 2;
    }
    let (f, psd) = ride_road::profile::welch(seat, dt, segment)?;
    let band = (f.get(1).copied().unwrap_or(f64::INFINITY), f.last().copied().unwrap_or(0.0));
    let bands = ride_psycho::bands::third_octave_bands(&f, &psd, band, 1.0, 15.0);
    Ok(ride_psycho::bands::rate_bands(bands, model, Motion::Heave)?)
}
