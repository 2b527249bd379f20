//! The integration tests of `ride-study`: one test binary, one module per subject (`cargo test -p ride-study`).

mod pipeline;
mod study;
