//! `KEY=VALUE` overrides of a vehicle file's values, and the reading of TOML numbers.

use crate::{Error, Result};

/// One `KEY=VALUE` override. The value is read as a TOML value (a number, a string, a boolean).
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    /// Dotted key path, for example `front.damping`.
    pub key: String,
    /// The new value.
    pub value: toml::Value,
}

impl Override {
    /// Parses `KEY=VALUE`.
    ///
    /// # Errors
    /// [`Error::Override`] if there is no `=`, the key is empty, or the value is not a TOML value.
    pub fn parse(spec: &str) -> Result<Self> {
        let bad = |m: &str| Error::Override { spec: spec.into(), message: m.into() };
        let (key, value) = spec.split_once('=').ok_or_else(|| bad("expected KEY=VALUE"))?;
        let key = key.trim();
        if key.is_empty() || key.split('.').any(str::is_empty) {
            return Err(bad("expected a dotted key path such as front.damping"));
        }
        let value = parse_value(value.trim())
            .ok_or_else(|| bad("the value is not a number, string or boolean"))?;
        Ok(Self { key: key.into(), value })
    }

    /// A numeric override.
    pub fn number(key: &str, value: f64) -> Self {
        Self { key: key.into(), value: toml::Value::Float(value) }
    }

    /// An override of a table's points (`front.damper.force`).
    pub fn numbers(key: &str, values: &[f64]) -> Self {
        let value = toml::Value::Array(values.iter().map(|v| toml::Value::Float(*v)).collect());
        Self { key: key.into(), value }
    }
}

/// A TOML integer or float as f64.
pub fn as_number(v: &toml::Value) -> Option<f64> {
    match v {
        toml::Value::Float(f) => Some(*f),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

fn parse_value(s: &str) -> Option<toml::Value> {
    let t: toml::Table = toml::from_str(&format!("v = {s}"))
        .ok()
        .or_else(|| toml::from_str(&format!("v = \"{s}\"")).ok())?;
    t.get("v").cloned()
}
