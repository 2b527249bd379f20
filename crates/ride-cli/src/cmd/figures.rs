//! `ride figures`: every figure of the paper (CSV, SVG), `summary.json` and `report.md`, or
//! `--check`, the drift check against committed copies.

use crate::output::{csv_text, json_text};
use crate::outputs::Outputs;
use anyhow::{Context, Result};
use ride_paper::{Fixtures, Summary, check::check, figures, report};
use std::path::PathBuf;

/// The flags of `ride figures`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The fixtures folder (vehicle files and Stevens ratings).
    #[arg(long, default_value = "fixtures")]
    fixtures: PathBuf,
    /// Output folder.
    #[arg(long = "out-dir", value_name = "DIR", default_value = "target/figures")]
    out: PathBuf,
    /// Retired: `--out` names a file in every command; this one writes a folder.
    #[arg(long = "out", hide = true, value_name = "DIR")]
    old_out: Option<PathBuf>,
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

/// Runs `ride figures`.
pub fn run(a: Args) -> Result<()> {
    if a.old_out.is_some() {
        return Err(crate::errors::usage(
            "--out",
            "`ride figures` writes a folder: use --out-dir DIR",
        ));
    }
    if !(a.tolerance.is_finite() && a.tolerance > 0.0) {
        return Err(crate::errors::usage(
            "--tolerance",
            format!("{}: expected a finite relative tolerance > 0", a.tolerance),
        ));
    }
    if !a.fixtures.join("stevens").is_dir() {
        return Err(crate::errors::usage(
            &format!("--fixtures {}", a.fixtures.display()),
            "no fixtures folder here (it holds vehicles/ and stevens/): run from the repository's \
             root or give --fixtures DIR",
        ));
    }
    let set = figures(&Fixtures::new(&a.fixtures), a.only.as_deref()).map_err(|e| match e {
        ride_paper::Error::UnknownFigure { .. } => crate::errors::usage("--only", e),
        other => other.into(),
    })?;
    if let Some(dir) = &a.check {
        check(&set.figures, dir, a.tolerance)?;
        eprintln!(
            "{} figures agree with {} to {} relative",
            set.figures.len(),
            dir.display(),
            a.tolerance
        );
        return Ok(());
    }
    // render everything first, then write: a failure leaves no partial set of new files
    let mut files: Vec<(PathBuf, String)> = vec![];
    for f in &set.figures {
        files.push((a.out.join(format!("{}.csv", f.id)), csv_text(&(&f.table).into())?));
        files.push((a.out.join(format!("{}.svg", f.id)), crate::plot::render(f)));
    }
    let summary_path = a.out.join("summary.json");
    let mut summary = Summary::default();
    if a.only.is_some() && summary_path.exists() {
        // keep the groups not recomputed; a summary that does not parse is an error, not a reset
        let text = std::fs::read_to_string(&summary_path)
            .with_context(|| format!("cannot read {}", summary_path.display()))?;
        summary = serde_json::from_str(&text).with_context(|| {
            format!(
                "{}: not a summary of `ride figures` (remove it or run without --only)",
                summary_path.display()
            )
        })?;
    }
    summary.update(set.summary.clone());
    files.push((summary_path, json_text(&summary)?));
    let report = report::markdown(&summary);
    files.push((a.out.join("report.md"), report.clone()));
    // every file of the set or none
    let mut o = Outputs::new();
    for (p, text) in &files {
        o.add(p, text.as_bytes())?;
    }
    o.commit()?;
    eprintln!("wrote {} files to {}", files.len(), a.out.display());
    print!("{report}");
    Ok(())
}
