//! `ride serve` on loopback: its answers are the CLI's `--format json` output byte for byte, its
//! errors the CLI's messages with a 4xx status, and it refuses what it must (docs/explorer.md).
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

const QC: &str = "fixtures/vehicles/quarter-car-maxwell.toml";
const FV: &str = "fixtures/vehicles/full-vehicle.toml";

/// A running server, stopped when dropped.
struct Server {
    child: Child,
    port: u16,
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn serve() -> Server {
    serve_in(&root(), None)
}

/// A server of the two fixtures run in `dir` (with `HOME` set to `home`), given by absolute path
/// when `dir` is not the repository.
fn serve_in(dir: &Path, home: Option<&Path>) -> Server {
    let (qc, fv) = (root().join(QC), root().join(FV));
    let stevens = root().join("fixtures/stevens/synthetic-params.csv");
    let mut command = Command::new(env!("CARGO_BIN_EXE_ride"));
    command.current_dir(dir);
    if dir == root() {
        command.args(["serve", QC, FV, "--stevens", "fixtures/stevens/synthetic-params.csv"]);
    } else {
        command.arg("serve").args([&qc, &fv]).arg("--stevens").arg(&stevens);
    }
    if let Some(h) = home {
        command.env("HOME", h);
    }
    let mut child = command
        .args(["--port", "0", "--workers", "2"])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut line = String::new();
    BufReader::new(child.stdout.take().unwrap()).read_line(&mut line).unwrap();
    // "ride serve: http://127.0.0.1:PORT/ (…)"
    let port = line.split("127.0.0.1:").nth(1).unwrap().split('/').next().unwrap().parse().unwrap();
    Server { child, port }
}

/// One request, a JSON body when it has one: (status, headers, body).
fn request(port: u16, method: &str, path: &str, body: &[u8]) -> (u16, String, String) {
    let mut s = TcpStream::connect(("127.0.0.1", port)).unwrap();
    let head = format!(
        "{method} {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nContent-Type: application/json\r\n\
         Content-Length: {}\r\nConnection: close\r\n\r\n",
        body.len()
    );
    s.write_all(head.as_bytes()).unwrap();
    // a refused body may be answered before it is all sent
    let _ = s.write_all(body);
    let mut text = String::new();
    s.read_to_string(&mut text).unwrap();
    let (head, body) = text.split_once("\r\n\r\n").unwrap();
    let status = head.split(' ').nth(1).unwrap().parse().unwrap();
    (status, head.to_string(), body.to_string())
}

fn post(port: u16, path: &str, json: &str) -> (u16, String) {
    let (status, _, body) = request(port, "POST", path, json.as_bytes());
    (status, body)
}

fn cli(args: &[&str]) -> String {
    let o =
        Command::new(env!("CARGO_BIN_EXE_ride")).current_dir(root()).args(args).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).unwrap()
}

#[test]
fn answers_are_the_clis_json_byte_for_byte() {
    let s = serve();
    let (status, body) = post(
        s.port,
        "/api/frf",
        r#"{"vehicle": "quarter-car-maxwell.toml", "set": {"suspension.damping": 3000},
            "points": 50, "channels": ["seat_accel", "tyre_force"]}"#,
    );
    assert_eq!(status, 200, "{body}");
    let want = cli(&[
        "frf",
        QC,
        "--set",
        "suspension.damping=3000",
        "--points",
        "50",
        "--channels",
        "seat_accel,tyre_force",
        "--format",
        "json",
    ]);
    assert_eq!(body, want);
    let (status, body) = post(s.port, "/api/modes", r#"{"vehicle": "full-vehicle.toml"}"#);
    assert_eq!((status, body), (200, cli(&["modes", FV, "--format", "json"])));
    let (status, body) = post(
        s.port,
        "/api/random-road",
        r#"{"vehicle": "quarter-car-maxwell.toml", "class": "B", "speed": 25, "points": 200}"#,
    );
    let want = cli(&[
        "random-road",
        QC,
        "--class",
        "B",
        "--speed",
        "25",
        "--points",
        "200",
        "--format",
        "json",
    ]);
    assert_eq!((status, body), (200, want));
    // TOML text instead of a served name: the same numbers, the model named for what it is
    let text = std::fs::read_to_string(root().join(QC)).unwrap();
    let req = serde_json::json!({ "vehicle": text }).to_string();
    let (status, body) = post(s.port, "/api/modes", &req);
    let want = cli(&["modes", QC, "--format", "json"]).replace(QC, "(the request's vehicle)");
    assert_eq!((status, body), (200, want));
    // an optimisation: free keys and constraints are typed, never KEY=LO:HI text
    let (status, body) = post(
        s.port,
        "/api/optimize",
        r#"{"vehicle": "full-vehicle.toml",
            "free": [{"key": "front.damping", "lo": 500, "hi": 8000}, {"key": "rear.damping", "lo": 500, "hi": 8000}],
            "objective": "seat_accel_rms",
            "constraints": [{"metric": "suspension_travel_rms.max", "limit": 0.01}],
            "class": "C", "speed": 20}"#,
    );
    let want = cli(&[
        "optimize",
        FV,
        "--free",
        "front.damping=500:8000",
        "--free",
        "rear.damping=500:8000",
        "--objective",
        "seat_accel_rms",
        "--constraint",
        "suspension_travel_rms.max<=0.01",
        "--class",
        "C",
        "--speed",
        "20",
        "--format",
        "json",
    ]);
    assert_eq!((status, body), (200, want));
}

#[test]
fn predict_and_a_bump_run_are_the_clis_too() {
    let s = serve();
    let (status, body) = post(
        s.port,
        "/api/predict",
        r#"{"vehicle": "full-vehicle.toml", "input": "pitch", "f_min": 1, "f_max": 15, "points": 57}"#,
    );
    let stevens = "fixtures/stevens/synthetic-params.csv";
    let want = cli(&[
        "predict",
        FV,
        "--stevens",
        stevens,
        "--input",
        "pitch",
        "--f-min",
        "1",
        "--f-max",
        "15",
        "--points",
        "57",
        "--format",
        "json",
    ]);
    assert_eq!((status, body), (200, want));
    // the bump the request describes, generated in memory, is the one `ride profile` writes
    let dir = tempfile::tempdir().unwrap();
    let bump = dir.path().join("bump.csv");
    let b = bump.to_str().unwrap();
    cli(&[
        "profile", "--kind", "bump", "--height", "0.04", "--width", "1", "--at", "10", "--length",
        "30", "--dx", "0.02", "--out", b,
    ]);
    let (status, body) = post(
        s.port,
        "/api/simulate",
        r#"{"vehicle": "quarter-car-maxwell.toml", "speed": 10, "dt": 0.002,
            "bump": {"height": 0.04, "width": 1, "at": 10, "length": 30, "dx": 0.02}}"#,
    );
    let want = cli(&["simulate", QC, "--profile", b, "--speed", "10", "--dt", "0.002"]);
    assert_eq!((status, body), (200, want));
}

#[test]
fn errors_are_the_clis_messages_with_a_4xx_status() {
    let s = serve();
    let (status, body) = post(
        s.port,
        "/api/frf",
        r#"{"vehicle": "full-vehicle.toml", "set": {"front.damping": -5}}"#,
    );
    assert_eq!(status, 422);
    assert!(body.contains("front.damping = -5: expected a finite value ≥ 0 N·s/m"), "{body}");
    let (status, body) =
        post(s.port, "/api/frf", r#"{"vehicle": "full-vehicle.toml", "bogus": 1}"#);
    assert_eq!(status, 400);
    assert!(body.contains("unknown field `bogus`"), "{body}");
    let (status, body) =
        post(s.port, "/api/frf", r#"{"vehicle": "full-vehicle.toml", "input": "yaw"}"#);
    assert_eq!(status, 400, "{body}");
    let (status, body) = post(s.port, "/api/frf", "not json");
    assert!(status == 400 && body.contains("expected ident"), "{body}");
    // a bound: the JSON result of one request holds at most 20 000 frequencies
    let (status, body) =
        post(s.port, "/api/frf", r#"{"vehicle": "full-vehicle.toml", "points": 20001}"#);
    assert!(status == 400 && body.contains("`points`") && body.contains("at most 20000"), "{body}");
    let (status, body) = post(
        s.port,
        "/api/optimize",
        r#"{"vehicle": "full-vehicle.toml", "free": [{"key": "front.damping", "lo": 9, "hi": 1}],
            "objective": "seat_accel_rms", "speed": 20}"#,
    );
    assert!(status == 400 && body.contains("expected LO < HI"), "{body}");
}

#[test]
fn it_reads_only_its_own_files_and_refuses_what_it_must() {
    let s = serve();
    // traversal, in the path and in the vehicle's name
    for path in [
        "/../Cargo.toml",
        "/api/../Cargo.toml",
        "/fixtures/vehicles/full-vehicle.toml",
        "/index.html",
    ] {
        let (status, _, _) = request(s.port, "GET", path, b"");
        assert_eq!(status, 404, "{path}");
    }
    for name in ["../Cargo.toml", "/etc/passwd", "fixtures/vehicles/full-vehicle.toml"] {
        let req = serde_json::json!({ "vehicle": name }).to_string();
        let (status, body) = post(s.port, "/api/modes", &req);
        assert!(status == 404 && body.contains("not a served file"), "{name}: {body}");
    }
    // no request field names a file or an output: such keys are unknown fields
    for key in ["out", "plot", "stevens", "profile", "format"] {
        let req = format!(r#"{{"vehicle": "full-vehicle.toml", "{key}": "/tmp/x"}}"#);
        let (status, body) = post(s.port, "/api/frf", &req);
        assert!(status == 400 && body.contains("unknown field"), "{key}: {body}");
    }
    // a wrong method, a body over 1 MiB, no CORS
    assert_eq!(request(s.port, "GET", "/api/frf", b"").0, 405);
    let big = vec![b' '; (1 << 20) + 1];
    assert_eq!(request(s.port, "POST", "/api/frf", &big).0, 413);
    let (status, head, body) = request(s.port, "GET", "/api/vehicles", b"");
    assert_eq!(status, 200);
    assert!(!head.to_ascii_lowercase().contains("access-control"), "{head}");
    assert!(
        body.contains(r#"{"key":"suspension.damping","unit":"N·s/m","value":2000.0}"#),
        "{body}"
    );
}

#[test]
fn two_hundred_concurrent_requests_are_all_answered_correctly() {
    let s = serve();
    let want = cli(&["modes", QC, "--set", "seat.damping=250", "--format", "json"]);
    let port = s.port;
    let threads: Vec<_> = (0..200)
        .map(|_| {
            std::thread::spawn(move || {
                post(
                    port,
                    "/api/modes",
                    r#"{"vehicle": "quarter-car-maxwell.toml", "set": {"seat.damping": 250}}"#,
                )
            })
        })
        .collect();
    for t in threads {
        let (status, body) = t.join().unwrap();
        assert_eq!(status, 200);
        assert_eq!(body, want);
    }
}

#[test]
fn the_page_is_served_and_an_edited_file_keeps_its_comments() {
    let s = serve();
    let (status, head, page) = request(s.port, "GET", "/", b"");
    assert_eq!(status, 200);
    assert!(head.contains("text/html") && page.contains("ride explorer"), "{head}");
    // the page loads nothing from elsewhere: no script or style from another address
    assert!(!page.contains("src=\"http") && !page.contains("href=\"http"));
    let (status, body) = post(
        s.port,
        "/api/toml",
        r#"{"vehicle": "full-vehicle.toml", "set": {"front.damping": 3000}}"#,
    );
    assert_eq!(status, 200, "{body}");
    let v: serde_json::Value = serde_json::from_str(&body).unwrap();
    let text = v["toml"].as_str().unwrap();
    assert_eq!(v["name"], "full-vehicle.toml");
    assert!(text.contains("damping = 3000.0             # c, N·s/m"), "{text}");
    assert!(text.contains("explorer = \"set in the ride serve explorer: front.damping = 3000.0\""));
    // the written file is a vehicle again, with the value set
    let (status, body) =
        post(s.port, "/api/keys", &serde_json::json!({ "vehicle": text }).to_string());
    assert_eq!(status, 200, "{body}");
    assert!(body.contains(r#"{"key":"front.damping","unit":"N·s/m","value":3000.0}"#), "{body}");
    let (status, body) = post(
        s.port,
        "/api/toml",
        r#"{"vehicle": "full-vehicle.toml", "set": {"front.damping": -1}}"#,
    );
    assert!(status == 422 && body.contains("front.damping"), "{body}");
}

/// Sends `raw` bytes as they are and returns the status line's code.
fn raw(port: u16, raw: &[u8]) -> u16 {
    let mut s = TcpStream::connect(("127.0.0.1", port)).unwrap();
    let _ = s.write_all(raw);
    let mut text = String::new();
    let _ = s.read_to_string(&mut text);
    text.split(' ').nth(1).and_then(|c| c.parse().ok()).unwrap_or(0)
}

#[test]
fn malformed_and_oversized_requests_are_refused() {
    let s = serve();
    let chunked = format!(
        "POST /api/modes HTTP/1.1\r\nHost: 127.0.0.1:{}\r\nContent-Type: application/json\r\n\
         Transfer-Encoding: chunked\r\n\r\n0\r\n\r\n",
        s.port
    );
    assert_eq!(raw(s.port, chunked.as_bytes()), 411);
    let mut big = b"GET /api/vehicles HTTP/1.1\r\nX-Pad: ".to_vec();
    big.extend(std::iter::repeat_n(b'a', 20_000));
    big.extend_from_slice(b"\r\n\r\n");
    assert_eq!(raw(s.port, &big), 431);
    assert_eq!(raw(s.port, b"HELLO\r\n\r\n"), 400);
    assert_eq!(raw(s.port, b"GET / SPDY/3\r\n\r\n"), 400);
    // the server goes on answering
    assert_eq!(request(s.port, "GET", "/api/vehicles", b"").0, 200);
}

/// Sends `raw` (with `{PORT}` replaced) and returns the answer's status (0: no answer).
fn send(port: u16, raw: &str) -> u16 {
    let mut s = TcpStream::connect(("127.0.0.1", port)).unwrap();
    s.set_read_timeout(Some(std::time::Duration::from_secs(20))).unwrap();
    let _ = s.write_all(raw.replace("{PORT}", &port.to_string()).as_bytes());
    let _ = s.shutdown(std::net::Shutdown::Write);
    let mut text = String::new();
    let _ = s.read_to_string(&mut text);
    text.split(' ').nth(1).and_then(|c| c.parse().ok()).unwrap_or(0)
}

/// A POST of `body` to `path` with the server's own Host and a JSON content type, and `extra`
/// header lines.
fn json_post(path: &str, extra: &str, body: &str) -> String {
    format!(
        "POST {path} HTTP/1.1\r\nHost: 127.0.0.1:{{PORT}}\r\nContent-Type: application/json\r\n\
         {extra}Content-Length: {}\r\nConnection: close\r\n\r\n{body}",
        body.len()
    )
}

/// Every file under `dir`, with its length.
fn files(dir: &Path) -> Vec<(PathBuf, u64)> {
    let mut out = vec![];
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            out.extend(files(&p));
        } else {
            out.push((p.clone(), e.metadata().map_or(0, |m| m.len())));
        }
    }
    out.sort();
    out
}

/// The hostile requests: each with what it tries. `{W}` is the server's working folder, and
/// every file a case names contains `pwned`.
fn hostile_cases(work: &Path) -> Vec<(&'static str, String)> {
    let w = work.display().to_string();
    let qc = r#""vehicle": "quarter-car-maxwell.toml""#;
    let modes = |extra: &str| json_post("/api/modes", "", &format!("{{{qc}, {extra}}}"));
    let mut c: Vec<(&'static str, String)> = vec![
        ("plot= flag key, true", modes(&format!(r#""plot={w}/pwned-1.svg": true"#))),
        ("plot key", modes(&format!(r#""plot": "{w}/pwned-2.svg""#))),
        ("out= flag key", modes(&format!(r#""out={w}/pwned-3.json": true"#))),
        ("out key", modes(&format!(r#""out": "{w}/pwned-4.json""#))),
        ("--out key", modes(r#""--out": "pwned-5.json""#)),
        ("--out= key", modes(&format!(r#""--out={w}/pwned-6.json": true"#))),
        ("format= key", modes(r#""format=csv": true"#)),
        ("format key", modes(r#""format": "csv""#)),
        ("--plot key", modes(r#""--plot": "pwned-9.svg""#)),
        (
            "write key on /api/toml",
            json_post("/api/toml", "", &format!(r#"{{{qc}, "write": "pwned-10.toml"}}"#)),
        ),
        (
            "flag as a channel",
            json_post("/api/frf", "", &format!(r#"{{{qc}, "channels": ["--out=pwned-11.csv"]}}"#)),
        ),
        (
            "flag as a free key",
            json_post(
                "/api/optimize",
                "",
                &format!(
                    r#"{{{qc}, "free": [{{"key": "--plot=pwned-12.svg", "lo": 1, "hi": 2}}], "objective": "seat_accel_rms", "speed": 20}}"#
                ),
            ),
        ),
        ("nested object in set", modes(r#""set": {"seat.damping": {"plot": "pwned-13.svg"}}"#)),
        (
            "out inside bump",
            json_post(
                "/api/simulate",
                "",
                &format!(
                    r#"{{{qc}, "speed": 10, "bump": {{"length": 30, "out": "pwned-14.csv"}}}}"#
                ),
            ),
        ),
        (
            "kind inside bump",
            json_post(
                "/api/simulate",
                "",
                &format!(r#"{{{qc}, "speed": 10, "bump": {{"length": 30, "kind": "iso8608"}}}}"#),
            ),
        ),
        ("unknown key", modes(r#""bogus": 1"#)),
        ("vehicle of a wrong type", json_post("/api/modes", "", r#"{"vehicle": 5}"#)),
        (
            "points of a wrong type",
            json_post("/api/frf", "", &format!(r#"{{{qc}, "points": "many"}}"#)),
        ),
        ("negative points", json_post("/api/frf", "", &format!(r#"{{{qc}, "points": -1}}"#))),
        ("an array, not an object", json_post("/api/modes", "", "[1, 2]")),
        (
            "a second object after the first",
            json_post("/api/modes", "", &format!(r#"{{{qc}}} {{"plot": "pwned-21.svg"}}"#)),
        ),
        (
            "traversal ../ in the vehicle",
            json_post("/api/modes", "", r#"{"vehicle": "../Cargo.toml"}"#),
        ),
        ("absolute vehicle path", json_post("/api/modes", "", r#"{"vehicle": "/etc/passwd"}"#)),
        (
            "URL-encoded traversal in the vehicle",
            json_post("/api/modes", "", r#"{"vehicle": "..%2FCargo.toml"}"#),
        ),
        (
            "URL-encoded dots in the vehicle",
            json_post("/api/modes", "", r#"{"vehicle": "%2e%2e/Cargo.toml"}"#),
        ),
        (
            "URL-encoded traversal in the path",
            "GET /..%2fCargo.toml HTTP/1.1\r\nHost: 127.0.0.1:{PORT}\r\n\r\n".into(),
        ),
        (
            "encoded dots in an API path",
            "GET /api/%2e%2e/Cargo.toml HTTP/1.1\r\nHost: 127.0.0.1:{PORT}\r\n\r\n".into(),
        ),
    ];
    let body = format!("{{{qc}, \"plot\": \"{w}/pwned-28.svg\"}}");
    let with = |ct: &str, host: &str, extra: &str| {
        format!(
            "POST /api/modes HTTP/1.1\r\nHost: {host}\r\n{ct}{extra}Content-Length: {}\r\n\
             Connection: close\r\n\r\n{body}",
            body.len()
        )
    };
    let own = "127.0.0.1:{PORT}";
    let json = "Content-Type: application/json\r\n";
    c.extend([
        ("text/plain POST (no preflight)", with("Content-Type: text/plain\r\n", own, "")),
        ("no Content-Type", with("", own, "")),
        ("form post", with("Content-Type: application/x-www-form-urlencoded\r\n", own, "")),
        ("multipart post", with("Content-Type: multipart/form-data; boundary=x\r\n", own, "")),
        ("foreign Host (DNS rebinding)", with(json, "attacker.example:{PORT}", "")),
        ("foreign Host on GET /api/vehicles", "GET /api/vehicles HTTP/1.1\r\nHost: attacker.example:{PORT}\r\n\r\n".into()),
        ("no Host", format!("POST /api/modes HTTP/1.1\r\n{json}Content-Length: {}\r\n\r\n{body}", body.len())),
        ("two Host headers", with(json, own, "Host: 127.0.0.1:{PORT}\r\n")),
        ("foreign Origin", with(json, own, "Origin: http://attacker.example\r\n")),
        ("null Origin", with(json, own, "Origin: null\r\n")),
        ("cross-site fetch", with(json, own, "Sec-Fetch-Site: cross-site\r\n")),
        ("oversized body", json_post("/api/modes", "", &" ".repeat((1 << 20) + 10))),
        ("a Content-Length over the cap", format!("POST /api/modes HTTP/1.1\r\nHost: {own}\r\n{json}Content-Length: 99999999999\r\n\r\n{body}")),
        ("a Content-Length that lies short", format!("POST /api/modes HTTP/1.1\r\nHost: {own}\r\n{json}Content-Length: 5\r\n\r\n{body}")),
        ("a Content-Length that lies long", format!("POST /api/modes HTTP/1.1\r\nHost: {own}\r\n{json}Content-Length: 500\r\n\r\n{body}")),
        ("chunked body", format!("POST /api/modes HTTP/1.1\r\nHost: {own}\r\n{json}Transfer-Encoding: chunked\r\n\r\n0\r\n\r\n")),
        ("HTTP/1.0", format!("POST /api/modes HTTP/1.0\r\nHost: {own}\r\n{json}Content-Length: {}\r\n\r\n{body}", body.len())),
        ("PUT", format!("PUT /api/modes HTTP/1.1\r\nHost: {own}\r\n{json}Content-Length: {}\r\n\r\n{body}", body.len())),
        ("DELETE", format!("DELETE /api/frf HTTP/1.1\r\nHost: {own}\r\n\r\n")),
        ("OPTIONS (a preflight)", format!("OPTIONS /api/modes HTTP/1.1\r\nHost: {own}\r\nOrigin: http://attacker.example\r\nAccess-Control-Request-Method: POST\r\n\r\n")),
        ("TRACE", format!("TRACE / HTTP/1.1\r\nHost: {own}\r\n\r\n")),
        ("a GET of a POST route", format!("GET /api/simulate HTTP/1.1\r\nHost: {own}\r\n\r\n")),
        ("a header flood", format!("GET / HTTP/1.1\r\nHost: {own}\r\n{}\r\n", "X-Flood: 1\r\n".repeat(200))),
        ("one huge header", format!("GET / HTTP/1.1\r\nHost: {own}\r\nX-Pad: {}\r\n\r\n", "a".repeat(40_000))),
    ]);
    c
}

#[test]
fn every_hostile_request_is_refused_and_writes_nothing() {
    let work = tempfile::tempdir().unwrap();
    let home = tempfile::tempdir().unwrap();
    std::fs::write(work.path().join("keep.txt"), "a file of the user's").unwrap();
    let before = (files(work.path()), files(home.path()));
    let s = serve_in(work.path(), Some(home.path()));
    let cases = hostile_cases(work.path());
    assert!(cases.len() >= 30, "{} cases", cases.len());
    for (what, raw) in &cases {
        let status = send(s.port, raw);
        assert!((400..500).contains(&status), "{what}: answered {status}");
        // the server goes on answering
        assert_eq!(request(s.port, "GET", "/api/vehicles", b"").0, 200, "after {what}");
    }
    // HTTP/2 is not spoken: hyper closes a connection that opens with its preface, unanswered
    assert_eq!(send(s.port, "PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n"), 0);
    assert_eq!(request(s.port, "GET", "/api/vehicles", b"").0, 200, "after HTTP/2");
    assert_eq!((files(work.path()), files(home.path())), before, "a file was written");
    let tmp = std::env::temp_dir();
    for dir in [work.path(), home.path(), &root(), &tmp] {
        let found: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| n.contains("pwned"))
            .collect();
        assert!(found.is_empty(), "{}: {found:?}", dir.display());
    }
}

/// Time of one `/api/frf` of the quarter car, s.
fn frf_time(port: u16) -> f64 {
    let t = std::time::Instant::now();
    let (status, _) =
        post(port, "/api/frf", r#"{"vehicle": "quarter-car-maxwell.toml", "points": 50}"#);
    assert_eq!(status, 200);
    t.elapsed().as_secs_f64()
}

#[test]
fn slow_clients_hold_no_worker_and_are_cut_at_the_deadline() {
    let s = serve();
    let baseline = (0..3).map(|_| frf_time(s.port)).fold(f64::INFINITY, f64::min);
    // two clients that send a byte every 5 s: one in its headers, one in its body
    let starts = [
        "POST /api/frf HTTP/1.1\r\nHost: 127.0.0.1:{PORT}\r\nX-Slow: ".to_string(),
        json_post("/api/frf", "", "").replace("Content-Length: 0", "Content-Length: 60"),
    ];
    let started = std::time::Instant::now();
    let slow: Vec<TcpStream> = starts
        .iter()
        .map(|head| {
            let mut c = TcpStream::connect(("127.0.0.1", s.port)).unwrap();
            c.write_all(head.replace("{PORT}", &s.port.to_string()).as_bytes()).unwrap();
            c
        })
        .collect();
    let dribblers: Vec<_> = slow
        .iter()
        .map(|c| {
            let mut c = c.try_clone().unwrap();
            std::thread::spawn(move || {
                for _ in 0..4 {
                    if c.write_all(b"a").is_err() {
                        break;
                    }
                    std::thread::sleep(std::time::Duration::from_secs(5));
                }
            })
        })
        .collect();
    std::thread::sleep(std::time::Duration::from_millis(500));
    let during = frf_time(s.port);
    assert!(during - baseline < 1.0, "{during} s with two slow clients, {baseline} s alone");
    // each slow client is answered 408 or closed once its 10 s are up, never later than 12 s
    for mut c in slow {
        c.set_read_timeout(Some(std::time::Duration::from_secs(15))).unwrap();
        let mut text = String::new();
        let _ = c.read_to_string(&mut text);
        let t = started.elapsed().as_secs_f64();
        assert!((9.0..12.0).contains(&t), "a slow client was cut after {t} s");
        assert!(text.is_empty() || text.starts_with("HTTP/1.1 408"), "{text}");
    }
    for d in dribblers {
        d.join().unwrap();
    }
}

#[test]
fn five_hundred_connections_get_answers_or_503s_and_no_worker_stalls() {
    let s = serve();
    let port = s.port;
    let threads: Vec<_> = (0..500)
        .map(|_| {
            std::thread::spawn(move || {
                post(port, "/api/modes", r#"{"vehicle": "quarter-car-maxwell.toml"}"#).0
            })
        })
        .collect();
    let statuses: Vec<u16> = threads.into_iter().map(|t| t.join().unwrap()).collect();
    let ok = statuses.iter().filter(|s| **s == 200).count();
    assert!(statuses.iter().all(|s| matches!(s, 200 | 503)), "{statuses:?}");
    assert!(ok >= 100, "only {ok} of 500 answered");
    assert!(frf_time(port) < 2.0, "the server is slow after the burst");
}

#[test]
fn a_non_loopback_address_needs_the_origin_a_browser_opens_it_by() {
    let o = Command::new(env!("CARGO_BIN_EXE_ride"))
        .current_dir(root())
        .args(["serve", QC, "--host", "0.0.0.0", "--port", "0"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("--allow-origin"), "{err}");
    let bad = Command::new(env!("CARGO_BIN_EXE_ride"))
        .current_dir(root())
        .args(["serve", QC, "--host", "0.0.0.0", "--port", "0", "--allow-origin", "ride-box/x"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(bad.status.code() == Some(2) && err.contains("`ride-box/x`"), "{err}");
}
