//! The error type of the orchestration layer: every lower layer's error, and the file and key it
//! came from. Messages name files, keys and values, never command-line flags: the CLI adds those.

use std::path::PathBuf;

/// What can go wrong in the orchestration layer.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A file could not be read.
    #[error("{}: {reason}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The reason.
        reason: std::io::Error,
    },
    /// A file is not valid TOML or CSV, or a key in it is missing, unknown or of the wrong type.
    #[error("{}: {message}", path.display())]
    File {
        /// The file.
        path: PathBuf,
        /// What is wrong, naming the key and what was expected.
        message: String,
    },
    /// A parameter of a vehicle file is out of range.
    #[error("{}: {reason}", path.display())]
    Param {
        /// The vehicle file.
        path: PathBuf,
        /// The model's reason, naming the key, the value and the expected range.
        reason: ride_model::ModelError,
    },
    /// A ratings or Stevens-parameters file that the perception layer rejects.
    #[error("{}: {reason}", path.display())]
    Perception {
        /// The file.
        path: PathBuf,
        /// The perception layer's reason, naming the row and column.
        reason: ride_psycho::PsychoError,
    },
    /// A `KEY=VALUE` override or a `KEY=START:STOP:STEP` range is malformed or names no key.
    #[error("{spec}: {message}")]
    Override {
        /// The override as given.
        spec: String,
        /// What is wrong.
        message: String,
    },
    /// A setting (a frequency, a speed, a step, a count) is out of range. `key` is the setting's
    /// name in the library's vocabulary (`speed`, `dt`, `f_min`, …), so that a caller can say
    /// which of its own inputs it came from without reading the message.
    #[error("{key} = {value}: expected {expected}")]
    InvalidSetting {
        /// The setting.
        key: &'static str,
        /// Its value, as given.
        value: String,
        /// What was expected, with the unit.
        expected: String,
    },
    /// A name (a metric, a DOF, a channel, an input pattern) that is not one of the valid ones.
    #[error("{kind} `{name}`: expected one of {}", known.join(", "))]
    UnknownName {
        /// What kind of name (`metric`, `DOF`, `channel`, `input`, …).
        kind: &'static str,
        /// The name given.
        name: String,
        /// Every valid name.
        known: Vec<String>,
    },
    /// What was asked needs another kind of model (pitch input of a quarter car).
    #[error("{what} needs {needs}")]
    Unsupported {
        /// What was asked, naming the setting (`input pitch`).
        what: String,
        /// What it needs (`a full_vehicle model`).
        needs: &'static str,
        /// The setting it came from, as in [`Error::InvalidSetting`].
        key: &'static str,
    },
    /// The work asked for is over the cap on variants × frequencies.
    #[error(
        "{what}: {variants} variants × {points} frequencies = {:.3e} solves, over the limit of {max:.3e} ({how_to_raise})",
        *.variants as f64 * *.points as f64
    )]
    TooMuchWork {
        /// The run (`sweep`, `study`).
        what: String,
        /// Variants or designs.
        variants: usize,
        /// Frequencies per variant.
        points: usize,
        /// The cap.
        max: f64,
        /// How to raise it.
        how_to_raise: &'static str,
    },
    /// A dense solve or decomposition failed.
    #[error(transparent)]
    Solve(#[from] ride_solver::SolveError),
    /// A quantity that must be finite is not (a metric of a design).
    #[error("{what} is not finite")]
    NotFinite {
        /// The quantity.
        what: String,
    },
    /// A calibration of a vehicle file failed: the free keys and targets, and the model's reason.
    #[error("free {}, targets {}: {reason}{explanation}", free.join(", "), targets.join(", "))]
    Calibration {
        /// The free keys.
        free: Vec<String>,
        /// The targets, as `NAME = VALUE UNIT`.
        targets: Vec<String>,
        /// The model layer's reason.
        reason: Box<ride_model::ModelError>,
        /// What each free key can move at the file's design, and whether the targets outnumber
        /// the keys (empty, or starting with `. `).
        explanation: String,
    },
    /// A Stevens prediction for one input pattern failed.
    #[error("{motion} input: {reason}")]
    Rating {
        /// The input pattern.
        motion: ride_psycho::stevens::Motion,
        /// The perception layer's reason.
        reason: ride_psycho::PsychoError,
    },
    /// A model-level failure (an invalid element list, a singular system, modal analysis,
    /// calibration).
    #[error(transparent)]
    Model(#[from] ride_model::ModelError),
    /// A perception-level failure (a prediction outside the fitted range, a metric's input).
    #[error(transparent)]
    Psycho(#[from] ride_psycho::PsychoError),
    /// A road-level failure (a non-positive speed or geometry, an empty band).
    #[error(transparent)]
    Road(#[from] ride_road::RoadError),
}

/// Result type of this crate.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// An [`Error::InvalidSetting`] with `value` printed as typed.
    pub fn setting(
        key: &'static str,
        value: impl std::fmt::Display,
        expected: impl Into<String>,
    ) -> Self {
        Self::InvalidSetting { key, value: value.to_string(), expected: expected.into() }
    }

    /// An [`Error::UnknownName`] listing `known`.
    pub fn unknown<S: AsRef<str>>(
        kind: &'static str,
        name: &str,
        known: impl IntoIterator<Item = S>,
    ) -> Self {
        Self::UnknownName {
            kind,
            name: name.into(),
            known: known.into_iter().map(|s| s.as_ref().to_string()).collect(),
        }
    }

    /// The setting or kind of name an error is about, in the library's vocabulary (`speed`,
    /// `metric`, `override`), where it is about one that the caller gave directly; `None` for
    /// an error about a file (its path and key are in the message) or a numerical failure.
    /// Callers map this to their own input names (flags, parameters) without reading messages.
    pub fn setting_key(&self) -> Option<&'static str> {
        match self {
            Self::InvalidSetting { key, .. } | Self::Unsupported { key, .. } => Some(key),
            Self::UnknownName { kind, .. } => Some(kind),
            Self::Override { .. } => Some("override"),
            Self::TooMuchWork { .. } => Some("work"),
            Self::Road(ride_road::RoadError::UnknownName { kind, .. }) => Some(kind),
            Self::Road(ride_road::RoadError::Setting { key, .. }) => Some(key),
            Self::Psycho(p) => p.setting_key(),
            _ => None,
        }
    }
}
