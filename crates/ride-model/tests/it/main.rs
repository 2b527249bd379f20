//! The integration tests of `ride-model`: one test binary, one module per subject (`cargo test -p ride-model`).

mod appendix;
mod models;
