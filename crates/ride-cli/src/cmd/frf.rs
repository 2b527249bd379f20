//! `ride frf`: the response of every DOF to an input pattern, per unit road displacement.

use crate::cli::{ALL_FORMATS, Format, GridArgs, ModelArgs, OutArgs, formats, usage};
use crate::csv_stream::CsvStream;
use crate::output::{Report, Rows};
use anyhow::Result;
use ride::grid::FrequencyGrid;
use ride::response::Frf;
use ride::table::{Figure, Plot, Scale, Series, Table};
use ride::vehicle::{InputPattern, Vehicle};
use serde::Serialize;
use std::path::PathBuf;

/// The flags of `ride frf`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    /// Input pattern: heave (quarter car); heave, pitch, roll or wheel_fl/rl/rr/fr (full vehicle).
    #[arg(long, default_value = "heave")]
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
struct DofResponse {
    name: String,
    /// `m/m` or `rad/m`.
    unit: String,
    magnitude: Vec<f64>,
    phase_deg: Vec<f64>,
}

/// The result of `ride frf`.
#[derive(Debug, Serialize)]
struct FrfReport {
    #[serde(skip)]
    log_x: bool,
    model: PathBuf,
    /// The vehicle's name, for the plot's title.
    #[serde(skip)]
    name: String,
    input: String,
    freq_hz: Vec<f64>,
    dofs: Vec<DofResponse>,
    /// The first response the plot draws: 0, or the first channel when --channels names some.
    #[serde(skip)]
    plot_from: usize,
    units: crate::output::Units,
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

    fn table(&self) -> Table {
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

impl Report for FrfReport {
    fn rows(&self) -> Rows {
        Rows::from(&self.table())
    }
    fn figure(&self) -> Option<Figure> {
        // with --channels only they are drawn; one y axis per unit, the first on the left
        let drawn = &self.dofs[self.plot_from..];
        let units = plot_units(drawn.iter().map(|d| d.unit.as_str()));
        let series = drawn
            .iter()
            .map(|d| Series {
                right_axis: units.get(1) == Some(&d.unit.as_str()),
                ..Series::line(&format!("{}_mag", d.name), &format!("{} ({})", d.name, d.unit))
            })
            .collect();
        let plot = Plot::lines(
            "freq_hz",
            series,
            "Frequency (Hz)",
            axis_label(units.first().copied().unwrap_or("m/m")),
            if self.log_x { Scale::Log } else { Scale::Linear },
            Scale::Log,
        );
        Some(Figure {
            id: "frf".into(),
            title: format!("{}: response to {} input", self.name, self.input),
            table: self.table(),
            plot: match units.get(1) {
                Some(unit) => plot.with_right_axis(axis_label(unit)),
                None => plot,
            },
        })
    }
}

/// The distinct units of the plotted responses, in their order.
fn plot_units<'a>(units: impl Iterator<Item = &'a str>) -> Vec<&'a str> {
    let mut out: Vec<&str> = vec![];
    for u in units {
        if !out.contains(&u) {
            out.push(u);
        }
    }
    out
}

/// The y-axis label of responses in `unit` (per metre of road displacement).
fn axis_label(unit: &str) -> String {
    let what = match unit {
        "m/m" => "Translation",
        "rad/m" => "Rotation",
        "m/s²/m" => "Acceleration",
        "N/m" => "Force",
        _ => "Response",
    };
    format!("{what} per unit road displacement ({unit})")
}

/// Refuses, before any work, a `--plot` of channels in more than two units: the plot has a left
/// and a right y axis, and drawing N/m and m/s² per m against one would mislabel one of them.
fn check_plot_units(v: &Vehicle, channels: &[String]) -> Result<()> {
    let all = v.channels()?;
    let units: Vec<String> = channels
        .iter()
        .filter_map(|n| all.iter().find(|c| &c.name == n).map(|c| format!("{}/m", c.unit)))
        .collect();
    let distinct = plot_units(units.iter().map(String::as_str));
    if distinct.len() > 2 {
        return Err(usage(
            "--plot",
            format!(
                "the channels {} are in {} units ({}): a plot has two y axes, so plot channels \
                 of at most two units at a time (the CSV and JSON hold them all)",
                channels.join(","),
                distinct.len(),
                distinct.join(", ")
            ),
        ));
    }
    Ok(())
}

/// Frequencies per block of a streamed FRF: about 20 MB of rows for the full vehicle.
const BLOCK: usize = 1 << 16;

/// Runs `ride frf`.
pub fn run(a: Args) -> Result<()> {
    let v = a.model.linear_vehicle()?;
    let mut input = v.input(&a.input).map_err(|e| usage("--input", e))?;
    if let Some(speed) = a.speed {
        input = input.at_speed(&v, speed).map_err(|e| usage("--speed", e))?;
    }
    if a.format == Format::Csv && a.out.plot.is_none() {
        return stream(&a, &v, &input);
    }
    if a.out.plot.is_some() {
        check_plot_units(&v, &a.channels)?;
    }
    if a.grid.freqs.is_none() && a.grid.points > ride::grid::MAX_POINTS {
        return Err(usage(
            "--points",
            format!(
                "{} points: JSON, the table view and --plot hold the whole result, at most {}; \
                 CSV without --plot streams up to {}",
                a.grid.points,
                ride::grid::MAX_POINTS,
                ride::grid::MAX_STREAMED_POINTS
            ),
        ));
    }
    let report = report(&a, &v, &input, &a.grid.grid()?)?;
    a.out.write(a.format, &report)
}

/// The FRF of every DOF and of the asked channels over `grid`.
fn report(a: &Args, v: &Vehicle, input: &InputPattern, grid: &FrequencyGrid) -> Result<FrfReport> {
    let r = ride::response::frf(v, input, grid)?;
    let mut report = FrfReport::new(a.model.model.clone(), a.input.clone(), &r);
    report.name = a.model.doc()?.display_name();
    // a log-spaced grid gets a log frequency axis
    report.log_x = a.grid.freqs.is_none() && a.grid.spacing == "log";
    if !a.channels.is_empty() {
        let ch = ride::response::channel_frf(v, input, grid, &a.channels)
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
fn stream(a: &Args, v: &Vehicle, input: &InputPattern) -> Result<()> {
    let g = &a.grid;
    let (points, blocks): (usize, Box<dyn Iterator<Item = FrequencyGrid>>) = match &g.freqs {
        Some(_) => {
            let whole = g.grid()?;
            let parts: Vec<FrequencyGrid> = whole
                .freqs()
                .chunks(BLOCK)
                .map(|c| FrequencyGrid::from_list(c.to_vec()))
                .collect::<Result<_, _>>()?;
            (whole.freqs().len(), Box::new(parts.into_iter()))
        }
        None => {
            let blocks = FrequencyGrid::blocks(
                g.f_min,
                g.f_max,
                g.points,
                crate::cli::spacing(&g.spacing),
                BLOCK,
            )
            .map_err(|e| usage("--f-min, --f-max, --points", e))?;
            (g.points, Box::new(blocks))
        }
    };
    crate::cli::check_work("frf", 1, points)?;
    let path = a.out.output.as_deref().unwrap_or(std::path::Path::new("-"));
    let staged = crate::outputs::StagedWriter::create(path)?;
    let mut csv = CsvStream::new(std::io::BufWriter::new(staged));
    let bar = crate::progress::Progress::new("frf", points, "frequencies");
    for grid in blocks {
        csv.block(&report(a, v, input, &grid)?.rows())?;
        bar.advance(grid.freqs().len());
    }
    bar.finish();
    let staged = csv.finish()?.into_inner().map_err(|e| e.into_error())?;
    let mut o = crate::outputs::Outputs::new();
    o.add_writer(staged)?;
    o.commit()
}
