//! Property tests of the loaders and the pipeline on arbitrary input (issue 14): every input gives
//! a valid result or a clean error, never a panic, and a result never holds a non-finite number.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use proptest::prelude::*;
use ride_core::grid::FrequencyGrid;
use ride_core::vehicle::VehicleDoc;
use ride_psycho::stevens::{Motion, StevensModel, fit, parse_params, parse_ratings};
use std::path::{Path, PathBuf};

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

/// A vehicle that builds is analysed and driven: every number it gives is finite.
fn check_vehicle(text: &str) {
    let Ok(doc) = VehicleDoc::parse(text, Path::new("p.toml")) else { return };
    let Ok(v) = doc.build() else { return };
    if let Ok(m) = ride_core::modes::vehicle_modes(&v) {
        for mode in &m.modes {
            assert!(mode.natural_freq_hz.is_finite() && mode.damping_ratio.is_finite());
            assert!(mode.damping_ratio > -1e-6, "a growing mode of a passive system: {mode:?}");
        }
    }
    let grid = FrequencyGrid::from_list(vec![0.5, 3.0, 20.0]).unwrap();
    let input = v.input("heave").unwrap();
    if let Ok(f) = ride_core::response::frf(&v, &input, &grid) {
        assert!(f.values.iter().flatten().all(|x| x.re.is_finite() && x.im.is_finite()));
    }
}

/// The numbers of a vehicle file, each replaced in turn: `(offset, length)` of each.
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for (line_start, line) in text.split_inclusive('\n').scan(0, |pos, l| {
        let start = *pos;
        *pos += l.len();
        Some((start, l))
    }) {
        let code = line.split('#').next().unwrap_or("");
        if let Some(eq) = code.find('=') {
            let value = code[eq + 1..].trim();
            if !value.is_empty() && value.parse::<f64>().is_ok() {
                let off = line_start + eq + 1 + code[eq + 1..].find(value).unwrap();
                out.push((off, value.len()));
            }
        }
    }
    out
}

/// Values a careless user or an attacker types: extremes, signs, zero, NaN, infinities.
fn hostile_number() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<f64>().prop_map(|v| format!("{v:e}")),
        (-30i32..30).prop_map(|e| format!("1e{e}")),
        Just("0.0".to_string()),
        Just("-1.0".to_string()),
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("1e308".to_string()),
        Just("5e-324".to_string()),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_text_is_a_clean_error_for_every_loader(text in ".{0,400}") {
        check_vehicle(&text);
        if let Ok(r) = parse_ratings(&text)
            && let Ok(fits) = fit(&r) {
                prop_assert!(fits.iter().all(|f| f.p.is_finite() && f.chi.is_finite()));
            }
        if let Ok(p) = parse_params(&text)
            && let Ok(m) = StevensModel::new(&p) {
                for motion in Motion::ALL {
                    if let Ok(d) = m.predict(motion, 4.0, 0.5, true) {
                        prop_assert!(d.raw.is_finite());
                    }
                }
            }
        if let Ok(p) = ride_time::parse_profile(&text, Path::new("p.csv")) {
            prop_assert!(p.at(false, 0.5).is_finite() && p.at(true, 0.5).is_finite());
        }
    }

    #[test]
    fn csv_shaped_text_is_a_clean_error(
        rows in prop::collection::vec(
            (prop::sample::select(vec!["heave", "pitch", "roll", "yaw", ""]),
             hostile_number(), hostile_number(), hostile_number()),
            0..12),
    ) {
        let mut ratings = String::from("motion,freq_hz,accel,dci\n");
        let mut params = String::from("motion,freq_hz,p,chi\n");
        for (m, a, b, c) in &rows {
            ratings.push_str(&format!("{m},{a},{b},{c}\n"));
            params.push_str(&format!("{m},{a},{b},{c}\n"));
        }
        if let Ok(r) = parse_ratings(&ratings)
            && let Ok(fits) = fit(&r) {
                prop_assert!(fits.iter().all(|f| f.p.is_finite() && f.chi.is_finite()));
            }
        if let Ok(p) = parse_params(&params) {
            prop_assert!(p.iter().all(|f| f.chi > 0.0 && f.chi <= 5.0 && f.p > 0.0));
            if let Ok(m) = StevensModel::new(&p) {
                for motion in Motion::ALL {
                    if let Ok(d) = m.predict(motion, 4.0, 0.5, true) {
                        prop_assert!(d.raw.is_finite());
                    }
                }
            }
        }
    }
}

proptest! {
    // each case builds a vehicle, finds its modes and solves three frequencies
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn any_value_of_any_vehicle_key_is_a_result_or_a_clean_error(
        file in prop::sample::select(vec![
            "vehicles/full-vehicle.toml",
            "vehicles/quarter-car-maxwell.toml",
            "vehicles/quarter-car-kelvin-voigt.toml",
        ]),
        pick in any::<prop::sample::Index>(),
        value in hostile_number(),
    ) {
        let text = std::fs::read_to_string(fixtures().join(file)).unwrap();
        let nums = numbers(&text);
        prop_assert!(!nums.is_empty());
        let (off, len) = nums[pick.index(nums.len())];
        let mutated = format!("{}{}{}", &text[..off], value, &text[off + len..]);
        check_vehicle(&mutated);
    }
}
