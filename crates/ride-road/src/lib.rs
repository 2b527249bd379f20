//! Road inputs of `ride`: what the road does at the four wheels, in forms the models and the
//! perception layer understand (section 2.3 of the paper).
//!
//! - [`pattern`]: the named input patterns (heave, pitch, roll, single wheels) and their signs,
//!   owned here and nowhere else.
//! - [`wheel_map`]: eq. (10)'s 4 × 3 map from heave, pitch and roll to the four wheels, its
//!   Moore-Penrose pseudo-inverse (by SVD, [`ride_solver::pseudo_inverse`]), decomposition of real
//!   amplitudes or complex spectra with the warp residual that eq. (10) cannot represent, and
//!   composition back.
//! - [`spectrum`]: constant-velocity harmonics (displacement v/ω) and ISO 8608 random roads
//!   (classes A–H or a given G_d(n₀), waviness, spatial band), the temporal PSD at a speed, and
//!   the wheelbase delay.
//! - [`profile`]: a seeded time-domain profile generator (sum of harmonics with uniform random
//!   phases) and a Welch PSD estimator to check it, or to analyse a measured profile.
//! - [`crg`]: ASAM OpenCRG road files (text and binary), their long sections and the tracks
//!   along them.
//! - [`coherence`]: the isotropic coherence of the left and right tracks (Dodds and Robson)
//!   and a Welch estimate of a measured pair's.
//! - [`roughness`]: a profile's International Roughness Index (the Golden Car, ASTM E1926) and
//!   its ISO 8608 displacement PSD, fitted G_d(n₀), waviness and class.
//!
//! Wheel order is eq. (10)'s: 1 front-left, 2 rear-left, 3 rear-right, 4 front-right. Signs are
//! ISO 8855, as eq. (10)'s: positive pitch lowers the front wheels, positive roll raises the left
//! ones. The crate knows nothing of ride's vehicle models (the IRI's Golden Car is the
//! standard's fixed reference filter) and opens no file: it reads bytes and readers.
//!
//! # Example
//! ```
//! use ride_road::wheel_map::WheelMap;
//! let map = WheelMap::new(1.5, 2.6)?; // track a = 1.5 m, wheelbase b = 2.6 m
//! // all four wheels up 1 cm: pure heave, nothing left over
//! let d = map.decompose([0.01; 4]);
//! assert!((d.heave - 0.01).abs() < 1e-15 && d.residual_norm < 1e-15);
//! # Ok::<(), ride_road::RoadError>(())
//! ```
#![warn(rustdoc::broken_intra_doc_links)]

pub mod coherence;
pub mod crg;
pub mod pattern;
pub mod profile;
pub mod roughness;
pub mod spectrum;
pub mod track;
pub mod wheel_map;

pub use pattern::{Pattern, Side, Wheel};

/// What can go wrong with road inputs.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RoadError {
    /// A geometric or road parameter is out of range.
    #[error("{name} = {}: expected {expected}", ride_solver::display_number(*.value))]
    Invalid {
        /// The parameter (`track`, `speed`, …).
        name: String,
        /// Its value.
        value: f64,
        /// What was expected, with the unit.
        expected: String,
    },
    /// A name that is not one of the valid ones (a track model, an input pattern, a wheel).
    #[error("{kind} `{name}`: expected {}", known.join(", "))]
    UnknownName {
        /// What kind of name (`tracks`, `input`, `wheel`).
        kind: &'static str,
        /// The name given.
        name: String,
        /// The valid names, or forms (`correlated=RHO with 0 ≤ RHO ≤ 1`).
        known: Vec<String>,
    },
    /// A setting out of range, named by its key in the library's vocabulary (`profile`).
    #[error("{key} = {value}: expected {expected}")]
    Setting {
        /// The setting.
        key: &'static str,
        /// Its value, as given.
        value: String,
        /// What was expected, with the unit.
        expected: String,
    },
    /// An unknown road class.
    #[error("road class `{0}`: expected one of A, B, C, D, E, F, G, H")]
    UnknownClass(String),
    /// A frequency band is empty.
    #[error("{0}")]
    Band(String),
    /// The linear algebra failed.
    #[error(transparent)]
    Solve(#[from] ride_solver::SolveError),
}

/// Result type of this crate.
pub type Result<T> = std::result::Result<T, RoadError>;

pub(crate) fn positive(name: &str, value: f64, unit: &str) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(RoadError::Invalid {
            name: name.into(),
            value,
            expected: format!("a finite value > 0 {unit}"),
        })
    }
}
