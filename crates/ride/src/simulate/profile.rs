//! Road profiles: the elevations of the left and right tracks along the road.

use crate::{Error, Result};
use std::path::Path;

/// Where a vehicle's wheel tracks lie on an OpenCRG road ([`Profile::from_crg`]), m.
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
    /// Reads a profile CSV: `distance_m` and either `left_m,right_m` or `elevation_m` (both
    /// tracks). The spacing may be non-uniform (it is interpolated linearly).
    ///
    /// # Errors
    /// [`Error::File`] naming the file and line or column for a missing column, a cell that is
    /// not a finite number, fewer than two points, or a distance that does not increase.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(&crate::read_text(path)?, path)
    }

    /// Parses profile CSV text, as [`Profile::read`]; `path` names it in errors.
    ///
    /// # Errors
    /// As [`Profile::read`].
    pub fn parse(text: &str, path: &Path) -> Result<Self> {
        let err = |m: String| Error::File { path: path.into(), message: m };
        let mut rdr = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(text.as_bytes());
        let h = rdr.headers().map_err(|e| err(e.to_string()))?.clone();
        let col = |n: &str| h.iter().position(|x| x == n);
        let cd = col("distance_m").ok_or_else(|| {
            err(format!("no column `distance_m` (the header has: {}); expected distance_m and left_m,right_m or elevation_m (m)", h.iter().collect::<Vec<_>>().join(", ")))
        })?;
        let (cl, cr) = match (col("left_m"), col("right_m"), col("elevation_m")) {
            (Some(l), Some(r), _) => (l, r),
            (_, _, Some(e)) => (e, e),
            _ => return Err(err("expected columns left_m,right_m or elevation_m (m)".into())),
        };
        let mut p = Profile { distance: vec![], left: vec![], right: vec![] };
        for (i, rec) in rdr.records().enumerate() {
            let line = i + 2;
            let rec = rec.map_err(|e| err(format!("line {line}: {e}")))?;
            let num = |c: usize| -> Result<f64> {
                let s = rec.get(c).unwrap_or("");
                s.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| {
                    err(format!(
                        "line {line}: `{s}` in column {}: expected a finite number (m)",
                        h.get(c).unwrap_or("")
                    ))
                })
            };
            let d = num(cd)?;
            if p.distance.last().is_some_and(|last| d <= *last) {
                return Err(err(format!("line {line}: distance_m = {d} does not increase")));
            }
            p.distance.push(d);
            p.left.push(num(cl)?);
            p.right.push(num(cr)?);
        }
        if p.distance.len() < 2 {
            return Err(err(format!("{} point(s): expected at least two", p.distance.len())));
        }
        Ok(p)
    }

    /// A profile from its columns (a caller's arrays): distances (m) and the left and right
    /// elevations (m), checked as [`Profile::read`] checks a file.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (`profile`) for columns of different lengths, fewer than two
    /// points, a value that is not finite, or a distance that does not increase.
    pub fn from_columns(distance: Vec<f64>, left: Vec<f64>, right: Vec<f64>) -> Result<Self> {
        let bad = |value: String, expected: &str| Err(Error::setting("profile", value, expected));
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

    /// The wheel tracks of an ASAM OpenCRG road file (`ride_road::crg`): the vehicle's centre
    /// `t.centre` m left of the reference line, its left and right tracks `t.left` and `t.right`
    /// m to either side of it. The distance is the centre's along the reference line, so the
    /// wheels stay abreast on a curve; the count of filled missing values comes back beside it.
    ///
    /// # Errors
    /// [`Error::File`] naming the file for what the reader refuses or a track outside the
    /// road's long sections.
    pub fn from_crg(path: &Path, t: CrgTracks) -> Result<(Self, usize)> {
        let file = std::fs::File::open(path)
            .map_err(|e| Error::File { path: path.into(), message: e.to_string() })?;
        // read in windows of one row: memory grows with the two tracks, not the grid
        let (distance, mut z, filled) = ride_road::crg::read_tracks(
            std::io::BufReader::new(file),
            t.centre,
            &[t.centre + t.left, t.centre - t.right],
        )
        .map_err(|e| Error::File { path: path.into(), message: e.to_string() })?;
        let (right, left) = (z.pop().unwrap_or_default(), z.pop().unwrap_or_default());
        let p = Self::from_columns(distance, left, right)
            .map_err(|e| Error::File { path: path.into(), message: e.to_string() })?;
        Ok((p, filled))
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

    #[test]
    fn columns_are_checked_as_a_file_is() {
        let ok = Profile::from_columns(vec![0.0, 1.0], vec![0.0, 0.1], vec![0.0, 0.2]).unwrap();
        let text = "distance_m,left_m,right_m\n0,0,0\n1,0.1,0.2\n";
        assert_eq!(ok, Profile::parse(text, Path::new("p.csv")).unwrap());
        let key = |d: Vec<f64>, l: Vec<f64>| {
            let r = l.clone();
            Profile::from_columns(d, l, r).unwrap_err().setting_key()
        };
        assert_eq!(key(vec![0.0, 1.0, 0.5], vec![0.0; 3]), Some("profile"));
        assert_eq!(key(vec![0.0], vec![0.0]), Some("profile"));
        assert_eq!(key(vec![0.0, 1.0], vec![0.0, f64::NAN]), Some("profile"));
        let e = Profile::from_columns(vec![0.0, 1.0], vec![0.0], vec![0.0, 0.0]).unwrap_err();
        assert!(e.to_string().contains("2, 1 and 2 values"), "{e}");
    }
}
