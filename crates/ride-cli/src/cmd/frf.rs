//! `ride frf`: the response of every DOF to an input pattern, per unit road displacement.

use crate::args::{GridArgs, OutArgs};
use crate::errors::usage;
use crate::model_args::Model;
use crate::model_args::ModelArgs;
use crate::output::Report;
use crate::output::csv_stream::CsvStream;
use crate::output::{ALL_FORMATS, Format, formats};
use anyhow::Result;
use ride::grid::FrequencyGrid;
use ride::response::Frf;
use ride::spec::FrfSpec;
use ride::table::Table;
use ride::vehicle::{InputPattern, Vehicle};
use serde::Serialize;
use std::path::PathBuf;

/// The flags of `ride frf`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    /// Input pattern: heave (quarter car); heave, pitch, roll or wheel_fl/rl/rr/fr (full vehicle).
    #[arg(long, default_value = FrfSpec::DEFAULT_INPUT)]
    input: String,
    #[command(flatten)]
    grid: GridArgs,
    /// Speed, m/s: the rear wheels lag the front ones by wheelbase/V, as on a road (default: all
    /// wheels in phase, as in the paper).
    #[arg(long, allow_negative_numbers = true)]
    speed: Option<f64>,
    /// Output channels to add, comma separated: seat_accel, body_accel, suspension_travel and
    /// tyre_force (quarter car); seat_accel, body_accel, suspension_travel_fl/rl/rr/fr and
    /// tyre_force_fl/rl/rr/fr (full vehicle). Units and signs are in docs/model.md. With --plot
    /// only these are drawn, one y axis per unit (at most two units).
    #[arg(long, value_delimiter = ',')]
    channels: Vec<String>,
    /// Output format.
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "csv")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

/// One DOF's response.
#[derive(Debug, Serialize)]
pub(super) struct DofResponse {
    pub(super) name: String,
    /// `m/m` or `rad/m`.
    pub(super) unit: String,
    pub(super) magnitude: Vec<f64>,
    pub(super) phase_deg: Vec<f64>,
}

/// The result of `ride frf`.
#[derive(Debug, Serialize)]
pub(crate) struct FrfReport {
    #[serde(skip)]
    pub(super) log_x: bool,
    pub(super) model: PathBuf,
    /// The vehicle's name, for the plot's title.
    #[serde(skip)]
    pub(super) name: String,
    pub(super) input: String,
    pub(super) freq_hz: Vec<f64>,
    pub(super) dofs: Vec<DofResponse>,
    /// The first response the plot draws: 0, or the first channel when --channels names some.
    #[serde(skip)]
    pub(super) plot_from: usize,
    pub(super) units: crate::output::Units,
}

impl FrfReport {
    fn new(model: PathBuf, input: String, r: &Frf) -> Self {
        let dofs = r
            .dofs
            .iter()
            .enumerate()
            .map(|(i, d)| DofResponse {
                name: d.clone(),
                unit: format!("{}/m", r.units[i]),
                magnitude: r.values.iter().map(|row| row[i].norm()).collect(),
                phase_deg: r.values.iter().map(|row| row[i].arg().to_degrees()).collect(),
            })
            .collect();
        let units = crate::output::units(&[
            ("freq_hz", "Hz"),
            ("magnitude", "each DOF's `unit` per metre of road displacement"),
            ("phase_deg", "deg, relative to the road displacement"),
        ]);
        let name = model.file_stem().map_or_else(String::new, |s| s.to_string_lossy().into());
        Self {
            log_x: false,
            model,
            name,
            input,
            freq_hz: r.freqs.clone(),
            dofs,
            plot_from: 0,
            units,
        }
    }

    pub(super) fn table(&self) -> Table {
        let mut cols = vec!["freq_hz".to_string()];
        for d in &self.dofs {
            cols.push(format!("{}_mag", d.name));
            cols.push(format!("{}_phase_deg", d.name));
        }
        let mut t = Table::new(&cols.iter().map(String::as_str).collect::<Vec<_>>());
        for (k, f) in self.freq_hz.iter().enumerate() {
            let mut line = vec![*f];
            for d in &self.dofs {
                line.extend([d.magnitude[k], d.phase_deg[k]]);
            }
            t.push(line);
        }
        t
    }
}

/// Frequencies per block of a streamed FRF: about 20 MB of rows for the full vehicle.
const BLOCK: usize = 1 << 16;

impl Args {
    /// The flags as the library's spec.
    fn spec(&self) -> FrfSpec {
        FrfSpec {
            input: self.input.clone(),
            grid: self.grid.spec(),
            speed: self.speed,
            channels: self.channels.clone(),
        }
    }
}

/// The vehicle and its input pattern at the spec's speed.
fn vehicle_input(m: &Model, spec: &FrfSpec) -> Result<(Vehicle, InputPattern)> {
    let v = m.linear_vehicle()?;
    // an unknown input or a bad speed is a usage error of --input or --speed by its key
    let input = spec.pattern(&v)?;
    Ok((v, input))
}

/// Runs `ride frf`.
pub fn run(a: Args) -> Result<()> {
    let (m, spec) = (a.model.load()?, a.spec());
    if a.format == Format::Csv && a.out.plot.is_none() {
        let (v, input) = vehicle_input(&m, &spec)?;
        return stream(&a, &m, &spec, &v, &input);
    }
    if a.out.plot.is_some() {
        super::frf_plot::check_plot_units(&m.doc.build()?, &spec.channels)?;
    }
    a.out.write(a.format, &answer(&m, &spec)?)
}

/// The whole result of `spec` on `m`, as `ride frf --format json` and `ride serve` give it.
pub(crate) fn answer(m: &Model, spec: &FrfSpec) -> Result<FrfReport> {
    let (v, input) = vehicle_input(m, spec)?;
    if spec.grid.freqs.is_none() && spec.grid.points > ride::grid::MAX_POINTS {
        return Err(usage(
            "--points",
            format!(
                "{} points: JSON, the table view and --plot hold the whole result, at most {}; \
                 CSV without --plot streams up to {}",
                spec.grid.points,
                ride::grid::MAX_POINTS,
                ride::grid::MAX_STREAMED_POINTS
            ),
        ));
    }
    report(m, spec, &v, &input, &crate::args::grid_of(&spec.grid)?)
}

/// The FRF of every DOF and of the asked channels over `grid`.
fn report(
    m: &Model,
    spec: &FrfSpec,
    v: &Vehicle,
    input: &InputPattern,
    grid: &FrequencyGrid,
) -> Result<FrfReport> {
    let r = ride::response::frf(v, input, grid)?;
    let mut report = FrfReport::new(m.label.clone(), spec.input.clone(), &r);
    report.name = m.doc.display_name();
    // a log-spaced grid gets a log frequency axis
    report.log_x = spec.grid.freqs.is_none() && spec.grid.spacing == ride::grid::Spacing::Log;
    if !spec.channels.is_empty() {
        let ch = ride::response::channel_frf(v, input, grid, &spec.channels)
            .map_err(|e| usage("--channels", e))?;
        report.plot_from = report.dofs.len();
        report.dofs.extend(ch.iter().map(|c| DofResponse {
            name: c.name.clone(),
            unit: format!("{}/m", c.unit),
            magnitude: c.values.iter().map(|z| z.norm()).collect(),
            phase_deg: c.values.iter().map(|z| z.arg().to_degrees()).collect(),
        }));
    }
    Ok(report)
}

/// CSV without a plot: computed and written [`BLOCK`] frequencies at a time, so that memory stays
/// flat however many frequencies are asked for (up to `ride::grid::MAX_STREAMED_POINTS`, within
/// the work cap). The text is byte for byte that of the whole result.
fn stream(a: &Args, m: &Model, spec: &FrfSpec, v: &Vehicle, input: &InputPattern) -> Result<()> {
    let g = &spec.grid;
    let (points, blocks): (usize, Box<dyn Iterator<Item = FrequencyGrid>>) = match &g.freqs {
        Some(_) => {
            let whole = crate::args::grid_of(g)?;
            let parts: Vec<FrequencyGrid> = whole
                .freqs()
                .chunks(BLOCK)
                .map(|c| FrequencyGrid::from_list(c.to_vec()))
                .collect::<Result<_, _>>()?;
            (whole.freqs().len(), Box::new(parts.into_iter()))
        }
        None => {
            let blocks = FrequencyGrid::blocks(g.f_min, g.f_max, g.points, g.spacing, BLOCK)
                .map_err(|e| usage("--f-min, --f-max, --points", e))?;
            (g.points, Box::new(blocks))
        }
    };
    crate::args::check_work("frf", 1, points)?;
    let path = a.out.output.as_deref().unwrap_or(std::path::Path::new("-"));
    let staged = crate::outputs::StagedWriter::create(path)?;
    let mut csv = CsvStream::new(std::io::BufWriter::new(staged));
    let bar = crate::progress::Progress::new("frf", points, "frequencies");
    for grid in blocks {
        csv.block(&report(m, spec, v, input, &grid)?.rows())?;
        bar.advance(grid.freqs().len());
    }
    bar.finish();
    let staged = csv.finish()?.into_inner().map_err(|e| e.into_error())?;
    let mut o = crate::outputs::Outputs::new();
    o.add_writer(staged)?;
    o.commit()
}
