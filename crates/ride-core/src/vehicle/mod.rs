//! Vehicle files: TOML with a `kind`, an optional `[meta]` table and the model's parameters,
//! plus `--set KEY=VALUE` overrides on dotted paths.

use crate::{Error, Result};
use ride_model::{
    FullVehicle, FullVehicleParams, MaxwellForm, QuarterCar, QuarterCarParams, System,
};
use ride_road::{Pattern, Side, Wheel};
use std::path::{Path, PathBuf};

mod deserialize;
mod key_units;
mod overrides;

use deserialize::{Built, deserialize};

pub use key_units::key_unit;
pub use overrides::Override;
pub use overrides::as_number;

/// The model held by a vehicle file.
#[derive(Debug, Clone, PartialEq)]
// a vehicle is built once per design and held by reference; boxing would only add a pointer
#[allow(clippy::large_enum_variant)]
pub enum Vehicle {
    /// `kind = "quarter_car"`: 3 DOF, Tables 1 and 2.
    QuarterCar(QuarterCar),
    /// `kind = "full_vehicle"`: 10 DOF, Table 4.
    FullVehicle(FullVehicle),
}

/// A named input pattern over the road inputs of a vehicle (`docs/model.md`, "Road inputs").
#[derive(Debug, Clone, PartialEq)]
pub struct InputPattern {
    /// The pattern.
    pub pattern: Pattern,
    /// Displacement per road input, m (unit amplitude at every wheel involved).
    pub weights: Vec<f64>,
    /// How long the rear wheels lag the front ones, s: wheelbase/V on a road at speed V, 0 for
    /// the paper's in-phase inputs.
    pub rear_delay_s: f64,
}

impl InputPattern {
    /// The complex input per road input at `omega` (rad/s): the weights, the rear wheels (RL,
    /// RR: inputs 1 and 2 of four) delayed by `rear_delay_s`. Writes into `u` (one per input).
    pub fn at(&self, omega: f64, u: &mut [ride_model::C64]) {
        let lag = ride_model::C64::from_polar(1.0, -omega * self.rear_delay_s);
        let wheels: &[Wheel] = if self.weights.len() == 4 { &Wheel::ALL } else { &[Wheel::Fl] };
        for ((o, p), w) in u.iter_mut().zip(&self.weights).zip(wheels) {
            *o = if w.is_rear() { lag * *p } else { ride_model::C64::new(*p, 0.0) };
        }
    }

    /// The pattern as on a road at `speed` (m/s): the rear wheels lag the front ones by
    /// wheelbase/V (full vehicle; the quarter car has one input and no lag).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for a speed that is not finite and > 0.
    pub fn at_speed(mut self, vehicle: &Vehicle, speed: f64) -> Result<Self> {
        self.rear_delay_s = vehicle.rear_delay(speed)?;
        Ok(self)
    }
}

impl Vehicle {
    /// The wheelbase l₁ + l₂, m; 0 for the quarter car, whose one wheel has nothing to follow.
    /// The one place the toolkit computes it.
    pub fn wheelbase(&self) -> f64 {
        match self {
            Vehicle::FullVehicle(f) => f.params().geometry.wheelbase(),
            Vehicle::QuarterCar(_) => 0.0,
        }
    }

    /// The left and right wheel tracks' distances from the vehicle's centre line, m (b₂, b₁;
    /// 0 and 0 for the quarter car, which runs on one track).
    pub fn track_offsets(&self) -> (f64, f64) {
        match self {
            Vehicle::FullVehicle(f) => f.params().geometry.track_offsets(),
            Vehicle::QuarterCar(_) => (0.0, 0.0),
        }
    }

    /// The tyres' footprint length, m, for `envelope = "footprint"` (`ride_model::contact`);
    /// `None` for point contact.
    pub fn footprint_length(&self) -> Option<f64> {
        match self {
            Vehicle::FullVehicle(f) => f.params().tyre.footprint_length,
            Vehicle::QuarterCar(q) => q.params().tyre.footprint_length,
        }
    }

    /// The track b₁ + b₂ (distance between the left and right wheels), m; 0 for the quarter car.
    pub fn track(&self) -> f64 {
        match self {
            Vehicle::FullVehicle(f) => f.params().geometry.track(),
            Vehicle::QuarterCar(_) => 0.0,
        }
    }

    /// The wheels, one per road input in the model's input order: FL, RL, RR, FR for the full
    /// vehicle; the quarter car's one wheel runs in the left track as `Wheel::Fl`.
    pub fn wheels(&self) -> &'static [Wheel] {
        match self {
            Vehicle::FullVehicle(_) => &Wheel::ALL,
            Vehicle::QuarterCar(_) => &[Wheel::Fl],
        }
    }

    /// How long the rear wheels lag the front ones at `speed` (m/s), wheelbase/V, s.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (`speed`) for a speed that is not finite and > 0.
    pub fn rear_delay(&self, speed: f64) -> Result<f64> {
        if !(speed.is_finite() && speed > 0.0) {
            return Err(Error::setting("speed", speed, "a finite value > 0 m/s"));
        }
        Ok(self.wheelbase() / speed)
    }

    /// The road elevation under each wheel (m), in [`Vehicle::wheels`]' order, with the front
    /// axle at distance `front_x` (m) along `profile`: the rear wheels a wheelbase behind, the
    /// left wheels on the left track.
    pub fn road_under_wheels(
        &self,
        profile: &ride_road::track::Profile,
        front_x: f64,
        out: &mut [f64],
    ) {
        let wheelbase = self.wheelbase();
        for (o, w) in out.iter_mut().zip(self.wheels()) {
            let x = if w.is_rear() { front_x - wheelbase } else { front_x };
            *o = profile.at(w.side() == Side::Right, x);
        }
    }

    /// The left- and right-track transfer functions of a response whose receptance to a unit
    /// displacement at each wheel is `per_wheel` ([`Vehicle::wheels`]' order), at `omega`
    /// (rad/s) with the rear wheels `rear_delay_s` behind: each track drives its front wheel
    /// and, that much later, its rear one.
    pub fn tracks_of(
        &self,
        per_wheel: &[ride_model::C64],
        omega: f64,
        rear_delay_s: f64,
    ) -> (ride_model::C64, ride_model::C64) {
        let d = ride_model::C64::from_polar(1.0, -omega * rear_delay_s);
        let zero = ride_model::C64::new(0.0, 0.0);
        let (mut left, mut right) = (zero, zero);
        for (t, w) in per_wheel.iter().zip(self.wheels()) {
            let term = if w.is_rear() { *t * d } else { *t };
            match w.side() {
                Side::Left => left += term,
                Side::Right => right += term,
            }
        }
        (left, right)
    }

    /// The vehicle's output channels (`ride_model::channels`): seat and body acceleration,
    /// suspension travel and dynamic tyre force per corner.
    ///
    /// # Errors
    /// [`Error::Model`] if the full vehicle's static equilibrium cannot be solved.
    pub fn channels(&self) -> Result<Vec<ride_model::Channel>> {
        Ok(match self {
            Vehicle::QuarterCar(q) => q.channels(),
            Vehicle::FullVehicle(f) => f.channels()?,
        })
    }
    /// The nonlinear laws of the time domain over `sys` (the model in
    /// [`MaxwellForm::Explicit`]): damper curves, stops and, unless `linear_tyre`, the
    /// unilateral tyres ([`ride_model::laws`]).
    ///
    /// # Errors
    /// [`Error::Model`] if the static tyre loads cannot be solved, or a static wheel load is
    /// not > 0 (a tyre that carries nothing cannot leave the road).
    pub fn laws(&self, sys: &System, linear_tyre: bool) -> Result<Vec<ride_model::Law>> {
        let laws = match self {
            Vehicle::QuarterCar(q) => q.laws(sys, linear_tyre)?,
            Vehicle::FullVehicle(f) => f.laws(sys, linear_tyre)?,
        };
        for l in &laws {
            if let ride_model::LawKind::Tyre { load, .. } = l.kind
                && (load.is_nan() || load <= 0.0)
            {
                return Err(Error::Unsupported {
                    what: format!("a static wheel load of {load:.1} N at {}", l.name),
                    needs: "every static wheel load > 0 for a tyre that can leave the road \
                            (or the bilateral linear_tyre)",
                    key: "linear_tyre",
                });
            }
        }
        Ok(laws)
    }

    /// Whether the model has a damper curve or a stop (laws beyond the tyre).
    pub fn is_nonlinear(&self) -> bool {
        let corners: &[ride_model::CornerLaws] = match self {
            Vehicle::QuarterCar(q) => std::slice::from_ref(q.corner_laws()),
            Vehicle::FullVehicle(f) => f.corner_laws(),
        };
        corners
            .iter()
            .any(|c| c.damper.is_some() || c.bump_stop.is_some() || c.rebound_stop.is_some())
    }

    /// The model with its damper curves linearised at `v` (m/s) for the frequency domain:
    /// the secant (F(v) − F(−v))/2v.
    ///
    /// # Errors
    /// [`Error::Model`] unless 0 < v ≤ 10 m/s.
    pub fn linearised_at(self, v: f64) -> Result<Self> {
        Ok(match self {
            Vehicle::QuarterCar(q) => Vehicle::QuarterCar(q.linearised_at(v)?),
            Vehicle::FullVehicle(f) => Vehicle::FullVehicle(f.linearised_at(v)?),
        })
    }

    /// The linear model's damping per axle (N·s/m), by the table it comes from
    /// (`suspension` on the quarter car, `front` and `rear`): the curves' secants at the
    /// linearisation velocity, or the `damping` keys.
    pub fn equivalent_damping(&self) -> Vec<(&'static str, f64)> {
        match self {
            Vehicle::QuarterCar(q) => vec![("suspension", q.damping())],
            Vehicle::FullVehicle(f) => vec![("front", f.damping(0)), ("rear", f.damping(1))],
        }
    }

    /// The damper curve of axle `axle` (0: front, or the quarter car's; 1: rear), if it has one.
    pub fn damper_curve(&self, axle: usize) -> Option<&ride_model::laws::CheckedCurve> {
        match self {
            Vehicle::QuarterCar(q) => q.corner_laws().damper.as_ref(),
            Vehicle::FullVehicle(f) => f.corner_laws().get(axle)?.damper.as_ref(),
        }
    }

    /// What the frequency domain does with this model's nonlinear keys, if it has any: the
    /// damper curves linearised at the linearisation velocity (their secants), the stops and
    /// the tyre's lift-off left to the time domain.
    pub fn linearisation_note(&self) -> Option<String> {
        if !self.is_nonlinear() {
            return None;
        }
        let (v, curves) = match self {
            Vehicle::QuarterCar(q) => {
                (q.linearise_velocity(), vec![("suspension", q.corner_laws())])
            }
            Vehicle::FullVehicle(f) => (
                f.linearise_velocity(),
                vec![("front", &f.corner_laws()[0]), ("rear", &f.corner_laws()[1])],
            ),
        };
        let secants: Vec<String> = curves
            .iter()
            .zip(self.equivalent_damping())
            .filter(|((_, l), _)| l.damper.is_some())
            .map(|((name, _), (_, c))| format!("{name} {c:.0} N·s/m"))
            .collect();
        let mut note = String::new();
        if !secants.is_empty() {
            note = format!(
                "damper curves linearised at {v} m/s (secant damping: {}); ",
                secants.join(", ")
            );
        }
        note.push_str("stops and lift-off act in the time domain only (simulate)");
        Some(note)
    }

    /// Assembles the model.
    ///
    /// # Errors
    /// [`Error::Model`] if the element list does not validate (never for a checked vehicle).
    pub fn system(&self, form: MaxwellForm) -> Result<System> {
        Ok(match self {
            Vehicle::QuarterCar(q) => q.assemble(form)?,
            Vehicle::FullVehicle(v) => v.assemble(form)?,
        })
    }

    /// Names of the physical DOFs in model order, as the model's builder declares them.
    pub fn dof_names(&self) -> Vec<String> {
        let b = match self {
            Vehicle::QuarterCar(q) => q.builder(),
            Vehicle::FullVehicle(v) => v.builder(),
        };
        b.dof_names().map(str::to_string).collect()
    }

    /// The patterns accepted by [`Vehicle::input`]: heave for the quarter car, every
    /// [`Pattern`] for the full vehicle.
    pub fn input_patterns(&self) -> &'static [Pattern] {
        match self {
            Vehicle::QuarterCar(_) => &Pattern::ALL[..1],
            Vehicle::FullVehicle(_) => &Pattern::ALL,
        }
    }

    /// An input pattern by name, with [`Pattern`]'s wheel order (FL, RL, RR, FR) and ISO 8855
    /// signs for the full vehicle, and the one road input of the quarter car.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for a name the model does not take, listing the valid ones.
    pub fn input(&self, name: &str) -> Result<InputPattern> {
        let pattern =
            name.parse::<Pattern>().ok().filter(|p| self.input_patterns().contains(p)).ok_or_else(
                || Error::unknown("input", name, self.input_patterns().iter().map(|p| p.name())),
            )?;
        let weights = match self {
            Vehicle::QuarterCar(_) => vec![1.0],
            Vehicle::FullVehicle(_) => pattern.wheels().to_vec(),
        };
        Ok(InputPattern { pattern, weights, rear_delay_s: 0.0 })
    }

    /// The full-vehicle model, or an error naming the command that needs it.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for a quarter car.
    pub fn as_full_vehicle(&self, what: &str, key: &'static str) -> Result<&FullVehicle> {
        match self {
            Vehicle::FullVehicle(v) => Ok(v),
            Vehicle::QuarterCar(_) => Err(Error::Unsupported {
                what: format!("{what} (this is a quarter_car)"),
                needs: "a full_vehicle model",
                key,
            }),
        }
    }
}

/// A vehicle file as a TOML document, before it is turned into a model: overrides are applied
/// here, and [`VehicleDoc::build`] checks it.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleDoc {
    path: PathBuf,
    table: toml::Table,
    linearise_velocity: Option<f64>,
}

impl VehicleDoc {
    /// Reads and parses a vehicle file.
    ///
    /// # Errors
    /// [`Error::Io`] if it cannot be read, [`Error::File`] if it is not TOML.
    pub fn read(path: &Path) -> Result<Self> {
        let text = crate::read_text(path)?;
        Self::parse(&text, path)
    }

    /// Parses vehicle-file text; `path` names it in error messages.
    ///
    /// # Errors
    /// [`Error::File`] if the text is not TOML.
    pub fn parse(text: &str, path: &Path) -> Result<Self> {
        let table: toml::Table = toml::from_str(text)
            .map_err(|e| Error::File { path: path.into(), message: crate::toml_error(text, &e) })?;
        Ok(Self { path: path.into(), table, linearise_velocity: None })
    }

    /// Linearise the damper curves of every model built from this document at `v` (m/s)
    /// ([`Vehicle::linearised_at`]); the default is
    /// [`ride_model::laws::LINEARISE_VELOCITY`].
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (`linearise_velocity`) unless 0 < v ≤ 10 m/s.
    pub fn linearise_at(&mut self, v: f64) -> Result<()> {
        if !(v.is_finite() && v > 0.0 && v <= 10.0) {
            return Err(Error::setting(
                "linearise_velocity",
                format!("{v} m/s"),
                "0 < v ≤ 10 m/s (a damper's rate of extension)",
            ));
        }
        self.linearise_velocity = Some(v);
        Ok(())
    }

    /// The secant velocity the frequency domain linearises damper curves at, m/s, where one
    /// was asked for ([`VehicleDoc::linearise_at`]); `None`: the file's own (or the default).
    pub fn linearise_velocity(&self) -> Option<f64> {
        self.linearise_velocity
    }

    /// The file the document came from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The vehicle's name for titles: `[meta] name` where the file gives one, else the file's
    /// stem (a plot then names the car, not the path it was read from).
    pub fn display_name(&self) -> String {
        let meta = self.table.get("meta").and_then(|m| m.get("name")).and_then(|n| n.as_str());
        match meta {
            Some(n) if !n.trim().is_empty() => n.trim().to_string(),
            _ => self.path.file_stem().map_or_else(String::new, |s| s.to_string_lossy().into()),
        }
    }

    /// The value at a dotted key path, if there is one.
    fn value(&self, key: &str) -> Option<&toml::Value> {
        let mut t = &self.table;
        let parts: Vec<&str> = key.split('.').collect();
        for p in &parts[..parts.len() - 1] {
            t = t.get(*p)?.as_table()?;
        }
        t.get(parts[parts.len() - 1])
    }

    /// The numeric value at a dotted key path, if there is one.
    pub fn number(&self, key: &str) -> Option<f64> {
        as_number(self.value(key)?)
    }

    /// The numbers of the array at a dotted key path (a table's points, such as
    /// `front.damper.force`), if there is one and every element is a number.
    pub fn number_list(&self, key: &str) -> Option<Vec<f64>> {
        self.value(key)?.as_array()?.iter().map(as_number).collect()
    }

    /// Every numeric value of the file, by dotted key path, in key order (`kind` and `meta`
    /// left out).
    pub fn numbers(&self) -> Vec<(String, f64)> {
        fn walk(prefix: &str, t: &toml::Table, out: &mut Vec<(String, f64)>) {
            for (k, v) in t {
                let key = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
                match v {
                    toml::Value::Float(f) => out.push((key, *f)),
                    toml::Value::Integer(i) => out.push((key, *i as f64)),
                    toml::Value::Table(sub) if key != "meta" => walk(&key, sub, out),
                    _ => {}
                }
            }
        }
        let mut out = vec![];
        walk("", &self.table, &mut out);
        out
    }

    /// Applies one override. Every table on the path must exist; the last key may be new (an
    /// optional key the file leaves out), and [`VehicleDoc::build`] rejects it if the model does
    /// not know it.
    ///
    /// # Errors
    /// [`Error::Override`] when a table on the path is missing or is not a table.
    pub fn set(&mut self, o: &Override) -> Result<()> {
        let spec = format!("{}={}", o.key, o.value);
        let parts: Vec<&str> = o.key.split('.').collect();
        if parts.len() == 1 || parts[0] == "kind" || parts[0] == "meta" {
            return Err(Error::Override {
                spec,
                message: "expected a model parameter such as suspension.damping or front.damping"
                    .into(),
            });
        }
        let mut t = &mut self.table;
        for (i, p) in parts[..parts.len() - 1].iter().enumerate() {
            let here = parts[..=i].join(".");
            t = match t.get_mut(*p) {
                Some(toml::Value::Table(next)) => next,
                Some(_) => {
                    return Err(Error::Override {
                        spec,
                        message: format!("`{here}` is a value, not a table"),
                    });
                }
                None => {
                    return Err(Error::Override {
                        spec,
                        message: format!("{} has no table `{here}`", self.path.display()),
                    });
                }
            };
        }
        let leaf = parts[parts.len() - 1];
        let value = match (&o.value, t.get(leaf)) {
            (toml::Value::Integer(i), Some(toml::Value::Float(_)) | None) => {
                toml::Value::Float(*i as f64)
            }
            (v, _) => v.clone(),
        };
        let is_new = t.insert(leaf.into(), value).is_none();
        if is_new {
            // a key the file leaves out: fine if the model reads it, an error naming it if the
            // model's deserializer stops at this very key (unknown, or of the wrong type)
            if let Err(Built::Key(e)) = self.try_build()
                && e.is_at(&o.key)
            {
                return Err(Error::Override { spec, message: format!("not accepted: {e}") });
            }
        }
        Ok(())
    }

    /// Removes an optional key (for example `front.top_mount_stiffness`, which turns a Maxwell
    /// corner into a Kelvin-Voigt one). Returns whether it was there.
    pub fn remove(&mut self, key: &str) -> bool {
        let parts: Vec<&str> = key.split('.').collect();
        let mut t = &mut self.table;
        for p in &parts[..parts.len() - 1] {
            match t.get_mut(*p) {
                Some(toml::Value::Table(next)) => t = next,
                _ => return false,
            }
        }
        t.remove(parts[parts.len() - 1]).is_some()
    }

    /// Checks the document and builds the model.
    ///
    /// # Errors
    /// [`Error::File`] for a missing or unknown `kind`, a missing or unknown key, or a value of
    /// the wrong type (each naming the key path); [`Error::Param`] for a value out of range.
    pub fn build(&self) -> Result<Vehicle> {
        self.try_build().map_err(|e| match e {
            Built::Key(k) => Error::File { path: self.path.clone(), message: k.to_string() },
            Built::Other(e) => e,
        })
    }

    fn try_build(&self) -> std::result::Result<Vehicle, Built> {
        let file_err = |m: String| Error::File { path: self.path.clone(), message: m };
        let mut t = self.table.clone();
        let kind = match t.remove("kind") {
            Some(toml::Value::String(s)) => s,
            Some(v) => {
                return Err(file_err(format!(
                    "kind = {v}: expected \"quarter_car\" or \"full_vehicle\""
                ))
                .into());
            }
            None => {
                return Err(file_err(
                    "missing key `kind` (expected \"quarter_car\" or \"full_vehicle\")".into(),
                )
                .into());
            }
        };
        if let Some(meta) = t.remove("meta") {
            check_meta(&meta).map_err(file_err)?;
        }
        let param = |reason| Error::Param { path: self.path.clone(), reason };
        let v = match kind.as_str() {
            "quarter_car" => {
                let p: QuarterCarParams = deserialize(t).map_err(Built::Key)?;
                Vehicle::QuarterCar(p.check().map_err(param)?)
            }
            "full_vehicle" => {
                let p: FullVehicleParams = deserialize(t).map_err(Built::Key)?;
                Vehicle::FullVehicle(p.check().map_err(param)?)
            }
            other => {
                return Err(file_err(format!(
                    "kind = \"{other}\": expected \"quarter_car\" or \"full_vehicle\""
                ))
                .into());
            }
        };
        Ok(match self.linearise_velocity {
            Some(lv) => v.linearised_at(lv)?,
            None => v,
        })
    }
}

fn check_meta(meta: &toml::Value) -> std::result::Result<(), String> {
    let t = meta.as_table().ok_or("`meta` must be a table")?;
    for (k, v) in t {
        if !v.is_str() {
            return Err(format!("meta.{k} = {v}: expected a string"));
        }
    }
    Ok(())
}

/// The text of a vehicle file with keys changed (numbers, strings or booleans) and a `meta` note
/// added, keeping every comment and the layout of the rest (for `ride calibrate --write`).
///
/// # Errors
/// [`Error::File`] if `text` is not TOML, or a key's table is missing.
pub fn edit_text(
    text: &str,
    path: &Path,
    values: &[(String, toml::Value)],
    meta_key: &str,
    meta_note: &str,
) -> Result<String> {
    let err = |m: String| Error::File { path: path.into(), message: m };
    let mut doc: toml_edit::DocumentMut =
        text.parse().map_err(|e: toml_edit::TomlError| err(e.to_string()))?;
    for (key, v) in values {
        let parts: Vec<&str> = key.split('.').collect();
        let mut item = doc.as_item_mut();
        for p in &parts[..parts.len() - 1] {
            item = item
                .get_mut(*p)
                .filter(|i| i.is_table_like())
                .ok_or_else(|| err(format!("no table for `{key}`")))?;
        }
        let leaf = parts[parts.len() - 1];
        let table = item.as_table_like_mut().ok_or_else(|| err(format!("no table for `{key}`")))?;
        // keep the comment that follows the old value
        let decor = table.get(leaf).and_then(|i| i.as_value()).map(|v| v.decor().clone());
        let mut value = match v {
            toml::Value::Float(x) => toml_edit::Value::from(*x),
            toml::Value::Integer(i) => toml_edit::Value::from(*i),
            toml::Value::Boolean(b) => toml_edit::Value::from(*b),
            toml::Value::String(t) => toml_edit::Value::from(t.as_str()),
            other => {
                return Err(err(format!(
                    "`{key}` = {other}: expected a number, string or boolean"
                )));
            }
        };
        if let Some(d) = decor {
            *value.decor_mut() = d;
        }
        table.insert(leaf, toml_edit::Item::Value(value));
    }
    if !doc.contains_key("meta") {
        doc.insert("meta", toml_edit::table());
    }
    let meta =
        doc["meta"].as_table_like_mut().ok_or_else(|| err("`meta` is not a table".into()))?;
    meta.insert(meta_key, toml_edit::value(meta_note));
    let out = doc.to_string();
    // the result must still be a valid vehicle file
    VehicleDoc::parse(&out, path)?.build()?;
    Ok(out)
}

#[cfg(test)]
mod tests;
