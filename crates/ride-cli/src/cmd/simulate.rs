//! `ride simulate`: a vehicle driven over a road profile in the time domain (`ride::simulate`),
//! with the ISO 2631-1 evaluation of the seat and body accelerations.

use crate::cli::{ALL_FORMATS, Format, ModelArgs, OutArgs, formats, usage};
use crate::output::{Report, Rows};
use anyhow::Result;
use ride::simulate::{Profile, SimSettings, Simulation, simulate};
use ride::table::{Figure, Plot, Scale, Series, Table};
use ride_psycho::iso2631::{Integration, Weighting, evaluate};
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// The flags of `ride simulate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    /// The profile: CSV with distance_m and left_m,right_m or elevation_m (m).
    #[arg(long)]
    profile: PathBuf,
    /// Speed, m/s.
    #[arg(long)]
    speed: f64,
    /// Time step, s (at most 0.005: 200 Hz for the ISO 2631-1 weightings).
    #[arg(long, default_value_t = 0.001)]
    dt: f64,
    /// Duration, s (default: until the rear axle leaves the profile).
    #[arg(long)]
    duration: Option<f64>,
    /// Fitted Stevens parameters: adds the heave DCI of each one-third-octave band (1–15 Hz) of
    /// the seat acceleration (Welch PSD), with the same stimulus convention as random-road.
    #[arg(long)]
    stevens: Option<PathBuf>,
    /// Output format: csv (the time histories) or json (the summary).
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "json")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

/// ISO 2631-1 values of one acceleration channel.
#[derive(Debug, Serialize)]
struct Accel {
    rms: f64,
    peak: f64,
    a_w: f64,
    crest_factor: f64,
    mtvv: f64,
    vdv: f64,
}

/// Where the total tyre force would first go negative.
#[derive(Debug, Serialize)]
struct Lift {
    corner: String,
    time_s: f64,
    note: &'static str,
}

/// The summary of a run.
#[derive(Debug, Serialize)]
struct SimReport {
    duration_s: f64,
    dt_s: f64,
    seat_accel: Option<Accel>,
    body_accel: Option<Accel>,
    suspension_travel_max_abs: BTreeMap<String, f64>,
    tyre_force_max_abs: BTreeMap<String, f64>,
    wheel_lift: Option<Lift>,
    #[serde(skip_serializing_if = "Option::is_none")]
    dci_third_octave_heave: Option<Vec<ride::random_road::BandRating>>,
    units: BTreeMap<&'static str, &'static str>,
    #[serde(skip)]
    sim: Simulation,
}

impl SimReport {
    fn table(&self) -> Table {
        let mut cols = vec!["time_s".to_string()];
        cols.extend(self.sim.dofs.iter().map(|d| d.0.clone()));
        cols.extend(self.sim.channels.iter().map(|c| c.0.clone()));
        let mut t = Table::new(&cols.iter().map(String::as_str).collect::<Vec<_>>());
        for (k, time) in self.sim.time.iter().enumerate() {
            let mut row = vec![*time];
            row.extend(self.sim.dofs.iter().map(|d| d.1[k]));
            row.extend(self.sim.channels.iter().map(|c| c.2[k]));
            t.push(row);
        }
        t
    }
}

impl Report for SimReport {
    fn rows(&self) -> Rows {
        Rows::from(&self.table())
    }
    fn figure(&self) -> Option<Figure> {
        Some(Figure {
            id: "simulate".into(),
            title: "Seat and body vertical acceleration".into(),
            table: self.table(),
            plot: Plot::lines(
                "time_s",
                vec![Series::line("seat_accel", "seat"), Series::line("body_accel", "body")],
                "Time (s)",
                "Acceleration (m/s²)",
                Scale::Linear,
                Scale::Linear,
            ),
        })
    }
}

/// The ISO 2631-1 values of a channel (Wk).
fn accel(sim: &Simulation, name: &str) -> Result<Option<Accel>> {
    let Some(c) = sim.channels.iter().find(|c| c.0 == name) else { return Ok(None) };
    let x = &c.2;
    let rms = (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt();
    let peak = x.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    match evaluate(Weighting::Wk, x, 1.0 / sim.dt, 1.0, Integration::Linear) {
        Ok(e) => Ok(Some(Accel {
            rms,
            peak,
            a_w: e.a_w,
            crest_factor: e.crest_factor,
            mtvv: e.mtvv,
            vdv: e.vdv,
        })),
        // a run shorter than the 1 s window, or no motion at all
        Err(e) => Err(anyhow::anyhow!("{name}: {e}")),
    }
}

/// The largest |value| of each channel whose name starts with `prefix`, by corner.
fn max_abs(sim: &Simulation, prefix: &str) -> BTreeMap<String, f64> {
    sim.channels
        .iter()
        .filter(|c| c.0.starts_with(prefix))
        .map(|c| {
            let corner = c.0.trim_start_matches(prefix).trim_start_matches('_');
            let key = if corner.is_empty() { "max".to_string() } else { corner.to_string() };
            (key, c.2.iter().fold(0.0_f64, |m, v| m.max(v.abs())))
        })
        .collect()
}

/// The first corner and time where static load + dynamic tyre force < 0.
fn wheel_lift(sim: &Simulation) -> Option<Lift> {
    let mut first: Option<Lift> = None;
    for (name, _, v, load) in sim.channels.iter().filter(|c| c.0.starts_with("tyre_force")) {
        let Some(load) = load else { continue };
        if let Some(k) = v.iter().position(|f| load + f < 0.0) {
            let t = sim.time[k];
            if first.as_ref().is_none_or(|l| t < l.time_s) {
                let corner = name.trim_start_matches("tyre_force").trim_start_matches('_');
                first = Some(Lift {
                    corner: if corner.is_empty() { "wheel".into() } else { corner.into() },
                    time_s: t,
                    note: "the tyre would leave the road: the linear model is not valid past this time",
                });
            }
        }
    }
    first
}

/// The one-third-octave DCI of the seat acceleration (Welch PSD, segments of up to 16 s).
fn band_dci(
    sim: &Simulation,
    stevens: &std::path::Path,
) -> Result<Vec<ride::random_road::BandRating>> {
    let model = ride::perception::read_model(stevens)?;
    let seat =
        sim.channels.iter().find(|c| c.0 == "seat_accel").map(|c| c.2.as_slice()).unwrap_or(&[]);
    let fs = 1.0 / sim.dt;
    let mut segment = 8usize;
    while segment * 2 <= seat.len() && (segment * 2) as f64 <= 16.0 * fs {
        segment *= 2;
    }
    let (f, psd) = ride_road::profile::welch(seat, sim.dt, segment)
        .map_err(|e| anyhow::anyhow!("seat acceleration PSD: {e}"))?;
    let band = (f.get(1).copied().unwrap_or(f64::INFINITY), f.last().copied().unwrap_or(0.0));
    let bands = ride::random_road::third_octave_bands(&f, &psd, band, 1.0, 15.0);
    Ok(ride::random_road::rate_bands(bands, &model, ride_psycho::stevens::Motion::Heave))
}

/// Runs `ride simulate`.
pub fn run(a: Args) -> Result<()> {
    let v = a.model.doc()?.build()?;
    let profile = Profile::read(&a.profile)?;
    let s = SimSettings { speed: a.speed, dt: a.dt, duration: a.duration };
    let sim = simulate(&v, &profile, &s).map_err(|e| match e {
        ride::Error::Settings(ref m)
            if m.starts_with("speed") || m.starts_with("dt") || m.starts_with("duration") =>
        {
            usage("--speed, --dt, --duration", e)
        }
        other => other.into(),
    })?;
    let report = SimReport {
        duration_s: sim.time.last().copied().unwrap_or(0.0),
        dt_s: sim.dt,
        seat_accel: accel(&sim, "seat_accel")?,
        body_accel: accel(&sim, "body_accel")?,
        suspension_travel_max_abs: max_abs(&sim, "suspension_travel"),
        tyre_force_max_abs: max_abs(&sim, "tyre_force"),
        wheel_lift: wheel_lift(&sim),
        dci_third_octave_heave: match &a.stevens {
            Some(p) => Some(band_dci(&sim, p)?),
            None => None,
        },
        units: [
            ("accel", "m/s²"),
            ("vdv", "m/s^1.75"),
            ("suspension_travel", "m"),
            ("tyre_force", "N"),
        ]
        .into(),
        sim,
    };
    a.out.write(a.format, &report)
}
