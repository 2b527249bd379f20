//! `ride sweep`: the peak of one DOF's response while one parameter varies.

use crate::cli::{ALL_FORMATS, Format, GridArgs, ModelArgs, OutArgs, formats, usage};
use crate::output::{Report, Rows};
use anyhow::Result;
use ride::sweep::{ParamRange, SweepPoint, sweep_peak};
use ride::table::{Figure, Plot, Scale, Series, Table};
use serde::Serialize;

/// The flags of `ride sweep`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    /// The parameter and its range: KEY=START:STOP:STEP.
    #[arg(long, value_name = "KEY=START:STOP:STEP")]
    param: String,
    /// Input pattern.
    #[arg(long, default_value = "heave")]
    input: String,
    /// The DOF whose response is reduced, for example wheel or seat_bounce.
    #[arg(long = "output", value_name = "DOF")]
    output_dof: String,
    #[command(flatten)]
    grid: GridArgs,
    /// Reduction over the band: peak (largest magnitude and its frequency, refined beyond the
    /// grid).
    #[arg(long, value_parser = ["peak"], default_value = "peak")]
    reduce: String,
    /// Output format.
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "csv")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

/// The result of `ride sweep`.
#[derive(Debug, Serialize)]
struct SweepReport {
    parameter: String,
    output: String,
    input: String,
    points: Vec<PointOut>,
}

#[derive(Debug, Serialize)]
struct PointOut {
    value: f64,
    peak_mag: f64,
    peak_freq_hz: f64,
    at_band_edge: bool,
}

impl SweepReport {
    fn table(&self) -> Table {
        let mut t = Table::new(&[&self.parameter, "peak_mag", "peak_freq_hz"]);
        for p in &self.points {
            t.push(vec![p.value, p.peak_mag, p.peak_freq_hz]);
        }
        t
    }
}

impl Report for SweepReport {
    fn rows(&self) -> Rows {
        Rows::from(&self.table())
    }
    fn figure(&self) -> Option<Figure> {
        Some(Figure {
            id: "sweep".into(),
            title: format!("Peak {} response against {}", self.output, self.parameter),
            table: self.table(),
            plot: Plot::lines(
                self.parameter.clone(),
                vec![Series::line("peak_mag", "peak magnitude")],
                self.parameter.clone(),
                format!("Peak {} magnitude per unit road displacement", self.output),
                Scale::Linear,
                Scale::Linear,
            ),
        })
    }
}

/// Runs `ride sweep`.
pub fn run(a: Args) -> Result<()> {
    let doc = a.model.doc()?;
    let range = ParamRange::parse(&a.param).map_err(|e| usage("--param", e))?;
    let grid = a.grid.grid()?;
    let v = doc.build()?;
    v.input(&a.input).map_err(|e| usage("--input", e))?;
    if !v.dof_names().contains(&a.output_dof) {
        return Err(usage(
            "--output",
            format!("DOF `{}`: expected one of {}", a.output_dof, v.dof_names().join(", ")),
        ));
    }
    let pts: Vec<SweepPoint> =
        sweep_peak(&doc, &range, &a.input, &a.output_dof, &grid).map_err(|e| match e {
            ride::Error::Override { .. } => usage("--param", e),
            other => other.into(),
        })?;
    let edge: Vec<f64> = pts.iter().filter(|p| p.peak.at_band_edge).map(|p| p.value).collect();
    if !edge.is_empty() {
        eprintln!(
            "warning: for {} value(s) of {} the maximum lies on the band edge (no interior peak): {edge:?}",
            edge.len(),
            range.key,
        );
    }
    let report = SweepReport {
        parameter: range.key.clone(),
        output: a.output_dof.clone(),
        input: a.input.clone(),
        points: pts
            .iter()
            .map(|p| PointOut {
                value: p.value,
                peak_mag: p.peak.magnitude,
                peak_freq_hz: p.peak.freq_hz,
                at_band_edge: p.peak.at_band_edge,
            })
            .collect(),
    };
    a.out.write(a.format, &report)
}
