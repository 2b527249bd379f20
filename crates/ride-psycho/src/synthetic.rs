//! The synthetic in-situ ratings of `fixtures/stevens/`, **synthetic data**.
//!
//! Ibicek and Thite (2012, 2014) published discomfort curves, not ratings (docs/model.md reading R15), so
//! the toolkit ships a synthetic data set made from the statistics the paper reports:
//!
//! - exponents χ(f) = mean + sd·z(f) over the 29 frequencies, with the paper's means 0.51
//!   (heave), 0.47 (pitch), 0.57 (roll) and standard deviations 0.05, 0.02, 0.03 *exactly* over
//!   the grid: z is the shape sin³(2π(f − 1)/14) standardised on the grid (mean 0, sample sd 1).
//!   Cubing the sine widens the extremes for a given sd, so heave spans 0.42–0.60; the paper's
//!   0.39–0.61 would need sharper spikes than a smooth shape has;
//! - constants below 10: heave p = 0.5 + 3·|Wk(f)| (the ISO 2631-1 Wk shape, largest at 4–8 Hz),
//!   pitch p = 2 + exp(−(ln(f/3)/0.5)²), roll p = 3 + 3·exp(−(f − 1)/3) (highest at low
//!   frequency);
//! - frequencies 1–15 Hz in 0.5 Hz steps; 7 acceleration levels (r.m.s., m/s²) per frequency,
//!   chosen so that the true DCI runs from 1.2 to 4.8; 8 simulated subjects, each with a personal
//!   scale factor exp(N(0, 0.08²)), and a rating noise exp(N(0, 0.06²)) on every rating.
//!
//! The generator is deterministic: ChaCha8 seeded with [`SEED`], normals by Box–Muller.

use crate::iso2631::Weighting;
use crate::stevens::Motion;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The seed of the committed fixture.
pub const SEED: u64 = 20_140_801;

/// Number of simulated subjects.
pub const SUBJECTS: usize = 8;

/// Acceleration levels per frequency.
pub const LEVELS: usize = 7;

/// The frequencies of the data set, Hz: 1–15 in 0.5 steps.
pub fn frequencies() -> Vec<f64> {
    (0..=28).map(|i| 1.0 + 0.5 * i as f64).collect()
}

/// The unstandardised shape of χ(f): sin³ over one period across 1–15 Hz.
fn raw_shape(f: f64) -> f64 {
    (2.0 * std::f64::consts::PI * (f - 1.0) / 14.0).sin().powi(3)
}

/// The shape of χ(f), standardised over [`frequencies`]: mean 0, sample sd 1 (n − 1).
pub fn shape(f: f64) -> f64 {
    let v: Vec<f64> = frequencies().into_iter().map(raw_shape).collect();
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let sd = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    (raw_shape(f) - mean) / sd
}

/// The paper's mean and standard deviation over frequency of χ (section 3.1).
pub fn paper_chi_stats(m: Motion) -> (f64, f64) {
    match m {
        Motion::Heave => (0.51, 0.05),
        Motion::Pitch => (0.47, 0.02),
        Motion::Roll => (0.57, 0.03),
    }
}

/// The true exponent χ(f) of the generator.
pub fn true_chi(m: Motion, f: f64) -> f64 {
    let (mean, sd) = paper_chi_stats(m);
    mean + sd * shape(f)
}

/// The true constant p(f) of the generator.
pub fn true_p(m: Motion, f: f64) -> f64 {
    match m {
        Motion::Heave => 0.5 + 3.0 * Weighting::Wk.magnitude(f),
        Motion::Pitch => 2.0 + (-((f / 3.0).ln() / 0.5).powi(2)).exp(),
        Motion::Roll => 3.0 + 3.0 * (-(f - 1.0) / 3.0).exp(),
    }
}

fn normal(rng: &mut ChaCha8Rng) -> f64 {
    // Box–Muller; 1 − u keeps the logarithm finite
    let u1: f64 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

/// The synthetic ratings CSV: `subject,motion,freq_hz,accel,dci,stimulus`, accelerations r.m.s.
/// in m/s².
pub fn ratings_csv(seed: u64) -> String {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let scale: Vec<f64> = (0..SUBJECTS).map(|_| (0.08 * normal(&mut rng)).exp()).collect();
    let mut s = String::from("subject,motion,freq_hz,accel,dci,stimulus\n");
    for m in Motion::ALL {
        for f in frequencies() {
            let (p, chi) = (true_p(m, f), true_chi(m, f));
            for (subject, k) in scale.iter().enumerate() {
                for l in 0..LEVELS {
                    let target = 1.2 + 3.6 * l as f64 / (LEVELS - 1) as f64;
                    let a = (target / p).powf(1.0 / chi);
                    let dci = k * p * a.powf(chi) * (0.06 * normal(&mut rng)).exp();
                    s.push_str(&format!(
                        "s{:02},{m},{f},{:.6},{:.4},rms\n",
                        subject + 1,
                        sig(a, 6),
                        dci
                    ));
                }
            }
        }
    }
    s
}

fn sig(v: f64, digits: i32) -> f64 {
    let e = v.abs().log10().floor() as i32;
    let q = 10f64.powi(digits - 1 - e);
    (v * q).round() / q
}
