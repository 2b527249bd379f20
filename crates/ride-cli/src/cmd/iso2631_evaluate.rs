//! `ride iso2631 evaluate`: the ISO 2631-1 time-domain evaluation of measured accelerations,
//! streamed from the file in memory that does not grow with the record.

use crate::args::OutArgs;
use crate::errors::usage;
use crate::output::{ALL_FORMATS, Format, formats};
use crate::output::{Cell, Report, Rows};
use anyhow::Result;
use ride_model::SiUnit;
use ride_psycho::iso2631::{
    Evaluation, Integration, StreamingEvaluation, Weighting, vibration_total_value,
};
use serde::Serialize;
use std::path::PathBuf;

/// The flags of `ride iso2631 evaluate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// A CSV file with a `time_s` column (uniformly sampled, s) and acceleration columns (m/s²).
    file: PathBuf,
    /// The column to evaluate, or the axes `x=COL,y=COL,z=COL` for the vibration total value
    /// (x and y weighted Wd, z weighted Wk, k = 1: ISO 2631-1 comfort at the seat surface).
    #[arg(long, required_unless_present_all = ["seat", "floor"], conflicts_with_all = ["seat", "floor"])]
    column: Option<String>,
    /// The seat-surface vertical acceleration column, with --floor: SEAT (ISO 10326-1), the
    /// seat's a_w over the floor's, both Wk.
    #[arg(long, requires = "floor")]
    seat: Option<String>,
    /// The floor (seat base) vertical acceleration column, with --seat.
    #[arg(long, requires = "seat")]
    floor: Option<String>,
    /// The weighting of a single column: Wk, Wd, Wf, Wc, We, Wj or Wb.
    #[arg(long, default_value = "Wk")]
    curve: String,
    /// Integration time τ of the running r.m.s. (MTVV), s.
    #[arg(long, default_value_t = 1.0)]
    tau: f64,
    /// Running r.m.s.: linear (ISO 2631-1 eq. 4) or exponential (eq. 5).
    #[arg(long, value_parser = ["linear", "exponential"], default_value = "linear")]
    integration: String,
    /// comfort (k = 1 on every axis, the vibration total value) or health (ISO 2631-1 clause
    /// 7: k = 1.4, 1.4, 1 on x, y, z, the dominant axis; a single column is taken as z).
    #[arg(long, value_parser = ["comfort", "health"], default_value = "comfort")]
    purpose: String,
    /// Hours a day at this vibration: A(8) and the exposure's VDV against Directive
    /// 2002/44/EC's action and limit values (implies --purpose health).
    #[arg(long, value_name = "H")]
    exposure_hours: Option<f64>,
    /// Output format.
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "json")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

/// One evaluated axis.
#[derive(Debug, Serialize)]
struct Axis {
    axis: String,
    column: String,
    curve: &'static str,
    k: f64,
    #[serde(flatten)]
    evaluation: Evaluation,
}

/// The result: one column's evaluation at the top level, or every axis and the total value.
#[derive(Debug, Serialize)]
struct EvaluateReport {
    file: PathBuf,
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    single: Option<Axis>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    axes: Vec<Axis>,
    /// SEAT (ISO 10326-1), %: `--seat` over `--floor`, Wk.
    #[serde(skip_serializing_if = "Option::is_none")]
    seat_effective_amplitude_transmissibility: Option<f64>,
    /// The health assessment (`--purpose health`, `--exposure-hours`).
    #[serde(skip_serializing_if = "Option::is_none")]
    health: Option<ride_psycho::iso2631::health::Health>,
    /// √(Σ k²·a_w²) over the axes, m/s², when x, y and z are given.
    #[serde(skip_serializing_if = "Option::is_none")]
    a_v: Option<f64>,
    units: std::collections::BTreeMap<&'static str, &'static str>,
}

impl Report for EvaluateReport {
    fn rows(&self) -> Rows {
        let all: Vec<&Axis> = self.single.iter().chain(&self.axes).collect();
        let mut r = Rows::new(&[
            "axis",
            "column",
            "curve",
            "a_w",
            "peak",
            "peak_unweighted",
            "crest_factor",
            "mtvv",
            "vdv",
            "msdv",
            "duration_s",
            "fs_hz",
        ]);
        for a in all {
            let e = &a.evaluation;
            r.rows.push(vec![
                Cell::Text(a.axis.clone()),
                Cell::Text(a.column.clone()),
                Cell::Text(a.curve.into()),
                Cell::Num(e.a_w),
                Cell::Num(e.peak),
                Cell::Num(e.peak_unweighted),
                Cell::Num(e.crest_factor),
                Cell::Num(e.mtvv),
                Cell::Num(e.vdv),
                Cell::Num(e.msdv),
                Cell::Num(e.duration_s),
                Cell::Num(e.fs_hz),
            ]);
        }
        r
    }
    fn notes(&self) -> Vec<String> {
        let mut n: Vec<String> =
            self.a_v.map(|v| format!("vibration total value a_v = {v} m/s²")).into_iter().collect();
        if let Some(s) = self.seat_effective_amplitude_transmissibility {
            n.push(format!("SEAT (ISO 10326-1, Wk) = {s:.1} %"));
        }
        if let Some(h) = &self.health {
            n.push(format!("health: dominant axis {}", h.dominant_axis));
            if let Some(e) = &h.exposure {
                n.push(format!(
                    "{} h a day: A(8) = {:.3} m/s² (action 0.5, limit 1.15), VDV = {:.2} m/s^1.75 \
                     (action 9.1, limit 21)",
                    e.hours, e.a8, e.vdv_exposure
                ));
                let z = &e.caution_zone;
                n.push(format!(
                    "ISO 2631-1 Annex B caution zone: k·a_w {:?} ({:.3}–{:.3} m/s² at {} h), VDV \
                     {:?} (8.5–17 m/s^1.75)",
                    z.rms, z.rms_bounds[0], z.rms_bounds[1], e.hours, z.vdv
                ));
            }
        }
        n
    }
}

/// Whether the health assessment is asked for.
fn for_health(a: &Args) -> bool {
    a.purpose == "health" || a.exposure_hours.is_some()
}

/// (axis, column, weighting, k) for each axis of `--column`: k = 1 for comfort, ISO 2631-1
/// 7.2.3's 1.4, 1.4, 1 for health.
fn axes(a: &Args) -> Result<Vec<(String, String, Weighting, f64)>> {
    let health = for_health(a);
    let column = match (&a.column, &a.seat, &a.floor) {
        (_, Some(seat), Some(floor)) => {
            let (s, f) = (seat.clone(), floor.clone());
            return Ok(vec![
                ("seat".into(), s, Weighting::Wk, 1.0),
                ("floor".into(), f, Weighting::Wk, 1.0),
            ]);
        }
        (Some(c), _, _) => c,
        _ => return Err(usage("--column", "expected --column, or --seat and --floor")),
    };
    if !column.contains('=') {
        let w: Weighting = a.curve.parse().map_err(|e| usage("--curve", e))?;
        let axis = if health { "z" } else { "-" };
        return Ok(vec![(axis.into(), column.clone(), w, 1.0)]);
    }
    let mut out = vec![];
    for part in column.split(',') {
        let (axis, col) = part
            .split_once('=')
            .ok_or_else(|| usage("--column", format!("`{part}`: expected x=COL,y=COL,z=COL")))?;
        let (axis, col) = (axis.trim(), col.trim());
        // Wd with k = 1.4 for health on x and y (ISO 2631-1 7.2.3), Wk with k = 1 on z
        let (w, k) = match axis {
            "x" | "y" => (Weighting::Wd, if health { 1.4 } else { 1.0 }),
            "z" => (Weighting::Wk, 1.0),
            other => return Err(usage("--column", format!("axis `{other}`: expected x, y or z"))),
        };
        if let Some(prev) = out.iter().find(|o: &&(String, String, Weighting, f64)| o.0 == axis) {
            let msg = format!(
                "axis `{axis}` given twice (`{}` and `{col}`): one column per axis",
                prev.1
            );
            return Err(usage("--column", msg));
        }
        out.push((axis.to_string(), col.to_string(), w, k));
    }
    Ok(out)
}

/// Runs `ride iso2631 evaluate`.
pub fn run(a: Args) -> Result<()> {
    a.out.refuse_plot(
        "`ride iso2631 evaluate` has nothing to plot: its result is a table of metrics per axis",
    )?;
    let axes = axes(&a)?;
    if let Some(h) = a.exposure_hours
        && !(h.is_finite() && h > 0.0 && h <= 24.0)
    {
        return Err(usage("--exposure-hours", format!("{h}: expected 0 < H ≤ 24 hours a day")));
    }
    if !(a.tau.is_finite() && a.tau > 0.0) {
        return Err(usage("--tau", format!("{}: expected a finite value > 0 s", a.tau)));
    }
    let names: Vec<String> = axes.iter().map(|x| x.1.clone()).collect();
    // streamed twice (the sampling, then the evaluation): memory does not grow with the record
    let (dt, _) = ride::timeseries::stream_sampling(&a.file, &names)?;
    let fs = 1.0 / dt;
    ride_psycho::iso2631::check_rate(fs)
        .map_err(|e| anyhow::anyhow!("{}: {e}", a.file.display()))?;
    let how =
        if a.integration == "exponential" { Integration::Exponential } else { Integration::Linear };
    let context = |column: &str| format!("{}: column `{column}`", a.file.display());
    let mut evals = (axes.iter())
        .map(|(_, column, w, _)| {
            StreamingEvaluation::new(*w, fs, a.tau, how)
                .map_err(|e| anyhow::Error::new(e).context(context(column)))
        })
        .collect::<Result<Vec<_>>>()?;
    ride::timeseries::for_each_row(&a.file, &names, &mut |_, _, values| {
        for (e, v) in evals.iter_mut().zip(values) {
            e.push(*v);
        }
        Ok(())
    })?;
    let mut out = vec![];
    for ((axis, column, w, k), e) in axes.iter().zip(evals) {
        let e = e.finish().map_err(|e| anyhow::Error::new(e).context(context(column)))?;
        out.push(Axis {
            axis: axis.clone(),
            column: column.clone(),
            curve: w.name(),
            k: *k,
            evaluation: e,
        });
    }
    let report = report(&a, out)?;
    a.out.write(a.format, &report)
}

/// The report of the evaluated axes: health, SEAT or the vibration total value as asked.
fn report(a: &Args, mut out: Vec<Axis>) -> Result<EvaluateReport> {
    let health = if for_health(a) {
        let by_axis: Vec<(char, &Evaluation)> =
            out.iter().map(|x| (x.axis.chars().next().unwrap_or('z'), &x.evaluation)).collect();
        ride_psycho::iso2631::health::health(&by_axis, a.exposure_hours)
    } else {
        None
    };
    let seat_transmissibility = match (a.seat.is_some(), out.as_slice()) {
        (true, [seat, floor]) if floor.evaluation.a_w > 0.0 => {
            Some(100.0 * seat.evaluation.a_w / floor.evaluation.a_w)
        }
        _ => None,
    };
    let a_v = if out.len() > 1 && health.is_none() && a.seat.is_none() {
        Some(vibration_total_value(
            &out.iter().map(|x| (x.k, x.evaluation.a_w)).collect::<Vec<_>>(),
        )?)
    } else {
        None
    };
    let units = [
        ("a_w", SiUnit::MetrePerSecondSquared.symbol()),
        ("peak", "m/s² (weighted, as a_w)"),
        ("peak_unweighted", SiUnit::MetrePerSecondSquared.symbol()),
        ("mtvv", SiUnit::MetrePerSecondSquared.symbol()),
        ("vdv", SiUnit::MetrePerSecondToOnePointSevenFive.symbol()),
        ("msdv", "m/s^1.5 (Wf-weighted, whatever the curve: ISO 2631-1 Annex D)"),
        ("a_v", SiUnit::MetrePerSecondSquared.symbol()),
        ("seat_effective_amplitude_transmissibility", "% (ISO 10326-1, Wk)"),
        ("health.axes.k_a_w", SiUnit::MetrePerSecondSquared.symbol()),
        ("health.axes.k_vdv", SiUnit::MetrePerSecondToOnePointSevenFive.symbol()),
        ("health.exposure.a8", SiUnit::MetrePerSecondSquared.symbol()),
        ("health.exposure.vdv_exposure", SiUnit::MetrePerSecondToOnePointSevenFive.symbol()),
        ("health.exposure.caution_zone.rms_bounds", "m/s² (ISO 2631-1 Annex B, eq. B.1)"),
        ("health.exposure.caution_zone.vdv_bounds", "m/s^1.75 (ISO 2631-1 Annex B, eq. B.2)"),
    ]
    .into();
    let (single, axes) = if out.len() == 1 { (out.pop(), vec![]) } else { (None, out) };
    Ok(EvaluateReport {
        file: a.file.clone(),
        single,
        axes,
        seat_effective_amplitude_transmissibility: seat_transmissibility,
        health,
        a_v,
        units,
    })
}
