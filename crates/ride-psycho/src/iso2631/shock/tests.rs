use super::*;
use std::f64::consts::PI;

/// Annex C's example: five response peaks of 40 m/s², from 20 for 20 years of 120 days.
fn example(sex: Sex) -> (f64, f64, f64) {
    let d_z = acceleration_dose(&[40.0; 5]);
    let s_d = sex.m_z() * d_z;
    let r = risk_factor(s_d, &Exposure { sex, ..Exposure::default() }).unwrap();
    (s_d, r, probability(r, sex))
}

#[test]
fn annex_c_worked_example() {
    // ISO 2631-5:2018 Annex C as public implementations reproduce it (issue 23): R = 1.22 and
    // P = 0.37 for a male; S_d = 1.40 and R = 0.97 for a female; each within 0.01
    let (s_d, r, p) = example(Sex::Male);
    assert!((r - 1.22).abs() < 0.01 && (p - 0.37).abs() < 0.01, "{r} {p}");
    // closed form of Formula 3: D_z = 1.07 · 40 · 5^⅙
    assert!((s_d - 0.029 * 1.07 * 40.0 * 5f64.powf(1.0 / 6.0)).abs() < 1e-12);
    let (s_d, r, _) = example(Sex::Female);
    assert!((s_d - 1.40).abs() < 0.01 && (r - 0.97).abs() < 0.01, "{s_d} {r}");
}

#[test]
fn the_two_year_index_conventions_of_annex_c() {
    // Formula C.3 sums over the years of exposure; Annex C does not say whether the first
    // year's age is b or b + 1. Years from 0 (the code's) give R = 1.220 male and 0.962 female,
    // years from 1 give 1.233 and 0.969 (docs/model.md): the example's 1.22 and 0.97 are each
    // met by one convention only, and years from 0 meet both within the 0.01 asked
    let r = |sex: Sex, start: f64| {
        let s_d = sex.m_z() * acceleration_dose(&[40.0; 5]);
        risk_factor(s_d, &Exposure { sex, start_age_years: start, ..Exposure::default() }).unwrap()
    };
    for (sex, from_0, from_1) in [(Sex::Male, 1.220, 1.233), (Sex::Female, 0.962, 0.969)] {
        assert!((r(sex, 20.0) - from_0).abs() < 5e-4, "{sex:?} from 0: {}", r(sex, 20.0));
        assert!((r(sex, 21.0) - from_1).abs() < 5e-4, "{sex:?} from 1: {}", r(sex, 21.0));
    }
}

#[test]
fn the_measured_time_spans_the_first_sample_to_the_last() {
    // issue 45: a 4.0 s run sampled at both ends (4001 samples at 1 kHz) measured 4.001 s
    let x: Vec<f64> = (0..4001).map(|i| (0.02 * i as f64).sin()).collect();
    let a = assess(&x, 1000.0, &Exposure::default()).unwrap();
    assert_eq!(a.measured_s, 4.0);
    let mut streamed = StreamingShock::new(1000.0).unwrap();
    for v in &x {
        streamed.push(*v);
    }
    assert_eq!(streamed.finish(&Exposure::default()).unwrap().measured_s, 4.0);
    assert!(assess(&[1.0], 1000.0, &Exposure::default()).is_err());
}

#[test]
fn risk_levels_are_table_c2() {
    // Table C.2 (as above): R of 10, 50 and 90 % probability, printed to two decimals
    for (sex, table) in [(Sex::Male, [0.72, 1.42, 2.17]), (Sex::Female, [0.52, 0.87, 1.20])] {
        for (r, t) in sex.risk_levels().iter().zip(table) {
            assert!((r - t).abs() < 0.005, "{sex:?}: {r} against {t}");
        }
        // and they are the Weibull's: P(R_p) = p
        for (r, p) in sex.risk_levels().iter().zip([0.1, 0.5, 0.9]) {
            assert!((probability(*r, sex) - p).abs() < 1e-12);
        }
    }
}

/// Formula 1 multiplied out into two real polynomials in s, evaluated by Horner: an
/// independent form of the factored product `spine_transfer` uses.
fn transfer_by_polynomials(f: f64) -> C64 {
    let quad = |(w, z): (f64, f64)| vec![1.0, 2.0 * z / w, 1.0 / (w * w)];
    let mul = |a: &[f64], b: &[f64]| {
        let mut c = vec![0.0; a.len() + b.len() - 1];
        for (i, x) in a.iter().enumerate() {
            for (j, y) in b.iter().enumerate() {
                c[i + j] += x * y;
            }
        }
        c
    };
    let den = POLES.iter().fold(vec![1.0], |d, p| mul(&d, &quad(*p)));
    let num = quad(ZERO);
    let s = C64::new(0.0, 2.0 * PI * f);
    let horner = |c: &[f64]| c.iter().rev().fold(C64::new(0.0, 0.0), |acc, k| acc * s + k);
    horner(&num) / horner(&den)
}

#[test]
fn transfer_function_is_formula_1() {
    assert_eq!(spine_transfer(0.0), C64::new(1.0, 0.0));
    for f in [0.1, 0.5, 1.0, 2.0, 4.9, 5.4, 8.0, 16.0, 31.5, 50.0, 80.0, 200.0] {
        let (a, b) = (spine_transfer(f), transfer_by_polynomials(f));
        assert!((a - b).norm() <= 1e-6 * b.norm(), "{f} Hz: {a} against {b}");
    }
    // high above the poles the magnitude falls as ω²/ω¹² (Formula 1's degrees)
    let slope = (spine_transfer(2000.0).norm() / spine_transfer(1000.0).norm()).log2();
    assert!((slope + 10.0).abs() < 0.05, "{slope}");
}

#[test]
fn a_sine_gets_the_transfer_function_in_steady_state() {
    // A_z of a 5 Hz sine started at t = 0 is |H| sin(ωt + arg H) once the start has decayed
    // (e^(−ζω t) ≈ 4e-9 at 3 s for the slowest pole): checked sample by sample on 3–9 s
    let (fs, f) = (1000.0, 5.0);
    let x: Vec<f64> = (0..12_000).map(|i| (2.0 * PI * f * i as f64 / fs).sin()).collect();
    let r = spinal_response(&x, fs).unwrap();
    let h = spine_transfer(f);
    for (i, v) in r.iter().enumerate().take(9000).skip(3000) {
        let exact = h.norm() * (2.0 * PI * f * i as f64 / fs + h.arg()).sin();
        assert!((v - exact).abs() < 1e-7, "sample {i}: {v} against {exact}");
    }
}

#[test]
fn peaks_are_the_maxima_of_positive_runs() {
    let r = [-1.0, 2.0, 3.0, -1.0, 0.0, 4.0, 0.0, 0.5, 5.0];
    assert_eq!(response_peaks(&r), vec![3.0, 4.0, 5.0]);
    assert!(response_peaks(&[-1.0, 0.0, -2.0]).is_empty());
    assert_eq!(acceleration_dose(&[]), 0.0);
}

#[test]
fn the_daily_dose_and_a_still_seat() {
    let fs = 500.0;
    // 10 s from the first sample to the last
    let x: Vec<f64> = (0..=5000).map(|i| 10.0 * (2.0 * PI * 4.0 * i as f64 / fs).sin()).collect();
    let day = assess(&x, fs, &Exposure::default()).unwrap();
    assert_eq!(day.d_zd, day.d_z);
    // a record standing for 64 times its length: D_zd = D_z · 64^⅙ = 2 D_z
    let e = Exposure { daily_exposure_s: Some(640.0), ..Exposure::default() };
    let long = assess(&x, fs, &e).unwrap();
    assert!((long.d_zd - 2.0 * long.d_z).abs() < 1e-12 * long.d_z);
    assert!(long.r > day.r && long.probability > day.probability);
    // Formula 3 is homogeneous: twice the acceleration, twice D_z and R
    let x2: Vec<f64> = x.iter().map(|v| 2.0 * v).collect();
    let twice = assess(&x2, fs, &Exposure::default()).unwrap();
    assert!((twice.d_z - 2.0 * day.d_z).abs() < 1e-9 * day.d_z);
    assert!((twice.r - 2.0 * day.r).abs() < 1e-9 * day.r);
    // a seat that does not move: no peaks, no dose, no risk
    let still = assess(&[0.0; 1000], fs, &Exposure::default()).unwrap();
    assert_eq!((still.peaks, still.d_z, still.r, still.probability), (0, 0.0, 0.0, 0.0));
}

#[test]
fn bad_exposures_and_records_are_refused_by_name() {
    let e = |f: fn(&mut Exposure)| {
        let mut e = Exposure::default();
        f(&mut e);
        e.check().unwrap_err().to_string()
    };
    assert!(e(|e| e.years = 0).contains("years of exposure = 0"));
    assert!(e(|e| e.days_per_year = 400.0).contains("days a year = 400"));
    assert!(e(|e| e.start_age_years = f64::NAN).contains("age at the start = NaN"));
    assert!(e(|e| e.daily_exposure_s = Some(0.0)).contains("daily exposure = 0"));
    assert!(e(|e| e.start_age_years = 120.0).contains("age of 139 years"));
    let s = spinal_response(&[0.0; 10], 100.0).unwrap_err().to_string();
    assert!(s.contains("100 Hz") && s.contains("160 Hz"), "{s}");
    assert!(spinal_response(&[f64::NAN], 500.0).is_err());
    assert!("woman".parse::<Sex>().unwrap_err().to_string().contains("male, female"));
}

#[test]
fn the_partial_fractions_are_the_transfer_function() {
    // Σ r_k/(s − p_k) + conjugates equals Formula 1's product
    for f in [0.0, 0.3, 2.0, 5.0, 12.0, 40.0, 80.0] {
        let s = C64::new(0.0, 2.0 * PI * f);
        let sum: C64 = modes().iter().map(|(p, r)| r / (s - p) + r.conj() / (s - p.conj())).sum();
        let h = spine_transfer(f);
        assert!((sum - h).norm() < 1e-10 * h.norm().max(1e-3), "{f} Hz: {sum} against {h}");
    }
}

#[test]
fn streaming_and_whole_record_agree() {
    // two formulations: the exact transform of a band-limited record and the exact hold of a
    // piecewise-linear one. On a smooth record sampled finely they differ by the interpolation
    // only, O((ωh)²): a 4 Hz sine under four 50 ms half-sine shocks of 30 m/s², 2 kHz
    let fs = 2000.0;
    let x: Vec<f64> = (0..20_000)
        .map(|i| {
            let t = i as f64 / fs;
            let shocks: f64 = [1.0, 3.5, 6.0, 8.5]
                .iter()
                .filter(|t0| (**t0..*t0 + 0.05).contains(&t))
                .map(|t0| 30.0 * (PI * (t - t0) / 0.05).sin())
                .sum();
            (2.0 * PI * 4.0 * t).sin() + shocks
        })
        .collect();
    let whole = spinal_response(&x, fs).unwrap();
    let mut stream = StreamingShock::new(fs).unwrap();
    let streamed: Vec<f64> = x.iter().map(|v| stream.push(*v)).collect();
    let top = whole.iter().fold(0.0, |m: f64, v| m.max(v.abs()));
    let worst = whole.iter().zip(&streamed).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    // measured: 7.6e-5 of the largest response, and D_z 7e-5 apart
    assert!(worst < 2e-4 * top, "worst {worst} of {top}");
    let e = Exposure::default();
    let (a, b) = (assess(&x, fs, &e).unwrap(), stream.finish(&e).unwrap());
    assert_eq!(a.peaks, b.peaks);
    assert!((a.d_z - b.d_z).abs() < 2e-4 * a.d_z, "{} against {}", a.d_z, b.d_z);
    assert!(StreamingShock::new(100.0).is_err());
    assert!(StreamingShock::new(500.0).unwrap().finish(&e).is_err());
}

#[test]
fn a_dose_whose_sixth_power_overflows_has_a_finite_risk() {
    // found by the `record` fuzz target: a sample of 8.9e80 m/s² gave R = inf, as S_d⁶ overflows.
    // R is homogeneous of degree 1 in S_d (Formula C.3), so R(1e79) = 1e79 · R(1)
    let e = Exposure::default();
    let (one, huge) = (risk_factor(1.0, &e).unwrap(), risk_factor(1e79, &e).unwrap());
    assert!((huge / one - 1e79).abs() < 1e-12 * 1e79, "{huge} {one}");
    let fs = 1.0 / 1.2e-6;
    let s = assess(&[2.0, 8.9e80], fs, &e).unwrap();
    assert!(s.r.is_finite() && s.d_z.is_finite() && s.probability == 1.0, "{s:?}");
    // near f64::MAX the transform itself overflows: refused, never reported as inf
    let r = assess(&[2.0, 1.7e308, -1.7e308, 1.7e308], fs, &e);
    assert!(r.as_ref().is_err(), "{r:?}");
}

#[test]
fn the_streamed_response_refuses_an_overflow_too() {
    let mut s = StreamingShock::new(1000.0).unwrap();
    for v in [2.0, 1.7e308, -1.7e308, 1.7e308, 0.0, 0.0] {
        s.push(v);
    }
    assert!(s.finish(&Exposure::default()).is_err());
}
