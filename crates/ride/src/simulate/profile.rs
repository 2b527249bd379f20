//! Road profiles: the elevations of the left and right tracks along the road.

use crate::{Error, Result};
use std::path::Path;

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
}
