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
    let mut child = Command::new(env!("CARGO_BIN_EXE_ride"))
        .current_dir(root())
        .args(["serve", QC, FV, "--stevens", "fixtures/stevens/synthetic-params.csv"])
        .args(["--port", "0", "--workers", "2"])
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut line = String::new();
    BufReader::new(child.stdout.take().unwrap()).read_line(&mut line).unwrap();
    // "ride serve: http://127.0.0.1:PORT/ (…)"
    let port = line.split("127.0.0.1:").nth(1).unwrap().split('/').next().unwrap().parse().unwrap();
    Server { child, port }
}

/// One request: (status, headers, body).
fn request(port: u16, method: &str, path: &str, body: &[u8]) -> (u16, String, String) {
    let mut s = TcpStream::connect(("127.0.0.1", port)).unwrap();
    let head = format!(
        "{method} {path} HTTP/1.1\r\nHost: localhost\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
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
    // an optimisation: the repeated flags come from arrays
    let (status, body) = post(
        s.port,
        "/api/optimize",
        r#"{"vehicle": "full-vehicle.toml", "free": ["front.damping=500:8000", "rear.damping=500:8000"],
            "objective": "seat_accel_rms", "constraint": ["suspension_travel_rms.max<=0.01"],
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
    assert!(body.contains("unexpected argument '--bogus'"), "{body}");
    let (status, body) =
        post(s.port, "/api/frf", r#"{"vehicle": "full-vehicle.toml", "input": "yaw"}"#);
    assert_eq!(status, 400, "{body}");
    let (status, body) = post(s.port, "/api/frf", "not json");
    assert!(status == 400 && body.contains("not a JSON object"), "{body}");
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
    // options that name files or outputs
    for key in ["out", "plot", "stevens", "profile", "format"] {
        let req = format!(r#"{{"vehicle": "full-vehicle.toml", "{key}": "/tmp/x"}}"#);
        let (status, body) = post(s.port, "/api/frf", &req);
        assert!(status == 400 && body.contains("is not taken by the API"), "{key}: {body}");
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
    let chunked =
        b"POST /api/modes HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n\r\n0\r\n\r\n";
    assert_eq!(raw(s.port, chunked), 411);
    let mut big = b"GET /api/vehicles HTTP/1.1\r\nX-Pad: ".to_vec();
    big.extend(std::iter::repeat_n(b'a', 20_000));
    big.extend_from_slice(b"\r\n\r\n");
    assert_eq!(raw(s.port, &big), 431);
    assert_eq!(raw(s.port, b"HELLO\r\n\r\n"), 400);
    assert_eq!(raw(s.port, b"GET / SPDY/3\r\n\r\n"), 400);
    // the server goes on answering
    assert_eq!(request(s.port, "GET", "/api/vehicles", b"").0, 200);
}
