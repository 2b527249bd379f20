//! The roughness of a road profile, track by track: its IRI and its ISO 8608 PSD, fit and class
//! (`ride_road::roughness`, which cites the standards).
//!
//! Both need evenly spaced elevations. A profile whose distances step unevenly (by more than
//! 0.1 % of the median step) is resampled at its median step by linear interpolation, and the
//! result says so.

use crate::{Error, Result};
use ride_road::roughness::{PsdFit, iri, psd_fit};
use ride_road::track::Profile;
use serde::Serialize;

/// One track's roughness.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Track {
    /// International Roughness Index, m/km.
    pub iri_m_per_km: f64,
    /// The ISO 8608 PSD in one-third-octave bands and its fits; absent, with the reason in
    /// `psd_note`, when the profile resolves too few bands.
    pub psd: Option<PsdFit>,
    /// Why there is no PSD.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub psd_note: Option<String>,
}

/// A profile's roughness.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Roughness {
    /// The profile's length, m.
    pub length_m: f64,
    /// The sample spacing used, m.
    pub dx_m: f64,
    /// Whether uneven distances were resampled at `dx_m`.
    pub resampled: bool,
    /// The left track.
    pub left: Track,
    /// The right track.
    pub right: Track,
}

/// The evenly spaced tracks of a profile, their step (m), and whether they were resampled.
fn even(p: &Profile) -> (Vec<f64>, Vec<f64>, f64, bool) {
    let mut steps: Vec<f64> = p.distance.windows(2).map(|w| w[1] - w[0]).collect();
    steps.sort_by(f64::total_cmp);
    let dx = steps[steps.len() / 2];
    let uneven = steps[0] < dx * 0.999 || steps[steps.len() - 1] > dx * 1.001;
    let (x0, x1) = (p.distance[0], p.distance[p.distance.len() - 1]);
    if !uneven {
        // the mean step: free of the rounding of single differences
        let dx = (x1 - x0) / steps.len() as f64;
        return (p.left.clone(), p.right.clone(), dx, false);
    }
    let n = ((x1 - x0) / dx).floor() as usize + 1;
    let at = |right: bool| (0..n).map(|i| p.at(right, x0 + i as f64 * dx)).collect();
    (at(false), at(true), dx, true)
}

fn track(y: &[f64], dx: f64) -> Result<Track> {
    let iri_m_per_km = iri(y, dx)?;
    let (psd, psd_note) = match psd_fit(y, dx) {
        Ok(f) => (Some(f), None),
        Err(ride_road::RoadError::Band(why)) => (None, Some(why)),
        Err(e) => return Err(e.into()),
    };
    Ok(Track { iri_m_per_km, psd, psd_note })
}

/// The roughness of both tracks of `profile`.
///
/// # Errors
/// [`Error::Road`] for a profile shorter than the IRI's 11 m lead-in, and
/// [`Error::NotFinite`] if a result is not finite.
pub fn roughness(profile: &Profile) -> Result<Roughness> {
    let (left, right, dx, resampled) = even(profile);
    let length_m = profile.distance[profile.distance.len() - 1] - profile.distance[0];
    let r = Roughness {
        length_m,
        dx_m: dx,
        resampled,
        left: track(&left, dx)?,
        right: track(&right, dx)?,
    };
    for (side, t) in [("left", &r.left), ("right", &r.right)] {
        let fit = t.psd.as_ref().map_or(0.0, |f| f.gd_n0 + f.waviness + f.gd_n0_w2);
        if !(t.iri_m_per_km + fit).is_finite() {
            return Err(Error::NotFinite { what: format!("the {side} track's roughness") });
        }
    }
    Ok(r)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::float_cmp)]
    use super::*;

    #[test]
    fn an_uneven_profile_is_resampled_and_an_even_one_kept() {
        let d: Vec<f64> = (0..400).map(|i| i as f64 * 0.1).collect();
        let y: Vec<f64> = d.iter().map(|x| 0.01 * (x * 0.7).sin()).collect();
        let p = Profile::from_columns(d.clone(), y.clone(), y.clone()).unwrap();
        let r = roughness(&p).unwrap();
        assert!(!r.resampled && (r.dx_m - 0.1).abs() < 1e-12 && r.left == r.right);
        let mut d2 = d.clone();
        d2[100] += 0.05; // one uneven point
        let p2 = Profile::from_columns(d2, y.clone(), y).unwrap();
        let r2 = roughness(&p2).unwrap();
        assert!(r2.resampled && (r2.dx_m - 0.1).abs() < 1e-12);
        assert!((r2.left.iri_m_per_km / r.left.iri_m_per_km - 1.0).abs() < 0.05);
        // 40 m every 0.1 m resolve the bands from about 0.2 cycles/m; 12 m every 0.25 m too few
        // of them: the IRI is there, and the PSD says why not
        assert!(r.left.psd.as_ref().unwrap().fitted_band[0] > 0.15);
        let ds: Vec<f64> = (0..49).map(|i| i as f64 * 0.25).collect();
        let ys: Vec<f64> = ds.iter().map(|x| 0.01 * (x * 0.7).sin()).collect();
        let short = Profile::from_columns(ds, ys.clone(), ys).unwrap();
        let r3 = roughness(&short).unwrap();
        assert!(r3.left.iri_m_per_km > 0.0);
        assert!(r3.left.psd.is_none() && r3.left.psd_note.as_ref().unwrap().contains("bands"));
    }
}
