//! A study file, read beside copies of the repository's vehicle and Stevens fixtures (so that
//! the fuzzer reaches the variant checks). Reading only: a study that reads runs elsewhere.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::PathBuf;
use std::sync::OnceLock;

fn dir() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures");
        let d = std::env::temp_dir().join(format!("ride-fuzz-study-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        std::fs::copy(root.join("vehicles/full-vehicle.toml"), d.join("car.toml")).unwrap();
        std::fs::copy(root.join("stevens/synthetic-params.csv"), d.join("params.csv")).unwrap();
        d
    })
}

fuzz_target!(|data: &[u8]| {
    let path = dir().join("study.toml");
    std::fs::write(&path, data).unwrap();
    let _ = ride::study::Study::read(&path);
});
