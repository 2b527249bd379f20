//! `ride fit-stevens`: Stevens power-law parameters per motion and frequency, with 95 %
//! intervals, from a ratings CSV.

use crate::args::OutArgs;
use crate::output::{ALL_FORMATS, Format, formats};
use crate::output::{Cell, Report, Rows};
use anyhow::Result;
use ride::table::{Figure, Plot, Scale, Series, Table};
use ride_psycho::stevens::{
    ChiSummary, IntervalMethod, Motion, PARAMS_COLUMNS, StevensFit, by_frequency, summarize,
};
use serde::Serialize;
use std::path::PathBuf;

/// The flags of `ride fit-stevens`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Ratings CSV with columns motion,freq_hz,accel,dci (any order, extra columns allowed).
    ratings: PathBuf,
    /// Output format: csv (the fitted-parameter file), json (with the χ statistics) or table.
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "csv")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

/// The result of `ride fit-stevens`.
#[derive(Debug, Serialize)]
struct FitReport {
    /// How the intervals were computed, and what that means.
    interval_method: &'static str,
    parameters: Vec<StevensFit>,
    summary: Vec<ChiSummary>,
}

impl Report for FitReport {
    fn rows(&self) -> Rows {
        // the parameter file's own columns, read back by `ride predict --stevens`
        let mut r = Rows::new(&PARAMS_COLUMNS);
        for f in &self.parameters {
            let mut row = vec![Cell::Text(f.motion.to_string())];
            row.extend(f.values().into_iter().map(Cell::Num));
            row.extend(f.labels().map(|l| Cell::Text(l.into())));
            r.rows.push(row);
        }
        r
    }
    fn figure(&self) -> Option<Figure> {
        Some(chi_figure(&self.parameters))
    }
}

/// χ with its 95 % interval: one series per motion when the motions share their frequencies
/// (the usual design), else one series of all fits.
fn chi_figure(fits: &[StevensFit]) -> Figure {
    let grid = by_frequency(fits);
    let motions: Vec<(usize, Motion)> = Motion::ALL
        .into_iter()
        .enumerate()
        .filter(|(k, _)| grid.rows.iter().any(|(_, r)| r[*k].is_some()))
        .collect();
    let (t, series) = if grid.is_complete() {
        let mut cols = vec!["freq_hz".to_string()];
        for (_, m) in &motions {
            cols.extend([m.to_string(), format!("{m}_err")]);
        }
        let mut t = Table::new(&cols.iter().map(String::as_str).collect::<Vec<_>>());
        for (f, row) in &grid.rows {
            let mut line = vec![*f];
            for (k, _) in &motions {
                let fit = row[*k].map_or((f64::NAN, f64::NAN), |x| {
                    (x.chi, 0.5 * (x.chi_ci95_hi - x.chi_ci95_lo))
                });
                line.extend([fit.0, fit.1]);
            }
            t.push(line);
        }
        let series = motions
            .iter()
            .map(|(_, m)| Series {
                error: Some(format!("{m}_err")),
                markers: true,
                ..Series::line(m.name(), &format!("{m} (95 % interval)"))
            })
            .collect();
        (t, series)
    } else {
        let mut t = Table::new(&["freq_hz", "chi"]);
        for f in fits {
            t.push(vec![f.freq_hz, f.chi]);
        }
        (t, vec![Series { markers: true, ..Series::line("chi", "χ, all motions") }])
    };
    Figure {
        id: "fit-stevens".into(),
        title: "Stevens exponent χ per frequency, 95 % intervals".into(),
        table: t,
        plot: Plot::lines(
            "freq_hz",
            series,
            "Frequency (Hz)",
            "Exponent χ",
            Scale::Linear,
            Scale::Linear,
        ),
    }
}

/// Runs `ride fit-stevens`.
pub fn run(a: Args) -> Result<()> {
    let fits = ride::perception::fit_file(&a.ratings)?;
    let summary = summarize(&fits);
    let interval_method = if fits
        .iter()
        .all(|f| f.ci_method == IntervalMethod::SubjectRandomIntercept)
    {
        "subject_random_intercept: a random intercept per subject (within-subject χ, t on N − G − 1 df; subject-level ln p, t on G − 1 df)"
    } else if fits.iter().all(|f| f.ci_method == IntervalMethod::Ols) {
        "ols: pooled least squares, the ratings treated as independent (no subject column)"
    } else {
        "mixed: see each fit's ci_method"
    };
    a.out.write(a.format, &FitReport { interval_method, parameters: fits, summary })
}
