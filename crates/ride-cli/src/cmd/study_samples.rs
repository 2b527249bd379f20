//! The results of a tolerance study: one row per sample (its key values and metrics), and the
//! histograms of its metrics.

use crate::output::{Cell, Report, Rows};
use ride::study::SampleResult;
use ride::study::Summary;
use ride::table::{Figure, Plot, Scale, Series, Table};
use serde::Serialize;

/// Histogram bins per metric.
const BINS: usize = 30;

/// A tolerance study's samples beside its summary.
#[derive(Debug, Serialize)]
pub(super) struct SampleReport {
    #[serde(flatten)]
    summary: Summary,
    samples: Vec<SampleResult>,
}

impl SampleReport {
    pub(super) fn new(summary: Summary, samples: Vec<SampleResult>) -> Self {
        Self { summary, samples }
    }

    fn keys(&self) -> Vec<String> {
        let mc = self.summary.monte_carlo.as_ref();
        mc.map(|m| m.plan.tolerances.iter().map(|t| t.key.clone()).collect()).unwrap_or_default()
    }

    fn metric_names(&self) -> Vec<String> {
        self.samples.first().map(|s| s.metrics.keys().cloned().collect()).unwrap_or_default()
    }

    /// Each metric's nominal value: the baseline's.
    fn nominal(&self, metric: &str) -> Option<f64> {
        let b = self.summary.variants.first()?;
        match metric {
            "peak_dci" => Some(b.peak_dci),
            "mean_dci" => Some(b.mean_dci),
            m => b.metrics.get(m).copied(),
        }
    }
}

impl Report for SampleReport {
    fn rows(&self) -> Rows {
        let names = self.metric_names();
        let mut cols = vec!["sample".to_string()];
        cols.extend(self.keys());
        cols.extend(names.iter().cloned());
        let cols: Vec<&str> = cols.iter().map(String::as_str).collect();
        let mut r = Rows::new(&cols);
        for s in &self.samples {
            let mut row = vec![Cell::Num(s.index as f64)];
            row.extend(s.values.iter().map(|v| Cell::Num(*v)));
            row.extend(names.iter().map(|m| Cell::Num(s.metrics[m])));
            r.rows.push(row);
        }
        r
    }

    /// Each metric's histogram (as a frequency polygon) of its deviation from the baseline's
    /// value, in %, on one set of axes.
    fn figure(&self) -> Option<Figure> {
        let plotted: Vec<(String, f64)> = self
            .metric_names()
            .into_iter()
            .filter_map(|m| self.nominal(&m).filter(|v| *v != 0.0).map(|v| (m, v)))
            .collect();
        let dev = |s: &SampleResult, (m, v): &(String, f64)| 100.0 * (s.metrics[m] / v - 1.0);
        let all = || self.samples.iter().flat_map(|s| plotted.iter().map(move |p| dev(s, p)));
        let lo = all().fold(f64::INFINITY, f64::min);
        let hi = all().fold(f64::NEG_INFINITY, f64::max);
        if plotted.is_empty() || !(lo.is_finite() && hi.is_finite()) {
            return None;
        }
        let width = if hi > lo { (hi - lo) / BINS as f64 } else { 1.0 };
        let mut counts = vec![vec![0usize; BINS]; plotted.len()];
        for s in &self.samples {
            for (c, p) in counts.iter_mut().zip(&plotted) {
                let b = ((dev(s, p) - lo) / width).floor() as usize;
                c[b.min(BINS - 1)] += 1;
            }
        }
        let mut cols = vec!["deviation_pct".to_string()];
        cols.extend(plotted.iter().map(|(m, _)| m.clone()));
        let mut t = Table::new(&cols.iter().map(String::as_str).collect::<Vec<_>>());
        let n = self.samples.len() as f64;
        for b in 0..BINS {
            let mut row = vec![lo + (b as f64 + 0.5) * width];
            row.extend(counts.iter().map(|c| 100.0 * c[b] as f64 / n));
            t.push(row);
        }
        let samples = self.samples.len();
        Some(Figure {
            id: "study_histograms".into(),
            title: format!("{}: {samples} samples", crate::paths::stem(&self.summary.study)),
            table: t,
            plot: Plot::lines(
                "deviation_pct",
                plotted.iter().map(|(m, _)| Series::line(m, m)).collect(),
                "Deviation from the baseline's value (%)",
                "Share of samples per bin (%)",
                Scale::Linear,
                Scale::Linear,
            ),
        })
    }
}
