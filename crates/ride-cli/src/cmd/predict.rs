//! `ride predict`: seat acceleration and predicted DCI per frequency for heave, pitch, roll or all
//! input at constant velocity amplitude.

use crate::args::OutArgs;
use crate::model_args::Model;
use crate::model_args::ModelArgs;
use crate::output::{ALL_FORMATS, Format, formats};
use crate::output::{Cell, Report, Rows};
use anyhow::Result;
use ride::pipeline::{Curve, predict_patterns, resolve_stimulus};
use ride::spec::{GridSpec, PredictSpec};
use ride::table::{Figure, Plot, Scale, Series, Table};
use ride_psycho::stevens::Motion;
use serde::Serialize;
use std::path::PathBuf;

/// The flags of `ride predict`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    /// Fitted Stevens parameters (columns motion,freq_hz,p,chi,...), e.g. from `ride fit-stevens`.
    #[arg(long)]
    stevens: PathBuf,
    /// heave, pitch, roll or all (a quarter car: heave, which all means there).
    #[arg(long, default_value = PredictSpec::DEFAULT_INPUT)]
    input: String,
    /// Velocity amplitude at each wheel, m/s.
    #[arg(long, default_value_t = ride::pipeline::DEFAULT_VELOCITY, allow_negative_numbers = true)]
    velocity: f64,
    /// The stimulus DOF whose acceleration is rated (default: the occupant's vertical
    /// acceleration, seat_bounce on a full vehicle, seat on a quarter car). A rotational DOF
    /// such as seat_pitch needs parameters fitted on rotational ratings (column unit = rad/s2).
    #[arg(long)]
    stimulus: Option<String>,
    /// Predict at frequencies outside the fitted range (flagged) instead of failing.
    #[arg(long)]
    extrapolate: bool,
    /// Speed, m/s: the rear wheels lag the front ones by wheelbase/V, as on a road (default: all
    /// wheels in phase, as in the paper).
    #[arg(long, allow_negative_numbers = true)]
    speed: Option<f64>,
    /// Lowest frequency, Hz.
    #[arg(long, default_value_t = GridSpec::PREDICT.f_min)]
    f_min: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = GridSpec::PREDICT.f_max)]
    f_max: f64,
    /// Number of frequencies.
    #[arg(long, default_value_t = GridSpec::PREDICT.points)]
    points: usize,
    /// Explicit frequencies, Hz, comma separated.
    #[arg(long, value_delimiter = ',', conflicts_with_all = ["f_min", "f_max", "points"])]
    freqs: Option<Vec<f64>>,
    /// Output format.
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "csv")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Debug, Serialize)]
struct PointOut {
    freq_hz: f64,
    accel: f64,
    accel_rms: f64,
    accel_w: f64,
    dci: f64,
    dci_rounded: f64,
    flags: String,
    p: f64,
    chi: f64,
}

#[derive(Debug, Serialize)]
struct CurveOut {
    input: String,
    peak_dci: f64,
    mean_dci: f64,
    points: Vec<PointOut>,
}

/// The result of `ride predict`.
#[derive(Debug, Serialize)]
pub(crate) struct PredictReport {
    model: PathBuf,
    stevens: PathBuf,
    velocity_mps: f64,
    stimulus: String,
    /// What the Stevens parameters rate: `rms` or `amplitude`.
    stimulus_measure: String,
    /// The ISO 2631-1 weighting of `accel_w`: Wk (translational) or We (rotational).
    weighting: String,
    units: std::collections::BTreeMap<&'static str, String>,
    curves: Vec<CurveOut>,
    /// The vehicle's name, for the plot's title.
    #[serde(skip)]
    name: String,
}

impl PredictReport {
    fn curve(c: &Curve) -> CurveOut {
        let points = c
            .points
            .iter()
            .map(|p| PointOut {
                freq_hz: p.freq_hz,
                accel: p.accel,
                accel_rms: p.accel_rms,
                accel_w: p.accel_w,
                dci: p.dci.raw,
                dci_rounded: p.dci.rounded,
                flags: p.dci.flags.to_text(),
                p: p.dci.p,
                chi: p.dci.chi,
            })
            .collect();
        CurveOut {
            input: c.input.to_string(),
            peak_dci: c.peak_dci(),
            mean_dci: c.mean_dci(),
            points,
        }
    }
}

impl Report for PredictReport {
    fn rows(&self) -> Rows {
        let mut r = Rows::new(&[
            "input",
            "freq_hz",
            "accel",
            "accel_rms",
            "dci",
            "dci_rounded",
            "flags",
            "accel_w",
        ]);
        for c in &self.curves {
            for p in &c.points {
                r.rows.push(vec![
                    Cell::Text(c.input.clone()),
                    Cell::Num(p.freq_hz),
                    Cell::Num(p.accel),
                    Cell::Num(p.accel_rms),
                    Cell::Num(p.dci),
                    Cell::Num(p.dci_rounded),
                    Cell::Text(p.flags.clone()),
                    Cell::Num(p.accel_w),
                ]);
            }
        }
        r
    }
    fn figure(&self) -> Option<Figure> {
        // one DCI column per requested input, and one that is 1 where a point is flagged
        let flag_cols: Vec<String> =
            self.curves.iter().map(|c| format!("{}_flagged", c.input)).collect();
        let cols: Vec<&str> = std::iter::once("freq_hz")
            .chain(self.curves.iter().map(|c| c.input.as_str()))
            .chain(flag_cols.iter().map(String::as_str))
            .collect();
        let mut t = Table::new(&cols);
        let n = self.curves.first().map_or(0, |c| c.points.len());
        for k in 0..n {
            let f = self.curves[0].points[k].freq_hz;
            let flagged = |c: &CurveOut| f64::from(u8::from(!c.points[k].flags.is_empty()));
            t.push(
                std::iter::once(f)
                    .chain(self.curves.iter().map(|c| c.points[k].dci))
                    .chain(self.curves.iter().map(flagged))
                    .collect(),
            );
        }
        let series = self
            .curves
            .iter()
            .zip(&flag_cols)
            .map(|(c, fc)| Series {
                flag: Some(fc.clone()),
                ..Series::line(&c.input, &format!("{} input", c.input))
            })
            .collect();
        Some(Figure {
            id: "predict".into(),
            title: format!(
                "{}: predicted DCI, {} m/s at every wheel",
                self.name, self.velocity_mps
            ),
            table: t,
            plot: Plot::lines(
                "freq_hz",
                series,
                "Frequency (Hz)",
                "DCI (raw)",
                Scale::Linear,
                Scale::Linear,
            ),
        })
    }
}

impl Args {
    /// The flags as the library's spec.
    fn spec(&self) -> PredictSpec {
        PredictSpec {
            input: self.input.clone(),
            velocity: self.velocity,
            stimulus: self.stimulus.clone(),
            extrapolate: self.extrapolate,
            speed: self.speed,
            grid: GridSpec {
                freqs: self.freqs.clone(),
                ..GridSpec::linear(self.f_min, self.f_max, self.points)
            },
        }
    }
}

/// Runs `ride predict`.
pub fn run(a: Args) -> Result<()> {
    let m = a.model.load()?;
    let model = ride::perception::read_model(&a.stevens)?;
    a.out.write(a.format, &answer(&m, &a.spec(), &model, &a.stevens)?)
}

/// The result of `spec` on `m` with the Stevens parameters `model` read from `stevens`.
pub(crate) fn answer(
    m: &Model,
    a: &PredictSpec,
    model: &ride_psycho::stevens::StevensModel,
    stevens: &std::path::Path,
) -> Result<PredictReport> {
    let vm = m.linear_vehicle()?;
    let v = &vm;
    let inputs: Vec<Motion> = a.motions(v)?;
    // the grid's errors name its flags together (`--f-min, --f-max, --points`)
    let s = a.settings(v, crate::args::grid_of(&a.grid)?)?;
    let stim = resolve_stimulus(v, &s.stimulus, model)?;
    let curves = predict_patterns(v, &inputs, model, &s).map_err(|e| {
        let hint = crate::errors::needs_extrapolation(&e);
        let e = anyhow::Error::from(e);
        if hint { e.context("--extrapolate predicts there, flagged") } else { e }
    })?;
    let report = PredictReport {
        name: m.doc.display_name(),
        model: m.label.clone(),
        stevens: stevens.to_path_buf(),
        velocity_mps: a.velocity,
        stimulus: stim.dof.clone(),
        stimulus_measure: model.stimulus().to_string(),
        weighting: stim.weighting.name().to_string(),
        units: [
            ("freq_hz", "Hz".to_string()),
            ("accel", format!("{} amplitude", stim.symbol())),
            ("accel_rms", format!("{} r.m.s.", stim.symbol())),
            (
                "accel_w",
                format!("{} r.m.s., ISO 2631-1 {}-weighted", stim.symbol(), stim.weighting.name()),
            ),
            ("dci", "Table 5 scale".to_string()),
        ]
        .into(),
        curves: curves.iter().map(PredictReport::curve).collect(),
    };
    Ok(report)
}
