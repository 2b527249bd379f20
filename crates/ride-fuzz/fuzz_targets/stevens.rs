//! A ratings or parameters CSV: parsed both ways; ratings that parse are fitted, parameters
//! that parse build the model and predict. Any result or a clean error; never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use ride_psycho::stevens::{Motion, StevensModel, fit, parse_params, parse_ratings};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(r) = parse_ratings(text) {
        if let Ok(fits) = fit(&r) {
            for f in &fits {
                assert!(f.p.is_finite() && f.chi.is_finite());
            }
        }
    }
    if let Ok(p) = parse_params(text) {
        if let Ok(m) = StevensModel::new(&p) {
            for motion in Motion::ALL {
                if let Ok(d) = m.predict(motion, 4.0, 1.0, true) {
                    assert!(d.raw.is_finite());
                }
            }
        }
    }
});
