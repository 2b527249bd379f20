//! Speed profiles: a speed that changes along the road, for braking into or accelerating over an
//! event. The time step stays fixed and the road is sampled at the distance travelled; the rear
//! wheels follow the front ones by the wheelbase in distance, not in time.
//!
//! A profile gives the speed (m/s) at distances (m, the road profile's distances, of the front
//! axle), linear between points and held beyond the first and the last. Between two points the
//! speed is linear in distance, v = v_i + g·(x − x_i), so dx/dt = v integrates exactly:
//! x(t) = x_i + v_i·(e^{g t} − 1)/g from the point's time, and crossing the segment takes
//! ln(v_{i+1}/v_i)/g (Δx/v_i when g = 0).

use ride_core::Error;

use ride_core::Result;
use std::path::Path;

/// A speed profile: speeds (m/s, > 0) at increasing distances (m).
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedProfile {
    /// Distances, m, strictly increasing.
    pub distance: Vec<f64>,
    /// Speeds, m/s, finite and > 0.
    pub speed: Vec<f64>,
}

fn file_err(path: &Path, m: impl Into<String>) -> Error {
    Error::File { path: path.into(), message: m.into() }
}

impl SpeedProfile {
    /// Reads a speed-profile CSV with columns `distance_m,speed_mps`.
    ///
    /// # Errors
    /// [`Error::File`] naming the file and line for a missing column, a cell that is not a
    /// number, a distance that does not increase or a speed not > 0.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(&ride_core::read_text(path)?, path)
    }

    /// Parses speed-profile CSV text, as [`SpeedProfile::read`]; `path` names it in errors.
    ///
    /// # Errors
    /// As [`SpeedProfile::read`].
    pub fn parse(text: &str, path: &Path) -> Result<Self> {
        let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
        let header: Vec<&str> = match lines.next() {
            Some((_, h)) => h.split(',').map(str::trim).collect(),
            None => return Err(file_err(path, "empty: expected a header distance_m,speed_mps")),
        };
        let col = |name: &str| {
            header.iter().position(|h| *h == name).ok_or_else(|| {
                file_err(
                    path,
                    format!(
                        "no column `{name}` (the header is `{}`): expected distance_m,speed_mps",
                        header.join(",")
                    ),
                )
            })
        };
        let (cd, cv) = (col("distance_m")?, col("speed_mps")?);
        let (mut distance, mut speed) = (vec![], vec![]);
        for (i, line) in lines {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            let num = |c: usize, name: &str| {
                cells
                    .get(c)
                    .and_then(|v| v.parse::<f64>().ok())
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| {
                        file_err(
                            path,
                            format!(
                                "line {}: {name} `{}` is not a finite number",
                                i + 1,
                                cells.get(c).unwrap_or(&"")
                            ),
                        )
                    })
            };
            distance.push(num(cd, "distance_m")?);
            speed.push(num(cv, "speed_mps")?);
        }
        Self::new(distance, speed).map_err(|e| file_err(path, e))
    }

    /// A speed profile from its columns.
    ///
    /// # Errors
    /// A message naming the first point that is wrong: no points, columns of different
    /// lengths, a distance that does not increase, or a speed not finite and > 0.
    pub fn new(distance: Vec<f64>, speed: Vec<f64>) -> std::result::Result<Self, String> {
        if distance.is_empty() || distance.len() != speed.len() {
            return Err(format!(
                "{} distances and {} speeds: expected one speed per distance, at least one",
                distance.len(),
                speed.len()
            ));
        }
        for (i, w) in distance.windows(2).enumerate() {
            if w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater) {
                return Err(format!(
                    "point {}: distance_m {} after {}: distances must increase",
                    i + 2,
                    w[1],
                    w[0]
                ));
            }
        }
        if let Some((i, v)) = speed.iter().enumerate().find(|(_, v)| !(v.is_finite() && **v > 0.0))
        {
            return Err(format!(
                "point {}: speed_mps {v}: expected a finite speed > 0 m/s (a car that stops never finishes the road)",
                i + 1
            ));
        }
        Ok(Self { distance, speed })
    }

    /// The speed at distance `x` (m), m/s.
    pub fn speed_at(&self, x: f64) -> f64 {
        let (d, v) = (&self.distance, &self.speed);
        if x <= d[0] {
            return v[0];
        }
        if x >= d[d.len() - 1] {
            return v[v.len() - 1];
        }
        let i = d.partition_point(|p| *p <= x) - 1;
        v[i] + (v[i + 1] - v[i]) * (x - d[i]) / (d[i + 1] - d[i])
    }
}

/// Where the front axle is at each time: a constant speed, or a speed profile integrated
/// exactly (module docs).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Travel {
    /// (distance m, speed m/s, time s) at the start and at each speed point ahead of it.
    knots: Vec<(f64, f64, f64)>,
}

impl Travel {
    /// From `x0` (m) at t = 0, at the speeds of `p`.
    pub(crate) fn new(p: &SpeedProfile, x0: f64) -> Self {
        let mut knots = vec![(x0, p.speed_at(x0), 0.0)];
        for (d, v) in p.distance.iter().zip(&p.speed).filter(|(d, _)| **d > x0) {
            let (xa, va, ta) = knots[knots.len() - 1];
            knots.push((*d, *v, ta + segment_time(xa, va, *d, *v)));
        }
        Self { knots }
    }

    /// The distance (m) at time `t` (s).
    pub(crate) fn distance_at(&self, t: f64) -> f64 {
        let i = self.knots.partition_point(|k| k.2 <= t).max(1) - 1;
        let (xa, va, ta) = self.knots[i];
        let tau = t - ta;
        match self.knots.get(i + 1) {
            Some(&(xb, vb, _)) => {
                let g = (vb - va) / (xb - xa);
                if (g * tau).abs() < 1e-9 {
                    xa + va * tau * (1.0 + 0.5 * g * tau)
                } else {
                    xa + va * (g * tau).exp_m1() / g
                }
            }
            None => xa + va * tau,
        }
    }

    /// The time (s) at which the front axle reaches distance `x` (m).
    pub(crate) fn time_at(&self, x: f64) -> f64 {
        let i = self.knots.partition_point(|k| k.0 <= x).max(1) - 1;
        let (xa, va, ta) = self.knots[i];
        match self.knots.get(i + 1) {
            Some(&(xb, vb, _)) => {
                let v = va + (vb - va) * (x - xa) / (xb - xa);
                ta + segment_time(xa, va, x, v)
            }
            None => ta + (x - xa) / va,
        }
    }
}

/// The time to go from `xa` at `va` to `xb` at `vb` with the speed linear in distance.
fn segment_time(xa: f64, va: f64, xb: f64, vb: f64) -> f64 {
    let dx = xb - xa;
    let r = vb / va;
    if (r - 1.0).abs() < 1e-12 { dx / va } else { dx * r.ln() / (vb - va) }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::float_cmp)]
    use super::*;

    #[test]
    fn a_constant_speed_travels_at_that_speed() {
        let p = SpeedProfile::new(vec![0.0, 100.0], vec![10.0, 10.0]).unwrap();
        let t = Travel::new(&p, 5.0);
        for time in [0.0, 1.0, 7.5, 20.0] {
            assert!((t.distance_at(time) - (5.0 + 10.0 * time)).abs() < 1e-12);
            assert!((t.time_at(5.0 + 10.0 * time) - time).abs() < 1e-12);
        }
    }

    #[test]
    fn braking_linearly_in_distance_is_integrated_exactly() {
        // 20 → 10 m/s over 100 m: g = −0.1 /s, x(t) = 20·(1 − e^{−0.1 t})/0.1, so 100 m take
        // ln 2 / 0.1 s; beyond, 10 m/s
        let p = SpeedProfile::new(vec![0.0, 100.0], vec![20.0, 10.0]).unwrap();
        let t = Travel::new(&p, 0.0);
        let t100 = 2f64.ln() / 0.1;
        assert!((t.time_at(100.0) - t100).abs() < 1e-12);
        assert!((t.distance_at(t100) - 100.0).abs() < 1e-9);
        for time in [0.5_f64, 3.0, 6.0] {
            let want = 20.0 * (1.0 - (-0.1 * time).exp()) / 0.1;
            assert!((t.distance_at(time) - want).abs() < 1e-9, "{time}");
            assert!((t.time_at(want) - time).abs() < 1e-9);
        }
        assert!((t.distance_at(t100 + 2.0) - 120.0).abs() < 1e-9);
        // a small step of time is the speed there
        let (x, h) = (t.distance_at(3.0), 1e-6);
        let v = (t.distance_at(3.0 + h) - t.distance_at(3.0 - h)) / (2.0 * h);
        assert!((v - p.speed_at(x)).abs() < 1e-6);
    }

    #[test]
    fn bad_speed_profiles_are_refused_with_the_point() {
        let e = SpeedProfile::new(vec![0.0, 0.0], vec![1.0, 1.0]).unwrap_err();
        assert!(e.contains("point 2") && e.contains("must increase"), "{e}");
        let e = SpeedProfile::new(vec![0.0, 10.0], vec![1.0, 0.0]).unwrap_err();
        assert!(e.contains("point 2: speed_mps 0"), "{e}");
        assert!(SpeedProfile::new(vec![], vec![]).is_err());
        let e = SpeedProfile::parse("distance_m,speed\n0,1\n", Path::new("s.csv")).unwrap_err();
        assert!(e.to_string().contains("no column `speed_mps`"), "{e}");
        let e = SpeedProfile::parse("distance_m,speed_mps\n0,fast\n", Path::new("s.csv"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("s.csv") && e.contains("line 2") && e.contains("`fast`"), "{e}");
    }
}
