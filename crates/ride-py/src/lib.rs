//! Python bindings of `ride`, built by maturin as `ride._ride` and re-exported by the `ride`
//! package (`python/ride`). Every function converts its arguments, releases the GIL for the
//! computation, and raises `ride.RideError` (a `ValueError`) with the library's message on bad
//! input; a Rust panic is caught and raised as `RideError` too, never as a `PanicException`.

use numpy::{Complex64, PyArray1, PyArrayMethods};
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use ride::random_road::RoadSpec;
use ride::vehicle::{Override, Vehicle as Model, VehicleDoc};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

mod chunks;
mod iso2631;
mod optimize;
mod profile;
mod study;

create_exception!(
    ride,
    RideError,
    PyValueError,
    "An input `ride` cannot use, or a computation that failed; the message names the file, key or value."
);

/// Runs `f`, turning an error or a panic into `RideError`.
pub(crate) fn guard<T>(f: impl FnOnce() -> Result<T, String>) -> PyResult<T> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r.map_err(RideError::new_err),
        Err(_) => Err(RideError::new_err(
            "internal error in ride (a bug: please report it with the call that caused it)",
        )),
    }
}

/// A 1-D float array from any real array-like: a numpy array of an integer or floating dtype, a
/// list, a scalar or a 0-d array (one value), or a pandas column.
pub(crate) fn floats(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let py = obj.py();
    let np = py.import("numpy")?;
    let bad = |what: String| {
        RideError::new_err(format!(
            "{name}: expected real numbers (a list, a scalar, or a 1-D int or float array), got {what}"
        ))
    };
    let arr = np.call_method1("asarray", (obj,)).map_err(|e| bad(e.to_string()))?;
    let dtype = arr.getattr("dtype")?;
    let kind: String = dtype.getattr("kind")?.extract()?;
    if !matches!(kind.as_str(), "f" | "i" | "u") {
        return Err(bad(format!("values of dtype {dtype}")));
    }
    let arr = np.call_method1("atleast_1d", (arr,))?;
    let arr = np.call_method1("ascontiguousarray", (arr, "float64"))?;
    let a = arr.downcast::<PyArray1<f64>>().map_err(|_| {
        let ndim: usize = arr.getattr("ndim").and_then(|n| n.extract()).unwrap_or(0);
        bad(format!("an array of {ndim} dimensions"))
    })?;
    Ok(a.readonly().as_array().iter().copied().collect())
}

/// A list of strings from a list, a tuple or a pandas column.
fn strings(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<Vec<String>> {
    let list = obj.py().import("builtins")?.call_method1("list", (obj,))?;
    list.extract()
        .map_err(|_| RideError::new_err(format!("{name}: expected a sequence of strings")))
}

/// A parameter value from Python: a number, or a table's points.
#[derive(FromPyObject)]
enum Param {
    Number(f64),
    Table(Vec<f64>),
}

/// A vehicle: a vehicle file with its overrides, checked and built.
#[pyclass(module = "ride", frozen)]
struct Vehicle {
    pub(crate) doc: VehicleDoc,
    model: Model,
}

#[pymethods]
impl Vehicle {
    /// Loads and checks a TOML vehicle file.
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<Self> {
        guard(|| {
            let doc = VehicleDoc::read(&path).map_err(|e| e.to_string())?;
            let model = doc.build().map_err(|e| e.to_string())?;
            Ok(Self { doc, model })
        })
    }

    /// `"quarter_car"` or `"full_vehicle"`.
    #[getter]
    fn kind(&self) -> &'static str {
        match self.model {
            Model::QuarterCar(_) => "quarter_car",
            Model::FullVehicle(_) => "full_vehicle",
        }
    }

    /// The DOF names, in model order.
    #[getter]
    fn dofs(&self) -> Vec<String> {
        self.model.dof_names()
    }

    /// Every numeric parameter by dotted key (SI units, docs/model.md).
    #[getter]
    fn params(&self) -> std::collections::BTreeMap<String, f64> {
        self.doc.numbers().into_iter().collect()
    }

    /// A new vehicle with these dotted keys set (a number, or a list of numbers for a table
    /// such as `front.damper.force`); this one is unchanged.
    fn with_params(&self, params: std::collections::BTreeMap<String, Param>) -> PyResult<Self> {
        guard(|| {
            let mut doc = self.doc.clone();
            for (k, v) in &params {
                let o = match v {
                    Param::Number(x) => Override::number(k, *x),
                    Param::Table(xs) => Override::numbers(k, xs),
                };
                doc.set(&o).map_err(|e| e.to_string())?;
            }
            let model = doc.build().map_err(|e| e.to_string())?;
            Ok(Self { doc, model })
        })
    }

    /// Complex responses per unit road displacement at `freqs` (Hz): a list of (name, unit,
    /// complex128 array) for every DOF and the asked channels. One call runs on one core, with
    /// the GIL released: call from several threads to use more.
    #[pyo3(signature = (freqs, input = ride::spec::FrfSpec::DEFAULT_INPUT, channels = None))]
    fn frf<'py>(
        &self,
        py: Python<'py>,
        freqs: &Bound<'py, PyAny>,
        input: &str,
        channels: Option<Vec<String>>,
    ) -> PyResult<Bound<'py, PyList>> {
        let f = floats("freqs", freqs)?;
        let channels = channels.unwrap_or_default();
        let out = py.allow_threads(|| guard(|| frf_columns(&self.model, &f, input, &channels)))?;
        let list = PyList::empty(py);
        for (name, unit, v) in out {
            list.append((name, unit, PyArray1::<Complex64>::from_vec(py, v)))?;
        }
        Ok(list)
    }

    /// The modes: a list of dicts with `natural_freq_hz`, `damped_freq_hz`, `damping_ratio`,
    /// `dominant_dof` and `shape` (complex array over the massed DOFs, largest component 1).
    fn modes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let m = py.allow_threads(|| {
            guard(|| ride::modes::vehicle_modes(&self.model).map_err(|e| e.to_string()))
        })?;
        let list = PyList::empty(py);
        for md in &m.modes {
            let d = PyDict::new(py);
            d.set_item("natural_freq_hz", md.natural_freq_hz)?;
            d.set_item("damped_freq_hz", md.damped_freq_hz)?;
            d.set_item("damping_ratio", md.damping_ratio)?;
            d.set_item("dominant_dof", &md.dominant_dof)?;
            d.set_item("dofs", &m.massed_dofs)?;
            d.set_item("shape", PyArray1::<Complex64>::from_vec(py, md.shape.clone()))?;
            list.append(d)?;
        }
        Ok(list)
    }

    /// Seat acceleration and predicted DCI per frequency for heave, pitch, roll or all inputs
    /// at velocity amplitude `velocity` (m/s), with the Stevens parameters of the file
    /// `stevens` or of the CSV text `stevens_csv`: the columns of `ride predict`. Outside the
    /// fitted frequencies a prediction is an error unless `extrapolate` (then it is flagged).
    #[pyo3(signature = (stevens = None, input = ride::spec::PredictSpec::DEFAULT_INPUT, freqs = None, velocity = ride::pipeline::DEFAULT_VELOCITY, extrapolate = false, stevens_csv = None))]
    fn predict<'py>(
        &self,
        py: Python<'py>,
        stevens: Option<PathBuf>,
        input: &str,
        freqs: Option<&Bound<'py, PyAny>>,
        velocity: f64,
        extrapolate: bool,
        stevens_csv: Option<String>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let f = match freqs {
            Some(f) => Some(floats("freqs", f)?),
            None => None,
        };
        let rows = py.allow_threads(|| {
            guard(|| {
                let m = stevens_model(stevens.as_deref(), stevens_csv.as_deref())?
                    .ok_or("stevens: expected the Stevens parameters (a path, a fit or a table)")?;
                predict_rows(&self.model, &m, input, f, velocity, extrapolate)
            })
        })?;
        let d = PyDict::new(py);
        d.set_item("input", rows.input)?;
        d.set_item("flags", rows.flags)?;
        for (k, v) in rows.numbers {
            d.set_item(k, PyArray1::from_vec(py, v))?;
        }
        Ok(d)
    }

    /// Comfort, travel and road holding on an ISO 8608 road: the keys of `ride random-road`'s
    /// JSON (corner metrics of the full vehicle as dicts; `linearisation` for damper curves,
    /// statistically linearised), plus `freq_hz` and `psd` (a dict of channel to PSD array).
    #[pyo3(signature = (road_class, speed, tracks = RoadSpec::DEFAULT_TRACKS, f_min = RoadSpec::DEFAULT_BAND_HZ.0, f_max = RoadSpec::DEFAULT_BAND_HZ.1, points = RoadSpec::DEFAULT_POINTS as i64))]
    fn random_road<'py>(
        &self,
        py: Python<'py>,
        road_class: &str,
        speed: f64,
        tracks: &str,
        f_min: f64,
        f_max: f64,
        points: i64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let r = py.allow_threads(|| {
            guard(|| {
                // a negative count is the caller's error, not an integer overflow
                let points = usize::try_from(points).map_err(|_| {
                    format!("points = {points}: expected a number of frequencies ≥ 2")
                })?;
                let s = RoadSpec {
                    tracks: tracks.into(),
                    f_min,
                    f_max,
                    points,
                    ..RoadSpec::new(road_class, speed)
                }
                .check()
                .map_err(|e| e.to_string())?;
                // damper curves: statistically linearised, as `ride random-road` does
                match ride::random_road::linearise::statistical(&self.model, &s)
                    .map_err(|e| e.to_string())?
                {
                    Some((r, lin)) => {
                        let lin = serde_json::to_string(&lin).map_err(|e| e.to_string())?;
                        Ok((r, Some(lin)))
                    }
                    None => ride::random_road::road_response(&self.model, &s)
                        .map(|r| (r, None))
                        .map_err(|e| e.to_string()),
                }
            })
        })?;
        let (r, lin) = r;
        let d = PyDict::new(py);
        if let Some(lin) = lin {
            d.set_item("linearisation", py.import("json")?.call_method1("loads", (lin,))?)?;
        }
        let metrics = guard(|| r.metrics().map_err(|e| e.to_string()))?;
        for (k, m) in metrics {
            match m {
                ride::random_road::MetricValue::Value(v) => d.set_item(k, v)?,
                ride::random_road::MetricValue::Corners(c) => d.set_item(k, c)?,
            }
        }
        d.set_item("band_hz", (r.band_hz.0, r.band_hz.1))?;
        d.set_item("points", r.freq_hz.len())?;
        let psd = PyDict::new(py);
        for c in &r.channels {
            psd.set_item(&c.name, PyArray1::from_vec(py, c.psd.clone()))?;
        }
        d.set_item("freq_hz", PyArray1::from_vec(py, r.freq_hz.clone()))?;
        d.set_item("psd", psd)?;
        Ok(d)
    }

    /// The time domain (`ride::simulate`): the vehicle driven at `speed` (m/s) over a profile
    /// (the CSV file `profile`, with distance_m and left_m,right_m or elevation_m, or the
    /// columns `columns` = (distance_m, left_m, right_m), m), every `dt` s for `duration` s
    /// (default: until the rear axle leaves the profile). A dict of arrays: `time_s`, every DOF,
    /// and every channel (seat_accel, body_accel, suspension_travel…, tyre_force…), and under
    /// `summary` the run's summary (`ride::simulate::Summary`: the keys and values of
    /// `ride simulate --format json`), with the band DCI when Stevens parameters are given
    /// (`stevens`, a path, or `stevens_csv`, their CSV text). The tyre leaves the road (with
    /// `contact…` channels) unless `linear_tyre`; damper curves and stops act as the vehicle
    /// file gives them (`damper_force…`, `bump_stop_force…`, `rebound_stop_force…`).
    #[pyo3(signature = (profile = None, speed = None, dt = ride::spec::SimSpec::DEFAULT_DT, duration = None, stevens = None, linear_tyre = false, columns = None, stevens_csv = None, speed_profile = None))]
    #[allow(clippy::too_many_arguments)] // Python keyword arguments, each documented
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        profile: Option<PathBuf>,
        speed: Option<f64>,
        dt: f64,
        duration: Option<f64>,
        stevens: Option<PathBuf>,
        linear_tyre: bool,
        columns: Option<(Bound<'py, PyAny>, Bound<'py, PyAny>, Bound<'py, PyAny>)>,
        stevens_csv: Option<String>,
        speed_profile: Option<(Bound<'py, PyAny>, Bound<'py, PyAny>)>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let speed_profile = speed_columns(speed_profile)?;
        let columns = profile_columns(columns)?;
        let (sim, summary) = py.allow_threads(|| {
            guard(|| {
                let (p, s, model) = sim_inputs(
                    profile,
                    columns,
                    stevens.as_deref(),
                    stevens_csv.as_deref(),
                    ride::spec::SimSpec { speed, dt, duration, linear_tyre }
                        .settings(speed_profile)
                        .map_err(|e| e.to_string())?,
                )?;
                let sim =
                    ride::simulate::simulate(&self.model, &p, &s).map_err(|e| e.to_string())?;
                let summary = summarise(&sim, model.as_ref())?;
                Ok((sim, summary))
            })
        })?;
        let d = PyDict::new(py);
        d.set_item("time_s", PyArray1::from_vec(py, sim.time))?;
        for (name, v) in sim.dofs {
            d.set_item(name, PyArray1::from_vec(py, v))?;
        }
        for (name, _, v, _) in sim.channels {
            d.set_item(name, PyArray1::from_vec(py, v))?;
        }
        let json = py.import("json")?;
        d.set_item("summary", json.call_method1("loads", (summary,))?)?;
        Ok(d)
    }

    /// The time domain as `simulate`, streamed: an iterator of chunks of at most `chunk`
    /// samples each (a dict of arrays), computed ahead by one worker thread, so that a run of
    /// any length stays in constant memory; its summary is read after the last chunk.
    #[pyo3(signature = (chunk, profile = None, speed = None, dt = ride::spec::SimSpec::DEFAULT_DT, duration = None, stevens = None, linear_tyre = false, columns = None, stevens_csv = None, speed_profile = None))]
    #[allow(clippy::too_many_arguments)] // Python keyword arguments, each documented
    fn simulate_chunks<'py>(
        &self,
        py: Python<'py>,
        chunk: usize,
        profile: Option<PathBuf>,
        speed: Option<f64>,
        dt: f64,
        duration: Option<f64>,
        stevens: Option<PathBuf>,
        linear_tyre: bool,
        columns: Option<(Bound<'py, PyAny>, Bound<'py, PyAny>, Bound<'py, PyAny>)>,
        stevens_csv: Option<String>,
        speed_profile: Option<(Bound<'py, PyAny>, Bound<'py, PyAny>)>,
    ) -> PyResult<chunks::SimChunks> {
        let speed_profile = speed_columns(speed_profile)?;
        let columns = profile_columns(columns)?;
        let spec = ride::spec::SimSpec { speed, dt, duration, linear_tyre };
        let (p, s, model) = py.allow_threads(|| {
            guard(|| {
                let settings = spec.settings(speed_profile).map_err(|e| e.to_string())?;
                sim_inputs(profile, columns, stevens.as_deref(), stevens_csv.as_deref(), settings)
            })
        })?;
        chunks::SimChunks::start(py, self.model.clone(), p, s, model, chunk)
    }

    fn __repr__(&self) -> String {
        format!("Vehicle.load({:?})  # {}", self.doc.path(), self.kind())
    }
}

/// A profile's columns (distance_m, left_m, right_m) as floats.
#[allow(clippy::type_complexity)]
pub(crate) fn profile_columns(
    cols: Option<(Bound<'_, PyAny>, Bound<'_, PyAny>, Bound<'_, PyAny>)>,
) -> PyResult<Option<(Vec<f64>, Vec<f64>, Vec<f64>)>> {
    let Some((d, l, r)) = cols else { return Ok(None) };
    Ok(Some((floats("distance_m", &d)?, floats("left_m", &l)?, floats("right_m", &r)?)))
}

/// A speed profile from its columns (distance_m, speed_mps), checked.
fn speed_columns(
    cols: Option<(Bound<'_, PyAny>, Bound<'_, PyAny>)>,
) -> PyResult<Option<std::sync::Arc<ride::simulate::SpeedProfile>>> {
    let Some((d, v)) = cols else { return Ok(None) };
    let p = ride::simulate::SpeedProfile::new(floats("distance_m", &d)?, floats("speed_mps", &v)?)
        .map_err(|e| RideError::new_err(format!("speed_profile: {e}")))?;
    Ok(Some(std::sync::Arc::new(p)))
}

/// A simulation's road profile (a path or the profile's columns), its settings and its Stevens
/// model, checked.
type SimInputs = (
    ride::simulate::Profile,
    ride::simulate::SimSettings,
    Option<ride_psycho::stevens::StevensModel>,
);

fn sim_inputs(
    profile: Option<PathBuf>,
    columns: Option<(Vec<f64>, Vec<f64>, Vec<f64>)>,
    stevens: Option<&std::path::Path>,
    stevens_csv: Option<&str>,
    settings: ride::simulate::SimSettings,
) -> Result<SimInputs, String> {
    let model = stevens_model(stevens, stevens_csv)?;
    if let Some(m) = &model {
        ride::random_road::check_rates_seat(m).map_err(|e| e.to_string())?;
    }
    let p = match (profile, columns) {
        (Some(path), None) => ride::simulate::read_profile(&path),
        (None, Some((d, l, r))) => {
            ride::simulate::Profile::from_columns(d, l, r).map_err(ride::Error::from)
        }
        _ => return Err("profile: expected a path or the profile's columns".into()),
    }
    .map_err(|e| e.to_string())?;
    Ok((p, settings, model))
}

/// The summary of a kept simulation as JSON text, from the library's accumulator: the same
/// keys and values as `ride simulate --format json`.
fn summarise(
    sim: &ride::simulate::Simulation,
    stevens: Option<&ride_psycho::stevens::StevensModel>,
) -> Result<String, String> {
    let s = sim.summary(stevens).map_err(|e| e.to_string())?;
    serde_json::to_string(&s).map_err(|e| e.to_string())
}

/// The DOF and channel responses of `frf`, on one core.
fn frf_columns(
    model: &Model,
    f: &[f64],
    input: &str,
    channels: &[String],
) -> Result<Vec<(String, String, Vec<Complex64>)>, String> {
    let spec = ride::spec::FrfSpec {
        input: input.into(),
        grid: ride::spec::GridSpec { freqs: Some(f.to_vec()), ..ride::spec::GridSpec::FRF },
        speed: None,
        channels: channels.to_vec(),
    };
    let grid = spec.grid.grid().map_err(|e| format!("freqs: {e}"))?;
    let pattern = spec.pattern(model).map_err(|e| e.to_string())?;
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().map_err(|e| e.to_string())?;
    pool.install(|| {
        let r = ride::response::frf(model, &pattern, &grid).map_err(|e| e.to_string())?;
        let mut out: Vec<(String, String, Vec<Complex64>)> = r
            .dofs
            .iter()
            .enumerate()
            .map(|(i, d)| {
                let unit = format!("{}/m", r.units[i]);
                (d.clone(), unit, r.values.iter().map(|row| row[i]).collect())
            })
            .collect();
        if !spec.channels.is_empty() {
            let ch = ride::response::channel_frf(model, &pattern, &grid, &spec.channels)
                .map_err(|e| e.to_string())?;
            out.extend(ch.into_iter().map(|c| (c.name, format!("{}/m", c.unit), c.values)));
        }
        Ok(out)
    })
}

/// The columns of `predict`.
struct PredictRows {
    input: Vec<String>,
    flags: Vec<String>,
    numbers: Vec<(&'static str, Vec<f64>)>,
}

/// The Stevens model of a parameters file or of parameters CSV text, if either is given.
fn stevens_model(
    path: Option<&std::path::Path>,
    csv: Option<&str>,
) -> Result<Option<ride_psycho::stevens::StevensModel>, String> {
    use ride_psycho::stevens::{StevensModel, parse_params};
    let model = match (path, csv) {
        (Some(_), Some(_)) => return Err("stevens: give a path or a table, not both".into()),
        (Some(p), None) => ride::perception::read_model(p).map_err(|e| e.to_string())?,
        (None, Some(text)) => parse_params(text)
            .and_then(|fits| StevensModel::new(&fits))
            .map_err(|e| format!("stevens: {e}"))?,
        (None, None) => return Ok(None),
    };
    Ok(Some(model))
}

fn predict_rows(
    model: &Model,
    m: &ride_psycho::stevens::StevensModel,
    input: &str,
    freqs: Option<Vec<f64>>,
    velocity: f64,
    extrapolate: bool,
) -> Result<PredictRows, String> {
    use ride::pipeline::predict_patterns;
    use ride::spec::{GridSpec, PredictSpec};
    let spec = PredictSpec {
        input: input.into(),
        velocity,
        extrapolate,
        grid: GridSpec { freqs, ..GridSpec::PREDICT },
        ..PredictSpec::default()
    };
    let inputs = spec.motions(model).map_err(|e| e.to_string())?;
    let grid = spec.grid.grid().map_err(|e| format!("freqs: {e}"))?;
    let s = spec.settings(model, grid).map_err(|e| e.to_string())?;
    let curves = predict_patterns(model, &inputs, m, &s).map_err(|e| e.to_string())?;
    let mut rows = PredictRows { input: vec![], flags: vec![], numbers: vec![] };
    type Column = (&'static str, fn(&ride::pipeline::Point) -> f64);
    let cols: [Column; 6] = [
        ("freq_hz", |p| p.freq_hz),
        ("accel", |p| p.accel),
        ("accel_rms", |p| p.accel_rms),
        ("dci", |p| p.dci.raw),
        ("dci_rounded", |p| p.dci.rounded),
        ("accel_w", |p| p.accel_w),
    ];
    for (name, f) in cols {
        rows.numbers.push((name, curves.iter().flat_map(|c| c.points.iter().map(f)).collect()));
    }
    for c in &curves {
        for p in &c.points {
            rows.input.push(c.input.to_string());
            rows.flags.push(p.dci.flags.to_text());
        }
    }
    Ok(rows)
}

/// Stevens power-law fits per motion and frequency: the columns of `ride fit-stevens`.
#[pyfunction]
#[pyo3(signature = (motion, freq_hz, accel, dci, subject = None))]
fn fit_stevens<'py>(
    py: Python<'py>,
    motion: &Bound<'py, PyAny>,
    freq_hz: &Bound<'py, PyAny>,
    accel: &Bound<'py, PyAny>,
    dci: &Bound<'py, PyAny>,
    subject: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    use ride_psycho::stevens::{Motion, Rating, fit};
    let (m, f, a, d) = (
        strings("motion", motion)?,
        floats("freq_hz", freq_hz)?,
        floats("accel", accel)?,
        floats("dci", dci)?,
    );
    let s = match subject {
        Some(s) => Some(strings("subject", s)?),
        None => None,
    };
    let fits = py.allow_threads(|| {
        guard(|| {
            let n = m.len();
            if f.len() != n || a.len() != n || d.len() != n || s.as_ref().is_some_and(|s| s.len() != n) {
                return Err(format!("motion, freq_hz, accel, dci (and subject) must have one length, got {n}, {}, {}, {}", f.len(), a.len(), d.len()));
            }
            let ratings = (0..n)
                .map(|i| {
                    let motion = m[i].parse::<Motion>().map_err(|e| format!("row {i}: {e}"))?;
                    let mut r = Rating::new(i, motion, f[i], a[i], d[i]);
                    r.subject = s.as_ref().map(|s| s[i].clone());
                    Ok(r)
                })
                .collect::<Result<Vec<_>, String>>()?;
            fit(&ratings).map_err(|e| e.to_string())
        })
    })?;
    let out = PyDict::new(py);
    out.set_item("motion", fits.iter().map(|x| x.motion.to_string()).collect::<Vec<_>>())?;
    let names = &ride_psycho::stevens::PARAMS_COLUMNS[1..14];
    for (k, name) in names.iter().enumerate() {
        out.set_item(*name, PyArray1::from_vec(py, fits.iter().map(|x| x.values()[k]).collect()))?;
    }
    out.set_item("stimulus", fits.iter().map(|x| x.stimulus.to_string()).collect::<Vec<_>>())?;
    out.set_item("ci_method", fits.iter().map(|x| x.ci_method.name()).collect::<Vec<_>>())?;
    Ok(out)
}

/// Heave, pitch and roll of four wheel inputs (FL, RL, RR, FR, m) and the warp residual
/// (eq. 10), for track and wheelbase in m.
#[pyfunction]
fn decompose<'py>(
    py: Python<'py>,
    track: f64,
    wheelbase: f64,
    wheels: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyDict>> {
    let w = floats("wheels", wheels)?;
    let d = guard(|| {
        let x: [f64; 4] = w
            .as_slice()
            .try_into()
            .map_err(|_| format!("wheels: expected 4 values (FL, RL, RR, FR), got {}", w.len()))?;
        if let Some(v) = x.iter().find(|v| !v.is_finite()) {
            return Err(format!("wheels: {v} is not a finite displacement"));
        }
        let map =
            ride_road::wheel_map::WheelMap::new(track, wheelbase).map_err(|e| e.to_string())?;
        Ok(map.decompose(x))
    })?;
    let out = PyDict::new(py);
    out.set_item("heave", d.heave)?;
    out.set_item("pitch", d.pitch)?;
    out.set_item("roll", d.roll)?;
    out.set_item("residual", PyArray1::from_vec(py, d.residual.to_vec()))?;
    out.set_item("residual_norm", d.residual_norm)?;
    Ok(out)
}

/// The native module.
#[pymodule]
fn _ride(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Vehicle>()?;
    m.add_function(wrap_pyfunction!(optimize::optimize, m)?)?;
    m.add_function(wrap_pyfunction!(optimize::pareto, m)?)?;
    m.add_function(wrap_pyfunction!(fit_stevens, m)?)?;
    iso2631::register(m)?;
    profile::register(m)?;
    study::register(m)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(decompose, m)?)?;
    m.add("RideError", m.py().get_type::<RideError>())?;
    Ok(())
}
