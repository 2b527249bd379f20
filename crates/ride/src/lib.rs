//! Orchestration for `ride`: from a vehicle file to responses, modes, sweeps, studies, random
//! roads and predicted discomfort.
//!
//! This crate glues the layers together. It reads vehicle, study and perception files and never
//! writes one: writing output is `ride-cli`'s job, and the reproduction of the paper lives in
//! `ride-paper`. Its messages name files, keys and values, never command-line flags.
//!
//! | Module | What it does |
//! |---|---|
//! | [`vehicle`] | TOML vehicle files, `KEY=VALUE` overrides on dotted paths, input patterns |
//! | [`perception`] | ratings and Stevens-parameter files |
//! | [`grid`] | checked frequency grids |
//! | [`road`] | road names (the ISO 8608 classes) shared by the random road and the time domain |
//! | [`response`] | frequency responses in parallel over frequencies, refined resonance peaks |
//! | [`study`] | parametric studies: variants, sweeps, full-factorial grids, summaries |
//! | [`sweep`] | one-factor parameter sweeps in parallel over values |
//! | [`modes`] | modal analysis and calibration of vehicle files |
//! | [`pipeline`] | seat accelerations and the predicted DCI per frequency (section 3.4) |
//! | [`random_road`] | PSD and r.m.s. of every output channel on ISO 8608 random roads; [`random_road::RoadSpec`] |
//! | [`metrics`] | the metric vocabulary: names, units, corner selectors, evaluation |
//! | [`simulate`] | the time domain: profiles, integrators ([`simulate::Integrator`]), the run summary |
//! | [`optimize`] | constrained design optimisation and comfort–road-holding fronts |
//! | [`spec`] | typed request specifications that every face builds: frequency response, prediction, time domain, design problem |
//! | [`table`] | tables and plot descriptions |
//! | [`timeseries`] | measured time histories (CSV with `time_s`) |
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

mod error;
pub mod grid;
pub mod metrics;
pub mod modes;
pub mod optimize;
mod parallel;
pub mod perception;
pub mod pipeline;
pub mod random_road;
pub mod response;
pub mod road;
pub mod roughness;
pub mod simulate;
pub mod spec;
pub mod statics;
pub mod study;
pub mod sweep;
pub mod table;
pub mod timeseries;
pub mod vehicle;

pub use error::{Error, Result};

/// The largest input file read (vehicle, study, ratings, parameters, profile, record): 512 MiB,
/// over six times a 100 km profile at 5 cm, so that `/dev/zero` or a wrong file fails at once.
pub const MAX_INPUT_BYTES: u64 = 512 << 20;

/// Reads a text file of at most [`MAX_INPUT_BYTES`], naming it in the error.
pub(crate) fn read_text(path: &std::path::Path) -> Result<String> {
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
pub(crate) fn toml_error(text: &str, e: &toml::de::Error) -> String {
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
