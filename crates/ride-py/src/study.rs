//! `ride.Study`: study files (variants or tolerance samples), run whole or as a shard, and the
//! merge of shards; outputs cross as the JSON of `ride study --shard` (`ride::study`).

use crate::guard;
use pyo3::prelude::*;
use ride::study::{Shard, Study, StudyOutput};
use std::path::PathBuf;

/// A checked study file.
#[pyclass(module = "ride._ride", frozen)]
pub struct NativeStudy {
    study: Study,
}

#[pymethods]
impl NativeStudy {
    /// Reads and checks a study file.
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let study = py.allow_threads(|| guard(|| Study::read(&path).map_err(|e| e.to_string())))?;
        Ok(Self { study })
    }

    /// How many evaluations the whole study makes (variants and samples).
    fn evaluations(&self) -> usize {
        self.study.evaluations()
    }

    /// Whether it is a tolerance (Monte Carlo) study.
    fn is_tolerance(&self) -> bool {
        self.study.monte_carlo.is_some()
    }

    /// Runs shard `shard` ("K/N"; `None`: the whole study), in parallel, without the GIL: the
    /// output as JSON text, the format of `ride study --shard K/N --out FILE`.
    #[pyo3(signature = (shard = None))]
    fn run(&self, py: Python<'_>, shard: Option<String>) -> PyResult<String> {
        py.allow_threads(|| {
            guard(|| {
                let s = match shard {
                    Some(s) => s.parse::<Shard>().map_err(|e| format!("shard: {e}"))?,
                    None => Shard::WHOLE,
                };
                let out = self.study.run(s, &|| {}).map_err(|e| e.to_string())?;
                serde_json::to_string(&out).map_err(|e| e.to_string())
            })
        })
    }
}

/// Parses a study output's JSON text, naming where it came from.
fn parse(name: &str, text: &str) -> Result<StudyOutput, String> {
    serde_json::from_str(text).map_err(|e| format!("{name}: not a study output of ride: {e}"))
}

/// Merges shard outputs `(name, JSON text)` of one study into the output of one whole run.
#[pyfunction]
fn study_merge(py: Python<'_>, parts: Vec<(String, String)>) -> PyResult<String> {
    py.allow_threads(|| {
        guard(|| {
            let parsed = parts
                .iter()
                .map(|(n, t)| Ok((PathBuf::from(n), parse(n, t)?)))
                .collect::<Result<Vec<_>, String>>()?;
            let out = ride::study::merge(parsed).map_err(|e| e.to_string())?;
            serde_json::to_string(&out).map_err(|e| e.to_string())
        })
    })
}

/// The summary (JSON text) of a complete study output, as `ride study --summary` writes it.
#[pyfunction]
fn study_summary(output: &str) -> PyResult<String> {
    guard(|| {
        let out = parse("output", output)?;
        if out.shard != Shard::WHOLE {
            return Err(format!("shard {} of a study has no summary: merge the shards", out.shard));
        }
        serde_json::to_string(&out.summary()).map_err(|e| e.to_string())
    })
}

/// Adds the study functions to the native module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<NativeStudy>()?;
    m.add_function(wrap_pyfunction!(study_merge, m)?)?;
    m.add_function(wrap_pyfunction!(study_summary, m)?)
}
