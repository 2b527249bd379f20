//! A vehicle file: parsed, built (every key validated), and, when it builds, its modes and one
//! harmonic response computed. Any result or a clean error; never a panic or a non-finite
//! number.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(doc) = ride::vehicle::VehicleDoc::parse(text, Path::new("fuzz.toml")) else { return };
    let Ok(v) = doc.build() else { return };
    if let Ok(m) = ride::modes::vehicle_modes(&v) {
        for mode in &m.modes {
            assert!(mode.natural_freq_hz.is_finite() && mode.damping_ratio.is_finite());
        }
    }
    let grid = ride::grid::FrequencyGrid::from_list(vec![1.0, 10.0]).unwrap();
    if let Ok(input) = v.input("heave") {
        if let Ok(f) = ride::response::frf(&v, &input, &grid) {
            assert!(f.values.iter().flatten().all(|x| x.re.is_finite() && x.im.is_finite()));
        }
    }
});
