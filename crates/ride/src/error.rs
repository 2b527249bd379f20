//! The error type of the orchestration layer: every lower error, with the file and key it came
//! from.

use std::path::PathBuf;

/// What can go wrong in the orchestration layer.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A file could not be read.
    #[error("{path}: {reason}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The reason.
        reason: std::io::Error,
    },
    /// A file is not valid TOML or CSV, or a key in it is missing, unknown or of the wrong type.
    #[error("{path}: {message}")]
    File {
        /// The file.
        path: PathBuf,
        /// What is wrong, naming the key and what was expected.
        message: String,
    },
    /// A parameter is out of range.
    #[error("{path}: {reason}")]
    Param {
        /// The vehicle file.
        path: PathBuf,
        /// The model's reason, naming the key, the value and the expected range.
        reason: ride_model::ModelError,
    },
    /// A `--set KEY=VALUE` override or a sweep parameter is malformed or names no key.
    #[error("--set {spec}: {message}")]
    Override {
        /// The override as given.
        spec: String,
        /// What is wrong.
        message: String,
    },
    /// A frequency grid or another numerical setting is invalid.
    #[error("{0}")]
    Settings(String),
    /// A model-level failure (a singular system, modal analysis, calibration).
    #[error(transparent)]
    Model(#[from] ride_model::ModelError),
}

/// Result type of this crate.
pub type Result<T> = std::result::Result<T, Error>;
