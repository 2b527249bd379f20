//! The JSON API of `ride serve` (docs/explorer.md): each route's body is read into its typed
//! request ([`super::serve_requests`]), which becomes the library's spec; the command's own
//! computation answers it, and the answer is rendered by the CLI's renderer, so that it is
//! exactly what `ride COMMAND … --format json` prints. Nothing is staged or written.

use super::serve_requests::{
    FrfRequest, ModesRequest, OptimizeRequest, PredictRequest, RandomRoadRequest, SimulateRequest,
    VehicleRef,
};
use crate::model_args::Model;
use crate::output::Report;
use anyhow::Result;
use ride::vehicle::{Override, VehicleDoc};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The computing routes, `/api/<name>`.
pub(super) const COMMANDS: [&str; 6] =
    ["frf", "modes", "random-road", "predict", "simulate", "optimize"];

/// What the result calls a vehicle sent as TOML text.
pub(super) const TEXT_LABEL: &str = "(the request's vehicle)";

/// What the server was started with: the vehicle files by name and the Stevens parameters.
#[derive(Debug)]
pub(super) struct Served {
    /// Each `MODEL` of the command line by its file name.
    pub vehicles: BTreeMap<String, PathBuf>,
    /// `--stevens` and its parameters, for `/api/predict`.
    pub stevens: Option<(PathBuf, ride_psycho::stevens::StevensModel)>,
}

/// An answer: its HTTP status and JSON body.
#[derive(Debug)]
pub(super) struct Answer {
    pub status: u16,
    pub body: String,
}

impl Answer {
    /// An error answer: `{"error": message}`.
    pub(super) fn error(status: u16, message: impl Into<String>) -> Self {
        let body = serde_json::json!({ "error": message.into() }).to_string();
        Self { status, body }
    }
}

/// The typed request of `body`, or a 400 naming the key that does not fit (`bump.plot`: unknown
/// field …).
pub(super) fn parse<T: serde::de::DeserializeOwned>(body: &[u8]) -> Result<T, Answer> {
    let mut de = serde_json::Deserializer::from_slice(body);
    let value: T = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let at = if path == "." { String::new() } else { format!("`{path}`: ") };
        Answer::error(400, format!("{at}{}", e.into_inner()))
    })?;
    de.end().map_err(|e| Answer::error(400, format!("after the request's object: {e}")))?;
    Ok(value)
}

/// What a request's `vehicle` names: a served file, or TOML text.
pub(super) enum Source<'a> {
    Served(&'a Path),
    Text(&'a str),
}

/// The request's `vehicle`: a served file by its name, or TOML text (anything with an `=`).
pub(super) fn source<'a>(served: &'a Served, vehicle: &'a str) -> Result<Source<'a>, Answer> {
    match served.vehicles.get(vehicle) {
        Some(p) => Ok(Source::Served(p)),
        None if vehicle.contains('=') => Ok(Source::Text(vehicle)),
        None => {
            let names: Vec<&str> = served.vehicles.keys().map(String::as_str).collect();
            let shown: String = vehicle.chars().take(80).collect();
            Err(Answer::error(
                404,
                format!(
                    "vehicle `{shown}`: not a served file (served: {}) nor TOML text",
                    names.join(", ")
                ),
            ))
        }
    }
}

/// The request's vehicle file with its overrides, as the command line's `Model`.
fn model(served: &Served, r: VehicleRef<'_>) -> Result<Model, Answer> {
    let (mut doc, label) = match source(served, r.vehicle)? {
        Source::Served(p) => {
            (VehicleDoc::read(p).map_err(|e| Answer::error(500, e.to_string()))?, p.to_path_buf())
        }
        Source::Text(t) => {
            let label = PathBuf::from(TEXT_LABEL);
            (VehicleDoc::parse(t, &label).map_err(|e| Answer::error(422, e.to_string()))?, label)
        }
    };
    for (key, value) in &r.set.0 {
        let o = Override { key: key.0.clone(), value: value.toml() };
        doc.set(&o).map_err(|e| Answer::error(400, format!("`set.{}`: {e}", key.0)))?;
    }
    if let Some(v) = r.linearise_velocity {
        doc.linearise_at(v)
            .map_err(|e| Answer::error(400, format!("`linearise_velocity`: {e}")))?;
    }
    Ok(Model { label, doc })
}

/// Runs the computing route `command` on the JSON `body`: a panic (a bug) answers 500.
pub(super) fn answer(served: &Served, command: &str, body: &[u8]) -> Answer {
    let run = std::panic::AssertUnwindSafe(|| compute(served, command, body));
    std::panic::catch_unwind(run).unwrap_or_else(|_| {
        Answer::error(500, "internal error in ride (a bug): see the server's log")
    })
}

/// The JSON of `report`, as `--format json` writes it.
pub(super) fn json(report: &impl Report) -> Result<String> {
    let mut out = Vec::new();
    crate::output::render_into(crate::output::Format::Json, report, &mut out)?;
    Ok(String::from_utf8(out)?)
}

/// A command's error as the CLI words it: 400 for a usage error (exit 2), else 422 (exit 1).
fn failed(command: &str, e: anyhow::Error) -> Answer {
    let e = crate::errors::with_flag(command, e);
    let usage = e.chain().any(|c| c.downcast_ref::<crate::errors::Usage>().is_some());
    Answer::error(if usage { 400 } else { 422 }, format!("{e:#}"))
}

fn compute(served: &Served, command: &str, body: &[u8]) -> Answer {
    let ran = match command {
        "frf" => parse::<FrfRequest>(body).and_then(|r| {
            let m = model(served, r.model())?;
            Ok(super::frf::answer(&m, &r.spec()).and_then(|a| json(&a)))
        }),
        "modes" => parse::<ModesRequest>(body).and_then(|r| {
            let m = model(served, r.model())?;
            Ok(super::modes::answer(&m, r.shapes).and_then(|a| json(&a)))
        }),
        "random-road" => parse::<RandomRoadRequest>(body).and_then(|r| {
            let m = model(served, r.model())?;
            let spec = r.road(r.speed, ride::random_road::DEFAULT_POINTS);
            Ok(random_road(&m, &spec))
        }),
        "predict" => parse::<PredictRequest>(body).and_then(|r| {
            let Some((path, stevens)) = &served.stevens else {
                return Err(Answer::error(
                    400,
                    "/api/predict needs `ride serve --stevens PARAMS.csv`",
                ));
            };
            let m = model(served, r.model())?;
            Ok(super::predict::answer(&m, &r.spec(), stevens, path).and_then(|a| json(&a)))
        }),
        "simulate" => parse::<SimulateRequest>(body).and_then(|r| {
            let m = model(served, r.model())?;
            Ok(simulate(&m, &r))
        }),
        "optimize" => parse::<OptimizeRequest>(body).and_then(|r| {
            let m = model(served, r.model())?;
            Ok(super::serve_optimize::answer(&m, r))
        }),
        _ => Err(Answer::error(404, format!("no route /api/{command}"))),
    };
    match ran {
        Ok(Ok(json)) => Answer { status: 200, body: json },
        Ok(Err(e)) => failed(command, e),
        Err(a) => a,
    }
}

/// `random-road` on a checked road.
fn random_road(m: &Model, spec: &ride::random_road::RoadSpec) -> Result<String> {
    let rs = spec.check()?;
    json(&super::random_road::answer(m, &rs, &spec.tracks, None)?)
}

/// `simulate` over the request's bump: the summary `--format json` writes.
fn simulate(m: &Model, r: &SimulateRequest) -> Result<String> {
    use ride::simulate::generate::{EventTrack, ProfileSpec, Shape, ShapeSettings};
    let b = &r.bump;
    if !(b.length.is_finite() && b.length <= super::serve_requests::MAX_ROAD_M) {
        return Err(crate::errors::usage(
            "bump.length",
            format!(
                "{} m: expected at most {} m of road",
                b.length,
                super::serve_requests::MAX_ROAD_M
            ),
        ));
    }
    // the defaults of `ride profile --kind bump`
    let shape = Shape::Bump {
        height: b.height.unwrap_or(ShapeSettings::DEFAULT_HEIGHT),
        width: b.width.unwrap_or(ShapeSettings::DEFAULT_WIDTH),
        at: b.at.unwrap_or(ShapeSettings::DEFAULT_AT),
    };
    let spec = ProfileSpec {
        shape,
        length: b.length,
        dx: b.dx.unwrap_or(ProfileSpec::DEFAULT_DX),
        track: EventTrack::Both,
    };
    let profile = spec.generate().map_err(|e| crate::errors::with_flag("profile", e.into()))?;
    let v = m.doc.build()?;
    let s = r.spec().settings(None)?;
    let (_, _, summary) = super::simulate::simulate(&v, &profile, &s, None, None, || {
        Ok(super::simulate::Sink::None)
    })?;
    crate::output::json_text(&summary)
}
