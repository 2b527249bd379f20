//! The command line: the commands, the arguments they share, the output formats each offers,
//! and the usage error (exit code 2) for a flag whose value cannot be used.

use crate::cmd;
use crate::output::{Report, render_into};
use anyhow::{Result, bail};
use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::{Args, Parser, Subcommand};
use ride::grid::{FrequencyGrid, Spacing};
use std::path::PathBuf;

/// Predicts how uncomfortable a car ride is, frequency by frequency.
#[derive(Debug, Parser)]
#[command(name = "ride", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// The commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Frequency response of every DOF and channel (travel, tyre force, points) to an input pattern, per unit road displacement.
    Frf(cmd::frf::Args),
    /// One parameter varied: the peak response of a DOF, or a random-road metric, per value.
    Sweep(cmd::sweep::Args),
    /// Natural frequencies, damping ratios and dominant DOFs (first-order form).
    Modes(cmd::modes::Args),
    /// Find parameter values that meet targets: mode frequencies, damping ratios, axle ride frequencies.
    Calibrate(cmd::calibrate::Args),
    /// Compute every figure of the paper (CSV, SVG), summary.json and report.md.
    Figures(cmd::figures::Args),
    /// Fit Stevens power-law parameters per motion and frequency to a ratings CSV.
    FitStevens(cmd::fit_stevens::Args),
    /// ISO 2631: weightings, evaluation of measured records (a_w, VDV, MTVV, health, SEAT), ISO 2631-5 shocks.
    Iso2631 {
        #[command(subcommand)]
        what: cmd::iso2631::Command,
    },
    /// Write the synthetic Stevens ratings fixture (seeded, labelled synthetic) and its fit.
    MakeFixtures(cmd::make_fixtures::Args),
    /// Decompose four wheel inputs (FL RL RR FR) into heave, pitch, roll and the warp residual.
    Decompose(cmd::decompose::Args),
    /// Comfort, suspension travel and road holding on an ISO 8608 random road: PSDs and r.m.s. of every channel.
    RandomRoad(cmd::random_road::Args),
    /// Seat acceleration and predicted discomfort per frequency for heave, pitch, roll or all inputs.
    Predict(cmd::predict::Args),
    /// Run a study file (named, swept, full-factorial or tolerance variants; road conditions; shards) and compare.
    Study(cmd::study::Args),
    /// Constrained design optimisation on random roads: minimise a metric over free keys, on one or several conditions.
    Optimize(cmd::optimize::Args),
    /// The trade-off front between two metrics over free keys (comfort against road holding).
    Pareto(cmd::pareto::ParetoArgs),
    /// Overlay columns of earlier runs' CSV results in one SVG (runs, speeds, variants).
    Plot(cmd::plot::Args),
    /// Road profiles (CSV distance_m,left_m,right_m): ISO 8608 random roads, bumps, potholes, steps, ramps, sines.
    Profile(cmd::profile::Args),
    /// Drive a vehicle over a road profile in the time domain (nonlinear laws, lift-off), with ISO 2631-1 and -5 evaluation.
    Simulate(cmd::simulate::Args),
    /// The vehicle at rest: wheel load, sag, wheel rate, ride frequency and stop clearances per corner.
    Static(cmd::statics::Args),
    /// A road profile's roughness per track: IRI (ASTM E1926) and ISO 8608 PSD, fit and class.
    Roughness(cmd::roughness::Args),
    /// Serve the interactive explorer on loopback: a page of sliders and live plots, and its JSON API (frf, modes, random-road, predict, simulate).
    Serve(cmd::serve::Args),
}

/// A flag whose value cannot be used: printed like any error, but exit code 2.
#[derive(Debug)]
pub struct Usage(pub String);

impl std::fmt::Display for Usage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Usage {}

/// The usage error of `flag` with the library's reason.
pub fn usage(flag: &str, reason: impl std::fmt::Display) -> anyhow::Error {
    Usage(format!("{flag}: {reason}")).into()
}

/// An output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Comma-separated values with a header.
    Csv,
    /// JSON.
    Json,
    /// Aligned columns for a terminal.
    Table,
}

impl Format {
    fn name(self) -> &'static str {
        match self {
            Format::Csv => "csv",
            Format::Json => "json",
            Format::Table => "table",
        }
    }
}

/// A `--format` parser that offers only `formats`.
pub fn formats(formats: &'static [Format]) -> impl TypedValueParser<Value = Format> {
    PossibleValuesParser::new(formats.iter().map(|f| f.name())).map(|s| {
        [Format::Csv, Format::Json, Format::Table]
            .into_iter()
            .find(|f| f.name() == s)
            .unwrap_or(Format::Csv)
    })
}

/// Every format.
pub const ALL_FORMATS: &[Format] = &[Format::Csv, Format::Json, Format::Table];

pub use crate::model_args::ModelArgs;

/// A frequency grid (its defaults are `ride frf`'s, [`ride::spec::GridSpec::FRF`]).
#[derive(Debug, Args)]
pub struct GridArgs {
    /// Lowest frequency, Hz.
    #[arg(long, default_value_t = ride::spec::GridSpec::FRF.f_min)]
    pub f_min: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = ride::spec::GridSpec::FRF.f_max)]
    pub f_max: f64,
    /// Number of frequencies.
    #[arg(long, default_value_t = ride::spec::GridSpec::FRF.points)]
    pub points: usize,
    /// Grid spacing: linear or log.
    #[arg(long, value_parser = ["linear", "log"], default_value = "linear")]
    pub spacing: String,
    /// Explicit frequencies, Hz, comma separated (instead of --f-min/--f-max/--points).
    #[arg(long, value_delimiter = ',', conflicts_with_all = ["f_min", "f_max", "points", "spacing"])]
    pub freqs: Option<Vec<f64>>,
}

impl GridArgs {
    /// The grid, or a usage error naming the flags.
    pub fn grid(&self) -> Result<FrequencyGrid> {
        grid_of(&self.spec())
    }

    /// The flags as the library's grid spec.
    pub fn spec(&self) -> ride::spec::GridSpec {
        ride::spec::GridSpec {
            f_min: self.f_min,
            f_max: self.f_max,
            points: self.points,
            spacing: spacing(&self.spacing),
            freqs: self.freqs.clone(),
        }
    }
}

/// The spacing named by `--spacing`.
pub fn spacing(s: &str) -> Spacing {
    if s == "log" { Spacing::Log } else { Spacing::Linear }
}

/// The grid of a spec, or a usage error naming the flags.
pub fn grid_of(g: &ride::spec::GridSpec) -> Result<FrequencyGrid> {
    match &g.freqs {
        Some(f) => FrequencyGrid::from_list(f.clone()).map_err(|e| usage("--freqs", e)),
        None => FrequencyGrid::new(g.f_min, g.f_max, g.points, g.spacing)
            .map_err(|e| usage("--f-min, --f-max, --points", e)),
    }
}

/// Where the result goes.
#[derive(Debug, Args)]
pub struct OutArgs {
    /// Write the result to this file instead of stdout (`-`: stdout). Every output of a run is
    /// committed together, or none is.
    #[arg(short = 'o', long = "out", value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Also draw the result as an SVG plot.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    /// A logarithmic x axis on the plot.
    #[arg(long)]
    pub log_x: bool,
    /// A logarithmic y axis on the plot.
    #[arg(long)]
    pub log_y: bool,
}

impl OutArgs {
    /// Renders the report (and its plot, if asked) before writing anything, then commits the
    /// plot and the result together ([`crate::outputs`]).
    pub fn write(&self, format: Format, report: &impl Report) -> Result<()> {
        let mut o = crate::outputs::Outputs::new();
        self.stage(&mut o, format, report)?;
        o.commit()
    }

    /// Renders and stages the plot and the result into `o`, beside a command's other outputs.
    pub fn stage(
        &self,
        o: &mut crate::outputs::Outputs,
        format: Format,
        report: &impl Report,
    ) -> Result<()> {
        self.stage_plot(o, report)?;
        // a file output is written straight into its staged temporary: a large result is never
        // held whole in memory
        let mut w = std::io::BufWriter::new(crate::outputs::StagedWriter::create(
            self.output.as_deref().unwrap_or(std::path::Path::new("-")),
        )?);
        render_into(format, report, &mut w)?;
        o.add_writer(w.into_inner().map_err(|e| e.into_error())?)
    }

    /// Renders and stages only the plot, if `--plot` asks for one.
    pub fn stage_plot(&self, o: &mut crate::outputs::Outputs, report: &impl Report) -> Result<()> {
        let svg = self.plot_svg(report.figure())?;
        if let (Some(p), Some(svg)) = (&self.plot, &svg) {
            o.add(p, svg.as_bytes())?;
        }
        Ok(())
    }

    /// Checks the `--plot` name before any work: plots are SVG.
    ///
    /// # Errors
    /// A usage error for a `--plot` not named `*.svg` (or `-`).
    pub fn check_plot_name(&self) -> Result<()> {
        if let Some(p) = &self.plot {
            let svg_ext = p.extension().is_some_and(|e| e.eq_ignore_ascii_case("svg"));
            if !svg_ext && p.as_os_str() != "-" {
                return Err(usage(
                    &format!("--plot {}", p.display()),
                    "plots are SVG: name the file *.svg (rsvg-convert or resvg turns it into PNG)",
                ));
            }
        }
        Ok(())
    }

    /// Refuses `--plot` before any work, for a command whose result is no figure, saying `why`.
    pub fn refuse_plot(&self, why: &str) -> Result<()> {
        match &self.plot {
            Some(_) => Err(usage("--plot", why)),
            None => Ok(()),
        }
    }

    /// The SVG of `figure` if `--plot` asks for one.
    pub fn plot_svg(&self, figure: Option<ride::table::Figure>) -> Result<Option<String>> {
        self.check_plot_name()?;
        let svg = match (&self.plot, figure) {
            (Some(_), Some(mut f)) => {
                if let ride::table::Plot::Lines { x_scale, y_scale, .. } = &mut f.plot {
                    if self.log_x {
                        *x_scale = ride::table::Scale::Log;
                    }
                    if self.log_y {
                        *y_scale = ride::table::Scale::Log;
                    }
                }
                if let Some((row, col)) = f.table.first_non_finite() {
                    bail!(
                        "the plot has a non-finite value (row {}, column `{col}`): refusing to write it",
                        row + 1
                    );
                }
                Some(crate::plot::render(&f))
            }
            (Some(_), None) => bail!("--plot: this command has nothing to plot"),
            _ => None,
        };
        Ok(svg)
    }
}

/// The work cap ([`ride::grid::MAX_WORK`]), or the environment's `RIDE_MAX_WORK`.
///
/// # Errors
/// `RIDE_MAX_WORK` is set but is not a number > 0.
pub fn max_work() -> Result<f64> {
    match std::env::var("RIDE_MAX_WORK") {
        Err(_) => Ok(ride::grid::MAX_WORK),
        Ok(v) => match v.trim().parse::<f64>() {
            Ok(x) if x > 0.0 && !x.is_nan() => Ok(x),
            _ => bail!("RIDE_MAX_WORK = `{v}`: expected a number of solves > 0"),
        },
    }
}

/// Checks a run's variants × frequencies against [`max_work`].
///
/// # Errors
/// Over the cap (the message says how to raise it), or a bad `RIDE_MAX_WORK`.
pub fn check_work(what: &str, variants: usize, points: usize) -> Result<()> {
    let raise = "set RIDE_MAX_WORK=<solves> to allow more";
    Ok(ride::grid::check_work(what, variants, points, max_work()?, raise)?)
}
