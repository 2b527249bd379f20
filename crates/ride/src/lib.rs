//! Orchestration for `ride`: from a vehicle file to responses, modes, sweeps, studies, random
//! roads and predicted discomfort.
//!
//! This crate glues the layers together. Its base, the vehicle and its responses, is
//! `ride-core` (vehicle files and overrides, grids, responses, modes, statics, perception
//! files, the prediction pipeline, tables, time series, roughness, the metric vocabulary),
//! re-exported here under the same paths (`ride::vehicle`, `ride::grid`, …); the features over
//! it are this crate's modules until each becomes a crate of its own. It reads vehicle, study
//! and perception files and never writes one: writing output is `ride-cli`'s job, and the
//! reproduction of the paper lives in `ride-paper`. Its messages name files, keys and values,
//! never command-line flags.
//!
//! | Module | What it does |
//! |---|---|
//! | [`vehicle`], [`perception`], [`grid`], [`response`], [`modes`], [`statics`], [`pipeline`], [`metrics`], [`road`], [`roughness`], [`table`], [`timeseries`] | `ride-core`'s, re-exported |
//! | [`random_road`] | PSD and r.m.s. of every output channel on ISO 8608 random roads, the metrics' evaluation on them, the [`random_road::Evaluator`] of a design; [`random_road::RoadSpec`] |
//! | [`simulate`] | the time domain: profiles, integrators ([`simulate::Integrator`]), the run summary |
//! | [`optimize`] | constrained design optimisation and comfort–road-holding fronts |
//! | [`study`] | parametric studies: variants, sweeps, full-factorial grids, summaries |
//! | [`sweep`] | one-factor parameter sweeps in parallel over values |
//! | [`spec`] | typed request specifications that every face builds: frequency response, prediction, time domain, design problem |
//!
//! # Example
//! ```
//! use ride::vehicle::VehicleDoc;
//! use ride::grid::FrequencyGrid;
//! let text = r#"
//! kind = "quarter_car"
//! [tyre]
//! stiffness = 1.6e5
//! [wheel]
//! mass = 45.0
//! [body]
//! mass = 225.0
//! [suspension]
//! stiffness = 4.8e4
//! damping = 2000.0
//! top_mount_stiffness = 1.6e5
//! [seat]
//! mass = 20.0
//! stiffness = 2.84e4
//! damping = 200.0
//! "#;
//! let vehicle = VehicleDoc::parse(text, "inline.toml".as_ref())?.build()?;
//! let grid = FrequencyGrid::from_list(vec![2.0, 13.0])?;
//! let r = ride::response::frf(&vehicle, &vehicle.input("heave")?, &grid)?;
//! assert_eq!(r.dofs, ["wheel", "body", "seat"]);
//! # Ok::<(), ride::Error>(())
//! ```
#![warn(rustdoc::broken_intra_doc_links)]

pub mod spec;

pub use ride_optimize as optimize;
pub use ride_spectral as random_road;
pub use ride_study as study;
pub use ride_study::sweep;
pub use ride_time as simulate;

/// Each layer's own failures, beside the core vocabulary [`Error`] they all wrap
/// transparently: a time-domain run's, a random road's, an optimisation's, a study's.
pub use ride_optimize::OptimizeError;
pub use ride_spectral::SpectralError;
pub use ride_study::StudyError;
pub use ride_time::TimeError;

pub use ride_core::{
    Error, MAX_INPUT_BYTES, Result, grid, metrics, modes, perception, pipeline, response, road,
    roughness, statics, table, timeseries, vehicle,
};
