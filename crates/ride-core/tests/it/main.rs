//! The integration tests of `ride-core`: one test binary, one module per subject (`cargo test -p ride-core`).

mod calibrate_targets;
mod timeseries;
