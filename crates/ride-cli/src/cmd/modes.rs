//! `ride modes`: natural and damped frequencies, damping ratios and dominant DOFs.

use crate::cli::{ALL_FORMATS, Format, ModelArgs, OutArgs, formats};
use crate::output::{Cell, Report, Rows};
use anyhow::Result;
use ride::table::{Figure, Plot, Scale, Series, Table};
use ride_model::{ModalAnalysis, RealRoot};
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// The flags of `ride modes`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    /// Output format.
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "table")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Debug, Serialize)]
struct ModeOut {
    mode: usize,
    natural_freq_hz: f64,
    damped_freq_hz: f64,
    damping_ratio: f64,
    dominant_dof: String,
    energy_shares: BTreeMap<String, f64>,
}

/// The result of `ride modes`.
#[derive(Debug, Serialize)]
struct ModesReport {
    #[serde(skip)]
    model: PathBuf,
    modes: Vec<ModeOut>,
    real_roots: Vec<RealRoot>,
}

impl ModesReport {
    fn new(model: PathBuf, m: &ModalAnalysis) -> Self {
        let modes = m
            .modes
            .iter()
            .enumerate()
            .map(|(i, md)| ModeOut {
                mode: i + 1,
                natural_freq_hz: md.natural_freq_hz,
                damped_freq_hz: md.damped_freq_hz,
                damping_ratio: md.damping_ratio,
                dominant_dof: md.dominant_dof.clone(),
                energy_shares: m
                    .massed_dofs
                    .iter()
                    .cloned()
                    .zip(md.energy_shares.iter().copied())
                    .collect(),
            })
            .collect();
        let real_roots = m.real_roots.clone();
        Self { model, modes, real_roots }
    }
}

impl Report for ModesReport {
    fn rows(&self) -> Rows {
        let mut r = Rows::new(&[
            "mode",
            "natural_freq_hz",
            "damped_freq_hz",
            "damping_ratio",
            "dominant_dof",
        ]);
        for m in &self.modes {
            r.rows.push(vec![
                Cell::Num(m.mode as f64),
                Cell::Num(m.natural_freq_hz),
                Cell::Num(m.damped_freq_hz),
                Cell::Num(m.damping_ratio),
                Cell::Text(m.dominant_dof.clone()),
            ]);
        }
        r
    }
    fn notes(&self) -> Vec<String> {
        if self.real_roots.is_empty() {
            return vec![];
        }
        let mut n = vec![String::new(), "real roots (non-oscillatory):".to_string()];
        for r in &self.real_roots {
            n.push(format!(
                "  λ = {:>10.4} 1/s   τ = {:.5} s   {}",
                r.eigenvalue, r.time_constant_s, r.dominant_dof
            ));
        }
        n
    }
    fn figure(&self) -> Option<Figure> {
        let mut t = Table::new(&["natural_freq_hz", "damping_ratio"]);
        for m in &self.modes {
            t.push(vec![m.natural_freq_hz, m.damping_ratio]);
        }
        Some(Figure {
            id: "modes".into(),
            title: format!("{}: modes (first-order form)", self.model.display()),
            table: t,
            plot: Plot::lines(
                "natural_freq_hz",
                vec![Series {
                    markers: true,
                    ..Series::line("damping_ratio", "oscillatory modes")
                }],
                "Undamped natural frequency (Hz)",
                "Damping ratio",
                Scale::Linear,
                Scale::Linear,
            ),
        })
    }
}

/// Runs `ride modes`.
pub fn run(a: Args) -> Result<()> {
    let v = a.model.doc()?.build()?;
    let m = ride::modes::vehicle_modes(&v)?;
    a.out.write(a.format, &ModesReport::new(a.model.model.clone(), &m))
}
