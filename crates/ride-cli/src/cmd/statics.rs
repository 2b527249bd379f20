//! `ride static`: the vehicle at rest under gravity, corner by corner (`ride::statics`): wheel
//! load, sag, wheel rate, ride frequency and the clearance to each stop, with a warning on
//! stderr for what no car has.

use crate::args::OutArgs;
use crate::model_args::ModelArgs;
use crate::output::{ALL_FORMATS, Format, formats};
use crate::output::{Cell, Report, Rows};
use anyhow::Result;
use ride::statics::Statics;
use serde::Serialize;

/// The flags of `ride static`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    /// Output format.
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "table")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

/// The result of `ride static`.
#[derive(Debug, Serialize)]
struct StaticReport {
    #[serde(flatten)]
    statics: Statics,
    units: crate::output::Units,
}

impl Report for StaticReport {
    fn rows(&self) -> Rows {
        let mut r = Rows::new(&[
            "corner",
            "wheel_load_n",
            "sprung_mass_kg",
            "sag_m",
            "tyre_deflection_m",
            "wheel_rate_n_per_m",
            "ride_frequency_hz",
            "bump_stop_clearance_m",
            "rebound_stop_clearance_m",
        ]);
        let opt = |v: Option<f64>| v.map_or(Cell::Text(String::new()), Cell::Num);
        for c in &self.statics.corners {
            r.rows.push(vec![
                Cell::Text(c.corner.clone()),
                Cell::Num(c.wheel_load_n),
                Cell::Num(c.sprung_mass_kg),
                Cell::Num(c.sag_m),
                Cell::Num(c.tyre_deflection_m),
                Cell::Num(c.wheel_rate_n_per_m),
                Cell::Num(c.ride_frequency_hz),
                opt(c.bump_stop_clearance_m),
                opt(c.rebound_stop_clearance_m),
            ]);
        }
        r
    }
}

/// Runs `ride static`.
pub fn run(a: Args) -> Result<()> {
    a.out.refuse_plot(
        "`ride static` has nothing to plot: its result is a table of wheel loads and sags",
    )?;
    let v = a.model.doc()?.build()?;
    let statics = ride::statics::statics(&v)?;
    for w in &statics.warnings {
        eprintln!("warning: {w}");
    }
    let units = crate::output::units(&[
        ("wheel_load_n", "N"),
        ("sprung_mass_kg", "kg"),
        ("sag_m", "m"),
        ("tyre_deflection_m", "m"),
        ("wheel_rate_n_per_m", "N/m"),
        ("tyre_rate_n_per_m", "N/m"),
        ("ride_frequency_hz", "Hz"),
        ("bump_stop_clearance_m", "m"),
        ("rebound_stop_clearance_m", "m"),
    ]);
    a.out.write(a.format, &StaticReport { statics, units })
}
