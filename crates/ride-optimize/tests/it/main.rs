//! The integration tests of `ride-optimize`: one test binary, one module per subject (`cargo test -p ride-optimize`).

mod optimize;
