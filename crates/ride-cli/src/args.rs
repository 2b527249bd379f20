//! The flags several commands share: a frequency grid, where the result goes, and the work cap.

use crate::errors::usage;
use crate::output::{Format, Report, render_into};
use anyhow::{Result, bail};
use clap::Args;
use ride::grid::{FrequencyGrid, Spacing};
use std::path::PathBuf;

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

/// The frequency grid of `ride sweep`, whose defaults are its mode's: `ride frf`'s grid
/// ([`ride::spec::GridSpec::FRF`]) for `--reduce peak`, and the random road's band and count
/// ([`ride::random_road::RoadSpec`]'s, log-spaced) for a road metric, so that a metric swept is
/// the metric `ride random-road` reports.
#[derive(Debug, Args)]
pub struct SweepGridArgs {
    /// Lowest frequency, Hz.
    #[arg(long, help = mode_default("Lowest frequency, Hz", |g| g.f_min))]
    pub f_min: Option<f64>,
    /// Highest frequency, Hz.
    #[arg(long, help = mode_default("Highest frequency, Hz", |g| g.f_max))]
    pub f_max: Option<f64>,
    /// Number of frequencies.
    #[arg(long, help = mode_default("Number of frequencies", |g| g.points as f64))]
    pub points: Option<usize>,
    /// Grid spacing of --reduce peak: linear or log (a road metric's is log).
    #[arg(long, value_parser = ["linear", "log"], default_value = "linear")]
    pub spacing: String,
    /// Explicit frequencies, Hz, comma separated, for --reduce peak (instead of
    /// --f-min/--f-max/--points).
    #[arg(long, value_delimiter = ',', conflicts_with_all = ["f_min", "f_max", "points", "spacing"])]
    pub freqs: Option<Vec<f64>>,
}

/// The grid `ride sweep` integrates a road metric over by default: the random road's.
pub fn road_metric_grid() -> ride::spec::GridSpec {
    use ride::random_road::RoadSpec;
    let (f_min, f_max) = RoadSpec::DEFAULT_BAND_HZ;
    ride::spec::GridSpec {
        spacing: Spacing::Log,
        ..ride::spec::GridSpec::linear(f_min, f_max, RoadSpec::DEFAULT_POINTS)
    }
}

/// A `ride sweep` grid flag's help, with each mode's default read from its owner.
fn mode_default(what: &str, of: fn(&ride::spec::GridSpec) -> f64) -> String {
    let (peak, road) = (of(&ride::spec::GridSpec::FRF), of(&road_metric_grid()));
    format!("{what} [default: {peak} for --reduce peak, {road} for a road metric]")
}

impl SweepGridArgs {
    /// The flags as the library's grid spec, each flag not given taken from `default`.
    pub fn spec(&self, default: &ride::spec::GridSpec) -> ride::spec::GridSpec {
        ride::spec::GridSpec {
            f_min: self.f_min.unwrap_or(default.f_min),
            f_max: self.f_max.unwrap_or(default.f_max),
            points: self.points.unwrap_or(default.points),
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
