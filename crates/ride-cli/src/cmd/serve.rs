//! `ride serve`: the interactive explorer (docs/explorer.md). `GET /` is the page (embedded,
//! `assets/explorer.html`); `POST /api/<command>` runs frf, modes, random-road, predict,
//! simulate or optimize on a served vehicle or on TOML text, from a typed request, and answers
//! exactly the CLI's `--format json` result.
//!
//! It reads only the files on its command line and writes none. Only its own page may call it
//! (`Host`, `Origin`, `Sec-Fetch-Site` and `Content-Type` checks, [`super::serve_guard`]).
//! Connections are served by hyper on a small tokio runtime, apart from the compute workers:
//! a slow or hostile client holds a connection slot for at most 10 s, never a worker.

use super::serve_api::Served;
use super::serve_guard::Origins;
use super::serve_http::{State, TIMEOUT, handle};
use super::serve_io::{Clock, Deadline};
use crate::errors::usage;
use anyhow::{Context, Result};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;
use tokio::sync::{OwnedSemaphorePermit, Semaphore};

/// Connections open at once; a further one is answered 503 and closed.
pub(super) const MAX_CONNECTIONS: usize = 256;
/// Connections the kernel queues before `accept`.
const BACKLOG: u32 = 1024;
/// The most headers of one request (hyper answers 431 beyond).
const MAX_HEADERS: usize = 64;
/// The largest request line and headers, bytes (hyper answers 431 beyond).
const MAX_HEAD: usize = 16 << 10;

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
    /// The address to bind: loopback unless another is named, which needs --allow-origin.
    #[arg(long, default_value = "127.0.0.1")]
    host: std::net::IpAddr,
    /// An origin whose pages may call the server, http://NAME[:PORT] (repeatable): the address
    /// a browser opens a server bound to a non-loopback --host by.
    #[arg(long, value_name = "ORIGIN")]
    allow_origin: Vec<String>,
    /// Computations at once (default: the number of cores); further requests wait.
    #[arg(long)]
    workers: Option<usize>,
}

/// Runs `ride serve` until interrupted.
pub fn run(a: Args) -> Result<()> {
    let served = served(&a)?;
    if !a.host.is_loopback() {
        if a.allow_origin.is_empty() {
            return Err(usage(
                "--allow-origin",
                format!(
                    "serving on {}, not loopback, needs the origin a browser opens it by, e.g. \
                     --allow-origin http://NAME:{}: without it every page could call it",
                    a.host, a.port
                ),
            ));
        }
        eprintln!(
            "warning: serving on {}, not loopback: anyone who reaches this address can run \
             computations here (there is no authentication)",
            a.host
        );
    }
    // the origins are checked before anything listens
    let at = std::net::SocketAddr::new(a.host, a.port);
    Origins::new(at, &a.allow_origin).map_err(|e| usage("--allow-origin", e))?;
    let workers = a
        .workers
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(2, |n| n.get()))
        .clamp(1, 64);
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .max_blocking_threads(workers + 2)
        .enable_all()
        .build()
        .context("the server's runtime")?;
    let listener = runtime
        .block_on(async { listen(at) })
        .map_err(|e| usage("--port", format!("cannot listen on {}:{}: {e}", a.host, a.port)))?;
    let addr = listener.local_addr().context("the server has no address")?;
    let origins = Origins::new(addr, &a.allow_origin).map_err(|e| usage("--allow-origin", e))?;
    let state = Arc::new(State {
        served,
        origins,
        workers: Arc::new(Semaphore::new(workers)),
        waiting: Default::default(),
    });
    runtime.block_on(async move {
        // the address line is what scripts and tests wait for: flushed at once
        println!(
            "ride serve: http://{addr}/ ({} vehicle(s), {workers} worker(s))",
            state.served.vehicles.len()
        );
        accept(listener, state).await
    })
}

/// The listening socket, with a backlog of [`BACKLOG`] so that a burst of connections waits
/// for `accept` instead of being dropped.
fn listen(addr: std::net::SocketAddr) -> std::io::Result<tokio::net::TcpListener> {
    let socket = match addr {
        std::net::SocketAddr::V4(_) => tokio::net::TcpSocket::new_v4()?,
        std::net::SocketAddr::V6(_) => tokio::net::TcpSocket::new_v6()?,
    };
    socket.set_reuseaddr(true)?;
    socket.bind(addr)?;
    socket.listen(BACKLOG)
}

/// Accepts connections for ever: each gets a slot of [`MAX_CONNECTIONS`] or a 503; an accept
/// error (no file descriptor left, say) backs off up to a second instead of spinning.
async fn accept(listener: tokio::net::TcpListener, state: Arc<State>) -> Result<()> {
    let slots = Arc::new(Semaphore::new(MAX_CONNECTIONS));
    let mut backoff = Duration::from_millis(10);
    loop {
        match listener.accept().await {
            Ok((stream, _)) => {
                backoff = Duration::from_millis(10);
                let _ = stream.set_nodelay(true);
                match slots.clone().try_acquire_owned() {
                    Ok(slot) => drop(tokio::spawn(connection(stream, state.clone(), slot))),
                    Err(_) => drop(tokio::spawn(busy(stream))),
                }
            }
            Err(e) => {
                eprintln!("ride serve: cannot accept a connection ({e}); retrying in {backoff:?}");
                tokio::time::sleep(backoff).await;
                backoff = (backoff * 2).min(Duration::from_secs(1));
            }
        }
    }
}

/// Serves one connection with hyper: HTTP/1.1 keep-alive, headers within [`TIMEOUT`] of the
/// request's start (which also closes an idle connection), at most [`MAX_HEADERS`] headers of
/// [`MAX_HEAD`] bytes.
async fn connection(stream: tokio::net::TcpStream, state: Arc<State>, _slot: OwnedSemaphorePermit) {
    use hyper_util::rt::{TokioIo, TokioTimer};
    let clock = Arc::new(Clock::default());
    let io = TokioIo::new(Deadline::new(stream, clock.clone(), TIMEOUT));
    let service = hyper::service::service_fn(move |r| handle(state.clone(), clock.clone(), r));
    let served = hyper::server::conn::http1::Builder::new()
        .timer(TokioTimer::new())
        .header_read_timeout(TIMEOUT)
        .keep_alive(true)
        // a client that shuts its side after the request still reads the answer
        .half_close(true)
        .max_headers(MAX_HEADERS)
        .max_header_size(MAX_HEAD)
        .serve_connection(io, service)
        .await;
    if let Err(e) = served
        && !e.is_incomplete_message()
    {
        eprintln!("(connection) {e}");
    }
}

/// Answers 503 to a connection beyond [`MAX_CONNECTIONS`], within a second, and closes it.
async fn busy(mut stream: tokio::net::TcpStream) {
    use tokio::io::AsyncWriteExt;
    let body = format!(r#"{{"error":"{MAX_CONNECTIONS} connections are open already"}}"#);
    let text = format!(
        "HTTP/1.1 503 Service Unavailable\r\nContent-Type: application/json\r\nContent-Length: \
         {}\r\nConnection: close\r\nRetry-After: 1\r\n\r\n{body}",
        body.len()
    );
    let write = async {
        stream.write_all(text.as_bytes()).await?;
        stream.shutdown().await
    };
    let _ = tokio::time::timeout(Duration::from_secs(1), write).await;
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
    let stevens = match &a.stevens {
        Some(p) => Some((p.clone(), ride::perception::read_model(p)?)),
        None => None,
    };
    Ok(Served { vehicles, stevens })
}
