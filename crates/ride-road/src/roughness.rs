//! The roughness of a measured (or generated) profile, as road engineers report it: the
//! International Roughness Index and the ISO 8608 displacement PSD with its class.
//!
//! **IRI** (ASTM E1926-08; Sayers, *On the Calculation of International Roughness Index from
//! Longitudinal Road Profile*, Transportation Research Record 1501, 1995): the Golden Car, a
//! quarter car with, per unit sprung mass, tyre rate k1 = 653 s⁻², suspension rate
//! k2 = 63.3 s⁻², damping c = 6.0 s⁻¹ and unsprung mass ratio μ = 0.15, driven at 80 km/h by
//! the profile's slope smoothed over a 250 mm base (a moving average). Its state advances by the
//! exact zero-order-hold transition over each sample (ST, PR from the exponential of the
//! augmented matrix), starts from the slope of the first 11 m, and the IRI is the mean of the
//! rectified suspension rate |ż_s − ż_u|/V: m/m, reported in m/km.
//!
//! **PSD** (ISO 8608:2016 §5 and Annex C): Welch's estimate of the one-sided displacement PSD,
//! averaged in one-third-octave bands of spatial frequency, and the line
//! log G_d(n) = log G_d(n₀) − w·log(n/n₀) fitted by least squares over the bands wholly inside
//! 0.011–2.83 cycles/m (n₀ = 0.1 cycles/m): once with the waviness w free, once with w = 2, the
//! fit the class is read from (the class whose limits hold G_d(n₀); `fixtures/reference`).

use crate::profile::welch;
use crate::spectrum::RoadClass;
use crate::{Result, RoadError};
use serde::Serialize;

/// The Golden Car's tyre rate per unit sprung mass, s⁻² (ASTM E1926).
pub const K1: f64 = 653.0;
/// Its suspension rate per unit sprung mass, s⁻².
pub const K2: f64 = 63.3;
/// Its damping per unit sprung mass, s⁻¹.
pub const C: f64 = 6.0;
/// Its unsprung over sprung mass.
pub const MU: f64 = 0.15;
/// Its speed, 80 km/h in m/s.
pub const IRI_SPEED: f64 = 80.0 / 3.6;
/// The smoothing base, m.
pub const IRI_BASE: f64 = 0.25;
/// The length whose slope starts the Golden Car, m.
pub const IRI_LEAD_IN: f64 = 11.0;

/// The Golden Car's first-order matrices A (4 × 4, state z_s, ż_s, z_u, ż_u) and B (input the
/// road, here its slope).
pub fn golden_car() -> ([[f64; 4]; 4], [f64; 4]) {
    let a = [
        [0.0, 1.0, 0.0, 0.0],
        [-K2, -C, K2, C],
        [0.0, 0.0, 0.0, 1.0],
        [K2 / MU, C / MU, -(K1 + K2) / MU, -C / MU],
    ];
    (a, [0.0, 0.0, 0.0, K1 / MU])
}

/// exp(M) of a small square matrix by scaling and squaring with a Taylor series to machine
/// precision.
fn expm<const N: usize>(m: [[f64; N]; N]) -> [[f64; N]; N] {
    let norm = m.iter().map(|r| r.iter().map(|v| v.abs()).sum::<f64>()).fold(0.0, f64::max);
    let squarings = if norm > 0.5 { (norm / 0.5).log2().ceil() as i32 } else { 0 };
    let s = 0.5f64.powi(squarings);
    let mul = |a: &[[f64; N]; N], b: &[[f64; N]; N]| {
        let mut c = [[0.0; N]; N];
        for i in 0..N {
            for k in 0..N {
                for j in 0..N {
                    c[i][j] += a[i][k] * b[k][j];
                }
            }
        }
        c
    };
    let scaled = m.map(|r| r.map(|v| v * s));
    let mut e = [[0.0; N]; N];
    let mut term = [[0.0; N]; N];
    for i in 0..N {
        e[i][i] = 1.0;
        term[i][i] = 1.0;
    }
    for k in 1..30 {
        term = mul(&term, &scaled).map(|r| r.map(|v| v / k as f64));
        for (er, tr) in e.iter_mut().zip(&term) {
            for (x, t) in er.iter_mut().zip(tr) {
                *x += t;
            }
        }
    }
    for _ in 0..squarings {
        e = mul(&e, &e);
    }
    e
}

/// The zero-order-hold transition of the Golden Car over `dt` s: ST = e^{A dt} and
/// PR = ∫₀^dt e^{A s} ds · B, from the exponential of the augmented 5 × 5 matrix [[A, B], [0, 0]].
pub fn transition(dt: f64) -> ([[f64; 4]; 4], [f64; 4]) {
    let (a, b) = golden_car();
    let mut m = [[0.0; 5]; 5];
    for i in 0..4 {
        for j in 0..4 {
            m[i][j] = a[i][j] * dt;
        }
        m[i][4] = b[i] * dt;
    }
    let e = expm(m);
    let mut st = [[0.0; 4]; 4];
    for i in 0..4 {
        st[i].copy_from_slice(&e[i][..4]);
    }
    (st, [e[0][4], e[1][4], e[2][4], e[3][4]])
}

/// The IRI of elevations `y` (m) sampled every `dx` m, in m/km (module docs).
///
/// # Errors
/// [`RoadError::Invalid`] for dx not > 0 or a profile shorter than the 11 m lead-in plus the
/// smoothing base.
pub fn iri(y: &[f64], dx: f64) -> Result<f64> {
    crate::positive("dx", dx, "m")?;
    let k = if dx < IRI_BASE { (IRI_BASE / dx).round().max(1.0) as usize } else { 1 };
    let lead = (IRI_LEAD_IN / dx).round() as usize;
    let length = (y.len().max(1) - 1) as f64 * dx;
    if y.len() <= lead.max(k) + 1 {
        return Err(RoadError::Invalid {
            name: "profile length".into(),
            value: length,
            expected: format!("more than {IRI_LEAD_IN} m (the IRI's lead-in) of profile"),
        });
    }
    let (st, pr) = transition(dx / IRI_SPEED);
    let start = (y[lead] - y[0]) / (lead as f64 * dx);
    let mut z = [start, 0.0, start, 0.0];
    let base = k as f64 * dx;
    let mut sum = 0.0;
    let n = y.len() - k;
    for i in 0..n {
        let slope = (y[i + k] - y[i]) / base;
        let mut next = [0.0; 4];
        for (r, nx) in next.iter_mut().enumerate() {
            *nx = st[r].iter().zip(&z).map(|(a, b)| a * b).sum::<f64>() + pr[r] * slope;
        }
        z = next;
        sum += (z[0] - z[2]).abs();
    }
    Ok(1000.0 * sum / n as f64)
}

/// ISO 8608's spatial band, cycles/m.
pub const BAND: (f64, f64) = (0.011, 2.83);
/// Its reference spatial frequency, cycles/m.
pub const N0: f64 = 0.1;

/// The displacement PSD of a profile in one-third-octave bands, and its ISO 8608 fits.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PsdFit {
    /// The bands' centre spatial frequencies, cycles/m.
    pub n: Vec<f64>,
    /// The mean one-sided displacement PSD in each band, m³ (m²/(cycle/m)).
    pub gd: Vec<f64>,
    /// The bands the fits use (wholly inside 0.011–2.83 cycles/m and resolved by the
    /// estimate), as [first, last] centre frequencies, cycles/m.
    pub fitted_band: [f64; 2],
    /// G_d(n₀) of the line with free waviness, m³.
    pub gd_n0: f64,
    /// Its waviness w.
    pub waviness: f64,
    /// G_d(n₀) of the line with w = 2, m³: the class is read from it.
    pub gd_n0_w2: f64,
    /// The ISO 8608 class (A–H) whose limits hold `gd_n0_w2`.
    pub class: String,
}

/// The class whose limits hold G_d(n₀) (m³): the geometric means are 16e-6·4^k, the limits
/// half and twice them.
pub fn class_of(gd_n0: f64) -> RoadClass {
    const ALL: [RoadClass; 8] = [
        RoadClass::A,
        RoadClass::B,
        RoadClass::C,
        RoadClass::D,
        RoadClass::E,
        RoadClass::F,
        RoadClass::G,
        RoadClass::H,
    ];
    ALL.into_iter().find(|c| gd_n0 < 2.0 * c.gd_n0()).unwrap_or(RoadClass::H)
}

/// The one-third-octave PSD and ISO 8608 fits of elevations `y` (m) sampled every `dx` m
/// (module docs). Welch segments are the largest power of two of at most half the
/// profile (Hann, 50 % overlap, at least 3 averages): the bands then average the bins, many at
/// high n, one or two at the lowest.
///
/// # Errors
/// [`RoadError::Invalid`] for dx not > 0; [`RoadError::Band`] when the profile resolves fewer
/// than three bands of ISO 8608's band (too short, or too coarsely sampled).
pub fn psd_fit(y: &[f64], dx: f64) -> Result<PsdFit> {
    crate::positive("dx", dx, "m")?;
    let mut segment = 8usize;
    while segment * 2 <= y.len() / 2 {
        segment *= 2;
    }
    if y.len() < 32 {
        return Err(RoadError::Band(format!(
            "a profile of {} samples is too short for a PSD: at least 32",
            y.len()
        )));
    }
    let (n, g) = welch(y, dx, segment)?;
    let resolution = 1.0 / (segment as f64 * dx);
    // one-third-octave bands centred on 2^(k/3) cycles/m, whose edges meet ISO 8608's band
    // (0.011 = 2^-6.5 and 2.83 = 2^1.5); a band counts when the estimate resolves it (its lower
    // edge at least two bins above zero, a bin inside it) and it lies below Nyquist/2
    let mut bands = vec![];
    for k in -24..=12 {
        let centre = 2f64.powf(k as f64 / 3.0);
        let (lo, hi) = (centre * 2f64.powf(-1.0 / 6.0), centre * 2f64.powf(1.0 / 6.0));
        let bins: Vec<f64> =
            n.iter().zip(&g).filter(|(f, _)| **f >= lo && **f < hi).map(|(_, v)| *v).collect();
        if lo < 2.0 * resolution || hi > 0.25 / dx || bins.is_empty() {
            continue;
        }
        bands.push((centre, bins.iter().sum::<f64>() / bins.len() as f64));
    }
    // the bands wholly inside ISO 8608's band
    let third = 2f64.powf(1.0 / 6.0);
    let fit: Vec<(f64, f64)> = bands
        .iter()
        .filter(|(c, v)| c / third >= BAND.0 * 0.995 && c * third <= BAND.1 * 1.005 && *v > 0.0)
        .map(|(c, v)| ((c / N0).log10(), v.log10()))
        .collect();
    if fit.len() < 3 {
        return Err(RoadError::Band(format!(
            "the profile resolves {} one-third-octave bands of ISO 8608's {}–{} cycles/m: at least 3 (a longer or finer profile)",
            fit.len(),
            BAND.0,
            BAND.1
        )));
    }
    let m = fit.len() as f64;
    let (sx, sy) = fit.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + x, b + y));
    let (mx, my) = (sx / m, sy / m);
    let sxx: f64 = fit.iter().map(|(x, _)| (x - mx) * (x - mx)).sum();
    let sxy: f64 = fit.iter().map(|(x, y)| (x - mx) * (y - my)).sum();
    let slope = sxy / sxx;
    let intercept = my - slope * mx;
    // w = 2: the intercept is the mean of log G + 2·log(n/n0)
    let w2 = fit.iter().map(|(x, y)| y + 2.0 * x).sum::<f64>() / m;
    let gd_n0_w2 = 10f64.powf(w2);
    let (first, last) = (10f64.powf(fit[0].0) * N0, 10f64.powf(fit[fit.len() - 1].0) * N0);
    Ok(PsdFit {
        n: bands.iter().map(|b| b.0).collect(),
        gd: bands.iter().map(|b| b.1).collect(),
        fitted_band: [first, last],
        gd_n0: 10f64.powf(intercept),
        waviness: -slope,
        gd_n0_w2,
        class: class_of(gd_n0_w2).name(),
    })
}

#[cfg(test)]
mod tests {
    #![allow(clippy::float_cmp, clippy::needless_range_loop)] // matrices read best by index
    use super::*;

    #[test]
    fn the_transition_is_the_exponential_of_a() {
        // e^{A·0} = I, and e^{A dt} for two half steps is one full step
        let (st0, pr0) = transition(0.0);
        for i in 0..4 {
            for j in 0..4 {
                assert_eq!(st0[i][j], if i == j { 1.0 } else { 0.0 });
            }
            assert_eq!(pr0[i], 0.0);
        }
        let (h, _) = transition(0.001);
        let (f, _) = transition(0.002);
        for i in 0..4 {
            for j in 0..4 {
                let hh: f64 = (0..4).map(|k| h[i][k] * h[k][j]).sum();
                assert!((hh - f[i][j]).abs() < 1e-14, "{i}{j}");
            }
        }
        // a constant slope input settles at that slope for both masses: PR summed over a long
        // time maps a unit slope to z_s = z_u = 1 (static gain of the quarter car)
        let (st, pr) = transition(0.01);
        let mut z = [0.0; 4];
        for _ in 0..20_000 {
            let mut n = [0.0; 4];
            for r in 0..4 {
                n[r] = (0..4).map(|c| st[r][c] * z[c]).sum::<f64>() + pr[r];
            }
            z = n;
        }
        assert!((z[0] - 1.0).abs() < 1e-9 && (z[2] - 1.0).abs() < 1e-9, "{z:?}");
    }

    #[test]
    fn a_flat_or_tilted_profile_has_no_roughness() {
        let flat = vec![0.0; 1000];
        assert_eq!(iri(&flat, 0.1).unwrap(), 0.0);
        // a constant grade: the Golden Car starts on it and never moves relative to it
        let ramp: Vec<f64> = (0..2000).map(|i| 0.03 * i as f64 * 0.05).collect();
        assert!(iri(&ramp, 0.05).unwrap() < 1e-9);
        assert!(iri(&flat[..100], 0.1).unwrap_err().to_string().contains("11 m"));
    }

    #[test]
    fn classes_follow_the_iso_8608_limits() {
        // fixtures/reference/iso8608-road-classes.md: C is 128e-6 to 512e-6 m³
        assert_eq!(class_of(256e-6), RoadClass::C);
        assert_eq!(class_of(511e-6), RoadClass::C);
        assert_eq!(class_of(513e-6), RoadClass::D);
        assert_eq!(class_of(1e-9), RoadClass::A);
        assert_eq!(class_of(1.0), RoadClass::H);
    }
}
