//! Perception models of `ride`: how strongly a vibration is felt.
//!
//! Two models, side by side:
//!
//! - **The paper's in-situ Stevens power law** ([`stevens`]): `DCI = p·a^χ` (eq. 1), fitted per
//!   input pattern (heave, pitch, roll) and frequency by least squares on
//!   `ln DCI = ln p + χ ln a` (eqs. 2–4), solved by QR through [`ride_solver::least_squares`],
//!   never by forming (AᵀA)⁻¹. A smooth p(f) (a quintic in ln f, Figure 5) and a piecewise-linear
//!   χ(f) give predictions between the fitted frequencies, rounded to Table 5's 1–5 scale with
//!   flags; nothing is clipped or extrapolated silently.
//! - **ISO 2631-1 frequency weightings** ([`iso2631`]): Wk, Wd, Wf, Wc, We, Wj and Wb from the
//!   analog transfer functions of ISO 8041-1 (band limiting, acceleration-velocity transition,
//!   upward step), with the weighted r.m.s. from a PSD or from one-third-octave bands, the
//!   vibration total value, and VDV and crest factor from a time series; health and daily
//!   exposure with ISO 2631-1 Annex B's caution zone ([`iso2631::health`]), and ISO 2631-5's
//!   multiple-shock assessment of the lumbar spine ([`iso2631::shock`]).
//!
//! [`synthetic`] makes the labelled synthetic ratings of `fixtures/stevens/` from the statistics
//! the paper reports (the in-situ ratings are not public, docs/model.md reading R15).
//!
//! The crate knows accelerations (m/s²), frequencies (Hz) and ratings; it knows nothing of
//! vehicles and touches no file (it parses and writes CSV text).
//!
//! # Example
//! ```
//! use ride_psycho::stevens::{Motion, Rating, fit};
//! // noiseless ratings from p = 2, χ = 0.5 at 4 Hz
//! let ratings: Vec<Rating> = [0.1, 0.4, 1.6, 3.2]
//!     .iter()
//!     .enumerate()
//!     .map(|(i, &a)| Rating::new(i + 2, Motion::Heave, 4.0, a, 2.0 * a.sqrt()))
//!     .collect();
//! let fits = fit(&ratings)?;
//! assert!((fits[0].p - 2.0).abs() < 1e-12 && (fits[0].chi - 0.5).abs() < 1e-12);
//! let wk = ride_psycho::iso2631::Weighting::Wk.magnitude(8.0);
//! assert!((wk - 1.037).abs() < 1e-3); // ISO 8041-1 Annex B, band 9 (7.943 Hz): 1.037
//! # Ok::<(), ride_psycho::PsychoError>(())
//! ```
#![warn(rustdoc::broken_intra_doc_links)]

pub mod bands;
pub mod iso2631;
mod stats;
pub mod stevens;
pub mod synthetic;

/// What can go wrong in the perception layer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PsychoError {
    /// A row of a ratings or parameters file is malformed.
    #[error("row {row}: {message}")]
    Row {
        /// Line number in the file (the header is line 1).
        row: usize,
        /// What is wrong.
        message: String,
    },
    /// A (motion, frequency) group cannot be fitted.
    #[error("group {motion} at {freq_hz} Hz (first row {row}): {message}")]
    Group {
        /// The motion.
        motion: String,
        /// The frequency, Hz.
        freq_hz: f64,
        /// First line of the group in the file.
        row: usize,
        /// What is wrong.
        message: String,
    },
    /// The file as a whole is unusable (empty, a missing column).
    #[error("{0}")]
    File(String),
    /// A name that is not one of the valid ones (a weighting curve, a motion).
    #[error("{kind} `{name}`: expected one of {}", known.join(", "))]
    UnknownName {
        /// What kind of name (`curve`, `motion`).
        kind: &'static str,
        /// The name given.
        name: String,
        /// The valid names.
        known: Vec<String>,
    },
    /// A prediction at a frequency outside the fitted ones, without extrapolation asked for.
    #[error(
        "{freq_hz} Hz is outside the fitted {motion} frequencies {lo}–{hi} Hz; extrapolation must be asked for explicitly"
    )]
    Extrapolation {
        /// The motion.
        motion: String,
        /// The frequency asked, Hz.
        freq_hz: f64,
        /// The lowest fitted frequency, Hz.
        lo: f64,
        /// The highest fitted frequency, Hz.
        hi: f64,
    },
    /// A running r.m.s. window τ·fs too long to hold ([`iso2631::MAX_WINDOW_SAMPLES`]).
    #[error(
        "tau = {tau_s} s at {fs_hz} Hz is a running r.m.s. window of {samples:e} samples: at most {max:e} (a shorter tau, or a record sampled less finely)"
    )]
    Window {
        /// The integration time τ, s.
        tau_s: f64,
        /// The sampling rate, Hz.
        fs_hz: f64,
        /// τ·fs.
        samples: f64,
        /// The cap.
        max: f64,
    },
    /// A prediction was asked outside what the model covers.
    #[error("{0}")]
    OutOfRange(String),
    /// Invalid input to a metric.
    #[error("{0}")]
    Invalid(String),
    /// A setting out of its range: `key` names it in the toolkit's vocabulary
    /// (`start_age`, `days_per_year`, …), `message` says the value and what was expected.
    #[error("{message}")]
    Setting {
        /// The setting.
        key: &'static str,
        /// The value and what was expected.
        message: String,
    },
}

impl PsychoError {
    /// The setting an error is about, in the toolkit's vocabulary (`tau`, `curve`, `motion`),
    /// where it is about one the caller gave directly; `None` for an error about a file's rows
    /// or a prediction.
    pub fn setting_key(&self) -> Option<&'static str> {
        match self {
            Self::Window { .. } => Some("tau"),
            Self::UnknownName { kind, .. } => Some(kind),
            Self::Setting { key, .. } => Some(key),
            _ => None,
        }
    }
}

/// Result type of this crate.
pub type Result<T> = std::result::Result<T, PsychoError>;
