//! The subcommands of `ride`, one module each. Each parses its flags, calls the library, and
//! returns a typed result through [`crate::output::Report`]; `crate::cli` dispatches to them.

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
