//! The integration tests of `ride-solver`: one test binary, one module per subject (`cargo test -p ride-solver`).

mod display;
mod properties;
