//! `ride random-road`: the seat acceleration PSD and (Wk-weighted) r.m.s. on an ISO 8608 road.

use crate::cli::{ALL_FORMATS, Format, ModelArgs, OutArgs, formats, usage};
use crate::output::{Report, Rows};
use anyhow::Result;
use ride::random_road::{BandRating, RandomRoad, seat_response, third_octave_dci};
use ride::table::{Figure, Plot, Scale, Series, Table};
use ride_psycho::stevens::Motion;
use ride_road::spectrum::{Iso8608, RoadClass, Tracks};
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// The flags of `ride random-road`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    /// ISO 8608 class A–H (geometric mean of the class).
    #[arg(long, default_value = "C")]
    class: String,
    /// G_d(n0) in m³ instead of a class (n0 = 0.1 cycles/m).
    #[arg(long)]
    gd_n0: Option<f64>,
    /// Waviness w.
    #[arg(long, default_value_t = 2.0)]
    waviness: f64,
    /// Spatial band, cycles/m: lower end.
    #[arg(long, default_value_t = 0.011)]
    n_min: f64,
    /// Spatial band, cycles/m: upper end.
    #[arg(long, default_value_t = 2.83)]
    n_max: f64,
    /// Speed, m/s.
    #[arg(long)]
    speed: f64,
    /// Left and right tracks: independent (same PSD, uncorrelated), identical, or correlated=RHO
    /// (cross-spectrum RHO·G, 0 ≤ RHO ≤ 1).
    #[arg(long, default_value = "independent")]
    tracks: String,
    /// Lowest frequency, Hz (the band is also limited to the road's band at this speed).
    #[arg(long, default_value_t = 0.5)]
    f_min: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = 80.0)]
    f_max: f64,
    /// Number of log-spaced frequencies.
    #[arg(long, default_value_t = ride::random_road::DEFAULT_POINTS)]
    points: usize,
    /// Fitted Stevens parameters: adds the heave DCI of each one-third-octave band (JSON).
    #[arg(long)]
    stevens: Option<PathBuf>,
    /// Output format: json (r.m.s. values), csv or table (the PSD).
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "json")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Debug, Serialize)]
struct RoadOut {
    gd_n0_m3: f64,
    n0_cycles_per_m: f64,
    waviness: f64,
    band_cycles_per_m: [f64; 2],
}

/// The result of `ride random-road`: the r.m.s. values in JSON, the PSD as a table.
#[derive(Debug, Serialize)]
struct RoadReport {
    model: PathBuf,
    road: RoadOut,
    speed_mps: f64,
    tracks: String,
    band_hz: [f64; 2],
    points: usize,
    seat_accel_rms: f64,
    seat_accel_rms_wk: f64,
    units: BTreeMap<&'static str, &'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    dci_third_octave_heave: Option<Vec<BandRating>>,
    #[serde(skip)]
    psd: RandomRoad,
}

impl RoadReport {
    fn table(&self) -> Table {
        let mut t = Table::new(&["freq_hz", "road_psd", "seat_accel_psd"]);
        for k in 0..self.psd.freq_hz.len() {
            t.push(vec![self.psd.freq_hz[k], self.psd.road_psd[k], self.psd.seat_accel_psd[k]]);
        }
        t
    }
}

impl Report for RoadReport {
    fn rows(&self) -> Rows {
        Rows::from(&self.table())
    }
    fn figure(&self) -> Option<Figure> {
        Some(Figure {
            id: "random-road".into(),
            title: format!("Seat acceleration PSD at {} m/s", self.speed_mps),
            table: self.table(),
            plot: Plot::lines(
                "freq_hz",
                vec![Series::line("seat_accel_psd", "seat vertical acceleration")],
                "Frequency (Hz)",
                "PSD ((m/s²)²/Hz)",
                Scale::Log,
                Scale::Log,
            ),
        })
    }
}

/// The road of the flags.
fn road(a: &Args) -> Result<Iso8608> {
    let gd = match a.gd_n0 {
        Some(g) => g,
        None => RoadClass::parse(&a.class).map_err(|e| usage("--class", e))?.gd_n0(),
    };
    Iso8608::new(gd, a.waviness, a.n_min, a.n_max)
        .map_err(|e| usage("--gd-n0, --waviness, --n-min, --n-max", e))
}

/// Runs `ride random-road`.
pub fn run(a: Args) -> Result<()> {
    let v = a.model.doc()?.build()?;
    // a vehicle file of the wrong kind is an input error, not a usage error
    v.as_full_vehicle("random-road")?;
    let road = road(&a)?;
    let tracks = Tracks::parse(&a.tracks).ok_or_else(|| {
        usage(
            &format!("--tracks {}", a.tracks),
            "expected independent, identical or correlated=RHO with 0 ≤ RHO ≤ 1",
        )
    })?;
    if !(a.speed.is_finite() && a.speed > 0.0) {
        return Err(usage(
            "--speed",
            format!("speed = {}: expected a finite value > 0 m/s", a.speed),
        ));
    }
    let r =
        seat_response(&v, &road, a.speed, tracks, a.f_min, a.f_max, a.points).map_err(
            |e| match e {
                ride::Error::Settings(_) => usage("--f-min, --f-max, --points", e),
                other => other.into(),
            },
        )?;
    let dci = match &a.stevens {
        Some(p) => {
            Some(third_octave_dci(&r, &ride::perception::read_model(p)?, Motion::Heave, 1.0, 15.0))
        }
        None => None,
    };
    let report = RoadReport {
        model: a.model.model.clone(),
        road: RoadOut {
            gd_n0_m3: road.gd_n0,
            n0_cycles_per_m: road.n0,
            waviness: road.waviness,
            band_cycles_per_m: [road.n_min, road.n_max],
        },
        speed_mps: a.speed,
        tracks: a.tracks.clone(),
        band_hz: [r.band_hz.0, r.band_hz.1],
        points: r.freq_hz.len(),
        seat_accel_rms: r.seat_accel_rms,
        seat_accel_rms_wk: r.seat_accel_rms_wk,
        units: [("seat_accel_rms", "m/s²"), ("seat_accel_rms_wk", "m/s²")].into(),
        dci_third_octave_heave: dci,
        psd: r,
    };
    a.out.write(a.format, &report)
}
