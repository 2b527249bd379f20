//! The plot of `ride frf`: the drawn responses, one y axis per unit (at most two).

use super::frf::FrfReport;
use crate::errors::usage;
use crate::output::{Report, Rows};
use anyhow::Result;
use ride::table::{Figure, Plot, Scale, Series};
use ride::vehicle::Vehicle;

impl Report for FrfReport {
    fn rows(&self) -> Rows {
        Rows::from(&self.table())
    }
    fn figure(&self) -> Option<Figure> {
        // with --channels only they are drawn; one y axis per unit, the first on the left
        let drawn = &self.dofs[self.plot_from..];
        let units = plot_units(drawn.iter().map(|d| d.unit.as_str()));
        let series = drawn
            .iter()
            .map(|d| Series {
                right_axis: units.get(1) == Some(&d.unit.as_str()),
                ..Series::line(&format!("{}_mag", d.name), &format!("{} ({})", d.name, d.unit))
            })
            .collect();
        let plot = Plot::lines(
            "freq_hz",
            series,
            "Frequency (Hz)",
            axis_label(units.first().copied().unwrap_or("m/m")),
            if self.log_x { Scale::Log } else { Scale::Linear },
            Scale::Log,
        );
        Some(Figure {
            id: "frf".into(),
            title: format!("{}: response to {} input", self.name, self.input),
            table: self.table(),
            plot: match units.get(1) {
                Some(unit) => plot.with_right_axis(axis_label(unit)),
                None => plot,
            },
        })
    }
}

/// The distinct units of the plotted responses, in their order.
fn plot_units<'a>(units: impl Iterator<Item = &'a str>) -> Vec<&'a str> {
    let mut out: Vec<&str> = vec![];
    for u in units {
        if !out.contains(&u) {
            out.push(u);
        }
    }
    out
}

/// The y-axis label of responses in `unit` (per metre of road displacement).
fn axis_label(unit: &str) -> String {
    let what = match unit {
        "m/m" => "Translation",
        "rad/m" => "Rotation",
        "m/s²/m" => "Acceleration",
        "N/m" => "Force",
        _ => "Response",
    };
    format!("{what} per unit road displacement ({unit})")
}

/// Refuses, before any work, a `--plot` of channels in more than two units: the plot has a left
/// and a right y axis, and drawing N/m and m/s² per m against one would mislabel one of them.
pub(super) fn check_plot_units(v: &Vehicle, channels: &[String]) -> Result<()> {
    let all = v.channels()?;
    let units: Vec<String> = channels
        .iter()
        .filter_map(|n| all.iter().find(|c| &c.name == n).map(|c| format!("{}/m", c.unit)))
        .collect();
    let distinct = plot_units(units.iter().map(String::as_str));
    if distinct.len() > 2 {
        return Err(usage(
            "--plot",
            format!(
                "the channels {} are in {} units ({}): a plot has two y axes, so plot channels \
                 of at most two units at a time (the CSV and JSON hold them all)",
                channels.join(","),
                distinct.len(),
                distinct.join(", ")
            ),
        ));
    }
    Ok(())
}
