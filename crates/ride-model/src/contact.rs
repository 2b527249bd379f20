//! How a tyre meets the road: at a point, or over a footprint that envelops short obstacles.
//!
//! The footprint model is the fixed-footprint tyre of Captain, Boghani and Wormley,
//! *Analytical tire models for dynamic vehicle simulation* (Vehicle System Dynamics 8(1), 1979):
//! the tyre spring sees the road averaged over a contact patch of length L centred on the
//! contact point, a moving average whose transfer in spatial frequency n is
//! sin(πnL)/(πnL). It rounds the edges of steps and potholes and shaves the bottom of
//! obstacles not much longer than L; it does not bridge a pothole longer than the footprint, as
//! the radial and tandem-cam models of Schmeitz (*A semi-empirical three-dimensional model of
//! the pneumatic tyre rolling over arbitrarily uneven road surfaces*, TU Delft, 2004) do.

use crate::{ModelError, Result};
use serde::{Deserialize, Serialize};

/// Where the tyre meets the road.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Envelope {
    /// At one point: the tyre follows every detail of the road (the default).
    #[default]
    Point,
    /// Over a footprint of `footprint_length`: the road averaged over the contact patch.
    Footprint,
}

/// The longest footprint the toolkit takes, m: beyond it no car tyre has a contact patch.
pub const MAX_FOOTPRINT: f64 = 1.0;

/// Checks a tyre's envelope and footprint length (`key` is the table, `tyre`) and returns the
/// footprint length, m, for a footprint tyre.
///
/// # Errors
/// [`ModelError::InvalidParameter`] for a footprint without a length, a length not in
/// (0, [`MAX_FOOTPRINT`]] m, or a length given to a point tyre.
pub fn footprint(key: &str, envelope: Envelope, length: Option<f64>) -> Result<Option<f64>> {
    let bad = |value: f64, expected: &str| ModelError::InvalidParameter {
        key: format!("{key}.footprint_length"),
        value,
        expected: expected.into(),
    };
    match (envelope, length) {
        (Envelope::Point, None) => Ok(None),
        (Envelope::Point, Some(l)) => {
            Err(bad(l, "no footprint length for a point tyre: set envelope = \"footprint\" too"))
        }
        (Envelope::Footprint, None) => Err(ModelError::MissingKey {
            key: format!("{key}.footprint_length"),
            expected:
                "the footprint's length in m for envelope = \"footprint\" (typically 0.1–0.2)"
                    .into(),
        }),
        (Envelope::Footprint, Some(l)) if l.is_finite() && l > 0.0 && l <= MAX_FOOTPRINT => {
            Ok(Some(l))
        }
        (Envelope::Footprint, Some(l)) => {
            Err(bad(l, &format!("a length > 0 and at most {MAX_FOOTPRINT} m")))
        }
    }
}

/// The footprint's gain at spatial frequency `n` (cycles/m) for length `l` (m):
/// sin(πnl)/(πnl), 1 at n = 0.
pub fn footprint_gain(n: f64, l: f64) -> f64 {
    let x = std::f64::consts::PI * n * l;
    if x.abs() < 1e-8 { 1.0 - x * x / 6.0 } else { x.sin() / x }
}

/// The full vehicle's `[tyre]` table: the envelope of all four tyres.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TyreContact {
    /// Where the tyres meet the road.
    #[serde(default)]
    pub envelope: Envelope,
    /// The footprint's length along the road, m, for `envelope = "footprint"`.
    #[serde(default)]
    pub footprint_length: Option<f64>,
}

#[cfg(test)]
mod tests {
    #![allow(clippy::float_cmp)]
    use super::*;

    #[test]
    fn a_footprint_needs_a_length_and_a_point_none() {
        assert_eq!(footprint("tyre", Envelope::Point, None).unwrap(), None);
        assert_eq!(footprint("tyre", Envelope::Footprint, Some(0.15)).unwrap(), Some(0.15));
        for (e, l, needle) in [
            (Envelope::Point, Some(0.1), "set envelope"),
            (Envelope::Footprint, None, "missing: expected the footprint's length"),
            (Envelope::Footprint, Some(0.0), "> 0 and at most 1 m"),
            (Envelope::Footprint, Some(2.0), "at most 1 m"),
        ] {
            let m = footprint("tyre", e, l).unwrap_err().to_string();
            assert!(m.contains("tyre.footprint_length") && m.contains(needle), "{m}");
        }
    }

    #[test]
    fn the_gain_is_the_moving_averages() {
        assert_eq!(footprint_gain(0.0, 0.15), 1.0);
        // a wavelength equal to the footprint averages to nothing
        assert!(footprint_gain(1.0 / 0.15, 0.15).abs() < 1e-15);
        assert!((footprint_gain(1.0, 0.5) - 2.0 / std::f64::consts::PI).abs() < 1e-15);
    }
}
