//! The roughness of profiles whose answer is known: a sine (the Golden Car's frequency
//! response, written here) and generated ISO 8608 roads.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use num_complex::Complex64 as C64;
use ride_road::profile::generate;
use ride_road::roughness::{C, IRI_BASE, IRI_SPEED, K1, K2, MU, iri, psd_fit};
use ride_road::spectrum::{Iso8608, RoadClass};
use std::f64::consts::PI;

/// The IRI (m/km) of an endless sine of amplitude `a` (m) and wavelength `lambda` (m): the
/// Golden Car's steady response to the smoothed slope, rectified and averaged. Per unit sprung
/// mass, (z_s − z_u)/u = K1·ω²/det with det = (K2 + jωC − ω²)(K1 + K2 + jωC − μω²) − (K2 + jωC)²;
/// the slope's amplitude is a·2π/λ, times the 250 mm moving average's |sin(πb/λ)/(πb/λ)|; the
/// mean of |sin| is 2/π.
fn sine_iri(a: f64, lambda: f64) -> f64 {
    let w = 2.0 * PI * IRI_SPEED / lambda;
    let j = C64::new(0.0, w);
    let s = j * C + K2;
    let det = (s - w * w) * (s + K1 - MU * w * w) - s * s;
    let gain = K1 * w * w / det.norm();
    let x = PI * IRI_BASE / lambda;
    let slope = a * 2.0 * PI / lambda * (x.sin() / x).abs();
    1000.0 * 2.0 / PI * gain * slope
}

#[test]
fn the_iri_of_a_sine_is_the_golden_cars_response() {
    let dx = 0.025;
    for lambda in [1.0, 2.5, 5.0, 12.0, 30.0] {
        let y: Vec<f64> =
            (0..200_000).map(|i| 0.005 * (2.0 * PI * i as f64 * dx / lambda).sin()).collect();
        let (got, want) = (iri(&y, dx).unwrap(), sine_iri(0.005, lambda));
        assert!((got / want - 1.0).abs() < 0.005, "λ = {lambda} m: {got} against {want} m/km");
    }
}

#[test]
fn a_generated_class_c_road_is_classified_c() {
    // 2 km of class C (G_d(n0) = 256e-6 m³, w = 2) every 5 cm
    let road = Iso8608::class(RoadClass::C);
    for seed in [1, 2, 3] {
        let y = generate(&road, 2000.0, 0.05, seed).unwrap();
        let fit = psd_fit(&y, 0.05).unwrap();
        assert_eq!(fit.class, "C", "seed {seed}: {fit:?}");
        assert!((fit.gd_n0_w2 / 256e-6 - 1.0).abs() < 0.10, "seed {seed}: {}", fit.gd_n0_w2);
        assert!((fit.waviness - 2.0).abs() < 0.1, "seed {seed}: w = {}", fit.waviness);
        assert!((fit.gd_n0 / 256e-6 - 1.0).abs() < 0.15, "seed {seed}: {}", fit.gd_n0);
    }
    // one class rougher is D; a short profile is refused with the band it lacks
    let d = generate(&Iso8608::class(RoadClass::D), 2000.0, 0.05, 4).unwrap();
    assert_eq!(psd_fit(&d, 0.05).unwrap().class, "D");
    assert!(psd_fit(&d[..40], 0.05).unwrap_err().to_string().contains("band"));
}

/// The expected IRI (m/km) of a Gaussian ISO 8608 road with waviness 2 (a white slope, PSD
/// (2π·n0)²·G_d(n0)) over 0.011–2.83 cycles/m: the mean of a rectified Gaussian rate is
/// √(2/π)·σ, σ² = ∫ |H(n)|²·|MA(n)|²·G_slope dn (trapezoidal, 2·10⁵ points).
fn random_iri(gd_n0: f64) -> f64 {
    let g_slope = (2.0 * PI * 0.1).powi(2) * gd_n0;
    let (lo, hi, m) = (0.011, 2.83, 200_000);
    let h = (hi - lo) / m as f64;
    let f = |n: f64| {
        // |rate/slope| of a sine of wavelength 1/n, without its 2/π and amplitude factors
        let r = sine_iri(1.0, 1.0 / n) / (1000.0 * 2.0 / PI * 2.0 * PI * n);
        r * r * g_slope
    };
    let var: f64 = (0..=m)
        .map(|i| f(lo + i as f64 * h) * if i == 0 || i == m { 0.5 } else { 1.0 })
        .sum::<f64>()
        * h;
    1000.0 * (2.0 / PI).sqrt() * var.sqrt()
}

#[test]
fn the_iri_of_a_random_road_is_its_spectral_expectation() {
    let want = random_iri(256e-6);
    for seed in [9, 10] {
        let c = generate(&Iso8608::class(RoadClass::C), 2000.0, 0.05, seed).unwrap();
        let got = iri(&c, 0.05).unwrap();
        assert!((got / want - 1.0).abs() < 0.03, "seed {seed}: {got} against {want} m/km");
        // the IRI is linear in the profile: class D (4 × G_d) doubles it
        let d: Vec<f64> = c.iter().map(|v| 2.0 * v).collect();
        assert!((iri(&d, 0.05).unwrap() / got - 2.0).abs() < 1e-9);
    }
}

#[test]
fn a_coherent_pair_has_the_isotropic_coherence() {
    use ride_road::coherence::{isotropic, welch_coherence};
    use ride_road::profile::generate_pair;
    // 30 km of class C every 5 cm, tracks 1.5 m apart; Welch over 4096 samples (292
    // averages), then averaged in one-third-octave bands of 0.02–2.5 cycles/m, as is the model
    let road = Iso8608::class(RoadClass::C);
    let (l, r) = generate_pair(&road, 30_000.0, 0.05, 5, |n| isotropic(n, 1.5)).unwrap();
    let (n, c) = welch_coherence(&l, &r, 0.05, 4096).unwrap();
    let mut checked = 0;
    for k in -17..=3 {
        let centre = 2f64.powf(k as f64 / 3.0);
        let (lo, hi) = (centre * 2f64.powf(-1.0 / 6.0), centre * 2f64.powf(1.0 / 6.0));
        let bins: Vec<(f64, f64)> = n
            .iter()
            .zip(&c)
            .filter(|(n, _)| **n >= lo && **n < hi)
            .map(|(n, c)| (*n, *c))
            .collect();
        let m = bins.len() as f64;
        let got = bins.iter().map(|b| b.1).sum::<f64>() / m;
        let want = bins.iter().map(|b| isotropic(b.0, 1.5).powi(2)).sum::<f64>() / m;
        assert!((got - want).abs() < 0.05, "{centre} cycles/m: {got} against {want}");
        checked += 1;
    }
    assert_eq!(checked, 21);
    // both tracks keep the road's PSD: the same class
    let (fl, fr) = (psd_fit(&l, 0.05).unwrap(), psd_fit(&r, 0.05).unwrap());
    assert!(fl.class == "C" && fr.class == "C", "{fl:?} {fr:?}");
}
