//! ISO 2631-1 weightings against ISO 8041-1 Annex B, their asymptotes, and the metrics against
//! closed forms.

use ride_psycho::iso2631::*;
use std::f64::consts::PI;

#[test]
fn wk_wd_we_match_iso_8041_annex_b_to_1e_3() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/reference/iso8041-annexB-wk-wd-we.csv"
    );
    let text = std::fs::read_to_string(path).unwrap();
    let mut rows = 0;
    for line in text.lines().skip(1) {
        let c: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
        // exact band centre 10^(n/10), not the rounded one in column 2
        let f = 10f64.powf(c[0] / 10.0);
        for (w, expected) in [(Weighting::Wk, c[3]), (Weighting::Wd, c[4]), (Weighting::We, c[5])] {
            let m = w.magnitude(f);
            assert!(
                (m - expected).abs() <= 1e-3 * expected,
                "{} at {f} Hz: {m} vs {expected}",
                w.name()
            );
        }
        rows += 1;
    }
    assert_eq!(rows, 31);
}

#[test]
fn band_limits_have_their_asymptotes() {
    for w in Weighting::ALL {
        let p = w.parameters();
        // high-pass: |H| → (f/f1)² well below f1; low-pass: |H| → (f2/f)² well above f2
        let lo = p.f1 / 1000.0;
        let hp_lp = w.band_limit(lo).norm();
        assert!((hp_lp / (lo / p.f1).powi(2) - 1.0).abs() < 1e-5, "{} low asymptote", w.name());
        let hi = p.f2 * 1000.0;
        let b = w.band_limit(hi).norm();
        assert!((b / (p.f2 / hi).powi(2) - 1.0).abs() < 1e-5, "{} high asymptote", w.name());
        // in the pass band (geometric middle of f1 and f2) both stages are near 1
        let mid = (p.f1 * p.f2).sqrt();
        if p.f2 / p.f1 > 100.0 {
            assert!((w.band_limit(mid).norm() - 1.0).abs() < 1e-3, "{} pass band", w.name());
        }
    }
}

#[test]
fn transition_and_step_have_their_asymptotes() {
    // Wk mid band: the upward step goes from (f5/f6)² = 0.5005 below to 1 above
    let p = Weighting::Wk.parameters();
    let ratio = Weighting::Wk.magnitude(0.8) / Weighting::Wk.band_limit(0.8).norm();
    assert!((ratio - (p.f5 / p.f6).powi(2)).abs() < 0.02, "{ratio}");
    // Wd above f4: acceleration-velocity transition, |W| ~ f3·... falls as 1/f
    let r = Weighting::Wd.magnitude(40.0) / Weighting::Wd.magnitude(20.0);
    assert!((r - 0.5).abs() < 0.03, "{r}");
    // Wj has no transition: flat above the step, about K
    assert!((Weighting::Wj.magnitude(30.0) - 1.0).abs() < 0.05);
    // Wb gain
    assert!((Weighting::Wb.parameters().k - 1.024).abs() < 1e-12);
}

#[test]
fn weighted_rms_of_white_psd_is_the_integral() {
    // unweighted: √(S·(f1 − f0)) in closed form
    let freqs: Vec<f64> = (0..=1000).map(|i| 1.0 + 0.079 * i as f64).collect();
    let psd = vec![0.01; freqs.len()];
    let a = weighted_rms_from_psd(None, &freqs, &psd).unwrap();
    assert!((a - (0.01f64 * 79.0).sqrt()).abs() < 1e-12);
    // weighted by Wk: against a fine independent midpoint sum
    let aw = weighted_rms_from_psd(Some(Weighting::Wk), &freqs, &psd).unwrap();
    let mut s = 0.0;
    for i in 0..79_000 {
        let f = 1.0 + 0.001 * (i as f64 + 0.5);
        s += Weighting::Wk.magnitude(f).powi(2) * 0.01 * 0.001;
    }
    assert!((aw - s.sqrt()).abs() < 1e-4 * aw);
    assert!(weighted_rms_from_psd(None, &[1.0, 1.0], &[1.0, 1.0]).is_err());
    assert!(weighted_rms_from_psd(None, &[1.0, 2.0], &[1.0, f64::NAN]).is_err());
}

#[test]
fn band_values_and_total_value() {
    let a = weighted_rms_from_bands(Weighting::Wk, &[5.0, 10.0], &[1.0, 1.0]).unwrap();
    let e = (Weighting::Wk.magnitude(5.0).powi(2) + Weighting::Wk.magnitude(10.0).powi(2)).sqrt();
    assert!((a - e).abs() < 1e-15);
    // ISO 2631-1 comfort: k = 1.4 on x and y for health, 1 for comfort
    let v = vibration_total_value(&[(1.4, 0.3), (1.4, 0.4), (1.0, 1.2)]).unwrap();
    assert!((v - (0.42f64.powi(2) + 0.56f64.powi(2) + 1.44).sqrt()).abs() < 1e-12);
}

#[test]
fn vdv_and_crest_factor_of_a_sine() {
    // a sine of amplitude A over T: ∫a⁴ = 3A⁴T/8, crest factor √2 (closed forms)
    let (amp, fs, t) = (2.0, 1000.0, 10.0);
    let x: Vec<f64> =
        (0..(fs * t) as usize).map(|i| amp * (2.0 * PI * 5.0 * i as f64 / fs).sin()).collect();
    let v = vdv(&x, 1.0 / fs).unwrap();
    assert!((v - (3.0 * amp.powi(4) * t / 8.0).powf(0.25)).abs() < 1e-6);
    assert!((crest_factor(&x).unwrap() - 2f64.sqrt()).abs() < 1e-6);
    assert!(crest_factor(&[0.0, 0.0]).is_err());
}

#[test]
fn time_domain_weighting_matches_the_magnitude() {
    let fs = 2000.0;
    for f in [1.0, 5.0, 16.0, 40.0] {
        let x: Vec<f64> =
            (0..(fs * 40.0) as usize).map(|i| (2.0 * PI * f * i as f64 / fs).sin()).collect();
        let y = weight_time_series(Weighting::Wk, &x, fs).unwrap();
        // r.m.s. over the last 10 s, after the transient
        let tail = &y[y.len() - (fs * 10.0) as usize..];
        let rms = (tail.iter().map(|v| v * v).sum::<f64>() / tail.len() as f64).sqrt();
        let gain = rms * 2f64.sqrt();
        assert!(
            (gain - Weighting::Wk.magnitude(f)).abs() < 0.01 * Weighting::Wk.magnitude(f),
            "{f} Hz: {gain}"
        );
    }
}
