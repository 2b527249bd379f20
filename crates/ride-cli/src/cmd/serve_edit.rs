//! The explorer's editing routes of `ride serve` (docs/explorer.md): `/api/toml` writes the
//! edited vehicle file with its comments kept, `/api/keys` lists a pasted file's keys, and
//! `/api/vehicles` uses [`key_list`].

use super::serve_api::{Answer, Served, Source, object, source};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// Every numeric key of a vehicle with its value and SI unit, for the page's sliders.
pub(super) fn key_list(doc: &ride::vehicle::VehicleDoc) -> Vec<Value> {
    doc.numbers()
        .into_iter()
        .map(
            |(k, v)| serde_json::json!({"key": k, "value": v, "unit": ride::vehicle::key_unit(&k)}),
        )
        .collect()
}

/// The request's vehicle as text with its path (a served file's, or a stand-in for TOML text).
fn vehicle_text(
    served: &Served,
    request: &serde_json::Map<String, Value>,
) -> Result<(String, PathBuf), Answer> {
    match source(served, request)? {
        Source::Served(p) => std::fs::read_to_string(p)
            .map(|t| (t, p.to_path_buf()))
            .map_err(|e| Answer::error(500, format!("{}: {e}", p.display()))),
        Source::Text(text) => Ok((text.to_string(), PathBuf::from("(the request's vehicle)"))),
    }
}

/// `POST /api/keys`: the numeric keys of TOML text, checked as a vehicle.
pub(super) fn keys(body: &[u8]) -> Answer {
    let request = match object(body) {
        Ok(r) => r,
        Err(a) => return a,
    };
    let Some(Value::String(text)) = request.get("vehicle") else {
        return Answer::error(400, "`vehicle`: expected TOML text");
    };
    let path = Path::new("(the request's vehicle)");
    match ride::vehicle::VehicleDoc::parse(text, path).and_then(|d| d.build().map(|_| d)) {
        Ok(doc) => {
            Answer { status: 200, body: serde_json::json!({"keys": key_list(&doc)}).to_string() }
        }
        Err(e) => Answer::error(422, e.to_string()),
    }
}

/// A `set` value as TOML.
fn toml_value(key: &str, v: &Value) -> Result<toml::Value, Answer> {
    match v {
        Value::Number(n) => n.as_f64().map(toml::Value::Float),
        Value::String(s) => Some(toml::Value::String(s.clone())),
        Value::Bool(b) => Some(toml::Value::Boolean(*b)),
        _ => None,
    }
    .ok_or_else(|| {
        Answer::error(400, format!("`set.{key}`: expected a number, a string or a boolean"))
    })
}

/// `POST /api/toml`: the vehicle's file with `set` applied, every comment kept (as `ride
/// calibrate --write` writes it) and checked as a vehicle: `{"name": …, "toml": …}`.
pub(super) fn edited(served: &Served, body: &[u8]) -> Answer {
    let run = || -> Result<String, Answer> {
        let request = object(body)?;
        let (text, path) = vehicle_text(served, &request)?;
        let values: Vec<(String, toml::Value)> = match request.get("set") {
            Some(Value::Object(set)) => set
                .iter()
                .map(|(k, v)| Ok((k.clone(), toml_value(k, v)?)))
                .collect::<Result<_, _>>()?,
            _ => vec![],
        };
        let note: Vec<String> = values.iter().map(|(k, v)| format!("{k} = {v}")).collect();
        let note = format!("set in the ride serve explorer: {}", note.join(", "));
        let out = ride::vehicle::edit_text(&text, &path, &values, "explorer", &note)
            .map_err(|e| Answer::error(422, e.to_string()))?;
        ride::vehicle::VehicleDoc::parse(&out, &path)
            .and_then(|d| d.build())
            .map_err(|e| Answer::error(422, e.to_string()))?;
        let name: String =
            path.file_name().map_or("vehicle.toml".into(), |n| n.to_string_lossy().into());
        Ok(serde_json::json!({"name": name, "toml": out}).to_string())
    };
    run().map_or_else(|a| a, |body| Answer { status: 200, body })
}
