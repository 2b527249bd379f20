//! `ride.profile`: the generated road profiles of `ride profile`
//! (`ride::simulate::generate`), as arrays.

use crate::{RideError, guard};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use ride::simulate::generate::{EventTrack, ProfileSpec, ShapeSettings};

/// A profile of `kind` (iso8608, bump, pothole, step, ramp or sine) `length` m long every `dx`
/// m: a dict of `distance_m`, `left_m` and `right_m` arrays (m).
#[pyfunction]
#[pyo3(signature = (kind, length, dx = 0.05, road_class = "C", seed = 7, tracks = "independent", height = 0.05, width = 1.0, at = 10.0, amplitude = 0.01, wavelength = 10.0, track = "both"))]
#[allow(clippy::too_many_arguments)] // Python keyword arguments, each documented
fn generate_profile<'py>(
    py: Python<'py>,
    kind: &str,
    length: f64,
    dx: f64,
    road_class: &str,
    seed: u64,
    tracks: &str,
    height: f64,
    width: f64,
    at: f64,
    amplitude: f64,
    wavelength: f64,
    track: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let settings = ShapeSettings {
        class: road_class.into(),
        tracks: tracks.into(),
        seed,
        height,
        width,
        at,
        amplitude,
        wavelength,
    };
    let err = |e: ride::Error| RideError::new_err(e.to_string());
    let shape = settings.shape(kind).map_err(err)?;
    let track: EventTrack = track.parse().map_err(err)?;
    let spec = ProfileSpec { shape, length, dx, track };
    let p = py.allow_threads(|| guard(|| spec.generate().map_err(|e| e.to_string())))?;
    let d = PyDict::new(py);
    d.set_item("distance_m", PyArray1::from_vec(py, p.distance))?;
    d.set_item("left_m", PyArray1::from_vec(py, p.left))?;
    d.set_item("right_m", PyArray1::from_vec(py, p.right))?;
    Ok(d)
}

/// The roughness (JSON text, `ride roughness --format json` without its `profile` and
/// `units`) of a profile file or of its columns (distance_m, left_m, right_m).
#[pyfunction]
#[pyo3(signature = (profile = None, columns = None))]
fn roughness(
    py: Python<'_>,
    profile: Option<std::path::PathBuf>,
    columns: Option<(Bound<'_, PyAny>, Bound<'_, PyAny>, Bound<'_, PyAny>)>,
) -> PyResult<String> {
    let columns = crate::profile_columns(columns)?;
    py.allow_threads(|| {
        guard(|| {
            let (p, name) = match (profile, columns) {
                (Some(path), None) => {
                    let name = path.display().to_string();
                    (ride::simulate::read_profile(&path), name)
                }
                (None, Some((d, l, r))) => (
                    ride::simulate::Profile::from_columns(d, l, r).map_err(ride::Error::from),
                    "profile".into(),
                ),
                _ => return Err("profile: expected a path or the profile's columns".into()),
            };
            let p = p.map_err(|e| e.to_string())?;
            let r = ride::roughness::roughness(&p).map_err(|e| format!("{name}: {e}"))?;
            serde_json::to_string(&r).map_err(|e| e.to_string())
        })
    })
}

/// The wheel tracks of an OpenCRG file: a dict of `distance_m`, `left_m`, `right_m` arrays (m)
/// and `filled`, the count of missing values that took their nearest neighbour's.
#[pyfunction]
#[pyo3(signature = (path, track_offset = 0.0, left = 0.75, right = 0.75))]
fn read_crg<'py>(
    py: Python<'py>,
    path: std::path::PathBuf,
    track_offset: f64,
    left: f64,
    right: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let t = ride::simulate::CrgTracks { centre: track_offset, left, right };
    let (p, filled) = py.allow_threads(|| {
        guard(|| ride::simulate::profile_from_crg(&path, t).map_err(|e| e.to_string()))
    })?;
    let d = PyDict::new(py);
    d.set_item("distance_m", PyArray1::from_vec(py, p.distance))?;
    d.set_item("left_m", PyArray1::from_vec(py, p.left))?;
    d.set_item("right_m", PyArray1::from_vec(py, p.right))?;
    d.set_item("filled", filled)?;
    Ok(d)
}

/// Adds the profile functions to the native module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(generate_profile, m)?)?;
    m.add_function(wrap_pyfunction!(roughness, m)?)?;
    m.add_function(wrap_pyfunction!(read_crg, m)?)
}
