//! `ride serve`: the JSON API of the explorer on loopback (docs/explorer.md). `POST
//! /api/<command>` runs frf, modes, random-road, predict or simulate on a served vehicle or on
//! TOML text, with `set` overrides, and answers exactly the CLI's `--format json` result.
//!
//! It reads only the files on its command line, caps request bodies at 1 MiB, runs at most
//! `--workers` computations at once (each under the CLI's work caps), sends no CORS headers and
//! answers 404 to every path that is not a route.

use super::serve_api::{Answer, COMMANDS, Served, answer};
use crate::cli::usage;
use anyhow::{Context, Result};
use std::collections::BTreeMap;
use std::io::Read;
use std::path::PathBuf;

/// The largest request body, bytes.
const MAX_BODY: usize = 1 << 20;

/// The flags of `ride serve`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Vehicle files to serve, named in requests by their file names.
    #[arg(value_name = "MODEL")]
    models: Vec<PathBuf>,
    /// Fitted Stevens parameters for /api/predict.
    #[arg(long)]
    stevens: Option<PathBuf>,
    /// The port (0: any free port, printed at start).
    #[arg(long, default_value_t = 8631)]
    port: u16,
    /// The address to bind: loopback unless another is named (then a warning is printed).
    #[arg(long, default_value = "127.0.0.1")]
    host: std::net::IpAddr,
    /// Computations at once (default: the number of cores); further requests wait.
    #[arg(long)]
    workers: Option<usize>,
}

/// Runs `ride serve` until interrupted.
pub fn run(a: Args) -> Result<()> {
    let served = served(&a)?;
    if !a.host.is_loopback() {
        eprintln!(
            "warning: serving on {}, not loopback: anyone who reaches this address can run \
             computations here (there is no authentication)",
            a.host
        );
    }
    let server = tiny_http::Server::http((a.host, a.port))
        .map_err(|e| usage("--port", format!("cannot listen on {}:{}: {e}", a.host, a.port)))?;
    let addr = server.server_addr().to_ip().context("the server has no IP address")?;
    let workers = a
        .workers
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(2, |n| n.get()))
        .clamp(1, 64);
    // the address line is what scripts and tests wait for: flushed at once
    println!(
        "ride serve: http://{addr}/ ({} vehicle(s), {workers} worker(s))",
        served.vehicles.len()
    );
    let (server, served) = (std::sync::Arc::new(server), std::sync::Arc::new(served));
    let threads: Vec<_> = (0..workers)
        .map(|_| {
            let (server, served) = (server.clone(), served.clone());
            std::thread::spawn(move || {
                while let Ok(request) = server.recv() {
                    respond(&served, request);
                }
            })
        })
        .collect();
    for t in threads {
        let _ = t.join();
    }
    Ok(())
}

/// The served vehicles by file name, each read once at start so that a bad file fails now.
fn served(a: &Args) -> Result<Served> {
    let mut vehicles = BTreeMap::new();
    for p in &a.models {
        ride::vehicle::VehicleDoc::read(p)?.build()?;
        let name =
            p.file_name().map_or_else(|| p.display().to_string(), |n| n.to_string_lossy().into());
        if vehicles.insert(name.clone(), p.clone()).is_some() {
            return Err(usage(
                "MODEL",
                format!("two vehicles are named `{name}`: serve files of distinct names"),
            ));
        }
    }
    if let Some(p) = &a.stevens {
        ride::perception::read_model(p)?;
    }
    Ok(Served { vehicles, stevens: a.stevens.clone() })
}

/// Answers one request.
fn respond(served: &Served, mut request: tiny_http::Request) {
    let answer = route(served, &mut request);
    let json = tiny_http::Header::from_bytes(&b"Content-Type"[..], &b"application/json"[..]);
    let mut response =
        tiny_http::Response::from_string(answer.body).with_status_code(answer.status);
    if let Ok(h) = json {
        response = response.with_header(h);
    }
    // a client that went away is its own business
    let _ = request.respond(response);
}

/// The answer to `request`: a route, or 404 / 405 / 413.
fn route(served: &Served, request: &mut tiny_http::Request) -> Answer {
    let path = request.url().split('?').next().unwrap_or("").to_string();
    let method = request.method().clone();
    if path == "/api/vehicles" {
        return match method {
            tiny_http::Method::Get => vehicles(served),
            _ => Answer::error(405, "GET /api/vehicles"),
        };
    }
    let Some(command) = path.strip_prefix("/api/").filter(|c| COMMANDS.contains(c)) else {
        return Answer::error(
            404,
            format!(
                "no route `{path}`: the routes are /api/vehicles and /api/{{{}}}",
                COMMANDS.join(",")
            ),
        );
    };
    if method != tiny_http::Method::Post {
        return Answer::error(405, format!("POST /api/{command} with a JSON body"));
    }
    if request.body_length().is_some_and(|n| n > MAX_BODY) {
        return Answer::error(413, format!("the body is over {MAX_BODY} bytes"));
    }
    let mut body = Vec::new();
    if request.as_reader().take(MAX_BODY as u64 + 1).read_to_end(&mut body).is_err() {
        return Answer::error(400, "the body could not be read");
    }
    if body.len() > MAX_BODY {
        return Answer::error(413, format!("the body is over {MAX_BODY} bytes"));
    }
    match tempfile::tempdir() {
        Ok(dir) => answer(served, command, &body, dir.path()),
        Err(e) => Answer::error(500, format!("no temporary folder: {e}")),
    }
}

/// `GET /api/vehicles`: each served vehicle's numeric keys with their values and units.
fn vehicles(served: &Served) -> Answer {
    let list: Vec<serde_json::Value> = served
        .vehicles
        .iter()
        .filter_map(|(name, p)| {
            let doc = ride::vehicle::VehicleDoc::read(p).ok()?;
            let keys: Vec<serde_json::Value> = doc
                .numbers()
                .into_iter()
                .map(|(k, v)| serde_json::json!({"key": k, "value": v, "unit": ride::vehicle::key_unit(&k)}))
                .collect();
            Some(serde_json::json!({"name": name, "title": doc.display_name(), "keys": keys}))
        })
        .collect();
    Answer { status: 200, body: serde_json::Value::Array(list).to_string() }
}
