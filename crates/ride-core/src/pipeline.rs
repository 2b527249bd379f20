//! The prediction pipeline of section 3.4: from a vehicle and an input to seat accelerations and
//! the predicted discomfort index per frequency.
//!
//! For an input pattern (heave, pitch or roll, [`ride_road::Pattern`]) every wheel involved moves
//! with the velocity amplitude v (default 0.05 m/s), that is a displacement amplitude v/ω (eq. 9,
//! [`constant_velocity_displacement`]). The stimulus (by default the occupant's vertical
//! acceleration |z̈| = ω²·|X_seat_bounce|, `docs/model.md` "Prediction pipeline") is
//! rated with the Stevens parameters of that pattern at that frequency: DCI = p(f)·a^χ(f).
//!
//! An arbitrary four-wheel input spectrum is first decomposed by eq. (10)'s pseudo-inverse
//! ([`ride_road::wheel_map`]) into heave, pitch and roll; each part drives the vehicle on its own
//! and is rated with its own parameters, and the warp part that eq. (10) cannot represent is
//! reported with the acceleration it causes. The ISO 2631-1 weighted r.m.s. acceleration
//! |W(f)|·a_rms of the same response is reported beside the DCI, with W = Wk for a translational
//! (vertical) stimulus and We for a rotational one.
//!
//! The stimulus and the Stevens parameters must be of one kind ([`StimulusUnit`]): a rotational
//! DOF (rad/s²) is rated only with parameters whose file declares `unit = rad/s2`, and a
//! translational one only with `m/s2` parameters (the default). The quarter car takes heave input
//! at its one wheel; its stimulus is `seat` by default.

use crate::grid::FrequencyGrid;
use crate::parallel::par_map_freqs;
use crate::response::physical_dof;
use crate::vehicle::Vehicle;
use crate::{Error, Result};
use ride_model::SiUnit;
use ride_model::{C64, MaxwellForm, System};
use ride_psycho::iso2631::Weighting;
use ride_psycho::stevens::{Motion, Prediction, StevensModel, StimulusUnit};
use ride_road::Pattern;
use ride_road::spectrum::constant_velocity_displacement;
use ride_road::wheel_map::WheelMap;
use std::f64::consts::PI;

/// The paper's velocity amplitude, m/s.
pub const DEFAULT_VELOCITY: f64 = 0.05;

/// Which acceleration is the stimulus `a` of eq. (1).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum Stimulus {
    /// The occupant's vertical acceleration ω²|X| (m/s²) of `seat_bounce` (full vehicle) or
    /// `seat` (quarter car): the paper's choice.
    #[default]
    SeatVertical,
    /// The acceleration ω²|X| of any DOF by name, for example `body_heave` (m/s²) or
    /// `seat_pitch` (rad/s², with parameters fitted on rotational ratings).
    Dof(String),
}

/// A stimulus resolved on a model: which DOF, of which kind, weighted how.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedStimulus {
    /// The DOF's name.
    pub dof: String,
    /// Its index among the model's physical DOFs.
    pub index: usize,
    /// Translational (m/s²) or rotational (rad/s²).
    pub unit: StimulusUnit,
    /// The ISO 2631-1 weighting of its kind: Wk (vertical) or We (rotational).
    pub weighting: Weighting,
}

impl ResolvedStimulus {
    /// The acceleration unit, `m/s²` or `rad/s²`.
    pub fn symbol(&self) -> &'static str {
        match self.unit {
            StimulusUnit::Translational => SiUnit::MetrePerSecondSquared.symbol(),
            StimulusUnit::Rotational => SiUnit::RadianPerSecondSquared.symbol(),
        }
    }
}

/// Resolves `stimulus` on `vehicle` and checks that `model` rates its kind of acceleration.
///
/// # Errors
/// [`Error::UnknownName`] for a DOF the model does not have (the message lists its DOFs), or a
/// stimulus whose kind (translational or rotational) differs from the parameters'.
pub fn resolve_stimulus(
    vehicle: &Vehicle,
    stimulus: &Stimulus,
    model: &StevensModel,
) -> Result<ResolvedStimulus> {
    resolve_on(&vehicle.system(MaxwellForm::Condensed)?, stimulus, model)
}

/// [`resolve_stimulus`] on an assembled system.
fn resolve_on(sys: &System, stimulus: &Stimulus, model: &StevensModel) -> Result<ResolvedStimulus> {
    let name = match stimulus {
        Stimulus::SeatVertical if sys.dof_index("seat_bounce").is_some() => "seat_bounce",
        Stimulus::SeatVertical => "seat",
        Stimulus::Dof(d) => d,
    };
    let index = physical_dof(sys, name).map_err(|e| match e {
        Error::UnknownName { name, known, .. } => {
            Error::UnknownName { kind: "stimulus", name, known }
        }
        other => other,
    })?;
    let (unit, weighting) = match sys.dofs()[index].unit {
        ride_model::Unit::Radian => (StimulusUnit::Rotational, Weighting::We),
        ride_model::Unit::Metre => (StimulusUnit::Translational, Weighting::Wk),
    };
    if unit != model.unit() {
        let kind: Vec<&str> = sys.dofs()[..sys.physical_dofs()]
            .iter()
            .filter(|d| {
                (d.unit == ride_model::Unit::Radian) == (model.unit() == StimulusUnit::Rotational)
            })
            .map(|d| d.name.as_str())
            .collect();
        let what = |u: StimulusUnit| match u {
            StimulusUnit::Rotational => "rotational",
            StimulusUnit::Translational => "translational",
        };
        return Err(Error::setting(
            "stimulus",
            name,
            format!(
                "a DOF of {} acceleration, which the Stevens parameters rate: `{name}` is {} \
                 acceleration ({unit}), the parameters rate {} acceleration (unit = {}; m/s2 is \
                 the default where a file has no `unit` column): rate one of {}, or give \
                 parameters fitted on {} ratings (unit = {unit})",
                what(model.unit()),
                what(unit),
                what(model.unit()),
                model.unit(),
                if kind.is_empty() {
                    "none of this model's DOFs".to_string()
                } else {
                    kind.join(", ")
                },
                what(unit),
            ),
        ));
    }
    Ok(ResolvedStimulus { dof: name.to_string(), index, unit, weighting })
}

/// Settings of a prediction. Numerical settings only: the vehicle and the perception model are
/// arguments.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Velocity amplitude at each wheel, m/s (default 0.05).
    pub velocity: f64,
    /// Frequencies, Hz.
    pub grid: FrequencyGrid,
    /// The stimulus (default: seat vertical acceleration).
    pub stimulus: Stimulus,
    /// Predict outside the fitted frequency range (flagged) instead of failing.
    pub extrapolate: bool,
    /// Rear-wheel lag, s: wheelbase/V as on a road at speed V (`InputPattern::at_speed`); 0 (the
    /// default, the paper's) drives every wheel in phase.
    pub rear_delay_s: f64,
}

impl Settings {
    /// v = 0.05 m/s, seat vertical acceleration, no extrapolation, on `grid`.
    pub fn new(grid: FrequencyGrid) -> Self {
        Self {
            velocity: DEFAULT_VELOCITY,
            grid,
            stimulus: Stimulus::SeatVertical,
            extrapolate: false,
            rear_delay_s: 0.0,
        }
    }
}

/// One predicted point.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Point {
    /// Frequency, Hz.
    pub freq_hz: f64,
    /// Stimulus acceleration amplitude, m/s² (translational) or rad/s² (rotational).
    pub accel: f64,
    /// Its r.m.s. value, accel/√2 (a harmonic).
    pub accel_rms: f64,
    /// |W(f)|·accel_rms, the ISO 2631-1 weighted r.m.s. acceleration a_w of the same response
    /// (W = Wk for a translational stimulus, We for a rotational one).
    pub accel_w: f64,
    /// The predicted DCI (raw, rounded, flags).
    pub dci: Prediction,
}

/// The prediction for one input pattern (or one part of a decomposed input).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Curve {
    /// `heave`, `pitch` or `roll`.
    pub input: Motion,
    /// One point per frequency.
    pub points: Vec<Point>,
}

impl Curve {
    /// Largest raw DCI over the grid.
    pub fn peak_dci(&self) -> f64 {
        self.points.iter().map(|p| p.dci.raw).fold(f64::NEG_INFINITY, f64::max)
    }
    /// Frequency average of the raw DCI (trapezoidal in frequency over the grid).
    pub fn mean_dci(&self) -> f64 {
        let p = &self.points;
        if p.len() < 2 {
            return p.first().map_or(f64::NAN, |x| x.dci.raw);
        }
        let area: f64 = p
            .windows(2)
            .map(|w| 0.5 * (w[0].dci.raw + w[1].dci.raw) * (w[1].freq_hz - w[0].freq_hz))
            .sum();
        area / (p[p.len() - 1].freq_hz - p[0].freq_hz)
    }
}

fn check_velocity(v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(Error::setting("velocity", v, "a finite velocity amplitude > 0 m/s"))
    }
}

/// Stimulus amplitude per unit road displacement amplitude pattern `weights`, per frequency:
/// ω²·|X_dof|, computed in parallel over frequencies. A quarter car (one road input) takes only
/// the heave pattern.
fn stimulus_per_metre(
    sys: &System,
    stim: &ResolvedStimulus,
    freqs: &[f64],
    inputs: &[Motion],
    rear_delay_s: f64,
) -> Result<Vec<Vec<f64>>> {
    let n = sys.road_inputs().len();
    if n != 4 && inputs.iter().any(|m| *m != Motion::Heave) {
        let m = inputs.iter().find(|m| **m != Motion::Heave).copied().unwrap_or(Motion::Heave);
        return Err(Error::Unsupported {
            what: format!(
                "input {m}: a quarter car has one wheel and takes heave input only; {m} input"
            ),
            needs: "a full_vehicle model",
            // the model file and the input together: an input error, not a flag's
            key: "model",
        });
    }
    let weights: Vec<[f64; 4]> = inputs.iter().map(|m| pattern(*m).wheels()).collect();
    let i = stim.index;
    par_map_freqs(sys, freqs, |h, f| {
        let w = 2.0 * PI * f;
        let x = h.receptance(w)?;
        // rear wheels (RL, RR) lag the front ones on a road
        let lag = C64::from_polar(1.0, -w * rear_delay_s);
        let d = [C64::new(1.0, 0.0), lag, lag, C64::new(1.0, 0.0)];
        Ok(weights
            .iter()
            .map(|p| w * w * (0..n).map(|k| x[(i, k)] * d[k] * p[k]).sum::<C64>().norm())
            .collect())
    })
}

fn rate(
    m: Motion,
    freqs: &[f64],
    accel: &[f64],
    model: &StevensModel,
    weighting: Weighting,
    extrapolate: bool,
) -> Result<Curve> {
    let points = freqs
        .iter()
        .zip(accel)
        .map(|(&f, &a)| {
            // the model rates the stimulus in the measure its ratings declare
            let dci = model
                .predict(m, f, model.stimulus().of_harmonic(a), extrapolate)
                .map_err(|reason| Error::Rating { motion: m, reason })?;
            let accel_rms = a / std::f64::consts::SQRT_2;
            Ok(Point {
                freq_hz: f,
                accel: a,
                accel_rms,
                accel_w: weighting.magnitude(f) * accel_rms,
                dci,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Curve { input: m, points })
}

/// The road pattern a rated motion belongs to.
pub fn pattern(m: Motion) -> Pattern {
    match m {
        Motion::Heave => Pattern::Heave,
        Motion::Pitch => Pattern::Pitch,
        Motion::Roll => Pattern::Roll,
    }
}

/// Seat accelerations and DCI for pure heave, pitch or roll inputs at constant velocity amplitude.
///
/// # Errors
/// [`Error::Unsupported`] for pitch or roll input on a quarter car, [`Error::InvalidSetting`], a bad velocity, a stimulus the
/// model lacks or the parameters do not rate ([`resolve_stimulus`]), or a frequency outside the
/// fitted range without extrapolation; [`Error::Model`] for a singular system.
pub fn predict_patterns(
    vehicle: &Vehicle,
    inputs: &[Motion],
    model: &StevensModel,
    s: &Settings,
) -> Result<Vec<Curve>> {
    check_velocity(s.velocity)?;
    let freqs = s.grid.freqs();
    let sys = vehicle.system(MaxwellForm::Condensed)?;
    let stim = resolve_on(&sys, &s.stimulus, model)?;
    let per_m = stimulus_per_metre(&sys, &stim, freqs, inputs, s.rear_delay_s)?;
    inputs
        .iter()
        .enumerate()
        .map(|(k, m)| {
            let accel: Vec<f64> = freqs
                .iter()
                .zip(&per_m)
                .map(|(f, row)| row[k] * constant_velocity_displacement(s.velocity, *f))
                .collect();
            rate(*m, freqs, &accel, model, stim.weighting, s.extrapolate)
        })
        .collect()
}

/// The prediction for an arbitrary four-wheel input.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Decomposed {
    /// Heave, pitch and roll parts, each rated with its own parameters.
    pub parts: Vec<Curve>,
    /// ‖x − A·y‖ per frequency, m: the warp part eq. (10) cannot represent.
    pub warp_norm: Vec<f64>,
    /// The stimulus acceleration the warp part causes on its own, per frequency.
    pub warp_accel: Vec<f64>,
}

/// Decomposes a four-wheel complex displacement spectrum (m; one `[FL, RL, RR, FR]` per grid
/// frequency) with eq. (10) and rates each part.
///
/// # Errors
/// As [`predict_patterns`], and [`Error::InvalidSetting`] when the spectrum's length differs from the
/// grid's.
pub fn predict_spectrum(
    vehicle: &Vehicle,
    wheels: &[[C64; 4]],
    model: &StevensModel,
    s: &Settings,
) -> Result<Decomposed> {
    let freqs = s.grid.freqs();
    if wheels.len() != freqs.len() {
        return Err(Error::setting(
            "wheel spectra",
            wheels.len(),
            format!("one per frequency ({} frequencies)", freqs.len()),
        ));
    }
    vehicle.as_full_vehicle("a four-wheel input", "input")?;
    let map = WheelMap::new(vehicle.track(), vehicle.wheelbase())?;
    let sys = vehicle.system(MaxwellForm::Condensed)?;
    let stim = resolve_on(&sys, &s.stimulus, model)?;
    let i = stim.index;
    // per frequency: accelerations of heave, pitch, roll parts and of the warp residual
    let rows = par_map_freqs(&sys, freqs, |h, f| {
        let k = freqs.partition_point(|x| *x < f);
        let d = map.decompose_complex(wheels[k]);
        let w = 2.0 * PI * f;
        let x = h.receptance(w)?;
        let resp = |u: [C64; 4]| w * w * (0..4).map(|j| x[(i, j)] * u[j]).sum::<C64>().norm();
        let z = C64::new(0.0, 0.0);
        Ok([
            resp(map.compose_complex(d.heave, z, z)),
            resp(map.compose_complex(z, d.pitch, z)),
            resp(map.compose_complex(z, z, d.roll)),
            resp(d.residual),
            d.residual_norm,
        ])
    })?;
    let parts = Motion::ALL
        .iter()
        .enumerate()
        .map(|(k, m)| {
            let accel: Vec<f64> = rows.iter().map(|r| r[k]).collect();
            rate(*m, freqs, &accel, model, stim.weighting, s.extrapolate)
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Decomposed {
        parts,
        warp_norm: rows.iter().map(|r| r[4]).collect(),
        warp_accel: rows.iter().map(|r| r[3]).collect(),
    })
}
