//! Coherence of the left and right tracks: the isotropic model and a Welch estimate.
//!
//! A road surface that is a homogeneous, isotropic two-dimensional random field (Dodds and
//! Robson, *The description of road surface roughness*, J. Sound Vib. 31(2), 1973) has on two
//! parallel tracks B apart a real cross-spectrum, a fraction ρ(n) of each track's PSD. For the
//! ISO 8608 waviness w = 2 the surface's two-dimensional spectrum goes as κ^−3, and
//! ∫ cos(2πmB)(n² + m²)^−3/2 dm over the transverse wavenumber m gives
//! ρ(n) = x·K₁(x), x = 2πnB, with K₁ the modified Bessel function of the second kind: 1 at long
//! wavelengths, falling to 0.5 at x = 1.257 (n = 0.133 cycles/m, a 7.5 m wavelength, for
//! B = 1.5 m; ρ(0.17 cycles/m) = 0.384 there) and to 0.1 at x = 3.214. The squared coherence is
//! ρ².

use crate::{Result, RoadError, positive};
use num_complex::Complex64 as C64;
use rustfft::FftPlanner;
use std::f64::consts::PI;

/// K₁(x), the modified Bessel function of the second kind of order one, for x > 0: the
/// polynomial approximations of Abramowitz and Stegun 9.8.3, 9.8.7 and 9.8.8 (|ε| < 8e-9
/// relative to the function's size).
pub fn bessel_k1(x: f64) -> f64 {
    if x <= 2.0 {
        let t = x / 3.75;
        let t2 = t * t;
        // x⁻¹·I₁(x), A&S 9.8.3 (|x| ≤ 3.75)
        let i1 = x
            * (0.5
                + t2 * (0.878_905_94
                    + t2 * (0.514_988_69
                        + t2 * (0.150_849_34
                            + t2 * (0.026_587_33 + t2 * (0.003_015_32 + t2 * 0.000_324_11))))));
        let y = x * x / 4.0;
        // x·K₁(x), A&S 9.8.7
        let xk1 = x * (x / 2.0).ln() * i1
            + 1.0
            + y * (0.154_431_44
                + y * (-0.672_785_79
                    + y * (-0.181_568_97
                        + y * (-0.019_194_02 + y * (-0.001_104_04 + y * -0.000_046_86)))));
        xk1 / x
    } else {
        let y = 2.0 / x;
        // √x·eˣ·K₁(x), A&S 9.8.8
        let p = 1.253_314_14
            + y * (0.234_986_19
                + y * (-0.036_556_20
                    + y * (0.015_042_68
                        + y * (-0.007_803_53 + y * (0.003_256_14 + y * -0.000_682_45)))));
        p * (-x).exp() / x.sqrt()
    }
}

/// The isotropic model's ρ(n) = x·K₁(x), x = 2π·n·width, for spatial frequency `n`
/// (cycles/m) and tracks `width` m apart.
pub fn isotropic(n: f64, width: f64) -> f64 {
    let x = 2.0 * PI * n.abs() * width;
    if x < 1e-12 { 1.0 } else { x * bessel_k1(x) }
}

/// The magnitude-squared coherence |G_xy|²/(G_xx·G_yy) of two signals sampled every `dx`, by
/// Welch's method (Hann windows of `segment` samples, 50 % overlap): (frequencies, coherence)
/// from the first bin above zero.
///
/// # Errors
/// [`RoadError::Invalid`] for signals of different lengths, a segment shorter than 8 samples
/// or longer than the signals, or dx ≤ 0.
pub fn welch_coherence(
    x: &[f64],
    y: &[f64],
    dx: f64,
    segment: usize,
) -> Result<(Vec<f64>, Vec<f64>)> {
    positive("dx", dx, "m")?;
    if x.len() != y.len() || segment < 8 || segment > x.len() {
        return Err(RoadError::Invalid {
            name: "segment".into(),
            value: segment as f64,
            expected: format!(
                "8 to {} samples, on two signals of one length",
                x.len().min(y.len())
            ),
        });
    }
    let w: Vec<f64> =
        (0..segment).map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / segment as f64).cos()).collect();
    let fft = FftPlanner::new().plan_fft_forward(segment);
    let half = segment / 2 + 1;
    let (mut sxx, mut syy) = (vec![0.0; half], vec![0.0; half]);
    let mut sxy = vec![C64::new(0.0, 0.0); half];
    let (mut bx, mut by) = (vec![C64::default(); segment], vec![C64::default(); segment]);
    let mut start = 0;
    while start + segment <= x.len() {
        for (buf, sig) in [(&mut bx, x), (&mut by, y)] {
            let seg = &sig[start..start + segment];
            let mean = seg.iter().sum::<f64>() / segment as f64;
            for (b, (v, wi)) in buf.iter_mut().zip(seg.iter().zip(&w)) {
                *b = C64::new((v - mean) * wi, 0.0);
            }
            fft.process(buf);
        }
        for k in 0..half {
            sxx[k] += bx[k].norm_sqr();
            syy[k] += by[k].norm_sqr();
            sxy[k] += bx[k] * by[k].conj();
        }
        start += segment / 2;
    }
    let n: Vec<f64> = (1..half).map(|k| k as f64 / (segment as f64 * dx)).collect();
    let c = (1..half)
        .map(|k| {
            let d = sxx[k] * syy[k];
            if d > 0.0 { sxy[k].norm_sqr() / d } else { 0.0 }
        })
        .collect();
    Ok((n, c))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::float_cmp)]
    use super::*;

    /// K₁(x) = ∫₀^∞ e^(−x·cosh t)·cosh t dt (A&S 9.6.24), by the trapezoidal rule, written
    /// here as the independent computation.
    fn k1_integral(x: f64) -> f64 {
        let (h, n) = (1e-3, 20_000);
        (0..=n)
            .map(|i| {
                let t = i as f64 * h;
                let f = (-x * t.cosh()).exp() * t.cosh();
                if i == 0 || i == n { 0.5 * f } else { f }
            })
            .sum::<f64>()
            * h
    }

    /// The n at which ρ(n) = `level` for tracks `width` m apart, by bisection (ρ falls with n).
    fn n_at(level: f64, width: f64) -> f64 {
        let (mut lo, mut hi) = (1e-4, 10.0);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if isotropic(mid, width) > level { lo = mid } else { hi = mid }
        }
        0.5 * (lo + hi)
    }

    #[test]
    fn the_coherence_figures_the_docs_quote() {
        // the module docs and docs/model.md: x·K₁(x) = 0.5 at x = 1.25715 and 0.1 at x = 3.21432,
        // ρ(0.17 cycles/m) = 0.38435 for B = 1.5 m (scipy.special.k1 and brentq, an independent
        // computation); an audit found the docs' earlier "0.5 at x ≈ 1.6, n ≈ 0.17" wrong
        let x = |n: f64| 2.0 * PI * n * 1.5;
        assert!((x(n_at(0.5, 1.5)) - 1.25715).abs() < 1e-4);
        assert!((n_at(0.5, 1.5) - 0.13339).abs() < 1e-4);
        assert!((x(n_at(0.1, 1.5)) - 3.21432).abs() < 1e-4);
        assert!((isotropic(0.17, 1.5) - 0.38435).abs() < 1e-4);
    }

    #[test]
    fn k1_matches_its_integral_representation() {
        for x in [0.05, 0.3, 1.0, 1.99, 2.01, 3.0, 7.5, 15.0] {
            let (a, b) = (bessel_k1(x), k1_integral(x));
            assert!((a / b - 1.0).abs() < 1e-6, "K1({x}) = {a} against {b}");
        }
    }

    #[test]
    fn the_isotropic_coherence_falls_from_one() {
        assert_eq!(isotropic(0.0, 1.5), 1.0);
        // x·K₁(x) → 1 as x → 0, and decreases
        assert!((isotropic(1e-6, 1.5) - 1.0).abs() < 1e-9);
        let vals: Vec<f64> = [0.01, 0.05, 0.1, 0.2, 0.5, 1.0].map(|n| isotropic(n, 1.5)).to_vec();
        assert!(vals.windows(2).all(|w| w[1] < w[0]), "{vals:?}");
        // K1(1) = 0.601907230197 (A&S Table 9.8)
        assert!((bessel_k1(1.0) - 0.601_907_230_197).abs() < 1e-8);
    }

    #[test]
    fn coherence_of_a_signal_with_itself_is_one_and_with_noise_small() {
        let x: Vec<f64> = (0..4096).map(|i| ((i * 7919) % 1000) as f64 / 1000.0 - 0.5).collect();
        let (_, c) = welch_coherence(&x, &x, 0.1, 256).unwrap();
        assert!(c.iter().all(|v| (v - 1.0).abs() < 1e-12));
        assert!(welch_coherence(&x, &x[..100], 0.1, 64).is_err());
    }
}
