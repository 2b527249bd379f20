//! Modal analysis and calibration of vehicle files.

use crate::vehicle::{Override, Vehicle, VehicleDoc};
use crate::{Error, Result};
use ride_model::{CalibrationReport, MaxwellForm, ModalAnalysis, ModelError, calibrate, modes};

/// Modes of a vehicle, from the explicit (first-order) form.
///
/// # Errors
/// [`Error::Model`] if the eigen-decomposition fails.
pub fn vehicle_modes(v: &Vehicle) -> Result<ModalAnalysis> {
    Ok(modes(&v.system(MaxwellForm::Explicit)?)?)
}

/// A calibration target: the natural frequency of the mode named by its dominant DOF.
#[derive(Debug, Clone, PartialEq)]
pub struct Target {
    /// DOF naming the mode, for example `seat_pitch`.
    pub dof: String,
    /// Target undamped natural frequency, Hz.
    pub freq_hz: f64,
}

impl Target {
    /// Parses `DOF=HZ`.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for a malformed target.
    pub fn parse(s: &str) -> Result<Self> {
        let bad = || Error::setting("target", s, "DOF=HZ, for example seat_pitch=6.5");
        let (d, f) = s.split_once('=').ok_or_else(bad)?;
        let f: f64 = f.trim().parse().map_err(|_| bad())?;
        if !(f.is_finite() && f > 0.0) {
            return Err(bad());
        }
        Ok(Self { dof: d.trim().into(), freq_hz: f })
    }
}

/// The natural frequency of the mode named by each target's DOF.
fn target_freqs(v: &Vehicle, targets: &[Target]) -> ride_model::Result<Vec<f64>> {
    let m = match v {
        Vehicle::QuarterCar(q) => modes(&q.assemble(MaxwellForm::Explicit)?)?,
        Vehicle::FullVehicle(f) => modes(&f.assemble(MaxwellForm::Explicit)?)?,
    };
    targets
        .iter()
        .map(|t| {
            m.mode_of(&t.dof).map(|md| md.natural_freq_hz).ok_or_else(|| ModelError::Refused {
                values: vec![],
                reason: format!(
                    "no mode is dominated by `{}`; DOFs are {}",
                    t.dof,
                    m.massed_dofs.join(", ")
                ),
            })
        })
        .collect()
}

/// Finds values of the `free` keys (positive parameters, started from the file's values) that
/// put each target's mode at its frequency, to within `tolerance_hz`.
///
/// # Errors
/// [`Error::Override`] for a free key the file does not hold as a number, [`Error::Model`] when the
/// targets cannot be reached.
pub fn calibrate_doc(
    doc: &VehicleDoc,
    free: &[String],
    targets: &[Target],
    tolerance_hz: f64,
) -> Result<CalibrationReport> {
    let start: Vec<f64> = free
        .iter()
        .map(|k| {
            doc.number(k).ok_or_else(|| Error::Override {
                spec: k.clone(),
                message: format!("{} has no numeric key `{k}` to calibrate", doc.path().display()),
            })
        })
        .collect::<Result<_>>()?;
    // every target must name a mode of the file's own design
    let base = vehicle_modes(&doc.build()?)?;
    if let Some(t) = targets.iter().find(|t| base.mode_of(&t.dof).is_none()) {
        return Err(Error::unknown("target DOF", &t.dof, &base.massed_dofs));
    }
    let eval = |x: &[f64]| -> ride_model::Result<Vec<f64>> {
        let mut d = doc.clone();
        for (k, v) in free.iter().zip(x) {
            d.set(&Override::number(k, *v))
                .map_err(|e| ModelError::Refused { values: x.to_vec(), reason: e.to_string() })?;
        }
        let v = d
            .build()
            .map_err(|e| ModelError::Refused { values: x.to_vec(), reason: e.to_string() })?;
        target_freqs(&v, targets)
    };
    let t: Vec<f64> = targets.iter().map(|t| t.freq_hz).collect();
    // the solver's message gives values in the order of `free` and `targets`: name them
    calibrate(eval, &start, &t, tolerance_hz).map_err(|reason| Error::Calibration {
        free: free.to_vec(),
        targets: targets.iter().map(|t| format!("{} = {} Hz", t.dof, t.freq_hz)).collect(),
        reason: Box::new(reason),
    })
}

/// The text of the vehicle file `text` (read from `path`) with the calibrated values written in:
/// every numeric or string override in `overrides` (the `--set` values the run used), then the
/// free keys at their identified values, with a `meta.calibration` note saying how they were
/// obtained. Comments and layout are kept ([`crate::vehicle::edit_text`]), and the result is
/// checked to build.
///
/// # Errors
/// [`Error::File`] if `text` is not a vehicle file or a key's table is missing.
pub fn calibrated_text(
    text: &str,
    path: &std::path::Path,
    overrides: &[Override],
    free: &[String],
    targets: &[Target],
    report: &CalibrationReport,
) -> Result<String> {
    // parameters are real numbers: an integer override (`seat.mass=90`) is written as 90.0
    let mut values: Vec<(String, toml::Value)> = overrides
        .iter()
        .map(|o| match o.value {
            toml::Value::Integer(i) => (o.key.clone(), toml::Value::Float(i as f64)),
            ref v => (o.key.clone(), v.clone()),
        })
        .collect();
    values.extend(free.iter().cloned().zip(report.values.iter().map(|v| toml::Value::Float(*v))));
    let reached: Vec<String> = targets
        .iter()
        .zip(&report.achieved)
        .map(|(t, v)| format!("the {} mode is at {v:.4} Hz (target {} Hz)", t.dof, t.freq_hz))
        .collect();
    let note = format!(
        "{} identified by `ride calibrate` (Gauss-Newton in log-parameters on the first-order modes) so that {}; largest error {:.1e} Hz",
        free.join(", "),
        reached.join(" and "),
        report.max_error
    );
    crate::vehicle::edit_text(text, path, &values, "calibration", &note)
}
