//! `ride calibrate`: parameter values that meet targets (mode frequencies, damping ratios of named
//! modes, per-axle ride frequencies), and `--write`, a copy of the vehicle file with them.

use crate::args::OutArgs;
use crate::errors::usage;
use crate::model_args::ModelArgs;
use crate::output::{ALL_FORMATS, Format, formats};
use crate::output::{Cell, Report, Rows};
use crate::outputs::Outputs;
use anyhow::Result;
use ride::modes::{Target, calibrate_doc, calibrated_text};
use ride::table::{Figure, Plot, Scale, Series, Table};
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// The flags of `ride calibrate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    /// A parameter free to move (dotted path). Repeatable.
    #[arg(long, required = true)]
    free: Vec<String>,
    /// A target (repeatable): DOF=HZ, the natural frequency of the mode that DOF dominates;
    /// DOF.zeta=RATIO, that mode's damping ratio; front_ride=HZ or rear_ride=HZ, an axle's mean
    /// ride frequency as `ride static` reports it (ride=HZ for the quarter car).
    #[arg(long, required = true)]
    target: Vec<String>,
    /// Tolerance on each target, in its unit (Hz, or 1 for a damping ratio).
    #[arg(long, default_value_t = 1e-4)]
    tolerance: f64,
    /// Write a copy of the vehicle file with the identified values (and any --set overrides),
    /// comments kept, and a `meta.calibration` note saying how they were obtained.
    #[arg(long, value_name = "FILE.toml")]
    write: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "table")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

/// The result of `ride calibrate`.
#[derive(Debug, Serialize)]
struct CalibrationOut {
    values: BTreeMap<String, f64>,
    /// Each frequency target's achieved value, Hz.
    achieved_hz: BTreeMap<String, f64>,
    /// Each damping-ratio target's achieved value.
    achieved_ratio: BTreeMap<String, f64>,
    /// The largest error, in each target's unit.
    max_error: f64,
    iterations: usize,
    #[serde(skip)]
    targets: Vec<(String, f64, f64, &'static str)>,
    /// The vehicle's name, for the plot's title.
    #[serde(skip)]
    name: String,
}

impl Report for CalibrationOut {
    fn rows(&self) -> Rows {
        let mut r = Rows::new(&["parameter", "value"]);
        for (k, v) in &self.values {
            r.rows.push(vec![Cell::Text(k.clone()), Cell::Num(*v)]);
        }
        r
    }
    fn notes(&self) -> Vec<String> {
        let mut n: Vec<String> = self
            .targets
            .iter()
            .map(|(d, t, v, u)| format!("# {d}: {v:.5} {u} (target {t} {u})"))
            .collect();
        n.push(format!(
            "# {} Gauss-Newton iterations, largest error {:.2e}",
            self.iterations, self.max_error
        ));
        n
    }
    fn figure(&self) -> Option<Figure> {
        let mut t = Table::new(&["target_hz", "achieved_hz"]);
        for (_, target, achieved, _) in self.targets.iter().filter(|t| t.3 == "Hz") {
            t.push(vec![*target, *achieved]);
        }
        Some(Figure {
            id: "calibrate".into(),
            title: format!("{}: achieved against target natural frequencies", self.name),
            table: t,
            plot: Plot::lines(
                "target_hz",
                vec![Series { markers: true, ..Series::line("achieved_hz", "achieved") }],
                "Target natural frequency (Hz)",
                "Achieved natural frequency (Hz)",
                Scale::Linear,
                Scale::Linear,
            ),
        })
    }
}

/// The achieved values of the targets in `unit`, by name.
fn achieved(targets: &[Target], values: &[f64], unit: &str) -> BTreeMap<String, f64> {
    targets
        .iter()
        .zip(values)
        .filter(|(t, _)| t.unit() == unit)
        .map(|(t, v)| (t.name.clone(), *v))
        .collect()
}

/// Runs `ride calibrate`.
pub fn run(a: Args) -> Result<()> {
    let doc = a.model.linear_doc()?;
    let targets = a
        .target
        .iter()
        .map(|t| Target::parse(t).map_err(|e| usage("--target", e)))
        .collect::<Result<Vec<_>>>()?;
    if !(a.tolerance.is_finite() && a.tolerance > 0.0) {
        return Err(usage("--tolerance", format!("{}: expected a finite value > 0", a.tolerance)));
    }
    let r = calibrate_doc(&doc, &a.free, &targets, a.tolerance)?;
    let report = CalibrationOut {
        name: doc.display_name(),
        values: a.free.iter().cloned().zip(r.values.iter().copied()).collect(),
        achieved_hz: achieved(&targets, &r.achieved, "Hz"),
        achieved_ratio: achieved(&targets, &r.achieved, "1"),
        max_error: r.max_error,
        iterations: r.iterations,
        targets: targets
            .iter()
            .zip(&r.achieved)
            .map(|(t, v)| (t.name.clone(), t.value, *v, t.unit()))
            .collect(),
    };
    // the written vehicle file, the plot and the result are committed together
    let mut o = Outputs::new();
    if let Some(out) = &a.write {
        let text = std::fs::read_to_string(&a.model.model)
            .map_err(|e| anyhow::anyhow!("{}: {e}", a.model.model.display()))?;
        let edited =
            calibrated_text(&text, &a.model.model, &a.model.overrides()?, &a.free, &targets, &r)?;
        o.add(out, edited.as_bytes())?;
    }
    a.out.stage(&mut o, a.format, &report)?;
    o.commit()
}
