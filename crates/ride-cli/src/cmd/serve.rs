//! `ride serve`: the interactive explorer on loopback (docs/explorer.md). `GET /` is the page
//! (embedded, `assets/explorer.html`); `POST /api/<command>` runs frf, modes, random-road,
//! predict or simulate on a served vehicle or on TOML text, with `set` overrides, and answers
//! exactly the CLI's `--format json` result; `/api/toml` writes the edited file.
//!
//! It reads only the files on its command line, caps request bodies at 1 MiB, runs at most
//! `--workers` computations at once (each under the CLI's work caps), sends no CORS headers and
//! answers 404 to every path that is not a route.

use super::http;
use super::serve_api::{Answer, COMMANDS, Served, answer};
use crate::cli::usage;
use anyhow::{Context, Result};
use std::collections::BTreeMap;
use std::net::TcpStream;
use std::path::PathBuf;
use std::sync::mpsc::TrySendError;
use std::sync::{Arc, Mutex};

/// The largest request body, bytes.
const MAX_BODY: usize = 1 << 20;
/// Connections waiting for a worker before further ones are answered 503.
const QUEUE: usize = 1024;
/// How long a client may take to send its request, or to read the answer.
const TIMEOUT: std::time::Duration = std::time::Duration::from_secs(10);
const JSON: &str = "application/json";
const HTML: &str = "text/html; charset=utf-8";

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
    let listener = std::net::TcpListener::bind((a.host, a.port))
        .map_err(|e| usage("--port", format!("cannot listen on {}:{}: {e}", a.host, a.port)))?;
    let addr = listener.local_addr().context("the server has no address")?;
    let workers = a
        .workers
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(2, |n| n.get()))
        .clamp(1, 64);
    // the address line is what scripts and tests wait for: flushed at once
    println!(
        "ride serve: http://{addr}/ ({} vehicle(s), {workers} worker(s))",
        served.vehicles.len()
    );
    // connections wait in a bounded queue for one of the workers; beyond it they get 503
    let (queue, waiting) = std::sync::mpsc::sync_channel::<TcpStream>(QUEUE);
    let waiting = Arc::new(Mutex::new(waiting));
    let served = Arc::new(served);
    for _ in 0..workers {
        let (waiting, served) = (waiting.clone(), served.clone());
        std::thread::spawn(move || {
            loop {
                let next = waiting.lock().map_err(|_| ()).and_then(|w| w.recv().map_err(|_| ()));
                let Ok(mut stream) = next else { break };
                respond(&served, &mut stream);
            }
        });
    }
    for stream in listener.incoming() {
        let Ok(stream) = stream else { continue };
        let _ = stream.set_read_timeout(Some(TIMEOUT));
        let _ = stream.set_write_timeout(Some(TIMEOUT));
        if let Err(TrySendError::Full(mut s)) = queue.try_send(stream) {
            let busy = Answer::error(503, format!("{QUEUE} requests are waiting already"));
            http::write_response(&mut s, busy.status, JSON, &busy.body);
        }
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

/// The explorer page, embedded: plain HTML and JavaScript, no library, no network.
const PAGE: &str = include_str!("../../assets/explorer.html");

/// Answers one connection's request, and logs it on stderr: method, path, status and time.
fn respond(served: &Served, stream: &mut TcpStream) {
    let start = std::time::Instant::now();
    let (what, answer, kind) = match http::read_request(stream, MAX_BODY) {
        Ok(r) if r.path == "/" && r.method == "GET" => {
            ("GET /".to_string(), Answer { status: 200, body: PAGE.to_string() }, HTML)
        }
        Ok(r) => (format!("{} {}", r.method, r.path), route(served, &r), JSON),
        Err(http::Refused(status, why)) => {
            ("(refused)".to_string(), Answer::error(status, why), JSON)
        }
    };
    http::write_response(stream, answer.status, kind, &answer.body);
    let ms = start.elapsed().as_secs_f64() * 1e3;
    eprintln!("{what} {} {ms:.1} ms", answer.status);
}

/// The answer to `request`: a route, or 404 / 405.
fn route(served: &Served, request: &http::Request) -> Answer {
    let path = request.path.as_str();
    if path == "/api/vehicles" {
        return match request.method.as_str() {
            "GET" => vehicles(served),
            _ => Answer::error(405, "GET /api/vehicles"),
        };
    }
    let edit = matches!(path, "/api/toml" | "/api/keys");
    let Some(command) = path.strip_prefix("/api/").filter(|c| edit || COMMANDS.contains(c)) else {
        return Answer::error(
            404,
            format!(
                "no route `{path}`: the routes are /, /api/vehicles, /api/toml, /api/keys and \
                 /api/{{{}}}",
                COMMANDS.join(",")
            ),
        );
    };
    if request.method != "POST" {
        return Answer::error(405, format!("POST /api/{command} with a JSON body"));
    }
    let body = &request.body;
    match command {
        "toml" => return super::serve_edit::edited(served, body),
        "keys" => return super::serve_edit::keys(body),
        _ => {}
    }
    match tempfile::tempdir() {
        Ok(dir) => answer(served, command, body, dir.path()),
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
            let keys = super::serve_edit::key_list(&doc);
            Some(serde_json::json!({"name": name, "title": doc.display_name(), "keys": keys}))
        })
        .collect();
    Answer { status: 200, body: serde_json::Value::Array(list).to_string() }
}
