//! The subcommands of `ride`, one module each. Each parses its flags, calls the library, and
//! returns a typed result through [`crate::output::Report`].

pub mod calibrate;
pub mod decompose;
pub mod figures;
pub mod fit_stevens;
pub mod frf;
mod frf_plot;
pub mod iso2631;
pub mod iso2631_evaluate;
pub mod iso2631_shock;
pub mod make_fixtures;
pub mod modes;
pub mod optimize;
pub mod pareto;
pub mod plot;
pub mod predict;
pub mod profile;
pub mod random_road;
pub mod road_args;
pub mod roughness;
pub mod serve;
mod serve_api;
mod serve_bounds;
mod serve_edit;
mod serve_guard;
mod serve_http;
mod serve_io;
mod serve_optimize;
mod serve_requests;
pub mod simulate;
mod simulate_plot;
pub mod statics;
pub mod study;
mod study_plot;
mod study_samples;
pub mod sweep;

use crate::cli::{Cli, Command};
use anyhow::Result;

/// Runs one command; a library error about a setting becomes the usage error of its flag
/// ([`crate::errors`]).
pub fn run(cli: Cli) -> Result<()> {
    let name = name(&cli.command);
    dispatch(cli).map_err(|e| crate::errors::with_flag(name, e))
}

/// The command's name as typed.
fn name(c: &Command) -> &'static str {
    match c {
        Command::Frf(_) => "frf",
        Command::Sweep(_) => "sweep",
        Command::Modes(_) => "modes",
        Command::Calibrate(_) => "calibrate",
        Command::Figures(_) => "figures",
        Command::FitStevens(_) => "fit-stevens",
        Command::Iso2631 { .. } => "iso2631",
        Command::MakeFixtures(_) => "make-fixtures",
        Command::Decompose(_) => "decompose",
        Command::RandomRoad(_) => "random-road",
        Command::Predict(_) => "predict",
        Command::Study(_) => "study",
        Command::Optimize(_) => "optimize",
        Command::Pareto(_) => "pareto",
        Command::Plot(_) => "plot",
        Command::Profile(_) => "profile",
        Command::Simulate(_) => "simulate",
        Command::Static(_) => "static",
        Command::Roughness(_) => "roughness",
        Command::Serve(_) => "serve",
    }
}

fn dispatch(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Frf(a) => frf::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Modes(a) => modes::run(a),
        Command::Calibrate(a) => calibrate::run(a),
        Command::Figures(a) => figures::run(a),
        Command::FitStevens(a) => fit_stevens::run(a),
        Command::Iso2631 { what } => iso2631::run(what),
        Command::MakeFixtures(a) => make_fixtures::run(a),
        Command::Decompose(a) => decompose::run(a),
        Command::RandomRoad(a) => random_road::run(a),
        Command::Predict(a) => predict::run(a),
        Command::Study(a) => study::run(a),
        Command::Optimize(a) => optimize::run(a),
        Command::Pareto(a) => pareto::run_pareto(a),
        Command::Plot(a) => plot::run(a),
        Command::Profile(a) => profile::run(a),
        Command::Simulate(a) => simulate::run(a),
        Command::Static(a) => statics::run(a),
        Command::Roughness(a) => roughness::run(a),
        Command::Serve(a) => serve::run(a),
    }
}
