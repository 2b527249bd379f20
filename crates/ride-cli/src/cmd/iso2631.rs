//! `ride iso2631`: the ISO 2631-1 frequency weightings.

use crate::args::OutArgs;
use crate::errors::usage;
use crate::output::{ALL_FORMATS, Format, formats};
use crate::output::{Report, Rows};
use anyhow::Result;
use ride::table::{Figure, Plot, Scale, Series, Table};
use ride_psycho::iso2631::Weighting;
use serde::Serialize;

/// The `ride iso2631` subcommands.
#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Magnitude and phase of a weighting at given frequencies.
    Weighting(WeightingArgs),
    /// ISO 2631-1 time-domain evaluation of measured accelerations: a_w, MTVV, VDV, crest
    /// factor, MSDV, the 6.3.3 flags, and the vibration total value of x, y, z columns.
    Evaluate(super::iso2631_evaluate::Args),
    /// ISO 2631-5:2018 multiple shocks of a seat's vertical acceleration: the spinal response,
    /// the acceleration and daily doses, the compressive dose, the risk factor R and the
    /// probability of an adverse health effect.
    Shock(super::iso2631_shock::Args),
}

/// The flags of `ride iso2631 weighting`.
#[derive(Debug, clap::Args)]
pub struct WeightingArgs {
    /// Wk, Wd, Wf, Wc, We, Wj or Wb.
    #[arg(long)]
    curve: String,
    /// The frequencies: --freqs F1,F2,… or --f-min, --f-max, --points [--spacing log].
    #[command(flatten)]
    grid: crate::args::GridArgs,
    /// Output format.
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "csv")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

/// The result of `ride iso2631 weighting`.
#[derive(Debug, Serialize)]
struct WeightingReport {
    curve: &'static str,
    freq_hz: Vec<f64>,
    magnitude: Vec<f64>,
    phase_deg: Vec<f64>,
}

impl WeightingReport {
    fn table(&self) -> Table {
        let mut t = Table::new(&["freq_hz", "magnitude", "phase_deg"]);
        for k in 0..self.freq_hz.len() {
            t.push(vec![self.freq_hz[k], self.magnitude[k], self.phase_deg[k]]);
        }
        t
    }
}

impl Report for WeightingReport {
    fn rows(&self) -> Rows {
        Rows::from(&self.table())
    }
    fn figure(&self) -> Option<Figure> {
        Some(Figure {
            id: "weighting".into(),
            title: format!("ISO 2631-1 weighting {}", self.curve),
            table: self.table(),
            plot: Plot::lines(
                "freq_hz",
                vec![Series::line("magnitude", self.curve)],
                "Frequency (Hz)",
                "|W(f)|",
                Scale::Log,
                Scale::Log,
            ),
        })
    }
}

/// Runs `ride iso2631`.
pub fn run(c: Command) -> Result<()> {
    let a = match c {
        Command::Weighting(a) => a,
        Command::Evaluate(a) => return super::iso2631_evaluate::run(a),
        Command::Shock(a) => return super::iso2631_shock::run(a),
    };
    let w: Weighting = a.curve.parse().map_err(|e| usage("--curve", e))?;
    let freqs = a.grid.grid()?.freqs().to_vec();
    let report = WeightingReport {
        curve: w.name(),
        magnitude: freqs.iter().map(|f| w.magnitude(*f)).collect(),
        phase_deg: freqs.iter().map(|f| w.phase_deg(*f)).collect(),
        freq_hz: freqs,
    };
    a.out.write(a.format, &report)
}
