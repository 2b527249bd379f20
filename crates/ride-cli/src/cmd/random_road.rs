//! `ride random-road`: comfort, suspension travel and road holding on an ISO 8608 road: the PSD
//! and r.m.s. of every channel, the Wk-weighted seat a_w, and the tyre load ratio per corner.

use crate::args::OutArgs;
use crate::model_args::Model;
use crate::model_args::ModelArgs;
use crate::output::{ALL_FORMATS, Format, formats};
use crate::output::{Report, Rows};
use anyhow::Result;
use ride::random_road::MetricValue;
use ride::random_road::linearise::Linearisation;
use ride::random_road::{BandRating, RandomRoad, road_response, third_octave_dci};
use ride::table::{Figure, Plot, Scale, Series, Table};
use ride_model::SiUnit;
use ride_psycho::stevens::Motion;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// The flags of `ride random-road`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    road: super::road_args::RoadArgs,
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
pub(crate) struct RoadReport {
    model: PathBuf,
    road: RoadOut,
    speed_mps: f64,
    tracks: String,
    band_hz: [f64; 2],
    points: usize,
    #[serde(flatten)]
    metrics: BTreeMap<&'static str, MetricValue>,
    units: BTreeMap<&'static str, &'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    dci_third_octave_heave: Option<Vec<BandRating>>,
    /// How the damper curves were linearised, for a vehicle with curves.
    #[serde(skip_serializing_if = "Option::is_none")]
    linearisation: Option<Linearisation>,
    #[serde(skip)]
    psd: RandomRoad,
    /// The vehicle's name, for the plot's title.
    #[serde(skip)]
    name: String,
}

impl RoadReport {
    /// The PSD of the road and of every channel, per frequency.
    fn table(&self) -> Table {
        let mut cols = vec!["freq_hz".to_string(), format!("road_psd_{}", psd_unit(SiUnit::Metre))];
        cols.extend(
            self.psd.channels.iter().map(|c| format!("{}_psd_{}", c.name, psd_unit(c.unit))),
        );
        let mut t = Table::new(&cols.iter().map(String::as_str).collect::<Vec<_>>());
        for k in 0..self.psd.freq_hz.len() {
            let mut row = vec![self.psd.freq_hz[k], self.psd.road_psd[k]];
            row.extend(self.psd.channels.iter().map(|c| c.psd[k]));
            t.push(row);
        }
        t
    }
}

/// The PSD columns' units: a channel's unit, the suffix of its PSD column's name (its square
/// per hertz in ASCII: the CSV has no other place for it) and the suffix's axis label. `ride
/// plot` reads the suffixes back.
pub(super) const PSD_UNITS: [(SiUnit, &str, &str); 4] = [
    (SiUnit::MetrePerSecondSquared, "m2s-4_per_hz", "(m/s²)²/Hz"),
    (SiUnit::RadianPerSecondSquared, "rad2s-4_per_hz", "(rad/s²)²/Hz"),
    (SiUnit::Newton, "n2_per_hz", "N²/Hz"),
    (SiUnit::Metre, "m2_per_hz", "m²/Hz"),
];

/// A PSD column's unit suffix ([`PSD_UNITS`]), `m/s²` → `m2s-4_per_hz`; another unit squared
/// the same way.
fn psd_unit(unit: SiUnit) -> String {
    match PSD_UNITS.iter().find(|(u, _, _)| *u == unit) {
        Some((_, suffix, _)) => (*suffix).to_string(),
        None => format!("{}2_per_hz", unit.symbol().replace(['/', '·', '²'], "")),
    }
}

impl Report for RoadReport {
    fn rows(&self) -> Rows {
        Rows::from(&self.table())
    }
    fn figure(&self) -> Option<Figure> {
        Some(Figure {
            id: "random-road".into(),
            title: format!("{}: seat acceleration PSD at {} m/s", self.name, self.speed_mps),
            table: self.table(),
            plot: Plot::lines(
                "freq_hz",
                vec![Series::line(
                    &format!("seat_accel_psd_{}", psd_unit(SiUnit::MetrePerSecondSquared)),
                    "seat vertical acceleration",
                )],
                "Frequency (Hz)",
                "PSD ((m/s²)²/Hz)",
                Scale::Log,
                Scale::Log,
            ),
        })
    }
}

/// Runs `ride random-road`.
pub fn run(a: Args) -> Result<()> {
    let rs = a.road.settings(a.points)?;
    let m = a.model.load()?;
    let stevens = a.stevens.as_deref().map(ride::perception::read_model).transpose()?;
    let report = answer(&m, &rs, &a.road.tracks, stevens.as_ref())?;
    a.out.write(a.format, &report)
}

/// The result on the road `rs` (its tracks named `tracks`) of `m`, with the heave DCI per
/// one-third-octave band where `stevens` is given.
pub(crate) fn answer(
    m: &Model,
    rs: &ride::random_road::RoadSettings,
    tracks: &str,
    stevens: Option<&ride_psycho::stevens::StevensModel>,
) -> Result<RoadReport> {
    // damper curves: the statistical linearisation, unless a secant velocity is asked for
    let (r, linearisation) = if m.doc.linearise_velocity().is_some() {
        (road_response(&m.linear_vehicle()?, rs)?, None)
    } else {
        let v = m.doc.build()?;
        match ride::random_road::linearise::statistical(&v, rs)? {
            Some((r, lin)) => {
                let c: Vec<String> =
                    lin.c_eq.iter().map(|(k, c)| format!("{k} {c:.0} N·s/m")).collect();
                eprintln!(
                    "note: damper curves statistically linearised ({} iterations): {}; stops \
                     and lift-off act in the time domain only (simulate)",
                    lin.iterations,
                    c.join(", ")
                );
                (r, Some(lin))
            }
            None => {
                if let Some(note) = v.linearisation_note() {
                    eprintln!("note: {note}");
                }
                (road_response(&v, rs)?, None)
            }
        }
    };
    let dci = match stevens {
        Some(model) => Some(third_octave_dci(&r, model, Motion::Heave, 1.0, 15.0)?),
        None => None,
    };
    let report = RoadReport {
        model: m.label.clone(),
        road: RoadOut {
            gd_n0_m3: rs.road.gd_n0,
            n0_cycles_per_m: rs.road.n0,
            waviness: rs.road.waviness,
            band_cycles_per_m: [rs.road.n_min, rs.road.n_max],
        },
        speed_mps: rs.speed,
        tracks: tracks.to_string(),
        band_hz: [r.band_hz.0, r.band_hz.1],
        points: r.freq_hz.len(),
        metrics: r.metrics()?,
        // every road metric's own unit (ride::metrics), then what the metrics do not cover
        units: ride::metrics::Quantity::ALL
            .iter()
            .filter(|q| q.is_road())
            .map(|q| (q.name(), q.unit()))
            .chain([
                (
                    "tyre_load_ratio",
                    "1 (dynamic tyre force r.m.s. / static wheel load, g = 9.81 m/s²)",
                ),
                ("linearisation.c_eq", "N·s/m"),
                ("linearisation.c_secant", "N·s/m"),
                ("linearisation.damper_velocity_rms", "m/s"),
            ])
            .collect(),
        dci_third_octave_heave: dci,
        linearisation,
        psd: r,
        name: m.doc.display_name(),
    };
    Ok(report)
}
