//! Coverage of the 95 % intervals on repeated-measures ratings: the design of the paper's
//! in-situ ratings, a few subjects each rating every level with a personal scale factor.
//!
//! 400 simulated groups (seeded): 8 subjects × 7 levels, true p = 2 and χ = 0.5, subject effects
//! with sd 0.2 in ln DCI, residual sd 0.08. With a `subject` column the random-intercept
//! intervals cover the truth in 90–99 % of the groups for both p and χ (the binomial sd of a
//! 95 % coverage over 400 groups is 1.1 %); pooled OLS, which treats the 56 ratings as
//! independent, covers p far less often.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use ride_psycho::stevens::{IntervalMethod, Motion, Rating, fit};

fn normal(rng: &mut ChaCha8Rng) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

/// One group of ratings, with or without the subject column.
fn group(rng: &mut ChaCha8Rng, with_subjects: bool) -> Vec<Rating> {
    let (p, chi) = (2.0_f64, 0.5_f64);
    let levels: Vec<f64> = (0..7).map(|l| 0.2 * 15f64.powf(l as f64 / 6.0)).collect();
    let mut out = vec![];
    for s in 0..8 {
        let u = 0.2 * normal(rng);
        for &a in &levels {
            let dci = (p.ln() + chi * a.ln() + u + 0.08 * normal(rng)).exp();
            let mut r = Rating::new(out.len() + 2, Motion::Heave, 4.0, a, dci);
            r.subject = with_subjects.then(|| format!("s{s}"));
            out.push(r);
        }
    }
    out
}

/// The share of groups whose p and χ intervals contain the truth.
fn coverage(with_subjects: bool) -> (f64, f64) {
    let mut rng = ChaCha8Rng::seed_from_u64(0x5EED_2014);
    let (mut hit_p, mut hit_chi) = (0, 0);
    let n = 400;
    for _ in 0..n {
        let f = &fit(&group(&mut rng, with_subjects)).unwrap()[0];
        let expected = if with_subjects {
            IntervalMethod::SubjectRandomIntercept
        } else {
            IntervalMethod::Ols
        };
        assert_eq!(f.ci_method, expected);
        hit_p += usize::from(f.p_ci95_lo <= 2.0 && 2.0 <= f.p_ci95_hi);
        hit_chi += usize::from(f.chi_ci95_lo <= 0.5 && 0.5 <= f.chi_ci95_hi);
    }
    (hit_p as f64 / n as f64, hit_chi as f64 / n as f64)
}

#[test]
fn random_intercept_intervals_cover_the_truth() {
    let (p, chi) = coverage(true);
    assert!((0.90..=0.99).contains(&p), "p covered in {p}");
    assert!((0.90..=0.99).contains(&chi), "χ covered in {chi}");
}

#[test]
fn pooled_ols_intervals_of_p_are_too_narrow_for_repeated_measures() {
    let (p, _) = coverage(false);
    assert!(p < 0.85, "pooled OLS covered p in {p}: the test no longer shows the problem");
}
