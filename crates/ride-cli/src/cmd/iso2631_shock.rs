//! `ride iso2631 shock`: the ISO 2631-5:2018 multiple-shock assessment of a measured seat
//! acceleration.

use crate::args::OutArgs;
use crate::output::{ALL_FORMATS, Format, formats};
use crate::output::{Cell, Report, Rows};
use anyhow::Result;
use ride_model::SiUnit;
use ride_psycho::iso2631::shock::{Exposure, Sex, ShockAssessment, assess};
use serde::Serialize;
use std::path::PathBuf;

/// The flags of `ride iso2631 shock`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// A CSV file with a `time_s` column (uniformly sampled at ≥ 160 Hz, s) and the seat's
    /// vertical acceleration (m/s²).
    file: PathBuf,
    /// The vertical seat-surface acceleration column.
    #[arg(long)]
    column: String,
    /// male or female (ISO 2631-5 Annex C: m_z, the strength's fall with age, the Weibull).
    #[arg(long, default_value = "male")]
    sex: String,
    /// Age at the start of the exposure, years.
    #[arg(long, default_value_t = 20.0)]
    age_start: f64,
    /// Years of exposure.
    #[arg(long, default_value_t = 20)]
    years: u32,
    /// Days of exposure a year.
    #[arg(long, default_value_t = 120.0)]
    days_per_year: f64,
    /// The daily exposure the record stands for, s (D_zd = D_z·(T/t_m)^⅙); without it the
    /// record is the day's whole exposure.
    #[arg(long, value_name = "T")]
    daily_exposure_s: Option<f64>,
    /// Subtract the record's mean first (a DC-coupled accelerometer's 1 g: the spinal transfer
    /// function passes a mean unchanged).
    #[arg(long)]
    remove_mean: bool,
    /// Output format.
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "json")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

/// The result.
#[derive(Debug, Serialize)]
struct ShockReport {
    file: PathBuf,
    column: String,
    fs_hz: f64,
    /// The record's mean, m/s², before any removal.
    mean: f64,
    mean_removed: bool,
    #[serde(flatten)]
    assessment: ShockAssessment,
    units: std::collections::BTreeMap<&'static str, &'static str>,
}

impl Report for ShockReport {
    fn rows(&self) -> Rows {
        let a = &self.assessment;
        let mut r = Rows::new(&[
            "column",
            "sex",
            "peaks",
            "peak_max",
            "d_z",
            "d_zd",
            "s_d",
            "r",
            "probability",
            "measured_s",
        ]);
        r.rows.push(vec![
            Cell::Text(self.column.clone()),
            Cell::Text(format!("{:?}", a.exposure.sex).to_lowercase()),
            Cell::Num(a.peaks as f64),
            Cell::Num(a.peak_max),
            Cell::Num(a.d_z),
            Cell::Num(a.d_zd),
            Cell::Num(a.s_d),
            Cell::Num(a.r),
            Cell::Num(a.probability),
            Cell::Num(a.measured_s),
        ]);
        r
    }
    fn notes(&self) -> Vec<String> {
        let a = &self.assessment;
        let [r10, r50, r90] = a.risk_levels;
        let mut n = vec![format!(
            "R = {:.3}: a probability of {:.1} % (R = {r10:.2}, {r50:.2}, {r90:.2} for 10, 50, \
             90 %)",
            a.r,
            100.0 * a.probability
        )];
        if !self.mean_removed && self.mean.abs() > 0.05 * a.peak_max.max(f64::MIN_POSITIVE) {
            n.push(format!(
                "the record's mean is {:.3} m/s²: ISO 2631-5 assumes a zero-mean record \
                 (--remove-mean)",
                self.mean
            ));
        }
        n
    }
}

/// Runs `ride iso2631 shock`.
pub fn run(a: Args) -> Result<()> {
    a.out
        .refuse_plot("`ride iso2631 shock` has nothing to plot: its result is the dose and risk")?;
    let sex: Sex = a.sex.parse()?;
    let exposure = Exposure {
        sex,
        start_age_years: a.age_start,
        years: a.years,
        days_per_year: a.days_per_year,
        daily_exposure_s: a.daily_exposure_s,
    };
    exposure.check()?;
    let ts = ride::timeseries::read(&a.file, std::slice::from_ref(&a.column))?;
    let mut x = ts.columns.into_iter().next().map(|c| c.1).unwrap_or_default();
    let mean = x.iter().sum::<f64>() / x.len().max(1) as f64;
    if a.remove_mean {
        x.iter_mut().for_each(|v| *v -= mean);
    }
    let assessment = assess(&x, ts.fs_hz, &exposure).map_err(|e| {
        anyhow::Error::new(e).context(format!("{}: column `{}`", a.file.display(), a.column))
    })?;
    let report = ShockReport {
        file: a.file.clone(),
        column: a.column.clone(),
        fs_hz: ts.fs_hz,
        mean,
        mean_removed: a.remove_mean,
        assessment,
        units: [
            ("peak_max", "m/s² (spinal response)"),
            ("d_z", SiUnit::MetrePerSecondSquared.symbol()),
            ("d_zd", SiUnit::MetrePerSecondSquared.symbol()),
            ("s_d", SiUnit::Megapascal.symbol()),
            ("probability", "0–1"),
            ("measured_s", SiUnit::Second.symbol()),
            ("mean", SiUnit::MetrePerSecondSquared.symbol()),
        ]
        .into(),
    };
    a.out.write(a.format, &report)
}
