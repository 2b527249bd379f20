//! `ride make-fixtures`: the SYNTHETIC Stevens ratings (seeded) and their fitted parameters.

use crate::outputs::Outputs;
use anyhow::Result;
use std::path::PathBuf;

/// The flags of `ride make-fixtures`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Folder to write synthetic-ratings.csv and synthetic-params.csv into.
    #[arg(long = "out-dir", value_name = "DIR", default_value = "fixtures/stevens")]
    out: PathBuf,
    /// Retired: `--out` names a file in every command; this one writes a folder.
    #[arg(long = "out", hide = true, value_name = "DIR")]
    old_out: Option<PathBuf>,
    /// Seed of the generator (the committed fixture uses the default).
    #[arg(long, default_value_t = ride_psycho::synthetic::SEED)]
    seed: u64,
}

/// Runs `ride make-fixtures`.
pub fn run(a: Args) -> Result<()> {
    if a.old_out.is_some() {
        return Err(crate::errors::usage(
            "--out",
            "`ride make-fixtures` writes a folder: use --out-dir DIR",
        ));
    }
    use ride_psycho::stevens::{fit, params_to_csv, parse_ratings};
    let ratings = ride_psycho::synthetic::ratings_csv(a.seed);
    let params = params_to_csv(&fit(&parse_ratings(&ratings)?)?);
    // both files or neither
    let mut o = Outputs::new();
    o.add(&a.out.join("synthetic-ratings.csv"), ratings.as_bytes())?;
    o.add(&a.out.join("synthetic-params.csv"), params.as_bytes())?;
    o.commit()?;
    eprintln!(
        "wrote SYNTHETIC ratings (seed {}) and their fitted parameters to {}",
        a.seed,
        a.out.display()
    );
    Ok(())
}
