//! Who may call `ride serve` (docs/explorer.md, "Threat model"): only its own page, in a
//! browser that opened it by its own address. Each check is a pure function of the request's
//! head, so that a refusal does no work and is tested without a socket.

use hyper::http::{HeaderMap, Method, Version, header};
use std::net::SocketAddr;

/// A request refused before any work: its status (400, 403, 411, 413 or 415) and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(super) struct Refusal(pub u16, pub String);

/// The addresses a browser may have opened the server by: each `Host` value it takes, and so
/// the origins (`http://` and the host) whose pages may call it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(super) struct Origins {
    hosts: Vec<String>,
}

impl Origins {
    /// The hosts of a server bound to `addr`: that address with its port, `localhost` with its
    /// port where it is loopback, and each origin of `allowed` (`http://NAME[:PORT]`).
    ///
    /// # Errors
    /// A message naming an `allowed` value that is not an `http://` origin.
    pub(super) fn new(addr: SocketAddr, allowed: &[String]) -> Result<Self, String> {
        let port = addr.port();
        let ip = match addr {
            SocketAddr::V4(a) => a.ip().to_string(),
            SocketAddr::V6(a) => format!("[{}]", a.ip()),
        };
        let mut hosts = vec![format!("{ip}:{port}")];
        if addr.ip().is_loopback() {
            hosts.push(format!("localhost:{port}"));
        }
        if port == 80 {
            let bare: Vec<String> =
                hosts.iter().filter_map(|h| h.rsplit_once(':').map(|p| p.0.to_string())).collect();
            hosts.extend(bare);
        }
        for origin in allowed {
            hosts.push(origin_host(origin)?);
        }
        Ok(Self { hosts })
    }

    /// Whether `host` (a `Host` header's value) is one of the server's own.
    fn is_host(&self, host: &str) -> bool {
        self.hosts.iter().any(|h| h.eq_ignore_ascii_case(host))
    }

    /// Whether `origin` (an `Origin` header's value) is the server's own.
    fn is_origin(&self, origin: &str) -> bool {
        origin.strip_prefix("http://").is_some_and(|h| self.is_host(h))
    }

    /// The server's own origins, for messages.
    pub(super) fn shown(&self) -> String {
        let all: Vec<String> = self.hosts.iter().map(|h| format!("http://{h}")).collect();
        all.join(", ")
    }

    /// Checks a request's head: HTTP/1.1, a `Host` of the server's own, an `Origin` (where
    /// sent) of the server's own, and no `Sec-Fetch-Site` of another site.
    pub(super) fn check(&self, version: Version, headers: &HeaderMap) -> Result<(), Refusal> {
        if version != Version::HTTP_11 {
            return Err(Refusal(400, format!("{version:?}: only HTTP/1.1 is spoken here")));
        }
        let one = |name: header::HeaderName| -> Result<Option<&str>, Refusal> {
            let mut all = headers.get_all(&name).iter();
            match (all.next(), all.next()) {
                (None, _) => Ok(None),
                (Some(v), None) => v
                    .to_str()
                    .map(Some)
                    .map_err(|_| Refusal(400, format!("the {name} header is not text"))),
                (Some(_), Some(_)) => Err(Refusal(400, format!("more than one {name} header"))),
            }
        };
        let host = one(header::HOST)?.ok_or_else(|| {
            Refusal(403, "no Host header: the server answers its own address only".into())
        })?;
        if !self.is_host(host) {
            return Err(Refusal(
                403,
                format!("Host `{host}` is not this server's address ({})", self.shown()),
            ));
        }
        if let Some(origin) = one(header::ORIGIN)?
            && !self.is_origin(origin)
        {
            return Err(Refusal(403, format!("a page of `{origin}` may not call this server")));
        }
        if let Some(site) = one(header::HeaderName::from_static("sec-fetch-site"))?
            && !matches!(site, "same-origin" | "none")
        {
            return Err(Refusal(
                403,
                format!("a {site} request: only the server's own page may call it"),
            ));
        }
        Ok(())
    }
}

/// The host of an `http://NAME[:PORT]` origin, as a browser sends it in `Host`.
fn origin_host(origin: &str) -> Result<String, String> {
    let bad = || format!("`{origin}`: expected an origin http://NAME[:PORT], with no path");
    let host = origin.strip_prefix("http://").ok_or_else(bad)?;
    let ok = |c: char| c.is_ascii_alphanumeric() || ".-:[]".contains(c);
    if host.is_empty() || !host.chars().all(ok) {
        return Err(bad());
    }
    Ok(host.strip_suffix(":80").unwrap_or(host).to_ascii_lowercase())
}

/// Checks the head of a POST to the API: a JSON body of a stated length within `max_body`.
pub(super) fn check_post(headers: &HeaderMap, max_body: usize) -> Result<(), Refusal> {
    let json = headers
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.split(';').next())
        .is_some_and(|t| t.trim().eq_ignore_ascii_case("application/json"));
    if !json {
        return Err(Refusal(415, "POST a JSON body with Content-Type: application/json".into()));
    }
    if headers.contains_key(header::TRANSFER_ENCODING) {
        return Err(Refusal(411, "send the body with a Content-Length".into()));
    }
    let length = headers.get(header::CONTENT_LENGTH).and_then(|v| v.to_str().ok());
    match length.map(str::parse::<usize>) {
        Some(Ok(n)) if n <= max_body => Ok(()),
        Some(Ok(_)) => Err(Refusal(413, format!("the body is over {max_body} bytes"))),
        _ => Err(Refusal(411, "send the body with a Content-Length".into())),
    }
}

/// The method a route takes, or a 405.
pub(super) fn check_method(method: &Method, wanted: &Method, route: &str) -> Result<(), Refusal> {
    if method == wanted {
        return Ok(());
    }
    Err(Refusal(405, format!("{wanted} {route}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn head(pairs: &[(&'static str, &str)]) -> HeaderMap {
        let mut h = HeaderMap::new();
        for (k, v) in pairs {
            h.append(*k, v.parse().unwrap_or_else(|_| header::HeaderValue::from_static("")));
        }
        h
    }

    #[test]
    fn only_the_servers_own_host_and_origin_pass() {
        let o = Origins::new("127.0.0.1:8631".parse().unwrap_or_else(|_| unreachable!()), &[])
            .unwrap_or_else(|e| panic!("{e}"));
        let ok = |h: &[(&'static str, &str)]| o.check(Version::HTTP_11, &head(h));
        assert_eq!(ok(&[("host", "127.0.0.1:8631")]), Ok(()));
        assert_eq!(ok(&[("host", "LOCALHOST:8631"), ("origin", "http://localhost:8631")]), Ok(()));
        assert_eq!(ok(&[("host", "localhost:8631"), ("sec-fetch-site", "same-origin")]), Ok(()));
        for bad in [
            vec![],
            vec![("host", "evil.example:8631")],
            vec![("host", "localhost")],
            vec![("host", "127.0.0.1:8631"), ("origin", "http://evil.example")],
            vec![("host", "127.0.0.1:8631"), ("origin", "null")],
            vec![("host", "127.0.0.1:8631"), ("origin", "https://127.0.0.1:8631")],
            vec![("host", "127.0.0.1:8631"), ("sec-fetch-site", "cross-site")],
            vec![("host", "127.0.0.1:8631"), ("sec-fetch-site", "same-site")],
            vec![("host", "127.0.0.1:8631"), ("host", "127.0.0.1:8631")],
        ] {
            assert_eq!(
                ok(&bad).map_err(|r| r.0),
                Err(if bad.len() == 2 && bad[1].0 == "host" { 400 } else { 403 }),
                "{bad:?}"
            );
        }
        let old = o.check(Version::HTTP_10, &head(&[("host", "127.0.0.1:8631")]));
        assert_eq!(old.map_err(|r| r.0), Err(400));
    }

    #[test]
    fn an_allowed_origin_adds_its_host_and_a_bad_one_is_named() {
        let any = "0.0.0.0:8631".parse().unwrap_or_else(|_| unreachable!());
        let o = Origins::new(any, &["http://ride-box.lan:8631".into()])
            .unwrap_or_else(|e| panic!("{e}"));
        let h = head(&[("host", "ride-box.lan:8631"), ("origin", "http://ride-box.lan:8631")]);
        assert_eq!(o.check(Version::HTTP_11, &h), Ok(()));
        assert!(o.check(Version::HTTP_11, &head(&[("host", "localhost:8631")])).is_err());
        for bad in ["ride-box.lan", "https://x", "http://x/path", "http://a@b"] {
            let e = Origins::new(any, &[bad.into()]).unwrap_err();
            assert!(e.contains(bad), "{e}");
        }
    }

    #[test]
    fn a_post_must_be_json_of_a_stated_length() {
        let h = |p: &[(&'static str, &str)]| check_post(&head(p), 100).map_err(|r| r.0);
        assert_eq!(h(&[("content-type", "application/json"), ("content-length", "10")]), Ok(()));
        let utf8 = [("content-type", "application/json; charset=utf-8"), ("content-length", "1")];
        assert_eq!(h(&utf8), Ok(()));
        assert_eq!(h(&[("content-type", "text/plain"), ("content-length", "10")]), Err(415));
        assert_eq!(h(&[("content-length", "10")]), Err(415));
        assert_eq!(h(&[("content-type", "application/json"), ("content-length", "101")]), Err(413));
        assert_eq!(h(&[("content-type", "application/json")]), Err(411));
        let chunked = [("content-type", "application/json"), ("transfer-encoding", "chunked")];
        assert_eq!(h(&chunked), Err(411));
    }
}
