//! `ride simulate --plot`: a decimated copy of the run, drawn as stacked panels of the seat and
//! body acceleration, the suspension travel and the tyre force of every corner, over the whole
//! run or over `--window T0:T1`.

use crate::errors::usage;
use anyhow::Result;
use ride::table::{Figure, Panel, Plot, Scale, Series, Table};
use ride_model::Quantity;

/// The most rows the plot keeps: the renderer reduces them to what a screen shows anyway.
const ROWS: usize = 10_000;

/// The panels, top first: their quantities and y-axis labels.
const PANELS: [(&[Quantity], &str); 3] = [
    (&[Quantity::SeatAccel, Quantity::BodyAccel], "Acceleration (m/s²)"),
    (&[Quantity::SuspensionTravel], "Suspension travel (m)"),
    (&[Quantity::TyreForce], "Tyre force, dynamic (N)"),
];

/// `--window T0:T1`, s: the plot's time range, 0 ≤ T0 < T1.
///
/// # Errors
/// A usage error naming the flag for another form.
pub(super) fn parse_window(spec: &str) -> Result<(f64, f64)> {
    let bad = || usage("--window", format!("`{spec}`: expected T0:T1 in s, 0 ≤ T0 < T1"));
    let (a, b) = spec.split_once(':').ok_or_else(bad)?;
    let (t0, t1): (f64, f64) =
        (a.trim().parse().map_err(|_| bad())?, b.trim().parse().map_err(|_| bad())?);
    if !(t0.is_finite() && t1.is_finite() && t0 >= 0.0 && t0 < t1) {
        return Err(bad());
    }
    Ok((t0, t1))
}

/// The plotted copy of a run: every `every`-th sample within the window.
pub(super) struct Decimated {
    table: Table,
    every: usize,
    window: (f64, f64),
    /// The plotted channels' indices in the run's channels, in the table's column order.
    columns: Vec<usize>,
    /// Each panel's columns (names) and y label.
    panels: Vec<(Vec<String>, &'static str)>,
}

impl Decimated {
    /// The plot of `run` over `window` (the whole run when `None`).
    pub(super) fn new(run: &ride::simulate::Run<'_>, window: Option<(f64, f64)>) -> Self {
        let window = window.unwrap_or((0.0, f64::INFINITY));
        let (mut names, mut columns, mut panels) = (vec!["time_s".to_string()], vec![], vec![]);
        for (quantities, label) in PANELS {
            let mine: Vec<String> = run
                .channels()
                .iter()
                .enumerate()
                .filter(|(_, c)| quantities.contains(&c.quantity))
                .map(|(i, c)| {
                    columns.push(i);
                    c.name.clone()
                })
                .collect();
            if !mine.is_empty() {
                names.extend(mine.iter().cloned());
                panels.push((mine, label));
            }
        }
        let span = (window.1.min(run.steps() as f64 * run.dt()) - window.0).max(0.0);
        let in_window = ((span / run.dt()).ceil() as usize).min(run.steps());
        Self {
            table: Table::new(&names.iter().map(String::as_str).collect::<Vec<_>>()),
            every: in_window.div_ceil(ROWS).max(1),
            window,
            columns,
            panels,
        }
    }

    /// Keeps sample `k` at time `t` (the run's channel values `c`) if it is plotted.
    pub(super) fn push(&mut self, k: usize, t: f64, c: &[f64]) {
        if t >= self.window.0 && t <= self.window.1 && k.is_multiple_of(self.every) {
            let mut row = Vec::with_capacity(self.columns.len() + 1);
            row.push(t);
            row.extend(self.columns.iter().map(|i| c[*i]));
            self.table.push(row);
        }
    }

    /// The figure, titled with the vehicle's name.
    pub(super) fn figure(self, name: &str) -> Figure {
        let panels = self
            .panels
            .iter()
            .map(|(columns, label)| Panel {
                series: columns.iter().map(|c| Series::line(c, c)).collect(),
                y_label: (*label).to_string(),
                y_scale: Scale::Linear,
            })
            .collect();
        let window = match self.window {
            (t0, t1) if t1.is_finite() => format!(", {t0}–{t1} s"),
            _ => String::new(),
        };
        Figure {
            id: "simulate".into(),
            title: format!("{name}: acceleration, suspension travel and tyre force{window}"),
            table: self.table,
            plot: Plot::Panels { x: "time_s".into(), x_label: "Time (s)".into(), panels },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::parse_window;

    #[test]
    fn a_window_is_two_times_in_order() {
        assert_eq!(parse_window("1.5:3").unwrap(), (1.5, 3.0));
        for bad in ["3:1", "1", "-1:2", "a:2", "1:inf", "2:2"] {
            assert!(parse_window(bad).is_err(), "{bad}");
        }
    }
}
