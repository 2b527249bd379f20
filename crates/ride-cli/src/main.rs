//! `ride`: predicts how uncomfortable a car ride is, frequency by frequency, from a TOML vehicle
//! file. Run `ride --help` for the commands.
//!
//! Exit codes: 0 on success, 2 for a usage error (an unknown flag, or a flag whose value cannot
//! be used), 1 for an input or numerical error (a file that cannot be read or is invalid, a
//! parameter out of range, a singular system).

mod args;
mod cli;
mod cmd;
mod errors;
mod model_args;
mod output;
mod outputs;
mod paths;
mod plot;
mod progress;

use clap::Parser;

/// A panic is a bug in `ride`, never the answer to bad input: say so briefly, with what to report.
fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let what = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_default();
        let at =
            info.location().map(|l| format!(" at {}:{}", l.file(), l.line())).unwrap_or_default();
        eprintln!(
            "error: internal error in ride {} (a bug, not your input's fault): {what}{at}\n\
             Please report it with the command line and the input files.",
            env!("CARGO_PKG_VERSION")
        );
    }));
}

fn main() {
    install_panic_hook();
    // clap prints usage errors and exits 2 (help and version exit 0)
    let cli = cli::Cli::parse();
    outputs::install_signal_cleanup();
    if let Err(e) = cli::run(cli) {
        // a closed pipe (`ride frf … | head -1`) is the reader's choice, not an error
        let pipe = |io: &std::io::Error| io.kind() == std::io::ErrorKind::BrokenPipe;
        let broken_pipe = e.chain().any(|c| {
            c.downcast_ref::<std::io::Error>().is_some_and(pipe)
                || c.downcast_ref::<csv::Error>()
                    .is_some_and(|x| matches!(x.kind(), csv::ErrorKind::Io(io) if pipe(io)))
        });
        if broken_pipe {
            std::process::exit(0);
        }
        // the whole chain: "<context>: <cause>: …"
        eprintln!("error: {e:#}");
        let usage = e.chain().any(|c| c.downcast_ref::<errors::Usage>().is_some());
        std::process::exit(if usage { 2 } else { 1 });
    }
}
