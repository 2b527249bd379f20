//! `ride`: predicts how uncomfortable a car ride is, frequency by frequency, from a TOML vehicle
//! file. Run `ride --help` for the commands.

mod commands;
mod output;
mod plot;

use clap::Parser;

fn main() {
    let cli = commands::Cli::parse();
    if let Err(e) = commands::run(cli) {
        // the whole chain: "<context>: <cause>: …"
        eprintln!("error: {e:#}");
        std::process::exit(1);
    }
}
