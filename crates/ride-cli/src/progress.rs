//! A progress bar for long runs, on a terminal only.

/// A progress bar on stderr for `len` items: drawn only when stdout and stderr are both terminals,
/// and only once the run has taken a second, so that quick runs, pipes and redirects see nothing.
pub struct Progress {
    bar: indicatif::ProgressBar,
    start: std::time::Instant,
    tty: bool,
    shown: std::sync::atomic::AtomicBool,
}

impl Progress {
    /// A bar labelled `what` over `len` `unit`s.
    pub fn new(what: &str, len: usize, unit: &str) -> Self {
        use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
        use std::io::IsTerminal;
        let bar = ProgressBar::with_draw_target(Some(len as u64), ProgressDrawTarget::hidden());
        let template = format!("{{msg}} [{{bar:30}}] {{pos}}/{{len}} {unit} ({{elapsed}})");
        if let Ok(style) = ProgressStyle::with_template(&template) {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_message(what.to_string());
        Self {
            bar,
            start: std::time::Instant::now(),
            tty: std::io::stderr().is_terminal() && std::io::stdout().is_terminal(),
            shown: std::sync::atomic::AtomicBool::new(false),
        }
    }

    /// One item done (callable from any thread).
    pub fn tick(&self) {
        self.advance(1);
    }

    /// `n` items done (callable from any thread).
    pub fn advance(&self, n: usize) {
        use std::sync::atomic::Ordering;
        if self.tty
            && self.start.elapsed().as_secs_f64() > 1.0
            && !self.shown.swap(true, Ordering::Relaxed)
        {
            self.bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
        }
        self.bar.inc(n as u64);
    }

    /// Removes the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}
