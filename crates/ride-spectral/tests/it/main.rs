//! The integration tests of `ride-spectral`: one test binary, one module per subject (`cargo test -p ride-spectral`).

mod exact_road;
mod points;
