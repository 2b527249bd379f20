//! The subcommands of `ride`.

use crate::output::{emit, write_atomic};
use crate::plot;
use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand, ValueEnum};
use ride::figures::{Fixtures, figures};
use ride::grid::{FrequencyGrid, Spacing};
use ride::table::{Figure, Plot, Scale, Series, Table};
use ride::vehicle::{Override, VehicleDoc};
use serde_json::json;
use std::path::{Path, PathBuf};

/// Predicts how uncomfortable a car ride is, frequency by frequency.
#[derive(Debug, Parser)]
#[command(name = "ride", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Frequency response of every DOF to an input pattern (per unit road displacement).
    Frf(FrfArgs),
    /// Peak response of one DOF while one parameter varies.
    Sweep(SweepArgs),
    /// Natural frequencies, damping ratios and dominant DOFs (first-order form).
    Modes(ModesArgs),
    /// Find parameter values that put named modes at target frequencies.
    Calibrate(CalibrateArgs),
    /// Compute every figure of the paper (CSV, SVG) and summary.json.
    Figures(FiguresArgs),
    /// Fit Stevens power-law parameters per motion and frequency to a ratings CSV.
    FitStevens(FitStevensArgs),
    /// ISO 2631-1 frequency weightings.
    Iso2631 {
        #[command(subcommand)]
        what: Iso2631Command,
    },
    /// Write the synthetic Stevens ratings fixture (seeded, labelled synthetic) and its fit.
    MakeFixtures(MakeFixturesArgs),
    /// Decompose four wheel inputs (FL RL RR FR) into heave, pitch, roll and the warp residual.
    Decompose(DecomposeArgs),
    /// Seat acceleration PSD and r.m.s. on an ISO 8608 random road.
    RandomRoad(RandomRoadArgs),
    /// Seat acceleration and predicted discomfort per frequency for heave, pitch or roll input.
    Predict(PredictArgs),
    /// Run a study file of variants (named, swept or full-factorial) and compare them.
    Study(StudyArgs),
}

#[derive(Debug, Args)]
struct PredictArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Fitted Stevens parameters (columns motion,freq_hz,p,chi,...), e.g. from `ride fit-stevens`.
    #[arg(long)]
    stevens: PathBuf,
    /// heave, pitch, roll or all.
    #[arg(long, default_value = "all")]
    input: String,
    /// Velocity amplitude at each wheel, m/s.
    #[arg(long, default_value_t = ride::pipeline::DEFAULT_VELOCITY)]
    velocity: f64,
    /// The stimulus DOF whose acceleration is rated (default: seat_bounce, the occupant's vertical acceleration).
    #[arg(long, default_value = "seat_bounce")]
    stimulus: String,
    /// Predict at frequencies outside the fitted range (flagged) instead of failing.
    #[arg(long)]
    extrapolate: bool,
    /// Lowest frequency, Hz.
    #[arg(long, default_value_t = 1.0)]
    f_min: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = 15.0)]
    f_max: f64,
    /// Number of frequencies.
    #[arg(long, default_value_t = 281)]
    points: usize,
    /// Explicit frequencies, Hz, comma separated.
    #[arg(long, value_delimiter = ',', conflicts_with_all = ["f_min", "f_max", "points"])]
    freqs: Option<Vec<f64>>,
    /// Output format.
    #[arg(long, value_enum, default_value = "csv")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Debug, Args)]
struct StudyArgs {
    /// The study file (TOML); see `ride_study` docs or fixtures/studies/.
    study: PathBuf,
    /// Write the per-variant summary (JSON) here.
    #[arg(long, value_name = "FILE.json")]
    summary: Option<PathBuf>,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Debug, Args)]
struct DecomposeArgs {
    /// Track a, m.
    #[arg(long)]
    track: f64,
    /// Wheelbase b, m.
    #[arg(long)]
    wheelbase: f64,
    /// Wheel displacements x1 x2 x3 x4 (front-left, rear-left, rear-right, front-right), m.
    #[arg(num_args = 4, required = true, allow_negative_numbers = true)]
    wheels: Vec<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value = "json")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Debug, Args)]
struct RandomRoadArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// ISO 8608 class A–H (geometric mean of the class).
    #[arg(long, default_value = "C")]
    class: String,
    /// G_d(n0) in m³ instead of a class (n0 = 0.1 cycles/m).
    #[arg(long)]
    gd_n0: Option<f64>,
    /// Waviness w.
    #[arg(long, default_value_t = 2.0)]
    waviness: f64,
    /// Spatial band, cycles/m: lower end.
    #[arg(long, default_value_t = 0.011)]
    n_min: f64,
    /// Spatial band, cycles/m: upper end.
    #[arg(long, default_value_t = 2.83)]
    n_max: f64,
    /// Speed, m/s.
    #[arg(long)]
    speed: f64,
    /// Left and right tracks: independent (same PSD, uncorrelated), identical, or correlated=RHO
    /// (cross-spectrum RHO·G, 0 ≤ RHO ≤ 1).
    #[arg(long, default_value = "independent")]
    tracks: String,
    /// Lowest frequency, Hz (the band is also limited to the road's band at this speed).
    #[arg(long, default_value_t = 0.5)]
    f_min: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = 80.0)]
    f_max: f64,
    /// Number of log-spaced frequencies.
    #[arg(long, default_value_t = ride::random_road::DEFAULT_POINTS)]
    points: usize,
    /// Fitted Stevens parameters: adds the heave DCI of each one-third-octave band (JSON).
    #[arg(long)]
    stevens: Option<PathBuf>,
    /// Output format: json (r.m.s. values) or csv (the PSD table).
    #[arg(long, value_enum, default_value = "json")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Debug, Args)]
struct FitStevensArgs {
    /// Ratings CSV with columns motion,freq_hz,accel,dci (any order, extra columns allowed).
    ratings: PathBuf,
    /// Output format: csv (the fitted-parameter file) or json (with the χ statistics).
    #[arg(long, value_enum, default_value = "csv")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Debug, Subcommand)]
enum Iso2631Command {
    /// Magnitude and phase of a weighting at given frequencies.
    Weighting(WeightingArgs),
}

#[derive(Debug, Args)]
struct WeightingArgs {
    /// Wk, Wd, Wf, Wc, We, Wj or Wb.
    #[arg(long)]
    curve: String,
    /// Frequencies, Hz, comma separated.
    #[arg(long, value_delimiter = ',', required = true)]
    freqs: Vec<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value = "csv")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Debug, Args)]
struct MakeFixturesArgs {
    /// Folder to write synthetic-ratings.csv and synthetic-params.csv into.
    #[arg(long, default_value = "fixtures/stevens")]
    out: PathBuf,
    /// Seed of the generator (the committed fixture uses the default).
    #[arg(long, default_value_t = ride_psycho::synthetic::SEED)]
    seed: u64,
}

#[derive(Debug, Clone, Copy, ValueEnum, PartialEq, Eq)]
enum Format {
    Csv,
    Json,
    Table,
}

#[derive(Debug, Args)]
struct ModelArgs {
    /// Vehicle file (TOML).
    model: PathBuf,
    /// Override a parameter: KEY=VALUE on a dotted path, e.g. suspension.damping=1000. Repeatable.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    set: Vec<String>,
}

impl ModelArgs {
    fn doc(&self) -> Result<VehicleDoc> {
        let mut doc = VehicleDoc::read(&self.model)?;
        for s in &self.set {
            doc.set(&Override::parse(s)?)?;
        }
        Ok(doc)
    }
}

#[derive(Debug, Args)]
struct GridArgs {
    /// Lowest frequency, Hz.
    #[arg(long, default_value_t = 0.1)]
    f_min: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = 30.0)]
    f_max: f64,
    /// Number of frequencies.
    #[arg(long, default_value_t = 300)]
    points: usize,
    /// Grid spacing.
    #[arg(long, value_enum, default_value = "linear")]
    spacing: SpacingArg,
    /// Explicit frequencies, Hz, comma separated (instead of --f-min/--f-max/--points).
    #[arg(long, value_delimiter = ',', conflicts_with_all = ["f_min", "f_max", "points", "spacing"])]
    freqs: Option<Vec<f64>>,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum SpacingArg {
    Linear,
    Log,
}

impl GridArgs {
    fn grid(&self) -> Result<FrequencyGrid> {
        Ok(match &self.freqs {
            Some(f) => FrequencyGrid::from_list(f.clone())?,
            None => FrequencyGrid::new(
                self.f_min,
                self.f_max,
                self.points,
                match self.spacing {
                    SpacingArg::Linear => Spacing::Linear,
                    SpacingArg::Log => Spacing::Log,
                },
            )?,
        })
    }
}

#[derive(Debug, Args)]
struct OutArgs {
    /// Write the result to this file (atomically) instead of stdout.
    #[arg(short = 'o', long = "out", value_name = "FILE")]
    output: Option<PathBuf>,
    /// Also draw the result as an SVG plot.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
}

impl OutArgs {
    /// Writes the text and, if asked, the plot; the plot is rendered before anything is written.
    fn write(&self, text: &str, fig: Option<Figure>) -> Result<()> {
        // a result is never printed as NaN or infinity: the figure's table holds the numbers
        if let Some((row, col)) = fig.as_ref().and_then(|f| f.table.first_non_finite()) {
            bail!(
                "the result has a non-finite value (row {}, column `{col}`): refusing to write it",
                row + 1
            );
        }
        let svg = match (&self.plot, fig) {
            (Some(_), Some(f)) => Some(plot::render(&f)),
            (Some(_), None) => bail!("--plot: this command has nothing to plot"),
            _ => None,
        };
        if let (Some(p), Some(svg)) = (&self.plot, &svg) {
            write_atomic(p, svg)?;
        }
        emit(self.output.as_deref(), text)
    }
}

#[derive(Debug, Args)]
struct FrfArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Input pattern: heave (quarter car); heave, pitch, roll or wheel_fl/rl/rr/fr (full vehicle).
    #[arg(long, default_value = "heave")]
    input: String,
    #[command(flatten)]
    grid: GridArgs,
    /// Output format.
    #[arg(long, value_enum, default_value = "csv")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Debug, Args)]
struct SweepArgs {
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
    /// Reduction over the band.
    #[arg(long, value_enum, default_value = "peak")]
    reduce: Reduce,
    /// Output format.
    #[arg(long, value_enum, default_value = "csv")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum Reduce {
    /// Largest magnitude and its frequency, refined beyond the grid.
    Peak,
}

#[derive(Debug, Args)]
struct ModesArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Debug, Args)]
struct CalibrateArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// A parameter free to move (dotted path). Repeatable.
    #[arg(long, required = true)]
    free: Vec<String>,
    /// A target: DOF=HZ, the natural frequency of the mode that DOF dominates. Repeatable.
    #[arg(long, required = true)]
    target: Vec<String>,
    /// Tolerance on each target, Hz.
    #[arg(long, default_value_t = 1e-4)]
    tolerance: f64,
    /// Write a copy of the vehicle file with the identified values (and any --set overrides),
    /// comments kept, and a `meta.calibration` note saying how they were obtained.
    #[arg(long, value_name = "FILE.toml")]
    write: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Debug, Args)]
struct FiguresArgs {
    /// The fixtures folder (vehicle files and Stevens ratings).
    #[arg(long, default_value = "fixtures")]
    fixtures: PathBuf,
    /// Output folder.
    #[arg(long, default_value = "target/figures")]
    out: PathBuf,
    /// Only the figures whose id starts with this (fig06, fig07, …, table3).
    #[arg(long)]
    only: Option<String>,
    /// Compare the recomputed data with the CSVs in this folder instead of writing; fail on drift.
    #[arg(long, value_name = "DIR")]
    check: Option<PathBuf>,
    /// Relative tolerance of --check, against the largest magnitude of each column.
    #[arg(long, default_value_t = 1e-6)]
    tolerance: f64,
}

/// Runs one command.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Frf(a) => frf(a),
        Command::Sweep(a) => sweep(a),
        Command::Modes(a) => modes(a),
        Command::Calibrate(a) => calibrate(a),
        Command::Figures(a) => run_figures(a),
        Command::FitStevens(a) => fit_stevens(a),
        Command::Iso2631 { what: Iso2631Command::Weighting(a) } => weighting(a),
        Command::MakeFixtures(a) => make_fixtures(a),
        Command::Decompose(a) => decompose(a),
        Command::RandomRoad(a) => random_road(a),
        Command::Predict(a) => predict(a),
        Command::Study(a) => study(a),
    }
}

fn predict(a: PredictArgs) -> Result<()> {
    use ride::pipeline::{Settings, Stimulus, predict_patterns};
    use ride_psycho::stevens::Motion;
    let v = a.model.doc()?.build()?;
    let model = load_stevens(&a.stevens)?;
    let inputs: Vec<Motion> = match a.input.as_str() {
        "all" => Motion::ALL.to_vec(),
        s => vec![
            Motion::parse(s)
                .with_context(|| format!("--input {s}: expected heave, pitch, roll or all"))?,
        ],
    };
    let grid = match &a.freqs {
        Some(f) => FrequencyGrid::from_list(f.clone())?,
        None => FrequencyGrid::new(a.f_min, a.f_max, a.points, Spacing::Linear)?,
    };
    let stimulus = if a.stimulus == "seat_bounce" {
        Stimulus::SeatVertical
    } else {
        Stimulus::Dof(a.stimulus.clone())
    };
    let s = Settings { velocity: a.velocity, grid, stimulus, extrapolate: a.extrapolate };
    let curves = predict_patterns(&v, &inputs, &model, &s)?;
    let text = match a.format {
        Format::Json => json_text(&json!({
            "model": a.model.model,
            "stevens": a.stevens,
            "velocity_mps": a.velocity,
            "stimulus": a.stimulus,
            "curves": curves.iter().map(|c| json!({
                "input": c.input.to_string(),
                "peak_dci": c.peak_dci(),
                "mean_dci": c.mean_dci(),
                "points": c.points.iter().map(|p| json!({
                    "freq_hz": p.freq_hz, "accel": p.accel, "accel_wk": p.accel_wk,
                    "dci": p.dci.raw, "dci_rounded": p.dci.rounded, "flags": p.dci.flags.to_text(),
                    "p": p.dci.p, "chi": p.dci.chi,
                })).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
        })),
        _ => {
            let mut s = String::from("input,freq_hz,accel,dci,dci_rounded,flags,accel_wk\n");
            for c in &curves {
                for p in &c.points {
                    let n = ride::table::format_number;
                    s.push_str(&format!(
                        "{},{},{},{},{},{},{}\n",
                        c.input,
                        n(p.freq_hz),
                        n(p.accel),
                        n(p.dci.raw),
                        n(p.dci.rounded),
                        p.dci.flags.to_text(),
                        n(p.accel_wk)
                    ));
                }
            }
            s
        }
    };
    // one column per requested input (curves come in the order of `inputs`)
    let cols: Vec<&str> =
        std::iter::once("freq_hz").chain(curves.iter().map(|c| c.input.name())).collect();
    let mut t = Table::new(&cols);
    for (k, f) in s.grid.freqs().iter().enumerate() {
        t.push(std::iter::once(*f).chain(curves.iter().map(|c| c.points[k].dci.raw)).collect());
    }
    let series = inputs.iter().map(|m| Series::line(m.name(), &format!("{m} input"))).collect();
    let fig = Figure {
        id: "predict".into(),
        title: format!("Predicted DCI, {} m/s at every wheel", a.velocity),
        table: t,
        plot: Plot::lines(
            "freq_hz",
            series,
            "Frequency (Hz)",
            "DCI (raw)",
            Scale::Linear,
            Scale::Linear,
        ),
    };
    a.out.write(&text, Some(fig))
}

fn study(a: StudyArgs) -> Result<()> {
    use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
    use std::io::IsTerminal;
    let st = ride::study::Study::read(&a.study)?;
    // a progress bar on a terminal, shown once the run has taken a second
    let bar =
        ProgressBar::with_draw_target(Some(st.variants.len() as u64), ProgressDrawTarget::hidden());
    if let Ok(style) =
        ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} variants ({elapsed})")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message("study");
    let start = std::time::Instant::now();
    let tty = std::io::stderr().is_terminal();
    let shown = std::sync::atomic::AtomicBool::new(false);
    let tick = || {
        if tty
            && start.elapsed().as_secs_f64() > 1.0
            && !shown.swap(true, std::sync::atomic::Ordering::Relaxed)
        {
            bar.set_draw_target(ProgressDrawTarget::stderr());
        }
        bar.inc(1);
    };
    let results = st.run(&tick)?;
    bar.finish_and_clear();
    let mut csv = String::from("variant,freq_hz,accel,accel_wk,dci,dci_rounded,flags\n");
    let n = ride::table::format_number;
    for r in &results {
        for p in &r.curve.points {
            csv.push_str(&format!(
                "{},{},{},{},{},{},{}\n",
                r.name,
                n(p.freq_hz),
                n(p.accel),
                n(p.accel_wk),
                n(p.dci.raw),
                n(p.dci.rounded),
                p.dci.flags.to_text()
            ));
        }
    }
    let summary = json_text(&json!({
        "study": a.study,
        "input": st.input.to_string(),
        "stevens": st.stevens_path,
        "variants": results.iter().map(|r| json!({
            "name": r.name, "overrides": r.overrides, "peak_dci": r.peak_dci, "mean_dci": r.mean_dci,
            "better_than_baseline_hz": r.better_than_baseline_hz,
        })).collect::<Vec<_>>(),
    }));
    let cols: Vec<String> = std::iter::once("freq_hz".to_string())
        .chain(results.iter().map(|r| r.name.clone()))
        .collect();
    let mut t = Table::new(&cols.iter().map(String::as_str).collect::<Vec<_>>());
    for (k, f) in st.settings.grid.freqs().iter().enumerate() {
        let mut row = vec![*f];
        row.extend(results.iter().map(|r| r.curve.points[k].dci.raw));
        t.push(row);
    }
    let fig = Figure {
        id: "study".into(),
        title: format!("{}: predicted DCI per variant ({} input)", a.study.display(), st.input),
        table: t,
        plot: Plot::lines(
            "freq_hz",
            results.iter().map(|r| Series::line(&r.name, &r.name)).collect(),
            "Frequency (Hz)",
            "DCI (raw)",
            Scale::Linear,
            Scale::Linear,
        ),
    };
    // everything is computed: write the summary, then the table and the plot
    if let Some(p) = &a.summary {
        write_atomic(p, &summary)?;
    } else {
        eprint!("{summary}");
    }
    a.out.write(&csv, Some(fig))
}

fn decompose(a: DecomposeArgs) -> Result<()> {
    let map = ride_road::wheel_map::WheelMap::new(a.track, a.wheelbase)
        .map_err(|e| anyhow::anyhow!("--{e}"))?;
    if let Some(x) = a.wheels.iter().find(|x| !x.is_finite()) {
        bail!("wheel input {x}: expected finite displacements in m");
    }
    let d = map.decompose([a.wheels[0], a.wheels[1], a.wheels[2], a.wheels[3]]);
    let text = match a.format {
        Format::Csv => format!(
            "heave,pitch,roll,residual_fl,residual_rl,residual_rr,residual_fr,residual_norm\n{}\n",
            [
                d.heave,
                d.pitch,
                d.roll,
                d.residual[0],
                d.residual[1],
                d.residual[2],
                d.residual[3],
                d.residual_norm
            ]
            .map(ride::table::format_number)
            .join(",")
        ),
        _ => json_text(&json!({
            "heave": d.heave, "pitch": d.pitch, "roll": d.roll,
            "residual": d.residual, "residual_norm": d.residual_norm,
            "units": {"heave": "m", "pitch": "rad", "roll": "rad", "residual": "m"},
        })),
    };
    let back = map.compose(d.heave, d.pitch, d.roll);
    let mut pt = Table::new(&["wheel", "input", "heave_pitch_roll", "residual"]);
    for (w, (x, b)) in a.wheels.iter().zip(back).enumerate() {
        pt.push(vec![(w + 1) as f64, *x, b, d.residual[w]]);
    }
    let fig = Figure {
        id: "decompose".into(),
        title: "Wheel inputs (1 FL, 2 RL, 3 RR, 4 FR): heave + pitch + roll and the warp residual"
            .into(),
        table: pt,
        plot: Plot::lines(
            "wheel",
            ["input", "heave_pitch_roll", "residual"]
                .iter()
                .map(|c| Series { markers: true, ..Series::line(c, c) })
                .collect(),
            "Wheel",
            "Displacement (m)",
            Scale::Linear,
            Scale::Linear,
        ),
    };
    a.out.write(&text, Some(fig))
}

fn random_road(a: RandomRoadArgs) -> Result<()> {
    use ride_road::spectrum::{Iso8608, RoadClass, Tracks};
    let v = a.model.doc()?.build()?;
    let gd = match a.gd_n0 {
        Some(g) => g,
        None => RoadClass::parse(&a.class).map_err(|e| anyhow::anyhow!("--class: {e}"))?.gd_n0(),
    };
    let road =
        Iso8608::new(gd, a.waviness, a.n_min, a.n_max).map_err(|e| anyhow::anyhow!("road: {e}"))?;
    let tracks = Tracks::parse(&a.tracks).with_context(|| {
        format!(
            "--tracks {}: expected independent, identical or correlated=RHO with 0 ≤ RHO ≤ 1",
            a.tracks
        )
    })?;
    let r =
        ride::random_road::seat_response(&v, &road, a.speed, tracks, a.f_min, a.f_max, a.points)?;
    let mut t = Table::new(&["freq_hz", "road_psd", "seat_accel_psd"]);
    for k in 0..r.freq_hz.len() {
        t.push(vec![r.freq_hz[k], r.road_psd[k], r.seat_accel_psd[k]]);
    }
    let sig3 = |x: f64| -> f64 { format!("{x:.2e}").parse().unwrap_or(x) };
    let text = match a.format {
        Format::Csv => t.to_csv(),
        _ => {
            let mut j = json!({
                "model": a.model.model,
                "road": {"gd_n0_m3": road.gd_n0, "n0_cycles_per_m": road.n0, "waviness": road.waviness, "band_cycles_per_m": [road.n_min, road.n_max]},
                "speed_mps": a.speed,
                "tracks": a.tracks,
                "band_hz": [r.band_hz.0, r.band_hz.1],
                "points": r.freq_hz.len(),
                "seat_accel_rms": sig3(r.seat_accel_rms),
                "seat_accel_rms_wk": sig3(r.seat_accel_rms_wk),
                "units": {"seat_accel_rms": "m/s²", "seat_accel_rms_wk": "m/s²"},
            });
            if let Some(p) = &a.stevens {
                let model = load_stevens(p)?;
                let bands = ride::random_road::third_octave_rms(&r, 1.0, 15.0);
                let mut out = vec![];
                for (c, rms) in bands {
                    match model.predict(ride_psycho::stevens::Motion::Heave, c, rms, false) {
                        Ok(pr) => out.push(json!({"centre_hz": c, "accel_rms": rms, "dci": pr.raw, "dci_rounded": pr.rounded, "flags": pr.flags.to_text()})),
                        Err(e) => out.push(json!({"centre_hz": c, "accel_rms": rms, "error": e.to_string()})),
                    }
                }
                j["dci_third_octave_heave"] = json!(out);
            }
            json_text(&j)
        }
    };
    let fig = Figure {
        id: "random-road".into(),
        title: format!("Seat acceleration PSD at {} m/s", a.speed),
        table: t,
        plot: Plot::lines(
            "freq_hz",
            vec![Series::line("seat_accel_psd", "seat vertical acceleration")],
            "Frequency (Hz)",
            "PSD ((m/s²)²/Hz)",
            Scale::Log,
            Scale::Log,
        ),
    };
    a.out.write(&text, Some(fig))
}

/// Reads a fitted-parameter file into a prediction model.
fn load_stevens(p: &Path) -> Result<ride_psycho::stevens::StevensModel> {
    let text = read(p)?;
    let fits =
        ride_psycho::stevens::parse_params(&text).with_context(|| format!("{}", p.display()))?;
    ride_psycho::stevens::StevensModel::new(&fits).with_context(|| format!("{}", p.display()))
}

fn read(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))
}

fn fit_stevens(a: FitStevensArgs) -> Result<()> {
    let text = read(&a.ratings)?;
    let ctx = || format!("{}", a.ratings.display());
    let ratings = ride_psycho::stevens::parse_ratings(&text).with_context(ctx)?;
    let fits = ride_psycho::stevens::fit(&ratings).with_context(ctx)?;
    let out = match a.format {
        Format::Json => json_text(&json!({
            "parameters": fits,
            "summary": ride_psycho::stevens::summarize(&fits),
        })),
        _ => ride_psycho::stevens::params_to_csv(&fits),
    };
    // χ with its 95 % interval, one series per motion when the motions share their frequencies
    // (the usual design), else one series of all fits
    let motions: Vec<_> = ride_psycho::stevens::Motion::ALL
        .into_iter()
        .filter(|m| fits.iter().any(|f| f.motion == *m))
        .collect();
    let freqs_of = |m: ride_psycho::stevens::Motion| -> Vec<f64> {
        fits.iter().filter(|f| f.motion == m).map(|f| f.freq_hz).collect()
    };
    let shared = motions.windows(2).all(|w| freqs_of(w[0]) == freqs_of(w[1]));
    let (t, series) = if shared {
        let mut cols = vec!["freq_hz".to_string()];
        for m in &motions {
            cols.push(m.to_string());
            cols.push(format!("{m}_err"));
        }
        let mut t = Table::new(&cols.iter().map(String::as_str).collect::<Vec<_>>());
        for f0 in freqs_of(motions[0]) {
            let mut row = vec![f0];
            for m in &motions {
                let f = fits.iter().find(|f| f.motion == *m && f.freq_hz.to_bits() == f0.to_bits());
                let f = f.with_context(|| format!("no {m} fit at {f0} Hz"))?;
                row.extend([f.chi, 0.5 * (f.chi_ci95_hi - f.chi_ci95_lo)]);
            }
            t.push(row);
        }
        let series = motions
            .iter()
            .map(|m| Series {
                error: Some(format!("{m}_err")),
                markers: true,
                ..Series::line(m.name(), &format!("{m} (95 % interval)"))
            })
            .collect();
        (t, series)
    } else {
        let mut t = Table::new(&["freq_hz", "chi"]);
        for f in &fits {
            t.push(vec![f.freq_hz, f.chi]);
        }
        (t, vec![Series { markers: true, ..Series::line("chi", "χ, all motions") }])
    };
    let fig = Figure {
        id: "stevens".into(),
        title: format!("Stevens exponent fitted to {}", a.ratings.display()),
        table: t,
        plot: Plot::lines(
            "freq_hz",
            series,
            "Frequency (Hz)",
            "Exponent χ",
            Scale::Linear,
            Scale::Linear,
        ),
    };
    a.out.write(&out, Some(fig))
}

fn weighting(a: WeightingArgs) -> Result<()> {
    let w = ride_psycho::iso2631::Weighting::parse(&a.curve).with_context(|| {
        format!("--curve {}: expected one of Wk, Wd, Wf, Wc, We, Wj, Wb", a.curve)
    })?;
    if let Some(f) = a.freqs.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
        bail!("--freqs: {f} is not a finite frequency > 0 Hz");
    }
    let mut t = Table::new(&["freq_hz", "magnitude", "phase_deg"]);
    for f in &a.freqs {
        t.push(vec![*f, w.magnitude(*f), w.phase_deg(*f)]);
    }
    let text = match a.format {
        Format::Json => json_text(&json!({
            "curve": w.name(),
            "freq_hz": a.freqs,
            "magnitude": t.column("magnitude"),
            "phase_deg": t.column("phase_deg"),
        })),
        _ => t.to_csv(),
    };
    let fig = Figure {
        id: "weighting".into(),
        title: format!("ISO 2631-1 weighting {}", w.name()),
        table: t,
        plot: Plot::lines(
            "freq_hz",
            vec![Series::line("magnitude", w.name())],
            "Frequency (Hz)",
            "|W(f)|",
            Scale::Log,
            Scale::Log,
        ),
    };
    a.out.write(&text, Some(fig))
}

fn make_fixtures(a: MakeFixturesArgs) -> Result<()> {
    let ratings = ride_psycho::synthetic::ratings_csv(a.seed);
    let fits = ride_psycho::stevens::fit(&ride_psycho::stevens::parse_ratings(&ratings)?)?;
    let params = ride_psycho::stevens::params_to_csv(&fits);
    write_atomic(&a.out.join("synthetic-ratings.csv"), &ratings)?;
    write_atomic(&a.out.join("synthetic-params.csv"), &params)?;
    eprintln!(
        "wrote SYNTHETIC ratings (seed {}) and their fitted parameters to {}",
        a.seed,
        a.out.display()
    );
    Ok(())
}

fn json_text(v: &serde_json::Value) -> String {
    let mut s = serde_json::to_string_pretty(v).unwrap_or_default();
    s.push('\n');
    s
}

fn frf(a: FrfArgs) -> Result<()> {
    let v = a.model.doc()?.build()?;
    let input = v.input(&a.input)?;
    let grid = a.grid.grid()?;
    let r = ride::response::frf(&v, &input, &grid)?;
    let mut cols = vec!["freq_hz".to_string()];
    for d in &r.dofs {
        cols.push(format!("{d}_mag"));
        cols.push(format!("{d}_phase_deg"));
    }
    let mut t = Table::new(&cols.iter().map(String::as_str).collect::<Vec<_>>());
    for (f, row) in r.freqs.iter().zip(&r.values) {
        let mut line = vec![*f];
        for z in row {
            line.push(z.norm());
            line.push(z.arg().to_degrees());
        }
        t.push(line);
    }
    let text = match a.format {
        Format::Csv | Format::Table => t.to_csv(),
        Format::Json => json_text(&json!({
            "model": a.model.model,
            "input": a.input,
            "freq_hz": r.freqs,
            "dofs": r.dofs.iter().enumerate().map(|(i, d)| json!({
                "name": d,
                "unit": format!("{}/m", r.units[i]),
                "magnitude": r.values.iter().map(|row| row[i].norm()).collect::<Vec<_>>(),
                "phase_deg": r.values.iter().map(|row| row[i].arg().to_degrees()).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
        })),
    };
    let series = r
        .dofs
        .iter()
        .enumerate()
        .map(|(i, d)| Series::line(&format!("{d}_mag"), &format!("{d} ({}/m)", r.units[i])))
        .collect();
    let fig = Figure {
        id: "frf".into(),
        title: format!("{}: response to {} input", a.model.model.display(), a.input),
        table: t,
        plot: Plot::lines(
            "freq_hz",
            series,
            "Frequency (Hz)",
            "Magnitude per unit road displacement (m/m, rad/m)",
            Scale::Linear,
            Scale::Log,
        ),
    };
    a.out.write(&text, Some(fig))
}

fn sweep(a: SweepArgs) -> Result<()> {
    let doc = a.model.doc()?;
    let dof = a.output_dof.clone();
    let range = ride::sweep::ParamRange::parse(&a.param)?;
    let Reduce::Peak = a.reduce;
    let pts = ride::sweep::sweep_peak(&doc, &range, &a.input, &dof, &a.grid.grid()?)?;
    let mut t = Table::new(&[&range.key, "peak_mag", "peak_freq_hz"]);
    for p in &pts {
        t.push(vec![p.value, p.peak.magnitude, p.peak.freq_hz]);
    }
    let edge: Vec<f64> = pts.iter().filter(|p| p.peak.at_band_edge).map(|p| p.value).collect();
    if !edge.is_empty() {
        eprintln!(
            "warning: for {} value(s) of {} the maximum lies on the band edge (no interior peak): {:?}",
            edge.len(),
            range.key,
            edge
        );
    }
    let text = match a.format {
        Format::Json => json_text(&json!({
            "parameter": range.key, "output": dof, "input": a.input,
            "points": pts.iter().map(|p| json!({"value": p.value, "peak_mag": p.peak.magnitude, "peak_freq_hz": p.peak.freq_hz, "at_band_edge": p.peak.at_band_edge})).collect::<Vec<_>>(),
        })),
        _ => t.to_csv(),
    };
    let fig = Figure {
        id: "sweep".into(),
        title: format!("Peak {dof} response against {}", range.key),
        table: t,
        plot: Plot::lines(
            range.key.clone(),
            vec![Series::line("peak_mag", "peak magnitude")],
            range.key.clone(),
            format!("Peak {dof} magnitude per unit road displacement"),
            Scale::Linear,
            Scale::Linear,
        ),
    };
    a.out.write(&text, Some(fig))
}

fn modes(a: ModesArgs) -> Result<()> {
    let v = a.model.doc()?.build()?;
    let m = ride::modes::vehicle_modes(&v)?;
    let mut t = Table::new(&["mode", "natural_freq_hz", "damped_freq_hz", "damping_ratio"]);
    let mut labels = vec![];
    for (i, md) in m.modes.iter().enumerate() {
        t.push(vec![(i + 1) as f64, md.natural_freq_hz, md.damped_freq_hz, md.damping_ratio]);
        labels.push(md.dominant_dof.clone());
    }
    let text = match a.format {
        Format::Csv => {
            let mut s =
                String::from("mode,natural_freq_hz,damped_freq_hz,damping_ratio,dominant_dof\n");
            for (row, l) in t.rows.iter().zip(&labels) {
                let cells: Vec<String> =
                    row.iter().map(|v| ride::table::format_number(*v)).collect();
                s.push_str(&format!("{},{l}\n", cells.join(",")));
            }
            s
        }
        Format::Json => json_text(&json!({
            "modes": m.modes.iter().enumerate().map(|(i, md)| json!({
                "mode": i + 1, "natural_freq_hz": md.natural_freq_hz, "damped_freq_hz": md.damped_freq_hz,
                "damping_ratio": md.damping_ratio, "dominant_dof": md.dominant_dof,
                "energy_shares": m.massed_dofs.iter().zip(&md.energy_shares).map(|(d, s)| (d.clone(), json!(s))).collect::<serde_json::Map<_, _>>(),
            })).collect::<Vec<_>>(),
            "real_roots": m.real_roots,
        })),
        Format::Table => {
            let mut s = format!(
                "{:>4}  {:>12}  {:>12}  {:>8}  dominant DOF\n",
                "mode", "natural (Hz)", "damped (Hz)", "ζ"
            );
            for (i, md) in m.modes.iter().enumerate() {
                s.push_str(&format!(
                    "{:>4}  {:>12.4}  {:>12.4}  {:>8.4}  {}\n",
                    i + 1,
                    md.natural_freq_hz,
                    md.damped_freq_hz,
                    md.damping_ratio,
                    md.dominant_dof
                ));
            }
            if !m.real_roots.is_empty() {
                s.push_str("\nreal roots (non-oscillatory):\n");
                for r in &m.real_roots {
                    s.push_str(&format!(
                        "  λ = {:>10.4} 1/s   τ = {:.5} s   {}\n",
                        r.eigenvalue, r.time_constant_s, r.dominant_dof
                    ));
                }
            }
            s
        }
    };
    let mut pt = Table::new(&["natural_freq_hz", "damping_ratio"]);
    for md in &m.modes {
        pt.push(vec![md.natural_freq_hz, md.damping_ratio]);
    }
    let fig = Figure {
        id: "modes".into(),
        title: format!("{}: modes (first-order form)", a.model.model.display()),
        table: pt,
        plot: Plot::lines(
            "natural_freq_hz",
            vec![Series { markers: true, ..Series::line("damping_ratio", "oscillatory modes") }],
            "Undamped natural frequency (Hz)",
            "Damping ratio",
            Scale::Linear,
            Scale::Linear,
        ),
    };
    a.out.write(&text, Some(fig))
}

fn calibrate(a: CalibrateArgs) -> Result<()> {
    let doc = a.model.doc()?;
    let targets =
        a.target.iter().map(|t| ride::modes::Target::parse(t)).collect::<ride::Result<Vec<_>>>()?;
    if !(a.tolerance.is_finite() && a.tolerance > 0.0) {
        bail!("--tolerance = {}: expected a finite value > 0 Hz", a.tolerance);
    }
    let r = ride::modes::calibrate_doc(&doc, &a.free, &targets, a.tolerance)?;
    if let Some(out) = &a.write {
        let text = read(&a.model.model)?;
        let mut values: Vec<(String, f64)> = vec![];
        for o in &a.model.set {
            let o = Override::parse(o)?;
            if let Some(v) = o.value.as_float().or(o.value.as_integer().map(|i| i as f64)) {
                values.push((o.key.clone(), v));
            }
        }
        values.extend(a.free.iter().cloned().zip(r.values.iter().copied()));
        let note = format!(
            "{} identified by `ride calibrate` (Gauss-Newton in log-parameters on the first-order modes) so that {}; largest error {:.1e} Hz",
            a.free.join(", "),
            targets
                .iter()
                .zip(&r.achieved)
                .map(|(t, v)| format!(
                    "the {} mode is at {v:.4} Hz (target {} Hz)",
                    t.dof, t.freq_hz
                ))
                .collect::<Vec<_>>()
                .join(" and "),
            r.max_error
        );
        let edited =
            ride::vehicle::edit_text(&text, &a.model.model, &values, "calibration", &note)?;
        write_atomic(out, &edited)?;
    }
    let text = match a.format {
        Format::Json => json_text(&json!({
            "values": a.free.iter().zip(&r.values).map(|(k, v)| (k.clone(), json!(v))).collect::<serde_json::Map<_, _>>(),
            "achieved_hz": targets.iter().zip(&r.achieved).map(|(t, v)| (t.dof.clone(), json!(v))).collect::<serde_json::Map<_, _>>(),
            "max_error_hz": r.max_error,
            "iterations": r.iterations,
        })),
        _ => {
            let mut s = String::new();
            for (k, v) in a.free.iter().zip(&r.values) {
                s.push_str(&format!("{k} = {v:.6}\n"));
            }
            for (t, v) in targets.iter().zip(&r.achieved) {
                s.push_str(&format!("# {} mode: {v:.5} Hz (target {} Hz)\n", t.dof, t.freq_hz));
            }
            s.push_str(&format!(
                "# {} Gauss-Newton iterations, largest error {:.2e} Hz\n",
                r.iterations, r.max_error
            ));
            s
        }
    };
    let mut pt = Table::new(&["target_hz", "achieved_hz"]);
    for (t, v) in targets.iter().zip(&r.achieved) {
        pt.push(vec![t.freq_hz, *v]);
    }
    let fig = Figure {
        id: "calibrate".into(),
        title: "Calibration: achieved against target natural frequencies".into(),
        table: pt,
        plot: Plot::lines(
            "target_hz",
            vec![Series { markers: true, ..Series::line("achieved_hz", "achieved") }],
            "Target natural frequency (Hz)",
            "Achieved natural frequency (Hz)",
            Scale::Linear,
            Scale::Linear,
        ),
    };
    a.out.write(&text, Some(fig))
}

fn run_figures(a: FiguresArgs) -> Result<()> {
    let fx = Fixtures::new(&a.fixtures);
    let set = figures(&fx, a.only.as_deref())?;
    if let Some(dir) = &a.check {
        return check(&set.figures, dir, a.tolerance);
    }
    // render everything first, then write: a failure leaves no partial set of new files
    let mut files: Vec<(PathBuf, String)> = vec![];
    for f in &set.figures {
        files.push((a.out.join(format!("{}.csv", f.id)), f.table.to_csv()));
        files.push((a.out.join(format!("{}.svg", f.id)), plot::render(f)));
    }
    let summary_path = a.out.join("summary.json");
    let mut summary = match std::fs::read_to_string(&summary_path) {
        // keep the entries of figures not recomputed by --only
        Ok(s) if a.only.is_some() => {
            serde_json::from_str::<serde_json::Map<String, serde_json::Value>>(&s)
                .unwrap_or_default()
        }
        _ => serde_json::Map::new(),
    };
    summary.extend(set.summary.clone());
    files.push((summary_path, json_text(&serde_json::Value::Object(summary))));
    let report = ride::figures::report(&set);
    files.push((a.out.join("report.md"), report.clone()));
    for (p, text) in &files {
        write_atomic(p, text)?;
    }
    eprintln!("wrote {} files to {}", files.len(), a.out.display());
    print!("{report}");
    Ok(())
}

/// Compares each recomputed table with `<dir>/<id>.csv`.
fn check(figs: &[Figure], dir: &Path, tol: f64) -> Result<()> {
    let mut failures = vec![];
    for f in figs {
        let path = dir.join(format!("{}.csv", f.id));
        let text = std::fs::read_to_string(&path)
            .with_context(|| format!("cannot read {}", path.display()))?;
        let fresh = f.table.to_csv();
        let old: Vec<&str> = text.lines().collect();
        let new: Vec<&str> = fresh.lines().collect();
        if old.first() != new.first() || old.len() != new.len() {
            failures.push(format!(
                "{}: header or row count changed ({} rows committed, {} now)",
                path.display(),
                old.len(),
                new.len()
            ));
            continue;
        }
        let ncol = f.table.columns.len();
        let skip = usize::from(f.table.labels.is_some());
        let mut scale = vec![0.0_f64; ncol];
        for row in &f.table.rows {
            for (s, v) in scale.iter_mut().zip(row) {
                *s = s.max(v.abs());
            }
        }
        'rows: for (r, (o, row)) in old[1..].iter().zip(&f.table.rows).enumerate() {
            let cells: Vec<&str> = o.split(',').skip(skip).collect();
            for (c, (cell, v)) in cells.iter().zip(row).enumerate() {
                let committed: f64 = cell.parse().unwrap_or(f64::NAN);
                let drift = (committed - v).abs();
                if drift.is_nan() || drift > tol * scale[c].max(f64::MIN_POSITIVE) {
                    failures.push(format!(
                        "{}: row {}, column {}: committed {committed}, recomputed {v} (tolerance {tol} × {:.3e})",
                        path.display(),
                        r + 1,
                        f.table.columns[c],
                        scale[c]
                    ));
                    break 'rows;
                }
            }
        }
    }
    if failures.is_empty() {
        eprintln!("{} figures agree with {} to {tol} relative", figs.len(), dir.display());
        Ok(())
    } else {
        bail!(
            "{} figure(s) drifted:\n  {}\nrun `cargo xtask reproduce-figures` and commit the updated files, with docs/reproduction.md",
            failures.len(),
            failures.join("\n  ")
        )
    }
}
