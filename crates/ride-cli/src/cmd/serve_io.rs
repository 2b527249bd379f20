//! The connection of `ride serve` under its deadlines: [`Deadline`] wraps a socket, records
//! when a request's first byte arrived ([`Clock`]), so that one deadline covers its headers
//! and body together, and fails a write the client has not taken within the same time.

use std::io;
use std::pin::Pin;
use std::sync::{Arc, Mutex};
use std::task::{Context, Poll};
use std::time::Duration;
use tokio::io::{AsyncRead, AsyncWrite, ReadBuf};
use tokio::time::{Instant, Sleep};

/// When the request being read began: its first byte's arrival, shared by a connection's
/// socket and its service.
#[derive(Debug, Default)]
pub(super) struct Clock(Mutex<Option<Instant>>);

impl Clock {
    /// Notes that bytes arrived, if no request is being read yet.
    fn arrived(&self) {
        if let Ok(mut t) = self.0.lock() {
            t.get_or_insert_with(Instant::now);
        }
    }

    /// When the request's first byte arrived (now if unknown), starting the next request's
    /// clock afresh.
    pub(super) fn take(&self) -> Instant {
        self.0.lock().ok().and_then(|mut t| t.take()).unwrap_or_else(Instant::now)
    }

    /// Forgets the arrival of bytes that were the request's body.
    pub(super) fn reset(&self) {
        if let Ok(mut t) = self.0.lock() {
            *t = None;
        }
    }
}

/// A socket whose arrivals are noted on a [`Clock`] and whose writes fail after `limit`
/// without progress.
pub(super) struct Deadline<S> {
    inner: S,
    clock: Arc<Clock>,
    limit: Duration,
    write_timer: Option<Pin<Box<Sleep>>>,
}

impl<S> Deadline<S> {
    pub(super) fn new(inner: S, clock: Arc<Clock>, limit: Duration) -> Self {
        Self { inner, clock, limit, write_timer: None }
    }

    /// Pending for now: fails once the write has made no progress for `limit`.
    fn stalled(&mut self, cx: &mut Context<'_>) -> Poll<io::Result<usize>> {
        let limit = self.limit;
        let timer = self.write_timer.get_or_insert_with(|| Box::pin(tokio::time::sleep(limit)));
        match timer.as_mut().poll(cx) {
            Poll::Ready(()) => Poll::Ready(Err(io::Error::new(
                io::ErrorKind::TimedOut,
                "the client did not read the answer in time",
            ))),
            Poll::Pending => Poll::Pending,
        }
    }
}

impl<S: AsyncRead + Unpin> AsyncRead for Deadline<S> {
    fn poll_read(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &mut ReadBuf<'_>,
    ) -> Poll<io::Result<()>> {
        let before = buf.filled().len();
        let r = Pin::new(&mut self.inner).poll_read(cx, buf);
        if matches!(r, Poll::Ready(Ok(()))) && buf.filled().len() > before {
            self.clock.arrived();
        }
        r
    }
}

impl<S: AsyncWrite + Unpin> AsyncWrite for Deadline<S> {
    fn poll_write(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        data: &[u8],
    ) -> Poll<io::Result<usize>> {
        match Pin::new(&mut self.inner).poll_write(cx, data) {
            Poll::Pending => self.stalled(cx),
            done => {
                self.write_timer = None;
                done
            }
        }
    }

    fn poll_flush(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        match Pin::new(&mut self.inner).poll_flush(cx) {
            Poll::Pending => self.stalled(cx).map_ok(|_| ()),
            done => {
                self.write_timer = None;
                done
            }
        }
    }

    fn poll_shutdown(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.inner).poll_shutdown(cx)
    }
}
