//! The integration tests of `ride-psycho`: one test binary, one module per subject (`cargo test -p ride-psycho`).

mod coverage;
mod iso2631;
mod stevens;
