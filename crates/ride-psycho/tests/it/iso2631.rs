//! ISO 2631-1 weightings against ISO 8041-1 Annex B, their asymptotes, and the metrics against
//! closed forms.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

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

#[test]
fn digital_weightings_are_within_iso_8041_tolerance_of_the_analog_ones() {
    // ISO 8041-1 allows ±0.5 dB (a factor 10^(±0.5/20)) on a frequency weighting; checked at
    // the 1/3-octave centres of the nominal band from 0.5 Hz to 80 Hz (or fs/6), for every
    // curve, at 400 Hz and 1 kHz
    let tol_db = 0.5;
    for fs in [400.0_f64, 1000.0] {
        for w in Weighting::ALL {
            for k in -3..=30 {
                let f = 10f64.powf(k as f64 / 10.0);
                if f > (fs / 6.0).min(80.0) || (w == Weighting::Wf && f > 0.63) {
                    continue; // Wf's nominal band is 0.1–0.5 Hz; above it only the tail is left
                }
                let periods = 12.0_f64.max(4.0 * f);
                let n = (fs * periods / f) as usize;
                let x: Vec<f64> = (0..n).map(|i| (2.0 * PI * f * i as f64 / fs).sin()).collect();
                let y = weight_time_series(w, &x, fs).unwrap();
                // the r.m.s. of the last half, after the transient
                let tail = &y[n / 2..];
                let gain = (tail.iter().map(|v| v * v).sum::<f64>() / tail.len() as f64).sqrt()
                    * 2f64.sqrt();
                let db = 20.0 * (gain / w.magnitude(f)).log10();
                assert!(db.abs() < tol_db, "{} at {f:.3} Hz, fs = {fs}: {db:.3} dB", w.name());
            }
        }
    }
}

#[test]
fn digital_weightings_are_within_0_1_db_at_every_rate() {
    // issue 23: every curve within ±0.1 dB of the analog magnitude (ISO 8041-1 Table 3 stages)
    // at each one-third-octave centre from 0.1 Hz up to min(80 Hz, fs/2.5), where |W| is within
    // 60 dB of its peak, at every rate the toolkit is used at
    let mut worst = 0.0_f64;
    for fs in [200.0_f64, 250.0, 400.0, 500.0, 1000.0] {
        for w in Weighting::ALL {
            let filter = WeightingFilter::new(w, fs).unwrap();
            let peak =
                (-10..=19).map(|k| w.magnitude(10f64.powf(k as f64 / 10.0))).fold(0.0, f64::max);
            for k in -10..=19 {
                let f = 10f64.powf(k as f64 / 10.0);
                if f > 80.0_f64.min(fs / 2.5) * 1.001 || w.magnitude(f) < 1e-3 * peak {
                    continue;
                }
                let db = 20.0 * (filter.response(f).norm() / w.magnitude(f)).log10();
                worst = worst.max(db.abs());
                assert!(db.abs() <= 0.1, "{} at {f:.3} Hz, fs = {fs}: {db:+.3} dB", w.name());
            }
        }
    }
    eprintln!("worst {worst:.4} dB");
    // the response is the filter's: a 31.5 Hz sine through Wk at 200 Hz
    let (fs, f) = (200.0, 31.5);
    let x: Vec<f64> = (0..20_000).map(|i| (2.0 * PI * f * i as f64 / fs).sin()).collect();
    let y = weight_time_series(Weighting::Wk, &x, fs).unwrap();
    let tail = &y[10_000..];
    let gain = (tail.iter().map(|v| v * v).sum::<f64>() / tail.len() as f64).sqrt() * 2f64.sqrt();
    let want = WeightingFilter::new(Weighting::Wk, fs).unwrap().response(f).norm();
    assert!((gain / want - 1.0).abs() < 1e-3, "{gain} vs {want}");
}

#[test]
fn white_noise_at_200_hz_gets_the_analog_a_w() {
    // the filter's white-noise gain Σh[n]² (its impulse response, exact) against the analog
    // √(∫₀^{fs/2} |W|² df · 2/fs) of unit-variance white noise: within 0.5 % for Wk and Wd
    let fs = 200.0;
    for w in [Weighting::Wk, Weighting::Wd] {
        let mut filter = WeightingFilter::new(w, fs).unwrap();
        let mut energy = filter.push(1.0).powi(2);
        for _ in 1..200_000 {
            energy += filter.push(0.0).powi(2);
        }
        let n = 200_000;
        let analog: f64 = (0..n)
            .map(|i| {
                let f = (i as f64 + 0.5) * (fs / 2.0) / n as f64;
                w.magnitude(f).powi(2)
            })
            .sum::<f64>()
            * (fs / 2.0 / n as f64)
            * 2.0
            / fs;
        let ratio = (energy / analog).sqrt();
        eprintln!("{}: a_w digital/analog {ratio:.5}", w.name());
        assert!((ratio - 1.0).abs() < 0.005, "{}: {ratio}", w.name());
    }
}

#[test]
fn time_domain_evaluation_of_a_steady_sine_and_of_a_shock() {
    // a steady 4 Hz sine of amplitude A: a_w = |Wk(4)|·A/√2, MTVV = a_w (steady), crest √2,
    // VDV = |Wk|·A·(3T/8)^¼ (closed form), no flag
    let (amp, fs, t, f) = (1.5, 1000.0, 20.0, 4.0);
    let n = (fs * t) as usize;
    let x: Vec<f64> = (0..n).map(|i| amp * (2.0 * PI * f * i as f64 / fs).sin()).collect();
    let e = evaluate(Weighting::Wk, &x, fs, 1.0, Integration::Linear).unwrap();
    let g = Weighting::Wk.magnitude(f);
    assert!((e.a_w / (g * amp / 2f64.sqrt()) - 1.0).abs() < 0.01, "{}", e.a_w);
    assert!((e.mtvv / e.a_w - 1.0).abs() < 0.02 && (e.crest_factor - 2f64.sqrt()).abs() < 0.05);
    assert!((e.vdv / (g * amp * (3.0 * t / 8.0).powf(0.25)) - 1.0).abs() < 0.01, "{}", e.vdv);
    assert_eq!(e.flags, ShockFlags::default());
    // the same sine with one short burst 20 times larger: the shock flags rise
    let mut s = x.clone();
    for v in &mut s[10_000..10_100] {
        *v *= 20.0;
    }
    let e = evaluate(Weighting::Wk, &s, fs, 1.0, Integration::Linear).unwrap();
    assert!(e.flags.mtvv_ratio_above_1_5 && e.flags.vdv_ratio_above_1_75, "{:?}", e.flags);
    // shorter than τ: an error for MTVV
    assert!(evaluate(Weighting::Wk, &x[..500], fs, 1.0, Integration::Linear).is_err());
    // the exponential running r.m.s. of a steady sine settles at its r.m.s.
    let r = running_rms(&x, fs, 1.0, Integration::Exponential).unwrap();
    assert!((r[n - 1] / (amp / 2f64.sqrt()) - 1.0).abs() < 0.02);
}

#[test]
#[allow(clippy::float_cmp)] // the same Wf filter on the same samples, and exact zeros
fn one_meaning_per_name_and_a_zero_signal_is_zeros() {
    // a 0.2 Hz sine (motion-sickness band) of 1 m/s² over 200 s at 200 Hz
    let (fs, t, f) = (200.0, 200.0, 0.2);
    let n = (fs * t) as usize;
    let x: Vec<f64> = (0..n).map(|i| (2.0 * PI * f * i as f64 / fs).sin()).collect();
    let wk = evaluate(Weighting::Wk, &x, fs, 1.0, Integration::Linear).unwrap();
    let wf = evaluate(Weighting::Wf, &x, fs, 1.0, Integration::Linear).unwrap();
    // MSDV is Wf's whatever the curve: (∫ a_f² dt)^½ = |Wf(0.2)|·√(T/2) for a unit sine
    assert_eq!(wk.msdv, wf.msdv);
    let want = Weighting::Wf.magnitude(f) * (t / 2.0).sqrt();
    assert!((wk.msdv / want - 1.0).abs() < 0.02, "{} vs {want}", wk.msdv);
    // peak is the weighted peak, beside the unweighted one (the sine's amplitude, 1)
    assert!((wk.peak_unweighted - 1.0).abs() < 1e-9);
    assert!(wk.peak < 0.5 * wk.peak_unweighted, "Wk passes little at 0.2 Hz: {}", wk.peak);
    assert!((wk.crest_factor - wk.peak / wk.a_w).abs() < 1e-12);
    // a zero signal: zeros and no flags, not an error
    let z = evaluate(Weighting::Wk, &vec![0.0; 2000], fs, 1.0, Integration::Linear).unwrap();
    assert_eq!(
        (z.a_w, z.peak, z.crest_factor, z.vdv, z.msdv, z.mtvv),
        (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    );
    assert_eq!(z.flags, ShockFlags::default());
}

/// Issue 14, class 7: the phase from stage sums agrees with arg W(f) of the complex product
/// where that is representable, and keeps the high-pass's 180° where |W| underflows.
#[test]
fn phase_is_the_argument_of_the_response_and_survives_underflow() {
    for w in Weighting::ALL {
        for k in 0..=400 {
            let f = 10f64.powf(-3.0 + 6.0 * k as f64 / 400.0);
            let (a, b) = (w.phase_deg(f), w.response(f).arg().to_degrees());
            let d = (a - b).rem_euclid(360.0);
            assert!(d.min(360.0 - d) < 1e-9, "{} at {f} Hz: {a} vs {b}", w.name());
        }
        // f → 0: the two-pole high-pass leads by 180°; the complex product has underflowed
        assert!(w.magnitude(1e-170) < 1e-300);
        assert!((w.phase_deg(1e-170) - 180.0).abs() < 1e-9, "{}", w.name());
    }
}
