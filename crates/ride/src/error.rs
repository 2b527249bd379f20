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
    /// A frequency grid, band or another numerical setting is invalid; the message names the
    /// setting by its key (`f_min`, `velocity`, …).
    #[error("{0}")]
    Settings(String),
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
