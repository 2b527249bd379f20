//! A vehicle table into the model's parameters, with the key path where the deserializer
//! stopped kept as data: `VehicleDoc::set` learns of a key the model does not read from that
//! path, never from the message.

use crate::Error;

/// Why `VehicleDoc::try_build` failed: at a key the parameters' deserializer names, or
/// otherwise (the `kind`, the `meta` table, a value out of range).
pub(super) enum Built {
    Key(KeyError),
    Other(Error),
}

impl From<Error> for Built {
    fn from(e: Error) -> Self {
        Built::Other(e)
    }
}

/// Where the parameters' deserializer stopped, as the key path it walked, and its message.
pub(super) struct KeyError {
    /// The path's segments: keys, and indices of arrays.
    path: Vec<String>,
    /// The path as serde_path_to_error writes it (`front.damper.force[0]`).
    shown: String,
    message: String,
}

impl KeyError {
    /// Whether the deserializer stopped at the dotted `key` itself.
    pub(super) fn is_at(&self, key: &str) -> bool {
        self.path.iter().map(String::as_str).eq(key.split('.'))
    }
}

impl std::fmt::Display for KeyError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.path.is_empty() {
            f.write_str(&self.message)
        } else {
            write!(f, "key `{}`: {}", self.shown, self.message)
        }
    }
}

pub(super) fn deserialize<T: serde::de::DeserializeOwned>(
    t: toml::Table,
) -> std::result::Result<T, KeyError> {
    serde_path_to_error::deserialize(toml::Value::Table(t)).map_err(|e| {
        use serde_path_to_error::Segment;
        let shown = e.path().to_string();
        let path = e
            .path()
            .iter()
            .map(|s| match s {
                Segment::Seq { index } => index.to_string(),
                Segment::Map { key } => key.clone(),
                Segment::Enum { variant } => variant.clone(),
                Segment::Unknown => "?".to_string(),
            })
            .collect();
        let inner = e.into_inner().to_string();
        // toml appends "in `table`" on a second line; the path already says where
        let message = inner.lines().next().unwrap_or("").trim_end().to_string();
        KeyError { path, shown, message }
    })
}
