//! The random-road flags shared by `random-road`, `optimize` and `pareto`.

use anyhow::Result;
use ride::random_road::{RoadSettings, RoadSpec};

/// An ISO 8608 road at a speed, and the band to integrate over.
#[derive(Debug, clap::Args)]
pub struct RoadArgs {
    /// ISO 8608 class A–H (geometric mean of the class).
    #[arg(long, default_value = RoadSpec::DEFAULT_CLASS)]
    class: String,
    /// G_d(n0) in m³ instead of a class (n0 = 0.1 cycles/m).
    #[arg(long)]
    gd_n0: Option<f64>,
    /// Waviness w.
    #[arg(long, default_value_t = RoadSpec::DEFAULT_WAVINESS)]
    waviness: f64,
    /// Spatial band, cycles/m: lower end.
    #[arg(long, default_value_t = RoadSpec::DEFAULT_SPATIAL_BAND.0)]
    n_min: f64,
    /// Spatial band, cycles/m: upper end.
    #[arg(long, default_value_t = RoadSpec::DEFAULT_SPATIAL_BAND.1)]
    n_max: f64,
    /// Speed, m/s (required, unless every `--condition` gives its own).
    #[arg(long, allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Left and right tracks: independent (same PSD, uncorrelated), identical, correlated=RHO
    /// (cross-spectrum RHO·G, 0 ≤ RHO ≤ 1), or coherent=isotropic[:WIDTH] (the isotropic
    /// coherence x·K₁(x), x = 2π·n·WIDTH, WIDTH the vehicle's track unless given; docs/model.md).
    #[arg(long, default_value = RoadSpec::DEFAULT_TRACKS)]
    pub tracks: String,
    /// Lowest frequency, Hz (the band is also limited to the road's band at this speed).
    #[arg(long, default_value_t = RoadSpec::DEFAULT_BAND_HZ.0)]
    f_min: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = RoadSpec::DEFAULT_BAND_HZ.1)]
    f_max: f64,
}

impl RoadArgs {
    /// The flags as the library's road spec, integrated on `points` log-spaced frequencies; the
    /// speed is NaN where none is given (a condition may give it).
    pub fn spec(&self, points: usize) -> RoadSpec {
        RoadSpec {
            class: self.class.clone(),
            gd_n0: self.gd_n0,
            waviness: self.waviness,
            n_min: self.n_min,
            n_max: self.n_max,
            speed: self.speed.unwrap_or(f64::NAN),
            tracks: self.tracks.clone(),
            f_min: self.f_min,
            f_max: self.f_max,
            points,
        }
    }

    /// The checked road (an error names its flag through [`crate::errors`]).
    pub fn settings(&self, points: usize) -> Result<RoadSettings> {
        if self.speed.is_none() {
            return Err(crate::errors::usage("--speed", "the road's speed is required, m/s"));
        }
        Ok(self.spec(points).check()?)
    }
}
