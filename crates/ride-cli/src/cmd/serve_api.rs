//! The JSON API of `ride serve` (docs/explorer.md): a request names a command, a vehicle and
//! the command's options; it is turned into that command's own argument list and run in process,
//! so that the answer is exactly what `ride COMMAND … --format json` prints, and an error is the
//! CLI's own message.

use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The commands the API runs, by route (`/api/<name>`).
pub(super) const COMMANDS: [&str; 6] =
    ["frf", "modes", "random-road", "predict", "simulate", "optimize"];

/// Options whose flag repeats, one per item of an array (`free: ["a=1:2", "b=3:4"]` →
/// `--free a=1:2 --free b=3:4`); any other array is one comma-separated value.
const REPEATED: [&str; 3] = ["free", "constraint", "condition"];

/// Options a request may not give: they name files to read or write, or the output form, which
/// the server sets itself.
const RESERVED: [&str; 12] = [
    "out",
    "plot",
    "format",
    "log_x",
    "log_y",
    "write",
    "stevens",
    "profile",
    "road",
    "crg",
    "speed_profile",
    "summary",
];

/// What the server was started with: the vehicle files by name and the Stevens parameters.
#[derive(Debug)]
pub(super) struct Served {
    /// Each `MODEL` of the command line by its file name.
    pub vehicles: BTreeMap<String, PathBuf>,
    /// `--stevens`, for `/api/predict`.
    pub stevens: Option<PathBuf>,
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

/// Runs `command` for the JSON request `body`, in the private folder `dir`.
pub(super) fn answer(served: &Served, command: &str, body: &[u8], dir: &Path) -> Answer {
    let mut a = match run(served, command, body, dir) {
        Ok(json) => Answer { status: 200, body: json },
        Err(a) => a,
    };
    // the request's private folder is nobody's business: its files are named for what they are
    let staged = dir.display().to_string();
    for (file, name) in
        [("vehicle.toml", "(the request's vehicle)"), ("bump.csv", "(the request's bump)")]
    {
        a.body = a.body.replace(&format!("{staged}/{file}"), name);
    }
    a
}

fn run(served: &Served, command: &str, body: &[u8], dir: &Path) -> Result<String, Answer> {
    let request = object(body)?;
    let mut args = vec!["ride".to_string(), command.to_string()];
    args.push(vehicle_file(served, &request, dir)?);
    if let Some(set) = request.get("set") {
        let Value::Object(set) = set else {
            return Err(Answer::error(400, "`set`: expected an object of key: value"));
        };
        for (k, v) in set {
            args.extend(["--set".to_string(), format!("{k}={}", scalar("set", v)?)]);
        }
    }
    for (key, value) in request.iter().filter(|(k, _)| !matches!(k.as_str(), "vehicle" | "set")) {
        if command == "simulate" && key == "bump" {
            args.extend(["--profile".into(), bump_profile(value, dir)?]);
            continue;
        }
        if RESERVED.contains(&key.as_str()) {
            return Err(Answer::error(
                400,
                format!(
                    "`{key}` is not taken by the API: it names a file or the output, which the server sets"
                ),
            ));
        }
        flag(&mut args, key, value)?;
    }
    if command == "predict" {
        let Some(p) = &served.stevens else {
            return Err(Answer::error(400, "/api/predict needs `ride serve --stevens PARAMS.csv`"));
        };
        args.extend(["--stevens".into(), p.display().to_string()]);
    }
    let out = dir.join("result.json");
    args.extend(["--format".into(), "json".into(), "--out".into(), out.display().to_string()]);
    in_process(&args)?;
    std::fs::read_to_string(&out).map_err(|e| Answer::error(500, format!("no result: {e}")))
}

/// What a request's `vehicle` names: a served file, or TOML text.
pub(super) enum Source<'a> {
    Served(&'a Path),
    Text(&'a str),
}

/// The request's `vehicle`: a served file by its name, or TOML text (anything with an `=`).
pub(super) fn source<'a>(
    served: &'a Served,
    request: &'a serde_json::Map<String, Value>,
) -> Result<Source<'a>, Answer> {
    let Some(Value::String(v)) = request.get("vehicle") else {
        return Err(Answer::error(400, "`vehicle`: expected a served file's name or TOML text"));
    };
    match served.vehicles.get(v) {
        Some(p) => Ok(Source::Served(p)),
        None if v.contains('=') => Ok(Source::Text(v)),
        None => {
            let names: Vec<&str> = served.vehicles.keys().map(String::as_str).collect();
            Err(Answer::error(
                404,
                format!(
                    "vehicle `{v}`: not a served file (served: {}) nor TOML text",
                    names.join(", ")
                ),
            ))
        }
    }
}

/// The vehicle file of a request for the command line: a served file, or its TOML text written
/// into `dir`.
fn vehicle_file(
    served: &Served,
    request: &serde_json::Map<String, Value>,
    dir: &Path,
) -> Result<String, Answer> {
    match source(served, request)? {
        Source::Served(p) => Ok(p.display().to_string()),
        Source::Text(text) => {
            let p = dir.join("vehicle.toml");
            std::fs::write(&p, text)
                .map_err(|e| Answer::error(500, format!("cannot stage the vehicle: {e}")))?;
            Ok(p.display().to_string())
        }
    }
}

/// A JSON number, string or boolean as the text of a flag's value.
fn scalar(key: &str, v: &Value) -> Result<String, Answer> {
    match v {
        Value::Number(n) => Ok(n.to_string()),
        Value::String(s) => Ok(s.clone()),
        Value::Bool(b) => Ok(b.to_string()),
        _ => Err(Answer::error(400, format!("`{key}`: expected a number, a string or a boolean"))),
    }
}

/// Option `key` as its flag: `f_min: 1` → `--f-min 1`, `linear_tyre: true` → `--linear-tyre`,
/// `channels: ["a", "b"]` → `--channels a,b`, `free: ["a=1:2", "b=3:4"]` → `--free a=1:2
/// --free b=3:4` ([`REPEATED`]).
fn flag(args: &mut Vec<String>, key: &str, value: &Value) -> Result<(), Answer> {
    let name = format!("--{}", key.replace('_', "-"));
    match value {
        Value::Bool(true) => args.push(name),
        Value::Bool(false) | Value::Null => {}
        Value::Array(items) => {
            let parts: Vec<String> =
                items.iter().map(|i| scalar(key, i)).collect::<Result<_, _>>()?;
            if REPEATED.contains(&key) {
                args.extend(parts.into_iter().flat_map(|p| [name.clone(), p]));
            } else {
                args.extend([name, parts.join(",")]);
            }
        }
        v => args.extend([name, scalar(key, v)?]),
    }
    Ok(())
}

/// The profile of a `bump` request (`{height, width, at, length, dx}`, as for `ride profile
/// --kind bump`), written into `dir` by `ride profile` itself.
fn bump_profile(v: &Value, dir: &Path) -> Result<String, Answer> {
    let Value::Object(options) = v else {
        return Err(Answer::error(
            400,
            "`bump`: expected an object of ride profile's bump options",
        ));
    };
    let p = dir.join("bump.csv");
    let mut args = vec!["ride".into(), "profile".into(), "--kind".into(), "bump".into()];
    for (k, v) in options {
        if RESERVED.contains(&k.as_str()) || k == "kind" {
            return Err(Answer::error(400, format!("`bump.{k}` is not taken by the API")));
        }
        flag(&mut args, k, v)?;
    }
    args.extend(["--out".into(), p.display().to_string()]);
    in_process(&args)?;
    Ok(p.display().to_string())
}

/// Parses `args` as the command line and runs it: a usage error answers 400 and any other
/// error 422, each with the CLI's message; a panic (a bug) answers 500.
fn in_process(args: &[String]) -> Result<(), Answer> {
    use clap::Parser;
    let cli = crate::cli::Cli::try_parse_from(args).map_err(|e| {
        let text = e.render().to_string();
        Answer::error(400, text.trim_start_matches("error: ").trim_end())
    })?;
    let ran = std::panic::catch_unwind(|| super::run(cli))
        .map_err(|_| Answer::error(500, "internal error in ride (a bug): see the server's log"))?;
    ran.map_err(|e| {
        let usage = e.chain().any(|c| c.downcast_ref::<crate::cli::Usage>().is_some());
        Answer::error(if usage { 400 } else { 422 }, format!("{e:#}"))
    })
}

/// The request body as a JSON object.
pub(super) fn object(body: &[u8]) -> Result<serde_json::Map<String, Value>, Answer> {
    serde_json::from_slice(body)
        .map_err(|e| Answer::error(400, format!("the request is not a JSON object: {e}")))
}
