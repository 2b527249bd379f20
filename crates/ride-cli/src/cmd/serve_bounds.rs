//! The bounded values of `ride serve`'s requests: names, lists, counts and overrides, each
//! refused by serde when it is over its bound, so that no request reaches the library with a
//! value it did not bound.

use serde::Deserialize;
use std::collections::BTreeMap;

/// The most frequencies a request may ask for (whole results are held and sent as JSON).
pub(super) const MAX_FREQS: usize = 20_000;
/// The most entries of `set`, channels, constraints, conditions or weights.
pub(super) const MAX_ITEMS: usize = 256;
/// The longest name (an input, a channel, a metric, a class, a key path), characters.
pub(super) const MAX_NAME: usize = 128;
/// The longest generated road a simulation may ask for, m.
pub(super) const MAX_ROAD_M: f64 = 5_000.0;

/// A name of the library's vocabulary: at most [`MAX_NAME`] characters, each a letter, a digit
/// or one of `_ . - = : <`.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub(super) struct Name(pub String);

impl<'de> Deserialize<'de> for Name {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        let ok = |c: char| c.is_ascii_alphanumeric() || "_.-=:<".contains(c);
        if s.is_empty() || s.chars().count() > MAX_NAME || !s.chars().all(ok) {
            return Err(serde::de::Error::invalid_value(
                serde::de::Unexpected::Str(&s),
                &"a name of 1 to 128 letters, digits and _ . - = : <",
            ));
        }
        Ok(Self(s))
    }
}

/// A list of at most `MAX` items.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct List<T, const MAX: usize>(pub Vec<T>);

impl<T, const MAX: usize> Default for List<T, MAX> {
    fn default() -> Self {
        Self(vec![])
    }
}

impl<'de, T: Deserialize<'de>, const MAX: usize> Deserialize<'de> for List<T, MAX> {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = Vec::<T>::deserialize(d)?;
        if v.len() > MAX {
            return Err(serde::de::Error::invalid_length(
                v.len(),
                &format!("at most {MAX}").as_str(),
            ));
        }
        Ok(Self(v))
    }
}

/// A count of at most `MAX`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Count<const MAX: usize>(pub usize);

impl<'de, const MAX: usize> Deserialize<'de> for Count<MAX> {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let n = usize::deserialize(d)?;
        if n > MAX {
            return Err(serde::de::Error::invalid_value(
                serde::de::Unexpected::Unsigned(n as u64),
                &format!("at most {MAX}").as_str(),
            ));
        }
        Ok(Self(n))
    }
}

/// A value of `set`: a number, a boolean, a name, or a list of numbers (a damper curve's
/// points).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub(super) enum SetValue {
    Integer(i64),
    Float(f64),
    Boolean(bool),
    Text(Name),
    Numbers(List<f64, MAX_ITEMS>),
}

impl SetValue {
    /// As the TOML value an override sets.
    pub(super) fn toml(&self) -> toml::Value {
        match self {
            Self::Integer(i) => toml::Value::Integer(*i),
            Self::Float(f) => toml::Value::Float(*f),
            Self::Boolean(b) => toml::Value::Boolean(*b),
            Self::Text(t) => toml::Value::String(t.0.clone()),
            Self::Numbers(v) => {
                toml::Value::Array(v.0.iter().map(|x| toml::Value::Float(*x)).collect())
            }
        }
    }
}

/// The overrides of a request: at most [`MAX_ITEMS`], dotted key path → value.
#[derive(Debug, Clone, Default, PartialEq)]
pub(super) struct Set(pub BTreeMap<Name, SetValue>);

impl<'de> Deserialize<'de> for Set {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let m = BTreeMap::<Name, SetValue>::deserialize(d)?;
        if m.len() > MAX_ITEMS {
            return Err(serde::de::Error::invalid_length(m.len(), &"at most 256 keys"));
        }
        Ok(Self(m))
    }
}

/// What every request says of its vehicle.
#[derive(Debug, Clone, Copy)]
pub(super) struct VehicleRef<'a> {
    /// A served file by its file name, or the text of a vehicle TOML file.
    pub vehicle: &'a str,
    /// The overrides.
    pub set: &'a Set,
    /// The damper curves' secant velocity for the frequency domain, m/s.
    pub linearise_velocity: Option<f64>,
}
