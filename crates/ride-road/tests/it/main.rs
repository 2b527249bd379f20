//! The integration tests of `ride-road`: one test binary, one module per subject (`cargo test -p ride-road`).

mod crg;
mod road;
mod roughness;
mod seeds;
