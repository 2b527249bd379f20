//! `ride sweep`: one parameter varied, and per value the peak of one DOF's response or a
//! random-road metric.

use crate::args::{OutArgs, SweepGridArgs, grid_of, road_metric_grid};
use crate::errors::usage;
use crate::model_args::ModelArgs;
use crate::output::{ALL_FORMATS, Format, formats};
use crate::output::{Report, Rows};
use anyhow::Result;
use ride::sweep::{ParamRange, SweepPoint, sweep_peak_with_progress};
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
    #[arg(long = "output", value_name = "DOF", required_if_eq("reduce", "peak"))]
    output_dof: Option<String>,
    #[command(flatten)]
    grid: SweepGridArgs,
    /// Reduction: `peak` (the DOF's largest magnitude over the grid and its frequency, refined
    /// beyond the grid), or a random-road metric (seat_accel_rms, suspension_travel_rms,
    /// tyre_load_ratio.max, …) on the road of --class and --speed over the grid's band: exact
    /// on ISO 8608 roads of waviness 2, else integrated on --points log-spaced frequencies.
    #[arg(long, default_value = "peak")]
    reduce: String,
    /// ISO 8608 class of the road, for a road metric.
    #[arg(long, default_value = ride::random_road::RoadSpec::DEFAULT_CLASS)]
    class: String,
    /// Speed, m/s, for a road metric.
    #[arg(long)]
    speed: Option<f64>,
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
    units: crate::output::Units,
    /// The vehicle file's own value of the parameter and its peak, marked on the plot.
    #[serde(skip)]
    file_design: Option<[f64; 2]>,
    /// The unit of `peak_mag`: the output DOF's unit per metre of road displacement.
    #[serde(skip)]
    dof_unit: String,
    /// The vehicle's name, for the plot's title.
    #[serde(skip)]
    name: String,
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
        let unit = &self.dof_unit;
        let fig = Figure {
            id: "sweep".into(),
            title: format!(
                "{}: peak {} response against {}",
                self.name, self.output, self.parameter
            ),
            table: self.table(),
            plot: Plot::lines(
                self.parameter.clone(),
                vec![Series::line("peak_mag", "peak magnitude")],
                key_label(&self.parameter),
                format!("Peak {} magnitude per unit road displacement ({unit})", self.output),
                Scale::Linear,
                Scale::Linear,
            ),
        };
        Some(mark_file_design(fig, &self.parameter, self.file_design))
    }
}

/// The result of `ride sweep --reduce METRIC`.
#[derive(Debug, Serialize)]
struct MetricSweep {
    parameter: String,
    metric: String,
    points: Vec<[f64; 2]>,
    units: crate::output::Units,
    /// The vehicle file's own value of the parameter and its metric, marked on the plot.
    #[serde(skip)]
    file_design: Option<[f64; 2]>,
    /// The metric's unit, for the y axis.
    #[serde(skip)]
    metric_unit: &'static str,
    /// The vehicle's name, for the plot's title.
    #[serde(skip)]
    name: String,
}

impl MetricSweep {
    fn table(&self) -> Table {
        let mut t = Table::new(&[&self.parameter, &self.metric]);
        for p in &self.points {
            t.push(p.to_vec());
        }
        t
    }
}

impl Report for MetricSweep {
    fn rows(&self) -> Rows {
        Rows::from(&self.table())
    }
    fn figure(&self) -> Option<Figure> {
        let fig = Figure {
            id: "sweep".into(),
            title: format!("{}: {} against {}", self.name, self.metric, self.parameter),
            table: self.table(),
            plot: Plot::lines(
                self.parameter.clone(),
                vec![Series::line(&self.metric, &self.metric)],
                key_label(&self.parameter),
                format!("{} ({})", self.metric, self.metric_unit),
                Scale::Linear,
                Scale::Linear,
            ),
        };
        Some(mark_file_design(fig, &self.parameter, self.file_design))
    }
}

/// A key with its unit, for an axis: `front.damping (N·s/m)`.
fn key_label(key: &str) -> String {
    match ride::vehicle::key_unit(key) {
        Some(unit) => format!("{key} ({unit})"),
        None => key.to_string(),
    }
}

/// `fig` with the file's own design marked, labelled with the key's value.
fn mark_file_design(fig: Figure, key: &str, file: Option<[f64; 2]>) -> Figure {
    let Some([x, y]) = file else { return fig };
    let unit = ride::vehicle::key_unit(key).map_or(String::new(), |u| format!(" {u}"));
    let label = format!("this file's design ({key} = {}{unit})", ride::table::format_number(x));
    fig.with_mark(&label, x, y)
}

/// `ride sweep --reduce METRIC`.
fn run_metric(a: &Args, doc: &ride::vehicle::VehicleDoc, range: &ParamRange) -> Result<()> {
    let band = a.grid.spec(&road_metric_grid());
    crate::args::check_work("sweep", range.values.len(), grid_of(&band)?.freqs().len())?;
    let speed = a.speed.ok_or_else(|| usage("--speed", "a road metric needs the speed, m/s"))?;
    let metric: ride::metrics::Metric = a.reduce.parse()?;
    if band.freqs.is_some() {
        return Err(usage(
            "--freqs",
            "a road metric integrates over its band (--f-min, --f-max, --points); a list of \
             frequencies applies to --reduce peak",
        ));
    }
    let road = ride::random_road::RoadSpec {
        f_min: band.f_min,
        f_max: band.f_max,
        points: band.points,
        ..ride::random_road::RoadSpec::new(&a.class, speed)
    }
    .check()?;
    let evaluator = ride::optimize::Evaluator { road, stevens: None };
    let bar = crate::progress::Progress::new("sweep", range.values.len(), "values");
    let points =
        ride::sweep::sweep_metric_with_progress(doc, range, &evaluator, metric, &|| bar.tick())?;
    let file_design = match file_value(a, doc, range) {
        Some(one) => {
            ride::sweep::sweep_metric_with_progress(doc, &one, &evaluator, metric, &|| {})?
                .first()
                .map(|(v, m)| [*v, *m])
        }
        None => None,
    };
    let report = MetricSweep {
        name: doc.display_name(),
        file_design,
        metric_unit: metric.unit(),
        units: crate::output::units(&[
            ("points[0]", crate::output::KEY_UNIT),
            ("points[1]", metric.unit()),
        ]),
        parameter: range.key.clone(),
        metric: a.reduce.clone(),
        points: points.into_iter().map(|(v, m)| [v, m]).collect(),
    };
    a.out.write(a.format, &report)
}

/// The file's own value of the swept key as a one-value range, when `--plot` will mark it.
fn file_value(a: &Args, doc: &ride::vehicle::VehicleDoc, range: &ParamRange) -> Option<ParamRange> {
    a.out.plot.as_ref()?;
    let value = doc.number(&range.key)?;
    Some(ParamRange { key: range.key.clone(), values: vec![value] })
}

/// Runs `ride sweep`.
pub fn run(a: Args) -> Result<()> {
    let doc = a.model.linear_doc()?;
    let range = ParamRange::parse(&a.param).map_err(|e| usage("--param", e))?;
    if a.reduce != "peak" {
        return run_metric(&a, &doc, &range);
    }
    let grid = grid_of(&a.grid.spec(&ride::spec::GridSpec::FRF))?;
    crate::args::check_work("sweep", range.values.len(), grid.freqs().len())?;
    let output_dof = a.output_dof.clone().unwrap_or_default();
    let v = doc.build()?;
    v.input(&a.input).map_err(|e| usage("--input", e))?;
    if !v.dof_names().contains(&output_dof) {
        return Err(usage(
            "--output",
            format!("DOF `{output_dof}`: expected one of {}", v.dof_names().join(", ")),
        ));
    }
    let bar = crate::progress::Progress::new("sweep", range.values.len(), "values");
    let pts: Vec<SweepPoint> =
        sweep_peak_with_progress(&doc, &range, &a.input, &output_dof, &grid, &|| bar.tick())?;
    bar.finish();
    let edge: Vec<f64> = pts.iter().filter(|p| p.peak.at_band_edge).map(|p| p.value).collect();
    if !edge.is_empty() {
        eprintln!(
            "warning: for {} value(s) of {} the maximum lies on the band edge (no interior peak): {edge:?}",
            edge.len(),
            range.key,
        );
    }
    let file_design = match file_value(&a, &doc, &range) {
        Some(one) => sweep_peak_with_progress(&doc, &one, &a.input, &output_dof, &grid, &|| {})?
            .first()
            .map(|p| [p.value, p.peak.magnitude]),
        None => None,
    };
    let dof_unit = v
        .system(ride_model::MaxwellForm::Condensed)?
        .dofs()
        .iter()
        .find(|d| d.name == output_dof)
        .map_or("m", |d| d.unit.symbol());
    let report = SweepReport {
        name: doc.display_name(),
        file_design,
        units: crate::output::units(&[
            ("value", crate::output::KEY_UNIT),
            ("peak_mag", "the output DOF's unit (m or rad) per metre of road displacement"),
            ("peak_freq_hz", "Hz"),
        ]),
        dof_unit: format!("{dof_unit}/m"),
        parameter: range.key.clone(),
        output: output_dof.clone(),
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
