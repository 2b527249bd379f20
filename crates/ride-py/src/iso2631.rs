//! The ISO 2631 functions of the Python module: weightings, the ISO 2631-1 evaluation with
//! health and SEAT, and the ISO 2631-5 multiple-shock assessment. Each converts, checks its
//! arrays and calls `ride_psycho::iso2631`.

use crate::{floats, guard};
use numpy::{Complex64, PyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The complex ISO 2631-1 weighting `curve` (Wk, Wd, Wf, Wc, We, Wj, Wb) at `freqs` (Hz).
#[pyfunction]
fn iso2631_weighting<'py>(
    py: Python<'py>,
    curve: &str,
    freqs: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<Complex64>>> {
    let f = floats("freqs", freqs)?;
    let w = guard(|| {
        let w: ride_psycho::iso2631::Weighting = curve.parse().map_err(|e| format!("{e}"))?;
        if let Some(x) = f.iter().find(|x| !(x.is_finite() && **x > 0.0)) {
            return Err(format!("freqs: {x} is not a finite frequency > 0 Hz"));
        }
        Ok(f.iter().map(|x| w.response(*x)).collect::<Vec<_>>())
    })?;
    Ok(PyArray1::from_vec(py, w))
}

/// The ISO 2631-1 time-domain evaluation of acceleration `a` (m/s²) sampled at the uniform
/// times `t` (s) with weighting `curve`: a_w, peak, crest factor, MTVV (running r.m.s., τ s),
/// VDV, MSDV, duration, sampling rate and the 6.3.3 flags.
#[pyfunction]
#[pyo3(signature = (t, a, curve = "Wk", tau = 1.0))]
fn iso2631_evaluate<'py>(
    py: Python<'py>,
    t: &Bound<'py, PyAny>,
    a: &Bound<'py, PyAny>,
    curve: &str,
    tau: f64,
) -> PyResult<Bound<'py, PyDict>> {
    use ride_psycho::iso2631::{Integration, Weighting, evaluate};
    let (t, a) = (floats("t", t)?, floats("a", a)?);
    let e = py.allow_threads(|| {
        guard(|| {
            let w: Weighting = curve.parse().map_err(|e| format!("{e}"))?;
            if t.len() != a.len() || t.len() < 2 {
                return Err(format!(
                    "t and a: expected one length of at least 2, got {} and {}",
                    t.len(),
                    a.len()
                ));
            }
            let dt = ride::timeseries::sampling_interval(&t).map_err(|e| format!("t: {e}"))?;
            ride_psycho::iso2631::check_rate(1.0 / dt).map_err(|e| format!("t: {e}"))?;
            evaluate(w, &a, 1.0 / dt, tau, Integration::Linear).map_err(|e| e.to_string())
        })
    })?;
    let d = PyDict::new(py);
    for (k, v) in [
        ("a_w", e.a_w),
        ("peak", e.peak),
        ("peak_unweighted", e.peak_unweighted),
        ("crest_factor", e.crest_factor),
        ("mtvv", e.mtvv),
        ("vdv", e.vdv),
        ("msdv", e.msdv),
        ("duration_s", e.duration_s),
        ("fs_hz", e.fs_hz),
    ] {
        d.set_item(k, v)?;
    }
    let mut flags = vec![];
    if e.flags.crest_factor_above_9 {
        flags.push("crest_factor_above_9");
    }
    if e.flags.mtvv_ratio_above_1_5 {
        flags.push("mtvv_ratio_above_1_5");
    }
    if e.flags.vdv_ratio_above_1_75 {
        flags.push("vdv_ratio_above_1_75");
    }
    d.set_item("flags", flags)?;
    Ok(d)
}

/// The uniform sampling rate of times `t`, Hz, for `n` samples at least `min_hz`.
fn rate(t: &[f64], n: usize, min_hz: f64) -> Result<f64, String> {
    if t.len() != n || t.len() < 2 {
        return Err(format!(
            "t and the accelerations: expected one length of at least 2, got {} and {n}",
            t.len()
        ));
    }
    let dt = ride::timeseries::sampling_interval(t).map_err(|e| format!("t: {e}"))?;
    if 1.0 / dt < min_hz {
        return Err(format!("t: sampled at {} Hz: at least {min_hz} Hz is needed", 1.0 / dt));
    }
    Ok(1.0 / dt)
}

/// A serialisable result as a Python dict, through JSON.
fn to_dict<'py>(py: Python<'py>, v: &impl serde::Serialize) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(v)
        .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
    py.import("json")?.call_method1("loads", (text,))
}

/// ISO 2631-5:2018 multiple shocks of a seat's vertical acceleration `a` (m/s², zero mean)
/// at uniform times `t` (s, ≥ 160 Hz), for a `sex` ("male", "female") exposed from
/// `age_start` for `years` of `days_per_year`, the record standing for `daily_exposure_s`
/// a day (None: the record is the day). A dict: exposure, measured_s, peaks, peak_max, d_z,
/// d_zd, s_d (MPa), r, probability, risk_levels.
#[pyfunction]
#[pyo3(signature = (t, a, sex = "male", age_start = 20.0, years = 20, days_per_year = 120.0, daily_exposure_s = None))]
fn iso2631_shock<'py>(
    py: Python<'py>,
    t: &Bound<'py, PyAny>,
    a: &Bound<'py, PyAny>,
    sex: &str,
    age_start: f64,
    years: i64,
    days_per_year: f64,
    daily_exposure_s: Option<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    use ride_psycho::iso2631::shock::{Exposure, assess};
    let (t, a) = (floats("t", t)?, floats("a", a)?);
    let r = py.allow_threads(|| {
        guard(|| {
            let sex = sex.parse().map_err(|e| format!("sex: {e}"))?;
            let years = u32::try_from(years)
                .map_err(|_| format!("years = {years}: expected a number of years ≥ 1"))?;
            let e = Exposure {
                sex,
                start_age_years: age_start,
                years,
                days_per_year,
                daily_exposure_s,
            };
            let fs = rate(&t, a.len(), ride_psycho::iso2631::shock::MIN_FS_HZ)?;
            assess(&a, fs, &e).map_err(|e| e.to_string())
        })
    })?;
    to_dict(py, &r)
}

/// The ISO 2631-1 health assessment (clause 7, Annex B) of axes given as a dict
/// {"x": ax, "y": ay, "z": az} (m/s², any of them) at uniform times `t` (s): x and y weighted
/// Wd with k = 1.4, z Wk with k = 1, the dominant axis, and with `exposure_hours` a day the
/// A(8) and exposure VDV against Directive 2002/44/EC and the health guidance caution zone.
#[pyfunction]
#[pyo3(signature = (t, axes, exposure_hours = None))]
fn iso2631_health<'py>(
    py: Python<'py>,
    t: &Bound<'py, PyAny>,
    axes: &Bound<'py, PyDict>,
    exposure_hours: Option<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    use ride_psycho::iso2631::{Integration, Weighting, evaluate, health::health};
    let t = floats("t", t)?;
    let mut series = vec![];
    for (k, v) in axes.iter() {
        let name: String = k.extract()?;
        series.push((name.clone(), floats(&name, &v)?));
    }
    let h = py.allow_threads(|| {
        guard(|| {
            if let Some(h) = exposure_hours
                && !(h.is_finite() && h > 0.0 && h <= 24.0)
            {
                return Err(format!("exposure_hours = {h}: expected 0 < H ≤ 24 hours a day"));
            }
            let mut evaluated = vec![];
            for (name, a) in &series {
                let (axis, w) = match name.as_str() {
                    "x" | "y" => (name.chars().next().unwrap_or('x'), Weighting::Wd),
                    "z" => ('z', Weighting::Wk),
                    other => return Err(format!("axes: `{other}`: expected x, y or z")),
                };
                let fs = rate(&t, a.len(), ride_psycho::iso2631::MIN_RATE_HZ)?;
                let e = evaluate(w, a, fs, 1.0, Integration::Linear)
                    .map_err(|e| format!("{name}: {e}"))?;
                evaluated.push((axis, e));
            }
            let by_axis: Vec<(char, &_)> = evaluated.iter().map(|(a, e)| (*a, e)).collect();
            health(&by_axis, exposure_hours).ok_or_else(|| "axes: expected x, y or z".into())
        })
    })?;
    to_dict(py, &h)
}

/// SEAT (ISO 10326-1), %: the Wk-weighted r.m.s. of the seat-surface vertical acceleration
/// `seat` over the floor's `floor` (m/s², uniform times `t`, s).
#[pyfunction]
fn iso2631_seat(
    t: &Bound<'_, PyAny>,
    seat: &Bound<'_, PyAny>,
    floor: &Bound<'_, PyAny>,
) -> PyResult<f64> {
    use ride_psycho::iso2631::{Integration, Weighting, evaluate};
    let (t, s, f) = (floats("t", t)?, floats("seat", seat)?, floats("floor", floor)?);
    guard(|| {
        let fs = rate(&t, s.len(), ride_psycho::iso2631::MIN_RATE_HZ)?;
        rate(&t, f.len(), ride_psycho::iso2631::MIN_RATE_HZ)?;
        let a_w = |x: &[f64], name: &str| {
            evaluate(Weighting::Wk, x, fs, 1.0, Integration::Linear)
                .map(|e| e.a_w)
                .map_err(|e| format!("{name}: {e}"))
        };
        let (seat, floor) = (a_w(&s, "seat")?, a_w(&f, "floor")?);
        if floor <= 0.0 {
            return Err("floor: the floor does not move (a_w = 0): SEAT is undefined".into());
        }
        Ok(100.0 * seat / floor)
    })
}

/// Adds the functions to the native module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(iso2631_weighting, m)?)?;
    m.add_function(wrap_pyfunction!(iso2631_evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(iso2631_shock, m)?)?;
    m.add_function(wrap_pyfunction!(iso2631_health, m)?)?;
    m.add_function(wrap_pyfunction!(iso2631_seat, m)?)?;
    Ok(())
}
