//! Time- or space-domain road profiles and their spectra.

use crate::spectrum::Iso8608;
use crate::{Result, RoadError, positive};
use num_complex::Complex64 as C64;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rustfft::FftPlanner;
use std::f64::consts::PI;

/// A profile z(x) of a road of length `length` m sampled every `dx` m, as a sum of harmonics at
/// n_k = k/L with amplitudes √(2·P_k) and phases uniform on [0, 2π) from a ChaCha8 RNG seeded
/// with `seed`. P_k is the road's power in the harmonic's bin, ∫ G_d(n) dn over
/// [n_k − Δn/2, n_k + Δn/2] ∩ the band ([`Iso8608::band_power`]), so that every profile's
/// variance is the band's ISO integral at any length: the point value G_d(n_k)·Δn over-weights
/// the band's lowest harmonic, which on a 1000 m class C road added 4.7 % to the variance.
/// Computed by one inverse FFT; periodic over L. It is [`generate_track`]'s track 0.
///
/// # Errors
/// [`RoadError::Invalid`] for a non-positive length or step, or a step above the band's Nyquist
/// spacing 1/(2·n_max).
pub fn generate(road: &Iso8608, length: f64, dx: f64, seed: u64) -> Result<Vec<f64>> {
    generate_track(road, length, dx, seed, 0)
}

/// As [`generate`], with the phases from stream `track` of the ChaCha8 generator seeded with
/// `seed`: each (seed, track) pair has a stream of its own, so that no track of one seed is a
/// track of another (a right track drawn as `seed + 1` would be the next seed's left track).
///
/// # Errors
/// As [`generate`].
pub fn generate_track(
    road: &Iso8608,
    length: f64,
    dx: f64,
    seed: u64,
    track: u64,
) -> Result<Vec<f64>> {
    check_grid(road, length, dx)?;
    let (mut spec, _) = harmonics(road, length, dx, seed, track);
    FftPlanner::new().plan_fft_inverse(spec.len()).process(&mut spec);
    Ok(spec.iter().map(|z| z.re).collect())
}

/// Checks the length and step of a generated profile.
fn check_grid(road: &Iso8608, length: f64, dx: f64) -> Result<()> {
    positive("length", length, "m")?;
    positive("dx", dx, "m")?;
    if dx > 0.5 / road.n_max {
        return Err(RoadError::Invalid {
            name: "dx".into(),
            value: dx,
            expected: format!(
                "≤ {} m (half the shortest wavelength of the band)",
                0.5 / road.n_max
            ),
        });
    }
    Ok(())
}

/// The harmonics of [`generate_track`] (the spectrum its inverse FFT takes) and their spacing Δn.
fn harmonics(road: &Iso8608, length: f64, dx: f64, seed: u64, track: u64) -> (Vec<C64>, f64) {
    let n = (length / dx).round() as usize;
    let dn = 1.0 / (n as f64 * dx);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(track);
    let mut spec = vec![C64::new(0.0, 0.0); n];
    for (k, s) in spec.iter_mut().enumerate().take(n / 2).skip(1) {
        let nk = k as f64 * dn;
        let phase = 2.0 * PI * rng.random::<f64>();
        let amp = (2.0 * road.band_power(nk - 0.5 * dn, nk + 0.5 * dn)).sqrt();
        *s = C64::from_polar(amp, phase);
    }
    (spec, dn)
}

/// Two tracks of a random road whose correlation coefficient at spatial frequency n is
/// `rho(n)` (in [0, 1]): the left track is [`generate`] with `seed`, and each harmonic of the
/// right one is ρ·(the left's) + √(1 − ρ²)·(that of [`generate_track`]'s track 1 of `seed`), so
/// both have the road's PSD and their cross-spectrum is ρ(n)·G_d(n).
///
/// # Errors
/// As [`generate`].
pub fn generate_pair(
    road: &Iso8608,
    length: f64,
    dx: f64,
    seed: u64,
    rho: impl Fn(f64) -> f64,
) -> Result<(Vec<f64>, Vec<f64>)> {
    check_grid(road, length, dx)?;
    let (mut left, dn) = harmonics(road, length, dx, seed, 0);
    let (other, _) = harmonics(road, length, dx, seed, 1);
    let mut right: Vec<C64> = left
        .iter()
        .zip(&other)
        .enumerate()
        .map(|(k, (l, o))| {
            // a model's ρ lies in [0, 1]; the clamp only keeps its rounding from making
            // √(1 − ρ²) NaN
            let r = rho(k as f64 * dn).clamp(0.0, 1.0);
            l * r + o * (1.0 - r * r).sqrt()
        })
        .collect();
    let fft = FftPlanner::new().plan_fft_inverse(left.len());
    fft.process(&mut left);
    fft.process(&mut right);
    Ok((left.iter().map(|z| z.re).collect(), right.iter().map(|z| z.re).collect()))
}

/// One-sided PSD of a sampled signal by Welch's method: Hann windows of `segment` samples with
/// 50 % overlap, averaged. Returns (frequencies, PSD) with the frequency in cycles per unit of
/// `dx` (cycles/m for a profile sampled every dx m, Hz for a time series sampled every dt s) and
/// the PSD in units²·(unit of dx).
///
/// # Errors
/// [`RoadError::Invalid`] if the segment is shorter than 8 samples or longer than the signal, or
/// dx ≤ 0.
pub fn welch(x: &[f64], dx: f64, segment: usize) -> Result<(Vec<f64>, Vec<f64>)> {
    positive("dx", dx, "m")?;
    if segment < 8 || segment > x.len() {
        return Err(RoadError::Invalid {
            name: "segment".into(),
            value: segment as f64,
            expected: format!("8 to {} samples", x.len()),
        });
    }
    let w: Vec<f64> =
        (0..segment).map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / segment as f64).cos()).collect();
    let u: f64 = w.iter().map(|v| v * v).sum();
    let fft = FftPlanner::new().plan_fft_forward(segment);
    let step = segment / 2;
    let mut acc = vec![0.0; segment / 2 + 1];
    let mut count = 0;
    let mut buf = vec![C64::new(0.0, 0.0); segment];
    let mut start = 0;
    while start + segment <= x.len() {
        let seg = &x[start..start + segment];
        let mean = seg.iter().sum::<f64>() / segment as f64;
        for (b, (v, wi)) in buf.iter_mut().zip(seg.iter().zip(&w)) {
            *b = C64::new((v - mean) * wi, 0.0);
        }
        fft.process(&mut buf);
        for (k, a) in acc.iter_mut().enumerate() {
            *a += buf[k].norm_sqr();
        }
        count += 1;
        start += step;
    }
    let scale = dx / (u * count as f64);
    let freqs: Vec<f64> = (0..acc.len()).map(|k| k as f64 / (segment as f64 * dx)).collect();
    let psd: Vec<f64> = acc
        .iter()
        .enumerate()
        .map(|(k, a)| {
            let one_sided = if k == 0 || 2 * k == segment { 1.0 } else { 2.0 };
            one_sided * a * scale
        })
        .collect();
    Ok((freqs, psd))
}
