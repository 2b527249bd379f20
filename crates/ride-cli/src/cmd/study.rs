//! `ride study`: a study file of variants (named, swept or full-factorial), run in parallel and
//! compared.

use crate::cli::{ALL_FORMATS, Format, OutArgs, formats};
use crate::output::{Cell, Report, Rows, json_text};
use crate::outputs::Outputs;
use anyhow::Result;
use ride::study::{Study, VariantResult};
use ride::table::{Figure, Plot, Scale, Series, Table};
use serde::Serialize;
use std::path::PathBuf;

/// The flags of `ride study`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The study file (TOML); its format is in docs/model.md ("Study files"), with examples in
    /// fixtures/studies/.
    study: PathBuf,
    /// Write the per-variant summary (JSON) to this file instead of stdout; stdout then carries
    /// the per-frequency results unless `--out` names their file.
    #[arg(long, value_name = "FILE.json")]
    summary: Option<PathBuf>,
    /// Output format of the per-frequency results.
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "csv")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Debug, Serialize)]
struct VariantOut {
    name: String,
    overrides: Vec<String>,
    peak_dci: f64,
    mean_dci: f64,
    better_than_baseline_hz: Vec<[f64; 2]>,
    #[serde(skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    metrics: std::collections::BTreeMap<String, f64>,
}

/// The per-variant summary of a study.
#[derive(Debug, Serialize)]
struct Summary {
    study: PathBuf,
    input: String,
    stevens: PathBuf,
    variants: Vec<VariantOut>,
    units: crate::output::Units,
}

/// The per-frequency results of every variant.
#[derive(Debug, Serialize)]
struct StudyReport {
    #[serde(flatten)]
    summary: Summary,
    #[serde(skip)]
    results: Vec<VariantResult>,
    #[serde(skip)]
    freqs: Vec<f64>,
}

impl Report for StudyReport {
    fn rows(&self) -> Rows {
        let mut r = Rows::new(&[
            "variant",
            "freq_hz",
            "accel",
            "accel_rms",
            "accel_w",
            "dci",
            "dci_rounded",
            "flags",
        ]);
        for v in &self.results {
            for p in &v.curve.points {
                r.rows.push(vec![
                    Cell::Text(v.name.clone()),
                    Cell::Num(p.freq_hz),
                    Cell::Num(p.accel),
                    Cell::Num(p.accel_rms),
                    Cell::Num(p.accel_w),
                    Cell::Num(p.dci.raw),
                    Cell::Num(p.dci.rounded),
                    Cell::Text(p.dci.flags.to_text()),
                ]);
            }
        }
        r
    }
    fn figure(&self) -> Option<Figure> {
        if self.results.len() > super::study_plot::MANY {
            let title = format!("{} ({} input)", self.summary.study.display(), self.summary.input);
            return Some(super::study_plot::summary_figure(title, &self.results));
        }
        let cols: Vec<&str> = std::iter::once("freq_hz")
            .chain(self.results.iter().map(|r| r.name.as_str()))
            .collect();
        let mut t = Table::new(&cols);
        for (k, f) in self.freqs.iter().enumerate() {
            t.push(
                std::iter::once(*f)
                    .chain(self.results.iter().map(|r| r.curve.points[k].dci.raw))
                    .collect(),
            );
        }
        Some(Figure {
            id: "study".into(),
            title: format!(
                "{}: predicted DCI per variant ({} input)",
                self.summary.study.display(),
                self.summary.input
            ),
            table: t,
            plot: Plot::lines(
                "freq_hz",
                self.results.iter().map(|r| Series::line(&r.name, &r.name)).collect(),
                "Frequency (Hz)",
                "DCI (raw)",
                Scale::Linear,
                Scale::Linear,
            ),
        })
    }
}

/// Runs `ride study`.
pub fn run(a: Args) -> Result<()> {
    let st = Study::read(&a.study)?;
    crate::cli::check_work(
        &a.study.display().to_string(),
        st.variants.len(),
        st.settings.grid.freqs().len(),
    )?;
    let bar = crate::progress::Progress::new("study", st.variants.len(), "variants");
    let results = st.run(&|| bar.tick())?;
    bar.finish();
    let mut units = crate::output::units(&[
        ("peak_dci", crate::output::DCI_SCALE),
        ("mean_dci", crate::output::DCI_SCALE),
        ("better_than_baseline_hz", "Hz"),
        ("overrides", crate::output::KEY_UNIT),
    ]);
    for m in results.iter().flat_map(|r| r.metrics.keys()) {
        let unit = ride::metrics::unit_of(m).unwrap_or("see docs/model.md");
        units.insert(format!("metrics.{m}"), unit.into());
    }
    let summary = Summary {
        units,
        study: a.study.clone(),
        input: st.input.to_string(),
        stevens: st.stevens_path.clone(),
        variants: results
            .iter()
            .map(|r| VariantOut {
                name: r.name.clone(),
                overrides: r.overrides.clone(),
                peak_dci: r.peak_dci,
                mean_dci: r.mean_dci,
                better_than_baseline_hz: r.better_than_baseline_hz.clone(),
                metrics: r.metrics.clone(),
            })
            .collect(),
    };
    let summary_text = json_text(&summary)?;
    let report = StudyReport { summary, results, freqs: st.settings.grid.freqs().to_vec() };
    // two outputs, one stdout: the summary takes it unless --summary names a file; the
    // per-frequency results take --out, or stdout when the summary went to its file. All are
    // committed together.
    let mut o = Outputs::new();
    o.add_text(a.summary.as_deref(), &summary_text)?;
    if a.out.output.is_none() && a.summary.is_none() {
        a.out.stage_plot(&mut o, &report)?;
        o.commit()?;
        eprintln!("per-frequency results not written: give --out FILE (or --summary FILE)");
        return Ok(());
    }
    a.out.stage(&mut o, a.format, &report)?;
    o.commit()
}
