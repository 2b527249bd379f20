//! The time domain: a vehicle driven over a road profile at a constant speed or along a speed
//! profile ([`speed`]).
//!
//! | Module | What it does |
//! |---|---|
//! | [`profile`] | road profiles (CSV), elevations along each track |
//! | [`generate`] | generated profiles: ISO 8608 random roads and events (bumps, potholes, steps, ramps, sines) |
//! | [`speed`] | speed profiles: a speed that changes along the road, integrated exactly |
//! | [`integrator`] | the [`Integrator`] a run steps through; [`ExactHold`], the exact linear first-order hold |
//! | [`summary`] | what a run accumulates sample by sample: r.m.s., peaks, ISO 2631-1 values, wheel lift, band DCI |
//!
//! The model is integrated in its first-order form ṡ = A·s + B_u·u + B_v·u̇
//! (`ride_model::first_order`, the form `modes` uses) with the road input held piecewise linear
//! over each step ([`integrator`]).
//!
//! Geometry: the front axle is at the profile's first distance at t = 0 and the rear axle
//! follows the wheelbase behind (the profile's first value is held before it starts); the left
//! track drives FL and RL, the right track RR and FR; the quarter car runs on the left track
//! ([`Vehicle::road_under_wheels`]). Everything starts at rest in the static equilibrium on
//! the road's first elevations, so a profile's constant offset (a datum) changes no
//! acceleration, travel or force: it moves the car, not the ride.

mod error;
pub mod generate;
pub mod integrator;
pub mod nonlinear;
pub mod profile;
pub mod speed;
pub mod summary;

pub use error::{Result, TimeError};
pub use integrator::{ExactHold, Integrator};
pub use nonlinear::NonlinearHold;
pub use profile::{CrgTracks, Profile, parse_profile, profile_from_crg, read_profile};
pub use speed::SpeedProfile;
pub use summary::{SimSummary, Summary};

use ride_core::Error;
use ride_core::vehicle::Vehicle;
use ride_model::{Channel, MaxwellForm, Term};

/// How to simulate.
#[derive(Debug, Clone, PartialEq)]
pub struct SimSettings {
    /// Speed, m/s (unused with a speed profile).
    pub speed: f64,
    /// A speed that changes along the road ([`speed`]), instead of `speed`.
    pub speed_profile: Option<std::sync::Arc<SpeedProfile>>,
    /// Time step, s.
    pub dt: f64,
    /// Duration, s; `None`: until the rear axle leaves the profile.
    pub duration: Option<f64>,
    /// Keep the linear, bilateral tyre, which may pull on the road (today's model before
    /// nonlinear laws): `false` by default, a tyre that leaves the road.
    pub linear_tyre: bool,
}

impl SimSettings {
    /// The default time step, s: 1 kHz, five times the 200 Hz floor of the ISO 2631-1 weightings.
    pub const DEFAULT_DT: f64 = 0.001;

    /// At `speed` (m/s) with step `dt` (s) for `duration` (s; `None`: the whole profile), with
    /// the unilateral tyre.
    pub fn new(speed: f64, dt: f64, duration: Option<f64>) -> Self {
        Self { speed, speed_profile: None, dt, duration, linear_tyre: false }
    }
}

/// The most samples a simulation keeps in memory.
pub const MAX_SAMPLES: usize = 5_000_000;

/// A simulated run: DOF displacements and channels per sample.
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation {
    /// Time step, s.
    pub dt: f64,
    /// Times, s.
    pub time: Vec<f64>,
    /// Each physical DOF's displacement (m or rad).
    pub dofs: Vec<(String, Vec<f64>)>,
    /// Each output channel: name, unit, values, static value (a tyre's static load, N).
    pub channels: Vec<(String, ride_model::SiUnit, Vec<f64>, Option<f64>)>,
    /// What each channel is, in the same order ([`Run::channels`]).
    pub channel_defs: Vec<Channel>,
}

impl Simulation {
    /// The run's summary, as [`stream`] with a [`Summary`] would give it (the CLI's
    /// `simulate --format json`), with the band DCI if `stevens` is given.
    ///
    /// # Errors
    /// As [`Summary::new`] and [`Summary::finish`].
    pub fn summary(
        &self,
        stevens: Option<&ride_psycho::stevens::StevensModel>,
    ) -> ride_core::Result<SimSummary> {
        let mut sum = Summary::new(&self.channel_defs, self.dt, stevens.is_some())?;
        let mut row = vec![0.0; self.channels.len()];
        for (k, t) in self.time.iter().enumerate() {
            for (r, c) in row.iter_mut().zip(&self.channels) {
                *r = c.2[k];
            }
            sum.push(*t, &row);
        }
        sum.finish(stevens)
    }
}

/// A prepared run: the model's first-order form, its integrator, its channels and the road
/// under its wheels.
pub struct Run<'a> {
    sys: ride_model::System,
    hold: NonlinearHold,
    /// The linear channels, then one per law.
    chans: Vec<Channel>,
    linear_chans: usize,
    /// (tyre-force channel, tyre law): the law's residual joins the dynamic tyre force.
    tyre_terms: Vec<(usize, usize)>,
    /// The rows of ṡ the channels read (the velocity rows of accelerated DOFs).
    rate_rows: Vec<usize>,
    steps: usize,
    vehicle: Vehicle,
    /// The road the tyres see: the profile, or its footprint average.
    profile: std::borrow::Cow<'a, Profile>,
    speed: f64,
    /// The front axle's distance against time, for a speed profile.
    travel: Option<speed::Travel>,
    /// The first-order state at rest on the road's first elevations (module docs).
    start: Vec<f64>,
}

impl std::fmt::Debug for Run<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Run")
            .field("steps", &self.steps)
            .field("dt", &self.hold.dt())
            .finish_non_exhaustive()
    }
}

impl Run<'_> {
    /// Number of samples the run produces.
    pub fn steps(&self) -> usize {
        self.steps
    }
    /// The time step, s.
    pub fn dt(&self) -> f64 {
        self.hold.dt()
    }
    /// The nonlinear laws the run carries ([`ride_model::laws`]), in the order of their
    /// channels after the linear ones.
    pub fn laws(&self) -> &[ride_model::Law] {
        self.hold.laws()
    }
    /// Names of the physical DOFs, in the order of a sample's `dofs`.
    pub fn dof_names(&self) -> Vec<String> {
        self.sys.dofs()[..self.sys.physical_dofs()].iter().map(|d| d.name.clone()).collect()
    }
    /// The channels, in the order of a sample's `channels`.
    pub fn channels(&self) -> &[Channel] {
        &self.chans
    }
    /// The road under each wheel at time `t` (s), into `u`.
    fn road(&self, t: f64, u: &mut [f64]) {
        let front_x = match &self.travel {
            Some(tr) => tr.distance_at(t),
            None => self.profile.distance[0] + self.speed * t,
        };
        self.vehicle.road_under_wheels(&self.profile, front_x, u);
    }
}

/// The largest number of samples a run may have (streamed or not).
pub const MAX_STEPS: f64 = 1e9;

/// The number of samples of a run, with its settings checked (as [`prepare`] documents).
fn sample_count(vehicle: &Vehicle, profile: &Profile, s: &SimSettings) -> ride_core::Result<usize> {
    if s.speed_profile.is_none() && !(s.speed.is_finite() && s.speed > 0.0) {
        return Err(Error::setting("speed", s.speed, "a finite value > 0 m/s"));
    }
    if !(s.dt.is_finite() && s.dt > 0.0 && s.dt <= 1.0 / ride_psycho::iso2631::MIN_RATE_HZ) {
        return Err(Error::setting(
            "dt",
            format!("{} s", s.dt),
            "0 < dt ≤ 0.005 s (at least 200 Hz, for the ISO 2631-1 weightings)",
        ));
    }
    let x0 = profile.distance[0];
    let length = profile.distance[profile.distance.len() - 1] - x0;
    let duration = match s.duration {
        Some(d) if d.is_finite() && d > 0.0 => d,
        Some(d) => return Err(Error::setting("duration", d, "a finite value > 0 s")),
        None => match &s.speed_profile {
            Some(p) => speed::Travel::new(p, x0).time_at(x0 + length + vehicle.wheelbase()),
            None => (length + vehicle.wheelbase()) / s.speed,
        },
    };
    let steps = (duration / s.dt).floor() + 1.0;
    if steps > MAX_STEPS {
        let n = ride_solver::display_number;
        // too many samples: the speed's fault when it sets the duration, the step's otherwise
        if s.duration.is_none() {
            return Err(Error::setting(
                "speed",
                format!("{} m/s", n(s.speed)),
                format!(
                    "a speed that crosses the profile's {} m (and the wheelbase) in at most 1e9 \
                     samples of {} s: at this speed it takes {} s",
                    n(length),
                    n(s.dt),
                    n(duration)
                ),
            ));
        }
        return Err(Error::setting(
            "dt",
            format!("{} s for {} s ({} samples)", n(s.dt), n(duration), n(steps)),
            "at most 1e9 samples: a longer dt or a shorter run",
        ));
    }
    Ok(steps as usize)
}

/// Prepares `vehicle` over `profile` (module docs), for [`stream`] or [`simulate`].
///
/// # Errors
/// [`Error::InvalidSetting`] (`speed`, `dt`, `duration`) for a speed or step not > 0, a step
/// giving less than 200 Hz, or more than [`MAX_STEPS`] samples; [`Error::Solve`] for a failed
/// discretisation; [`Error::Model`] if the model cannot be assembled.
pub fn prepare<'a>(vehicle: &Vehicle, profile: &'a Profile, s: &SimSettings) -> Result<Run<'a>> {
    let steps = sample_count(vehicle, profile, s)?;
    let sys = vehicle.system(MaxwellForm::Explicit)?;
    let fo = ride_model::first_order(&sys)?;
    let laws = vehicle.laws(&sys, s.linear_tyre)?;
    let mut chans = vehicle.channels()?;
    let linear_chans = chans.len();
    let tyre_terms = laws
        .iter()
        .enumerate()
        .filter(|(_, l)| matches!(l.kind, ride_model::LawKind::Tyre { .. }))
        .filter_map(|(i, l)| {
            let c = chans.iter().position(|c| {
                c.quantity == ride_model::Quantity::TyreForce && c.corner == l.corner
            })?;
            Some((c, i))
        })
        .collect();
    let nq = fo.q.len();
    let mut rate_rows: Vec<usize> = chans
        .iter()
        .flat_map(|c| &c.terms)
        .filter_map(|(t, k)| match t {
            Term::Dof(i) if k[2] != 0.0 => Some(nq + i),
            _ => None,
        })
        .collect();
    rate_rows.sort_unstable();
    rate_rows.dedup();
    chans.extend(laws.iter().map(ride_model::Law::channel));
    let hold = NonlinearHold::new(&fo, &sys, laws, s.dt)?;
    let mut run = Run {
        sys,
        hold,
        chans,
        linear_chans,
        tyre_terms,
        rate_rows,
        steps,
        vehicle: vehicle.clone(),
        profile: match vehicle.footprint_length() {
            Some(l) => std::borrow::Cow::Owned(profile.enveloped(l)),
            None => std::borrow::Cow::Borrowed(profile),
        },
        speed: s.speed,
        travel: s.speed_profile.as_ref().map(|p| speed::Travel::new(p, profile.distance[0])),
        start: vec![],
    };
    let mut u0 = vec![0.0; run.sys.road_inputs().len()];
    run.road(0.0, &mut u0);
    run.start = at_rest_on(&fo, &u0)?;
    Ok(run)
}

/// The first-order state at rest on constant road elevations `u0` (m): ṡ = A s + B_u u0 = 0,
/// so s = −A⁻¹ B_u u0. A road that starts raised (a profile measured from a datum) so starts the
/// car on it, not falling onto it; on an even start this is the car at rest, zero.
fn at_rest_on(fo: &ride_model::FirstOrder, u0: &[f64]) -> Result<Vec<f64>> {
    if u0.iter().all(|u| *u == 0.0) {
        return Ok(vec![0.0; fo.a.nrows()]);
    }
    let ainv = ride_solver::inverse(&fo.a)?;
    let n = fo.a.nrows();
    let bu: Vec<f64> =
        (0..n).map(|i| (0..u0.len()).map(|w| fo.b_u[(i, w)] * u0[w]).sum()).collect();
    Ok((0..n).map(|i| -(0..n).map(|j| ainv[(i, j)] * bu[j]).sum::<f64>()).collect())
}

/// Simulates `vehicle` over `profile` and keeps every sample (at most [`MAX_SAMPLES`]).
///
/// # Errors
/// As [`prepare`], and [`Error::InvalidSetting`] for more than [`MAX_SAMPLES`] samples (use
/// [`stream`] for longer runs).
pub fn simulate(vehicle: &Vehicle, profile: &Profile, s: &SimSettings) -> Result<Simulation> {
    let run = prepare(vehicle, profile, s)?;
    if run.steps > MAX_SAMPLES {
        return Err(Error::setting(
            "duration",
            format!("{} samples", run.steps),
            format!("at most {MAX_SAMPLES} samples kept in memory; stream longer runs"),
        )
        .into());
    }
    let np = run.sys.physical_dofs();
    let mut time = Vec::with_capacity(run.steps);
    let mut dofs: Vec<Vec<f64>> = vec![Vec::with_capacity(run.steps); np];
    let mut ch: Vec<Vec<f64>> = vec![Vec::with_capacity(run.steps); run.chans.len()];
    stream(&run, &mut |t, q, c| {
        time.push(t);
        for (col, v) in dofs.iter_mut().zip(q) {
            col.push(*v);
        }
        for (col, v) in ch.iter_mut().zip(c) {
            col.push(*v);
        }
        Ok(())
    })?;
    Ok(Simulation {
        dt: run.dt(),
        time,
        dofs: run.dof_names().into_iter().zip(dofs).collect(),
        channels: run
            .chans
            .iter()
            .zip(ch)
            .map(|(c, v)| (c.name.clone(), c.unit, v, c.static_value))
            .collect(),
        channel_defs: run.chans.clone(),
    })
}

/// Receives each sample of [`stream`]: time (s), the physical DOFs, the channels.
pub type SampleSink<'s> = dyn FnMut(f64, &[f64], &[f64]) -> Result<()> + 's;

/// Runs a prepared simulation, handing each sample (time s, physical DOFs, channels) to
/// `sink` as it is computed: constant memory, whatever the length.
///
/// # Errors
/// The first error of `sink`; [`TimeError::Integration`] if the integration produces a non-finite
/// value.
pub fn stream(run: &Run<'_>, sink: &mut SampleSink<'_>) -> Result<()> {
    let (hold, dt) = (&run.hold, run.dt());
    let ns = hold.first_order_states();
    let (nu, nq) = (run.sys.road_inputs().len(), run.sys.physical_dofs());
    let np = run.sys.physical_dofs();
    let mut x = vec![0.0; hold.state_len()];
    x[..ns].copy_from_slice(&run.start);
    let mut next = vec![0.0; hold.state_len()];
    let mut ws = nonlinear::Workspace::default();
    let mut xdot = vec![0.0; ns];
    let mut values = vec![0.0; run.chans.len()];
    let (mut u, mut un, mut du) = (vec![0.0; nu], vec![0.0; nu], vec![0.0; nu]);
    run.road(0.0, &mut u);
    for k in 0..run.steps {
        let t = k as f64 * dt;
        run.road(t + dt, &mut un);
        for ((d, a), b) in du.iter_mut().zip(&un).zip(&u) {
            *d = (a - b) / dt;
        }
        if k == 0 {
            hold.start(&mut ws, t, &mut x, &u, &du)?;
        }
        // the state derivative at this sample, in the rows the channels read (accelerations)
        hold.rate_rows(&run.rate_rows, &x, &u, &du, &mut xdot);
        let (linear, laws) = values.split_at_mut(run.linear_chans);
        for (c, v) in run.chans.iter().zip(linear.iter_mut()) {
            *v = channel_value(c, &x, &xdot, &u, &du, nq);
        }
        hold.reported(&ws, &x, laws);
        for &(c, l) in &run.tyre_terms {
            // the dynamic tyre force is a compression: the law's residual tension, negated
            values[c] -= x[ns + l];
        }
        if let Some(v) = values.iter().find(|v| !v.is_finite()) {
            return Err(TimeError::Integration { time_s: t, value: *v });
        }
        sink(t, &x[..np], &values)?;
        hold.step_at(&mut ws, t, &x, &u, &un, &mut next)?;
        std::mem::swap(&mut x, &mut next);
        std::mem::swap(&mut u, &mut un);
    }
    Ok(())
}

/// A channel's value from the state (DOF i of the physical DOFs is state i, its velocity
/// state nq + i) and the road input and its rate.
fn channel_value(c: &Channel, x: &[f64], xdot: &[f64], u: &[f64], du: &[f64], nq: usize) -> f64 {
    c.terms
        .iter()
        .map(|(t, k)| match *t {
            Term::Dof(i) => k[0] * x[i] + k[1] * x[nq + i] + k[2] * xdot[nq + i],
            Term::Road(w) => k[0] * u[w] + k[1] * du[w],
        })
        .sum()
}
