//! Perception data files: ratings and fitted Stevens parameters, read once here for every
//! command, study and figure.
//!
//! Both are CSV ([`ride_psycho::stevens`] documents the columns). Every error names the file
//! and, through the perception layer, the row and column.

use crate::{Error, Result, read_text};
use ride_psycho::stevens::{self, Rating, StevensFit, StevensModel};
use std::path::Path;

/// The ratings of a ratings file (columns `motion,freq_hz,accel,dci`, extra columns allowed).
///
/// # Errors
/// [`Error::Io`] if it cannot be read, [`Error::Perception`] if it is not a ratings file.
pub fn read_ratings(path: &Path) -> Result<Vec<Rating>> {
    let text = read_text(path)?;
    stevens::parse_ratings(&text).map_err(|reason| Error::Perception { path: path.into(), reason })
}

/// The ratings of a file, fitted per motion and frequency.
///
/// # Errors
/// As [`read_ratings`], and [`Error::Perception`] for a group that cannot be fitted.
pub fn fit_file(path: &Path) -> Result<Vec<StevensFit>> {
    stevens::fit(&read_ratings(path)?)
        .map_err(|reason| Error::Perception { path: path.into(), reason })
}

/// The fits of a Stevens-parameters file (at least `motion,freq_hz,p,chi`).
///
/// # Errors
/// [`Error::Io`] if it cannot be read, [`Error::Perception`] if it is not a parameters file.
pub fn read_fits(path: &Path) -> Result<Vec<StevensFit>> {
    let text = read_text(path)?;
    stevens::parse_params(&text).map_err(|reason| Error::Perception { path: path.into(), reason })
}

/// The prediction model of a Stevens-parameters file.
///
/// # Errors
/// As [`read_fits`], and [`Error::Perception`] when the smooth p(f) cannot be fitted.
pub fn read_model(path: &Path) -> Result<StevensModel> {
    StevensModel::new(&read_fits(path)?)
        .map_err(|reason| Error::Perception { path: path.into(), reason })
}
