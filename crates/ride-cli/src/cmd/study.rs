//! `ride study`: a study file of variants (named, swept or full-factorial) or of tolerance
//! samples, run in parallel, whole or as one shard, and compared; `ride study merge` puts the
//! shards back together.

use crate::args::OutArgs;
use crate::errors::usage;
use crate::output::{ALL_FORMATS, Format, formats};
use crate::output::{Cell, Report, Rows, json_text};
use crate::outputs::Outputs;
use anyhow::Result;
use ride::study::{Shard, Study, StudyOutput, Summary, VariantResult};
use ride::table::{Figure, Plot, Scale, Series, Table};
use serde::Serialize;
use std::path::PathBuf;

/// The flags of `ride study`.
#[derive(Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct Args {
    #[command(subcommand)]
    merge: Option<Merge>,
    /// The study file (TOML); its format is in docs/model.md ("Study files"), with examples in
    /// fixtures/studies/.
    #[arg(required = true)]
    study: Option<PathBuf>,
    /// Compute only the K-th of N disjoint slices of the variants or samples, and write it to
    /// `--out` as a shard file (JSON) for `ride study merge`. Any scheduler can run the N
    /// shards: Slurm array jobs, Kubernetes jobs, GNU parallel (docs/scaling.md).
    #[arg(long, value_name = "K/N")]
    shard: Option<Shard>,
    #[command(flatten)]
    write: WriteArgs,
}

/// The outputs of a complete study, whether run whole or merged.
#[derive(Debug, clap::Args)]
pub struct WriteArgs {
    /// Write the per-variant summary (JSON) to this file instead of stdout; stdout then carries
    /// the results unless `--out` names their file.
    #[arg(long, value_name = "FILE.json")]
    summary: Option<PathBuf>,
    /// Output format of the results: per frequency and variant, or per sample for a tolerance
    /// study.
    #[arg(long, value_parser = formats(ALL_FORMATS))]
    format: Option<Format>,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Debug, clap::Subcommand)]
enum Merge {
    /// Merge the shard files of one study (`ride study FILE --shard K/N --out SHARD.json`, in
    /// any order) into the outputs one unsharded run writes, byte for byte.
    Merge(MergeArgs),
}

/// The flags of `ride study merge`.
#[derive(Debug, clap::Args)]
struct MergeArgs {
    /// The results file, as `ride study FILE --out OUT` writes it (`-`: stdout).
    #[arg(value_name = "OUT")]
    results: PathBuf,
    /// The shard files, every one of 1/N … N/N once.
    #[arg(value_name = "SHARD.json", required = true)]
    shards: Vec<PathBuf>,
    /// Write the per-variant summary (JSON) to this file.
    #[arg(long, value_name = "FILE.json")]
    summary: Option<PathBuf>,
    /// Output format of the results.
    #[arg(long, value_parser = formats(ALL_FORMATS))]
    format: Option<Format>,
    /// Also draw the result as an SVG plot.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
}

/// The per-frequency results of every variant.
#[derive(Debug, Serialize)]
struct StudyReport {
    #[serde(flatten)]
    summary: Summary,
    #[serde(skip)]
    results: Vec<VariantResult>,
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
        let s = &self.summary;
        if self.results.len() > super::study_plot::MANY {
            let title = format!("{} ({} input)", crate::paths::stem(&s.study), s.input);
            return Some(super::study_plot::summary_figure(title, &self.results));
        }
        let cols: Vec<&str> = std::iter::once("freq_hz")
            .chain(self.results.iter().map(|r| r.name.as_str()))
            .collect();
        let mut t = Table::new(&cols);
        let freqs = self.results.first().map_or(&[][..], |r| &r.curve.points[..]);
        for (k, p) in freqs.iter().enumerate() {
            t.push(
                std::iter::once(p.freq_hz)
                    .chain(self.results.iter().map(|r| r.curve.points[k].dci.raw))
                    .collect(),
            );
        }
        Some(Figure {
            id: "study".into(),
            title: format!(
                "{}: predicted DCI per variant ({} input)",
                crate::paths::stem(&s.study),
                s.input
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

/// Runs `ride study` or `ride study merge`.
pub fn run(a: Args) -> Result<()> {
    let path = match (a.merge, a.study) {
        (Some(Merge::Merge(m)), _) => return merge(m),
        (None, Some(p)) => p,
        (None, None) => return Err(usage("study", "give the study file")),
    };
    let path = &path;
    a.write.out.check_plot_name()?;
    if a.shard.is_some() {
        check_shard_flags(&a.write)?;
    }
    let st = Study::read(path)?;
    let evaluations = st.evaluations();
    crate::args::check_work(
        &path.display().to_string(),
        evaluations,
        st.settings.grid.freqs().len(),
    )?;
    let shard = a.shard.unwrap_or(Shard::WHOLE);
    let count =
        shard.range(evaluations).len() + usize::from(st.monte_carlo.is_some() && shard.index == 1);
    let unit = if st.monte_carlo.is_some() { "samples" } else { "variants" };
    let bar = crate::progress::Progress::new("study", count, unit);
    let output = st.run(shard, &|| bar.tick())?;
    bar.finish();
    if a.shard.is_some() {
        let mut o = Outputs::new();
        o.add_text(a.write.out.output.as_deref(), &json_text(&output)?)?;
        return o.commit();
    }
    write(output, &a.write.summary, a.write.format, &a.write.out)
}

/// A shard writes one file, its shard file, to `--out`: every other output waits for the merge.
fn check_shard_flags(w: &WriteArgs) -> Result<()> {
    let refuse = |flag: &str| {
        Err(usage(
            flag,
            "a shard writes only its shard file (--out); give it to `ride study merge`",
        ))
    };
    if w.summary.is_some() {
        return refuse("--summary");
    }
    if w.out.plot.is_some() {
        return refuse("--plot");
    }
    if w.format.is_some_and(|f| f != Format::Json) {
        return refuse("--format");
    }
    if w.out.output.is_none() {
        return Err(usage("--shard", "give the shard file's name with --out FILE.json"));
    }
    Ok(())
}

/// Runs `ride study merge`.
fn merge(m: MergeArgs) -> Result<()> {
    let out = OutArgs { output: Some(m.results), plot: m.plot, log_x: false, log_y: false };
    out.check_plot_name()?;
    let mut parts = vec![];
    for p in &m.shards {
        let text = std::fs::read_to_string(p)
            .map_err(|e| anyhow::anyhow!("{}: cannot read the shard file: {e}", p.display()))?;
        let part: StudyOutput = serde_json::from_str(&text).map_err(|e| {
            anyhow::anyhow!("{}: not a shard file of `ride study --shard`: {e}", p.display())
        })?;
        parts.push((p.clone(), part));
    }
    write(ride::study::merge(parts)?, &m.summary, m.format, &out)
}

/// Writes a complete study's outputs: the summary (stdout unless `--summary` names a file) and
/// the results (to `--out`, or to stdout when the summary went to its file), all committed
/// together.
fn write(
    output: StudyOutput,
    summary: &Option<PathBuf>,
    format: Option<Format>,
    out: &OutArgs,
) -> Result<()> {
    let format = format.unwrap_or(Format::Csv);
    let mut o = Outputs::new();
    let s = output.summary();
    o.add_text(summary.as_deref(), &json_text(&s)?)?;
    let results_out = out.output.is_some() || summary.is_some();
    let mc = output.info.monte_carlo.is_some();
    if mc {
        let report = super::study_samples::SampleReport::new(s, output.samples);
        stage(&mut o, out, format, &report, results_out)?;
    } else {
        let report = StudyReport { summary: s, results: output.variants };
        stage(&mut o, out, format, &report, results_out)?;
    }
    o.commit()?;
    if !results_out {
        let what = if mc { "per-sample" } else { "per-frequency" };
        eprintln!("{what} results not written: give --out FILE (or --summary FILE)");
    }
    Ok(())
}

/// Stages the plot, and the results when they have somewhere to go.
fn stage(
    o: &mut Outputs,
    out: &OutArgs,
    format: Format,
    report: &impl Report,
    results: bool,
) -> Result<()> {
    if results { out.stage(o, format, report) } else { out.stage_plot(o, report) }
}
