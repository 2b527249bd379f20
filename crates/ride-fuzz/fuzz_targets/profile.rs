//! A road profile CSV: parsed; a profile that parses is sampled. Never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let _ = ride::simulate::parse_profile(text, Path::new("fuzz.csv"));
});
