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

/// A calibration target (`ride calibrate --target NAME=VALUE`).
#[derive(Debug, Clone, PartialEq)]
pub struct Target {
    /// The name as written: a DOF (`body_heave`), a DOF's damping ratio (`body_heave.zeta`),
    /// or an axle's ride frequency (`front_ride`, `rear_ride`; `ride` for the quarter car).
    pub name: String,
    /// What the name stands for.
    pub quantity: TargetQuantity,
    /// The target: Hz for a frequency, 1 for a damping ratio.
    pub value: f64,
}

/// What a [`Target`] sets.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum TargetQuantity {
    /// The undamped natural frequency |λ|/2π of the mode this DOF dominates, Hz.
    ModeFrequency(String),
    /// The damping ratio −Re λ/|λ| of the mode this DOF dominates.
    DampingRatio(String),
    /// The mean ride frequency of these corners, as `ride static` defines it, Hz.
    RideFrequency(&'static [&'static str]),
}

impl Target {
    /// Parses `DOF=HZ`, `DOF.zeta=RATIO`, `front_ride=HZ`, `rear_ride=HZ` or `ride=HZ`.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for a malformed target or a damping ratio outside (0, 1).
    pub fn parse(s: &str) -> Result<Self> {
        let bad = || {
            Error::setting(
                "target",
                s,
                "DOF=HZ, DOF.zeta=RATIO, front_ride=HZ, rear_ride=HZ or ride=HZ, for example \
                 seat_pitch=6.5 or body_heave.zeta=0.3",
            )
        };
        let (d, f) = s.split_once('=').ok_or_else(bad)?;
        let (name, value) = (d.trim(), f.trim().parse::<f64>().map_err(|_| bad())?);
        if !(value.is_finite() && value > 0.0) || name.is_empty() {
            return Err(bad());
        }
        let quantity = match (name, name.strip_suffix(".zeta")) {
            ("front_ride", _) => TargetQuantity::RideFrequency(&["fl", "fr"]),
            ("rear_ride", _) => TargetQuantity::RideFrequency(&["rl", "rr"]),
            ("ride", _) => TargetQuantity::RideFrequency(&["wheel"]),
            (_, Some(dof)) if value < 1.0 => TargetQuantity::DampingRatio(dof.into()),
            (_, Some(_)) => return Err(bad()),
            _ => TargetQuantity::ModeFrequency(name.into()),
        };
        Ok(Self { name: name.into(), quantity, value })
    }

    /// The natural frequency `hz` of the mode `dof` dominates.
    pub fn mode(dof: &str, hz: f64) -> Self {
        Self { name: dof.into(), quantity: TargetQuantity::ModeFrequency(dof.into()), value: hz }
    }

    /// The target's unit: `Hz`, or `1` for a damping ratio.
    pub fn unit(&self) -> &'static str {
        match self.quantity {
            TargetQuantity::DampingRatio(_) => "1",
            _ => "Hz",
        }
    }
}

/// Each target's value on `v`.
fn target_values(v: &Vehicle, targets: &[Target]) -> ride_model::Result<Vec<f64>> {
    let is_ride = |t: &Target| matches!(t.quantity, TargetQuantity::RideFrequency(_));
    let m = if !targets.iter().all(is_ride) {
        Some(match v {
            Vehicle::QuarterCar(q) => modes(&q.assemble(MaxwellForm::Explicit)?)?,
            Vehicle::FullVehicle(f) => modes(&f.assemble(MaxwellForm::Explicit)?)?,
        })
    } else {
        None
    };
    let refused = |reason: String| ModelError::Refused { values: vec![], reason };
    let statics = if targets.iter().any(is_ride) {
        Some(crate::statics::statics(v).map_err(|e| refused(e.to_string()))?)
    } else {
        None
    };
    targets
        .iter()
        .map(|t| {
            let mode = |dof: &str| {
                m.as_ref().and_then(|m| m.mode_of(dof)).ok_or_else(|| {
                    let known = m.as_ref().map(|m| m.massed_dofs.join(", ")).unwrap_or_default();
                    refused(format!("no mode is dominated by `{dof}`; DOFs are {known}"))
                })
            };
            match &t.quantity {
                TargetQuantity::ModeFrequency(d) => mode(d).map(|md| md.natural_freq_hz),
                TargetQuantity::DampingRatio(d) => mode(d).map(|md| md.damping_ratio),
                TargetQuantity::RideFrequency(corners) => {
                    let f: Vec<f64> = statics
                        .iter()
                        .flat_map(|s| &s.corners)
                        .filter(|c| corners.contains(&c.corner.as_str()))
                        .map(|c| c.ride_frequency_hz)
                        .collect();
                    if f.is_empty() {
                        return Err(refused(format!(
                            "`{}` names corners this model does not have (front_ride and \
                             rear_ride are the full vehicle's, ride the quarter car's)",
                            t.name
                        )));
                    }
                    Ok(f.iter().sum::<f64>() / f.len() as f64)
                }
            }
        })
        .collect()
}

/// Finds values of the `free` keys (positive parameters, started from the file's values) that
/// put each target at its value ([`Target`]), each to within `tolerance` in its unit (Hz, or 1
/// for a damping ratio).
///
/// # Errors
/// [`Error::Override`] for a free key the file does not hold as a number, [`Error::Model`] when the
/// targets cannot be reached ([`Error::Calibration`] then says what each free key moves, and
/// whether the targets outnumber the keys); [`Error::UnknownName`] for a DOF no mode has;
/// [`Error::InvalidSetting`] (`target`) for an axle the model does not have.
pub fn calibrate_doc(
    doc: &VehicleDoc,
    free: &[String],
    targets: &[Target],
    tolerance: f64,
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
    // every target must name a mode, or corners, of the file's own design
    let base = doc.build()?;
    let modal = vehicle_modes(&base)?;
    for t in targets {
        match &t.quantity {
            TargetQuantity::ModeFrequency(d) | TargetQuantity::DampingRatio(d)
                if modal.mode_of(d).is_none() =>
            {
                return Err(Error::unknown("target DOF", d, &modal.massed_dofs));
            }
            _ => {}
        }
    }
    target_values(&base, targets)
        .map_err(|e| Error::setting("target", e.to_string(), "a target of this model"))?;
    let eval = |x: &[f64]| -> ride_model::Result<Vec<f64>> {
        let mut d = doc.clone();
        for (k, v) in free.iter().zip(x) {
            d.set(&Override::number(k, *v))
                .map_err(|e| ModelError::Refused { values: x.to_vec(), reason: e.to_string() })?;
        }
        let v = d
            .build()
            .map_err(|e| ModelError::Refused { values: x.to_vec(), reason: e.to_string() })?;
        target_values(&v, targets)
    };
    let t: Vec<f64> = targets.iter().map(|t| t.value).collect();
    // the solver's message gives values in the order of `free` and `targets`: name them
    calibrate(eval, &start, &t, tolerance).map_err(|reason| Error::Calibration {
        free: free.to_vec(),
        targets: targets.iter().map(|t| format!("{} = {} {}", t.name, t.value, t.unit())).collect(),
        reason: Box::new(reason),
        explanation: explain(&eval, &start, free, targets),
    })
}

/// What each free key can move, at the file's design: each target's change when a key is
/// doubled (a forward difference in ln x), and whether there are more targets than keys.
fn explain(
    eval: &impl Fn(&[f64]) -> ride_model::Result<Vec<f64>>,
    start: &[f64],
    free: &[String],
    targets: &[Target],
) -> String {
    let mut out = String::new();
    if targets.len() > free.len() {
        out.push_str(&format!(
            ". Over-determined: {} targets for {} free key(s); give as many free keys as targets",
            targets.len(),
            free.len()
        ));
    }
    let Ok(g0) = eval(start) else { return out };
    let h: f64 = 1e-4;
    let mut moves = vec![];
    for (j, key) in free.iter().enumerate() {
        let mut x = start.to_vec();
        x[j] *= h.exp();
        let Ok(g) = eval(&x) else { continue };
        let per: Vec<String> = targets
            .iter()
            .zip(g.iter().zip(&g0))
            .map(|(t, (a, b))| {
                format!("{} by {:+.3} {}", t.name, (a - b) / h * std::f64::consts::LN_2, t.unit())
            })
            .collect();
        moves.push(format!("doubling {key} moves {}", per.join(", ")));
    }
    if !moves.is_empty() {
        out.push_str(&format!(". At the file's design, {}", moves.join("; ")));
    }
    out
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
        .map(|(t, v)| format!("{} is {v:.4} {u} (target {} {u})", t.name, t.value, u = t.unit()))
        .collect();
    let note = format!(
        "{} identified by `ride calibrate` (Gauss-Newton in log-parameters on the first-order modes and the static ride frequencies) so that {}; largest error {:.1e}",
        free.join(", "),
        reached.join(" and "),
        report.max_error
    );
    crate::vehicle::edit_text(text, path, &values, "calibration", &note)
}
