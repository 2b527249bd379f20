//! The base of `ride`: a vehicle and its responses. Vehicle files (TOML, `KEY=VALUE`
//! overrides, input patterns), checked frequency grids, frequency responses, modes, statics,
//! perception files, the prediction pipeline (seat acceleration to DCI), tables, time series,
//! roughness and the metric vocabulary: everything the feature crates (the random road, the
//! time domain, optimisation, studies) build on, and nothing of them.
//!
//! It reads files and never writes one; its messages name files, keys and values, never
//! command-line flags.
//!
//! | Module | What it does |
//! |---|---|
//! | [`vehicle`] | TOML vehicle files, `KEY=VALUE` overrides on dotted paths, input patterns |
//! | [`perception`] | ratings and Stevens-parameter files |
//! | [`grid`] | checked frequency grids |
//! | [`response`] | frequency responses in parallel over frequencies, refined resonance peaks |
//! | [`modes`] | modal analysis and calibration of vehicle files |
//! | [`statics`] | the vehicle at rest: wheel loads, sag, ride frequencies, clearances |
//! | [`pipeline`] | seat accelerations and the predicted DCI per frequency (section 3.4) |
//! | [`metrics`] | the metric vocabulary: names, units, corner selectors |
//! | [`road`] | road names (the ISO 8608 classes) |
//! | [`roughness`] | IRI and ISO 8608 roughness of a profile |
//! | [`table`] | tables and plot descriptions |
//! | [`timeseries`] | measured time histories (CSV with `time_s`) |
//!
//! # Example
//! ```
//! use ride_core::vehicle::VehicleDoc;
//! let v = VehicleDoc::read("../../fixtures/vehicles/quarter-car-maxwell.toml".as_ref())?.build()?;
//! assert_eq!(v.dof_names(), ["wheel", "body", "seat"]);
//! # Ok::<(), ride_core::Error>(())
//! ```
#![warn(rustdoc::broken_intra_doc_links)]

mod error;
pub mod grid;
pub mod metrics;
pub mod modes;
#[doc(hidden)]
pub mod parallel;
pub mod perception;
pub mod pipeline;
pub mod response;
pub mod road;
pub mod roughness;
pub mod statics;
pub mod table;
pub mod timeseries;
pub mod vehicle;

pub use error::{Error, Result};

/// The largest input file read (vehicle, study, ratings, parameters, profile, record): 512 MiB,
/// over six times a 100 km profile at 5 cm, so that `/dev/zero` or a wrong file fails at once.
pub const MAX_INPUT_BYTES: u64 = 512 << 20;

/// Reads a text file of at most [`MAX_INPUT_BYTES`], naming it in the error.
pub fn read_text(path: &std::path::Path) -> Result<String> {
    use std::io::Read;
    let io = |reason| Error::Io { path: path.into(), reason };
    let mut text = String::new();
    std::fs::File::open(path)
        .map_err(io)?
        .take(MAX_INPUT_BYTES + 1)
        .read_to_string(&mut text)
        .map_err(io)?;
    if text.len() as u64 > MAX_INPUT_BYTES {
        return Err(Error::File {
            path: path.into(),
            message: format!(
                "larger than {} MiB: not an input file of this toolkit",
                MAX_INPUT_BYTES >> 20
            ),
        });
    }
    Ok(text)
}

/// A TOML syntax error as `line L, column C: <what>`, without echoing the file's text (a file
/// that is not TOML at all, say `/etc/passwd`, is not printed back).
pub fn toml_error(text: &str, e: &toml::de::Error) -> String {
    let msg = e.message().trim_end().replace('\n', "; ");
    match e.span() {
        Some(span) => {
            let before = &text[..span.start.min(text.len())];
            let line = before.matches('\n').count() + 1;
            let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
            format!("line {line}, column {col}: {msg} (not valid TOML)")
        }
        None => format!("{msg} (not valid TOML)"),
    }
}
