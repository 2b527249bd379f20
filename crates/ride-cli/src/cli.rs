//! The command line: the commands, the arguments they share, the output formats each offers,
//! and the usage error (exit code 2) for a flag whose value cannot be used.

use crate::cmd;
use anyhow::Result;
use clap::{Parser, Subcommand};

/// Predicts how uncomfortable a car ride is, frequency by frequency.
#[derive(Debug, Parser)]
#[command(name = "ride", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// The commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Frequency response of every DOF and channel (travel, tyre force, points) to an input pattern, per unit road displacement.
    Frf(cmd::frf::Args),
    /// One parameter varied: the peak response of a DOF, or a random-road metric, per value.
    Sweep(cmd::sweep::Args),
    /// Natural frequencies, damping ratios and dominant DOFs (first-order form).
    Modes(cmd::modes::Args),
    /// Find parameter values that meet targets: mode frequencies, damping ratios, axle ride frequencies.
    Calibrate(cmd::calibrate::Args),
    /// Compute every figure of the paper (CSV, SVG), summary.json and report.md.
    Figures(cmd::figures::Args),
    /// Fit Stevens power-law parameters per motion and frequency to a ratings CSV.
    FitStevens(cmd::fit_stevens::Args),
    /// ISO 2631: weightings, evaluation of measured records (a_w, VDV, MTVV, health, SEAT), ISO 2631-5 shocks.
    Iso2631 {
        #[command(subcommand)]
        what: cmd::iso2631::Command,
    },
    /// Write the synthetic Stevens ratings fixture (seeded, labelled synthetic) and its fit.
    MakeFixtures(cmd::make_fixtures::Args),
    /// Decompose four wheel inputs (FL RL RR FR) into heave, pitch, roll and the warp residual.
    Decompose(cmd::decompose::Args),
    /// Comfort, suspension travel and road holding on an ISO 8608 random road: PSDs and r.m.s. of every channel.
    RandomRoad(cmd::random_road::Args),
    /// Seat acceleration and predicted discomfort per frequency for heave, pitch, roll or all inputs.
    Predict(cmd::predict::Args),
    /// Run a study file (named, swept, full-factorial or tolerance variants; road conditions; shards) and compare.
    Study(cmd::study::Args),
    /// Constrained design optimisation on random roads: minimise a metric over free keys, on one or several conditions.
    Optimize(cmd::optimize::Args),
    /// The trade-off front between two metrics over free keys (comfort against road holding).
    Pareto(cmd::pareto::ParetoArgs),
    /// Overlay columns of earlier runs' CSV results in one SVG (runs, speeds, variants).
    Plot(cmd::plot::Args),
    /// Road profiles (CSV distance_m,left_m,right_m): ISO 8608 random roads, bumps, potholes, steps, ramps, sines.
    Profile(cmd::profile::Args),
    /// Drive a vehicle over a road profile in the time domain (nonlinear laws, lift-off), with ISO 2631-1 and -5 evaluation.
    Simulate(cmd::simulate::Args),
    /// The vehicle at rest: wheel load, sag, wheel rate, ride frequency and stop clearances per corner.
    Static(cmd::statics::Args),
    /// A road profile's roughness per track: IRI (ASTM E1926) and ISO 8608 PSD, fit and class.
    Roughness(cmd::roughness::Args),
    /// Serve the interactive explorer on loopback: a page of sliders and live plots, and its JSON API (frf, modes, random-road, predict, simulate).
    Serve(cmd::serve::Args),
}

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
        Command::Frf(a) => cmd::frf::run(a),
        Command::Sweep(a) => cmd::sweep::run(a),
        Command::Modes(a) => cmd::modes::run(a),
        Command::Calibrate(a) => cmd::calibrate::run(a),
        Command::Figures(a) => cmd::figures::run(a),
        Command::FitStevens(a) => cmd::fit_stevens::run(a),
        Command::Iso2631 { what } => cmd::iso2631::run(what),
        Command::MakeFixtures(a) => cmd::make_fixtures::run(a),
        Command::Decompose(a) => cmd::decompose::run(a),
        Command::RandomRoad(a) => cmd::random_road::run(a),
        Command::Predict(a) => cmd::predict::run(a),
        Command::Study(a) => cmd::study::run(a),
        Command::Optimize(a) => cmd::optimize::run(a),
        Command::Pareto(a) => cmd::pareto::run_pareto(a),
        Command::Plot(a) => cmd::plot::run(a),
        Command::Profile(a) => cmd::profile::run(a),
        Command::Simulate(a) => cmd::simulate::run(a),
        Command::Static(a) => cmd::statics::run(a),
        Command::Roughness(a) => cmd::roughness::run(a),
        Command::Serve(a) => cmd::serve::run(a),
    }
}
