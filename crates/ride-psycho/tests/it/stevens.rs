//! Stevens power-law fitting: exact recovery, invariances, the synthetic fixture, bad files.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use proptest::prelude::*;
use ride_psycho::stevens::*;
use ride_psycho::{PsychoError, synthetic};

fn ratings(p: f64, chi: f64, accels: &[f64]) -> Vec<Rating> {
    accels
        .iter()
        .enumerate()
        .map(|(i, &a)| Rating::new(i + 2, Motion::Pitch, 6.5, a, p * a.powf(chi)))
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn noiseless_data_recovers_p_and_chi(p in 0.1..10.0f64, chi in 0.2..1.2f64, a in prop::collection::btree_set(1u32..5000, 3..15)) {
        let accels: Vec<f64> = a.into_iter().map(|v| v as f64 / 1000.0).collect();
        let f = &fit(&ratings(p, chi, &accels)).unwrap()[0];
        prop_assert!((f.p - p).abs() <= 1e-12 * p, "p {} vs {}", f.p, p);
        prop_assert!((f.chi - chi).abs() <= 1e-12 * chi, "chi {} vs {}", f.chi, chi);
        prop_assert!((f.r2 - 1.0).abs() < 1e-9);
    }

    #[test]
    fn fit_is_invariant_to_row_order_and_scales_with_acceleration(
        p in 0.5..8.0f64, chi in 0.3..0.9f64, s in 0.1..10.0f64, noise in prop::collection::vec(-0.2..0.2f64, 8), seed in 0usize..8,
    ) {
        let accels = [0.05, 0.1, 0.2, 0.4, 0.8, 1.6, 2.4, 3.2];
        let mut r: Vec<Rating> = ratings(p, chi, &accels);
        for (x, e) in r.iter_mut().zip(&noise) { x.dci *= e.exp(); }
        let base = fit(&r).unwrap()[0].clone();
        let mut shuffled = r.clone();
        shuffled.rotate_left(seed);
        shuffled.swap(0, 7);
        let g = fit(&shuffled).unwrap()[0].clone();
        prop_assert!((g.p - base.p).abs() < 1e-12 * base.p && (g.chi - base.chi).abs() < 1e-12);
        // a → s·a: same χ, p → p·s^(−χ)
        let scaled: Vec<Rating> = r.iter().map(|x| Rating { accel: x.accel * s, ..x.clone() }).collect();
        let h = fit(&scaled).unwrap()[0].clone();
        prop_assert!((h.chi - base.chi).abs() < 1e-11);
        prop_assert!((h.p - base.p * s.powf(-base.chi)).abs() < 1e-10 * base.p.max(h.p));
    }
}

#[test]
fn confidence_interval_of_a_known_fit() {
    // independent computation: for y = a + b x, se(b) = σ̂/√Sxx, se(a) = σ̂·√(1/n + x̄²/Sxx)
    let x = [0.0f64, 1.0, 2.0, 3.0, 4.0];
    let y = [1.1f64, 1.9, 3.2, 3.9, 5.1];
    let r: Vec<Rating> = x
        .iter()
        .zip(&y)
        .enumerate()
        .map(|(i, (a, d))| Rating::new(i + 2, Motion::Heave, 2.0, a.exp(), d.exp()))
        .collect();
    let f = &fit(&r).unwrap()[0];
    let n = 5.0;
    let xm = 2.0;
    let sxx: f64 = x.iter().map(|v| (v - xm).powi(2)).sum();
    let b: f64 = x.iter().zip(&y).map(|(a, d)| (a - xm) * d).sum::<f64>() / sxx;
    let a0 = y.iter().sum::<f64>() / n - b * xm;
    let rss: f64 = x.iter().zip(&y).map(|(a, d)| (d - a0 - b * a).powi(2)).sum();
    let s = (rss / (n - 2.0)).sqrt();
    assert!((f.chi - b).abs() < 1e-12 && (f.p.ln() - a0).abs() < 1e-12);
    assert!((f.se_chi - s / sxx.sqrt()).abs() < 1e-12);
    assert!((f.se_ln_p - s * (1.0 / n + xm * xm / sxx).sqrt()).abs() < 1e-12);
    // t(0.975, 3) = 3.182 (tables)
    assert!((f.chi_ci95_hi - f.chi - 3.182 * f.se_chi).abs() < 1e-3 * f.se_chi);
}

#[test]
fn synthetic_fixture_reproduces_the_papers_exponent_means() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/stevens/synthetic-ratings.csv"
    ))
    .unwrap();
    // the committed fixture is the generator's output (compared line by line, so that a
    // failure prints one line, not the file)
    let generated = synthetic::ratings_csv(synthetic::SEED);
    let first_diff = text.lines().zip(generated.lines()).position(|(a, b)| a != b);
    assert!(
        first_diff.is_none() && text.lines().count() == generated.lines().count(),
        "fixtures/stevens/synthetic-ratings.csv differs from the generator at line {:?}: run `cargo xtask make-fixtures`",
        first_diff.map(|k| k + 1)
    );
    let fits = fit(&parse_ratings(&text).unwrap()).unwrap();
    assert_eq!(fits.len(), 3 * 29);
    // section 3.1: means 0.51, 0.47, 0.57 and sds 0.05, 0.02, 0.03; the generator has them
    // exactly over the grid, and the fit recovers them within 0.005
    for s in summarize(&fits) {
        let (mean, sd) = synthetic::paper_chi_stats(s.motion);
        let truth: Vec<f64> =
            synthetic::frequencies().iter().map(|f| synthetic::true_chi(s.motion, *f)).collect();
        let n = truth.len() as f64;
        let t_mean = truth.iter().sum::<f64>() / n;
        let t_sd = (truth.iter().map(|x| (x - t_mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        assert!((t_mean - mean).abs() < 1e-12 && (t_sd - sd).abs() < 1e-12, "{}", s.motion);
        assert!((s.chi_mean - mean).abs() < 0.005, "{}: mean {} vs {mean}", s.motion, s.chi_mean);
        assert!((s.chi_sd - sd).abs() < 0.005, "{}: sd {} vs {sd}", s.motion, s.chi_sd);
    }
    assert!(fits.iter().all(|f| f.ci_method == IntervalMethod::SubjectRandomIntercept));
    // the committed parameters are the fit of the committed ratings
    let committed = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/stevens/synthetic-params.csv"
    ))
    .unwrap();
    assert!(
        committed == params_to_csv(&fits),
        "synthetic-params.csv is not the fit: run `cargo xtask make-fixtures`"
    );
}

#[test]
fn prediction_rounds_flags_and_refuses_silent_extrapolation() {
    let fits: Vec<StevensFit> =
        parse_params("motion,freq_hz,p,chi\nheave,1,2,0.5\nheave,5,2,0.5\nheave,15,2,0.5\n")
            .unwrap();
    let m = StevensModel::new(&fits).unwrap();
    let p = m.predict(Motion::Heave, 3.0, 0.49, false).unwrap();
    assert!(
        (p.raw - 2.0 * 0.7).abs() < 1e-12
            && (p.rounded - 1.0).abs() < 1e-15
            && !p.flags.below_scale
    );
    let p = m.predict(Motion::Heave, 3.0, 0.01, false).unwrap();
    assert!(
        p.flags.below_scale && (p.raw - 0.2).abs() < 1e-12 && p.rounded.abs() < 1e-15,
        "not clipped to 1"
    );
    let p = m.predict(Motion::Heave, 3.0, 16.0, false).unwrap();
    assert!(p.flags.above_scale && (p.rounded - 8.0).abs() < 1e-15, "not clipped to 5");
    assert!(matches!(
        m.predict(Motion::Heave, 20.0, 1.0, false),
        Err(PsychoError::Extrapolation { .. })
    ));
    let e = m.predict(Motion::Heave, 20.0, 1.0, true).unwrap();
    assert!(e.flags.freq_outside_fit);
    assert!(m.predict(Motion::Roll, 3.0, 1.0, false).is_err(), "no roll parameters");
}

#[test]
fn bad_ratings_files_name_the_row_or_group() {
    let err = |t: &str| -> String {
        match parse_ratings(t).and_then(|r| fit(&r)) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("accepted: {t}"),
        }
    };
    assert!(err("").contains("empty"));
    assert!(err("motion,freq_hz,accel\nheave,1,2\n").contains("missing column `dci`"));
    assert!(
        err("motion,freq_hz,accel,dci\nheave,1,abc,2\n")
            .contains("row 2: accel = `abc` is not a number")
    );
    assert!(err("motion,freq_hz,accel,dci\nyaw,1,1,2\n").contains("row 2: motion = `yaw`"));
    assert!(err("motion,freq_hz,accel,dci\nheave,1,1,0\n").contains("row 2: dci = 0"));
    assert!(err("motion,freq_hz,accel,dci\nheave,1,1,-2\n").contains("row 2: dci = -2"));
    let e = err("motion,freq_hz,accel,dci\nheave,2,1,2\nheave,2,1,2.5\nheave,2,1,3\n");
    assert!(
        e.contains("group heave at 2 Hz (first row 2)") && e.contains("accelerations are equal"),
        "{e}"
    );
    let e = err("motion,freq_hz,accel,dci\nroll,3,1,2\nroll,3,2,2.5\n");
    assert!(e.contains("group roll at 3 Hz") && e.contains("at least 3"), "{e}");
    assert!(err("motion,freq_hz,accel,dci\n").contains("no ratings"));
    // ratings built in code (not parsed) are checked by fit itself, naming group and row
    let r = vec![Rating::new(7, Motion::Roll, 3.0, f64::NAN, 2.0)];
    let e = fit(&r).unwrap_err().to_string();
    assert!(e.contains("group roll at 3 Hz") && e.contains("row 7: accel = NaN"), "{e}");
}

/// Found by the `stevens` fuzz target: one subject's three ratings at accelerations within 1e-5
/// of each other gave χ ≈ −3e5 and p = inf, returned as a fit. It is now an error for that group.
#[test]
fn a_degenerate_fit_is_an_error_not_an_infinite_p() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/fuzz-degenerate-fit.csv"
    ))
    .unwrap();
    let r = parse_ratings(&text).unwrap();
    let e = fit(&r).unwrap_err().to_string();
    assert!(e.contains("degenerate") && e.contains("heave") && e.contains("2 Hz"), "{e}");
    // the same shape by hand: subject b's accelerations differ by 1e-5 relative
    let hand = "subject,motion,freq_hz,accel,dci\na,heave,2,0.5,1.5\nb,heave,2,5.86407,4.95\n\
                b,heave,2,5.86402,75.5\nb,heave,2,5.86407,4.95\n";
    let e = fit(&parse_ratings(hand).unwrap()).unwrap_err().to_string();
    assert!(e.contains("degenerate"), "{e}");
}
