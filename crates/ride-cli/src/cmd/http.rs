//! The little HTTP/1.1 that `ride serve` speaks: one request per connection, a body only with
//! `Content-Length`, every answer closing its connection. Enough for a page and its API on
//! loopback, small enough to read whole; each limit is a named constant.

use std::io::{Read, Write};
use std::net::TcpStream;

/// The largest request line and headers, bytes.
const MAX_HEAD: usize = 16 << 10;
/// The most of a refused body that is read and dropped, so that the client sees the answer
/// instead of a reset connection, bytes.
const MAX_DRAIN: usize = 8 << 20;

/// A request: its method, its path (without the query) and its body.
#[derive(Debug)]
pub(super) struct Request {
    pub method: String,
    pub path: String,
    pub body: Vec<u8>,
}

/// A request that cannot be taken: the status and why.
#[derive(Debug)]
pub(super) struct Refused(pub u16, pub String);

/// Reads one request from `s`, its body at most `max_body` bytes.
///
/// # Errors
/// [`Refused`] with 400 (malformed), 411 (a body without `Content-Length`), 413 (a body over
/// `max_body`), 431 (headers over [`MAX_HEAD`]), or 408 (the client stopped sending).
pub(super) fn read_request(s: &mut TcpStream, max_body: usize) -> Result<Request, Refused> {
    let mut buf = Vec::with_capacity(1024);
    let end = loop {
        let found = buf.windows(4).position(|w| w == b"\r\n\r\n");
        if found.unwrap_or(buf.len()) > MAX_HEAD {
            return Err(Refused(431, format!("the request's headers are over {MAX_HEAD} bytes")));
        }
        if let Some(i) = found {
            break i;
        }
        let mut chunk = [0u8; 4096];
        match s.read(&mut chunk) {
            Ok(0) => {
                return Err(Refused(400, "the connection closed before the request ended".into()));
            }
            Ok(n) => buf.extend_from_slice(&chunk[..n]),
            Err(_) => return Err(Refused(408, "the request did not arrive in time".into())),
        }
    };
    let head = String::from_utf8_lossy(&buf[..end]).into_owned();
    let mut lines = head.split("\r\n");
    let mut first = lines.next().unwrap_or("").split(' ');
    let (method, target, version) = (first.next(), first.next(), first.next());
    let (Some(method), Some(target), Some(v)) = (method, target, version) else {
        return Err(Refused(400, "not an HTTP request line".into()));
    };
    if !v.starts_with("HTTP/1.") {
        return Err(Refused(400, format!("{v}: only HTTP/1.x is spoken here")));
    }
    let mut length = 0usize;
    for line in lines {
        let Some((name, value)) = line.split_once(':') else { continue };
        match name.trim().to_ascii_lowercase().as_str() {
            "content-length" => {
                length = value
                    .trim()
                    .parse()
                    .map_err(|_| Refused(400, "a bad Content-Length".into()))?;
            }
            "transfer-encoding" => {
                return Err(Refused(411, "send the body with a Content-Length".into()));
            }
            _ => {}
        }
    }
    let mut body = buf[end + 4..].to_vec();
    if length > max_body {
        // read what was sent, up to a bound, so that the client reads the answer
        let mut sink = vec![0u8; 64 << 10];
        let mut left = length.min(MAX_DRAIN).saturating_sub(body.len());
        while left > 0 {
            match s.read(&mut sink[..left.min(64 << 10)]) {
                Ok(0) | Err(_) => break,
                Ok(n) => left -= n,
            }
        }
        return Err(Refused(413, format!("the body is over {max_body} bytes")));
    }
    while body.len() < length {
        let mut chunk = vec![0u8; (length - body.len()).min(64 << 10)];
        match s.read(&mut chunk) {
            Ok(0) => {
                return Err(Refused(400, "the body is shorter than its Content-Length".into()));
            }
            Ok(n) => body.extend_from_slice(&chunk[..n]),
            Err(_) => return Err(Refused(408, "the body did not arrive in time".into())),
        }
    }
    body.truncate(length);
    let path = target.split('?').next().unwrap_or("").to_string();
    Ok(Request { method: method.to_string(), path, body })
}

/// Writes the answer and closes the connection (a client that went away is its own business).
pub(super) fn write_response(s: &mut TcpStream, status: u16, content_type: &str, body: &str) {
    let reason = match status {
        200 => "OK",
        400 => "Bad Request",
        404 => "Not Found",
        405 => "Method Not Allowed",
        408 => "Request Timeout",
        411 => "Length Required",
        413 => "Content Too Large",
        422 => "Unprocessable Content",
        431 => "Request Header Fields Too Large",
        503 => "Service Unavailable",
        _ => "Internal Server Error",
    };
    let head = format!(
        "HTTP/1.1 {status} {reason}\r\nContent-Type: {content_type}\r\nContent-Length: {}\r\n\
         Cache-Control: no-store\r\nConnection: close\r\n\r\n",
        body.len()
    );
    let _ = s.write_all(head.as_bytes()).and_then(|()| s.write_all(body.as_bytes()));
    let _ = s.flush();
    let _ = s.shutdown(std::net::Shutdown::Both);
}
