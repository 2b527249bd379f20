//! `ride modes`: natural and damped frequencies, damping ratios and dominant DOFs.

use crate::args::OutArgs;
use crate::model_args::ModelArgs;
use crate::output::{ALL_FORMATS, Format, formats};
use crate::output::{Cell, Report, Rows};
use anyhow::Result;
use ride::table::{Figure, Plot, Scale, Series, Table};
use ride_model::{ModalAnalysis, RealRoot};
use serde::Serialize;
use std::collections::BTreeMap;

/// The flags of `ride modes`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    /// Write each mode's shape (normalised: its largest component is 1) per DOF instead of the
    /// mode table: CSV `mode,label,dof,magnitude,phase_deg`, or in the JSON.
    #[arg(long)]
    shapes: bool,
    /// Output format.
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "table")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

#[derive(Debug, Serialize)]
struct ModeOut {
    mode: usize,
    /// The dominant DOF, numbered when several modes share it: `wheel_rr (1)`, `wheel_rr (2)`.
    label: String,
    natural_freq_hz: f64,
    damped_freq_hz: f64,
    damping_ratio: f64,
    dominant_dof: String,
    energy_shares: BTreeMap<String, f64>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    shape: Vec<ShapeOut>,
}

/// One DOF's component of a mode shape.
#[derive(Debug, Serialize)]
struct ShapeOut {
    dof: String,
    magnitude: f64,
    phase_deg: f64,
}

/// The result of `ride modes`.
#[derive(Debug, Serialize)]
pub(crate) struct ModesReport {
    /// The vehicle's name, for the plot's title.
    #[serde(skip)]
    name: String,
    modes: Vec<ModeOut>,
    real_roots: Vec<RealRoot>,
    units: crate::output::Units,
    #[serde(skip)]
    shapes: bool,
}

impl ModesReport {
    fn new(name: String, m: &ModalAnalysis, shapes: bool) -> Self {
        let count = |d: &str| m.modes.iter().filter(|x| x.dominant_dof == d).count();
        let mut seen: BTreeMap<String, usize> = BTreeMap::new();
        let modes = m
            .modes
            .iter()
            .enumerate()
            .map(|(i, md)| ModeOut {
                mode: i + 1,
                label: if count(&md.dominant_dof) > 1 {
                    let k = seen.entry(md.dominant_dof.clone()).or_insert(0);
                    *k += 1;
                    format!("{} ({k})", md.dominant_dof)
                } else {
                    md.dominant_dof.clone()
                },
                shape: if shapes {
                    m.massed_dofs
                        .iter()
                        .zip(&md.shape)
                        .map(|(d, z)| ShapeOut {
                            dof: d.clone(),
                            magnitude: z.norm(),
                            phase_deg: z.arg().to_degrees(),
                        })
                        .collect()
                } else {
                    vec![]
                },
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
        let units = crate::output::units(&[
            ("natural_freq_hz", "Hz"),
            ("damped_freq_hz", "Hz"),
            ("damping_ratio", "1"),
            ("energy_shares", "1 (kinetic-energy fraction per DOF, summing to 1)"),
            ("shape.magnitude", "1 (largest component = 1; m and rad mixed as the DOFs are)"),
            ("shape.phase_deg", "deg, relative to the largest component"),
            ("real_roots.eigenvalue", "1/s"),
            ("real_roots.time_constant_s", "s"),
        ]);
        Self { name, modes, real_roots, units, shapes }
    }
}

impl Report for ModesReport {
    fn rows(&self) -> Rows {
        if self.shapes {
            let mut r = Rows::new(&["mode", "label", "dof", "magnitude", "phase_deg"]);
            for m in &self.modes {
                for c in &m.shape {
                    r.rows.push(vec![
                        Cell::Num(m.mode as f64),
                        Cell::Text(m.label.clone()),
                        Cell::Text(c.dof.clone()),
                        Cell::Num(c.magnitude),
                        Cell::Num(c.phase_deg),
                    ]);
                }
            }
            return r;
        }
        let mut r = Rows::new(&[
            "mode",
            "natural_freq_hz",
            "damped_freq_hz",
            "damping_ratio",
            "dominant_dof",
            "label",
        ]);
        for m in &self.modes {
            r.rows.push(vec![
                Cell::Num(m.mode as f64),
                Cell::Num(m.natural_freq_hz),
                Cell::Num(m.damped_freq_hz),
                Cell::Num(m.damping_ratio),
                Cell::Text(m.dominant_dof.clone()),
                Cell::Text(m.label.clone()),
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
            title: format!("{}: modes (first-order form)", self.name),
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
    a.out.write(a.format, &answer(&a.model.load()?, a.shapes)?)
}

/// The modes of `m`, with their shapes if `shapes`.
pub(crate) fn answer(m: &crate::model_args::Model, shapes: bool) -> Result<ModesReport> {
    let v = m.linear_vehicle()?;
    let modes = ride::modes::vehicle_modes(&v)?;
    Ok(ModesReport::new(m.doc.display_name(), &modes, shapes))
}

#[cfg(test)]
mod tests {
    use super::*;
    use ride_model::Mode;

    #[test]
    fn modes_sharing_a_dominant_dof_get_numbered_labels() {
        let mode = |f: f64, d: &str| Mode {
            natural_freq_hz: f,
            damped_freq_hz: f,
            damping_ratio: 0.1,
            dominant_dof: d.into(),
            energy_shares: vec![1.0],
            shape: vec![ride_model::C64::new(1.0, 0.0)],
        };
        let m = ModalAnalysis {
            massed_dofs: vec!["wheel_rr".into()],
            modes: vec![mode(14.0, "wheel_rr"), mode(15.0, "wheel_rr"), mode(2.0, "body")],
            real_roots: vec![],
        };
        let r = ModesReport::new("x".into(), &m, false);
        let labels: Vec<&str> = r.modes.iter().map(|m| m.label.as_str()).collect();
        assert_eq!(labels, ["wheel_rr (1)", "wheel_rr (2)", "body"]);
    }
}
