//! The reproduction of *Predictive vehicle ride discomfort model based on in-situ Stevens power
//! law parameters*: the data behind every figure, computed by the toolkit's library crates from
//! the fixtures, a typed [`Summary`] of the headline numbers, the report of the paper's numbers
//! beside ours ([`report`]), and the check of recomputed figures against committed ones
//! ([`check`]).
//!
//! | Module | Figures |
//! |---|---|
//! | [`stevens`] | 4, 5: the Stevens exponent and constant per frequency (SYNTHETIC ratings) |
//! | [`quarter_car`] | 6, 7: Kelvin-Voigt against Maxwell corners, optimal damping |
//! | [`full_vehicle`] | 8–10: body and seat-occupant transmissibilities; Table 3: modes |
//! | [`prediction`] | 11–13: seat acceleration and predicted DCI; `iso2631`: Stevens beside ISO 2631-1 |
//! | [`road`] | `roadC`: an ISO 8608 class C road (beyond the paper) |
//! | [`readings`] | no figure: the readings of the paper a careful reader would give beside ours |
//!
//! Each figure is a [`ride::table::Figure`]: a table and a plot description, which `ride-cli`
//! renders. This crate reads the fixtures (and, for [`check`], the committed figure files); it
//! never writes a file.
//!
//! # Example
//! ```no_run
//! use ride_paper::{Fixtures, figures, report};
//! let set = figures(&Fixtures::new("fixtures".as_ref()), Some("table3"))?;
//! println!("{}", report::markdown(&set.summary));
//! # Ok::<(), ride_paper::Error>(())
//! ```
#![warn(rustdoc::broken_intra_doc_links)]

pub mod check;
pub mod full_vehicle;
pub mod prediction;
pub mod quarter_car;
pub mod readings;
pub mod report;
pub mod road;
pub mod stevens;
mod summary;

pub use summary::Summary;

use ride::grid::{FrequencyGrid, Spacing};
use ride::response::Frf;
use ride::table::{Figure, Plot, Scale, Series};
use ride::vehicle::VehicleDoc;
use ride_model::C64;
use std::path::{Path, PathBuf};

/// What can go wrong while reproducing the paper.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An orchestration-level error (a fixture that cannot be read or built, a solve).
    #[error(transparent)]
    Ride(#[from] ride::Error),
    /// A model-level error.
    #[error(transparent)]
    Model(#[from] ride_model::ModelError),
    /// A perception-level error.
    #[error(transparent)]
    Psycho(#[from] ride_psycho::PsychoError),
    /// A figure id that names no figure group.
    #[error("figure `{id}`: expected one of {}", FIGURE_IDS.join(", "))]
    UnknownFigure {
        /// The id as given.
        id: String,
    },
    /// A fixture that does not fit the figure (a model of the wrong kind, a missing key).
    #[error("{0}")]
    Fixture(String),
    /// A committed figure file or summary that cannot be read or compared.
    #[error("{}: {message}", path.display())]
    Committed {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        message: String,
    },
    /// Recomputed figures that differ from the committed ones.
    #[error(
        "{} figure file(s) drifted:\n  {}\nrun `cargo xtask reproduce-figures` and commit the updated files, with docs/reproduction.md",
        .0.len(),
        .0.join("\n  ")
    )]
    Drift(Vec<String>),
}

/// Result type of this crate.
pub type Result<T> = std::result::Result<T, Error>;

/// The fixtures the figures are computed from: the repository's `fixtures/` folder.
#[derive(Debug, Clone)]
pub struct Fixtures {
    root: PathBuf,
}

impl Fixtures {
    /// Fixtures under `root`.
    pub fn new(root: &Path) -> Self {
        Self { root: root.into() }
    }
    /// Path of a fixture file relative to the root.
    pub fn path(&self, rel: &str) -> PathBuf {
        self.root.join(rel)
    }
    /// A vehicle file of `vehicles/`, by stem.
    ///
    /// # Errors
    /// As [`VehicleDoc::read`].
    pub fn vehicle(&self, name: &str) -> Result<VehicleDoc> {
        Ok(VehicleDoc::read(&self.path(&format!("vehicles/{name}.toml")))?)
    }
    /// The SYNTHETIC ratings of `stevens/`, fitted per motion and frequency.
    ///
    /// # Errors
    /// As [`ride::perception::fit_file`].
    pub fn synthetic_fits(&self) -> Result<Vec<ride_psycho::stevens::StevensFit>> {
        Ok(ride::perception::fit_file(&self.path("stevens/synthetic-ratings.csv"))?)
    }
}

/// Every figure computed, and the summary of their headline numbers.
#[derive(Debug, Clone)]
pub struct FigureSet {
    /// The figures, in paper order.
    pub figures: Vec<Figure>,
    /// The headline numbers (`summary.json`), with an entry per computed figure group.
    pub summary: Summary,
}

/// The figure groups, by the id users select them with.
pub const FIGURE_IDS: &[&str] = &[
    "fig04", "fig05", "fig06", "fig07", "fig08", "fig09", "fig10", "table3", "fig11", "fig12",
    "fig13", "iso2631", "roadC", "readings",
];

/// Whether figure `id` is selected by `only` (a prefix either way: `fig0` selects fig04–fig09,
/// `fig08a` selects the group fig08).
fn selected(only: Option<&str>, id: &str) -> bool {
    only.is_none_or(|o| id.starts_with(o) || o.starts_with(id))
}

/// Computes the figures: all, or those selected by `only`.
///
/// # Errors
/// [`Error::UnknownFigure`] for an `only` that selects nothing; any error reading a fixture or
/// computing a figure; [`Error::Fixture`] for a non-finite value in a figure.
pub fn figures(fx: &Fixtures, only: Option<&str>) -> Result<FigureSet> {
    if let Some(o) = only
        && !FIGURE_IDS.iter().any(|id| selected(Some(o), id))
    {
        return Err(Error::UnknownFigure { id: o.into() });
    }
    let want = |id: &str| selected(only, id);
    let mut figs = vec![];
    let mut summary = Summary::default();
    if want("fig04") || want("fig05") {
        let (f, s) = stevens::figures(fx)?;
        figs.extend(f.into_iter().filter(|f| want(&f.id)));
        summary.stevens = Some(s);
    }
    if want("fig06") {
        figs.extend(quarter_car::fig06(fx)?);
    }
    if want("fig07") {
        let (f, s) = quarter_car::fig07(fx)?;
        figs.extend(f);
        summary.quarter_car = Some(s);
    }
    for (id, input) in [("fig08", "heave"), ("fig09", "pitch"), ("fig10", "roll")] {
        if want(id) {
            let f = full_vehicle::transmissibility(fx, id, input)?;
            for fig in &f {
                summary.local_maxima.insert(fig.id.clone(), full_vehicle::local_maxima(fig));
            }
            figs.extend(f);
        }
    }
    if want("table3") {
        let (f, s) = full_vehicle::table3(fx)?;
        figs.push(f);
        summary.table3 = Some(s);
    }
    if ["fig11", "fig12", "fig13", "iso2631"].iter().any(|id| want(id)) {
        let (f, s) = prediction::figures(fx)?;
        figs.extend(f.into_iter().filter(|f| want(&f.id)));
        summary.prediction = Some(s);
    }
    if want("readings") {
        summary.readings = Some(readings::readings(fx)?);
    }
    if want("roadC") {
        let (f, s) = road::road_c(fx)?;
        figs.push(f);
        summary.random_road = Some(s);
    }
    for f in &figs {
        if let Some((r, c)) = f.table.first_non_finite() {
            return Err(Error::Fixture(format!(
                "{}: non-finite value in row {r}, column {c}",
                f.id
            )));
        }
    }
    Ok(FigureSet { figures: figs, summary })
}

/// A linear grid from `f0` to `f1` (Hz) in steps of `step`.
fn grid(f0: f64, f1: f64, step: f64) -> Result<FrequencyGrid> {
    let n = ((f1 - f0) / step).round() as usize + 1;
    Ok(FrequencyGrid::new(f0, f1, n, Spacing::Linear)?)
}

/// A line plot against frequency with a linear x axis.
fn lines(x: &str, series: Vec<Series>, x_label: &str, y_label: &str, y_scale: Scale) -> Plot {
    Plot::lines(x, series, x_label, y_label, Scale::Linear, y_scale)
}

/// A line plot against frequency (`freq_hz`, linear axis) of `(column, label)` series.
fn freq_lines(series: &[(&str, &str)], y_label: &str, y_scale: Scale) -> Plot {
    let s = series.iter().map(|(c, l)| Series::line(c, l)).collect();
    lines("freq_hz", s, "Frequency (Hz)", y_label, y_scale)
}

/// The response of one DOF, or an error naming it (a fixture of the wrong kind).
fn dof_col(r: &Frf, name: &str) -> Result<Vec<C64>> {
    r.dof(name).ok_or_else(|| {
        Error::Fixture(format!(
            "the fixture's model has no DOF `{name}` (DOFs: {})",
            r.dofs.join(", ")
        ))
    })
}

/// The mean of `value` over the points whose frequency lies in [lo, hi] Hz.
fn band_mean<T>(
    points: &[T],
    freq: impl Fn(&T) -> f64,
    value: impl Fn(&T) -> f64,
    lo: f64,
    hi: f64,
) -> f64 {
    let v: Vec<f64> = points.iter().filter(|p| freq(p) >= lo && freq(p) <= hi).map(value).collect();
    v.iter().sum::<f64>() / v.len() as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figure_selection_is_by_prefix_either_way() {
        assert!(selected(Some("fig0"), "fig04") && selected(Some("fig08a"), "fig08"));
        assert!(!selected(Some("fig11"), "fig12") && selected(None, "roadC"));
    }

    #[test]
    fn an_unknown_figure_is_an_error_listing_the_ids() {
        let e = figures(&Fixtures::new("nowhere".as_ref()), Some("fig99")).unwrap_err();
        assert!(e.to_string().contains("fig99") && e.to_string().contains("table3"), "{e}");
    }
}
