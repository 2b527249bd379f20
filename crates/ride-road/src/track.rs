//! Road profiles: the elevations of the left and right wheel tracks along the road, as a
//! generated, measured or OpenCRG road gives them, and what a tyre footprint sees of them.

use crate::{Result, RoadError};

/// Where a vehicle's wheel tracks lie on an OpenCRG road (`ride::simulate::profile_from_crg` reads them from a file with [`crate::crg::read_tracks`]), m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrgTracks {
    /// The vehicle's centre, left of the reference line (negative: right), m.
    pub centre: f64,
    /// The left track's distance left of the centre, m.
    pub left: f64,
    /// The right track's distance right of the centre, m.
    pub right: f64,
}

/// A road profile: elevations (m) of the left and right tracks at increasing distances (m).
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// Distances, m, strictly increasing.
    pub distance: Vec<f64>,
    /// Left-track elevation, m.
    pub left: Vec<f64>,
    /// Right-track elevation, m.
    pub right: Vec<f64>,
}

impl Profile {
    /// A profile from its columns (a caller's arrays): distances (m) and the left and right
    /// elevations (m), checked as `ride::simulate::read_profile` checks a file.
    ///
    /// # Errors
    /// [`RoadError::Setting`] (`profile`) for columns of different lengths, fewer than two
    /// points, a value that is not finite, or a distance that does not increase.
    pub fn from_columns(distance: Vec<f64>, left: Vec<f64>, right: Vec<f64>) -> Result<Self> {
        let bad = |value: String, expected: &str| {
            Err(RoadError::Setting { key: "profile", value, expected: expected.into() })
        };
        let n = distance.len();
        if left.len() != n || right.len() != n {
            let lens = format!("{n}, {} and {} values", left.len(), right.len());
            return bad(lens, "distance_m, left_m and right_m of one length");
        }
        if n < 2 {
            return bad(format!("{n} point(s)"), "at least two");
        }
        for (name, col) in [("distance_m", &distance), ("left_m", &left), ("right_m", &right)] {
            if let Some(i) = col.iter().position(|v| !v.is_finite()) {
                return bad(format!("{name}[{i}] = {}", col[i]), "a finite number (m)");
            }
        }
        if let Some(i) = (1..n).find(|&i| distance[i] <= distance[i - 1]) {
            let v = format!("distance_m[{i}] = {} after {}", distance[i], distance[i - 1]);
            return bad(v, "strictly increasing distances (m)");
        }
        Ok(Self { distance, left, right })
    }

    /// The elevation of a track at distance `x`, linear between points, held beyond the ends.
    pub fn at(&self, right: bool, x: f64) -> f64 {
        let z = if right { &self.right } else { &self.left };
        let d = &self.distance;
        if x <= d[0] {
            return z[0];
        }
        if x >= d[d.len() - 1] {
            return z[z.len() - 1];
        }
        let k = d.partition_point(|v| *v <= x);
        z[k - 1] + (z[k] - z[k - 1]) * (x - d[k - 1]) / (d[k] - d[k - 1])
    }

    /// The road a tyre footprint of length `l` (m) sees (`ride_model::contact`): at each
    /// distance, the mean of the track over [x − l/2, x + l/2], the track linear between points
    /// and held beyond the ends, integrated exactly.
    pub fn enveloped(&self, l: f64) -> Profile {
        let d = &self.distance;
        let track = |z: &[f64]| -> Vec<f64> {
            // the integral from d[0] at each point, then at any x
            let mut cum = vec![0.0; d.len()];
            for k in 1..d.len() {
                cum[k] = cum[k - 1] + 0.5 * (z[k - 1] + z[k]) * (d[k] - d[k - 1]);
            }
            let last = d.len() - 1;
            let integral = |x: f64| {
                if x <= d[0] {
                    return (x - d[0]) * z[0];
                }
                if x >= d[last] {
                    return cum[last] + (x - d[last]) * z[last];
                }
                let k = d.partition_point(|v| *v <= x);
                let zx = z[k - 1] + (z[k] - z[k - 1]) * (x - d[k - 1]) / (d[k] - d[k - 1]);
                cum[k - 1] + 0.5 * (z[k - 1] + zx) * (x - d[k - 1])
            };
            d.iter().map(|x| (integral(x + 0.5 * l) - integral(x - 0.5 * l)) / l).collect()
        };
        Profile { distance: d.clone(), left: track(&self.left), right: track(&self.right) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn a_footprint_averages_the_track_exactly() {
        // a constant and a grade are unchanged by a centred mean (away from the ends)
        let d: Vec<f64> = (0..=100).map(|i| i as f64 * 0.01).collect();
        let grade: Vec<f64> = d.iter().map(|x| 0.02 + 0.1 * x).collect();
        let p = Profile::from_columns(d.clone(), grade.clone(), vec![0.03; d.len()]).unwrap();
        let e = p.enveloped(0.2);
        for ((l, r), g) in e.left.iter().zip(&e.right).zip(&grade).skip(10).take(81) {
            assert!((l - g).abs() < 1e-14 && (r - 0.03).abs() < 1e-15);
        }
        // a half-sine pothole of depth h and width w, at its centre, under a footprint l < w:
        // −h·(2w/(πl))·sin(πl/(2w)) (the mean of the sine over the footprint)
        let (h, w, l) = (0.04, 0.6, 0.15);
        let d: Vec<f64> = (0..=2000).map(|i| i as f64 * 0.001).collect();
        let z: Vec<f64> = d
            .iter()
            .map(
                |x| if (0.7..=0.7 + w).contains(x) { -h * (PI * (x - 0.7) / w).sin() } else { 0.0 },
            )
            .collect();
        let e = Profile::from_columns(d, z.clone(), z).unwrap().enveloped(l);
        let bottom = e.left.iter().copied().fold(f64::INFINITY, f64::min);
        let want = -h * (2.0 * w / (PI * l)) * (PI * l / (2.0 * w)).sin();
        assert!((bottom - want).abs() < 1e-6, "{bottom} against {want}");
    }
}
