//! The integration tests of `ride`: one test binary, one module per subject (`cargo test -p ride`).

mod errors;
mod nonlinear;
mod random_road;
mod seat;
