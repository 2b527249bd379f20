//! `Vehicle.simulate(..., chunk=N)`: a simulation streamed to Python in chunks, in constant
//! memory. One worker thread runs `ride::simulate::stream`, filling chunks of at most N samples
//! and handing them over a channel that holds two, so the run stays at most two chunks ahead of
//! the reader; the run's summary is accumulated as it goes. Dropping the iterator stops the
//! worker at its next chunk.

use crate::RideError;
use numpy::PyArray1;
use pyo3::exceptions::PyStopIteration;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use ride::simulate::{Profile, SimSettings, Summary, prepare, stream};
use ride::vehicle::Vehicle;
use ride_psycho::stevens::StevensModel;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Mutex;
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};

/// The most samples a chunk may hold.
const MAX_CHUNK: usize = 10_000_000;

/// What the worker sends.
enum Message {
    /// Column names, in the order of every chunk's columns: time_s, the DOFs, the channels.
    Names(Vec<String>),
    /// One chunk's columns.
    Chunk(Vec<Vec<f64>>),
    /// The run's summary (JSON text), after the last chunk.
    Summary(String),
    /// The run failed.
    Failed(String),
}

/// An iterator of a streamed simulation's chunks.
#[pyclass(module = "ride._ride")]
pub struct SimChunks {
    rx: Mutex<Receiver<Message>>,
    names: Vec<String>,
    summary: Option<String>,
    done: bool,
}

impl SimChunks {
    /// Starts the worker: `vehicle` over `profile` with `settings`, chunks of `chunk` samples.
    pub fn start(
        py: Python<'_>,
        vehicle: Vehicle,
        profile: Profile,
        settings: SimSettings,
        stevens: Option<StevensModel>,
        chunk: usize,
    ) -> PyResult<Self> {
        if !(1..=MAX_CHUNK).contains(&chunk) {
            return Err(RideError::new_err(format!(
                "chunk = {chunk}: expected 1 to {MAX_CHUNK} samples per chunk"
            )));
        }
        let (tx, rx) = sync_channel(2);
        std::thread::spawn(move || {
            // no Python object here: an error or a panic goes to the reader as text
            let r = catch_unwind(AssertUnwindSafe(|| {
                work(&vehicle, &profile, &settings, stevens.as_ref(), chunk, &tx)
            }));
            let failed = match r {
                Ok(Ok(())) => return,
                Ok(Err(e)) => e,
                Err(_) => {
                    "internal error in ride (a bug: please report it with the call that caused it)"
                        .into()
                }
            };
            let _ = tx.send(Message::Failed(failed));
        });
        let (rx, first) = py.allow_threads(move || {
            let first = rx.recv();
            (rx, first)
        });
        let names = match first {
            Ok(Message::Names(n)) => n,
            Ok(Message::Failed(e)) => return Err(RideError::new_err(e)),
            _ => return Err(RideError::new_err("the simulation ended before it started")),
        };
        Ok(Self { rx: Mutex::new(rx), names, summary: None, done: false })
    }
}

/// The worker: prepares the run, streams it into chunks and the summary.
fn work(
    vehicle: &Vehicle,
    profile: &Profile,
    settings: &SimSettings,
    stevens: Option<&StevensModel>,
    chunk: usize,
    tx: &SyncSender<Message>,
) -> Result<(), String> {
    let run = prepare(vehicle, profile, settings).map_err(|e| e.to_string())?;
    let mut names = vec!["time_s".to_string()];
    names.extend(run.dof_names());
    names.extend(run.channels().iter().map(|c| c.name.clone()));
    let width = names.len();
    let mut sum =
        Summary::new(run.channels(), run.dt(), stevens.is_some()).map_err(|e| e.to_string())?;
    if tx.send(Message::Names(names)).is_err() {
        return Ok(());
    }
    let fresh = || vec![Vec::with_capacity(chunk.min(run.steps())); width];
    let mut cols = fresh();
    let r = stream(&run, &mut |t, q, c| {
        sum.push(t, c);
        cols[0].push(t);
        for (col, v) in cols[1..].iter_mut().zip(q.iter().chain(c)) {
            col.push(*v);
        }
        if cols[0].len() == chunk {
            let full = std::mem::replace(&mut cols, fresh());
            tx.send(Message::Chunk(full)).map_err(|_| ride::TimeError::Interrupted)?;
        }
        Ok(())
    });
    match r {
        Err(ride::TimeError::Interrupted) => return Ok(()),
        r => r.map_err(|e| e.to_string())?,
    }
    if !cols[0].is_empty() && tx.send(Message::Chunk(cols)).is_err() {
        return Ok(());
    }
    let s = sum.finish(stevens).map_err(|e| e.to_string())?;
    let text = serde_json::to_string(&s).map_err(|e| e.to_string())?;
    let _ = tx.send(Message::Summary(text));
    Ok(())
}

#[pymethods]
impl SimChunks {
    fn __iter__(slf: PyRef<'_, Self>) -> PyRef<'_, Self> {
        slf
    }

    fn __next__<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        if self.done {
            return Err(PyStopIteration::new_err(()));
        }
        let rx = &self.rx;
        let m =
            py.allow_threads(|| rx.lock().map_err(|_| ()).and_then(|r| r.recv().map_err(|_| ())));
        match m {
            Ok(Message::Chunk(cols)) => {
                let d = PyDict::new(py);
                for (name, col) in self.names.iter().zip(cols) {
                    d.set_item(name, PyArray1::from_vec(py, col))?;
                }
                Ok(d)
            }
            Ok(Message::Summary(s)) => {
                self.summary = Some(s);
                self.done = true;
                Err(PyStopIteration::new_err(()))
            }
            Ok(Message::Failed(e)) => {
                self.done = true;
                Err(RideError::new_err(e))
            }
            Ok(Message::Names(_)) | Err(()) => {
                self.done = true;
                Err(RideError::new_err("the simulation's worker stopped without a summary"))
            }
        }
    }

    /// The run's summary (JSON text, the keys of `ride simulate --format json`) once every
    /// chunk has been read; `None` before.
    #[getter]
    fn summary(&self) -> Option<String> {
        self.summary.clone()
    }

    /// The names of each chunk's arrays: time_s, every DOF, every channel.
    #[getter]
    fn names(&self) -> Vec<String> {
        self.names.clone()
    }
}
