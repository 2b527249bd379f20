//! The integration tests of `ride-time`: one test binary, one module per subject (`cargo test -p ride-time`).

mod loaders;
mod simulate;
