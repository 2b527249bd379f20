//! The time domain: a vehicle driven over a road profile at constant speed.
//!
//! The linear model is integrated exactly in its first-order form ṡ = A·s + B_u·u + B_v·u̇
//! (`ride_model::first_order`, the form `modes` uses): with the road input held piecewise
//! linear over each step h (first-order hold),
//! s_{k+1} = Φ·s_k + Γ₀B_u·u_k + (Γ₁B_u + Γ₀B_v/h)·(u_{k+1} − u_k), where Φ = e^{Ah},
//! Γ₀ = ∫₀ʰ e^{Aτ}dτ and Γ₁ = ∫₀ʰ e^{A(h−τ)}τ/h dτ come from the eigen-decomposition
//! A = V·Λ·V⁻¹, whose reconstruction is checked before it is used. A profile sampled at a
//! multiple of V·h is reproduced exactly, so halving h changes nothing but rounding.
//!
//! Geometry: the front axle is at the profile's first distance at t = 0 and the rear axle
//! follows the wheelbase behind (the profile's first value is held before it starts); the left
//! track drives FL and RL, the right track RR and FR; the quarter car runs on the left track.
//! Everything starts at rest.

use crate::vehicle::Vehicle;
use crate::{Error, Result};
use ride_model::{C64, Channel, Matrix, MaxwellForm, Term};
use std::path::Path;

/// A road profile: elevations (m) of the left and right tracks at increasing distances (m).
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// Distances, m, strictly increasing.
    pub distance: Vec<f64>,
    /// Left-track elevation, m.
    pub left: Vec<f64>,
    /// Right-track elevation, m.
    pub right: Vec<f64>,
}

impl Profile {
    /// Reads a profile CSV: `distance_m` and either `left_m,right_m` or `elevation_m` (both
    /// tracks). The spacing may be non-uniform (it is interpolated linearly).
    ///
    /// # Errors
    /// [`Error::File`] naming the file and line or column for a missing column, a cell that is
    /// not a finite number, fewer than two points, or a distance that does not increase.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(&crate::read_text(path)?, path)
    }

    /// Parses profile CSV text, as [`Profile::read`]; `path` names it in errors.
    ///
    /// # Errors
    /// As [`Profile::read`].
    pub fn parse(text: &str, path: &Path) -> Result<Self> {
        let err = |m: String| Error::File { path: path.into(), message: m };
        let mut rdr = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(text.as_bytes());
        let h = rdr.headers().map_err(|e| err(e.to_string()))?.clone();
        let col = |n: &str| h.iter().position(|x| x == n);
        let cd = col("distance_m").ok_or_else(|| {
            err(format!("no column `distance_m` (the header has: {}); expected distance_m and left_m,right_m or elevation_m (m)", h.iter().collect::<Vec<_>>().join(", ")))
        })?;
        let (cl, cr) = match (col("left_m"), col("right_m"), col("elevation_m")) {
            (Some(l), Some(r), _) => (l, r),
            (_, _, Some(e)) => (e, e),
            _ => return Err(err("expected columns left_m,right_m or elevation_m (m)".into())),
        };
        let mut p = Profile { distance: vec![], left: vec![], right: vec![] };
        for (i, rec) in rdr.records().enumerate() {
            let line = i + 2;
            let rec = rec.map_err(|e| err(format!("line {line}: {e}")))?;
            let num = |c: usize| -> Result<f64> {
                let s = rec.get(c).unwrap_or("");
                s.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| {
                    err(format!(
                        "line {line}: `{s}` in column {}: expected a finite number (m)",
                        h.get(c).unwrap_or("")
                    ))
                })
            };
            let d = num(cd)?;
            if p.distance.last().is_some_and(|last| d <= *last) {
                return Err(err(format!("line {line}: distance_m = {d} does not increase")));
            }
            p.distance.push(d);
            p.left.push(num(cl)?);
            p.right.push(num(cr)?);
        }
        if p.distance.len() < 2 {
            return Err(err(format!("{} point(s): expected at least two", p.distance.len())));
        }
        Ok(p)
    }

    /// The elevation of a track at distance `x`, linear between points, held beyond the ends.
    pub fn at(&self, right: bool, x: f64) -> f64 {
        let z = if right { &self.right } else { &self.left };
        let d = &self.distance;
        if x <= d[0] {
            return z[0];
        }
        if x >= d[d.len() - 1] {
            return z[z.len() - 1];
        }
        let k = d.partition_point(|v| *v <= x);
        z[k - 1] + (z[k] - z[k - 1]) * (x - d[k - 1]) / (d[k] - d[k - 1])
    }
}

/// How to simulate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimSettings {
    /// Speed, m/s.
    pub speed: f64,
    /// Time step, s.
    pub dt: f64,
    /// Duration, s; `None`: until the rear axle leaves the profile.
    pub duration: Option<f64>,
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
    pub channels: Vec<(String, &'static str, Vec<f64>, Option<f64>)>,
}

/// The exact discretisation: Φ, P = Γ₀B_u and Q = Γ₁B_u + Γ₀B_v/h.
struct Discrete {
    phi: Matrix<f64>,
    p: Matrix<f64>,
    q: Matrix<f64>,
}

/// Φ, Γ₀ and Γ₁ of A from its eigen-decomposition, checked.
fn discretise(a: &Matrix<f64>, b_u: &Matrix<f64>, b_v: &Matrix<f64>, h: f64) -> Result<Discrete> {
    let n = a.nrows();
    let evd =
        ride_solver::eigen(a).map_err(|e| Error::Settings(format!("time integration: {e}")))?;
    let (lam, v) = (evd.values(), evd.vectors());
    let eye = Matrix::from_fn(n, n, |i, j| C64::new(if i == j { 1.0 } else { 0.0 }, 0.0));
    let vinv = ride_solver::solve(v, &eye).map_err(|e| Error::Settings(format!("time integration: the eigenvectors are singular ({e}); the model has no exact discretisation here")))?;
    // V·Λ·V⁻¹ must give A back
    let scale = a.max_abs().max(f64::MIN_POSITIVE);
    let mut worst = 0.0_f64;
    for i in 0..n {
        for j in 0..n {
            let r: C64 = (0..n).map(|k| v[(i, k)] * lam[k] * vinv[(k, j)]).sum();
            worst = worst.max((r - a[(i, j)]).norm());
        }
    }
    if worst > 1e-8 * scale {
        return Err(Error::Settings(format!(
            "time integration: the eigen-decomposition reconstructs A only to {:.1e} relative: the eigenvectors are ill-conditioned",
            worst / scale
        )));
    }
    let f = |g: &dyn Fn(C64) -> C64| -> Matrix<f64> {
        Matrix::from_fn(n, n, |i, j| {
            (0..n).map(|k| v[(i, k)] * g(lam[k]) * vinv[(k, j)]).sum::<C64>().re
        })
    };
    let phi = f(&|l| (l * h).exp());
    let g0 = f(&|l| {
        if (l * h).norm() < 1e-6 { h * (1.0 + l * h / 2.0) } else { ((l * h).exp() - 1.0) / l }
    });
    let g1 = f(&|l| {
        if (l * h).norm() < 1e-6 {
            h * (0.5 + l * h / 6.0)
        } else {
            ((l * h).exp() - 1.0 - l * h) / (l * l * h)
        }
    });
    let (g0bu, g1bu, g0bv) = (g0.matmul(b_u), g1.matmul(b_u), g0.matmul(b_v));
    let q = Matrix::from_fn(n, b_u.ncols(), |i, j| g1bu[(i, j)] + g0bv[(i, j)] / h);
    Ok(Discrete { phi, p: g0bu, q })
}

/// A prepared run: the discretised model, its channels and the road inputs.
pub struct Run<'a> {
    sys: ride_model::System,
    fo: ride_model::FirstOrder,
    d: Discrete,
    chans: Vec<Channel>,
    steps: usize,
    dt: f64,
    road: Box<dyn Fn(f64) -> Vec<f64> + 'a>,
}

impl std::fmt::Debug for Run<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Run")
            .field("steps", &self.steps)
            .field("dt", &self.dt)
            .finish_non_exhaustive()
    }
}

impl Run<'_> {
    /// Number of samples the run produces.
    pub fn steps(&self) -> usize {
        self.steps
    }
    /// Names of the physical DOFs, in the order of a sample's `dofs`.
    pub fn dof_names(&self) -> Vec<String> {
        self.sys.dofs()[..self.sys.physical_dofs()].iter().map(|d| d.name.clone()).collect()
    }
    /// The channels, in the order of a sample's `channels`.
    pub fn channels(&self) -> &[Channel] {
        &self.chans
    }
}

/// Prepares `vehicle` over `profile` (module docs), for [`stream`] or [`simulate`].
///
/// # Errors
/// [`Error::Settings`] for a speed or step not > 0, a step giving less than 200 Hz, or a failed
/// discretisation; [`Error::Model`] if the model cannot be assembled.
pub fn prepare<'a>(vehicle: &Vehicle, profile: &'a Profile, s: &SimSettings) -> Result<Run<'a>> {
    if !(s.speed.is_finite() && s.speed > 0.0) {
        return Err(Error::Settings(format!(
            "speed = {}: expected a finite value > 0 m/s",
            s.speed
        )));
    }
    if !(s.dt.is_finite() && s.dt > 0.0 && s.dt <= 1.0 / 200.0) {
        return Err(Error::Settings(format!(
            "dt = {} s: expected 0 < dt ≤ 0.005 s (at least 200 Hz, for the ISO 2631-1 weightings)",
            s.dt
        )));
    }
    let wheelbase = match vehicle {
        Vehicle::FullVehicle(f) => {
            f.params().geometry.cg_to_front_axle + f.params().geometry.cg_to_rear_axle
        }
        Vehicle::QuarterCar(_) => 0.0,
    };
    let x0 = profile.distance[0];
    let length = profile.distance[profile.distance.len() - 1] - x0;
    let duration = match s.duration {
        Some(d) if d.is_finite() && d > 0.0 => d,
        Some(d) => {
            return Err(Error::Settings(format!("duration = {d}: expected a finite value > 0 s")));
        }
        None => (length + wheelbase) / s.speed,
    };
    let steps = (duration / s.dt).floor() + 1.0;
    if steps > 1e9 {
        return Err(Error::Settings(format!(
            "{steps:.0} samples: at most 1e9; a longer dt or a shorter run"
        )));
    }
    let sys = vehicle.system(MaxwellForm::Explicit)?;
    let fo = ride_model::first_order(&sys)?;
    let d = discretise(&fo.a, &fo.b_u, &fo.b_v, s.dt)?;
    let chans = crate::random_road::channels(vehicle)?;
    let four = sys.road_inputs().len() == 4;
    let speed = s.speed;
    // road inputs FL, RL, RR, FR (or the quarter car's one) at time t
    let road = Box::new(move |t: f64| -> Vec<f64> {
        let (xf, xr) = (x0 + speed * t, x0 + speed * t - wheelbase);
        if four {
            vec![
                profile.at(false, xf),
                profile.at(false, xr),
                profile.at(true, xr),
                profile.at(true, xf),
            ]
        } else {
            vec![profile.at(false, xf)]
        }
    });
    Ok(Run { sys, fo, d, chans, steps: steps as usize, dt: s.dt, road })
}

/// Simulates `vehicle` over `profile` and keeps every sample (at most [`MAX_SAMPLES`]).
///
/// # Errors
/// As [`prepare`], and [`Error::Settings`] for more than [`MAX_SAMPLES`] samples (use
/// [`stream`] for longer runs).
pub fn simulate(vehicle: &Vehicle, profile: &Profile, s: &SimSettings) -> Result<Simulation> {
    let run = prepare(vehicle, profile, s)?;
    if run.steps > MAX_SAMPLES {
        return Err(Error::Settings(format!(
            "{} samples: at most {MAX_SAMPLES} kept in memory; stream longer runs",
            run.steps
        )));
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
        dt: run.dt,
        time,
        dofs: run.dof_names().into_iter().zip(dofs).collect(),
        channels: run
            .chans
            .iter()
            .zip(ch)
            .map(|(c, v)| (c.name.clone(), c.unit, v, c.static_value))
            .collect(),
    })
}

/// Receives each sample of [`stream`]: time (s), the physical DOFs, the channels.
pub type SampleSink<'s> = dyn FnMut(f64, &[f64], &[f64]) -> Result<()> + 's;

/// Runs a prepared simulation, handing each sample (time s, physical DOFs, channels) to
/// `sink` as it is computed: constant memory, whatever the length.
///
/// # Errors
/// The first error of `sink`; [`Error::Settings`] if the integration produces a non-finite value.
pub fn stream(run: &Run<'_>, sink: &mut SampleSink<'_>) -> Result<()> {
    let (fo, d, dt) = (&run.fo, &run.d, run.dt);
    let (ns, nq) = (fo.a.nrows(), fo.q.len());
    let np = run.sys.physical_dofs();
    let mut x = vec![0.0; ns];
    let mut next = vec![0.0; ns];
    let mut xdot = vec![0.0; ns];
    let mut values = vec![0.0; run.chans.len()];
    let mut u = (run.road)(0.0);
    for k in 0..run.steps {
        let t = k as f64 * dt;
        let un = (run.road)(t + dt);
        let du: Vec<f64> = un.iter().zip(&u).map(|(a, b)| (a - b) / dt).collect();
        // the state derivative at this sample, for accelerations
        for (i, xd) in xdot.iter_mut().enumerate() {
            *xd = (0..ns).map(|j| fo.a[(i, j)] * x[j]).sum::<f64>()
                + (0..u.len()).map(|w| fo.b_u[(i, w)] * u[w] + fo.b_v[(i, w)] * du[w]).sum::<f64>();
        }
        for (c, v) in run.chans.iter().zip(values.iter_mut()) {
            *v = channel_value(c, &x, &xdot, &u, &du, nq);
        }
        if let Some(v) = values.iter().find(|v| !v.is_finite()) {
            return Err(Error::Settings(format!("time integration produced {v} at {t} s")));
        }
        sink(t, &x[..np], &values)?;
        for (i, n) in next.iter_mut().enumerate() {
            *n = (0..ns).map(|j| d.phi[(i, j)] * x[j]).sum::<f64>()
                + (0..u.len())
                    .map(|w| d.p[(i, w)] * u[w] + d.q[(i, w)] * (un[w] - u[w]))
                    .sum::<f64>();
        }
        std::mem::swap(&mut x, &mut next);
        u = un;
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
