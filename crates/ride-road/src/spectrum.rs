//! Road input spectra: constant-velocity harmonics and ISO 8608 random roads.
//!
//! ISO 8608 gives the one-sided displacement PSD of a road profile over spatial frequency n
//! (cycles/m) as `G_d(n) = G_d(n₀)·(n/n₀)^(−w)`, n₀ = 0.1 cycles/m, w = 2 by default, over a band
//! (default 0.011–2.83 cycles/m, the standard's tables). At speed V (m/s) the temporal
//! frequency is f = V·n and the one-sided temporal PSD is `G(f) = G_d(f/V)/V` (m²/Hz). For w = 2
//! the velocity PSD (2πf)²·G(f) = (2π n₀)²·G_d(n₀)·V is flat: the paper's constant velocity road.
//! Classes stand for their geometric mean unless G_d(n₀) is given.

use crate::{Result, RoadError, positive};
use num_complex::Complex64 as C64;
use std::f64::consts::PI;

/// An ISO 8608 road class.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum RoadClass {
    /// G_d(n₀) = 16e-6 m³.
    A,
    /// 64e-6 m³.
    B,
    /// 256e-6 m³.
    C,
    /// 1024e-6 m³.
    D,
    /// 4096e-6 m³.
    E,
    /// 16384e-6 m³.
    F,
    /// 65536e-6 m³.
    G,
    /// 262144e-6 m³.
    H,
}

impl RoadClass {
    /// Parses `A` … `H` (either case).
    ///
    /// # Errors
    /// [`RoadError::UnknownClass`] otherwise.
    pub fn parse(s: &str) -> Result<Self> {
        Ok(match s.trim().to_ascii_uppercase().as_str() {
            "A" => Self::A,
            "B" => Self::B,
            "C" => Self::C,
            "D" => Self::D,
            "E" => Self::E,
            "F" => Self::F,
            "G" => Self::G,
            "H" => Self::H,
            _ => return Err(RoadError::UnknownClass(s.into())),
        })
    }

    /// The class's letter, `A` … `H`.
    pub fn name(self) -> String {
        ["A", "B", "C", "D", "E", "F", "G", "H"][self as usize].into()
    }

    /// The geometric-mean G_d(n₀) of the class, m³ (ISO 8608 table; 16e-6·4^k for class k).
    pub fn gd_n0(self) -> f64 {
        16e-6 * 4f64.powi(self as i32)
    }
}

/// An ISO 8608 random road.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Iso8608 {
    /// G_d(n₀), m³.
    pub gd_n0: f64,
    /// Reference spatial frequency n₀, cycles/m.
    pub n0: f64,
    /// Waviness w.
    pub waviness: f64,
    /// Lower end of the spatial band, cycles/m.
    pub n_min: f64,
    /// Upper end of the spatial band, cycles/m.
    pub n_max: f64,
}

/// The standard's default spatial band, cycles/m.
pub const DEFAULT_BAND: (f64, f64) = (0.011, 2.83);

impl Iso8608 {
    /// A road of the given class (geometric mean), w = 2, default band.
    pub fn class(c: RoadClass) -> Self {
        Self {
            gd_n0: c.gd_n0(),
            n0: 0.1,
            waviness: 2.0,
            n_min: DEFAULT_BAND.0,
            n_max: DEFAULT_BAND.1,
        }
    }

    /// A road with a given G_d(n₀) (m³), waviness and band.
    ///
    /// # Errors
    /// [`RoadError::Invalid`] for a non-positive G_d(n₀) or band end, or a non-finite waviness;
    /// [`RoadError::Band`] unless n_min < n_max.
    pub fn new(gd_n0: f64, waviness: f64, n_min: f64, n_max: f64) -> Result<Self> {
        positive("gd_n0", gd_n0, "m³")?;
        // ISO 8608's roughest class, H, ends at 0.065 m³; 1 m³ is a road no car drives on
        if gd_n0 > 1.0 {
            return Err(RoadError::Invalid {
                name: "gd_n0".into(),
                value: gd_n0,
                expected: "at most 1 m³ (ISO 8608's class H ends at 0.065 m³)".into(),
            });
        }
        if !(0.0..=6.0).contains(&waviness) {
            return Err(RoadError::Invalid {
                name: "waviness".into(),
                value: waviness,
                expected: "0 ≤ w ≤ 6 (ISO 8608: w = 2; measured roads 1.5–3.5)".into(),
            });
        }
        positive("n_min", n_min, "cycles/m")?;
        positive("n_max", n_max, "cycles/m")?;
        if !waviness.is_finite() {
            return Err(RoadError::Invalid {
                name: "waviness".into(),
                value: waviness,
                expected: "a finite value".into(),
            });
        }
        if n_min >= n_max {
            return Err(RoadError::Band(format!(
                "spatial band {n_min}–{n_max} cycles/m: expected n_min < n_max"
            )));
        }
        Ok(Self { gd_n0, n0: 0.1, waviness, n_min, n_max })
    }

    /// Spatial displacement PSD G_d(n), m³ (zero outside the band).
    pub fn spatial_psd(&self, n: f64) -> f64 {
        if n < self.n_min || n > self.n_max {
            0.0
        } else {
            self.gd_n0 * (n / self.n0).powf(-self.waviness)
        }
    }

    /// Temporal displacement PSD G(f) = G_d(f/V)/V at speed V, m²/Hz (zero outside the band).
    ///
    /// The band is [`Iso8608::temporal_band`]'s, compared in Hz: its ends are in it. (Comparing
    /// f/V with n_max instead put the top end, V·n_max, outside by one rounding, and dropped the
    /// last sample of every quadrature whose band the road's ends.)
    pub fn temporal_psd(&self, f: f64, speed: f64) -> f64 {
        let (lo, hi) = self.temporal_band(speed);
        if f < lo || f > hi {
            0.0
        } else {
            self.gd_n0 * (f / speed / self.n0).powf(-self.waviness) / speed
        }
    }

    /// The temporal band [V·n_min, V·n_max], Hz.
    pub fn temporal_band(&self, speed: f64) -> (f64, f64) {
        (self.n_min * speed, self.n_max * speed)
    }

    /// Variance of the profile elevation over the band, ∫ G_d(n) dn, m² (closed form).
    pub fn displacement_variance(&self) -> f64 {
        self.band_power(self.n_min, self.n_max)
    }

    /// ∫ G_d(n) dn over [n1, n2] ∩ the band (cycles/m), m² (closed form): the power of the
    /// spatial frequencies between n1 and n2; 0 where they miss the band.
    pub fn band_power(&self, n1: f64, n2: f64) -> f64 {
        let (w, a, b) = (self.waviness, n1.max(self.n_min), n2.min(self.n_max));
        if a.is_nan() || b.is_nan() || a >= b {
            return 0.0;
        }
        let c = self.gd_n0 * self.n0.powf(w);
        if (w - 1.0).abs() < 1e-12 {
            c * (b / a).ln()
        } else {
            c * (b.powf(1.0 - w) - a.powf(1.0 - w)) / (1.0 - w)
        }
    }

    /// Variance of the vertical velocity at speed V over the temporal band between f1 and f2 (Hz,
    /// clipped to the band), ∫ (2πf)² G(f) df, (m/s)² (closed form).
    pub fn velocity_variance(&self, speed: f64, f1: f64, f2: f64) -> f64 {
        let (lo, hi) = self.temporal_band(speed);
        let (a, b) = (f1.max(lo), f2.min(hi));
        if a >= b {
            return 0.0;
        }
        // (2πf)²·G_d(n₀)(f/(V n₀))^(−w)/V integrated in f
        let w = self.waviness;
        let c = (2.0 * PI).powi(2) * self.gd_n0 * (speed * self.n0).powf(w) / speed;
        let e = 3.0 - w;
        if e.abs() < 1e-12 { c * (b / a).ln() } else { c * (b.powf(e) - a.powf(e)) / e }
    }
}

/// Left and right tracks of a random road.
///
/// The two tracks have the same PSD G(f). Their cross-spectrum is G_LR(f) = ρ·G(f) with a real
/// correlation coefficient ρ ∈ [0, 1] (coherence ρ²): ρ = 1 is `Identical`, ρ = 0 `Independent`,
/// and `Correlated(ρ)` anything between, constant over frequency. Measured roads are coherent at
/// long wavelengths and incoherent at short ones: `Coherent` is the isotropic model's ρ(n)
/// ([`crate::coherence`]) for tracks `width` m apart (the vehicle's track when not given).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Tracks {
    /// Both tracks see the same profile (ρ = 1).
    Identical,
    /// Same PSD, uncorrelated (ρ = 0, the default).
    #[default]
    Independent,
    /// Same PSD, correlation coefficient ρ between 0 and 1.
    Correlated(f64),
    /// Same PSD, the isotropic coherence ρ(n) of tracks `width` m apart (`None`: the
    /// vehicle's track, set by [`Tracks::with_width`]).
    Coherent {
        /// The tracks' separation, m.
        width: Option<f64>,
    },
}

impl std::str::FromStr for Tracks {
    type Err = RoadError;
    /// Parses `identical`, `independent` or `correlated=RHO` with 0 ≤ RHO ≤ 1; the error lists
    /// the three forms.
    fn from_str(s: &str) -> Result<Self> {
        let rho = || -> Option<f64> {
            let rho: f64 = s.strip_prefix("correlated=")?.parse().ok()?;
            (0.0..=1.0).contains(&rho).then_some(rho)
        };
        let coherent = || -> Option<Self> {
            let rest = s.strip_prefix("coherent=isotropic")?;
            if rest.is_empty() {
                return Some(Self::Coherent { width: None });
            }
            let w: f64 = rest.strip_prefix(':')?.parse().ok()?;
            (w.is_finite() && w > 0.0 && w <= 10.0).then_some(Self::Coherent { width: Some(w) })
        };
        match s {
            "identical" => Ok(Self::Identical),
            "independent" => Ok(Self::Independent),
            _ => rho().map(Self::Correlated).or_else(coherent).ok_or_else(|| {
                RoadError::UnknownName {
                    kind: "tracks",
                    name: s.into(),
                    known: [
                        "independent",
                        "identical",
                        "correlated=RHO with 0 ≤ RHO ≤ 1",
                        "coherent=isotropic (the vehicle's track) or coherent=isotropic:WIDTH (m, up to 10)",
                    ]
                    .map(String::from)
                    .to_vec(),
                }
            }),
        }
    }
}

impl Tracks {
    /// The track model's name as [`std::str::FromStr`] reads it.
    pub fn name(self) -> String {
        match self {
            Self::Identical => "identical".into(),
            Self::Independent => "independent".into(),
            Self::Correlated(r) => format!("correlated={r}"),
            Self::Coherent { width: None } => "coherent=isotropic".into(),
            Self::Coherent { width: Some(w) } => format!("coherent=isotropic:{w}"),
        }
    }

    /// The same model with tracks `width` m apart where it has no width of its own.
    pub fn with_width(self, width: f64) -> Self {
        match self {
            Self::Coherent { width: None } => Self::Coherent { width: Some(width) },
            t => t,
        }
    }

    /// The correlation coefficient ρ of the two tracks at spatial frequency `n` (cycles/m); a
    /// coherent model without a width is taken as independent (give it one with
    /// [`Tracks::with_width`] first).
    pub fn rho_at(self, n: f64) -> f64 {
        match self {
            Self::Identical => 1.0,
            Self::Independent | Self::Coherent { width: None } => 0.0,
            Self::Correlated(r) => r,
            Self::Coherent { width: Some(w) } => crate::coherence::isotropic(n, w),
        }
    }

    /// The correlation coefficient ρ of a model constant over frequency (the coherent model's
    /// at n = 0, 1).
    pub fn rho(self) -> f64 {
        match self {
            Self::Coherent { .. } => 1.0,
            t => t.rho_at(0.0),
        }
    }

    /// The PSD gain |H_L|² + |H_R|² + 2ρ(n)·Re(H_L·H_R*) at spatial frequency `n` (cycles/m) of a
    /// response driven by the left and right tracks through `h_left` and `h_right`.
    pub fn gain_at(self, n: f64, h_left: C64, h_right: C64) -> f64 {
        h_left.norm_sqr() + h_right.norm_sqr() + 2.0 * self.rho_at(n) * (h_left * h_right.conj()).re
    }

    /// [`Tracks::gain_at`] for a model constant over frequency.
    pub fn gain(self, h_left: C64, h_right: C64) -> f64 {
        self.gain_at(0.0, h_left, h_right)
    }
}

/// The delay of the rear wheels behind the front ones, wheelbase/V, s.
///
/// # Errors
/// [`RoadError::Invalid`] for a non-positive wheelbase or speed.
pub fn wheelbase_delay(wheelbase: f64, speed: f64) -> Result<f64> {
    positive("wheelbase", wheelbase, "m")?;
    positive("speed", speed, "m/s")?;
    Ok(wheelbase / speed)
}

/// Displacement amplitude v/ω (m) of a harmonic with constant velocity amplitude v (m/s) at
/// `freq_hz` (eq. 9 and docs/model.md reading R11; the paper uses v = 0.05 m/s).
pub fn constant_velocity_displacement(v: f64, freq_hz: f64) -> f64 {
    v / (2.0 * PI * freq_hz)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_temporal_bands_ends_are_in_it() {
        // V·n_max / V rounds above n_max at 24.03641490830623 m/s (the proptest case of
        // crates/ride-spectral/tests/it/exact_road.rs that found it): both ends must still carry the PSD
        let road = Iso8608::class(RoadClass::D);
        for speed in [24.03641490830623, 20.0, 7.3, 35.0] {
            let (lo, hi) = road.temporal_band(speed);
            for f in [lo, hi] {
                let want = road.gd_n0 * (f / speed / road.n0).powf(-road.waviness) / speed;
                assert!((road.temporal_psd(f, speed) / want - 1.0).abs() < 1e-12, "{speed} {f}");
            }
            assert!(road.temporal_psd(hi * (1.0 + 1e-9), speed).abs() < f64::MIN_POSITIVE);
        }
    }

    #[test]
    fn temporal_psd_is_spatial_over_speed_inside_the_band() {
        let r = Iso8608::class(RoadClass::C);
        // G(f) = Gd(f/V)/V; for w = 2: Gd(n0)·n0²·V/f² (ISO 8608, reference sheet)
        let (f, v) = (5.0, 20.0);
        assert!((r.temporal_psd(f, v) - 256e-6 * 0.01 * v / (f * f)).abs() < 1e-18);
        assert!(
            r.temporal_psd(0.1, v) == 0.0 && r.temporal_psd(60.0, v) == 0.0,
            "0.005 and 3 cycles/m lie outside the band"
        );
    }

    #[test]
    fn track_gain_spans_the_two_bounds() {
        let (l, r) = (C64::new(0.3, -0.2), C64::new(-0.1, 0.4));
        assert!((Tracks::Identical.gain(l, r) - (l + r).norm_sqr()).abs() < 1e-15);
        assert!((Tracks::Independent.gain(l, r) - (l.norm_sqr() + r.norm_sqr())).abs() < 1e-15);
        let half = "correlated=0.5".parse::<Tracks>().unwrap().gain(l, r);
        let (a, b) = (Tracks::Identical.gain(l, r), Tracks::Independent.gain(l, r));
        assert!((half - 0.5 * (a + b)).abs() < 1e-15, "linear in ρ");
        assert!("correlated=1.5".parse::<Tracks>().is_err());
        let e = "sideways".parse::<Tracks>().unwrap_err().to_string();
        assert!(e.contains("sideways") && e.contains("identical"), "{e}");
        for t in [Tracks::Identical, Tracks::Independent, Tracks::Correlated(0.25)] {
            assert_eq!(t.name().parse::<Tracks>(), Ok(t));
        }
    }

    #[test]
    fn constant_velocity_is_v_over_omega() {
        assert!((constant_velocity_displacement(0.05, 1.0) - 0.05 / (2.0 * PI)).abs() < 1e-18);
        assert!((wheelbase_delay(2.46, 20.0).unwrap() - 0.123).abs() < 1e-15);
    }
}
