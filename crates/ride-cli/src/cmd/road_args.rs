//! The random-road flags shared by `random-road`, `optimize` and `pareto`.

use crate::cli::usage;
use anyhow::Result;
use ride::random_road::RoadSettings;
use ride_road::spectrum::{Iso8608, RoadClass, Tracks};

/// An ISO 8608 road at a speed, and the band to integrate over.
#[derive(Debug, clap::Args)]
pub struct RoadArgs {
    /// ISO 8608 class A–H (geometric mean of the class).
    #[arg(long, default_value = "C")]
    class: String,
    /// G_d(n0) in m³ instead of a class (n0 = 0.1 cycles/m).
    #[arg(long)]
    gd_n0: Option<f64>,
    /// Waviness w.
    #[arg(long, default_value_t = 2.0)]
    waviness: f64,
    /// Spatial band, cycles/m: lower end.
    #[arg(long, default_value_t = 0.011)]
    n_min: f64,
    /// Spatial band, cycles/m: upper end.
    #[arg(long, default_value_t = 2.83)]
    n_max: f64,
    /// Speed, m/s.
    #[arg(long, allow_negative_numbers = true)]
    pub speed: f64,
    /// Left and right tracks: independent (same PSD, uncorrelated), identical, or correlated=RHO
    /// (cross-spectrum RHO·G, 0 ≤ RHO ≤ 1).
    #[arg(long, default_value = "independent")]
    pub tracks: String,
    /// Lowest frequency, Hz (the band is also limited to the road's band at this speed).
    #[arg(long, default_value_t = 0.5)]
    f_min: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = 80.0)]
    f_max: f64,
}

impl RoadArgs {
    /// The road integrated on `points` log-spaced frequencies, or a usage error naming the
    /// flags.
    pub fn settings(&self, points: usize) -> Result<RoadSettings> {
        let gd = match self.gd_n0 {
            Some(g) => g,
            None => RoadClass::parse(&self.class).map_err(|e| usage("--class", e))?.gd_n0(),
        };
        let road = Iso8608::new(gd, self.waviness, self.n_min, self.n_max)
            .map_err(|e| usage("--gd-n0, --waviness, --n-min, --n-max", e))?;
        let tracks = Tracks::parse(&self.tracks).ok_or_else(|| {
            usage(
                &format!("--tracks {}", self.tracks),
                "expected independent, identical or correlated=RHO with 0 ≤ RHO ≤ 1",
            )
        })?;
        if !(self.speed.is_finite() && self.speed > 0.0) {
            return Err(usage(
                "--speed",
                format!("speed = {}: expected a finite value > 0 m/s", self.speed),
            ));
        }
        Ok(RoadSettings {
            road,
            speed: self.speed,
            tracks,
            f_min: self.f_min,
            f_max: self.f_max,
            points,
        })
    }

    /// A band error of the library as a usage error naming the band flags.
    pub fn band_error(e: ride::Error) -> anyhow::Error {
        match e {
            ride::Error::Settings(_) => usage("--f-min, --f-max, --points", e),
            other => other.into(),
        }
    }
}
