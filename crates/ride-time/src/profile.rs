//! Road profiles read from files: profile CSV (`distance_m`, `left_m,right_m` or
//! `elevation_m`) and ASAM OpenCRG roads. The profile itself is `ride_road::track`'s.

use ride_core::Error;

use ride_core::Result;
pub use ride_road::track::{CrgTracks, Profile};
use std::path::Path;

/// Reads a profile CSV: `distance_m` and either `left_m,right_m` or `elevation_m` (both
/// tracks). The spacing may be non-uniform (it is interpolated linearly).
///
/// # Errors
/// [`Error::File`] naming the file and line or column for a missing column, a cell that is
/// not a finite number, fewer than two points, or a distance that does not increase.
pub fn read_profile(path: &Path) -> Result<Profile> {
    parse_profile(&ride_core::read_text(path)?, path)
}

/// Parses profile CSV text, as [`read_profile`]; `path` names it in errors.
///
/// # Errors
/// As [`read_profile`].
pub fn parse_profile(text: &str, path: &Path) -> Result<Profile> {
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

/// The wheel tracks of an ASAM OpenCRG road file (`ride_road::crg`) as a profile: the vehicle's centre
/// `t.centre` m left of the reference line, its left and right tracks `t.left` and `t.right`
/// m to either side of it. The distance is the centre's along the reference line, so the
/// wheels stay abreast on a curve; the count of filled missing values comes back beside it.
///
/// # Errors
/// [`Error::File`] naming the file for what the reader refuses or a track outside the
/// road's long sections.
pub fn profile_from_crg(path: &Path, t: CrgTracks) -> Result<(Profile, usize)> {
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
    let p = Profile::from_columns(distance, left, right)
        .map_err(|e| Error::File { path: path.into(), message: e.to_string() })?;
    Ok((p, filled))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_are_checked_as_a_file_is() {
        let ok = Profile::from_columns(vec![0.0, 1.0], vec![0.0, 0.1], vec![0.0, 0.2]).unwrap();
        let text = "distance_m,left_m,right_m\n0,0,0\n1,0.1,0.2\n";
        assert_eq!(ok, parse_profile(text, Path::new("p.csv")).unwrap());
        let key = |d: Vec<f64>, l: Vec<f64>| {
            let r = l.clone();
            Error::from(Profile::from_columns(d, l, r).unwrap_err()).setting_key()
        };
        assert_eq!(key(vec![0.0, 1.0, 0.5], vec![0.0; 3]), Some("profile"));
        assert_eq!(key(vec![0.0], vec![0.0]), Some("profile"));
        assert_eq!(key(vec![0.0, 1.0], vec![0.0, f64::NAN]), Some("profile"));
        let e = Profile::from_columns(vec![0.0, 1.0], vec![0.0], vec![0.0, 0.0]).unwrap_err();
        assert!(e.to_string().contains("2, 1 and 2 values"), "{e}");
    }
}
