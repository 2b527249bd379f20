//! The HTTP face of `ride serve` on hyper: one connection's service. A request is checked from
//! its head ([`super::serve_guard`]) before anything is read or computed, its body is read
//! under the connection's deadline ([`super::serve_io`]), and only then does a compute worker
//! see it, complete and parsed.

use super::serve_api::{Answer, COMMANDS, Served};
use super::serve_guard::{Origins, Refusal, check_method, check_post};
use super::serve_io::Clock;
use http_body_util::{BodyExt, Full, Limited};
use hyper::body::{Bytes, Incoming};
use hyper::http::{HeaderValue, Method, Request, Response, StatusCode, header};
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;
use tokio::sync::Semaphore;

/// The largest request body, bytes.
pub(super) const MAX_BODY: usize = 1 << 20;
/// The most of a refused body that is read and dropped, bytes.
const MAX_DRAIN: usize = 8 << 20;
/// Requests waiting for a compute worker before further ones are answered 503.
pub(super) const QUEUE: usize = 256;
/// How long a client has to send a whole request, headers and body, or to take an answer.
pub(super) const TIMEOUT: Duration = Duration::from_secs(10);
const JSON: &str = "application/json";
const HTML: &str = "text/html; charset=utf-8";
/// The page's policy: its own inline script and style, calls to its own origin only, never
/// framed by another page.
const PAGE_POLICY: &str = "default-src 'none'; script-src 'unsafe-inline'; style-src \
     'unsafe-inline'; img-src 'self' data:; connect-src 'self'; frame-ancestors 'none'; \
     form-action 'none'; base-uri 'none'";

/// The explorer page, embedded: plain HTML and JavaScript, no library, no network.
const PAGE: &str = include_str!("../../assets/explorer.html");

/// What every connection shares: the served files, who may call, and the compute workers.
pub(super) struct State {
    pub served: Served,
    pub origins: Origins,
    /// One permit per compute worker.
    pub workers: Arc<Semaphore>,
    /// Requests waiting for a permit.
    pub waiting: AtomicUsize,
}

/// An answer with its content type.
fn response(status: u16, kind: &'static str, body: String) -> Response<Full<Bytes>> {
    let mut r = Response::new(Full::new(Bytes::from(body)));
    *r.status_mut() = StatusCode::from_u16(status).unwrap_or(StatusCode::INTERNAL_SERVER_ERROR);
    let h = r.headers_mut();
    h.insert(header::CONTENT_TYPE, HeaderValue::from_static(kind));
    h.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
    h.insert(header::X_CONTENT_TYPE_OPTIONS, HeaderValue::from_static("nosniff"));
    if kind == HTML {
        h.insert(header::CONTENT_SECURITY_POLICY, HeaderValue::from_static(PAGE_POLICY));
        h.insert(header::X_FRAME_OPTIONS, HeaderValue::from_static("DENY"));
    }
    r
}

fn answered(a: Answer) -> Response<Full<Bytes>> {
    response(a.status, JSON, a.body)
}

/// A refusal, closing the connection: the request's body (if any) is left unread.
fn refused(r: Refusal) -> Response<Full<Bytes>> {
    let mut a = answered(Answer::error(r.0, r.1));
    a.headers_mut().insert(header::CONNECTION, HeaderValue::from_static("close"));
    a
}

/// Reads and drops at most [`MAX_DRAIN`] bytes of a refused body before the deadline, so that
/// the client reads the refusal instead of a reset connection.
async fn drain(body: Incoming, deadline: tokio::time::Instant) {
    let mut body = Limited::new(body, MAX_DRAIN);
    let drop_all = async move { while let Some(Ok(_)) = body.frame().await {} };
    let _ = tokio::time::timeout_at(deadline, drop_all).await;
}

/// Answers one request, and logs it on stderr: method, path, status and time.
pub(super) async fn handle(
    state: Arc<State>,
    clock: Arc<Clock>,
    request: Request<Incoming>,
) -> Result<Response<Full<Bytes>>, std::convert::Infallible> {
    let start = clock.take();
    let what = format!("{} {}", request.method(), request.uri().path());
    let answer = match state.origins.check(request.version(), request.headers()) {
        Err(r) => refused(r),
        Ok(()) => route(&state, &clock, start, request).await,
    };
    let ms = start.elapsed().as_secs_f64() * 1e3;
    eprintln!("{what} {} {ms:.1} ms", answer.status().as_u16());
    Ok(answer)
}

/// The route of a checked request.
async fn route(
    state: &Arc<State>,
    clock: &Clock,
    start: tokio::time::Instant,
    request: Request<Incoming>,
) -> Response<Full<Bytes>> {
    let path = request.uri().path().to_string();
    let command = match path.as_str() {
        "/" => {
            return match check_method(request.method(), &Method::GET, "/") {
                Ok(()) => response(200, HTML, PAGE.to_string()),
                Err(r) => refused(r),
            };
        }
        "/api/vehicles" => {
            if let Err(r) = check_method(request.method(), &Method::GET, &path) {
                return refused(r);
            }
            return compute(state, None, Vec::new()).await;
        }
        p => match p.strip_prefix("/api/") {
            Some(c) if COMMANDS.contains(&c) || matches!(c, "toml" | "keys") => c.to_string(),
            _ => {
                return answered(Answer::error(
                    404,
                    format!(
                        "no route `{}`: the routes are /, /api/vehicles, /api/toml, /api/keys \
                         and /api/{{{}}}",
                        path.chars().take(100).collect::<String>(),
                        COMMANDS.join(",")
                    ),
                ));
            }
        },
    };
    let checked = check_method(request.method(), &Method::POST, &format!("/api/{command}"))
        .and_then(|()| check_post(request.headers(), MAX_BODY));
    if let Err(r) = checked {
        if r.0 == 413 {
            drain(request.into_body(), start + TIMEOUT).await;
        }
        return refused(r);
    }
    let body = Limited::new(request.into_body(), MAX_BODY).collect();
    let body = match tokio::time::timeout_at(start + TIMEOUT, body).await {
        Ok(Ok(b)) => b.to_bytes().to_vec(),
        Ok(Err(_)) => return refused(Refusal(400, "the body did not arrive whole".into())),
        Err(_) => return refused(Refusal(408, "the request did not arrive in time".into())),
    };
    clock.reset();
    compute(state, Some(command), body).await
}

/// Runs a route's work on a compute worker, waiting in a bounded queue for one (503 beyond it):
/// `None` is `/api/vehicles`.
async fn compute(
    state: &Arc<State>,
    command: Option<String>,
    body: Vec<u8>,
) -> Response<Full<Bytes>> {
    if state.waiting.fetch_add(1, Ordering::SeqCst) >= QUEUE {
        state.waiting.fetch_sub(1, Ordering::SeqCst);
        return answered(Answer::error(503, format!("{QUEUE} requests are waiting already")));
    }
    let permit = state.workers.clone().acquire_owned().await;
    state.waiting.fetch_sub(1, Ordering::SeqCst);
    let Ok(permit) = permit else {
        return answered(Answer::error(503, "the server is stopping"));
    };
    let shared = state.clone();
    let job = tokio::task::spawn_blocking(move || {
        let _held = permit;
        let served = &shared.served;
        match command.as_deref() {
            None => super::serve_edit::vehicles(served),
            Some("toml") => super::serve_edit::edited(served, &body),
            Some("keys") => super::serve_edit::keys(&body),
            Some(c) => super::serve_api::answer(served, c, &body),
        }
    });
    answered(job.await.unwrap_or_else(|_| {
        Answer::error(500, "internal error in ride (a bug): see the server's log")
    }))
}
