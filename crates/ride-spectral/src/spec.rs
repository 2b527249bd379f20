//! [`RoadSpec`]: a random road as its user writes it (flags, a study's `[study.road]`, Python
//! keyword arguments), checked once into [`RoadSettings`].

use super::{DEFAULT_POINTS, RoadSettings};
use ride_core::Error;
use ride_core::Result;
use ride_core::road::road_class;
use ride_road::RoadError;
use ride_road::spectrum::{Iso8608, Tracks};
use serde::{Deserialize, Serialize};

/// An ISO 8608 road at a speed and the band to integrate over, before it is checked. Every field
/// but `class` and `speed` has a default (the module's constants below).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoadSpec {
    /// ISO 8608 class A–H (its geometric mean G_d(n₀)).
    pub class: String,
    /// G_d(n₀) instead of the class's, m³ (n₀ = 0.1 cycles/m).
    #[serde(default)]
    pub gd_n0: Option<f64>,
    /// Waviness w (2: white road velocity).
    #[serde(default = "default_waviness")]
    pub waviness: f64,
    /// Spatial band, lower end, cycles/m.
    #[serde(default = "default_n_min")]
    pub n_min: f64,
    /// Spatial band, upper end, cycles/m.
    #[serde(default = "default_n_max")]
    pub n_max: f64,
    /// Speed, m/s.
    pub speed: f64,
    /// `independent`, `identical` or `correlated=RHO`.
    #[serde(default = "default_tracks")]
    pub tracks: String,
    /// Lowest frequency, Hz (also cut to the road's band at this speed).
    #[serde(default = "default_f_min")]
    pub f_min: f64,
    /// Highest frequency, Hz.
    #[serde(default = "default_f_max")]
    pub f_max: f64,
    /// Number of log-spaced frequencies of the integration.
    #[serde(default = "default_points")]
    pub points: usize,
}

/// Default waviness.
const WAVINESS: f64 = 2.0;
/// Default spatial band, cycles/m (ISO 8608's 0.011–2.83).
const SPATIAL_BAND: (f64, f64) = ride_road::spectrum::DEFAULT_BAND;
/// Default frequency band, Hz.
const BAND_HZ: (f64, f64) = (0.5, 80.0);

fn default_waviness() -> f64 {
    WAVINESS
}
fn default_n_min() -> f64 {
    SPATIAL_BAND.0
}
fn default_n_max() -> f64 {
    SPATIAL_BAND.1
}
fn default_tracks() -> String {
    RoadSpec::DEFAULT_TRACKS.into()
}
fn default_f_min() -> f64 {
    BAND_HZ.0
}
fn default_f_max() -> f64 {
    BAND_HZ.1
}
fn default_points() -> usize {
    DEFAULT_POINTS
}

impl RoadSpec {
    /// The class of a road where none is given (the CLI's `--class`, Python's `road_class`).
    pub const DEFAULT_CLASS: &'static str = "C";
    /// Default waviness w (2: white road velocity).
    pub const DEFAULT_WAVINESS: f64 = WAVINESS;
    /// Default spatial band, cycles/m: ISO 8608's 0.011–2.83.
    pub const DEFAULT_SPATIAL_BAND: (f64, f64) = SPATIAL_BAND;
    /// Default frequency band of the integration, Hz.
    pub const DEFAULT_BAND_HZ: (f64, f64) = BAND_HZ;
    /// Default tracks: the same PSD, uncorrelated.
    pub const DEFAULT_TRACKS: &'static str = "independent";
    /// Default number of log-spaced frequencies.
    pub const DEFAULT_POINTS: usize = DEFAULT_POINTS;

    /// Class `class` at `speed` (m/s) with every default.
    pub fn new(class: &str, speed: f64) -> Self {
        Self {
            class: class.into(),
            gd_n0: None,
            waviness: WAVINESS,
            n_min: SPATIAL_BAND.0,
            n_max: SPATIAL_BAND.1,
            speed,
            tracks: default_tracks(),
            f_min: BAND_HZ.0,
            f_max: BAND_HZ.1,
            points: DEFAULT_POINTS,
        }
    }

    /// The checked settings. The band itself is checked against the road's at this speed when
    /// a response is computed.
    ///
    /// # Errors
    /// [`Error::UnknownName`] for the class (`class`) or the tracks (`tracks`);
    /// [`Error::InvalidSetting`] naming `gd_n0`, `waviness`, `n_min`, `n_max`, `spatial_band` or
    /// `speed`.
    pub fn check(&self) -> Result<RoadSettings> {
        let gd = match self.gd_n0 {
            Some(g) => g,
            None => road_class(&self.class)?.gd_n0(),
        };
        let road =
            Iso8608::new(gd, self.waviness, self.n_min, self.n_max).map_err(|e| match e {
                RoadError::Invalid { name, value, expected } => {
                    let key =
                        ["gd_n0", "waviness", "n_min", "n_max"].into_iter().find(|k| *k == name);
                    match key {
                        Some(key) => {
                            Error::setting(key, ride_solver::display_number(value), expected)
                        }
                        None => RoadError::Invalid { name, value, expected }.into(),
                    }
                }
                RoadError::Band(_) => Error::setting(
                    "spatial_band",
                    format!("{}–{} cycles/m", self.n_min, self.n_max),
                    "n_min below n_max",
                ),
                other => other.into(),
            })?;
        let tracks: Tracks = self.tracks.parse()?;
        if !(self.speed.is_finite() && self.speed > 0.0) {
            return Err(Error::setting("speed", self.speed, "a finite value > 0 m/s"));
        }
        Ok(RoadSettings {
            road,
            speed: self.speed,
            tracks,
            f_min: self.f_min,
            f_max: self.f_max,
            points: self.points,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_bad_field_is_named_by_its_key() {
        let key = |s: RoadSpec| s.check().unwrap_err().setting_key();
        assert_eq!(key(RoadSpec::new("Z", 20.0)), Some("class"));
        assert_eq!(key(RoadSpec { speed: -1.0, ..RoadSpec::new("C", 20.0) }), Some("speed"));
        assert_eq!(
            key(RoadSpec { tracks: "x".into(), ..RoadSpec::new("C", 20.0) }),
            Some("tracks")
        );
        assert_eq!(key(RoadSpec { gd_n0: Some(-1.0), ..RoadSpec::new("C", 20.0) }), Some("gd_n0"));
        assert_eq!(
            key(RoadSpec { waviness: f64::NAN, ..RoadSpec::new("C", 20.0) }),
            Some("waviness")
        );
        let band = RoadSpec { n_min: 3.0, ..RoadSpec::new("C", 20.0) };
        assert_eq!(key(band), Some("spatial_band"));
        let ok = RoadSpec::new("c", 20.0).check().unwrap();
        // class C's geometric mean, ISO 8608 Table 1: 256e-6 m³
        assert!((ok.road.gd_n0 - 256e-6).abs() < 1e-18, "{}", ok.road.gd_n0);
    }

    #[test]
    fn a_study_table_reads_with_defaults() {
        let s: RoadSpec = toml::from_str("class = \"D\"\nspeed = 25.0").unwrap();
        assert_eq!(s, RoadSpec::new("D", 25.0));
    }
}
