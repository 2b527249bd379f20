//! Generated road profiles: ISO 8608 random roads (seeded) and events (bumps, potholes, steps,
//! ramps, sines), the profiles of `ride profile` and of Python's `ride.profile`.
//!
//! A random road's left track is [`ride_road::profile::generate`] with `seed`, and its right
//! track ρ·left + √(1 − ρ²)·(the same seed's second stream,
//! [`ride_road::profile::generate_track`]'s track 1), so that both tracks have the
//! class's PSD and their cross-spectrum is ρ·G ([`Tracks::rho`]); with the coherent tracks the
//! mix is made per harmonic with the isotropic ρ(n) ([`ride_road::profile::generate_pair`]). The generator is periodic over
//! the length, and the profile closes on its first point.

use super::Profile;
use ride_core::Error;
use ride_core::Result;
use ride_road::spectrum::{Iso8608, RoadClass, Tracks};
use std::f64::consts::PI;

/// The most points a generated profile may have.
pub const MAX_POINTS: f64 = 1e7;

/// What a generated profile holds.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// An ISO 8608 random road.
    Iso8608 {
        /// The class, A–H.
        class: RoadClass,
        /// The left and right tracks: independent, identical or correlated.
        tracks: Tracks,
        /// The seed of the random phases.
        seed: u64,
    },
    /// A half-sine bump `height` (m) high and `width` (m) long, starting at `at` (m).
    Bump {
        /// Height, m.
        height: f64,
        /// Length along the road, m.
        width: f64,
        /// Where it starts, m.
        at: f64,
    },
    /// A half-sine pothole `height` (m) deep and `width` (m) long, starting at `at` (m).
    Pothole {
        /// Depth, m.
        height: f64,
        /// Length along the road, m.
        width: f64,
        /// Where it starts, m.
        at: f64,
    },
    /// A step up by `height` (m) at `at` (m).
    Step {
        /// Height, m.
        height: f64,
        /// Where it is, m.
        at: f64,
    },
    /// A ramp rising `height` (m) over `width` (m) from `at` (m), then level.
    Ramp {
        /// Rise, m.
        height: f64,
        /// Length along the road, m.
        width: f64,
        /// Where it starts, m.
        at: f64,
    },
    /// A sine `amplitude` (m) of `wavelength` (m) over the whole length.
    Sine {
        /// Amplitude, m.
        amplitude: f64,
        /// Wavelength, m.
        wavelength: f64,
    },
}

/// The settings of every kind of profile, by name, as `ride profile`'s flags and Python's
/// `ride.profile` give them; [`ShapeSettings::shape`] keeps the ones a kind uses.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeSettings {
    /// ISO 8608 class, A–H (iso8608).
    pub class: String,
    /// `independent`, `identical` or `correlated=RHO` (iso8608).
    pub tracks: String,
    /// Seed of the random phases (iso8608).
    pub seed: u64,
    /// Height of a bump, pothole (its depth), step or ramp, m.
    pub height: f64,
    /// Length of a bump, pothole or ramp along the road, m.
    pub width: f64,
    /// Where an event starts, m.
    pub at: f64,
    /// Amplitude of a sine, m.
    pub amplitude: f64,
    /// Wavelength of a sine, m.
    pub wavelength: f64,
}

impl ShapeSettings {
    /// The default height of a bump, pothole (its depth), step or ramp, m.
    pub const DEFAULT_HEIGHT: f64 = 0.05;
    /// The default length of a bump, pothole or ramp along the road, m.
    pub const DEFAULT_WIDTH: f64 = 1.0;
    /// The default start of an event, m.
    pub const DEFAULT_AT: f64 = 10.0;

    /// The shape of the kind named `kind`: iso8608, bump, pothole, step, ramp or sine.
    ///
    /// # Errors
    /// [`Error::UnknownName`] for the kind (`kind`), the class (`class`) or the tracks
    /// (`tracks`).
    pub fn shape(&self, kind: &str) -> Result<Shape> {
        let (height, width, at) = (self.height, self.width, self.at);
        Ok(match kind {
            "iso8608" => Shape::Iso8608 {
                class: ride_core::road::road_class(&self.class)?,
                tracks: self.tracks.parse()?,
                seed: self.seed,
            },
            "bump" => Shape::Bump { height, width, at },
            "pothole" => Shape::Pothole { height, width, at },
            "step" => Shape::Step { height, at },
            "ramp" => Shape::Ramp { height, width, at },
            "sine" => Shape::Sine { amplitude: self.amplitude, wavelength: self.wavelength },
            _ => {
                let kinds = ["iso8608", "bump", "pothole", "step", "ramp", "sine"];
                return Err(Error::unknown("kind", kind, kinds));
            }
        })
    }
}

/// Which track an event lies on (a random road always has both).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum EventTrack {
    /// The left track only.
    Left,
    /// The right track only.
    Right,
    /// Both tracks.
    #[default]
    Both,
}

impl std::str::FromStr for EventTrack {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "left" => Ok(Self::Left),
            "right" => Ok(Self::Right),
            "both" => Ok(Self::Both),
            _ => Err(Error::unknown("track", s, ["left", "right", "both"])),
        }
    }
}

/// A profile to generate: its shape, its length (m) and its spacing `dx` (m).
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileSpec {
    /// What it holds.
    pub shape: Shape,
    /// The whole length, m.
    pub length: f64,
    /// The spacing, m.
    pub dx: f64,
    /// Which track an event lies on.
    pub track: EventTrack,
}

impl ProfileSpec {
    /// The default spacing of a generated profile, m.
    pub const DEFAULT_DX: f64 = 0.05;

    /// The profile.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] naming the setting (`length`, `dx`, `width`, `wavelength`,
    /// `height`, `amplitude`, `at`; `length/dx` for a length and spacing that give fewer than 2
    /// or more than [`MAX_POINTS`] points; `wavelength/dx` for a wavelength under 2·dx).
    pub fn generate(&self) -> Result<Profile> {
        let n = self.check()?;
        let distance = decimal_grid(n, self.dx);
        let (left, right) = match self.shape {
            Shape::Iso8608 { class, tracks, seed } => self.random(n, class, tracks, seed)?,
            _ => {
                let z: Vec<f64> = distance.iter().map(|x| self.event(*x)).collect();
                let zero = vec![0.0; n];
                match self.track {
                    EventTrack::Left => (z, zero),
                    EventTrack::Right => (zero, z),
                    EventTrack::Both => (z.clone(), z),
                }
            }
        };
        Ok(Profile { distance, left, right })
    }

    /// Checks every number, and returns the point count.
    fn check(&self) -> Result<usize> {
        let positive = |key, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::setting(key, v, "a finite value > 0 m"))
            }
        };
        // heights and positions may be negative or zero, never non-finite
        let finite = |key, v: f64| {
            if v.is_finite() { Ok(()) } else { Err(Error::setting(key, v, "a finite value, m")) }
        };
        positive("length", self.length)?;
        positive("dx", self.dx)?;
        match self.shape {
            Shape::Iso8608 { .. } => {}
            Shape::Bump { height, width, at }
            | Shape::Pothole { height, width, at }
            | Shape::Ramp { height, width, at } => {
                positive("width", width)?;
                finite("height", height)?;
                finite("at", at)?;
            }
            Shape::Step { height, at } => {
                finite("height", height)?;
                finite("at", at)?;
            }
            Shape::Sine { amplitude, wavelength } => {
                positive("wavelength", wavelength)?;
                finite("amplitude", amplitude)?;
                // sin(2πx/λ) sampled every λ/2 or coarser is flat or aliased
                if wavelength < 2.0 * self.dx {
                    return Err(Error::setting(
                        "wavelength/dx",
                        format!("{wavelength}/{} m", self.dx),
                        format!(
                            "at least 2·dx = {} m (two samples a wavelength; ten or more draw it faithfully)",
                            2.0 * self.dx
                        ),
                    ));
                }
            }
        }
        // counted in floating point before anything is sized by it: 1e20 / 1 would overflow
        let count = (self.length / self.dx).round() + 1.0;
        if !(2.0..=MAX_POINTS).contains(&count) {
            let shown = if count < 1e9 { format!("{count}") } else { format!("{count:e}") };
            return Err(Error::setting(
                "length/dx",
                format!("{}/{} m gives {shown} points", self.length, self.dx),
                format!("2 to {MAX_POINTS:.0} (a length of at least one step)"),
            ));
        }
        Ok(count as usize)
    }

    /// An event's elevation at distance x.
    fn event(&self, x: f64) -> f64 {
        let half_sine = |height: f64, width: f64, at: f64| {
            let s = (x - at) / width;
            if (0.0..=1.0).contains(&s) { height * (PI * s).sin() } else { 0.0 }
        };
        match self.shape {
            Shape::Bump { height, width, at } => half_sine(height, width, at),
            Shape::Pothole { height, width, at } => -half_sine(height, width, at),
            Shape::Step { height, at } => {
                if x >= at {
                    height
                } else {
                    0.0
                }
            }
            Shape::Ramp { height, width, at } => height * ((x - at) / width).clamp(0.0, 1.0),
            Shape::Sine { amplitude, wavelength } => amplitude * (2.0 * PI * x / wavelength).sin(),
            Shape::Iso8608 { .. } => 0.0,
        }
    }

    /// The left and right tracks of a random road, `n` points each.
    fn random(
        &self,
        n: usize,
        class: RoadClass,
        tracks: Tracks,
        seed: u64,
    ) -> Result<(Vec<f64>, Vec<f64>)> {
        let road = Iso8608::class(class);
        if self.dx > 0.5 / road.n_max {
            return Err(Error::setting(
                "dx",
                self.dx,
                format!(
                    "≤ {} m for a random road (half its shortest wavelength)",
                    0.5 / road.n_max
                ),
            ));
        }
        let (l, r) = match tracks {
            Tracks::Coherent { width: None } => {
                return Err(Error::setting(
                    "tracks",
                    tracks.name(),
                    "coherent=isotropic:WIDTH for a generated road: the tracks' separation in m",
                ));
            }
            // per harmonic, right = ρ(n)·left + √(1 − ρ(n)²)·independent
            Tracks::Coherent { .. } => {
                ride_road::profile::generate_pair(&road, self.length, self.dx, seed, |n| {
                    tracks.rho_at(n)
                })?
            }
            _ => {
                let make = |track| {
                    ride_road::profile::generate_track(&road, self.length, self.dx, seed, track)
                };
                let l = make(0)?;
                let other = make(1)?;
                // right = ρ·left + √(1 − ρ²)·independent: cross-spectrum ρ·G, same PSD
                let rho = tracks.rho();
                let r = l
                    .iter()
                    .zip(&other)
                    .map(|(x, y)| rho * x + (1.0 - rho * rho).sqrt() * y)
                    .collect();
                (l, r)
            }
        };
        if l.is_empty() || r.len() != l.len() {
            return Err(Error::setting(
                "length/dx",
                format!("{}/{} m", self.length, self.dx),
                "a length of several steps for a random road",
            ));
        }
        // the generator is periodic over the length; close the profile with its first point
        let close = |v: &[f64]| -> Vec<f64> { (0..n).map(|i| v[i % v.len()]).collect() };
        Ok((close(&l), close(&r)))
    }
}

/// `n` distances `dx` apart from 0. Where `dx` is a decimal of at most 9 places as typed (0.05,
/// 0.01), each distance is the double nearest the exact decimal i·dx
/// ([`ride_core::grid::decimal_steps`]). So 7 × 0.05 is written 0.35, not 0.35000000000000003, and
/// a regenerated profile is the committed one.
fn decimal_grid(n: usize, dx: f64) -> Vec<f64> {
    ride_core::grid::decimal_steps(0.0, dx, n)
}

#[cfg(test)]
#[allow(clippy::float_cmp)]
mod tests {
    use super::*;

    fn spec(shape: Shape, length: f64, dx: f64) -> ProfileSpec {
        ProfileSpec { shape, length, dx, track: EventTrack::Both }
    }

    #[test]
    fn a_bump_is_a_half_sine_on_both_tracks() {
        let p =
            spec(Shape::Bump { height: 0.06, width: 0.5, at: 1.0 }, 2.0, 0.05).generate().unwrap();
        assert_eq!(p.distance.len(), 41);
        // closed form: 0.06·sin(π·(1.25 − 1)/0.5) = 0.06 at the crest, 1.25 m = index 25
        assert!((p.left[25] - 0.06).abs() < 1e-15);
        assert_eq!(p.left, p.right);
        assert_eq!(p.left[10], 0.0);
    }

    #[test]
    fn distances_are_the_decimals_typed() {
        // the decimal grid: i·dx as the nearest double of the exact decimal, where i as f64 * dx
        // would drift (7 × 0.05 = 0.35000000000000003)
        let x = decimal_grid(1001, 0.05);
        assert_eq!(x[7], 0.35);
        assert_eq!(7.0 * 0.05, 0.350_000_000_000_000_03);
        for (i, v) in x.iter().enumerate() {
            let text = format!("{}.{:02}", i * 5 / 100, i * 5 % 100);
            assert_eq!(*v, text.parse::<f64>().unwrap(), "{text}");
        }
        // a spacing that is no short decimal keeps i·dx
        let third = 1.0 / 3.0;
        assert_eq!(decimal_grid(4, third)[3], 3.0 * third);
    }

    #[test]
    fn an_event_on_one_track_leaves_the_other_flat() {
        let mut s = spec(Shape::Step { height: 0.02, at: 0.5 }, 1.0, 0.1);
        s.track = EventTrack::Right;
        let p = s.generate().unwrap();
        assert!(p.left.iter().all(|z| *z == 0.0));
        assert_eq!(p.right[5], 0.02);
        assert_eq!(p.right[4], 0.0);
    }

    #[test]
    fn identical_tracks_are_identical_and_independent_ones_differ() {
        let road = |tracks| Shape::Iso8608 { class: RoadClass::C, tracks, seed: 7 };
        let same = spec(road(Tracks::Identical), 50.0, 0.1).generate().unwrap();
        assert_eq!(same.left, same.right);
        let ind = spec(road(Tracks::Independent), 50.0, 0.1).generate().unwrap();
        assert_eq!(ind.left, same.left);
        assert_ne!(ind.left, ind.right);
        // periodic over the length: the last point is the first
        assert_eq!(ind.left[ind.left.len() - 1], ind.left[0]);
    }

    #[test]
    fn settings_are_named_in_errors() {
        let key = |s: ProfileSpec| s.generate().unwrap_err().setting_key();
        let bump = Shape::Bump { height: 0.05, width: 1.0, at: 10.0 };
        assert_eq!(key(spec(bump.clone(), 0.02, 0.05)), Some("length/dx"));
        assert_eq!(key(spec(bump.clone(), 1e20, 1.0)), Some("length/dx"));
        assert_eq!(key(spec(bump, -5.0, 0.05)), Some("length"));
        let nan = Shape::Bump { height: f64::NAN, width: 1.0, at: 10.0 };
        assert_eq!(key(spec(nan, 20.0, 0.05)), Some("height"));
        let sine = Shape::Sine { amplitude: 0.01, wavelength: 0.05 };
        assert_eq!(key(spec(sine, 10.0, 0.05)), Some("wavelength/dx"));
    }
}
