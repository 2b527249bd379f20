//! `ride simulate`: a vehicle driven over a road profile in the time domain (`ride::simulate`),
//! with the ISO 2631-1 evaluation of the seat and body accelerations. The run streams: the CSV
//! is written sample by sample and the summary is accumulated, in constant memory (the Stevens
//! bands of `--stevens` keep the seat acceleration alone, and the plot a decimated copy).

use super::simulate_plot::Decimated;
use crate::args::OutArgs;
use crate::model_args::ModelArgs;
use crate::output::{Format, formats};
use crate::outputs::{Outputs, StagedWriter};
use anyhow::Result;
use ride::simulate::{SimSettings, SimSummary, Summary, prepare, stream};
use ride::table::{Figure, format_number};
use std::path::PathBuf;

/// The flags of `ride simulate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    /// The road: a profile CSV with distance_m and left_m,right_m or elevation_m (m), or an
    /// ASAM OpenCRG file (`.crg`) whose wheel tracks --track-offset and --lateral-offsets place.
    #[arg(long, visible_alias = "road")]
    profile: PathBuf,
    #[command(flatten)]
    crg: super::profile::CrgArgs,
    /// Speed, m/s.
    #[arg(long, allow_negative_numbers = true, required_unless_present = "speed_profile")]
    speed: Option<f64>,
    /// A speed that changes along the road instead of --speed: CSV distance_m,speed_mps (the
    /// front axle's distance on the profile, m; m/s > 0), linear between points and held beyond
    /// them. The step stays fixed; the rear wheels follow by the wheelbase in distance.
    #[arg(long, value_name = "FILE.csv", conflicts_with = "speed")]
    speed_profile: Option<PathBuf>,
    /// Time step, s (at most 0.005: 200 Hz for the ISO 2631-1 weightings).
    #[arg(long, default_value_t = ride::spec::SimSpec::DEFAULT_DT)]
    dt: f64,
    /// Duration, s (default: until the rear axle leaves the profile).
    #[arg(long)]
    duration: Option<f64>,
    /// Fitted Stevens parameters: adds the heave DCI of each one-third-octave band (1–15 Hz) of
    /// the seat acceleration (Welch PSD), with the same stimulus convention as random-road.
    #[arg(long)]
    stevens: Option<PathBuf>,
    /// Keep the linear, bilateral tyre, which pulls on the road when the wheel would lift (the
    /// model before unilateral contact); the default tyre leaves the road.
    #[arg(long)]
    linear_tyre: bool,
    /// Output format: csv (the time histories) or json (the summary).
    #[arg(long, value_parser = formats(&[Format::Csv, Format::Json]), default_value = "json")]
    format: Format,
    /// The plot's time range, T0:T1 in s (the CSV and the summary cover the whole run).
    #[arg(long, value_name = "T0:T1", requires = "plot")]
    window: Option<String>,
    #[command(flatten)]
    out: OutArgs,
}

/// Where the CSV goes: a file put in place at the end, or stdout.
pub(super) enum Sink {
    File(csv::Writer<StagedWriter>),
    Stdout(csv::Writer<std::io::StdoutLock<'static>>),
    None,
}

/// A progress bar on a terminal, shown once the run has taken a second.
fn progress(steps: usize) -> (indicatif::ProgressBar, std::time::Instant, bool) {
    use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
    use std::io::IsTerminal;
    let bar = ProgressBar::with_draw_target(Some(steps as u64), ProgressDrawTarget::hidden());
    if let Ok(style) =
        ProgressStyle::with_template("simulate [{bar:30}] {percent}% ({elapsed}, {eta} left)")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    (bar, std::time::Instant::now(), std::io::stderr().is_terminal())
}

impl Args {
    /// The flags as the library's spec (the road and the speed profile are read apart).
    fn spec(&self) -> ride::spec::SimSpec {
        ride::spec::SimSpec {
            speed: self.speed,
            dt: self.dt,
            duration: self.duration,
            linear_tyre: self.linear_tyre,
        }
    }
}

/// Runs `ride simulate`: prepare the run, stream its samples, summarise, commit the outputs.
pub fn run(a: Args) -> Result<()> {
    a.out.check_plot_name()?;
    let window = a.window.as_deref().map(super::simulate_plot::parse_window).transpose()?;
    let m = a.model.load()?;
    let v = m.doc.build()?;
    let profile = super::profile::read_road(&a.profile, &a.crg, v.track_offsets(), false)?;
    let speed_profile = a
        .speed_profile
        .as_deref()
        .map(ride::simulate::SpeedProfile::read)
        .transpose()?
        .map(std::sync::Arc::new);
    let s = a.spec().settings(speed_profile)?;
    // every input is read before any work: a bad parameters file fails before a row is written
    let stevens = a.stevens.as_deref().map(ride::perception::read_model).transpose()?;
    let (plot, sink, report) =
        simulate(&v, &profile, &s, stevens.as_ref(), window, || open_sink(&a))?;
    commit(&a, plot.figure(&m.doc.display_name()), sink, &report)
}

/// Runs `v` over `profile`: the run's summary, with the plot's decimated copy of `window` and
/// every sample written into the sink `open` gives once the run is checked (no CSV:
/// [`Sink::None`], as `ride serve` asks).
pub(super) fn simulate(
    v: &ride::vehicle::Vehicle,
    profile: &ride::simulate::Profile,
    s: &SimSettings,
    stevens: Option<&ride_psycho::stevens::StevensModel>,
    window: Option<(f64, f64)>,
    open: impl FnOnce() -> Result<Sink>,
) -> Result<(Decimated, Sink, SimSummary)> {
    if let Some(m) = stevens {
        ride::random_road::check_rates_seat(m)?;
    }
    let run = prepare(v, profile, s)?;
    let duration = run.steps() as f64 * run.dt();
    if let Some((t0, _)) = window.filter(|w| w.0 >= duration) {
        return Err(crate::errors::usage(
            "--window",
            format!("starts at {t0} s, after the run's end at {duration} s"),
        ));
    }
    let mut sum = Summary::new(run.channels(), run.dt(), stevens.is_some())?;
    let mut plot = Decimated::new(&run, window);
    let mut sink = open()?;
    let mut header = vec!["time_s".to_string()];
    header.extend(run.dof_names());
    header.extend(run.channels().iter().map(|c| c.name.clone()));
    sink.write(&header)?;
    stream_samples(&run, &mut sum, &mut plot, &mut sink)?;
    let report = sum.finish(stevens)?;
    Ok((plot, sink, report))
}

impl Sink {
    /// Writes one CSV record, if there is a CSV.
    fn write(&mut self, row: &[String]) -> Result<()> {
        let r = match self {
            Sink::File(w) => w.write_record(row),
            Sink::Stdout(w) => w.write_record(row),
            Sink::None => Ok(()),
        };
        r.map_err(|e| anyhow::anyhow!("cannot write the output: {e}"))
    }
}

/// Where the CSV goes: a staged file, stdout (also for `-`), or nowhere (JSON summary).
fn open_sink(a: &Args) -> Result<Sink> {
    Ok(match (a.format, &a.out.output) {
        // `-` streams to stdout too: a long run is not held in memory
        (Format::Csv, Some(p)) if p.as_os_str() != "-" => {
            Sink::File(csv::Writer::from_writer(StagedWriter::create(p)?))
        }
        (Format::Csv, _) => Sink::Stdout(csv::Writer::from_writer(std::io::stdout().lock())),
        _ => Sink::None,
    })
}

/// Runs the simulation, writing each sample's row and feeding the summary, with a progress bar
/// on a terminal.
fn stream_samples(
    run: &ride::simulate::Run<'_>,
    sum: &mut Summary,
    plot: &mut Decimated,
    sink: &mut Sink,
) -> Result<()> {
    let (bar, start, tty) = progress(run.steps());
    let mut shown = false;
    let mut row: Vec<String> = Vec::new();
    // a write error stops the run; it is reported as itself, not as a library error
    let mut failed: Option<anyhow::Error> = None;
    let streamed = stream(run, &mut |t, q, c| {
        plot.push(sum.samples(), t, c);
        sum.push(t, c);
        if !matches!(sink, Sink::None) {
            row.clear();
            row.push(format_number(t));
            row.extend(q.iter().chain(c).map(|v| format_number(*v)));
            if let Err(e) = sink.write(&row) {
                failed = Some(e);
                return Err(ride::TimeError::Interrupted);
            }
        }
        if sum.samples().is_multiple_of(4096) {
            if tty && !shown && start.elapsed().as_secs_f64() > 1.0 {
                bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
                shown = true;
            }
            bar.set_position(sum.samples() as u64);
        }
        Ok(())
    });
    bar.finish_and_clear();
    if let Some(e) = failed {
        return Err(e);
    }
    Ok(streamed?)
}

/// Commits the plot and the CSV (or the JSON summary) together.
fn commit(a: &Args, plot: Figure, sink: Sink, report: &SimSummary) -> Result<()> {
    let mut o = Outputs::new();
    if let Some(p) = &a.out.plot {
        o.add(p, crate::plot::render(&plot).as_bytes())?;
    }
    match sink {
        Sink::File(w) => {
            o.add_writer(
                w.into_inner().map_err(|e| anyhow::anyhow!("cannot write the output: {e}"))?,
            )?;
        }
        Sink::Stdout(mut w) => w.flush()?,
        Sink::None => o.add_text(a.out.output.as_deref(), &crate::output::json_text(report)?)?,
    }
    o.commit()
}
