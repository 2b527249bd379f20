//! The explorer's editing routes of `ride serve` (docs/explorer.md): `/api/toml` answers the
//! edited vehicle file with its comments kept (the browser saves it; the server writes nothing),
//! `/api/keys` lists a pasted file's keys, and `/api/vehicles` uses [`key_list`].

use super::serve_api::{Answer, Served, Source, TEXT_LABEL, parse, source};
use super::serve_requests::Set;
use serde::Deserialize;
use serde_json::Value;
use std::path::{Path, PathBuf};

/// `POST /api/keys`: TOML text.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct KeysRequest {
    /// The text of a vehicle TOML file.
    vehicle: String,
}

/// `POST /api/toml`: a vehicle and the values to set in its file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct TomlRequest {
    /// A served file by its file name, or the text of a vehicle TOML file.
    vehicle: String,
    /// The values to set, dotted key path → value.
    #[serde(default)]
    set: Set,
}

/// Every numeric key of a vehicle with its value and SI unit, for the page's sliders.
pub(super) fn key_list(doc: &ride::vehicle::VehicleDoc) -> Vec<Value> {
    doc.numbers()
        .into_iter()
        .map(
            |(k, v)| serde_json::json!({"key": k, "value": v, "unit": ride::vehicle::key_unit(&k)}),
        )
        .collect()
}

/// `GET /api/vehicles`: each served vehicle's numeric keys with their values and units.
pub(super) fn vehicles(served: &Served) -> Answer {
    let list: Vec<Value> = served
        .vehicles
        .iter()
        .filter_map(|(name, p)| {
            let doc = ride::vehicle::VehicleDoc::read(p).ok()?;
            let keys = key_list(&doc);
            Some(serde_json::json!({"name": name, "title": doc.display_name(), "keys": keys}))
        })
        .collect();
    Answer { status: 200, body: Value::Array(list).to_string() }
}

/// The request's vehicle as text with its path (a served file's, or a stand-in for TOML text).
fn vehicle_text(served: &Served, vehicle: &str) -> Result<(String, PathBuf), Answer> {
    match source(served, vehicle)? {
        Source::Served(p) => std::fs::read_to_string(p)
            .map(|t| (t, p.to_path_buf()))
            .map_err(|e| Answer::error(500, format!("{}: {e}", p.display()))),
        Source::Text(text) => Ok((text.to_string(), PathBuf::from(TEXT_LABEL))),
    }
}

/// `POST /api/keys`: the numeric keys of TOML text, checked as a vehicle.
pub(super) fn keys(body: &[u8]) -> Answer {
    let request: KeysRequest = match parse(body) {
        Ok(r) => r,
        Err(a) => return a,
    };
    let path = Path::new(TEXT_LABEL);
    match ride::vehicle::VehicleDoc::parse(&request.vehicle, path)
        .and_then(|d| d.build().map(|_| d))
    {
        Ok(doc) => {
            Answer { status: 200, body: serde_json::json!({"keys": key_list(&doc)}).to_string() }
        }
        Err(e) => Answer::error(422, e.to_string()),
    }
}

/// `POST /api/toml`: the vehicle's file with `set` applied, every comment kept (as `ride
/// calibrate --write` writes it) and checked as a vehicle: `{"name": …, "toml": …}`.
pub(super) fn edited(served: &Served, body: &[u8]) -> Answer {
    let run = || -> Result<String, Answer> {
        let request: TomlRequest = parse(body)?;
        let (text, path) = vehicle_text(served, &request.vehicle)?;
        // a number is written as a float, as the file's own values are
        let value = |v: toml::Value| match v {
            toml::Value::Integer(i) => toml::Value::Float(i as f64),
            other => other,
        };
        let values: Vec<(String, toml::Value)> =
            request.set.0.iter().map(|(k, v)| (k.0.clone(), value(v.toml()))).collect();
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
