//! `ride decompose`: heave, pitch, roll and the warp residual of four wheel inputs (eq. 10).

use crate::args::OutArgs;
use crate::errors::usage;
use crate::output::{ALL_FORMATS, Format, formats};
use crate::output::{Report, Rows};
use anyhow::Result;
use ride::table::{Figure, Plot, Scale, Series, Table};
use ride_road::wheel_map::WheelMap;
use serde::Serialize;
use std::collections::BTreeMap;

/// The flags of `ride decompose`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Track a, m.
    #[arg(long)]
    track: f64,
    /// Wheelbase b, m.
    #[arg(long)]
    wheelbase: f64,
    /// Wheel displacements x1 x2 x3 x4 (front-left, rear-left, rear-right, front-right), m.
    #[arg(num_args = 4, required = true, allow_negative_numbers = true)]
    wheels: Vec<f64>,
    /// Output format.
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "json")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

/// The result of `ride decompose`.
#[derive(Debug, Serialize)]
struct DecomposeReport {
    heave: f64,
    pitch: f64,
    roll: f64,
    residual: [f64; 4],
    residual_norm: f64,
    units: BTreeMap<&'static str, &'static str>,
    #[serde(skip)]
    wheels: [f64; 4],
    #[serde(skip)]
    composed: [f64; 4],
}

impl Report for DecomposeReport {
    fn rows(&self) -> Rows {
        let cols = [
            "heave",
            "pitch",
            "roll",
            "residual_fl",
            "residual_rl",
            "residual_rr",
            "residual_fr",
            "residual_norm",
        ];
        let mut t = Table::new(&cols);
        let r = self.residual;
        t.push(vec![self.heave, self.pitch, self.roll, r[0], r[1], r[2], r[3], self.residual_norm]);
        Rows::from(&t)
    }
    fn figure(&self) -> Option<Figure> {
        let mut t = Table::new(&["wheel", "input", "heave_pitch_roll", "residual"]);
        for w in 0..4 {
            t.push(vec![(w + 1) as f64, self.wheels[w], self.composed[w], self.residual[w]]);
        }
        Some(Figure {
            id: "decompose".into(),
            title:
                "Wheel inputs (1 FL, 2 RL, 3 RR, 4 FR): heave + pitch + roll and the warp residual"
                    .into(),
            table: t,
            plot: Plot::lines(
                "wheel",
                [
                    ("input", "input (the wheel displacements given)"),
                    ("heave_pitch_roll", "heave + pitch + roll (A·A⁺·input)"),
                    ("residual", "warp residual (input − heave − pitch − roll)"),
                ]
                .iter()
                .map(|(c, l)| Series { markers: true, ..Series::line(c, l) })
                .collect(),
                "Wheel",
                "Displacement (m)",
                Scale::Linear,
                Scale::Linear,
            )
            .with_x_ticks(
                ["FL", "RL", "RR", "FR"]
                    .iter()
                    .enumerate()
                    .map(|(i, w)| ((i + 1) as f64, format!("{} {w}", i + 1)))
                    .collect(),
            ),
        })
    }
}

/// Runs `ride decompose`.
pub fn run(a: Args) -> Result<()> {
    let map = WheelMap::new(a.track, a.wheelbase).map_err(|e| usage("--track, --wheelbase", e))?;
    if let Some(x) = a.wheels.iter().find(|x| !x.is_finite()) {
        return Err(usage("wheel input", format!("{x}: expected finite displacements in m")));
    }
    let wheels = [a.wheels[0], a.wheels[1], a.wheels[2], a.wheels[3]];
    let d = map.decompose(wheels);
    let report = DecomposeReport {
        heave: d.heave,
        pitch: d.pitch,
        roll: d.roll,
        residual: d.residual,
        residual_norm: d.residual_norm,
        units: [("heave", "m"), ("pitch", "rad"), ("roll", "rad"), ("residual", "m")].into(),
        wheels,
        composed: map.compose(d.heave, d.pitch, d.roll),
    };
    a.out.write(a.format, &report)
}
