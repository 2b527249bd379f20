//! The vehicle-file arguments every model command shares: the file, its `--set` overrides and
//! the damper curves' linearisation for the frequency domain.

use crate::errors::usage;
use anyhow::Result;
use clap::Args;
use ride::vehicle::{Override, VehicleDoc};
use std::path::PathBuf;

/// The vehicle file and its `--set` overrides.
#[derive(Debug, Args)]
pub struct ModelArgs {
    /// Vehicle file (TOML).
    pub model: PathBuf,
    /// Override a parameter: KEY=VALUE on a dotted path, e.g. suspension.damping=1000. Repeatable.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Where the frequency domain linearises a damper curve: the secant (F(V) − F(−V))/2V at
    /// this rate of extension V, m/s [default: 0.1]. The time domain uses the curve itself.
    #[arg(long, value_name = "V")]
    pub linearise_velocity: Option<f64>,
}

impl ModelArgs {
    /// The `--set` overrides, parsed.
    pub fn overrides(&self) -> Result<Vec<Override>> {
        self.set.iter().map(|s| Override::parse(s).map_err(|e| usage("--set", e))).collect()
    }

    /// The vehicle file with the overrides applied.
    pub fn doc(&self) -> Result<VehicleDoc> {
        let mut doc = VehicleDoc::read(&self.model)?;
        for o in self.overrides()? {
            // `set` fails only on the override itself
            doc.set(&o).map_err(|e| usage("--set", e))?;
        }
        if let Some(v) = self.linearise_velocity {
            doc.linearise_at(v)?;
        }
        Ok(doc)
    }

    /// The vehicle file for a frequency-domain command that varies it (sweep, calibrate,
    /// optimize, pareto), with [`Model::linear_vehicle`]'s note. An invalid file is left to the
    /// command's own checks.
    pub fn linear_doc(&self) -> Result<VehicleDoc> {
        Ok(self.load()?.linear_doc())
    }

    /// The file, read once with its overrides, and the name a result gives it (its path).
    pub fn load(&self) -> Result<Model> {
        Ok(Model { label: self.model.clone(), doc: self.doc()? })
    }
}

/// A vehicle file as a command computes on it: its document with the overrides applied, and the
/// name a result gives it (`model` in the JSON: the path on the command line, or `(the
/// request's vehicle)` for TOML text sent to `ride serve`).
#[derive(Debug, Clone)]
pub struct Model {
    /// What the result calls the file.
    pub label: PathBuf,
    /// The document, overrides applied.
    pub doc: VehicleDoc,
}

impl Model {
    /// The vehicle for a frequency-domain command, with a note on stderr when it has damper
    /// curves or stops: the curves are linearised, the stops and lift-off left out.
    pub fn linear_vehicle(&self) -> Result<ride::vehicle::Vehicle> {
        let v = self.doc.build()?;
        if let Some(note) = v.linearisation_note() {
            eprintln!("note: {note}");
        }
        Ok(v)
    }

    /// The document for a command that varies it, with [`Model::linear_vehicle`]'s note.
    pub fn linear_doc(&self) -> VehicleDoc {
        if let Some(note) = self.doc.build().ok().and_then(|v| v.linearisation_note()) {
            eprintln!("note: {note}");
        }
        self.doc.clone()
    }
}
